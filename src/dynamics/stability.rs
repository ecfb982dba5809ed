//! Linear stability of the closed loop about its trim equilibrium: central-difference Jacobian
//! of the right-hand side over the integrated states, eigenvalues with faer.

use super::closed_loop::ClosedLoop;
use super::error::SimError;
use super::setup::SimSetup;
use super::state::{State, StateVector, idx};
use super::trim::trim_vector;
use faer::Mat;

/// One eigenvalue λ = re + i·im of the linearised closed loop and what it means.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Eigenmode {
    /// Re λ, 1/s.
    pub re: f64,
    /// Im λ, rad/s.
    pub im: f64,
    /// −Re λ, 1/s (positive when the mode decays).
    pub decay_rate: f64,
    /// ω_n = |λ|, rad/s.
    pub natural_frequency: f64,
    /// ζ = −Re λ / |λ| (1 for a real decaying mode).
    pub damping_ratio: f64,
}

impl Eigenmode {
    /// max |λ| over `modes`, 1/s (0 for none): how fast the fastest is.
    pub fn max_rate(modes: &[Eigenmode]) -> f64 {
        modes
            .iter()
            .map(|m| m.natural_frequency)
            .fold(0.0, f64::max)
    }

    pub(crate) fn new(re: f64, im: f64) -> Self {
        let wn = re.hypot(im);
        let zeta = if wn > 0.0 { -re / wn } else { 0.0 };
        Self {
            re,
            im,
            decay_rate: -re,
            natural_frequency: wn,
            damping_ratio: zeta,
        }
    }
}

/// The linear stability of one setup about its trim.
#[derive(Debug, Clone, PartialEq)]
pub struct Stability {
    /// Names of the linearised states, in Jacobian order.
    pub states: Vec<&'static str>,
    /// The equilibrium linearised about.
    pub equilibrium: State,
    /// Row-major Jacobian A (ẋ ≈ A (x − x*)).
    pub jacobian: Vec<f64>,
    /// All eigenmodes, slowest (smallest decay rate) first.
    pub modes: Vec<Eigenmode>,
    /// Every Re λ < 0.
    pub stable: bool,
    /// −max Re λ, 1/s.
    pub decay_rate: f64,
    /// The mode with the smallest decay rate.
    pub slowest: Eigenmode,
    /// The mode with the smallest damping ratio.
    pub least_damped: Eigenmode,
}

/// Stability about the trim with the disturbances absent. See [`analyse_stability_at`].
pub fn analyse_stability(setup: &SimSetup) -> Result<Stability, SimError> {
    analyse_stability_at(setup, 0.0)
}

/// Stability about the trim under a constant disturbance `m_d` N·m. States: (u if surge is
/// free, w if heave is free, q, θ, e_I, δ if the actuator has dynamics). The ideal saturating
/// actuator is linearised in its unsaturated region, so the trim must be strictly unsaturated.
pub fn analyse_stability_at(setup: &SimSetup, m_d: f64) -> Result<Stability, SimError> {
    let sys = ClosedLoop::new(setup)?;
    let x0 = trim_vector(setup, &sys, m_d)?;
    let (delta, raw) = sys.elevator(&x0);
    if raw.abs() >= sys.delta_max() {
        return Err(SimError::Linearisation {
            reason: format!("trim is saturated (δ = {delta} rad)"),
        });
    }
    let active = sys.active_states();
    let n = active.len();
    let jacobian = jacobian(&sys, &x0, m_d, &active);
    let a = Mat::<f64>::from_fn(n, n, |i, j| jacobian[i * n + j]);
    let eig = a.eigenvalues().map_err(|e| SimError::Linearisation {
        reason: format!("{e:?}"),
    })?;
    let mut modes: Vec<Eigenmode> = eig.iter().map(|l| Eigenmode::new(l.re, l.im)).collect();
    modes.sort_by(|p, q| p.decay_rate.total_cmp(&q.decay_rate));
    let slowest = modes[0];
    let least_damped = *modes
        .iter()
        .min_by(|p, q| p.damping_ratio.total_cmp(&q.damping_ratio))
        .unwrap_or(&slowest);
    Ok(Stability {
        states: active.iter().map(|&i| STATE_NAMES[i]).collect(),
        equilibrium: State::from_vector(&x0),
        jacobian,
        stable: slowest.re < 0.0,
        decay_rate: slowest.decay_rate,
        slowest,
        least_damped,
        modes,
    })
}

impl Stability {
    /// max |λ|, 1/s: the fastest mode (what limits a fixed step).
    pub fn max_rate(&self) -> f64 {
        Eigenmode::max_rate(&self.modes)
    }
}

/// max |λ| of the Jacobian at an arbitrary `state` (not an equilibrium: a saturated end state,
/// say) under a constant disturbance `m_d` N·m, 1/s: how fast the loop's fastest mode is there,
/// when there is no trim to linearise about.
pub fn max_rate_at(setup: &SimSetup, state: &State, m_d: f64) -> Result<f64, SimError> {
    let sys = ClosedLoop::new(setup)?;
    let active = sys.active_states();
    let n = active.len();
    let jac = jacobian(&sys, &state.to_vector(), m_d, &active);
    let a = Mat::<f64>::from_fn(n, n, |i, j| jac[i * n + j]);
    let eig = a.eigenvalues().map_err(|e| SimError::Linearisation {
        reason: format!("{e:?}"),
    })?;
    Ok(eig.iter().map(|l| l.re.hypot(l.im)).fold(0.0, f64::max))
}

const STATE_NAMES: [&str; 6] = ["u", "w", "q", "theta", "e_i", "delta"];

/// Central-difference Jacobian ∂ẋ_i/∂x_j over the `active` states at `x0`, row-major.
fn jacobian(sys: &ClosedLoop, x0: &StateVector, m_d: f64, active: &[usize]) -> Vec<f64> {
    let n = active.len();
    let mut out = vec![0.0; n * n];
    for (j, &sj) in active.iter().enumerate() {
        let h = 1e-6 * (1.0 + x0[sj].abs()) * if sj == idx::E_I { 10.0 } else { 1.0 };
        let (mut xp, mut xm) = (*x0, *x0);
        xp[sj] += h;
        xm[sj] -= h;
        let d = (sys.derivative(&xp, m_d) - sys.derivative(&xm, m_d)) / (2.0 * h);
        for (i, &si) in active.iter().enumerate() {
            out[i * n + j] = d[si];
        }
    }
    out
}
