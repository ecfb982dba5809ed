//! The time loop: the adaptive Dormand–Prince 5(4) with switch events of `adaptive.rs` (the
//! default), or fixed-step classical RK4 over the grid, landing exactly on disturbance step
//! times.

use super::adaptive::{self, Tolerance};
use super::closed_loop::ClosedLoop;
use super::disturbance::{disturbance_at, next_break};
use super::error::SimError;
use super::metrics::{Metrics, MetricsAccumulator, MetricsSpec};
use super::setup::{Grid, InitialState, Integrator, SimSetup};
use super::state::{State, StateVector, idx};
use super::trajectory::{Observer, Recorder, Trajectory};
use super::trim::trim_vector;

/// One classical Runge–Kutta step of size `h` with the disturbance held at `m_d`.
pub fn rk4_step(sys: &ClosedLoop, x: &StateVector, h: f64, m_d: f64) -> StateVector {
    let k1 = sys.derivative(x, m_d);
    let k2 = sys.derivative(&(x + k1 * (0.5 * h)), m_d);
    let k3 = sys.derivative(&(x + k2 * (0.5 * h)), m_d);
    let k4 = sys.derivative(&(x + k3 * h), m_d);
    x + (k1 + (k2 + k3) * 2.0 + k4) * (h / 6.0)
}

/// The initial state vector of a setup (MODEL.md section 5).
pub fn initial_vector(setup: &SimSetup, sys: &ClosedLoop) -> Result<StateVector, SimError> {
    let mut x = match setup.initial {
        InitialState::Zero => State {
            u: setup.speed,
            ..State::default()
        }
        .to_vector(),
        InitialState::Trim => trim_vector(setup, sys, 0.0)?,
        InitialState::Given(s) => s.to_vector(),
    };
    if !setup.mode.surge_free() {
        x[idx::U] = setup.speed;
    }
    if !setup.mode.heave_free() {
        x[idx::W] = 0.0;
    }
    Ok(x)
}

/// Runs the setup, handing the sample at every grid step to `observer`, until the horizon or
/// until the observer no longer wants to [`Observer::keep_going`]. Allocation-free per
/// step. A non-finite state stops the run with [`SimError::NonFinite`].
pub fn simulate_with<O: Observer>(setup: &SimSetup, observer: &mut O) -> Result<(), SimError> {
    let (grid, sys, x) = prepare(setup)?;
    let steps = setup.disturbances.as_slice();
    match setup.integrator {
        Integrator::DormandPrince { rtol, atol } => {
            adaptive::run(
                &sys,
                x,
                steps,
                grid,
                Tolerance { rtol, atol },
                adaptive::step_budget(grid.steps),
                observer,
            )?;
            Ok(())
        }
        Integrator::Rk4 => fixed_step(&sys, x, steps, grid.dt, grid.steps, observer),
    }
}

/// What a run of `setup` starts from: its checked grid, its closed loop and its initial state
/// (shared by [`simulate_with`] and the batch, [`super::batch`]).
pub(crate) fn prepare(setup: &SimSetup) -> Result<(Grid, ClosedLoop, StateVector), SimError> {
    let grid = setup.grid()?;
    let sys = ClosedLoop::new(setup)?;
    let x = initial_vector(setup, &sys)?;
    Ok((grid, sys, x))
}

/// Fixed-step RK4 over the grid, each step split at disturbance starts inside it.
fn fixed_step<O: Observer>(
    sys: &ClosedLoop,
    mut x: StateVector,
    steps: &[crate::model::DisturbanceStep],
    dt: f64,
    grid_steps: usize,
    observer: &mut O,
) -> Result<(), SimError> {
    observer.observe(0, &sys.sample(0.0, &x, disturbance_at(steps, 0.0)));
    for k in 0..grid_steps {
        let t_end = (k + 1) as f64 * dt;
        let mut t = k as f64 * dt;
        while let Some(t_break) = next_break(steps, t, t_end) {
            x = rk4_step(sys, &x, t_break - t, disturbance_at(steps, t));
            t = t_break;
            observer.observe_break(&sys.sample(t, &x, disturbance_at(steps, t)));
        }
        x = rk4_step(sys, &x, t_end - t, disturbance_at(steps, t));
        if !x.iter().all(|v| v.is_finite()) {
            return Err(SimError::NonFinite {
                time: t_end,
                state: State::from_vector(&x),
            });
        }
        observer.observe(k + 1, &sys.sample(t_end, &x, disturbance_at(steps, t_end)));
        if !observer.keep_going() {
            break;
        }
    }
    Ok(())
}

/// Runs the setup and stores samples every `output_interval` (default every step).
pub fn simulate(setup: &SimSetup) -> Result<Trajectory, SimError> {
    let grid = setup.grid()?;
    let mut rec = Recorder::new(grid.steps, grid.stride);
    simulate_with(setup, &mut rec)?;
    Ok(rec.trajectory)
}

/// Runs the setup and returns only its metrics (MODEL.md section 6), evaluated at every step
/// without storing the trajectory: the tuner's fast path.
pub fn simulate_metrics(setup: &SimSetup, spec: &MetricsSpec) -> Result<Metrics, SimError> {
    let mut acc = MetricsAccumulator::new(setup, spec);
    simulate_with(setup, &mut acc)?;
    Ok(acc.finish())
}
