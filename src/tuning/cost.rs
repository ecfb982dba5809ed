//! The cost of a gain set: the worst settling time over the scenario set (MODEL.md section 6),
//! with stability and oscillation as hard constraints, and early stopping against a bar.
//!
//! Ranking, lowest first: settled runs by settling time t_s − t_d; unsettled runs after every
//! settled one, by how far from settled they end ([`Metrics::settling_cost`]: (horizon − t_d)
//! · (1 + tail deviation / band)); infeasible gains (out of bounds, a linearised loop unstable
//! or damped less than the minimum, a sustained oscillation) after every feasible one, by how
//! much they violate ([`infeasible_cost`]). A candidate stopped early (worse than the bar on
//! the first scenario it ran) returns a lower bound above the bar without its constraints
//! checked: it can never become the incumbent, so the answer is always a fully evaluated,
//! feasible gain set.

use crate::dynamics::{
    Metrics, MetricsAccumulator, MetricsSpec, SimError, analyse_stability_at, disturbance_at,
    simulate_with,
};
use crate::model::{Controller, TuningSpec};

use rayon::prelude::*;

use super::TuneScenario;
use super::watch::Watch;

/// Costs at or above this are infeasible gains.
pub const INFEASIBLE: f64 = 1e16;

/// Unsettled runs cost at most this (below [`INFEASIBLE`] whatever the band and horizon).
pub const UNSETTLED_MAX: f64 = 1e15;
const _: () = assert!(UNSETTLED_MAX < INFEASIBLE);

/// How bad an infeasible candidate is: tier 0 for a violated constraint (unstable or too lightly
/// damped linear loop, sustained oscillation, failed run), tier 1 for gains outside the bounds;
/// within a tier by how much (capped). Every tier-0 cost is above every feasible one and below
/// every tier-1 cost, and the scale keeps small violations distinct in f64.
pub fn infeasible_cost(tier: u8, violation: f64) -> f64 {
    INFEASIBLE * (1e4 * f64::from(tier) + 1.0 + violation.clamp(0.0, 1e3))
}

/// A feasible run's cost: settled runs by settling time, unsettled ones after every settled one
/// ([`Metrics::settling_cost`]), capped below the infeasible tiers. A settled run whose elevator
/// went past the stall of its foil table costs the span (horizon − t_d) plus the time past
/// stall: after every settled run that stayed below stall (MODEL.md section 8).
pub fn feasible_cost(m: &Metrics) -> f64 {
    let c = match m.settling_time() {
        Some(_) if m.stalled_time > 0.0 => (m.horizon - m.from).max(0.0) + m.stalled_time,
        _ => m.settling_cost(),
    };
    c.min(UNSETTLED_MAX)
}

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
        Ok(st) => loop_violation(
            st.stable,
            st.decay_rate,
            st.least_damped.damping_ratio,
            min_zeta,
        ),
        Err(_) => 10.0,
    }
}

/// How much a linearised loop misses its constraints by: 1 + |rate| when unstable (`rate` its
/// least-stable eigenvalue's real part or decay rate, 1/s), plus the damping ratio `zeta`'s
/// shortfall below `min_zeta`; 0 when it meets both.
pub fn loop_violation(stable: bool, rate: f64, zeta: f64, min_zeta: f64) -> f64 {
    let unstable = if stable { 0.0 } else { 1.0 + rate.abs() };
    unstable + (min_zeta - zeta).max(0.0)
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
    let watch = Watch::new(setup.pitch_target, band, from, bar, setup.horizon);
    let mut both = (acc, watch);
    simulate_with(&setup, &mut both)?;
    let (acc, watch) = both;
    Ok(watch.cost(|| acc.finish()))
}

/// What a gain search minimises: the cost of gains `g` measured against `bar` (the
/// incumbent's cost; a candidate may stop early once it is known to exceed it), running the
/// scenario at index `first` (the incumbent's worst) first.
pub trait CostModel: Sync {
    fn evaluate(&self, g: &Gains, bar: f64, first: usize) -> Evaluation;
}

/// The settling objective (MODEL.md section 6): [`evaluate`] over the step scenarios.
pub struct Settling<'a> {
    pub scenarios: &'a [TuneScenario],
    pub spec: &'a TuningSpec,
    pub base: &'a Controller,
}

impl CostModel for Settling<'_> {
    fn evaluate(&self, g: &Gains, bar: f64, first: usize) -> Evaluation {
        evaluate(self.scenarios, self.spec, self.base, g, bar, first)
    }
}

/// Gains outside the bounds (or not finite): their tier-1 infeasible evaluation.
pub fn out_of_bounds(spec: &TuningSpec, g: &Gains, first: usize) -> Option<Evaluation> {
    let v = bound_violation(spec, g);
    (v > 0.0 || g.iter().any(|x| !x.is_finite())).then(|| Evaluation {
        cost: infeasible_cost(1, if v.is_finite() { v } else { 1e3 }),
        worst: first,
        simulations: 0,
        pruned: false,
    })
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
    if let Some(e) = out_of_bounds(spec, g, first) {
        return e;
    }
    let controller = controller_with(base, g);
    // (cost, stopped early)
    let run = |i: usize| match scenario_cost(&scenarios[i], &controller, spec.band, bar) {
        Ok((c, m)) => (c, m.is_none()),
        Err(_) => (infeasible_cost(0, 1e3), false),
    };
    let violation =
        |i: usize| stability_violation(&scenarios[i], &controller, spec.min_damping_ratio);
    evaluate_runs(scenarios.len(), first, bar, run, violation)
}

/// The evaluation of one candidate over `n` scenarios, shared by the pitch and the roll
/// objectives: `run(i)` gives scenario i's cost and whether it stopped early, `violation(i)`
/// how much its linearised loop misses the constraints by (0: none). The run at index
/// `first` goes first, alone; a candidate worse than `bar` there stops. Then every
/// scenario's constraints, then the other runs, both in parallel (collected in order: the
/// same bits whatever the thread count).
pub fn evaluate_runs(
    n: usize,
    first: usize,
    bar: f64,
    run: impl Fn(usize) -> (f64, bool) + Sync,
    violation: impl Fn(usize) -> f64 + Sync,
) -> Evaluation {
    // The incumbent's worst scenario first: a candidate that is worse there stops at once
    // (its cost is then a lower bound above the bar, so it can never become the incumbent).
    let (first_cost, _) = run(first);
    if first_cost > bar {
        return Evaluation {
            cost: first_cost,
            worst: first,
            simulations: 1,
            pruned: n > 1,
        };
    }
    // Then the constraints: every scenario's linearised loop stable and damped enough.
    // (Collected, then summed in order: the same bits whatever the thread count.)
    let violations: Vec<f64> = (0..n).into_par_iter().map(&violation).collect();
    let violation: f64 = violations.iter().sum();
    if violation > 0.0 {
        return Evaluation {
            cost: infeasible_cost(0, violation),
            worst: first,
            simulations: 1,
            pruned: false,
        };
    }
    // The rest in parallel: each run still stops once it is worse than the bar.
    let rest: Vec<(usize, (f64, bool))> = (0..n)
        .into_par_iter()
        .filter(|&i| i != first)
        .map(|i| (i, run(i)))
        .collect();
    let (mut worst, mut worst_cost, mut pruned) = (first, first_cost, false);
    for (i, (c, stopped)) in rest {
        pruned |= stopped;
        if c > worst_cost {
            worst_cost = c;
            worst = i;
        }
    }
    Evaluation {
        cost: worst_cost,
        worst,
        simulations: n as u32,
        pruned,
    }
}
