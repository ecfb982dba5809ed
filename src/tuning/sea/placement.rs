//! `place --sea`: the pitch RMS each placement would see in the sea states with the file's
//! gains (the linearised sea loops of [`super::sea_loops`], spectral).

use rayon::prelude::*;
use serde::Serialize;

use super::{blocks, cases, sea_loops, spectral};
use crate::model::{Design, SeaTuningSpec, TuningSpec};
use crate::problem::Problem;
use crate::seakeeping::SpectralRms;
use crate::tuning::TuneError;

/// One placement's spectral pitch RMS in one sea state with the file's gains: the worst over
/// the tuning conditions and actuators (`place --sea`).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct PlacementSea {
    /// "max_margin" or a `[[point]]`'s name.
    pub design: String,
    pub r_cx_m: f64,
    pub x_g_m: f64,
    pub sea_state: String,
    /// Worst spectral pitch RMS, deg, and the scenario it is in (`None` on a failure).
    pub spectral_pitch_rms_deg: Option<f64>,
    pub worst_scenario: Option<String>,
    /// The elevator's RMS angle and rate in that scenario, deg and deg/s.
    pub spectral_elevator_rms_deg: Option<f64>,
    pub spectral_elevator_rate_rms_degps: Option<f64>,
    /// `None` when every loop linearises; else why one does not (no steady tow, say).
    pub failure: Option<String>,
}

/// The pitch RMS each placement (the max-margin point, then every `[[point]]`) would see in
/// each sea state of the tuning sea set, with the problem's own controller: the linearised
/// loops of [`sea_loops`] over the tuning conditions and actuators, worst case per sea state.
pub fn placement_sea(p: &Problem, max_margin: Design) -> Result<Vec<PlacementSea>, TuneError> {
    let spec = p.tuning.clone().ok_or(TuneError::NoSpec)?;
    let sea = spec.sea.clone().ok_or(TuneError::NoSeaSet)?;
    let mut designs = vec![("max_margin".to_string(), max_margin)];
    designs.extend(
        p.points
            .iter()
            .map(|pt| (pt.name.clone(), p.design_at(pt.r_cx, pt.x_g))),
    );
    let mut out = Vec::new();
    for (name, design) in designs {
        out.extend(design_sea(p, &spec, &sea, &name, design)?);
    }
    Ok(out)
}

/// One placement's rows of [`placement_sea`] (named `name`): the tuning conditions and
/// actuators of `spec` at `design`, worst case per sea state of `sea`, with the problem's own
/// controller. A loop that does not linearise (no steady tow, say) is a row's `failure`.
/// Shared by `place --sea` and the design map's pitch-RMS metric.
pub fn design_sea(
    p: &Problem,
    spec: &TuningSpec,
    sea: &SeaTuningSpec,
    name: &str,
    design: Design,
) -> Result<Vec<PlacementSea>, TuneError> {
    let mut spec = spec.clone();
    spec.include_max_margin = true;
    spec.points = Vec::new();
    let rows: Vec<PlacementSea> = match sea_loops(p, &spec, sea, Some(design)) {
        Ok(loops) => {
            let blocks = blocks(&loops, &p.controller);
            let rms = spectral(&loops, &blocks);
            let stable: Vec<bool> = loops
                .par_iter()
                .zip(&blocks)
                .map(|(l, b)| l.linear.max_real_part(b).is_ok_and(|r| r < 0.0))
                .collect();
            // Per sea state: the worst (RMS, scenario), or why there is none.
            type Worst = Option<Result<(SpectralRms, String), String>>;
            let mut worst: Vec<Worst> = vec![None; sea.sea_states.len()];
            for (&(i, j), r) in cases(&loops).iter().zip(&rms) {
                let scenario = loops[i].scenario(j).replacen("max_margin", name, 1);
                let bad = if !stable[i] {
                    Some(format!(
                        "unstable: the linearised loop {scenario} with the file's gains"
                    ))
                } else if !r.pitch.is_finite() {
                    Some(format!("non-finite response in {scenario}"))
                } else {
                    None
                };
                // A failure sticks; otherwise the larger pitch RMS wins.
                let keep = match (&worst[j], &bad) {
                    (Some(Err(_)), _) => true,
                    (Some(Ok(w)), None) => w.0.pitch >= r.pitch,
                    _ => false,
                };
                if !keep {
                    worst[j] = Some(match bad {
                        Some(why) => Err(why),
                        None => Ok((*r, scenario)),
                    });
                }
            }
            sea.sea_states
                .iter()
                .zip(worst)
                .map(|(s, w)| {
                    let row = blank(name, &design, s);
                    match w.unwrap_or_else(|| Err("no sea loop".into())) {
                        Ok((r, scenario)) => PlacementSea {
                            spectral_pitch_rms_deg: Some(r.pitch.to_degrees()),
                            worst_scenario: Some(scenario),
                            spectral_elevator_rms_deg: Some(r.elevator.to_degrees()),
                            spectral_elevator_rate_rms_degps: Some(r.elevator_rate.to_degrees()),
                            ..row
                        },
                        Err(why) => PlacementSea {
                            failure: Some(why),
                            ..row
                        },
                    }
                })
                .collect()
        }
        Err(TuneError::Sea { source, .. }) => sea
            .sea_states
            .iter()
            .map(|s| PlacementSea {
                failure: Some(source.to_string()),
                ..blank(name, &design, s)
            })
            .collect(),
        Err(e) => return Err(e),
    };
    Ok(rows)
}

/// The row of `design` (named `name`) in sea state `sea_state` with no values yet.
fn blank(name: &str, design: &Design, sea_state: &str) -> PlacementSea {
    PlacementSea {
        design: name.to_string(),
        r_cx_m: design.r_cx,
        x_g_m: design.x_g,
        sea_state: sea_state.to_string(),
        spectral_pitch_rms_deg: None,
        worst_scenario: None,
        spectral_elevator_rms_deg: None,
        spectral_elevator_rate_rms_degps: None,
        failure: None,
    }
}

impl PlacementSea {
    /// The failure in a few words for a table cell: the message's head (before its first
    /// colon) and the speed it names ("no trim at 1.2 m/s"); `None` when there is no failure.
    pub fn short_failure(&self) -> Option<String> {
        let text = self.failure.as_deref()?;
        let Some((head, rest)) = text.split_once(':') else {
            return Some(text.chars().take(40).collect());
        };
        let speed = rest.split_once(" at ").and_then(|(_, after)| {
            let (v, unit) = after.trim_start().split_once(' ')?;
            unit.starts_with("m/s").then(|| format!(" at {v} m/s"))
        });
        Some(format!("{}{}", head.trim(), speed.unwrap_or_default()))
    }
}
