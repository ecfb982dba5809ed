//! Seed statistics of a cable run in a sea state (`seeds = N` of a `mode = "cable"` scenario,
//! MODEL.md section 10): its N realisations (the sea state's seed, seed + 1, …, random
//! amplitudes) pooled into one set of metrics, each a mean over the seeds, with the standard
//! errors of the means, so a reader sees whether two numbers differ.

use crate::seakeeping::{CableRunStatus, SeaMetrics};

/// The sample mean of `x` and its standard error s/√n (s the sample standard deviation, n − 1
/// in its denominator; 0 for fewer than two values). NaN in, NaN out.
pub fn mean_and_standard_error(x: &[f64]) -> (f64, f64) {
    let n = x.len() as f64;
    let mean = x.iter().sum::<f64>() / n;
    if x.len() < 2 {
        return (mean, 0.0);
    }
    let var = x.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / (n - 1.0);
    (mean, (var / n).sqrt())
}

/// One realisation of a seed-statistics run.
#[derive(Debug, Clone, PartialEq)]
pub struct SeedRun {
    /// The realisation's seed.
    pub seed: u64,
    pub status: CableRunStatus,
    pub metrics: SeaMetrics,
}

/// The standard errors of the pooled metrics' means over the seeds, SI (rad, rad/s, m, s).
#[derive(Debug, Clone, PartialEq)]
pub struct SeedSpread {
    /// The seeds run, in order (the sea state's own first).
    pub seeds: Vec<u64>,
    pub pitch_rms: f64,
    pub pitch_max_deviation: f64,
    pub depth_rms: f64,
    pub elevator_rate_rms: f64,
    pub saturated_time: f64,
}

/// The pooled metrics of `runs` (at least one): the RMS values, the mean depth, the largest
/// deviation and the times each a mean over the seeds; the tensions the envelope of every
/// record (least minimum, largest maximum); warm-up and analysed time the first run's. The
/// status is the first run's that stopped for slack, else completed. With the spread of the
/// means.
pub fn pooled(runs: &[SeedRun]) -> (SeaMetrics, CableRunStatus, SeedSpread) {
    let first = runs
        .first()
        .expect("a seed-statistics run has a first seed");
    let of = |f: fn(&SeaMetrics) -> f64| -> (f64, f64) {
        let x: Vec<f64> = runs.iter().map(|r| f(&r.metrics)).collect();
        mean_and_standard_error(&x)
    };
    let min = |f: fn(&SeaMetrics) -> f64| {
        runs.iter()
            .map(|r| f(&r.metrics))
            .fold(f64::INFINITY, f64::min)
    };
    let max = |f: fn(&SeaMetrics) -> f64| {
        runs.iter()
            .map(|r| f(&r.metrics))
            .fold(f64::NEG_INFINITY, f64::max)
    };
    let mut m = first.metrics;
    let pitch_rms = of(|m| m.pitch_rms);
    let pitch_max_deviation = of(|m| m.pitch_max_deviation);
    let depth_rms = of(|m| m.depth_rms);
    let elevator_rate_rms = of(|m| m.elevator_rate_rms);
    let saturated_time = of(|m| m.saturated_time);
    m.pitch_rms = pitch_rms.0;
    m.pitch_max_deviation = pitch_max_deviation.0;
    m.depth_mean = of(|m| m.depth_mean).0;
    m.depth_rms = depth_rms.0;
    m.elevator_rate_rms = elevator_rate_rms.0;
    m.saturated_time = saturated_time.0;
    m.slack_time = of(|m| m.slack_time).0;
    m.stalled_time = of(|m| m.stalled_time).0;
    m.towfish_tension_min = min(|m| m.towfish_tension_min);
    m.towfish_tension_max = max(|m| m.towfish_tension_max);
    m.ship_tension_min = min(|m| m.ship_tension_min);
    m.ship_tension_max = max(|m| m.ship_tension_max);
    let status = runs
        .iter()
        .map(|r| r.status)
        .find(|s| !matches!(s, CableRunStatus::Completed))
        .unwrap_or(CableRunStatus::Completed);
    let spread = SeedSpread {
        seeds: runs.iter().map(|r| r.seed).collect(),
        pitch_rms: pitch_rms.1,
        pitch_max_deviation: pitch_max_deviation.1,
        depth_rms: depth_rms.1,
        elevator_rate_rms: elevator_rate_rms.1,
        saturated_time: saturated_time.1,
    };
    (m, status, spread)
}
