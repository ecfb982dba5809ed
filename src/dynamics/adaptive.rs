//! The default integrator: adaptive Dormand–Prince 5(4) ([`crate::dopri`]) with every switch of
//! the closed loop located as an event ([`super::regime`]). Within a step the switching regime
//! and the disturbance are frozen, so the right-hand side is smooth and the error control sees
//! its true order; where a switching function crosses zero the step is cut at the crossing
//! (found on the dense output, then stepped to exactly), the regime changes and integration
//! goes on. Disturbance starts are landed on exactly. Samples on the dt grid come from the
//! dense output, so the grid does not limit the step.

use super::closed_loop::ClosedLoop;
use super::disturbance::{disturbance_at, next_break};
use crate::dopri::step;
type Step = crate::dopri::Step<6>;
use super::error::SimError;
use super::regime::{Regime, SWITCHES};
use super::setup::Grid;
use super::state::{State, StateVector, idx};
use super::trajectory::Observer;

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
pub fn run<O: Observer>(
    sys: &ClosedLoop,
    mut x: StateVector,
    disturbances: &[crate::model::DisturbanceStep],
    grid: Grid,
    tol: Tolerance,
    max_steps: usize,
    observer: &mut O,
) -> Result<usize, SimError> {
    let (dt, grid_steps) = (grid.dt, grid.steps);
    let horizon = grid_steps as f64 * dt;
    let mut t = 0.0;
    let mut m_d = disturbance_at(disturbances, 0.0);
    let mut regime = sys.regime_at(&x);
    let mut f = sys.derivative_in(&x, m_d, &regime);
    let mut h = FIRST_STEP.min(horizon);
    let mut next_k = 1usize;
    let mut tried = 0usize;
    let mut switches_here = 0usize;
    observer.observe(0, &sys.sample(0.0, &x, m_d));
    while next_k <= grid_steps {
        let t_stop = next_break(disturbances, t, horizon).unwrap_or(horizon);
        let landing = h >= t_stop - t;
        let h_try = if landing { t_stop - t } else { h };
        tried += 1;
        if tried > max_steps {
            return Err(SimError::TooManySteps {
                time: t,
                steps: tried,
            });
        }
        if !f.iter().all(|v| v.is_finite()) {
            return Err(SimError::NonFiniteRate {
                time: t,
                state: State::from_vector(&x),
            });
        }
        let rhs = |y: &StateVector| sys.derivative_in(y, m_d, &regime);
        let trial = step(rhs, &x, &f, h_try, tol.rtol, tol.atol);
        let factor = (0.9 * trial.error.powf(-0.2)).clamp(0.2, 5.0);
        if trial.error.is_nan() || trial.error > 1.0 {
            h = h_try * if trial.error.is_finite() { factor } else { 0.2 };
            if h < MIN_STEP_REL * t.abs().max(1.0) {
                return Err(SimError::StepSizeTooSmall { time: t, step: h });
            }
            continue;
        }
        if !trial.x.iter().all(|v| v.is_finite()) {
            return Err(SimError::NonFinite {
                time: t + h_try,
                state: State::from_vector(&trial.x),
            });
        }
        // The earliest switch inside the step, if any: cut the step there. A function already
        // at or below zero when the step starts (just switched, or grazing) that moves further
        // down switches at once.
        let g0 = sys.switching(&x, &regime, f[idx::Q]);
        let g1 = sys.switching(&trial.x, &regime, trial.f[idx::Q]);
        let immediate = switches_here < MAX_SWITCHES_AT_ONCE;
        let crossing = (0..SWITCHES)
            .filter_map(|j| {
                let g = |s: f64| switching_at(sys, &regime, &trial, m_d, j, s);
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
            .min_by(|a, b| a.0.total_cmp(&b.0));
        if let Some((s, j)) = crossing
            && s <= 0.0
        {
            regime = sys.after_switch(&x, m_d, &regime, j);
            f = sys.derivative_in(&x, m_d, &regime);
            switches_here += 1;
            continue;
        }
        let (accepted, t_end, switch) = match crossing {
            Some((s, j)) if s < 1.0 => {
                let h_cut = s * h_try;
                let cut = step(rhs, &x, &f, h_cut, tol.rtol, tol.atol);
                (cut, t + h_cut, Some(j))
            }
            Some((_, j)) => (trial, if landing { t_stop } else { t + h_try }, Some(j)),
            None => (trial, if landing { t_stop } else { t + h_try }, None),
        };
        // Grid samples covered by the step, from its dense output.
        let span = t_end - t;
        while next_k <= grid_steps {
            let tk = next_k as f64 * dt;
            let at_end = next_k == grid_steps && t_end >= horizon;
            if tk > t_end && !at_end {
                break;
            }
            let xk = if at_end || span <= 0.0 {
                accepted.x
            } else {
                accepted.at(((tk - t) / span).clamp(0.0, 1.0))
            };
            observer.observe(
                next_k,
                &sys.sample(tk, &xk, disturbance_at(disturbances, tk)),
            );
            next_k += 1;
            if !observer.keep_going() {
                return Ok(tried);
            }
        }
        let t_start = t;
        x = accepted.x;
        f = accepted.f;
        t = t_end;
        if switch.is_none() {
            h = if landing {
                h.max(h_try * factor)
            } else {
                h_try * factor
            }
            .min(MAX_STEP);
        }
        let before = (regime, m_d);
        // Switches are counted per instant: time moved on, so the count starts again.
        if t_end > t_start {
            switches_here = 0;
        }
        if let Some(j) = switch {
            regime = sys.after_switch(&x, m_d, &regime, j);
            switches_here += 1;
        }
        if t >= t_stop && t_stop < horizon {
            m_d = disturbance_at(disturbances, t);
            observer.observe_break(&sys.sample(t, &x, m_d));
            regime = settle_regime(sys, &x, m_d, regime);
        }
        if (regime, m_d) != before {
            f = sys.derivative_in(&x, m_d, &regime);
        }
    }
    Ok(tried)
}

/// After a disturbance jump (which moves q̇, and so the slide's switching functions): take
/// every switch that is now due, so that the regime is one whose switching functions are all
/// non-negative.
fn settle_regime(sys: &ClosedLoop, x: &StateVector, m_d: f64, mut regime: Regime) -> Regime {
    for _ in 0..MAX_SWITCHES_AT_ONCE {
        let q_dot = sys.derivative_in(x, m_d, &regime)[idx::Q];
        let g = sys.switching(x, &regime, q_dot);
        let Some(j) = (0..SWITCHES).find(|&j| g[j] < 0.0) else {
            break;
        };
        regime = sys.after_switch(x, m_d, &regime, j);
    }
    regime
}

/// Fractions of a step at which a switching function that starts the step at zero is probed.
const PROBES: [f64; 5] = [1e-6, 1e-3, 0.03, 0.25, 0.6];

/// Switching function `j` of `regime` at fraction `s` of `trial` (on the dense output).
fn switching_at(
    sys: &ClosedLoop,
    regime: &Regime,
    trial: &Step,
    m_d: f64,
    j: usize,
    s: f64,
) -> f64 {
    let xs = trial.at(s);
    let q_dot = sys.derivative_in(&xs, m_d, regime)[idx::Q];
    sys.switching(&xs, regime, q_dot)[j]
}

/// The fraction in (a, 1] of the step at which `g` crosses zero, given g(a) = `g_a` > 0 ≥
/// g(1) = `g_b`.
fn locate(g: &impl Fn(f64) -> f64, a: f64, g_a: f64, g_b: f64) -> f64 {
    crate::roots::illinois(g, a, 1.0, g_a, g_b, EVENT_TOL, EVENT_ITERATIONS)
}
