//! Roll statics of the six-degree-of-freedom towfish (MODEL.md section 11, "Statics"): the
//! roll stiffness of weight and tow, the undamped and damped roll frequencies and the damping
//! ratio of the elevators' roll damping, one operating condition at a time. Linear about
//! φ = 0, θ = 0; SI and radians.

use serde::Serialize;

use super::Balance;
use crate::model::{Design, Elevators, Lateral, OperatingCondition, Vehicle, Water};
use crate::problem::Problem;

/// Roll stiffness K_φ = z_g W + h_c f_cz, N·m/rad (MODEL.md section 11), at θ = 0: the CG
/// below CB (z_g > 0, m) and the towing point above CB (h_c > 0, m) pulling up with f_cz (N)
/// both act as pendulums; `weight` W, N. K_φ ≤ 0: the roll is statically unstable.
pub fn roll_stiffness(z_g: f64, weight: f64, h_c: f64, f_cz: f64) -> f64 {
    z_g * weight + h_c * f_cz
}

/// The roll inertia with sway free, kg·m² (MODEL.md section 11): I_x − K_ṗ − (m z_g)²/(m − Y_v̇),
/// with I_x about CO (kg·m²), K_ṗ ≤ 0 (kg·m²), the mass m (kg), z_g (m) and Y_v̇ < 0 (kg). With
/// z_g = 0 it is I_x − K_ṗ, the inertia with sway held.
pub fn roll_inertia(inertia_x: f64, k_pdot: f64, mass: f64, z_g: f64, y_vdot: f64) -> f64 {
    inertia_x - k_pdot - (mass * z_g).powi(2) / (mass - y_vdot)
}

/// The undamped roll frequency ω_φ = √(K_φ / I), rad/s (MODEL.md section 11) of a stiffness
/// K_φ (N·m/rad) and an inertia I (kg·m², [`roll_inertia`]); `None` unless both are positive.
pub fn roll_natural_frequency(stiffness: f64, inertia: f64) -> Option<f64> {
    (stiffness > 0.0 && inertia > 0.0).then(|| (stiffness / inertia).sqrt())
}

/// The roll damping ratio ζ = −K_p / (2 √(K_φ I)) (MODEL.md section 11) of the linear roll
/// damping K_p (kg·m²/s, negative when it damps), K_φ (N·m/rad) and I (kg·m²); `None` unless
/// K_φ and I are positive.
pub fn roll_damping_ratio(k_p: f64, stiffness: f64, inertia: f64) -> Option<f64> {
    (stiffness > 0.0 && inertia > 0.0).then(|| -k_p / (2.0 * (stiffness * inertia).sqrt()))
}

/// The damped frequency ω_d = ω_φ √(1 − ζ²), rad/s (MODEL.md section 11); `None` when the
/// motion does not oscillate (|ζ| ≥ 1).
pub fn damped_frequency(natural: f64, damping_ratio: f64) -> Option<f64> {
    (damping_ratio.abs() < 1.0).then(|| natural * (1.0 - damping_ratio * damping_ratio).sqrt())
}

/// The roll statics of one operating condition at one design (MODEL.md section 11). Statically
/// unstable roll (K_φ ≤ 0) is a status (`stable` false, no frequency), not an error.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct RollStatics {
    /// The operating condition's name.
    pub condition: String,
    /// K_φ ([`roll_stiffness`]), N·m/rad.
    #[serde(rename = "stiffness_nm_per_rad")]
    pub stiffness: f64,
    /// The roll inertia with sway free ([`roll_inertia`]), kg·m².
    #[serde(rename = "inertia_kgm2")]
    pub inertia: f64,
    /// K_p, the linear roll damping, kg·m²/s.
    #[serde(rename = "damping_kgm2ps")]
    pub damping: f64,
    /// ω_φ ([`roll_natural_frequency`]), rad/s; `None` when K_φ ≤ 0.
    #[serde(rename = "natural_frequency_radps")]
    pub natural_frequency: Option<f64>,
    /// ζ ([`roll_damping_ratio`]); `None` when K_φ ≤ 0.
    pub damping_ratio: Option<f64>,
    /// ω_d ([`damped_frequency`]), rad/s; `None` when K_φ ≤ 0 or |ζ| ≥ 1.
    #[serde(rename = "damped_frequency_radps")]
    pub damped_frequency: Option<f64>,
    /// K_φ > 0: a roll disturbance is restored.
    pub stable: bool,
}

impl RollStatics {
    /// The roll statics under `cond` (its f_cz) of the design `d` (its h_c and z_g), with the
    /// vehicle's weight and mass and the lateral data's I_x, K_ṗ, Y_v̇ and K_p (K_p is the
    /// tow-speed value of MODEL.md section 11 at every condition).
    pub fn new(
        cond: &OperatingCondition,
        vehicle: &Vehicle,
        lateral: &Lateral,
        d: &Design,
    ) -> Self {
        let stiffness = roll_stiffness(d.z_g, vehicle.weight, d.h_c, cond.f_cz);
        let inertia = roll_inertia(
            lateral.inertia_x,
            lateral.k_pdot,
            vehicle.mass,
            d.z_g,
            lateral.y_vdot,
        );
        let natural_frequency = roll_natural_frequency(stiffness, inertia);
        let damping_ratio = roll_damping_ratio(lateral.k_p, stiffness, inertia);
        let damped = natural_frequency
            .zip(damping_ratio)
            .and_then(|(w, z)| damped_frequency(w, z));
        Self {
            condition: cond.name.clone(),
            stiffness,
            inertia,
            damping: lateral.k_p,
            natural_frequency,
            damping_ratio,
            damped_frequency: damped,
            stable: stiffness > 0.0,
        }
    }
}

/// The roll statics of every condition of a problem's envelope at the design `d`, in order.
pub fn roll_statics(p: &Problem, d: &Design) -> Vec<RollStatics> {
    p.envelope
        .iter()
        .map(|c| RollStatics::new(c, &p.vehicle, &p.lateral, d))
        .collect()
}

/// The pitch capacity each elevator's roll reserve δ_a,res = `reserve` rad gives up at
/// condition `cond`: M_e,max at δ_u less M_e,max at δ_u − δ_a,res (MODEL.md section 11), N·m.
pub fn capacity_given_up(
    cond: &OperatingCondition,
    weight: f64,
    elevators: &Elevators,
    water: &Water,
    reserve: f64,
) -> f64 {
    let full = Balance::new(cond, weight, elevators, water).capacity;
    full - Balance::with_roll_reserve(cond, weight, elevators, water, reserve).capacity
}
