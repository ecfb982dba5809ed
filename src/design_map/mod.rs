//! `map`: the dynamic design map. Over an N × N grid of the placement box (r_cx × x_g, the
//! problem's h_c and z_g), every point's worst-case closed-loop performance with one gain set:
//!
//! - **settling** (the default): the worst settling time t_s − t_d (MODEL.md section 6, the
//!   tuning band) over the point's scenarios — the `[tuning]` set's conditions × disturbances
//!   × actuators with the point as the design, each from trim with the step at t = 0;
//! - **pitch RMS** (with a sea set, MODEL.md section 10): the worst spectral pitch RMS over the
//!   tuning conditions × actuators × sea states of `[tuning]`'s sea set (the linearised loop of
//!   `place --sea`).
//!
//! Beside it the static worst-case margin over the envelope (MODEL.md section 3): a point
//! whose margin is negative cannot hold some condition (`place`'s verdict) and is not
//! simulated. A point's status says what it is: a value, unsettled (the scenario that did not
//! settle), infeasible, unholdable (one of its scenarios' trims or steps is beyond the
//! elevators though the envelope holds) or failed (a run or a linearisation failed).
//!
//! The settling map is tens of thousands of 60 s runs: grid rows in parallel (rayon), each
//! point's runs batched in lanes ([`crate::dynamics::simulate_metrics_batch`]), the realistic
//! actuator's group first, and a point stops at its first unsettled group. Results are
//! collected in grid order, so the bytes do not depend on the thread count.

mod csv;
mod grid;
mod point;
mod sea;

pub use csv::{CSV_HEADER, map_csv, status_name};

pub use grid::{Grid, GridError, MAX_GRID};
pub use point::{point_scenarios, settling_point, settling_points};
pub use sea::pitch_rms_point;

use rayon::prelude::*;
use serde::Serialize;

use crate::model::Design;
use crate::problem::Problem;
use crate::statics::Balance;
use crate::tuning::{Gains, Progress, TuneError};

/// Default grid size (points per axis).
pub const DEFAULT_GRID: usize = 61;

/// What the map shows per point.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum MapMetric {
    /// Worst settling time after the step, s.
    Settling,
    /// Worst spectral pitch RMS in the sea states, deg.
    PitchRms,
}

impl MapMetric {
    /// The value's unit.
    pub fn unit(self) -> &'static str {
        match self {
            MapMetric::Settling => "s",
            MapMetric::PitchRms => "deg",
        }
    }
}

/// Which gains the map runs with.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum MapGains {
    /// The problem file's `[controller]`.
    Paper,
    /// `tune-gains`'s answer for the file's objective (the tune runs first).
    Tuned,
    /// Given (K_p, K_d, K_i), in the problem file's units.
    Given(Gains),
}

/// How to draw the map (its gains are resolved first, by [`resolve_gains`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MapOptions {
    /// Points per axis, 2 to [`MAX_GRID`].
    pub grid: usize,
    pub metric: MapMetric,
}

impl Default for MapOptions {
    fn default() -> Self {
        Self {
            grid: DEFAULT_GRID,
            metric: MapMetric::Settling,
        }
    }
}

/// What one point is.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum PointStatus {
    /// Every scenario gave a value: `value` is the worst.
    Ok,
    /// A scenario did not settle within its horizon (settling metric): `scenario` names it.
    Unsettled,
    /// The static worst-case margin over the envelope is negative: some condition cannot be
    /// held (`place`'s verdict); not simulated.
    Infeasible,
    /// The envelope holds but one of the map's scenarios (its trim or its step, at a tuning
    /// condition) is beyond the elevators: `scenario` names it; not simulated.
    Unholdable,
    /// A run or a linearisation failed: `failure` says why.
    Failed,
}

/// One grid point.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct MapPoint {
    pub r_cx_m: f64,
    pub x_g_m: f64,
    /// Worst static margin over the envelope, N·m (MODEL.md section 3).
    pub margin_nm: f64,
    /// The margin is at least `[placement] required_margin_nm`.
    pub meets_required_margin: bool,
    pub status: PointStatus,
    /// The worst value (s or deg, see the map's metric) when `status` is ok.
    pub value: Option<f64>,
    /// The scenario of the worst value, or the one that did not settle / cannot be held.
    pub scenario: Option<String>,
    /// Why the point failed.
    pub failure: Option<String>,
    /// Simulations (or linearised loops) run at this point.
    pub runs: u32,
}

/// The map: `points[j * grid + i]` is at (r_cx[i], x_g[j]).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct DesignMap {
    pub problem: String,
    pub metric: MapMetric,
    pub unit: &'static str,
    pub grid: usize,
    /// "paper", "tuned" or "given".
    pub gains_source: &'static str,
    /// (K_p, K_d, K_i).
    pub gains: Gains,
    /// Grid coordinates, m.
    pub r_cx_m: Vec<f64>,
    pub x_g_m: Vec<f64>,
    /// A point's scenarios, design-free (`slow/+50/realistic`, or `slow/ss3/ideal` for pitch
    /// RMS).
    pub scenarios: Vec<String>,
    pub points: Vec<MapPoint>,
    /// The grid point with the smallest value among those that keep the required margin
    /// (among every ok point when none does; its `meets_required_margin` says which), the
    /// first in grid order on a tie.
    pub best: Option<MapPoint>,
    /// The max-margin placement of `place`, evaluated the same way.
    pub max_margin: MapPoint,
    /// Point counts by status.
    pub counts: StatusCounts,
    /// Simulations (or linearised loops) run in all.
    pub runs: u64,
}

/// How many points have each status.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize)]
pub struct StatusCounts {
    pub ok: usize,
    pub unsettled: usize,
    pub infeasible: usize,
    pub unholdable: usize,
    pub failed: usize,
}

impl StatusCounts {
    fn of(points: &[MapPoint]) -> Self {
        let mut c = Self::default();
        for p in points {
            *match p.status {
                PointStatus::Ok => &mut c.ok,
                PointStatus::Unsettled => &mut c.unsettled,
                PointStatus::Infeasible => &mut c.infeasible,
                PointStatus::Unholdable => &mut c.unholdable,
                PointStatus::Failed => &mut c.failed,
            } += 1;
        }
        c
    }
}

/// Why a map could not be drawn (bad input, or a tune that could not run).
#[derive(Debug, thiserror::Error)]
pub enum MapError {
    #[error(transparent)]
    Grid(#[from] GridError),
    #[error(transparent)]
    Tune(#[from] TuneError),
    #[error(
        "map --metric pitch-rms needs the sea set of [tuning]: [[sea_state]]s and [cable] axial_stiffness_n (EA, N)"
    )]
    NoSeaSet,
    #[error("map --gains: {field} = {value}: {reason}")]
    BadGain {
        field: &'static str,
        value: f64,
        reason: &'static str,
    },
}

/// Gains a map can run: finite, ≥ 0, and K_i > 0 (every run starts from trim, which the
/// integral holds; the tuning bounds ask the same).
pub fn validate_gains(g: &Gains) -> Result<(), MapError> {
    for (field, value) in ["kp", "kd", "ki"].into_iter().zip(*g) {
        if !(value.is_finite() && value >= 0.0) {
            return Err(MapError::BadGain {
                field,
                value,
                reason: "must be finite and ≥ 0",
            });
        }
    }
    if g[2] <= 0.0 {
        return Err(MapError::BadGain {
            field: "ki",
            value: g[2],
            reason: "must be > 0: every run starts from trim, which the integral holds",
        });
    }
    Ok(())
}

/// The gains of `opts`, with their source's name; `Tuned` runs the file's tune.
pub fn resolve_gains(
    p: &Problem,
    gains: MapGains,
    seed: Option<u64>,
    progress: &dyn Progress,
) -> Result<(Gains, &'static str), MapError> {
    match gains {
        MapGains::Paper => Ok(([p.controller.kp, p.controller.kd, p.controller.ki], "paper")),
        MapGains::Given(g) => validate_gains(&g).map(|()| (g, "given")),
        MapGains::Tuned => {
            let spec = p.tuning.as_ref().ok_or(TuneError::NoSpec)?;
            let r = crate::tuning::tune_problem_with(p, seed, spec.objective, false, progress)?;
            Ok(([r.tuned.kp, r.tuned.kd, r.tuned.ki], "tuned"))
        }
    }
}

/// Draw the map of `p` with gains `gains` (already resolved, named `source`). `progress`
/// gets one step per grid row ("map", rows done, NaN).
pub fn design_map(
    p: &Problem,
    opts: &MapOptions,
    gains: Gains,
    source: &'static str,
    progress: &dyn Progress,
) -> Result<DesignMap, MapError> {
    let spec = p.tuning.as_ref().ok_or(TuneError::NoSpec)?;
    validate_gains(&gains)?;
    if opts.metric == MapMetric::PitchRms && spec.sea.is_none() {
        return Err(MapError::NoSeaSet);
    }
    let grid = Grid::new(&p.placement, opts.grid)?;
    let balances = Balance::of_envelope(p);
    let mut problem = p.clone();
    problem.controller.kp = gains[0];
    problem.controller.kd = gains[1];
    problem.controller.ki = gains[2];
    let p = &problem;
    // `place`'s verdict first (a condition is held when its margin ≥ 0): infeasible points
    // are not simulated.
    let statics = |design: Design| -> (Design, MapPoint) {
        let margin = balances
            .iter()
            .map(|b| b.margin(&design))
            .fold(f64::INFINITY, f64::min);
        let point = MapPoint {
            r_cx_m: design.r_cx,
            x_g_m: design.x_g,
            margin_nm: margin,
            meets_required_margin: margin >= p.placement.required_margin,
            status: if margin < 0.0 {
                PointStatus::Infeasible
            } else {
                PointStatus::Ok
            },
            value: None,
            scenario: None,
            failure: None,
            runs: 0,
        };
        (design, point)
    };
    // A row of points at once: the settling runs of a row share the lanes.
    let evaluate = |row: Vec<(Design, MapPoint)>| -> Vec<MapPoint> {
        match opts.metric {
            MapMetric::Settling => settling_points(p, spec, row),
            MapMetric::PitchRms => row
                .into_iter()
                .map(|(design, blank)| match blank.status {
                    PointStatus::Infeasible => blank,
                    _ => pitch_rms_point(p, spec, &design, blank),
                })
                .collect(),
        }
    };
    let done = std::sync::atomic::AtomicU64::new(0);
    let rows: Vec<Vec<MapPoint>> = (0..grid.n)
        .into_par_iter()
        .map(|j| {
            let row = evaluate(
                (0..grid.n)
                    .map(|i| statics(p.design_at(grid.r_cx[i], grid.x_g[j])))
                    .collect(),
            );
            let k = done.fetch_add(1, std::sync::atomic::Ordering::Relaxed) + 1;
            progress.step("map", k, f64::NAN);
            row
        })
        .collect();
    let points: Vec<MapPoint> = rows.into_iter().flatten().collect();
    let mm = crate::analysis::place(p, None)
        .map_err(TuneError::from)?
        .max_margin
        .design;
    let max_margin = evaluate(vec![statics(mm)])
        .pop()
        .expect("one point in, one out");
    let best = best_point(&points);
    let scenarios = match opts.metric {
        MapMetric::Settling => point::scenario_names(spec),
        MapMetric::PitchRms => sea::scenario_names(spec),
    };
    Ok(DesignMap {
        problem: p.name.clone(),
        metric: opts.metric,
        unit: opts.metric.unit(),
        grid: grid.n,
        gains_source: source,
        gains,
        r_cx_m: grid.r_cx,
        x_g_m: grid.x_g,
        scenarios,
        counts: StatusCounts::of(&points),
        runs: points.iter().map(|q| u64::from(q.runs)).sum::<u64>() + u64::from(max_margin.runs),
        best,
        max_margin,
        points,
    })
}

/// The smallest value among the points that keep the required margin, else among every point
/// with a value; the first in grid order on a tie.
pub fn best_point(points: &[MapPoint]) -> Option<MapPoint> {
    smallest_value(points, |q| q.meets_required_margin)
        .or_else(|| smallest_value(points, |_| true))
        .cloned()
}

/// The point with the smallest value among those `keep` accepts (the first in grid order on a
/// tie).
pub fn smallest_value(points: &[MapPoint], keep: impl Fn(&MapPoint) -> bool) -> Option<&MapPoint> {
    points
        .iter()
        .filter(|q| keep(q))
        .filter_map(|q| q.value.map(|v| (v, q)))
        .fold(None::<(f64, &MapPoint)>, |acc, (v, q)| match acc {
            Some((b, _)) if b <= v => acc,
            _ => Some((v, q)),
        })
        .map(|(_, q)| q)
}
