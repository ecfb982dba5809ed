//! The six-degree-of-freedom closed-loop state (MODEL.md section 11) and what a run records.

use nalgebra::SVector;

/// Components of the state vector.
pub const DIM: usize = 13;

/// The state as a vector, ordered as [`idx`].
pub type StateVector6 = SVector<f64, DIM>;

/// Index of each component in a [`StateVector6`]: ν = (u, v, w, p, q, r) (body axes, m/s and
/// rad/s), the Euler angles (φ, θ, ψ) (rad), the pitch and roll PID integrals e_θ, e_φ (rad·s)
/// and the left and right elevator angles δ_l, δ_r (rad; states only with a lag actuator).
pub mod idx {
    pub const U: usize = 0;
    pub const V: usize = 1;
    pub const W: usize = 2;
    pub const P: usize = 3;
    pub const Q: usize = 4;
    pub const R: usize = 5;
    pub const PHI: usize = 6;
    pub const THETA: usize = 7;
    pub const PSI: usize = 8;
    pub const E_THETA: usize = 9;
    pub const E_PHI: usize = 10;
    pub const DELTA_L: usize = 11;
    pub const DELTA_R: usize = 12;
}

/// Names of the components, in [`idx`] order.
pub const STATE_NAMES: [&str; DIM] = [
    "u", "v", "w", "p", "q", "r", "phi", "theta", "psi", "e_theta", "e_phi", "delta_l", "delta_r",
];

/// The closed loop at one instant (MODEL.md section 11). SI, radians.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Sample6 {
    /// t, s.
    pub t: f64,
    /// (u, v, w, p, q, r), m/s and rad/s.
    pub nu: [f64; 6],
    /// (φ, θ, ψ), rad.
    pub angles: [f64; 3],
    /// Actual left and right elevator angles δ_l, δ_r, rad.
    pub delta: [f64; 2],
    /// The pitch PID's raw command δ_s and the roll PID's δ_a, rad (not saturated).
    pub command: [f64; 2],
    /// e_θ, e_φ, rad·s.
    pub integrals: [f64; 2],
    /// The disturbance wrench (X, Y, Z, K, M, N) acting, N / N·m.
    pub load: [f64; 6],
}

impl Sample6 {
    pub fn phi(&self) -> f64 {
        self.angles[0]
    }

    pub fn theta(&self) -> f64 {
        self.angles[1]
    }

    /// The pitch-plane part as a [`crate::dynamics::Sample`] (δ the left elevator's, δ_cmd
    /// the pitch command, M_d the pitching moment): what the pitch metrics of MODEL.md
    /// section 6 are measured on.
    pub fn pitch_plane(&self) -> crate::dynamics::Sample {
        crate::dynamics::Sample {
            t: self.t,
            u: self.nu[0],
            w: self.nu[2],
            q: self.nu[4],
            theta: self.angles[1],
            delta: self.delta[0],
            delta_cmd: self.command[0],
            e_i: self.integrals[0],
            disturbance: self.load[4],
        }
    }
}
