//! Report figures a reader can trust at a glance (issue 14), checked from the SVG geometry of
//! every figure the report writes: no legend box covers any drawn series (segments, not just
//! vertices) or marker, smooth series are drawn at sub-pixel precision (no staircases), the
//! ±δ_max limit lines share one neutral style, and the same input gives the same bytes.

use crate::common;
use crate::fresh;
use common::svg::{Element, elements};
use std::path::Path;
use towfish_opt::figures::{Series, pitch_and_elevator, time_series};

#[derive(Debug, Clone, Copy)]
struct Rect {
    x0: f64,
    y0: f64,
    x1: f64,
    y1: f64,
}

impl Rect {
    fn inflate(self, d: f64) -> Rect {
        Rect {
            x0: self.x0 - d,
            y0: self.y0 - d,
            x1: self.x1 + d,
            y1: self.y1 + d,
        }
    }
    fn contains(&self, (x, y): (f64, f64)) -> bool {
        (self.x0..=self.x1).contains(&x) && (self.y0..=self.y1).contains(&y)
    }
}

/// Whether segment p–q meets rectangle r (Liang–Barsky clipping).
fn segment_meets_rect(p: (f64, f64), q: (f64, f64), r: &Rect) -> bool {
    let (dx, dy) = (q.0 - p.0, q.1 - p.1);
    let (mut t0, mut t1) = (0.0f64, 1.0f64);
    for (pk, qk) in [
        (-dx, p.0 - r.x0),
        (dx, r.x1 - p.0),
        (-dy, p.1 - r.y0),
        (dy, r.y1 - p.1),
    ] {
        if pk == 0.0 {
            if qk < 0.0 {
                return false;
            }
        } else {
            let t = qk / pk;
            if pk < 0.0 {
                t0 = t0.max(t);
            } else {
                t1 = t1.min(t);
            }
            if t0 > t1 {
                return false;
            }
        }
    }
    true
}

/// The points of a `points` attribute or of a path's `d` (M/L commands, absolute).
fn vertices(el: &Element) -> Vec<(f64, f64)> {
    let text = match el.tag.as_str() {
        "polyline" | "polygon" => el.get("points").unwrap_or(""),
        "path" => el.get("d").unwrap_or(""),
        _ => "",
    };
    let nums: Vec<f64> = text
        .split(|c: char| c.is_whitespace() || c == ',' || c.is_ascii_alphabetic())
        .filter(|s| !s.is_empty())
        .filter_map(|s| s.parse().ok())
        .collect();
    nums.chunks_exact(2).map(|c| (c[0], c[1])).collect()
}

fn bbox(points: &[(f64, f64)]) -> Option<Rect> {
    let first = *points.first()?;
    Some(points.iter().fold(
        Rect {
            x0: first.0,
            y0: first.1,
            x1: first.0,
            y1: first.1,
        },
        |r, &(x, y)| Rect {
            x0: r.x0.min(x),
            y0: r.y0.min(y),
            x1: r.x1.max(x),
            y1: r.y1.max(y),
        },
    ))
}

/// The legend boxes of a figure: rects classed `legend-box`, or plotters' legend border
/// (unfilled, stroked #A0A0A0).
fn legend_boxes(els: &[Element]) -> Vec<(usize, Rect)> {
    els.iter()
        .enumerate()
        .filter(|(_, e)| {
            e.tag == "rect"
                && (e.has_class("legend-box")
                    || (e.get("stroke") == Some("#A0A0A0") && e.get("fill") == Some("none")))
        })
        .filter_map(|(i, e)| {
            let (x, y, w, h) = (e.num("x")?, e.num("y")?, e.num("width")?, e.num("height")?);
            Some((
                i,
                Rect {
                    x0: x,
                    y0: y,
                    x1: x + w,
                    y1: y + h,
                },
            ))
        })
        .collect()
}

/// A drawn shape: its element's index, its vertices (one for a dot) and half its stroke width
/// (a dot's radius).
type Shape = (usize, Vec<(f64, f64)>, f64);

/// Every drawn series path and marker of a figure, with the element index and half its
/// stroke (or its radius): polylines, paths and circles, except the legend's own keys and the
/// axes' black one-pixel lines.
fn data_shapes(els: &[Element], boxes: &[(usize, Rect)]) -> Vec<Shape> {
    let mut out = Vec::new();
    for (i, e) in els.iter().enumerate() {
        if e.in_legend_group || e.has_class("legend-key") {
            continue;
        }
        let stroke = e.get("stroke").unwrap_or("none");
        let width = e.num("stroke-width").unwrap_or(1.0);
        let (pts, half) = match e.tag.as_str() {
            "polyline" | "path" => {
                if stroke == "none" || (stroke == "#000000" && width <= 1.0) {
                    continue;
                }
                (vertices(e), width / 2.0)
            }
            "circle" => {
                let (Some(cx), Some(cy), Some(r)) = (e.num("cx"), e.num("cy"), e.num("r")) else {
                    continue;
                };
                (vec![(cx, cy)], r)
            }
            _ => continue,
        };
        // plotters draws a legend's keys after its box, inside it.
        let is_key = bbox(&pts).is_some_and(|b| {
            boxes
                .iter()
                .any(|(bi, r)| *bi < i && r.contains((b.x0, b.y0)) && r.contains((b.x1, b.y1)))
        });
        if !is_key && !pts.is_empty() {
            out.push((i, pts, half));
        }
    }
    out
}

/// What a legend box hides in `svg`: one line per covered series or marker.
fn covered(svg: &str) -> Vec<String> {
    let els = elements(svg);
    let boxes = legend_boxes(&els);
    let mut hits = Vec::new();
    for (_, rect) in &boxes {
        for (i, pts, half) in data_shapes(&els, &boxes) {
            let r = rect.inflate(half);
            let e = &els[i];
            let what = format!(
                "{} stroke={} fill={}",
                e.tag,
                e.get("stroke").unwrap_or("-"),
                e.get("fill").unwrap_or("-")
            );
            let hit = if pts.len() == 1 {
                r.contains(pts[0])
            } else {
                pts.windows(2).any(|w| segment_meets_rect(w[0], w[1], &r))
            };
            if hit {
                hits.push(format!(
                    "legend box ({:.0},{:.0})–({:.0},{:.0}) covers {what}",
                    rect.x0, rect.y0, rect.x1, rect.y1
                ));
            }
        }
    }
    hits
}

/// The figures of the report in `report`, named `dir/file`, in file-name order.
fn figures_of(report: &Path, dir: &str) -> Vec<(String, String)> {
    let mut names: Vec<String> = std::fs::read_dir(report.join("figures"))
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    names.sort();
    names
        .into_iter()
        .map(|name| {
            let svg = std::fs::read_to_string(report.join("figures").join(&name)).unwrap();
            (format!("{dir}/{name}"), svg)
        })
        .collect()
}

/// Every figure of the reports of the built-in problem and problems/kim2020-naca0018.toml,
/// generated once for this binary (tests/report/fresh.rs) and shared with the staleness tests.
fn report_figures() -> Vec<(String, String)> {
    let mut out = figures_of(&fresh::kim2020().dir, "kim2020");
    out.extend(figures_of(
        &fresh::kim2020_naca0018().dir,
        "kim2020-naca0018",
    ));
    out
}

fn is_region_map(name: &str) -> bool {
    name.ends_with("region_map.svg") || name.ends_with("design_map.svg")
}

#[test]
fn no_legend_covers_any_series_or_marker_in_any_report_figure() {
    let figures = report_figures();
    assert!(figures.len() >= 20, "{} figures", figures.len());
    let mut failures = Vec::new();
    for (name, svg) in &figures {
        let els = elements(svg);
        let boxes = legend_boxes(&els);
        // Every line figure with more than one line has a legend box, so the check below is
        // not vacuous. The region map's and the dynamic map's legends are a column beside the
        // plot panel, without a box: there the check has nothing to test.
        let lines = !name.ends_with("tuning_convergence.svg") && !is_region_map(name);
        if lines && boxes.is_empty() {
            failures.push(format!("{name}: no legend box found"));
        }
        if lines && data_shapes(&els, &boxes).is_empty() {
            failures.push(format!("{name}: no series found"));
        }
        let hits = covered(svg);
        if !hits.is_empty() {
            failures.push(format!("{name}: {} covered, e.g. {}", hits.len(), hits[0]));
        }
    }
    assert!(
        failures.is_empty(),
        "legends covering data:\n{}",
        failures.join("\n")
    );
}

#[test]
fn the_geometry_check_sees_a_segment_crossing_a_box_between_vertices() {
    let r = Rect {
        x0: 10.0,
        y0: 10.0,
        x1: 20.0,
        y1: 20.0,
    };
    assert!(segment_meets_rect((0.0, 15.0), (30.0, 15.0), &r));
    assert!(!segment_meets_rect((0.0, 0.0), (30.0, 5.0), &r));
    assert!(segment_meets_rect((0.0, 30.0), (30.0, 0.0), &r));
    // A legend box drawn over a line through it is caught.
    let svg = r##"<svg><polyline fill="none" stroke="#0072B2" stroke-width="2" points="0,15 30,15"/><rect x="10" y="10" width="10" height="10" fill="none" stroke="#A0A0A0"/></svg>"##;
    assert_eq!(covered(svg).len(), 1);
}

/// The series polylines of a figure (the figures class them `series`).
fn series_points(svg: &str) -> Vec<Vec<(f64, f64)>> {
    elements(svg)
        .iter()
        .filter(|e| e.has_class("series") && !e.in_legend_group)
        .map(vertices)
        .collect()
}

#[test]
fn a_smooth_slow_decay_is_drawn_at_sub_pixel_precision_without_steps() {
    // A slow decay: 60 s falling by a few pixels per hundred columns.
    let pts: Vec<(f64, f64)> = (0..6001)
        .map(|i| {
            let t = i as f64 * 0.01;
            (t, 1.0 + 0.3 * (-t / 40.0).exp())
        })
        .collect();
    let s = [
        Series::solid("decay", pts.clone()),
        Series::solid("flat", vec![(0.0, 1.0), (60.0, 1.0)]),
    ];
    for svg in [
        time_series("decay", "θ [deg]", &s).unwrap(),
        pitch_and_elevator("decay", &s, &s).unwrap(),
    ] {
        let lines = series_points(&svg);
        assert!(!lines.is_empty(), "series polylines classed `series`");
        let decay = &lines[0];
        assert!(decay.len() > 100, "{} points", decay.len());
        let fractional = decay
            .iter()
            .filter(|(x, y)| x.fract() != 0.0 || y.fract() != 0.0)
            .count();
        assert!(
            fractional * 10 > decay.len() * 9,
            "{fractional} of {} vertices off the integer grid",
            decay.len()
        );
        // SVG y grows downwards: the decay's y never falls, and never stays put for more than a
        // pixel across (a staircase holds each whole pixel row for many columns).
        assert!(
            decay
                .windows(2)
                .all(|w| w[1].1 >= w[0].1 && w[1].0 > w[0].0),
            "monotone"
        );
        let mut run_start = decay[0];
        for &p in &decay[1..] {
            if p.1 != run_start.1 {
                run_start = p;
            }
            assert!(
                p.0 - run_start.0 < 1.0,
                "flat from x = {} to {}: a step",
                run_start.0,
                p.0
            );
        }
    }
}

#[test]
fn limit_lines_share_one_neutral_style_and_one_legend_entry() {
    let figures = report_figures();
    let mut styles = Vec::new();
    let mut data_strokes = Vec::new();
    for (name, svg) in &figures {
        let els = elements(svg);
        for e in &els {
            if e.in_legend_group {
                continue;
            }
            if e.has_class("limit") {
                styles.push((
                    e.get("stroke").unwrap_or("").to_string(),
                    e.get("stroke-width").unwrap_or("").to_string(),
                    e.get("stroke-dasharray").unwrap_or("").to_string(),
                ));
            } else if e.has_class("series") {
                data_strokes.push(e.get("stroke").unwrap_or("").to_string());
            }
        }
        if name.contains("scenarios_") || name.ends_with("tuning_response.svg") {
            assert_eq!(
                els.iter()
                    .filter(|e| e.has_class("limit") && !e.in_legend_group)
                    .count(),
                2,
                "{name}: +δ_max and −δ_max lines"
            );
            assert_eq!(
                svg.matches("±δ_max").count(),
                1,
                "{name}: one ±δ_max legend entry"
            );
            assert!(!svg.contains("+δ_max") && !svg.contains("−δ_max"), "{name}");
        }
    }
    assert!(!styles.is_empty());
    assert!(styles.iter().all(|s| *s == styles[0]), "{styles:?}");
    assert!(!styles[0].2.is_empty(), "limits dashed");
    assert!(
        !data_strokes.contains(&styles[0].0),
        "limit colour {} is also a series colour",
        styles[0].0
    );
}

/// The committed report's figures, named like `report_figures`'.
fn committed_figures() -> Vec<(String, String)> {
    let results = Path::new(env!("CARGO_MANIFEST_DIR")).join("results");
    let mut out = figures_of(&results.join("kim2020"), "kim2020");
    out.extend(figures_of(
        &results.join("kim2020-naca0018"),
        "kim2020-naca0018",
    ));
    out
}

#[test]
fn report_figures_are_deterministic() {
    // Two generations of the same input, the committed one and today's (two processes, any
    // machine and thread count), give the same bytes.
    let (now, then) = (report_figures(), committed_figures());
    assert!(now.len() >= 20, "{} figures", now.len());
    assert!(
        now == then,
        "today's figures differ from the committed ones"
    );
}
