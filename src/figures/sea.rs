//! The sea-state figures (MODEL.md section 10): pitch RMS against significant wave height,
//! the pitch and depth deviations of one run against time, and the dynamic cable's shape at
//! a few instants.

use super::time_series::{line_figure, stacked};
use super::tow::lower_end_marks;
use super::{FigureError, Series};

/// Pitch RMS (deg) against H_s (m): one line per (label, points) group, each point dotted.
pub fn pitch_rms_against_height(
    groups: &[(String, Vec<(f64, f64)>)],
) -> Result<String, FigureError> {
    let series: Vec<Series> = groups
        .iter()
        .map(|(label, points)| Series::solid(label.clone(), points.clone()))
        .collect();
    let marks: Vec<(f64, f64, usize)> = series
        .iter()
        .enumerate()
        .flat_map(|(i, s)| s.points.iter().map(move |&(x, y)| (x, y, i)))
        .collect();
    line_figure(
        "Pitch RMS against significant wave height",
        "significant wave height H_s [m]",
        "pitch RMS of θ − θ_d [deg]",
        &series,
        &marks,
        "cable runs",
    )
}

/// θ − θ_d (deg, top; its axis names it, so no legend entry) and the depth's deviation from
/// its mean (m, bottom, positive deeper; `label` names the run in the legend) against t (s),
/// with the ship's heave ζ (m, up) dashed in the lower panel.
pub fn sea_time_series(
    title: &str,
    label: &str,
    pitch: Vec<(f64, f64)>,
    depth: Vec<(f64, f64)>,
    heave: Vec<(f64, f64)>,
) -> Result<String, FigureError> {
    stacked(
        title,
        "t [s]",
        ("θ − θ_d [deg]", &[Series::solid("", pitch)]),
        (
            "deviation [m]",
            &[
                Series::solid(format!("{label}: towfish depth − mean (down)"), depth),
                Series::dashed("ship's tow-point heave ζ (up)", heave),
            ],
        ),
    )
}

/// Cable shapes at a few instants: (label, points from the towfish up to the ship's tow
/// point as (forward of the ship's mean tow point, height relative to it), m), the towfish
/// dotted at each lower end.
pub fn cable_snapshots(
    title: &str,
    shapes: &[(String, Vec<(f64, f64)>)],
) -> Result<String, FigureError> {
    let series: Vec<Series> = shapes
        .iter()
        .map(|(label, points)| Series::solid(label.clone(), points.clone()))
        .collect();
    line_figure(
        title,
        "forward of the ship's mean tow point [m] (ship moving to the right)",
        "height relative to the ship's mean tow point [m]",
        &series,
        &lower_end_marks(&series),
        "towfish",
    )
}
