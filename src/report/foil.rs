//! The report section of a foil table against the paper's linear foil (MODEL.md §8): the
//! section coefficients, the capacity per condition, both feasible regions on one map and what
//! the difference does to the placement and the elevator size.

use super::ReportError;
use super::document::Document;
use super::fmt::f;
use super::tables;
use crate::analysis::{ConditionSummary, PlaceReport, place};
use crate::figures::{
    RegionComparison, RegionMapOptions, foil_curves, foil_figure, foil_figure_caption,
    foil_table_name, region_is_empty, region_map_with, speed_text,
};
use crate::model::ElevatorFoil;
use crate::placement::PlacementStatus;
use crate::problem::Problem;
use crate::statics::Balance;

/// The section's heading for a problem with a foil table (`None` for the linear foil).
pub fn foil_section_title(p: &Problem) -> Option<String> {
    foil_table_name(p).map(|name| format!("Paper's linear foil vs {name}"))
}

/// `p` with the paper's linear foil in place of its table: the slopes C_Lδ = 0.11/deg and
/// C_Dδ = 0.065/deg of the built-in kim2020 problem (Kim et al. 2020, Table 2, MODEL.md §8), everything
/// else (area, count, δ_max, lever arm, envelope, box) as in `p`.
pub fn paper_linear_problem(p: &Problem) -> Problem {
    let paper = crate::problem::kim2020().elevators;
    let mut q = p.clone();
    q.elevators.foil = ElevatorFoil::Linear;
    q.elevators.lift_slope = paper.lift_slope;
    q.elevators.drag_slope = paper.drag_slope;
    q
}

/// "Paper's linear foil vs <table>", when the problem's elevators use a table; nothing for the
/// linear foil.
pub fn foil_section(
    doc: &mut Document,
    p: &Problem,
    placed: &PlaceReport,
) -> Result<(), ReportError> {
    let (Some(title), ElevatorFoil::Table { chord, .. }) =
        (foil_section_title(p), &p.elevators.foil)
    else {
        return Ok(());
    };
    let name = foil_table_name(p).unwrap_or_default();
    let lp = paper_linear_problem(p);
    let linear = place(&lp, None)?;
    let e = &lp.elevators;
    let curves = foil_curves(p, e.lift_slope, e.drag_slope).expect("a table foil has curves");
    let (kl, kd) = curves.linear_slopes_per_deg;
    let dmax = e.delta_max.to_degrees();
    doc.heading(1, title);
    doc.para(format!(
        "The paper models each elevator as linear in its deflection, C_L = C_Lδ·α and C_D = C_Dδ·α with the paper's slopes \
         C_Lδ = {kl}/deg and C_Dδ = {kd}/deg (Kim et al. 2020, Table 2, MODEL.md §8; the built-in kim2020 problem), up to δ_max = {}°, \
         where C_L = {}. This problem's elevators use the {name} table at chord {} m instead (Re = u·c/ν, ν = {:e} m²/s), \
         which stalls. Below, the same vehicle, envelope and placement box with the paper's linear slopes in place of the \
         table: the linear capacity is n·l_e·½ρsu²·C_Lδ·δ_max, the table's n·l_e·½ρsu²·C_L,u at δ_u = min(δ_max, α_s).",
        f(dmax, 0),
        f(kl * dmax, 2),
        chord,
        p.water.kinematic_viscosity
    ));
    doc.figure(
        "foil_coefficients.svg",
        foil_figure(&curves)?,
        foil_figure_caption(&curves),
    );
    doc.table(tables::foil_capacity_table(placed, &linear));
    let opts = RegionMapOptions {
        compare: Some(RegionComparison {
            label: "all held (linear foil)".into(),
            balances: Balance::of_envelope(&lp),
        }),
        ..RegionMapOptions::default()
    };
    doc.figure(
        "foil_region_map.svg",
        region_map_with(p, placed, &opts)?,
        region_caption(p, placed, &lp, &linear, &name),
    );
    doc.para(conclusion(placed, &linear, &name, dmax));
    Ok(())
}

fn region_caption(
    p: &Problem,
    placed: &PlaceReport,
    lp: &Problem,
    linear: &PlaceReport,
    name: &str,
) -> String {
    let table = if region_is_empty(p, placed) {
        format!(
            "with the {name} table no placement in view holds all {} conditions, so nothing is shaded",
            placed.conditions.len()
        )
    } else {
        format!(
            "shaded: where the {name} table holds all {} conditions",
            placed.conditions.len()
        )
    };
    let lin = if region_is_empty(lp, linear) {
        "the paper's linear foil holds them nowhere in view either".to_string()
    } else {
        format!(
            "dashed grey: the edge of the region where the paper's linear foil holds them (best worst-case margin {} N·m \
             in the box)",
            f(linear.max_margin.best_margin_nm, 2)
        )
    };
    format!(
        "The feasible region of both foils in the (r_cx, x_g) plane for {} at h_c = {:.3} m, z_g = {:.3} m. Thin lines: \
         each condition's band edges with the table; {table}; {lin}; the other marks as in the feasible-region map. Look at \
         how much of the linear foil's region the table keeps.",
        p.name, p.tow.h_c, p.vehicle.z_g
    )
}

/// "the ±50 N·m disturbances at 1.2 m/s (`a`, `b`)" when the conditions share a speed and a
/// disturbance size, else their names.
fn describe(names: &[String], conditions: &[ConditionSummary]) -> String {
    let code = names
        .iter()
        .map(|n| format!("`{n}`"))
        .collect::<Vec<_>>()
        .join(", ");
    let cs: Vec<&ConditionSummary> = names
        .iter()
        .filter_map(|n| conditions.iter().find(|c| &c.name == n))
        .collect();
    let Some(first) = cs.first() else {
        return code;
    };
    let size = first.disturbance_nm.abs();
    if cs.len() != names.len()
        || size == 0.0
        || cs
            .iter()
            .any(|c| c.speed_mps != first.speed_mps || c.disturbance_nm.abs() != size)
    {
        return code;
    }
    let (pos, neg) = (
        cs.iter().any(|c| c.disturbance_nm > 0.0),
        cs.iter().any(|c| c.disturbance_nm < 0.0),
    );
    let sign = match (pos, neg) {
        (true, true) => "±",
        (true, false) => "+",
        _ => "−",
    };
    let plural = if cs.len() > 1 { "s" } else { "" };
    format!(
        "the {sign}{size} N·m disturbance{plural} at {} m/s ({code})",
        speed_text(first.speed_mps)
    )
}

/// A range of numbers as "a–b" (or "a" when they print the same) with `d` decimals.
fn range(lo: f64, hi: f64, d: usize) -> String {
    let (a, b) = (f(lo, d), f(hi, d));
    if a == b { a } else { format!("{a}–{b}") }
}

fn conclusion(t: &PlaceReport, l: &PlaceReport, name: &str, dmax: f64) -> String {
    let ratios: Vec<f64> = t
        .conditions
        .iter()
        .zip(&l.conditions)
        .map(|(a, b)| 100.0 * a.capacity_nm / b.capacity_nm)
        .collect();
    let fold = |v: &mut dyn Iterator<Item = f64>| {
        v.fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), x| {
            (lo.min(x), hi.max(x))
        })
    };
    let (rlo, rhi) = fold(&mut ratios.iter().copied());
    let by_speed = |pick: fn(f64, f64) -> bool| {
        let mut best = 0;
        for (i, c) in t.conditions.iter().enumerate() {
            if pick(c.speed_mps, t.conditions[best].speed_mps) {
                best = i;
            }
        }
        best
    };
    let (slow, fast) = (by_speed(|a, b| a < b), by_speed(|a, b| a > b));
    let at = |i: usize| {
        format!(
            "{} N·m against {} N·m at {} m/s",
            f(t.conditions[i].capacity_nm, 2),
            f(l.conditions[i].capacity_nm, 2),
            speed_text(t.conditions[i].speed_mps)
        )
    };
    let speeds = if slow == fast {
        at(slow)
    } else {
        format!("{}, {}", at(slow), at(fast))
    };
    let foil_range = |g: fn(&crate::analysis::FoilSummary) -> f64| {
        fold(&mut t.conditions.iter().filter_map(|c| c.foil.as_ref()).map(g))
    };
    let (slo, shi) = foil_range(|s| s.stall_deg);
    let (ulo, uhi) = foil_range(|s| s.usable_deflection_deg);
    let (m, lm) = (&t.max_margin, &l.max_margin);
    let req = t.required_margin_nm;
    let linear_best = format!(
        "the linear foil keeps {} N·m there",
        f(lm.best_margin_nm, 2)
    );
    let placement = match m.status {
        PlacementStatus::Infeasible => {
            let (who, verb) = if m.unmeetable.is_empty() {
                let verb = if m.binding.len() > 1 {
                    "cannot be held together anywhere in the box"
                } else {
                    "cannot be held anywhere in the box"
                };
                (&m.binding, verb)
            } else {
                (&m.unmeetable, "cannot be held anywhere in the box")
            };
            format!(
                "{} {verb} (best worst-case margin {} N·m; {linear_best})",
                describe(who, &t.conditions),
                f(m.best_margin_nm, 2)
            )
        }
        PlacementStatus::BelowRequiredMargin => format!(
            "every condition is held, but the best placement keeps only {} N·m of the required {req} N·m ({linear_best})",
            f(m.best_margin_nm, 2)
        ),
        PlacementStatus::Feasible => format!(
            "the best placement still keeps {} N·m, above the required {req} N·m ({linear_best})",
            f(m.best_margin_nm, 2)
        ),
    };
    let (a, la) = (&t.minimum_area, &l.minimum_area);
    let verb = if a.area_ratio > 1.0 {
        "restore"
    } else {
        "would still keep"
    };
    let capitalised = {
        let mut c = placement.chars();
        c.next()
            .map(|h| h.to_uppercase().collect::<String>() + c.as_str())
            .unwrap_or_default()
    };
    format!(
        "**Conclusion.** With the {name} table the elevators keep {} % of the linear model's capacity ({speeds}): the foil \
         stalls at α_s = {}°, so only δ_u = {}° of the {}° of deflection adds lift. {capitalised}. With the placement free \
         in the box, elevators of {} m² each ({}×) {verb} {req} N·m at every condition, chord and so Re held (the linear \
         foil would need {} m², {}×).",
        range(rlo, rhi, 0),
        range(slo, shi, 1),
        range(ulo, uhi, 1),
        f(dmax, 0),
        f(a.area_m2, 4),
        f(a.area_ratio, 2),
        f(la.area_m2, 4),
        f(la.area_ratio, 2)
    )
}
