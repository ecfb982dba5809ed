//! `towfish-opt tune-gains`: robust settling-time-optimal PID gains.

use std::io::IsTerminal;
use std::path::PathBuf;

use clap::Args;
use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use towfish_opt::atomic::write_atomic;
use towfish_opt::paths::OutputKind;
use towfish_opt::problem::with_gains;
use towfish_opt::tuning::{GainsReport, Progress, TuneReport, tune_problem};

use super::table::Table;
use super::{CliError, Outcome, load_problem_text};
use towfish_opt::report::tables;

#[derive(Args, Debug)]
pub struct TuneArgs {
    /// Problem file (TOML); the built-in paper problem (kim2020) when omitted.
    problem: Option<PathBuf>,
    /// Seed of the particle swarm (default: the file's tuning.seed).
    #[arg(long, allow_negative_numbers = true, value_parser = super::whole_number::<u64, 0>)]
    seed: Option<u64>,
    /// Worker threads (default: all cores). The result is the same for any number.
    #[arg(long, allow_negative_numbers = true, value_parser = super::whole_number::<usize, 1>)]
    threads: Option<usize>,
    /// No progress bar.
    #[arg(long)]
    quiet: bool,
    /// Print one JSON document instead of tables.
    #[arg(long)]
    json: bool,
    /// Write a copy of the problem file with the tuned gains in [controller] to FILE.
    #[arg(long, value_name = "FILE")]
    write_gains: Option<PathBuf>,
}

/// An indicatif bar on stderr, fed by the search's progress.
struct Bar(ProgressBar);

impl Progress for Bar {
    fn step(&self, phase: &'static str, step: u64, best: f64) {
        self.0.set_position(step);
        self.0
            .set_message(format!("{phase}: best worst-case cost {best:.3}"));
    }
}

pub fn run(a: TuneArgs) -> Result<Outcome, CliError> {
    let (p, text) = load_problem_text(&a.problem)?;
    if let Some(out) = &a.write_gains {
        super::refuse_overwriting_inputs(&a.problem, &p, "--write-gains", out, OutputKind::File)?;
        // The copy must be a valid problem where it is written (a relative foil table is
        // looked up from there): find out before tuning, not after.
        edited_copy(&text, &p.controller, out)?;
    }
    let spec = p.tuning.as_ref().ok_or(CliError::NoTuning)?;
    let steps = towfish_opt::tuning::progress_steps(spec);
    let bar = ProgressBar::with_draw_target(
        Some(steps),
        if a.quiet || !std::io::stderr().is_terminal() {
            ProgressDrawTarget::hidden()
        } else {
            ProgressDrawTarget::stderr()
        },
    );
    bar.set_style(
        ProgressStyle::with_template(
            "{spinner} tune-gains [{bar:30}] {pos}/{len} {msg} ({elapsed})",
        )
        .expect("template")
        .progress_chars("=> "),
    );
    let progress = Bar(bar);
    let pool = super::thread_pool(a.threads)?;
    let report = pool.install(|| tune_problem(&p, a.seed, &progress))?;
    progress.0.finish_and_clear();
    if let Some(out) = &a.write_gains {
        let t = &report.tuned;
        let tuned = towfish_opt::model::Controller {
            kp: t.kp,
            kd: t.kd,
            ki: t.ki,
            ..p.controller.clone()
        };
        let edited = edited_copy(&text, &tuned, out)?;
        write_atomic(out, edited.as_bytes()).map_err(|source| CliError::Output {
            path: out.display().to_string(),
            source,
        })?;
    }
    super::emit(a.json, &report, || render(&report));
    Ok(if report.tuned.worst_settling_time_s.is_some() {
        Outcome::Ok
    } else {
        Outcome::DesignInfeasible
    })
}

/// The problem text with `c`'s gains, validated as a file at `out`.
fn edited_copy(
    text: &str,
    c: &towfish_opt::model::Controller,
    out: &std::path::Path,
) -> Result<String, CliError> {
    let base = out.parent().filter(|d| !d.as_os_str().is_empty());
    with_gains(text, c.kp, c.kd, c.ki, base).map_err(|e| CliError::BadFlag {
        flag: "--write-gains",
        value: out.display().to_string(),
        reason: e,
    })
}

fn render(r: &TuneReport) -> String {
    let t = &r.tuned;
    let mut out = format!(
        "Tuned gains: K_p = {:.4}, K_d = {:.4}, K_i = {:.4} (swarm seed {}, {} scenarios, {} candidates, {} simulations)\n",
        t.kp, t.kd, t.ki, r.seed, r.scenario_count, r.evaluations, r.simulations
    );
    out.push_str(&format!(
        "worst-case settling time: tuned {}, paper ({}, {}, {}) {}\n\n",
        worst(t),
        r.paper.kp,
        r.paper.kd,
        r.paper.ki,
        worst(&r.paper)
    ));
    let table = Table::from_data(tables::tuning_table(r));
    out.push_str(&table.render());
    out
}

fn worst(g: &GainsReport) -> String {
    match g.worst_settling_time_s {
        Some(t) => format!("{t:.3} s"),
        None => format!(
            "not settled ({} of {} settle)",
            g.settled,
            g.scenarios.len()
        ),
    }
}
