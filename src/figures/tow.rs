//! The tow chart (towing depth against cable out, one line per speed: the chart a towfish
//! manual prints) and the cable's shape behind the ship (MODEL.md section 9).

use super::time_series::line_figure;
use super::{FigureError, Series, speed_text};
use crate::analysis::{ChartCurve, TowSpeed};
use crate::cable::CablePoint;

/// A speed's legend entry: "1.5 m/s (nominal, dist_pos, …)", or "1.5 m/s" for a speed of its
/// own.
pub fn speed_label(s: &TowSpeed) -> String {
    match s.conditions.as_slice() {
        [] => format!("{} m/s", speed_text(s.speed)),
        [one] => format!("{} m/s ({one})", speed_text(s.speed)),
        [first, rest @ ..] => format!("{} m/s ({first} +{})", speed_text(s.speed), rest.len()),
    }
}

/// Depth (m) against cable out (m) per speed (from s = 0, where the depth is 0), with the
/// depth at `marked_length` (the cable's own length) dotted on each line.
pub fn tow_chart(curves: &[ChartCurve], marked_length: Option<f64>) -> Result<String, FigureError> {
    let series: Vec<Series> = curves
        .iter()
        .map(|c| {
            Series::solid(
                speed_label(&c.speed),
                c.tops.iter().map(|p| (p.arc_length, p.depth)).collect(),
            )
        })
        .collect();
    let marks: Vec<(f64, f64, usize)> = marked_length
        .map(|l| {
            curves
                .iter()
                .enumerate()
                .filter_map(|(i, c)| {
                    c.tops
                        .iter()
                        .find(|p| p.arc_length == l)
                        .map(|p| (l, p.depth, i))
                })
                .collect()
        })
        .unwrap_or_default();
    let label = marked_length.map_or(String::new(), |l| format!("cable out ({l} m)"));
    line_figure(
        "Tow chart: towing depth against cable out",
        "cable out (unstretched) [m]",
        "depth below the ship's tow point [m]",
        &series,
        &marks,
        &label,
    )
}

/// Caption for [`tow_chart`].
pub fn tow_chart_caption(curves: &[ChartCurve], marked_length: Option<f64>) -> String {
    let mark = marked_length.map_or(String::new(), |l| {
        format!(" Dots: the cable's own length, {l} m.")
    });
    format!(
        "Towing depth below the ship's tow point against cable out, quasi-static (MODEL.md §9), one line per envelope \
         speed with the towfish force of its conditions ({}).{mark} Read the cable length for a depth across at that depth; \
         the lines flatten towards the slope sin φ_c as the cable approaches its critical angle, and faster tows need far \
         more cable for the same depth.",
        curves
            .iter()
            .map(|c| format!(
                "{} m/s: f_cx = {:.1} N, f_cz = {:.0} N",
                speed_text(c.speed.speed),
                c.speed.f_cx,
                c.speed.f_cz
            ))
            .collect::<Vec<_>>()
            .join("; ")
    )
}

/// One cable's shape with the ship's tow point at the origin: (x, z) per point, x forward of
/// the tow point (the towfish is aft: x < 0), z the height relative to it (below: z < 0).
pub fn shape_from_ship(points: &[CablePoint]) -> Vec<(f64, f64)> {
    let top = points.last().copied();
    top.map_or_else(Vec::new, |top| {
        points
            .iter()
            .map(|p| (p.layback - top.layback, p.depth - top.depth))
            .collect()
    })
}

/// Cable shapes behind the ship at one speed, one line per length (each `shapes[i]` from the
/// towfish up to the ship), the towfish dotted at each lower end.
pub fn cable_shapes(speed: &TowSpeed, shapes: &[Vec<CablePoint>]) -> Result<String, FigureError> {
    let series: Vec<Series> = shapes
        .iter()
        .map(|s| {
            let l = s.last().map_or(0.0, |p| p.arc_length);
            Series::solid(format!("{l} m out"), shape_from_ship(s))
        })
        .collect();
    line_figure(
        &format!("Cable shapes at {} m/s", speed_text(speed.speed)),
        "forward of the ship's tow point [m] (ship moving to the right)",
        "height relative to the ship's tow point [m]",
        &series,
        &lower_end_marks(&series),
        "towfish",
    )
}

/// A dot at each series' first point (a cable's lower end, the towfish), in its colour.
pub(super) fn lower_end_marks(series: &[Series]) -> Vec<(f64, f64, usize)> {
    series
        .iter()
        .enumerate()
        .filter_map(|(i, s)| s.points.first().map(|&(x, z)| (x, z, i)))
        .collect()
}

/// Caption for [`cable_shapes`].
pub fn cable_shapes_caption(speed: &TowSpeed, critical_angle_deg: f64) -> String {
    format!(
        "The cable from the towfish (dots) up to the ship's tow point (the origin, top right) at {} m/s for three cable \
         lengths, quasi-static (MODEL.md §9; the axes are not to the same scale). The cable leaves the towfish \
         steeply (the towfish's net weight dominates its drag) and straightens towards the critical angle φ_c = {:.2}° \
         above the horizontal, where the cable's weight and normal drag balance; the layback grows faster than the depth \
         as cable is paid out.",
        speed_text(speed.speed),
        critical_angle_deg
    )
}
