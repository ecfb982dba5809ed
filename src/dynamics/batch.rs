//! Many independent runs advanced together: the batched path of [`simulate_metrics`], for maps
//! of thousands of runs. [`LANES`] runs at a time each drive their own adaptive machine
//! ([`super::adaptive`]); their trial steps are computed together by the one Dormand–Prince
//! step over lanes ([`crate::dopri::step_lanes`], structure-of-arrays: every state component
//! holds the [`LANES`] runs side by side), the right-hand side evaluated per lane by the run's
//! own [`ClosedLoop::derivative_in`]. Accepting or rejecting a step, locating switches, the
//! grid samples and the metrics stay per run, in the same code as the single path, so every
//! result carries the bits [`simulate_metrics`] gives. When a lane's run ends, the next setup
//! takes the lane.

use super::adaptive::{Machine, Tolerance, step_budget};
use super::closed_loop::ClosedLoop;
use super::error::SimError;
use super::integrate::{prepare, simulate_metrics};
use super::metrics::{Metrics, MetricsAccumulator, MetricsSpec};
use super::setup::{Grid, Integrator, SimSetup};
use super::state::StateVector;
use crate::dopri::step_lanes;
use crate::lanes::{Lanes, Wide};

/// Lanes advanced together.
pub const LANES: usize = 4;

/// One state component of the [`LANES`] runs.
type Lane = Wide<LANES>;

/// Runs `setups` in lanes of [`LANES`] (a queue: when a lane's run ends the next setup takes
/// the lane), returning per setup exactly what `simulate_metrics(setup, spec)` returns (same
/// bits). Fixed-step setups ([`Integrator::Rk4`]) and setups that fail before their first
/// step run on the single path. Single-threaded.
pub fn simulate_metrics_batch(
    setups: &[SimSetup],
    spec: &MetricsSpec,
) -> Vec<Result<Metrics, SimError>> {
    let mut out: Vec<Option<Result<Metrics, SimError>>> = vec![None; setups.len()];
    let mut ready = Vec::with_capacity(setups.len());
    for (index, setup) in setups.iter().enumerate() {
        let Integrator::DormandPrince { rtol, atol } = setup.integrator else {
            out[index] = Some(simulate_metrics(setup, spec));
            continue;
        };
        match prepare(setup) {
            Ok((grid, sys, x)) => ready.push(Ready {
                index,
                grid,
                sys,
                x,
                tol: Tolerance { rtol, atol },
            }),
            Err(e) => out[index] = Some(Err(e)),
        }
    }
    let mut queue = ready.iter();
    let mut lanes: [Option<Run>; LANES] = std::array::from_fn(|_| None);
    loop {
        // Every lane's next trial step, setups taken from the queue as runs end.
        let mut h = [0.0; LANES];
        for (slot, h) in lanes.iter_mut().zip(&mut h) {
            *h = loop {
                if slot.is_none() {
                    *slot = queue.next().map(|r| Run::start(r, &setups[r.index], spec));
                }
                let Some(run) = slot else { break 0.0 };
                match run.machine.wanted() {
                    Ok(Some(wanted)) => break wanted,
                    Ok(None) => out[run.index] = Some(Ok(run.acc.finish())),
                    Err(e) => out[run.index] = Some(Err(e)),
                }
                *slot = None;
            };
        }
        if lanes.iter().all(Option::is_none) {
            break;
        }
        // The trial steps of all lanes at once (an empty lane steps zeros by 0).
        let zero = [Lane::splat(0.0); DIM];
        let (mut x0, mut f0) = (zero, zero);
        let (mut rtol, mut atol) = (Lane::splat(0.0), Lane::splat(1.0));
        for (l, run) in lanes.iter().enumerate() {
            if let Some(run) = run {
                let m = &run.machine;
                put(&mut x0, l, &m.x);
                put(&mut f0, l, &m.f);
                (rtol.0[l], atol.0[l]) = (m.tol.rtol, m.tol.atol);
            }
        }
        let rhs = |y: &[Lane; DIM], k: &mut [Lane; DIM]| {
            for (l, run) in lanes.iter().enumerate() {
                if let Some(run) = run {
                    put(k, l, &run.machine.rhs(&pick(y, l)));
                }
            }
        };
        let trial = step_lanes(rhs, &x0, &f0, Wide(h), rtol, atol);
        for (l, slot) in lanes.iter_mut().enumerate() {
            if let Some(run) = slot
                && let Err(e) = run.machine.advance(&trial.lane(l), &mut run.acc)
            {
                out[run.index] = Some(Err(e));
                *slot = None;
            }
        }
    }
    out.into_iter()
        .map(|r| r.expect("every setup ran"))
        .collect()
}

/// State dimension.
const DIM: usize = 6;

/// Lane `l` of `v`.
#[inline(always)]
fn pick(v: &[Lane; DIM], l: usize) -> StateVector {
    StateVector::from_fn(|i, _| v[i].0[l])
}

/// Puts `x` into lane `l` of `v`.
#[inline(always)]
fn put(v: &mut [Lane; DIM], l: usize, x: &StateVector) {
    for (vi, xi) in v.iter_mut().zip(x.iter()) {
        vi.0[l] = *xi;
    }
}

/// A setup ready to run: its index, grid, closed loop, initial state and tolerances.
struct Ready {
    index: usize,
    grid: Grid,
    sys: ClosedLoop,
    x: StateVector,
    tol: Tolerance,
}

/// The run in one lane: its machine and its metrics.
struct Run<'a> {
    index: usize,
    machine: Machine<'a, 6, ClosedLoop>,
    acc: MetricsAccumulator,
}

impl<'a> Run<'a> {
    /// The run of `setup`, prepared as `ready`, at t = 0.
    fn start(ready: &'a Ready, setup: &'a SimSetup, spec: &MetricsSpec) -> Self {
        let mut acc = MetricsAccumulator::new(setup, spec);
        let machine = Machine::start(
            &ready.sys,
            ready.x,
            &setup.disturbances,
            ready.grid,
            ready.tol,
            step_budget(ready.grid.steps),
            &mut acc,
        );
        Self {
            index: ready.index,
            machine,
            acc,
        }
    }
}
