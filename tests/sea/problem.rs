//! Sea states and cable runs in problem files (MODEL.md section 10): `[[sea_state]]` entries,
//! the cable-run keys of a scenario and the dynamic cable's `[cable]` keys, read and refused
//! with messages naming the key and the reason (in-process and through the binary, exit 2).

use crate::common;
use common::validation::{exits_2, parsed as ok, rejected_with};
use common::*;
use std::f64::consts::PI;
use towfish_opt::cable::AxialDamping;
use towfish_opt::model::{MotionSpec, TranslationMode};
use towfish_opt::problem::{self, ProblemError};

/// kim2020 with one more scenario (`scenario[19] (sea)`, after its 19) of these keys.
fn with_scenario(keys: &str) -> String {
    format!(
        "{}\n[[scenario]]\nname = \"sea\"\n{keys}\n",
        problem::KIM2020_TOML
    )
}

/// kim2020 with its first sea state's `significant_height_m = 0.88` line replaced by `keys`.
/// kim2020 with these keys in ss3 in place of its H_s, its tow-point RAO taken out (a key
/// may give its own).
fn with_ss3(keys: &str) -> String {
    let rao = "seed = 1\nrao = [[0.0, 1.0], [0.6, 1.0], [0.8, 0.8], [1.0, 0.45], [1.2, 0.2], \
               [1.5, 0.05], [2.0, 0.0]]\n";
    let text = kim2020_edited("significant_height_m = 0.88", keys);
    assert!(text.contains(rao), "fixture: ss3's RAO moved");
    text.replacen(rao, "seed = 1\n", 1)
}

#[test]
fn kim2020_has_three_head_sea_states_and_an_elastic_cable() {
    let p = kim2020();
    let names: Vec<&str> = p.sea_states.iter().map(|s| s.name.as_str()).collect();
    assert_eq!(names, ["ss3", "ss4", "ss5"]);
    let ss4 = p.sea_state("ss4").expect("ss4");
    assert_eq!((ss4.significant_height, ss4.peak_period), (1.88, 8.8));
    assert_eq!((ss4.gamma, ss4.components, ss4.seed), (3.3, 200, 2));
    assert!((ss4.heading - PI).abs() < 1e-15);
    // The illustrative tow-point RAO of a ~60 m survey vessel in head seas.
    let rao = ss4
        .rao
        .as_ref()
        .expect("kim2020's sea states have a tow-point RAO");
    assert_eq!(rao.rows()[3], (1.0, 0.45));
    assert_eq!(
        (ss4.rao_gain(0.3), ss4.rao_gain(0.9), ss4.rao_gain(3.0)),
        (1.0, 0.625, 0.0)
    );
    let seeds: Vec<u64> = p.sea_states.iter().map(|s| s.seed).collect();
    assert_eq!(seeds, [1, 2, 3]);
    let cable = p.cable.as_ref().unwrap();
    assert_eq!(cable.axial_stiffness, Some(2.0e7));
    assert_eq!(cable.axial_damping, AxialDamping::Ratio(0.5));
    assert_eq!(
        p.scenarios
            .iter()
            .filter(|s| s.is_cable())
            .map(|s| s.name.as_str())
            .collect::<Vec<_>>(),
        ["sea_ss3", "sea_ss4", "sea_ss5", "heave_1m_8s"]
    );
}

#[test]
fn a_cable_run_takes_its_defaults_from_the_cable_and_the_file() {
    let p = ok(&with_scenario(
        "mode = \"cable\"\nsea_state = \"ss4\"\nhorizon_s = 600.0",
    ));
    let s = p.scenario("sea").unwrap();
    assert!(s.is_cable());
    assert_eq!(s.mode(), TranslationMode::Free);
    let run = s.cable_run().unwrap();
    assert_eq!(run.motion, MotionSpec::SeaState("ss4".into()));
    assert_eq!(
        (run.cable_length, run.segments, run.warmup),
        (300.0, 40, 60.0)
    );

    let p = ok(&with_scenario(
        "mode = \"cable\"\nheave = { amplitude_m = 1.0, period_s = 8.0 }\ncable_length_m = 200.0\n\
         segments = 80\nwarmup_s = 30.0\nhorizon_s = 300.0",
    ));
    let run = p.scenario("sea").unwrap().cable_run().cloned().unwrap();
    assert_eq!(
        run.motion,
        MotionSpec::Regular {
            amplitude: 1.0,
            period: 8.0
        }
    );
    assert_eq!(
        (run.cable_length, run.segments, run.warmup),
        (200.0, 80, 30.0)
    );

    let p = ok(&with_scenario("mode = \"cable\"\nhorizon_s = 120.0"));
    assert_eq!(
        p.scenario("sea").unwrap().cable_run().unwrap().motion,
        MotionSpec::Calm
    );
}

#[test]
fn sea_state_keys_are_read_in_si() {
    let p = ok(&with_ss3(
        "significant_height_m = 1.0\ngamma = 1.0\nheading_deg = 0.0\ncomponents = 50\n\
         rao = [[0.0, 1.0], [1.0, 0.8], [2.0, 0.2]]",
    ));
    let s = &p.sea_states[0];
    assert_eq!((s.gamma, s.heading, s.components), (1.0, 0.0, 50));
    let rao = s.rao.as_ref().unwrap();
    assert_eq!(rao.rows(), [(0.0, 1.0), (1.0, 0.8), (2.0, 0.2)]);
    assert!((s.rao_gain(1.5) - 0.5).abs() < 1e-15);
}

#[test]
fn the_dynamic_cable_keys_are_read() {
    let p = ok(&kim2020_edited(
        "axial_stiffness_n = 2.0e7",
        "axial_stiffness_n = 2.0e7\nadded_mass_coefficient = 0.8\naxial_damping_ns = 5000.0",
    ));
    let c = p.cable.unwrap();
    assert_eq!(c.added_mass_coefficient, 0.8);
    assert_eq!(c.axial_damping, AxialDamping::Coefficient(5000.0));
    assert_eq!(c.mass_per_length, 1.1);
    // A cable given by its weight in water: m = w/g + ρπd²/4.
    let p = ok(&kim2020_edited(
        "mass_kgpm = 1.1",
        "weight_in_water_npm = 8.5",
    ));
    let m = 8.5 / 9.8 + 1024.0 * PI * 0.017f64.powi(2) / 4.0;
    assert!((p.cable.unwrap().mass_per_length - m).abs() < 1e-12);
}

#[test]
fn bad_sea_states_are_refused_naming_the_key_and_the_reason() {
    let ss3 = "sea_state[0] (ss3)";
    let cases: Vec<(String, String, &str)> = vec![
        (
            with_ss3("significant_height_m = 0.0"),
            format!("{ss3}.significant_height_m = 0"),
            "must be in [0.001, 30] m",
        ),
        (
            with_ss3("significant_height_m = -1.0"),
            format!("{ss3}.significant_height_m = -1"),
            "must be in [0.001, 30] m",
        ),
        (
            kim2020_edited("peak_period_s = 7.5", "peak_period_s = 0.0"),
            format!("{ss3}.peak_period_s = 0"),
            "must be in [0.1, 100] s",
        ),
        (
            kim2020_edited("peak_period_s = 7.5", "peak_period_s = -7.5"),
            format!("{ss3}.peak_period_s = -7.5"),
            "must be in [0.1, 100] s",
        ),
        (
            with_ss3("significant_height_m = 0.88\ngamma = 0.5"),
            format!("{ss3}.gamma = 0.5"),
            "must be in [1, 10]",
        ),
        (
            with_ss3("significant_height_m = 0.88\ngamma = 12.0"),
            format!("{ss3}.gamma = 12"),
            "must be in [1, 10]",
        ),
        (
            with_ss3("significant_height_m = 0.88\ncomponents = 39"),
            format!("{ss3}.components = 39"),
            "must be in [40, 10000]",
        ),
        (
            with_ss3("significant_height_m = 0.88\nheading_deg = nan"),
            format!("{ss3}.heading_deg = NaN"),
            "must be a finite number",
        ),
        (
            with_ss3("significant_height_m = 0.88\nrao = [[0.5, 1.0], [0.4, 1.0]]"),
            format!("{ss3}.rao[1] = [0.4, 1]"),
            "must be above the previous row's 0.5 rad/s (rows strictly ascending)",
        ),
        (
            with_ss3("significant_height_m = 0.88\nrao = [[0.5, 1.0], [0.6, -0.5]]"),
            format!("{ss3}.rao[1] = [0.6, -0.5]"),
            "gain -0.5 must not be negative",
        ),
        (
            with_ss3("significant_height_m = 0.88\nrao = [[nan, 1.0]]"),
            format!("{ss3}.rao[0] = [NaN, 1]"),
            "must be finite numbers",
        ),
        (
            with_ss3("significant_height_m = 0.88\nrao = [[0.5]]"),
            format!("{ss3}.rao[0] = [0.5]"),
            "must be [omega_radps, gain] (2 numbers), got 1",
        ),
        (
            with_ss3("significant_height_m = 0.88\nrao = []"),
            format!("{ss3}.rao = []"),
            "needs at least one row",
        ),
        (
            with_ss3("significant_height_m = 0.88\nrao = [[0.5, 1e9]]"),
            format!("{ss3}.rao[0][1] = 1e9"),
            "must be in [0, 100]",
        ),
        (
            kim2020_edited("name = \"ss4\"", "name = \"ss3\""),
            "sea_state[1] (ss3).name = \"ss3\"".into(),
            "duplicate sea_state name",
        ),
        (
            kim2020_edited("name = \"ss4\"", "name = \" \""),
            "sea_state[1].name".into(),
            "must not be empty",
        ),
    ];
    for (text, prefix, reason) in &cases {
        rejected_with(text, prefix, reason);
    }
    // An unknown key names the entry too.
    match problem::parse(&with_ss3("height_m = 1.0"), "p.toml") {
        Err(e @ ProblemError::Syntax { .. }) => {
            let msg = e.to_string();
            assert!(
                msg.contains("sea_state[0] (ss3)") && msg.contains("height_m"),
                "{msg}"
            );
        }
        other => panic!("want a syntax error, got {other:?}"),
    }
}

#[test]
fn bad_cable_runs_are_refused_naming_the_key_and_the_reason() {
    let sea = "scenario[19] (sea)";
    let cable = |keys: &str| with_scenario(&format!("mode = \"cable\"\nhorizon_s = 600.0\n{keys}"));
    let no_cable = format!(
        "{}[[scenario]]\nname = \"sea\"\nmode = \"cable\"\nhorizon_s = 600.0\n",
        &problem::KIM2020_TOML[..problem::KIM2020_TOML.find("# The tow cable").unwrap()]
    );
    let cases: Vec<(String, String, &str)> = vec![
        (
            cable("sea_state = \"ss9\""),
            format!("{sea}.sea_state = \"ss9\""),
            "names no [[sea_state]] entry (known: ss3, ss4, ss5)",
        ),
        (
            cable("sea_state = \"ss4\"\nheave = { amplitude_m = 1.0, period_s = 8.0 }"),
            format!("{sea}.heave"),
            "give sea_state or heave, not both",
        ),
        (
            cable("heave = { amplitude_m = -1.0, period_s = 8.0 }"),
            format!("{sea}.heave.amplitude_m = -1"),
            "must be in [0, 30] m",
        ),
        (
            cable("heave = { amplitude_m = 1.0, period_s = 0.0 }"),
            format!("{sea}.heave.period_s = 0"),
            "must be in [0.1, 100] s",
        ),
        (
            with_scenario("horizon_s = 600.0\nwarmup_s = 10.0"),
            format!("{sea}.warmup_s = 10"),
            "is only valid with mode = \"cable\"",
        ),
        (
            with_scenario("mode = \"free\"\nsea_state = \"ss4\""),
            format!("{sea}.sea_state = \"ss4\""),
            "is only valid with mode = \"cable\"",
        ),
        (
            with_scenario("segments = 10"),
            format!("{sea}.segments = 10"),
            "is only valid with mode = \"cable\"",
        ),
        (
            with_scenario("cable_length_m = 100.0"),
            format!("{sea}.cable_length_m = 100"),
            "is only valid with mode = \"cable\"",
        ),
        (
            no_cable,
            // Cut before "# The tow cable", kim2020 keeps its first 14 scenarios.
            "scenario[14] (sea).mode = \"cable\"".into(),
            "needs a [cable] table with axial_stiffness_n",
        ),
        (
            kim2020_edited("axial_stiffness_n = 2.0e7", "")
                + "\n[[scenario]]\nname = \"sea\"\nmode = \"cable\"\nhorizon_s = 600.0\n",
            format!("{sea}.mode = \"cable\""),
            "needs cable.axial_stiffness_n (EA, N) in [cable]",
        ),
        (
            cable("warmup_s = 600.0"),
            format!("{sea}.warmup_s = 600"),
            "must be in [0, horizon_s = 600 s)",
        ),
        (
            with_scenario("mode = \"cable\""),
            format!("{sea}.warmup_s = 60"),
            "must be in [0, horizon_s = 60 s): statistics start after the warm-up (default 60 s",
        ),
        (
            cable("warmup_s = -1.0"),
            format!("{sea}.warmup_s = -1"),
            "must be in [0, horizon_s = 600 s)",
        ),
        (
            cable("segments = 1"),
            format!("{sea}.segments = 1"),
            "must be in [2, 1000]",
        ),
        (
            cable("segments = 5000"),
            format!("{sea}.segments = 5000"),
            "must be in [2, 1000]",
        ),
        (
            cable("cable_length_m = 0.0"),
            format!("{sea}.cable_length_m = 0"),
            "must be in [0.001, 100000] m",
        ),
        (
            kim2020_edited(
                "axial_stiffness_n = 2.0e7",
                "axial_stiffness_n = 2.0e7\nmax_length_m = 500.0",
            ) + "\n[[scenario]]\nname = \"sea\"\nmode = \"cable\"\nhorizon_s = 600.0\ncable_length_m = 600.0\n",
            format!("{sea}.cable_length_m = 600"),
            "is more than the winch holds (max_length_m = 500 m)",
        ),
        (
            kim2020_edited("length_m = 300.0 ", "")
                + "\n[[scenario]]\nname = \"sea\"\nmode = \"cable\"\nhorizon_s = 600.0\n",
            format!("{sea}.cable_length_m"),
            "a cable run needs cable_length_m here or length_m in [cable]",
        ),
        (
            kim2020_edited("mode = \"heave\"", "mode = \"heave\"")
                .replace("[tuning]\n", "[tuning]\nmode = \"cable\"\n"),
            "tuning.mode = \"cable\"".into(),
            "tuning runs the constant-tow-force modes only",
        ),
    ];
    for (text, prefix, reason) in &cases {
        rejected_with(text, prefix, reason);
    }
}

#[test]
fn bad_dynamic_cable_keys_are_refused_naming_the_key_and_the_reason() {
    let edit = |keys: &str| {
        kim2020_edited(
            "axial_stiffness_n = 2.0e7",
            &format!("axial_stiffness_n = 2.0e7\n{keys}"),
        )
    };
    rejected_with(
        &edit("added_mass_coefficient = -1.0"),
        "cable.added_mass_coefficient = -1",
        "must be in [0, 10]",
    );
    rejected_with(
        &edit("axial_damping_ns = -5.0"),
        "cable.axial_damping_ns = -5",
        "must be in [0, 1e12] N s",
    );
    rejected_with(
        &edit("axial_damping_ratio = 20.0"),
        "cable.axial_damping_ratio = 20",
        "must be in [0, 10]",
    );
    rejected_with(
        &edit("axial_damping_ns = 100.0\naxial_damping_ratio = 0.5"),
        "cable.axial_damping_ratio = 0.5",
        "give axial_damping_ns or axial_damping_ratio, not both",
    );
}

#[test]
fn bad_sea_input_through_the_binary_exits_2_naming_the_key() {
    let (_d, path) = temp_problem(
        &(with_ss3("significant_height_m = -1.0")
            + "\n[[scenario]]\nname = \"sea\"\nmode = \"cable\"\nsea_state = \"ss9\"\nhorizon_s = 600.0\n"),
    );
    let p = path.to_str().unwrap();
    for command in ["place", "simulate"] {
        exits_2(
            &[command, p],
            &[
                "sea_state[0] (ss3).significant_height_m = -1: must be in [0.001, 30] m",
                "scenario[19] (sea).sea_state = \"ss9\": names no [[sea_state]] entry",
            ],
        );
    }
}

#[test]
fn simulate_runs_cable_scenarios_beside_the_constant_tow_ones() {
    let text = with_scenario("mode = \"cable\"\nsea_state = \"ss4\"\nhorizon_s = 600.0");
    let (_d, path) = temp_problem(&text);
    let p = path.to_str().unwrap();
    // A constant-tow run and the cable run together: both tables, and JSON with both lists.
    let args = [
        "simulate",
        p,
        "--scenario",
        "c",
        "--scenario",
        "sea",
        "--horizon",
        "90",
    ];
    let out = cli(&args);
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    let text_out = stdout(&out);
    assert!(text_out.contains("Settling time"), "{text_out}");
    assert!(text_out.contains("Cable runs (MODEL.md §10)"), "{text_out}");
    let row = text_out
        .lines()
        .find(|l| l.starts_with("sea "))
        .expect("sea row");
    assert!(row.contains("ss4 H_s 1.88 m T_p 8.8 s"), "{row}");
    let out = cli(&[&args[..], &["--json"]].concat());
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).expect("JSON");
    assert_eq!(v["runs"][0]["name"], "c");
    assert_eq!(v["cable_runs"][0]["scenario"], "sea");
    assert_eq!(v["cable_runs"][0]["analysed_s"].as_f64(), Some(30.01));
    // The library's own list: every scenario but the five cable runs and the 6-DOF run
    // (c_roll20) is a constant-tow run.
    let problem = ok(&text);
    let runnable: Vec<&str> = problem
        .scenarios
        .iter()
        .filter(|s| s.is_pitch_plane())
        .map(|s| s.name.as_str())
        .collect();
    assert_eq!(runnable.len(), problem.scenarios.len() - 6);
    assert!(!runnable.contains(&"sea"));
}

#[test]
fn a_cable_run_at_a_condition_towing_at_a_depth_takes_its_cable_and_must_span_the_depth() {
    let deep = format!(
        "{}\n[[envelope]]\nname = \"deep\"\ndepth_m = 250.0\n\n[[scenario]]\nname = \"sea\"\n\
         condition = \"deep\"\nmode = \"cable\"\nhorizon_s = 600.0\n",
        problem::KIM2020_TOML
    );
    let p = ok(&deep);
    let cond = p.envelope.iter().find(|k| k.name == "deep").unwrap();
    let want = cond.cable.as_ref().unwrap().length;
    // tow --depth 250 at 1.5 m/s: about 372 m of cable.
    assert!((want - 372.3).abs() < 1.0, "{want}");
    let run = p.scenario("sea").unwrap().cable_run().cloned().unwrap();
    assert_eq!(run.cable_length, want);
    rejected_with(
        &deep.replace(
            "horizon_s = 600.0\n",
            "horizon_s = 600.0\ncable_length_m = 240.0\n",
        ),
        "scenario[19] (sea).cable_length_m = 240",
        "is shorter than the depth it must span: condition \"deep\" tows at depth_m = 250.000 m",
    );
}
