//! A report as a list of blocks, rendered to Markdown (figures as SVG files beside it) and to
//! self-contained HTML (figures inline), so the two always carry the same content.

use std::fmt::Write;

pub use super::anchors::slug;
use super::anchors::{Cursor, Outline};
use super::columns::TableData;

/// One block of a report.
#[derive(Debug, Clone, PartialEq)]
pub enum Block {
    /// A section heading; level 1 is a section (`##`, `<h2>`: the title is the one `#`). Every
    /// heading is anchored by [`slug`], made unique in reading order.
    Heading {
        level: u8,
        text: String,
    },
    Paragraph(String),
    /// A bulleted list.
    List(Vec<String>),
    Table(TableData),
    /// An SVG figure stored as `file` beside the Markdown.
    Figure {
        file: String,
        svg: String,
        caption: String,
    },
    /// A table of contents: links to every level-1 heading after it that is in no box.
    Contents,
    /// Blocks set apart: framed in the HTML, closed by a rule (`---`) in the Markdown. Their
    /// figures are numbered with the rest and listed by [`Document::figures`].
    Boxed(Vec<Block>),
}

/// A whole report.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Document {
    pub title: String,
    pub blocks: Vec<Block>,
}

impl Document {
    pub fn heading(&mut self, level: u8, text: impl Into<String>) {
        self.blocks.push(Block::Heading {
            level,
            text: text.into(),
        });
    }

    pub fn para(&mut self, text: impl Into<String>) {
        self.blocks.push(Block::Paragraph(text.into()));
    }

    pub fn list(&mut self, items: Vec<String>) {
        self.blocks.push(Block::List(items));
    }

    pub fn table(&mut self, t: TableData) {
        self.blocks.push(Block::Table(t));
    }

    pub fn figure(&mut self, file: impl Into<String>, svg: String, caption: impl Into<String>) {
        self.blocks.push(Block::Figure {
            file: file.into(),
            svg,
            caption: caption.into(),
        });
    }

    /// A table of contents here, listing the level-1 headings that follow (see
    /// [`Block::Contents`]).
    pub fn contents(&mut self) {
        self.blocks.push(Block::Contents);
    }

    /// A box of the blocks `f` adds to a fresh document (whose title is not used).
    pub fn boxed(&mut self, f: impl FnOnce(&mut Document)) {
        let mut inner = Document::default();
        f(&mut inner);
        self.blocks.push(Block::Boxed(inner.blocks));
    }

    /// The SVG files a Markdown rendering refers to, boxes' included, in figure-number order:
    /// (file name, content).
    pub fn figures(&self) -> Vec<(&str, &str)> {
        fn collect<'a>(blocks: &'a [Block], out: &mut Vec<(&'a str, &'a str)>) {
            for b in blocks {
                match b {
                    Block::Figure { file, svg, .. } => out.push((file, svg)),
                    Block::Boxed(inner) => collect(inner, out),
                    _ => {}
                }
            }
        }
        let mut out = Vec::new();
        collect(&self.blocks, &mut out);
        out
    }

    /// Markdown; figures are linked as `figures/<file>`.
    pub fn to_markdown(&self) -> String {
        let outline = Outline::of(self);
        let mut out = format!("# {}\n", self.title);
        md_blocks(&mut out, &self.blocks, &mut Cursor::new(&outline));
        out
    }

    /// Self-contained HTML: inline SVG, inline CSS, no external assets.
    pub fn to_html(&self) -> String {
        let outline = Outline::of(self);
        let mut css = CSS.to_string();
        if any_block(&self.blocks, &|b| matches!(b, Block::Contents)) {
            css.push_str(TOC_CSS);
        }
        if any_block(&self.blocks, &|b| matches!(b, Block::Boxed(_))) {
            css.push_str(BOX_CSS);
        }
        let mut out = String::new();
        let _ = write!(
            out,
            "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>{}</title>\n<style>{css}</style>\n</head>\n<body>\n<h1 id=\"{}\">{}</h1>\n",
            esc(&self.title),
            outline.title_id,
            esc(&self.title)
        );
        html_blocks(&mut out, &self.blocks, &mut Cursor::new(&outline));
        out.push_str("</body>\n</html>\n");
        out
    }
}

/// Whether `p` holds for a block of `blocks` or of a box among them.
fn any_block(blocks: &[Block], p: &impl Fn(&Block) -> bool) -> bool {
    blocks.iter().any(|b| match b {
        Block::Boxed(inner) => p(b) || any_block(inner, p),
        _ => p(b),
    })
}

/// Each block as Markdown, after a blank line (a box: its blocks, then a rule).
fn md_blocks(out: &mut String, blocks: &[Block], cur: &mut Cursor) {
    for b in blocks {
        if let Block::Boxed(inner) = b {
            md_blocks(out, inner, cur);
            out.push_str("\n---\n");
            continue;
        }
        out.push('\n');
        match b {
            Block::Heading { level, text } => {
                cur.heading_id();
                let _ = writeln!(out, "{} {text}", "#".repeat(usize::from(*level) + 1));
            }
            Block::Paragraph(t) => {
                let _ = writeln!(out, "{t}");
            }
            Block::List(items) => {
                for i in items {
                    let _ = writeln!(out, "- {i}");
                }
            }
            Block::Table(t) => {
                let (header, rows) = (t.header(), t.rows());
                let _ = writeln!(
                    out,
                    "| {} |",
                    header
                        .iter()
                        .map(|h| md_cell(h))
                        .collect::<Vec<_>>()
                        .join(" | ")
                );
                let _ = writeln!(
                    out,
                    "|{}|",
                    header.iter().map(|_| "---").collect::<Vec<_>>().join("|")
                );
                for r in rows {
                    let _ = writeln!(
                        out,
                        "| {} |",
                        r.iter().map(|c| md_cell(c)).collect::<Vec<_>>().join(" | ")
                    );
                }
            }
            Block::Figure { file, caption, .. } => {
                let fig = cur.figure();
                let _ = writeln!(
                    out,
                    "![Figure {fig}](figures/{file})\n\n*Figure {fig}. {caption}*"
                );
            }
            Block::Contents => {
                for e in cur.contents() {
                    let text = e.text.replace('[', "\\[").replace(']', "\\]");
                    let _ = writeln!(out, "- [{text}](#{})", e.id);
                }
            }
            Block::Boxed(_) => unreachable!("boxes are rendered above"),
        }
    }
}

/// Each block as HTML (a box: a framed section of its blocks).
fn html_blocks(out: &mut String, blocks: &[Block], cur: &mut Cursor) {
    for b in blocks {
        match b {
            Block::Heading { level, text } => {
                let l = level + 1;
                let _ = writeln!(
                    out,
                    "<h{l} id=\"{}\">{}</h{l}>",
                    cur.heading_id(),
                    esc(text)
                );
            }
            Block::Paragraph(t) => {
                let _ = writeln!(out, "<p>{}</p>", inline(t));
            }
            Block::List(items) => {
                out.push_str("<ul>\n");
                for i in items {
                    let _ = writeln!(out, "<li>{}</li>", inline(i));
                }
                out.push_str("</ul>\n");
            }
            Block::Table(t) => {
                let (header, rows) = (t.header(), t.rows());
                out.push_str("<div class=\"table\"><table>\n<thead><tr>");
                for h in header {
                    let _ = write!(out, "<th>{}</th>", header_cell(h));
                }
                out.push_str("</tr></thead>\n<tbody>\n");
                for r in rows {
                    out.push_str("<tr>");
                    for c in r {
                        // A long list ("nominal, dist_pos, …") may wrap; numbers never do.
                        let class = if c.chars().count() > WRAP_CHARS && c.contains(", ") {
                            " class=\"wrap\""
                        } else {
                            ""
                        };
                        let _ = write!(out, "<td{class}>{}</td>", inline(c));
                    }
                    out.push_str("</tr>\n");
                }
                out.push_str("</tbody></table></div>\n");
            }
            Block::Figure { svg, caption, .. } => {
                let fig = cur.figure();
                let body = svg.find("<svg").map_or(svg.as_str(), |i| &svg[i..]);
                let _ = writeln!(
                    out,
                    "<figure>\n{body}\n<figcaption><b>Figure {fig}.</b> {}</figcaption>\n</figure>",
                    inline(caption)
                );
            }
            Block::Contents => {
                out.push_str("<nav class=\"toc\"><ul>");
                for e in cur.contents() {
                    let _ = write!(out, "<li><a href=\"#{}\">{}</a></li>", e.id, esc(e.text));
                }
                out.push_str("</ul></nav>\n");
            }
            Block::Boxed(inner) => {
                out.push_str("<section class=\"box\">\n");
                html_blocks(out, inner, cur);
                out.push_str("</section>\n");
            }
        }
    }
}

/// Cells longer than this that list items (", ") may wrap in the HTML.
const WRAP_CHARS: usize = 30;

/// A header cell: the unit of "u [m/s]" on its own line, so a column is as wide as its values.
fn header_cell(h: &str) -> String {
    match h.rfind(" [") {
        Some(i) if h.ends_with(']') => format!(
            "{}<br><span class=\"unit\">{}</span>",
            inline(&h[..i]),
            inline(&h[i + 1..])
        ),
        _ => inline(h),
    }
}

const CSS: &str = "body{font-family:DejaVu Sans,Helvetica,Arial,sans-serif;max-width:1300px;margin:2em auto;padding:0 1em;color:#222;line-height:1.45}\
h1{font-size:1.7em}h2{margin-top:2em;border-bottom:1px solid #ccc}h3{margin-top:1.5em}\
.table{overflow-x:auto}table{border-collapse:collapse;margin:1em 0;font-size:.8em}\
th,td{border:1px solid #ccc;padding:.25em .5em;text-align:right;white-space:nowrap}\
th{background:#f3f3f3;white-space:normal;vertical-align:bottom}th .unit{font-weight:normal;white-space:nowrap}\
td.wrap{white-space:normal;min-width:14em}td:first-child,th:first-child{text-align:left}\
figure{margin:1.5em 0}figure svg{max-width:100%;height:auto}figcaption{font-size:.9em;color:#444;max-width:800px}\
code{background:#f3f3f3;padding:0 .2em}";

/// Added to [`CSS`] when a document has a table of contents: the links in two columns where
/// the page is wide enough, one below the other on a phone.
const TOC_CSS: &str = "nav.toc ul{columns:2 22em;column-gap:2em;margin:1em 0;padding-left:1.2em}nav.toc li{break-inside:avoid;margin:.15em 0}";

/// Added to [`CSS`] when a document has a box: framed in a calm blue on a light ground, with
/// less padding on a phone so its tables keep their width.
const BOX_CSS: &str = "section.box{border:2px solid #4a78a8;border-radius:8px;background:#f5f8fc;padding:.4em 1.2em 1em;margin:1.5em 0;box-sizing:border-box;max-width:100%}\
section.box>h2:first-child{margin-top:.4em}@media (max-width:600px){section.box{padding:.2em .6em .6em;border-radius:6px}}";

fn md_cell(s: &str) -> String {
    s.replace('|', "\\|")
}

/// HTML-escape.
fn esc(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// HTML-escape, then render `code` and **bold** spans as the Markdown does.
fn inline(s: &str) -> String {
    let e = esc(s);
    let mut out = String::with_capacity(e.len());
    for (i, part) in e.split('`').enumerate() {
        if i % 2 == 1 {
            let _ = write!(out, "<code>{part}</code>");
        } else {
            for (j, p) in part.split("**").enumerate() {
                if j % 2 == 1 {
                    let _ = write!(out, "<b>{p}</b>");
                } else {
                    out.push_str(p);
                }
            }
        }
    }
    out
}
