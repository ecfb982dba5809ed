//! The tables every output shares — the CLI's terminal tables and the report's — built once
//! from the analyses' results, so the two can never disagree.

use super::fmt::{f, iv, ts};
use crate::analysis::{
    CableSummary, ConditionSummary, IntegrationSummary, MetricsSummary, MotionSummary, PlaceReport,
    ScenarioRun, SeaRunSummary, StabilitySummary, StepVerdict, TowReport,
};
use crate::dynamics::SettlingStatus;
use crate::placement::{AreaResult, MaxMarginResult};
use crate::tuning::{RollTuneReport, TuneReport};

/// A header and rows of cells.
#[derive(Debug, Clone, PartialEq)]
pub struct TableData {
    pub header: Vec<&'static str>,
    pub rows: Vec<Vec<String>>,
}

/// Speed, forces, capacity and zero-elevator line per condition (MODEL.md §3); with a foil
/// table also its Reynolds number, stall angle, usable deflection and lift (MODEL.md §8). The
/// paper's analytic limits are [`limits_table`] (one table of both was too wide to read).
pub fn capacity_table(r: &PlaceReport) -> TableData {
    let foil = r.conditions.iter().any(|c| c.foil.is_some());
    let mut header = vec![
        "condition",
        "u [m/s]",
        "f_cx [N]",
        "θ_d [deg]",
        "M_d [N·m]",
        "M_e,max [N·m]",
    ];
    if foil {
        header.extend(["Re", "α_s [deg]", "δ_u [deg]", "C_L,u"]);
    }
    header.push("zero-elevator r_cx [m]");
    TableData {
        header,
        rows: r
            .conditions
            .iter()
            .map(|c| {
                let mut row = vec![
                    c.name.clone(),
                    f(c.speed_mps, 2),
                    f(c.force_forward_n, 1),
                    f(c.pitch_target_deg, 1),
                    f(c.disturbance_nm, 1),
                    f(c.capacity_nm, 3),
                ];
                match (&c.foil, foil) {
                    (Some(s), _) => row.extend([
                        f(s.reynolds, 0),
                        f(s.stall_deg, 2),
                        f(s.usable_deflection_deg, 2),
                        f(s.usable_lift_coefficient, 4),
                    ]),
                    (None, true) => row.extend(["-".into(), "-".into(), "-".into(), "-".into()]),
                    (None, false) => {}
                }
                row.push(format!(
                    "{:.6} + {:.4}·x_g",
                    c.zero_line_rcx_at_cg_cb_m, c.zero_line_slope
                ));
                row
            })
            .collect(),
    }
}

/// The paper's analytic limits per condition (Kim et al. 2020, Eq. 7–9, generalised in
/// MODEL.md §3): the r_cx range with CG = CB, the x_g range with the towing point over CB,
/// and the r_cx ranges at the placement box's CG limits.
pub fn limits_table(r: &PlaceReport) -> TableData {
    TableData {
        header: vec![
            "condition",
            "r_cx at CG = CB [m]",
            "x_g at r_cx = 0 [m]",
            "r_cx at x_g,min [m]",
            "r_cx at x_g,max [m]",
        ],
        rows: r
            .conditions
            .iter()
            .map(|c| {
                vec![
                    c.name.clone(),
                    iv(&c.rcx_at_cg_cb_m),
                    iv(&c.xg_at_rcx_zero_m),
                    iv(&c.rcx_at_xg_min_m),
                    iv(&c.rcx_at_xg_max_m),
                ]
            })
            .collect(),
    }
}

/// Capacity per condition with the foil table (`table`) against the paper's linear foil
/// (`linear`, the same problem with C_Lδ·δ_max): M_e,max of each, the table's stall angle,
/// usable deflection and lift, and the share of the linear capacity the table keeps
/// (MODEL.md §8). Conditions are paired in order.
pub fn foil_capacity_table(table: &PlaceReport, linear: &PlaceReport) -> TableData {
    TableData {
        header: vec![
            "condition",
            "u [m/s]",
            "Re",
            "linear M_e,max [N·m]",
            "table M_e,max [N·m]",
            "α_s [deg]",
            "δ_u [deg]",
            "C_L,u",
            "table / linear",
        ],
        rows: table
            .conditions
            .iter()
            .zip(&linear.conditions)
            .map(|(t, l)| {
                let foil = |g: fn(&crate::analysis::FoilSummary) -> f64, d| {
                    t.foil.as_ref().map_or("-".into(), |s| f(g(s), d))
                };
                vec![
                    t.name.clone(),
                    f(t.speed_mps, 2),
                    foil(|s| s.reynolds, 0),
                    f(l.capacity_nm, 2),
                    f(t.capacity_nm, 2),
                    foil(|s| s.stall_deg, 2),
                    foil(|s| s.usable_deflection_deg, 2),
                    foil(|s| s.usable_lift_coefficient, 4),
                    format!("{} %", f(100.0 * t.capacity_nm / l.capacity_nm, 1)),
                ]
            })
            .collect(),
    }
}

/// The named points under every condition (MODEL.md §4); with a foil table δ_trim stands
/// against δ_u and "beyond stall" marks |δ_trim| > δ_u.
pub fn case_table(r: &PlaceReport) -> TableData {
    let foil = r
        .points
        .iter()
        .any(|p| p.entries.iter().any(|e| e.usable_deflection_deg.is_some()));
    let mut rows = Vec::new();
    for pt in &r.points {
        for e in &pt.entries {
            let mut row = vec![
                pt.name.clone(),
                format!("({})", pt.case),
                f(pt.r_cx_m, 4),
                f(pt.x_g_m, 4),
                e.condition.clone(),
                f(e.trim_moment_nm, 2),
                f(e.trim_elevator_deg, 2),
            ];
            if foil {
                row.push(e.usable_deflection_deg.map_or("-".into(), |du| f(du, 2)));
            }
            row.extend([f(e.margin_nm, 2), f(e.margin_deg, 2)]);
            row.push(match (e.holds, e.usable_deflection_deg) {
                (true, _) => "yes".into(),
                (false, Some(_)) => "NO: beyond stall".into(),
                (false, None) => "NO".into(),
            });
            rows.push(row);
        }
    }
    let mut header = vec![
        "point",
        "case",
        "r_cx [m]",
        "x_g [m]",
        "condition",
        "M_trim [N·m]",
        "δ_trim [deg]",
    ];
    if foil {
        header.push("δ_u [deg]");
    }
    header.extend(["margin [N·m]", "margin [deg]", "holds"]);
    TableData { header, rows }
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
    let mut header = vec![
        "condition",
        "margin [N·m]",
        "margin [deg]",
        "δ_trim [deg]",
        "best alone [N·m]",
        "binding",
    ];
    if cable {
        header.extend(["u [m/s]", "cable [m]", "depth [m]", "layback [m]"]);
    }
    let rows = m
        .margins
        .iter()
        .map(|c| {
            let mut row = vec![
                c.condition.clone(),
                f(c.margin_nm, 2),
                f(c.margin_deg, 2),
                f(c.trim_elevator_deg, 2),
                f(c.best_alone_nm, 2),
                if c.binding { "*".into() } else { String::new() },
            ];
            if cable {
                let speed = conditions.iter().find(|k| k.name == c.condition);
                row.push(speed.map_or("—".into(), |k| f(k.speed_mps, 3)));
                match cable_of(&c.condition) {
                    Some(k) => row.extend([f(k.length_m, 1), f(k.depth_m, 1), f(k.layback_m, 1)]),
                    None => row.extend(["—".into(), "—".into(), "—".into()]),
                }
            }
            row
        })
        .collect();
    TableData { header, rows }
}

/// The smallest elevator: free in the box, then at each fixed placement.
pub fn area_table(r: &PlaceReport) -> TableData {
    let row = |name: String, a: &AreaResult| {
        let d = a.placement.design;
        vec![
            name,
            f(d.r_cx, 5),
            f(d.x_g, 5),
            f(d.h_c, 4),
            f(d.z_g, 4),
            f(a.area_m2, 6),
            f(a.area_ratio, 3),
            f(a.placement.worst_margin_nm, 2),
        ]
    };
    let mut rows = vec![row("free in the box".into(), &r.minimum_area)];
    for fa in &r.fixed_areas {
        let name = if fa.name == "given" {
            "fixed at the file's design".to_string()
        } else {
            format!("fixed at {}", fa.name)
        };
        rows.push(row(name, &fa.minimum_area));
    }
    TableData {
        header: vec![
            "placement",
            "r_cx [m]",
            "x_g [m]",
            "h_c [m]",
            "z_g [m]",
            "area each [m²]",
            "× current",
            "worst margin [N·m]",
        ],
        rows,
    }
}

/// The roll statics per condition at the max-margin placement and the pitch capacity the roll
/// reserve gives up there (MODEL.md §11); "—" where the roll is statically unstable (K_φ ≤ 0)
/// or not oscillatory (|ζ| ≥ 1).
pub fn roll_table(r: &PlaceReport) -> TableData {
    let opt = |x: Option<f64>, decimals| x.map_or_else(|| "—".into(), |v| f(v, decimals));
    let rows = r
        .roll
        .conditions
        .iter()
        .map(|e| {
            let s = &e.statics;
            vec![
                s.condition.clone(),
                f(s.stiffness, 2),
                f(s.inertia, 3),
                opt(s.natural_frequency, 3),
                opt(e.natural_frequency_hz, 3),
                opt(s.damping_ratio, 3),
                opt(s.damped_frequency, 3),
                f(e.capacity_given_up_nm, 2),
            ]
        })
        .collect();
    TableData {
        header: vec![
            "condition",
            "K_φ [N·m/rad]",
            "I_eff [kg·m²]",
            "ω_φ [rad/s]",
            "f_φ [Hz]",
            "ζ",
            "ω_d [rad/s]",
            "reserve costs [N·m]",
        ],
        rows,
    }
}

/// Per-scenario metrics and linear stability (MODEL.md §6).
pub fn scenarios_table(runs: &[ScenarioRun]) -> TableData {
    let stall = runs.iter().any(|r| r.metrics.stalled_time_s.is_some());
    let mut header = vec![
        "scenario",
        "mode",
        "r_cx [m]",
        "x_g [m]",
        "horizon [s]",
        "t_s [s]",
        "peak [deg]",
        "final θ [deg]",
        "IAE [deg·s]",
        "saturated [s]",
    ];
    if stall {
        header.push("past stall [s]");
    }
    header.extend([
        "final δ [deg]",
        "linear loop",
        "decay [1/s]",
        "ζ_min",
        "ω at ζ_min [rad/s]",
    ]);
    let table = TableData {
        header,
        rows: runs
            .iter()
            .map(|r| {
                let m = &r.metrics;
                let mut row = vec![
                    r.name.clone(),
                    r.mode.name().to_string(),
                    f(r.r_cx_m, 5),
                    f(r.x_g_m, 3),
                    f(r.horizon_s, 0),
                    settling_text(m),
                    f(m.peak_deviation_deg, 3),
                    f(m.final_pitch_deg, 4),
                    f(m.iae_deg_s, 2),
                    f(m.saturated_time_s, 1),
                ];
                if stall {
                    row.push(m.stalled_time_s.map_or("-".into(), |t| f(t, 1)));
                }
                row.push(f(m.final_elevator_deg, 2));
                row.extend(stability_cells(&r.stability));
                row
            })
            .collect(),
    };
    with_integration_notes(table, runs.iter().map(|r| &r.integration))
}

/// `t` with a last column, "fixed step", of each row's [`integration_note`] (rows and
/// `integrations` in the same order) when any row has one.
pub fn with_integration_notes<'a>(
    mut t: TableData,
    integrations: impl IntoIterator<Item = &'a IntegrationSummary>,
) -> TableData {
    let notes: Vec<String> = integrations.into_iter().map(integration_note).collect();
    if notes.iter().any(|n| !n.is_empty()) {
        t.header.push("fixed step");
        for (row, note) in t.rows.iter_mut().zip(notes) {
            row.push(note);
        }
    }
    t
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

/// The settling cell: the time, "not settled", or "chattering" with its reversals.
pub fn settling_text(m: &MetricsSummary) -> String {
    match m.settling_status {
        SettlingStatus::Chattering if m.elevator_reversals > 0 => {
            format!("chattering ({} reversals)", m.elevator_reversals)
        }
        SettlingStatus::Chattering => "chattering".into(),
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
        } => match *verdict {
            StepVerdict::TooStiff => format!(
                "TOO STIFF for dt (|λ|·dt = {z:.1} at the {estimated_at}): reduce --dt or drop --fixed-step"
            ),
            StepVerdict::Coarse => format!(
                "dt too coarse (|λ|·dt = {z:.2} at the {estimated_at}): expect visible error, drop --fixed-step"
            ),
            StepVerdict::Fine => String::new(),
        },
        IntegrationSummary::Adaptive { .. } => String::new(),
    }
}

/// The paper's and the tuned gains, scenario by scenario.
pub fn tuning_table(t: &TuneReport) -> TableData {
    let z = |x: Option<f64>| x.map_or("-".into(), |v| f(v, 3));
    TableData {
        header: vec![
            "scenario",
            "paper t_s [s]",
            "paper peak [deg]",
            "paper saturated [s]",
            "paper ζ",
            "tuned t_s [s]",
            "tuned peak [deg]",
            "tuned saturated [s]",
            "tuned ζ",
        ],
        rows: t
            .paper
            .scenarios
            .iter()
            .zip(&t.tuned.scenarios)
            .map(|(a, b)| {
                vec![
                    a.scenario.clone(),
                    ts(a.settling_time_s),
                    f(a.peak_deviation_deg, 3),
                    f(a.saturated_time_s, 2),
                    z(a.damping_ratio),
                    ts(b.settling_time_s),
                    f(b.peak_deviation_deg, 3),
                    f(b.saturated_time_s, 2),
                    z(b.damping_ratio),
                ]
            })
            .collect(),
    }
}

/// The file's (the paper's: no roll control) and the tuned roll gains, roll scenario by roll
/// scenario (MODEL.md §11): settling time, peak and final heel, roll-mode damping ratio and
/// the linearised loop's largest Re λ.
pub fn roll_tuning_table(r: &RollTuneReport) -> TableData {
    let z = |x: Option<f64>| x.map_or("-".into(), |v| f(v, 3));
    let re = |x: Option<f64>| x.map_or("-".into(), |v| format!("{v:+.4}"));
    TableData {
        header: vec![
            "scenario",
            "paper t_s [s]",
            "paper peak [deg]",
            "paper final [deg]",
            "paper roll ζ",
            "tuned t_s [s]",
            "tuned peak [deg]",
            "tuned final [deg]",
            "tuned roll ζ",
            "tuned max Re λ [1/s]",
        ],
        rows: r
            .paper
            .scenarios
            .iter()
            .zip(&r.tuned.scenarios)
            .map(|(a, b)| {
                vec![
                    a.scenario.clone(),
                    ts(a.settling_time_s),
                    f(a.peak_heel_deg, 3),
                    f(a.final_heel_deg, 3),
                    z(a.roll_damping_ratio),
                    ts(b.settling_time_s),
                    f(b.peak_heel_deg, 3),
                    f(b.final_heel_deg, 3),
                    z(b.roll_damping_ratio),
                    re(b.max_real_per_s),
                ]
            })
            .collect(),
    }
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
    let mut header = vec![
        "conditions",
        "speed [m/s]",
        "f_cx [N]",
        "cable [m]",
        "depth [m]",
        "layback [m]",
        "T top [N]",
        "φ top [deg]",
        "φ towfish [deg]",
        "φ_c [deg]",
    ];
    if stretch {
        header.push("stretch [m]");
    }
    if sf {
        header.push("safety factor");
    }
    header.push("status");
    let rows = r
        .points
        .iter()
        .map(|p| {
            let conditions = if p.conditions.is_empty() {
                "—".to_string()
            } else {
                p.conditions.join(", ")
            };
            let mut row = vec![
                conditions,
                f(p.speed_mps, 3),
                f(p.force_forward_n, 1),
                f(p.length_m, 2),
                f(p.depth_m, 2),
                f(p.layback_m, 2),
                f(p.top_tension_n, 0),
                f(p.top_angle_deg, 2),
                f(p.towfish_angle_deg, 2),
                f(p.critical_angle_deg, 2),
            ];
            if stretch {
                row.push(f(p.stretch_m, 3));
            }
            if sf {
                row.push(p.safety_factor.map_or("—".into(), |s| f(s, 2)));
            }
            row.push(p.status.as_str().replace('_', " "));
            row
        })
        .collect();
    TableData { header, rows }
}

/// A cable run's ship motion in a few words: "calm", "1.00 m, 8.0 s" (regular heave amplitude
/// and period), "ss4 H_s 1.88 m T_p 8.8 s" (a sea state).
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
            ..
        } => format!(
            "{name} H_s {} m T_p {} s",
            f(*significant_height_m, 2),
            f(*peak_period_s, 1)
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
    let mut header = vec!["scenario", "motion"];
    if realised {
        header.push("H_m0 [m]");
    }
    header.extend([
        "U [m/s]",
        "L [m]",
        "N",
        "θ RMS [deg]",
        "max |θ − θ_d| [deg]",
        "depth [m]",
        "depth RMS [m]",
        "T towfish [N]",
        "T ship [N]",
        "slack [s]",
        "saturated [s]",
        "stalled [s]",
        "status",
    ]);
    let range = |lo: f64, hi: f64| format!("{}–{}", f(lo, 0), f(hi, 0));
    let rows = runs
        .iter()
        .map(|r| {
            let mut row = vec![r.scenario.clone(), motion_text(&r.motion)];
            if realised {
                row.push(realised_height_text(&r.motion));
            }
            row.extend([
                f(r.speed_mps, 2),
                f(r.cable_length_m, 0),
                r.segments.to_string(),
            ]);
            // A run that stopped before its warm-up ended has no statistics.
            let none = r.analysed_s == 0.0;
            let stats = [
                f(r.pitch_rms_deg, 3),
                f(r.pitch_max_deviation_deg, 2),
                f(r.depth_mean_m, 2),
                f(r.depth_rms_m, 3),
                range(r.towfish_tension_min_n, r.towfish_tension_max_n),
                range(r.ship_tension_min_n, r.ship_tension_max_n),
                f(r.slack_time_s, 1),
                f(r.saturated_time_s, 1),
                f(r.stalled_time_s, 1),
            ];
            row.extend(stats.into_iter().map(|c| if none { "—".into() } else { c }));
            row.push(match r.stopped_s {
                Some(t) => format!("slack at {} s", f(t, 1)),
                None => r.status.to_string(),
            });
            row
        })
        .collect();
    TableData { header, rows }
}
