//! The quasi-static cable equations of MODEL.md section 9, in arc length s along the
//! unstretched cable from the towfish (s = 0) to the ship. MODEL.md writes them in the tension
//! T and the angle φ; they are integrated in the tension's horizontal and vertical components
//! H = T cos φ, V = T sin φ, which is the same system without a sine or cosine per evaluation
//! (cos φ = H/T, sin φ = V/T, T = √(H² + V²); [`derivatives`] derives it). State
//! y = (H, V, x, h, e): the tension's components, the layback and height gained from the
//! towfish, and the stretch e = ∫ T/EA ds (zero for an inextensible cable).

use nalgebra::SVector;

use super::line::Cable;

/// y = (H, V, x, h, e).
pub type CableState = SVector<f64, 5>;

/// Index of each component of a [`CableState`].
pub mod ix {
    /// H = T cos φ, N.
    pub const HORIZONTAL: usize = 0;
    /// V = T sin φ, N.
    pub const VERTICAL: usize = 1;
    pub const LAYBACK: usize = 2;
    pub const DEPTH: usize = 3;
    pub const STRETCH: usize = 4;
}

/// The per-length loads of one cable in a flow of speed U: weight and the drag factors.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Loads {
    /// w, N/m.
    pub weight: f64,
    /// ½ ρ d C_n U², N/m: R_n = this · sin²φ.
    pub normal_factor: f64,
    /// ½ ρ π d C_t U², N/m: R_t = this · cos φ |cos φ|.
    pub tangential_factor: f64,
    /// 1/EA, 1/N (0 when inextensible).
    pub compliance: f64,
}

impl Loads {
    /// The loads of `cable` towed at `speed` (m/s) through water of `density` (kg/m³).
    pub fn new(cable: &Cable, speed: f64, density: f64) -> Self {
        let q = 0.5 * density * speed * speed;
        Self {
            weight: cable.weight_in_water,
            normal_factor: q * cable.diameter * cable.normal_drag_coefficient,
            tangential_factor: q
                * std::f64::consts::PI
                * cable.diameter
                * cable.tangential_drag_coefficient,
            compliance: cable.axial_stiffness.map_or(0.0, |ea| 1.0 / ea),
        }
    }
}

/// MODEL.md §9: R_n = ½ ρ d C_n U² sin²φ, the normal drag per length (N/m).
#[inline(always)]
pub fn normal_drag(loads: &Loads, sin_phi: f64) -> f64 {
    loads.normal_factor * sin_phi * sin_phi
}

/// MODEL.md §9: R_t = ½ ρ π d C_t U² cos φ |cos φ|, the tangential drag per length (N/m).
#[inline(always)]
pub fn tangential_drag(loads: &Loads, cos_phi: f64) -> f64 {
    loads.tangential_factor * cos_phi * cos_phi.abs()
}

/// MODEL.md §9: dT/ds = w sin φ + R_t, T dφ/ds = w cos φ − R_n, dx/ds = (1 + T/EA) cos φ,
/// dh/ds = (1 + T/EA) sin φ, and de/ds = T/EA, in H = T cos φ and V = T sin φ:
/// dH/ds = dT/ds cos φ − T sin φ dφ/ds = R_t cos φ + R_n sin φ and
/// dV/ds = dT/ds sin φ + T cos φ dφ/ds = w + R_t sin φ − R_n cos φ.
#[inline(always)]
pub fn derivatives(loads: &Loads, y: &CableState) -> CableState {
    let (h, v) = (y[ix::HORIZONTAL], y[ix::VERTICAL]);
    let tension = (h * h + v * v).sqrt();
    let (cos_phi, sin_phi) = (h / tension, v / tension);
    let r_t = tangential_drag(loads, cos_phi);
    let r_n = normal_drag(loads, sin_phi);
    let strain = tension * loads.compliance;
    CableState::new(
        r_t * cos_phi + r_n * sin_phi,
        loads.weight + r_t * sin_phi - r_n * cos_phi,
        (1.0 + strain) * cos_phi,
        (1.0 + strain) * sin_phi,
        strain,
    )
}

/// T = √(H² + V²), N.
#[inline(always)]
pub fn tension(y: &CableState) -> f64 {
    y[ix::HORIZONTAL].hypot(y[ix::VERTICAL])
}

/// φ = atan2(V, H), rad above the horizontal.
#[inline(always)]
pub fn angle(y: &CableState) -> f64 {
    y[ix::VERTICAL].atan2(y[ix::HORIZONTAL])
}

/// MODEL.md §9: the critical angle φ_c, where w cos φ_c = R_n(φ_c) (rad). With
/// k = ½ ρ d C_n U²: k cos²φ + w cos φ − k = 0, so cos φ_c = 2k / (w + √(w² + 4k²)), the form
/// that gives 90° without drag (k = 0).
pub fn critical_angle(loads: &Loads) -> f64 {
    let (w, k) = (loads.weight, loads.normal_factor);
    (2.0 * k / (w + (w * w + 4.0 * k * k).sqrt())).acos()
}

/// MODEL.md §9, the towfish end: the cable pulls the towfish forward `f_cx` and up `f_cz` (N),
/// so T(0) = √(f_cx² + f_cz²), φ(0) = atan2(f_cz, f_cx): H(0) = f_cx, V(0) = f_cz; x = h = e = 0.
pub fn towfish_end(f_cx: f64, f_cz: f64) -> CableState {
    CableState::new(f_cx, f_cz, 0.0, 0.0, 0.0)
}
