//! The arguments several subcommands share, each declared once here and flattened into the
//! subcommands' argument structs (`#[command(flatten)]`). Where a subcommand's help says more
//! than the wording here (what is the same for any thread count, which table the problem file
//! needs), it rewords that help with `#[command(mut_arg(..))]`: flag, value name and parser stay
//! the one declaration.

use std::path::PathBuf;

use clap::Args;

/// The problem file, positional.
#[derive(Args, Debug)]
pub struct ProblemArg {
    /// Problem file (TOML); the built-in paper problem (kim2020) when omitted.
    #[arg(id = "problem", value_name = "PROBLEM")]
    pub path: Option<PathBuf>,
}

/// The seed and worker threads of a run that searches (tuning, the map, the report).
#[derive(Args, Debug)]
pub struct RunArgs {
    /// Seed of the gain tuning (default: the file's tuning.seed).
    #[arg(long, allow_negative_numbers = true, value_parser = super::whole_number::<u64, 0>)]
    pub seed: Option<u64>,
    /// Worker threads (default: all cores). The result is the same for any number.
    #[arg(long, allow_negative_numbers = true, value_parser = super::whole_number::<usize, 1>)]
    pub threads: Option<usize>,
}

/// `--quiet`.
#[derive(Args, Debug)]
pub struct QuietArg {
    /// No progress bar.
    #[arg(long)]
    pub quiet: bool,
}

/// `--json`.
#[derive(Args, Debug)]
pub struct OutputArgs {
    /// Print one JSON document instead of tables.
    #[arg(long)]
    pub json: bool,
}
