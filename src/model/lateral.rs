//! What the six-degree-of-freedom model needs beyond the pitch plane (MODEL.md section 11):
//! the sway, roll and yaw coefficients, the lateral CG offset, the elevators' lateral offset,
//! the vertical tail fins and the roll controller. SI, radians; SNAME names. Every field is
//! resolved: a coefficient the problem file omits takes the body-of-revolution default of
//! [`Lateral::symmetric`].

use super::{Elevators, Vehicle, Water};

/// Sway, roll and yaw data of the towfish (MODEL.md section 11). Inertias about CO; products
/// of inertia are zero.
#[derive(Debug, Clone, PartialEq)]
pub struct Lateral {
    /// Y_v̇, kg (negative).
    pub y_vdot: f64,
    /// K_ṗ, kg·m² (≤ 0).
    pub k_pdot: f64,
    /// N_ṙ, kg·m² (negative).
    pub n_rdot: f64,
    /// Y_v, kg/s (negative).
    pub y_v: f64,
    /// K_p, kg·m²/s (negative): with no value given, the elevators' roll damping K_p,roll.
    pub k_p: f64,
    /// N_r, kg·m²/s (negative).
    pub n_r: f64,
    /// Y_|v|v, kg/m (negative).
    pub y_vv: f64,
    /// K_|p|p, kg·m² (≤ 0).
    pub k_pp: f64,
    /// N_|r|r, kg·m² (negative).
    pub n_rr: f64,
    /// I_x about CO, kg·m² (0 when neither given nor derivable from the diameter: a 6-DOF run
    /// then refuses the problem, naming `vehicle.inertia_roll_kgm2`).
    pub inertia_x: f64,
    /// I_z about CO, kg·m².
    pub inertia_z: f64,
    /// y_g: CG to starboard of CB, m.
    pub y_g: f64,
    /// y_e: each elevator's centre from the centreline (left at −y_e, right at +y_e), m.
    pub elevator_offset: f64,
    /// s_v: total area of the vertical tail fins, m².
    pub fin_area: f64,
    /// l_v: the fins' centre aft of CO, m.
    pub fin_lever: f64,
    /// The roll PID (zero gains: the paper's, both elevators follow the pitch command).
    pub roll: RollController,
}

/// The roll PID of MODEL.md section 11: δ_a = K_pφ(φ_d − φ) − K_dφ p + K_iφ ∫(φ_d − φ) dt.
/// Angle ratios, like the pitch gains, so the same numbers in radians.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct RollController {
    /// K_pφ, dimensionless.
    pub kp: f64,
    /// K_dφ, s.
    pub kd: f64,
    /// K_iφ, 1/s.
    pub ki: f64,
}

impl RollController {
    /// Whether every gain is zero: δ_a ≡ 0, the elevators move together (the paper's case).
    pub fn is_off(&self) -> bool {
        self.kp == 0.0 && self.kd == 0.0 && self.ki == 0.0
    }
}

/// The paper's vehicle has no stated elevator offset; kim2020 takes 0.35 m (MODEL.md §11).
pub const KIM2020_ELEVATOR_OFFSET_M: f64 = 0.35;

impl Lateral {
    /// The body-of-revolution defaults of MODEL.md section 11: Y_v̇ = Z_ẇ, N_ṙ = M_q̇,
    /// Y_v = Z_w, N_r = M_q, Y_|v|v = Z_|w|w, N_|r|r = M_|q|q, I_z = I_y, I_x = ½ m (D/2)²,
    /// K_ṗ = 0, K_|p|p = 0, K_p = K_p,roll ([`roll_fin_damping`]), y_g = 0, fins s_v = 2 s at
    /// l_v = l_e, roll gains 0; `elevator_offset` y_e and `tow_speed` u₀ as given.
    pub fn symmetric(
        v: &Vehicle,
        e: &Elevators,
        water: &Water,
        tow_speed: f64,
        elevator_offset: f64,
    ) -> Self {
        let lift_slope = e.lift_slope_at_zero(tow_speed, water.kinematic_viscosity);
        Self {
            y_vdot: v.z_wdot,
            k_pdot: 0.0,
            n_rdot: v.m_qdot,
            y_v: v.z_w,
            k_p: roll_fin_damping(e, water.density, tow_speed, lift_slope, elevator_offset),
            n_r: v.m_q,
            y_vv: v.z_ww,
            k_pp: 0.0,
            n_rr: v.m_qq,
            inertia_x: 0.5 * v.mass * (0.5 * v.diameter).powi(2),
            inertia_z: v.inertia_y,
            y_g: 0.0,
            elevator_offset,
            fin_area: 2.0 * e.area,
            fin_lever: e.lever_arm,
            roll: RollController::default(),
        }
    }
}

/// The elevators' roll damping K_p,roll = −n ½ρ u₀ s C_Lα y_e², kg·m²/s (MODEL.md section 11):
/// a roll rate p moves each elevator's incidence by ∓p y_e/u₀. `lift_slope` C_Lα per rad.
pub fn roll_fin_damping(
    e: &Elevators,
    density: f64,
    tow_speed: f64,
    lift_slope: f64,
    elevator_offset: f64,
) -> f64 {
    -f64::from(e.count) * 0.5 * density * tow_speed * e.area * lift_slope * elevator_offset.powi(2)
}
