//! The design pipeline's steps (see the module doc of [`super`]).

use super::DesignError;
use super::record::{
    Configuration, DesignRecord, GainCandidate, GainsSource, PidGains, RollSource, Step, StepKind,
    Verdict,
};
use super::verify::{Candidate, on_design, verify, worst_margin};
use crate::analysis::{PlaceReport, place};
use crate::design_map::{DesignMap, MapMetric, MapOptions, design_map};
use crate::model::{Controller, Design, RollController};
use crate::placement::PlacementStatus;
use crate::problem::Problem;
use crate::tuning::{
    GainSetLabel, Progress, RollTuneReport, SeaGainSet, TuneError, TuneReport, controller_with,
    tune_roll_with, tune_with,
};

/// The elevators step rounds the smallest area up to a multiple of this, m² (10 cm²).
pub const AREA_STEP_M2: f64 = 0.001;

/// What a design is made with besides the problem.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct DesignOptions {
    /// Overrides the tuning seed.
    pub seed: Option<u64>,
    /// Points per axis of the dynamic map searched when a settling requirement moves the
    /// placement.
    pub map_grid: usize,
}

impl Default for DesignOptions {
    fn default() -> Self {
        Self {
            seed: None,
            map_grid: crate::design_map::DEFAULT_GRID,
        }
    }
}

/// A design and the analyses it was made from (the report draws them).
#[derive(Debug, Clone)]
pub struct Designed {
    pub record: DesignRecord,
    /// The problem with the elevators as the design sized them and the recommended
    /// placement, gains and roll gains as its own.
    pub problem: Problem,
    /// `place` on that problem (the design's elevators).
    pub place: PlaceReport,
    /// The tune (with the sea comparison when sea requirements exist), when `[tuning]` exists
    /// and its set could be built.
    pub tune: Option<TuneReport>,
    /// Why the tuning set was refused, when it was.
    pub tuning_refused: Option<String>,
    /// The roll tune on the design, when the file asks for roll control.
    pub roll_tune: Option<RollTuneReport>,
    /// The dynamic map a settling requirement searched, when it did.
    pub settling_map: Option<DesignMap>,
}

fn fmt_gains(g: &PidGains) -> String {
    format!("(K_p {:.4}, K_d {:.4}, K_i {:.4})", g.kp, g.kd, g.ki)
}

fn fmt_design(d: &Design) -> String {
    format!(
        "r_cx {:.1} mm, x_g {:.1} mm",
        d.r_cx * 1000.0,
        d.x_g * 1000.0
    )
}

/// Make the design of `p` (whose file text is `source`).
pub fn design(
    p: &Problem,
    source: &str,
    opts: &DesignOptions,
    progress: &dyn Progress,
) -> Result<Designed, DesignError> {
    let mut steps = Vec::new();
    let req = &p.requirements;
    // 1. placement.
    let mut q = p.clone();
    let mut placed = place(&q, None)?;
    steps.push(Step {
        step: StepKind::Placement,
        outcome: format!(
            "max-margin placement {}",
            fmt_design(&placed.max_margin.design)
        ),
        reason: format!(
            "the largest worst-case elevator margin over the box: {:.1} N·m (binding: {})",
            placed.max_margin.worst_margin_nm,
            placed.max_margin.binding.join(", ")
        ),
    });
    // 2. elevators.
    if placed.max_margin.status != PlacementStatus::Feasible {
        let need = placed.minimum_area.area_m2;
        if need.is_finite() && need > 0.0 {
            let area = (need / AREA_STEP_M2).ceil() * AREA_STEP_M2;
            let before = placed.max_margin.worst_margin_nm;
            q.elevators.area = area;
            placed = place(&q, None)?;
            steps.push(Step {
                step: StepKind::Elevators,
                outcome: format!(
                    "elevators resized {:.4} → {area:.4} m² each",
                    p.elevators.area
                ),
                reason: format!(
                    "no placement of the box keeps {:.1} N·m with {:.4} m² (best {before:.1} N·m); the smallest area that does is {need:.5} m², rounded up to a multiple of {AREA_STEP_M2} m²; the max-margin placement of the resized elevators is {} ({:.1} N·m)",
                    p.placement.required_margin,
                    p.elevators.area,
                    fmt_design(&placed.max_margin.design),
                    placed.max_margin.worst_margin_nm
                ),
            });
        } else {
            steps.push(Step {
                step: StepKind::Elevators,
                outcome: "not resized".into(),
                reason: format!(
                    "no elevator area makes the envelope holdable (the capacity LP gives {need}): some condition is beyond any elevator"
                ),
            });
        }
    }
    let mut chosen = placed.max_margin.design;
    // 3. gains.
    let mut tune = None;
    let mut tuning_refused = None;
    let mut candidates = Vec::new();
    let mut gains = PidGains {
        kp: q.controller.kp,
        kd: q.controller.kd,
        ki: q.controller.ki,
    };
    let mut source_of = GainsSource::File;
    let mut settling_map = None;
    match &q.tuning {
        None => steps.push(Step {
            step: StepKind::Gains,
            outcome: format!("the file's gains {}", fmt_gains(&gains)),
            reason: "the problem has no [tuning]: nothing to tune them on".into(),
        }),
        Some(spec) => {
            let compare_sea = req.needs_sea_runs() && spec.sea.is_some();
            match tune_with(
                &q,
                Some(chosen),
                opts.seed,
                spec.objective,
                compare_sea,
                progress,
            ) {
                Ok(t) => {
                    candidates = gain_candidates(&q, &t);
                    let best = candidates
                        .iter()
                        .min_by(|a, b| a.screen_shortfall.total_cmp(&b.screen_shortfall))
                        .expect("at least the file's and the settling tune's gains")
                        .clone();
                    gains = best.gains;
                    source_of = best.source;
                    steps.push(Step {
                        step: StepKind::Gains,
                        outcome: format!("{} {}", best.source.words(), fmt_gains(&gains)),
                        reason: gains_reason(&candidates, &best),
                    });
                    tune = Some(t);
                }
                Err(e @ TuneError::StaticallyInfeasible { .. }) => {
                    tuning_refused = Some(e.to_string());
                    steps.push(Step {
                        step: StepKind::Gains,
                        outcome: format!("the file's gains {}", fmt_gains(&gains)),
                        reason: format!("the tuning set was refused: {e}"),
                    });
                }
                Err(e) => return Err(e.into()),
            }
            // 1b. a settling requirement the max-margin point misses moves the placement.
            if let (Some(limit), Some(_)) = (req.settling, &tune) {
                let c = candidate(&q, chosen, &gains, None);
                let at_mm = settling_of(&c)?;
                if at_mm.is_none_or(|s| s > limit) {
                    let map = design_map(
                        &q,
                        &MapOptions {
                            grid: opts.map_grid,
                            metric: MapMetric::Settling,
                        },
                        gains.array(),
                        "tuned",
                        progress,
                    )?;
                    let keep = map.best.as_ref().filter(|b| b.meets_required_margin);
                    steps.push(match keep {
                        Some(b) if b.value.is_some_and(|v| at_mm.is_none_or(|s| v < s)) => {
                            chosen = q.design_at(b.r_cx_m, b.x_g_m);
                            Step {
                                step: StepKind::Placement,
                                outcome: format!("moved to {}", fmt_design(&chosen)),
                                reason: format!(
                                    "the max-margin point settles in {} against settling_s {limit} s; the fastest point of the {n} × {n} dynamic map that keeps {:.1} N·m settles in {:.3} s (margin {:.1} N·m)",
                                    at_mm.map_or("never".to_string(), |s| format!("{s:.3} s")),
                                    q.placement.required_margin,
                                    b.value.unwrap_or(f64::NAN),
                                    b.margin_nm,
                                    n = opts.map_grid,
                                ),
                            }
                        }
                        _ => Step {
                            step: StepKind::Placement,
                            outcome: "kept the max-margin placement".into(),
                            reason: format!(
                                "it misses settling_s {limit} s, and no point of the {n} × {n} dynamic map that keeps the margin settles faster",
                                n = opts.map_grid
                            ),
                        },
                    });
                    settling_map = Some(map);
                }
            }
        }
    }
    let pitch = controller_with(&q.controller, &gains.array());
    // 4. roll.
    let (roll, roll_source, roll_tune) =
        roll_step(&q, chosen, &pitch, opts.seed, progress, &mut steps)?;
    // 5. verification.
    // The whole design point: a placement box may move h_c and z_g too.
    q.tow.r_cx = chosen.r_cx;
    q.vehicle.x_g = chosen.x_g;
    q.tow.h_c = chosen.h_c;
    q.vehicle.z_g = chosen.z_g;
    q.controller = pitch.clone();
    if let Some(r) = roll {
        q.lateral.roll = r;
    }
    let c = Candidate {
        problem: &q,
        design: chosen,
        pitch: pitch.clone(),
        roll,
    };
    let mut verdicts = verify(&c)?;
    // The margin verdict is always there: a towfish that cannot hold its envelope is never
    // recommended, a margin requirement or not.
    if req.margin.is_none() {
        let (m, cond) = worst_margin(&q, &chosen);
        verdicts.insert(
            0,
            Verdict::judge(
                super::RequirementKind::Margin,
                "static worst-case elevator margin (the envelope held)",
                Some(m),
                0.0,
                super::Sense::AtLeast,
                "N·m",
                format!("envelope condition {cond}"),
                "no margin_nm stated: the envelope must be held (margin ≥ 0)",
            ),
        );
    }
    let meets = verdicts.iter().all(|v| v.pass);
    steps.push(Step {
        step: StepKind::Verification,
        outcome: format!(
            "{} of {} requirements pass",
            verdicts.iter().filter(|v| v.pass).count(),
            verdicts.len()
        ),
        reason: if meets {
            "every requirement holds on the nonlinear runs of the final configuration".into()
        } else {
            format!(
                "fails: {}",
                verdicts
                    .iter()
                    .filter(|v| !v.pass)
                    .map(|v| v.quantity.clone())
                    .collect::<Vec<_>>()
                    .join("; ")
            )
        },
    });
    let risks = risks(&q, &verdicts, roll);
    let spec_actuators = q
        .tuning
        .as_ref()
        .map(|s| s.actuators.iter().map(|a| a.name.clone()).collect())
        .unwrap_or_else(|| vec!["the file's [actuator]".to_string()]);
    let record = DesignRecord {
        problem: p.name.clone(),
        problem_sha256: super::record::sha256_hex(source),
        tool_version: env!("CARGO_PKG_VERSION").into(),
        seed: tune.as_ref().map(|t| t.seed),
        steps,
        gain_candidates: candidates,
        configuration: Configuration {
            point_x_m: chosen.r_cx,
            cg_x_m: chosen.x_g,
            point_height_m: chosen.h_c,
            cg_z_m: chosen.z_g,
            elevator_area_m2: q.elevators.area,
            file_elevator_area_m2: p.elevators.area,
            fin_area_m2: q.lateral.fin_area,
            gains,
            gains_source: source_of,
            actuators: spec_actuators,
            roll_gains: roll.filter(|r| !r.is_off()).map(|r| PidGains {
                kp: r.kp,
                kd: r.kd,
                ki: r.ki,
            }),
            roll_source,
        },
        verdicts,
        meets_requirements: meets,
        risks,
    };
    Ok(Designed {
        record,
        problem: q,
        place: placed,
        tune,
        tuning_refused,
        roll_tune,
        settling_map,
    })
}

fn candidate<'a>(
    q: &'a Problem,
    design: Design,
    g: &PidGains,
    roll: Option<RollController>,
) -> Candidate<'a> {
    Candidate {
        problem: q,
        design,
        pitch: controller_with(&q.controller, &g.array()),
        roll,
    }
}

/// Worst settling time of the tuning set's step scenarios at `c`'s design.
fn settling_of(c: &Candidate) -> Result<Option<f64>, DesignError> {
    let spec = c.problem.tuning.as_ref().ok_or(TuneError::NoSpec)?;
    let s =
        crate::tuning::design_scenarios(c.problem, spec, super::verify::DESIGN_NAME, &c.design)?;
    let g = [c.pitch.kp, c.pitch.kd, c.pitch.ki];
    Ok(crate::tuning::gains_report(&s, &c.pitch, &g, spec.band)?.worst_settling_time_s)
}

/// The gain sets of a tune, screened: the sea comparison's three when it ran (sea, settling,
/// file's, in that order of preference), else the settling tune's and the file's.
fn gain_candidates(q: &Problem, t: &TuneReport) -> Vec<GainCandidate> {
    let req = &q.requirements;
    let screen = |worst: Option<f64>, settled: usize, steps: usize, sea: Option<&SeaGainSet>| {
        let mut fails = Vec::new();
        let mut short = 0.0;
        let mut miss = |what: String, value: Option<f64>, limit: f64| {
            let s = match value {
                Some(v) if v.is_finite() => (v - limit).max(0.0) / limit,
                _ => 1.0,
            };
            if s > 0.0 {
                short += s;
                fails.push(what);
            }
        };
        match (req.settling, worst) {
            (Some(l), w) => miss(
                format!(
                    "settling {} > {l} s",
                    w.map_or("never".into(), |w| format!("{w:.3} s"))
                ),
                w,
                l,
            ),
            (None, None) => miss(
                format!("unsettled steps ({settled} of {steps} step scenarios settle)"),
                None,
                1.0,
            ),
            (None, Some(_)) => {}
        }
        if let Some(set) = sea {
            for lim in &req.pitch_rms {
                let v = set
                    .sea_states
                    .iter()
                    .find(|s| s.sea_state == lim.sea_state)
                    .and_then(|s| s.check_pitch_rms_deg);
                let l = lim.limit.to_degrees();
                miss(
                    format!(
                        "pitch RMS in {} {} > {l}°",
                        lim.sea_state,
                        v.map_or("n/a".into(), |v| format!("{v:.3}°"))
                    ),
                    v,
                    l,
                );
            }
            // The worst over the sea states of a check's value, against a limit (rad, rad/s).
            type Of = fn(&crate::tuning::SeaStateWorst) -> Option<f64>;
            let worst: [(&str, Option<f64>, Of, &str); 2] = [
                (
                    "peak pitch",
                    req.peak_pitch,
                    |s| s.check_pitch_max_deviation_deg,
                    "°",
                ),
                (
                    "elevator rate RMS",
                    req.elevator_rate_rms,
                    |s| s.check_elevator_rate_rms_degps,
                    "°/s",
                ),
            ];
            for (what, limit, of, unit) in worst {
                let Some(l) = limit else { continue };
                let v = set.sea_states.iter().filter_map(of).reduce(f64::max);
                let l = l.to_degrees();
                miss(
                    format!(
                        "{what} {} > {l}{unit}",
                        v.map_or("n/a".into(), |v| format!("{v:.3}{unit}"))
                    ),
                    v,
                    l,
                );
            }
        }
        (fails, short)
    };
    let mut out = Vec::new();
    match &t.sea {
        Some(sea) => {
            for label in [
                GainSetLabel::Sea,
                GainSetLabel::Settling,
                GainSetLabel::Paper,
            ] {
                if let Some(set) = sea.gain_sets.iter().find(|g| g.label == label) {
                    let (screen_failures, screen_shortfall) =
                        screen(set.worst_settling_time_s, set.settled, set.steps, Some(set));
                    out.push(GainCandidate {
                        source: match label {
                            GainSetLabel::Sea => GainsSource::SeaTune,
                            GainSetLabel::Settling => GainsSource::SettlingTune,
                            GainSetLabel::Paper => GainsSource::File,
                        },
                        gains: PidGains {
                            kp: set.kp,
                            kd: set.kd,
                            ki: set.ki,
                        },
                        screen_failures,
                        screen_shortfall,
                    });
                }
            }
        }
        None => {
            for (source, g) in [
                (GainsSource::SettlingTune, &t.tuned),
                (GainsSource::File, &t.paper),
            ] {
                let (screen_failures, screen_shortfall) =
                    screen(g.worst_settling_time_s, g.settled, g.scenarios.len(), None);
                out.push(GainCandidate {
                    source,
                    gains: PidGains {
                        kp: g.kp,
                        kd: g.kd,
                        ki: g.ki,
                    },
                    screen_failures,
                    screen_shortfall,
                });
            }
        }
    }
    out
}

fn gains_reason(all: &[GainCandidate], best: &GainCandidate) -> String {
    let others: Vec<String> = all
        .iter()
        .filter(|c| c.source != best.source)
        .map(|c| {
            if c.screen_failures.is_empty() {
                format!("the gains of {} also pass", c.source.words())
            } else {
                format!(
                    "the gains of {} miss: {}",
                    c.source.words(),
                    c.screen_failures.join(", ")
                )
            }
        })
        .collect();
    let head = if best.screen_failures.is_empty() {
        format!(
            "the gains of {} pass the screen (the tuning set's step runs{})",
            best.source.words(),
            if all.iter().any(|c| c.source == GainsSource::SeaTune) {
                " and one nonlinear cable run per sea scenario"
            } else {
                ""
            }
        )
    } else {
        format!(
            "no gain set passes the screen; the gains of {} miss least ({})",
            best.source.words(),
            best.screen_failures.join(", ")
        )
    };
    if others.is_empty() {
        head
    } else {
        format!("{head}; {}", others.join("; "))
    }
}

/// Step 4: the roll gains. Tuned on the design when the file asks for roll control, weighed
/// against none; else the file's (none unless it gives some).
#[allow(clippy::type_complexity)]
fn roll_step(
    q: &Problem,
    design: Design,
    pitch: &Controller,
    seed: Option<u64>,
    progress: &dyn Progress,
    steps: &mut Vec<Step>,
) -> Result<(Option<RollController>, RollSource, Option<RollTuneReport>), DesignError> {
    let req = &q.requirements;
    let file = q.lateral.roll;
    let asked = q
        .tuning
        .as_ref()
        .is_some_and(|s| s.roll.enabled || (req.heel.is_some() && !s.roll.disturbances.is_empty()));
    if !asked || q.lateral.elevator_offset <= 0.0 {
        let (roll, source) = if file.is_off() {
            (None, RollSource::None)
        } else {
            (Some(file), RollSource::File)
        };
        if req.heel.is_some() || req.heading_stable.is_some() || !file.is_off() {
            steps.push(Step {
                step: StepKind::Roll,
                outcome: if file.is_off() {
                    "no roll control".into()
                } else {
                    format!(
                        "the file's roll gains ({}, {}, {})",
                        file.kp, file.kd, file.ki
                    )
                },
                reason: if q.lateral.elevator_offset <= 0.0 {
                    "the elevators have no lateral offset: no roll authority".into()
                } else {
                    "the file asks for no roll tune ([tuning] roll, heel_deg)".into()
                },
            });
        }
        return Ok((roll, source, None));
    }
    let heading = req.heading_stable.unwrap_or(true);
    let mut p_roll = on_design(q, design);
    if let Some(s) = p_roll.tuning.as_mut() {
        s.roll.loop_stable = heading;
    }
    let seed = seed.unwrap_or_else(|| q.tuning.as_ref().map_or(0, |s| s.seed));
    let tuned = match tune_roll_with(&p_roll, None, pitch, seed, progress) {
        Ok(t) => t,
        // A roll run the integrator cannot finish (a loop too stiff for it) ends the roll
        // tune, not the design: no roll control, and the step says why.
        Err(e @ TuneError::Simulation { .. }) => {
            steps.push(Step {
                step: StepKind::Roll,
                outcome: "no roll control".into(),
                reason: format!("the roll tune could not finish: {e}"),
            });
            return Ok((None, RollSource::None, None));
        }
        Err(e) => return Err(e.into()),
    };
    let tg = tuned.tuned.gains();
    let tuned_roll = RollController {
        kp: tg[0],
        kd: tg[1],
        ki: tg[2],
    };
    let verdicts_with = |r: Option<RollController>| -> Result<Vec<Verdict>, DesignError> {
        let mut only = q.clone();
        only.requirements = crate::model::Requirements {
            heel: req.heel,
            heading_stable: req.heading_stable,
            ..crate::model::Requirements::default()
        };
        verify(&Candidate {
            problem: &only,
            design,
            pitch: pitch.clone(),
            roll: r,
        })
    };
    let shortfall = |v: &[Verdict]| v.iter().map(Verdict::shortfall).sum::<f64>();
    let without = verdicts_with(None)?;
    let with = match verdicts_with(Some(tuned_roll)) {
        Ok(v) => v,
        Err(DesignError::Tune(e @ TuneError::Simulation { .. })) => {
            steps.push(Step {
                step: StepKind::Roll,
                outcome: "no roll control".into(),
                reason: format!(
                    "the tuned roll gains ({:.4}, {:.4}, {:.4}) give a run the integrator cannot finish ({e})",
                    tuned_roll.kp, tuned_roll.kd, tuned_roll.ki
                ),
            });
            return Ok((None, RollSource::None, Some(tuned)));
        }
        Err(e) => return Err(e),
    };
    let words = |v: &[Verdict]| {
        let f: Vec<String> = v
            .iter()
            .filter(|v| !v.pass)
            .map(|v| {
                format!(
                    "{} {}",
                    v.quantity,
                    v.value
                        .map_or("n/a".into(), |x| format!("{x:.4} {}", v.unit))
                )
            })
            .collect();
        if f.is_empty() {
            "passes".to_string()
        } else {
            format!("misses {}", f.join(", "))
        }
    };
    let tuned_source = if heading {
        RollSource::TunedLoopStable
    } else {
        RollSource::TunedRollMode
    };
    let (s_with, s_without) = (shortfall(&with), shortfall(&without));
    let pick_tuned = s_with <= s_without;
    steps.push(Step {
        step: StepKind::Roll,
        outcome: if pick_tuned {
            format!(
                "tuned roll gains ({:.4}, {:.4}, {:.4})",
                tuned_roll.kp, tuned_roll.kd, tuned_roll.ki
            )
        } else {
            "no roll control".into()
        },
        reason: format!(
            "roll tune on the design ({}{}): {}; without roll control: {}",
            if heading {
                "every linearised loop required stable"
            } else {
                "only the roll mode required stable"
            },
            if tuned.feasible {
                String::new()
            } else {
                format!(
                    "; no gains of the box meet every constraint: {}",
                    tuned.violations.first().map_or("", String::as_str)
                )
            },
            words(&with),
            words(&without)
        ),
    });
    Ok(if pick_tuned {
        (Some(tuned_roll), tuned_source, Some(tuned))
    } else {
        (None, RollSource::None, Some(tuned))
    })
}

/// What the verdicts leave out.
fn risks(q: &Problem, verdicts: &[Verdict], roll: Option<RollController>) -> Vec<String> {
    let mut out = Vec::new();
    let judged = |k: super::RequirementKind| verdicts.iter().any(|v| v.requirement == k);
    if judged(super::RequirementKind::PitchRms) {
        out.push(format!(
            "the sea requirements are judged over {} realisations per sea state with the spectrum's amplitudes fixed (random phases): seed-to-seed scatter is smaller than a real record's",
            q.requirements.seeds
        ));
    } else if !q.sea_states.is_empty() {
        out.push("no sea requirement is stated: the towfish's pitch in waves is not judged".into());
    }
    if roll.is_none_or(|r| r.is_off()) && !judged(super::RequirementKind::HeadingStable) {
        out.push(
            "heading stability is not judged (no roll control, heading_stable not stated)".into(),
        );
    }
    if !judged(super::RequirementKind::Heel) && q.lateral.elevator_offset > 0.0 {
        out.push("heel after a rolling moment is not judged (no heel_deg)".into());
    }
    if q.cable.as_ref().is_some_and(|c| c.breaking_load.is_none()) {
        out.push("the cable has no breaking load: its safety factor is not judged".into());
    }
    out
}
