//! The search: argmin's ParticleSwarm over the gain box (seeded, candidates evaluated in
//! parallel with rayon), then NelderMead from the swarm's best. Within a candidate the
//! incumbent's worst scenario runs first, alone, so that most candidates stop after one short
//! run; a candidate that survives it has its constraints and remaining scenarios evaluated in
//! parallel too (rayon nests the two levels on one pool). Parallelism over candidates alone
//! left one core idle: in most swarm iterations a single surviving candidate carries nearly
//! all the work.
//!
//! Determinism: the bar a candidate is measured against and the scenario it runs first are
//! the incumbent's, fixed for a whole swarm iteration (a `bulk_cost` call) and updated only
//! after it, so every cost is the same whatever the thread count.

use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::{Arc, Mutex};

use argmin::core::{CostFunction, Error, Executor, State, SyncAlias};
use argmin::solver::neldermead::NelderMead;
use argmin::solver::particleswarm::ParticleSwarm;
use rand::SeedableRng;
use rand::rngs::StdRng;
use rayon::prelude::*;

use super::TuneError;
use super::cost::{CostModel, Evaluation, Gains};
use crate::model::TuningSpec;

/// The best gains seen so far, their cost and their worst scenario.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Incumbent {
    gains: Gains,
    cost: f64,
    worst: usize,
}

/// Progress of the search, for observers (progress bars, convergence plots).
pub trait Progress: Send + Sync {
    /// After each swarm iteration or polish evaluation: phase, the steps done so far out of
    /// [`progress_steps`] (the swarm's start and each of its iterations, then each completed
    /// polish iteration; never more than [`progress_steps`], fewer when the polish converges
    /// early), best cost so far.
    fn step(&self, phase: &'static str, step: u64, best: f64);
}

/// The number of progress steps of a full search: the swarm's first evaluation and its
/// `iterations`, then the `polish_iterations` of Nelder–Mead (each of which evaluates one to
/// five candidates, so candidates are not the unit).
pub fn progress_steps(spec: &TuningSpec) -> u64 {
    spec.iterations + 1 + spec.polish_iterations
}

/// Counts the Nelder–Mead iterations argmin completes, for the progress steps.
struct IterationCounter(Arc<AtomicU64>);

impl<I> argmin::core::observers::Observe<I> for IterationCounter {
    fn observe_iter(&mut self, _: &I, _: &argmin::core::KV) -> Result<(), Error> {
        self.0.fetch_add(1, Ordering::Relaxed);
        Ok(())
    }
}

/// No progress reporting.
pub struct Silent;

impl Progress for Silent {
    fn step(&self, _: &'static str, _: u64, _: f64) {}
}

/// The tuning problem as argmin sees it.
pub struct TuneCost<'a> {
    model: &'a dyn CostModel,
    spec: &'a TuningSpec,
    incumbent: Mutex<Option<Incumbent>>,
    simulations: AtomicU64,
    evaluations: AtomicU64,
    calls: AtomicU64,
    /// (evaluations so far, best cost) after each swarm iteration and polish step.
    pub history: Mutex<Vec<(u64, f64)>>,
    phase: Mutex<&'static str>,
    /// Polish iterations completed (counted by an argmin observer).
    polish_done: Arc<AtomicU64>,
    progress: &'a dyn Progress,
}

impl<'a> TuneCost<'a> {
    pub fn new(model: &'a dyn CostModel, spec: &'a TuningSpec, progress: &'a dyn Progress) -> Self {
        Self {
            model,
            spec,
            incumbent: Mutex::new(None),
            simulations: AtomicU64::new(0),
            evaluations: AtomicU64::new(0),
            calls: AtomicU64::new(0),
            history: Mutex::new(Vec::new()),
            phase: Mutex::new("swarm"),
            polish_done: Arc::new(AtomicU64::new(0)),
            progress,
        }
    }

    fn bar(&self) -> (f64, usize) {
        self.incumbent
            .lock()
            .expect("lock")
            .map_or((f64::INFINITY, 0), |i| (i.cost, i.worst))
    }

    /// Fold evaluated candidates into the incumbent (first strictly better wins: order-stable).
    fn absorb(&self, evaluated: &[(Gains, Evaluation)]) {
        let mut inc = self.incumbent.lock().expect("lock");
        for (g, e) in evaluated {
            self.simulations
                .fetch_add(u64::from(e.simulations), Ordering::Relaxed);
            if inc.is_none_or(|i| e.cost < i.cost) {
                *inc = Some(Incumbent {
                    gains: *g,
                    cost: e.cost,
                    worst: e.worst,
                });
            }
        }
        self.evaluations
            .fetch_add(evaluated.len() as u64, Ordering::Relaxed);
        let best = inc.map_or(f64::INFINITY, |i| i.cost);
        let n = self.evaluations.load(Ordering::Relaxed);
        self.history.lock().expect("lock").push((n, best));
        let call = self.calls.fetch_add(1, Ordering::Relaxed);
        let phase = *self.phase.lock().expect("lock");
        let swarm_steps = self.spec.iterations + 1;
        let step = if phase == "polish" {
            // The polish iteration in progress (its simplex's first evaluations count as the first).
            let done = self.polish_done.load(Ordering::Relaxed);
            swarm_steps + (done + 1).min(self.spec.polish_iterations)
        } else {
            (call + 1).min(swarm_steps)
        };
        self.progress.step(phase, step, best);
    }

    fn gains_of(p: &[f64]) -> Gains {
        [p[0], p[1], p[2]]
    }

    pub fn simulations(&self) -> u64 {
        self.simulations.load(Ordering::Relaxed)
    }

    pub fn evaluations(&self) -> u64 {
        self.evaluations.load(Ordering::Relaxed)
    }
}

/// argmin takes its problem by value: this lends it the shared [`TuneCost`].
struct Lent<'a, 'b>(&'b TuneCost<'a>);

impl CostFunction for Lent<'_, '_> {
    type Param = Vec<f64>;
    type Output = f64;

    fn cost(&self, p: &Vec<f64>) -> Result<f64, Error> {
        self.0.cost_one(p)
    }

    fn bulk_cost<P>(&self, params: &[P]) -> Result<Vec<f64>, Error>
    where
        P: std::borrow::Borrow<Vec<f64>> + SyncAlias,
        f64: argmin::core::SendAlias,
        Self: SyncAlias,
    {
        self.0.cost_bulk(params)
    }
}

impl TuneCost<'_> {
    /// One candidate (the polish's serial evaluations): measured against the incumbent.
    fn cost_one(&self, p: &[f64]) -> Result<f64, Error> {
        let (bar, first) = self.bar();
        let g = Self::gains_of(p);
        let e = self.model.evaluate(&g, bar, first);
        let cost = e.cost;
        self.absorb(&[(g, e)]);
        Ok(cost)
    }

    /// A swarm iteration: candidates in parallel, all against the same incumbent.
    fn cost_bulk<P>(&self, params: &[P]) -> Result<Vec<f64>, Error>
    where
        P: std::borrow::Borrow<Vec<f64>> + Sync,
    {
        let (bar, first) = self.bar();
        let evaluated: Vec<(Gains, Evaluation)> = params
            .par_iter()
            .map(|p| {
                let g = Self::gains_of(p.borrow());
                (g, self.model.evaluate(&g, bar, first))
            })
            .collect();
        let costs = evaluated.iter().map(|(_, e)| e.cost).collect();
        self.absorb(&evaluated);
        Ok(costs)
    }
}

/// What the search found.
#[derive(Debug, Clone, PartialEq)]
pub struct SearchOutcome {
    pub gains: Gains,
    pub cost: f64,
    pub simulations: u64,
    pub evaluations: u64,
    pub history: Vec<(u64, f64)>,
}

/// Swarm, then polish, minimising `model`'s cost over the gain box of `spec`. Runs in the
/// current rayon pool.
pub fn search(
    model: &dyn CostModel,
    spec: &TuningSpec,
    progress: &dyn Progress,
) -> Result<SearchOutcome, TuneError> {
    let problem = TuneCost::new(model, spec, progress);
    let lower = vec![spec.kp.lo, spec.kd.lo, spec.ki.lo];
    let upper = vec![spec.kp.hi, spec.kd.hi, spec.ki.hi];
    let argmin_err = |e: Error| TuneError::Search {
        message: e.to_string(),
    };
    let swarm = ParticleSwarm::new((lower, upper), spec.particles)
        .with_rng_generator(StdRng::seed_from_u64(spec.seed));
    let res = Executor::new(Lent(&problem), swarm)
        .configure(|s| s.max_iters(spec.iterations))
        .run()
        .map_err(argmin_err)?;
    let swarm_best = res.state().get_best_param().map(|p| p.position.clone());
    drop(res);
    let start = match (swarm_best, *problem.incumbent.lock().expect("lock")) {
        (_, Some(i)) => i.gains,
        (Some(p), None) => TuneCost::gains_of(&p),
        (None, None) => {
            return Err(TuneError::Search {
                message: "the swarm evaluated nothing".into(),
            });
        }
    };
    if spec.polish_iterations > 0 {
        *problem.phase.lock().expect("lock") = "polish";
        let widths = [spec.kp.width(), spec.kd.width(), spec.ki.width()];
        let mut simplex = vec![start.to_vec()];
        for (k, w) in widths.iter().enumerate() {
            let mut v = start.to_vec();
            // 5 % of the box, stepping inward from whichever bound is nearer.
            let step = 0.05 * w;
            let hi = [spec.kp.hi, spec.kd.hi, spec.ki.hi][k];
            v[k] = if v[k] + step <= hi {
                v[k] + step
            } else {
                v[k] - step
            };
            simplex.push(v);
        }
        let nm = NelderMead::new(simplex)
            .with_sd_tolerance(1e-6)
            .map_err(argmin_err)?;
        Executor::new(Lent(&problem), nm)
            .configure(|s| s.max_iters(spec.polish_iterations))
            .add_observer(
                IterationCounter(Arc::clone(&problem.polish_done)),
                argmin::core::observers::ObserverMode::Always,
            )
            .run()
            .map_err(argmin_err)?;
    }
    let best = problem
        .incumbent
        .lock()
        .expect("lock")
        .expect("evaluated at least once");
    Ok(SearchOutcome {
        gains: best.gains,
        cost: best.cost,
        simulations: problem.simulations(),
        evaluations: problem.evaluations(),
        history: problem.history.lock().expect("lock").clone(),
    })
}
