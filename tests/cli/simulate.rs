//! `towfish-opt simulate`: the problem file's scenarios are the reference set-ups, the table /
//! JSON / CSV outputs, flags, exit codes and determinism.

use crate::common;
use common::*;
use towfish_opt::analysis::setup_of;
use towfish_opt::dynamics::simulate;

/// Every kim2020 scenario named like a reference file reproduces it over the reference's span.
#[test]
fn kim2020_scenarios_named_like_references_reproduce_them() {
    let p = kim2020();
    for name in REFERENCE_NAMES {
        let spec = p
            .scenario(name)
            .unwrap_or_else(|| panic!("kim2020 has scenario {name}"));
        let rows = reference(name);
        let span = rows.last().unwrap()[0];
        let interval = rows[1][0] - rows[0][0];
        let setup = setup_of(&p, spec)
            .with_horizon(span)
            .with_output_interval(interval);
        let e = max_errors(&simulate(&setup).expect("runs"), &rows);
        let (theta_tol, delta_tol) = if name == "c_actuator" {
            (5e-3, 5e-3)
        } else {
            (1e-5, 1e-4)
        };
        assert!(
            e[3] <= theta_tol && e[4] <= delta_tol,
            "{name}: |dtheta| {} deg, |ddelta| {} deg",
            e[3],
            e[4]
        );
    }
}

/// The constant-tow runs of `simulate --json` (its `runs`; `cable_runs` beside them is empty
/// for these selections).
fn json(args: &[&str]) -> serde_json::Value {
    let out = cli(args);
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).expect("JSON");
    assert_eq!(v["cable_runs"], serde_json::json!([]), "{args:?}");
    v["runs"].clone()
}

#[test]
fn c_dist50_holds_zero_with_elevator_near_minus_5_7_deg() {
    let v = json(&["simulate", "--scenario", "c_dist50", "--json"]);
    let r = &v[0];
    assert_eq!(r["name"], "c_dist50");
    assert_close(
        "final delta",
        r["metrics"]["final_elevator_deg"].as_f64().unwrap(),
        -5.67,
        0.05,
    );
    assert!(r["metrics"]["final_pitch_deg"].as_f64().unwrap().abs() < 0.05);
    assert_eq!(r["stability"]["status"], "linearised");
    assert_eq!(r["stability"]["stable"], true);
}

#[test]
fn f_dist50_long_sticks_at_1_985_deg_and_has_no_trim() {
    let v = json(&["simulate", "--scenario", "f_dist50_long", "--json"]);
    let m = &v[0]["metrics"];
    assert_close(
        "final theta",
        m["final_pitch_deg"].as_f64().unwrap(),
        1.985,
        1e-3,
    );
    assert_close(
        "final delta",
        m["final_elevator_deg"].as_f64().unwrap(),
        -30.0,
        1e-9,
    );
    assert!(
        m["settling_time_s"].is_null(),
        "not settled is reported as such"
    );
    assert!(m["saturated_time_s"].as_f64().unwrap() > 900.0);
    assert_eq!(v[0]["stability"]["status"], "no_trim");
}

#[test]
fn flags_override_the_scenario() {
    let v = json(&[
        "simulate",
        "--scenario",
        "c_dist50",
        "--rcx",
        "0.05",
        "--xg",
        "0.03",
        "--disturbance",
        "-50@2",
        "--kp",
        "20",
        "--kd",
        "6",
        "--ki",
        "0.5",
        "--horizon",
        "120",
        "--json",
    ]);
    let r = &v[0];
    assert_close("kp", r["kp"].as_f64().unwrap(), 20.0, 0.0);
    assert_close("horizon", r["horizon_s"].as_f64().unwrap(), 120.0, 0.0);
    assert_close(
        "measured from the step",
        r["metrics"]["measured_from_s"].as_f64().unwrap(),
        2.0,
        1e-12,
    );
    // −50 N·m plus the trim moment 11.30 needs δ = +(50 − 11.30)/(323.136/30) = +3.59°.
    assert_close(
        "final delta",
        r["metrics"]["final_elevator_deg"].as_f64().unwrap(),
        (50.0 - 11.30) / (323.136 / 30.0),
        0.02,
    );
}

#[test]
fn csv_has_units_in_the_header_and_matches_the_reference() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("c.csv");
    let out = cli(&[
        "simulate",
        "--scenario",
        "c_dist50",
        "--horizon",
        "60",
        "--csv",
        path.to_str().unwrap(),
    ]);
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    let text = std::fs::read_to_string(&path).unwrap();
    let mut lines = text.lines();
    assert_eq!(lines.next().unwrap(), towfish_opt::analysis::CSV_HEADER);
    let rows = reference("c_dist50");
    let ours: Vec<Vec<f64>> = lines
        .map(|l| l.split(',').skip(1).map(|x| x.parse().unwrap()).collect())
        .collect();
    assert_eq!(ours.len(), rows.len());
    for (a, b) in ours.iter().zip(&rows) {
        assert_close("t", a[0], b[0], 1e-9);
        assert_close("theta", a[4], b[4], 1e-5);
        assert_close("delta", a[5], b[5], 1e-4);
    }
}

#[test]
fn unwritable_csv_exits_4_and_leaves_nothing() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("missing-dir").join("c.csv");
    let out = cli(&[
        "simulate",
        "--scenario",
        "c",
        "--csv",
        path.to_str().unwrap(),
    ]);
    assert_eq!(out.status.code(), Some(4), "{}", stderr(&out));
    assert!(stdout(&out).is_empty());
    assert!(!path.exists());
}

#[test]
fn bad_flags_exit_2_naming_the_flag() {
    for (args, needle) in [
        (
            vec!["simulate", "--scenario", "nope"],
            "--scenario = nope: no such scenario",
        ),
        (
            vec!["simulate", "--disturbance", "fifty"],
            "--disturbance = fifty",
        ),
        (vec!["simulate", "--dt", "0"], "--dt = 0: must be > 0"),
        (vec!["simulate", "--kp", "NaN"], "--kp = NaN"),
        (
            vec!["simulate", "--scenario", "c", "--horizon", "10.005"],
            "horizon",
        ),
        (
            vec!["simulate", "--scenario", "c", "--rate-limit", "20"],
            "rate limit",
        ),
    ] {
        let out = cli(&args);
        assert_eq!(out.status.code(), Some(2), "{args:?}: {}", stderr(&out));
        assert!(stderr(&out).contains(needle), "{args:?}: {}", stderr(&out));
        assert!(stdout(&out).is_empty());
    }
}

#[test]
fn bad_scenario_keys_exit_2_naming_the_key() {
    let base = kim2020_edited(
        "name = \"a_rcx002\"",
        "name = \"a_rcx002\"\ncondition = \"windy\"",
    );
    let (_d, path) = temp_problem(&base);
    let out = cli(&["simulate", path.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(2));
    assert!(
        stderr(&out).contains(
            "scenario[1] (a_rcx002).condition = \"windy\": names no [[envelope]] condition"
        ),
        "{}",
        stderr(&out)
    );
    let text = kim2020_edited("mode = \"heave\"", "mode = \"sideways\"");
    let (_d, path) = temp_problem(&text);
    let out = cli(&["simulate", path.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(2));
    assert!(
        stderr(&out).contains("scenario[11] (c_dist50_heave).mode"),
        "{}",
        stderr(&out)
    );
    let text = kim2020_edited("start_s = 5.0", "start_s = 90.0");
    let (_d, path) = temp_problem(&text);
    let out = cli(&["simulate", path.to_str().unwrap()]);
    assert!(
        stderr(&out).contains(
            "scenario[13] (c_actuator).disturbances[0].start_s = 90: must be in [0, horizon_s)"
        ),
        "{}",
        stderr(&out)
    );
}

#[test]
fn output_is_the_same_whatever_the_thread_count() {
    let run = |threads: &str| {
        std::process::Command::new(env!("CARGO_BIN_EXE_towfish-opt"))
            .args(["simulate", "--json"])
            .env("RAYON_NUM_THREADS", threads)
            .output()
            .unwrap()
            .stdout
    };
    let one = run("1");
    assert!(!one.is_empty());
    assert_eq!(one, run("2"));
}

#[test]
fn adaptive_integrator_flag_matches_the_reference_closer_than_rk4() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("dp.csv");
    let out = cli(&[
        "simulate",
        "--scenario",
        "f_dist50",
        "--rtol",
        "1e-11",
        "--csv",
        path.to_str().unwrap(),
    ]);
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    let text = std::fs::read_to_string(&path).unwrap();
    let rows = reference("f_dist50");
    let mut max_theta: f64 = 0.0;
    for (line, r) in text.lines().skip(1).zip(&rows) {
        let v: Vec<f64> = line
            .split(',')
            .skip(1)
            .map(|x| x.parse().unwrap())
            .collect();
        max_theta = max_theta.max((v[4] - r[4]).abs());
    }
    // RK4 at 0.01 s is within 2e-6 deg here (saturation switches inside steps); the adaptive
    // pair lands on the reference's rounding.
    assert!(max_theta < 1e-7, "max |dtheta| {max_theta} deg");
    let bad = cli(&["simulate", "--rtol", "-1"]);
    assert_eq!(bad.status.code(), Some(2));
}

#[test]
fn gains_too_stiff_for_the_step_are_flagged_and_huge_horizons_refused() {
    let out = cli(&[
        "simulate",
        "--scenario",
        "c",
        "--kp",
        "1e3",
        "--kd",
        "1e3",
        "--fixed-step",
        "--horizon",
        "10",
    ]);
    assert_eq!(out.status.code(), Some(0));
    assert!(
        stdout(&out).contains("TOO STIFF for dt"),
        "{}",
        stdout(&out)
    );
    let out = cli(&[
        "simulate",
        "--scenario",
        "c",
        "--horizon",
        "1e11",
        "--dt",
        "1",
    ]);
    assert_eq!(out.status.code(), Some(2));
    assert!(stderr(&out).contains("--horizon"));
    let out = cli(&["simulate", "--scenario", "c", "--disturbance", "50@2000"]);
    assert_eq!(out.status.code(), Some(2));
    assert!(stderr(&out).contains("starts at or after the horizon"));
}

#[test]
fn csv_naming_the_problem_file_is_refused_and_the_file_kept() {
    let (dir, input) = temp_problem(towfish_opt::problem::KIM2020_TOML);
    let before = std::fs::read(&input).unwrap();
    let link = dir.path().join("victim.csv");
    std::os::unix::fs::symlink(&input, &link).unwrap();
    for out in [&input, &link] {
        let run = cli(&[
            "simulate",
            input.to_str().unwrap(),
            "--scenario",
            "c",
            "--csv",
            out.to_str().unwrap(),
        ]);
        assert_eq!(run.status.code(), Some(2), "{}", stderr(&run));
        let err = stderr(&run);
        assert!(
            err.contains(&format!("--csv {}: is the problem file", out.display())),
            "{err}"
        );
        assert!(stdout(&run).is_empty());
        assert_eq!(std::fs::read(&input).unwrap(), before);
    }
}

#[test]
fn without_problem_the_builtin_source_file_is_never_the_csv() {
    // `--scenario nope` fails after the guard and before any write, so the repository's file
    // is not at risk even if the guard were missing.
    let repo_file = towfish_opt::paths::BUILTIN_PROBLEM_SOURCE;
    let before = std::fs::read(repo_file).unwrap();
    let run = cli(&["simulate", "--scenario", "nope", "--csv", repo_file]);
    assert_eq!(run.status.code(), Some(2), "{}", stderr(&run));
    assert!(
        stderr(&run).contains("is the built-in problem's source file"),
        "{}",
        stderr(&run)
    );
    assert_eq!(std::fs::read(repo_file).unwrap(), before);
}

#[test]
fn negative_flag_values_are_values_and_get_their_range_errors() {
    // Meaningful negatives run.
    let v = json(&[
        "simulate",
        "--scenario",
        "c",
        "--rcx",
        "-0.05",
        "--xg",
        "-3e-2",
        "--disturbance",
        "-50@0",
        "--horizon",
        "5",
        "--json",
    ]);
    assert_eq!(v[0]["r_cx_m"], -0.05);
    assert_eq!(v[0]["x_g_m"], -0.03);
    // A nose-down disturbance: the elevator pushes nose-up (it ends at +2.86 deg after 5 s).
    assert!(v[0]["metrics"]["final_elevator_deg"].as_f64().unwrap() > 2.0);
    let dir = tempfile::tempdir().unwrap();
    let csv = dir.path().join("never.csv");
    // Meaningless ones are told the range, naming the flag.
    for (flag, value, needle) in [
        ("--horizon", "-1", "--horizon = -1: must be > 0"),
        ("--dt", "-0.01", "--dt = -0.01: must be > 0"),
        ("--kp", "-1", "--kp = -1: must be >= 0"),
        ("--kd", "-2", "--kd = -2: must be >= 0"),
        ("--ki", "-3", "--ki = -3: must be >= 0"),
        ("--band", "-0.1", "--band = -0.1: must be in [1e-6, 45] deg"),
        ("--time-constant", "-1", "--time-constant = -1: must be > 0"),
        ("--rate-limit", "-20", "--rate-limit = -20: must be > 0"),
        (
            "--rtol",
            "-1e-9",
            "--rtol = -1e-9: must be in [1e-13, 1e-2]",
        ),
        ("--csv-interval", "-1", "--csv-interval = -1"),
    ] {
        let out = cli(&[
            "simulate",
            "--scenario",
            "c",
            flag,
            value,
            "--csv",
            csv.to_str().unwrap(),
        ]);
        assert_eq!(out.status.code(), Some(2), "{flag}: {}", stderr(&out));
        assert!(stderr(&out).contains(needle), "{flag}: {}", stderr(&out));
        assert!(!csv.exists());
    }
    for cmd in ["tune-gains", "report"] {
        let out = cli(&[cmd, "--threads", "-1"]);
        assert_eq!(out.status.code(), Some(2));
        assert!(
            stderr(&out).contains("'--threads <THREADS>': must be a whole number >= 1"),
            "{}",
            stderr(&out)
        );
        let out = cli(&[cmd, "--seed", "-1"]);
        assert_eq!(out.status.code(), Some(2));
        assert!(
            stderr(&out).contains("'--seed <SEED>': must be a whole number >= 0"),
            "{}",
            stderr(&out)
        );
    }
}

#[test]
fn rtol_outside_its_documented_range_is_bad_input() {
    for (value, shown) in [("1e-300", "1e-300"), ("1e-14", "1e-14"), ("0.1", "1e-1")] {
        let out = cli(&["simulate", "--scenario", "c", "--rtol", value]);
        assert_eq!(out.status.code(), Some(2), "{value}: {}", stderr(&out));
        assert!(
            stderr(&out).contains(&format!("--rtol = {shown}: must be in [1e-13, 1e-2]")),
            "{}",
            stderr(&out)
        );
        assert!(stdout(&out).is_empty());
    }
    for ok in ["1e-13", "1e-2"] {
        let out = cli(&[
            "simulate",
            "--scenario",
            "c",
            "--rtol",
            ok,
            "--horizon",
            "5",
        ]);
        assert_eq!(out.status.code(), Some(0), "{ok}: {}", stderr(&out));
    }
}

#[test]
fn csv_never_prints_a_negative_zero() {
    // Scenario c has no disturbance: its moment column was `-0.000000` on every row.
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("c.csv");
    let out = cli(&[
        "simulate",
        "--scenario",
        "c",
        "--horizon",
        "5",
        "--csv",
        path.to_str().unwrap(),
    ]);
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    let text = std::fs::read_to_string(&path).unwrap();
    let mut rows = 0;
    for line in text.lines().skip(1) {
        rows += 1;
        for cell in line.split(',').skip(1) {
            let zero = cell
                .trim_start_matches('-')
                .bytes()
                .all(|b| b == b'0' || b == b'.');
            assert!(!(zero && cell.starts_with('-')), "negative zero in {line}");
        }
        assert!(line.ends_with(",0.000000"), "{line}");
    }
    assert!(rows > 10);
}

#[test]
fn the_scenario_table_keeps_stability_in_its_own_columns() {
    let out = cli(&[
        "simulate",
        "--scenario",
        "c",
        "--scenario",
        "f_dist50",
        "--horizon",
        "60",
    ]);
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    let text = stdout(&out);
    let header = text
        .lines()
        .find(|l| l.starts_with("scenario"))
        .expect("header");
    for name in ["linear loop", "decay", "ζ_min", "ω at ζ_min"] {
        assert!(header.contains(name), "{header}");
    }
    assert!(
        text.contains("[1/s]") && text.contains("[rad/s]"),
        "units under the names"
    );
    let c = text.lines().find(|l| l.starts_with("c ")).expect("row c");
    assert!(c.contains(" stable  0.0026  1.000 "), "{c}");
    let f = text
        .lines()
        .find(|l| l.starts_with("f_dist50 "))
        .expect("row f_dist50");
    assert!(f.contains("no unsaturated trim"), "{f}");
    for line in text.lines() {
        assert!(
            line.chars().count() <= 150,
            "{} columns: {line}",
            line.chars().count()
        );
    }
}
