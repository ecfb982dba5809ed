//! The closed-loop state: body velocities, pitch, PID integral and elevator angle.

use nalgebra::SVector;

/// The state as a vector, in the order of [`State`]'s fields.
pub type StateVector = SVector<f64, 6>;

/// Index of each component in a [`StateVector`].
pub mod idx {
    pub const U: usize = 0;
    pub const W: usize = 1;
    pub const Q: usize = 2;
    pub const THETA: usize = 3;
    pub const E_I: usize = 4;
    pub const DELTA: usize = 5;
}

/// Closed-loop state (MODEL.md section 5). With the ideal actuator `delta` is not integrated:
/// the elevator angle is sat(δ_cmd) and this field is ignored.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct State {
    /// u, surge velocity, m/s.
    pub u: f64,
    /// w, heave velocity (down positive), m/s.
    pub w: f64,
    /// q, pitch rate, rad/s.
    pub q: f64,
    /// θ, pitch angle (nose-up positive), rad.
    pub theta: f64,
    /// e_I = ∫(θ_d − θ) dt, rad·s.
    pub e_i: f64,
    /// δ, actual elevator angle when the actuator has dynamics, rad.
    pub delta: f64,
}

impl State {
    pub fn to_vector(&self) -> StateVector {
        StateVector::from([self.u, self.w, self.q, self.theta, self.e_i, self.delta])
    }

    pub fn from_vector(x: &StateVector) -> Self {
        Self {
            u: x[0],
            w: x[1],
            q: x[2],
            theta: x[3],
            e_i: x[4],
            delta: x[5],
        }
    }
}
