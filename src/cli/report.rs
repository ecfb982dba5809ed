//! `towfish-opt report`: the whole design report into a directory.

use std::path::PathBuf;

use clap::Args;
use towfish_opt::design::DesignRecord;
use towfish_opt::design_map::{DEFAULT_GRID, Grid, GridError};
use towfish_opt::paths::OutputKind;
use towfish_opt::report::{ReportOptions, check_destination, generate_from, generate_with, write};
use towfish_opt::tuning::Silent;

use super::args::{ProblemArg, RunArgs};
use super::{CliError, Outcome};

#[derive(Args, Debug)]
#[command(mut_arg("threads", |a| a.help(
    "Worker threads (default: all cores). The report is the same for any number"
)))]
pub struct ReportArgs {
    #[command(flatten)]
    problem: ProblemArg,
    /// Output directory (default: results/<problem name>/). Replaced atomically; refused if it
    /// holds files a report does not write or the problem file (at any depth).
    #[arg(long, value_name = "DIR")]
    out: Option<PathBuf>,
    #[command(flatten)]
    run: RunArgs,
    /// Render this design record (`design --json`, or a report's `summary.json` `design`)
    /// instead of running the design: its answer as it is, the illustrating analyses
    /// recomputed for its configuration. PROBLEM must be the file it was made from.
    #[arg(long, value_name = "DESIGN.json", conflicts_with = "seed")]
    from: Option<PathBuf>,
    /// Points per axis of the dynamic map (the tuned gains over the placement box).
    #[arg(long, value_name = "N", default_value_t = DEFAULT_GRID, allow_negative_numbers = true,
          value_parser = super::whole_number::<usize, 0>)]
    map_grid: usize,
}

/// `--map-grid` checked before any work: a size the map's grid accepts.
fn check_map_grid(p: &towfish_opt::problem::Problem, n: usize) -> Result<(), CliError> {
    match Grid::new(&p.placement, n) {
        Err(GridError::Size { n }) => Err(super::map::grid_flag("--map-grid", n)),
        _ => Ok(()),
    }
}

/// The design record in `path`: a `design --json` document, or a `summary.json` holding one
/// under `design`.
fn read_record(path: &std::path::Path) -> Result<DesignRecord, CliError> {
    let bad = |reason: String| CliError::BadFlag {
        flag: "--from",
        value: path.display().to_string(),
        reason,
    };
    let text = std::fs::read_to_string(path).map_err(|e| bad(e.to_string()))?;
    let v: serde_json::Value =
        serde_json::from_str(&text).map_err(|e| bad(format!("not JSON: {e}")))?;
    let v = match v.get("design") {
        Some(d) if v.get("problem_sha256").is_some() && v.get("verdicts").is_none() => d.clone(),
        _ => v,
    };
    serde_json::from_value(v).map_err(|e| bad(format!("not a design record: {e}")))
}

pub fn run(a: ReportArgs) -> Result<Outcome, CliError> {
    let (p, source) = super::load_problem_text(&a.problem.path)?;
    let dir = a
        .out
        .unwrap_or_else(|| PathBuf::from("results").join(&p.name));
    super::refuse_overwriting_inputs(&a.problem.path, &p, "--out", &dir, OutputKind::Directory)?;
    check_destination(&dir)?;
    check_map_grid(&p, a.map_grid)?;
    let pool = super::thread_pool(a.run.threads)?;
    let options = ReportOptions {
        seed: a.run.seed,
        map_grid: a.map_grid,
    };
    let report = match &a.from {
        None => pool.install(|| generate_with(&p, &source, &options, &Silent))?,
        Some(path) => {
            let record = read_record(path)?;
            pool.install(|| generate_from(&p, &source, &record, a.map_grid, &Silent))?
        }
    };
    write(&report, &dir)?;
    println!(
        "wrote {}/report.html, report.md, summary.json{}{} and {} figures",
        dir.display(),
        if report.design_map.is_some() {
            ", design_map.csv"
        } else {
            ""
        },
        if report.summary.roll.cases.is_empty() {
            ""
        } else {
            ", roll_response.csv"
        },
        report.document.figures().len()
    );
    let unmet = report.summary.unmet_requirements();
    if unmet.is_empty() {
        println!("the design meets its requirements");
    } else {
        println!("the design misses its requirements (exit 1):");
        for line in &unmet {
            println!("  {line}");
        }
    }
    println!("open {}", dir.join("report.html").display());
    Ok(if unmet.is_empty() {
        Outcome::Ok
    } else {
        Outcome::DesignInfeasible
    })
}
