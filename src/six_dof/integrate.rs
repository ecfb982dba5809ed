//! Running a six-degree-of-freedom setup: its initial state and the time loop, on the same
//! adaptive driver as the pitch plane ([`crate::dynamics`]'s `Switched` loops) or fixed-step
//! RK4.

use super::closed_loop::ClosedLoop6;
use super::regime::{Regime6, SWITCHES};
use super::setup::{LoadStep, SixDofSetup};
use super::state::{DIM, Sample6, StateVector6, idx};
use super::terms::Wrench;
use crate::dynamics::{
    InitialState, Integrator, Observer, Recorder, SimError, State, Switched, Tolerance, Trajectory,
    TranslationMode, adaptive_run, fixed_step_run, step_budget, trim_state,
};

impl Switched<DIM> for ClosedLoop6 {
    type Regime = Regime6;
    type Load = Wrench;
    type Step = LoadStep;
    type Sample = Sample6;
    type Switches = [f64; SWITCHES];

    /// Σ wrench over the steps with start ≤ t, in their order.
    #[inline(always)]
    fn load_at(steps: &[LoadStep], t: f64) -> Wrench {
        steps
            .iter()
            .filter(|s| s.start <= t)
            .fold(Wrench::zeros(), |acc, s| acc + s.wrench)
    }
    #[inline(always)]
    fn step_start(step: &LoadStep) -> f64 {
        step.start
    }
    #[inline(always)]
    fn regime_at(&self, x: &StateVector6) -> Regime6 {
        ClosedLoop6::regime_at(self, x)
    }
    #[inline(always)]
    fn derivative_in(&self, x: &StateVector6, load: Wrench, regime: &Regime6) -> StateVector6 {
        ClosedLoop6::derivative_in(self, x, &load, regime)
    }
    #[inline(always)]
    fn switching(&self, x: &StateVector6, regime: &Regime6, f: &StateVector6) -> [f64; SWITCHES] {
        ClosedLoop6::switching(self, x, regime, f)
    }
    fn after_switch(
        &self,
        x: &StateVector6,
        load: Wrench,
        regime: &Regime6,
        which: usize,
    ) -> Regime6 {
        ClosedLoop6::after_switch(self, x, &load, regime, which)
    }
    fn sample(&self, t: f64, x: &StateVector6, load: Wrench) -> Sample6 {
        ClosedLoop6::sample(self, t, x, &load)
    }
    /// Towed forward (f_cx > 0) and moving backwards through the water (u ≤ 0): turned about
    /// by its tow. The fins' incidence atan2(v − l_v r, u) jumps by 2π across v = l_v r once
    /// u < 0, on which the state would slide with steps of 1e-10 s.
    fn departed(&self, x: &StateVector6) -> bool {
        self.tow.0 > 0.0 && x[idx::U] <= 0.0
    }
    fn reported_state(x: &StateVector6) -> State {
        pitch_plane_state(x)
    }
}

/// The pitch-plane part (u, w, q, θ, e_θ, δ_l) of a state.
pub fn pitch_plane_state(x: &StateVector6) -> State {
    State {
        u: x[idx::U],
        w: x[idx::W],
        q: x[idx::Q],
        theta: x[idx::THETA],
        e_i: x[idx::E_THETA],
        delta: x[idx::DELTA_L],
    }
}

/// The six-degree-of-freedom state with pitch-plane part `s` and lateral states zero (both
/// elevators at s.delta).
pub fn from_pitch_plane(s: &State) -> StateVector6 {
    let mut x = StateVector6::zeros();
    x[idx::U] = s.u;
    x[idx::W] = s.w;
    x[idx::Q] = s.q;
    x[idx::THETA] = s.theta;
    x[idx::E_THETA] = s.e_i;
    x[idx::DELTA_L] = s.delta;
    x[idx::DELTA_R] = s.delta;
    x
}

/// The initial state (MODEL.md section 11): the pitch plane's (zero: u = u₀; trim: the free-mode
/// trim of section 5, which is the six-degree-of-freedom one when the vehicle and its tow are
/// laterally symmetric; given), both elevators at its δ, plus the lateral initial state.
pub fn initial_vector6(s: &SixDofSetup) -> Result<StateVector6, SimError> {
    let b = &s.base;
    let pitch = match b.initial {
        InitialState::Zero => State {
            u: b.speed,
            ..State::default()
        },
        InitialState::Trim => {
            if s.lateral.y_g != 0.0 || s.side_force != 0.0 {
                return Err(SimError::NoTrim {
                    reason: format!(
                        "the 6-DOF trim is the pitch plane's only for a laterally symmetric towfish (cg_y_m = {} m, side force {} N): start from zero",
                        s.lateral.y_g, s.side_force
                    ),
                });
            }
            trim_state(&b.clone().with_mode(TranslationMode::Free), 0.0)?
        }
        InitialState::Given(state) => state,
    };
    let mut x = from_pitch_plane(&pitch);
    let i = &s.initial_lateral;
    x[idx::V] += i.v;
    x[idx::P] += i.p;
    x[idx::R] += i.r;
    x[idx::PHI] += i.phi;
    x[idx::PSI] += i.psi;
    Ok(x)
}

/// Runs the setup, handing the sample at every grid step to `observer` (as
/// [`crate::dynamics::simulate_with`] in the pitch plane).
pub fn simulate6_with<O: Observer<Sample6>>(
    setup: &SixDofSetup,
    observer: &mut O,
) -> Result<(), SimError> {
    simulate6_counting(setup, observer).map(|_| ())
}

/// [`simulate6_with`], returning how many steps the integrator tried (as
/// [`crate::dynamics::simulate_counting`]: Dormand–Prince trials, 0 with fixed-step RK4).
pub fn simulate6_counting<O: Observer<Sample6>>(
    setup: &SixDofSetup,
    observer: &mut O,
) -> Result<usize, SimError> {
    let grid = setup.base.grid()?;
    let sys = ClosedLoop6::new(setup)?;
    let x = initial_vector6(setup)?;
    let steps = setup.steps();
    match setup.base.integrator {
        Integrator::DormandPrince { rtol, atol } => adaptive_run(
            &sys,
            x,
            &steps,
            grid,
            Tolerance { rtol, atol },
            step_budget(grid.steps),
            observer,
        ),
        Integrator::Rk4 => {
            fixed_step_run(&sys, x, &steps, grid.dt, grid.steps, observer).map(|_| 0)
        }
    }
}

/// Runs the setup and stores samples every `output_interval` (default every step).
pub fn simulate6(setup: &SixDofSetup) -> Result<Trajectory<Sample6>, SimError> {
    let grid = setup.base.grid()?;
    let mut rec = Recorder::new(grid.steps, grid.stride);
    simulate6_with(setup, &mut rec)?;
    Ok(rec.trajectory)
}
