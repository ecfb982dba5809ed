//! Report subsection of the sea objective (MODEL.md section 10): the paper's, the
//! settling-tuned and the sea-tuned gains compared in the tuning set's sea states, spectrally
//! (the linearised towfish–cable loop) and in the time domain (the check), and the spectral
//! pitch RMS each placement would see with the paper's gains (`place --sea`).

use super::document::Document;
use super::fmt::{f, ts};
use super::tables::Columns;
use crate::problem::Problem;
use crate::tuning::{GainSetLabel, PlacementSea, SeaGainSet, SeaStateWorst, SeaTuning};

/// Worst time-domain over worst spectral pitch RMS above which the linearised objective is
/// said not to hold for an actuator.
const DISAGREES: f64 = 1.5;

/// The sea comparison of the gain sets: what the objective is, the gains with their step and
/// sea-state numbers, the worst pitch RMS per actuator, and a conclusion from the numbers.
pub fn sea_tuning_section(doc: &mut Document, p: &Problem, sea: &SeaTuning, evaluations: u64) {
    let spec = p
        .tuning
        .as_ref()
        .expect("a tune report comes from a [tuning] section");
    doc.heading(2, "Gains for the sea: settling-tuned versus sea-tuned");
    let states: Vec<String> = sea
        .sea_states
        .iter()
        .map(|n| match p.sea_states.iter().find(|s| &s.name == n) {
            Some(s) => format!(
                "{n} (H_s {} m, T_p {} s)",
                f(s.significant_height, 2),
                f(s.peak_period, 1)
            ),
            None => n.clone(),
        })
        .collect();
    let rate = sea.max_elevator_rate_rms_degps.map_or(String::new(), |r| {
        format!(", and the RMS elevator rate at most {} deg/s", f(r, 1))
    });
    let seeds: Vec<String> = sea.check_seeds.iter().map(u64::to_string).collect();
    doc.para(format!(
        "The sea objective minimises the worst **spectral** pitch RMS of θ − θ_d: the towfish on {} segments of dynamic \
         cable (MODEL.md §10, {} m out) linearised about its steady tow, towfish, controller and cable together, its \
         exact mean square in the sea states {} for any seed. Constraints: the worst settling time of the step scenarios \
         above at most {} s, their damping at least ζ = {}, every linearised sea loop stable{rate}. {} sea scenarios \
         (designs × conditions × sea states × actuators); the sea search evaluated {} candidate gain sets (the \
         settling search {evaluations}). The **check** runs each gain set in the time domain, nonlinear (saturation, the actuator's rate limit, \
         stall, slack), for {} s on each sea state's seeded realisation (seeds {}), statistics after a {} s warm-up.",
        sea.segments,
        sea.cable_lengths_m
            .iter()
            .map(|l| f(*l, 0))
            .collect::<Vec<_>>()
            .join(" / "),
        states.join(" and "),
        f(sea.max_settling_s, 1),
        spec.min_damping_ratio,
        sea.scenario_count,
        sea.evaluations,
        f(sea.check_horizon_s, 0),
        seeds.join(", "),
        f(sea.check_warmup_s, 0),
    ));
    doc.para(
        "Pitch RMS values are of θ − θ_d, the worst over the sea scenarios (designs × conditions × actuators) of each sea \
         state; the third table is the worst per actuator variant over all sea states.",
    );
    gains_table(doc, sea);
    check_table(doc, sea);
    actuator_table(doc, sea);
    if let Some(t) = &sea.time_domain {
        doc.para(t.sentence());
    }
    if !sea.feasible {
        doc.para(format!(
            "**Infeasible.** No gains of the box meet every sea constraint; the sea-tuned gains \
             are those that miss least: {}.",
            sea.violations.join("; ")
        ));
    }
    doc.para(conclusion(p, sea));
}

/// The gains, their worst step settling time and worst spectral pitch RMS per sea state.
fn gains_table(doc: &mut Document, sea: &SeaTuning) {
    let mut columns = Columns::<&SeaGainSet>::new()
        .col("gains", |g| label(g).to_string())
        .col("K_p [deg/deg]", |g| f(g.kp, 4))
        .col("K_d [deg/(deg/s)]", |g| f(g.kd, 4))
        .col("K_i [deg/(deg·s)]", |g| f(g.ki, 4))
        .col("worst t_s [s]", |g| ts(g.worst_settling_time_s));
    for (i, n) in sea.sea_states.iter().enumerate() {
        columns = columns.col(format!("{n} spectral [deg]"), move |g| {
            g.sea_states
                .get(i)
                .map_or("-".into(), |s| f(s.spectral_pitch_rms_deg, 3))
        });
    }
    doc.table(columns.table(&sea.gain_sets));
}

/// Per gain set and sea state: the spectral and the time-domain worst values.
fn check_table(doc: &mut Document, sea: &SeaTuning) {
    let opt = |x: Option<f64>, d: usize| x.map_or_else(|| "-".to_string(), |v| f(v, d));
    doc.table(
        Columns::<(&SeaGainSet, &SeaStateWorst)>::new()
            .col("gains", |(g, _)| label(g).to_string())
            .col("sea state", |(_, s)| s.sea_state.clone())
            .col("spectral θ RMS [deg]", |(_, s)| {
                f(s.spectral_pitch_rms_deg, 3)
            })
            .col("time-domain θ RMS [deg]", move |(_, s)| {
                opt(s.check_pitch_rms_deg, 3)
            })
            .col("δ̇ RMS [deg/s]", move |(_, s)| {
                opt(s.check_elevator_rate_rms_degps, 2)
            })
            .col("saturated [s]", move |(_, s)| {
                opt(s.check_saturated_time_s, 1)
            })
            .col("stalled [s]", move |(_, s)| opt(s.check_stalled_time_s, 1))
            .table(
                sea.gain_sets
                    .iter()
                    .flat_map(|g| g.sea_states.iter().map(move |s| (g, s))),
            ),
    );
}

/// The actuator variants of the sea scenarios (the last component of their names), in order.
fn actuators(sea: &SeaTuning) -> Vec<String> {
    let mut out: Vec<String> = Vec::new();
    for s in sea.gain_sets.iter().flat_map(|g| &g.scenarios) {
        let a = actuator_of(&s.scenario);
        if !out.iter().any(|x| x == a) {
            out.push(a.to_string());
        }
    }
    out
}

fn actuator_of(scenario: &str) -> &str {
    scenario.rsplit('/').next().unwrap_or(scenario)
}

/// A gain set's worst spectral and time-domain pitch RMS, deg, and longest saturated time, s,
/// over the sea scenarios with actuator `a` (and sea state `state`, when given); time-domain
/// values `None` when not checked.
fn worst_for(g: &SeaGainSet, a: &str, state: Option<&str>) -> (f64, Option<f64>, Option<f64>) {
    let of: Vec<_> = g
        .scenarios
        .iter()
        .filter(|s| actuator_of(&s.scenario) == a && state.is_none_or(|n| s.sea_state == n))
        .collect();
    let spectral = of
        .iter()
        .map(|s| s.spectral_pitch_rms_deg)
        .fold(f64::NEG_INFINITY, f64::max);
    let checked = |pick: fn(&crate::tuning::SeaCheck) -> f64| {
        of.iter()
            .map(|s| s.check.as_ref().map(pick))
            .collect::<Option<Vec<f64>>>()
            .and_then(|v| v.into_iter().reduce(f64::max))
    };
    (
        spectral,
        checked(|c| c.pitch_rms_deg),
        checked(|c| c.saturated_time_s),
    )
}

/// Worst pitch RMS per gain set and actuator variant, spectral and time domain.
fn actuator_table(doc: &mut Document, sea: &SeaTuning) {
    let acts = actuators(sea);
    let mut columns = Columns::<&SeaGainSet>::new().col("gains", |g| label(g).to_string());
    for a in &acts {
        columns = columns
            .col(format!("{a}, spectral [deg]"), move |g| {
                f(worst_for(g, a, None).0, 3)
            })
            .col(format!("{a}, time domain [deg]"), move |g| {
                worst_for(g, a, None)
                    .1
                    .map_or_else(|| "-".to_string(), |v| f(v, 3))
            });
    }
    doc.table(columns.table(&sea.gain_sets));
}

fn label(g: &SeaGainSet) -> &'static str {
    match g.label {
        GainSetLabel::Paper => "paper",
        GainSetLabel::Settling => "settling-tuned",
        GainSetLabel::Sea => "sea-tuned",
    }
}

/// Which gain set the spectral objective prefers and by how much; per actuator, in which sea
/// states the time domain bears it out and why not where it does not; and which gain set the
/// time domain prefers.
fn conclusion(p: &Problem, sea: &SeaTuning) -> String {
    let Some(best) = sea.gain_sets.iter().min_by(|a, b| {
        a.worst_spectral_pitch_rms_deg
            .total_cmp(&b.worst_spectral_pitch_rms_deg)
    }) else {
        return "**Conclusion.** No gain set was compared.".into();
    };
    let mut text = format!(
        "**Conclusion.** The {} gains have the lowest worst spectral pitch RMS, {}°",
        label(best),
        f(best.worst_spectral_pitch_rms_deg, 3)
    );
    if let Some(settling) = sea
        .gain_sets
        .iter()
        .find(|g| g.label == GainSetLabel::Settling)
        && settling.label != best.label
    {
        text.push_str(&format!(
            ", {}× lower than the settling-tuned gains' {}°",
            f(
                settling.worst_spectral_pitch_rms_deg / best.worst_spectral_pitch_rms_deg,
                1
            ),
            f(settling.worst_spectral_pitch_rms_deg, 3)
        ));
    }
    text.push('.');
    let analysed = sea.check_horizon_s - sea.check_warmup_s;
    for a in actuators(sea) {
        let rate_limited = p
            .tuning
            .as_ref()
            .and_then(|t| t.actuators.iter().find(|v| v.name == a))
            .is_some_and(|v| v.actuator.rate_limit.is_some());
        let (mut agree, mut disagree) = (Vec::new(), Vec::new());
        for n in &sea.sea_states {
            let (spectral, check, saturated) = worst_for(best, &a, Some(n));
            let Some(check) = check else { continue };
            let ratio = check / spectral;
            if ratio <= DISAGREES {
                agree.push(format!(
                    "{n} ({}° against {}° spectral)",
                    f(check, 3),
                    f(spectral, 3)
                ));
            } else {
                disagree.push(format!(
                    "{n} ({}° against {}° spectral, {}×; the elevator saturated {} s of {} s analysed)",
                    f(check, 2),
                    f(spectral, 3),
                    f(ratio, 1),
                    f(saturated.unwrap_or(f64::NAN), 0),
                    f(analysed, 0)
                ));
            }
        }
        if !agree.is_empty() {
            text.push_str(&format!(
                " With the {a} actuator the time domain agrees with these gains' spectral values in {}.",
                agree.join(" and ")
            ));
        }
        if !disagree.is_empty() {
            let every = sea.gain_sets.iter().all(|g| {
                sea.sea_states.iter().any(
                    |n| matches!(worst_for(g, &a, Some(n)), (s, Some(c), _) if c / s > DISAGREES),
                )
            });
            text.push_str(&format!(
                " The linearised objective does not hold for actuator {a} in {}: the time-domain runs saturate{} — {}{}.",
                disagree.join(" and "),
                if every { ", with every gain set compared" } else { "" },
                if rate_limited {
                    "a rate-limited oscillation the linearised loop cannot see"
                } else {
                    "the elevator reaches ±δ_max, which the linearised loop cannot see"
                },
                if rate_limited {
                    "; a faster actuator or lower gains are needed"
                } else {
                    ""
                }
            ));
        }
        let td_best = sea
            .gain_sets
            .iter()
            .filter_map(|g| worst_for(g, &a, None).1.map(|c| (g, c)))
            .min_by(|x, y| x.1.total_cmp(&y.1));
        if let Some((g, c)) = td_best {
            text.push_str(&format!(
                " In the time domain the lowest worst pitch RMS with the {a} actuator is the {} gains', {}°.",
                label(g),
                f(c, 2)
            ));
        }
    }
    text
}

/// The spectral pitch RMS each placement would see with the paper's gains (`place --sea`).
pub fn placement_sea_section(doc: &mut Document, rows: &[PlacementSea]) {
    if rows.is_empty() {
        return;
    }
    doc.heading(
        2,
        "Pitch RMS each placement would see (paper gains, spectral)",
    );
    let mut states: Vec<&str> = Vec::new();
    let mut designs: Vec<&str> = Vec::new();
    for r in rows {
        if !states.contains(&r.sea_state.as_str()) {
            states.push(&r.sea_state);
        }
        if !designs.contains(&r.design.as_str()) {
            designs.push(&r.design);
        }
    }
    let mut columns = Columns::<(&str, Vec<&PlacementSea>)>::new()
        .col("design", |(d, _)| d.to_string())
        .col("r_cx [m]", |(_, of)| f(of[0].r_cx_m, 5))
        .col("x_g [m]", |(_, of)| f(of[0].x_g_m, 5));
    for s in &states {
        columns = columns.col(format!("{s} θ RMS [deg]"), move |(_, of)| {
            match of.iter().find(|r| r.sea_state == *s) {
                Some(r) => match r.spectral_pitch_rms_deg {
                    Some(v) => f(v, 3),
                    None => r.short_failure().unwrap_or_else(|| "-".into()),
                },
                None => "-".into(),
            }
        });
    }
    doc.table(
        columns.table(
            designs
                .iter()
                .map(|d| (*d, rows.iter().filter(|r| r.design == *d).collect())),
        ),
    );
    doc.para(
        "The worst over the tuning conditions and actuators of the spectral pitch RMS of the linearised towfish–cable \
         loop with the problem's own gains, as `place --sea` prints it: where in the box the sea is gentlest on the \
         pitch, before any tuning.",
    );
}
