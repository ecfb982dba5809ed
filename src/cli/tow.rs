//! `towfish-opt tow`: the quasi-static tow cable at the envelope's (or given) speeds and cable
//! lengths, the length for a depth, or the speed for a depth; tables, JSON or CSV.

use std::path::PathBuf;

use clap::Args;
use towfish_opt::analysis::{Solved, TowError, TowReport, TowRequest, tow, tow_csv};
use towfish_opt::atomic::write_atomic;
use towfish_opt::paths::OutputKind;
use towfish_opt::problem::bounds::{self, Bound};
use towfish_opt::report::tables;

use super::args::{OutputArgs, ProblemArg};
use super::table::Table;
use super::{CliError, Outcome, bounded_flag, load_problem};

#[derive(Args, Debug)]
#[command(
    mut_arg("problem", |a| a.help(
        "Problem file (TOML) with a [cable]; the built-in paper problem (kim2020) when omitted"
    )),
    mut_arg("json", |a| a.help("Print one JSON document instead of the table"))
)]
pub struct TowArgs {
    #[command(flatten)]
    problem: ProblemArg,
    /// Ship speed, m/s (repeatable, repeats dropped; default: the envelope's conditions).
    #[arg(long = "speed", value_name = "MPS", allow_hyphen_values = true)]
    speeds: Vec<f64>,
    /// Cable out, m (repeatable, repeats dropped; default: each condition's, else [cable]
    /// length_m).
    #[arg(long = "length", value_name = "M", allow_hyphen_values = true)]
    lengths: Vec<f64>,
    /// Target towing depth below the ship's tow point, m: solve for the cable length (or, with
    /// --length and no --speed, for the speed).
    #[arg(long, value_name = "M", allow_hyphen_values = true)]
    depth: Option<f64>,
    #[command(flatten)]
    output: OutputArgs,
    /// Also write the points as CSV to FILE (atomically).
    #[arg(long, value_name = "FILE")]
    csv: Option<PathBuf>,
}

/// A repeated flag's values with repeats dropped, in the order given.
fn first_of_each(values: Vec<f64>) -> Vec<f64> {
    let mut out: Vec<f64> = Vec::with_capacity(values.len());
    for v in values {
        if !out.contains(&v) {
            out.push(v);
        }
    }
    out
}

/// Every value of a repeated flag inside its bound.
fn bounded_all(flag: &'static str, values: &[f64], bound: &Bound) -> Result<(), CliError> {
    values
        .iter()
        .try_for_each(|&v| bounded_flag(flag, Some(v), bound).map(|_| ()))
}

pub fn run(a: TowArgs) -> Result<Outcome, CliError> {
    let p = load_problem(&a.problem.path)?;
    if let Some(csv) = &a.csv {
        super::refuse_overwriting_inputs(&a.problem.path, &p, "--csv", csv, OutputKind::File)?;
    }
    bounded_all("--speed", &a.speeds, &bounds::SPEED_MPS)?;
    bounded_all("--length", &a.lengths, &bounds::CABLE_LENGTH_M)?;
    let depth = bounded_flag("--depth", a.depth, &bounds::DEPTH_M)?;
    let req = TowRequest {
        speeds: first_of_each(a.speeds),
        lengths: first_of_each(a.lengths),
        depth,
    };
    let report = tow(&p, &req)?;
    if let Some(path) = &a.csv {
        write_atomic(path, tow_csv(&report).as_bytes()).map_err(|source| CliError::Output {
            path: path.display().to_string(),
            source,
        })?;
    }
    super::emit(a.output.json, &report, || render(&report));
    Ok(if report.all_ok() {
        Outcome::Ok
    } else {
        Outcome::DesignInfeasible
    })
}

/// Exit code class of a `tow` error.
pub fn is_bad_input(e: &TowError) -> bool {
    !matches!(e, TowError::Cable(_))
}

fn render(r: &TowReport) -> String {
    let mut out = format!(
        "Problem {} — {}\nCable: {}\n",
        r.problem,
        r.title,
        tables::cable_text(&r.cable)
    );
    out.push_str(&match (r.solved, r.target_depth_m) {
        (Solved::Length, Some(d)) => format!("Cable length for a towing depth of {d} m\n"),
        (Solved::Speed, Some(d)) => format!("Tow speed for a towing depth of {d} m\n"),
        _ => "Towing depth and layback (depth below the ship's tow point)\n".to_string(),
    });
    out.push_str(&Table::from_data(tables::tow_table(r)).render());
    for p in &r.points {
        if let Some(n) = &p.note {
            out.push_str(&format!("note: {n}\n"));
        }
    }
    out
}
