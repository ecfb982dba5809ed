//! What `tow` and `report` answer from the envelope's own cables (MODEL.md section 9): each
//! condition at its `cable_length_m` / `depth_m`, the winch on `--length`, repeated flags, the
//! report's tow section without a cable length, and an overloaded cable failing the report.

use crate::common;
use common::tow::*;
use common::*;
use towfish_opt::problem::KIM2020_TOML;

/// The built-in file up to its `[tuning]` (no tuning, no scenarios: a quick report), its
/// envelope's `fast` entry replaced by `fast` (its body), with `cable` as its [cable].
fn quick_problem(fast: &str, cable: &str) -> (tempfile::TempDir, std::path::PathBuf) {
    let head = &KIM2020_TOML[..KIM2020_TOML
        .find("# tune-gains:")
        .expect("kim2020 has tuning")];
    let head = head.replacen(
        "name = \"fast\"\nspeed_mps = 2.0\n",
        &format!("name = \"fast\"\n{fast}\n"),
        1,
    );
    assert!(head.contains(fast), "fixture edit");
    temp_problem(&format!("{head}{cable}"))
}

#[test]
fn tow_answers_each_condition_at_its_own_cable() {
    // `fast` with 600 m out; `nominal` is not 600 m out.
    let (_d, path) = quick_problem("speed_mps = 1.5\ncable_length_m = 600.0", CT0);
    let (code, pts, v) = tow_json(Some(&path), "");
    assert_eq!(code, 0);
    assert_eq!(v["solved"], "depth");
    // slow (1.2, 300 m), nominal group (1.5, 300 m), fast (1.5, 600 m).
    assert_eq!(pts.len(), 3, "{pts:?}");
    assert_eq!(pts[1]["conditions"][0], "nominal");
    assert!(
        !pts[1]["conditions"]
            .as_array()
            .unwrap()
            .contains(&"fast".into())
    );
    close(&pts[1], "depth_m", 210.871, 5e-4);
    assert_eq!(pts[2]["conditions"], serde_json::json!(["fast"]));
    close(&pts[2], "length_m", 600.0, 0.0);
    close(&pts[2], "depth_m", 367.325, 5e-4);
    close(&pts[2], "layback_m", 456.816, 5e-4);
    // A condition given by depth is towed at the length that depth needs.
    let (_d, path) = quick_problem("speed_mps = 2.0\ndepth_m = 150.0", CT0);
    let (_, pts, _) = tow_json(Some(&path), "");
    let fast = pts.iter().find(|p| p["conditions"][0] == "fast").unwrap();
    close(fast, "depth_m", 150.0, 1e-6);
    assert!((250.0..300.0).contains(&num(fast, "length_m")), "{fast}");
    // Without [cable] length_m only the conditions with their own cable are listed.
    let no_length = CT0.replace("length_m = 300.0\n", "");
    let (_d, path) = quick_problem("speed_mps = 2.0\ncable_length_m = 300.0", &no_length);
    let (code, pts, _) = tow_json(Some(&path), "");
    assert_eq!(code, 0);
    assert_eq!(pts.len(), 1);
    close(&pts[0], "depth_m", 162.863, 5e-4);
}

#[test]
fn a_length_beyond_the_winch_and_repeated_flags() {
    let (_d, path) = problem_with(&format!("{CT0}max_length_m = 350.0\n"));
    bad_input(
        Some(&path),
        "--length 400",
        "--length = 400: is more than the winch holds ([cable] max_length_m = 350 m)",
    );
    let (code, pts, _) = tow_json(Some(&path), "--length 350");
    assert_eq!(code, 0);
    assert_eq!(pts.len(), 3);
    // Repeats are dropped, the order kept.
    let (_, pts, _) = tow_json(
        Some(&path),
        "--speed 2 --speed 1.5 --speed 2 --length 300 --length 100 --length 300",
    );
    let got: Vec<(f64, f64)> = pts
        .iter()
        .map(|p| (num(p, "speed_mps"), num(p, "length_m")))
        .collect();
    assert_eq!(
        got,
        [(2.0, 300.0), (2.0, 100.0), (1.5, 300.0), (1.5, 100.0)]
    );
}

/// Run `report PROBLEM --out DIR`; (exit code, report.md).
fn report(path: &std::path::Path) -> (i32, String) {
    let out_dir = path.parent().unwrap().join("out");
    let out = report_into(path, &out_dir);
    let code = out.status.code().unwrap();
    let md = std::fs::read_to_string(out_dir.join("report.md")).unwrap_or_default();
    assert!(code != 2 && code != 3, "{}", stderr(&out));
    (code, md)
}

#[test]
fn the_report_fails_a_cable_over_its_breaking_load() {
    // 4000 N breaks below the 4337 N top tension at 1.5 m/s and 300 m.
    let (_d, path) = quick_problem(
        "speed_mps = 2.0",
        "[cable]\ndiameter_m = 0.017\nmass_kgpm = 1.1\nlength_m = 300.0\nbreaking_load_n = 4000.0\n",
    );
    let (code, md) = report(&path);
    assert_eq!(code, 1);
    assert!(md.contains("| overloaded |"), "{md}");
    assert!(md.contains("a safety factor of 0.92"), "{md}");
    // 5000 N holds every speed: the design meets its requirements.
    let (_d, path) = quick_problem(
        "speed_mps = 2.0",
        "[cable]\ndiameter_m = 0.017\nmass_kgpm = 1.1\nlength_m = 300.0\nbreaking_load_n = 5000.0\n",
    );
    let (code, md) = report(&path);
    assert_eq!(code, 0);
    assert!(md.contains("a safety factor of 1.15"), "{md}");
}

#[test]
fn the_report_charts_a_cable_without_a_length_to_its_winch() {
    let (_d, path) = quick_problem(
        "speed_mps = 2.0",
        "[cable]\ndiameter_m = 0.017\nmass_kgpm = 1.1\nmax_length_m = 800.0\n",
    );
    let (code, md) = report(&path);
    assert_eq!(code, 0);
    assert!(md.contains("## Tow chart"), "{md}");
    assert!(
        md.contains("the chart above covers lengths up to 800 m, the winch's"),
        "{md}"
    );
    // The depth / layback table runs to the winch in sixths.
    assert!(md.contains("\n| 800 | "), "{md}");
    assert!(md.contains("figures/cable_shapes.svg"));
}
