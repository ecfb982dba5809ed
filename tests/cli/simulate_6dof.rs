//! `towfish-opt simulate` with six-degree-of-freedom runs (MODEL.md §11): kim2020's `c_roll20`
//! and `--mode 6dof` runs in the JSON (`six_dof_runs`, equal to the library's), the text table,
//! the 6-DOF CSV, and the 6-DOF flags refused (exit 2, the flag named, nothing written) where
//! no 6-DOF run is selected or their values are out of bounds.

use crate::common;
use common::validation::exits_2;
use common::*;

use towfish_opt::analysis::{
    ModeOverride, RunOptions, SIX_DOF_CSV_HEADER, ScenarioOverrides, SixDofOverrides,
    run_six_dof_scenario,
};
use towfish_opt::model::LateralStep;

/// `simulate ARGS --json` (exit 0).
fn json(args: &[&str]) -> serde_json::Value {
    let out = cli(&[args, &["--json"]].concat());
    assert_eq!(out.status.code(), Some(0), "{args:?}: {}", stderr(&out));
    serde_json::from_slice(&out.stdout).expect("JSON")
}

/// The library's record of scenario `name` of the built-in problem with `overrides`, as JSON.
fn library(name: &str, overrides: &ScenarioOverrides) -> serde_json::Value {
    let p = kim2020();
    let mut s = p.scenario(name).unwrap().clone();
    overrides.apply(&mut s);
    let opts = RunOptions {
        band: p.simulation.band,
        sample_interval: None,
        integrator: Default::default(),
    };
    serde_json::to_value(run_six_dof_scenario(&p, &s, &opts).unwrap()).unwrap()
}

#[test]
fn c_roll20_is_a_six_dof_run_in_the_json() {
    let v = json(&["simulate", "--scenario", "c_roll20"]);
    assert_eq!(v["runs"], serde_json::json!([]));
    assert_eq!(v["cable_runs"], serde_json::json!([]));
    let r = &v["six_dof_runs"][0];
    assert_eq!(v["six_dof_runs"].as_array().unwrap().len(), 1);
    assert_eq!(*r, library("c_roll20", &ScenarioOverrides::default()));
    assert_eq!(r["name"], "c_roll20");
    assert_eq!(r["mode"], "6dof");
    assert_eq!(r["horizon_s"], 60.0);
    assert_eq!(r["roll"]["measured_from_s"], 1.0);
    assert_eq!(r["roll"]["target_deg"], 0.0);
    assert_eq!(r["metrics"]["settling_status"], "settled");
    for key in [
        "peak_deviation_deg",
        "final_heel_deg",
        "final_roll_deg",
        "rms_deg",
        "tail_max_deviation_deg",
    ] {
        assert!(r["roll"][key].as_f64().is_some(), "roll.{key}: {r}");
    }
    // A 20 N·m roll step heels it by degrees.
    assert!(
        r["roll"]["peak_deviation_deg"].as_f64().unwrap() > 1.0,
        "{r}"
    );
    assert_eq!(r["stability"]["status"], "linearised");
    let mode = &r["stability"]["roll_mode"];
    for key in [
        "natural_frequency_rad_per_s",
        "damped_frequency_rad_per_s",
        "damping_ratio",
    ] {
        assert!(mode[key].as_f64().is_some(), "roll_mode.{key}: {r}");
    }
    if r["roll_kp"] == 0.0 && r["roll_kd"] == 0.0 && r["roll_ki"] == 0.0 {
        // Without roll control the elevators move together, and the roll mode is the
        // towfish's own (MODEL.md §11: 9.037 rad/s whatever the elevators' roll damping).
        assert_eq!(r["final_left_elevator_deg"], r["final_right_elevator_deg"]);
        assert_close(
            "roll ω_n",
            mode["natural_frequency_rad_per_s"].as_f64().unwrap(),
            9.037,
            1e-3,
        );
    }
}

#[test]
fn mode_6dof_runs_a_pitch_plane_scenario_in_six_degrees_of_freedom() {
    let args = [
        "simulate",
        "--scenario",
        "c_dist50",
        "--mode",
        "6dof",
        "--horizon",
        "60",
        "--roll-moment",
        "20@1",
        "--roll-kp",
        "2",
        "--roll-kd",
        "0.5",
        "--roll-ki",
        "1",
        "--initial-roll",
        "2",
    ];
    let v = json(&args);
    assert_eq!(v["runs"], serde_json::json!([]));
    let r = &v["six_dof_runs"][0];
    assert_eq!(r["name"], "c_dist50");
    assert_eq!(
        (r["roll_kp"].as_f64(), r["roll_ki"].as_f64()),
        (Some(2.0), Some(1.0))
    );
    // Settling from the last step of any kind: the roll moment at 1 s after M_d at 0.
    assert_eq!(r["metrics"]["measured_from_s"], 1.0);
    let overrides = ScenarioOverrides {
        mode: Some(ModeOverride::SixDof),
        horizon: Some(60.0),
        lateral: SixDofOverrides {
            roll_moments: Some(vec![LateralStep {
                magnitude: 20.0,
                start: 1.0,
            }]),
            roll_kp: Some(2.0),
            roll_kd: Some(0.5),
            roll_ki: Some(1.0),
            initial_roll: Some(2f64.to_radians()),
            ..Default::default()
        },
        ..Default::default()
    };
    assert_eq!(*r, library("c_dist50", &overrides));
    // Without lateral inputs a 6-DOF run is the free pitch plane (MODEL.md §11, to rounding).
    let six = json(&[
        "simulate",
        "--scenario",
        "c_dist50",
        "--mode",
        "6dof",
        "--horizon",
        "60",
    ]);
    let free = json(&[
        "simulate",
        "--scenario",
        "c_dist50",
        "--mode",
        "free",
        "--horizon",
        "60",
    ]);
    let (a, b) = (
        &six["six_dof_runs"][0]["metrics"],
        &free["runs"][0]["metrics"],
    );
    for key in [
        "final_pitch_deg",
        "final_elevator_deg",
        "peak_deviation_deg",
        "iae_deg_s",
    ] {
        assert_close(
            key,
            a[key].as_f64().unwrap(),
            b[key].as_f64().unwrap(),
            1e-9,
        );
    }
    assert_eq!(a["settling_status"], b["settling_status"]);
    assert_eq!(six["six_dof_runs"][0]["roll"]["final_roll_deg"], 0.0);
}

#[test]
fn the_text_output_has_a_six_dof_table() {
    let out = cli(&["simulate", "--scenario", "c", "--scenario", "c_roll20"]);
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    let text = stdout(&out);
    let (pitch, six) = text.split_once("6-DOF runs (MODEL.md §11)").expect(&text);
    assert!(
        pitch.contains("Settling time t_s") && pitch.contains("\nc "),
        "{text}"
    );
    assert!(!pitch.contains("c_roll20"), "{text}");
    let header = six.lines().nth(1).unwrap();
    for column in [
        "t_s φ",
        "peak |φ − φ_d|",
        "final |φ|",
        "φ RMS",
        "final δ_l",
        "roll ω_n",
        "roll ζ",
    ] {
        assert!(header.contains(column), "{column}: {header}");
    }
    let row = six.lines().find(|l| l.starts_with("c_roll20 ")).expect(six);
    assert!(row.contains("stable"), "{row}");
    // A 6-DOF selection alone prints the 6-DOF table alone.
    let out = cli(&["simulate", "--scenario", "c_roll20"]);
    assert!(
        stdout(&out).starts_with("6-DOF runs (MODEL.md §11)"),
        "{}",
        stdout(&out)
    );
}

#[test]
fn the_six_dof_csv_has_its_columns_and_a_row_per_sample() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("roll.csv");
    let out = cli(&[
        "simulate",
        "--scenario",
        "c_roll20",
        "--csv",
        path.to_str().unwrap(),
    ]);
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    let text = std::fs::read_to_string(&path).unwrap();
    let lines: Vec<&str> = text.lines().collect();
    assert_eq!(lines[0], SIX_DOF_CSV_HEADER);
    let header: Vec<&str> = lines[0].split(',').collect();
    assert_eq!(
        header,
        [
            "scenario",
            "t_s",
            "u_mps",
            "v_mps",
            "w_mps",
            "p_degps",
            "q_degps",
            "r_degps",
            "phi_deg",
            "theta_deg",
            "psi_deg",
            "delta_l_deg",
            "delta_r_deg",
            "delta_s_cmd_deg",
            "delta_a_cmd_deg",
            "e_theta_deg_s",
            "e_phi_deg_s",
            "load_x_n",
            "load_y_n",
            "load_z_n",
            "load_k_nm",
            "load_m_nm",
            "load_n_nm",
        ]
    );
    // 60 s every 0.1 s (the default --csv-interval), both ends.
    assert_eq!(lines.len(), 1 + 601);
    let col = |name: &str| header.iter().position(|h| *h == name).unwrap();
    let rows: Vec<Vec<&str>> = lines[1..].iter().map(|l| l.split(',').collect()).collect();
    assert!(
        rows.iter()
            .all(|r| r.len() == header.len() && r[0] == "c_roll20")
    );
    assert_eq!(rows[0][col("t_s")], "0.0000");
    assert_eq!(rows[600][col("t_s")], "60.0000");
    // The roll moment acts from t = 1 s: K is 0 before, 20 N·m from then on.
    assert_eq!(rows[9][col("load_k_nm")], "0.000000");
    assert_eq!(rows[10][col("load_k_nm")], "20.000000");
    assert_eq!(rows[600][col("load_k_nm")], "20.000000");
    let phi: f64 = rows[600][col("phi_deg")].parse().unwrap();
    assert!(phi > 0.5, "heels to starboard: {phi}");
}

#[test]
fn six_dof_flags_without_a_six_dof_run_exit_2_naming_the_flag_and_write_nothing() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("never.csv");
    let csv = path.to_str().unwrap();
    let only = "acts on 6-DOF runs only: give --mode 6dof";
    for (extra, needles) in [
        (
            vec!["--scenario", "c", "--roll-moment", "20@1"],
            vec!["--roll-moment = 20@1", only],
        ),
        (
            vec!["--scenario", "c", "--initial-roll", "5"],
            vec!["--initial-roll = 5", only],
        ),
        (
            vec!["--scenario", "c", "--initial-yaw", "5"],
            vec!["--initial-yaw = 5", only],
        ),
        (
            vec!["--scenario", "c", "--initial-roll-rate", "1"],
            vec!["--initial-roll-rate", only],
        ),
        (
            vec!["--scenario", "c", "--initial-yaw-rate", "1"],
            vec!["--initial-yaw-rate", only],
        ),
        (
            vec!["--scenario", "c", "--yaw-moment", "5@1"],
            vec!["--yaw-moment", only],
        ),
        (
            vec!["--scenario", "c", "--side-force", "5@1"],
            vec!["--side-force", only],
        ),
        (
            vec!["--scenario", "c", "--roll-kp", "2"],
            vec!["--roll-kp = 2", only],
        ),
        (
            vec!["--scenario", "c", "--roll-kd", "2"],
            vec!["--roll-kd", only],
        ),
        (
            vec!["--scenario", "c", "--roll-ki", "2"],
            vec!["--roll-ki", only],
        ),
        // A pitch-plane mode makes a pitch-plane run of c_roll20.
        (
            vec!["--scenario", "c_roll20", "--mode", "held", "--roll-kp", "2"],
            vec!["--roll-kp", only],
        ),
        (
            vec!["--scenario", "c_roll20", "--initial-roll", "95"],
            vec!["--initial-roll = 95: must be in (-90, 90) deg"],
        ),
        (
            vec!["--scenario", "c_roll20", "--roll-kp", "-1"],
            vec!["--roll-kp = -1: must be in [0, 10000]"],
        ),
        (
            vec!["--scenario", "c_roll20", "--side-force", "sideways"],
            vec!["--side-force = sideways: expected FORCE_N@START_S"],
        ),
        (
            vec!["--scenario", "c_roll20", "--roll-moment", "20@100"],
            vec![
                "--roll-moment, --yaw-moment, --side-force or --horizon = 20@100",
                "roll_moments step starts at or after the horizon",
            ],
        ),
        (
            vec!["--mode", "6dof"],
            vec!["--mode = 6dof: scenario sea_ss3 is a cable run"],
        ),
        (
            vec!["--scenario", "c", "--scenario", "c_roll20"],
            vec![
                "--csv",
                "mixes constant-tow-force runs (c) and 6-DOF runs (c_roll20)",
                "select one kind with --scenario",
            ],
        ),
    ] {
        let args: Vec<&str> = [&["simulate", "--csv", csv][..], &extra].concat();
        exits_2(&args, &needles);
        assert!(!path.exists(), "{args:?} wrote {csv}");
    }
}
