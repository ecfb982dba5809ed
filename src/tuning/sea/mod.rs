//! The sea objective of `tune-gains` (`[tuning] objective = "sea"`): gains judged by the
//! worst pitch RMS over designs × conditions × sea states × actuators, the towfish on the
//! dynamic cable behind the ship (MODEL.md section 10).
//!
//! The search's cost is the **spectral** pitch RMS of the loop linearised about its steady tow
//! ([`crate::seakeeping::LinearTow`]): Σ a_i²/2 |θ̂(ω_e,i)|² over the sea state's components,
//! the mean square every seeded realisation of those components gives the linearised loop
//! (the phases drop out). It is the limit of common random numbers over all seeds: smooth in
//! the gains (Nelder–Mead needs that) and free of a record's sampling error (±10 % in the
//! variance of a 600 s record). Constraints: the step scenarios' worst settling time at most
//! `max_settling_s`, their damping/stability constraints as for the settling objective, every
//! sea loop's linearisation stable (towfish, controller and cable together), and an optional
//! limit on the RMS elevator rate.
//!
//! What linearisation leaves out (saturation, the rate limit, stall, slack) is measured by the
//! **check**: every gain set compared (the paper's, the settling-tuned, the sea-tuned) run in
//! the time domain on the same seeded realisation of each sea state ([`sea_gain_set`]).
mod check;
mod judge;
mod objective;
mod placement;

pub use check::{
    GainSetLabel, SeaCheck, SeaCheckStatus, SeaGainSet, SeaPerformance, SeaStateWorst, SeaTuning,
    check_case, check_realisation, sea_gain_set,
};
pub use judge::{
    JUDGED, Judged, JudgedCandidate, RateAnswer, ScenarioJudgement, TimeDomain,
    TimeDomainJudgement, TimeDomainSummary, judge_candidates, minimum_rate_limit,
};
pub use objective::{SCREEN_SIGMAS, SeaObjective};
pub use placement::{PlacementSea, design_sea, placement_sea};

use rayon::prelude::*;

use super::scenarios::{tuning_condition, tuning_designs};
use super::{Progress, TuneError};
use crate::cable::LumpedLine;
use crate::dynamics::SimSetup;
use crate::model::{Controller, Design, SeaTuningSpec, TuningSpec};
use crate::problem::Problem;
use crate::sea::Realisation;
use crate::seakeeping::{
    CableRunSetup, Eliminated, LinearTow, STABLE_RATE_STEP, SpectralRms, TowfishBlock, components,
};

/// One sea state met by a sea loop: its realisation and the cable eliminated at its
/// encounter frequencies.
#[derive(Debug, Clone)]
pub struct SeaCase {
    pub sea_state: String,
    pub realisation: Realisation,
    pub eliminated: Eliminated,
}

/// One towfish on its cable: a design at a condition with an actuator, linearised about its
/// steady tow, and the sea states it meets.
#[derive(Debug, Clone)]
pub struct SeaLoop {
    /// `design/condition/actuator`.
    pub name: String,
    pub setup: CableRunSetup,
    pub linear: LinearTow,
    pub seas: Vec<SeaCase>,
}

impl SeaLoop {
    /// The scenario name of sea case `k`: `design/condition/sea_state/actuator`.
    pub fn scenario(&self, k: usize) -> String {
        let (head, actuator) = self.name.rsplit_once('/').unwrap_or((&self.name, ""));
        sea_scenario_name(head, &self.seas[k].sea_state, actuator)
    }
}

/// A sea scenario's name: `head/sea_state/actuator`, `head` being `design/condition` (or, on
/// the design map, the condition alone).
pub fn sea_scenario_name(head: &str, sea_state: &str, actuator: &str) -> String {
    format!("{head}/{sea_state}/{actuator}")
}

/// The sea loops of the tuning set: designs × conditions × actuators, each meeting every sea
/// state of `sea` (built in parallel, in that order).
pub fn sea_loops(
    p: &Problem,
    spec: &TuningSpec,
    sea: &SeaTuningSpec,
    max_margin: Option<Design>,
) -> Result<Vec<SeaLoop>, TuneError> {
    let cable = p.cable.clone().ok_or(TuneError::NoSeaSet)?;
    let designs = tuning_designs(p, spec, max_margin)?;
    let mut jobs = Vec::new();
    for (dname, design) in &designs {
        for (cname, &length) in spec.conditions.iter().zip(&sea.cable_lengths) {
            let cond = tuning_condition(p, cname)?;
            for variant in &spec.actuators {
                let mut sim = SimSetup::new(p, cond, *design);
                sim.disturbances = Vec::new();
                sim.dt = p.simulation.dt;
                sim.horizon = sea.check_horizon;
                sim.actuator = variant.actuator.clone();
                let name = format!("{dname}/{cname}/{}", variant.name);
                jobs.push((name, sim, length));
            }
        }
    }
    let seas: Vec<&crate::sea::SeaState> = sea
        .sea_states
        .iter()
        .map(|n| {
            p.sea_states
                .iter()
                .find(|s| &s.name == n)
                .expect("validated: tuning.sea_states name [[sea_state]]s")
        })
        .collect();
    // Collected in order, then the first error in that order: the same error whatever the
    // thread count (a parallel collect into `Result` stops at whichever fails first in time).
    let built: Vec<Result<SeaLoop, TuneError>> = jobs
        .into_par_iter()
        .map(|(name, sim, length)| {
            let line = LumpedLine::new(&cable, length, sea.segments, p.water.density)
                .ok_or(TuneError::NoSeaSet)?;
            let setup = CableRunSetup {
                sim,
                cable: cable.clone(),
                line,
                warmup: sea.check_warmup,
                rate_step: STABLE_RATE_STEP,
            };
            let linear = LinearTow::new(&setup).map_err(|source| TuneError::Sea {
                scenario: name.clone(),
                source,
            })?;
            let cases = seas
                .iter()
                .map(|s| {
                    let realisation = Realisation::new(s, setup.sim.speed);
                    let (omegas, _) = components(&realisation);
                    SeaCase {
                        sea_state: s.name.clone(),
                        eliminated: linear.eliminate(&omegas),
                        realisation,
                    }
                })
                .collect();
            Ok(SeaLoop {
                name,
                setup,
                linear,
                seas: cases,
            })
        })
        .collect();
    built.into_iter().collect()
}

/// The linearised loops' towfish rows under `controller`, one per loop.
pub(super) fn blocks(loops: &[SeaLoop], controller: &Controller) -> Vec<TowfishBlock> {
    loops
        .par_iter()
        .map(|l| l.linear.towfish_block(controller))
        .collect()
}

/// Every (loop, sea case) index pair, loop by loop: the sea scenarios' order.
pub(super) fn cases(loops: &[SeaLoop]) -> Vec<(usize, usize)> {
    loops
        .iter()
        .enumerate()
        .flat_map(|(i, l)| (0..l.seas.len()).map(move |k| (i, k)))
        .collect()
}

/// The spectral RMS of every (loop, sea case) under `blocks`, loop by loop.
pub(super) fn spectral(loops: &[SeaLoop], blocks: &[TowfishBlock]) -> Vec<SpectralRms> {
    cases(loops)
        .par_iter()
        .map(|&(i, k)| {
            let c = &loops[i].seas[k];
            c.eliminated.rms(&blocks[i], &c.realisation.amplitude)
        })
        .collect()
}

/// Progress of the sea search and check, shifted after the settling search's steps.
pub(super) struct After<'a> {
    pub inner: &'a dyn Progress,
    pub offset: u64,
}

impl Progress for After<'_> {
    fn step(&self, phase: &'static str, step: u64, best: f64) {
        self.inner.step(phase, self.offset + step, best);
    }
}
