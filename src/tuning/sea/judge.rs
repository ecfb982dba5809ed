//! The sea objective judged in the time domain (`[tuning] sea_evaluation = "time-domain"`,
//! MODEL.md §10.1): a gain set's nonlinear runs (foil and stall, saturation, actuator lag and
//! rate limit, anti-windup) on the condensed cable of every sea scenario, over `sea_seeds`
//! realisations each (random amplitudes; the same waves for every candidate), the objective
//! the worst over scenarios of mean + 2 standard errors of the pitch RMS. A run that departs
//! (its elevator saturated or rate-limited longer than `max_saturated_fraction` of the
//! analysed time, its switches piling up, its cable slack for good, or diverging) makes the
//! gain set infeasible.

use rayon::prelude::*;
use serde::Serialize;

use super::{SeaLoop, SeaObjective};
use crate::analysis::{mean_and_standard_error, ramp_of};
use crate::model::{Controller, SeaTuningSpec};
use crate::problem::Problem;
use crate::sea::{Amplitudes, HeaveTrack, Realisation, ShipMotion};
use crate::seakeeping::{
    CONDENSED_TOLERANCE, CableRunError, CableRunStatus, CondensedCable, band_of, run_condensed,
};
use crate::tuning::TuneError;
use crate::tuning::cost::{CostModel, Gains, INFEASIBLE, controller_with};

/// One sea scenario's condensed cable and its realisations' heave tracks.
struct Case {
    /// Index into the loops, and the sea case of that loop.
    lp: usize,
    sea: usize,
    cable: CondensedCable,
    tracks: Vec<HeaveTrack>,
}

/// Every sea scenario ready for time-domain runs: built once per tune.
pub struct TimeDomain {
    cases: Vec<Case>,
    max_saturated_fraction: f64,
    /// The seeds of each scenario's realisations (the sea state's seed and the next ones).
    pub seeds: usize,
}

/// One sea scenario under one gain set, with units.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ScenarioJudgement {
    pub scenario: String,
    /// Mean and standard error over the seeds of the pitch RMS, deg.
    pub pitch_rms_deg: f64,
    pub pitch_rms_se_deg: f64,
    /// The largest over the seeds of the share of analysed time saturated or rate-limited.
    pub worst_saturated_fraction: f64,
    /// Runs that departed (of `seeds`).
    pub departed_runs: usize,
}

/// A gain set judged in the time domain.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct TimeDomainJudgement {
    /// The worst over scenarios of mean + 2 standard errors of the pitch RMS, deg.
    pub worst_pitch_rms_deg: f64,
    /// Whether no run departed.
    pub no_departure: bool,
    pub scenarios: Vec<ScenarioJudgement>,
}

impl TimeDomainJudgement {
    /// The value the search minimises (rad): the worst mean + 2 SE; +∞ after a departure.
    pub fn cost(&self) -> f64 {
        if self.no_departure {
            self.worst_pitch_rms_deg.to_radians()
        } else {
            f64::INFINITY
        }
    }
}

impl TimeDomain {
    /// The condensed cable of every sea scenario of `loops` and `sea.seeds` realisations each.
    pub fn new(p: &Problem, loops: &[SeaLoop], sea: &SeaTuningSpec) -> Result<Self, TuneError> {
        let pairs: Vec<(usize, usize)> = super::cases(loops);
        let built: Vec<Result<Case, TuneError>> = pairs
            .par_iter()
            .map(|&(i, k)| {
                let l = &loops[i];
                let c = &l.seas[k];
                let state = p
                    .sea_states
                    .iter()
                    .find(|s| s.name == c.sea_state)
                    .expect("validated: tuning.sea_states name [[sea_state]]s");
                let band = band_of(&c.realisation.omega_e, &c.realisation.amplitude)
                    .unwrap_or(crate::analysis::CALM_BAND_RADPS);
                let cable =
                    CondensedCable::new(&l.setup, band).map_err(|source| TuneError::Sea {
                        scenario: l.scenario(k),
                        source,
                    })?;
                let sim = &l.setup.sim;
                let tracks = (0..sea.seeds as u64)
                    .map(|j| {
                        let r = Realisation::for_seed(
                            state,
                            sim.speed,
                            state.seed.wrapping_add(j),
                            Amplitudes::Random,
                        );
                        HeaveTrack::new(
                            &ShipMotion::Irregular(r),
                            sim.dt,
                            sim.horizon,
                            ramp_of(l.setup.warmup),
                        )
                    })
                    .collect();
                Ok(Case {
                    lp: i,
                    sea: k,
                    cable,
                    tracks,
                })
            })
            .collect();
        Ok(Self {
            cases: built.into_iter().collect::<Result<_, _>>()?,
            max_saturated_fraction: sea.max_saturated_fraction,
            seeds: sea.seeds,
        })
    }

    /// The largest order of the condensed cables, and the largest frequency-response error.
    pub fn order_and_error(&self) -> (usize, f64) {
        self.cases.iter().fold((0, 0.0), |(r, e), c| {
            (r.max(c.cable.order), e.max(c.cable.frequency_error))
        })
    }

    /// Condensed runs in the time domain.
    pub fn runs(&self) -> usize {
        self.cases.len() * self.seeds
    }

    /// `controller` over every sea scenario and seed of `loops` (those [`TimeDomain::new`]
    /// was built for), in parallel.
    pub fn judge(
        &self,
        loops: &[SeaLoop],
        controller: &Controller,
    ) -> Result<TimeDomainJudgement, TuneError> {
        self.judge_where(loops, controller, &|_| true)
    }

    /// [`TimeDomain::judge`] over the loops `keep` accepts (by index) alone.
    pub fn judge_where(
        &self,
        loops: &[SeaLoop],
        controller: &Controller,
        keep: &(dyn Fn(usize) -> bool + Sync),
    ) -> Result<TimeDomainJudgement, TuneError> {
        let kept: Vec<usize> = (0..self.cases.len())
            .filter(|&c| keep(self.cases[c].lp))
            .collect();
        let jobs: Vec<(usize, usize)> = kept
            .iter()
            .flat_map(|&c| (0..self.seeds).map(move |j| (c, j)))
            .collect();
        // (pitch RMS rad, saturated share, departed) per job.
        let runs: Vec<Result<(f64, f64, bool), TuneError>> = jobs
            .par_iter()
            .map(|&(c, j)| {
                let case = &self.cases[c];
                let l = &loops[case.lp];
                let mut setup = l.setup.clone();
                setup.sim.controller = controller.clone();
                let track = &case.tracks[j];
                match run_condensed(
                    &setup,
                    &case.cable,
                    &|t| track.with_acceleration(t),
                    CONDENSED_TOLERANCE,
                    &mut (),
                ) {
                    Ok(r) => {
                        let m = r.metrics;
                        let share = m.saturated_time.max(m.rate_limited_time)
                            / m.analysed.max(f64::MIN_POSITIVE);
                        let departed = !matches!(r.status, CableRunStatus::Completed)
                            || share > self.max_saturated_fraction
                            || !m.pitch_rms.is_finite();
                        Ok((m.pitch_rms, share, departed))
                    }
                    Err(CableRunError::NonFinite { .. } | CableRunError::Sim(_)) => {
                        Ok((f64::NAN, 1.0, true))
                    }
                    Err(source) => Err(TuneError::Sea {
                        scenario: l.scenario(case.sea),
                        source,
                    }),
                }
            })
            .collect();
        let runs: Vec<(f64, f64, bool)> = runs.into_iter().collect::<Result<_, _>>()?;
        let scenarios: Vec<ScenarioJudgement> = kept
            .iter()
            .enumerate()
            .map(|(n, &c)| {
                let case = &self.cases[c];
                let mine = &runs[n * self.seeds..(n + 1) * self.seeds];
                let rms: Vec<f64> = mine.iter().map(|r| r.0.to_degrees()).collect();
                let (mean, se) = mean_and_standard_error(&rms);
                ScenarioJudgement {
                    scenario: loops[case.lp].scenario(case.sea),
                    pitch_rms_deg: mean,
                    pitch_rms_se_deg: se,
                    worst_saturated_fraction: mine.iter().map(|r| r.1).fold(0.0, f64::max),
                    departed_runs: mine.iter().filter(|r| r.2).count(),
                }
            })
            .collect();
        let no_departure = scenarios.iter().all(|s| s.departed_runs == 0);
        let worst = scenarios
            .iter()
            .map(|s| s.pitch_rms_deg + 2.0 * s.pitch_rms_se_deg)
            .fold(f64::NEG_INFINITY, |a, b| {
                if b.is_nan() { f64::NAN } else { a.max(b) }
            });
        Ok(TimeDomainJudgement {
            worst_pitch_rms_deg: worst,
            no_departure,
            scenarios,
        })
    }
}

/// The bisection of [`minimum_rate_limit`] stops at this bracket, rad/s (0.5 °/s).
const RATE_RESOLUTION: f64 = 0.5 * std::f64::consts::PI / 180.0;
/// The largest rate limit [`minimum_rate_limit`] tries, times the file's.
const RATE_SEARCH_FACTOR: f64 = 8.0;

/// The smallest rate limit (rad/s) the rate-limited actuators of `loops` would need for
/// `controller` to run every sea scenario on them without a departure (bisection on the
/// condensed runs to [`RATE_RESOLUTION`], rounded up to a whole °/s); `Ok(None)` when even
/// [`RATE_SEARCH_FACTOR`] times the largest limit does not do, or when a scenario without a
/// rate limit departs already (saturation, which no rate limit cures).
pub fn minimum_rate_limit(
    td: &TimeDomain,
    loops: &[SeaLoop],
    controller: &Controller,
    departing: &(dyn Fn(usize) -> bool + Sync),
) -> Result<RateAnswer, TuneError> {
    let limited = |l: &SeaLoop| {
        l.setup.sim.actuator.rate_limit.is_some()
            && l.setup.sim.actuator.time_constant.is_some_and(|t| t > 0.0)
    };
    let Some(base) = loops
        .iter()
        .filter(|l| limited(l))
        .filter_map(|l| l.setup.sim.actuator.rate_limit)
        .reduce(f64::max)
    else {
        return Ok(RateAnswer::NoRateLimit);
    };
    // Bisection on the departing rate-limited loops alone (a faster actuator does not make a
    // loop that keeps inside its limit depart), then one check of every rate-limited loop.
    let keep = |i: usize| limited(&loops[i]) && departing(i);
    let all = |i: usize| limited(&loops[i]);
    let passes_on = |rate: f64, on: &(dyn Fn(usize) -> bool + Sync)| -> Result<bool, TuneError> {
        let mut at: Vec<SeaLoop> = loops.to_vec();
        for l in at.iter_mut().filter(|l| limited(l)) {
            l.setup.sim.actuator.rate_limit = Some(rate);
        }
        Ok(td.judge_where(&at, controller, on)?.no_departure)
    };
    let passes = |rate: f64| passes_on(rate, &keep);
    // A departure with an ideal (or lag-only) actuator is saturation: no rate limit helps.
    let unlimited = td.judge_where(loops, controller, &|i| !limited(&loops[i]))?;
    if !unlimited.no_departure {
        return Ok(RateAnswer::Saturation);
    }
    let (mut lo, mut hi) = (base, RATE_SEARCH_FACTOR * base);
    if passes_on(lo, &all)? {
        return Ok(RateAnswer::Needs {
            rate_limit_degps: lo.to_degrees(),
        });
    }
    if !passes(hi)? {
        return Ok(RateAnswer::NotEnough {
            tried_degps: hi.to_degrees(),
        });
    }
    while hi - lo > RATE_RESOLUTION {
        let mid = 0.5 * (lo + hi);
        if passes(mid)? {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    let needed = hi.to_degrees().ceil();
    if !passes_on(needed.to_radians(), &all)? {
        return Ok(RateAnswer::NotEnough {
            tried_degps: needed,
        });
    }
    Ok(RateAnswer::Needs {
        rate_limit_degps: needed,
    })
}

/// What actuator rate limit would make the chosen gains run the sea without a departure.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
#[serde(tag = "answer", rename_all = "snake_case")]
pub enum RateAnswer {
    /// Feasible as it is.
    NotNeeded,
    /// At least this rate limit, deg/s.
    Needs { rate_limit_degps: f64 },
    /// Not even this rate limit (the largest tried), deg/s.
    NotEnough { tried_degps: f64 },
    /// A scenario without a rate limit departs already: saturation, not the rate.
    Saturation,
    /// No actuator of the tuning set has a rate limit.
    NoRateLimit,
}

impl TimeDomainSummary {
    /// The judgement in words (the CLI and the report say the same), computed from it.
    pub fn sentence(&self) -> String {
        let c = &self.candidates[self.chosen];
        let searched = self
            .candidates
            .iter()
            .filter(|c| c.source == "search")
            .count();
        let mut s = format!(
            "Time-domain judgement (MODEL.md §10.1): {} candidates ({searched} of the screened \
             spectral search's best, the file's and the settling-tuned gains), each on {} \
             nonlinear runs on the condensed cable (r ≤ {}; {} random-amplitude realisations per \
             sea scenario), ranked by the worst mean + 2 SE of the pitch RMS; a run saturated or \
             rate-limited over {:.0} % of its analysed time has departed. Chosen: the {} gains \
             K_p {:.3}, K_d {:.3}, K_i {:.3}, worst {:.3}°{}.",
            self.candidates.len(),
            self.runs_per_candidate,
            self.condensed_order,
            self.seeds,
            100.0 * self.max_saturated_fraction,
            c.source,
            c.kp,
            c.kd,
            c.ki,
            c.judgement.worst_pitch_rms_deg,
            if c.judgement.no_departure {
                ", no departure"
            } else {
                ""
            }
        );
        let departing: Vec<&str> = c
            .judgement
            .scenarios
            .iter()
            .filter(|x| x.departed_runs > 0)
            .map(|x| x.scenario.as_str())
            .collect();
        let list = departing.join(", ");
        match self.rate {
            RateAnswer::NotNeeded | RateAnswer::NoRateLimit if departing.is_empty() => {}
            RateAnswer::Needs {
                rate_limit_degps: r,
            } => s.push_str(&format!(
                " No candidate runs every sea scenario without a departure: {list} would need \
                 a ≥ {r:.0}°/s actuator."
            )),
            RateAnswer::NotEnough { tried_degps: r } => s.push_str(&format!(
                " No candidate runs every sea scenario without a departure, and {list} depart \
                 even with a {r:.0}°/s actuator."
            )),
            RateAnswer::Saturation => s.push_str(&format!(
                " No candidate runs every sea scenario without a departure ({list}); a scenario \
                 without a rate limit departs too: the elevators saturate, and no faster \
                 actuator cures that (more elevator area or softer gains would)."
            )),
            _ => s.push_str(&format!(" Departing: {list}.")),
        }
        s
    }
}

/// Candidates of the spectral search judged in the time domain, at most.
pub const JUDGED: usize = 6;
/// Two candidates closer than this (relative, in every gain) count as one.
const SAME_GAINS: f64 = 0.01;

/// One candidate of the time-domain judgement, with units.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct JudgedCandidate {
    /// `"search"` (one of the screened spectral search's best), `"paper"`, `"settling"`.
    pub source: &'static str,
    pub kp: f64,
    pub kd: f64,
    pub ki: f64,
    /// Its worst spectral pitch RMS, deg (search candidates only).
    pub spectral_pitch_rms_deg: Option<f64>,
    /// Whether it meets the step and spectral constraints (settling, damping, stability).
    pub meets_constraints: bool,
    pub judgement: TimeDomainJudgement,
}

/// The time-domain judgement of a sea tune (`SeaTuning.time_domain`).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct TimeDomainSummary {
    pub seeds: usize,
    /// Condensed runs per candidate.
    pub runs_per_candidate: usize,
    /// The largest condensed cable order r and frequency-response error over the scenarios.
    pub condensed_order: usize,
    pub frequency_error: f64,
    pub max_saturated_fraction: f64,
    /// The judged candidates, the chosen one first among those meeting every constraint.
    pub candidates: Vec<JudgedCandidate>,
    /// Index of the chosen candidate.
    pub chosen: usize,
    /// When no candidate meets the constraints without a departure: the rate limit the chosen
    /// gains would need ([`minimum_rate_limit`]).
    pub rate: RateAnswer,
}

/// What [`judge_candidates`] decides.
#[derive(Debug, Clone, PartialEq)]
pub struct Judged {
    pub chosen: Gains,
    /// Its time-domain cost, rad.
    pub cost: f64,
    /// It meets the constraints and no run departed.
    pub feasible: bool,
    pub summary: TimeDomainSummary,
}

impl Judged {
    /// The judgement of the candidate with these gains, if judged.
    pub fn of(&self, g: &Gains) -> Option<&TimeDomainJudgement> {
        self.summary
            .candidates
            .iter()
            .find(|c| same(&[c.kp, c.kd, c.ki], g))
            .map(|c| &c.judgement)
    }
}

fn same(a: &Gains, b: &Gains) -> bool {
    a.iter()
        .zip(b)
        .all(|(x, y)| (x - y).abs() <= SAME_GAINS * x.abs().max(y.abs()).max(1e-12))
}

/// The best [`JUDGED`] distinct candidates the screened spectral search recorded (`record`,
/// each meeting every constraint) and the `others` (the file's gains, the settling-tuned
/// ones), judged on condensed nonlinear runs; the chosen one the least time-domain cost among
/// those meeting the constraints without a departure, else (none does) the least cost of
/// all, infeasible.
#[allow(clippy::too_many_arguments)]
pub fn judge_candidates(
    p: &Problem,
    loops: &[SeaLoop],
    sea: &SeaTuningSpec,
    base: &Controller,
    constraints: &SeaObjective,
    mut record: Vec<(f64, Gains)>,
    found: &crate::tuning::SearchOutcome,
    others: [Gains; 2],
) -> Result<Judged, TuneError> {
    let td = TimeDomain::new(p, loops, sea)?;
    record.sort_by(|a, b| {
        a.0.total_cmp(&b.0)
            .then(a.1.partial_cmp(&b.1).expect("finite"))
    });
    let mut picked: Vec<(&'static str, Gains, Option<f64>)> = Vec::new();
    if found.cost < INFEASIBLE {
        picked.push(("search", found.gains, Some(found.cost)));
    }
    for (c, g) in record {
        if picked.len() >= JUDGED {
            break;
        }
        if !picked.iter().any(|x| same(&x.1, &g)) {
            picked.push(("search", g, Some(c)));
        }
    }
    for (name, g) in ["paper", "settling"].into_iter().zip(others) {
        if !picked.iter().any(|x| same(&x.1, &g)) {
            picked.push((name, g, None));
        }
    }
    let mut candidates = Vec::with_capacity(picked.len());
    for (source, g, spectral) in picked {
        let meets =
            spectral.is_some() || constraints.evaluate(&g, f64::INFINITY, 0).cost < INFEASIBLE;
        let judgement = td.judge(loops, &controller_with(base, &g))?;
        candidates.push(JudgedCandidate {
            source,
            kp: g[0],
            kd: g[1],
            ki: g[2],
            spectral_pitch_rms_deg: spectral.map(f64::to_degrees),
            meets_constraints: meets,
            judgement,
        });
    }
    let best = |ok: &dyn Fn(&JudgedCandidate) -> bool, cost: &dyn Fn(&JudgedCandidate) -> f64| {
        candidates
            .iter()
            .enumerate()
            .filter(|(_, c)| ok(c))
            .min_by(|a, b| cost(a.1).total_cmp(&cost(b.1)).then(a.0.cmp(&b.0)))
            .map(|(i, _)| i)
    };
    let feasible_pick = best(&|c| c.meets_constraints && c.judgement.no_departure, &|c| {
        c.judgement.cost()
    });
    let departed_runs = |c: &JudgedCandidate| -> usize {
        c.judgement.scenarios.iter().map(|s| s.departed_runs).sum()
    };
    // None qualifies: the fewest departed runs, then one meeting the constraints, then the
    // least worst pitch RMS — so no candidate judged (the file's gains included) does better
    // on the objective than the answer.
    let chosen = feasible_pick
        .or_else(|| {
            best(&|_| true, &|c| {
                departed_runs(c) as f64 * 1e6
                    + if c.meets_constraints { 0.0 } else { 1e4 }
                    + c.judgement.worst_pitch_rms_deg.min(1e3)
            })
        })
        .unwrap_or(0);
    let c = &candidates[chosen];
    let rate = if feasible_pick.is_none() {
        let departing: Vec<&str> = c
            .judgement
            .scenarios
            .iter()
            .filter(|s| s.departed_runs > 0)
            .map(|s| s.scenario.as_str())
            .collect();
        minimum_rate_limit(
            &td,
            loops,
            &controller_with(base, &[c.kp, c.kd, c.ki]),
            &|i| {
                (0..loops[i].seas.len()).any(|k| departing.contains(&loops[i].scenario(k).as_str()))
            },
        )?
    } else {
        RateAnswer::NotNeeded
    };
    let (order, error) = td.order_and_error();
    Ok(Judged {
        chosen: [c.kp, c.kd, c.ki],
        cost: c.judgement.worst_pitch_rms_deg.to_radians(),
        feasible: feasible_pick.is_some(),
        summary: TimeDomainSummary {
            seeds: td.seeds,
            runs_per_candidate: td.runs(),
            condensed_order: order,
            frequency_error: error,
            max_saturated_fraction: sea.max_saturated_fraction,
            chosen,
            candidates,
            rate,
        },
    })
}
