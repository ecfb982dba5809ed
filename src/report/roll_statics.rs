//! The two static numbers of the Roll section until `statics::roll` merges (MODEL.md section
//! 11): the roll stiffness K_φ and the pitch capacity a roll reserve gives up. Both are kept
//! tiny on purpose; the report computes nothing else.

use crate::statics::Balance;

/// K_φ = z_g W + h_c f_cz at θ = 0, N·m/rad (MODEL.md section 11: the towing point above CB
/// pulling up acts as a pendulum). `weight` W and `f_cz` in N, `z_g` and `h_c` in m.
// replaced by statics::roll at merge
pub fn roll_stiffness(weight: f64, z_g: f64, h_c: f64, f_cz: f64) -> f64 {
    z_g * weight + h_c * f_cz
}

/// The pitch capacity of `b` given up when each elevator keeps `reserve` rad for roll, N·m
/// (MODEL.md section 11: the capacity of §3/§8 at δ_u − δ_a,res): the linear foil's capacity ×
/// δ_a,res/δ_u; with a table n l_e C₀ (C_L(δ_u) − C_L(δ_u − δ_a,res)).
// replaced by statics::roll at merge
pub fn capacity_given_up(b: &Balance, reserve: f64) -> f64 {
    let du = b.usable_deflection;
    if du <= 0.0 || reserve <= 0.0 {
        return 0.0;
    }
    let left = (du - reserve).max(0.0);
    match &b.section {
        None => b.capacity * (du - left) / du,
        Some(s) => b.moment_per_lift * (s.lift(du) - s.lift(left)),
    }
}
