//! What `simulate` reports beyond a settling time (issue 13, "Metrics and statuses"): settling
//! measured from a disturbance start off the grid, chattering at saturation, fixed steps too
//! coarse or too stiff for the loop (with λ from the end state when there is no trim), a
//! heave/free trim that does not exist, and the clamp's definition with K_i = 0.

use crate::common;
use common::*;
use towfish_opt::dynamics::{Integrator, simulate};
use towfish_opt::model::Controller;

fn run_json(args: &[&str]) -> serde_json::Value {
    let out = cli(args);
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    let v: serde_json::Value = serde_json::from_str(&stdout(&out)).expect("JSON");
    v["runs"][0].clone()
}

#[test]
fn settling_is_measured_from_a_disturbance_start_off_the_grid() {
    for extra in [None, Some("--fixed-step")] {
        for step in ["1@1.2345", "1@1.23"] {
            let mut args = vec![
                "simulate",
                "--scenario",
                "c",
                "--initial",
                "trim",
                "--disturbance",
                step,
                "--horizon",
                "10",
                "--json",
            ];
            args.extend(extra);
            let r = run_json(&args);
            // 1 N·m moves θ by far less than the 0.1° band: settled the moment it starts.
            assert_eq!(r["metrics"]["settling_time_s"], 0.0, "{step} {extra:?}");
            assert_eq!(r["metrics"]["settling_status"], "settled");
        }
    }
}

#[test]
fn a_fixed_step_past_rk4s_limit_is_chattering_and_the_adaptive_default_settles() {
    let gains = ["--kp", "1e3", "--kd", "1e3", "--ki", "10", "--json"];
    let mut args = vec!["simulate", "--scenario", "c", "--horizon", "60"];
    args.extend(gains);
    let adaptive = run_json(&args);
    assert_eq!(adaptive["metrics"]["settling_status"], "settled");
    assert_eq!(adaptive["integration"]["method"], "adaptive");
    // The default holds the trim elevator angle (−1.05°), not a limit.
    let final_delta = adaptive["metrics"]["final_elevator_deg"].as_f64().unwrap();
    assert!((final_delta + 1.05).abs() < 0.01, "{final_delta}");
    args.push("--fixed-step");
    let rk4 = run_json(&args);
    assert_eq!(rk4["metrics"]["settling_status"], "chattering");
    assert!(rk4["metrics"]["settling_time_s"].is_null());
    assert_eq!(rk4["integration"]["verdict"], "too_stiff");
    let z = rk4["integration"]["max_eigenvalue_times_dt"]
        .as_f64()
        .unwrap();
    assert!(z > 10.0, "{z}");
    let table = cli(&[
        "simulate",
        "--scenario",
        "c",
        "--kp",
        "1e3",
        "--kd",
        "1e3",
        "--ki",
        "10",
        "--fixed-step",
    ]);
    assert!(stdout(&table).contains("chattering"), "{}", stdout(&table));
    assert!(stdout(&table).contains("TOO STIFF for dt"));
}

#[test]
fn fixed_steps_are_flagged_from_visible_error_and_without_a_trim_from_the_end_state() {
    // |λ|·dt = 0.25: RK4 is stable there but already off by more than 1e-5°.
    let base = ["simulate", "--scenario", "c", "--kp", "300", "--kd", "30"];
    let mut coarse = base.to_vec();
    coarse.extend(["--ki", "10", "--fixed-step", "--horizon", "20", "--json"]);
    let r = run_json(&coarse);
    assert_eq!(r["integration"]["verdict"], "coarse");
    assert_eq!(r["integration"]["estimated_at"], "trim");
    // K_i = 0: no trim to linearise about; λ comes from the run's end state.
    let mut no_trim = base.to_vec();
    no_trim.extend(["--ki", "0", "--fixed-step", "--horizon", "20", "--json"]);
    let r = run_json(&no_trim);
    assert_eq!(r["stability"]["status"], "no_trim");
    assert_eq!(r["integration"]["estimated_at"], "end state");
    assert_eq!(r["integration"]["verdict"], "coarse");
    let z = r["integration"]["max_eigenvalue_times_dt"]
        .as_f64()
        .unwrap();
    assert!((0.2..0.3).contains(&z), "{z}");
    // The paper's gains at 0.01 s are fine, and the adaptive default is never flagged.
    let r = run_json(&[
        "simulate",
        "--scenario",
        "c",
        "--fixed-step",
        "--horizon",
        "20",
        "--json",
    ]);
    assert_eq!(r["integration"]["verdict"], "fine");
    let mut adaptive = base.to_vec();
    adaptive.extend(["--ki", "10", "--horizon", "20"]);
    let out = cli(&adaptive);
    assert!(!stdout(&out).contains("coarse") && !stdout(&out).contains("STIFF"));
}

#[test]
fn a_free_mode_trim_that_does_not_exist_is_a_status_not_a_solver_failure() {
    let out = cli(&[
        "simulate",
        "--scenario",
        "c",
        "--mode",
        "free",
        "--initial",
        "trim",
        "--rcx",
        "0.5",
        "--xg",
        "0.1",
        "--horizon",
        "10",
    ]);
    assert_eq!(out.status.code(), Some(1), "{}", stderr(&out));
    assert!(stderr(&out).contains("no trim"), "{}", stderr(&out));
    // One that needs more than δ_max says how much.
    let out = cli(&[
        "simulate",
        "--scenario",
        "c",
        "--mode",
        "heave",
        "--initial",
        "trim",
        "--rcx",
        "0.2",
        "--xg",
        "-0.1",
        "--horizon",
        "10",
    ]);
    assert_eq!(out.status.code(), Some(1));
    assert!(stderr(&out).contains("45.060 deg"), "{}", stderr(&out));
    // And one that exists is found to the residual's rounding (free mode, heave and surge
    // free: the run stays put).
    let s = setup_at(0.2, 0.1)
        .with_mode(towfish_opt::dynamics::TranslationMode::Free)
        .with_initial(towfish_opt::dynamics::InitialState::Trim)
        .with_horizon(10.0);
    let tr = simulate(&s).unwrap();
    let (a, b) = (tr.samples[0], *tr.last().unwrap());
    assert!(
        (a.theta - b.theta).abs() < 1e-12 && (a.u - b.u).abs() < 1e-12 && (a.w - b.w).abs() < 1e-12,
        "{a:?} {b:?}"
    );
}

#[test]
fn the_clamp_freezes_the_integral_with_ki_zero_too() {
    // Case (f) with +50 N·m pins the elevator at −30° with θ near 2° above θ_d (K_p = 20
    // asks for −40°): the error has the command's sign, so with anti-windup e_I stays where it
    // was while saturated — also with K_i = 0, and the same for both integrators.
    for integrator in [Integrator::default(), Integrator::Rk4] {
        let s = case_f()
            .with_disturbance(50.0, 0.0)
            .with_controller(Controller {
                kp: 20.0,
                kd: 5.0,
                ki: 0.0,
                anti_windup: true,
            })
            .with_integrator(integrator)
            .with_horizon(30.0);
        let tr = simulate(&s).unwrap();
        let dmax = s.elevators.delta_max;
        let clamped = |x: &towfish_opt::dynamics::Sample| x.delta_cmd < -dmax && x.theta > 0.0;
        let pairs: Vec<_> = tr
            .samples
            .windows(2)
            .filter(|w| clamped(&w[0]) && clamped(&w[1]))
            .collect();
        assert!(
            pairs.len() > 100,
            "{integrator:?}: {} clamped steps",
            pairs.len()
        );
        assert!(
            pairs.iter().all(|w| w[0].e_i == w[1].e_i),
            "{integrator:?}: e_I moved while clamped"
        );
        // Without anti-windup it integrates the error.
        let mut free = s.clone();
        free.controller.anti_windup = false;
        let tr = simulate(&free).unwrap();
        assert!(tr.last().unwrap().e_i < -0.01, "{integrator:?}");
    }
}
