//! The region map's labels and legend, checked from the SVG's geometry (issue 14).
//!
//! The map marks its elements with classes (see src/figures/region.rs): lines
//! `<line class="band|compared|box|contour|zero-line|leader">`, markers, labels
//! `<text class="label ...">` centred on (x, y) (turned by `transform="rotate(a x y)"`), legend
//! entries `<g class="legend-entry" data-mark>`. A label's text box is estimated as the figure
//! code does: `CHAR_WIDTH_EM` (0.62) em per character wide, 1 em high, centred on its anchor; a line is thickened
//! by half its stroke width.

use std::collections::BTreeSet;

use crate::common;
use common::svg::{Element, elements};

use towfish_opt::analysis::place;
use towfish_opt::figures::region_map;
use towfish_opt::problem::{self, KIM2020_TOML, Problem};
use towfish_opt::report::Document;
use towfish_opt::report::foil::foil_section;

type P = (f64, f64);

/// An oriented box: centre, unit width direction, half width, half height.
#[derive(Debug, Clone, Copy)]
struct Obb {
    c: P,
    u: P,
    hw: f64,
    hh: f64,
}

fn dot(a: P, b: P) -> f64 {
    a.0 * b.0 + a.1 * b.1
}

impl Obb {
    fn v(&self) -> P {
        (-self.u.1, self.u.0)
    }
    fn radius(&self, axis: P) -> f64 {
        self.hw * dot(self.u, axis).abs() + self.hh * dot(self.v(), axis).abs()
    }
    fn hits(&self, o: &Obb) -> bool {
        let d = (o.c.0 - self.c.0, o.c.1 - self.c.1);
        [self.u, self.v(), o.u, o.v()]
            .into_iter()
            .all(|ax| dot(d, ax).abs() <= self.radius(ax) + o.radius(ax))
    }
    fn segment(p: P, q: P, half: f64) -> Self {
        let (dx, dy) = (q.0 - p.0, q.1 - p.1);
        let len = dx.hypot(dy);
        Obb {
            c: (0.5 * (p.0 + q.0), 0.5 * (p.1 + q.1)),
            u: if len > 0.0 {
                (dx / len, dy / len)
            } else {
                (1.0, 0.0)
            },
            hw: 0.5 * len + half,
            hh: half,
        }
    }
}

/// An SVG text's content with entities decoded.
fn decoded(s: &str) -> String {
    s.replace("&lt;", "<")
        .replace("&gt;", ">")
        .replace("&quot;", "\"")
        .replace("&amp;", "&")
}

/// The estimated box of a centred label, turned by its `rotate(..)`.
fn label_box(t: &Element) -> Obb {
    assert_eq!(
        t.get("text-anchor"),
        Some("middle"),
        "label {:?} is centred",
        t.text
    );
    let size = t.value("font-size");
    let chars = decoded(&t.text).chars().count() as f64;
    let angle = t
        .get("transform")
        .and_then(|s| s.strip_prefix("rotate("))
        .and_then(|s| s.split_whitespace().next())
        .map_or(0.0, |a| a.parse::<f64>().expect("rotation angle"))
        .to_radians();
    Obb {
        c: (t.value("x"), t.value("y")),
        u: (angle.cos(), angle.sin()),
        hw: 0.5 * towfish_opt::figures::CHAR_WIDTH_EM * size * chars,
        hh: 0.5 * size,
    }
}

const LINE_KINDS: [&str; 6] = ["band", "compared", "box", "contour", "zero-line", "leader"];

/// A drawn line: kind, ends, half stroke width, the element.
struct Line {
    kind: String,
    p: P,
    q: P,
    half: f64,
    el: Element,
}

fn lines(els: &[Element]) -> Vec<Line> {
    els.iter()
        .filter(|e| e.tag == "line")
        .filter_map(|e| {
            let kind = LINE_KINDS.iter().find(|k| e.has_class(k))?;
            Some(Line {
                kind: kind.to_string(),
                p: (e.value("x1"), e.value("y1")),
                q: (e.value("x2"), e.value("y2")),
                half: 0.5 * e.value("stroke-width"),
                el: e.clone(),
            })
        })
        .collect()
}

fn labels<'a>(els: &'a [Element], class: &str) -> Vec<&'a Element> {
    els.iter()
        .filter(|e| e.tag == "text" && e.has_class("label") && e.has_class(class))
        .collect()
}

/// Distance from `a` to segment `p`–`q`, and whether its foot lies inside the segment.
fn to_segment(a: P, p: P, q: P) -> (f64, bool) {
    let d = (q.0 - p.0, q.1 - p.1);
    let t = dot((a.0 - p.0, a.1 - p.1), d) / dot(d, d);
    let f = (p.0 + t * d.0, p.1 + t * d.1);
    ((a.0 - f.0).hypot(a.1 - f.1), (0.0..=1.0).contains(&t))
}

/// Every check on one map; returns the failures (empty when all pass).
fn check_map(name: &str, svg: &str) -> Vec<String> {
    let els = elements(svg);
    let lines = lines(&els);
    let mut fail = Vec::new();

    // 1. Every drawn contour segment has a label of its level: each label belongs to the
    //    nearest contour segment of its level, within 10 px of it.
    let contour_labels = labels(&els, "contour-label");
    let contours: Vec<&Line> = lines.iter().filter(|l| l.kind == "contour").collect();
    let mut labelled = vec![false; contours.len()];
    for t in &contour_labels {
        let level = t.get("data-level");
        if decoded(&t.text) != format!("{} N·m", level.unwrap_or("?")) {
            fail.push(format!(
                "{name}: contour label {:?} does not say its level",
                t.text
            ));
        }
        let a = (t.value("x"), t.value("y"));
        let nearest = contours
            .iter()
            .enumerate()
            .filter(|(_, c)| c.el.get("data-level") == level)
            .map(|(i, c)| (i, to_segment(a, c.p, c.q)))
            .filter(|(_, (_, inside))| *inside)
            .min_by(|x, y| x.1.0.total_cmp(&y.1.0));
        if let Some((i, (d, _))) = nearest
            && d < 10.0
        {
            labelled[i] = true;
        }
    }
    for (c, _) in contours.iter().zip(&labelled).filter(|(_, l)| !**l) {
        fail.push(format!(
            "{name}: the {} N·m contour from ({:.0}, {:.0}) to ({:.0}, {:.0}) has no label",
            c.el.get("data-level").unwrap_or("?"),
            c.p.0,
            c.p.1,
            c.q.0,
            c.q.1
        ));
    }
    for t in &contour_labels {
        let level = t.get("data-level").unwrap_or("?");
        if !lines
            .iter()
            .any(|l| l.kind == "contour" && l.el.get("data-level") == Some(level))
        {
            fail.push(format!("{name}: label {:?} names no drawn contour", t.text));
        }
    }

    // 2. No point label's text box crosses a drawn line (its own leader aside), and every
    //    label has a halo.
    let point_labels = labels(&els, "point-label");
    for t in &point_labels {
        let b = label_box(t);
        let owner = t.get("data-for");
        let crossing: Vec<&str> = lines
            .iter()
            .filter(|l| !(l.kind == "leader" && l.el.get("data-for") == owner))
            .filter(|l| Obb::segment(l.p, l.q, l.half).hits(&b))
            .map(|l| l.kind.as_str())
            .collect();
        if !crossing.is_empty() {
            fail.push(format!(
                "{name}: point label {:?} at ({:.0}, {:.0}) is crossed by {} line(s): {}",
                decoded(&t.text),
                b.c.0,
                b.c.1,
                crossing.len(),
                crossing.join(", ")
            ));
        }
    }
    for t in contour_labels.iter().chain(&point_labels) {
        let halo = t
            .get("stroke")
            .is_some_and(|s| s.eq_ignore_ascii_case("#FFFFFF") || s.eq_ignore_ascii_case("white"))
            && t.get("paint-order") == Some("stroke");
        if !halo {
            fail.push(format!("{name}: label {:?} has no white halo", t.text));
        }
    }
    // Labels do not cover one another.
    let all: Vec<(&Element, Obb)> = contour_labels
        .iter()
        .chain(&point_labels)
        .map(|t| (*t, label_box(t)))
        .collect();
    for (i, (a, ba)) in all.iter().enumerate() {
        for (b, bb) in &all[i + 1..] {
            if ba.hits(bb) {
                fail.push(format!(
                    "{name}: labels {:?} and {:?} overlap",
                    decoded(&a.text),
                    decoded(&b.text)
                ));
            }
        }
    }
    // Every Table 3 point and the max-margin star have a label.
    for e in els.iter().filter(|e| e.has_class("point")) {
        let case = e.get("data-for").unwrap_or("?");
        if !point_labels.iter().any(|t| t.get("data-for") == Some(case)) {
            fail.push(format!("{name}: point ({case}) has no label"));
        }
    }
    if els.iter().any(|e| e.has_class("max-margin"))
        && !point_labels
            .iter()
            .any(|t| t.get("data-for") == Some("max-margin"))
    {
        fail.push(format!("{name}: the max-margin star has no label"));
    }

    // 3. The legend lists what is drawn, and only that.
    let entries: Vec<&Element> = els
        .iter()
        .filter(|e| e.tag == "g" && e.has_class("legend-entry"))
        .collect();
    if entries.is_empty() {
        fail.push(format!("{name}: no legend entries marked"));
    }
    let listed: BTreeSet<&str> = entries
        .iter()
        .filter_map(|e| e.get("data-mark"))
        .filter(|m| *m != "band" && *m != "note")
        .collect();
    let mut shown: BTreeSet<&str> = BTreeSet::new();
    for e in &els {
        for (class, mark) in [
            ("feasible", "feasible"),
            ("compared", "compared"),
            ("contour", "contour"),
            ("zero-line", "zero-line"),
            ("paper-limit", "paper-limit"),
            ("box", "box"),
            ("point", "point"),
            ("max-margin", "max-margin"),
        ] {
            if e.has_class(class) && e.tag != "text" && e.tag != "g" {
                shown.insert(mark);
            }
        }
    }
    if listed != shown {
        fail.push(format!(
            "{name}: legend lists {listed:?}, the plot draws {shown:?}"
        ));
    }
    let drawn_levels: BTreeSet<&str> = lines
        .iter()
        .filter(|l| l.kind == "contour")
        .filter_map(|l| l.el.get("data-level"))
        .collect();
    let legend_levels: BTreeSet<&str> = entries
        .iter()
        .filter(|e| e.get("data-mark") == Some("contour"))
        .filter_map(|e| e.get("data-levels"))
        .flat_map(|s| s.split_whitespace())
        .collect();
    if drawn_levels != legend_levels {
        fail.push(format!(
            "{name}: legend's contour levels {legend_levels:?}, drawn {drawn_levels:?}"
        ));
    }
    for e in entries
        .iter()
        .filter(|e| e.get("data-mark") == Some("band"))
    {
        let cond = e.get("data-condition");
        if !lines
            .iter()
            .any(|l| l.kind == "band" && l.el.get("data-condition") == cond)
        {
            fail.push(format!("{name}: legend lists band {cond:?}, none drawn"));
        }
    }
    fail
}

/// The report's region maps of `p`, built as the report builds them without the rest of the
/// report (its scenarios, tuning and sea runs): `region_map.svg` (src/report/statics.rs) and,
/// when the elevators use a foil table, the foil section's `foil_region_map.svg`
/// (src/report/foil.rs). tests/report checks the committed reports' figures byte for byte.
fn report_figures(p: &Problem) -> Vec<(String, String)> {
    let placed = place(p, None).expect("place runs");
    let mut doc = Document::default();
    let map = region_map(p, &placed).expect("region map draws");
    doc.figure("region_map.svg", map, String::new());
    foil_section(&mut doc, p, &placed).expect("foil section draws");
    doc.figures()
        .into_iter()
        .filter(|(f, _)| f.contains("region_map"))
        .map(|(f, s)| (f.to_string(), s.to_string()))
        .collect()
}

fn naca0018() -> (Problem, String) {
    let path =
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("problems/kim2020-naca0018.toml");
    problem::load_with_text(&path).expect("naca0018 problem loads")
}

/// kim2020 with its Table 3 points moved (one onto the zero-elevator line, one onto a contour)
/// and a wider CG range.
fn edited() -> (Problem, String) {
    let text = KIM2020_TOML
        .replace(
            "cg_x_range_m = [-0.08, 0.08]",
            "cg_x_range_m = [-0.12, 0.12]",
        )
        .replace(
            "point_x_m = -0.04\ncg_x_m = -0.03",
            "point_x_m = -0.0475\ncg_x_m = -0.03",
        )
        .replace(
            "point_x_m = -0.07\ncg_x_m = 0.04",
            "point_x_m = 0.0\ncg_x_m = 0.1",
        );
    assert_ne!(text, KIM2020_TOML, "the edit applies");
    let p = problem::parse(&text, "edited.toml").expect("edited problem parses");
    (p, text)
}

fn assert_all(figs: &[(String, String)], what: &str) {
    assert!(!figs.is_empty(), "{what}: no region map");
    let fails: Vec<String> = figs
        .iter()
        .flat_map(|(f, s)| check_map(&format!("{what} {f}"), s))
        .collect();
    assert!(
        fails.is_empty(),
        "{} failures:\n{}",
        fails.len(),
        fails.join("\n")
    );
}

#[test]
fn kim2020_region_map_labels_every_contour_and_keeps_point_labels_off_lines() {
    let p = problem::kim2020();
    let figs = report_figures(&p);
    assert_all(&figs, "kim2020");
    let svg = &figs[0].1;
    // kim2020 is feasible: shaded region and contours, all three levels.
    assert!(svg.contains("class=\"feasible\""));
    for level in ["50", "100", "150"] {
        assert!(
            svg.contains(&format!("class=\"contour\" data-level=\"{level}\"")),
            "{level} N·m contour drawn"
        );
    }
}

#[test]
fn naca0018_maps_list_only_what_they_draw() {
    let (p, _) = naca0018();
    let figs = report_figures(&p);
    assert_eq!(figs.len(), 2, "region_map.svg and foil_region_map.svg");
    assert_all(&figs, "naca0018");
    for (f, svg) in &figs {
        // Infeasible with the table: no envelope region, no contours, and no legend entry.
        assert!(!svg.contains("class=\"feasible\""), "{f} shades nothing");
        assert!(
            !svg.contains("data-mark=\"feasible\""),
            "{f} lists no region"
        );
        assert!(
            !svg.contains("data-mark=\"contour\""),
            "{f} lists no contour"
        );
    }
    let foil = &figs
        .iter()
        .find(|(f, _)| f == "foil_region_map.svg")
        .unwrap()
        .1;
    assert!(foil.contains("class=\"compared\""));
    assert!(foil.contains("data-mark=\"compared\""));
}

#[test]
fn edited_problem_map_keeps_its_labels_clear() {
    let (p, _) = edited();
    assert_all(&report_figures(&p), "edited");
}

#[test]
fn same_input_same_bytes() {
    let naca = naca0018().0;
    for (p, dir) in [(problem::kim2020(), "kim2020"), (naca, "kim2020-naca0018")] {
        let figs = report_figures(&p);
        assert_eq!(figs, report_figures(&p), "{dir}");
        // And they are the report's own: the committed report's files (which tests/report
        // regenerates and compares byte for byte).
        for (f, svg) in &figs {
            let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
                .join("results")
                .join(dir)
                .join("figures")
                .join(f);
            let committed = std::fs::read_to_string(&path).unwrap();
            assert!(
                *svg == committed,
                "{dir}/{f} differs from {}",
                path.display()
            );
        }
    }
}
