//! The towfish in six degrees of freedom with left and right elevators, roll control and
//! vertical tail fins (MODEL.md section 11; seed Eq. 1–4 in full):
//!
//! M ν̇ = g(η) + τ_tow(Θ) + τ_e,l(δ_l) + τ_e,r(δ_r) + τ_fins(ν) + τ_d(t) − C_RB(ν)ν − C_A(ν)ν
//! − D(ν)ν, Θ̇ = J₂(Θ)ω, δ_s = pitch PID, δ_a = roll PID, δ_r = sat(δ_s + δ_a),
//! δ_l = sat(δ_s − δ_a), each through its own actuator.
//!
//! The floor above [`crate::dynamics`]: it extends a pitch-plane [`crate::dynamics::SimSetup`]
//! and integrates on the same adaptive driver (the `Switched` loops), so with the lateral
//! states zero and the roll PID off a run is §5's free-mode run to rounding. Entry points:
//! [`SixDofSetup`], then [`simulate6`], [`simulate6_metrics`], [`analyse_stability6`].

mod closed_loop;
mod integrate;
mod metrics;
mod regime;
mod setup;
mod stability;
mod state;
pub mod terms;

pub use closed_loop::{ClosedLoop6, Trig, roll_command};
pub use integrate::{
    from_pitch_plane, initial_vector6, pitch_plane_state, simulate6, simulate6_counting,
    simulate6_with,
};
pub use metrics::{Metrics6, MetricsAccumulator6, simulate6_metrics};
pub use regime::{ElevatorRegime, Regime6, SWITCHES, switch};
pub use setup::{LateralInitial, LoadStep, SixDofSetup};
pub use stability::{RollMode, Stability6, analyse_stability6};
pub use state::{DIM, STATE_NAMES, Sample6, StateVector6, idx};
pub use terms::Wrench;
