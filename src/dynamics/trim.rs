//! The trim equilibrium at θ_d (MODEL.md section 5, "initial state trim").

use super::closed_loop::ClosedLoop;
use super::error::SimError;
use super::mode::TranslationMode;
use super::setup::SimSetup;
use super::state::{State, StateVector};
use nalgebra::{Matrix3, Vector3};

/// Newton iterations allowed for the heave/free trim.
const MAX_NEWTON: usize = 50;

/// The trim state at θ_d under a constant disturbance `m_d` N·m: q = 0, θ = θ_d,
/// δ = δ_trim, e_I = δ_trim / K_i. Held mode: δ_trim from the static balance
/// ([`crate::statics::Balance::trim_elevator_angle`], MODEL.md section 3). Heave/free: Newton
/// on the steady heave (and surge) and pitch rows for (w, δ) (and u), starting from the
/// held-mode answer. Errors if K_i = 0, if |δ_trim| > δ_max, or if Newton fails.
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
    let delta_held = setup.balance(m_d).trim_elevator_angle(&setup.design);
    let z0 = Vector3::new(setup.speed, 0.0, delta_held);
    let z = match setup.mode {
        TranslationMode::Held => z0,
        TranslationMode::Heave | TranslationMode::Free => newton(sys, z0, m_d)?,
    };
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

/// Steady-state residual in z = (u, w, δ) at q = 0, θ = θ_d: the free rows of
/// τ − Cν − Dν, and z_i − z_i,fixed for the held components (u = u₀, w = 0).
fn residual(sys: &ClosedLoop, z: &Vector3<f64>, m_d: f64) -> Vector3<f64> {
    let f = sys.generalized_force(&Vector3::new(z.x, z.y, 0.0), sys.theta_d, z.z, m_d);
    Vector3::new(
        if sys.mode.surge_free() {
            f.x
        } else {
            z.x - sys.speed
        },
        if sys.mode.heave_free() { f.y } else { z.y },
        f.z,
    )
}

/// Newton's method with a central-difference Jacobian.
fn newton(sys: &ClosedLoop, mut z: Vector3<f64>, m_d: f64) -> Result<Vector3<f64>, SimError> {
    let mut r = residual(sys, &z, m_d);
    for _ in 0..MAX_NEWTON {
        let mut jac = Matrix3::zeros();
        for j in 0..3 {
            let h = 1e-7 * (1.0 + z[j].abs());
            let (mut zp, mut zm) = (z, z);
            zp[j] += h;
            zm[j] -= h;
            jac.set_column(
                j,
                &((residual(sys, &zp, m_d) - residual(sys, &zm, m_d)) / (2.0 * h)),
            );
        }
        let Some(step) = jac.lu().solve(&(-r)) else {
            break;
        };
        z += step;
        r = residual(sys, &z, m_d);
        if step.amax() <= 1e-13 * (1.0 + z.amax()) {
            return Ok(z);
        }
    }
    if r.amax() <= 1e-9 {
        return Ok(z);
    }
    Err(SimError::TrimNotConverged {
        iterations: MAX_NEWTON,
        residual: r.amax(),
    })
}
