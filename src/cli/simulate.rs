//! `towfish-opt simulate`: run scenarios, print the summary table or JSON, optionally a CSV.

use std::path::PathBuf;

use clap::{Args, ValueEnum};
use towfish_opt::analysis::{RunOptions, ScenarioRun, run_scenarios, trajectories_csv};
use towfish_opt::atomic::write_atomic;
use towfish_opt::dynamics::Integrator;
use towfish_opt::model::{DisturbanceStep, ScenarioSpec, TranslationMode};
use towfish_opt::paths::OutputKind;
use towfish_opt::problem::Problem;
use towfish_opt::problem::bounds::Num;

use super::table::Table;
use super::{CliError, Outcome, load_problem};
use towfish_opt::report::tables;

#[derive(Clone, Copy, Debug, ValueEnum)]
enum ModeArg {
    Held,
    Heave,
    Free,
}

#[derive(Clone, Copy, Debug, ValueEnum)]
enum InitialArg {
    Zero,
    Trim,
}

#[derive(Args, Debug)]
pub struct SimulateArgs {
    /// Problem file (TOML); the built-in paper problem (kim2020) when omitted.
    problem: Option<PathBuf>,
    /// Scenario to run (repeatable); all of the problem's scenarios when omitted.
    #[arg(long = "scenario", value_name = "NAME")]
    scenarios: Vec<String>,
    /// Towing point r_cx, m forward of CB.
    #[arg(long, allow_hyphen_values = true)]
    rcx: Option<f64>,
    /// CG x_g, m forward of CB.
    #[arg(long, allow_hyphen_values = true)]
    xg: Option<f64>,
    /// Translation mode.
    #[arg(long, value_enum)]
    mode: Option<ModeArg>,
    /// Initial state.
    #[arg(long, value_enum)]
    initial: Option<InitialArg>,
    /// Pitching-moment step MOMENT_NM@START_S, e.g. 50@0 (repeatable; replaces the scenario's).
    #[arg(long = "disturbance", value_name = "NM@S", allow_hyphen_values = true)]
    disturbances: Vec<String>,
    /// Proportional gain K_p, deg/deg.
    #[arg(long, allow_hyphen_values = true)]
    kp: Option<f64>,
    /// Derivative gain K_d, deg/(deg/s).
    #[arg(long, allow_hyphen_values = true)]
    kd: Option<f64>,
    /// Integral gain K_i, deg/(deg s).
    #[arg(long, allow_hyphen_values = true)]
    ki: Option<f64>,
    /// Clamp the integrator while the elevator command is saturated.
    #[arg(long)]
    anti_windup: bool,
    /// Actuator first-order lag T_a, s.
    #[arg(long, value_name = "S", allow_hyphen_values = true)]
    time_constant: Option<f64>,
    /// Actuator rate limit, deg/s (needs --time-constant or an actuator lag in the file).
    #[arg(long, value_name = "DEG_PER_S", allow_hyphen_values = true)]
    rate_limit: Option<f64>,
    /// Horizon, s.
    #[arg(long, value_name = "S", allow_hyphen_values = true)]
    horizon: Option<f64>,
    /// Sample grid step, s (metrics and CSV rows; the step itself with --fixed-step).
    #[arg(long, value_name = "S", allow_hyphen_values = true)]
    dt: Option<f64>,
    /// Integrate with fixed-step classical RK4 at dt (the integrator of earlier versions)
    /// instead of the default adaptive Dormand–Prince with switch events.
    #[arg(long, conflicts_with = "rtol")]
    fixed_step: bool,
    /// Settling band on |theta - theta_d|, deg (default: the file's simulation.band_deg).
    #[arg(long, value_name = "DEG", allow_hyphen_values = true)]
    band: Option<f64>,
    /// Relative tolerance of the adaptive integrator, in [1e-13, 1e-2] (absolute tolerance
    /// 1e-3 of it; default 1e-10, absolute 1e-13).
    #[arg(long, value_name = "RTOL", allow_hyphen_values = true)]
    rtol: Option<f64>,
    /// Print one JSON document instead of the table.
    #[arg(long)]
    json: bool,
    /// Write the time series of every run to FILE (CSV, units in the header).
    #[arg(long, value_name = "FILE")]
    csv: Option<PathBuf>,
    /// Sample interval of the CSV, s (a whole number of steps).
    #[arg(
        long,
        value_name = "S",
        default_value_t = 0.1,
        allow_hyphen_values = true
    )]
    csv_interval: f64,
}

fn bad(flag: &'static str, value: impl ToString, reason: &str) -> CliError {
    CliError::BadFlag {
        flag,
        value: value.to_string(),
        reason: reason.into(),
    }
}

/// A flag that must be finite and > 0 (or ≥ 0 with `allow_zero`).
fn checked(flag: &'static str, v: Option<f64>, allow_zero: bool) -> Result<Option<f64>, CliError> {
    match v {
        Some(x) if !x.is_finite() => Err(bad(flag, Num(x), "must be a finite number")),
        Some(x) if x < 0.0 || (!allow_zero && x == 0.0) => Err(bad(
            flag,
            Num(x),
            if allow_zero {
                "must be >= 0"
            } else {
                "must be > 0"
            },
        )),
        other => Ok(other),
    }
}

/// `--rtol` within [`Integrator::RTOL_RANGE`].
fn rtol_flag(v: Option<f64>) -> Result<Option<f64>, CliError> {
    let (lo, hi) = Integrator::RTOL_RANGE;
    match v {
        Some(x) if !(lo..=hi).contains(&x) => Err(bad(
            "--rtol",
            format!("{x:e}"),
            &format!("must be in [{lo:e}, {hi:e}]"),
        )),
        other => Ok(other),
    }
}

fn parse_step(text: &str) -> Result<DisturbanceStep, CliError> {
    let (m, t) = text.split_once('@').unwrap_or((text, "0"));
    let (Ok(magnitude), Ok(start)) = (m.trim().parse::<f64>(), t.trim().parse::<f64>()) else {
        return Err(bad(
            "--disturbance",
            text,
            "expected MOMENT_NM@START_S, e.g. 50@0",
        ));
    };
    use towfish_opt::problem::bounds::{HORIZON_S, MOMENT_NM};
    if let Err(reason) = MOMENT_NM.check(magnitude) {
        return Err(bad("--disturbance", text, &format!("moment {reason}")));
    }
    if !(0.0..=HORIZON_S.hi).contains(&start) {
        return Err(bad(
            "--disturbance",
            text,
            &format!("start must be in [0, {:e}] s", HORIZON_S.hi),
        ));
    }
    Ok(DisturbanceStep { magnitude, start })
}

/// The scenarios to run with the flags' overrides applied.
fn scenarios(p: &Problem, a: &SimulateArgs) -> Result<Vec<ScenarioSpec>, CliError> {
    // cable runs: analysis::sea (issue 10); `simulate` runs the constant-tow-force ones.
    let mut list: Vec<ScenarioSpec> = if a.scenarios.is_empty() {
        if p.scenarios.is_empty() {
            vec![p.default_scenario()]
        } else {
            let list: Vec<ScenarioSpec> = p
                .scenarios
                .iter()
                .filter(|s| !s.is_cable())
                .cloned()
                .collect();
            if list.is_empty() {
                return Err(bad(
                    "--scenario",
                    "(all)",
                    "every scenario of the problem is a cable run (mode = \"cable\"), which \
                     `simulate` does not run",
                ));
            }
            list
        }
    } else {
        a.scenarios
            .iter()
            .map(|name| match p.scenario(name) {
                Some(s) if s.is_cable() => Err(bad(
                    "--scenario",
                    name,
                    "is a cable run (mode = \"cable\"), which `simulate` does not run",
                )),
                Some(s) => Ok(s.clone()),
                None => {
                    let known: Vec<&str> = p.scenarios.iter().map(|s| s.name.as_str()).collect();
                    Err(bad(
                        "--scenario",
                        name,
                        &format!("no such scenario (known: {})", known.join(", ")),
                    ))
                }
            })
            .collect::<Result<_, _>>()?
    };
    let rcx = super::finite_flag("--rcx", a.rcx)?;
    let xg = super::finite_flag("--xg", a.xg)?;
    let (kp, kd, ki) = (
        checked("--kp", a.kp, true)?,
        checked("--kd", a.kd, true)?,
        checked("--ki", a.ki, true)?,
    );
    let horizon = checked("--horizon", a.horizon, false)?;
    let dt = checked("--dt", a.dt, false)?;
    let ta = checked("--time-constant", a.time_constant, false)?;
    let rate = checked("--rate-limit", a.rate_limit, false)?;
    let steps = a
        .disturbances
        .iter()
        .map(|s| parse_step(s))
        .collect::<Result<Vec<_>, _>>()?;
    for s in &mut list {
        if let Some(v) = rcx {
            s.design.r_cx = v;
        }
        if let Some(v) = xg {
            s.design.x_g = v;
        }
        if let Some(m) = a.mode {
            s.mode = match m {
                ModeArg::Held => TranslationMode::Held,
                ModeArg::Heave => TranslationMode::Heave,
                ModeArg::Free => TranslationMode::Free,
            };
        }
        if let Some(i) = a.initial {
            s.initial_trim = matches!(i, InitialArg::Trim);
        }
        if !steps.is_empty() {
            s.disturbances = steps.clone();
        }
        s.controller.kp = kp.unwrap_or(s.controller.kp);
        s.controller.kd = kd.unwrap_or(s.controller.kd);
        s.controller.ki = ki.unwrap_or(s.controller.ki);
        s.controller.anti_windup |= a.anti_windup;
        if ta.is_some() {
            s.actuator.time_constant = ta;
        }
        if let Some(r) = rate {
            s.actuator.rate_limit = Some(r.to_radians());
        }
        s.horizon = horizon.unwrap_or(s.horizon);
        s.dt = dt.unwrap_or(s.dt);
    }
    check_bounds(a)?;
    for s in &list {
        check_grid(s, a.csv.as_ref().map(|_| a.csv_interval))?;
        check_mass_matrix(p, s, a)?;
    }
    Ok(list)
}

/// The flags lie inside the problem files' plausibility bounds (README), naming the flag.
fn check_bounds(a: &SimulateArgs) -> Result<(), CliError> {
    use towfish_opt::problem::bounds as b;
    let flags = [
        ("--rcx", a.rcx, &b::POSITION_M),
        ("--xg", a.xg, &b::POSITION_M),
        ("--kp", a.kp, &b::GAIN),
        ("--kd", a.kd, &b::GAIN),
        ("--ki", a.ki, &b::GAIN),
        ("--time-constant", a.time_constant, &b::TIME_CONSTANT_S),
        ("--rate-limit", a.rate_limit, &b::RATE_LIMIT_DEGPS),
        ("--horizon", a.horizon, &b::HORIZON_S),
        ("--dt", a.dt, &b::DT_S),
        ("--band", a.band, &b::BAND_DEG),
    ];
    for (flag, value, bound) in flags {
        super::bounded_flag(flag, value, bound)?;
    }
    Ok(())
}

/// After the overrides, the mass-matrix block of the run's mode is positive definite; a
/// failure names `--xg` (or `--mode`): the file's own scenarios were checked when it was read.
fn check_mass_matrix(p: &Problem, s: &ScenarioSpec, a: &SimulateArgs) -> Result<(), CliError> {
    towfish_opt::model::check_mass_matrix(&p.vehicle, &s.design, s.mode).map_err(|e| {
        let reason = format!("scenario {}: {e}", s.name);
        match a.xg {
            Some(x) => bad("--xg", towfish_opt::problem::bounds::Num(x), &reason),
            None => bad("--mode", s.mode.name(), &reason),
        }
    })
}

/// After the overrides: the horizon is a whole number of steps (at most `MAX_STEPS`), every
/// disturbance starts inside it, and the CSV interval is a whole number of steps. Names the
/// flags (the file's own values were checked when it was read).
fn check_grid(s: &ScenarioSpec, csv_interval: Option<f64>) -> Result<(), CliError> {
    let whole = |x: f64| ((x / s.dt).round() * s.dt - x).abs() <= 1e-9 * x.max(s.dt);
    if !whole(s.horizon) {
        return Err(bad(
            "--horizon",
            Num(s.horizon),
            &format!(
                "scenario {}: must be a whole number of steps of dt = {} s",
                s.name, s.dt
            ),
        ));
    }
    if s.horizon / s.dt > towfish_opt::model::MAX_STEPS as f64 {
        return Err(bad(
            "--horizon",
            Num(s.horizon),
            &format!(
                "scenario {}: needs more than {} steps of dt = {} s",
                s.name,
                towfish_opt::model::MAX_STEPS,
                s.dt
            ),
        ));
    }
    if let Some(d) = s.disturbances.iter().find(|d| d.start >= s.horizon) {
        return Err(bad(
            "--disturbance or --horizon",
            format!("{}@{}", Num(d.magnitude), Num(d.start)),
            &format!(
                "scenario {}: starts at or after the horizon {} s",
                s.name, s.horizon
            ),
        ));
    }
    if let Some(i) = csv_interval
        && (!whole(i) || i < s.dt)
    {
        return Err(bad(
            "--csv-interval",
            Num(i),
            &format!("must be a whole number (>= 1) of steps of dt = {} s", s.dt),
        ));
    }
    Ok(())
}

pub fn run(a: SimulateArgs) -> Result<Outcome, CliError> {
    let p = load_problem(&a.problem)?;
    if let Some(csv) = &a.csv {
        super::refuse_overwriting_inputs(&a.problem, &p, "--csv", csv, OutputKind::File)?;
    }
    let list = scenarios(&p, &a)?;
    let band = checked("--band", a.band, false)?.map_or(p.simulation.band, f64::to_radians);
    let interval = checked("--csv-interval", Some(a.csv_interval), false)?;
    let integrator = match rtol_flag(a.rtol)? {
        Some(rtol) => Integrator::adaptive(rtol),
        None if a.fixed_step => Integrator::Rk4,
        None => Integrator::default(),
    };
    let opts = RunOptions {
        band,
        sample_interval: a.csv.as_ref().and(interval),
        integrator,
    };
    let runs: Vec<ScenarioRun> = run_scenarios(&p, &list, &opts)
        .into_iter()
        .zip(&list)
        .map(|(r, s)| {
            r.map_err(|source| CliError::Simulation {
                scenario: s.name.clone(),
                source,
            })
        })
        .collect::<Result<_, _>>()?;
    if let Some(path) = &a.csv {
        write_atomic(path, trajectories_csv(&runs).as_bytes()).map_err(|source| {
            CliError::Output {
                path: path.display().to_string(),
                source,
            }
        })?;
    }
    super::emit(a.json, &runs, || render(&runs));
    Ok(Outcome::Ok)
}

fn render(runs: &[ScenarioRun]) -> String {
    let t = Table::from_data(tables::scenarios_table(runs));
    let band = runs.first().map_or(0.1, |r| r.metrics.band_deg);
    format!(
        "Settling time t_s: after the last disturbance step, into |theta - theta_d| <= {band} deg for the rest of the horizon.\n{}",
        t.render()
    )
}
