//! Fixtures of the `tow` tests: problem files with a given `[cable]`, and the binary's `tow`
//! run as text or JSON.
#![allow(dead_code)]

use super::{assert_close, cli, stderr, stdout, temp_problem};
use serde_json::Value;
use std::path::Path;
use towfish_opt::problem::KIM2020_TOML;

/// The cable of the MODEL.md section 9 table: C_t = 0, inextensible, 300 m out.
pub const CT0: &str = "[cable]\ndiameter_m = 0.017\nmass_kgpm = 1.1\ntangential_drag_coefficient = 0.0\nlength_m = 300.0\n";

/// The built-in file with `cable` in place of its [cable] table ("" for none), written to a
/// temporary file.
pub fn problem_with(cable: &str) -> (tempfile::TempDir, std::path::PathBuf) {
    let head = &KIM2020_TOML[..KIM2020_TOML.find("[cable]").expect("kim2020 has [cable]")];
    temp_problem(&format!("{head}{cable}"))
}

/// Run `tow [problem] args...` (`args` split at spaces); (exit code, stdout, stderr).
pub fn tow(problem: Option<&Path>, args: &str) -> (i32, String, String) {
    let mut all = vec!["tow"];
    all.extend(problem.map(|p| p.to_str().unwrap()));
    all.extend(args.split_whitespace());
    let out = cli(&all);
    (
        out.status.code().expect("exit code"),
        stdout(&out),
        stderr(&out),
    )
}

/// `tow [problem] args... --json`; (exit code, its points, the document).
#[track_caller]
pub fn tow_json(problem: Option<&Path>, args: &str) -> (i32, Vec<Value>, Value) {
    let (code, out, err) = tow(problem, &format!("{args} --json"));
    let v: Value = serde_json::from_str(&out).unwrap_or_else(|e| panic!("{e}: {out} / {err}"));
    (code, v["points"].as_array().expect("points").clone(), v)
}

pub fn num(p: &Value, key: &str) -> f64 {
    p[key].as_f64().unwrap_or_else(|| panic!("{key} in {p}"))
}

/// `p[key]` is `want` ± `tol`.
#[track_caller]
pub fn close(p: &Value, key: &str, want: f64, tol: f64) {
    assert_close(key, num(p, key), want, tol);
}

pub fn note(p: &Value) -> &str {
    p["note"].as_str().unwrap_or_default()
}

#[track_caller]
pub fn has(text: &str, needle: &str) {
    assert!(text.contains(needle), "want `{needle}` in {text}");
}

/// Exit 2, `needle` in stderr, nothing on stdout.
#[track_caller]
pub fn bad_input(problem: Option<&Path>, args: &str, needle: &str) {
    let (code, out, err) = tow(problem, args);
    assert_eq!(code, 2, "{args}: {err}");
    assert!(err.contains(needle), "{args}: want `{needle}` in {err}");
    assert!(out.is_empty(), "{args}: {out}");
}
