//! `tune-gains`: PID gains that minimise the worst-case settling time after a pitching
//! disturbance over a robust scenario set (MODEL.md section 6), found with argmin
//! (ParticleSwarm, then NelderMead) and evaluated in parallel with rayon; optionally the roll
//! gains after them (module [`roll`], MODEL.md section 11).

mod cost;
mod gains_report;
pub mod roll;
mod scenarios;
mod sea;
mod search;
mod watch;

pub use cost::{
    CostModel, Evaluation, Gains, INFEASIBLE, OSCILLATION_SWINGS, Settling, UNSETTLED_MAX,
    bound_violation, controller_with, evaluate, evaluate_runs, feasible_cost, infeasible_cost,
    loop_violation, out_of_bounds, scenario_cost, stability_violation,
};
pub use gains_report::{
    AngleLoop, GainsReport, Linearised, Pitch, Roll, ScenarioPerformance, settled_and_worst,
};
pub use roll::{
    RollGainsReport, RollScenario, RollScenarioPerformance, RollTuneReport, roll_gains_report,
    roll_progress_steps, roll_scenario_cost, roll_scenarios, tune_roll, tune_roll_with,
};
pub use scenarios::{
    Scenario, TuneScenario, design_scenarios, scenario_name, tuning_condition, tuning_designs,
    tuning_scenarios,
};
pub use sea::{
    GainSetLabel, JUDGED, Judged, JudgedCandidate, PlacementSea, RateAnswer, SCREEN_SIGMAS,
    ScenarioJudgement, SeaCase, SeaCheck, SeaCheckStatus, SeaGainSet, SeaLoop, SeaObjective,
    SeaPerformance, SeaStateWorst, SeaTuning, TimeDomain, TimeDomainJudgement, TimeDomainSummary,
    check_case, check_realisation, design_sea, judge_candidates, minimum_rate_limit, placement_sea,
    sea_gain_set, sea_loops, sea_scenario_name,
};
pub use search::{Progress, SearchOutcome, Silent, progress_steps, search};

use serde::Serialize;

use std::sync::atomic::{AtomicU64, Ordering};

use crate::dynamics::{SimError, analyse_stability_at, disturbance_at};
use crate::model::{Controller, Objective};
use crate::problem::Problem;

/// Why a tune could not be done. Statically infeasible scenarios are refused here.
#[derive(Debug, thiserror::Error)]
pub enum TuneError {
    #[error("the problem has no [tuning] section")]
    NoSpec,
    #[error(
        "scenario {scenario} is statically infeasible: the elevators cannot hold {what} (margin {margin_nm:.2} N·m ≤ 0), so no gains can settle it; remove it from [tuning]"
    )]
    StaticallyInfeasible {
        scenario: String,
        what: &'static str,
        margin_nm: f64,
    },
    #[error(transparent)]
    Placement(#[from] crate::placement::PlacementError),
    #[error("tuning.points names no [[point]] {name:?}")]
    UnknownPoint { name: String },
    #[error("tuning.conditions names no [[envelope]] condition {name:?}")]
    UnknownCondition { name: String },
    #[error("tuning.include_max_margin is set but no max-margin placement was given")]
    MissingMaxMargin,
    #[error("the gain search failed: {message}")]
    Search { message: String },
    #[error("simulating {scenario}: {source}")]
    Simulation { scenario: String, source: SimError },
    #[error("sea scenario {scenario}: {source}")]
    Sea {
        scenario: String,
        source: crate::seakeeping::CableRunError,
    },
    #[error("the sea objective needs [[sea_state]]s and a [cable] with axial_stiffness_n (EA, N)")]
    NoSeaSet,
    #[error(
        "the roll tune needs elevators with roll authority: elevators.lateral_offset_m (y_e) is {elevator_offset} m, it must be > 0"
    )]
    NoRollAuthority { elevator_offset: f64 },
}

impl TuneError {
    /// Simulating scenario `scenario` failed with `source`.
    pub fn simulating(scenario: &str, source: SimError) -> Self {
        TuneError::Simulation {
            scenario: scenario.to_string(),
            source,
        }
    }
}

/// The answer of [`tune`].
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct TuneReport {
    /// Which objective chose `tuned`.
    pub objective: Objective,
    pub seed: u64,
    pub scenario_count: usize,
    /// The paper's (the file's) and the tuned gains over the step scenarios.
    pub paper: GainsReport,
    pub tuned: GainsReport,
    /// The sea objective's comparison (paper, settling-tuned and sea-tuned gains in the sea
    /// states): with `objective = "sea"`, or when asked for ([`tune_with`]).
    pub sea: Option<SeaTuning>,
    /// The roll gains tuned after the pitch ones with the pitch answer held (`tune-gains
    /// --roll` or `[tuning] roll = true`; `None` when not run).
    pub roll: Option<RollTuneReport>,
    /// Simulations the settling search ran (pruned ones included).
    pub simulations: u64,
    /// Candidate gain sets evaluated.
    pub evaluations: u64,
    /// (evaluations, best cost) after each swarm iteration and polish step.
    pub convergence: Vec<(u64, f64)>,
}

/// Full evaluation (no early stopping) of a gain set over the scenarios.
pub fn gains_report(
    scenarios: &[TuneScenario],
    base: &Controller,
    g: &Gains,
    band: f64,
) -> Result<GainsReport, TuneError> {
    let controller = controller_with(base, g);
    GainsReport::collect(
        g,
        scenarios.iter().map(|s| {
            let (cost, m) = scenario_cost(s, &controller, band, f64::INFINITY)
                .map_err(|source| TuneError::simulating(&s.name, source))?;
            let m = m.expect("never pruned against an infinite bar");
            let mut setup = s.setup.clone();
            setup.controller = controller.clone();
            let md = disturbance_at(&setup.disturbances, f64::INFINITY);
            let lin = analyse_stability_at(&setup, md).ok().map(|st| Linearised {
                damping_ratio: Some(st.least_damped.damping_ratio),
                frequency: Some(st.least_damped.natural_frequency),
                max_real: -st.decay_rate,
                stable: st.stable,
            });
            let row = ScenarioPerformance::new(&s.name, &m, setup.pitch_target, lin);
            Ok((cost, row))
        }),
    )
}

/// Tune the problem's gains with the scenario set of its `[tuning]`, placing the max-margin
/// design first when the set includes it.
pub fn tune_problem(
    p: &Problem,
    seed: Option<u64>,
    progress: &dyn Progress,
) -> Result<TuneReport, TuneError> {
    let objective = p.tuning.as_ref().ok_or(TuneError::NoSpec)?.objective;
    tune_problem_with(p, seed, objective, false, progress)
}

/// [`tune_problem`] with the objective chosen by the caller (the file's overridden) and the
/// sea comparison asked for or not: see [`tune_with`]. The dynamic map tunes with it; the CLI
/// and Python with [`tune_gains`].
pub fn tune_problem_with(
    p: &Problem,
    seed: Option<u64>,
    objective: Objective,
    compare_sea: bool,
    progress: &dyn Progress,
) -> Result<TuneReport, TuneError> {
    tune_gains(p, seed, objective, compare_sea, false, progress)
}

/// `tune-gains`: [`tune_problem_with`], then with `roll` the roll tune ([`roll`]) with the
/// answer's pitch gains held and the same seed, its progress steps after the pitch ones
/// ([`tune_progress_steps`], then [`roll_progress_steps`]). A problem whose elevators have no
/// roll authority is refused before the pitch search. Shared by the CLI and Python.
pub fn tune_gains(
    p: &Problem,
    seed: Option<u64>,
    objective: Objective,
    compare_sea: bool,
    roll: bool,
    progress: &dyn Progress,
) -> Result<TuneReport, TuneError> {
    let spec = p.tuning.as_ref().ok_or(TuneError::NoSpec)?;
    if roll {
        roll::roll_authority(p)?;
    }
    let mm = if spec.include_max_margin {
        Some(crate::analysis::place(p, None)?.max_margin.design)
    } else {
        None
    };
    let mut report = tune_with(p, mm, seed, objective, compare_sea, progress)?;
    if roll {
        let pitch = controller_with(&p.controller, &report.tuned.gains());
        let after = sea::After {
            inner: progress,
            offset: tune_progress_steps(p, objective, compare_sea),
        };
        report.roll = Some(tune_roll_with(p, mm, &pitch, report.seed, &after)?);
    }
    Ok(report)
}

/// Tune the problem's gains with the objective of its `[tuning]`. See [`tune_with`].
pub fn tune(
    p: &Problem,
    max_margin: Option<crate::model::Design>,
    seed: Option<u64>,
    progress: &dyn Progress,
) -> Result<TuneReport, TuneError> {
    let objective = p.tuning.as_ref().ok_or(TuneError::NoSpec)?.objective;
    tune_with(p, max_margin, seed, objective, false, progress)
}

/// Progress steps of [`tune_with`]: the settling search's, then (with the sea comparison)
/// the sea search's and one per time-domain check run (3 gain sets × sea scenarios).
pub fn tune_progress_steps(p: &Problem, objective: Objective, compare_sea: bool) -> u64 {
    let Some(spec) = &p.tuning else { return 0 };
    let one = progress_steps(spec);
    match (&spec.sea, objective == Objective::Sea || compare_sea) {
        (Some(sea), true) => {
            let designs = usize::from(spec.include_max_margin) + spec.points.len();
            let scenarios =
                designs * spec.conditions.len() * spec.actuators.len() * sea.sea_states.len();
            2 * one + 3 * scenarios as u64
        }
        _ => one,
    }
}

/// Tune the problem's gains: build the scenario set (refusing statically infeasible ones),
/// search for the settling objective, and report the paper's and the tuned gains side by
/// side. With `objective` sea (or `compare_sea`) the sea search follows (module [`sea`]), and
/// the paper's, the settling-tuned and the sea-tuned gains are compared in the sea states;
/// `tuned` is then the objective's answer. Runs in the current rayon pool; `seed` overrides
/// the file's.
pub fn tune_with(
    p: &Problem,
    max_margin: Option<crate::model::Design>,
    seed: Option<u64>,
    objective: Objective,
    compare_sea: bool,
    progress: &dyn Progress,
) -> Result<TuneReport, TuneError> {
    let mut spec = p.tuning.clone().ok_or(TuneError::NoSpec)?;
    if let Some(s) = seed {
        spec.seed = s;
    }
    if (objective == Objective::Sea || compare_sea) && spec.sea.is_none() {
        return Err(TuneError::NoSeaSet);
    }
    let scenarios = tuning_scenarios(p, &spec, max_margin)?;
    let base = p.controller.clone();
    let model = Settling {
        scenarios: &scenarios,
        spec: &spec,
        base: &base,
    };
    let found = search(&model, &spec, progress)?;
    let paper = gains_report(&scenarios, &base, &[base.kp, base.kd, base.ki], spec.band)?;
    let settled = gains_report(&scenarios, &base, &found.gains, spec.band)?;
    let mut report = TuneReport {
        objective: Objective::Settling,
        seed: spec.seed,
        scenario_count: scenarios.len(),
        paper,
        tuned: settled,
        sea: None,
        roll: None,
        simulations: found.simulations,
        evaluations: found.evaluations,
        convergence: found.history,
    };
    if objective == Objective::Sea || compare_sea {
        let sea = spec.sea.clone().ok_or(TuneError::NoSeaSet)?;
        let loops = sea_loops(p, &spec, &sea, max_margin)?;
        let time_domain = sea.evaluation == crate::model::SeaEvaluation::TimeDomain;
        let record = std::sync::Mutex::new(Vec::new());
        let model = SeaObjective {
            steps: &scenarios,
            loops: &loops,
            spec: &spec,
            sea: &sea,
            base: &base,
            screen: time_domain,
            record: time_domain.then_some(&record),
        };
        let offset = progress_steps(&spec);
        let shifted = sea::After {
            inner: progress,
            offset,
        };
        let mut found = search(&model, &spec, &shifted)?;
        let judged = if time_domain {
            let plain = SeaObjective {
                screen: false,
                record: None,
                ..model
            };
            let g_settling = report.tuned.gains();
            let j = sea::judge_candidates(
                p,
                &loops,
                &sea,
                &base,
                &plain,
                std::mem::take(&mut *record.lock().expect("lock")),
                &found,
                [[base.kp, base.kd, base.ki], g_settling],
            )?;
            found.gains = j.chosen;
            found.cost = if j.feasible { j.cost } else { INFEASIBLE };
            Some(j)
        } else {
            None
        };
        let sea_steps = gains_report(&scenarios, &base, &found.gains, spec.band)?;
        let checked = AtomicU64::new(0);
        let done = || {
            let k = checked.fetch_add(1, Ordering::Relaxed) + 1;
            progress.step("check", 2 * offset + k, f64::NAN);
        };
        let g_paper = [base.kp, base.kd, base.ki];
        let g_settling = report.tuned.gains();
        let gain_sets = vec![
            sea_gain_set(
                GainSetLabel::Paper,
                &loops,
                &base,
                &g_paper,
                &report.paper,
                true,
                &done,
            )?,
            sea_gain_set(
                GainSetLabel::Settling,
                &loops,
                &base,
                &g_settling,
                &report.tuned,
                true,
                &done,
            )?,
            sea_gain_set(
                GainSetLabel::Sea,
                &loops,
                &base,
                &found.gains,
                &sea_steps,
                true,
                &done,
            )?,
        ];
        let mut gain_sets = gain_sets;
        if let Some(j) = &judged {
            for s in &mut gain_sets {
                s.time_domain = j.of(&[s.kp, s.kd, s.ki]).cloned();
            }
        }
        let feasible = found.cost < INFEASIBLE;
        let mut violations = model.violations(&gain_sets[2], &sea_steps);
        if let Some(t) = gain_sets[2].time_domain.as_ref() {
            for s in t.scenarios.iter().filter(|s| s.departed_runs > 0) {
                violations.push(format!(
                    "departure: {} departs in {} of {} condensed runs (elevator saturated or \
                     rate-limited up to {:.0} % of the time > max_saturated_fraction {:.0} %)",
                    s.scenario,
                    s.departed_runs,
                    sea.seeds,
                    100.0 * s.worst_saturated_fraction,
                    100.0 * sea.max_saturated_fraction
                ));
            }
        }
        if !feasible && violations.is_empty() {
            violations.push(
                "oscillation: a step scenario keeps swinging band to band (a sustained \
                 oscillation)"
                    .into(),
            );
        }
        report.sea = Some(SeaTuning {
            sea_states: sea.sea_states.clone(),
            scenario_count: loops.iter().map(|l| l.seas.len()).sum(),
            segments: sea.segments,
            cable_lengths_m: sea.cable_lengths.clone(),
            max_settling_s: sea.max_settling,
            max_elevator_rate_rms_degps: sea.max_elevator_rate_rms.map(f64::to_degrees),
            rate_limit_sigmas: sea.rate_limit_sigmas,
            check_horizon_s: sea.check_horizon,
            check_warmup_s: sea.check_warmup,
            check_seeds: sea
                .sea_states
                .iter()
                .filter_map(|n| p.sea_states.iter().find(|s| &s.name == n).map(|s| s.seed))
                .collect(),
            evaluation: sea.evaluation,
            time_domain: judged.map(|j| j.summary),
            feasible,
            violations: if feasible { Vec::new() } else { violations },
            gain_sets,
            evaluations: found.evaluations,
            simulations: found.simulations,
            convergence: found
                .history
                .iter()
                .map(|&(n, c)| (n, if c < INFEASIBLE { c.to_degrees() } else { c }))
                .collect(),
        });
        if objective == Objective::Sea {
            report.objective = Objective::Sea;
            report.tuned = sea_steps;
        }
    }
    Ok(report)
}
