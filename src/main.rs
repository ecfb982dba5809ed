//! `towfish-opt`: the command line. `main` only parses flags, dispatches and maps outcomes to
//! exit codes; every analysis lives in the library.

mod cli;

use std::process::ExitCode;

use clap::Parser;

fn main() -> ExitCode {
    let args = cli::Cli::parse();
    match cli::run(args) {
        Ok(outcome) => outcome.exit_code(),
        Err(e) => {
            // Every message already carries its cause (file, key, value, reason).
            eprintln!("towfish-opt: {e}");
            e.exit_code()
        }
    }
}
