//! The six-degree-of-freedom equations of motion, MODEL.md section 11 (seed Eq. 1–4 in full):
//! M ν̇ = τ − C_RB(ν)ν − C_A(ν)ν − D(ν)ν with ν = (u, v, w, p, q, r) in body axes, η's angles
//! (φ, θ, ψ) ZYX as Fossen, τ = g(η) + τ_tow + τ_e,l + τ_e,r + τ_fins + τ_d. Vectors are
//! ordered (X, Y, Z, K, M, N). SI, radians. Fossen (2011), "Handbook of Marine Craft
//! Hydrodynamics and Motion Control", §3.3 and §6.

use crate::model::{Design, Lateral, Vehicle};
use nalgebra::{Matrix3, Matrix6, Rotation3, Vector3, Vector6};

/// A body-axis wrench (X, Y, Z, K, M, N), N / N·m.
pub type Wrench = Vector6<f64>;

/// The CG from CO = CB, r_g = (x_g, y_g, z_g), m.
pub fn cg(d: &Design, lat: &Lateral) -> Vector3<f64> {
    Vector3::new(d.x_g, lat.y_g, d.z_g)
}

/// Fossen's rigid-body mass matrix about CO (Fossen 2011, Eq. 3.44):
/// M_RB = [[m I₃, −m S(r_g)], [m S(r_g), I_o]] with I_o = diag(I_x, I_y, I_z) (products of
/// inertia zero, MODEL.md section 11).
pub fn rigid_body_mass(v: &Vehicle, d: &Design, lat: &Lateral) -> Matrix6<f64> {
    let m = v.mass;
    let s = cg(d, lat).cross_matrix() * m;
    let mut out = Matrix6::zeros();
    out.fixed_view_mut::<3, 3>(0, 0)
        .copy_from(&(Matrix3::identity() * m));
    out.fixed_view_mut::<3, 3>(0, 3).copy_from(&(-s));
    out.fixed_view_mut::<3, 3>(3, 0).copy_from(&s);
    out.fixed_view_mut::<3, 3>(3, 3)
        .copy_from(&Matrix3::from_diagonal(&Vector3::new(
            lat.inertia_x,
            v.inertia_y,
            lat.inertia_z,
        )));
    out
}

/// The added-mass matrix M_A = −diag(X_u̇, Y_v̇, Z_ẇ, K_ṗ, M_q̇, N_ṙ) (MODEL.md section 11).
pub fn added_mass(v: &Vehicle, lat: &Lateral) -> Matrix6<f64> {
    Matrix6::from_diagonal(&-Vector6::new(
        v.x_udot, lat.y_vdot, v.z_wdot, lat.k_pdot, v.m_qdot, lat.n_rdot,
    ))
}

/// M = M_RB + M_A (MODEL.md section 11).
pub fn mass_matrix(v: &Vehicle, d: &Design, lat: &Lateral) -> Matrix6<f64> {
    rigid_body_mass(v, d, lat) + added_mass(v, lat)
}

/// The Coriolis–centripetal term C(ν)ν of a symmetric 6×6 inertia matrix M in Fossen's
/// skew-symmetric form (Fossen 2011, Theorem 3.2 / Eq. 3.46 for M_RB, Eq. 6.43 for M_A):
/// with a = M₁₁ν₁ + M₁₂ν₂, b = M₂₁ν₁ + M₂₂ν₂, C(ν)ν = (ν₂ × a, ν₁ × a + ν₂ × b). So
/// νᵀC(ν)ν = 0 and C_RB + C_A is this of M_RB + M_A.
pub fn coriolis(m: &Matrix6<f64>, nu: &Vector6<f64>) -> Wrench {
    let (nu1, nu2) = (nu.fixed_rows::<3>(0), nu.fixed_rows::<3>(3));
    let a = m.fixed_view::<3, 3>(0, 0) * nu1 + m.fixed_view::<3, 3>(0, 3) * nu2;
    let b = m.fixed_view::<3, 3>(3, 0) * nu1 + m.fixed_view::<3, 3>(3, 3) * nu2;
    let f = nu2.cross(&a);
    let t = nu1.cross(&a) + nu2.cross(&b);
    Wrench::new(f.x, f.y, f.z, t.x, t.y, t.z)
}

/// Linear plus quadratic diagonal damping D(ν)ν = (−(X_u + X_|u|u|u|)u, …, −(N_r + N_|r|r|r|)r)
/// (MODEL.md section 11), N / N·m.
pub fn damping(v: &Vehicle, lat: &Lateral, nu: &Vector6<f64>) -> Wrench {
    let lin = [v.x_u, lat.y_v, v.z_w, lat.k_p, v.m_q, lat.n_r];
    let quad = [v.x_uu, lat.y_vv, v.z_ww, lat.k_pp, v.m_qq, lat.n_rr];
    Wrench::from_fn(|i, _| -(lin[i] + quad[i] * nu[i].abs()) * nu[i])
}

/// The restoring wrench −g(η) of seed Eq. 3 with the CB at CO (Fossen 2011, Eq. 4.6), N / N·m:
/// (−(W−B)sθ, (W−B)cθsφ, (W−B)cθcφ, y_g W cθcφ − z_g W cθsφ, −z_g W sθ − x_g W cθcφ,
/// x_g W cθsφ + y_g W sθ). `(sf, cf)`, `(st, ct)` = sin and cos of φ and θ.
pub fn restoring(
    v: &Vehicle,
    r_g: &Vector3<f64>,
    (sf, cf): (f64, f64),
    (st, ct): (f64, f64),
) -> Wrench {
    let (net, w) = (v.net_weight(), v.weight);
    Wrench::new(
        -net * st,
        net * ct * sf,
        net * ct * cf,
        w * (r_g.y * ct * cf - r_g.z * ct * sf),
        -w * (r_g.z * st + r_g.x * ct * cf),
        w * (r_g.x * ct * sf + r_g.y * st),
    )
}

/// R(Θ) = R_z(ψ) R_y(θ) R_x(φ), body to earth (seed Eq. 4, Fossen's ZYX convention).
pub fn body_to_earth(phi: f64, theta: f64, psi: f64) -> Rotation3<f64> {
    Rotation3::from_euler_angles(phi, theta, psi)
}

/// The force at body point `r` and its moment about CO: (F, r × F), N / N·m (MODEL.md
/// section 1's moment rule).
pub fn wrench_at(r: &Vector3<f64>, f: &Vector3<f64>) -> Wrench {
    let t = r.cross(f);
    Wrench::new(f.x, f.y, f.z, t.x, t.y, t.z)
}

/// The tow wrench: the earth-fixed tow force (f_cx forward, f_cy to starboard, f_cz up; NED
/// F = (f_cx, f_cy, −f_cz)) in body axes, F_b = R(Θ)ᵀ F, applied at the towing point
/// r_c = (r_cx, 0, −h_c) (MODEL.md section 11), N / N·m.
pub fn tow_wrench(tow: (f64, f64, f64), d: &Design, rot: &Rotation3<f64>) -> Wrench {
    let (f_cx, f_cy, f_cz) = tow;
    let f_body = rot.inverse_transform_vector(&Vector3::new(f_cx, f_cy, -f_cz));
    wrench_at(&Vector3::new(d.r_cx, 0.0, -d.h_c), &f_body)
}

/// One elevator's wrench: f = (−C₀ C_D, 0, C₀ C_L) at r_i = (−l_e, y_i, 0) with C₀ = ½ρsu²
/// given as `c0` (seed Eq. 10–11 generalised, MODEL.md section 11), N / N·m. `y_i` = −y_e for
/// the left elevator, +y_e for the right.
pub fn elevator_wrench(lever_arm: f64, y_i: f64, c0: f64, cl: f64, cd: f64) -> Wrench {
    wrench_at(
        &Vector3::new(-lever_arm, y_i, 0.0),
        &Vector3::new(-c0 * cd, 0.0, c0 * cl),
    )
}

/// The vertical tail fins (MODEL.md section 11): incidence α_v = atan2(v − l_v r, u), side
/// force Y_f = −½ρ s_v u² C_Lα α_v, yaw moment N_f = −l_v Y_f, N / N·m.
pub fn fin_wrench(lat: &Lateral, density: f64, lift_slope: f64, nu: &Vector6<f64>) -> Wrench {
    let (u, v, r) = (nu[0], nu[1], nu[5]);
    let alpha = (v - lat.fin_lever * r).atan2(u);
    let y = -0.5 * density * lat.fin_area * u * u * lift_slope * alpha;
    Wrench::new(0.0, y, 0.0, 0.0, 0.0, -lat.fin_lever * y)
}

/// The Euler-angle rates (φ̇, θ̇, ψ̇) = J₂(Θ)(p, q, r) (seed Eq. 4): φ̇ = p + (q sφ + r cφ) tθ,
/// θ̇ = q cφ − r sφ, ψ̇ = (q sφ + r cφ)/cθ, rad/s. `(sf, cf)`, `(st, ct)` = sin and cos of φ
/// and θ.
pub fn euler_rates(
    (sf, cf): (f64, f64),
    (st, ct): (f64, f64),
    p: f64,
    q: f64,
    r: f64,
) -> Vector3<f64> {
    let a = q * sf + r * cf;
    Vector3::new(p + a * st / ct, q * cf - r * sf, a / ct)
}
