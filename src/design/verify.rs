//! Verification: every stated requirement judged on one configuration with the nonlinear
//! models — the static margin (MODEL.md section 3), the step scenarios of the tuning set
//! (section 6), cable runs in every sea state over several realisations with every actuator
//! of the tuning set (section 10), the 6-DOF roll steps and their linearised loops (section
//! 11), the tow table and the cable needed for the design depth (section 9).

use rayon::prelude::*;

use super::DesignError;
use super::record::{RequirementKind, Sense, Verdict};
use crate::analysis::{LengthForDepthAt, TowRequest, envelope_speeds, length_for_depth_at, tow};
use crate::model::{Controller, Design, RollController};
use crate::problem::Problem;
use crate::statics::Balance;
use crate::tuning::{
    SeaCheckStatus, SeaLoop, TuneError, check_realisation, design_scenarios, gains_report,
    roll_gains_report, roll_scenarios, sea_loops,
};

/// The name the recommended design carries in scenario names.
pub const DESIGN_NAME: &str = "design";

/// What is verified: a placement, the problem (with its elevators as resized), the gains.
#[derive(Debug, Clone)]
pub struct Candidate<'a> {
    pub problem: &'a Problem,
    pub design: Design,
    pub pitch: Controller,
    /// Roll gains; `None`: no roll control.
    pub roll: Option<RollController>,
}

/// One sea scenario's runs over the seeds.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct SeaRuns {
    /// `design/condition/sea_state/actuator`.
    pub scenario: String,
    pub sea_state: String,
    /// The seeds of the realisations run.
    pub seeds: Vec<u64>,
    /// Pitch RMS of each run, deg (NaN: the run diverged).
    pub pitch_rms_deg: Vec<f64>,
    pub peak_pitch_deg: Vec<f64>,
    pub elevator_rate_rms_degps: Vec<f64>,
    /// Runs that ended early (slack cable) or diverged.
    pub incomplete: usize,
}

/// Whether a run failed for want of the integrator (too many or too small steps, a state gone
/// non-finite): the configuration's answer (the requirement fails), not the tool's error.
fn unfinished(e: &crate::dynamics::SimError) -> bool {
    use crate::dynamics::SimError;
    matches!(
        e,
        SimError::TooManySteps { .. }
            | SimError::StepSizeTooSmall { .. }
            | SimError::NonFinite { .. }
            | SimError::NonFiniteRate { .. }
    )
}

/// Mean and standard error of the mean of `x` (0 for a single value): the cable runs' own.
pub use crate::analysis::mean_and_standard_error;

/// The problem with its tuning set reduced to `design` alone (a `[[point]]` named
/// [`DESIGN_NAME`], the towing-point height and CG depth its own), so that the tuning set's
/// scenario builders give that design's scenarios, named `design/…`.
pub fn on_design(p: &Problem, design: Design) -> Problem {
    let mut q = p.clone();
    q.tow.h_c = design.h_c;
    q.vehicle.z_g = design.z_g;
    q.points.retain(|pt| pt.name != DESIGN_NAME);
    q.points.push(crate::problem::NamedPoint {
        name: DESIGN_NAME.into(),
        r_cx: design.r_cx,
        x_g: design.x_g,
    });
    if let Some(spec) = q.tuning.as_mut() {
        spec.include_max_margin = false;
        spec.points = vec![DESIGN_NAME.into()];
    }
    q
}

/// The worst static margin of `design` over the envelope and the condition that has it.
pub fn worst_margin(p: &Problem, design: &Design) -> (f64, String) {
    Balance::of_envelope(p)
        .iter()
        .map(|b| (b.margin(design), b.name.clone()))
        .fold((f64::INFINITY, String::new()), |acc, m| {
            if m.0 < acc.0 { m } else { acc }
        })
}

/// Every stated requirement of `c.problem` judged on `c`.
pub fn verify(c: &Candidate) -> Result<Vec<Verdict>, DesignError> {
    let p = c.problem;
    let r = &p.requirements;
    let mut out = Vec::new();
    if let Some(limit) = r.margin {
        let (m, cond) = worst_margin(p, &c.design);
        out.push(Verdict::judge(
            RequirementKind::Margin,
            "static worst-case elevator margin",
            Some(m),
            limit,
            Sense::AtLeast,
            "N·m",
            format!("envelope condition {cond}"),
            format!(
                "smallest of M_e,max − |M_trim| over the {} envelope conditions",
                p.envelope.len()
            ),
        ));
    }
    if let Some(limit) = r.settling {
        out.push(settling_verdict(c, limit)?);
    }
    if r.needs_sea_runs() {
        let runs = sea_runs(c)?;
        out.extend(sea_verdicts(p, &runs));
    }
    let roll_on = c.roll.is_some_and(|g| !g.is_off());
    if r.heel.is_some() || r.heading_stable_required(roll_on) {
        out.extend(roll_verdicts(c, roll_on)?);
    }
    if let Some(limit) = r.cable_safety_factor {
        out.push(safety_factor_verdict(p, limit)?);
    }
    if let (Some(depth), Some(max)) = (r.design_depth, r.max_cable) {
        out.push(depth_verdict(p, depth, max)?);
    }
    Ok(out)
}

fn settling_verdict(c: &Candidate, limit: f64) -> Result<Verdict, DesignError> {
    let p = c.problem;
    let spec = p.tuning.as_ref().ok_or(TuneError::NoSpec)?;
    let scenarios = design_scenarios(p, spec, DESIGN_NAME, &c.design)?;
    let g = [c.pitch.kp, c.pitch.kd, c.pitch.ki];
    let rep = match gains_report(&scenarios, &c.pitch, &g, spec.band) {
        Ok(r) => r,
        Err(TuneError::Simulation { scenario, source }) if unfinished(&source) => {
            return Ok(Verdict::judge(
                RequirementKind::Settling,
                "worst step settling time",
                None,
                limit,
                Sense::AtMost,
                "s",
                scenario,
                format!("the run did not finish: {source}"),
            ));
        }
        Err(e) => return Err(e.into()),
    };
    let unsettled = rep.scenarios.iter().find(|s| s.settling_time_s.is_none());
    let worst = rep.scenarios.iter().max_by(|a, b| {
        a.settling_time_s
            .unwrap_or(f64::INFINITY)
            .total_cmp(&b.settling_time_s.unwrap_or(f64::INFINITY))
    });
    let decided = unsettled
        .or(worst)
        .map_or(String::new(), |s| s.scenario.clone());
    Ok(Verdict::judge(
        RequirementKind::Settling,
        "worst step settling time",
        rep.worst_settling_time_s,
        limit,
        Sense::AtMost,
        "s",
        decided,
        format!(
            "{} of {} step scenarios settled into ±{:.2}° (conditions × disturbances × actuators of [tuning], from trim){}",
            rep.settled,
            rep.scenarios.len(),
            spec.band.to_degrees(),
            if rep.worst_settling_time_s == Some(0.0) {
                "; 0 s: no step moved the pitch out of the band"
            } else {
                ""
            }
        ),
    ))
}

/// The sea runs of `c`: the tuning set's conditions × actuators at its design, each in every
/// sea state of the sea set over `requirements.seeds` realisations (the sea state's seed, then
/// the next ones), on the full lumped-mass cable with the nonlinear towfish.
pub fn sea_runs(c: &Candidate) -> Result<Vec<SeaRuns>, DesignError> {
    let p = on_design(c.problem, c.design);
    let spec = p.tuning.as_ref().ok_or(TuneError::NoSpec)?;
    let sea = spec.sea.as_ref().ok_or(TuneError::NoSeaSet)?;
    let loops: Vec<SeaLoop> = sea_loops(&p, spec, sea, None)?;
    let seeds = p.requirements.seeds as u64;
    let mut jobs = Vec::new();
    for (i, l) in loops.iter().enumerate() {
        for k in 0..l.seas.len() {
            for j in 0..seeds {
                jobs.push((i, k, j));
            }
        }
    }
    let runs: Vec<Result<(u64, crate::tuning::SeaCheck), TuneError>> = jobs
        .par_iter()
        .map(|&(i, k, j)| {
            let l = &loops[i];
            let name = &l.seas[k].sea_state;
            let mut state = p
                .sea_states
                .iter()
                .find(|s| &s.name == name)
                .expect("a sea loop's sea state is the problem's")
                .clone();
            state.seed = state.seed.wrapping_add(j);
            let realisation = crate::sea::Realisation::new(&state, l.setup.sim.speed);
            let scenario = format!("{} seed {}", l.scenario(k), state.seed);
            check_realisation(l, &realisation, &scenario, &c.pitch).map(|r| (state.seed, r))
        })
        .collect();
    let mut runs = runs.into_iter();
    let mut out = Vec::new();
    for l in &loops {
        for k in 0..l.seas.len() {
            let mut set = SeaRuns {
                scenario: l.scenario(k),
                sea_state: l.seas[k].sea_state.clone(),
                seeds: Vec::new(),
                pitch_rms_deg: Vec::new(),
                peak_pitch_deg: Vec::new(),
                elevator_rate_rms_degps: Vec::new(),
                incomplete: 0,
            };
            for _ in 0..seeds {
                let (seed, r) = runs.next().expect("one result per job")?;
                set.seeds.push(seed);
                set.pitch_rms_deg.push(r.pitch_rms_deg);
                set.peak_pitch_deg.push(r.pitch_max_deviation_deg);
                set.elevator_rate_rms_degps.push(r.elevator_rate_rms_degps);
                if r.status != SeaCheckStatus::Ok {
                    set.incomplete += 1;
                }
            }
            out.push(set);
        }
    }
    Ok(out)
}

/// mean + 2 standard errors of `x`, NaN-safe (a diverged run makes it NaN), and the words.
fn mean_plus_two_se(x: &[f64], unit: &str) -> (f64, String) {
    let (m, se) = mean_and_standard_error(x);
    (
        m + 2.0 * se,
        format!(
            "mean {m:.3} + 2 × {se:.3} {unit} (standard error) over {} seeds",
            x.len()
        ),
    )
}

/// The worst (largest; NaN first) of `(value, scenario, detail)` rows.
fn worst_of(rows: Vec<(f64, String, String)>) -> Option<(f64, String, String)> {
    rows.into_iter().reduce(|a, b| {
        if a.0.is_nan() || (!b.0.is_nan() && a.0 >= b.0) {
            a
        } else {
            b
        }
    })
}

/// The sea requirements on the sea runs.
pub fn sea_verdicts(p: &Problem, runs: &[SeaRuns]) -> Vec<Verdict> {
    let r = &p.requirements;
    let finite = |v: f64| v.is_finite().then_some(v);
    let incomplete = |sets: &[&SeaRuns]| -> String {
        let n: usize = sets.iter().map(|s| s.incomplete).sum();
        if n == 0 {
            String::new()
        } else {
            format!("; {n} run(s) ended early or diverged")
        }
    };
    let mut out = Vec::new();
    for lim in &r.pitch_rms {
        let sets: Vec<&SeaRuns> = runs
            .iter()
            .filter(|s| s.sea_state == lim.sea_state)
            .collect();
        let rows = sets
            .iter()
            .map(|s| {
                let (v, d) = mean_plus_two_se(&s.pitch_rms_deg, "deg");
                (v, s.scenario.clone(), d)
            })
            .collect();
        if let Some((v, who, d)) = worst_of(rows) {
            out.push(Verdict::judge(
                RequirementKind::PitchRms,
                format!("pitch RMS in {}", lim.sea_state),
                finite(v),
                lim.limit.to_degrees(),
                Sense::AtMost,
                "deg",
                who,
                format!("{d}{}", incomplete(&sets)),
            ));
        }
    }
    let all: Vec<&SeaRuns> = runs.iter().collect();
    if let Some(limit) = r.peak_pitch {
        let rows = runs
            .iter()
            .flat_map(|s| {
                s.peak_pitch_deg
                    .iter()
                    .zip(&s.seeds)
                    .map(|(&v, seed)| (v, format!("{} seed {seed}", s.scenario), String::new()))
            })
            .collect();
        if let Some((v, who, _)) = worst_of(rows) {
            out.push(Verdict::judge(
                RequirementKind::PeakPitch,
                "largest |θ − θ_d| in the sea runs",
                finite(v),
                limit.to_degrees(),
                Sense::AtMost,
                "deg",
                who,
                format!(
                    "largest over {} runs{}",
                    runs.iter().map(|s| s.seeds.len()).sum::<usize>(),
                    incomplete(&all)
                ),
            ));
        }
    }
    if let Some(limit) = r.elevator_rate_rms {
        let rows = runs
            .iter()
            .map(|s| {
                let (v, d) = mean_plus_two_se(&s.elevator_rate_rms_degps, "deg/s");
                (v, s.scenario.clone(), d)
            })
            .collect();
        if let Some((v, who, d)) = worst_of(rows) {
            out.push(Verdict::judge(
                RequirementKind::ElevatorRateRms,
                "RMS elevator rate in the sea runs",
                finite(v),
                limit.to_degrees(),
                Sense::AtMost,
                "deg/s",
                who,
                format!("{d}{}", incomplete(&all)),
            ));
        }
    }
    out
}

/// Heel after the tuning set's roll steps and the stability of every linearised 6-DOF loop.
fn roll_verdicts(c: &Candidate, roll_on: bool) -> Result<Vec<Verdict>, DesignError> {
    let p = on_design(c.problem, c.design);
    let spec = p.tuning.as_ref().ok_or(TuneError::NoSpec)?;
    let scenarios = roll_scenarios(&p, spec, None, &c.pitch)?;
    let g = c.roll.map_or([0.0; 3], |r| [r.kp, r.kd, r.ki]);
    let rep = match roll_gains_report(&scenarios, &g, spec.band) {
        Ok(r) => r,
        Err(TuneError::Simulation { scenario, source }) if unfinished(&source) => {
            let why = format!("the run did not finish: {source}");
            let mut out = Vec::new();
            if let Some(limit) = p.requirements.heel {
                out.push(Verdict::judge(
                    RequirementKind::Heel,
                    "largest |φ| after the roll steps",
                    None,
                    limit.to_degrees(),
                    Sense::AtMost,
                    "deg",
                    scenario.clone(),
                    why.clone(),
                ));
            }
            if p.requirements.heading_stable_required(roll_on) {
                out.push(Verdict::judge(
                    RequirementKind::HeadingStable,
                    "largest Re λ of the linearised 6-DOF loops",
                    None,
                    0.0,
                    Sense::Below,
                    "1/s",
                    scenario,
                    why,
                ));
            }
            return Ok(out);
        }
        Err(e) => return Err(e.into()),
    };
    let control = if roll_on {
        format!("roll gains ({}, {}, {})", g[0], g[1], g[2])
    } else {
        "no roll control".to_string()
    };
    let mut out = Vec::new();
    if let Some(limit) = p.requirements.heel {
        let worst = rep
            .scenarios
            .iter()
            .max_by(|a, b| a.peak_deviation_deg.total_cmp(&b.peak_deviation_deg));
        out.push(Verdict::judge(
            RequirementKind::Heel,
            "largest |φ| after the roll steps",
            worst.map(|s| s.peak_deviation_deg),
            limit.to_degrees(),
            Sense::AtMost,
            "deg",
            worst.map_or(String::new(), |s| s.scenario.clone()),
            format!(
                "6-DOF from trim, rolling-moment steps {:?} N·m, {control}",
                spec.roll.disturbances
            ),
        ));
    }
    if p.requirements.heading_stable_required(roll_on) {
        let worst = rep.scenarios.iter().max_by(|a, b| {
            a.max_real_per_s
                .unwrap_or(f64::INFINITY)
                .total_cmp(&b.max_real_per_s.unwrap_or(f64::INFINITY))
        });
        out.push(Verdict::judge(
            RequirementKind::HeadingStable,
            "largest Re λ of the linearised 6-DOF loops",
            worst.and_then(|s| s.max_real_per_s),
            0.0,
            Sense::Below,
            "1/s",
            worst.map_or(String::new(), |s| s.scenario.clone()),
            format!(
                "every mode (heading included) of {} linearised loops, {control}",
                rep.scenarios.len()
            ),
        ));
    }
    Ok(out)
}

fn safety_factor_verdict(p: &Problem, limit: f64) -> Result<Verdict, DesignError> {
    let t = tow(p, &TowRequest::default())?;
    let worst = t.points.iter().min_by(|a, b| {
        a.safety_factor
            .unwrap_or(0.0)
            .total_cmp(&b.safety_factor.unwrap_or(0.0))
    });
    Ok(Verdict::judge(
        RequirementKind::CableSafetyFactor,
        "cable safety factor (breaking load / top tension)",
        worst.and_then(|w| w.safety_factor),
        limit,
        Sense::AtLeast,
        "",
        worst.map_or(String::new(), |w| {
            format!(
                "tow at {:.2} m/s, {:.0} m of cable ({:.0} N at the ship)",
                w.speed_mps, w.length_m, w.top_tension_n
            )
        }),
        format!("smallest over the {} tow-table points", t.points.len()),
    ))
}

fn depth_verdict(p: &Problem, depth: f64, max: f64) -> Result<Verdict, DesignError> {
    let mut worst: Option<(f64, f64)> = None;
    for s in envelope_speeds(p) {
        let need = match length_for_depth_at(p, &s, depth)? {
            LengthForDepthAt::Reached(l) => l,
            LengthForDepthAt::Beyond(_) => f64::INFINITY,
        };
        if worst.is_none_or(|(l, _)| need > l) {
            worst = Some((need, s.speed));
        }
    }
    let (need, speed) = worst.unwrap_or((f64::NAN, f64::NAN));
    Ok(Verdict::judge(
        RequirementKind::DesignDepth,
        format!("cable out to tow at {depth} m"),
        need.is_finite().then_some(need),
        max,
        Sense::AtMost,
        "m",
        format!("{speed:.2} m/s"),
        "the longest over the envelope's speeds (quasi-static cable, MODEL.md section 9)",
    ))
}
