//! A tight reference solution of one closed-loop setup on its output grid, by the test DOP853
//! of `dop853.rs` applied to the crate's true right-hand side `ClosedLoop::derivative` with its
//! switches (saturation, rate limit, anti-windup clamp) located, and the comparison of a
//! trajectory against it.
//!
//! Self-accuracy on the random set of tests/dynamics_accuracy_reference.rs (118 runs): rtol
//! 1e-12 against 1e-13 and 1e-14 differs by at most 2.2e-9° in θ (median 1e-11°). Without the
//! switch location it was 2.5e-6° (DOP853's error estimator underestimates a step across a
//! kink). A solution sliding along the clamp surface (Filippov) has no reference here: the
//! step size collapses and the integration fails at its work or switch limit, saying so.
#![allow(dead_code)]

use super::dop853::{self, Options, Stats};
use towfish_opt::dynamics::{
    ClosedLoop, SimSetup, StateVector, Trajectory, disturbance_at, idx, initial_vector,
};

/// The default reference tolerances: rtol 1e-12 with atol 1e-14 on every component (θ in rad:
/// 1e-14 rad is 6e-13°).
pub const REFERENCE_RTOL: f64 = 1e-12;
pub const REFERENCE_ATOL: f64 = 1e-14;

/// States of a setup at the times [`towfish_opt::dynamics::simulate`] stores (every
/// `output_interval`, or every step, from t = 0 to the horizon).
#[derive(Debug, Clone)]
pub struct Reference {
    pub times: Vec<f64>,
    pub states: Vec<StateVector>,
    pub stats: Stats,
}

/// The grid times at which `simulate` stores samples, computed as the crate computes them
/// (k·dt for every `stride`-th step k).
pub fn output_times(setup: &SimSetup) -> Result<Vec<f64>, String> {
    let grid = setup.grid().map_err(|e| e.to_string())?;
    Ok((0..=grid.steps)
        .step_by(grid.stride.max(1))
        .map(|k| k as f64 * grid.dt)
        .collect())
}

/// Integrates `setup` with DOP853 at `rtol`/`atol`, stopping at every disturbance start and
/// every stored grid time. The initial state is the crate's own (`initial_vector`, so trim
/// comes from the crate's trim solver); held components stay constant because their
/// derivative is zero by construction.
pub fn reference_solution_with(
    setup: &SimSetup,
    rtol: f64,
    atol: f64,
) -> Result<Reference, String> {
    let grid = setup.grid().map_err(|e| e.to_string())?;
    let sys = ClosedLoop::new(setup).map_err(|e| e.to_string())?;
    let x0 = initial_vector(setup, &sys).map_err(|e| e.to_string())?;
    let times = output_times(setup)?;
    let t_end = grid.steps as f64 * grid.dt;
    let steps = setup.disturbances.as_slice();
    let breaks: Vec<f64> = steps.iter().map(|s| s.start).collect();
    // The disturbance is constant on each segment; `seg` is the segment's start.
    let f = |seg: f64, _t: f64, x: &StateVector| sys.derivative(x, disturbance_at(steps, seg));
    let opts = Options::new(rtol, atol);
    let (states, stats) = dop853::integrate(
        f,
        branch(setup, &sys),
        x0,
        0.0,
        t_end,
        opts,
        &breaks,
        &times,
    )
    .map_err(|e| {
        let (_, raw) = sys.elevator(&e.x);
        let c = &setup.controller;
        let error = setup.pitch_target - e.x[idx::THETA];
        let on_clamp = c.anti_windup
            && (raw.abs() - sys.delta_max()).abs() <= 1e-6
            && c.ki * error * raw >= 0.0;
        format!(
            "{e}; |delta_cmd| - delta_max = {:e}{}",
            raw.abs() - sys.delta_max(),
            if on_clamp {
                " (on the anti-windup clamp surface: Filippov sliding)"
            } else {
                ""
            }
        )
    })?;
    Ok(Reference {
        times,
        states,
        stats,
    })
}

/// The branch of the closed loop's right-hand side at x: one bit per side of each switching
/// surface of `ClosedLoop::derivative` — bits 0, 1: δ_cmd above +δ_max / below −δ_max
/// (saturation); bit 2: the anti-windup clamp; bits 3, 4: the lag's rate beyond ±δ̇_max; bits
/// 5, 6 (free mode, where the surge row sees the drag |δ|): the sign of δ. The quadratic damping terms |ν|ν are C¹ and left alone.
pub fn branch<'a>(
    setup: &'a SimSetup,
    sys: &'a ClosedLoop,
) -> impl Fn(f64, &StateVector) -> u64 + 'a {
    move |_seg, x| {
        let (delta, raw) = sys.elevator(x);
        let dmax = sys.delta_max();
        let c = &setup.controller;
        let error = setup.pitch_target - x[idx::THETA];
        let clamp = c.anti_windup && raw.abs() > dmax && error * raw > 0.0;
        let (up, down) = match (setup.actuator.time_constant, setup.actuator.rate_limit) {
            (Some(ta), Some(lim)) => {
                let r = (raw.clamp(-dmax, dmax) - x[idx::DELTA]) / ta;
                (r > lim, r < -lim)
            }
            _ => (false, false),
        };
        let free = setup.mode.surge_free();
        [
            raw > dmax,
            raw < -dmax,
            clamp,
            up,
            down,
            free && delta > 0.0,
            free && delta < 0.0,
        ]
        .iter()
        .enumerate()
        .fold(0, |b, (i, &on)| b | ((on as u64) << i))
    }
}

/// [`reference_solution_with`] at the default tolerances (rtol 1e-12, atol 1e-14).
pub fn reference_solution(setup: &SimSetup) -> Result<Reference, String> {
    reference_solution_with(setup, REFERENCE_RTOL, REFERENCE_ATOL)
}

/// Largest |θ − θ_ref| over the stored samples of `trajectory`, degrees. Panics if the
/// trajectory does not cover the reference's times (a run that stopped early, or a setup
/// other than the reference's).
pub fn max_theta_error_deg(
    setup: &SimSetup,
    trajectory: &Trajectory,
    reference: &Reference,
) -> f64 {
    assert_eq!(
        trajectory.samples.len(),
        reference.times.len(),
        "sample count (horizon {} s, dt {} s)",
        setup.horizon,
        setup.dt
    );
    trajectory
        .samples
        .iter()
        .zip(reference.times.iter().zip(&reference.states))
        .map(|(s, (&t, x))| {
            assert!((s.t - t).abs() <= 1e-9 * t.max(1.0), "time {} vs {t}", s.t);
            (s.theta - x[idx::THETA]).abs().to_degrees()
        })
        .fold(0.0, f64::max)
}

/// Largest |θ_a − θ_b| between two references of the same setup, degrees.
pub fn max_theta_difference_deg(a: &Reference, b: &Reference) -> f64 {
    assert_eq!(a.times, b.times, "references on different grids");
    a.states
        .iter()
        .zip(&b.states)
        .map(|(x, y)| (x[idx::THETA] - y[idx::THETA]).abs().to_degrees())
        .fold(0.0, f64::max)
}
