//! `towfish-opt place` from the outside: exit codes, messages naming the key, JSON.

use crate::common;
use common::*;

/// Run `place` on an edited kim2020 file; assert exit 2, a message naming `key`, no stdout.
#[track_caller]
fn rejected(text: &str, key: &str, reason: &str) {
    let (_dir, path) = temp_problem(text);
    let out = cli(&["place", path.to_str().unwrap()]);
    let err = stderr(&out);
    assert_eq!(out.status.code(), Some(2), "exit code; stderr: {err}");
    assert!(err.contains(key), "message should name `{key}`: {err}");
    assert!(err.contains(reason), "message should say `{reason}`: {err}");
    assert!(
        stdout(&out).is_empty(),
        "no output on bad input: {}",
        stdout(&out)
    );
}

#[test]
fn negative_mass_is_rejected_naming_the_key() {
    rejected(
        &kim2020_edited("mass_kg = 300.0", "mass_kg = -3"),
        "vehicle.mass_kg = -3",
        "must be in [0.1, 1e7] kg",
    );
}

#[test]
fn nan_is_rejected_naming_the_key() {
    rejected(
        &kim2020_edited("area_m2 = 0.025", "area_m2 = nan"),
        "elevators.area_m2 = NaN",
        "finite",
    );
}

#[test]
fn unknown_key_is_rejected_with_its_line() {
    let text = kim2020_edited("mass_kg = 300.0", "mass_kg = 300.0\nmass_lb = 661.0");
    rejected(&text, "vehicle", "unknown field `mass_lb`");
    let (_dir, path) = temp_problem(&text);
    let err = stderr(&cli(&["place", path.to_str().unwrap()]));
    assert!(err.contains(":10:"), "line 10 of the file: {err}");
}

#[test]
fn missing_key_is_rejected_naming_it() {
    rejected(
        &kim2020_edited("lever_arm_m = 1.7 ", "# no lever arm "),
        "elevators",
        "missing field `lever_arm_m`",
    );
}

#[test]
fn wrong_type_is_rejected_naming_the_key() {
    rejected(
        &kim2020_edited("speed_mps = 1.5 ", "speed_mps = \"fast\" "),
        "tow.speed_mps",
        "invalid type",
    );
}

#[test]
fn syntax_error_gives_line_and_column() {
    let text = kim2020_edited("[tow]", "[tow");
    let (_dir, path) = temp_problem(&text);
    let out = cli(&["place", path.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(2));
    let line = text.lines().position(|l| l.starts_with("[tow")).unwrap() + 1;
    assert!(
        stderr(&out).contains(&format!(":{line}:")),
        "{}",
        stderr(&out)
    );
}

#[test]
fn impossible_envelope_values_are_rejected_naming_the_condition() {
    rejected(
        &kim2020_edited("speed_mps = 1.2", "speed_mps = -1.2"),
        "envelope[1] (slow).speed_mps = -1.2",
        "must be in [0.1, 50] m/s",
    );
    rejected(
        &kim2020_edited("pitch_target_deg = 3.0", "pitch_target_deg = 60.0"),
        "envelope[7] (pitch_up).pitch_target_deg = 60",
        "(-45, 45)",
    );
    rejected(
        &kim2020_edited("name = \"slow\"", "name = \"nominal\""),
        "envelope[1] (nominal).name",
        "duplicate",
    );
    rejected(
        &kim2020_edited(
            "cg_x_range_m = [-0.08, 0.08]",
            "cg_x_range_m = [0.08, -0.08]",
        ),
        "placement.cg_x_range_m",
        "lower end",
    );
    rejected(
        &kim2020_edited("preferred_cg_x_m = 0.03", "preferred_cg_x_m = 0.5"),
        "placement.preferred_cg_x_m = 0.5",
        "placement range",
    );
    let rule = kim2020_edited(
        "name = \"fast\"",
        "name = \"fast\"\nforce_forward_rule = \"cubic\"",
    );
    rejected(
        &rule,
        "envelope[2] (fast).force_forward_rule",
        "unknown variant `cubic`",
    );
}

#[test]
fn every_bad_value_is_reported_at_once() {
    let text = kim2020_edited("mass_kg = 300.0", "mass_kg = 0.0").replacen(
        "buoyancy_n = 490.0",
        "buoyancy_n = -1.0",
        1,
    );
    rejected(&text, "vehicle.mass_kg = 0", "must be in [0.1, 1e7] kg");
    rejected(&text, "vehicle.buoyancy_n = -1", "must be in [0, 1e8] N");
}

#[test]
fn missing_problem_file_is_bad_input() {
    let out = cli(&["place", "/nonexistent/problem.toml"]);
    assert_eq!(out.status.code(), Some(2));
    assert!(stderr(&out).contains("/nonexistent/problem.toml"));
}

#[test]
fn nan_flag_is_bad_input() {
    let out = cli(&["place", "--rcx", "NaN"]);
    assert_eq!(out.status.code(), Some(2));
    assert!(stderr(&out).contains("--rcx"), "{}", stderr(&out));
}

#[test]
fn builtin_problem_places_with_exit_0_and_json_has_the_same_numbers() {
    let out = cli(&["place"]);
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    let text = stdout(&out);
    assert!(text.contains("323.136"), "capacity in the table");
    assert!(
        text.contains("[-0.12250, 0.14128]"),
        "r_cx limits in the table"
    );
    let out = cli(&["place", "--json"]);
    assert_eq!(out.status.code(), Some(0));
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).expect("one JSON document");
    assert_eq!(v["max_margin"]["status"], "feasible");
    assert_close(
        "json capacity",
        v["conditions"][0]["capacity_nm"].as_f64().unwrap(),
        323.136,
        5e-4,
    );
    assert_close(
        "json r_cx,max",
        v["conditions"][0]["rcx_at_cg_cb_m"]["hi"].as_f64().unwrap(),
        0.14128,
        5e-6,
    );
    let c = v["points"]
        .as_array()
        .unwrap()
        .iter()
        .find(|p| p["name"] == "c")
        .unwrap();
    assert_eq!(c["case"], "c");
    assert_close(
        "json (c) margin",
        c["entries"][0]["margin_nm"].as_f64().unwrap(),
        311.84,
        5e-3,
    );
}

#[test]
fn infeasible_envelope_exits_1_and_names_the_condition() {
    let text = format!(
        "{}\n[[envelope]]\nname = \"storm\"\ndisturbance_nm = 1000.0\n",
        kim2020_edited("name = \"pitch_down\"", "name = \"pitch_down\"")
    );
    let (_dir, path) = temp_problem(&text);
    let out = cli(&["place", path.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(1), "{}", stderr(&out));
    let s = stdout(&out);
    assert!(s.contains("INFEASIBLE"), "{s}");
    assert!(
        s.contains("cannot be met anywhere in the box: storm"),
        "{s}"
    );
}

#[test]
fn same_input_gives_the_same_bytes() {
    let a = cli(&["place", "--json"]);
    let b = cli(&["place", "--json"]);
    assert_eq!(a.stdout, b.stdout);
}

#[test]
fn an_empty_envelope_list_is_bad_input() {
    // Drop every [[envelope]] table, then say `envelope = []` at the top level.
    let mut kept = String::new();
    let mut skip = false;
    for line in towfish_opt::problem::KIM2020_TOML.lines() {
        if line.starts_with("[[envelope]]") {
            skip = true;
            continue;
        }
        if skip && line.starts_with('[') {
            skip = false;
        }
        if !skip {
            kept.push_str(line);
            kept.push('\n');
        }
    }
    let kept = kept.replacen("name = \"kim2020\"", "name = \"kim2020\"\nenvelope = []", 1);
    rejected(&kept, "envelope = []", "at least one condition");
}

#[test]
fn huge_disturbances_are_an_infeasible_answer_not_a_solver_failure() {
    for d in ["1e12", "-1e15"] {
        let (_d, path) = temp_problem(&kim2020_edited(
            "disturbance_nm = 50.0\n",
            &format!("disturbance_nm = {d}\n"),
        ));
        let out = cli(&["place", path.to_str().unwrap()]);
        assert_eq!(out.status.code(), Some(1), "{d}: {}", stderr(&out));
        assert!(stdout(&out).contains("INFEASIBLE"), "{d}");
    }
}

#[test]
fn place_tables_fit_100_columns_and_write_newton_metres_one_way() {
    // kim2020 in 100 columns; the foil's four columns cost the NACA problem a few more.
    for (problem, width) in [(None, 100), (Some("problems/kim2020-naca0018.toml"), 105)] {
        let path = problem.map(|p| format!("{}/{p}", env!("CARGO_MANIFEST_DIR")));
        let mut args = vec!["place"];
        args.extend(path.as_deref());
        let text = stdout(&cli(&args));
        assert!(
            text.contains("1a. Elevator capacity")
                && text.contains("1b. The paper's analytic limits")
        );
        // Every line but the file's own title.
        for line in text.lines().skip(1) {
            assert!(
                line.chars().count() <= width,
                "{} columns: {line}",
                line.chars().count()
            );
        }
        assert!(!text.contains("N.m") && !text.contains("m^2"), "{text}");
        assert!(text.contains("N·m") && text.contains("m² each"));
    }
}

#[test]
fn place_cites_the_paper_not_the_seed() {
    let text = stdout(&cli(&["place"]));
    assert!(text.contains("Kim et al. 2020, Eq. 7-9"), "{text}");
    assert!(!text.contains("seed"), "{text}");
}

#[test]
fn place_json_design_fields_carry_their_unit() {
    let out = cli(&["place", "--json"]);
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).expect("JSON");
    for design in [
        &v["preferred"],
        &v["max_margin"]["design"],
        &v["minimum_area"]["placement"]["design"],
    ] {
        let keys: Vec<&str> = design
            .as_object()
            .unwrap()
            .keys()
            .map(String::as_str)
            .collect();
        let mut want = ["r_cx_m", "x_g_m", "h_c_m", "z_g_m"];
        want.sort_unstable();
        assert_eq!(keys, want, "{design}");
    }
    assert_close(
        "json max-margin r_cx",
        v["max_margin"]["design"]["r_cx_m"].as_f64().unwrap(),
        0.04462,
        5e-6,
    );
}
