//! `tune-gains --objective sea` and `place --sea` (MODEL.md section 10) through the binary.
//! The tuning runs use a reduced kim2020 (one design, one condition, one sea state, a short
//! swarm and check) to keep the file fast; `place --sea` runs on kim2020 itself.

use crate::common;

use common::{cli, stderr, stdout, temp_problem};
use serde_json::Value;
use towfish_opt::problem::KIM2020_TOML;

/// kim2020 with every `(from, to)` edit applied (each `from` must occur once).
fn edited(edits: &[(&str, &str)]) -> String {
    let mut text = KIM2020_TOML.to_string();
    for (from, to) in edits {
        assert_eq!(text.matches(from).count(), 1, "fixture edit: {from:?}");
        text = text.replacen(from, to, 1);
    }
    text
}

/// kim2020's tuning set reduced: design (c) at the fast condition, ss3 only, a short swarm
/// and polish, a 120 s check.
fn reduced() -> String {
    edited(&[
        ("points = [\"c\", \"h\"]", "points = [\"c\"]"),
        ("include_max_margin = true", "include_max_margin = false"),
        (
            "conditions = [\"slow\", \"fast\"]",
            "conditions = [\"fast\"]",
        ),
        ("particles = 24", "particles = 8"),
        ("iterations = 25", "iterations = 4"),
        ("polish_iterations = 40", "polish_iterations = 5"),
        ("check_horizon_s = 400.0", "check_horizon_s = 120.0"),
        ("sea_states = [\"ss3\", \"ss4\"]", "sea_states = [\"ss3\"]"),
        (
            "pitch_rms_deg = { ss3 = 0.5, ss4 = 1.0 }",
            "pitch_rms_deg = { ss3 = 0.5 }",
        ),
    ])
}

fn json(o: &std::process::Output) -> Value {
    serde_json::from_str(&stdout(o)).unwrap_or_else(|e| panic!("JSON: {e}\n{}", stdout(o)))
}

/// `tune-gains PATH --objective sea --quiet` plus `extra`.
fn sea_tune(path: &std::path::Path, extra: &[&str]) -> std::process::Output {
    let mut args = vec![
        "tune-gains",
        path.to_str().unwrap(),
        "--objective",
        "sea",
        "--quiet",
    ];
    args.extend_from_slice(extra);
    cli(&args)
}

fn num(v: &Value) -> f64 {
    v.as_f64().unwrap_or_else(|| panic!("not a number: {v}"))
}

#[test]
fn sea_objective_answers_with_the_sea_gains_and_compares_three_sets() {
    let (_dir, path) = temp_problem(&reduced());
    let run = |threads: &str| sea_tune(&path, &["--json", "--threads", threads]);
    let one = run("1");
    assert_eq!(one.status.code(), Some(0), "stderr: {}", stderr(&one));
    let two = run("2");
    assert_eq!(two.status.code(), Some(0), "stderr: {}", stderr(&two));
    assert_eq!(one.stdout, two.stdout, "--threads 1 and 2 differ");

    let r = json(&one);
    assert_eq!(r["objective"], "sea");
    let sets = r["sea"]["gain_sets"].as_array().expect("sea.gain_sets");
    let labels: Vec<&str> = sets.iter().map(|s| s["label"].as_str().unwrap()).collect();
    assert_eq!(labels, ["paper", "settling", "sea"]);
    let worst = |i: usize| num(&sets[i]["worst_spectral_pitch_rms_deg"]);
    assert!(
        worst(2) <= worst(1) * 1.0001,
        "sea gains' worst spectral pitch RMS {} > settling gains' {}",
        worst(2),
        worst(1)
    );
    for k in ["kp", "kd", "ki"] {
        assert_eq!(r["tuned"][k], sets[2][k], "tuned.{k} is the sea set's");
    }
    let ts = num(&r["tuned"]["worst_settling_time_s"]);
    assert!(
        ts <= 5.0,
        "tuned worst settling time {ts} s > max_settling_s 5 s"
    );
    // Every gain set was checked in the time domain, in the one sea state.
    for s in sets {
        assert_eq!(s["sea_states"].as_array().unwrap().len(), 1);
        assert!(s["worst_check_pitch_rms_deg"].is_number(), "{}", s["label"]);
    }
}

#[test]
fn sea_objective_text_prints_the_comparison_tables() {
    let (_dir, path) = temp_problem(&reduced());
    let o = sea_tune(&path, &[]);
    assert_eq!(o.status.code(), Some(0), "stderr: {}", stderr(&o));
    let text = stdout(&o);
    assert!(text.starts_with("Tuned gains: K_p = "), "{text}");
    assert!(text.contains("\nSea states (MODEL.md §10): "), "{text}");
    assert!(
        text.contains("Answer (sea objective): the sea gains (*)."),
        "{text}"
    );
    for row in ["\npaper ", "\nsettling ", "\nsea * "] {
        assert_eq!(
            text.matches(row).count(),
            2,
            "{row:?} in both tables:\n{text}"
        );
    }
    assert!(text.contains("ss3 θ spec"), "{text}");
    let widest = text.lines().map(|l| l.chars().count()).max().unwrap();
    assert!(widest <= 150, "a line of {widest} columns:\n{text}");
}

#[test]
fn sea_objective_without_a_sea_set_is_bad_input() {
    let (_dir, path) = temp_problem(&common::kim2020_without_sea());
    let o = sea_tune(&path, &[]);
    assert_eq!(o.status.code(), Some(2), "stdout: {}", stdout(&o));
    let e = stderr(&o);
    assert!(e.contains("sea objective needs [[sea_state]]s"), "{e}");
    assert!(stdout(&o).is_empty());
}

#[test]
fn settling_objective_reports_no_sea_comparison() {
    // kim2020's objective is "settling": the default, and the same as asking for it.
    let o = cli(&["tune-gains", "--json", "--quiet"]);
    assert_eq!(o.status.code(), Some(0), "stderr: {}", stderr(&o));
    let r = json(&o);
    assert_eq!(r["objective"], "settling");
    assert!(r["sea"].is_null());
    let asked = cli(&["tune-gains", "--json", "--quiet", "--objective", "settling"]);
    assert_eq!(asked.stdout, o.stdout);
    let text = stdout(&cli(&["tune-gains", "--quiet"]));
    assert!(text.starts_with("Tuned gains: K_p = "), "{text}");
    assert!(!text.contains("Sea states"), "{text}");
}

#[test]
fn place_sea_rows_per_design_with_failures_for_e_and_f() {
    let o = cli(&["place", "--sea"]);
    assert_eq!(o.status.code(), Some(0), "stderr: {}", stderr(&o));
    let text = stdout(&o);
    let plain = stdout(&cli(&["place"]));
    assert!(
        text.starts_with(&plain),
        "place --sea begins with place's output"
    );
    let sea = &text[plain.len()..];
    assert!(sea.contains("6. Sea states (MODEL.md section 10)"), "{sea}");
    for d in ["max_margin", "c", "h"] {
        let row = sea
            .lines()
            .find(|l| l.starts_with(&format!("{d} ")))
            .unwrap_or_else(|| panic!("no row {d}:\n{sea}"));
        assert!(row.contains(&format!("{d}/slow/ss3/")), "{row}");
    }
    for d in ["e", "f"] {
        let row = sea
            .lines()
            .find(|l| l.starts_with(&format!("{d} ")))
            .unwrap();
        assert!(row.contains("no trim at 1.2 m/s"), "{row}");
    }
    assert!(
        sea.contains("e, f: no trim: towed on the cable at 1.2 m/s"),
        "{sea}"
    );
}

#[test]
fn place_sea_json_has_ten_entries_and_design_c_numbers() {
    let o = cli(&["place", "--sea", "--json"]);
    assert_eq!(o.status.code(), Some(0), "stderr: {}", stderr(&o));
    let r = json(&o);
    let plain = json(&cli(&["place", "--json"]));
    assert!(plain.get("sea").is_none(), "place --json has no sea key");
    // Every field of place --json, unchanged, then sea.
    let obj = r.as_object().unwrap();
    for (k, v) in plain.as_object().unwrap() {
        assert_eq!(&obj[k], v, "field {k}");
    }
    assert_eq!(obj.len(), plain.as_object().unwrap().len() + 1);
    let sea = r["sea"].as_array().expect("sea array");
    assert_eq!(sea.len(), 10, "5 designs × 2 sea states");
    let at = |d: &str, s: &str| {
        sea.iter()
            .find(|e| e["design"] == d && e["sea_state"] == s)
            .unwrap_or_else(|| panic!("no {d}/{s}"))
    };
    for (s, want) in [("ss3", 0.6673), ("ss4", 1.6478)] {
        let got = num(&at("c", s)["spectral_pitch_rms_deg"]);
        assert!(
            (got - want).abs() <= 0.01 * want,
            "c in {s}: {got}° vs {want}° ± 1 %"
        );
    }
    for d in ["e", "f"] {
        let e = at(d, "ss3");
        assert!(e["spectral_pitch_rms_deg"].is_null());
        assert!(e["failure"].as_str().unwrap().starts_with("no trim"), "{e}");
    }
}

#[test]
fn place_sea_without_a_sea_set_is_bad_input() {
    let (_dir, path) = temp_problem(&common::kim2020_without_sea());
    let o = cli(&["place", path.to_str().unwrap(), "--sea"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        stderr(&o).contains(
            "place --sea needs [tuning] and a sea set: [[sea_state]]s and [cable] axial_stiffness_n"
        ),
        "{}",
        stderr(&o)
    );
    // Without --sea the same problem places as before.
    assert_eq!(
        cli(&["place", path.to_str().unwrap()]).status.code(),
        Some(0)
    );
}
