//! Flags, dispatch, exit codes. No physics here.

mod args;
mod design;
mod map;
mod place;
mod progress;
mod report;
mod simulate;
mod six_dof_flags;
mod table;
mod tow;
mod tune;

use std::path::{Path, PathBuf};
use std::process::ExitCode;

use clap::{Parser, Subcommand};
use towfish_opt::paths::{Input, OutputKind, OverwriteError, refuse_overwrite};
use towfish_opt::placement::PlacementError;
use towfish_opt::problem::{self, KIM2020_TOML, Problem, ProblemError};

/// Exit codes (documented in docs/cli.md, "Exit codes").
pub mod exit {
    /// The analysis ran and the design meets its requirements.
    pub const OK: u8 = 0;
    /// The analysis ran and the answer is negative: an infeasible envelope or a margin below
    /// the required one.
    pub const DESIGN_INFEASIBLE: u8 = 1;
    /// Bad input: problem file (syntax, unknown or missing key, bad value), flags, or an output
    /// path that would overwrite an input.
    pub const BAD_INPUT: u8 = 2;
    /// A solver or integrator failed (a clarabel status other than solved, ...).
    pub const SOLVER_FAILURE: u8 = 3;
    /// An output file could not be written.
    pub const OUTPUT_FAILURE: u8 = 4;
}

#[derive(Parser, Debug)]
#[command(
    name = "towfish-opt",
    version,
    about = "Towing-point / CG placement, pitch-control simulation and PID tuning for towed sonar vehicles"
)]
pub struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand, Debug)]
enum Command {
    /// Static moment balance: analytic limits, case table, max-margin placement, elevator size.
    Place(place::PlaceArgs),
    /// Closed-loop pitch dynamics with PID control: the problem's scenarios, metrics, stability.
    Simulate(Box<simulate::SimulateArgs>),
    /// Robust PID gains minimising the worst-case settling time after a pitching disturbance.
    TuneGains(tune::TuneArgs),
    /// The design report (HTML and Markdown with SVG figures) from placement, scenarios and tuning.
    Report(report::ReportArgs),
    /// The tow cable, quasi-static: towing depth, layback and tensions from speed and cable out.
    Tow(tow::TowArgs),
    /// The dynamic design map: worst settling time (or pitch RMS) at every point of the
    /// placement box with one gain set.
    Map(map::MapArgs),
    /// One recommended towfish (placement, elevator area, gains, roll gains) verified against
    /// the problem's [requirements], with a verdict table; exit 1 when it misses any.
    Design(design::DesignArgs),
}

/// How a successful run ended.
pub enum Outcome {
    Ok,
    DesignInfeasible,
    /// The output was written but every run behind the answer failed (`map`).
    SolverFailure,
}

impl Outcome {
    pub fn exit_code(&self) -> ExitCode {
        ExitCode::from(match self {
            Outcome::Ok => exit::OK,
            Outcome::DesignInfeasible => exit::DESIGN_INFEASIBLE,
            Outcome::SolverFailure => exit::SOLVER_FAILURE,
        })
    }
}

#[derive(Debug, thiserror::Error)]
pub enum CliError {
    #[error(transparent)]
    Problem(#[from] ProblemError),
    #[error("{flag} = {value}: {reason}")]
    BadFlag {
        flag: &'static str,
        value: String,
        reason: String,
    },
    #[error(transparent)]
    Overwrite(#[from] OverwriteError),
    #[error(transparent)]
    Placement(#[from] PlacementError),
    #[error("scenario {scenario}: {source}")]
    Simulation {
        scenario: String,
        source: towfish_opt::dynamics::SimError,
    },
    #[error("scenario {scenario}: {source}")]
    CableRun {
        scenario: String,
        source: towfish_opt::seakeeping::CableRunError,
    },
    #[error("the problem has no [tuning] section: tune-gains needs gain bounds and a scenario set")]
    NoTuning,
    #[error(
        "place --sea needs [tuning] and a sea set: [[sea_state]]s and [cable] axial_stiffness_n"
    )]
    PlaceSeaNeeds,
    #[error(transparent)]
    Tune(#[from] towfish_opt::tuning::TuneError),
    #[error(transparent)]
    Report(#[from] towfish_opt::report::ReportError),
    #[error(transparent)]
    Tow(#[from] towfish_opt::analysis::TowError),
    #[error(transparent)]
    Map(#[from] towfish_opt::design_map::MapError),
    #[error(transparent)]
    Design(#[from] towfish_opt::design::DesignError),
    #[error("cannot write {path}: {source}")]
    Output {
        path: String,
        source: std::io::Error,
    },
}

impl CliError {
    pub fn exit_code(&self) -> ExitCode {
        use towfish_opt::report::ReportError;
        ExitCode::from(match self {
            CliError::Problem(_)
            | CliError::BadFlag { .. }
            | CliError::NoTuning
            | CliError::PlaceSeaNeeds
            | CliError::Overwrite(_) => exit::BAD_INPUT,
            CliError::Tune(e) | CliError::Report(ReportError::Tune(e)) => tune_exit(e),
            CliError::Placement(_) | CliError::Report(ReportError::Placement(_)) => {
                exit::SOLVER_FAILURE
            }
            CliError::Simulation { source, .. }
            | CliError::Report(ReportError::Simulation { source, .. }) => sim_exit(source),
            CliError::CableRun { source, .. }
            | CliError::Report(ReportError::Sea { source, .. }) => cable_exit(source),
            CliError::Output { .. } | CliError::Report(ReportError::Io { .. }) => {
                exit::OUTPUT_FAILURE
            }
            CliError::Report(
                ReportError::ForeignDirectory { .. } | ReportError::NotADirectory { .. },
            ) => exit::BAD_INPUT,
            CliError::Report(ReportError::Figure(_)) => exit::SOLVER_FAILURE,
            CliError::Tow(e) | CliError::Report(ReportError::Tow(e)) if tow::is_bad_input(e) => {
                exit::BAD_INPUT
            }
            CliError::Tow(_) | CliError::Report(ReportError::Tow(_)) => exit::SOLVER_FAILURE,
            CliError::Map(e) | CliError::Report(ReportError::Map(e)) => map_exit(e),
            CliError::Design(e) | CliError::Report(ReportError::Design(e)) => design_exit(e),
        })
    }
}

/// Exit code of a simulation error: bad set-up is bad input, an infeasible trim a negative
/// answer, anything else (a non-finite state, ...) a failure.
fn sim_exit(e: &towfish_opt::dynamics::SimError) -> u8 {
    use towfish_opt::dynamics::SimError;
    match e {
        SimError::InvalidSetup { .. }
        | SimError::RateLimitWithoutLag { .. }
        | SimError::TrimWithoutIntegral { .. } => exit::BAD_INPUT,
        SimError::TrimInfeasible { .. }
        | SimError::TrimBeyondStall { .. }
        | SimError::NoTrim { .. } => exit::DESIGN_INFEASIBLE,
        _ => exit::SOLVER_FAILURE,
    }
}

/// Exit code of a cable run's error: its simulation set-up as [`sim_exit`], an invalid run
/// (no axial stiffness, a warm-up past the horizon, a steady tow that leaves the cable slack,
/// too many sub-steps) bad input, a failed quasi-static start or a non-finite state a failure.
fn cable_exit(e: &towfish_opt::seakeeping::CableRunError) -> u8 {
    use towfish_opt::seakeeping::CableRunError;
    match e {
        CableRunError::Sim(s) => sim_exit(s),
        CableRunError::Invalid(_) => exit::BAD_INPUT,
        CableRunError::Cable(_) | CableRunError::NonFinite { .. } => exit::SOLVER_FAILURE,
    }
}

/// Exit code of a design error: as the analysis it came from.
fn design_exit(e: &towfish_opt::design::DesignError) -> u8 {
    use towfish_opt::design::DesignError;
    match e {
        DesignError::Placement(_) => exit::SOLVER_FAILURE,
        DesignError::Tune(e) => tune_exit(e),
        DesignError::Tow(e) if tow::is_bad_input(e) => exit::BAD_INPUT,
        DesignError::Tow(_) => exit::SOLVER_FAILURE,
        DesignError::Map(e) => map_exit(e),
        DesignError::Edit(_) => exit::BAD_INPUT,
        DesignError::Simulation { source, .. } => sim_exit(source),
        DesignError::OtherProblem { .. } | DesignError::OtherVersion { .. } => exit::BAD_INPUT,
    }
}

/// Exit code of a tuning error.
fn tune_exit(e: &towfish_opt::tuning::TuneError) -> u8 {
    use towfish_opt::tuning::TuneError;
    match e {
        TuneError::StaticallyInfeasible { .. } => exit::DESIGN_INFEASIBLE,
        TuneError::Simulation { source, .. } => sim_exit(source),
        TuneError::Sea { source, .. } => cable_exit(source),
        TuneError::Search { .. } | TuneError::Placement(_) => exit::SOLVER_FAILURE,
        TuneError::NoSeaSet
        | TuneError::NoSpec
        | TuneError::UnknownPoint { .. }
        | TuneError::UnknownCondition { .. }
        | TuneError::MissingMaxMargin
        | TuneError::NoRollAuthority { .. } => exit::BAD_INPUT,
    }
}

/// Exit code of a design-map error: a bad grid or gains are bad input, a tune's error as
/// [`tune_exit`].
fn map_exit(e: &towfish_opt::design_map::MapError) -> u8 {
    use towfish_opt::design_map::MapError;
    match e {
        MapError::Grid(_) | MapError::BadGain { .. } | MapError::NoSeaSet => exit::BAD_INPUT,
        MapError::Tune(t) => tune_exit(t),
    }
}

/// The problem at `path`, or the built-in paper problem.
fn load_problem(path: &Option<PathBuf>) -> Result<Problem, CliError> {
    Ok(load_problem_text(path)?.0)
}

/// The problem at `path` with its file text, or the built-in paper problem with its text.
fn load_problem_text(path: &Option<PathBuf>) -> Result<(Problem, String), CliError> {
    Ok(match path {
        Some(p) => problem::load_with_text(p)?,
        None => (problem::kim2020(), KIM2020_TOML.to_string()),
    })
}

/// Refuse an output (`flag` `output`, written as `kind`) that would overwrite the run's input:
/// the problem file, or without one the built-in problem's source file.
fn refuse_overwriting_inputs(
    problem: &Option<PathBuf>,
    loaded: &Problem,
    flag: &'static str,
    output: &Path,
    kind: OutputKind,
) -> Result<(), CliError> {
    let mut inputs = Input::of_problem(problem.as_deref());
    if let Some(foil) = &loaded.foil_source {
        inputs.push(Input {
            path: foil.clone(),
            role: "foil table",
        });
    }
    Ok(refuse_overwrite(&inputs, flag, output, kind)?)
}

/// Print `value` as one JSON document, or the text `render` makes of it.
fn emit<T: serde::Serialize>(json: bool, value: &T, render: impl FnOnce() -> String) {
    if json {
        println!(
            "{}",
            serde_json::to_string_pretty(value).expect("results serialise")
        );
    } else {
        print!("{}", render());
    }
}

/// clap's parser of a whole-number flag of at least `MIN` (negative values reach it too, so
/// `--threads -1` is told the range rather than taken for a flag).
fn whole_number<T: TryFrom<i128>, const MIN: i128>(text: &str) -> Result<T, String> {
    text.trim()
        .parse::<i128>()
        .ok()
        .filter(|v| *v >= MIN)
        .and_then(|v| T::try_from(v).ok())
        .ok_or_else(|| format!("must be a whole number >= {MIN}"))
}

/// A rayon pool of `threads` workers (all cores when `None`; at least 1, see [`whole_number`]).
fn thread_pool(threads: Option<usize>) -> Result<rayon::ThreadPool, CliError> {
    let mut builder = rayon::ThreadPoolBuilder::new();
    if let Some(n) = threads {
        builder = builder.num_threads(n);
    }
    builder.build().map_err(|e| CliError::BadFlag {
        flag: "--threads",
        value: format!("{threads:?}"),
        reason: e.to_string(),
    })
}

/// A flag value inside its plausibility bound (docs/problem-file.md, "Plausibility bounds"),
/// or a message naming the flag and the bound.
fn bounded_flag(
    flag: &'static str,
    v: Option<f64>,
    bound: &problem::bounds::Bound,
) -> Result<Option<f64>, CliError> {
    match v {
        Some(x) => bound
            .check(x)
            .map(Some)
            .map_err(|reason| CliError::BadFlag {
                flag,
                value: problem::bounds::Num(x).to_string(),
                reason,
            }),
        None => Ok(None),
    }
}

/// A finite flag value, or a message naming the flag.
fn finite_flag(flag: &'static str, v: Option<f64>) -> Result<Option<f64>, CliError> {
    match v {
        Some(x) if !x.is_finite() => Err(CliError::BadFlag {
            flag,
            value: x.to_string(),
            reason: "must be a finite number".into(),
        }),
        other => Ok(other),
    }
}

pub fn run(cli: Cli) -> Result<Outcome, CliError> {
    match cli.command {
        Command::Place(a) => place::run(a),
        Command::Simulate(a) => simulate::run(*a),
        Command::TuneGains(a) => tune::run(a),
        Command::Report(a) => report::run(a),
        Command::Tow(a) => tow::run(a),
        Command::Map(a) => map::run(a),
        Command::Design(a) => design::run(a),
    }
}
