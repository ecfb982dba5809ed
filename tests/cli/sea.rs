//! `simulate` on cable runs (MODEL.md section 10): the cable-run table and JSON agree with the
//! library's `SeaRunSummary`, the CSVs have the documented columns and rows, output is the same
//! for any thread count, bad flags exit 2 writing nothing, a slack cable exits 1 and a warm-up
//! past the horizon exits 2.

use crate::common;
use common::*;
use serde_json::Value;
use towfish_opt::analysis::{
    CABLE_CSV_HEADER, SEA_CSV_HEADER, SeaRunOptions, SeaRunSummary, run_cable_scenario,
};

/// Every number of `got` equals `want`'s within `tol` (relative to max(1, |want|)), every
/// other value exactly.
fn same(path: &str, got: &Value, want: &Value, tol: f64) {
    match (got, want) {
        (Value::Number(a), Value::Number(b)) => {
            let (a, b) = (a.as_f64().unwrap(), b.as_f64().unwrap());
            assert!(
                (a - b).abs() <= tol * b.abs().max(1.0),
                "{path}: {a} vs {b}"
            );
        }
        (Value::Object(a), Value::Object(b)) => {
            assert_eq!(
                a.keys().collect::<Vec<_>>(),
                b.keys().collect::<Vec<_>>(),
                "{path}"
            );
            for (k, v) in b {
                same(&format!("{path}.{k}"), &a[k], v, tol);
            }
        }
        _ => assert_eq!(got, want, "{path}"),
    }
}

fn run(args: &[&str], threads: &str) -> std::process::Output {
    std::process::Command::new(env!("CARGO_BIN_EXE_towfish-opt"))
        .args(args)
        .env("RAYON_NUM_THREADS", threads)
        .output()
        .unwrap()
}

#[test]
fn heave_1m_8s_json_and_table_are_the_librarys_summary_with_pitch_rms_2_07_deg() {
    let p = kim2020();
    let spec = p.scenario("heave_1m_8s").expect("kim2020 has heave_1m_8s");
    let lib = run_cable_scenario(
        &p,
        spec,
        SeaRunOptions {
            stride: 0,
            snapshot_stride: 0,
        },
    )
    .expect("runs");
    let want = SeaRunSummary::of(&lib);
    assert_close("pitch RMS [deg]", want.pitch_rms_deg, 2.07, 0.02);

    let out = cli(&["simulate", "--scenario", "heave_1m_8s", "--json"]);
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    let v: Value = serde_json::from_slice(&out.stdout).expect("JSON");
    assert_eq!(v["runs"], Value::Array(vec![]), "no constant-tow runs");
    let runs = v["cable_runs"].as_array().expect("cable_runs");
    assert_eq!(runs.len(), 1);
    same(
        "cable_runs[0]",
        &runs[0],
        &serde_json::to_value(&want).unwrap(),
        1e-12,
    );
    assert_eq!(runs[0]["motion"]["kind"], "regular");
    assert_eq!(runs[0]["status"], "ok");
    assert_close(
        "JSON pitch RMS",
        runs[0]["pitch_rms_deg"].as_f64().unwrap(),
        2.07,
        0.02,
    );

    let out = cli(&["simulate", "--scenario", "heave_1m_8s"]);
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    let text = stdout(&out);
    assert!(text.contains("Cable runs (MODEL.md §10)"), "{text}");
    assert!(
        !text.contains("Settling time"),
        "no constant-tow table:\n{text}"
    );
    let row = text
        .lines()
        .find(|l| l.starts_with("heave_1m_8s"))
        .unwrap_or_else(|| panic!("no row:\n{text}"));
    let cells: Vec<&str> = row
        .split("  ")
        .map(str::trim)
        .filter(|c| !c.is_empty())
        .collect();
    assert_eq!(cells[1], "1.00 m, 8.0 s", "{row}");
    assert_eq!(cells[2..5], ["1.50", "300", "40"], "{row}");
    assert_eq!(cells[5], format!("{:.3}", want.pitch_rms_deg), "{row}");
    assert_eq!(
        cells[9],
        format!(
            "{:.0}–{:.0}",
            want.towfish_tension_min_n, want.towfish_tension_max_n
        ),
        "{row}"
    );
    assert_eq!(*cells.last().unwrap(), "ok", "{row}");
    // Units on the second header line, not in the names.
    let units = text.lines().nth(2).unwrap();
    assert!(units.contains("[deg]") && units.contains("[N]"), "{units}");
}

/// The CSV's rows of one scenario as numbers (all columns but the first).
fn rows_of<'a>(csv: &'a str, scenario: &'a str) -> Vec<Vec<f64>> {
    csv.lines()
        .skip(1)
        .filter(|l| l.split(',').next() == Some(scenario))
        .map(|l| l.split(',').skip(1).map(|x| x.parse().unwrap()).collect())
        .collect()
}

#[test]
fn two_cable_runs_give_the_same_bytes_on_1_and_2_threads_and_a_csv_matching_the_json() {
    let dir = tempfile::tempdir().unwrap();
    let mut outputs = Vec::new();
    for threads in ["1", "2"] {
        let csv = dir.path().join(format!("sea{threads}.csv"));
        let out = run(
            &[
                "simulate",
                "--scenario",
                "sea_ss4",
                "--scenario",
                "heave_1m_8s",
                "--horizon",
                "120",
                "--json",
                "--csv",
                csv.to_str().unwrap(),
                "--csv-interval",
                "0.01",
            ],
            threads,
        );
        assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
        outputs.push((out.stdout, std::fs::read_to_string(&csv).unwrap()));
    }
    assert_eq!(
        outputs[0].0, outputs[1].0,
        "JSON differs between 1 and 2 threads"
    );
    assert_eq!(
        outputs[0].1, outputs[1].1,
        "CSV differs between 1 and 2 threads"
    );
    let (json, csv) = &outputs[0];
    let v: Value = serde_json::from_slice(json).unwrap();
    assert_eq!(csv.lines().next().unwrap(), SEA_CSV_HEADER);
    let runs = v["cable_runs"].as_array().unwrap();
    assert_eq!(runs.len(), 2);
    for (r, name) in runs.iter().zip(["sea_ss4", "heave_1m_8s"]) {
        assert_eq!(r["scenario"], name);
        let rows = rows_of(csv, name);
        // horizon / dt + 1 samples: 120 s of 0.01 s.
        assert_eq!(rows.len(), 12001, "{name}");
        assert_close("first t", rows[0][0], 0.0, 0.0);
        assert_close("last t", rows[12000][0], 120.0, 1e-9);
        // Columns 10 and 11 (after the scenario): towfish and ship tension, N. Over t ≥ the
        // warm-up the CSV's extremes are the JSON's range (every sample is in the CSV).
        let warmup = r["warmup_s"].as_f64().unwrap();
        let after: Vec<&Vec<f64>> = rows.iter().filter(|x| x[0] >= warmup - 1e-9).collect();
        for (col, key) in [(10, "towfish_tension"), (11, "ship_tension")] {
            let lo = r[format!("{key}_min_n")].as_f64().unwrap();
            let hi = r[format!("{key}_max_n")].as_f64().unwrap();
            let last = rows[12000][col];
            assert!(
                lo <= last && last <= hi,
                "{name} {key}: {last} outside [{lo}, {hi}]"
            );
            let min = after.iter().map(|x| x[col]).fold(f64::INFINITY, f64::min);
            let max = after
                .iter()
                .map(|x| x[col])
                .fold(f64::NEG_INFINITY, f64::max);
            assert_eq!((min, max), (lo, hi), "{name} {key}");
        }
        // Depth about 211 m below the ship's tow point on 300 m of cable at 1.5 m/s.
        assert_close(
            "depth mean",
            r["depth_mean_m"].as_f64().unwrap(),
            211.0,
            1.0,
        );
    }
}

#[test]
fn cable_csv_holds_n_plus_1_nodes_per_snapshot_every_second_by_default() {
    let dir = tempfile::tempdir().unwrap();
    for (every, snapshots) in [(None, 121), (Some("500"), 25)] {
        let path = dir.path().join("nodes.csv");
        let mut args = vec![
            "simulate",
            "--scenario",
            "heave_1m_8s",
            "--horizon",
            "120",
            "--cable-csv",
            path.to_str().unwrap(),
        ];
        if let Some(k) = every {
            args.extend(["--cable-every", k]);
        }
        let out = cli(&args);
        assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
        let text = std::fs::read_to_string(&path).unwrap();
        assert_eq!(text.lines().next().unwrap(), CABLE_CSV_HEADER);
        let rows = rows_of(&text, "heave_1m_8s");
        assert_eq!(rows.len(), snapshots * 41, "{every:?}");
        for (j, snap) in rows.chunks(41).enumerate() {
            let t = snap[0][0];
            let step = if every.is_some() { 5.0 } else { 1.0 };
            assert_close("snapshot t", t, j as f64 * step, 1e-9);
            for (i, node) in snap.iter().enumerate() {
                assert_eq!(node[0], t);
                assert_eq!(node[1], i as f64);
            }
            // Node 40 is the ship's tow point: at U t along the track, z = −ζ(t) with the
            // 1 m heave ramped in over the first 30 s.
            let ship = &snap[40];
            assert_close("ship x", ship[2], 1.5 * t, 1e-6);
            assert!(ship[3].abs() <= 1.0 + 1e-9, "ship z {}", ship[3]);
            // Node 0 is the towfish's towing point, about 211 m down and 200 m behind.
            assert_close("towfish z", snap[0][3], 211.0, 2.0);
            assert_close("towfish layback", 1.5 * t - snap[0][2], 200.0, 3.0);
        }
        std::fs::remove_file(&path).unwrap();
    }
}

#[test]
fn bad_cable_flags_exit_2_and_write_nothing() {
    let (dir, input) = temp_problem(towfish_opt::problem::KIM2020_TOML);
    let before = std::fs::read(&input).unwrap();
    let csv = dir.path().join("out.csv");
    let nodes = dir.path().join("nodes.csv");
    let (c, n, i) = (
        csv.to_str().unwrap(),
        nodes.to_str().unwrap(),
        input.to_str().unwrap(),
    );
    for (args, needle) in [
        (
            vec!["simulate", "--scenario", "c", "--cable-csv", n],
            "no cable run (mode = \"cable\") is selected",
        ),
        (
            vec!["simulate", "--csv", c],
            "mixes constant-tow-force runs",
        ),
        (
            vec![
                "simulate",
                "--scenario",
                "heave_1m_8s",
                "--cable-csv",
                n,
                "--cable-every",
                "0",
            ],
            "must be a whole number >= 1",
        ),
        (
            vec!["simulate", i, "--scenario", "heave_1m_8s", "--cable-csv", i],
            "is the problem file",
        ),
        (
            vec![
                "simulate",
                "--scenario",
                "heave_1m_8s",
                "--csv",
                n,
                "--cable-csv",
                n,
            ],
            "is the --csv file too",
        ),
    ] {
        let out = cli(&args);
        assert_eq!(out.status.code(), Some(2), "{args:?}: {}", stderr(&out));
        assert!(stderr(&out).contains(needle), "{args:?}: {}", stderr(&out));
        assert!(stdout(&out).is_empty(), "{args:?}");
        assert!(!csv.exists() && !nodes.exists(), "{args:?} wrote a file");
        assert_eq!(std::fs::read(&input).unwrap(), before);
    }
}

#[test]
fn a_warm_up_past_the_horizon_exits_2_naming_it() {
    let out = cli(&["simulate", "--scenario", "heave_1m_8s", "--horizon", "30"]);
    assert_eq!(out.status.code(), Some(2), "{}", stderr(&out));
    let err = stderr(&out);
    assert!(
        err.contains("scenario heave_1m_8s")
            && err.contains("warmup_s = 60 s must be in [0, horizon 30 s) (the scenario's horizon_s or --horizon)"),
        "{err}"
    );
    assert!(stdout(&out).is_empty());
}

#[test]
fn a_cable_slack_for_good_exits_1_naming_the_scenario_and_the_time() {
    // An 8 m heave at 4 s: the tow point falls at up to 12.6 m/s, faster than the cable can
    // follow, and the cable stays slack.
    let text = kim2020_edited(
        "heave = { amplitude_m = 1.0, period_s = 8.0 }",
        "heave = { amplitude_m = 8.0, period_s = 4.0 }",
    );
    let (_d, path) = temp_problem(&text);
    let p = path.to_str().unwrap();
    let out = cli(&[
        "simulate",
        p,
        "--scenario",
        "heave_1m_8s",
        "--horizon",
        "200",
        "--json",
    ]);
    assert_eq!(out.status.code(), Some(1), "{}", stderr(&out));
    let v: Value = serde_json::from_slice(&out.stdout).expect("JSON");
    let r = &v["cable_runs"][0];
    assert_eq!(r["status"], "slack");
    let stopped = r["stopped_s"].as_f64().unwrap();
    assert!((30.0..200.0).contains(&stopped), "stopped at {stopped} s");
    let err = stderr(&out);
    assert!(
        err.contains("scenario heave_1m_8s: the cable went slack")
            && err.contains(&format!("the run stopped at t = {stopped:.2} s")),
        "{err}"
    );
    let table = cli(&[
        "simulate",
        p,
        "--scenario",
        "heave_1m_8s",
        "--horizon",
        "200",
    ]);
    assert_eq!(table.status.code(), Some(1));
    assert!(
        stdout(&table).contains(&format!("slack at {stopped:.1} s")),
        "{}",
        stdout(&table)
    );
}
