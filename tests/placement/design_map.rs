//! The dynamic design map (`towfish-opt map`, `towfish_opt::design_map`): a point's value is
//! the worst of `simulate`'s runs of its scenarios; infeasible points are `place`'s static
//! verdict; statuses, the best point, determinism, the pitch-RMS metric and bad input.

use crate::common;

use common::{cli, kim2020, kim2020_edited, stderr, stdout, temp_problem};
use serde_json::Value;
use towfish_opt::analysis::case_entry;
use towfish_opt::design_map::{
    MapMetric, MapOptions, MapPoint, PointStatus, design_map, point_scenarios,
};
use towfish_opt::dynamics::{MetricsSpec, simulate_metrics};
use towfish_opt::problem::KIM2020_TOML;
use towfish_opt::statics::Balance;
use towfish_opt::tuning::Silent;

/// The settling-tuned gains of kim2020 (docs/cli.md, `tune-gains`), so that no test waits for a tune.
const TUNED: [f64; 3] = [
    common::batch_setups::TUNED.0,
    common::batch_setups::TUNED.1,
    common::batch_setups::TUNED.2,
];
const TUNED_FLAG: &str = "11.3358,3.0537,9.9999";

fn map_json(args: &[&str]) -> Value {
    let out = cli(&[&["map", "--quiet", "--json"], args].concat());
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    serde_json::from_str(&stdout(&out)).expect("map --json parses")
}

fn settling_map(grid: usize, gains: [f64; 3]) -> towfish_opt::design_map::DesignMap {
    let p = kim2020();
    let opts = MapOptions {
        grid,
        metric: MapMetric::Settling,
    };
    design_map(&p, &opts, gains, "given", &Silent).expect("kim2020 maps")
}

/// The value at a grid point is the worst settling time of `towfish-opt simulate` run on that
/// point's eight scenarios (slow and fast × ±50 N·m × ideal and realistic actuator, from
/// trim, 60 s), to the last bit: the map's runs are the simulate runs.
#[test]
fn a_points_value_is_the_worst_of_simulate_on_its_scenarios() {
    let m = map_json(&["--grid", "11", "--gains", TUNED_FLAG]);
    // (r_cx, x_g) = (0, 0): the centre of the box.
    let pt = &m["points"][5 * 11 + 5];
    assert_eq!(pt["status"], "ok");
    let (r_cx, x_g) = (
        pt["r_cx_m"].as_f64().unwrap(),
        pt["x_g_m"].as_f64().unwrap(),
    );
    assert_eq!((r_cx, x_g), (0.0, 0.0));
    let text = format!(
        "{KIM2020_TOML}\n[[scenario]]\nname = \"map_slow\"\ncondition = \"slow\"\n\n\
         [[scenario]]\nname = \"map_fast\"\ncondition = \"fast\"\n"
    );
    let (_dir, path) = temp_problem(&text);
    let mut runs: Vec<(String, f64)> = Vec::new();
    for (step, label) in [("50@0", "+50"), ("-50@0", "-50")] {
        for actuator in [
            &[][..],
            &["--time-constant", "0.05", "--rate-limit", "20"][..],
        ] {
            let out = cli(&[
                &[
                    "simulate",
                    path.to_str().unwrap(),
                    "--scenario",
                    "map_slow",
                    "--scenario",
                    "map_fast",
                    "--rcx",
                    "0",
                    "--xg",
                    "0",
                    "--initial",
                    "trim",
                    "--disturbance",
                    step,
                    "--kp",
                    "11.3358",
                    "--kd",
                    "3.0537",
                    "--ki",
                    "9.9999",
                    "--horizon",
                    "60",
                    "--json",
                ][..],
                actuator,
            ]
            .concat());
            assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
            let v: Value = serde_json::from_str(&stdout(&out)).unwrap();
            for r in v["runs"].as_array().unwrap() {
                let t = r["metrics"]["settling_time_s"]
                    .as_f64()
                    .expect("every scenario settles at the centre");
                let name = format!(
                    "{}/{}/{}",
                    r["condition"].as_str().unwrap(),
                    label,
                    if actuator.is_empty() {
                        "ideal"
                    } else {
                        "realistic"
                    }
                );
                runs.push((name, t));
            }
        }
    }
    assert_eq!(runs.len(), 8);
    let (worst_name, worst) =
        runs.iter()
            .cloned()
            .fold((String::new(), f64::NEG_INFINITY), |a, b| {
                if b.1 > a.1 { b } else { a }
            });
    assert_eq!(
        pt["value"].as_f64().unwrap(),
        worst,
        "map vs simulate: {runs:?}"
    );
    assert_eq!(pt["scenario"].as_str().unwrap(), worst_name);
    // Today's number (docs/validation.md): 1.8186 s, the slow condition's +50 N·m step, ideal actuator.
    assert!((worst - 1.8186).abs() < 1e-3, "worst {worst}");
}

/// Every point of an 11 × 11 map, library level: the value is the worst settling time of
/// `simulate_metrics` over `point_scenarios` (bit-equal), and a point is infeasible exactly
/// where one of `place`'s case entries does not hold; its margin is their smallest.
#[test]
fn every_point_agrees_with_simulate_and_with_places_static_verdict() {
    let p = kim2020();
    let m = settling_map(11, TUNED);
    let spec = p.tuning.clone().unwrap();
    let balances = Balance::of_envelope(&p);
    let band = MetricsSpec {
        band: spec.band,
        ..MetricsSpec::default()
    };
    let mut simulated = 0;
    for (k, q) in m.points.iter().enumerate() {
        let (i, j) = (k % 11, k / 11);
        assert_eq!((q.r_cx_m, q.x_g_m), (m.r_cx_m[i], m.x_g_m[j]));
        let d = p.design_at(q.r_cx_m, q.x_g_m);
        let entries: Vec<_> = balances.iter().map(|b| case_entry(b, &d)).collect();
        let holds = entries.iter().all(|e| e.holds);
        let margin = entries
            .iter()
            .map(|e| e.margin_nm)
            .fold(f64::INFINITY, f64::min);
        assert_eq!(q.margin_nm, margin);
        assert_eq!(q.status == PointStatus::Infeasible, !holds, "at {k}");
        if q.status != PointStatus::Ok || k % 3 != 0 {
            continue;
        }
        let mut worst = f64::NEG_INFINITY;
        let mut p_gains = p.clone();
        p_gains.controller.kp = TUNED[0];
        p_gains.controller.kd = TUNED[1];
        p_gains.controller.ki = TUNED[2];
        for s in point_scenarios(&p_gains, &spec, &d).unwrap() {
            let mm = simulate_metrics(&s.setup, &band).unwrap();
            worst = worst.max(mm.settling_time().unwrap() - mm.from);
        }
        assert_eq!(q.value, Some(worst), "at {k}");
        simulated += 1;
    }
    assert!(simulated >= 10, "only {simulated} points checked");
    assert_eq!(
        (m.counts.ok, m.counts.infeasible, m.counts.unsettled),
        (47, 74, 0)
    );
    assert_eq!(m.runs, 8 * 48);
}

/// The best point is the smallest value among the points that keep the required margin (the
/// first in grid order on a tie); the max-margin point is `place`'s, evaluated the same way.
#[test]
fn the_best_point_is_the_smallest_value_keeping_the_margin_and_max_margin_is_places() {
    let m = settling_map(11, TUNED);
    let best = m.best.clone().expect("a point settles");
    assert!(best.meets_required_margin);
    let keeping = |q: &&MapPoint| q.meets_required_margin;
    let min = m
        .points
        .iter()
        .filter(keeping)
        .filter_map(|q| q.value)
        .fold(f64::INFINITY, f64::min);
    assert_eq!(best.value, Some(min));
    let first = m
        .points
        .iter()
        .filter(keeping)
        .find(|q| q.value == Some(min))
        .unwrap();
    assert_eq!((best.r_cx_m, best.x_g_m), (first.r_cx_m, first.x_g_m));
    let mm = towfish_opt::analysis::place(&kim2020(), None)
        .unwrap()
        .max_margin
        .design;
    assert_eq!((m.max_margin.r_cx_m, m.max_margin.x_g_m), (mm.r_cx, mm.x_g));
    assert_eq!(m.max_margin.status, PointStatus::Ok);
    // docs/cli.md's numbers (`map`): best (−0.06, −0.08) m at 1.8015 s (margin 83 N·m); max margin 1.826 s.
    assert_eq!((best.r_cx_m, best.x_g_m), (-0.06, -0.08));
    assert!((min - 1.8015).abs() < 1e-3, "best {min}");
    assert!((m.max_margin.value.unwrap() - 1.826).abs() < 1e-3);
}

/// On the 21 × 21 grid the fastest point, (−0.045, −0.08) m, keeps only 46.6 N·m of the
/// 50 N·m required: it is not the best. Without any point that keeps the margin the best is
/// the smallest value of all.
#[test]
fn the_best_point_skips_points_below_the_required_margin() {
    let mut m = settling_map(21, TUNED);
    let fastest = m
        .points
        .iter()
        .filter(|q| q.value.is_some())
        .min_by(|a, b| a.value.partial_cmp(&b.value).unwrap())
        .unwrap()
        .clone();
    assert!((fastest.r_cx_m + 0.045).abs() < 1e-12 && fastest.x_g_m == -0.08);
    assert!(!fastest.meets_required_margin);
    assert!(
        (fastest.margin_nm - 46.587).abs() < 1e-2,
        "{}",
        fastest.margin_nm
    );
    let best = m.best.clone().unwrap();
    assert!(best.meets_required_margin);
    assert!(best.value.unwrap() > fastest.value.unwrap());
    for q in &mut m.points {
        q.meets_required_margin = false;
    }
    let best = towfish_opt::design_map::best_point(&m.points).unwrap();
    assert_eq!(
        best,
        MapPoint {
            meets_required_margin: false,
            ..fastest
        }
    );
}

/// With the paper's soft gains no point settles within 60 s: each stops after its first
/// (realistic-actuator) group, names the scenario, and the answer is negative (exit 1).
#[test]
fn the_papers_gains_leave_every_point_unsettled_and_exit_1() {
    let out = cli(&[
        "map", "--quiet", "--json", "--grid", "5", "--gains", "paper",
    ]);
    assert_eq!(out.status.code(), Some(1), "{}", stderr(&out));
    let m: Value = serde_json::from_str(&stdout(&out)).unwrap();
    assert_eq!(m["gains"], serde_json::json!([3.0, 5.0, 0.01]));
    assert_eq!(m["counts"]["ok"], 0);
    assert!(m["best"].is_null());
    let unsettled: Vec<&Value> = m["points"]
        .as_array()
        .unwrap()
        .iter()
        .filter(|q| q["status"] == "unsettled")
        .collect();
    assert!(!unsettled.is_empty());
    for q in unsettled {
        assert!(q["value"].is_null());
        assert!(q["scenario"].as_str().unwrap().ends_with("/realistic"));
        assert_eq!(q["runs"], 4, "stopped after the first group");
    }
}

/// Steps the envelope never asked the elevators to hold: the envelope-feasible points are
/// unholdable, naming the scenario, and nothing is simulated.
#[test]
fn steps_beyond_the_elevators_make_points_unholdable() {
    let text = kim2020_edited(
        "disturbances_nm = [50.0, -50.0]",
        "disturbances_nm = [400.0, -400.0]",
    );
    let (_dir, path) = temp_problem(&text);
    let out = cli(&[
        "map",
        path.to_str().unwrap(),
        "--quiet",
        "--json",
        "--grid",
        "7",
        "--gains",
        TUNED_FLAG,
    ]);
    assert_eq!(out.status.code(), Some(1), "{}", stderr(&out));
    let m: Value = serde_json::from_str(&stdout(&out)).unwrap();
    assert_eq!(m["runs"], 0);
    let c = &m["counts"];
    assert_eq!(c["ok"], 0);
    assert!(c["unholdable"].as_u64().unwrap() > 0);
    assert_eq!(
        c["unholdable"].as_u64().unwrap() + c["infeasible"].as_u64().unwrap(),
        49
    );
    let q = m["points"]
        .as_array()
        .unwrap()
        .iter()
        .find(|q| q["status"] == "unholdable")
        .unwrap();
    assert!(q["scenario"].as_str().unwrap().contains("400"), "{q}");
}

/// The same bytes (JSON and CSV) for one and two threads.
#[test]
fn the_map_is_the_same_for_one_and_two_threads() {
    let dir = tempfile::tempdir().unwrap();
    let mut outs = Vec::new();
    for threads in ["1", "2"] {
        let csv = dir.path().join(format!("map{threads}.csv"));
        let out = cli(&[
            "map",
            "--quiet",
            "--json",
            "--grid",
            "9",
            "--gains",
            TUNED_FLAG,
            "--threads",
            threads,
            "--csv",
            csv.to_str().unwrap(),
        ]);
        assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
        outs.push((out.stdout, std::fs::read(&csv).unwrap()));
    }
    assert_eq!(outs[0], outs[1]);
    let csv = String::from_utf8(outs[0].1.clone()).unwrap();
    assert_eq!(csv.lines().count(), 1 + 81);
    // The pitch-RMS map too (its loops are built in parallel inside each point).
    let pitch: Vec<Vec<u8>> = ["1", "2"]
        .iter()
        .map(|threads| {
            let out = cli(&[
                "map",
                "--quiet",
                "--json",
                "--grid",
                "5",
                "--gains",
                "paper",
                "--metric",
                "pitch-rms",
                "--threads",
                threads,
            ]);
            assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
            out.stdout
        })
        .collect();
    assert_eq!(pitch[0], pitch[1]);
    let m: Value = serde_json::from_slice(&pitch[0]).unwrap();
    assert!(m["counts"]["ok"].as_u64().unwrap() > 0);
}

/// `--metric pitch-rms`: a point's value is the worst spectral pitch RMS over the sea states
/// that `place --sea` reports for the same placement and gains — the max-margin point, and a
/// grid point, (0, 0), given to `place --sea` as a `[[point]]`.
#[test]
fn the_pitch_rms_map_agrees_with_place_sea() {
    let text = format!("{KIM2020_TOML}\n[[point]]\nname = \"o\"\npoint_x_m = 0.0\ncg_x_m = 0.0\n");
    let (_dir, path) = temp_problem(&text);
    let path = path.to_str().unwrap();
    let m = map_json(&[
        path,
        "--grid",
        "3",
        "--gains",
        "paper",
        "--metric",
        "pitch-rms",
    ]);
    assert_eq!(m["metric"], "pitch-rms");
    assert_eq!(m["unit"], "deg");
    let out = cli(&["place", path, "--sea", "--json"]);
    let place: Value = serde_json::from_str(&stdout(&out)).unwrap();
    let worst = |design: &str| {
        place["sea"]
            .as_array()
            .unwrap()
            .iter()
            .filter(|r| r["design"] == design)
            .map(|r| r["spectral_pitch_rms_deg"].as_f64().unwrap())
            .fold(f64::NEG_INFINITY, f64::max)
    };
    let mm = &m["max_margin"];
    assert_eq!(mm["status"], "ok");
    assert_eq!(mm["value"].as_f64().unwrap(), worst("max_margin"));
    // docs/cli.md (`map`): 1.591° in ss4 at the max-margin point with the paper's gains.
    assert!((worst("max_margin") - 1.591).abs() < 2e-3);
    assert!(mm["scenario"].as_str().unwrap().contains("ss4"));
    let centre = &m["points"][4];
    assert_eq!(
        (centre["r_cx_m"].as_f64(), centre["x_g_m"].as_f64()),
        (Some(0.0), Some(0.0))
    );
    assert_eq!(centre["status"], "ok");
    assert_eq!(centre["value"].as_f64().unwrap(), worst("o"));
    assert_eq!(m["scenarios"].as_array().unwrap().len(), 8);
}

/// Bad input is refused before any run, naming the flag (exit 2), and writes nothing.
#[test]
fn bad_flags_are_refused_with_exit_2() {
    let dir = tempfile::tempdir().unwrap();
    let csv = dir.path().join("map.csv");
    let csv = csv.to_str().unwrap();
    for (args, needle) in [
        (&["--grid", "1"][..], "--grid = 1: must be at least 2"),
        (
            &["--grid", "1000"][..],
            "--grid = 1000: must be at least 2 and at most 401",
        ),
        (&["--gains", "1,2"][..], "--gains"),
        (
            &["--gains", "1,-2,3"][..],
            "kd = -2: must be finite and ≥ 0",
        ),
        (&["--gains", "1,2,0"][..], "ki = 0: must be > 0"),
        (
            &["--gains", "paper", "--seed", "3"][..],
            "--seed = 3: seeds the tune",
        ),
        (&["--gains", "soft"][..], "paper, tuned or KP,KD,KI"),
        (&["--gains", "1,nan,3"][..], "finite"),
    ] {
        let out = cli(&[&["map", "--quiet", "--csv", csv], args].concat());
        assert_eq!(out.status.code(), Some(2), "{args:?}: {}", stderr(&out));
        assert!(stderr(&out).contains(needle), "{args:?}: {}", stderr(&out));
        assert!(!std::path::Path::new(csv).exists());
    }
    // A --csv into a directory that does not exist is refused before the tune and the map.
    let out = cli(&["map", "--quiet", "--csv", "/nonexistent-dir/map.csv"]);
    assert_eq!(out.status.code(), Some(2), "{}", stderr(&out));
    assert!(
        stderr(&out).contains("its directory does not exist"),
        "{}",
        stderr(&out)
    );
    // No sea set for --metric pitch-rms; no [tuning] at all.
    let (_d1, p1) = temp_problem(&common::kim2020_without_sea());
    let out = cli(&[
        "map",
        p1.to_str().unwrap(),
        "--quiet",
        "--metric",
        "pitch-rms",
        "--gains",
        "paper",
    ]);
    assert_eq!(out.status.code(), Some(2), "{}", stderr(&out));
    assert!(
        stderr(&out).contains("--metric pitch-rms needs"),
        "{}",
        stderr(&out)
    );
    let start = KIM2020_TOML.find("[tuning]").unwrap();
    let end = KIM2020_TOML.find("[simulation]").unwrap();
    let untuned = format!("{}{}", &KIM2020_TOML[..start], &KIM2020_TOML[end..]);
    let (_d2, p2) = temp_problem(&untuned);
    let out = cli(&["map", p2.to_str().unwrap(), "--quiet", "--gains", "paper"]);
    assert_eq!(out.status.code(), Some(2), "{}", stderr(&out));
    assert!(stderr(&out).contains("[tuning]"), "{}", stderr(&out));
    // --csv onto the problem file is refused and leaves it as it was.
    let (_d3, p3) = temp_problem(KIM2020_TOML);
    let out = cli(&[
        "map",
        p3.to_str().unwrap(),
        "--quiet",
        "--grid",
        "2",
        "--gains",
        "paper",
        "--csv",
        p3.to_str().unwrap(),
    ]);
    assert_eq!(out.status.code(), Some(2), "{}", stderr(&out));
    assert_eq!(std::fs::read_to_string(&p3).unwrap(), KIM2020_TOML);
}
