//! Watches one tuning run as it goes: stops it once the angle is outside the band later than
//! the bar after t_d (the run's settling time then exceeds the bar), and counts band-to-band
//! swings over the last third of the horizon (a sustained oscillation). The pitch runs watch
//! θ about θ_d, the roll runs φ about φ_d.

use crate::dynamics::{Metrics, Observer, Sample};

use super::cost::{OSCILLATION_SWINGS, feasible_cost, infeasible_cost};

/// The violation of a departed run (as much as a failed run's: [`infeasible_cost`] caps
/// violations at 1e3).
pub(crate) const DEPARTURE_VIOLATION: f64 = 1e3;

#[derive(Debug, Clone)]
pub(crate) struct Watch {
    target: f64,
    band: f64,
    from: f64,
    bar: f64,
    pruned_at: Option<f64>,
    tail_start: f64,
    last_side: i8,
    swings: u32,
}

impl Watch {
    /// Watches an angle about `target` (rad) against `band` (rad), settling measured from
    /// `from` (s), pruned against `bar` (s), over a run to `horizon` (s).
    pub(crate) fn new(target: f64, band: f64, from: f64, bar: f64, horizon: f64) -> Self {
        Self {
            target,
            band,
            from,
            bar,
            pruned_at: None,
            tail_start: horizon * 2.0 / 3.0,
            last_side: 0,
            swings: 0,
        }
    }

    /// The angle at time `t` (s).
    pub(crate) fn see(&mut self, t: f64, angle: f64) {
        let e = angle - self.target;
        if e.abs() > self.band && t - self.from > self.bar && self.pruned_at.is_none() {
            self.pruned_at = Some(t - self.from);
        }
        if t >= self.tail_start {
            let side = if e > self.band {
                1
            } else if e < -self.band {
                -1
            } else {
                0
            };
            if side != 0 && side != self.last_side {
                if self.last_side != 0 {
                    self.swings += 1;
                }
                self.last_side = side;
            }
        }
    }

    pub(crate) fn keep_going(&self) -> bool {
        self.pruned_at.is_none()
    }

    /// The run's cost from the metrics of the watched angle: a lower bound above the bar
    /// (and no metrics) when pruned; infeasible when the run departed (ended early, see
    /// [`crate::dynamics::EarlyEnd`]) or never settles and keeps swinging band to band; else
    /// [`feasible_cost`].
    pub(crate) fn cost(&self, m: impl FnOnce() -> Metrics) -> (f64, Option<Metrics>) {
        if let Some(lower) = self.pruned_at {
            return (lower, None);
        }
        let m = m();
        // A departure (the run ended early: u ≤ 0, or piled-up switches) is no answer.
        if m.settling.ended_early().is_some() {
            return (infeasible_cost(0, DEPARTURE_VIOLATION), Some(m));
        }
        if m.settling_time().is_none() && self.swings >= OSCILLATION_SWINGS {
            return (infeasible_cost(0, f64::from(self.swings)), Some(m));
        }
        (feasible_cost(&m), Some(m))
    }
}

impl Observer for Watch {
    fn observe(&mut self, _k: usize, s: &Sample) {
        self.see(s.t, s.theta);
    }

    fn keep_going(&self) -> bool {
        Watch::keep_going(self)
    }
}
