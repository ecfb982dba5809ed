//! Disturbance moments: a sum of pitching-moment steps (MODEL.md section 5, Kim et al. 2020, Sec. 4.4).

pub use crate::model::DisturbanceStep;

/// M_d(t) = Σ magnitude over the steps with start ≤ t, N·m.
pub fn disturbance_at(steps: &[DisturbanceStep], t: f64) -> f64 {
    steps
        .iter()
        .filter(|s| s.start <= t)
        .map(|s| s.magnitude)
        .sum()
}

/// The earliest step start strictly inside (t_a, t_b), where a fixed step must be split: the
/// earliest of `starts` there.
pub fn next_break(starts: impl Iterator<Item = f64>, t_a: f64, t_b: f64) -> Option<f64> {
    starts
        .filter(|&t| t > t_a && t < t_b)
        .min_by(f64::total_cmp)
}

/// The start of the last step (0 when there is none): where settling is measured from.
pub fn last_start(steps: &[DisturbanceStep]) -> f64 {
    steps.iter().map(|s| s.start).fold(0.0, f64::max)
}
