//! The table of six-degree-of-freedom runs (MODEL.md section 11), shared by the CLI and the
//! report like [`super::tables`]: pitch and roll metrics, the elevators' final angles and the
//! roll mode.

use super::fmt::{f, ts};
use super::tables::{TableData, settling_text, with_integration_notes};
use crate::analysis::{RollResponse, SixDofRun, Stability6Summary};
use crate::dynamics::SettlingStatus;

/// One row per run.
pub fn six_dof_table(runs: &[SixDofRun]) -> TableData {
    let header = vec![
        "scenario",
        "r_cx [m]",
        "x_g [m]",
        "K_pφ",
        "K_dφ [s]",
        "K_iφ [1/s]",
        "horizon [s]",
        "t_s θ [s]",
        "final θ [deg]",
        "t_s φ [s]",
        "peak |φ − φ_d| [deg]",
        "final |φ| [deg]",
        "φ RMS [deg]",
        "final δ_l [deg]",
        "final δ_r [deg]",
        "linear loop",
        "roll ω_n [rad/s]",
        "roll ω_d [rad/s]",
        "roll ζ",
    ];
    let rows = runs
        .iter()
        .map(|r| {
            let mut row = vec![
                r.name.clone(),
                f(r.r_cx_m, 5),
                f(r.x_g_m, 3),
                f(r.roll_kp, 3),
                f(r.roll_kd, 3),
                f(r.roll_ki, 3),
                f(r.horizon_s, 0),
                settling_text(&r.metrics),
                f(r.metrics.final_pitch_deg, 4),
                roll_settling_text(&r.roll),
                f(r.roll.peak_deviation_deg, 3),
                f(r.roll.final_heel_deg, 4),
                f(r.roll.rms_deg, 4),
                f(r.final_left_elevator_deg, 2),
                f(r.final_right_elevator_deg, 2),
            ];
            row.extend(roll_mode_cells(&r.stability));
            row
        })
        .collect();
    with_integration_notes(
        TableData { header, rows },
        runs.iter().map(|r| &r.integration),
    )
}

/// The roll settling cell: the time, "not settled" or "chattering".
pub fn roll_settling_text(r: &RollResponse) -> String {
    match r.settling_status {
        SettlingStatus::Chattering => "chattering".into(),
        _ => ts(r.settling_time_s),
    }
}

/// The linear-loop cells of a row: verdict, then the roll mode's natural and damped
/// frequencies and damping ratio (dashes without a roll mode or a linearisation).
pub fn roll_mode_cells(s: &Stability6Summary) -> [String; 4] {
    let verdict = match s {
        Stability6Summary::Linearised { stable: true, .. } => "stable",
        Stability6Summary::Linearised { stable: false, .. } => "UNSTABLE",
        Stability6Summary::NotLinearised { .. } => "not linearised",
    };
    match s.roll_mode() {
        Some(m) => [
            verdict.into(),
            format!("{:.3}", m.natural_frequency_rad_per_s),
            format!("{:.3}", m.damped_frequency_rad_per_s),
            format!("{:.3}", m.damping_ratio),
        ],
        None => [verdict.into(), "-".into(), "-".into(), "-".into()],
    }
}
