//! The time-domain check of a gain set in the sea scenarios (MODEL.md section 10, nonlinear)
//! beside its spectral values, and the results the sea objective reports.

use rayon::prelude::*;
use serde::Serialize;

use super::{SeaLoop, blocks, cases, spectral};
use crate::analysis::ramp_of;
use crate::model::Controller;
use crate::sea::{HeaveTrack, ShipMotion};
use crate::seakeeping::{CableRunError, CableRunOutcome, run_cable};
use crate::tuning::cost::{Gains, controller_with};
use crate::tuning::{GainsReport, TuneError};

/// A time-domain run of one sea scenario (MODEL.md section 10, nonlinear), with units.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SeaCheck {
    pub status: SeaCheckStatus,
    pub pitch_rms_deg: f64,
    pub pitch_max_deviation_deg: f64,
    pub depth_rms_m: f64,
    pub elevator_rate_rms_degps: f64,
    pub saturated_time_s: f64,
    pub stalled_time_s: f64,
    pub slack_time_s: f64,
}

/// How a [`SeaCheck`] run ended.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum SeaCheckStatus {
    /// The whole horizon was run.
    Ok,
    /// The cable went slack for good and the run stopped.
    Slack,
    /// The loop's switches piled up and the run stopped (a departure).
    Chattering,
    /// The run diverged; every number is then NaN, null in JSON.
    #[serde(rename = "non-finite")]
    NonFinite,
}

/// Which gains a [`SeaGainSet`] holds.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum GainSetLabel {
    /// The file's `[controller]`.
    Paper,
    /// The settling objective's answer.
    Settling,
    /// The sea objective's answer.
    Sea,
}

impl GainSetLabel {
    /// The word `--json` writes.
    pub fn as_str(self) -> &'static str {
        match self {
            GainSetLabel::Paper => "paper",
            GainSetLabel::Settling => "settling",
            GainSetLabel::Sea => "sea",
        }
    }
}

impl From<crate::model::Objective> for GainSetLabel {
    /// The gain set an objective chose.
    fn from(o: crate::model::Objective) -> Self {
        match o {
            crate::model::Objective::Settling => GainSetLabel::Settling,
            crate::model::Objective::Sea => GainSetLabel::Sea,
        }
    }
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
    pub label: GainSetLabel,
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
    /// Its time-domain judgement on the condensed cable over the seeds (with
    /// `sea_evaluation = "time-domain"`).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub time_domain: Option<super::TimeDomainJudgement>,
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
    /// How candidates were judged, and the time-domain judgement (`None` when spectral).
    pub evaluation: crate::model::SeaEvaluation,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub time_domain: Option<super::TimeDomainSummary>,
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
    check_realisation(l, &l.seas[k].realisation, &l.scenario(k), controller)
}

/// Run loop `l` in the time domain under `controller` on the ship heave of `realisation`
/// (one seed of one of its sea states; `scenario` names it in an error).
pub fn check_realisation(
    l: &SeaLoop,
    realisation: &crate::sea::Realisation,
    scenario: &str,
    controller: &Controller,
) -> Result<SeaCheck, TuneError> {
    let mut setup = l.setup.clone();
    setup.sim.controller = controller.clone();
    let motion = ShipMotion::Irregular(realisation.clone());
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
                status: SeaCheckStatus::NonFinite,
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
                scenario: scenario.to_string(),
                source,
            });
        }
    };
    let m = r.metrics;
    Ok(SeaCheck {
        status: match r.status.outcome() {
            CableRunOutcome::Ok => SeaCheckStatus::Ok,
            CableRunOutcome::Slack => SeaCheckStatus::Slack,
            CableRunOutcome::Chattering => SeaCheckStatus::Chattering,
        },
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
    label: GainSetLabel,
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
        time_domain: None,
    })
}
