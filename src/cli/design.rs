//! `towfish-opt design`: the recommended configuration and its verdict table.

use std::path::PathBuf;

use clap::Args;
use towfish_opt::atomic::write_atomic;
use towfish_opt::design::{DesignOptions, DesignRecord, design, written_design};
use towfish_opt::design_map::DEFAULT_GRID;
use towfish_opt::paths::OutputKind;
use towfish_opt::report::design as view;
use towfish_opt::tuning::Silent;

use super::args::{OutputArgs, ProblemArg, RunArgs};
use super::table::Table;
use super::{CliError, Outcome};

#[derive(Args, Debug)]
pub struct DesignArgs {
    #[command(flatten)]
    problem: ProblemArg,
    #[command(flatten)]
    run: RunArgs,
    #[command(flatten)]
    output: OutputArgs,
    /// Write a copy of the problem file with the recommended placement, elevator and fin
    /// areas, gains and roll gains to FILE (the copy parses, and `design` on it gives the same
    /// verdicts).
    #[arg(long, value_name = "FILE")]
    write_design: Option<PathBuf>,
}

pub fn run(a: DesignArgs) -> Result<Outcome, CliError> {
    let (p, text) = super::load_problem_text(&a.problem.path)?;
    let base = |out: &std::path::Path| {
        out.parent()
            .filter(|d| !d.as_os_str().is_empty())
            .map(|d| d.to_path_buf())
    };
    if let Some(out) = &a.write_design {
        super::refuse_overwriting_inputs(
            &a.problem.path,
            &p,
            "--write-design",
            out,
            OutputKind::File,
        )?;
        // The copy must land in a directory that exists and be a valid problem there: both
        // found out before any work (a design takes up to a minute).
        if base(out).is_some_and(|d| !d.is_dir()) {
            return Err(CliError::BadFlag {
                flag: "--write-design",
                value: out.display().to_string(),
                reason: "its directory does not exist".into(),
            });
        }
        towfish_opt::problem::with_values(&text, &[], base(out).as_deref()).map_err(|e| {
            CliError::BadFlag {
                flag: "--write-design",
                value: out.display().to_string(),
                reason: e,
            }
        })?;
    }
    let pool = super::thread_pool(a.run.threads)?;
    let opts = DesignOptions {
        seed: a.run.seed,
        map_grid: DEFAULT_GRID,
    };
    let d = pool.install(|| design(&p, &text, &opts, &Silent))?;
    if let Some(out) = &a.write_design {
        let edited = written_design(&text, &d.record, base(out).as_deref())?;
        write_atomic(out, edited.as_bytes()).map_err(|source| CliError::Output {
            path: out.display().to_string(),
            source,
        })?;
    }
    super::emit(a.output.json, &d.record, || render(&d.record));
    Ok(if d.record.meets_requirements {
        Outcome::Ok
    } else {
        Outcome::DesignInfeasible
    })
}

fn render(r: &DesignRecord) -> String {
    let mut out = format!("{}: {}\n\n", r.problem, view::box_title(r));
    out.push_str(&Table::from_data(view::configuration_table(r)).render());
    out.push('\n');
    out.push_str(&Table::from_data(view::verdict_table(r)).render());
    out.push('\n');
    out.push_str("steps:\n");
    for s in &r.steps {
        out.push_str(&format!(
            "  {}: {}. {}.\n",
            s.step.words(),
            s.outcome,
            view::sentence(&s.reason)
        ));
    }
    if !r.risks.is_empty() {
        out.push_str("known risks:\n");
        for k in &r.risks {
            out.push_str(&format!("  {k}\n"));
        }
    }
    out.push_str(&format!("\n{}\n", view::answer_line(r)));
    out
}
