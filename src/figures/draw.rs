//! The line figures' own SVG: series at sub-pixel precision and legends outside the plot.
//!
//! plotters' SVG backend rounds every coordinate to a whole pixel, which draws a slow decay as a
//! staircase. The line figures therefore let plotters draw the axes, grid and text, and write
//! their series and markers themselves, mapping data to pixels with plotters' own mapping but
//! keeping two decimals. Legends go in a strip under the x axis, where they cannot hide data.

use std::fmt::Write;

use plotters::style::RGBColor;

use super::style::{DASH_ALPHA, FONT, TICK_SIZE};

/// Stroke of a reference line (a limit such as ±δ_max): thin, dotted grey, outside the data
/// palette.
pub const LIMIT_COLOUR: &str = "#8C8C8C";
pub const LIMIT_WIDTH: f64 = 1.5;
pub const LIMIT_DASH: &str = "3 3";
/// Stroke width of a data series, px.
pub const SERIES_WIDTH: f64 = 2.0;
/// Radius of a marker dot, px.
pub const MARK_RADIUS: f64 = 5.0;

/// `#RRGGBB` of a colour.
pub fn hex(c: RGBColor) -> String {
    format!("#{:02X}{:02X}{:02X}", c.0, c.1, c.2)
}

/// A pixel coordinate with at most two decimals ("81.5", "82", "-3.25").
fn num(v: f64) -> String {
    let s = format!("{v:.2}");
    let s = s.trim_end_matches('0').trim_end_matches('.');
    if s == "-0" { "0".into() } else { s.into() }
}

/// Text for SVG character data and attribute values.
pub fn escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// Data to pixels as plotters maps them on a chart's plotting area, without its rounding.
#[derive(Debug, Clone, Copy)]
pub struct PixelMap {
    x: (f64, f64),
    y: (f64, f64),
    /// Pixel of x.0 and of x.1.
    px: (f64, f64),
    /// Pixel of y.0 (bottom) and of y.1 (top).
    py: (f64, f64),
    log_y: bool,
}

impl PixelMap {
    /// The map of a plotting area with pixel range `range` (plotters'
    /// `DrawingArea::get_pixel_range`) showing `x` across and `y` up; `log_y` for a logarithmic
    /// y axis.
    pub fn new(
        range: (std::ops::Range<i32>, std::ops::Range<i32>),
        x: (f64, f64),
        y: (f64, f64),
        log_y: bool,
    ) -> Self {
        let (rx, ry) = range;
        let y = if log_y { (y.0.ln(), y.1.ln()) } else { y };
        Self {
            x,
            y,
            px: (rx.start as f64, (rx.end - 1) as f64),
            py: ((ry.end - 1) as f64, ry.start as f64),
            log_y,
        }
    }

    pub fn map(&self, (x, y): (f64, f64)) -> (f64, f64) {
        let y = if self.log_y { y.ln() } else { y };
        let lerp = |v: f64, (a, b): (f64, f64), (pa, pb): (f64, f64)| {
            if b == a {
                (pa + pb) / 2.0
            } else {
                pa + (v - a) / (b - a) * (pb - pa)
            }
        };
        (lerp(x, self.x, self.px), lerp(y, self.y, self.py))
    }
}

/// How a line is stroked in the SVG.
#[derive(Debug, Clone, PartialEq)]
pub enum Stroke {
    /// A data series in a palette colour, dashed or not.
    Data { colour: RGBColor, dashed: bool },
    /// A reference line (limit): neutral, thin and dotted.
    Limit,
}

impl Stroke {
    /// The stroke attributes. A dashed series is written with [`DASH_ALPHA`], which
    /// `apply_dashes` turns into its dash pattern.
    fn attrs(&self, class: Option<&str>) -> String {
        match self {
            Stroke::Data { colour, dashed } => format!(
                "class=\"{}\" stroke=\"{}\" stroke-width=\"{SERIES_WIDTH}\" opacity=\"{}\"",
                class.unwrap_or(if *dashed { "series dashed" } else { "series" }),
                hex(*colour),
                if *dashed { DASH_ALPHA } else { 1.0 }
            ),
            Stroke::Limit => format!(
                "class=\"{}\" stroke=\"{LIMIT_COLOUR}\" stroke-width=\"{LIMIT_WIDTH}\" \
                 stroke-dasharray=\"{LIMIT_DASH}\" opacity=\"1\"",
                class.unwrap_or("limit")
            ),
        }
    }
}

/// An SVG polyline through `points` (pixels), classed `series` (`series dashed`) or `limit`
/// unless `class` says otherwise.
pub fn polyline(
    out: &mut String,
    points: impl IntoIterator<Item = (f64, f64)>,
    stroke: &Stroke,
    class: Option<&str>,
) {
    let mut pts = String::new();
    for (x, y) in points {
        if !pts.is_empty() {
            pts.push(' ');
        }
        let _ = write!(pts, "{},{}", num(x), num(y));
    }
    let _ = writeln!(
        out,
        "<polyline fill=\"none\" {} stroke-linejoin=\"round\" points=\"{pts}\"/>",
        stroke.attrs(class)
    );
}

/// A filled marker dot at `(x, y)` (pixels).
pub fn dot(out: &mut String, (x, y): (f64, f64), colour: RGBColor, class: &str) {
    let _ = writeln!(
        out,
        "<circle class=\"{class}\" cx=\"{}\" cy=\"{}\" r=\"{MARK_RADIUS}\" fill=\"{}\" stroke=\"none\"/>",
        num(x),
        num(y),
        hex(colour)
    );
}

/// What a legend entry shows beside its text.
#[derive(Debug, Clone, PartialEq)]
pub enum Key {
    Line(Stroke),
    Dot(RGBColor),
}

#[derive(Debug, Clone, PartialEq)]
pub struct Entry {
    pub label: String,
    pub key: Key,
}

/// Length of a legend key line, px.
const KEY_LENGTH: f64 = 26.0;
const KEY_GAP: f64 = 6.0;
/// Space between legend columns, px.
const COLUMN_GAP: f64 = 22.0;
const ROW_HEIGHT: f64 = 18.0;
const PADDING: f64 = 8.0;
/// Space between the figure above and the legend box, and below the box, px.
const MARGIN: f64 = 6.0;

/// A label's width at the tick font size, estimated as the region map's labels are (no font
/// is measured: [`super::labels::text_size`]).
fn text_width(s: &str) -> f64 {
    super::labels::text_size(s, TICK_SIZE as f64).0
}

/// A legend strip: entries in a grid of equal columns, as many as fit in `width` px.
pub struct Legend {
    entries: Vec<Entry>,
    columns: usize,
    column_width: f64,
}

impl Legend {
    /// The legend of `entries` (duplicates dropped, first kept) in at most `width` px.
    pub fn new(entries: Vec<Entry>, width: f64) -> Self {
        let mut unique: Vec<Entry> = Vec::new();
        for e in entries {
            if !unique.contains(&e) {
                unique.push(e);
            }
        }
        let column_width = unique
            .iter()
            .map(|e| KEY_LENGTH + KEY_GAP + text_width(&e.label))
            .fold(0.0, f64::max);
        let fit = ((width - 2.0 * PADDING + COLUMN_GAP) / (column_width + COLUMN_GAP)).floor();
        let columns = (fit.max(1.0) as usize).min(unique.len().max(1));
        Self {
            entries: unique,
            columns,
            column_width,
        }
    }

    pub fn is_empty(&self) -> bool {
        self.entries.is_empty()
    }

    fn rows(&self) -> usize {
        self.entries.len().div_ceil(self.columns)
    }

    fn box_size(&self) -> (f64, f64) {
        let c = self.columns as f64;
        (
            2.0 * PADDING + c * self.column_width + (c - 1.0) * COLUMN_GAP,
            2.0 * PADDING + self.rows() as f64 * ROW_HEIGHT - 4.0,
        )
    }

    /// Height the legend adds below a figure, px (0 when empty).
    pub fn height(&self) -> u32 {
        if self.is_empty() {
            0
        } else {
            (self.box_size().1 + 2.0 * MARGIN).ceil() as u32
        }
    }

    /// The legend's SVG with its box's top edge `MARGIN` below `top`, centred on `centre` but
    /// kept inside `0..figure_width`.
    pub fn svg(&self, top: f64, centre: f64, figure_width: f64) -> String {
        let mut out = String::new();
        if self.is_empty() {
            return out;
        }
        let (w, h) = self.box_size();
        let x0 = (centre - w / 2.0).clamp(2.0, (figure_width - w - 2.0).max(2.0));
        let y0 = top + MARGIN;
        let _ = writeln!(out, "<g class=\"legend\">");
        let _ = writeln!(
            out,
            "<rect class=\"legend-box\" x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"#FFFFFF\" stroke=\"#A0A0A0\"/>",
            num(x0),
            num(y0),
            num(w),
            num(h)
        );
        for (i, e) in self.entries.iter().enumerate() {
            let (row, col) = (i / self.columns, i % self.columns);
            let x = x0 + PADDING + col as f64 * (self.column_width + COLUMN_GAP);
            let y = y0 + PADDING + row as f64 * ROW_HEIGHT + ROW_HEIGHT / 2.0 - 2.0;
            match &e.key {
                Key::Line(stroke) => polyline(
                    &mut out,
                    [(x, y), (x + KEY_LENGTH, y)],
                    stroke,
                    Some("legend-key"),
                ),
                Key::Dot(c) => dot(&mut out, (x + KEY_LENGTH / 2.0, y), *c, "legend-key"),
            }
            let _ = writeln!(
                out,
                "<text x=\"{}\" y=\"{}\" font-family=\"{FONT}\" font-size=\"{TICK_SIZE}\" fill=\"#000000\">{}</text>",
                num(x + KEY_LENGTH + KEY_GAP),
                num(y + 0.35 * TICK_SIZE as f64),
                escape(&e.label)
            );
        }
        let _ = writeln!(out, "</g>");
        out
    }
}

/// `svg` with `layer` inserted just before its closing tag (drawn on top of everything).
pub fn insert(mut svg: String, layer: &str) -> String {
    if let Some(at) = svg.rfind("</svg>") {
        svg.insert_str(at, layer);
    }
    svg
}
