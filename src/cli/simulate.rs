//! `towfish-opt simulate`: run scenarios (constant tow force, cable runs: MODEL.md §10, and
//! six-degree-of-freedom runs: MODEL.md §11), print the summary tables or JSON, optionally CSVs.

use std::path::PathBuf;

use clap::{Args, ValueEnum};
use towfish_opt::analysis::{
    ByKind, GridError, GridField, ModeOverride, OverrideError, RunOptions, RunnableError,
    ScenarioOverrides, ScenarioRun, SeaRun, SeaRunOptions, SeaRunSummary, SixDofRun, cable_csv,
    check_runnable, override_scenarios, run_cable_scenarios_each, run_scenarios,
    run_six_dof_scenarios, sea_csv, select_scenarios, six_dof_csv, trajectories_csv,
};
use towfish_opt::atomic::write_atomic;
use towfish_opt::dynamics::Integrator;
use towfish_opt::model::{DisturbanceStep, ScenarioSpec, TranslationMode};
use towfish_opt::paths::OutputKind;
use towfish_opt::problem::Problem;
use towfish_opt::problem::bounds::Num;
use towfish_opt::seakeeping::{CableRunStatus, SLACK_FOR_GOOD_S};

use super::args::{OutputArgs, ProblemArg};
use super::six_dof_flags::SixDofFlags;
use super::table::Table;
use super::{CliError, Outcome, load_problem};
use towfish_opt::report::{six_dof_tables, tables};

#[derive(Clone, Copy, Debug, ValueEnum)]
enum ModeArg {
    Held,
    Heave,
    Free,
    /// All six degrees of freedom (MODEL.md §11).
    #[value(name = "6dof")]
    SixDof,
}

/// `--cable-model`.
#[derive(Clone, Copy, Debug, ValueEnum)]
enum CableModelArg {
    /// MODEL.md §10's nonlinear lumped-mass line.
    Lumped,
    /// §10.1's reduced linear cable about the steady tow (the towfish nonlinear).
    Condensed,
}

#[derive(Clone, Copy, Debug, ValueEnum)]
enum InitialArg {
    Zero,
    Trim,
}

#[derive(Args, Debug)]
#[command(mut_arg("json", |a| a.help("Print one JSON document instead of the table")))]
pub struct SimulateArgs {
    #[command(flatten)]
    problem: ProblemArg,
    /// Scenario to run (repeatable); all of the problem's scenarios when omitted.
    #[arg(long = "scenario", value_name = "NAME")]
    scenarios: Vec<String>,
    /// Towing point r_cx, m forward of CB.
    #[arg(long, allow_hyphen_values = true)]
    rcx: Option<f64>,
    /// CG x_g, m forward of CB.
    #[arg(long, allow_hyphen_values = true)]
    xg: Option<f64>,
    /// Translation mode, or 6dof: every selected scenario in six degrees of freedom.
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
    /// The cable of the cable runs (mode = "cable"): the lumped-mass line, or its condensed
    /// reduction (MODEL.md §10.1; the scenario's cable_model when omitted).
    #[arg(long, value_enum, value_name = "MODEL")]
    cable_model: Option<CableModelArg>,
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
    #[command(flatten)]
    output: OutputArgs,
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
    /// Write the cable runs' node positions to FILE (CSV: scenario, t_s, node, x_m, z_m).
    #[arg(long, value_name = "FILE")]
    cable_csv: Option<PathBuf>,
    /// Node positions every K grid samples in --cable-csv (default: 1 s worth of samples).
    #[arg(long, value_name = "K", allow_negative_numbers = true, value_parser = super::whole_number::<usize, 1>)]
    cable_every: Option<usize>,
    #[command(flatten)]
    six_dof: SixDofFlags,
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

/// A step `VALUE@START_S` (`@START_S` may be left off: 0) of flag `flag`: the `quantity`
/// ("moment", written `unit`, e.g. MOMENT_NM) inside `bound`, the start in [0, max horizon].
pub(super) fn parse_at(
    flag: &'static str,
    text: &str,
    quantity: &str,
    unit: &str,
    bound: &towfish_opt::problem::bounds::Bound,
) -> Result<(f64, f64), CliError> {
    let (m, t) = text.split_once('@').unwrap_or((text, "0"));
    let (Ok(magnitude), Ok(start)) = (m.trim().parse::<f64>(), t.trim().parse::<f64>()) else {
        return Err(bad(
            flag,
            text,
            &format!("expected {unit}@START_S, e.g. 50@0"),
        ));
    };
    use towfish_opt::problem::bounds::HORIZON_S;
    if let Err(reason) = bound.check(magnitude) {
        return Err(bad(flag, text, &format!("{quantity} {reason}")));
    }
    if !(0.0..=HORIZON_S.hi).contains(&start) {
        return Err(bad(
            flag,
            text,
            &format!("start must be in [0, {:e}] s", HORIZON_S.hi),
        ));
    }
    Ok((magnitude, start))
}

fn parse_step(text: &str) -> Result<DisturbanceStep, CliError> {
    use towfish_opt::problem::bounds::MOMENT_NM;
    let (magnitude, start) = parse_at("--disturbance", text, "moment", "MOMENT_NM", &MOMENT_NM)?;
    Ok(DisturbanceStep { magnitude, start })
}

/// `simulate`'s changes to the scenarios, each value checked naming its flag.
fn overrides(a: &SimulateArgs) -> Result<ScenarioOverrides, CliError> {
    let (kp, kd, ki) = (
        checked("--kp", a.kp, true)?,
        checked("--kd", a.kd, true)?,
        checked("--ki", a.ki, true)?,
    );
    let steps = a
        .disturbances
        .iter()
        .map(|s| parse_step(s))
        .collect::<Result<Vec<_>, _>>()?;
    Ok(ScenarioOverrides {
        r_cx: super::finite_flag("--rcx", a.rcx)?,
        x_g: super::finite_flag("--xg", a.xg)?,
        mode: a.mode.map(|m| match m {
            ModeArg::Held => ModeOverride::PitchPlane(TranslationMode::Held),
            ModeArg::Heave => ModeOverride::PitchPlane(TranslationMode::Heave),
            ModeArg::Free => ModeOverride::PitchPlane(TranslationMode::Free),
            ModeArg::SixDof => ModeOverride::SixDof,
        }),
        lateral: a.six_dof.overrides()?,
        initial_trim: a.initial.map(|i| matches!(i, InitialArg::Trim)),
        disturbances: (!steps.is_empty()).then_some(steps),
        kp,
        kd,
        ki,
        anti_windup: a.anti_windup,
        time_constant: checked("--time-constant", a.time_constant, false)?,
        rate_limit: checked("--rate-limit", a.rate_limit, false)?.map(f64::to_radians),
        horizon: checked("--horizon", a.horizon, false)?,
        dt: checked("--dt", a.dt, false)?,
        cable_model: a.cable_model.map(|m| match m {
            CableModelArg::Lumped => towfish_opt::model::CableModel::Lumped,
            CableModelArg::Condensed => towfish_opt::model::CableModel::Condensed,
        }),
    })
}

/// The scenarios to run with the flags' overrides applied, by kind: the constant-tow-force
/// ones, the cable runs (`mode = "cable"`, MODEL.md §10) and the six-degree-of-freedom runs
/// (`mode = "6dof"` or `--mode 6dof`, MODEL.md §11), each in the problem's (or the flags')
/// order.
fn scenarios(p: &Problem, a: &SimulateArgs) -> Result<ByKind, CliError> {
    let mut list = select_scenarios(p, &a.scenarios).map_err(|u| {
        bad(
            "--scenario",
            &u.name,
            &format!("no such scenario (known: {})", u.known),
        )
    })?;
    override_scenarios(&mut list, &overrides(a)?).map_err(|e| match e {
        OverrideError::CableHasNoSixDofForm { scenario } => bad(
            "--mode",
            "6dof",
            &format!(
                "scenario {scenario} is a cable run (mode = \"cable\", MODEL.md §10), which has no \
                 6-DOF form: select the others with --scenario"
            ),
        ),
        OverrideError::LateralWithoutSixDof { selected } => {
            let (flag, value) = a.six_dof.given().into_iter().next().unwrap_or_default();
            bad(
                flag,
                value,
                &format!(
                    "acts on 6-DOF runs only: give --mode 6dof or select a mode = \"6dof\" \
                     scenario (selected: {selected})"
                ),
            )
        }
    })?;
    check_bounds(a)?;
    for s in &list {
        check_runnable(p, s, a.csv.as_ref().map(|_| a.csv_interval)).map_err(|e| match e {
            RunnableError::Grid(e) => grid_error(e),
            RunnableError::MassMatrix { scenario, error } => {
                // The file's own scenarios were checked when it was read: the flags did it.
                let reason = format!("scenario {scenario}: {error}");
                match a.xg {
                    Some(x) => bad("--xg", Num(x), &reason),
                    None => bad("--mode", error.mode.name(), &reason),
                }
            }
        })?;
    }
    let list = ByKind::of(list);
    if let Some(path) = &a.csv
        && let [first @ .., last] = &list.present()[..]
        && !first.is_empty()
    {
        return Err(bad(
            "--csv",
            path.display(),
            &format!(
                "the selection mixes {} and {last}, whose CSV columns differ: select one kind \
                 with --scenario",
                first.join(", ")
            ),
        ));
    }
    if let Some(path) = &a.cable_csv
        && list.cable.is_empty()
    {
        return Err(bad(
            "--cable-csv",
            path.display(),
            "no cable run (mode = \"cable\") is selected",
        ));
    }
    Ok(list)
}

/// The flags lie inside the problem files' plausibility bounds (docs/problem-file.md),
/// naming the flag.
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

/// A [`towfish_opt::analysis::check_grid`] error naming the flags (the file's own values were checked when it was
/// read).
fn grid_error(e: GridError) -> CliError {
    let flag = match e.field {
        GridField::Horizon => "--horizon",
        GridField::Disturbance => "--disturbance or --horizon",
        GridField::LateralStep => "--roll-moment, --yaw-moment, --side-force or --horizon",
        GridField::SampleInterval => "--csv-interval",
    };
    bad(flag, e.value, &e.reason)
}

pub fn run(a: SimulateArgs) -> Result<Outcome, CliError> {
    let p = load_problem(&a.problem.path)?;
    for (flag, path) in [("--csv", &a.csv), ("--cable-csv", &a.cable_csv)] {
        if let Some(path) = path {
            super::refuse_overwriting_inputs(&a.problem.path, &p, flag, path, OutputKind::File)?;
        }
    }
    if let (Some(c), Some(n)) = (&a.csv, &a.cable_csv)
        && c == n
    {
        return Err(bad(
            "--cable-csv",
            n.display(),
            "is the --csv file too: give each its own file",
        ));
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
    let runs: Vec<ScenarioRun> = run_scenarios(&p, &list.pitch_plane, &opts)
        .into_iter()
        .zip(&list.pitch_plane)
        .map(|(r, s)| {
            r.map_err(|source| CliError::Simulation {
                scenario: s.name.clone(),
                source,
            })
        })
        .collect::<Result<_, _>>()?;
    let six: Vec<SixDofRun> = run_six_dof_scenarios(&p, &list.six_dof, &opts)
        .into_iter()
        .zip(&list.six_dof)
        .map(|(r, s)| {
            r.map_err(|source| CliError::Simulation {
                scenario: s.name.clone(),
                source,
            })
        })
        .collect::<Result<_, _>>()?;
    let sea = cable_runs(&p, &a, &list.cable, interval)?;
    let sea_refs: Vec<&SeaRun> = sea.iter().collect();
    let write = |path: &PathBuf, text: String| {
        write_atomic(path, text.as_bytes()).map_err(|source| CliError::Output {
            path: path.display().to_string(),
            source,
        })
    };
    if let Some(path) = &a.csv {
        // One kind only (checked in `scenarios`).
        let text = if !list.six_dof.is_empty() {
            six_dof_csv(&six)
        } else if list.pitch_plane.is_empty() {
            sea_csv(&sea_refs)
        } else {
            trajectories_csv(&runs)
        };
        write(path, text)?;
    }
    if let Some(path) = &a.cable_csv {
        write(path, cable_csv(&sea_refs))?;
    }
    let summaries: Vec<SeaRunSummary> = sea.iter().map(SeaRunSummary::of).collect();
    let doc = Output {
        runs: &runs,
        cable_runs: &summaries,
        six_dof_runs: &six,
    };
    super::emit(a.output.json, &doc, || render_all(&runs, &summaries, &six));
    let mut outcome = Outcome::Ok;
    for r in &sea {
        if let CableRunStatus::SlackForGood { since, stopped } = r.status {
            eprintln!(
                "note: scenario {}: the cable went slack at t = {since:.2} s and stayed slack \
                 for {SLACK_FOR_GOOD_S} s; the run stopped at t = {stopped:.2} s (exit 1)",
                r.scenario
            );
            outcome = Outcome::DesignInfeasible;
        }
    }
    Ok(outcome)
}

/// The JSON of `simulate`, whatever the selection: the constant-tow runs under `runs`, the
/// cable runs under `cable_runs`, the 6-DOF runs under `six_dof_runs` (any may be empty), so a
/// script reads one shape.
#[derive(serde::Serialize)]
struct Output<'a> {
    runs: &'a [ScenarioRun],
    cable_runs: &'a [SeaRunSummary],
    six_dof_runs: &'a [SixDofRun],
}

/// Runs the selected cable scenarios (in parallel, in order), keeping the samples the CSV
/// needs (every `--csv-interval`) and the node positions `--cable-csv` needs.
fn cable_runs(
    p: &Problem,
    a: &SimulateArgs,
    list: &[ScenarioSpec],
    interval: Option<f64>,
) -> Result<Vec<SeaRun>, CliError> {
    let per_dt = |s: &ScenarioSpec, x: f64| ((x / s.dt).round() as usize).max(1);
    let each: Vec<(&ScenarioSpec, SeaRunOptions)> = list
        .iter()
        .map(|s| {
            let opts = SeaRunOptions {
                stride: match (&a.csv, interval) {
                    (Some(_), Some(i)) => per_dt(s, i),
                    _ => 0,
                },
                snapshot_stride: match &a.cable_csv {
                    Some(_) => a.cable_every.unwrap_or_else(|| per_dt(s, 1.0)),
                    None => 0,
                },
            };
            (s, opts)
        })
        .collect();
    run_cable_scenarios_each(p, &each)
        .into_iter()
        .zip(list)
        .map(|(r, s)| {
            r.map_err(|source| CliError::CableRun {
                scenario: s.name.clone(),
                source,
            })
        })
        .collect()
}

fn render(runs: &[ScenarioRun]) -> String {
    let t = Table::from_data(tables::scenarios_table(runs));
    let band = runs.first().map_or(0.1, |r| r.metrics.band_deg);
    format!(
        "Settling time t_s: after the last disturbance step, into |theta - theta_d| <= {band} deg for the rest of the horizon.\n{}",
        t.render()
    )
}

/// The constant-tow table (if any run, or no run of another kind), the cable runs' table and
/// the 6-DOF runs' table (each if any).
fn render_all(runs: &[ScenarioRun], sea: &[SeaRunSummary], six: &[SixDofRun]) -> String {
    let mut parts = Vec::new();
    if !runs.is_empty() || (sea.is_empty() && six.is_empty()) {
        parts.push(render(runs));
    }
    if !sea.is_empty() {
        let warmup = sea.first().map_or(0.0, |r| r.warmup_s);
        let seeds = if sea.iter().any(|r| r.spread.is_some()) {
            " A run over several seeds (the sea state's seed and the next ones, random amplitudes) gives each statistic as mean ± standard error over them, its tensions the range over all of them; its CSV rows are the first seed's."
        } else {
            ""
        };
        let condensed: String = sea
            .iter()
            .filter_map(|r| {
                r.condensed.as_ref().map(|c| {
                    format!(
                        "\n{} on the condensed cable (MODEL.md §10.1): r = {} of {} states, fastest kept mode {:.1} 1/s; towing-point force response within {:.1} % of the lumped line's over 0–{:.2} rad/s (the best the slow modes reach: {:.1} %).",
                        r.header.name,
                        c.order,
                        c.full_order,
                        c.fastest_kept_per_s,
                        100.0 * c.frequency_error,
                        c.band_radps,
                        100.0 * c.frequency_error_floor
                    )
                })
            })
            .collect();
        parts.push(format!(
            "Cable runs (MODEL.md §10): statistics after the warm-up ({warmup} s); tensions min–max at the towfish's towing point and the ship's tow point.{seeds}{condensed}\n{}",
            Table::from_data(tables::sea_table(sea, false)).render()
        ));
    }
    if !six.is_empty() {
        let band = six.first().map_or(0.1, |r| r.roll.band_deg);
        parts.push(format!(
            "6-DOF runs (MODEL.md §11): t_s after the last step of any kind, into |theta - theta_d| and |phi - phi_d| <= {band} deg for the rest of the horizon; phi RMS from that step on; roll mode of the loop linearised about its trim.\n{}",
            Table::from_data(six_dof_tables::six_dof_table(six)).render()
        ));
    }
    parts.join("\n")
}
