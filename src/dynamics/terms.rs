//! The terms of the surge–heave–pitch equations of motion, MODEL.md section 5 (Kim et al. 2020, Eq. 1 and 11
//! in the x–z plane): M ν̇ = τ − C_RB(ν)ν − C_A(ν)ν − D(ν)ν with τ = g + τ_tow + τ_e + τ_d.
//! Vectors are ordered (surge X, heave Z, pitch M); ν = (u, w, q). SI, radians.

use crate::model::{Design, Elevators, Vehicle};
use nalgebra::{Matrix3, Vector3};

/// M = M_RB + M_A with the CG at (x_g, z_g) from CO = CB (MODEL.md section 5, Kim et al. 2020, Eq. 1):
/// [[m − X_u̇, 0, m z_g], [0, m − Z_ẇ, −m x_g], [m z_g, −m x_g, I_y − M_q̇]], kg / kg·m / kg·m².
pub fn mass_matrix(v: &Vehicle, d: &Design) -> Matrix3<f64> {
    let m = v.mass;
    #[rustfmt::skip]
    let mm = Matrix3::new(
        m - v.x_udot, 0.0,          m * d.z_g,
        0.0,          m - v.z_wdot, -m * d.x_g,
        m * d.z_g,    -m * d.x_g,   v.inertia_y - v.m_qdot,
    );
    mm
}

/// Rigid-body Coriolis–centripetal term C_RB(ν)ν = (m(w q − x_g q²), m(−u q − z_g q²),
/// m(z_g w q + x_g u q)), N / N·m (MODEL.md section 5).
pub fn coriolis_rigid(v: &Vehicle, d: &Design, nu: &Vector3<f64>) -> Vector3<f64> {
    let (u, w, q) = (nu.x, nu.y, nu.z);
    let m = v.mass;
    Vector3::new(
        m * (w * q - d.x_g * q * q),
        m * (-u * q - d.z_g * q * q),
        m * (d.z_g * w * q + d.x_g * u * q),
    )
}

/// Added-mass Coriolis term C_A(ν)ν = (−Z_ẇ w q, X_u̇ u q, (Z_ẇ − X_u̇) u w); the last row is
/// the Munk moment, N / N·m (MODEL.md section 5).
pub fn coriolis_added(v: &Vehicle, nu: &Vector3<f64>) -> Vector3<f64> {
    let (u, w, q) = (nu.x, nu.y, nu.z);
    Vector3::new(
        -v.z_wdot * w * q,
        v.x_udot * u * q,
        (v.z_wdot - v.x_udot) * u * w,
    )
}

/// Linear plus quadratic damping D(ν)ν = (−(X_u + X_|u|u|u|)u, −(Z_w + Z_|w|w|w|)w,
/// −(M_q + M_|q|q|q|)q), N / N·m (MODEL.md section 5).
pub fn damping(v: &Vehicle, nu: &Vector3<f64>) -> Vector3<f64> {
    let (u, w, q) = (nu.x, nu.y, nu.z);
    Vector3::new(
        -(v.x_u + v.x_uu * u.abs()) * u,
        -(v.z_w + v.z_ww * w.abs()) * w,
        -(v.m_q + v.m_qq * q.abs()) * q,
    )
}

/// Restoring forces with CO = CB: g(θ) = (−(W−B) sθ, (W−B) cθ, −z_g W sθ − x_g W cθ),
/// N / N·m (MODEL.md section 5). `(s, c)` = (sin θ, cos θ).
pub fn restoring(v: &Vehicle, d: &Design, (s, c): (f64, f64)) -> Vector3<f64> {
    let net = v.net_weight();
    Vector3::new(
        -net * s,
        net * c,
        -d.z_g * v.weight * s - d.x_g * v.weight * c,
    )
}

/// The earth-fixed tow force (f_cx forward, f_cz upward) in body axes at pitch θ:
/// F_x = f_cx cθ + f_cz sθ, F_z = f_cx sθ − f_cz cθ, N (MODEL.md sections 1 and 5).
/// `(s, c)` = (sin θ, cos θ).
pub fn tow_force_body(f_cx: f64, f_cz: f64, (s, c): (f64, f64)) -> (f64, f64) {
    (f_cx * c + f_cz * s, f_cx * s - f_cz * c)
}

/// Tow wrench τ_tow = (F_x, F_z, −h_c F_x − r_cx F_z): the body-axis tow force applied at the
/// towing point (r_cx, −h_c), N / N·m (MODEL.md section 5; moment rule of section 1).
/// `(s, c)` = (sin θ, cos θ).
pub fn tow_wrench(f_cx: f64, f_cz: f64, d: &Design, sc: (f64, f64)) -> Vector3<f64> {
    let (fx, fz) = tow_force_body(f_cx, f_cz, sc);
    Vector3::new(fx, fz, -d.h_c * fx - d.r_cx * fz)
}

/// Elevator wrench τ_e = (−n C₀ C_D,δ |δ|, n C₀ C_L,δ δ, l_e n C₀ C_L,δ δ) with C₀ = ½ρ s u² at
/// the speed `u` given (MODEL.md section 5, Kim et al. 2020, Eq. 11), N / N·m.
pub fn elevator_wrench(e: &Elevators, density: f64, u: f64, delta: f64) -> Vector3<f64> {
    elevator_wrench_at(e, density, u, delta, delta.abs())
}

/// [`elevator_wrench`] with |δ| in the drag given as `abs_delta` (the adaptive integrator
/// holds the sign of δ fixed within a step and stops where δ changes sign).
#[inline(always)]
pub fn elevator_wrench_at(
    e: &Elevators,
    density: f64,
    u: f64,
    delta: f64,
    abs_delta: f64,
) -> Vector3<f64> {
    Vector3::new(
        -e.drag_per_rad(density, u) * abs_delta,
        e.lift_per_rad(density, u) * delta,
        e.moment_per_rad(density, u) * delta,
    )
}

/// Elevator wrench from the coefficients of a foil table, τ_e = (−n C₀ C_D, n C₀ C_L,
/// l_e n C₀ C_L) with C₀ = ½ρ s u² (MODEL.md sections 5 and 8), N / N·m.
#[inline(always)]
pub fn elevator_wrench_coefficients(
    e: &Elevators,
    density: f64,
    u: f64,
    cl: f64,
    cd: f64,
) -> Vector3<f64> {
    let n_c0 = e.force_per_coefficient(density, u);
    Vector3::new(-n_c0 * cd, n_c0 * cl, e.lever_arm * n_c0 * cl)
}

/// Disturbance wrench τ_d = (0, 0, M_d): a pure pitching moment, N·m (MODEL.md section 5,
/// Kim et al. 2020, Sec. 4.4).
pub fn disturbance_wrench(m_d: f64) -> Vector3<f64> {
    Vector3::new(0.0, 0.0, m_d)
}
