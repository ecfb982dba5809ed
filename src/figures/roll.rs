//! The roll figures of the report (MODEL.md section 11): the heel φ of six-degree-of-freedom
//! runs against time, and their left and right elevator angles. Each run is (label, samples);
//! degrees here, at the edge.

use super::time_series::time_series;
use super::{FigureError, Series};
use crate::six_dof::Sample6;

/// Title of [`roll_response`].
pub const ROLL_RESPONSE_TITLE: &str = "Heel after a rolling-moment step";
/// Title of [`roll_elevators`].
pub const ROLL_ELEVATORS_TITLE: &str = "Left and right elevators after a rolling-moment step";

/// Roll angle φ [deg] against t [s], one line per run, 800×500 px and a legend below.
pub fn roll_response(runs: &[(&str, &[Sample6])]) -> Result<String, FigureError> {
    let series: Vec<Series> = runs
        .iter()
        .map(|(label, samples)| {
            Series::solid(
                *label,
                samples
                    .iter()
                    .map(|s| (s.t, s.phi().to_degrees()))
                    .collect(),
            )
        })
        .collect();
    time_series(ROLL_RESPONSE_TITLE, "roll angle φ [deg]", &series)
}

/// Caption for [`roll_response`].
pub fn roll_response_caption(cases: &[RollOutcome]) -> String {
    let each: Vec<String> = cases
        .iter()
        .map(|c| {
            format!(
                "{}: ends at {:.3}°, {}",
                c.label,
                c.final_heel_deg,
                if c.settled {
                    format!("settled within ±{}°", c.band_deg)
                } else {
                    format!("not settled within ±{}°", c.band_deg)
                }
            )
        })
        .collect();
    format!(
        "{ROLL_RESPONSE_TITLE}: roll angle φ [deg] (starboard down positive) against time t [s]. {}.",
        each.join("; ")
    )
}

/// What one run of the roll figure did, for its caption (computed from the run).
#[derive(Debug, Clone, Copy)]
pub struct RollOutcome<'a> {
    pub label: &'a str,
    /// φ at the horizon, deg.
    pub final_heel_deg: f64,
    /// Into the band about the roll target for the rest of the run.
    pub settled: bool,
    pub band_deg: f64,
}

/// The elevators' angles δ_l and δ_r [deg] against t [s], 800×500 px: per run one solid line
/// "δ_l = δ_r" where the two coincide throughout, else δ_l solid and δ_r dashed.
pub fn roll_elevators(runs: &[(&str, &[Sample6])]) -> Result<String, FigureError> {
    let side = |samples: &[Sample6], i: usize| -> Vec<(f64, f64)> {
        samples
            .iter()
            .map(|s| (s.t, s.delta[i].to_degrees()))
            .collect()
    };
    let mut series = Vec::new();
    for (label, samples) in runs {
        if samples.iter().all(|s| s.delta[0] == s.delta[1]) {
            series.push(Series::solid(
                format!("{label}: δ_l = δ_r"),
                side(samples, 0),
            ));
        } else {
            series.push(Series::solid(format!("{label}: δ_l"), side(samples, 0)));
            series.push(Series::dashed(format!("{label}: δ_r"), side(samples, 1)));
        }
    }
    time_series(ROLL_ELEVATORS_TITLE, "elevator angle [deg]", &series)
}

/// Caption for [`roll_elevators`].
pub fn roll_elevators_caption(labels: &[&str]) -> String {
    format!(
        "{ROLL_ELEVATORS_TITLE}: left δ_l and right δ_r elevator angles [deg] against time t [s] for {}. \
         Where one line stands for both they move together (the pitch command alone); apart, \
         their difference δ_r − δ_l is twice the roll command δ_a (while neither is saturated).",
        labels.join("; ")
    )
}
