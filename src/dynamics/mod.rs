//! Closed-loop pitch dynamics of the towfish: the surge–heave–pitch equations of MODEL.md
//! section 5 (Kim et al. 2020, Eq. 1) under the PID of Kim et al. 2020, Eq. 11, integrated with fixed-step RK4, with
//! the metrics of MODEL.md section 6 and a linear stability analysis.
//!
//! M ν̇ = g(θ) + τ_tow(θ) + τ_e(δ, u) + τ_d(t) − C_RB(ν)ν − C_A(ν)ν − D(ν)ν, θ̇ = q,
//! δ_cmd = K_p(θ_d − θ) − K_d q + K_i e_I, ė_I = θ_d − θ, δ = sat(δ_cmd) (or a lag).
//!
//! Entry points: build a [`SimSetup`], then [`simulate`] (stored [`Trajectory`]),
//! [`simulate_metrics`] (metrics only, no storage), [`simulate_metrics_batch`] (the same for
//! many setups, [`LANES`] at a time, same bits), [`analyse_stability`].

mod adaptive;
mod batch;
mod closed_loop;
mod control;
mod disturbance;
mod early_end;
mod error;
mod integrate;
mod metrics;
mod mode;
mod regime;
mod setup;
mod stability;
mod state;
pub mod terms;
mod trajectory;
mod trim;

pub use adaptive::Switched;
pub use adaptive::Tolerance;
pub(crate) use adaptive::{run as adaptive_run, step_budget};
pub use batch::{LANES, simulate_metrics_batch};
pub use closed_loop::ClosedLoop;
pub(crate) use closed_loop::RunFoil;
pub use control::{ActuatorLaw, pid_command, saturate, saturated_on};
pub(crate) use control::{command_rate_without_integral, sliding_integral_rate};
pub use disturbance::{DisturbanceStep, disturbance_at, last_start};
pub use early_end::{EarlyEnd, PILE_SPAN, PILED_SWITCHES};
pub use error::SimError;
pub(crate) use integrate::fixed_step as fixed_step_run;
pub use integrate::{
    initial_vector, rk4_step, simulate, simulate_counting, simulate_metrics, simulate_with,
};
pub use metrics::{
    AngleChannel, CHATTER_REVERSALS, ChannelAccumulator, ChannelSample, Metrics,
    MetricsAccumulator, MetricsSpec, Settling, SettlingStatus, evaluate,
};
pub use mode::TranslationMode;
pub use regime::{Integration, Regime, SWITCHES};
pub use setup::{Grid, InitialState, Integrator, SimSetup};
pub use stability::{Eigenmode, Stability, analyse_stability, analyse_stability_at, max_rate_at};
pub use state::{State, StateVector, idx};
pub use trajectory::{Observer, Recorder, Sample, Trajectory};
pub use trim::trim_state;
