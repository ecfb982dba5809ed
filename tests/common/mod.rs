//! Shared fixtures for the integration tests.
#![allow(dead_code)]

use std::path::PathBuf;
use std::process::{Command, Output};

use towfish_opt::problem::{self, KIM2020_TOML, Problem};

/// The paper's problem (built in).
pub fn kim2020() -> Problem {
    problem::kim2020()
}

/// The paper's problem file text with one substring replaced (must occur).
pub fn kim2020_edited(from: &str, to: &str) -> String {
    assert!(
        KIM2020_TOML.contains(from),
        "fixture edit: {from:?} not in kim2020.toml"
    );
    KIM2020_TOML.replacen(from, to, 1)
}

/// Write `text` to a fresh temporary file and return its directory guard and path.
pub fn temp_problem(text: &str) -> (tempfile::TempDir, PathBuf) {
    let dir = tempfile::tempdir().expect("temp dir");
    let path = dir.path().join("problem.toml");
    std::fs::write(&path, text).expect("write problem");
    (dir, path)
}

/// Run the built binary.
pub fn cli(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_towfish-opt"))
        .args(args)
        .output()
        .expect("run towfish-opt")
}

pub fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

pub fn stdout(o: &Output) -> String {
    String::from_utf8_lossy(&o.stdout).into_owned()
}

/// |a − b| ≤ tol, with a message.
#[track_caller]
pub fn assert_close(what: &str, got: f64, want: f64, tol: f64) {
    assert!(
        (got - want).abs() <= tol,
        "{what}: got {got}, want {want} ± {tol}"
    );
}
