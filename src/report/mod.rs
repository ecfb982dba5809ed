//! Design reports: one run of placement, the problem's scenarios and the tuning, written as
//! `report.html` (self-contained, inline SVG), `report.md` with the SVGs in `figures/`, and
//! `summary.json` (the key numbers, for regression checks), `design_map.csv` (the dynamic
//! map's points, when the problem is tuned) and `roll_response.csv` (the Roll section's runs). The directory is replaced
//! atomically: a failed run leaves the previous report as it was.

mod anchors;
pub mod columns;
pub mod design;
pub mod design_map;
mod document;
mod dynamics;
mod fmt;
pub mod foil;
mod inputs;
pub mod roll;
mod roll_section;
mod sea;
mod sea_tuning;
pub mod six_dof_tables;
mod statics;
pub mod tables;
mod tow;
mod tuning;

pub use document::{Block, Document, slug};

use std::path::Path;

use serde::Serialize;
use sha2::{Digest, Sha256};

use crate::analysis::{PlaceReport, RunOptions, ScenarioRun, place, run_scenarios};
use crate::dynamics::SimError;
use crate::figures::FigureError;
use crate::model::ScenarioSpec;
use crate::placement::PlacementError;
use crate::problem::Problem;
use crate::tuning::{
    PlacementSea, Progress, TuneError, TuneReport, placement_sea, tune, tune_with, tuning_scenarios,
};

/// Sample interval of the stored trajectories drawn in the report, s.
pub const SAMPLE_INTERVAL_S: f64 = 0.1;

/// Files a report directory holds; anything else in it means it is not ours to replace.
pub const REPORT_FILES: [&str; 6] = [
    "report.html",
    "report.md",
    "summary.json",
    "design_map.csv",
    "roll_response.csv",
    "figures",
];

#[derive(Debug, thiserror::Error)]
pub enum ReportError {
    #[error(transparent)]
    Placement(#[from] PlacementError),
    #[error("scenario {scenario}: {source}")]
    Simulation { scenario: String, source: SimError },
    #[error(transparent)]
    Tune(#[from] TuneError),
    #[error("figure: {0}")]
    Figure(#[from] FigureError),
    #[error("sea state: scenario {scenario}: {source}")]
    Sea {
        scenario: String,
        source: crate::seakeeping::CableRunError,
    },
    #[error("tow chart: {0}")]
    Tow(#[from] crate::analysis::TowError),
    #[error("dynamic map: {0}")]
    Map(#[from] crate::design_map::MapError),
    #[error(
        "{path} holds {entry}, which a report does not write: refusing to replace it (choose another --out)"
    )]
    ForeignDirectory { path: String, entry: String },
    #[error("{path} is not a directory: a report is a directory (choose another --out)")]
    NotADirectory { path: String },
    #[error("writing the report into {path}: {source}")]
    Io {
        path: String,
        source: std::io::Error,
    },
}

/// The key numbers of a report, as `summary.json`.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Summary {
    pub problem: String,
    pub problem_sha256: String,
    pub tool_version: String,
    pub place: PlaceReport,
    pub scenarios: Vec<ScenarioRun>,
    pub tuning: Option<TuneReport>,
    /// Why the tuning set was refused, when it was.
    pub tuning_refused: Option<String>,
    /// The problem's scenarios that use the file's controller, run again with the tuned gains.
    pub scenarios_tuned: Vec<ScenarioRun>,
    /// The tow table (MODEL.md §9), with a `[cable]` that has a length.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub tow: Option<crate::analysis::TowReport>,
    /// The cable runs (MODEL.md §10), when the problem has any.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub sea: Vec<crate::analysis::SeaRunSummary>,
    /// The spectral pitch RMS each placement would see with the file's gains in the tuning
    /// set's sea states (`place --sea`), when `[tuning]` has a sea set.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub placement_sea: Vec<PlacementSea>,
    /// The dynamic map with the tuned gains, without its points (`design_map.csv` has them),
    /// when the problem was tuned.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub design_map: Option<design_map::MapSummary>,
    /// The Roll section's numbers (MODEL.md section 11): K_φ, the roll mode and the heel of each
    /// case, the reserve's cost (its runs are `roll_response.csv`).
    pub roll: roll::RollReport,
}

impl Summary {
    /// The design meets its requirements: the placement keeps the required margin, the
    /// tuning (when asked for) ran and its gains settle every scenario, and every tow point is
    /// within the cable's breaking load, and no cable run stopped for a slack cable.
    pub fn meets_requirements(&self) -> bool {
        self.unmet_requirements().is_empty()
    }

    /// One line per requirement the design misses (empty when it meets them all): the
    /// placement's status, a refused tuning set or tuned gains that leave scenarios unsettled,
    /// and tow points over the cable's breaking load.
    pub fn unmet_requirements(&self) -> Vec<String> {
        use crate::placement::PlacementStatus;
        let mut out = Vec::new();
        let m = &self.place.max_margin;
        let required = self.place.required_margin_nm;
        match m.status {
            PlacementStatus::Feasible => {}
            PlacementStatus::BelowRequiredMargin => out.push(format!(
                "placement: BELOW REQUIRED MARGIN: the best placement keeps {:.1} N·m, {} N·m required (binding: {})",
                m.worst_margin_nm,
                required,
                m.binding.join(", ")
            )),
            PlacementStatus::Infeasible => out.push(format!(
                "placement: INFEASIBLE: no placement in the box holds {}",
                if m.unmeetable.is_empty() {
                    format!("every condition at once (binding: {})", m.binding.join(", "))
                } else {
                    format!("{} anywhere", m.unmeetable.join(", "))
                }
            )),
        }
        if let Some(reason) = &self.tuning_refused {
            out.push(format!("tuning: refused: {reason}"));
        }
        if let Some(t) = &self.tuning
            && t.tuned.worst_settling_time_s.is_none()
        {
            out.push(format!(
                "tuning: the tuned gains settle {} of {} tuning scenarios",
                t.tuned.settled,
                t.tuned.scenarios.len()
            ));
        }
        if let Some(tow) = &self.tow {
            for pt in tow
                .points
                .iter()
                .filter(|p| p.status != crate::analysis::TowStatus::Ok)
            {
                let who = if pt.conditions.is_empty() {
                    format!("{:.3} m/s", pt.speed_mps)
                } else {
                    pt.conditions.join(", ")
                };
                let why = match (pt.status, tow.cable.breaking_load_n) {
                    (crate::analysis::TowStatus::Overloaded, Some(b)) => format!(
                        "overloaded: top tension {:.0} N over the breaking load {b} N",
                        pt.top_tension_n
                    ),
                    (s, _) => s.as_str().replace('_', " "),
                };
                out.push(format!(
                    "tow: {who} at {:.1} m of cable: {why}",
                    pt.length_m
                ));
            }
        }
        out.extend(sea::unmet(&self.sea));
        out
    }
}

/// A generated report, not yet written.
pub struct Report {
    pub document: Document,
    pub summary: Summary,
    /// The dynamic map (written as `design_map.csv`), when the problem was tuned.
    pub design_map: Option<crate::design_map::DesignMap>,
}

/// What a report is generated with besides the problem.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct ReportOptions {
    /// Overrides the tuning seed.
    pub seed: Option<u64>,
    /// Points per axis of the dynamic map.
    pub map_grid: usize,
}

impl Default for ReportOptions {
    fn default() -> Self {
        Self {
            seed: None,
            map_grid: crate::design_map::DEFAULT_GRID,
        }
    }
}

/// SHA-256 of the problem file's text, hex.
pub fn sha256_hex(text: &str) -> String {
    Sha256::digest(text.as_bytes())
        .iter()
        .map(|b| format!("{b:02x}"))
        .collect()
}

/// Run every analysis of `p` (whose file text is `source`) and lay out the report, with the
/// default dynamic-map grid.
pub fn generate(
    p: &Problem,
    source: &str,
    seed: Option<u64>,
    progress: &dyn Progress,
) -> Result<Report, ReportError> {
    let opts = ReportOptions {
        seed,
        ..ReportOptions::default()
    };
    generate_with(p, source, &opts, progress)
}

/// [`generate`] with options (the tuning seed, the dynamic map's grid size).
pub fn generate_with(
    p: &Problem,
    source: &str,
    options: &ReportOptions,
    progress: &dyn Progress,
) -> Result<Report, ReportError> {
    let seed = options.seed;
    let sha = sha256_hex(source);
    let placed = place(p, None)?;
    let opts = RunOptions {
        band: p.simulation.band,
        sample_interval: Some(SAMPLE_INTERVAL_S),
        integrator: Default::default(),
    };
    // The constant-tow-force scenarios; the cable runs are the sea-state section's, the 6-DOF
    // runs (MODEL.md §11) are not in the report yet.
    let scenarios: Vec<ScenarioSpec> = p
        .scenarios
        .iter()
        .filter(|s| s.is_pitch_plane())
        .cloned()
        .collect();
    let runs: Vec<ScenarioRun> = run_scenarios(p, &scenarios, &opts)
        .into_iter()
        .zip(&scenarios)
        .map(|(r, s)| {
            r.map_err(|source| ReportError::Simulation {
                scenario: s.name.clone(),
                source,
            })
        })
        .collect::<Result<_, _>>()?;
    // A tuning set that no gains can settle (a design cannot hold a disturbance or its trim) is
    // reported as such; the rest of the report is still written.
    let (tuned, tuning_refused) = match &p.tuning {
        Some(spec) => {
            let mm = Some(placed.max_margin.design);
            // With a sea set the report also compares the gains in the sea states.
            let tuned = if spec.sea.is_some() {
                tune_with(p, mm, seed, spec.objective, true, progress)
            } else {
                tune(p, mm, seed, progress)
            };
            match tuned {
                Ok(report) => (Some((report, tuning_scenarios(p, spec, mm)?)), None),
                Err(e @ TuneError::StaticallyInfeasible { .. }) => (None, Some(e.to_string())),
                Err(e) => return Err(e.into()),
            }
        }
        None => (None, None),
    };
    let placements_sea: Vec<PlacementSea> = match &p.tuning {
        Some(spec) if spec.sea.is_some() => placement_sea(p, placed.max_margin.design)?,
        _ => Vec::new(),
    };
    // The problem's own scenarios (those that use the file's controller) again with the tuned
    // gains: what tuning buys in the paper's cases.
    let retuned: Vec<(ScenarioRun, ScenarioRun)> = match &tuned {
        Some((t, _)) => {
            let mine: Vec<(usize, ScenarioSpec)> = scenarios
                .iter()
                .enumerate()
                .filter(|(_, s)| s.controller == p.controller)
                .map(|(i, s)| {
                    let mut s = s.clone();
                    s.controller = crate::tuning::controller_with(
                        &p.controller,
                        &[t.tuned.kp, t.tuned.kd, t.tuned.ki],
                    );
                    (i, s)
                })
                .collect();
            let specs: Vec<ScenarioSpec> = mine.iter().map(|(_, s)| s.clone()).collect();
            let table_only = RunOptions {
                sample_interval: None,
                ..opts
            };
            run_scenarios(p, &specs, &table_only)
                .into_iter()
                .zip(&mine)
                .map(|(r, (i, s))| {
                    let mut before = runs[*i].clone();
                    before.trajectory = None;
                    r.map(|after| (before, after))
                        .map_err(|source| ReportError::Simulation {
                            scenario: s.name.clone(),
                            source,
                        })
                })
                .collect::<Result<_, _>>()?
        }
        None => Vec::new(),
    };
    // The dynamic map with the tuned gains: drawn next to the region map.
    let map = design_map::report_map(
        p,
        tuned.as_ref().map(|(t, _)| t),
        tuning_refused.as_deref(),
        options.map_grid,
    )?;
    let mut doc = Document {
        title: format!("Towfish design report: {}", p.name),
        blocks: Vec::new(),
    };
    doc.para(format!(
        "Generated by towfish-opt {} from problem `{}`. Physics as specified in MODEL.md (Kim, Park, Kim & Choi, JOET 2020, made \
         precise); every number below is recomputed from the problem file.",
        env!("CARGO_PKG_VERSION"),
        p.name
    ));
    inputs::inputs_section(&mut doc, p, &sha);
    statics::limits_section(&mut doc, &placed);
    statics::case_section(&mut doc, p, &placed);
    statics::region_section(&mut doc, p, &placed)?;
    design_map::design_map_section(&mut doc, p, &map)?;
    statics::placement_section(&mut doc, p, &placed);
    foil::foil_section(&mut doc, p, &placed)?;
    dynamics::scenarios_section(&mut doc, p, &runs)?;
    if let Some((t, scenarios)) = &tuned {
        tuning::tuning_section(&mut doc, p, t, scenarios)?;
        tuning::retuned_section(&mut doc, &retuned);
        if let Some(sea) = &t.sea {
            sea_tuning::sea_tuning_section(&mut doc, p, sea, t.evaluations);
        }
    } else if let Some(reason) = &tuning_refused {
        doc.heading(1, "PID gains tuned for settling time");
        doc.para(format!("**Not tuned.** {reason}."));
    }
    let map = map.ok();
    sea_tuning::placement_sea_section(&mut doc, &placements_sea);
    // The roll gains of case (b): tuned after the pitch gains (with them held) whenever the
    // elevators have roll authority and the pitch gains were tuned; else the file's, if any.
    let roll_tune = match &tuned {
        Some((t, _)) if p.lateral.elevator_offset > 0.0 => {
            let pitch = crate::tuning::controller_with(
                &p.controller,
                &[t.tuned.kp, t.tuned.kd, t.tuned.ki],
            );
            Some(crate::tuning::tune_roll_with(
                p,
                Some(placed.max_margin.design),
                &pitch,
                t.seed,
                progress,
            )?)
        }
        _ => None,
    };
    let (roll_gains, roll_source) = match &roll_tune {
        Some(r) if r.feasible => (Some(r.tuned.controller()), "tuned roll gains".to_string()),
        Some(r) => (
            Some(r.tuned.controller()),
            format!(
                "the roll tune's least-violating gains (no gains of the box meet every constraint: {})",
                r.violations.first().map_or("", String::as_str)
            ),
        ),
        None => (
            (!p.lateral.roll.is_off()).then_some(p.lateral.roll),
            "file's roll gains".to_string(),
        ),
    };
    let roll = roll::roll_report(p, placed.max_margin.design, roll_gains, &roll_source)?;
    roll::roll_section(&mut doc, &roll)?;
    let tow = tow::tow_section(&mut doc, p)?;
    let sea = sea::sea_section(&mut doc, p)?;
    let summary = Summary {
        problem: p.name.clone(),
        problem_sha256: sha,
        tool_version: env!("CARGO_PKG_VERSION").into(),
        place: placed,
        scenarios: runs,
        tuning: tuned.map(|(t, _)| t),
        tuning_refused,
        scenarios_tuned: retuned.into_iter().map(|(_, a)| a).collect(),
        tow,
        sea,
        placement_sea: placements_sea,
        design_map: map.as_ref().map(design_map::MapSummary::of),
        roll,
    };
    Ok(Report {
        document: doc,
        summary,
        design_map: map,
    })
}

/// Whether `dir` may be replaced by a report: absent, or a directory holding nothing but what a
/// report writes. Checked before any work and again by [`write`].
pub fn check_destination(dir: &Path) -> Result<(), ReportError> {
    let io = |source: std::io::Error| ReportError::Io {
        path: dir.display().to_string(),
        source,
    };
    if dir.exists() {
        if !dir.is_dir() {
            return Err(ReportError::NotADirectory {
                path: dir.display().to_string(),
            });
        }
        for entry in std::fs::read_dir(dir).map_err(io)? {
            let name = entry
                .map_err(io)?
                .file_name()
                .to_string_lossy()
                .into_owned();
            if !REPORT_FILES.contains(&name.as_str()) {
                return Err(ReportError::ForeignDirectory {
                    path: dir.display().to_string(),
                    entry: name,
                });
            }
        }
    }
    Ok(())
}

/// Write the report into `dir`, replacing a previous report there atomically. Refuses a
/// directory that holds anything a report does not write.
pub fn write(report: &Report, dir: &Path) -> Result<(), ReportError> {
    check_destination(dir)?;
    crate::atomic::replace_dir(dir, |tmp| -> std::io::Result<()> {
        std::fs::write(tmp.join("report.md"), report.document.to_markdown())?;
        std::fs::write(tmp.join("report.html"), report.document.to_html())?;
        let json = serde_json::to_string_pretty(&report.summary).expect("summary serialises");
        std::fs::write(tmp.join("summary.json"), json + "\n")?;
        if let Some(m) = &report.design_map {
            std::fs::write(tmp.join("design_map.csv"), crate::design_map::map_csv(m))?;
        }
        if let Some(csv) = roll::roll_csv(&report.summary.roll) {
            std::fs::write(tmp.join("roll_response.csv"), csv)?;
        }
        let figs = tmp.join("figures");
        std::fs::create_dir(&figs)?;
        for (name, svg) in report.document.figures() {
            std::fs::write(figs.join(name), svg)?;
        }
        Ok(())
    })
    .map_err(|source| ReportError::Io {
        path: dir.display().to_string(),
        source,
    })
}
