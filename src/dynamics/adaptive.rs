//! The default integrator: adaptive Dormand–Prince 5(4) ([`crate::dopri`]) with every switch of
//! the closed loop located as an event ([`super::regime`]). Within a step the switching regime
//! and the disturbance are frozen, so the right-hand side is smooth and the error control sees
//! its true order; where a switching function crosses zero the step is cut at the crossing
//! (found on the dense output, then stepped to exactly), the regime changes and integration
//! goes on. Disturbance starts are landed on exactly. Samples on the dt grid come from the
//! dense output, so the grid does not limit the step.
//!
//! Two things end a run early with an answer rather than an error ([`EarlyEnd`], handed to the
//! observer): a state the model does not describe ([`Switched::departed`]: the towfish moving
//! backwards through the water), and switches piling up at one instant (more than
//! [`PILED_SWITCHES`] within [`PILE_SPAN`]: a sliding motion no regime holds, on which the
//! driver would otherwise spend its whole step budget moving time by rounding).
//!
//! A run is a resumable [`Machine`]: it says which trial step it wants and takes the step once
//! computed. [`run`] computes each with the scalar step; the batch ([`super::batch`]) computes
//! the steps of several machines together, so both paths share this one driver.

use super::closed_loop::ClosedLoop;
use super::disturbance::{disturbance_at, next_break};
use super::early_end::{EarlyEnd, PILE_SPAN, PILED_SWITCHES};
use super::error::SimError;
use super::regime::Regime;
use super::setup::Grid;
use super::state::{State, StateVector, idx};
use super::trajectory::{Observer, Sample};
use crate::dopri::{Step, step};
use crate::model::DisturbanceStep;
use nalgebra::SVector;

/// A closed loop the driver integrates: a right-hand side that is smooth while its switching
/// [`Switched::Regime`] and its disturbance [`Switched::Load`] are held, switching functions
/// that are positive while the regime holds, and what happens when one reaches zero. The
/// pitch plane ([`ClosedLoop`], MODEL.md section 5) and the six-degree-of-freedom loop
/// ([`crate::six_dof`], section 11) are its two cases, so both integrate the same way.
pub trait Switched<const N: usize> {
    /// Which side of every switch the loop is on.
    type Regime: Copy + PartialEq;
    /// The disturbance acting at one instant.
    type Load: Copy + PartialEq;
    /// One disturbance step (a load from a start time on).
    type Step;
    /// What an observer receives at each grid time.
    type Sample;
    /// The switching functions of a regime.
    type Switches: AsRef<[f64]>;

    /// The load of `steps` at time `t`.
    fn load_at(steps: &[Self::Step], t: f64) -> Self::Load;
    /// Where a step starts, s.
    fn step_start(step: &Self::Step) -> f64;
    /// The regime the loop is in at `x`.
    fn regime_at(&self, x: &SVector<f64, N>) -> Self::Regime;
    /// ẋ with the regime held.
    fn derivative_in(
        &self,
        x: &SVector<f64, N>,
        load: Self::Load,
        regime: &Self::Regime,
    ) -> SVector<f64, N>;
    /// The switching functions of `regime` at `x`, where ẋ = `f` under the regime.
    fn switching(
        &self,
        x: &SVector<f64, N>,
        regime: &Self::Regime,
        f: &SVector<f64, N>,
    ) -> Self::Switches;
    /// The regime after switching function `which` of `regime` reached zero at `x`.
    fn after_switch(
        &self,
        x: &SVector<f64, N>,
        load: Self::Load,
        regime: &Self::Regime,
        which: usize,
    ) -> Self::Regime;
    /// The sample at time `t`.
    fn sample(&self, t: f64, x: &SVector<f64, N>, load: Self::Load) -> Self::Sample;
    /// Whether `x` is outside what the model describes, so that the run ends there
    /// ([`EarlyEnd::Departed`]): a towfish towed forward moving backwards through the water.
    fn departed(&self, x: &SVector<f64, N>) -> bool;
    /// The pitch-plane state an error reports.
    fn reported_state(x: &SVector<f64, N>) -> State;
}

impl Switched<6> for ClosedLoop {
    type Regime = Regime;
    type Load = f64;
    type Step = DisturbanceStep;
    type Sample = Sample;
    type Switches = [f64; super::regime::SWITCHES];

    #[inline(always)]
    fn load_at(steps: &[DisturbanceStep], t: f64) -> f64 {
        disturbance_at(steps, t)
    }
    #[inline(always)]
    fn step_start(step: &DisturbanceStep) -> f64 {
        step.start
    }
    #[inline(always)]
    fn regime_at(&self, x: &StateVector) -> Regime {
        ClosedLoop::regime_at(self, x)
    }
    #[inline(always)]
    fn derivative_in(&self, x: &StateVector, m_d: f64, regime: &Regime) -> StateVector {
        ClosedLoop::derivative_in(self, x, m_d, regime)
    }
    #[inline(always)]
    fn switching(&self, x: &StateVector, regime: &Regime, f: &StateVector) -> Self::Switches {
        ClosedLoop::switching(self, x, regime, f[idx::Q])
    }
    #[inline(always)]
    fn after_switch(&self, x: &StateVector, m_d: f64, regime: &Regime, which: usize) -> Regime {
        ClosedLoop::after_switch(self, x, m_d, regime, which)
    }
    #[inline(always)]
    fn sample(&self, t: f64, x: &StateVector, m_d: f64) -> Sample {
        ClosedLoop::sample(self, t, x, m_d)
    }
    /// Never: the pitch plane's right-hand side stays smooth through u = 0 (its foil force
    /// goes with u², it has no fins), so a reversing run goes on to its horizon.
    #[inline(always)]
    fn departed(&self, _x: &StateVector) -> bool {
        false
    }
    fn reported_state(x: &StateVector) -> State {
        State::from_vector(x)
    }
}

/// Tolerances and limits of one adaptive run.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Tolerance {
    pub rtol: f64,
    pub atol: f64,
}

/// Longest step, s: keeps a switching function from crossing twice unseen in one step.
const MAX_STEP: f64 = 0.5;
/// First step tried, s.
const FIRST_STEP: f64 = 1e-3;
/// Smallest step before giving up, relative to max(1, |t|).
const MIN_STEP_REL: f64 = 1e-13;
/// Consecutive switches at one instant before the regime is left as it is (a switching
/// function grazing zero).
const MAX_SWITCHES_AT_ONCE: usize = 8;
/// A switch is located to this fraction of its step.
const EVENT_TOL: f64 = 1e-12;
/// Bisection/regula-falsi iterations for one switch, at most.
const EVENT_ITERATIONS: usize = 60;

/// The most Dormand–Prince steps a run over `grid_steps` grid intervals may try: ten per
/// interval plus a million (a non-stiff kim2020 run needs well under one per interval), at
/// most [`crate::model::MAX_STEPS`]. A loop stiff enough to exhaust it is reported
/// ([`SimError::TooManySteps`]) instead of running for hours.
pub fn step_budget(grid_steps: usize) -> usize {
    grid_steps
        .saturating_mul(10)
        .saturating_add(1_000_000)
        .min(crate::model::MAX_STEPS)
}

/// Integrates `sys` from `x` at t = 0 over the grid's intervals, handing the
/// grid samples (and one at every disturbance start) to `observer`. Returns the number of
/// Dormand–Prince steps tried.
pub fn run<const N: usize, P: Switched<N>, O: Observer<P::Sample>>(
    sys: &P,
    x: SVector<f64, N>,
    disturbances: &[P::Step],
    grid: Grid,
    tol: Tolerance,
    max_steps: usize,
    observer: &mut O,
) -> Result<usize, SimError> {
    let mut machine = Machine::start(sys, x, disturbances, grid, tol, max_steps, observer);
    while let Some(h) = machine.wanted()? {
        let rhs = |y: &SVector<f64, N>| machine.rhs(y);
        let trial = step(rhs, &machine.x, &machine.f, h, tol.rtol, tol.atol);
        machine.advance(&trial, observer)?;
    }
    Ok(machine.tried)
}

/// One adaptive run as a resumable state machine: [`Machine::wanted`] says which trial step
/// it needs next (from [`Machine::x`] with f = [`Machine::f`], of the size it returns, on
/// [`Machine::rhs`]); [`Machine::advance`] takes the step computed (accept or reject, switch
/// events and their cuts, grid samples to the observer, disturbance starts). [`run`] drives
/// one machine; [`super::batch`] drives several, computing their trial steps together.
pub(crate) struct Machine<'a, const N: usize, P: Switched<N>> {
    sys: &'a P,
    disturbances: &'a [P::Step],
    grid: Grid,
    horizon: f64,
    /// Tolerances of the run's steps.
    pub(crate) tol: Tolerance,
    max_steps: usize,
    t: f64,
    /// The state at t.
    pub(crate) x: SVector<f64, N>,
    /// f(x) under the current regime and disturbance.
    pub(crate) f: SVector<f64, N>,
    /// The step to try next (before landing on a disturbance start or the horizon).
    h: f64,
    m_d: P::Load,
    regime: P::Regime,
    next_k: usize,
    /// Dormand–Prince steps tried.
    pub(crate) tried: usize,
    switches_here: usize,
    /// Where the current pile of switches began, s, and how many it holds (see
    /// [`PILED_SWITCHES`]).
    pile_start: f64,
    piled: usize,
    /// The observer wants no more samples, or the run ended early.
    stopped: bool,
    /// The trial wanted: its size and where it lands (`t_stop`), if it does.
    h_try: f64,
    t_stop: f64,
    landing: bool,
}

impl<'a, const N: usize, P: Switched<N>> Machine<'a, N, P> {
    /// The run at t = 0 from `x`, its first sample handed to `observer`.
    pub(crate) fn start<O: Observer<P::Sample>>(
        sys: &'a P,
        x: SVector<f64, N>,
        disturbances: &'a [P::Step],
        grid: Grid,
        tol: Tolerance,
        max_steps: usize,
        observer: &mut O,
    ) -> Self {
        let horizon = grid.steps as f64 * grid.dt;
        let m_d = P::load_at(disturbances, 0.0);
        let regime = sys.regime_at(&x);
        let f = sys.derivative_in(&x, m_d, &regime);
        observer.observe(0, &sys.sample(0.0, &x, m_d));
        Self {
            sys,
            disturbances,
            grid,
            horizon,
            tol,
            max_steps,
            t: 0.0,
            x,
            f,
            h: FIRST_STEP.min(horizon),
            m_d,
            regime,
            next_k: 1,
            tried: 0,
            switches_here: 0,
            pile_start: 0.0,
            piled: 0,
            stopped: false,
            h_try: 0.0,
            t_stop: horizon,
            landing: false,
        }
    }

    /// The right-hand side of the trial step wanted: the regime and the disturbance frozen.
    #[inline(always)]
    pub(crate) fn rhs(&self, y: &SVector<f64, N>) -> SVector<f64, N> {
        self.sys.derivative_in(y, self.m_d, &self.regime)
    }

    /// The size of the trial step wanted next, from [`Machine::x`]; `None` when the run is
    /// over (the horizon reached, or the observer has seen enough). Counts the step as tried.
    #[inline(always)]
    pub(crate) fn wanted(&mut self) -> Result<Option<f64>, SimError> {
        if self.stopped || self.next_k > self.grid.steps {
            return Ok(None);
        }
        let t = self.t;
        let starts = self.disturbances.iter().map(P::step_start);
        self.t_stop = next_break(starts, t, self.horizon).unwrap_or(self.horizon);
        self.landing = self.h >= self.t_stop - t;
        self.h_try = if self.landing {
            self.t_stop - t
        } else {
            self.h
        };
        self.tried += 1;
        if self.tried > self.max_steps {
            return Err(SimError::TooManySteps {
                time: t,
                steps: self.tried,
            });
        }
        if !self.f.iter().all(|v| v.is_finite()) {
            return Err(SimError::NonFiniteRate {
                time: t,
                state: P::reported_state(&self.x),
            });
        }
        Ok(Some(self.h_try))
    }

    /// Takes the trial step [`Machine::wanted`] asked for (`trial`, computed on
    /// [`Machine::rhs`]): rejects it, or cuts it at the earliest switch and accepts it, handing
    /// the grid samples it covers to `observer`.
    #[inline(always)]
    pub(crate) fn advance<O: Observer<P::Sample>>(
        &mut self,
        trial: &Step<N>,
        observer: &mut O,
    ) -> Result<(), SimError> {
        let (sys, m_d, t, h_try) = (self.sys, self.m_d, self.t, self.h_try);
        let factor = (0.9 * trial.error.powf(-0.2)).clamp(0.2, 5.0);
        if trial.error.is_nan() || trial.error > 1.0 {
            self.h = h_try * if trial.error.is_finite() { factor } else { 0.2 };
            if self.h < MIN_STEP_REL * t.abs().max(1.0) {
                return Err(SimError::StepSizeTooSmall {
                    time: t,
                    step: self.h,
                });
            }
            return Ok(());
        }
        if !trial.x.iter().all(|v| v.is_finite()) {
            return Err(SimError::NonFinite {
                time: t + h_try,
                state: P::reported_state(&trial.x),
            });
        }
        let crossing = self.earliest_switch(trial);
        if let Some((s, j)) = crossing
            && s <= 0.0
        {
            self.regime = sys.after_switch(&self.x, m_d, &self.regime, j);
            self.f = sys.derivative_in(&self.x, m_d, &self.regime);
            self.switches_here += 1;
            self.pile_up(observer);
            return Ok(());
        }
        let landed = if self.landing { self.t_stop } else { t + h_try };
        let cut;
        let (accepted, t_end, switch) = match crossing {
            Some((s, j)) if s < 1.0 => {
                let h_cut = s * h_try;
                let rhs = |y: &SVector<f64, N>| self.rhs(y);
                cut = step(rhs, &self.x, &self.f, h_cut, self.tol.rtol, self.tol.atol);
                (&cut, t + h_cut, Some(j))
            }
            Some((_, j)) => (trial, landed, Some(j)),
            None => (trial, landed, None),
        };
        if !self.sample_grid(accepted, t_end, observer) {
            self.stopped = true;
            return Ok(());
        }
        self.x = accepted.x;
        self.f = accepted.f;
        self.t = t_end;
        if sys.departed(&self.x) {
            self.end_early(EarlyEnd::Departed { time: t_end }, observer);
            return Ok(());
        }
        if switch.is_none() {
            self.h = if self.landing {
                self.h.max(h_try * factor)
            } else {
                h_try * factor
            }
            .min(MAX_STEP);
        }
        let before = (self.regime, self.m_d);
        // Switches are counted per instant: time moved on, so the count starts again.
        if t_end > t {
            self.switches_here = 0;
        }
        if let Some(j) = switch {
            self.regime = sys.after_switch(&self.x, m_d, &self.regime, j);
            self.switches_here += 1;
            if self.pile_up(observer) {
                return Ok(());
            }
        }
        if self.t >= self.t_stop && self.t_stop < self.horizon {
            self.m_d = P::load_at(self.disturbances, self.t);
            observer.observe_break(&sys.sample(self.t, &self.x, self.m_d));
            self.regime = settle_regime(sys, &self.x, self.m_d, self.regime);
        }
        if (self.regime, self.m_d) != before {
            self.f = sys.derivative_in(&self.x, self.m_d, &self.regime);
        }
        Ok(())
    }

    /// Counts a switch at the current time; ends the run ([`EarlyEnd::SwitchChatter`]) and
    /// says so when it makes more than [`PILED_SWITCHES`] within [`PILE_SPAN`].
    fn pile_up<O: Observer<P::Sample>>(&mut self, observer: &mut O) -> bool {
        if self.t - self.pile_start > PILE_SPAN * self.t.abs().max(1.0) {
            self.pile_start = self.t;
            self.piled = 0;
        }
        self.piled += 1;
        if self.piled <= PILED_SWITCHES {
            return false;
        }
        let end = EarlyEnd::SwitchChatter {
            time: self.pile_start,
            switches: self.piled,
        };
        self.end_early(end, observer);
        true
    }

    /// Ends the run before its horizon, telling `observer` why.
    fn end_early<O: Observer<P::Sample>>(&mut self, end: EarlyEnd, observer: &mut O) {
        self.stopped = true;
        observer.end_early(end);
    }

    /// The earliest switch inside `trial`, if any, as (fraction of the step, switch). A
    /// function already at or below zero when the step starts (just switched, or grazing)
    /// that moves further down switches at once (fraction 0).
    #[inline(always)]
    fn earliest_switch(&self, trial: &Step<N>) -> Option<(f64, usize)> {
        let (sys, regime, m_d) = (self.sys, &self.regime, self.m_d);
        let g0 = sys.switching(&self.x, regime, &self.f);
        let g1 = sys.switching(&trial.x, regime, &trial.f);
        let (g0, g1) = (g0.as_ref(), g1.as_ref());
        let immediate = self.switches_here < MAX_SWITCHES_AT_ONCE;
        (0..g0.len())
            .filter_map(|j| {
                let g = |s: f64| switching_at(sys, regime, trial, m_d, j, s);
                if g0[j] > 0.0 && g1[j] <= 0.0 {
                    return Some((locate(&g, 0.0, g0[j], g1[j]), j));
                }
                if !(g0[j] <= 0.0 && g1[j] <= 0.0) {
                    return None;
                }
                // At the boundary when the step starts: if the function comes up inside the
                // step (it passed through this regime within the step) the crossing back down
                // is the switch; if it only goes down, switch at once.
                match PROBES.iter().map(|&s| (s, g(s))).find(|p| p.1 > 0.0) {
                    Some((s, gs)) => Some((locate(&g, s, gs, g1[j]), j)),
                    None if immediate && g1[j] < g0[j] => Some((0.0, j)),
                    None => None,
                }
            })
            .min_by(|a, b| a.0.total_cmp(&b.0))
    }

    /// Hands `observer` the grid samples the accepted step (from t to `t_end`) covers, from
    /// its dense output; `false` when the observer wants no more.
    #[inline(always)]
    fn sample_grid<O: Observer<P::Sample>>(
        &mut self,
        accepted: &Step<N>,
        t_end: f64,
        observer: &mut O,
    ) -> bool {
        let (dt, grid_steps) = (self.grid.dt, self.grid.steps);
        let span = t_end - self.t;
        while self.next_k <= grid_steps {
            let tk = self.next_k as f64 * dt;
            let at_end = self.next_k == grid_steps && t_end >= self.horizon;
            if tk > t_end && !at_end {
                break;
            }
            let xk = if at_end || span <= 0.0 {
                accepted.x
            } else {
                accepted.at(((tk - self.t) / span).clamp(0.0, 1.0))
            };
            let m_d = P::load_at(self.disturbances, tk);
            observer.observe(self.next_k, &self.sys.sample(tk, &xk, m_d));
            self.next_k += 1;
            if !observer.keep_going() {
                return false;
            }
        }
        true
    }
}

/// After a disturbance jump (which moves q̇, and so the slide's switching functions): take
/// every switch that is now due, so that the regime is one whose switching functions are all
/// non-negative.
fn settle_regime<const N: usize, P: Switched<N>>(
    sys: &P,
    x: &SVector<f64, N>,
    m_d: P::Load,
    mut regime: P::Regime,
) -> P::Regime {
    for _ in 0..MAX_SWITCHES_AT_ONCE {
        let f = sys.derivative_in(x, m_d, &regime);
        let g = sys.switching(x, &regime, &f);
        let g = g.as_ref();
        let Some(j) = (0..g.len()).find(|&j| g[j] < 0.0) else {
            break;
        };
        regime = sys.after_switch(x, m_d, &regime, j);
    }
    regime
}

/// Fractions of a step at which a switching function that starts the step at zero is probed.
const PROBES: [f64; 5] = [1e-6, 1e-3, 0.03, 0.25, 0.6];

/// Switching function `j` of `regime` at fraction `s` of `trial` (on the dense output).
fn switching_at<const N: usize, P: Switched<N>>(
    sys: &P,
    regime: &P::Regime,
    trial: &Step<N>,
    m_d: P::Load,
    j: usize,
    s: f64,
) -> f64 {
    let xs = trial.at(s);
    let f = sys.derivative_in(&xs, m_d, regime);
    sys.switching(&xs, regime, &f).as_ref()[j]
}

/// The fraction in (a, 1] of the step at which `g` crosses zero, given g(a) = `g_a` > 0 ≥
/// g(1) = `g_b`.
fn locate(g: &impl Fn(f64) -> f64, a: f64, g_a: f64, g_b: f64) -> f64 {
    crate::roots::illinois(g, a, 1.0, g_a, g_b, EVENT_TOL, EVENT_ITERATIONS)
}
