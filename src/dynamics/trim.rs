//! The trim equilibrium at θ_d (MODEL.md section 5, "initial state trim").

use super::closed_loop::ClosedLoop;
use super::error::SimError;
use super::mode::TranslationMode;
use super::setup::SimSetup;
use super::state::{State, StateVector};
use nalgebra::Vector3;

/// Points of the scan for the pitch row's sign changes over δ ∈ [−90°, 90°].
const SCAN: usize = 181;
/// Bracket doublings allowed when looking for the steady surge or heave speed.
const MAX_DOUBLINGS: usize = 80;
/// Root-finder evaluations per solve.
const ROOT_ITERATIONS: usize = 200;

/// The trim state at θ_d under a constant disturbance `m_d` N·m: q = 0, θ = θ_d,
/// δ = δ_trim, e_I = δ_trim / K_i. Held mode: δ_trim from the static balance
/// ([`crate::statics::Balance::trim_elevator_angle`], MODEL.md section 3). Heave/free: for each
/// δ the steady surge row gives u (free mode) and the heave row w, both monotone in their
/// speed and solved by bracketing; the pitch row's residual is then scanned over δ ∈ [−90°,
/// 90°] for sign changes and the root nearest the held-mode δ_trim refined. Errors: K_i = 0
/// ([`SimError::TrimWithoutIntegral`]); an equilibrium that needs |δ| > δ_max
/// ([`SimError::TrimInfeasible`]); none at all within ±90° or no steady forward speed
/// ([`SimError::NoTrim`]); a non-finite residual ([`SimError::TrimNonFinite`]).
pub fn trim_state(setup: &SimSetup, m_d: f64) -> Result<State, SimError> {
    let sys = ClosedLoop::new(setup)?;
    trim_vector(setup, &sys, m_d).map(|x| State::from_vector(&x))
}

pub(crate) fn trim_vector(
    setup: &SimSetup,
    sys: &ClosedLoop,
    m_d: f64,
) -> Result<StateVector, SimError> {
    let ki = setup.controller.ki;
    if ki == 0.0 || !ki.is_finite() {
        return Err(SimError::TrimWithoutIntegral { ki });
    }
    let balance = setup.balance(m_d);
    let delta_held = balance.trim_elevator_angle(&setup.design);
    if setup.mode == TranslationMode::Held
        && balance.section.is_some()
        && balance.beyond_usable(&setup.design)
    {
        // A foil table past its stall: no pre-stall equilibrium (MODEL.md section 8).
        return Err(SimError::TrimBeyondStall {
            delta_trim: delta_held.abs(),
            usable: balance.usable_deflection,
        });
    }
    let z0 = Vector3::new(setup.speed, 0.0, delta_held);
    let z = match setup.mode {
        TranslationMode::Held => z0,
        TranslationMode::Heave | TranslationMode::Free => bracketed(sys, delta_held, m_d)?,
    };
    if !matches!(setup.elevators.foil, crate::model::ElevatorFoil::Linear) {
        // Heave/free: the equilibrium must be on the pre-stall branch at its own speed too.
        if let Ok(u) = setup.elevators.usable(z.x, setup.water.kinematic_viscosity)
            && z.z.abs() > u.deflection
        {
            return Err(SimError::TrimBeyondStall {
                delta_trim: z.z.abs(),
                usable: u.deflection,
            });
        }
    }
    let delta_max = setup.elevators.delta_max;
    if z.z.is_nan() || z.z.abs() > delta_max {
        return Err(SimError::TrimInfeasible {
            delta_trim: z.z.abs(),
            delta_max,
        });
    }
    Ok(StateVector::from([
        z.x,
        z.y,
        0.0,
        setup.pitch_target,
        z.z / ki,
        z.z,
    ]))
}

/// The steady (u, w) at elevator angle δ, q = 0, θ = θ_d: u from the surge row (free mode;
/// u₀ otherwise), then w from the heave row. `Err` with the reason when a row has no root.
fn steady_speeds(sys: &ClosedLoop, delta: f64, m_d: f64) -> Result<(f64, f64), SimError> {
    let force =
        |u: f64, w: f64| sys.generalized_force(&Vector3::new(u, w, 0.0), sys.theta_d, delta, m_d);
    let u = if sys.mode.surge_free() {
        let surge = |u: f64| force(u, 0.0).x;
        let at_rest = surge(0.0);
        if at_rest.is_nan() || at_rest <= 0.0 {
            return Err(no_trim(format!(
                "the tow force does not pull the towfish forward at θ_d (surge force {at_rest:.3e} N at u = 0)"
            )));
        }
        let hi = expand(&surge, sys.speed.max(1.0), false)?;
        crate::roots::illinois(
            surge,
            0.0,
            hi,
            at_rest,
            surge(hi),
            1e-15 * hi,
            ROOT_ITERATIONS,
        )
    } else {
        sys.speed
    };
    let heave = |w: f64| force(u, w).y;
    let h0 = heave(0.0);
    let w = if h0 == 0.0 {
        0.0
    } else if h0.is_nan() {
        return Err(not_converged(h0));
    } else {
        // The heave row falls with w (damping): the root is on h0's side.
        let far = expand(&heave, h0.signum(), h0 < 0.0)?;
        crate::roots::illinois(
            heave,
            0.0,
            far,
            h0,
            heave(far),
            1e-16 * far.abs().max(1.0),
            ROOT_ITERATIONS,
        )
    };
    Ok((u, w))
}

/// Doubles `start` until `f` is ≤ 0 there (or > 0 with `positive`), so that [0, x] brackets
/// a root of a row that is positive at 0.
fn expand(f: &impl Fn(f64) -> f64, start: f64, positive: bool) -> Result<f64, SimError> {
    let mut x = start;
    for _ in 0..MAX_DOUBLINGS {
        let v = f(x);
        if v.is_nan() {
            return Err(not_converged(v));
        }
        if (v > 0.0) == positive {
            return Ok(x);
        }
        x *= 2.0;
    }
    Err(no_trim(
        "no steady speed balances the forces (a damping coefficient of 0?)".into(),
    ))
}

fn no_trim(reason: String) -> SimError {
    SimError::NoTrim { reason }
}

fn not_converged(residual: f64) -> SimError {
    SimError::TrimNonFinite { residual }
}

/// (u, w, δ) of the heave/free trim: the pitch row's root nearest `delta_held`.
fn bracketed(sys: &ClosedLoop, delta_held: f64, m_d: f64) -> Result<Vector3<f64>, SimError> {
    let pitch = |delta: f64| -> Result<f64, SimError> {
        let (u, w) = steady_speeds(sys, delta, m_d)?;
        Ok(sys
            .generalized_force(&Vector3::new(u, w, 0.0), sys.theta_d, delta, m_d)
            .z)
    };
    let limit = std::f64::consts::FRAC_PI_2;
    let nodes: Vec<f64> = (0..SCAN)
        .map(|i| -limit + 2.0 * limit * i as f64 / (SCAN - 1) as f64)
        .collect();
    let values = nodes
        .iter()
        .map(|&d| pitch(d))
        .collect::<Result<Vec<_>, _>>()?;
    if let Some(v) = values.iter().find(|v| v.is_nan()) {
        return Err(not_converged(*v));
    }
    let target = if delta_held.is_finite() {
        delta_held
    } else {
        0.0
    };
    let f = |d: f64| pitch(d).unwrap_or(f64::NAN);
    let delta = crate::roots::nearest_root(f, &nodes, &values, target, 1e-15, ROOT_ITERATIONS)
        .ok_or_else(|| {
            no_trim(format!(
                "in {} mode no elevator angle within ±90° balances the pitching moment at θ_d",
                sys.mode.name()
            ))
        })?;
    let (u, w) = steady_speeds(sys, delta, m_d)?;
    Ok(Vector3::new(u, w, delta))
}
