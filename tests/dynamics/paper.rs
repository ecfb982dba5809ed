//! MODEL.md section 7: held mode, the paper's gains, zero initial state. Tolerances are half a
//! unit of the last printed digit.

use crate::common;
use common::*;
use towfish_opt::dynamics::{SimSetup, Trajectory, simulate};

/// 1500 s sampled every 1 s.
fn long_run(s: SimSetup) -> Trajectory {
    simulate(&s.with_horizon(1500.0).with_output_interval(1.0)).expect("runs")
}

fn theta_deg(tr: &Trajectory, t: f64) -> f64 {
    tr.at(t).unwrap().theta.to_degrees()
}

fn delta_deg(tr: &Trajectory, t: f64) -> f64 {
    tr.at(t).unwrap().delta.to_degrees()
}

fn assert_near(what: &str, got: f64, want: f64, tol: f64) {
    assert!(
        (got - want).abs() <= tol,
        "{what}: got {got}, want {want} ± {tol}"
    );
}

#[test]
fn rcx_max_creeps_to_the_elevator_limit() {
    let tr = long_run(setup_at(RCX_MAX, 0.0));
    assert_near("theta(10)", theta_deg(&tr, 10.0), 7.64, 0.005);
    assert_near("theta(1500)", theta_deg(&tr, 1500.0), 0.16, 0.005);
    assert_near("delta(10)", delta_deg(&tr, 10.0), -23.5, 0.05);
    assert_near("delta(1500)", delta_deg(&tr, 1500.0), -29.9, 0.05);
    assert!(
        tr.samples.iter().all(|s| s.delta.to_degrees() > -30.0),
        "never saturates"
    );
}

#[test]
fn rcx_plus_minus_002_stay_far_from_saturation() {
    let tr = long_run(setup_at(0.02, 0.0));
    assert_near("theta(10)", theta_deg(&tr, 10.0), 0.62, 0.005);
    assert_near("theta(1500)", theta_deg(&tr, 1500.0), 0.01, 0.005);
    assert_near("delta(1500)", delta_deg(&tr, 1500.0), -2.4, 0.05);
    for r_cx in [0.02, -0.02] {
        let tr = long_run(setup_at(r_cx, 0.0));
        let worst = tr
            .samples
            .iter()
            .map(|s| s.delta.to_degrees().abs())
            .fold(0.0, f64::max);
        assert!(worst < 10.0, "r_cx {r_cx}: |delta| reached {worst} deg");
    }
}

#[test]
fn table3_cases_end_at_their_trim_elevator_angles() {
    for (name, r_cx, x_g, want) in [
        ("c", 0.05, 0.03, -1.0),
        ("h", -0.04, -0.03, 3.0),
        ("e", -0.07, 0.04, 28.9),
        ("f", 0.08, -0.04, -26.9),
    ] {
        let tr = long_run(setup_at(r_cx, x_g));
        assert_near(name, delta_deg(&tr, 1500.0), want, 0.05);
    }
}

#[test]
fn case_c_with_50nm_holds_zero_pitch() {
    let tr = long_run(case_c().with_disturbance(50.0, 0.0));
    assert_near("delta(1500)", delta_deg(&tr, 1500.0), -5.7, 0.05);
    assert!(theta_deg(&tr, 1500.0).abs() < 0.05, "theta returns to 0");
}

#[test]
fn case_f_with_50nm_pins_the_elevator_and_cannot_hold_zero() {
    let tr = long_run(case_f().with_disturbance(50.0, 0.0));
    let pinned_from = tr
        .samples
        .iter()
        .find(|s| s.delta.to_degrees() <= -30.0 + 1e-9)
        .unwrap()
        .t;
    assert!(
        (540.0..=560.0).contains(&pinned_from),
        "pinned from {pinned_from} s"
    );
    assert!(
        tr.samples
            .iter()
            .filter(|s| s.t >= 560.0)
            .all(|s| s.delta.to_degrees() <= -30.0 + 1e-9)
    );
    assert_near("theta(1500)", theta_deg(&tr, 1500.0), 1.985, 0.0005);
}
