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
pub use crate::design::roll;
pub mod roll_section;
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

use crate::analysis::{PlaceReport, ScenarioRun};
use crate::design::{DesignOptions, Designed, Exhibits, design, exhibits};
use crate::dynamics::SimError;
use crate::figures::FigureError;
use crate::placement::PlacementError;
use crate::problem::Problem;
use crate::tuning::{PlacementSea, Progress, TuneError, TuneReport};

pub use crate::design::exhibits::SAMPLE_INTERVAL_S;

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
    #[error(transparent)]
    Design(#[from] crate::design::DesignError),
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
    /// `towfish-opt design`'s record: the recommended configuration and its verdicts.
    pub design: crate::design::DesignRecord,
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
    /// The design meets its requirements (every verdict of the record passes) and nothing of
    /// [`Summary::unmet_requirements`] is left.
    pub fn meets_requirements(&self) -> bool {
        self.design.meets_requirements && self.unmet_requirements().is_empty()
    }

    /// One line per requirement the design misses (empty when it meets them all): the design
    /// record's failed verdicts, a refused tuning set, tow points over the cable's breaking
    /// load and the file's cable runs that stopped for a slack cable.
    pub fn unmet_requirements(&self) -> Vec<String> {
        let mut out: Vec<String> = self
            .design
            .failures()
            .map(|v| {
                format!(
                    "{}: {} against {} {} (decided by {})",
                    v.quantity,
                    design::value_text(v),
                    v.sense.symbol(),
                    design::number(v.limit, &v.unit),
                    v.decided_by
                )
            })
            .collect();
        if let Some(reason) = &self.tuning_refused {
            out.push(format!("tuning: refused: {reason}"));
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

pub use crate::design::record::sha256_hex;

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

/// [`generate`] with options (the tuning seed, the dynamic map's grid size): `towfish-opt
/// design` on `p`, then its exhibits, then the layout of both ([`render`]).
pub fn generate_with(
    p: &Problem,
    source: &str,
    options: &ReportOptions,
    progress: &dyn Progress,
) -> Result<Report, ReportError> {
    let opts = DesignOptions {
        seed: options.seed,
        map_grid: options.map_grid,
    };
    let d = design(p, source, &opts, progress)?;
    let ex = exhibits(p, &d, options.map_grid)?;
    render(p, &d, ex)
}

/// The report of design record `record` (`design --json`, `summary.json`'s `design`) of
/// problem `p` (file text `source`): the record's answer as it is, its exhibits recomputed for
/// its configuration ([`crate::design::replay`]); the same report as [`generate_with`] gave
/// when it made the record.
pub fn generate_from(
    p: &Problem,
    source: &str,
    record: &crate::design::DesignRecord,
    map_grid: usize,
    progress: &dyn Progress,
) -> Result<Report, ReportError> {
    let d = crate::design::replay(p, source, record, progress)?;
    let ex = exhibits(p, &d, map_grid)?;
    render(p, &d, ex)
}

/// Lay out design `d` of the file's problem `p` and its exhibits `ex`: the recommended design
/// first, a table of contents, then every analysis, each saying what configuration it shows.
/// Computes nothing but the tow and sea sections' own runs of the file's cable.
pub fn render(p: &Problem, d: &Designed, ex: Exhibits) -> Result<Report, ReportError> {
    let rec = &d.record;
    let sized = &ex.sized;
    let placed = ex.file_place.clone();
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
    doc.boxed(|b| design::design_box(b, rec));
    doc.contents();
    let c = &rec.configuration;
    let chosen = design::chosen_word(rec);
    let gains = format!(
        "({}, {}, {})",
        fmt::f(c.gains.kp, 4),
        fmt::f(c.gains.kd, 4),
        fmt::f(c.gains.ki, 4)
    );
    let file_area = format!(
        "the file's elevators ({} m² each{})",
        fmt::f(c.file_elevator_area_m2, 4),
        if c.elevator_area_m2 == c.file_elevator_area_m2 {
            String::new()
        } else {
            format!(
                "; the design resizes them to {} m²",
                fmt::f(c.elevator_area_m2, 4)
            )
        }
    );
    let area = if c.elevator_area_m2 == c.file_elevator_area_m2 {
        file_area.clone()
    } else {
        format!(
            "the elevators as the design sized them ({} m² each; the file's are {} m²)",
            fmt::f(c.elevator_area_m2, 4),
            fmt::f(c.file_elevator_area_m2, 4)
        )
    };
    let tuned = ex.tuned_gains.map_or(String::new(), |g| {
        format!(
            "the tune's gains ({}, {}, {})",
            fmt::f(g[0], 4),
            fmt::f(g[1], 4),
            fmt::f(g[2], 4)
        )
    });
    let tuned_words = match ex.tuned_gains {
        Some(g) if g == c.gains.array() => format!("{tuned} (the {chosen} gains)"),
        Some(_) => format!(
            "{tuned}, not the {chosen} gains {gains} ({}): the design above says why",
            c.gains_source.words()
        ),
        None => String::new(),
    };
    let statics_shows = |what: &str| format!("{what} with {file_area}; statics, no gains.");
    let mut at = doc.blocks.len();
    inputs::inputs_section(&mut doc, p, &rec.problem_sha256);
    shows(&mut doc, &mut at, "the problem file as given.".into());
    statics::limits_section(&mut doc, &placed);
    shows(&mut doc, &mut at, statics_shows("every envelope condition"));
    statics::case_section(&mut doc, p, &placed);
    shows(&mut doc, &mut at, statics_shows("the file's `[[point]]`s"));
    statics::region_section(&mut doc, p, &placed)?;
    shows(
        &mut doc,
        &mut at,
        statics_shows("every placement of the box"),
    );
    design_map::design_map_section(&mut doc, sized, &ex.map)?;
    shows(
        &mut doc,
        &mut at,
        format!(
            "{tuned_words} at every placement of the box, over the tuning set's conditions × disturbances × actuators, with {area}."
        ),
    );
    statics::placement_section(&mut doc, p, &placed);
    shows(
        &mut doc,
        &mut at,
        format!(
            "the max-margin placement of {file_area}; the {chosen} placement is r_cx {} mm, x_g {} mm.",
            fmt::f(c.point_x_m * 1e3, 1),
            fmt::f(c.cg_x_m * 1e3, 1)
        ),
    );
    foil::foil_section(&mut doc, p, &placed)?;
    shows(
        &mut doc,
        &mut at,
        format!("the elevator section of {file_area}."),
    );
    dynamics::scenarios_section(&mut doc, sized, &ex.scenarios)?;
    shows(
        &mut doc,
        &mut at,
        format!(
            "the file's own `[[scenario]]`s as written (each its own placement, the file's gains and actuator unless it sets its own, the disturbance it names) with {area}: the paper's cases, not the {chosen} design."
        ),
    );
    if let Some((t, scenarios)) = &ex.tuning {
        tuning::tuning_section(&mut doc, sized, t, scenarios)?;
        shows(
            &mut doc,
            &mut at,
            format!(
                "the file's gains and {tuned_words}, over the tuning set (its designs × conditions × disturbance steps × actuators) with {area}."
            ),
        );
        tuning::retuned_section(&mut doc, &ex.retuned);
        shows(
            &mut doc,
            &mut at,
            format!("the file's own scenarios again with {tuned_words}."),
        );
        if let Some(sea) = &t.sea {
            sea_tuning::sea_tuning_section(&mut doc, sized, sea, t.evaluations);
            shows(
                &mut doc,
                &mut at,
                format!(
                    "the file's gains, the settling tune's and the sea tune's over the tuning set's designs in its sea states, each with every tuning actuator and one seed per sea state; the {chosen} gains are {gains} ({}).",
                    c.gains_source.words()
                ),
            );
        }
    } else if let Some(reason) = &d.tuning_refused {
        doc.heading(1, "PID gains tuned for settling time");
        doc.para(format!("**Not tuned.** {reason}."));
    }
    at = doc.blocks.len();
    sea_tuning::placement_sea_section(&mut doc, &ex.placement_sea);
    shows(
        &mut doc,
        &mut at,
        "every placement's spectral pitch RMS with the file's gains (linearised loop).".into(),
    );
    roll_section::roll_section(&mut doc, &ex.roll)?;
    at = doc.blocks.len();
    let tow = tow::tow_section(&mut doc, p)?;
    shows(
        &mut doc,
        &mut at,
        "the file's cable at every envelope speed and tow force (the tow depends on them, not on placement or gains).".into(),
    );
    let sea = sea::sea_section(&mut doc, sized)?;
    shows(
        &mut doc,
        &mut at,
        format!(
            "the file's cable scenarios as written (their own placement and gains, the file's actuator): not the {chosen} design, which the verdict table judges in the sea states."
        ),
    );
    let map = ex.map.ok();
    let summary = Summary {
        design: rec.clone(),
        problem: p.name.clone(),
        problem_sha256: rec.problem_sha256.clone(),
        tool_version: env!("CARGO_PKG_VERSION").into(),
        place: placed,
        scenarios: ex.scenarios,
        tuning: ex.tuning.map(|(t, _)| t),
        tuning_refused: d.tuning_refused.clone(),
        scenarios_tuned: ex.retuned.into_iter().map(|(_, a)| a).collect(),
        tow,
        sea,
        placement_sea: ex.placement_sea,
        design_map: map.as_ref().map(design_map::MapSummary::of),
        roll: ex.roll,
    };
    Ok(Report {
        document: doc,
        summary,
        design_map: map,
    })
}

/// After the first heading at or after block `*at`, a line saying what configuration the
/// section shows; `*at` then moves past the section's blocks.
fn shows(doc: &mut Document, at: &mut usize, text: String) {
    if let Some(i) = doc.blocks[*at..]
        .iter()
        .position(|b| matches!(b, Block::Heading { .. }))
    {
        doc.blocks
            .insert(*at + i + 1, Block::Paragraph(format!("*Shows:* {text}")));
    }
    *at = doc.blocks.len();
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
