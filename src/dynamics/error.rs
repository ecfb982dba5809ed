//! Why a simulation or an analysis could not be done.

use super::state::State;

/// Errors of the dynamics layer. Bad input is an error; an unsettled run is not (see
/// [`super::Settling`]).
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SimError {
    #[error("invalid simulation setup: {field} = {value}: {reason}")]
    InvalidSetup {
        field: &'static str,
        value: f64,
        reason: &'static str,
    },
    #[error("actuator rate limit {:.3} deg/s given without a time constant T_a (give the actuator a lag)", rate_limit.to_degrees())]
    RateLimitWithoutLag { rate_limit: f64 },
    #[error("the free block of the mass matrix is singular in {mode:?} mode")]
    SingularMassMatrix { mode: super::TranslationMode },
    #[error("non-finite state at t = {time} s: {state:?}")]
    NonFinite { time: f64, state: State },
    #[error(
        "the equations of motion give a non-finite rate at t = {time} s from the finite state {state:?} (a NaN or infinite input)"
    )]
    NonFiniteRate { time: f64, state: State },
    #[error(
        "adaptive step size fell to {step:e} s at t = {time} s: the closed loop is too stiff for the explicit integrator (lower the gains or use --fixed-step)"
    )]
    StepSizeTooSmall { time: f64, step: f64 },
    #[error(
        "the adaptive integrator took more than {steps} steps by t = {time} s: the closed loop is too stiff for it (lower the gains or use --fixed-step)"
    )]
    TooManySteps { time: f64, steps: usize },
    #[error("trim needs an integral gain (K_i = {ki}): e_I = δ_trim / K_i")]
    TrimWithoutIntegral { ki: f64 },
    #[error("trim infeasible: the elevators would need |δ_trim| = {:.3} deg, beyond δ_max = {:.3} deg", delta_trim.abs().to_degrees(), delta_max.to_degrees())]
    TrimInfeasible { delta_trim: f64, delta_max: f64 },
    #[error("trim infeasible: the elevators would need more lift than the foil gives before its stall (δ_trim ≈ {:.3} deg by the lift needed, usable deflection {:.3} deg)", delta_trim.to_degrees(), usable.to_degrees())]
    TrimBeyondStall { delta_trim: f64, usable: f64 },
    #[error("trim solve failed: the steady-state residual is not finite ({residual})")]
    TrimNonFinite { residual: f64 },
    #[error("no trim: {reason}")]
    NoTrim { reason: String },
    #[error("linearisation failed: {reason}")]
    Linearisation { reason: String },
}
