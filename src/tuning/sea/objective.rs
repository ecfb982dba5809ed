//! The sea objective as the gain search sees it: the worst spectral pitch RMS, pruned against
//! the incumbent, then the constraints in order of cost (module [`super`]).

use std::sync::Mutex;

use rayon::prelude::*;

use super::{SeaGainSet, SeaLoop, blocks, spectral};
use crate::model::{Controller, SeaTuningSpec, TuningSpec};
use crate::tuning::cost::{
    CostModel, Evaluation, Gains, INFEASIBLE, controller_with, evaluate, infeasible_cost,
    out_of_bounds,
};
use crate::tuning::{GainsReport, TuneScenario};

/// The sea objective as the search sees it.
pub struct SeaObjective<'a> {
    pub steps: &'a [TuneScenario],
    pub loops: &'a [SeaLoop],
    pub spec: &'a TuningSpec,
    pub sea: &'a SeaTuningSpec,
    pub base: &'a Controller,
    /// The time-domain screen (`sea_evaluation = "time-domain"`): a candidate whose linearised
    /// elevator rate at [`SCREEN_SIGMAS`] σ exceeds a rate limit, or whose trim plus that many σ
    /// of deflection reaches δ_max, is infeasible before any run.
    pub screen: bool,
    /// Every candidate that meets all constraints, with its cost (for the time-domain
    /// judgement of the best few).
    pub record: Option<&'a Mutex<Vec<(f64, Gains)>>>,
}

/// σ of the linearised loop's Gaussian elevator motion the screen asks to fit the actuator.
pub const SCREEN_SIGMAS: f64 = 3.0;

impl SeaObjective<'_> {
    /// The RMS elevator rate each sea scenario may have, rad/s (loop by loop, as
    /// [`spectral`]): the file's `max_elevator_rate_rms_degps`, and for an actuator with a
    /// rate limit δ̇_max at most δ̇_max / `rate_limit_sigmas` when that is set (the Gaussian
    /// rate the linearised loop asks for then stays inside the limit that many σ).
    pub fn rate_limits(&self) -> Vec<Option<f64>> {
        self.loops
            .iter()
            .flat_map(|l| {
                let own = l
                    .setup
                    .sim
                    .actuator
                    .rate_limit
                    .zip(self.sea.rate_limit_sigmas)
                    .map(|(lim, k)| lim / k);
                let limit = match (self.sea.max_elevator_rate_rms, own) {
                    (Some(a), Some(b)) => Some(a.min(b)),
                    (a, b) => a.or(b),
                };
                std::iter::repeat_n(limit, l.seas.len())
            })
            .collect()
    }
}

impl CostModel for SeaObjective<'_> {
    /// The worst spectral pitch RMS (rad); candidates at or above `bar` stop there
    /// (constraints unchecked: they can never become the incumbent). Then, in order of cost:
    /// the elevator-rate limit, the step scenarios (settling within `max_settling_s`, their
    /// stability and damping), the whole linearised sea loops' stability.
    fn evaluate(&self, g: &Gains, bar: f64, first: usize) -> Evaluation {
        if let Some(e) = out_of_bounds(self.spec, g, first) {
            return e;
        }
        let controller = controller_with(self.base, g);
        let blocks = blocks(self.loops, &controller);
        let rms = spectral(self.loops, &blocks);
        let (worst, cost) =
            rms.iter()
                .enumerate()
                .fold((first, f64::NEG_INFINITY), |(wi, wc), (i, r)| {
                    if r.pitch > wc || !r.pitch.is_finite() {
                        (
                            i,
                            if r.pitch.is_finite() {
                                r.pitch
                            } else {
                                f64::INFINITY
                            },
                        )
                    } else {
                        (wi, wc)
                    }
                });
        let fail = |violation: f64, simulations: u32| Evaluation {
            cost: infeasible_cost(0, violation),
            worst,
            simulations,
            pruned: false,
        };
        if !cost.is_finite() {
            return fail(1e3, 0);
        }
        if cost >= bar {
            return Evaluation {
                cost,
                worst,
                simulations: 0,
                pruned: true,
            };
        }
        let v: f64 = rms
            .iter()
            .zip(self.rate_limits())
            .map(|(r, limit)| limit.map_or(0.0, |l| (r.elevator_rate / l - 1.0).max(0.0)))
            .sum();
        if v > 0.0 {
            return fail(v, 0);
        }
        if self.screen {
            let v = self.screen_violation(&rms);
            if v > 0.0 {
                return fail(v, 0);
            }
        }
        let max = self.sea.max_settling;
        let steps = evaluate(self.steps, self.spec, self.base, g, max, 0);
        if steps.cost >= INFEASIBLE {
            return Evaluation { worst, ..steps };
        }
        if steps.cost > max {
            return fail((steps.cost - max) / max, steps.simulations);
        }
        let re: Vec<Result<f64, String>> = self
            .loops
            .par_iter()
            .zip(&blocks)
            .map(|(l, b)| l.linear.max_real_part(b))
            .collect();
        let unstable: f64 = re
            .iter()
            .map(|r| match r {
                Ok(x) if *x < 0.0 => 0.0,
                Ok(x) => 1.0 + x,
                Err(_) => 10.0,
            })
            .sum();
        if unstable > 0.0 {
            return fail(unstable, steps.simulations);
        }
        if let Some(r) = self.record {
            r.lock().expect("lock").push((cost, *g));
        }
        Evaluation {
            cost,
            worst,
            simulations: steps.simulations,
            pruned: false,
        }
    }
}

impl SeaObjective<'_> {
    /// How far the linearised sea loops' elevator motion at [`SCREEN_SIGMAS`] σ is beyond the
    /// actuator (its rate limit, δ_max less the trim), summed relative excess (0: inside).
    pub fn screen_violation(&self, rms: &[crate::seakeeping::SpectralRms]) -> f64 {
        let per_case = super::cases(self.loops);
        per_case
            .iter()
            .zip(rms)
            .map(|(&(i, _), r)| {
                let sim = &self.loops[i].setup.sim;
                let rate = sim
                    .actuator
                    .rate_limit
                    .filter(|_| sim.actuator.time_constant.is_some_and(|t| t > 0.0))
                    .map_or(0.0, |l| {
                        (SCREEN_SIGMAS * r.elevator_rate / l - 1.0).max(0.0)
                    });
                let room = sim.elevators.delta_max - self.loops[i].linear.steady.delta.abs();
                let deflection = (SCREEN_SIGMAS * r.elevator / room.max(1e-9) - 1.0).max(0.0);
                rate + deflection
            })
            .sum()
    }

    /// What gain set `g` (its step report `steps`) misses of the constraints, in words
    /// (empty: it meets them all).
    pub fn violations(&self, g: &SeaGainSet, steps: &GainsReport) -> Vec<String> {
        let mut out = Vec::new();
        match steps.worst_settling_time_s {
            None => out.push(format!(
                "max_settling_s: {} of {} step scenarios settle",
                steps.settled,
                steps.scenarios.len()
            )),
            Some(t) if t > self.sea.max_settling => out.push(format!(
                "max_settling_s: the worst settling time is {t:.3} s > {} s",
                self.sea.max_settling
            )),
            Some(_) => {}
        }
        for s in &steps.scenarios {
            match (s.stable, s.damping_ratio) {
                (Some(true), Some(z)) if z >= self.spec.min_damping_ratio => {}
                (_, z) => out.push(format!(
                    "min_damping_ratio: step scenario {} has ζ = {} (stable: {:?})",
                    s.scenario,
                    z.map_or("none".into(), |z| format!("{z:.3}")),
                    s.stable
                )),
            }
        }
        for (s, limit) in g.scenarios.iter().zip(self.rate_limits()) {
            if let Some(l) = limit
                && s.spectral_elevator_rate_rms_degps > l.to_degrees() * (1.0 + 1e-9)
            {
                out.push(format!(
                    "elevator rate: {} asks for {:.3}°/s RMS > {:.3}°/s",
                    s.scenario,
                    s.spectral_elevator_rate_rms_degps,
                    l.to_degrees()
                ));
            }
            if !s.max_real_part_per_s.is_some_and(|r| r < 0.0) {
                out.push(format!(
                    "stability: the linearised sea loop {} is unstable (max Re λ {:?} 1/s)",
                    s.scenario, s.max_real_part_per_s
                ));
            }
        }
        out
    }
}
