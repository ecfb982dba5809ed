//! A report as a list of blocks, rendered to Markdown (figures as SVG files beside it) and to
//! self-contained HTML (figures inline), so the two always carry the same content.

use std::fmt::Write;

use super::columns::TableData;

/// One block of a report.
#[derive(Debug, Clone, PartialEq)]
pub enum Block {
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

    /// The SVG files a Markdown rendering refers to: (file name, content).
    pub fn figures(&self) -> Vec<(&str, &str)> {
        self.blocks
            .iter()
            .filter_map(|b| match b {
                Block::Figure { file, svg, .. } => Some((file.as_str(), svg.as_str())),
                _ => None,
            })
            .collect()
    }

    /// Markdown; figures are linked as `figures/<file>`.
    pub fn to_markdown(&self) -> String {
        let mut out = format!("# {}\n", self.title);
        let mut fig = 0;
        for b in &self.blocks {
            out.push('\n');
            match b {
                Block::Heading { level, text } => {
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
                    fig += 1;
                    let _ = writeln!(
                        out,
                        "![Figure {fig}](figures/{file})\n\n*Figure {fig}. {caption}*"
                    );
                }
            }
        }
        out
    }

    /// Self-contained HTML: inline SVG, inline CSS, no external assets.
    pub fn to_html(&self) -> String {
        let mut out = String::new();
        let _ = write!(
            out,
            "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>{}</title>\n<style>{}</style>\n</head>\n<body>\n<h1>{}</h1>\n",
            esc(&self.title),
            CSS,
            esc(&self.title)
        );
        let mut fig = 0;
        for b in &self.blocks {
            match b {
                Block::Heading { level, text } => {
                    let l = level + 1;
                    let _ = writeln!(out, "<h{l}>{}</h{l}>", esc(text));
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
                    fig += 1;
                    let body = svg.find("<svg").map_or(svg.as_str(), |i| &svg[i..]);
                    let _ = writeln!(
                        out,
                        "<figure>\n{body}\n<figcaption><b>Figure {fig}.</b> {}</figcaption>\n</figure>",
                        inline(caption)
                    );
                }
            }
        }
        out.push_str("</body>\n</html>\n");
        out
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
