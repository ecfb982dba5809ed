//! `towfish-opt tow` (and the cable columns of `place`) from the outside: the table, the JSON
//! and CSV, what is solved for, the statuses and exit codes, and bad input.

use crate::common;
use common::tow::*;
use common::*;
use serde_json::Value;
use towfish_opt::problem::KIM2020_TOML;

#[test]
fn default_run_tows_each_envelope_speed_at_the_cables_length() {
    let (code, out, err) = tow(None, "");
    assert_eq!(code, 0, "{err}");
    has(
        &out,
        "w = 8.5022 N/m in water, C_n = 1.5 (on d), C_t = 0.01 (on πd), EA = 2e7 N",
    );
    let rows: Vec<&str> = out.lines().filter(|l| l.ends_with(" ok")).collect();
    assert_eq!(rows.len(), 3, "{out}");
    let names = [
        "slow, slow_dist_pos, slow_dist_neg ",
        "nominal, dist_pos, dist_neg, pitch_up, ",
        "fast ",
    ];
    for (row, name) in rows.iter().zip(names) {
        assert!(row.starts_with(name), "{row}");
    }
    // From the right: status, safety factor (the cable has a breaking load: 178 kN / 4337 N),
    // stretch (the cable has an EA), φ_c, φ towfish, φ top, T top, layback, depth, cable out.
    let cells: Vec<&str> = rows[1].split_whitespace().rev().take(10).collect();
    assert_eq!(
        cells,
        [
            "ok", "41.04", "0.052", "30.04", "87.31", "33.32", "4337", "200.77", "211.08", "300.00"
        ]
    );
}

#[test]
fn json_schema_and_values_of_the_builtin_cable() {
    let (code, pts, v) = tow_json(None, "");
    assert_eq!(code, 0);
    assert_eq!(v["solved"], "depth");
    assert_eq!(v["target_depth_m"], Value::Null);
    assert_eq!(v["cable"]["length_m"], 300.0);
    close(&v["cable"], "weight_in_water_npm", 8.5022, 5e-5);
    let speeds: Vec<f64> = pts.iter().map(|p| num(p, "speed_mps")).collect();
    assert_eq!(speeds, [1.2, 1.5, 2.0]);
    let towfish_angle = 2450f64.atan2(115.0).to_degrees();
    assert_close("atan2(2450, 115)", towfish_angle, 87.31, 5e-3);
    let keys =
        "length_m depth_m layback_m top_tension_n top_angle_deg critical_angle_deg stretch_m";
    for p in &pts {
        keys.split(' ')
            .for_each(|k| assert!(num(p, k).is_finite(), "{k}"));
        assert_eq!(p["status"], "ok");
        assert_eq!(p["length_m"], 300.0);
        // kim2020's cable breaks at 178 kN.
        close(
            p,
            "safety_factor",
            178_000.0 / num(p, "top_tension_n"),
            1e-12,
        );
        assert_eq!(p.get("note"), None);
        let (f_cx, f_cz) = (num(p, "force_forward_n"), num(p, "force_up_n"));
        close(p, "towfish_angle_deg", f_cz.atan2(f_cx).to_degrees(), 1e-9);
    }
    let nom = &pts[1];
    assert_eq!(nom["conditions"][0], "nominal");
    // EA = 2e7 N: 0.052 m of stretch (inextensible: 211.045 and 200.735 m).
    close(nom, "depth_m", 211.081, 1e-3);
    close(nom, "layback_m", 200.771, 1e-3);
    close(nom, "stretch_m", 0.052, 5e-4);
    close(nom, "top_tension_n", 4337.0, 1.0);
    close(nom, "towfish_angle_deg", towfish_angle, 1e-9);
    close(nom, "critical_angle_deg", 30.037, 5e-4);
    let f_fast = 115.0 * (2.0f64 / 1.5).powi(2);
    close(&pts[2], "force_forward_n", f_fast, 1e-9);
    // The angle falls from the towfish's towards φ_c up the cable.
    let top = num(nom, "top_angle_deg");
    assert!(top > 30.037 && top < towfish_angle, "{top}");
}

#[test]
fn given_lengths_come_back_in_the_given_order_matching_the_table() {
    let (_d, path) = problem_with(CT0);
    let lengths = "--length 600 --length 100 --length 300";
    let (code, pts, _) = tow_json(Some(&path), &format!("--speed 1.5 {lengths}"));
    assert_eq!(code, 0);
    let got: Vec<f64> = pts.iter().map(|p| num(p, "length_m")).collect();
    assert_eq!(got, [600.0, 100.0, 300.0]);
    let table = [
        (367.325, 456.816, 5575.77),
        (87.668, 43.95, 3198.07),
        (210.871, 200.873, 4245.56),
    ];
    for (p, (depth, layback, tension)) in pts.iter().zip(table) {
        close(p, "depth_m", depth, 5e-4);
        close(p, "layback_m", layback, 5e-4);
        close(p, "top_tension_n", tension, 5e-3);
        assert_eq!(p["speed_mps"], 1.5);
        assert_eq!(p["conditions"][0], "nominal");
    }
    let sorted = "--length 100 --length 300 --length 600";
    let (_, pts, _) = tow_json(Some(&path), &format!("--speed 1.5 {sorted}"));
    let depths: Vec<f64> = pts.iter().map(|p| num(p, "depth_m")).collect();
    assert!(depths[0] < depths[1] && depths[1] < depths[2], "{depths:?}");
    // A speed of its own: no conditions, the speed-squared tow force.
    let (_, pts, _) = tow_json(Some(&path), "--speed 1.0");
    assert_eq!(pts[0]["conditions"].as_array().unwrap().len(), 0);
    close(&pts[0], "force_forward_n", 115.0 / 2.25, 1e-9);
    close(&pts[0], "depth_m", 267.140, 5e-4);
    close(&pts[0], "layback_m", 126.354, 5e-4);
}

#[test]
fn depth_solves_the_length_per_envelope_speed() {
    let (code, pts, v) = tow_json(None, "--depth 250");
    assert_eq!(code, 0);
    assert_eq!(v["solved"], "length");
    assert_eq!(v["target_depth_m"], 250.0);
    assert_eq!(pts.len(), 3);
    let lengths: Vec<f64> = pts.iter().map(|p| num(p, "length_m")).collect();
    assert!(250.0 < lengths[0] && lengths[0] < lengths[1], "{lengths:?}");
    assert!(lengths[1] < lengths[2], "{lengths:?}");
    for (p, l) in pts.iter().zip(&lengths) {
        close(p, "depth_m", 250.0, 1e-6);
        assert_eq!(p["status"], "ok");
        // Round trip: the length gives back the depth.
        let u = num(p, "speed_mps");
        let (_, back, _) = tow_json(None, &format!("--speed {u} --length {l}"));
        close(&back[0], "depth_m", 250.0, 1e-6);
    }
    let (_, table, _) = tow(None, "--depth 250");
    has(&table, "Cable length for a towing depth of 250 m");
}

#[test]
fn depth_and_length_solve_the_speed() {
    let (_d, path) = problem_with(CT0);
    let (code, pts, v) = tow_json(Some(&path), "--depth 210.871 --length 300");
    assert_eq!(code, 0);
    assert_eq!(v["solved"], "speed");
    let u = num(&pts[0], "speed_mps");
    assert_close("speed", u, 1.5, 1e-4);
    close(&pts[0], "force_forward_n", 115.0 * (u / 1.5).powi(2), 1e-9);
    close(&pts[0], "depth_m", 210.871, 1e-6);
    let (_, table, _) = tow(Some(&path), "--depth 210.871 --length 300");
    has(&table, "Tow speed for a towing depth of 210.871 m");
}

#[test]
fn unreachable_depths_for_a_length_exit_1_with_a_status() {
    let (_d, path) = problem_with(CT0);
    let (code, pts, _) = tow_json(Some(&path), "--depth 310 --length 300");
    assert_eq!(code, 1);
    assert_eq!(pts[0]["status"], "too_deep");
    assert_eq!(num(&pts[0], "speed_mps"), 0.1, "shows the slowest speed");
    assert!(num(&pts[0], "depth_m") < 300.0);
    has(note(&pts[0]), "deeper than 300 m of cable");
    let (code, pts, _) = tow_json(Some(&path), "--depth 5 --length 300");
    assert_eq!(code, 1);
    assert_eq!(pts[0]["status"], "too_shallow");
    let (code, out, _) = tow(Some(&path), "--depth 310 --length 300");
    assert_eq!(code, 1);
    has(
        &out,
        " too deep\nnote: 310 m is deeper than 300 m of cable tows",
    );
}

#[test]
fn over_determined_request_exits_2() {
    let all3 = "--speed 1 --length 200 --depth 100";
    bad_input(
        None,
        all3,
        "--speed, --length and --depth together are over-determined",
    );
}

#[test]
fn a_depth_beyond_the_winch_exits_1() {
    let (_d, path) = problem_with(&format!("{CT0}max_length_m = 350.0\n"));
    let (code, pts, _) = tow_json(Some(&path), "--depth 300 --speed 2.0");
    assert_eq!(code, 1);
    assert_eq!(pts[0]["status"], "beyond_max_length");
    assert_eq!(num(&pts[0], "length_m"), 350.0, "shows the full winch");
    assert!(num(&pts[0], "depth_m") < 300.0);
    has(
        note(&pts[0]),
        "300 m needs more cable than the winch's max_length_m = 350 m at 2 m/s",
    );
    let (code, pts, _) = tow_json(Some(&path), "--depth 150 --speed 2.0");
    assert_eq!(code, 0);
    assert_eq!(pts[0]["status"], "ok");
}

#[test]
fn breaking_load_gives_the_safety_factor_and_overload() {
    let (_d, strong) = problem_with(&format!("{CT0}breaking_load_n = 20000.0\n"));
    let (code, pts, _) = tow_json(Some(&strong), "");
    assert_eq!(code, 0);
    for p in &pts {
        close(p, "safety_factor", 20000.0 / num(p, "top_tension_n"), 1e-12);
        assert_eq!(p["status"], "ok");
    }
    // 4000 N: the 1.2 and 1.5 m/s tows (4537, 4246 N) overload it, 2.0 m/s (3843 N) does not.
    let (_d2, weak) = problem_with(&format!("{CT0}breaking_load_n = 4000.0\n"));
    let (code, pts, _) = tow_json(Some(&weak), "");
    assert_eq!(code, 1);
    let statuses: Vec<&str> = pts.iter().map(|p| p["status"].as_str().unwrap()).collect();
    assert_eq!(statuses, ["overloaded", "overloaded", "ok"]);
    assert!(num(&pts[1], "safety_factor") < 1.0 && num(&pts[2], "safety_factor") > 1.0);
    has(note(&pts[1]), "exceeds the breaking load 4000 N");
}

#[test]
fn csv_matches_the_json() {
    let (_d, path) = problem_with(&format!("{CT0}breaking_load_n = 4000.0\n"));
    let csv = path.with_file_name("tow.csv");
    let (code, pts, _) = tow_json(Some(&path), &format!("--csv {}", csv.display()));
    assert_eq!(code, 1);
    let text = std::fs::read_to_string(&csv).expect("CSV written");
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    assert_eq!(header.len(), 15);
    assert_eq!((header[0], header[14]), ("conditions", "status"));
    let units = ["_mps", "_n", "_m", "_deg"];
    for h in &header[1..13] {
        assert!(units.iter().any(|u| h.ends_with(u)), "unit in {h}");
    }
    let rows: Vec<Vec<&str>> = lines.map(|l| l.split(',').collect()).collect();
    assert_eq!(rows.len(), pts.len());
    for (row, p) in rows.iter().zip(&pts) {
        assert_eq!(row.len(), header.len());
        let names: Vec<String> = serde_json::from_value(p["conditions"].clone()).unwrap();
        assert_eq!(row[0], names.join(";"));
        for (col, cell) in header.iter().zip(row).skip(1) {
            match *col {
                "status" => assert_eq!(p["status"], **cell),
                _ => close(p, col, cell.parse().unwrap(), 1e-4),
            }
        }
    }
}

#[test]
fn csv_over_the_problem_file_is_refused() {
    let (_d, path) = problem_with(CT0);
    let before = std::fs::read(&path).unwrap();
    let over = format!("--csv {}", path.display());
    bad_input(Some(&path), &over, "refusing to overwrite an input");
    assert_eq!(
        std::fs::read(&path).unwrap(),
        before,
        "problem file unchanged"
    );
}

#[test]
fn bad_flag_values_exit_2_naming_the_flag_and_write_no_csv() {
    let dir = tempfile::tempdir().unwrap();
    let csv = dir.path().join("tow.csv");
    for (args, needle) in [
        ("--speed 0", "--speed = 0: must be in [0.1, 50] m/s"),
        ("--speed nan", "--speed = NaN: must be a finite number"),
        ("--length -5", "--length = -5: must be in [0.001, 100000] m"),
        ("--depth 0", "--depth = 0: must be in [0.001, 100000] m"),
        ("--depth inf", "--depth = inf: must be a finite number"),
        ("--speed 1.5 --speed -1", "--speed = -1: must be in"),
        ("--length 300 --length 0", "--length = 0: must be in"),
    ] {
        bad_input(None, &format!("{args} --csv {}", csv.display()), needle);
        assert!(!csv.exists(), "{args}: no CSV on bad input");
    }
}

#[test]
fn a_problem_without_a_cable_or_a_length_exits_2() {
    let (_d, plain) = problem_with("");
    bad_input(Some(&plain), "", "[cable]");
    let (_d2, no_length) = problem_with(&CT0.replacen("length_m = 300.0\n", "", 1));
    let csv = no_length.with_file_name("tow.csv");
    let csv_arg = format!("--csv {}", csv.display());
    bad_input(Some(&no_length), &csv_arg, "no cable length");
    assert!(!csv.exists());
    // With a length, or a depth to solve for, the same cable tows.
    assert_eq!(tow(Some(&no_length), "--length 300").0, 0);
    assert_eq!(tow(Some(&no_length), "--depth 200").0, 0);
}

#[test]
fn place_shows_each_conditions_cable_depth_and_layback() {
    let out = cli(&["place"]);
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    let text = stdout(&out);
    let mut lines = text
        .lines()
        .skip_while(|l| !l.contains(" cable  depth  layback"));
    let header = lines.next().expect("a table with the cable columns");
    has(header, "u  cable  depth  layback");
    let units = lines.next().expect("the units under the names");
    has(units, "[m/s]    [m]    [m]      [m]");
    let nominal = lines.find(|l| l.starts_with("nominal ")).expect("nominal");
    let cells: Vec<&str> = nominal.split_whitespace().rev().take(4).collect();
    assert_eq!(cells, ["200.8", "211.1", "300.0", "1.500"], "{nominal}");

    let out = cli(&["place", "--json"]);
    let v: Value = serde_json::from_slice(&out.stdout).expect("JSON");
    let conds = v["conditions"].as_array().unwrap();
    assert_eq!(conds.len(), 9);
    for c in conds {
        assert_eq!(c["cable"]["given"], "default_length");
        assert_eq!(c["cable"]["length_m"], 300.0);
    }
    close(&conds[0]["cable"], "depth_m", 211.081, 1e-3);
    close(&conds[0]["cable"], "layback_m", 200.771, 1e-3);
    close(&conds[2]["cable"], "depth_m", 163.262, 1e-3);
}

#[test]
fn place_shows_a_depth_given_entry() {
    let head = &KIM2020_TOML[..KIM2020_TOML.find("[cable]").unwrap()];
    let fast = "name = \"fast\"\nspeed_mps = 2.0";
    assert!(head.contains(fast));
    let text = head.replacen(fast, &format!("{fast}\ndepth_m = 200.0"), 1) + CT0;
    let (_d, path) = temp_problem(&text);
    let out = cli(&["place", path.to_str().unwrap(), "--json"]);
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    let v: Value = serde_json::from_slice(&out.stdout).expect("JSON");
    let fast = &v["conditions"][2];
    assert_eq!(fast["name"], "fast");
    assert_eq!(fast["cable"]["given"], "depth");
    close(&fast["cable"], "depth_m", 200.0, 1e-6);
    assert!(num(&fast["cable"], "length_m") > 300.0);
}

#[test]
fn same_input_same_bytes() {
    for args in ["--json", "--depth 250", "--depth 200 --length 300 --json"] {
        let (a, b) = (tow(None, args), tow(None, args));
        assert_eq!(a.0, 0, "{args}: {}", a.2);
        assert!(!a.1.is_empty());
        assert_eq!(a.1, b.1, "{args}");
    }
}
