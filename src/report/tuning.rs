//! Report section of the gain tuning: before/after table, responses, convergence.

use super::ReportError;
use super::document::Document;
use super::fmt::{f, ts};
use super::tables::{Column, Columns};
use crate::analysis::{MetricsSummary, ScenarioRun};
use crate::dynamics::{SimError, simulate};
use crate::figures::{
    Series, YScale, convergence, convergence_caption, pitch_and_elevator,
    pitch_and_elevator_caption,
};
use crate::problem::Problem;
use crate::tuning::{GainsReport, TuneReport, TuneScenario, controller_with};

/// Time span of the response figure, s.
const RESPONSE_SPAN_S: f64 = 20.0;

pub fn tuning_section(
    doc: &mut Document,
    p: &Problem,
    t: &TuneReport,
    scenarios: &[TuneScenario],
) -> Result<(), ReportError> {
    doc.heading(1, "PID gains tuned for settling time");
    let spec = p
        .tuning
        .as_ref()
        .expect("a tune report comes from a [tuning] section");
    doc.para(format!(
        "argmin's particle swarm (random seed {}) then Nelder–Mead minimise the worst settling time into |θ − θ_d| ≤ {:.2}° over {} \
         scenarios of {:.0} s, each from trim with the disturbance step at t = 0, with K_p ∈ [{}, {}], K_d ∈ [{}, {}], K_i ∈ \
         [{}, {}]. Gains whose linearised loop is unstable or damped below ζ = {} in any scenario, or that oscillate, are \
         infeasible. {} candidate gain sets, {} simulations.",
        t.seed,
        spec.band.to_degrees(),
        t.scenario_count,
        spec.horizon,
        spec.kp.lo,
        spec.kp.hi,
        spec.kd.lo,
        spec.kd.hi,
        spec.ki.lo,
        spec.ki.hi,
        spec.min_damping_ratio,
        t.evaluations,
        t.simulations
    ));
    doc.table(
        Columns::<(&str, &GainsReport)>::new()
            .col("gains", |(n, _)| n.to_string())
            .col("K_p [deg/deg]", |(_, g)| f(g.kp, 4))
            .col("K_d [deg/(deg/s)]", |(_, g)| f(g.kd, 4))
            .col("K_i [deg/(deg·s)]", |(_, g)| f(g.ki, 4))
            .col("settled", |(_, g)| {
                format!("{} of {}", g.settled, g.scenarios.len())
            })
            .col("worst t_s [s]", |(_, g)| ts(g.worst_settling_time_s))
            .table([("paper", &t.paper), ("tuned", &t.tuned)]),
    );
    doc.table(super::tables::tuning_table(t));
    let worst = t.tuned.scenarios.iter().max_by(|a, b| {
        a.settling_time_s
            .unwrap_or(f64::INFINITY)
            .total_cmp(&b.settling_time_s.unwrap_or(f64::INFINITY))
    });
    let paper = if t.paper.settled == t.paper.scenarios.len() {
        format!(
            "The paper's gains settle every scenario, the slowest in {} s",
            ts(t.paper.worst_settling_time_s)
        )
    } else {
        format!(
            "The paper's gains settle {} of {} scenarios within the horizon (K_i = {} integrates the trim error far too slowly)",
            t.paper.settled,
            t.paper.scenarios.len(),
            t.paper.ki
        )
    };
    let at_bounds: Vec<String> = [
        ("K_p", t.tuned.kp, spec.kp),
        ("K_d", t.tuned.kd, spec.kd),
        ("K_i", t.tuned.ki, spec.ki),
    ]
    .iter()
    .filter(|(_, g, r)| {
        (g - r.lo).abs() <= 1e-3 * r.width() || (r.hi - g).abs() <= 1e-3 * r.width()
    })
    .map(|(n, g, _)| format!("{n} = {g:.4}"))
    .collect();
    let zeta_min = t.tuned.least_damping_ratio.unwrap_or(f64::INFINITY);
    let mut limits = Vec::new();
    if !at_bounds.is_empty() {
        limits.push(format!(
            "{} sits on its bound (a wider range may do better)",
            at_bounds.join(" and ")
        ));
    }
    if zeta_min <= spec.min_damping_ratio + 1e-3 {
        limits.push(format!(
            "the damping constraint is active (least ζ {zeta_min:.3})"
        ));
    }
    doc.para(format!(
        "**Conclusion.** {paper}; the tuned gains settle {} of {}, the slowest in {} s ({}).{}",
        t.tuned.settled,
        t.tuned.scenarios.len(),
        ts(t.tuned.worst_settling_time_s),
        worst.map_or("-", |w| w.scenario.as_str()),
        if limits.is_empty() {
            String::new()
        } else {
            format!(" What limits the tuned design: {}.", limits.join("; "))
        }
    ));
    response_figure(doc, t, scenarios)?;
    // Feasible costs only: the first swarm iteration may have found none.
    let points: Vec<(usize, f64)> = t
        .convergence
        .iter()
        .filter(|p| p.1 < crate::tuning::INFEASIBLE)
        .map(|&(n, c)| (n as usize, c))
        .collect();
    let label = "best worst-case cost [s]";
    if !points.is_empty() {
        doc.figure(
            "tuning_convergence.svg",
            convergence(&points, label, YScale::Linear)?,
            convergence_caption(label),
        );
    }
    Ok(())
}

/// The paper's and the tuned gains after the disturbance in the first scenario of each
/// actuator variant at the first design, condition and disturbance.
fn response_figure(
    doc: &mut Document,
    t: &TuneReport,
    scenarios: &[TuneScenario],
) -> Result<(), ReportError> {
    let Some(first) = scenarios.first() else {
        return Ok(());
    };
    let prefix = first
        .name
        .rsplit_once('/')
        .map_or(first.name.as_str(), |(a, _)| a);
    let picked: Vec<&TuneScenario> = scenarios
        .iter()
        .filter(|s| s.name.starts_with(prefix))
        .collect();
    let (mut theta, mut delta) = (Vec::new(), Vec::new());
    for (gname, g, dashed) in [("paper", &t.paper, true), ("tuned", &t.tuned, false)] {
        for s in &picked {
            let mut setup = s.setup.clone().with_horizon(RESPONSE_SPAN_S);
            setup.controller = controller_with(&s.setup.controller, &[g.kp, g.kd, g.ki]);
            let traj = simulate(&setup).map_err(|source: SimError| ReportError::Simulation {
                scenario: s.name.clone(),
                source,
            })?;
            let label = format!(
                "{gname} gains, {} actuator",
                s.name.rsplit('/').next().unwrap_or("")
            );
            let th = traj
                .samples
                .iter()
                .map(|x| (x.t, x.theta.to_degrees()))
                .collect();
            let de = traj
                .samples
                .iter()
                .map(|x| (x.t, x.delta.to_degrees()))
                .collect();
            let (a, b) = if dashed {
                (Series::dashed(&label, th), Series::dashed(&label, de))
            } else {
                (Series::solid(&label, th), Series::solid(&label, de))
            };
            theta.push(a);
            delta.push(b);
        }
    }
    let limit = scenarios[0].setup.elevators.delta_max.to_degrees();
    delta.extend(super::dynamics::limit_lines(limit, RESPONSE_SPAN_S));
    let title = format!("Response to the disturbance: {prefix}");
    let svg = pitch_and_elevator(&title, &theta, &delta)?;
    doc.figure(
        "tuning_response.svg",
        svg,
        pitch_and_elevator_caption(&title, &theta),
    );
    Ok(())
}

/// The problem's own scenarios before and after tuning (paper's gains, then the tuned ones).
pub fn retuned_section(doc: &mut Document, pairs: &[(ScenarioRun, ScenarioRun)]) {
    if pairs.is_empty() {
        return;
    }
    doc.heading(2, "The problem's scenarios with the tuned gains");
    type Pair<'a> = &'a (ScenarioRun, ScenarioRun);
    // "paper <what>" then "tuned <what>": `cell` of the paper's run, then of the tuned one.
    let both = |what: &str, cell: fn(&MetricsSummary) -> String| {
        [
            Column::new(format!("paper {what}"), move |(a, _): &Pair| {
                cell(&a.metrics)
            }),
            Column::new(format!("tuned {what}"), move |(_, b): &Pair| {
                cell(&b.metrics)
            }),
        ]
    };
    doc.table(
        Columns::<Pair>::new()
            .col("scenario", |(a, _)| a.header.name.clone())
            .cols(both("t_s [s]", |m| ts(m.settling_time_s)))
            .cols(both("peak [deg]", |m| f(m.peak_deviation_deg, 3)))
            .cols(both("final θ [deg]", |m| f(m.final_pitch_deg, 4)))
            .cols(both("final δ [deg]", |m| f(m.final_elevator_deg, 2)))
            .table(pairs),
    );
    let settled = |k: usize| {
        pairs
            .iter()
            .filter(|p| [&p.0, &p.1][k].metrics.settling_time_s.is_some())
            .count()
    };
    let lost: Vec<&str> = pairs
        .iter()
        .filter(|(_, b)| {
            b.metrics.settling_time_s.is_none()
                && matches!(
                    b.stability,
                    crate::analysis::StabilitySummary::NoTrim { .. }
                )
        })
        .map(|(_, b)| b.header.name.as_str())
        .collect();
    doc.para(format!(
        "**Conclusion.** With the paper's gains {} of {} of these scenarios settle within their horizon; with the tuned gains {}.{}",
        settled(0),
        pairs.len(),
        settled(1),
        if lost.is_empty() {
            String::new()
        } else {
            format!(" No gains can help where the elevators cannot trim the target at all: {}.", lost.join(", "))
        }
    ));
}
