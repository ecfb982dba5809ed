//! The feasible-region map in the (r_cx, x_g) plane, after seed Fig. 5.

use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

use super::FigureError;
use super::geometry::{PlaneBalance, Pt, View, contour_edges, level_polygon};
use super::style::{DESC_SIZE, FONT, HEIGHT, TICK_SIZE, TITLE_SIZE, WIDTH, colour, tick_label};
use crate::analysis::PlaceReport;
use crate::problem::Problem;
use crate::statics::Balance;

/// Width of the plot panel; the rest of the figure holds the legend, px.
const PLOT_WIDTH: u32 = 575;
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
/// (dashed) and the paper's limits (seed Eq. 7–9, hollow diamonds), the placement box, the named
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
    let view = widened_view(problem, report, &opts.view);
    let compare = opts.compare.as_ref().map(|c| {
        let planes: Vec<PlaneBalance> = c
            .balances
            .iter()
            .map(|b| PlaneBalance::new(b, &base))
            .collect();
        (c.label.as_str(), planes)
    });
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (WIDTH, HEIGHT)).into_drawing_area();
        root.fill(&WHITE).map_err(FigureError::draw)?;
        let (left, right) = root.split_horizontally(PLOT_WIDTH);
        let compared = compare.as_ref().map(|(_, planes)| planes.as_slice());
        let drawn = draw_plot(
            &left,
            problem,
            report,
            &planes,
            compared,
            &view,
            &opts.levels,
        )?;
        let label = compare.as_ref().map_or("", |(l, _)| l);
        draw_legend(&right, &planes, nominal_index(report), &drawn, label)?;
        root.present().map_err(FigureError::draw)?;
    }
    Ok(svg)
}

/// Which of the map's optional marks a drawing holds (the legend lists only those).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
struct Drawn {
    feasible: bool,
    contours: bool,
    zero_line: bool,
    points: bool,
    compared: bool,
}

/// Whether no placement in the map's (default) view holds every condition of `problem`.
pub fn region_is_empty(problem: &Problem, report: &PlaceReport) -> bool {
    let base = problem.design();
    let planes: Vec<PlaneBalance> = Balance::of_envelope(problem)
        .iter()
        .map(|b| PlaneBalance::new(b, &base))
        .collect();
    let view = widened_view(problem, report, &RegionMapOptions::default().view);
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
                 contours [N·m]"
            ),
            "Look at the width of the shaded region and how far each named point sits from its \
             edges.",
        )
    };
    format!(
        "{lead} and CG positions for {} at h_c = {:.3} m, z_g = {:.3} m. Thin lines: each \
         condition's band edges |M_trim + M_d| = M_e,max; {region}; dashed: the nominal \
         zero-elevator line; diamonds: the paper's limits (seed Eq. 7–9); rectangle: the \
         placement box; star: the max-margin placement (r_cx = {:.4} m, x_g = {:.4} m, worst-case \
         margin {:.1} N·m). {look}",
        problem.name,
        problem.tow.h_c,
        problem.vehicle.z_g,
        mm.design.r_cx,
        mm.design.x_g,
        mm.worst_margin_nm
    )
}

/// The requested view grown to hold the padded placement box and every marked point.
fn widened_view(problem: &Problem, report: &PlaceReport, v: &View) -> View {
    let b = &problem.placement;
    let (pr, px) = (0.1 * b.r_cx.width(), 0.1 * b.x_g.width());
    let mut r = (v.r_cx.0.min(b.r_cx.lo - pr), v.r_cx.1.max(b.r_cx.hi + pr));
    let mut x = (v.x_g.0.min(b.x_g.lo - px), v.x_g.1.max(b.x_g.hi + px));
    let d = report.max_margin.design;
    for (pr, px) in problem
        .points
        .iter()
        .map(|p| (p.r_cx, p.x_g))
        .chain([(d.r_cx, d.x_g)])
    {
        r = (r.0.min(pr), r.1.max(pr));
        x = (x.0.min(px), x.1.max(px));
    }
    View { r_cx: r, x_g: x }
}

fn draw_plot(
    area: &DrawingArea<SVGBackend, Shift>,
    problem: &Problem,
    report: &PlaceReport,
    planes: &[PlaneBalance],
    compared: Option<&[PlaneBalance]>,
    view: &View,
    levels: &[f64],
) -> Result<Drawn, FigureError> {
    let err = FigureError::draw;
    let mut drawn = Drawn {
        feasible: false,
        contours: false,
        zero_line: false,
        points: !report.points.is_empty(),
        compared: false,
    };
    let mut chart = ChartBuilder::on(area)
        .caption(
            format!("Feasible placements: {}", problem.name),
            (FONT, TITLE_SIZE),
        )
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
    let line = |p: Pt, q: Pt, s: ShapeStyle| LineSeries::new([p, q], s);

    let feasible = level_polygon(planes, 0.0, view);
    if !feasible.is_empty() {
        drawn.feasible = true;
        chart
            .draw_series([Polygon::new(feasible, FEASIBLE.mix(0.35).filled())])
            .map_err(err)?;
    }
    let nominal = nominal_index(report);
    for (i, b) in planes.iter().enumerate() {
        let width = if i == nominal { 2 } else { 1 };
        let style = ShapeStyle::from(colour(i).mix(0.9)).stroke_width(width);
        for m in [-b.capacity, b.capacity] {
            if let Some((p, q)) = b.line_in_view(m, view) {
                chart.draw_series(line(p, q, style)).map_err(err)?;
            }
        }
    }
    if let Some(other) = compared {
        let poly = level_polygon(other, 0.0, view);
        let style = ShapeStyle::from(COMPARED).stroke_width(2);
        for (p, q) in contour_edges(&poly, view) {
            drawn.compared = true;
            chart
                .draw_series(DashedLineSeries::new(
                    [p, q],
                    COMPARED_DASH.0,
                    COMPARED_DASH.1,
                    style,
                ))
                .map_err(err)?;
        }
    }
    let bx = &problem.placement;
    chart
        .draw_series([Rectangle::new(
            [(bx.r_cx.lo, bx.x_g.lo), (bx.r_cx.hi, bx.x_g.hi)],
            ShapeStyle::from(BLACK).stroke_width(2),
        )])
        .map_err(err)?;

    let best = report.max_margin.best_margin_nm;
    for (i, &level) in levels.iter().filter(|&&l| l < best).enumerate() {
        let poly = level_polygon(planes, level, view);
        let style = ShapeStyle::from(CONTOUR).stroke_width(2);
        for (p, q) in contour_edges(&poly, view) {
            drawn.contours = true;
            chart.draw_series(line(p, q, style)).map_err(err)?;
        }
        // Label each contour on its right-hand edge, staggered in height so labels of
        // neighbouring levels do not collide.
        if let Some(p) = label_point(&poly, view, i) {
            chart
                .draw_series([EmptyElement::at(p)
                    + Text::new(
                        format!("{level:.0}"),
                        (4, -14),
                        TextStyle::from((FONT, 12)).color(&CONTOUR),
                    )])
                .map_err(err)?;
        }
    }

    let nom = &planes[nominal];
    if let Some((p, q)) = nom.line_in_view(0.0, view) {
        drawn.zero_line = true;
        chart
            .draw_series(DashedLineSeries::new(
                [p, q],
                8,
                5,
                ShapeStyle::from(BLACK).stroke_width(2),
            ))
            .map_err(err)?;
    }
    let lim = &report.conditions[nominal];
    let limits: [(Pt, String, (i32, i32)); 4] = [
        (
            (lim.rcx_at_cg_cb_m.hi, 0.0),
            format!("{:.3}", lim.rcx_at_cg_cb_m.hi),
            (4, 4),
        ),
        (
            (lim.rcx_at_cg_cb_m.lo, 0.0),
            format!("{:.3}", lim.rcx_at_cg_cb_m.lo),
            (-44, 4),
        ),
        (
            (0.0, lim.xg_at_rcx_zero_m.hi),
            format!("{:.3}", lim.xg_at_rcx_zero_m.hi),
            (6, -16),
        ),
        (
            (0.0, lim.xg_at_rcx_zero_m.lo),
            format!("{:.3}", lim.xg_at_rcx_zero_m.lo),
            (6, 2),
        ),
    ];
    for (p, label, off) in limits {
        chart
            .draw_series([EmptyElement::at(p)
                + diamond(5, ShapeStyle::from(BLACK).stroke_width(2))
                + Text::new(label, off, (FONT, 12))])
            .map_err(err)?;
    }

    let d = report.max_margin.design;
    chart
        .draw_series([EmptyElement::at((d.r_cx, d.x_g)) + star(9, RGBColor(200, 0, 0))])
        .map_err(err)?;
    for pt in &report.points {
        let label = if pt.name == pt.case {
            format!("({})", pt.case)
        } else {
            format!("{} ({})", pt.name, pt.case)
        };
        chart
            .draw_series([EmptyElement::at((pt.r_cx_m, pt.x_g_m))
                + Circle::new((0, 0), 4, BLACK.filled())
                + Text::new(label, (6, -16), (FONT, 14))])
            .map_err(err)?;
    }
    Ok(drawn)
}

/// Where to label the `i`-th contour: on the edge of its polygon furthest in +r_cx, at the
/// height 6 % + 6 %·i of the view from its bottom (clamped to that edge).
fn label_point(poly: &[Pt], view: &View, i: usize) -> Option<Pt> {
    let (p, q) = contour_edges(poly, view).into_iter().max_by(|a, b| {
        let (ma, mb) = (a.0.0 + a.1.0, b.0.0 + b.1.0);
        ma.partial_cmp(&mb).unwrap_or(std::cmp::Ordering::Equal)
    })?;
    let (x0, x1) = view.x_g;
    // Near the top, above the placement box and its points, where the levels' edges are spread
    // horizontally; a small stagger keeps neighbouring labels apart.
    let y = x0 + (0.8 + 0.05 * i as f64) * (x1 - x0);
    let (lo, hi) = (p.1.min(q.1), p.1.max(q.1));
    let y = y.clamp(lo, hi);
    let t = if q.1 != p.1 {
        (y - p.1) / (q.1 - p.1)
    } else {
        0.0
    };
    Some((p.0 + t * (q.0 - p.0), y))
}

/// A hollow diamond of half-diagonal `r` px.
fn diamond(r: i32, style: ShapeStyle) -> PathElement<(i32, i32)> {
    PathElement::new(vec![(0, -r), (r, 0), (0, r), (-r, 0), (0, -r)], style)
}

/// A filled five-pointed star of outer radius `r` px.
fn star(r: i32, colour: RGBColor) -> Polygon<(i32, i32)> {
    let pts = (0..10)
        .map(|i| {
            let rad = if i % 2 == 0 {
                r as f64
            } else {
                0.45 * r as f64
            };
            let a = std::f64::consts::PI * (i as f64 / 5.0 - 0.5);
            (
                (rad * a.cos()).round() as i32,
                (rad * a.sin()).round() as i32,
            )
        })
        .collect::<Vec<_>>();
    Polygon::new(pts, colour.filled())
}

/// The legend column: one entry per condition, then one per kind of mark drawn
/// (`compared_label` names the compared region's edge).
fn draw_legend(
    area: &DrawingArea<SVGBackend, Shift>,
    planes: &[PlaneBalance],
    nominal: usize,
    drawn: &Drawn,
    compared_label: &str,
) -> Result<(), FigureError> {
    let err = FigureError::draw;
    let text = TextStyle::from((FONT, 13)).pos(Pos::new(HPos::Left, VPos::Center));
    let head = TextStyle::from((FONT, 13, FontStyle::Bold)).pos(Pos::new(HPos::Left, VPos::Center));
    let (x, tx, dy) = (8, 40, 19);
    let mut y = 40;
    area.draw(&Text::new(
        "band edges, per condition",
        (x, y),
        head.clone(),
    ))
    .map_err(err)?;
    for (i, b) in planes.iter().enumerate() {
        y += dy;
        let w = if i == nominal { 2 } else { 1 };
        area.draw(&PathElement::new(
            vec![(x, y), (x + 26, y)],
            ShapeStyle::from(colour(i)).stroke_width(w + 1),
        ))
        .map_err(err)?;
        area.draw(&Text::new(b.name.clone(), (tx, y), text.clone()))
            .map_err(err)?;
    }
    y += dy + 6;
    area.draw(&Text::new("marks", (x, y), head)).map_err(err)?;
    let entries: [(&str, u8, bool); 8] = [
        ("all conditions held", 0, drawn.feasible),
        (compared_label, 7, drawn.compared),
        ("worst-case margin [N·m]", 1, drawn.contours),
        ("zero elevator (nominal)", 2, drawn.zero_line),
        ("paper limits (nominal)", 3, true),
        ("placement box", 4, true),
        ("Table 3 point (case)", 5, drawn.points),
        ("max-margin placement", 6, true),
    ];
    for (label, kind, _) in entries.into_iter().filter(|e| e.2) {
        y += dy;
        let c = (x + 13, y);
        match kind {
            0 => area.draw(&Rectangle::new(
                [(x, y - 6), (x + 26, y + 6)],
                FEASIBLE.mix(0.35).filled(),
            )),
            1 => area.draw(&PathElement::new(
                vec![(x, y), (x + 26, y)],
                ShapeStyle::from(CONTOUR).stroke_width(2),
            )),
            2 => dashed_sample(area, (x, y), BLACK, (9, 6)),
            3 => area
                .draw(&(EmptyElement::at(c) + diamond(5, ShapeStyle::from(BLACK).stroke_width(2)))),
            4 => area.draw(&Rectangle::new(
                [(x, y - 6), (x + 26, y + 6)],
                ShapeStyle::from(BLACK).stroke_width(2),
            )),
            5 => area.draw(&Circle::new(c, 4, BLACK.filled())),
            7 => dashed_sample(area, (x, y), COMPARED, (5, 5)),
            _ => area.draw(&(EmptyElement::at(c) + star(9, RGBColor(200, 0, 0)))),
        }
        .map_err(err)?;
        area.draw(&Text::new(label, (tx, y), text.clone()))
            .map_err(err)?;
    }
    Ok(())
}

/// A 26 px legend sample of a dashed line in `colour`: (dash, gap) px, starting at `at`.
fn dashed_sample(
    area: &DrawingArea<SVGBackend, Shift>,
    (x, y): (i32, i32),
    colour: RGBColor,
    (dash, gap): (i32, i32),
) -> Result<(), DrawingAreaErrorKind<std::io::Error>> {
    let mut start = x;
    while start < x + 26 {
        area.draw(&PathElement::new(
            vec![(start, y), (start + dash, y)],
            ShapeStyle::from(colour).stroke_width(2),
        ))?;
        start += dash + gap;
    }
    Ok(())
}
