//! `simulate`: the CLI's scenario selection and overrides (its flags as keyword arguments),
//! the same library runs, its `{runs, cable_runs}` JSON, and every run's samples as NumPy
//! arrays (every grid sample unless `sample_interval_s` is given).

use numpy::IntoPyArray;
use pyo3::prelude::*;
use pyo3::types::PyDict;
use rayon::prelude::*;
use towfish_opt::analysis::{
    ByKind, GridField, ModeOverride, RunOptions, RunnableError, ScenarioOverrides, ScenarioRun,
    SeaRun, SeaRunOptions, SeaRunSummary, check_runnable, run_cable_scenarios_each, run_scenario,
    select_scenarios,
};
use towfish_opt::dynamics::Integrator;
use towfish_opt::model::{DisturbanceStep, ScenarioSpec, TranslationMode};
use towfish_opt::problem::Problem;
use towfish_opt::problem::bounds::{self as b, Num};

use crate::NativeProblem;
use crate::analyses::bounded;
use crate::errors;

/// The keyword overrides, each the CLI flag of the same meaning: the scenario changes the
/// CLI makes too ([`ScenarioOverrides`]) and how the runs are integrated and sampled.
#[derive(Default)]
struct Overrides {
    scenario: ScenarioOverrides,
    band_deg: Option<f64>,
    rtol: Option<f64>,
    fixed_step: bool,
    sample_interval: Option<f64>,
}

const KNOWN: &str = "r_cx_m, x_g_m, mode, initial, disturbances, kp, kd, ki, anti_windup, \
    time_constant_s, rate_limit_degps, horizon_s, dt_s, band_deg, rtol, fixed_step, \
    sample_interval_s";

fn step(item: &Bound<'_, PyAny>) -> PyResult<DisturbanceStep> {
    let (magnitude, start): (f64, f64) = item.extract().map_err(|_| {
        errors::bad_arg("disturbances", item, "expected (moment_nm, start_s) pairs")
    })?;
    let text = format!("({}, {})", Num(magnitude), Num(start));
    if let Err(reason) = b::MOMENT_NM.check(magnitude) {
        return Err(errors::bad_arg(
            "disturbances",
            &text,
            &format!("moment {reason}"),
        ));
    }
    if !(0.0..=b::HORIZON_S.hi).contains(&start) {
        let reason = format!("start must be in [0, {:e}] s", b::HORIZON_S.hi);
        return Err(errors::bad_arg("disturbances", &text, &reason));
    }
    Ok(DisturbanceStep { magnitude, start })
}

impl Overrides {
    fn from_kwargs(kw: Option<&Bound<'_, PyDict>>) -> PyResult<Self> {
        let mut o = Overrides::default();
        let Some(kw) = kw else { return Ok(o) };
        for (k, v) in kw.iter() {
            let key: String = k.extract()?;
            let num = |bound: &b::Bound| -> PyResult<Option<f64>> {
                if v.is_none() {
                    return Ok(None);
                }
                let x: f64 = v
                    .extract()
                    .map_err(|_| errors::bad_arg(&key, &v, "must be a number"))?;
                bounded(&key, x, bound).map(Some)
            };
            let flag = || -> PyResult<bool> {
                v.extract()
                    .map_err(|_| errors::bad_arg(&key, &v, "must be True or False"))
            };
            match key.as_str() {
                "r_cx_m" => o.scenario.r_cx = num(&b::POSITION_M)?,
                "x_g_m" => o.scenario.x_g = num(&b::POSITION_M)?,
                "kp" => o.scenario.kp = num(&b::GAIN)?,
                "kd" => o.scenario.kd = num(&b::GAIN)?,
                "ki" => o.scenario.ki = num(&b::GAIN)?,
                "time_constant_s" => o.scenario.time_constant = num(&b::TIME_CONSTANT_S)?,
                "rate_limit_degps" => {
                    o.scenario.rate_limit = num(&b::RATE_LIMIT_DEGPS)?.map(f64::to_radians)
                }
                "horizon_s" => o.scenario.horizon = num(&b::HORIZON_S)?,
                "dt_s" => o.scenario.dt = num(&b::DT_S)?,
                "band_deg" => o.band_deg = num(&b::BAND_DEG)?,
                "sample_interval_s" => o.sample_interval = num(&b::DT_S)?,
                "rtol" => {
                    let (lo, hi) = Integrator::RTOL_RANGE;
                    let x: f64 = v
                        .extract()
                        .map_err(|_| errors::bad_arg(&key, &v, "must be a number"))?;
                    if !(lo..=hi).contains(&x) {
                        let reason = format!("must be in [{lo:e}, {hi:e}]");
                        return Err(errors::bad_arg(&key, format!("{x:e}"), &reason));
                    }
                    o.rtol = Some(x);
                }
                "anti_windup" => o.scenario.anti_windup = flag()?,
                "fixed_step" => o.fixed_step = flag()?,
                "mode" => {
                    let m: String = v
                        .extract()
                        .map_err(|_| errors::bad_arg(&key, &v, "must be a string"))?;
                    o.scenario.mode = Some(ModeOverride::PitchPlane(match m.as_str() {
                        "held" => TranslationMode::Held,
                        "heave" => TranslationMode::Heave,
                        "free" => TranslationMode::Free,
                        _ => {
                            return Err(errors::bad_arg(
                                &key,
                                m,
                                "must be \"held\", \"heave\" or \"free\"",
                            ));
                        }
                    }));
                }
                "initial" => {
                    let i: String = v
                        .extract()
                        .map_err(|_| errors::bad_arg(&key, &v, "must be a string"))?;
                    o.scenario.initial_trim = Some(match i.as_str() {
                        "zero" => false,
                        "trim" => true,
                        _ => return Err(errors::bad_arg(&key, i, "must be \"zero\" or \"trim\"")),
                    });
                }
                "disturbances" => {
                    o.scenario.disturbances = Some(
                        v.try_iter()?
                            .map(|item| step(&item?))
                            .collect::<PyResult<_>>()?,
                    );
                }
                _ => {
                    let reason = format!("unknown override (known: {KNOWN})");
                    return Err(errors::bad_arg(&key, &v, &reason));
                }
            }
        }
        if o.fixed_step && o.rtol.is_some() {
            return Err(errors::bad_arg("fixed_step", "True", "conflicts with rtol"));
        }
        Ok(o)
    }

    fn integrator(&self) -> Integrator {
        match self.rtol {
            Some(rtol) => Integrator::adaptive(rtol),
            None if self.fixed_step => Integrator::Rk4,
            None => Integrator::default(),
        }
    }
}

/// The scenarios named (all, or the default run when the file has none), overridden. The
/// six-degree-of-freedom runs (`mode = "6dof"`, MODEL.md §11) are the CLI's only for now: left
/// out of "all", refused by name.
fn selection(
    p: &Problem,
    names: Option<Vec<String>>,
    o: &Overrides,
) -> PyResult<Vec<ScenarioSpec>> {
    let names = names.unwrap_or_default();
    if names.is_empty() {
        let mut list = selection_of(p, &names, o)?;
        list.retain(|s| !s.is_six_dof());
        return Ok(list);
    }
    let list = selection_of(p, &names, o)?;
    if let Some(s) = list.iter().find(|s| s.is_six_dof()) {
        return Err(errors::bad_arg(
            "scenario",
            &s.name,
            "is a 6-DOF run (mode = \"6dof\"), which the Python API does not run yet: use \
             `towfish-opt simulate`",
        ));
    }
    Ok(list)
}

fn selection_of(p: &Problem, names: &[String], o: &Overrides) -> PyResult<Vec<ScenarioSpec>> {
    let mut list = select_scenarios(p, names).map_err(|u| {
        errors::bad_arg(
            "scenario",
            &u.name,
            &format!("no such scenario (known: {})", u.known),
        )
    })?;
    // No keyword asks for a 6-DOF run or changes one: nothing `override_scenarios` would refuse.
    for s in &mut list {
        o.scenario.apply(s);
        check_runnable(p, s, o.sample_interval).map_err(|e| match e {
            RunnableError::Grid(e) => {
                let key = match e.field {
                    GridField::Horizon => "horizon_s",
                    GridField::Disturbance => "disturbances",
                    GridField::LateralStep => "horizon_s",
                    GridField::SampleInterval => "sample_interval_s",
                };
                errors::bad_arg(key, &e.value, &e.reason)
            }
            RunnableError::MassMatrix { scenario, error } => {
                let (key, value) = match o.scenario.x_g {
                    Some(x) => ("x_g_m", Num(x).to_string()),
                    None => ("mode", error.mode.name().to_string()),
                };
                errors::bad_arg(key, value, &format!("scenario {scenario}: {error}"))
            }
        })?;
    }
    Ok(list)
}

/// Every `stride`-th grid sample of `interval` s (at least every sample).
fn stride(s: &ScenarioSpec, interval: Option<f64>) -> usize {
    interval.map_or(1, |i| ((i / s.dt).round() as usize).max(1))
}

fn arrays<'py>(py: Python<'py>, columns: Vec<(&str, Vec<f64>)>) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    for (name, v) in columns {
        d.set_item(name, v.into_pyarray(py))?;
    }
    Ok(d)
}

fn tow_arrays<'py>(py: Python<'py>, r: &ScenarioRun) -> PyResult<Bound<'py, PyDict>> {
    let s = r.trajectory.as_ref().map_or(&[][..], |t| &t.samples[..]);
    let col = |f: fn(&towfish_opt::dynamics::Sample) -> f64| s.iter().map(f).collect::<Vec<f64>>();
    arrays(
        py,
        vec![
            ("t_s", col(|x| x.t)),
            ("u_mps", col(|x| x.u)),
            ("w_mps", col(|x| x.w)),
            ("q_degps", col(|x| x.q.to_degrees())),
            ("theta_deg", col(|x| x.theta.to_degrees())),
            ("delta_deg", col(|x| x.delta.to_degrees())),
            ("delta_cmd_deg", col(|x| x.delta_cmd.to_degrees())),
            ("e_i_deg_s", col(|x| x.e_i.to_degrees())),
            ("disturbance_nm", col(|x| x.disturbance)),
        ],
    )
}

fn sea_arrays<'py>(py: Python<'py>, r: &SeaRun) -> PyResult<Bound<'py, PyDict>> {
    use towfish_opt::seakeeping::SeaSample;
    let s = &r.samples;
    let col = |f: &dyn Fn(&SeaSample) -> f64| s.iter().map(f).collect::<Vec<f64>>();
    let d = arrays(
        py,
        vec![
            ("t_s", col(&|x| x.towfish.t)),
            ("theta_deg", col(&|x| x.towfish.theta.to_degrees())),
            ("q_degps", col(&|x| x.towfish.q.to_degrees())),
            ("delta_deg", col(&|x| x.towfish.delta.to_degrees())),
            ("delta_cmd_deg", col(&|x| x.towfish.delta_cmd.to_degrees())),
            ("u_mps", col(&|x| x.towfish.u)),
            ("w_mps", col(&|x| x.towfish.w)),
            ("x_m", col(&|x| r.speed * x.towfish.t - x.layback)),
            ("depth_m", col(&|x| x.depth)),
            ("layback_m", col(&|x| x.layback)),
            ("towfish_tension_n", col(&|x| x.towfish_tension)),
            ("ship_tension_n", col(&|x| x.ship_tension)),
            ("heave_m", col(&|x| x.heave)),
        ],
    )?;
    let slack: Vec<i64> = s.iter().map(|x| x.slack_segments as i64).collect();
    d.set_item("slack_segments", slack.into_pyarray(py))?;
    Ok(d)
}

/// Each run's arrays by column name, in the runs' order.
type Series<'py> = Vec<Bound<'py, PyDict>>;

#[derive(serde::Serialize)]
struct Output<'a> {
    runs: &'a [ScenarioRun],
    cable_runs: &'a [SeaRunSummary],
}

/// `simulate --json` for `scenarios` (all when `None`) with the overrides; returns the JSON
/// and, in the same order, the arrays of each run (`runs` then `cable_runs`).
#[pyfunction]
#[pyo3(signature = (problem, scenarios = None, **overrides))]
pub fn simulate<'py>(
    py: Python<'py>,
    problem: &Bound<'py, NativeProblem>,
    scenarios: Option<Vec<String>>,
    overrides: Option<&Bound<'py, PyDict>>,
) -> PyResult<(String, Series<'py>, Series<'py>)> {
    let p = &problem.get().problem;
    let o = Overrides::from_kwargs(overrides)?;
    let list = selection(p, scenarios, &o)?;
    // `selection` leaves out the 6-DOF runs.
    let ByKind {
        pitch_plane: tow,
        cable,
        ..
    } = ByKind::of(list);
    let band = o.band_deg.map_or(p.simulation.band, f64::to_radians);
    let integrator = o.integrator();
    let (runs, sea) = py.allow_threads(|| {
        let runs: Vec<_> = tow
            .par_iter()
            .map(|s| {
                let opts = RunOptions {
                    band,
                    sample_interval: Some(stride(s, o.sample_interval) as f64 * s.dt),
                    integrator,
                };
                run_scenario(p, s, &opts)
            })
            .collect();
        let each: Vec<(&ScenarioSpec, SeaRunOptions)> = cable
            .iter()
            .map(|s| {
                let opts = SeaRunOptions {
                    stride: stride(s, o.sample_interval),
                    snapshot_stride: 0,
                };
                (s, opts)
            })
            .collect();
        (runs, run_cable_scenarios_each(p, &each))
    });
    let runs: Vec<ScenarioRun> = runs
        .into_iter()
        .zip(&tow)
        .map(|(r, s)| r.map_err(|e| errors::sim(&s.name, &e)))
        .collect::<PyResult<_>>()?;
    let sea: Vec<SeaRun> = sea
        .into_iter()
        .zip(&cable)
        .map(|(r, s)| r.map_err(|e| errors::cable(&s.name, &e)))
        .collect::<PyResult<_>>()?;
    let summaries: Vec<SeaRunSummary> = sea.iter().map(SeaRunSummary::of).collect();
    let doc = serde_json::to_string(&Output {
        runs: &runs,
        cable_runs: &summaries,
    })
    .expect("results serialise");
    let tow_series = runs
        .iter()
        .map(|r| tow_arrays(py, r))
        .collect::<PyResult<_>>()?;
    let sea_series = sea
        .iter()
        .map(|r| sea_arrays(py, r))
        .collect::<PyResult<_>>()?;
    Ok((doc, tow_series, sea_series))
}
