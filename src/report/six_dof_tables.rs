//! The table of six-degree-of-freedom runs (MODEL.md section 11), shared by the CLI and the
//! report like [`super::tables`]: pitch and roll metrics, the elevators' final angles and the
//! roll mode.

use super::fmt::{f, ts};
use super::tables::{Column, Columns, TableData, integration_column, settling_text};
use crate::analysis::{RollResponse, SixDofRun, Stability6Summary};
use crate::dynamics::SettlingStatus;

/// One row per run.
pub fn six_dof_table(runs: &[SixDofRun]) -> TableData {
    Columns::<&SixDofRun>::new()
        .col("scenario", |r| r.header.name.clone())
        .col("r_cx [m]", |r| f(r.r_cx_m, 5))
        .col("x_g [m]", |r| f(r.x_g_m, 3))
        .col("K_pφ", |r| f(r.roll_kp, 3))
        .col("K_dφ [s]", |r| f(r.roll_kd, 3))
        .col("K_iφ [1/s]", |r| f(r.roll_ki, 3))
        .col("horizon [s]", |r| f(r.horizon_s, 0))
        .col("t_s θ [s]", |r| settling_text(&r.metrics))
        .col("final θ [deg]", |r| f(r.metrics.final_pitch_deg, 4))
        .col("t_s φ [s]", |r| roll_settling_text(&r.roll))
        .col("peak |φ − φ_d| [deg]", |r| {
            f(r.roll.peak_deviation_deg, 3)
        })
        .col("final |φ| [deg]", |r| f(r.roll.final_heel_deg, 4))
        .col("φ RMS [deg]", |r| f(r.roll.rms_deg, 4))
        .col("final δ_l [deg]", |r| f(r.final_left_elevator_deg, 2))
        .col("final δ_r [deg]", |r| f(r.final_right_elevator_deg, 2))
        .cols(Column::group(
            [
                "linear loop",
                "roll ω_n [rad/s]",
                "roll ω_d [rad/s]",
                "roll ζ",
            ],
            |r: &&SixDofRun| roll_mode_cells(&r.stability),
        ))
        .cols(integration_column(runs, |r| &r.integration))
        .table(runs)
}

/// The roll settling cell: the time, "not settled" or "chattering".
pub fn roll_settling_text(r: &RollResponse) -> String {
    match r.settling_status {
        SettlingStatus::Chattering => "chattering".into(),
        s if s.is_departure() => s.as_str().into(),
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
