//! The roll loop's tune (MODEL.md section 11): roll PID gains (K_pφ, K_dφ, K_iφ) that
//! minimise the worst roll settling time t_s − t_d into the band after rolling-moment steps,
//! over the tuning set's designs × conditions × steps × actuators, each a six-degree-of-freedom
//! run from trim. The roll search runs **after** the pitch one, with the pitch gains held at
//! the tuned ones: the pitch answer stays what it was, and the search is three-dimensional
//! (tuning both together would be a six-dimensional search over runs ten times the cost of a
//! pitch-plane run). The same search ([`search`]: seeded swarm, then Nelder–Mead; bit-identical
//! for any thread count) over the roll box, with its own swarm size (`roll_particles`,
//! `roll_iterations`, `roll_polish_iterations`). Constraints: every scenario's linearised loop
//! (all twelve states, the PIDs and actuators; about the trim) stable — or with
//! `roll_loop_stable = false` only its roll mode — and its roll mode damped at least
//! `roll_min_damping_ratio`.

mod cost;
mod scenarios;

pub use cost::{RollSettling, roll_controller, roll_scenario_cost, roll_stability, roll_violation};
pub use scenarios::{RollScenario, roll_authority, roll_scenarios};

use serde::Serialize;

use super::TuneError;
use super::cost::{Gains, INFEASIBLE};
use super::gains_report::{GainsReport, Linearised, Roll, ScenarioPerformance};
use super::search::{Progress, search};
use crate::model::{Controller, Design, TuningSpec};
use crate::problem::Problem;

/// One roll scenario's performance under one roll gain set (the deviation is the heel).
pub type RollScenarioPerformance = ScenarioPerformance<Roll>;

/// A roll gain set's performance over the roll scenarios (K_pφ dimensionless, K_dφ s, K_iφ
/// 1/s); its least damping ratio is the roll mode's.
pub type RollGainsReport = GainsReport<Roll>;

/// The pitch gains the roll tune held.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct PitchGains {
    pub kp: f64,
    pub kd: f64,
    pub ki: f64,
}

/// The answer of [`tune_roll`].
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct RollTuneReport {
    pub seed: u64,
    pub scenario_count: usize,
    /// The rolling-moment steps, N·m.
    pub disturbances_nm: Vec<f64>,
    pub min_damping_ratio: f64,
    /// Whether every mode of the linearised loops had to be stable (`roll_loop_stable`) or
    /// only the roll mode.
    pub loop_stable: bool,
    /// The pitch gains held during the roll tune.
    pub pitch: PitchGains,
    /// The file's roll gains (the paper's: none, 0, 0, 0) and the tuned ones.
    pub paper: RollGainsReport,
    pub tuned: RollGainsReport,
    /// Whether the tuned gains meet every constraint (no gains of the box may); when not,
    /// `tuned` are the gains that miss least and `violations` says what they miss.
    pub feasible: bool,
    pub violations: Vec<String>,
    /// The tuned gains' least roll-mode damping ratio over the scenarios.
    pub roll_mode_damping: Option<f64>,
    /// Simulations the roll search ran (pruned ones included), candidates it evaluated.
    pub simulations: u64,
    pub evaluations: u64,
    /// (evaluations, best cost) after each swarm iteration and polish step.
    pub convergence: Vec<(u64, f64)>,
}

/// The roll search's spec: the tuning spec with the roll box, the roll damping constraint,
/// the roll swarm and `seed` (what [`search`] reads of it).
pub fn roll_search_spec(spec: &TuningSpec, seed: u64) -> TuningSpec {
    let r = &spec.roll;
    TuningSpec {
        kp: r.kp,
        kd: r.kd,
        ki: r.ki,
        min_damping_ratio: r.min_damping_ratio,
        particles: r.particles,
        iterations: r.iterations,
        polish_iterations: r.polish_iterations,
        seed,
        ..spec.clone()
    }
}

/// Progress steps of the roll search (as [`super::progress_steps`]).
pub fn roll_progress_steps(spec: &TuningSpec) -> u64 {
    super::progress_steps(&roll_search_spec(spec, spec.seed))
}

/// Full evaluation (no early stopping) of the roll gains `g` over the roll scenarios.
pub fn roll_gains_report(
    scenarios: &[RollScenario],
    g: &Gains,
    band: f64,
) -> Result<RollGainsReport, TuneError> {
    let roll = roll_controller(g);
    GainsReport::collect(
        g,
        scenarios.iter().map(|s| {
            let (cost, m) = roll_scenario_cost(s, roll, band, f64::INFINITY)
                .map_err(|source| TuneError::simulating(&s.name, source))?;
            let m = m.expect("never pruned against an infinite bar");
            let lin = roll_stability(s, roll).ok().map(|st| Linearised {
                damping_ratio: st.roll.map(|r| r.mode.damping_ratio),
                frequency: st.roll.map(|r| r.mode.natural_frequency),
                max_real: st.max_real,
                stable: st.stable,
            });
            let row = ScenarioPerformance::new(&s.name, &m, s.setup.roll_target, lin);
            Ok((cost, row))
        }),
    )
}

/// What the tuned roll gains miss, scenario by scenario (empty when they meet everything);
/// with `whole_loop` an unstable linearised loop is one.
fn violations(r: &RollGainsReport, min_zeta: f64, whole_loop: bool) -> Vec<String> {
    let mut out = Vec::new();
    for s in &r.scenarios {
        match (s.stable, s.max_real_per_s) {
            (Some(false), Some(re)) if whole_loop => out.push(format!(
                "{}: the linearised loop is unstable (largest Re λ = {re:+.4} 1/s)",
                s.scenario
            )),
            (None, _) | (_, None) => out.push(format!("{}: no linearisation", s.scenario)),
            _ => {}
        }
        if let Some(z) = s.damping_ratio.filter(|&z| z < min_zeta) {
            out.push(format!(
                "{}: roll-mode damping ratio {z:.3} < roll_min_damping_ratio {min_zeta}",
                s.scenario
            ));
        }
    }
    out
}

/// Tune the roll gains of `p` with the pitch PID `pitch` held (e.g. the tuned pitch gains)
/// and the swarm seeded with `seed`: the roll scenario set of the problem's `[tuning]` (with
/// the max-margin placement of `place` when it includes it), the search, and the file's
/// (the paper's: no roll control) and the tuned roll gains side by side. Runs in the current
/// rayon pool; the same bytes whatever its size. Refuses a problem whose elevators have no
/// lateral offset ([`TuneError::NoRollAuthority`]).
pub fn tune_roll(
    p: &Problem,
    pitch: &Controller,
    seed: u64,
    progress: &dyn Progress,
) -> Result<RollTuneReport, TuneError> {
    let spec = p.tuning.as_ref().ok_or(TuneError::NoSpec)?;
    roll_authority(p)?;
    let mm = if spec.include_max_margin {
        Some(crate::analysis::place(p, None)?.max_margin.design)
    } else {
        None
    };
    tune_roll_with(p, mm, pitch, seed, progress)
}

/// [`tune_roll`] with the max-margin placement given (`None` unless the set includes it).
pub fn tune_roll_with(
    p: &Problem,
    max_margin: Option<Design>,
    pitch: &Controller,
    seed: u64,
    progress: &dyn Progress,
) -> Result<RollTuneReport, TuneError> {
    let spec = p.tuning.as_ref().ok_or(TuneError::NoSpec)?;
    let scenarios = roll_scenarios(p, spec, max_margin, pitch)?;
    let search_spec = roll_search_spec(spec, seed);
    let model = RollSettling {
        scenarios: &scenarios,
        spec: &search_spec,
    };
    let found = search(&model, &search_spec, progress)?;
    let file = p.lateral.roll;
    let paper = roll_gains_report(&scenarios, &[file.kp, file.kd, file.ki], spec.band)?;
    let tuned = roll_gains_report(&scenarios, &found.gains, spec.band)?;
    let feasible = found.cost < INFEASIBLE;
    let mut missed = if feasible {
        Vec::new()
    } else {
        violations(&tuned, spec.roll.min_damping_ratio, spec.roll.loop_stable)
    };
    if !feasible && missed.is_empty() {
        missed.push(
            "oscillation: a roll scenario keeps swinging band to band (a sustained oscillation)"
                .into(),
        );
    }
    Ok(RollTuneReport {
        seed,
        scenario_count: scenarios.len(),
        disturbances_nm: spec.roll.disturbances.clone(),
        min_damping_ratio: spec.roll.min_damping_ratio,
        loop_stable: spec.roll.loop_stable,
        pitch: PitchGains {
            kp: pitch.kp,
            kd: pitch.kd,
            ki: pitch.ki,
        },
        roll_mode_damping: tuned.least_damping_ratio,
        paper,
        tuned,
        feasible,
        violations: missed,
        simulations: found.simulations,
        evaluations: found.evaluations,
        convergence: found.history,
    })
}
