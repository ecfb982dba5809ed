//! What a six-degree-of-freedom run adds to a scenario (`mode = "6dof"`, MODEL.md section 11):
//! the lateral initial state, the lateral load steps, the roll target and the scenario's own
//! roll gains. SI, radians.

use super::RollController;

/// A step of one body-axis load component of `magnitude` (N for a force, N·m for a moment; the
/// list it is in says which) acting from `start` s on.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct LateralStep {
    pub magnitude: f64,
    /// s.
    pub start: f64,
}

/// A six-degree-of-freedom run of a scenario (MODEL.md section 11): the scenario's pitch-plane
/// set-up in six degrees of freedom, plus these. Every field defaults to zero or none.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct SixDofSpec {
    /// φ₀, added to the pitch plane's initial state, rad.
    pub initial_roll: f64,
    /// ψ₀, rad.
    pub initial_yaw: f64,
    /// p₀, rad/s.
    pub initial_roll_rate: f64,
    /// r₀, rad/s.
    pub initial_yaw_rate: f64,
    /// v₀, m/s.
    pub initial_sway: f64,
    /// Rolling-moment steps K (body x, starboard down positive), N·m.
    pub roll_moments: Vec<LateralStep>,
    /// Yawing-moment steps N (body z, nose to starboard positive), N·m.
    pub yaw_moments: Vec<LateralStep>,
    /// Side-force steps Y (body y, to starboard), N.
    pub side_forces: Vec<LateralStep>,
    /// φ_d, rad.
    pub roll_target: f64,
    /// K_pφ, K_dφ, K_iφ of this scenario; each unset takes the problem's roll PID.
    pub roll_kp: Option<f64>,
    pub roll_kd: Option<f64>,
    pub roll_ki: Option<f64>,
}

impl SixDofSpec {
    /// The roll PID of the run: `problem`'s gains with this scenario's overrides.
    pub fn roll_gains(&self, problem: RollController) -> RollController {
        RollController {
            kp: self.roll_kp.unwrap_or(problem.kp),
            kd: self.roll_kd.unwrap_or(problem.kd),
            ki: self.roll_ki.unwrap_or(problem.ki),
        }
    }

    /// Every lateral step with the name of its list (`roll_moments`, `yaw_moments`,
    /// `side_forces`), in that order.
    pub fn steps(&self) -> impl Iterator<Item = (&'static str, &LateralStep)> {
        self.roll_moments
            .iter()
            .map(|s| ("roll_moments", s))
            .chain(self.yaw_moments.iter().map(|s| ("yaw_moments", s)))
            .chain(self.side_forces.iter().map(|s| ("side_forces", s)))
    }
}
