//! Line figures: one panel (against time or any x), or pitch above elevator on a shared time
//! axis.

use plotters::coord::Shift;
use plotters::prelude::*;

use super::series::{bounds, validate};
use super::style::{
    DASH_ALPHA, FONT, HEIGHT, TICK_SIZE, TITLE_SIZE, WIDTH, apply_dashes, colour, house_mesh,
    tick_label,
};
use super::{FigureError, LineStyle, Series, decimate};

/// Height of the two-panel figure, px.
const TWO_PANEL_HEIGHT: u32 = 640;
/// Width reserved for y tick labels and description, px.
const Y_LABEL_AREA: u32 = 70;

/// What one panel draws.
pub(super) struct Panel<'a> {
    pub title: Option<&'a str>,
    pub x_desc: Option<&'a str>,
    pub y_desc: &'a str,
    pub x_range: (f64, f64),
    pub series: &'a [Series],
    /// Points marked on the lines, (x, y, index of the series whose colour they take), with
    /// their legend entry; none for a plain line panel.
    pub marks: &'a [(f64, f64, usize)],
    pub marks_label: &'a str,
}

/// Draw one line panel into `area`. Series are decimated to the panel's pixel width.
fn draw_panel(area: &DrawingArea<SVGBackend, Shift>, panel: &Panel) -> Result<(), FigureError> {
    let (_, y_range) = bounds(panel.series);
    let (x0, x1) = panel.x_range;
    let mut builder = ChartBuilder::on(area);
    builder
        .margin(12)
        .margin_right(24)
        .x_label_area_size(if panel.x_desc.is_some() { 45 } else { 20 })
        .y_label_area_size(Y_LABEL_AREA);
    if let Some(t) = panel.title {
        builder.caption(t, (FONT, TITLE_SIZE));
    }
    let mut chart = builder
        .build_cartesian_2d(x0..x1, y_range.0..y_range.1)
        .map_err(FigureError::draw)?;
    let x_step = (x1 - x0) / 10.0;
    let y_step = (y_range.1 - y_range.0) / 8.0;
    let x_fmt = |v: &f64| tick_label(*v, x_step);
    let y_fmt = |v: &f64| tick_label(*v, y_step);
    let mut mesh = chart.configure_mesh();
    house_mesh(&mut mesh)
        .x_labels(10)
        .y_labels(8)
        .x_label_formatter(&x_fmt)
        .y_label_formatter(&y_fmt)
        .y_desc(panel.y_desc);
    if let Some(d) = panel.x_desc {
        mesh.x_desc(d);
    }
    mesh.draw().map_err(FigureError::draw)?;
    let columns = chart.plotting_area().dim_in_pixel().0 as usize;
    for (i, s) in panel.series.iter().enumerate() {
        let c = match s.style {
            LineStyle::Solid => colour(i).to_rgba(),
            LineStyle::Dashed => colour(i).mix(DASH_ALPHA),
        };
        let style = ShapeStyle::from(c).stroke_width(2);
        let pts = decimate(&s.points, columns);
        chart
            .draw_series(LineSeries::new(pts, style))
            .map_err(FigureError::draw)?
            .label(s.label.as_str())
            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 21, y)], style));
    }
    if !panel.marks.is_empty() {
        chart
            .draw_series(
                panel
                    .marks
                    .iter()
                    .map(|&(x, y, i)| Circle::new((x, y), 5, colour(i).filled())),
            )
            .map_err(FigureError::draw)?
            .label(panel.marks_label)
            .legend(|(x, y)| Circle::new((x + 10, y), 5, BLACK.filled()));
    }
    if panel.series.len() > 1 || panel.series.iter().any(|s| !s.label.is_empty()) {
        chart
            .configure_series_labels()
            .position(legend_corner(panel.series, panel.x_range, y_range))
            .background_style(WHITE.mix(0.85))
            .border_style(RGBColor(160, 160, 160))
            .label_font((FONT, TICK_SIZE))
            .draw()
            .map_err(FigureError::draw)?;
    }
    Ok(())
}

/// The corner of the panel whose quarter-size box holds the fewest data points, for the
/// legend (upper right on a tie): the legend should not hide what the caption points at.
fn legend_corner(
    series: &[Series],
    (x0, x1): (f64, f64),
    (y0, y1): (f64, f64),
) -> SeriesLabelPosition {
    let corners = [
        (SeriesLabelPosition::UpperRight, 0.6, 1.0, 0.65, 1.0),
        (SeriesLabelPosition::UpperLeft, 0.0, 0.4, 0.65, 1.0),
        (SeriesLabelPosition::LowerRight, 0.6, 1.0, 0.0, 0.35),
        (SeriesLabelPosition::LowerLeft, 0.0, 0.4, 0.0, 0.35),
    ];
    let (wx, wy) = (
        (x1 - x0).max(f64::MIN_POSITIVE),
        (y1 - y0).max(f64::MIN_POSITIVE),
    );
    let count = |&(_, ax, bx, ay, by): &(SeriesLabelPosition, f64, f64, f64, f64)| {
        series
            .iter()
            .flat_map(|s| &s.points)
            .filter(|(x, y)| {
                let (u, v) = ((x - x0) / wx, (y - y0) / wy);
                (ax..=bx).contains(&u) && (ay..=by).contains(&v)
            })
            .count()
    };
    let mut best = 0;
    let mut best_n = count(&corners[0]);
    for (i, c) in corners.iter().enumerate().skip(1) {
        let n = count(c);
        if n < best_n {
            best = i;
            best_n = n;
        }
    }
    corners[best].0.clone()
}

/// One panel of lines against time, 800×500 px: `series` over t [s], y axis described by
/// `y_label` (give its unit, e.g. "θ [deg]"). Long series are decimated to the pixel width
/// (min/max per column), so 150 000 points stay a small file with the same look. Dashed
/// series are drawn with an SVG dash pattern.
pub fn time_series(title: &str, y_label: &str, series: &[Series]) -> Result<String, FigureError> {
    line_figure(title, "t [s]", y_label, series, &[], "")
}

/// One panel of lines, 800×500 px, as [`time_series`] draws them but against any x (described
/// by `x_label`), with `marks` (x, y, series index) drawn as dots in their series' colour under
/// the legend entry `marks_label`.
pub fn line_figure(
    title: &str,
    x_label: &str,
    y_label: &str,
    series: &[Series],
    marks: &[(f64, f64, usize)],
    marks_label: &str,
) -> Result<String, FigureError> {
    validate(title, series)?;
    let (x_range, _) = bounds(series);
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (WIDTH, HEIGHT)).into_drawing_area();
        root.fill(&WHITE).map_err(FigureError::draw)?;
        let panel = Panel {
            title: Some(title),
            x_desc: Some(x_label),
            y_desc: y_label,
            x_range,
            series,
            marks,
            marks_label,
        };
        draw_panel(&root, &panel)?;
        root.present().map_err(FigureError::draw)?;
    }
    Ok(apply_dashes(svg))
}

/// Caption for [`time_series`].
pub fn time_series_caption(title: &str, y_label: &str, series: &[Series]) -> String {
    format!(
        "{title}: {y_label} against time t [s] for {}. Compare the peak deviation, how fast each \
         line settles and where it ends.",
        list(series)
    )
}

/// Two panels on a shared time axis, 800×640 px, as seed Figs. 6–8 pair them: pitch angle
/// θ [deg] above, synchronous elevator angle δ_s [deg] below. Series with the same index in the
/// two lists share a colour (pass them in the same order). The reader should look at how θ
/// returns to the target, and whether δ_s stays inside ±δ_max or rides the limit.
pub fn pitch_and_elevator(
    title: &str,
    theta: &[Series],
    delta: &[Series],
) -> Result<String, FigureError> {
    validate(title, theta)?;
    validate(title, delta)?;
    let all: Vec<Series> = theta.iter().chain(delta).cloned().collect();
    let (x_range, _) = bounds(&all);
    two_panels(
        &Panel {
            title: Some(title),
            x_desc: None,
            y_desc: "pitch angle θ [deg]",
            x_range,
            series: theta,
            marks: &[],
            marks_label: "",
        },
        &Panel {
            title: None,
            x_desc: Some("t [s]"),
            y_desc: "elevator angle δ_s [deg]",
            x_range,
            series: delta,
            marks: &[],
            marks_label: "",
        },
    )
}

/// Two panels stacked on a shared x axis, 800×640 px, dashed series with an SVG dash pattern.
pub(super) fn two_panels(top: &Panel, bottom: &Panel) -> Result<String, FigureError> {
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (WIDTH, TWO_PANEL_HEIGHT)).into_drawing_area();
        root.fill(&WHITE).map_err(FigureError::draw)?;
        let (upper, lower) = root.split_vertically(TWO_PANEL_HEIGHT / 2 + 10);
        draw_panel(&upper, top)?;
        draw_panel(&lower, bottom)?;
        root.present().map_err(FigureError::draw)?;
    }
    Ok(apply_dashes(svg))
}

/// Caption for [`pitch_and_elevator`].
pub fn pitch_and_elevator_caption(title: &str, theta: &[Series]) -> String {
    format!(
        "{title}: pitch angle θ [deg] (top) and synchronous elevator angle δ_s [deg] (bottom) \
         against time t [s] for {}. Look at how θ returns to the target and whether δ_s stays \
         inside ±δ_max or rides the limit.",
        list(theta)
    )
}

fn list(series: &[Series]) -> String {
    let names: Vec<&str> = series.iter().map(|s| s.label.as_str()).collect();
    names.join("; ")
}
