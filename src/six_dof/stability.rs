//! Linear stability of the six-degree-of-freedom loop about its trim (MODEL.md section 11):
//! central-difference Jacobian over the integrated states, eigenvalues and eigenvectors with
//! faer, and the roll mode picked out by its eigenvector.

use super::closed_loop::ClosedLoop6;
use super::integrate::initial_vector6;
use super::setup::SixDofSetup;
use super::state::{STATE_NAMES, StateVector6, idx};
use super::terms::Wrench;
use crate::dynamics::{Eigenmode, InitialState, SimError};
use faer::Mat;

/// The roll mode: the oscillatory mode whose eigenvector's angles are most φ.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RollMode {
    pub mode: Eigenmode,
    /// |λ|√(1 − ζ²) = |Im λ|, the damped frequency, rad/s.
    pub damped_frequency: f64,
    /// |v_φ| / ‖(v_φ, v_θ, v_ψ)‖ of its eigenvector (1: pure roll).
    pub roll_share: f64,
}

/// The linearised six-degree-of-freedom loop about trim.
#[derive(Debug, Clone, PartialEq)]
pub struct Stability6 {
    /// Names of the linearised states, in Jacobian order.
    pub states: Vec<&'static str>,
    /// The equilibrium linearised about.
    pub equilibrium: Vec<f64>,
    /// Row-major Jacobian.
    pub jacobian: Vec<f64>,
    /// All eigenmodes, slowest (smallest decay rate) first; each complex pair once per sign.
    pub modes: Vec<Eigenmode>,
    /// Every Re λ < 0 (to 1e-9 1/s: ψ may be neutrally stable).
    pub stable: bool,
    /// The largest Re λ, 1/s.
    pub max_real: f64,
    /// The roll mode, if one is oscillatory.
    pub roll: Option<RollMode>,
}

impl Stability6 {
    /// max |λ|, 1/s: how fast the loop's fastest mode is.
    pub fn max_rate(&self) -> f64 {
        Eigenmode::max_rate(&self.modes)
    }
}

/// Eigenvalues with |Re λ| below this are neutral, 1/s.
const NEUTRAL: f64 = 1e-9;

/// Stability of `setup` about its trim (initial state trim, lateral states zero; the setup's
/// own initial choice and lateral initial state are ignored). Needs the trim to be
/// unsaturated, as in the pitch plane.
pub fn analyse_stability6(setup: &SixDofSetup) -> Result<Stability6, SimError> {
    let mut s = setup.clone();
    s.base.initial = InitialState::Trim;
    s.initial_lateral = Default::default();
    let sys = ClosedLoop6::new(&s)?;
    let x0 = initial_vector6(&s)?;
    let c = sys.elevator_commands(&x0);
    if c.iter().any(|c| c.abs() >= sys.delta_max()) {
        return Err(SimError::Linearisation {
            reason: format!("trim is saturated (commands {c:?} rad)"),
        });
    }
    let active = sys.active_states();
    let n = active.len();
    let load = Wrench::zeros();
    let jac = jacobian(&sys, &x0, &load, &active);
    let a = Mat::<f64>::from_fn(n, n, |i, j| jac[i * n + j]);
    let eig = a.eigen().map_err(|e| SimError::Linearisation {
        reason: format!("{e:?}"),
    })?;
    let (u, values) = (eig.U(), eig.S().column_vector());
    let pos = |k: usize| active.iter().position(|&s| s == k);
    let (i_phi, i_theta, i_psi) = (pos(idx::PHI), pos(idx::THETA), pos(idx::PSI));
    let mag = |row: Option<usize>, col: usize| {
        row.map_or(0.0, |r| {
            let z = u[(r, col)];
            z.re.hypot(z.im)
        })
    };
    let mut modes = Vec::with_capacity(n);
    let mut roll: Option<RollMode> = None;
    for k in 0..n {
        let l = values[k];
        let mode = Eigenmode::new(l.re, l.im);
        modes.push(mode);
        if l.im <= 0.0 {
            continue;
        }
        let (p, t, y) = (mag(i_phi, k), mag(i_theta, k), mag(i_psi, k));
        let share = p / (p * p + t * t + y * y).sqrt();
        if share.is_finite() && roll.is_none_or(|r| share > r.roll_share) {
            roll = Some(RollMode {
                mode,
                damped_frequency: l.im,
                roll_share: share,
            });
        }
    }
    modes.sort_by(|p, q| p.decay_rate.total_cmp(&q.decay_rate));
    let max_real = modes.iter().map(|m| m.re).fold(f64::NEG_INFINITY, f64::max);
    Ok(Stability6 {
        states: active.iter().map(|&i| STATE_NAMES[i]).collect(),
        equilibrium: x0.iter().copied().collect(),
        jacobian: jac,
        stable: max_real < NEUTRAL,
        max_real,
        modes,
        roll,
    })
}

/// Central-difference Jacobian ∂ẋ_i/∂x_j over `active` at `x0`, row-major.
fn jacobian(sys: &ClosedLoop6, x0: &StateVector6, load: &Wrench, active: &[usize]) -> Vec<f64> {
    let n = active.len();
    let mut out = vec![0.0; n * n];
    let f = |x: &StateVector6| sys.derivative_in(x, load, &sys.regime_at(x));
    for (j, &sj) in active.iter().enumerate() {
        let integral = sj == idx::E_THETA || sj == idx::E_PHI;
        let h = 1e-6 * (1.0 + x0[sj].abs()) * if integral { 10.0 } else { 1.0 };
        let (mut xp, mut xm) = (*x0, *x0);
        xp[sj] += h;
        xm[sj] -= h;
        let d = (f(&xp) - f(&xm)) / (2.0 * h);
        for (i, &si) in active.iter().enumerate() {
            out[i * n + j] = d[si];
        }
    }
    out
}
