//! Report section of the closed-loop scenarios: metrics, stability and the paper's figures.

use super::ReportError;
use super::document::Document;
use super::tables;
use crate::analysis::{RunKind, ScenarioRun};
use crate::figures::{Series, pitch_and_elevator, pitch_and_elevator_caption};
use crate::problem::Problem;

/// Span of the close-up drawn beside a long figure, s.
const ZOOM_SPAN_S: f64 = 60.0;

/// θ and δ series of a run, in degrees, up to `t_end` s.
pub fn series_of(label: &str, run: &ScenarioRun, t_end: f64) -> (Series, Series) {
    let samples = run.trajectory.as_ref().map_or(&[][..], |t| &t.samples[..]);
    let within = samples.iter().filter(|s| s.t <= t_end + 1e-9);
    let theta = within
        .clone()
        .map(|s| (s.t, s.theta.to_degrees()))
        .collect();
    let delta = within.map(|s| (s.t, s.delta.to_degrees())).collect();
    (Series::solid(label, theta), Series::solid(label, delta))
}

pub fn scenarios_section(
    doc: &mut Document,
    p: &Problem,
    runs: &[ScenarioRun],
) -> Result<(), ReportError> {
    doc.heading(1, "Closed-loop scenarios");
    if runs.is_empty() {
        doc.para("The problem names no `[[scenario]]`: nothing was simulated (see `towfish-opt simulate` for a default run).");
        return Ok(());
    }
    doc.para(format!(
        "The nonlinear surge–heave–pitch equations of MODEL.md §5 with the PID of Kim et al. 2020, Eq. 11, elevator saturation at ±{:.0}° \
         and the actuator of each scenario, integrated with the adaptive Dormand–Prince 5(4) pair with every saturation, \
         rate-limit and anti-windup switch located as an event (relative tolerance 1e-10: within 1e-6° of a tight reference), \
         sampled every {:.2} s. Settling time: after the last disturbance step, into \
         |θ − θ_d| ≤ {:.2}° for the rest of the horizon (MODEL.md §6). Stability: eigenvalues of the closed loop linearised about \
         the scenario's final trim.",
        p.elevators.delta_max.to_degrees(),
        p.simulation.dt,
        p.simulation.band.to_degrees()
    ));
    doc.table(tables::scenarios_table(runs));
    let limit = p.elevators.delta_max.to_degrees();
    let lost = |r: &&ScenarioRun| {
        matches!(
            r.stability,
            crate::analysis::StabilitySummary::NoTrim { .. }
        )
    };
    let lost_control: Vec<String> = runs
        .iter()
        .filter(lost)
        .map(|r| {
            format!(
                "`{}` (θ ends {:.2}° off target, {:.0} s saturated)",
                r.header.name, r.metrics.final_pitch_deg, r.metrics.saturated_time_s
            )
        })
        .collect();
    let near: Vec<String> = runs
        .iter()
        .filter(|r| !lost(r) && r.metrics.final_elevator_deg.abs() >= 0.85 * limit)
        .map(|r| format!("`{}` ({:.1}°)", r.header.name, r.metrics.final_elevator_deg))
        .collect();
    let settled: Vec<&str> = runs
        .iter()
        .filter(|r| r.metrics.settling_time_s.is_some())
        .map(|r| r.header.name.as_str())
        .collect();
    let mut text = format!(
        "**Conclusion.** {} of {} scenarios settle within their horizon{}.",
        settled.len(),
        runs.len(),
        if settled.is_empty() {
            String::new()
        } else {
            format!(" ({})", settled.join(", "))
        }
    );
    if !lost_control.is_empty() {
        text.push_str(&format!(
            " The elevators cannot hold the target at all in {}: no elevator angle within ±{limit:.0}° trims them.",
            lost_control.join(", ")
        ));
    }
    text.push_str(&if near.is_empty() {
        " No other scenario ends within 15 % of the elevator limit.".to_string()
    } else {
        format!(" Ending within 15 % of the ±{limit:.0}° limit, with little left for a disturbance: {}.", near.join(", "))
    });
    doc.para(text);
    let mut titles: Vec<&str> = Vec::new();
    // cable runs: analysis::sea (issue 10), 6-DOF runs: not yet; their figures are not drawn here.
    for s in p.scenarios.iter().filter(|s| s.is_pitch_plane()) {
        for t in &s.figures {
            if !titles.contains(&t.as_str()) {
                titles.push(t);
            }
        }
    }
    for (i, title) in titles.iter().enumerate() {
        let members: Vec<&ScenarioRun> = runs
            .iter()
            .filter(|r| {
                p.scenario(&r.header.name)
                    .is_some_and(|s| s.figures.iter().any(|t| t == title))
            })
            .collect();
        if members.is_empty() {
            continue;
        }
        let t_end = members
            .iter()
            .map(|r| r.horizon_s)
            .fold(f64::INFINITY, f64::min);
        // The whole horizon, and for long ones the first minute too, where the transient is.
        let spans: Vec<(f64, String, String)> = if t_end > 2.0 * ZOOM_SPAN_S {
            vec![
                (t_end, title.to_string(), format!("scenarios_{}.svg", i + 1)),
                (
                    ZOOM_SPAN_S,
                    format!("{title}, first {ZOOM_SPAN_S:.0} s"),
                    format!("scenarios_{}_start.svg", i + 1),
                ),
            ]
        } else {
            vec![(t_end, title.to_string(), format!("scenarios_{}.svg", i + 1))]
        };
        for (span, heading, file) in spans {
            let (theta, mut delta): (Vec<Series>, Vec<Series>) = members
                .iter()
                .map(|r| series_of(&label_of(r), r, span))
                .unzip();
            delta.extend(limit_lines(p.elevators.delta_max.to_degrees(), span));
            let svg = pitch_and_elevator(&heading, &theta, &delta)?;
            doc.figure(file, svg, pitch_and_elevator_caption(&heading, &theta));
        }
    }
    Ok(())
}

/// Limit lines at ±δ_max on an elevator panel from t = 0 to `t_end`, deg: one neutral style
/// and one legend entry "±δ_max" in every figure.
pub fn limit_lines(limit_deg: f64, t_end: f64) -> [Series; 2] {
    [
        Series::limit("±δ_max", vec![(0.0, limit_deg), (t_end, limit_deg)]),
        Series::limit("±δ_max", vec![(0.0, -limit_deg), (t_end, -limit_deg)]),
    ]
}

fn label_of(r: &ScenarioRun) -> String {
    if r.header.kind == RunKind::Held {
        r.header.name.clone()
    } else {
        format!("{} ({})", r.header.name, r.header.kind)
    }
}
