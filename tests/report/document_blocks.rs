//! The report document's own blocks: GitHub's heading anchors (`report::slug`, repeats made
//! unique in reading order), the table of contents (`Block::Contents`: the level-1 headings after
//! it and in no box, linked by exactly the HTML's ids) and the box (`Block::Boxed`: framed in the
//! HTML, closed by a rule in the Markdown, its figures listed and numbered with the rest); and a
//! document with none of them renders as it always did, but for the ids of its HTML headings.

use towfish_opt::report::{Document, slug};

fn svg(name: &str) -> String {
    format!(
        "<?xml version=\"1.0\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\"><text>{name}</text></svg>"
    )
}

fn titled(title: &str) -> Document {
    Document {
        title: title.into(),
        ..Document::default()
    }
}

/// Fails, showing the whole rendering, unless `text` holds `snippet`.
fn assert_has(text: &str, snippet: &str) {
    assert!(text.contains(snippet), "lacks {snippet:?}:\n{text}");
}

/// The `id`s of the HTML's headings, in order.
fn heading_ids(html: &str) -> Vec<String> {
    html.split("<h")
        .skip(1)
        .filter_map(|s| s.strip_prefix(|c: char| c.is_ascii_digit()))
        .filter_map(|s| s.strip_prefix(" id=\""))
        .map(|s| s[..s.find('"').unwrap()].to_string())
        .collect()
}

/// The link targets of the HTML's table of contents, in order.
fn toc_hrefs(html: &str) -> Vec<String> {
    let nav = &html[html
        .find("<nav class=\"toc\">")
        .expect("a table of contents")..];
    let nav = &nav[..nav.find("</nav>").unwrap()];
    nav.split("<a href=\"#")
        .skip(1)
        .map(|s| s[..s.find('"').unwrap()].to_string())
        .collect()
}

#[test]
fn slugs_are_githubs_anchors() {
    for (text, want) in [
        ("Roll (6-DOF)", "roll-6-dof"),
        (
            "PID gains tuned for settling time",
            "pid-gains-tuned-for-settling-time",
        ),
        ("Sea states: the tow", "sea-states-the-tow"),
        (
            "Static balance: the paper's limits",
            "static-balance-the-papers-limits",
        ),
        // Letters of any script stay, lower-cased; `_` and `-` stay; each space is one `-`.
        ("Heel φ after a Φ step", "heel-φ-after-a-φ-step"),
        ("K_φ  and x-y", "k_φ--and-x-y"),
        // Inline markup never reaches the anchor.
        ("The `seeds` key, **not** met", "the-seeds-key-not-met"),
        ("Pitch RMS ≤ 0.5° (ss3)", "pitch-rms--05-ss3"),
    ] {
        assert_eq!(slug(text), want, "slug of {text:?}");
    }
}

#[test]
fn repeated_headings_get_githubs_suffixes_in_reading_order() {
    let mut doc = titled("Roll");
    doc.heading(1, "Roll");
    doc.heading(2, "Gains");
    doc.boxed(|b| b.heading(1, "Gains"));
    doc.heading(1, "Gains-1");
    doc.heading(3, "`Gains`");
    let ids = heading_ids(&doc.to_html());
    // The title is a heading too (`#` in the Markdown); "gains-1" taken by the box's heading
    // makes the literal "Gains-1" "gains-1-1", as on GitHub.
    assert_eq!(
        ids,
        ["roll", "roll-1", "gains", "gains-1", "gains-1-1", "gains-2"]
    );
}

/// A report that opens with a box, has a table of contents, boxes further on and repeated
/// headings, and figures before, inside and after a box.
fn sample() -> Document {
    let mut doc = titled("Towfish design report: kim2020");
    doc.figure("first.svg", svg("first"), "Before any box.");
    doc.boxed(|b| {
        b.heading(1, "Recommended design");
        b.para("The design **meets** its requirements.");
        b.figure("boxed.svg", svg("boxed"), "In the box.");
    });
    doc.heading(1, "Before the contents");
    doc.contents();
    doc.heading(1, "Roll (6-DOF)");
    doc.heading(2, "Gains for `roll`");
    doc.boxed(|b| b.heading(1, "Boxed later"));
    doc.heading(1, "Roll (6-DOF)");
    doc.heading(1, "Sea states: the tow");
    doc.figure("last.svg", svg("last"), "After the boxes.");
    doc
}

/// [`sample`] as (Markdown, HTML).
fn rendered() -> (String, String) {
    let doc = sample();
    (doc.to_markdown(), doc.to_html())
}

#[test]
fn contents_lists_the_later_level_1_headings_outside_boxes() {
    let (md, html) = rendered();
    let toc = "\n- [Roll (6-DOF)](#roll-6-dof)\n- [Roll (6-DOF)](#roll-6-dof-1)\n- [Sea states: the tow](#sea-states-the-tow)\n\n## Roll (6-DOF)\n";
    assert_has(&md, toc);
    assert_eq!(md.matches("](#").count(), 3, "{md}");

    let nav = "<nav class=\"toc\"><ul><li><a href=\"#roll-6-dof\">Roll (6-DOF)</a></li><li><a href=\"#roll-6-dof-1\">Roll (6-DOF)</a></li><li><a href=\"#sea-states-the-tow\">Sea states: the tow</a></li></ul></nav>\n";
    assert_has(&html, nav);
    assert!(html.contains("nav.toc ul{"), "the table of contents' CSS");

    // Every link is the id of exactly one heading, and the ids are unique.
    let ids = heading_ids(&html);
    assert_eq!(
        ids,
        [
            "towfish-design-report-kim2020",
            "recommended-design",
            "before-the-contents",
            "roll-6-dof",
            "gains-for-roll",
            "boxed-later",
            "roll-6-dof-1",
            "sea-states-the-tow",
        ]
    );
    for href in toc_hrefs(&html) {
        assert_eq!(ids.iter().filter(|id| **id == href).count(), 1, "{href}");
        assert!(html.contains(&format!("<h2 id=\"{href}\">")), "{href}");
    }
    assert!(html.contains("<h3 id=\"gains-for-roll\">Gains for `roll`</h3>\n"));
}

#[test]
fn a_box_is_a_framed_section_in_html_and_closed_by_a_rule_in_markdown() {
    let (md, html) = rendered();
    let boxed = "*Figure 1. Before any box.*\n\n## Recommended design\n\nThe design **meets** its requirements.\n\n![Figure 2](figures/boxed.svg)\n\n*Figure 2. In the box.*\n\n---\n\n## Before the contents\n";
    assert_has(&md, boxed);
    // A rule right under a paragraph line would make that line a heading: a blank line first.
    assert_has(&md, "\n## Boxed later\n\n---\n\n## Roll (6-DOF)\n");

    let section = "</figure>\n<section class=\"box\">\n<h2 id=\"recommended-design\">Recommended design</h2>\n<p>The design <b>meets</b> its requirements.</p>\n<figure>\n<svg xmlns=\"http://www.w3.org/2000/svg\"><text>boxed</text></svg>\n<figcaption><b>Figure 2.</b> In the box.</figcaption>\n</figure>\n</section>\n<h2 id=\"before-the-contents\">";
    assert_has(&html, section);
    assert_eq!(html.matches("<section class=\"box\">").count(), 2);
    assert_eq!(html.matches("</section>").count(), 2);
    for rule in [
        "section.box{border:2px solid ",
        "border-radius:",
        "@media (max-width:600px)",
    ] {
        assert!(html.contains(rule), "the box's CSS lacks {rule:?}");
    }
}

#[test]
fn figures_in_a_box_are_listed_and_numbered_in_reading_order() {
    let doc = sample();
    let files: Vec<&str> = doc.figures().iter().map(|(f, _)| *f).collect();
    assert_eq!(files, ["first.svg", "boxed.svg", "last.svg"]);
    assert_eq!(doc.figures()[1].1, svg("boxed"));
    let (md, html) = (doc.to_markdown(), doc.to_html());
    for (n, file, caption) in [
        (1, "first.svg", "Before any box."),
        (2, "boxed.svg", "In the box."),
        (3, "last.svg", "After the boxes."),
    ] {
        let link = format!("![Figure {n}](figures/{file})\n\n*Figure {n}. {caption}*\n");
        assert_has(&md, &link);
        let cap = format!("<figcaption><b>Figure {n}.</b> {caption}</figcaption>");
        assert!(html.contains(&cap), "the HTML lacks {cap:?}");
    }
    assert!(!md.contains("Figure 4") && !html.contains("Figure 4"));
}

#[test]
fn a_document_without_the_new_blocks_renders_as_before_but_for_heading_ids() {
    let mut doc = titled("A & B");
    doc.heading(1, "Inputs");
    doc.para("Speed `u` is **2.06** m/s.");
    doc.heading(2, "Envelope");
    doc.list(vec!["one".into(), "two".into()]);
    doc.figure("f.svg", svg("f"), "A figure.");
    assert_eq!(
        doc.to_markdown(),
        "# A & B\n\n## Inputs\n\nSpeed `u` is **2.06** m/s.\n\n### Envelope\n\n- one\n- two\n\n![Figure 1](figures/f.svg)\n\n*Figure 1. A figure.*\n"
    );
    let html = doc.to_html();
    let body = &html[html.find("<body>").unwrap()..];
    assert_eq!(
        body,
        "<body>\n<h1 id=\"a--b\">A &amp; B</h1>\n<h2 id=\"inputs\">Inputs</h2>\n<p>Speed <code>u</code> is <b>2.06</b> m/s.</p>\n<h3 id=\"envelope\">Envelope</h3>\n<ul>\n<li>one</li>\n<li>two</li>\n</ul>\n<figure>\n<svg xmlns=\"http://www.w3.org/2000/svg\"><text>f</text></svg>\n<figcaption><b>Figure 1.</b> A figure.</figcaption>\n</figure>\n</body>\n</html>\n"
    );
    // The CSS of the new blocks only where they are used: the page's style is as it was.
    assert!(!html.contains("section.box") && !html.contains("nav.toc"));
}
