//! The time loop: the adaptive Dormand–Prince 5(4) with switch events of `adaptive.rs` (the
//! default), or fixed-step classical RK4 over the grid, landing exactly on disturbance step
//! times.

use super::adaptive::{self, Switched, Tolerance};
use super::closed_loop::ClosedLoop;
use super::disturbance::next_break;
use super::error::SimError;
use super::metrics::{Metrics, MetricsAccumulator, MetricsSpec};
use super::setup::{Grid, InitialState, Integrator, SimSetup};
use super::state::{State, StateVector, idx};
use super::trajectory::{Observer, Recorder, Trajectory};
use super::trim::trim_vector;
use nalgebra::SVector;

/// One classical Runge–Kutta step of size `h` with the disturbance held at `m_d`.
pub fn rk4_step(sys: &ClosedLoop, x: &StateVector, h: f64, m_d: f64) -> StateVector {
    rk4_step_of(sys, x, h, m_d)
}

/// One classical Runge–Kutta step of any switched loop, its regime taken afresh at every
/// stage (the unfrozen right-hand side).
#[inline(always)]
fn rk4_step_of<const N: usize, P: Switched<N>>(
    sys: &P,
    x: &SVector<f64, N>,
    h: f64,
    load: P::Load,
) -> SVector<f64, N> {
    let f = |y: &SVector<f64, N>| sys.derivative_in(y, load, &sys.regime_at(y));
    let k1 = f(x);
    let k2 = f(&(x + k1 * (0.5 * h)));
    let k3 = f(&(x + k2 * (0.5 * h)));
    let k4 = f(&(x + k3 * h));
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
    simulate_counting(setup, observer).map(|_| ())
}

/// [`simulate_with`], returning how many steps the integrator tried: Dormand–Prince trials
/// (accepted and rejected) with the default adaptive integrator, 0 with fixed-step RK4 (its
/// steps are the grid's).
pub fn simulate_counting<O: Observer>(
    setup: &SimSetup,
    observer: &mut O,
) -> Result<usize, SimError> {
    let (grid, sys, x) = prepare(setup)?;
    let steps = setup.disturbances.as_slice();
    match setup.integrator {
        Integrator::DormandPrince { rtol, atol } => adaptive::run(
            &sys,
            x,
            steps,
            grid,
            Tolerance { rtol, atol },
            adaptive::step_budget(grid.steps),
            observer,
        ),
        Integrator::Rk4 => fixed_step(&sys, x, steps, grid.dt, grid.steps, observer).map(|_| 0),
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

/// Fixed-step RK4 over the grid, each step split at disturbance starts inside it: any
/// switched loop (the pitch plane, the six-degree-of-freedom loop).
pub(crate) fn fixed_step<const N: usize, P: Switched<N>, O: Observer<P::Sample>>(
    sys: &P,
    mut x: SVector<f64, N>,
    steps: &[P::Step],
    dt: f64,
    grid_steps: usize,
    observer: &mut O,
) -> Result<(), SimError> {
    let load = |t: f64| P::load_at(steps, t);
    let starts = || steps.iter().map(P::step_start);
    observer.observe(0, &sys.sample(0.0, &x, load(0.0)));
    for k in 0..grid_steps {
        let t_end = (k + 1) as f64 * dt;
        let mut t = k as f64 * dt;
        while let Some(t_break) = next_break(starts(), t, t_end) {
            x = rk4_step_of(sys, &x, t_break - t, load(t));
            t = t_break;
            observer.observe_break(&sys.sample(t, &x, load(t)));
        }
        x = rk4_step_of(sys, &x, t_end - t, load(t));
        if !x.iter().all(|v| v.is_finite()) {
            return Err(SimError::NonFinite {
                time: t_end,
                state: P::reported_state(&x),
            });
        }
        observer.observe(k + 1, &sys.sample(t_end, &x, load(t_end)));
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
