//! Line figures: one panel (against time or any x), or pitch above elevator on a shared time
//! axis.

use plotters::coord::Shift;
use plotters::prelude::*;

use super::draw::{self, Entry, Key, Legend, PixelMap, Stroke};
use super::series::{bounds, validate};
use super::style::{FONT, HEIGHT, TITLE_SIZE, WIDTH, apply_dashes, colour, house_mesh, tick_label};
use super::{FigureError, LineStyle, Series, decimate};

/// Height of the two-panel figure, px.
const TWO_PANEL_HEIGHT: u32 = 640;
/// Width reserved for y tick labels and description, px.
const Y_LABEL_AREA: u32 = 70;
/// How far the legend strip reaches up into the panel's bottom margin, px.
const LEGEND_LIFT: f64 = 10.0;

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

/// Draw one line panel's axes into `area` with plotters, and its series and marks as SVG at
/// sub-pixel precision into the returned layer (insert it with [`draw::insert`]). Series are
/// decimated to the panel's pixel width. The legend is not drawn here: see [`entries`].
fn draw_panel(area: &DrawingArea<SVGBackend, Shift>, panel: &Panel) -> Result<String, FigureError> {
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
    let plot = chart.plotting_area();
    let columns = plot.dim_in_pixel().0 as usize;
    let map = PixelMap::new(plot.get_pixel_range(), (x0, x1), y_range, false);
    let mut layer = String::new();
    // Limits first, under the data.
    for s in panel.series.iter().filter(|s| s.style == LineStyle::Limit) {
        draw::polyline(
            &mut layer,
            s.points.iter().map(|&p| map.map(p)),
            &Stroke::Limit,
            None,
        );
    }
    for (s, stroke) in strokes(panel.series) {
        draw::polyline(
            &mut layer,
            decimate(&s.points, columns).into_iter().map(|p| map.map(p)),
            &stroke,
            None,
        );
    }
    let palette = palette_indices(panel.series);
    for &(x, y, i) in panel.marks {
        draw::dot(&mut layer, map.map((x, y)), colour(palette[i]), "mark");
    }
    Ok(layer)
}

/// Each series' palette index: data series count through the palette in order, limits take
/// none (they get 0, unused).
fn palette_indices(series: &[Series]) -> Vec<usize> {
    let mut next = 0;
    series
        .iter()
        .map(|s| {
            if s.style == LineStyle::Limit {
                0
            } else {
                next += 1;
                next - 1
            }
        })
        .collect()
}

/// The data series (not limits) with their strokes.
fn strokes(series: &[Series]) -> impl Iterator<Item = (&Series, Stroke)> {
    series
        .iter()
        .zip(palette_indices(series))
        .filter(|(s, _)| s.style != LineStyle::Limit)
        .map(|(s, i)| {
            let stroke = Stroke::Data {
                colour: colour(i),
                dashed: s.style == LineStyle::Dashed,
            };
            (s, stroke)
        })
}

/// A panel's legend entries: its labelled data series, its marks, then one entry per limit
/// label.
fn entries(panel: &Panel) -> Vec<Entry> {
    let mut out: Vec<Entry> = strokes(panel.series)
        .filter(|(s, _)| !s.label.is_empty())
        .map(|(s, stroke)| Entry {
            label: s.label.clone(),
            key: Key::Line(stroke),
        })
        .collect();
    if !panel.marks.is_empty() && !panel.marks_label.is_empty() {
        out.push(Entry {
            label: panel.marks_label.to_string(),
            key: Key::Dot(RGBColor(0, 0, 0)),
        });
    }
    for s in panel.series.iter().filter(|s| s.style == LineStyle::Limit) {
        if !s.label.is_empty() {
            out.push(Entry {
                label: s.label.clone(),
                key: Key::Line(Stroke::Limit),
            });
        }
    }
    out
}

/// The legend of `panels`, one strip for all of them (an entry shared by two panels is listed
/// once).
fn legend(panels: &[&Panel]) -> Legend {
    Legend::new(
        panels.iter().flat_map(|p| entries(p)).collect(),
        WIDTH as f64 - 20.0,
    )
}

/// Centre of the plotting area across, px: the legend is centred under it.
const PLOT_CENTRE: f64 = (12.0 + Y_LABEL_AREA as f64 + WIDTH as f64 - 24.0) / 2.0;

/// One panel of lines against time, 800×500 px and a legend strip below it (outside the plot,
/// so it never hides data): `series` over t [s], y axis described by `y_label` (give its unit,
/// e.g. "θ [deg]"). Lines are drawn at sub-pixel precision. Long series are decimated to the
/// pixel width (min/max per column), so 150 000 points stay a small file with the same look.
/// Dashed series are drawn with an SVG dash pattern; limit series (`Series::limit`) thin,
/// dotted and grey, with one legend entry per label.
pub fn time_series(title: &str, y_label: &str, series: &[Series]) -> Result<String, FigureError> {
    line_figure(title, "t [s]", y_label, series, &[], "")
}

/// One panel of lines, 800×500 px and a legend strip below, as [`time_series`] draws them but
/// against any x (described by `x_label`), with `marks` (x, y, series index) drawn as dots in their series' colour under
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
    let panel = Panel {
        title: Some(title),
        x_desc: Some(x_label),
        y_desc: y_label,
        x_range,
        series,
        marks,
        marks_label,
    };
    let legend = legend(&[&panel]);
    let mut svg = String::new();
    let mut layer;
    {
        let root = SVGBackend::with_string(&mut svg, (WIDTH, HEIGHT + legend.height()))
            .into_drawing_area();
        root.fill(&WHITE).map_err(FigureError::draw)?;
        let (upper, _) = root.split_vertically(HEIGHT);
        layer = draw_panel(&upper, &panel)?;
        root.present().map_err(FigureError::draw)?;
    }
    layer.push_str(&legend.svg(HEIGHT as f64 - LEGEND_LIFT, PLOT_CENTRE, WIDTH as f64));
    Ok(apply_dashes(draw::insert(svg, &layer)))
}

/// Caption for [`time_series`].
pub fn time_series_caption(title: &str, y_label: &str, series: &[Series]) -> String {
    format!(
        "{title}: {y_label} against time t [s] for {}. Compare the peak deviation, how fast each \
         line settles and where it ends.",
        list(series)
    )
}

/// Two panels on a shared time axis, 800×640 px and one legend strip below both, as Kim et al. 2020, Figs. 6–8 pair them: pitch angle
/// θ [deg] above, synchronous elevator angle δ_s [deg] below. Series with the same index in the
/// two lists share a colour (pass them in the same order). The reader should look at how θ
/// returns to the target, and whether δ_s stays inside ±δ_max or rides the limit.
pub fn pitch_and_elevator(
    title: &str,
    theta: &[Series],
    delta: &[Series],
) -> Result<String, FigureError> {
    stacked(
        title,
        "t [s]",
        ("pitch angle θ [deg]", theta),
        ("elevator angle δ_s [deg]", delta),
    )
}

/// Two panels of lines stacked on a shared x axis (described by `x_label` under the lower
/// one), 800×640 px and one legend strip below both: `top` and `bottom` are (y axis
/// description, series). Series with the same index in the two lists share a colour.
pub fn stacked(
    title: &str,
    x_label: &str,
    top: (&str, &[Series]),
    bottom: (&str, &[Series]),
) -> Result<String, FigureError> {
    validate(title, top.1)?;
    validate(title, bottom.1)?;
    let all: Vec<Series> = top.1.iter().chain(bottom.1).cloned().collect();
    let (x_range, _) = bounds(&all);
    two_panels(
        &Panel {
            title: Some(title),
            x_desc: None,
            y_desc: top.0,
            x_range,
            series: top.1,
            marks: &[],
            marks_label: "",
        },
        &Panel {
            title: None,
            x_desc: Some(x_label),
            y_desc: bottom.0,
            x_range,
            series: bottom.1,
            marks: &[],
            marks_label: "",
        },
    )
}

/// Two panels stacked on a shared x axis, 800×640 px and the legend strip below both, dashed
/// series with an SVG dash pattern.
pub(super) fn two_panels(top: &Panel, bottom: &Panel) -> Result<String, FigureError> {
    let legend = legend(&[top, bottom]);
    let mut svg = String::new();
    let mut layer;
    {
        let root = SVGBackend::with_string(&mut svg, (WIDTH, TWO_PANEL_HEIGHT + legend.height()))
            .into_drawing_area();
        root.fill(&WHITE).map_err(FigureError::draw)?;
        let (panels, _) = root.split_vertically(TWO_PANEL_HEIGHT);
        let (upper, lower) = panels.split_vertically(TWO_PANEL_HEIGHT / 2 + 10);
        layer = draw_panel(&upper, top)?;
        layer.push_str(&draw_panel(&lower, bottom)?);
        root.present().map_err(FigureError::draw)?;
    }
    layer.push_str(&legend.svg(
        TWO_PANEL_HEIGHT as f64 - LEGEND_LIFT,
        PLOT_CENTRE,
        WIDTH as f64,
    ));
    Ok(apply_dashes(draw::insert(svg, &layer)))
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
