//! Report section of the dynamic design map: the worst settling time over the placement box
//! with the tuned gains (module [`crate::design_map`]), the figure, and the max-margin
//! placement against the best grid point.

use serde::Serialize;

use super::ReportError;
use super::document::Document;
use super::fmt::f;
use crate::design_map::{
    DesignMap, GridError, MapError, MapMetric, MapOptions, MapPoint, PointStatus, StatusCounts,
    design_map, smallest_value,
};
use crate::figures::{dynamic_map, dynamic_map_caption};
use crate::problem::Problem;
use crate::tuning::{Gains, Silent, TuneReport};

/// The report's heading of the section.
pub const HEADING: &str = "Dynamic map";

/// The map in `summary.json`: everything but the points (those are `design_map.csv`).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct MapSummary {
    pub metric: MapMetric,
    pub unit: &'static str,
    pub grid: usize,
    pub gains_source: &'static str,
    /// (K_p, K_d, K_i).
    pub gains: Gains,
    pub best: Option<MapPoint>,
    pub max_margin: MapPoint,
    pub counts: StatusCounts,
    pub runs: u64,
}

impl MapSummary {
    /// The compact form of `m`.
    pub fn of(m: &DesignMap) -> Self {
        Self {
            metric: m.metric,
            unit: m.unit,
            grid: m.grid,
            gains_source: m.gains_source,
            gains: m.gains,
            best: m.best.clone(),
            max_margin: m.max_margin.clone(),
            counts: m.counts,
            runs: m.runs,
        }
    }
}

/// The report's map: the settling map of `p` on a `grid` × `grid` grid with the tuned gains of
/// `tuned`. `Err` of the outer result for a bad grid size or a failed run; `Ok(Err(why))` when
/// there is no map to draw, with the sentence that says why.
pub fn report_map(
    p: &Problem,
    tuned: Option<&TuneReport>,
    tuning_refused: Option<&str>,
    grid: usize,
) -> Result<Result<DesignMap, String>, ReportError> {
    let Some(t) = tuned else {
        return Ok(Err(match tuning_refused {
            Some(reason) => format!(
                "**No dynamic map.** The tuning was refused ({reason}), so there are no tuned gains to map."
            ),
            None => "**No dynamic map.** The problem has no `[tuning]` section: without tuned gains and a \
                     scenario set there is nothing to map."
                .into(),
        }));
    };
    let g = [t.tuned.kp, t.tuned.kd, t.tuned.ki];
    let opts = MapOptions {
        grid,
        metric: MapMetric::Settling,
    };
    match design_map(p, &opts, g, "tuned", &Silent) {
        Ok(m) => Ok(Ok(m)),
        Err(MapError::Grid(e @ GridError::EmptyBox { .. })) => {
            Ok(Err(format!("**No dynamic map.** {e}.")))
        }
        Err(e) => Err(e.into()),
    }
}

/// How a marked point does: "settles in 1.83 s in its worst scenario (slow/-50/ideal)".
fn verdict(q: &MapPoint) -> String {
    let scenario = q.scenario.as_deref().unwrap_or("-");
    match (q.status, q.value) {
        (PointStatus::Ok, Some(v)) => {
            format!(
                "settles in {} s in its worst scenario ({scenario})",
                f(v, 3)
            )
        }
        (PointStatus::Unsettled, _) => format!("does not settle in {scenario}"),
        (PointStatus::Unholdable, _) => format!("cannot hold {scenario}"),
        (PointStatus::Infeasible, _) => "is statically infeasible".into(),
        _ => format!(
            "failed ({})",
            q.failure.as_deref().unwrap_or("no reason given")
        ),
    }
}

/// "r_cx 0.0446 m, x_g 0.0318 m".
fn at(q: &MapPoint) -> String {
    format!("r_cx {} m, x_g {} m", f(q.r_cx_m, 4), f(q.x_g_m, 4))
}

/// The section: heading, figure and the comparison of the max-margin placement with the best
/// grid point; or the sentence saying why there is no map.
pub fn design_map_section(
    doc: &mut Document,
    p: &Problem,
    map: &Result<DesignMap, String>,
) -> Result<(), ReportError> {
    doc.heading(1, HEADING);
    let m = match map {
        Ok(m) => m,
        Err(why) => {
            doc.para(why.clone());
            return Ok(());
        }
    };
    let c = &m.counts;
    doc.para(format!(
        "The worst settling time of every point of a {g} × {g} grid over the placement box, with the gains tuned later in this report, \
         (K_p, K_d, K_i) = ({}, {}, {}), in the {} scenarios of `[tuning]` (conditions × disturbances × actuators, each from trim with the step at \
         t = 0; MODEL.md §6). Points whose worst-case static margin is negative are not simulated. The full map is \
         `design_map.csv`.",
        f(m.gains[0], 4),
        f(m.gains[1], 4),
        f(m.gains[2], 4),
        m.scenarios.len(),
        g = m.grid,
    ));
    doc.figure("design_map.svg", dynamic_map(p, m)?, dynamic_map_caption(m));
    let mm = &m.max_margin;
    let req = p.placement.required_margin;
    let mut text = format!(
        "**Conclusion.** The max-margin placement ({}, margin {} N·m) {}",
        at(mm),
        f(mm.margin_nm, 1),
        verdict(mm)
    );
    let fastest = smallest_value(&m.points, |_| true);
    match &m.best {
        Some(b) if b.meets_required_margin => {
            text.push_str(&format!(
                "; the best grid point for settling that keeps the required {req} N·m ({}) {} with a margin of {} N·m.",
                at(b),
                verdict(b),
                f(b.margin_nm, 1),
            ));
            if let Some(q) = fastest.filter(|q| !q.meets_required_margin) {
                text.push_str(&format!(
                    " The fastest grid point of all ({}) {} but keeps only {} N·m.",
                    at(q),
                    verdict(q),
                    f(q.margin_nm, 1)
                ));
            }
        }
        Some(b) => text.push_str(&format!(
            "; no grid point that settles keeps the required {req} N·m: the fastest ({}) {} with a margin of {} N·m.",
            at(b),
            verdict(b),
            f(b.margin_nm, 1),
        )),
        None if c.infeasible == m.points.len() => text.push_str(
            "; no grid point holds the whole envelope statically (the region map above), so none \
             was simulated.",
        ),
        None => text.push_str("; no grid point settles every scenario."),
    }
    text.push_str(&format!(
        " Of the {} grid points {} are ok, {} unsettled, {} infeasible, {} unholdable and {} failed; {} runs in all.",
        m.points.len(),
        c.ok,
        c.unsettled,
        c.infeasible,
        c.unholdable,
        c.failed,
        m.runs
    ));
    doc.para(text);
    Ok(())
}
