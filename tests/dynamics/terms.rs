//! The equation terms of MODEL.md section 5 against the statics of section 3 and the sign
//! conventions of section 1.

use crate::common;
use common::*;
use towfish_opt::dynamics::terms::*;

#[test]
fn tow_and_restoring_moments_equal_the_static_trim_moment_at_any_pitch() {
    for (r_cx, x_g, z_g) in [
        (0.05, 0.03, 0.0),
        (-0.07, 0.04, 0.02),
        (0.14128, 0.0, -0.01),
    ] {
        let mut s = setup_at(r_cx, x_g);
        s.design.z_g = z_g;
        for theta in [-0.3, 0.0, 0.2] {
            s.pitch_target = theta;
            let want = s.balance(0.0).trim_moment(&s.design);
            let sc = f64::sin_cos(theta);
            let got = restoring(&s.vehicle, &s.design, sc).z
                + tow_wrench(s.f_cx, s.f_cz, &s.design, sc).z;
            assert!(
                (got - want).abs() < 1e-12 * want.abs().max(1.0),
                "θ {theta}: {got} vs {want}"
            );
        }
    }
}

#[test]
fn positive_elevator_pushes_the_tail_down_and_the_nose_up() {
    let s = case_c();
    let e = elevator_wrench(&s.elevators, s.water.density, s.speed, 0.1);
    assert!(e.x < 0.0 && e.y > 0.0 && e.z > 0.0);
    // Moment per radian = capacity / δ_max = 323.136 N·m / 30°.
    let per_rad = 323.136 / 30f64.to_radians();
    assert!((e.z / 0.1 - per_rad).abs() < 1e-3, "{}", e.z / 0.1);
    // Drag uses |δ|: the same at ±δ.
    assert_eq!(
        elevator_wrench(&s.elevators, s.water.density, s.speed, -0.1).x,
        e.x
    );
}

#[test]
fn mass_matrix_is_symmetric_positive_definite_with_the_cg_coupling() {
    let s = case_c();
    let m = mass_matrix(&s.vehicle, &s.design);
    assert_eq!(m, m.transpose());
    assert!(m.cholesky().is_some());
    assert!((m[(1, 2)] + 300.0 * 0.03).abs() < 1e-12);
    assert!((m[(2, 2)] - (309.25 + 144.4516)).abs() < 1e-12);
}

#[test]
fn damping_and_munk_terms_follow_their_signs() {
    let s = case_c();
    let nu = nalgebra::Vector3::new(1.5, -0.1, 0.2);
    let d = damping(&s.vehicle, &nu);
    // D(ν)ν has the sign of ν (it is subtracted): −(X_u + X_|u|u|u|)u = (20 + 45)·1.5.
    assert!((d.x - 65.0 * 1.5).abs() < 1e-12 && d.y < 0.0 && d.z > 0.0);
    let ca = coriolis_added(&s.vehicle, &nu);
    let munk = (-276.2693 + 12.8397) * 1.5 * -0.1;
    assert!((ca.z - munk).abs() < 1e-12);
    let crb = coriolis_rigid(&s.vehicle, &s.design, &nu);
    assert!((crb.z - 300.0 * 0.03 * 1.5 * 0.2).abs() < 1e-12);
    assert_eq!(
        disturbance_wrench(50.0),
        nalgebra::Vector3::new(0.0, 0.0, 50.0)
    );
}
