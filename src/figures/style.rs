//! Shared look: size, fonts, colours.

use plotters::style::RGBColor;

/// Figure width, px.
pub const WIDTH: u32 = 800;
/// Figure height of a one-panel figure, px.
pub const HEIGHT: u32 = 500;
/// Font family written into the SVG; the viewer picks the actual font.
pub const FONT: &str = "sans-serif";
/// Tick-label size, px.
pub const TICK_SIZE: u32 = 13;
/// Axis-description size, px.
pub const DESC_SIZE: u32 = 15;
/// Title size, px.
pub const TITLE_SIZE: u32 = 18;

/// A colour-blind-friendly qualitative palette (Okabe–Ito, then Tableau extras), cycled.
const PALETTE: [RGBColor; 10] = [
    RGBColor(0, 114, 178),
    RGBColor(213, 94, 0),
    RGBColor(0, 158, 115),
    RGBColor(204, 121, 167),
    RGBColor(230, 159, 0),
    RGBColor(86, 180, 233),
    RGBColor(140, 86, 75),
    RGBColor(127, 127, 127),
    RGBColor(188, 189, 34),
    RGBColor(0, 0, 0),
];

/// The i-th series colour.
pub fn colour(i: usize) -> RGBColor {
    PALETTE[i % PALETTE.len()]
}

/// Tick labels with just enough decimals for a step of `step`.
pub fn tick_label(v: f64, step: f64) -> String {
    let decimals = if step <= 0.0 || !step.is_finite() {
        2
    } else {
        (-step.log10().floor()).clamp(0.0, 6.0) as usize
    };
    let s = format!("{v:.decimals$}");
    // Avoid "-0.00".
    if s.trim_start_matches('-')
        .chars()
        .all(|c| c == '0' || c == '.')
    {
        s.trim_start_matches('-').to_string()
    } else {
        s
    }
}

/// Opacity that marks a path to be dashed by [`apply_dashes`]. plotters draws dashes as one
/// SVG element per dash, which for a long, dense series makes files of megabytes; instead the
/// series is drawn as one polyline with this opacity and turned into an SVG dash pattern.
pub const DASH_ALPHA: f64 = 0.999;

/// Replace every path drawn with [`DASH_ALPHA`] by an opaque dashed one (`stroke-dasharray`).
pub fn apply_dashes(svg: String) -> String {
    svg.replace(
        &format!("opacity=\"{DASH_ALPHA}\""),
        "opacity=\"1\" stroke-dasharray=\"8 5\"",
    )
}

/// The grid and text style every figure's mesh shares: tick and axis-description fonts, light
/// and bold grid lines.
pub fn house_mesh<'m, 'a, 'b, X, Y, DB>(
    mesh: &'m mut plotters::chart::MeshStyle<'a, 'b, X, Y, DB>,
) -> &'m mut plotters::chart::MeshStyle<'a, 'b, X, Y, DB>
where
    X: plotters::coord::ranged1d::Ranged,
    Y: plotters::coord::ranged1d::Ranged,
    DB: plotters::prelude::DrawingBackend,
{
    mesh.label_style((FONT, TICK_SIZE))
        .axis_desc_style((FONT, DESC_SIZE))
        .light_line_style(plotters::style::RGBColor(235, 235, 235))
        .bold_line_style(plotters::style::RGBColor(215, 215, 215))
}
