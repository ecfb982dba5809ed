//! Agreement with the independent reference trajectories of MODEL.md (adaptive 8th-order RK,
//! rtol 1e-10): RK4 at dt = 0.01 s within 1e-5° in θ and 1e-4° in δ (ideal actuator), 5e-3°
//! with the rate-limited lag actuator.

use crate::common;
use common::*;
use towfish_opt::dynamics::simulate;

/// Runs the reference setup and checks θ and δ against the file.
fn check(name: &str, theta_tol_deg: f64, delta_tol_deg: f64) {
    let traj = simulate(&reference_setup(name)).expect("simulation runs");
    let e = max_errors(&traj, &reference(name));
    println!(
        "{name}: max |du| {:.3e} m/s, |dw| {:.3e} m/s, |dq| {:.3e} deg/s, |dtheta| {:.3e} deg, |ddelta| {:.3e} deg",
        e[0], e[1], e[2], e[3], e[4]
    );
    assert!(e[3] <= theta_tol_deg, "{name}: max |dtheta| = {} deg", e[3]);
    assert!(e[4] <= delta_tol_deg, "{name}: max |ddelta| = {} deg", e[4]);
    assert!(e[0] <= 1e-6 && e[1] <= 1e-6, "{name}: u/w errors {e:?}");
}

#[test]
fn held_mode_matches_reference_c_dist50() {
    check("c_dist50", 1e-5, 1e-4);
}

#[test]
fn held_mode_matches_reference_f_dist50() {
    check("f_dist50", 1e-5, 1e-4);
}

#[test]
fn held_mode_matches_reference_a_rcxmax() {
    check("a_rcxmax", 1e-5, 1e-4);
}

#[test]
fn held_mode_matches_reference_f_dist50_long() {
    check("f_dist50_long", 1e-5, 1e-4);
}

#[test]
fn heave_mode_matches_reference_c_dist50_heave() {
    check("c_dist50_heave", 1e-5, 1e-4);
}

#[test]
fn free_mode_matches_reference_h_free() {
    check("h_free", 1e-5, 1e-4);
}

#[test]
fn lag_actuator_matches_reference_c_actuator() {
    check("c_actuator", 5e-3, 5e-3);
}

#[test]
fn adaptive_dormand_prince_matches_every_reference_more_tightly() {
    use towfish_opt::dynamics::Integrator;
    let dopri = Integrator::DormandPrince {
        rtol: 1e-11,
        atol: 1e-12,
    };
    for name in [
        "c_dist50",
        "f_dist50",
        "a_rcxmax",
        "c_dist50_heave",
        "h_free",
        "c_actuator",
    ] {
        let traj = simulate(&reference_setup(name).with_integrator(dopri)).expect("runs");
        let e = max_errors(&traj, &reference(name));
        println!(
            "{name} (Dormand-Prince): max |dtheta| {:.3e} deg, |ddelta| {:.3e} deg",
            e[3], e[4]
        );
        assert!(e[3] <= 1e-8 && e[4] <= 1e-7, "{name}: {e:?}");
    }
}
