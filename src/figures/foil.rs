//! Section coefficients of the elevators' foil table against the paper's linear model
//! (MODEL.md section 8): C_L(α) above, C_D(α) below, one line per envelope Reynolds number.

use super::series::validate;
use super::time_series::{Panel, two_panels};
use super::{FigureError, Series};
use crate::foil::reynolds_number;
use crate::model::ElevatorFoil;
use crate::problem::Problem;

/// The stall of one Reynolds number's section, marked on its lines.
#[derive(Debug, Clone, PartialEq)]
pub struct StallMark {
    pub reynolds: f64,
    /// The envelope speed that gives this Reynolds number, m/s.
    pub speed_mps: f64,
    /// α_s, deg.
    pub alpha_deg: f64,
    /// C_L(α_s), C_D(α_s).
    pub lift: f64,
    pub drag: f64,
}

/// What the foil figure draws: α in degrees on [0, δ_max]. `lift` and `drag` hold one line per
/// distinct envelope Reynolds number (ascending), then the paper's linear model (dashed);
/// `stalls[i]` belongs to line `i` (a stall beyond δ_max is not marked and has no entry).
#[derive(Debug, Clone, PartialEq)]
pub struct FoilCurves {
    /// The table's name for titles: "NACA 0018" for the built-in table, else its file name.
    pub table: String,
    pub lift: Vec<Series>,
    pub drag: Vec<Series>,
    /// (line index, stall).
    pub stalls: Vec<(usize, StallMark)>,
    /// The linear model's C_Lδ and C_Dδ, 1/deg.
    pub linear_slopes_per_deg: (f64, f64),
}

/// The name of a problem's foil table as the report gives it (`None` for the linear foil).
pub fn foil_table_name(problem: &Problem) -> Option<String> {
    let ElevatorFoil::Table { table, .. } = &problem.elevators.foil else {
        return None;
    };
    let name = if table.name == "naca0018" {
        "NACA 0018".into()
    } else {
        std::path::Path::new(&table.name)
            .file_name()
            .map_or(table.name.clone(), |n| n.to_string_lossy().into_owned())
    };
    Some(match table.finite_span {
        None => name,
        Some((a, e)) => format!("{name} (finite span A = {a}, e = {e})"),
    })
}

/// "Re 126 050 (1.2 m/s)": the Reynolds number in groups of three digits and its speed.
pub fn reynolds_label(reynolds: f64, speed: f64) -> String {
    let digits = format!("{:.0}", reynolds);
    let mut grouped = String::new();
    for (i, c) in digits.chars().enumerate() {
        if i > 0 && (digits.len() - i) % 3 == 0 {
            grouped.push(' ');
        }
        grouped.push(c);
    }
    format!("Re {grouped} ({} m/s)", speed_text(speed))
}

/// A speed with at least one decimal: "1.2", "2.0", "1.25".
pub fn speed_text(speed: f64) -> String {
    if (speed * 10.0).round() == speed * 10.0 {
        format!("{speed:.1}")
    } else {
        format!("{speed}")
    }
}

/// The curves of [`foil_figure`] for `problem`'s foil table at each distinct envelope Reynolds
/// number, beside the linear model C_L = `lift_slope`·α, C_D = `drag_slope`·α (per rad);
/// `None` when the problem's elevators are linear.
pub fn foil_curves(problem: &Problem, lift_slope: f64, drag_slope: f64) -> Option<FoilCurves> {
    let table = foil_table_name(problem)?;
    let ElevatorFoil::Table { chord, .. } = &problem.elevators.foil else {
        return None;
    };
    let nu = problem.water.kinematic_viscosity;
    let dmax = problem.elevators.delta_max;
    let mut speeds: Vec<(f64, f64)> = problem
        .envelope
        .iter()
        .map(|c| (reynolds_number(c.speed, *chord, nu), c.speed.abs()))
        .collect();
    speeds.sort_by(|a, b| a.0.total_cmp(&b.0));
    speeds.dedup_by(|a, b| a.0 == b.0);
    let (mut lift, mut drag, mut stalls) = (Vec::new(), Vec::new(), Vec::new());
    for (i, &(re, u)) in speeds.iter().enumerate() {
        let s = problem
            .elevators
            .section(u, nu)
            .expect("a table foil has sections");
        let alphas: Vec<f64> = s
            .alpha
            .iter()
            .copied()
            .filter(|&a| a < dmax)
            .chain([dmax])
            .collect();
        let curve = |f: &dyn Fn(f64) -> f64| -> Vec<(f64, f64)> {
            alphas.iter().map(|&a| (a.to_degrees(), f(a))).collect()
        };
        let label = reynolds_label(re, u);
        lift.push(Series::solid(label.clone(), curve(&|a| s.lift(a))));
        drag.push(Series::solid(label, curve(&|a| s.drag(a))));
        if let Ok(st) = s.stall()
            && st.angle <= dmax
        {
            stalls.push((
                i,
                StallMark {
                    reynolds: re,
                    speed_mps: u,
                    alpha_deg: st.angle.to_degrees(),
                    lift: st.lift,
                    drag: s.drag(st.angle),
                },
            ));
        }
    }
    // Per degree, rounded off the per-radian round trip (0.11/deg, not 0.11000000000000001).
    let per_deg = (
        (lift_slope.to_radians() * 1e9).round() / 1e9,
        (drag_slope.to_radians() * 1e9).round() / 1e9,
    );
    let degrees: Vec<f64> = (0..=dmax.to_degrees().ceil() as usize)
        .map(|d| (d as f64).min(dmax.to_degrees()))
        .collect();
    let line = |k: f64| degrees.iter().map(|&d| (d, k * d)).collect::<Vec<_>>();
    lift.push(Series::dashed(
        format!("linear (paper): C_L = {}/deg · α", per_deg.0),
        line(per_deg.0),
    ));
    drag.push(Series::dashed(
        format!("linear (paper): C_D = {}/deg · α", per_deg.1),
        line(per_deg.1),
    ));
    Some(FoilCurves {
        table,
        lift,
        drag,
        stalls,
        linear_slopes_per_deg: per_deg,
    })
}

/// The lift coefficient C_L(α) (top) and the drag coefficient C_D(α) (bottom) of the foil
/// table at each envelope Reynolds number, with each stall angle α_s marked by a dot, beside
/// the paper's linear model (dashed), 800×640 px and the legend strip below. The reader should look at how far the
/// dashed line climbs above the table past α_s, and how much more drag the table gives there.
pub fn foil_figure(c: &FoilCurves) -> Result<String, FigureError> {
    let title = format!("Paper's linear foil vs {}", c.table);
    validate(&title, &c.lift)?;
    validate(&title, &c.drag)?;
    let x_range = (
        0.0,
        c.lift
            .iter()
            .flat_map(|s| s.points.last())
            .map(|p| p.0)
            .fold(1.0, f64::max),
    );
    let marks = |f: fn(&StallMark) -> f64| -> Vec<(f64, f64, usize)> {
        c.stalls
            .iter()
            .map(|(i, m)| (m.alpha_deg, f(m), *i))
            .collect()
    };
    let (lift_marks, drag_marks) = (marks(|m| m.lift), marks(|m| m.drag));
    two_panels(
        &Panel {
            title: Some(&title),
            x_desc: None,
            y_desc: "lift coefficient C_L [-]",
            x_range,
            series: &c.lift,
            marks: &lift_marks,
            marks_label: "stall α_s",
        },
        &Panel {
            title: None,
            x_desc: Some("α = δ [deg]"),
            y_desc: "drag coefficient C_D [-]",
            x_range,
            series: &c.drag,
            marks: &drag_marks,
            marks_label: "stall α_s",
        },
    )
}

/// Caption for [`foil_figure`].
pub fn foil_figure_caption(c: &FoilCurves) -> String {
    let stalls: Vec<String> = c
        .stalls
        .iter()
        .map(|(_, m)| {
            format!(
                "{:.1}° at {}",
                m.alpha_deg,
                reynolds_label(m.reynolds, m.speed_mps)
            )
        })
        .collect();
    format!(
        "Lift coefficient C_L (top) and drag coefficient C_D (bottom) against α = δ [deg] of the {} table at the envelope's \
         Reynolds numbers (solid, dots at the stall angle α_s: {}), beside the paper's linear model C_L = {}/deg·α, C_D = \
         {}/deg·α (dashed). Look at how far the dashed line climbs above the table past α_s, where the real foil gives no \
         more lift but more and more drag.",
        c.table,
        stalls.join(", "),
        c.linear_slopes_per_deg.0,
        c.linear_slopes_per_deg.1
    )
}
