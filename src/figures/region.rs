//! The feasible-region map in the (r_cx, x_g) plane, after Kim et al. 2020, Fig. 5.
//!
//! plotters draws the title, the grid and the axes; every mark of the map (the shaded region,
//! band edges, contours, lines, markers, labels) and the legend are written as plain SVG
//! elements on top, so that each says what it is. The markers, stable for tests:
//!
//! - `<polygon class="feasible">`: the region where every condition is held;
//! - `<line class="KIND">`, KIND one of `band` (with `data-condition`), `compared`, `box`,
//!   `contour` (with `data-level`, N·m), `zero-line`, `leader` (with `data-for`);
//! - markers: `<polygon class="paper-limit">` (paper limits), `<polygon class="max-margin">` (star),
//!   `<circle class="point" data-for="CASE">`;
//! - labels: `<text class="label contour-label" data-level>` centred on its contour and turned
//!   with it (`transform="rotate(..)"`), `<text class="label point-label" data-for>` beside a
//!   marker (`data-for` is a case letter, `max-margin` or `paper-limit`); every label is centred on its
//!   (x, y) and has a white halo (`stroke` under the fill, `paint-order="stroke"`);
//! - the legend: `<g class="legend-entry" data-mark="KIND">` per entry, KIND as above (a band
//!   entry also has `data-condition`, the contour entry `data-levels`), `note` for a condition
//!   whose band edges all lie out of view.
//!
//! Labels are placed by [`super::labels`]: each drawn contour segment gets its margin
//! ("100 N·m") at a spot along it staggered from its neighbours', each point label the first
//! spot around its marker whose text box crosses no drawn line, marker or other label.

use std::fmt::Write as _;

use plotters::prelude::*;

use super::FigureError;
use super::draw::hex;
use super::geometry::{PlaneBalance, Pt, View, contour_edges, level_polygon};
use super::labels::{self, Obb, Obstacles, Px, text_size};
use super::style::{DESC_SIZE, FONT, HEIGHT, TICK_SIZE, TITLE_SIZE, WIDTH, colour, tick_label};
use crate::analysis::PlaceReport;
use crate::problem::Problem;
use crate::statics::Balance;

/// Width of the plot panel; the rest of the figure holds the legend, px.
pub(super) const PLOT_WIDTH: u32 = 575;
const FEASIBLE: RGBColor = RGBColor(120, 200, 120);
const CONTOUR: RGBColor = RGBColor(0, 100, 0);
/// The compared region's boundary: neutral grey, dashed unlike the black zero-elevator line.
const COMPARED: RGBColor = RGBColor(110, 110, 110);
const COMPARED_DASH: (u32, u32) = (3, 4);

/// What the region map shows and over which part of the plane.
#[derive(Debug, Clone, PartialEq)]
pub struct RegionMapOptions {
    /// The smallest view, m; widened to hold the placement box (padded by 10 %), the named
    /// points and the max-margin point.
    pub view: View,
    /// Worst-case-margin contour levels, N·m; levels above the best margin in view are skipped.
    pub levels: Vec<f64>,
    /// A second set of balances (the same envelope under other elevators) whose zero-margin
    /// boundary is overlaid, dashed grey.
    pub compare: Option<RegionComparison>,
}

/// Another set of balances whose feasible region's edge the map overlays.
#[derive(Debug, Clone, PartialEq)]
pub struct RegionComparison {
    /// Legend entry, e.g. "all held, paper's linear foil".
    pub label: String,
    /// One per condition, at the same design as the map's problem.
    pub balances: Vec<Balance>,
}

impl Default for RegionMapOptions {
    /// r_cx −0.3..0.3 m and x_g −0.15..0.15 m (the paper's limits, ±0.264 m and −0.118..0.102
    /// m, fit), contours at 50, 100 and 150 N·m.
    fn default() -> Self {
        Self {
            view: View {
                r_cx: (-0.3, 0.3),
                x_g: (-0.15, 0.15),
            },
            levels: vec![50.0, 100.0, 150.0],
            compare: None,
        }
    }
}

/// The condition whose paper limits and zero-elevator line are drawn: the one named
/// "nominal", else the first of the envelope.
pub fn nominal_index(report: &PlaceReport) -> usize {
    report
        .conditions
        .iter()
        .position(|c| c.name == "nominal")
        .unwrap_or(0)
}

/// [`region_map_with`] with the default options.
pub fn region_map(problem: &Problem, report: &PlaceReport) -> Result<String, FigureError> {
    region_map_with(problem, report, &RegionMapOptions::default())
}

/// Feasible placements in the (r_cx, x_g) plane, 800×500 px, at the problem's h_c and z_g.
/// Shows each operating condition's band edges |M_trim + M_d| = M_e,max (thin, one colour per
/// condition), the envelope-feasible region where every condition can be held (shaded), contours
/// of the worst-case margin over the envelope, the nominal condition's zero-elevator line
/// (dashed) and the paper's limits (Kim et al. 2020, Eq. 7–9, hollow diamonds), the placement box, the named
/// points with their case letters and the max-margin placement (star). The reader should look
/// at how narrow the shaded strip is, which conditions bound it, and how far each named point
/// sits from its edges.
pub fn region_map_with(
    problem: &Problem,
    report: &PlaceReport,
    opts: &RegionMapOptions,
) -> Result<String, FigureError> {
    let base = problem.design();
    let planes: Vec<PlaneBalance> = Balance::of_envelope(problem)
        .iter()
        .map(|b| PlaneBalance::new(b, &base))
        .collect();
    if planes.is_empty() {
        return Err(FigureError::NoData {
            figure: "region map".into(),
        });
    }
    let view = widened_view(problem, max_margin_pt(report), &opts.view);
    let compare = opts.compare.as_ref().map(|c| {
        let planes: Vec<PlaneBalance> = c
            .balances
            .iter()
            .map(|b| PlaneBalance::new(b, &base))
            .collect();
        (c.label.as_str(), planes)
    });
    let mut svg = String::new();
    let (lo, hi) = {
        let root = SVGBackend::with_string(&mut svg, (WIDTH, HEIGHT)).into_drawing_area();
        root.fill(&WHITE).map_err(FigureError::draw)?;
        let (left, _) = root.split_horizontally(PLOT_WIDTH);
        let corners = draw_frame(
            &left,
            &format!("Feasible placements: {}", problem.name),
            &view,
        )?;
        root.present().map_err(FigureError::draw)?;
        corners
    };
    let map = PixelMap { view, lo, hi };
    let compared = compare.as_ref().map(|(_, planes)| planes.as_slice());
    let mut marks = Marks::default();
    let drawn = draw_plot(
        &mut marks,
        &map,
        problem,
        report,
        &planes,
        compared,
        &opts.levels,
    );
    let label = compare.as_ref().map_or("", |(l, _)| l);
    draw_legend(
        &mut marks.svg,
        &planes,
        nominal_index(report),
        &drawn,
        label,
    );
    let end = svg.rfind("</svg>").ok_or_else(|| FigureError::NoData {
        figure: "region map".into(),
    })?;
    svg.insert_str(end, &marks.svg);
    Ok(svg)
}
/// Whether no placement in the map's (default) view holds every condition of `problem`.
pub fn region_is_empty(problem: &Problem, report: &PlaceReport) -> bool {
    let base = problem.design();
    let planes: Vec<PlaneBalance> = Balance::of_envelope(problem)
        .iter()
        .map(|b| PlaneBalance::new(b, &base))
        .collect();
    let view = widened_view(
        problem,
        max_margin_pt(report),
        &RegionMapOptions::default().view,
    );
    level_polygon(&planes, 0.0, &view).is_empty()
}

/// Caption for [`region_map`].
pub fn region_map_caption(problem: &Problem, report: &PlaceReport) -> String {
    let mm = &report.max_margin;
    let n = report.conditions.len();
    let (lead, region, look) = if region_is_empty(problem, report) {
        (
            "Towing-point",
            format!("nothing is shaded: no placement in view holds all {n} conditions at once"),
            "Look at which bands fail to overlap.",
        )
    } else {
        (
            "Feasible towing-point",
            format!(
                "shaded: where all {n} conditions can be held; dark green: worst-case margin \
                 contours, each line labelled with its level in N·m"
            ),
            "Look at the width of the shaded region and how far each named point sits from its \
             edges.",
        )
    };
    format!(
        "{lead} and CG positions for {} at h_c = {:.3} m, z_g = {:.3} m. Thin lines: each \
         condition's band edges |M_trim + M_d| = M_e,max; {region}; dashed: the nominal \
         zero-elevator line; diamonds: the paper's limits (Kim et al. 2020, Eq. 7–9); rectangle: the \
         placement box; star (\"max\"): the max-margin placement (r_cx = {:.4} m, x_g = {:.4} m, \
         worst-case margin {:.1} N·m); a thin black leader joins a label set away from its mark. \
         {look}",
        problem.name,
        problem.tow.h_c,
        problem.vehicle.z_g,
        mm.design.r_cx,
        mm.design.x_g,
        mm.worst_margin_nm
    )
}

/// The max-margin placement of `report`, (r_cx, x_g) m.
fn max_margin_pt(report: &PlaceReport) -> Pt {
    let d = report.max_margin.design;
    (d.r_cx, d.x_g)
}

/// The requested view grown to hold the padded placement box, the named points and the
/// max-margin placement `max_margin` (r_cx, x_g) m.
pub(super) fn widened_view(problem: &Problem, max_margin: Pt, v: &View) -> View {
    let b = &problem.placement;
    let (pr, px) = (0.1 * b.r_cx.width(), 0.1 * b.x_g.width());
    let mut r = (v.r_cx.0.min(b.r_cx.lo - pr), v.r_cx.1.max(b.r_cx.hi + pr));
    let mut x = (v.x_g.0.min(b.x_g.lo - px), v.x_g.1.max(b.x_g.hi + px));
    for (pr, px) in problem
        .points
        .iter()
        .map(|p| (p.r_cx, p.x_g))
        .chain([max_margin])
    {
        r = (r.0.min(pr), r.1.max(pr));
        x = (x.0.min(px), x.1.max(px));
    }
    View { r_cx: r, x_g: x }
}

/// Which of the map's marks a drawing holds (the legend lists only those).
#[derive(Debug, Clone, Default, PartialEq)]
struct Drawn {
    feasible: bool,
    /// Per condition, whether any of its band edges is in view.
    bands: Vec<bool>,
    /// The contour levels with at least one line in view, N·m.
    contour_levels: Vec<f64>,
    zero_line: bool,
    limits: bool,
    points: bool,
    max_margin: bool,
    compared: bool,
}

/// Data (r_cx, x_g) to pixels: `lo` is the pixel of the view's (r_cx lo, x_g lo) corner, `hi`
/// of its (r_cx hi, x_g hi) corner.
pub(super) struct PixelMap {
    pub(super) view: View,
    pub(super) lo: Px,
    pub(super) hi: Px,
}

impl PixelMap {
    pub(super) fn px(&self, p: Pt) -> Px {
        let ((r0, r1), (x0, x1)) = (self.view.r_cx, self.view.x_g);
        (
            self.lo.0 + (p.0 - r0) / (r1 - r0) * (self.hi.0 - self.lo.0),
            self.lo.1 + (p.1 - x0) / (x1 - x0) * (self.hi.1 - self.lo.1),
        )
    }

    /// Whether a data point lies in the view.
    pub(super) fn shows(&self, p: Pt) -> bool {
        let ((r0, r1), (x0, x1)) = (self.view.r_cx, self.view.x_g);
        p.0.is_finite() && p.1.is_finite() && p.0 >= r0 && p.0 <= r1 && p.1 >= x0 && p.1 <= x1
    }

    /// The plot area in pixels, (x0, y0, x1, y1), y0 the top.
    pub(super) fn frame(&self) -> (f64, f64, f64, f64) {
        (
            self.lo.0.min(self.hi.0),
            self.lo.1.min(self.hi.1),
            self.lo.0.max(self.hi.0),
            self.lo.1.max(self.hi.1),
        )
    }
}

/// Title, grid and axes (plotters); returns the pixels of the view's low and high corners.
pub(super) fn draw_frame(
    area: &DrawingArea<SVGBackend, plotters::coord::Shift>,
    title: &str,
    view: &View,
) -> Result<(Px, Px), FigureError> {
    let err = FigureError::draw;
    let mut chart = ChartBuilder::on(area)
        .caption(title, (FONT, TITLE_SIZE))
        .margin(10)
        .x_label_area_size(45)
        .y_label_area_size(65)
        .build_cartesian_2d(view.r_cx.0..view.r_cx.1, view.x_g.0..view.x_g.1)
        .map_err(err)?;
    let fmt = |v: &f64| tick_label(*v, 0.05);
    chart
        .configure_mesh()
        .x_labels(7)
        .y_labels(7)
        .label_style((FONT, TICK_SIZE))
        .axis_desc_style((FONT, DESC_SIZE))
        .light_line_style(RGBColor(240, 240, 240))
        .bold_line_style(RGBColor(220, 220, 220))
        .x_label_formatter(&fmt)
        .y_label_formatter(&fmt)
        .x_desc("r_cx [m] (towing point forward of CB)")
        .y_desc("x_g [m] (CG forward of CB)")
        .draw()
        .map_err(err)?;
    let px = |p: (f64, f64)| {
        let (x, y) = chart.backend_coord(&p);
        (x as f64, y as f64)
    };
    Ok((px((view.r_cx.0, view.x_g.0)), px((view.r_cx.1, view.x_g.1))))
}

/// Contour-label text size, px.
const CONTOUR_LABEL_SIZE: f64 = 10.0;
/// Point-label text size, px.
pub(super) const POINT_LABEL_SIZE: f64 = 11.5;
/// Paper-limit label text size, px.
const LIMIT_LABEL_SIZE: f64 = 10.0;
/// Legend text size, px.
pub(super) const LEGEND_SIZE: f64 = 10.5;
/// Clearance kept between a label's estimated text box and other marks, px.
pub(super) const POINT_PAD: f64 = 2.0;
const CONTOUR_PAD: f64 = 1.5;
/// Marker sizes, px: the point dot's radius, the diamond's half-diagonal, the star's radius.
const DOT_R: f64 = 4.0;
const DIAMOND_R: f64 = 5.0;
pub(super) const STAR_R: f64 = 9.0;
pub(super) const STAR: RGBColor = RGBColor(200, 0, 0);

/// The SVG written over plotters' frame, and the marks labels must keep clear of.
#[derive(Default)]
pub(super) struct Marks {
    pub(super) svg: String,
    pub(super) obstacles: Obstacles,
}

/// A line's look: colour, width, opacity, dash (dash, gap) px.
#[derive(Clone, Copy)]
pub(super) struct Stroke {
    pub(super) colour: RGBColor,
    pub(super) width: f64,
    pub(super) opacity: f64,
    pub(super) dash: Option<(u32, u32)>,
}

impl Stroke {
    pub(super) fn solid(colour: RGBColor, width: f64) -> Self {
        Self {
            colour,
            width,
            opacity: 1.0,
            dash: None,
        }
    }

    pub(super) fn attrs(&self) -> String {
        let mut s = format!(
            " stroke=\"{}\" stroke-width=\"{}\"",
            hex(self.colour),
            self.width
        );
        if self.opacity < 1.0 {
            let _ = write!(s, " stroke-opacity=\"{}\"", self.opacity);
        }
        if let Some((d, g)) = self.dash {
            let _ = write!(s, " stroke-dasharray=\"{d} {g}\"");
        }
        s
    }
}

impl Marks {
    /// A line mark of class `class` (extra attributes `attrs`), also an obstacle to labels.
    pub(super) fn line(
        &mut self,
        class: &str,
        attrs: &str,
        (p, q): (Px, Px),
        s: Stroke,
        owner: Option<usize>,
    ) {
        let _ = writeln!(
            self.svg,
            "<line class=\"{class}\"{attrs} x1=\"{}\" y1=\"{}\" x2=\"{}\" y2=\"{}\"{}/>",
            n(p.0),
            n(p.1),
            n(q.0),
            n(q.1),
            s.attrs()
        );
        self.obstacles
            .add_line(Obb::segment(p, q, 0.5 * s.width), owner);
    }

    /// A label: `text` centred at `c`, turned by `angle_deg`, with a white halo.
    #[allow(clippy::too_many_arguments)]
    pub(super) fn label(
        &mut self,
        class: &str,
        attrs: &str,
        c: Px,
        angle_deg: f64,
        size: f64,
        fill: RGBColor,
        text: &str,
    ) {
        let turn = if angle_deg != 0.0 {
            format!(
                " transform=\"rotate({} {} {})\"",
                n(angle_deg),
                n(c.0),
                n(c.1)
            )
        } else {
            String::new()
        };
        let _ = writeln!(
            self.svg,
            "<text class=\"label {class}\"{attrs} x=\"{}\" y=\"{}\" dy=\"0.35em\"{turn} \
             text-anchor=\"middle\" font-family=\"{FONT}\" font-size=\"{size}\" fill=\"{}\" \
             stroke=\"#FFFFFF\" stroke-width=\"3\" stroke-linejoin=\"round\" \
             paint-order=\"stroke\">{}</text>",
            n(c.0),
            n(c.1),
            hex(fill),
            esc(text)
        );
    }
}

/// A pixel coordinate with one decimal (no "-0.0").
pub(super) fn n(v: f64) -> String {
    let s = format!("{v:.1}");
    if s == "-0.0" { "0.0".into() } else { s }
}

/// Text escaped for SVG content and attribute values.
pub(super) fn esc(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

pub(super) fn points_attr(pts: &[Px]) -> String {
    pts.iter()
        .map(|p| format!("{},{}", n(p.0), n(p.1)))
        .collect::<Vec<_>>()
        .join(" ")
}

/// A contour level as its label says it: "100 N·m".
fn level_text(level: f64) -> String {
    format!("{level:.0} N·m")
}

/// Owner ids of labels (an owner's own marks do not count against its label).
const POINT_OWNER: usize = 1_000_000;

fn draw_plot(
    marks: &mut Marks,
    map: &PixelMap,
    problem: &Problem,
    report: &PlaceReport,
    planes: &[PlaneBalance],
    compared: Option<&[PlaneBalance]>,
    levels: &[f64],
) -> Drawn {
    let view = &map.view;
    let seg = |(p, q): (Pt, Pt)| (map.px(p), map.px(q));
    let mut drawn = Drawn {
        bands: vec![false; planes.len()],
        ..Drawn::default()
    };

    let feasible = level_polygon(planes, 0.0, view);
    if !feasible.is_empty() {
        drawn.feasible = true;
        let pts: Vec<Px> = feasible.iter().map(|&p| map.px(p)).collect();
        let _ = writeln!(
            marks.svg,
            "<polygon class=\"feasible\" points=\"{}\" fill=\"{}\" fill-opacity=\"0.35\" stroke=\"none\"/>",
            points_attr(&pts),
            hex(FEASIBLE)
        );
    }
    let nominal = nominal_index(report);
    for (i, b) in planes.iter().enumerate() {
        let width = if i == nominal { 2.0 } else { 1.0 };
        let stroke = Stroke {
            opacity: 0.9,
            ..Stroke::solid(colour(i), width)
        };
        let attrs = format!(" data-condition=\"{}\"", esc(&b.name));
        for m in [-b.capacity, b.capacity] {
            if let Some(s) = b.line_in_view(m, view) {
                drawn.bands[i] = true;
                marks.line("band", &attrs, seg(s), stroke, None);
            }
        }
    }
    if let Some(other) = compared {
        let poly = level_polygon(other, 0.0, view);
        let stroke = Stroke {
            dash: Some(COMPARED_DASH),
            ..Stroke::solid(COMPARED, 2.0)
        };
        for s in contour_edges(&poly, view) {
            drawn.compared = true;
            marks.line("compared", "", seg(s), stroke, None);
        }
    }
    let bx = &problem.placement;
    let corners = [
        (bx.r_cx.lo, bx.x_g.lo),
        (bx.r_cx.hi, bx.x_g.lo),
        (bx.r_cx.hi, bx.x_g.hi),
        (bx.r_cx.lo, bx.x_g.hi),
    ];
    for k in 0..4 {
        marks.line(
            "box",
            "",
            seg((corners[k], corners[(k + 1) % 4])),
            Stroke::solid(BLACK, 1.0),
            None,
        );
    }

    // Contours: every edge of every level's polygon that is not the frame.
    let best = report.max_margin.best_margin_nm;
    let mut contours: Vec<(f64, (Px, Px))> = Vec::new();
    for &level in levels.iter().filter(|&&l| l < best) {
        let poly = level_polygon(planes, level, view);
        let edges = contour_edges(&poly, view);
        if !edges.is_empty() {
            drawn.contour_levels.push(level);
        }
        contours.extend(edges.into_iter().map(|s| (level, seg(s))));
    }
    for (k, &(level, s)) in contours.iter().enumerate() {
        let attrs = format!(" data-level=\"{level:.0}\"");
        marks.line("contour", &attrs, s, Stroke::solid(CONTOUR, 2.0), Some(k));
    }

    let nom = &planes[nominal];
    if let Some(s) = nom.line_in_view(0.0, view) {
        drawn.zero_line = true;
        let stroke = Stroke {
            dash: Some((8, 5)),
            ..Stroke::solid(BLACK, 2.0)
        };
        marks.line("zero-line", "", seg(s), stroke, None);
    }

    // Markers, then their labels: (centre, radius, label, text size, owner, data-for).
    let mut labelled: Vec<(Px, f64, String, f64, usize, String)> = Vec::new();
    let mut markers = String::new();
    for (k, pt) in report.points.iter().enumerate() {
        let p = (pt.r_cx_m, pt.x_g_m);
        if !map.shows(p) {
            continue;
        }
        drawn.points = true;
        let c = map.px(p);
        let owner = POINT_OWNER + k;
        let _ = writeln!(
            markers,
            "<circle class=\"point\" data-for=\"{}\" cx=\"{}\" cy=\"{}\" r=\"{DOT_R}\" fill=\"#000000\"/>",
            esc(pt.case),
            n(c.0),
            n(c.1)
        );
        marks
            .obstacles
            .add_marker(Obb::rect(c, 2.0 * DOT_R, 2.0 * DOT_R), Some(owner));
        let label = if pt.name == pt.case {
            format!("({})", pt.case)
        } else {
            format!("{} ({})", pt.name, pt.case)
        };
        labelled.push((
            c,
            DOT_R,
            label,
            POINT_LABEL_SIZE,
            owner,
            pt.case.to_string(),
        ));
    }
    let d = report.max_margin.design;
    if map.shows((d.r_cx, d.x_g)) {
        drawn.max_margin = true;
        let c = map.px((d.r_cx, d.x_g));
        let owner = POINT_OWNER + report.points.len();
        let _ = writeln!(
            markers,
            "<polygon class=\"max-margin\" points=\"{}\" fill=\"{}\"/>",
            points_attr(&star(c, STAR_R)),
            hex(STAR)
        );
        marks
            .obstacles
            .add_marker(Obb::rect(c, 2.0 * STAR_R, 2.0 * STAR_R), Some(owner));
        labelled.push((
            c,
            STAR_R,
            "max".into(),
            POINT_LABEL_SIZE,
            owner,
            "max-margin".into(),
        ));
    }
    let lim = &report.conditions[nominal];
    let limits = [
        (lim.rcx_at_cg_cb_m.hi, 0.0, lim.rcx_at_cg_cb_m.hi),
        (lim.rcx_at_cg_cb_m.lo, 0.0, lim.rcx_at_cg_cb_m.lo),
        (0.0, lim.xg_at_rcx_zero_m.hi, lim.xg_at_rcx_zero_m.hi),
        (0.0, lim.xg_at_rcx_zero_m.lo, lim.xg_at_rcx_zero_m.lo),
    ];
    for (k, (r, x, v)) in limits.into_iter().enumerate() {
        if !map.shows((r, x)) {
            continue;
        }
        drawn.limits = true;
        let c = map.px((r, x));
        let owner = POINT_OWNER + report.points.len() + 1 + k;
        let _ = writeln!(
            markers,
            "<polygon class=\"paper-limit\" points=\"{}\" fill=\"none\" stroke=\"#000000\" stroke-width=\"2\"/>",
            points_attr(&diamond(c, DIAMOND_R))
        );
        let half = DIAMOND_R * std::f64::consts::FRAC_1_SQRT_2 + 1.0;
        marks.obstacles.add_marker(
            Obb {
                c,
                u: (
                    std::f64::consts::FRAC_1_SQRT_2,
                    std::f64::consts::FRAC_1_SQRT_2,
                ),
                hw: half,
                hh: half,
            },
            Some(owner),
        );
        labelled.push((
            c,
            DIAMOND_R,
            format!("{v:.3}"),
            LIMIT_LABEL_SIZE,
            owner,
            format!("paper-limit-{k}"),
        ));
    }

    marks.svg.push_str(&markers);
    place_labels(marks, map, &contours, &labelled);
    drawn
}

/// A marker to label: centre, radius, text, text size, owner id, `data-for`.
type Labelled = (Px, f64, String, f64, usize, String);

/// Label the point markers first (each clear of every line, marker and earlier label when it
/// can be), then every contour segment (its margin along it, off other lines where it can be).
fn place_labels(
    marks: &mut Marks,
    map: &PixelMap,
    contours: &[(f64, (Px, Px))],
    labelled: &[Labelled],
) {
    let (x0, y0, x1, y1) = map.frame();
    let frame = (x0 + 1.0, y0 + 1.0, x1 - 1.0, y1 - 1.0);
    let mut texts = String::new();
    let mut leaders = String::new();
    for (c, r, text, size, owner, data_for) in labelled {
        let wh = text_size(text, *size);
        let l = labels::place_point_label(*c, *r, wh, POINT_PAD, frame, &marks.obstacles, *owner);
        if let Some((a, b)) = l.leader {
            let _ = writeln!(
                leaders,
                "<line class=\"leader\" data-for=\"{}\" x1=\"{}\" y1=\"{}\" x2=\"{}\" y2=\"{}\" stroke=\"#000000\" stroke-width=\"1\"/>",
                esc(data_for),
                n(a.0),
                n(a.1),
                n(b.0),
                n(b.1)
            );
            marks.obstacles.add_leader(Obb::segment(a, b, 0.5), *owner);
        }
        marks.obstacles.add_label(l.boxed);
        let fill = if data_for == "max-margin" {
            STAR
        } else {
            BLACK
        };
        let attrs = format!(" data-for=\"{}\"", esc(data_for));
        let mut one = Marks::default();
        one.label("point-label", &attrs, l.boxed.c, 0.0, *size, fill, text);
        texts.push_str(&one.svg);
    }
    // Contour labels: segments left to right, each preferring a spot along it staggered from its
    // neighbours' (golden-ratio steps over 20–80 % of its length).
    let mut order: Vec<usize> = (0..contours.len()).collect();
    let mid = |k: usize| {
        let (p, q) = contours[k].1;
        (0.5 * (p.0 + q.0), 0.5 * (p.1 + q.1))
    };
    order.sort_by(|&a, &b| {
        let (ma, mb) = (mid(a), mid(b));
        ma.partial_cmp(&mb).unwrap_or(std::cmp::Ordering::Equal)
    });
    let mut contour_texts = String::new();
    for (rank, &k) in order.iter().enumerate() {
        let (level, s) = contours[k];
        let text = level_text(level);
        let wh = text_size(&text, CONTOUR_LABEL_SIZE);
        let prefer = 0.2 + 0.6 * (rank as f64 * 0.381_966).fract();
        let Some(l) =
            labels::place_line_label(s, wh, CONTOUR_PAD, prefer, frame, &marks.obstacles, k)
        else {
            continue;
        };
        marks.obstacles.add_label(l.boxed);
        let attrs = format!(" data-level=\"{level:.0}\"");
        let mut one = Marks::default();
        one.label(
            "contour-label",
            &attrs,
            l.boxed.c,
            l.angle_deg,
            CONTOUR_LABEL_SIZE,
            CONTOUR,
            &text,
        );
        contour_texts.push_str(&one.svg);
    }
    marks.svg.push_str(&leaders);
    marks.svg.push_str(&contour_texts);
    marks.svg.push_str(&texts);
}

/// The points of a hollow diamond of half-diagonal `r` px around `c`, closed.
fn diamond(c: Px, r: f64) -> Vec<Px> {
    vec![
        (c.0, c.1 - r),
        (c.0 + r, c.1),
        (c.0, c.1 + r),
        (c.0 - r, c.1),
        (c.0, c.1 - r),
    ]
}

/// The points of a five-pointed star of outer radius `r` px around `c`.
pub(super) fn star(c: Px, r: f64) -> Vec<Px> {
    (0..10)
        .map(|i| {
            let rad = if i % 2 == 0 { r } else { 0.45 * r };
            let a = std::f64::consts::PI * (i as f64 / 5.0 - 0.5);
            (c.0 + (rad * a.cos()).round(), c.1 + (rad * a.sin()).round())
        })
        .collect()
}

/// The legend column right of the plot: one entry per condition, then one per kind of mark
/// drawn (`compared_label` names the compared region's edge).
fn draw_legend(
    svg: &mut String,
    planes: &[PlaneBalance],
    nominal: usize,
    drawn: &Drawn,
    compared_label: &str,
) {
    let x0 = PLOT_WIDTH as f64;
    let (x, tx, dy) = (x0 + 8.0, x0 + 40.0, 19.0);
    let text = |svg: &mut String, y: f64, bold: bool, s: &str| {
        let weight = if bold { " font-weight=\"bold\"" } else { "" };
        let _ = writeln!(
            svg,
            "<text x=\"{}\" y=\"{}\" dy=\"0.35em\" text-anchor=\"start\" font-family=\"{FONT}\" \
             font-size=\"{LEGEND_SIZE}\" fill=\"#000000\"{weight}>{}</text>",
            n(if bold { x } else { tx }),
            n(y),
            esc(s)
        );
    };
    let sample = |svg: &mut String, y: f64, s: Stroke| {
        let _ = writeln!(
            svg,
            "<line x1=\"{}\" y1=\"{}\" x2=\"{}\" y2=\"{}\"{}/>",
            n(x),
            n(y),
            n(x + 26.0),
            n(y),
            s.attrs()
        );
    };
    // plotters drew dashed samples as one element per dash; kept for the same look.
    let dashed = |svg: &mut String, y: f64, colour: RGBColor, (dash, gap): (f64, f64)| {
        let mut start = x;
        while start < x + 26.0 {
            let _ = writeln!(
                svg,
                "<line x1=\"{}\" y1=\"{}\" x2=\"{}\" y2=\"{}\"{}/>",
                n(start),
                n(y),
                n(start + dash),
                n(y),
                Stroke::solid(colour, 2.0).attrs()
            );
            start += dash + gap;
        }
    };
    let mut y = 40.0;
    svg.push_str("<g class=\"legend\">\n");
    text(svg, y, true, "band edges, per condition");
    for (i, b) in planes.iter().enumerate() {
        y += dy;
        let name = esc(&b.name);
        if drawn.bands[i] {
            let w = if i == nominal { 3.0 } else { 2.0 };
            let _ = writeln!(
                svg,
                "<g class=\"legend-entry\" data-mark=\"band\" data-condition=\"{name}\">"
            );
            sample(svg, y, Stroke::solid(colour(i), w));
            text(svg, y, false, &b.name);
        } else {
            let _ = writeln!(
                svg,
                "<g class=\"legend-entry\" data-mark=\"note\" data-condition=\"{name}\">"
            );
            text(svg, y, false, &format!("{} (edges out of view)", b.name));
        }
        svg.push_str("</g>\n");
    }
    y += dy + 6.0;
    text(svg, y, true, "marks");
    let levels = drawn
        .contour_levels
        .iter()
        .map(|l| format!("{l:.0}"))
        .collect::<Vec<_>>()
        .join(" ");
    let entries: [(&str, &str, bool); 8] = [
        ("feasible", "all conditions held", drawn.feasible),
        ("compared", compared_label, drawn.compared),
        (
            "contour",
            "worst-case margin [N·m]",
            !drawn.contour_levels.is_empty(),
        ),
        ("zero-line", "zero elevator (nominal)", drawn.zero_line),
        ("paper-limit", "paper limits (nominal)", drawn.limits),
        ("box", "placement box", true),
        ("point", "Table 3 point (case)", drawn.points),
        ("max-margin", "max-margin placement", drawn.max_margin),
    ];
    for (kind, label, _) in entries.into_iter().filter(|e| e.2) {
        y += dy;
        let c = (x + 13.0, y);
        let extra = if kind == "contour" {
            format!(" data-levels=\"{levels}\"")
        } else {
            String::new()
        };
        let _ = writeln!(
            svg,
            "<g class=\"legend-entry\" data-mark=\"{kind}\"{extra}>"
        );
        match kind {
            "feasible" => {
                let _ = writeln!(
                    svg,
                    "<rect x=\"{}\" y=\"{}\" width=\"26\" height=\"12\" fill=\"{}\" fill-opacity=\"0.35\" stroke=\"none\"/>",
                    n(x),
                    n(y - 6.0),
                    hex(FEASIBLE)
                );
            }
            "compared" => dashed(svg, y, COMPARED, (5.0, 5.0)),
            "contour" => sample(svg, y, Stroke::solid(CONTOUR, 2.0)),
            "zero-line" => dashed(svg, y, BLACK, (9.0, 6.0)),
            "paper-limit" => {
                let _ = writeln!(
                    svg,
                    "<polygon points=\"{}\" fill=\"none\" stroke=\"#000000\" stroke-width=\"2\"/>",
                    points_attr(&diamond(c, DIAMOND_R))
                );
            }
            "box" => {
                let _ = writeln!(
                    svg,
                    "<rect x=\"{}\" y=\"{}\" width=\"26\" height=\"12\" fill=\"none\" stroke=\"#000000\" stroke-width=\"1\"/>",
                    n(x),
                    n(y - 6.0)
                );
            }
            "point" => {
                let _ = writeln!(
                    svg,
                    "<circle cx=\"{}\" cy=\"{}\" r=\"{DOT_R}\" fill=\"#000000\"/>",
                    n(c.0),
                    n(c.1)
                );
            }
            _ => {
                let _ = writeln!(
                    svg,
                    "<polygon points=\"{}\" fill=\"{}\"/>",
                    points_attr(&star(c, STAR_R)),
                    hex(STAR)
                );
            }
        }
        text(svg, y, false, label);
        svg.push_str("</g>\n");
    }
    svg.push_str("</g>\n");
}
