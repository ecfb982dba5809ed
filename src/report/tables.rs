//! The tables every output shares — the CLI's terminal tables and the report's — built once
//! from the analyses' results, so the two can never disagree.

pub use super::columns::{Column, Columns, TableData};
use super::fmt::{f, iv, ts};
use crate::analysis::{
    CableSummary, CaseEntry, ConditionCable, ConditionSummary, FoilSummary, IntegrationSummary,
    MetricsSummary, MotionSummary, PlaceReport, PointCases, RollEntry, ScenarioRun, SeaRunSummary,
    StabilitySummary, StepVerdict, TowPoint, TowReport,
};
use crate::dynamics::SettlingStatus;
use crate::placement::{AreaResult, ConditionMargin, MaxMarginResult};
use crate::tuning::{RollScenarioPerformance, RollTuneReport, ScenarioPerformance, TuneReport};

/// Speed, forces, capacity and zero-elevator line per condition (MODEL.md §3); with a foil
/// table also its Reynolds number, stall angle, usable deflection and lift (MODEL.md §8). The
/// paper's analytic limits are [`limits_table`] (one table of both was too wide to read).
pub fn capacity_table(r: &PlaceReport) -> TableData {
    let foil = r.conditions.iter().any(|c| c.foil.is_some());
    let of_foil = |g: fn(&FoilSummary) -> String| {
        move |c: &&ConditionSummary| c.foil.as_ref().map_or("-".into(), g)
    };
    Columns::<&ConditionSummary>::new()
        .col("condition", |c| c.name.clone())
        .col("u [m/s]", |c| f(c.speed_mps, 2))
        .col("f_cx [N]", |c| f(c.force_forward_n, 1))
        .col("θ_d [deg]", |c| f(c.pitch_target_deg, 1))
        .col("M_d [N·m]", |c| f(c.disturbance_nm, 1))
        .col("M_e,max [N·m]", |c| f(c.capacity_nm, 3))
        .col_if(foil, "Re", of_foil(|s| f(s.reynolds, 0)))
        .col_if(foil, "α_s [deg]", of_foil(|s| f(s.stall_deg, 2)))
        .col_if(
            foil,
            "δ_u [deg]",
            of_foil(|s| f(s.usable_deflection_deg, 2)),
        )
        .col_if(foil, "C_L,u", of_foil(|s| f(s.usable_lift_coefficient, 4)))
        .col("zero-elevator r_cx [m]", |c| {
            format!(
                "{:.6} + {:.4}·x_g",
                c.zero_line_rcx_at_cg_cb_m, c.zero_line_slope
            )
        })
        .table(&r.conditions)
}

/// The paper's analytic limits per condition (Kim et al. 2020, Eq. 7–9, generalised in
/// MODEL.md §3): the r_cx range with CG = CB, the x_g range with the towing point over CB,
/// and the r_cx ranges at the placement box's CG limits.
pub fn limits_table(r: &PlaceReport) -> TableData {
    Columns::<&ConditionSummary>::new()
        .col("condition", |c| c.name.clone())
        .col("r_cx at CG = CB [m]", |c| iv(&c.rcx_at_cg_cb_m))
        .col("x_g at r_cx = 0 [m]", |c| iv(&c.xg_at_rcx_zero_m))
        .col("r_cx at x_g,min [m]", |c| iv(&c.rcx_at_xg_min_m))
        .col("r_cx at x_g,max [m]", |c| iv(&c.rcx_at_xg_max_m))
        .table(&r.conditions)
}

/// Capacity per condition with the foil table (`table`) against the paper's linear foil
/// (`linear`, the same problem with C_Lδ·δ_max): M_e,max of each, the table's stall angle,
/// usable deflection and lift, and the share of the linear capacity the table keeps
/// (MODEL.md §8). Conditions are paired in order.
pub fn foil_capacity_table(table: &PlaceReport, linear: &PlaceReport) -> TableData {
    type Pair<'a> = (&'a ConditionSummary, &'a ConditionSummary);
    let foil =
        |g: fn(&FoilSummary) -> String| move |(t, _): &Pair| t.foil.as_ref().map_or("-".into(), g);
    Columns::<Pair>::new()
        .col("condition", |(t, _)| t.name.clone())
        .col("u [m/s]", |(t, _)| f(t.speed_mps, 2))
        .col("Re", foil(|s| f(s.reynolds, 0)))
        .col("linear M_e,max [N·m]", |(_, l)| f(l.capacity_nm, 2))
        .col("table M_e,max [N·m]", |(t, _)| f(t.capacity_nm, 2))
        .col("α_s [deg]", foil(|s| f(s.stall_deg, 2)))
        .col("δ_u [deg]", foil(|s| f(s.usable_deflection_deg, 2)))
        .col("C_L,u", foil(|s| f(s.usable_lift_coefficient, 4)))
        .col("table / linear", |(t, l)| {
            format!("{} %", f(100.0 * t.capacity_nm / l.capacity_nm, 1))
        })
        .table(table.conditions.iter().zip(&linear.conditions))
}

/// The named points under every condition (MODEL.md §4); with a foil table δ_trim stands
/// against δ_u and "beyond stall" marks |δ_trim| > δ_u.
pub fn case_table(r: &PlaceReport) -> TableData {
    let foil = r
        .points
        .iter()
        .any(|p| p.entries.iter().any(|e| e.usable_deflection_deg.is_some()));
    Columns::<(&PointCases, &CaseEntry)>::new()
        .col("point", |(pt, _)| pt.name.clone())
        .col("case", |(pt, _)| format!("({})", pt.case))
        .col("r_cx [m]", |(pt, _)| f(pt.r_cx_m, 4))
        .col("x_g [m]", |(pt, _)| f(pt.x_g_m, 4))
        .col("condition", |(_, e)| e.condition.clone())
        .col("M_trim [N·m]", |(_, e)| f(e.trim_moment_nm, 2))
        .col("δ_trim [deg]", |(_, e)| f(e.trim_elevator_deg, 2))
        .col_if(foil, "δ_u [deg]", |(_, e)| {
            e.usable_deflection_deg.map_or("-".into(), |du| f(du, 2))
        })
        .col("margin [N·m]", |(_, e)| f(e.margin_nm, 2))
        .col("margin [deg]", |(_, e)| f(e.margin_deg, 2))
        .col("holds", |(_, e)| match (e.holds, e.usable_deflection_deg) {
            (true, _) => "yes".into(),
            (false, Some(_)) => "NO: beyond stall".into(),
            (false, None) => "NO".into(),
        })
        .table(
            r.points
                .iter()
                .flat_map(|pt| pt.entries.iter().map(move |e| (pt, e))),
        )
}

/// Each condition's margin at the max-margin point.
pub fn margins_table(m: &MaxMarginResult, conditions: &[ConditionSummary]) -> TableData {
    let cable_of = |name: &str| {
        conditions
            .iter()
            .find(|c| c.name == name)
            .and_then(|c| c.cable.as_ref())
    };
    let cable = m.margins.iter().any(|c| cable_of(&c.condition).is_some());
    let of_cable = |g: fn(&ConditionCable) -> f64| {
        move |c: &&ConditionMargin| cable_of(&c.condition).map_or("—".into(), |k| f(g(k), 1))
    };
    Columns::<&ConditionMargin>::new()
        .col("condition", |c| c.condition.clone())
        .col("margin [N·m]", |c| f(c.margin_nm, 2))
        .col("margin [deg]", |c| f(c.margin_deg, 2))
        .col("δ_trim [deg]", |c| f(c.trim_elevator_deg, 2))
        .col("best alone [N·m]", |c| f(c.best_alone_nm, 2))
        .col("binding", |c| {
            if c.binding { "*".into() } else { String::new() }
        })
        .col_if(cable, "u [m/s]", |c| {
            let speed = conditions.iter().find(|k| k.name == c.condition);
            speed.map_or("—".into(), |k| f(k.speed_mps, 3))
        })
        .col_if(cable, "cable [m]", of_cable(|k| k.length_m))
        .col_if(cable, "depth [m]", of_cable(|k| k.depth_m))
        .col_if(cable, "layback [m]", of_cable(|k| k.layback_m))
        .table(&m.margins)
}

/// The smallest elevator: free in the box, then at each fixed placement.
pub fn area_table(r: &PlaceReport) -> TableData {
    let design = |g: fn(&crate::model::Design) -> f64, d| {
        move |(_, a): &(String, &AreaResult)| f(g(&a.placement.design), d)
    };
    let mut rows = vec![("free in the box".to_string(), &r.minimum_area)];
    for fa in &r.fixed_areas {
        let name = if fa.name == "given" {
            "fixed at the file's design".to_string()
        } else {
            format!("fixed at {}", fa.name)
        };
        rows.push((name, &fa.minimum_area));
    }
    Columns::<(String, &AreaResult)>::new()
        .col("placement", |(name, _)| name.clone())
        .col("r_cx [m]", design(|d| d.r_cx, 5))
        .col("x_g [m]", design(|d| d.x_g, 5))
        .col("h_c [m]", design(|d| d.h_c, 4))
        .col("z_g [m]", design(|d| d.z_g, 4))
        .col("area each [m²]", |(_, a)| f(a.area_m2, 6))
        .col("× current", |(_, a)| f(a.area_ratio, 3))
        .col("worst margin [N·m]", |(_, a)| {
            f(a.placement.worst_margin_nm, 2)
        })
        .table(rows)
}

/// The roll statics per condition at the max-margin placement and the pitch capacity the roll
/// reserve gives up there (MODEL.md §11); "—" where the roll is statically unstable (K_φ ≤ 0)
/// or not oscillatory (|ζ| ≥ 1).
pub fn roll_table(r: &PlaceReport) -> TableData {
    let opt = |x: Option<f64>, decimals| x.map_or_else(|| "—".into(), |v| f(v, decimals));
    Columns::<&RollEntry>::new()
        .col("condition", |e| e.statics.condition.clone())
        .col("K_φ [N·m/rad]", |e| f(e.statics.stiffness, 2))
        .col("I_eff [kg·m²]", |e| f(e.statics.inertia, 3))
        .col("ω_φ [rad/s]", move |e| {
            opt(e.statics.natural_frequency, 3)
        })
        .col("f_φ [Hz]", move |e| opt(e.natural_frequency_hz, 3))
        .col("ζ", move |e| opt(e.statics.damping_ratio, 3))
        .col("ω_d [rad/s]", move |e| opt(e.statics.damped_frequency, 3))
        .col("reserve costs [N·m]", |e| f(e.capacity_given_up_nm, 2))
        .table(&r.roll.conditions)
}

/// Per-scenario metrics and linear stability (MODEL.md §6).
pub fn scenarios_table(runs: &[ScenarioRun]) -> TableData {
    let stall = runs.iter().any(|r| r.metrics.stalled_time_s.is_some());
    Columns::<&ScenarioRun>::new()
        .col("scenario", |r| r.header.name.clone())
        .col("mode", |r| r.header.kind.name().to_string())
        .col("r_cx [m]", |r| f(r.r_cx_m, 5))
        .col("x_g [m]", |r| f(r.x_g_m, 3))
        .col("horizon [s]", |r| f(r.horizon_s, 0))
        .col("t_s [s]", |r| settling_text(&r.metrics))
        .col("peak [deg]", |r| f(r.metrics.peak_deviation_deg, 3))
        .col("final θ [deg]", |r| f(r.metrics.final_pitch_deg, 4))
        .col("IAE [deg·s]", |r| f(r.metrics.iae_deg_s, 2))
        .col("saturated [s]", |r| f(r.metrics.saturated_time_s, 1))
        .col_if(stall, "past stall [s]", |r| {
            r.metrics.stalled_time_s.map_or("-".into(), |t| f(t, 1))
        })
        .col("final δ [deg]", |r| f(r.metrics.final_elevator_deg, 2))
        .cols(stability_columns(|r: &&ScenarioRun| &r.stability))
        .cols(integration_column(runs, |r| &r.integration))
        .table(runs)
}

/// A last column, "fixed step", of each row's [`integration_note`] when any of `rows` has
/// one (`integration` gives a row's).
pub fn integration_column<'a, T>(
    rows: &[T],
    integration: fn(&T) -> &IntegrationSummary,
) -> Option<Column<'a, &'a T>> {
    rows.iter()
        .any(|r| !integration_note(integration(r)).is_empty())
        .then(|| Column::new("fixed step", move |r: &&T| integration_note(integration(r))))
}

/// The linear-loop columns of a scenario row, the [`stability_cells`] of `stability`.
pub fn stability_columns<'a, R: 'a>(stability: fn(&R) -> &StabilitySummary) -> [Column<'a, R>; 4] {
    Column::group(
        ["linear loop", "decay [1/s]", "ζ_min", "ω at ζ_min [rad/s]"],
        move |r: &R| stability_cells(stability(r)),
    )
}

/// The linear-loop cells of a scenario row: verdict, slowest decay rate, least damping ratio
/// and its natural frequency ("no unsaturated trim" and dashes without a trim).
pub fn stability_cells(s: &StabilitySummary) -> [String; 4] {
    match s {
        StabilitySummary::Linearised {
            stable,
            decay_rate_per_s,
            least_damped,
            ..
        } => [
            if *stable { "stable" } else { "UNSTABLE" }.into(),
            format!("{decay_rate_per_s:.4}"),
            format!("{:.3}", least_damped.damping_ratio),
            format!("{:.3}", least_damped.natural_frequency_rad_per_s),
        ],
        StabilitySummary::NoTrim { .. } => [
            "no unsaturated trim".into(),
            "-".into(),
            "-".into(),
            "-".into(),
        ],
    }
}

/// The settling cell: the time, "not settled", "chattering" with its reversals, or a
/// departure with the time the run ended.
pub fn settling_text(m: &MetricsSummary) -> String {
    match (m.settling_status, m.ended_s) {
        (SettlingStatus::Chattering, _) if m.elevator_reversals > 0 => {
            format!("chattering ({} reversals)", m.elevator_reversals)
        }
        (SettlingStatus::Chattering, _) => "chattering".into(),
        (s, Some(t)) if s.is_departure() => format!("{} at {t:.2} s", s.as_str()),
        _ => ts(m.settling_time_s),
    }
}

/// One line on a linearised closed loop.
pub fn stability_text(s: &StabilitySummary) -> String {
    match s {
        StabilitySummary::Linearised {
            stable,
            decay_rate_per_s,
            least_damped,
            ..
        } => format!(
            "{}, decay {:.4}/s, ζ_min {:.3} at {:.3} rad/s",
            if *stable { "stable" } else { "UNSTABLE" },
            decay_rate_per_s,
            least_damped.damping_ratio,
            least_damped.natural_frequency_rad_per_s
        ),
        StabilitySummary::NoTrim { .. } => "no unsaturated trim".into(),
    }
}

/// A warning when a fixed-step run's step does not resolve the loop's fastest mode (nothing
/// for the adaptive integrator, whose error control does).
pub fn integration_note(i: &IntegrationSummary) -> String {
    match i {
        IntegrationSummary::FixedStep {
            max_eigenvalue_times_dt: z,
            estimated_at,
            verdict,
            ..
        } => match (*verdict, estimated_at.as_str()) {
            (StepVerdict::TooStiff, estimated_at) => format!(
                "TOO STIFF for dt (|λ|·dt = {z:.1} at the {estimated_at}): reduce --dt or drop --fixed-step"
            ),
            (StepVerdict::Coarse, estimated_at) => format!(
                "dt too coarse (|λ|·dt = {z:.2} at the {estimated_at}): expect visible error, drop --fixed-step"
            ),
            (StepVerdict::Fine, _) => String::new(),
        },
        IntegrationSummary::Adaptive { .. } => String::new(),
    }
}

/// The paper's and the tuned gains, scenario by scenario.
pub fn tuning_table(t: &TuneReport) -> TableData {
    let z = |x: Option<f64>| x.map_or("-".into(), |v| f(v, 3));
    Columns::<(&ScenarioPerformance, &ScenarioPerformance)>::new()
        .col("scenario", |(a, _)| a.scenario.clone())
        .col("paper t_s [s]", |(a, _)| ts(a.settling_time_s))
        .col("paper peak [deg]", |(a, _)| f(a.peak_deviation_deg, 3))
        .col("paper saturated [s]", |(a, _)| f(a.saturated_time_s, 2))
        .col("paper ζ", move |(a, _)| z(a.damping_ratio))
        .col("tuned t_s [s]", |(_, b)| ts(b.settling_time_s))
        .col("tuned peak [deg]", |(_, b)| f(b.peak_deviation_deg, 3))
        .col("tuned saturated [s]", |(_, b)| f(b.saturated_time_s, 2))
        .col("tuned ζ", move |(_, b)| z(b.damping_ratio))
        .table(t.paper.scenarios.iter().zip(&t.tuned.scenarios))
}

/// The file's (the paper's: no roll control) and the tuned roll gains, roll scenario by roll
/// scenario (MODEL.md §11): settling time, peak and final heel, roll-mode damping ratio and
/// the linearised loop's largest Re λ.
pub fn roll_tuning_table(r: &RollTuneReport) -> TableData {
    let z = |x: Option<f64>| x.map_or("-".into(), |v| f(v, 3));
    let re = |x: Option<f64>| x.map_or("-".into(), |v| format!("{v:+.4}"));
    Columns::<(&RollScenarioPerformance, &RollScenarioPerformance)>::new()
        .col("scenario", |(a, _)| a.scenario.clone())
        .col("paper t_s [s]", |(a, _)| ts(a.settling_time_s))
        .col("paper peak [deg]", |(a, _)| f(a.peak_deviation_deg, 3))
        .col("paper final [deg]", |(a, _)| f(a.final_deviation_deg, 3))
        .col("paper roll ζ", move |(a, _)| z(a.damping_ratio))
        .col("tuned t_s [s]", |(_, b)| ts(b.settling_time_s))
        .col("tuned peak [deg]", |(_, b)| f(b.peak_deviation_deg, 3))
        .col("tuned final [deg]", |(_, b)| f(b.final_deviation_deg, 3))
        .col("tuned roll ζ", move |(_, b)| z(b.damping_ratio))
        .col("tuned max Re λ [1/s]", move |(_, b)| re(b.max_real_per_s))
        .table(r.paper.scenarios.iter().zip(&r.tuned.scenarios))
}

/// The cable in one line: "d = 0.017 m, w = 8.5022 N/m in water, C_n = 1.5 (on d), C_t = 0.01
/// (on πd), inextensible" (or "EA = 1e8 N"), with the winch and breaking load when given.
pub fn cable_text(c: &CableSummary) -> String {
    let mut out = format!(
        "d = {} m, w = {:.4} N/m in water, C_n = {} (on d), C_t = {} (on πd), {}",
        c.diameter_m,
        c.weight_in_water_npm,
        c.normal_drag_coefficient,
        c.tangential_drag_coefficient,
        c.axial_stiffness_n
            .map_or("inextensible".to_string(), |ea| format!("EA = {ea:e} N")),
    );
    if let Some(max) = c.max_length_m {
        out.push_str(&format!(", {max} m on the winch"));
    }
    if let Some(b) = c.breaking_load_n {
        out.push_str(&format!(", breaking load {b} N"));
    }
    out
}

/// The tow points (MODEL.md §9): speed, cable out, depth, layback, tensions and angles.
pub fn tow_table(r: &TowReport) -> TableData {
    let sf = r.points.iter().any(|p| p.safety_factor.is_some());
    let stretch = r.cable.axial_stiffness_n.is_some();
    Columns::<&TowPoint>::new()
        .col("conditions", |p| {
            if p.conditions.is_empty() {
                "—".to_string()
            } else {
                p.conditions.join(", ")
            }
        })
        .col("speed [m/s]", |p| f(p.speed_mps, 3))
        .col("f_cx [N]", |p| f(p.force_forward_n, 1))
        .col("cable [m]", |p| f(p.length_m, 2))
        .col("depth [m]", |p| f(p.depth_m, 2))
        .col("layback [m]", |p| f(p.layback_m, 2))
        .col("T top [N]", |p| f(p.top_tension_n, 0))
        .col("φ top [deg]", |p| f(p.top_angle_deg, 2))
        .col("φ towfish [deg]", |p| f(p.towfish_angle_deg, 2))
        .col("φ_c [deg]", |p| f(p.critical_angle_deg, 2))
        .col_if(stretch, "stretch [m]", |p| f(p.stretch_m, 3))
        .col_if(sf, "safety factor", |p| {
            p.safety_factor.map_or("—".into(), |s| f(s, 2))
        })
        .col("status", |p| p.status.as_str().replace('_', " "))
        .table(&r.points)
}

/// A cable run's ship motion in a few words: "calm", "1.00 m, 8.0 s" (regular heave amplitude
/// and period), "ss4 H_s 1.88 m T_p 8.8 s" (a sea state; "… γ 1.00 (DNV)" when its γ is
/// DNV-RP-C205's).
pub fn motion_text(m: &MotionSummary) -> String {
    match m {
        MotionSummary::Calm => "calm".into(),
        MotionSummary::Regular {
            amplitude_m,
            period_s,
        } => format!("{} m, {} s", f(*amplitude_m, 2), f(*period_s, 1)),
        MotionSummary::SeaState {
            name,
            significant_height_m,
            peak_period_s,
            gamma,
            gamma_rule,
            ..
        } => format!(
            "{name} H_s {} m T_p {} s{}",
            f(*significant_height_m, 2),
            f(*peak_period_s, 1),
            match gamma_rule {
                Some(_) => format!(" γ {} (DNV)", f(*gamma, 2)),
                None => String::new(),
            }
        ),
    }
}

/// The realised H_m0 = 4√(Σ a²/2) of a sea-state run's record, "—" for calm water or a regular
/// heave.
pub fn realised_height_text(m: &MotionSummary) -> String {
    match m {
        MotionSummary::SeaState {
            realised_height_m, ..
        } => f(*realised_height_m, 2),
        _ => "—".into(),
    }
}

/// The cable runs (MODEL.md §10): motion, speed, cable, pitch and depth statistics after the
/// warm-up, tension ranges at both ends, slack, saturation and stall times, status. With
/// `realised`, a column of the realised H_m0 after the motion.
pub fn sea_table(runs: &[SeaRunSummary], realised: bool) -> TableData {
    fn range(lo: f64, hi: f64) -> String {
        format!("{}–{}", f(lo, 0), f(hi, 0))
    }
    // A run that stopped before its warm-up ended has no statistics.
    let stat = |head: &'static str, cell: fn(&SeaRunSummary) -> String| {
        Column::new(head, move |r: &&SeaRunSummary| {
            if r.analysed_s == 0.0 {
                "—".into()
            } else {
                cell(r)
            }
        })
    };
    // A seed-statistics run's mean ± its standard error.
    fn pm(mean: f64, se: Option<f64>, digits: usize) -> String {
        match se {
            Some(e) => format!("{} ± {}", f(mean, digits), f(e, digits)),
            None => f(mean, digits),
        }
    }
    let seeded = runs.iter().any(|r| r.spread.is_some());
    Columns::<&SeaRunSummary>::new()
        .col("scenario", |r| r.header.name.clone())
        .col("motion", |r| motion_text(&r.motion))
        .col_if(realised, "H_m0 [m]", |r| realised_height_text(&r.motion))
        .col("U [m/s]", |r| f(r.speed_mps, 2))
        .col("L [m]", |r| f(r.cable_length_m, 0))
        .col("N", |r| r.segments.to_string())
        .col_if(seeded, "seeds", |r| {
            r.spread.as_ref().map_or(1, |s| s.seeds).to_string()
        })
        .cols([
            stat("θ RMS [deg]", |r| {
                pm(
                    r.pitch_rms_deg,
                    r.spread.as_ref().map(|s| s.pitch_rms_se_deg),
                    3,
                )
            }),
            stat("max |θ − θ_d| [deg]", |r| {
                pm(
                    r.pitch_max_deviation_deg,
                    r.spread.as_ref().map(|s| s.pitch_max_deviation_se_deg),
                    2,
                )
            }),
            stat("depth [m]", |r| f(r.depth_mean_m, 2)),
            stat("depth RMS [m]", |r| {
                pm(
                    r.depth_rms_m,
                    r.spread.as_ref().map(|s| s.depth_rms_se_m),
                    3,
                )
            }),
            stat("T towfish [N]", |r| {
                range(r.towfish_tension_min_n, r.towfish_tension_max_n)
            }),
            stat("T ship [N]", |r| {
                range(r.ship_tension_min_n, r.ship_tension_max_n)
            }),
            stat("slack [s]", |r| f(r.slack_time_s, 1)),
            stat("saturated [s]", |r| {
                pm(
                    r.saturated_time_s,
                    r.spread.as_ref().map(|s| s.saturated_time_se_s),
                    1,
                )
            }),
            stat("stalled [s]", |r| f(r.stalled_time_s, 1)),
        ])
        .col("status", |r| match r.stopped_s {
            Some(t) => format!("slack at {} s", f(t, 1)),
            None => r.header.status.as_str().to_string(),
        })
        .table(runs)
}
