//! The roll objective as the gain search sees it: the worst roll settling time t_s − t_d into
//! the band over the roll scenarios, ranked as the pitch cost is ([`feasible_cost`] on the roll
//! metrics, pruned against the incumbent, a sustained oscillation infeasible), with every
//! scenario's linearised six-degree-of-freedom loop stable (or only its roll mode, with
//! `roll_loop_stable = false`) and its roll mode damped at least `roll_min_damping_ratio` as
//! hard constraints ([`loop_violation`]).

use super::RollScenario;
use crate::dynamics::{Metrics, MetricsSpec, Observer, SimError};
use crate::model::{RollController, TuningSpec};
use crate::six_dof::{
    MetricsAccumulator6, Sample6, Stability6, analyse_stability6, simulate6_with,
};
use crate::tuning::cost::{
    CostModel, Evaluation, Gains, evaluate_runs, infeasible_cost, loop_violation, out_of_bounds,
};
use crate::tuning::watch::Watch;

/// The roll PID with gains `g` = (K_pφ, K_dφ, K_iφ).
pub fn roll_controller(g: &Gains) -> RollController {
    RollController {
        kp: g[0],
        kd: g[1],
        ki: g[2],
    }
}

/// [`Watch`] on φ about φ_d.
struct RollWatch(Watch);

impl Observer<Sample6> for RollWatch {
    fn observe(&mut self, _k: usize, s: &Sample6) {
        self.0.see(s.t, s.phi());
    }

    fn keep_going(&self) -> bool {
        self.0.keep_going()
    }
}

/// One roll scenario's run under the roll PID `roll`: its cost and, unless pruned (worse than
/// `bar`), its roll metrics (φ about φ_d, section 6's measures).
pub fn roll_scenario_cost(
    s: &RollScenario,
    roll: RollController,
    band: f64,
    bar: f64,
) -> Result<(f64, Option<Metrics>), SimError> {
    let setup = s.setup.clone().with_roll_gains(roll);
    let spec = MetricsSpec {
        band,
        ..MetricsSpec::default()
    };
    let acc = MetricsAccumulator6::new(&setup, &spec);
    let from = setup.steps().iter().map(|l| l.start).fold(0.0, f64::max);
    let watch = Watch::new(setup.roll_target, band, from, bar, setup.base.horizon);
    let mut both = (acc, RollWatch(watch));
    simulate6_with(&setup, &mut both)?;
    let (acc, RollWatch(watch)) = both;
    Ok(watch.cost(|| acc.finish().roll))
}

/// The linearisation of a roll scenario under `roll` (about its trim: the same for every step).
pub fn roll_stability(s: &RollScenario, roll: RollController) -> Result<Stability6, SimError> {
    analyse_stability6(&s.setup.clone().with_roll_gains(roll))
}

/// The roll constraints of one scenario: 0 when its linearised loop is stable (with
/// `whole_loop`; else its roll mode) and its roll mode damped at least `min_zeta` (a loop
/// without an oscillatory roll mode is not oscillating in roll), otherwise how much it misses
/// by.
pub fn roll_violation(
    s: &RollScenario,
    roll: RollController,
    min_zeta: f64,
    whole_loop: bool,
) -> f64 {
    let Ok(st) = roll_stability(s, roll) else {
        return 10.0;
    };
    let zeta = st.roll.map_or(1.0, |r| r.mode.damping_ratio);
    let (stable, rate) = match (whole_loop, st.roll) {
        (true, _) => (st.stable, st.max_real),
        (false, Some(r)) => (r.mode.re < 0.0, r.mode.re),
        (false, None) => (true, 0.0),
    };
    loop_violation(stable, rate, zeta, min_zeta)
}

/// The roll objective. `spec` is the roll search's (the roll box and constraint: see
/// [`super::roll_search_spec`]).
pub struct RollSettling<'a> {
    pub scenarios: &'a [RollScenario],
    pub spec: &'a TuningSpec,
}

impl CostModel for RollSettling<'_> {
    fn evaluate(&self, g: &Gains, bar: f64, first: usize) -> Evaluation {
        if let Some(e) = out_of_bounds(self.spec, g, first) {
            return e;
        }
        let roll = roll_controller(g);
        let band = self.spec.band;
        // (cost, stopped early)
        let run = |i: usize| match roll_scenario_cost(&self.scenarios[i], roll, band, bar) {
            Ok((c, m)) => (c, m.is_none()),
            Err(_) => (infeasible_cost(0, 1e3), false),
        };
        let (zeta, whole) = (self.spec.min_damping_ratio, self.spec.roll.loop_stable);
        let violation = |i: usize| roll_violation(&self.scenarios[i], roll, zeta, whole);
        evaluate_runs(self.scenarios.len(), first, bar, run, violation)
    }
}
