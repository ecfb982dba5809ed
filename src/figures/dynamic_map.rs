//! The dynamic map in the (r_cx, x_g) plane: every grid point of a [`DesignMap`] as a filled
//! cell over the region map's axes and view ([`super::region`]).
//!
//! plotters draws the title, the grid and the axes; the cells, lines, markers, labels and the
//! legend are plain SVG elements on top, so that each says what it is. The markers, stable for
//! tests:
//!
//! - `<rect class="cell" data-status="STATUS">`, one per grid point, STATUS one of `ok`,
//!   `unsettled`, `infeasible`, `unholdable`, `failed`; an ok cell also has `data-value` (the
//!   worst settling time in s, or pitch RMS in deg, four decimals) and its colour on the
//!   scale;
//! - `<line class="KIND">`, KIND one of `contour` (with `data-level`, in the map's unit),
//!   `feasible-edge` (worst-case static margin = 0), `required-edge` (margin = the required
//!   margin), `leader` (with `data-for`);
//! - markers: `<polygon class="max-margin">` (star) and `<circle class="best">`, each with
//!   `data-value` when it has a value; their labels `<text class="label point-label"
//!   data-for="max-margin|best">`;
//! - the legend: `<g class="legend-entry" data-mark="KIND">`, KIND `scale` (the colour bar,
//!   with `data-lo` and `data-hi`), `contour` (with `data-levels`), `feasible-edge`,
//!   `required-edge`, one per non-ok status (with `data-count`), `max-margin`, `best`.
//!
//! Contour levels are round (1-2-5) values inside the range of the ok values, drawn by
//! marching squares over the ok cells ([`super::marching`]); the legend column is
//! [`super::dynamic_map_legend`].

use std::fmt::Write as _;

use plotters::prelude::*;

use super::FigureError;
use super::colour_scale::{ColourScale, clipped_range, round_levels};
use super::draw::hex;
use super::geometry::{PlaneBalance, Pt, contour_edges, level_polygon};
use super::labels::{self, Obb, Px, text_size};
use super::marching::grid_contours;
use super::region::{
    Marks, PLOT_WIDTH, POINT_LABEL_SIZE, POINT_PAD, PixelMap, STAR, STAR_R, Stroke, draw_frame, n,
    points_attr, star, widened_view,
};
use super::style::{HEIGHT, WIDTH};
use crate::design_map::{DesignMap, MapMetric, MapPoint, PointStatus, status_name};
use crate::problem::Problem;
use crate::statics::Balance;

const INFEASIBLE: RGBColor = RGBColor(224, 224, 224);
const UNSETTLED: RGBColor = RGBColor(214, 39, 40);
const UNHOLDABLE: RGBColor = RGBColor(255, 127, 14);
const FAILED: RGBColor = RGBColor(0, 0, 0);
pub(super) const CONTOUR: RGBColor = RGBColor(0, 0, 0);
pub(super) const EDGE: RGBColor = RGBColor(90, 90, 90);
/// The best point's circle radius, px.
pub(super) const BEST_R: f64 = 6.0;
/// Label owners (for the label placer): the two markers.
const MAX_OWNER: usize = 1_000_000;
const BEST_OWNER: usize = 1_000_001;

/// The fill of a non-ok status.
pub(super) fn status_colour(s: PointStatus) -> RGBColor {
    match s {
        PointStatus::Ok | PointStatus::Infeasible => INFEASIBLE,
        PointStatus::Unsettled => UNSETTLED,
        PointStatus::Unholdable => UNHOLDABLE,
        PointStatus::Failed => FAILED,
    }
}

/// What the map's value is, for titles, captions and the legend.
pub fn metric_phrase(m: MapMetric) -> &'static str {
    match m {
        MapMetric::Settling => "worst settling time",
        MapMetric::PitchRms => "worst pitch RMS",
    }
}

/// The colour scale of the map's ok values, clipped at their 90th percentile (`None` when no
/// point has one).
fn scale_of(map: &DesignMap) -> Option<ColourScale> {
    let vals: Vec<f64> = map.points.iter().filter_map(|q| q.value).collect();
    clipped_range(&vals).map(|(lo, hi)| ColourScale { lo, hi })
}

/// The map's contour levels, in its unit.
fn levels_of(map: &DesignMap) -> Vec<f64> {
    scale_of(map).map_or_else(Vec::new, |s| round_levels(s.lo, s.hi))
}

/// A level as written in attributes and the legend ("2", "0.5").
pub(super) fn level_text(l: f64) -> String {
    format!("{l}")
}

/// The dynamic map of `map` (drawn for `problem`), 800×500 px: cells coloured by value (a
/// linear yellow-to-purple scale clipped at the 90th percentile) or by status, contours of the value at round levels,
/// the static feasible region's edge and the required-margin edge (dashed), the max-margin
/// placement (star) and the best grid point (circle), each labelled with its value.
pub fn dynamic_map(problem: &Problem, map: &DesignMap) -> Result<String, FigureError> {
    let no_data = || FigureError::NoData {
        figure: "dynamic map".into(),
    };
    if map.points.len() != map.grid * map.grid || map.grid < 2 {
        return Err(no_data());
    }
    let mm = (map.max_margin.r_cx_m, map.max_margin.x_g_m);
    // The region map's axes: its default view, widened the same way.
    let view = widened_view(problem, mm, &super::RegionMapOptions::default().view);
    let title = format!(
        "{} [{}]: {}",
        capitalised(metric_phrase(map.metric)),
        map.unit,
        problem.name
    );
    let mut svg = String::new();
    let (lo, hi) = {
        let root = SVGBackend::with_string(&mut svg, (WIDTH, HEIGHT)).into_drawing_area();
        root.fill(&WHITE).map_err(FigureError::draw)?;
        let (left, _) = root.split_horizontally(PLOT_WIDTH);
        let corners = draw_frame(&left, &title, &view)?;
        root.present().map_err(FigureError::draw)?;
        corners
    };
    let px = PixelMap { view, lo, hi };
    let scale = scale_of(map);
    let levels = levels_of(map);
    let mut marks = Marks::default();
    draw_cells(&mut marks.svg, &px, map, scale);
    draw_lines(&mut marks, &px, problem, map, &levels);
    draw_markers(&mut marks, &px, map);
    super::dynamic_map_legend::draw_legend(&mut marks.svg, map, scale, &levels);
    let end = svg.rfind("</svg>").ok_or_else(no_data)?;
    svg.insert_str(end, &marks.svg);
    Ok(svg)
}

fn capitalised(s: &str) -> String {
    let mut c = s.chars();
    c.next()
        .map_or_else(String::new, |f| f.to_uppercase().chain(c).collect())
}

/// One rect per grid point, a grid spacing wide and high, centred on the point and clipped to
/// the plot.
fn draw_cells(svg: &mut String, px: &PixelMap, map: &DesignMap, scale: Option<ColourScale>) {
    let g = map.grid;
    let half = |v: &[f64]| 0.5 * (v[g - 1] - v[0]) / (g - 1) as f64;
    let (hr, hx) = (half(&map.r_cx_m), half(&map.x_g_m));
    let (fx0, fy0, fx1, fy1) = px.frame();
    for q in &map.points {
        let a = px.px((q.r_cx_m - hr, q.x_g_m + hx));
        let c = px.px((q.r_cx_m + hr, q.x_g_m - hx));
        let (x0, y0) = (a.0.max(fx0), a.1.max(fy0));
        let (x1, y1) = (c.0.min(fx1), c.1.min(fy1));
        let (fill, value) = match (q.value, scale) {
            (Some(v), Some(s)) => (s.colour(v), format!(" data-value=\"{v:.4}\"")),
            _ => (status_colour(q.status), String::new()),
        };
        let _ = writeln!(
            svg,
            "<rect class=\"cell\" data-status=\"{}\"{value} x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"{}\"/>",
            status_name(q.status),
            n(x0),
            n(y0),
            n((x1 - x0).max(0.0)),
            n((y1 - y0).max(0.0)),
            hex(fill)
        );
    }
}

/// The static edges (margin 0 and the required margin, dashed) and the value's contours.
fn draw_lines(
    marks: &mut Marks,
    px: &PixelMap,
    problem: &Problem,
    map: &DesignMap,
    levels: &[f64],
) {
    let base = problem.design();
    let planes: Vec<PlaneBalance> = Balance::of_envelope(problem)
        .iter()
        .map(|b| PlaneBalance::new(b, &base))
        .collect();
    let seg = |(p, q): (Pt, Pt)| (px.px(p), px.px(q));
    let edges = [
        ("feasible-edge", 0.0, (8, 5)),
        ("required-edge", problem.placement.required_margin, (3, 3)),
    ];
    for (class, margin, dash) in edges {
        let poly = level_polygon(&planes, margin, &px.view);
        let stroke = Stroke {
            dash: Some(dash),
            ..Stroke::solid(EDGE, 2.0)
        };
        for s in contour_edges(&poly, &px.view) {
            marks.line(class, "", seg(s), stroke, None);
        }
    }
    let values: Vec<Option<f64>> = map.points.iter().map(|q| q.value).collect();
    for &level in levels {
        let attrs = format!(" data-level=\"{}\"", level_text(level));
        for s in grid_contours(&map.r_cx_m, &map.x_g_m, &values, level) {
            marks.line("contour", &attrs, seg(s), Stroke::solid(CONTOUR, 1.5), None);
        }
    }
}

/// The label of a marked point: its short name and value ("best 1.801 s") or status.
fn point_text(name: &str, q: &MapPoint, unit: &str) -> String {
    match q.value {
        Some(v) => format!("{name} {v:.3} {unit}"),
        None => format!("{name} ({})", status_name(q.status)),
    }
}

/// The two marked points' shapes.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Marker {
    Star,
    Circle,
}

/// The SVG element of a marker centred on `c` with `attrs`: the max-margin star or the best
/// point's circle.
fn shape_svg(shape: Marker, attrs: &str, c: Px) -> String {
    if shape == Marker::Star {
        format!(
            "<polygon class=\"max-margin\"{attrs} points=\"{}\" fill=\"{}\" stroke=\"#FFFFFF\" stroke-width=\"1\"/>",
            points_attr(&star(c, STAR_R)),
            hex(STAR)
        )
    } else {
        format!(
            "<circle class=\"best\"{attrs} cx=\"{}\" cy=\"{}\" r=\"{BEST_R}\" fill=\"#FFFFFF\" stroke=\"#000000\" stroke-width=\"2\"/>",
            n(c.0),
            n(c.1)
        )
    }
}

/// The max-margin star and the best point's circle, then their labels.
fn draw_markers(marks: &mut Marks, px: &PixelMap, map: &DesignMap) {
    let value_attr = |q: &MapPoint| {
        q.value
            .map_or_else(String::new, |v| format!(" data-value=\"{v:.4}\""))
    };
    let mut labelled: Vec<(Px, f64, String, usize, &str)> = Vec::new();
    // One marker: its SVG element, its box as an obstacle for labels, and its label to place.
    let mut mark = |marks: &mut Marks, q: &MapPoint, shape: Marker, r: f64, owner, name, kind| {
        let c = px.px((q.r_cx_m, q.x_g_m));
        let _ = writeln!(marks.svg, "{}", shape_svg(shape, &value_attr(q), c));
        marks
            .obstacles
            .add_marker(Obb::rect(c, 2.0 * r, 2.0 * r), Some(owner));
        labelled.push((c, r, point_text(name, q, map.unit), owner, kind));
    };
    let mm = &map.max_margin;
    if px.shows((mm.r_cx_m, mm.x_g_m)) {
        mark(
            marks,
            mm,
            Marker::Star,
            STAR_R,
            MAX_OWNER,
            "max",
            "max-margin",
        );
    }
    if let Some(best) = &map.best {
        mark(
            marks,
            best,
            Marker::Circle,
            BEST_R,
            BEST_OWNER,
            "best",
            "best",
        );
    }
    let (x0, y0, x1, y1) = px.frame();
    let frame = (x0 + 1.0, y0 + 1.0, x1 - 1.0, y1 - 1.0);
    for (c, r, text, owner, data_for) in labelled {
        let wh = text_size(&text, POINT_LABEL_SIZE);
        let l = labels::place_point_label(c, r, wh, POINT_PAD, frame, &marks.obstacles, owner);
        let attrs = format!(" data-for=\"{data_for}\"");
        if let Some(seg) = l.leader {
            marks.line(
                "leader",
                &attrs,
                seg,
                Stroke::solid(BLACK, 1.0),
                Some(owner),
            );
        }
        marks.obstacles.add_label(l.boxed);
        let fill = if owner == MAX_OWNER { STAR } else { BLACK };
        marks.label(
            "point-label",
            &attrs,
            l.boxed.c,
            0.0,
            POINT_LABEL_SIZE,
            fill,
            &text,
        );
    }
}

/// Caption for [`dynamic_map`]: what the cells, colours, lines and markers are, with the map's
/// gains, counts and the two marked points' values.
pub fn dynamic_map_caption(map: &DesignMap) -> String {
    let g = map.grid;
    let c = &map.counts;
    let (r, x) = (&map.r_cx_m, &map.x_g_m);
    let what = match map.metric {
        MapMetric::Settling => format!(
            "its worst settling time after the disturbance step over the {} scenarios of \
             `[tuning]` (conditions × disturbances × actuators, each from trim)",
            map.scenarios.len()
        ),
        MapMetric::PitchRms => format!(
            "its worst spectral pitch RMS over the {} scenarios of `[tuning]`'s sea set",
            map.scenarios.len()
        ),
    };
    let marked = |name: &str, q: &MapPoint| {
        format!(
            "{name} at r_cx = {:.4} m, x_g = {:.4} m: {}",
            q.r_cx_m,
            q.x_g_m,
            q.value.map_or_else(
                || status_name(q.status).to_string(),
                |v| format!("{v:.3} {}", map.unit)
            )
        )
    };
    let best = map.best.as_ref().map_or_else(
        || "no grid point has a value".into(),
        |b| marked("circle: the best grid point", b),
    );
    let levels: Vec<String> = levels_of(map).iter().map(|&l| level_text(l)).collect();
    let contours = if levels.is_empty() {
        String::new()
    } else {
        format!(
            "; thin black lines: contours at {} {}",
            levels.join(", "),
            map.unit
        )
    };
    format!(
        "Dynamic map of {}: each cell is one point of a {g} × {g} grid over the placement box \
         (r_cx {:.3} to {:.3} m, x_g {:.3} to {:.3} m), coloured by {what} with the {} gains \
         (K_p, K_d, K_i) = ({:.3}, {:.3}, {:.3}); yellow is the smallest value (the best), purple the largest, on a \
         linear scale from the smallest value to the 90th percentile, anything larger purple \
         ({} ok points). Grey: statically infeasible, not simulated ({}); \
         red: a scenario did not settle ({}); orange: a trim or step beyond the elevators ({}); \
         black: a failed run ({}){contours}; dashed grey: the static feasible region's edge \
         (worst-case margin 0) and, finer, the required margin. {}; {}. {} runs. Look at how \
         the value changes across the feasible strip and how close the fast cells come to its \
         edges.",
        map.problem,
        r[0],
        r[g - 1],
        x[0],
        x[g - 1],
        map.gains_source,
        map.gains[0],
        map.gains[1],
        map.gains[2],
        c.ok,
        c.infeasible,
        c.unsettled,
        c.unholdable,
        c.failed,
        marked("Star: the max-margin placement", &map.max_margin),
        best,
        map.runs
    )
}
