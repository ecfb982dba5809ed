//! The towfish's steady tow behind a cable (MODEL.md section 10, "start from the quasi-static
//! shape of section 9 for the towfish's steady forces"): moving horizontally at the ship's
//! speed U at θ = θ_d, q = 0, the tow force is whatever the towfish itself needs, so the
//! surge and heave rows give the body-axis tow force for each elevator angle δ and the pitch
//! row then decides δ.

use crate::dynamics::{ClosedLoop, SimError};
use nalgebra::Vector3;

/// Points of the scan for the pitch row's sign changes over δ ∈ [−δ_max, δ_max].
const SCAN: usize = 241;
/// Root-finder evaluations.
const ROOT_ITERATIONS: usize = 200;

/// The steady tow of a towfish on a cable.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SteadyTow {
    /// δ, rad.
    pub delta: f64,
    /// Body-axis velocity (u, w) of a horizontal tow at U and θ_d: (U cθ_d, U sθ_d), m/s.
    pub u: f64,
    pub w: f64,
    /// The earth-frame tow force the towfish needs: forward f_cx and up f_cz, N.
    pub f_cx: f64,
    pub f_cz: f64,
}

/// The earth-frame force (forward, up) of a body-axis force (F_x, F_z) at pitch θ (the
/// inverse of [`crate::dynamics::terms::tow_force_body`], MODEL.md section 1), N.
pub fn earth_from_body(fx: f64, fz: f64, theta: f64) -> (f64, f64) {
    let (s, c) = theta.sin_cos();
    (c * fx + s * fz, -(-s * fx + c * fz))
}

/// The steady tow of `sys` (free mode) at speed `speed` with a constant disturbance `m_d`:
/// the δ in [−δ_max, δ_max] nearest 0 at which the pitch row balances (scan, then Illinois).
pub fn steady_tow(sys: &ClosedLoop, speed: f64, m_d: f64) -> Result<SteadyTow, SimError> {
    let theta = sys.theta_d;
    let (s, c) = theta.sin_cos();
    let nu = Vector3::new(speed * c, speed * s, 0.0);
    let d = sys.design();
    // Rows without the tow force; the tow force (F_x, F_z) must cancel surge and heave.
    let at = |delta: f64| {
        let r = sys.generalized_force_at(&nu, theta, delta, delta.abs(), m_d, (0.0, 0.0));
        let (fx, fz) = (-r.x, -r.y);
        (r.z - d.h_c * fx - d.r_cx * fz, fx, fz)
    };
    let lim = sys.delta_max();
    let nodes: Vec<f64> = (0..SCAN)
        .map(|i| -lim + 2.0 * lim * i as f64 / (SCAN - 1) as f64)
        .collect();
    let values: Vec<f64> = nodes.iter().map(|&x| at(x).0).collect();
    if let Some(v) = values.iter().find(|v| !v.is_finite()) {
        return Err(SimError::TrimNonFinite { residual: *v });
    }
    let delta =
        crate::roots::nearest_root(|x| at(x).0, &nodes, &values, 0.0, 1e-15, ROOT_ITERATIONS)
            .ok_or_else(|| SimError::NoTrim {
                reason: format!(
                    "towed on the cable at {speed} m/s, no elevator angle within ±δ_max = {:.3}° \
                 balances the pitching moment at θ_d (the towfish's own steady tow, MODEL.md \
                 section 10)",
                    lim.to_degrees()
                ),
            })?;
    let (_, fx, fz) = at(delta);
    let (f_cx, f_cz) = earth_from_body(fx, fz, theta);
    Ok(SteadyTow {
        delta,
        u: nu.x,
        w: nu.y,
        f_cx,
        f_cz,
    })
}
