//! `towfish-opt report`: the whole design report into a directory.

use std::path::PathBuf;

use clap::Args;
use towfish_opt::paths::OutputKind;
use towfish_opt::report::{check_destination, generate, write};
use towfish_opt::tuning::Silent;

use super::{CliError, Outcome};

#[derive(Args, Debug)]
pub struct ReportArgs {
    /// Problem file (TOML); the built-in paper problem (kim2020) when omitted.
    problem: Option<PathBuf>,
    /// Output directory (default: results/<problem name>/). Replaced atomically; refused if it
    /// holds files a report does not write or the problem file (at any depth).
    #[arg(long, value_name = "DIR")]
    out: Option<PathBuf>,
    /// Seed of the gain tuning (default: the file's tuning.seed).
    #[arg(long, allow_negative_numbers = true, value_parser = super::whole_number::<u64, 0>)]
    seed: Option<u64>,
    /// Worker threads (default: all cores). The report is the same for any number.
    #[arg(long, allow_negative_numbers = true, value_parser = super::whole_number::<usize, 1>)]
    threads: Option<usize>,
}

pub fn run(a: ReportArgs) -> Result<Outcome, CliError> {
    let (p, source) = super::load_problem_text(&a.problem)?;
    let dir = a
        .out
        .unwrap_or_else(|| PathBuf::from("results").join(&p.name));
    super::refuse_overwriting_inputs(&a.problem, &p, "--out", &dir, OutputKind::Directory)?;
    check_destination(&dir)?;
    let pool = super::thread_pool(a.threads)?;
    let report = pool.install(|| generate(&p, &source, a.seed, &Silent))?;
    write(&report, &dir)?;
    println!(
        "wrote {}/report.html, report.md, summary.json and {} figures",
        dir.display(),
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
