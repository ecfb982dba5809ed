//! The cost of a gain set: the worst settling time over the scenario set (MODEL.md section 6),
//! with stability and oscillation as hard constraints, and early stopping against a bar.
//!
//! Ranking, lowest first: settled runs by settling time t_s − t_d; unsettled runs after every
//! settled one, by how far from settled they end ([`Metrics::settling_cost`]: (horizon − t_d)
//! · (1 + tail deviation / band)); infeasible gains (out of bounds, a linearised loop unstable
//! or damped less than the minimum, a sustained oscillation) after every feasible one, by how
//! much they violate.

use crate::dynamics::{
    Metrics, MetricsAccumulator, MetricsSpec, Observer, Sample, SimError, analyse_stability_at,
    disturbance_at, simulate_with,
};
use crate::model::{Controller, TuningSpec};

use rayon::prelude::*;

use super::TuneScenario;

/// Costs at or above this are infeasible gains.
pub const INFEASIBLE: f64 = 1e9;

/// A gain set (K_p, K_d, K_i) in the units of the problem file.
pub type Gains = [f64; 3];

/// The result of evaluating one gain set.
#[derive(Debug, Clone, PartialEq)]
pub struct Evaluation {
    /// Worst-case cost (a lower bound when `pruned`).
    pub cost: f64,
    /// Index of the scenario with the largest cost seen.
    pub worst: usize,
    /// Simulations started.
    pub simulations: u32,
    /// Stopped early because the candidate was already worse than the bar.
    pub pruned: bool,
}

impl Evaluation {
    pub fn feasible(&self) -> bool {
        self.cost < INFEASIBLE
    }
}

/// The controller with gains `g`.
pub fn controller_with(base: &Controller, g: &Gains) -> Controller {
    Controller {
        kp: g[0],
        kd: g[1],
        ki: g[2],
        ..base.clone()
    }
}

/// How far `g` lies outside the bounds (0 inside), in units of each bound's width.
pub fn bound_violation(spec: &TuningSpec, g: &Gains) -> f64 {
    [spec.kp, spec.kd, spec.ki]
        .iter()
        .zip(g)
        .map(|(r, &x)| ((r.lo - x).max(x - r.hi).max(0.0)) / r.width())
        .sum()
}

/// Stability constraint of one scenario: 0 when its linearised loop about the final trim is
/// stable with damping ratio ≥ the minimum, otherwise how much it misses by.
pub fn stability_violation(s: &TuneScenario, controller: &Controller, min_zeta: f64) -> f64 {
    let mut setup = s.setup.clone();
    setup.controller = controller.clone();
    let m_d = disturbance_at(&setup.disturbances, f64::INFINITY);
    match analyse_stability_at(&setup, m_d) {
        Ok(st) => {
            let unstable = if st.stable {
                0.0
            } else {
                1.0 + st.decay_rate.abs()
            };
            unstable + (min_zeta - st.least_damped.damping_ratio).max(0.0)
        }
        Err(_) => 10.0,
    }
}

/// Watches a run: stops it once θ is outside the band later than `bar` after t_d (the run's
/// settling time then exceeds the bar), and counts band-to-band swings over the last third.
struct Watch {
    theta_d: f64,
    band: f64,
    from: f64,
    bar: f64,
    pruned_at: Option<f64>,
    tail_start: f64,
    last_side: i8,
    swings: u32,
}

impl Observer for Watch {
    fn observe(&mut self, _k: usize, s: &Sample) {
        let e = s.theta - self.theta_d;
        if e.abs() > self.band && s.t - self.from > self.bar && self.pruned_at.is_none() {
            self.pruned_at = Some(s.t - self.from);
        }
        if s.t >= self.tail_start {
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

    fn keep_going(&self) -> bool {
        self.pruned_at.is_none()
    }
}

/// Swings between +band and −band over the last third of the horizon that count as a
/// sustained oscillation.
pub const OSCILLATION_SWINGS: u32 = 3;

/// One scenario's run under `controller`: its cost and, unless pruned, its metrics.
pub fn scenario_cost(
    s: &TuneScenario,
    controller: &Controller,
    band: f64,
    bar: f64,
) -> Result<(f64, Option<Metrics>), SimError> {
    let mut setup = s.setup.clone();
    setup.controller = controller.clone();
    let spec = MetricsSpec {
        band,
        ..MetricsSpec::default()
    };
    let acc = MetricsAccumulator::new(&setup, &spec);
    let from = crate::dynamics::last_start(&setup.disturbances);
    let watch = Watch {
        theta_d: setup.pitch_target,
        band,
        from,
        bar,
        pruned_at: None,
        tail_start: setup.horizon * 2.0 / 3.0,
        last_side: 0,
        swings: 0,
    };
    let mut both = (acc, watch);
    simulate_with(&setup, &mut both)?;
    let (acc, watch) = both;
    if let Some(lower) = watch.pruned_at {
        return Ok((lower, None));
    }
    let m = acc.finish();
    if m.settling_time().is_none() && watch.swings >= OSCILLATION_SWINGS {
        return Ok((INFEASIBLE + f64::from(watch.swings), Some(m)));
    }
    Ok((m.settling_cost(), Some(m)))
}

/// Evaluate gains `g` over `scenarios`: constraints first, then the runs, the one at index
/// `first` first, stopping once the worst case exceeds `bar`.
pub fn evaluate(
    scenarios: &[TuneScenario],
    spec: &TuningSpec,
    base: &Controller,
    g: &Gains,
    bar: f64,
    first: usize,
) -> Evaluation {
    let out_of_bounds = bound_violation(spec, g);
    if out_of_bounds > 0.0 || g.iter().any(|x| !x.is_finite()) {
        return Evaluation {
            cost: 2.0 * INFEASIBLE + out_of_bounds.min(INFEASIBLE),
            worst: first,
            simulations: 0,
            pruned: false,
        };
    }
    let controller = controller_with(base, g);
    // The incumbent's worst scenario first: a candidate that is worse there stops at once
    // (its cost is then a lower bound above the bar, so it can never become the incumbent).
    let run = |i: usize| match scenario_cost(&scenarios[i], &controller, spec.band, bar) {
        Ok((c, _)) => c,
        Err(_) => INFEASIBLE + 100.0,
    };
    let first_cost = run(first);
    if first_cost > bar {
        return Evaluation {
            cost: first_cost,
            worst: first,
            simulations: 1,
            pruned: scenarios.len() > 1,
        };
    }
    // Then the constraints: every scenario's linearised loop stable and damped enough.
    let violation: f64 = scenarios
        .par_iter()
        .map(|s| stability_violation(s, &controller, spec.min_damping_ratio))
        .sum();
    if violation > 0.0 {
        return Evaluation {
            cost: INFEASIBLE + violation,
            worst: first,
            simulations: 1,
            pruned: false,
        };
    }
    // The rest in parallel: each run still stops once it is worse than the bar.
    let rest: Vec<(usize, f64)> = (0..scenarios.len())
        .into_par_iter()
        .filter(|&i| i != first)
        .map(|i| (i, run(i)))
        .collect();
    let (mut worst, mut worst_cost) = (first, first_cost);
    for (i, c) in rest {
        if c > worst_cost {
            worst_cost = c;
            worst = i;
        }
    }
    Evaluation {
        cost: worst_cost,
        worst,
        simulations: scenarios.len() as u32,
        pruned: false,
    }
}
