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

use rayon::prelude::*;
use serde::Serialize;

use super::cost::{
    CostModel, Evaluation, Gains, INFEASIBLE, controller_with, evaluate, infeasible_cost,
    out_of_bounds,
};
use super::scenarios::{tuning_condition, tuning_designs};
use super::{GainsReport, Progress, TuneError, TuneScenario};
use crate::analysis::ramp_of;
use crate::cable::LumpedLine;
use crate::dynamics::SimSetup;
use crate::model::{Controller, Design, SeaTuningSpec, TuningSpec};
use crate::problem::Problem;
use crate::sea::{HeaveTrack, Realisation, ShipMotion};
use crate::seakeeping::{
    CableRunError, CableRunSetup, Condensed, LinearTow, STABLE_RATE_STEP, SpectralRms,
    TowfishBlock, components, run_cable,
};

/// One sea state met by a sea loop: its realisation and the cable condensed at its
/// encounter frequencies.
#[derive(Debug, Clone)]
pub struct SeaCase {
    pub sea_state: String,
    pub realisation: Realisation,
    pub condensed: Condensed,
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
        format!("{head}/{}/{actuator}", self.seas[k].sea_state)
    }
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
    jobs.into_par_iter()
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
                        condensed: linear.condense(&omegas),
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
        .collect()
}

/// The linearised loops' towfish rows under `controller`, one per loop.
fn blocks(loops: &[SeaLoop], controller: &Controller) -> Vec<TowfishBlock> {
    loops
        .par_iter()
        .map(|l| l.linear.towfish_block(controller))
        .collect()
}

/// Every (loop, sea case) index pair, loop by loop: the sea scenarios' order.
fn cases(loops: &[SeaLoop]) -> Vec<(usize, usize)> {
    loops
        .iter()
        .enumerate()
        .flat_map(|(i, l)| (0..l.seas.len()).map(move |k| (i, k)))
        .collect()
}

/// The spectral RMS of every (loop, sea case) under `blocks`, loop by loop.
fn spectral(loops: &[SeaLoop], blocks: &[TowfishBlock]) -> Vec<SpectralRms> {
    cases(loops)
        .par_iter()
        .map(|&(i, k)| {
            let c = &loops[i].seas[k];
            c.condensed.rms(&blocks[i], &c.realisation.amplitude)
        })
        .collect()
}

/// The sea objective as the search sees it.
pub struct SeaObjective<'a> {
    pub steps: &'a [TuneScenario],
    pub loops: &'a [SeaLoop],
    pub spec: &'a TuningSpec,
    pub sea: &'a SeaTuningSpec,
    pub base: &'a Controller,
}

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
        Evaluation {
            cost,
            worst,
            simulations: steps.simulations,
            pruned: false,
        }
    }
}

impl SeaObjective<'_> {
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

/// A time-domain run of one sea scenario (MODEL.md section 10, nonlinear), with units.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SeaCheck {
    /// "ok", "slack" (the cable went slack for good and the run stopped), or "non-finite" (the
    /// run diverged; every number is then NaN, null in JSON).
    pub status: &'static str,
    pub pitch_rms_deg: f64,
    pub pitch_max_deviation_deg: f64,
    pub depth_rms_m: f64,
    pub elevator_rate_rms_degps: f64,
    pub saturated_time_s: f64,
    pub stalled_time_s: f64,
    pub slack_time_s: f64,
}

/// One gain set in one sea scenario.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SeaPerformance {
    /// `design/condition/sea_state/actuator`.
    pub scenario: String,
    pub sea_state: String,
    /// The linearised loop's RMS values (the search's measure).
    pub spectral_pitch_rms_deg: f64,
    pub spectral_depth_rms_m: f64,
    pub spectral_elevator_rms_deg: f64,
    pub spectral_elevator_rate_rms_degps: f64,
    /// The linearised towfish–cable loop's largest Re λ, 1/s (< 0: stable).
    pub max_real_part_per_s: Option<f64>,
    /// The time-domain run on the sea state's seeded realisation (`None`: not run).
    pub check: Option<SeaCheck>,
}

/// A gain set's worst case in one sea state (over designs, conditions and actuators).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SeaStateWorst {
    pub sea_state: String,
    pub spectral_pitch_rms_deg: f64,
    pub spectral_elevator_rate_rms_degps: f64,
    pub check_pitch_rms_deg: Option<f64>,
    pub check_pitch_max_deviation_deg: Option<f64>,
    pub check_elevator_rate_rms_degps: Option<f64>,
    pub check_saturated_time_s: Option<f64>,
    pub check_stalled_time_s: Option<f64>,
}

/// One gain set judged by both objectives.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SeaGainSet {
    /// "paper", "settling" (the settling objective's answer) or "sea".
    pub label: &'static str,
    pub kp: f64,
    pub kd: f64,
    pub ki: f64,
    /// Worst settling time over the step scenarios, s (`None`: some do not settle).
    pub worst_settling_time_s: Option<f64>,
    /// Step scenarios settled, of `steps`.
    pub settled: usize,
    pub steps: usize,
    /// Worst spectral pitch RMS over the sea scenarios, deg.
    pub worst_spectral_pitch_rms_deg: f64,
    /// Worst time-domain pitch RMS, deg (`None` when not checked).
    pub worst_check_pitch_rms_deg: Option<f64>,
    pub sea_states: Vec<SeaStateWorst>,
    pub scenarios: Vec<SeaPerformance>,
}

/// The sea objective's answer and the gain sets compared by it.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SeaTuning {
    pub sea_states: Vec<String>,
    pub scenario_count: usize,
    pub segments: usize,
    pub cable_lengths_m: Vec<f64>,
    pub max_settling_s: f64,
    pub max_elevator_rate_rms_degps: Option<f64>,
    pub rate_limit_sigmas: Option<f64>,
    pub check_horizon_s: f64,
    pub check_warmup_s: f64,
    /// The seeds of the sea states' realisations the check ran on.
    pub check_seeds: Vec<u64>,
    /// Whether the sea-tuned gains meet every constraint; if not, what they miss (the search
    /// then returns the gains that miss least: no gains of the box meet them all).
    pub feasible: bool,
    pub violations: Vec<String>,
    /// paper, settling, sea.
    pub gain_sets: Vec<SeaGainSet>,
    /// The sea search: candidates, simulations (step runs), and (evaluations, best worst
    /// spectral pitch RMS in deg) after each swarm iteration and polish step.
    pub evaluations: u64,
    pub simulations: u64,
    pub convergence: Vec<(u64, f64)>,
}

/// Run sea case `k` of `l` in the time domain under `controller`.
pub fn check_case(l: &SeaLoop, k: usize, controller: &Controller) -> Result<SeaCheck, TuneError> {
    let mut setup = l.setup.clone();
    setup.sim.controller = controller.clone();
    let motion = ShipMotion::Irregular(l.seas[k].realisation.clone());
    let track = HeaveTrack::new(
        &motion,
        setup.sim.dt,
        setup.sim.horizon,
        ramp_of(setup.warmup),
    );
    let r = match run_cable(&setup, &|t| track.at(t), &mut ()) {
        Ok(r) => r,
        // A gain set that diverges in this sea is an outcome of the check, not a failure.
        Err(CableRunError::NonFinite { .. }) => {
            return Ok(SeaCheck {
                status: "non-finite",
                pitch_rms_deg: f64::NAN,
                pitch_max_deviation_deg: f64::NAN,
                depth_rms_m: f64::NAN,
                elevator_rate_rms_degps: f64::NAN,
                saturated_time_s: f64::NAN,
                stalled_time_s: f64::NAN,
                slack_time_s: f64::NAN,
            });
        }
        Err(source) => {
            return Err(TuneError::Sea {
                scenario: l.scenario(k),
                source,
            });
        }
    };
    let m = r.metrics;
    Ok(SeaCheck {
        status: r.status.as_str(),
        pitch_rms_deg: m.pitch_rms.to_degrees(),
        pitch_max_deviation_deg: m.pitch_max_deviation.to_degrees(),
        depth_rms_m: m.depth_rms,
        elevator_rate_rms_degps: m.elevator_rate_rms.to_degrees(),
        saturated_time_s: m.saturated_time,
        stalled_time_s: m.stalled_time,
        slack_time_s: m.slack_time,
    })
}

/// Gain set `g` over the sea loops: spectral values and, when `check`, the time-domain runs
/// (in parallel; `done` is called after each).
pub fn sea_gain_set(
    label: &'static str,
    loops: &[SeaLoop],
    base: &Controller,
    g: &Gains,
    steps: &GainsReport,
    check: bool,
    done: &(dyn Fn() + Sync),
) -> Result<SeaGainSet, TuneError> {
    let controller = controller_with(base, g);
    let blocks = blocks(loops, &controller);
    let rms = spectral(loops, &blocks);
    let pairs = cases(loops);
    let re: Vec<Option<f64>> = loops
        .par_iter()
        .zip(&blocks)
        .map(|(l, b)| l.linear.max_real_part(b).ok())
        .collect();
    let checks: Vec<Option<SeaCheck>> = if check {
        pairs
            .par_iter()
            .map(|&(i, k)| {
                let c = check_case(&loops[i], k, &controller);
                done();
                c.map(Some)
            })
            .collect::<Result<_, _>>()?
    } else {
        vec![None; pairs.len()]
    };
    let scenarios: Vec<SeaPerformance> = pairs
        .iter()
        .zip(&rms)
        .zip(checks)
        .map(|((&(i, k), r), check)| SeaPerformance {
            scenario: loops[i].scenario(k),
            sea_state: loops[i].seas[k].sea_state.clone(),
            spectral_pitch_rms_deg: r.pitch.to_degrees(),
            spectral_depth_rms_m: r.depth,
            spectral_elevator_rms_deg: r.elevator.to_degrees(),
            spectral_elevator_rate_rms_degps: r.elevator_rate.to_degrees(),
            max_real_part_per_s: re[i],
            check,
        })
        .collect();
    let mut names: Vec<String> = Vec::new();
    for s in &scenarios {
        if !names.contains(&s.sea_state) {
            names.push(s.sea_state.clone());
        }
    }
    // The worst of a set; NaN (a diverged run) if any is.
    let max = |v: Vec<f64>| {
        v.into_iter().reduce(|a, b| {
            if a.is_nan() || b.is_nan() {
                f64::NAN
            } else {
                a.max(b)
            }
        })
    };
    let sea_states = names
        .into_iter()
        .map(|name| {
            let of: Vec<&SeaPerformance> =
                scenarios.iter().filter(|s| s.sea_state == name).collect();
            let checked = |f: fn(&SeaCheck) -> f64| -> Option<f64> {
                of.iter()
                    .map(|s| s.check.as_ref().map(f))
                    .collect::<Option<Vec<f64>>>()
                    .and_then(max)
            };
            SeaStateWorst {
                spectral_pitch_rms_deg: max(of.iter().map(|s| s.spectral_pitch_rms_deg).collect())
                    .unwrap_or(f64::NAN),
                spectral_elevator_rate_rms_degps: max(of
                    .iter()
                    .map(|s| s.spectral_elevator_rate_rms_degps)
                    .collect())
                .unwrap_or(f64::NAN),
                check_pitch_rms_deg: checked(|c| c.pitch_rms_deg),
                check_pitch_max_deviation_deg: checked(|c| c.pitch_max_deviation_deg),
                check_elevator_rate_rms_degps: checked(|c| c.elevator_rate_rms_degps),
                check_saturated_time_s: checked(|c| c.saturated_time_s),
                check_stalled_time_s: checked(|c| c.stalled_time_s),
                sea_state: name,
            }
        })
        .collect();
    Ok(SeaGainSet {
        label,
        kp: g[0],
        kd: g[1],
        ki: g[2],
        worst_settling_time_s: steps.worst_settling_time_s,
        settled: steps.settled,
        steps: steps.scenarios.len(),
        worst_spectral_pitch_rms_deg: max(scenarios
            .iter()
            .map(|s| s.spectral_pitch_rms_deg)
            .collect())
        .unwrap_or(f64::NAN),
        worst_check_pitch_rms_deg: scenarios
            .iter()
            .map(|s| s.check.as_ref().map(|c| c.pitch_rms_deg))
            .collect::<Option<Vec<f64>>>()
            .and_then(max),
        sea_states,
        scenarios,
    })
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

/// One placement's spectral pitch RMS in one sea state with the file's gains: the worst over
/// the tuning conditions and actuators (`place --sea`).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct PlacementSea {
    /// "max_margin" or a `[[point]]`'s name.
    pub design: String,
    pub r_cx_m: f64,
    pub x_g_m: f64,
    pub sea_state: String,
    /// Worst spectral pitch RMS, deg, and the scenario it is in (`None` on a failure).
    pub spectral_pitch_rms_deg: Option<f64>,
    pub worst_scenario: Option<String>,
    /// The elevator's RMS angle and rate in that scenario, deg and deg/s.
    pub spectral_elevator_rms_deg: Option<f64>,
    pub spectral_elevator_rate_rms_degps: Option<f64>,
    /// `None` when every loop linearises; else why one does not (no steady tow, say).
    pub failure: Option<String>,
}

/// The pitch RMS each placement (the max-margin point, then every `[[point]]`) would see in
/// each sea state of the tuning sea set, with the problem's own controller: the linearised
/// loops of [`sea_loops`] over the tuning conditions and actuators, worst case per sea state.
pub fn placement_sea(p: &Problem, max_margin: Design) -> Result<Vec<PlacementSea>, TuneError> {
    let mut spec = p.tuning.clone().ok_or(TuneError::NoSpec)?;
    let sea = spec.sea.clone().ok_or(TuneError::NoSeaSet)?;
    let mut designs = vec![("max_margin".to_string(), max_margin)];
    designs.extend(
        p.points
            .iter()
            .map(|pt| (pt.name.clone(), p.design_at(pt.r_cx, pt.x_g))),
    );
    let mut out = Vec::new();
    for (name, design) in designs {
        spec.include_max_margin = true;
        spec.points = Vec::new();
        let rows: Vec<PlacementSea> = match sea_loops(p, &spec, &sea, Some(design)) {
            Ok(loops) => {
                let blocks = blocks(&loops, &p.controller);
                let rms = spectral(&loops, &blocks);
                let stable: Vec<bool> = loops
                    .par_iter()
                    .zip(&blocks)
                    .map(|(l, b)| l.linear.max_real_part(b).is_ok_and(|r| r < 0.0))
                    .collect();
                // Per sea state: the worst (RMS, scenario), or why there is none.
                type Worst = Option<Result<(SpectralRms, String), String>>;
                let mut worst: Vec<Worst> = vec![None; sea.sea_states.len()];
                for (&(i, j), r) in cases(&loops).iter().zip(&rms) {
                    let scenario = loops[i].scenario(j).replacen("max_margin", &name, 1);
                    let bad = if !stable[i] {
                        Some(format!(
                            "unstable: the linearised loop {scenario} with the file's gains"
                        ))
                    } else if !r.pitch.is_finite() {
                        Some(format!("non-finite response in {scenario}"))
                    } else {
                        None
                    };
                    // A failure sticks; otherwise the larger pitch RMS wins.
                    let keep = match (&worst[j], &bad) {
                        (Some(Err(_)), _) => true,
                        (Some(Ok(w)), None) => w.0.pitch >= r.pitch,
                        _ => false,
                    };
                    if !keep {
                        worst[j] = Some(match bad {
                            Some(why) => Err(why),
                            None => Ok((*r, scenario)),
                        });
                    }
                }
                sea.sea_states
                    .iter()
                    .zip(worst)
                    .map(|(s, w)| {
                        let row = PlacementSea {
                            design: name.clone(),
                            r_cx_m: design.r_cx,
                            x_g_m: design.x_g,
                            sea_state: s.clone(),
                            spectral_pitch_rms_deg: None,
                            worst_scenario: None,
                            spectral_elevator_rms_deg: None,
                            spectral_elevator_rate_rms_degps: None,
                            failure: None,
                        };
                        match w.unwrap_or_else(|| Err("no sea loop".into())) {
                            Ok((r, scenario)) => PlacementSea {
                                spectral_pitch_rms_deg: Some(r.pitch.to_degrees()),
                                worst_scenario: Some(scenario),
                                spectral_elevator_rms_deg: Some(r.elevator.to_degrees()),
                                spectral_elevator_rate_rms_degps: Some(
                                    r.elevator_rate.to_degrees(),
                                ),
                                ..row
                            },
                            Err(why) => PlacementSea {
                                failure: Some(why),
                                ..row
                            },
                        }
                    })
                    .collect()
            }
            Err(TuneError::Sea { source, .. }) => sea
                .sea_states
                .iter()
                .map(|s| PlacementSea {
                    design: name.clone(),
                    r_cx_m: design.r_cx,
                    x_g_m: design.x_g,
                    sea_state: s.clone(),
                    spectral_pitch_rms_deg: None,
                    worst_scenario: None,
                    spectral_elevator_rms_deg: None,
                    spectral_elevator_rate_rms_degps: None,
                    failure: Some(source.to_string()),
                })
                .collect(),
            Err(e) => return Err(e),
        };
        out.extend(rows);
    }
    Ok(out)
}
