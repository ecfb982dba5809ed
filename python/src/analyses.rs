//! `place`, `tune_gains`, `report`, `tow`, `design_map`, `design`: the CLI's library calls,
//! returning its JSON.

use std::path::PathBuf;

use pyo3::prelude::*;
use towfish_opt::analysis::{TowRequest, place as place_all, tow as tow_all};
use towfish_opt::design::{DesignOptions, design as design_all};
use towfish_opt::design_map::{
    DEFAULT_GRID, MapGains, MapMetric, MapOptions, design_map as map_of, resolve_gains,
};
use towfish_opt::model::Objective;
use towfish_opt::paths::{Input, OutputKind, refuse_overwrite};
use towfish_opt::placement::PlacementStatus;
use towfish_opt::problem::bounds::{self, Bound as Limit, Num};
use towfish_opt::report::{check_destination, generate, write};
use towfish_opt::tuning::{Silent, tune_gains as tune_all};

use crate::NativeProblem;
use crate::errors::{self, SolverError};

fn json<T: serde::Serialize>(v: &T) -> String {
    serde_json::to_string(v).expect("results serialise")
}

/// `v` inside `bound`, or a `ProblemError` naming the argument.
pub fn bounded(key: &str, v: f64, bound: &Limit) -> PyResult<f64> {
    bound
        .check(v)
        .map_err(|reason| errors::bad_arg(key, Num(v), &reason))
}

/// A rayon pool of `threads` workers (all cores when `None`).
fn pool(threads: Option<usize>) -> PyResult<rayon::ThreadPool> {
    let mut b = rayon::ThreadPoolBuilder::new();
    match threads {
        Some(0) => return Err(errors::bad_arg("threads", 0, "must be a whole number >= 1")),
        Some(n) => b = b.num_threads(n),
        None => {}
    }
    b.build().map_err(|e| SolverError::new_err(e.to_string()))
}

/// `place --json` (with `--rcx` / `--xg` as `r_cx_m` / `x_g_m`): (JSON, status).
#[pyfunction]
#[pyo3(signature = (problem, r_cx_m = None, x_g_m = None))]
pub fn place(
    py: Python<'_>,
    problem: &Bound<'_, NativeProblem>,
    r_cx_m: Option<f64>,
    x_g_m: Option<f64>,
) -> PyResult<(String, &'static str)> {
    let p = &problem.get().problem;
    let mut fixed = p.design();
    if let Some(r) = r_cx_m {
        fixed.r_cx = bounded("r_cx_m", r, &bounds::POSITION_M)?;
    }
    if let Some(x) = x_g_m {
        fixed.x_g = bounded("x_g_m", x, &bounds::POSITION_M)?;
    }
    let report = py
        .allow_threads(|| place_all(p, Some(fixed)))
        .map_err(|e| SolverError::new_err(e.to_string()))?;
    let status = match report.status() {
        PlacementStatus::Feasible => "feasible",
        PlacementStatus::BelowRequiredMargin => "below_required_margin",
        PlacementStatus::Infeasible => "infeasible",
    };
    Ok((json(&report), status))
}

/// `tune-gains [--objective settling|sea] --json` on a pool of `threads`, without the GIL
/// (`objective` None: the file's).
#[pyfunction]
#[pyo3(signature = (problem, seed = None, threads = None, objective = None))]
pub fn tune_gains(
    py: Python<'_>,
    problem: &Bound<'_, NativeProblem>,
    seed: Option<u64>,
    threads: Option<usize>,
    objective: Option<&str>,
) -> PyResult<String> {
    let p = &problem.get().problem;
    let objective = match objective {
        None => p.tuning.as_ref().map(|t| t.objective).unwrap_or_default(),
        Some("settling") => Objective::Settling,
        Some("sea") => Objective::Sea,
        Some(other) => {
            return Err(errors::bad_input(
                format!("objective = {other:?}: must be \"settling\" or \"sea\""),
                vec![(
                    "objective".into(),
                    format!("{other:?}"),
                    "must be \"settling\" or \"sea\"".into(),
                )],
            ));
        }
    };
    // The roll tune when the file asks for it (`[tuning] roll = true`), as the CLI does.
    let roll = p.tuning.as_ref().is_some_and(|t| t.roll.enabled);
    let pool = pool(threads)?;
    let report = py
        .allow_threads(|| pool.install(|| tune_all(p, seed, objective, false, roll, &Silent)))
        .map_err(|e| errors::tune(&e))?;
    Ok(json(&report))
}

/// `report --out DIR`: writes the report, returns (summary JSON, unmet requirements, figures).
#[pyfunction]
#[pyo3(signature = (problem, out = None, seed = None, threads = None))]
pub fn report(
    py: Python<'_>,
    problem: &Bound<'_, NativeProblem>,
    out: Option<PathBuf>,
    seed: Option<u64>,
    threads: Option<usize>,
) -> PyResult<(String, Vec<String>, usize, PathBuf)> {
    let np = problem.get();
    let p = &np.problem;
    let dir = out.unwrap_or_else(|| PathBuf::from("results").join(&p.name));
    let mut inputs = Input::of_problem(np.path.as_deref());
    if let Some(foil) = &p.foil_source {
        inputs.push(Input {
            path: foil.clone(),
            role: "foil table",
        });
    }
    refuse_overwrite(&inputs, "out", &dir, OutputKind::Directory)
        .map_err(|e| errors::bad_arg("out", dir.display(), &e.to_string()))?;
    check_destination(&dir).map_err(|e| errors::report(&e))?;
    let pool = pool(threads)?;
    let r = py
        .allow_threads(|| {
            let r = pool.install(|| generate(p, &np.text, seed, &Silent))?;
            write(&r, &dir).map(|()| r)
        })
        .map_err(|e| errors::report(&e))?;
    Ok((
        json(&r.summary),
        r.summary.unmet_requirements(),
        r.document.figures().len(),
        dir,
    ))
}

/// A repeated argument's values with repeats dropped, in order, each inside `bound`.
fn distinct(key: &str, values: Vec<f64>, bound: &Limit) -> PyResult<Vec<f64>> {
    let mut out: Vec<f64> = Vec::with_capacity(values.len());
    for v in values {
        bounded(key, v, bound)?;
        if !out.contains(&v) {
            out.push(v);
        }
    }
    Ok(out)
}

/// `tow --json` (`--speed`, `--length`, `--depth` as `speeds_mps`, `lengths_m`, `depth_m`).
#[pyfunction]
#[pyo3(signature = (problem, speeds_mps = Vec::new(), lengths_m = Vec::new(), depth_m = None))]
pub fn tow(
    problem: &Bound<'_, NativeProblem>,
    speeds_mps: Vec<f64>,
    lengths_m: Vec<f64>,
    depth_m: Option<f64>,
) -> PyResult<(String, bool)> {
    let p = &problem.get().problem;
    let req = TowRequest {
        speeds: distinct("speeds_mps", speeds_mps, &bounds::SPEED_MPS)?,
        lengths: distinct("lengths_m", lengths_m, &bounds::CABLE_LENGTH_M)?,
        depth: depth_m
            .map(|d| bounded("depth_m", d, &bounds::DEPTH_M))
            .transpose()?,
    };
    let r = tow_all(p, &req).map_err(|e| errors::tow(&e))?;
    Ok((json(&r), r.all_ok()))
}

/// `map --json` (`--grid`, `--gains`, `--metric`, `--seed` as arguments; `gains` "paper",
/// "tuned" or three numbers) on a pool of `threads`, without the GIL: (JSON, has a best point).
#[pyfunction]
#[pyo3(signature = (problem, grid = DEFAULT_GRID, gains = None, kp_kd_ki = None, metric = "settling", seed = None, threads = None))]
#[allow(clippy::too_many_arguments)]
pub fn design_map(
    py: Python<'_>,
    problem: &Bound<'_, NativeProblem>,
    grid: usize,
    gains: Option<&str>,
    kp_kd_ki: Option<(f64, f64, f64)>,
    metric: &str,
    seed: Option<u64>,
    threads: Option<usize>,
) -> PyResult<(String, bool)> {
    let p = &problem.get().problem;
    let gains = match (gains, kp_kd_ki) {
        (_, Some((kp, kd, ki))) => MapGains::Given([kp, kd, ki]),
        (None | Some("tuned"), None) => MapGains::Tuned,
        (Some("paper"), None) => MapGains::Paper,
        (Some(other), None) => {
            return Err(errors::bad_arg(
                "gains",
                format!("{other:?}"),
                "must be \"paper\", \"tuned\" or (kp, kd, ki)",
            ));
        }
    };
    let metric = match metric {
        "settling" => MapMetric::Settling,
        "pitch-rms" => MapMetric::PitchRms,
        other => {
            return Err(errors::bad_arg(
                "metric",
                format!("{other:?}"),
                "must be \"settling\" or \"pitch-rms\"",
            ));
        }
    };
    if seed.is_some() && gains != MapGains::Tuned {
        return Err(errors::bad_arg(
            "seed",
            format!("{seed:?}"),
            "seeds the tune: only with gains \"tuned\"",
        ));
    }
    let opts = MapOptions { grid, metric };
    let pool = pool(threads)?;
    let map = py
        .allow_threads(|| {
            pool.install(|| {
                let (g, source) = resolve_gains(p, gains, seed, &Silent)?;
                map_of(p, &opts, g, source, &Silent)
            })
        })
        .map_err(|e| errors::map(&e))?;
    Ok((json(&map), map.best.is_some()))
}

/// `design --json` on a pool of `threads`, without the GIL.
/// The record's `problem_sha256` is of the text the problem was read from, as the CLI's.
#[pyfunction]
#[pyo3(signature = (problem, seed = None, threads = None))]
pub fn design(
    py: Python<'_>,
    problem: &Bound<'_, NativeProblem>,
    seed: Option<u64>,
    threads: Option<usize>,
) -> PyResult<String> {
    let np = problem.get();
    let opts = DesignOptions {
        seed,
        map_grid: DEFAULT_GRID,
    };
    let pool = pool(threads)?;
    let d = py
        .allow_threads(|| pool.install(|| design_all(&np.problem, &np.text, &opts, &Silent)))
        .map_err(|e| errors::design(&e))?;
    Ok(json(&d.record))
}
