//! The report's sea-state section (MODEL.md section 10), when the problem has cable runs: their
//! table, pitch RMS against H_s, the pitch and depth of the roughest run against time, and the
//! cable's shape in it.

use super::ReportError;
use super::document::Document;
use super::fmt::f;
use super::tables::{self, motion_text};
use crate::analysis::{
    MotionSummary, SeaRun, SeaRunOptions, SeaRunSummary, cable_scenarios, run_cable_scenarios_each,
};
use crate::figures::{cable_snapshots, pitch_rms_against_height, sea_time_series};
use crate::model::ScenarioSpec;
use crate::problem::Problem;
use crate::seakeeping::SLACK_FOR_GOOD_S;

/// Interval of the samples the section keeps and draws, s.
const SAMPLE_S: f64 = 0.1;
/// Interval of the node snapshots it keeps, s.
const SNAPSHOT_S: f64 = 1.0;
/// Length of the time-series window after the warm-up, s.
const WINDOW_S: f64 = 120.0;

/// The section (nothing without cable runs) and the runs' summaries for `summary.json`.
pub fn sea_section(doc: &mut Document, p: &Problem) -> Result<Vec<SeaRunSummary>, ReportError> {
    let specs = cable_scenarios(p);
    if specs.is_empty() {
        return Ok(Vec::new());
    }
    let every = |s: &ScenarioSpec, x: f64| ((x / s.dt).round() as usize).max(1);
    let each: Vec<(&ScenarioSpec, SeaRunOptions)> = specs
        .iter()
        .map(|s| {
            let opts = SeaRunOptions {
                stride: every(s, SAMPLE_S),
                snapshot_stride: every(s, SNAPSHOT_S),
            };
            (*s, opts)
        })
        .collect();
    let runs: Vec<SeaRun> = run_cable_scenarios_each(p, &each)
        .into_iter()
        .zip(&specs)
        .map(|(r, s)| {
            r.map_err(|source| ReportError::Sea {
                scenario: s.name.clone(),
                source,
            })
        })
        .collect::<Result<_, _>>()?;
    let summaries: Vec<SeaRunSummary> = runs.iter().map(SeaRunSummary::of).collect();

    doc.heading(1, "Sea state: the towfish on the dynamic cable");
    let r0 = &summaries[0];
    doc.para(format!(
        "Beyond the paper: the towfish in free mode on a lumped-mass cable (MODEL.md §10) whose upper end the ship's tow \
         point drives forward at U and heaves with ζ(t), a regular heave or a JONSWAP sea state's realisation seen at \
         the encounter frequencies. Each run starts from the towfish's own steady tow on the lumped cable's steady shape (MODEL.md §9's equations in discrete form); the \
         waves ramp in over half the warm-up (at most 30 s), and the statistics leave the warm-up out. Classical RK4 \
         with {} sub-steps of {} ms per {} s sample (set by the cable's fastest axial mode). H_m0 is the realised \
         record's 4√(Σ a²/2); tensions are min–max over the analysed time.",
        r0.integration.substeps_per_dt,
        f(r0.integration.substep_s * 1e3, 2),
        r0.integration.dt_s,
    ));
    doc.table(tables::sea_table(&summaries, true));
    doc.para(conclusion(&summaries));

    let groups = height_groups(&specs, &summaries);
    if !groups.is_empty() {
        doc.figure(
            "sea_pitch_rms.svg",
            pitch_rms_against_height(&groups)?,
            "Pitch RMS of θ − θ_d after the warm-up against the sea state's significant wave height H_s, one line per \
             design, cable and speed (dots: the runs). The towfish follows the cable's pull at its towing point, so the \
             pitch grows with the heave the cable carries down to it."
                .to_string(),
        );
    }

    let (i, roughest) = runs
        .iter()
        .enumerate()
        .max_by(|a, b| height(&a.1.motion).total_cmp(&height(&b.1.motion)))
        .expect("at least one run");
    let s = &summaries[i];
    let theta_d = specs[i].condition.pitch_target;
    let stop = s.stopped_s.unwrap_or(f64::INFINITY);
    let (t0, t1) = (s.warmup_s, (s.warmup_s + WINDOW_S).min(stop));
    let window: Vec<_> = roughest
        .samples
        .iter()
        .filter(|x| x.towfish.t >= t0 - 1e-9 && x.towfish.t <= t1 + 1e-9)
        .collect();
    let label = format!("{} ({})", s.header.name, motion_text(&s.motion));
    doc.figure(
        "sea_time_series.svg",
        sea_time_series(
            &format!("{}: pitch and depth after the warm-up", s.header.name),
            &label,
            window
                .iter()
                .map(|x| (x.towfish.t, (x.towfish.theta - theta_d).to_degrees()))
                .collect(),
            window.iter().map(|x| (x.towfish.t, x.depth - s.depth_mean_m)).collect(),
            window.iter().map(|x| (x.towfish.t, x.heave)).collect(),
        )?,
        format!(
            "{label}: θ − θ_d (top) and the towfish's depth about its mean of {} m with the ship's tow-point heave ζ \
             (bottom) from {} s to {} s, every {SAMPLE_S} s. The towfish's depth follows the heave smoothed and \
             delayed by the cable; its pitch RMS over the whole analysed record is {}°.",
            f(s.depth_mean_m, 2),
            f(t0, 0),
            f(t1, 0),
            f(s.pitch_rms_deg, 3),
        ),
    );

    let (shapes, caption) = snapshots(roughest, s);
    doc.figure(
        "sea_cable_snapshots.svg",
        cable_snapshots(&format!("{}: the cable's shape", s.header.name), &shapes)?,
        caption,
    );
    Ok(summaries)
}

/// Labelled lines of (x, y) points, as the figures take them.
type Line = (String, Vec<(f64, f64)>);
type Lines = Vec<Line>;

/// What groups runs on one line of pitch RMS against H_s: r_cx, x_g (m), cable length (m),
/// segments, speed (m/s).
type GroupKey = (f64, f64, f64, usize, f64);

/// A run's H_s (m), or −∞ for calm water and a regular heave.
fn height(m: &MotionSummary) -> f64 {
    match m {
        MotionSummary::SeaState {
            significant_height_m,
            ..
        } => *significant_height_m,
        _ => f64::NEG_INFINITY,
    }
}

/// The sea-state runs grouped by design, cable and speed: (label, (H_s, pitch RMS) in
/// ascending H_s), groups in the order of their first run.
fn height_groups(
    specs: &[&ScenarioSpec],
    runs: &[SeaRunSummary],
) -> Vec<(String, Vec<(f64, f64)>)> {
    let mut groups: Vec<(GroupKey, Line)> = Vec::new();
    for (s, r) in specs.iter().zip(runs) {
        let hs = height(&r.motion);
        if !hs.is_finite() {
            continue;
        }
        let key = (
            s.design.r_cx,
            s.design.x_g,
            r.cable_length_m,
            r.segments,
            r.speed_mps,
        );
        let point = (hs, r.pitch_rms_deg);
        match groups.iter_mut().find(|g| g.0 == key) {
            Some(g) => g.1.1.push(point),
            None => groups.push((
                key,
                (
                    format!(
                        "r_cx = {} m, x_g = {} m, {} m of cable ({} segments), {} m/s",
                        key.0,
                        key.1,
                        f(key.2, 0),
                        key.3,
                        f(key.4, 2)
                    ),
                    vec![point],
                ),
            )),
        }
    }
    groups
        .into_iter()
        .map(|(_, (label, mut points))| {
            points.sort_by(|a, b| a.0.total_cmp(&b.0));
            (label, points)
        })
        .collect()
}

/// The cable of run `r` at its start (the steady shape) and at the snapshots after the
/// warm-up where the ship-end tension is highest and lowest, as (forward of the ship's mean
/// tow point, height relative to it) from the towfish up; and the figure's caption.
fn snapshots(r: &SeaRun, s: &SeaRunSummary) -> (Lines, String) {
    let tension_at = |t: f64| {
        r.samples
            .iter()
            .find(|x| x.towfish.t == t)
            .map(|x| x.ship_tension)
    };
    let after: Vec<(f64, f64, usize)> = r
        .snapshots
        .iter()
        .enumerate()
        .filter(|(_, (t, _))| *t >= s.warmup_s)
        .filter_map(|(i, (t, _))| tension_at(*t).map(|x| (*t, x, i)))
        .collect();
    let max = after.iter().max_by(|a, b| a.1.total_cmp(&b.1));
    let min = after.iter().min_by(|a, b| a.1.total_cmp(&b.1));
    let shape =
        |i: usize| -> Vec<(f64, f64)> { r.snapshots[i].1.iter().map(|p| (p[0], -p[1])).collect() };
    let mut out = Vec::new();
    if !r.snapshots.is_empty() {
        out.push((
            format!("t = {} s (steady start)", f(r.snapshots[0].0, 0)),
            shape(0),
        ));
    }
    for (which, pick) in [("highest", max), ("lowest", min)] {
        if let Some(&(t, tension, i)) = pick {
            out.push((
                format!(
                    "t = {} s, ship-end tension {} N ({which})",
                    f(t, 0),
                    f(tension, 0)
                ),
                shape(i),
            ));
        }
    }
    let caption = format!(
        "{} ({}): the cable from the towfish (dots) to the ship's tow point at the start, on the lumped cable's steady shape, \
         and at the instants after the warm-up (of those every {SNAPSHOT_S} s) with the highest and the lowest tension \
         at the ship. Positions are relative to the ship's mean tow point (its heave moves the upper end); the axes are \
         not to the same scale. Over 300 m of cable a few metres of heave barely move the shape: the cable passes the \
         heave down as a change of tension more than of geometry.",
        s.header.name,
        motion_text(&s.motion)
    );
    (out, caption)
}

/// What the table says: the largest pitch RMS, saturation, slack.
fn conclusion(runs: &[SeaRunSummary]) -> String {
    let worst = runs
        .iter()
        .max_by(|a, b| a.pitch_rms_deg.total_cmp(&b.pitch_rms_deg))
        .expect("at least one run");
    let mut text = format!(
        "**Conclusion.** The largest pitch RMS is {}'s, {}° (max |θ − θ_d| {}°, {}).",
        worst.header.name,
        f(worst.pitch_rms_deg, 2),
        f(worst.pitch_max_deviation_deg, 2),
        motion_text(&worst.motion)
    );
    let saturated: Vec<String> = runs
        .iter()
        .filter(|r| r.saturated_time_s > 0.0)
        .map(|r| format!("{} for {} s", r.header.name, f(r.saturated_time_s, 1)))
        .collect();
    text.push_str(&if saturated.is_empty() {
        " The elevator command never reached ±δ_max.".to_string()
    } else {
        format!(
            " The elevator command reached ±δ_max in {}.",
            saturated.join(", ")
        )
    });
    let slack: Vec<String> = runs
        .iter()
        .filter(|r| r.slack_time_s > 0.0 || r.stopped_s.is_some())
        .map(|r| match r.stopped_s {
            Some(t) => format!(
                "{} (slack for {SLACK_FOR_GOOD_S} s on end: the run stopped at {} s)",
                r.header.name,
                f(t, 1)
            ),
            None => format!("{} for {} s", r.header.name, f(r.slack_time_s, 1)),
        })
        .collect();
    text.push_str(&if slack.is_empty() {
        " No segment of the cable went slack.".to_string()
    } else {
        format!(" The cable had a slack segment in {}.", slack.join(", "))
    });
    text
}

/// A line per cable run that stopped because its cable went slack for good.
pub fn unmet(runs: &[SeaRunSummary]) -> Vec<String> {
    runs.iter()
        .filter_map(|r| {
            r.stopped_s.map(|t| {
                format!(
                    "sea: {}: the cable went slack for good; the run stopped at {} s",
                    r.header.name,
                    f(t, 1)
                )
            })
        })
        .collect()
}
