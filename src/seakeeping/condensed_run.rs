//! A cable run on the condensed cable (MODEL.md §10.1): section 5's nonlinear free-mode
//! towfish (foil with stall, saturation, actuator lag and rate limit, PID with anti-windup) on
//! the reduced linear cable of [`CondensedCable`], integrated with the adaptive driver
//! ([`crate::dynamics::adaptive`]): every switch of the towfish's loop is located as an event,
//! as in a constant-tow run. The same metrics and status as the lumped run
//! ([`super::run_cable`]), on the same grid.
//!
//! State: the towfish's u, w, q, θ, e_I, δ, its CO (ξ, z), the time t (ṫ = 1, so the ship's
//! heave enters the frozen-regime right-hand side) and the r reduced cable states. The vector
//! has a fixed length N ≥ 9 + r chosen from a few sizes ([`STATE_SIZES`]); unused states stay 0.

use nalgebra::SVector;

use super::condensed::{CondensedCable, INPUTS};
use super::coupled::{SeaSample, ix, towing_point};
use super::run::{
    CableObserver, CableRunError, CableRunResult, CableRunSetup, Tally, checked_grid, start,
};
use crate::dynamics::{ClosedLoop, Observer, SimError, State, StateVector, disturbance_at};
use crate::dynamics::{Regime, SWITCHES};
use crate::dynamics::{Switched, Tolerance, adaptive_run as run, step_budget};
use crate::model::DisturbanceStep;

/// The time's place in the state.
const T: usize = 8;
/// The first reduced cable state.
const Z0: usize = 9;
/// State lengths the run is compiled for (9 + r at most).
pub const STATE_SIZES: [usize; 4] = [25, 41, 73, 137];
/// The most reduced states a condensed run takes.
const MAX_ORDER: usize = STATE_SIZES[3] - Z0;
/// The condensed run's tolerances: relative 10⁻⁶ and absolute 10⁻⁹ (rad, m, N of the reduced
/// states); 10⁻⁷ changes kim2020's ss4 pitch RMS by under 10⁻⁴ relative.
pub const TOLERANCE: Tolerance = Tolerance {
    rtol: 1e-6,
    atol: 1e-9,
};

/// The towfish on the condensed cable behind a heaving ship.
struct Loop<'a, H> {
    sys: &'a ClosedLoop,
    cable: &'a CondensedCable,
    heave: &'a H,
    speed: f64,
}

fn six<const N: usize>(x: &SVector<f64, N>) -> StateVector {
    StateVector::from_column_slice(&x.as_slice()[..6])
}

impl<H: Fn(f64) -> (f64, f64, f64)> Loop<'_, H> {
    /// The reduced cable's rates into `dz` (length r) and its outputs at `x`.
    #[inline(always)]
    fn cable<const N: usize>(&self, x: &SVector<f64, N>, dz: &mut [f64]) -> [f64; 4] {
        let y = x.as_slice();
        let (tp, vtp) = towing_point(self.sys.design(), y);
        let (tp0, vtp0) = self.cable.towing_point;
        let (zeta, zeta_dot, zeta_ddot) = (self.heave)(y[T]);
        let u: [f64; INPUTS] = [
            tp[0] - tp0[0],
            tp[1] - tp0[1],
            vtp[0] - vtp0[0],
            vtp[1] - vtp0[1],
            zeta,
            zeta_dot,
        ];
        let r = self.cable.order;
        let mut f = self.cable.rates(&y[Z0..Z0 + r], &u, dz);
        for (fo, a) in f.iter_mut().zip(&self.cable.acceleration) {
            *fo += a[2] * zeta_ddot;
        }
        f
    }

    /// The tow force (forward, up) on the towfish at `x`, N.
    fn tow<const N: usize>(&self, x: &SVector<f64, N>) -> (f64, f64) {
        let mut dz = [0.0; MAX_ORDER];
        let f = self.cable(x, &mut dz[..self.cable.order]);
        (f[0], -f[1])
    }
}

impl<const N: usize, H: Fn(f64) -> (f64, f64, f64)> Switched<N> for Loop<'_, H> {
    type Regime = Regime;
    type Load = f64;
    type Step = DisturbanceStep;
    type Sample = SeaSample;
    type Switches = [f64; SWITCHES];

    fn load_at(steps: &[DisturbanceStep], t: f64) -> f64 {
        disturbance_at(steps, t)
    }
    fn step_start(step: &DisturbanceStep) -> f64 {
        step.start
    }
    fn regime_at(&self, x: &SVector<f64, N>) -> Regime {
        self.sys.regime_at(&six(x))
    }
    #[inline(always)]
    fn derivative_in(&self, x: &SVector<f64, N>, m_d: f64, regime: &Regime) -> SVector<f64, N> {
        let mut out = SVector::<f64, N>::zeros();
        let r = self.cable.order;
        let f = self.cable(x, &mut out.as_mut_slice()[Z0..Z0 + r]);
        let d = self
            .sys
            .derivative_towed(&six(x), m_d, regime, (f[0], -f[1]));
        out.as_mut_slice()[..6].copy_from_slice(d.as_slice());
        let v = super::coupled::earth_velocity(x[ix::U], x[ix::W], x[ix::THETA]);
        out[ix::XI] = v[0] - self.speed;
        out[ix::Z] = v[1];
        out[T] = 1.0;
        out
    }
    fn switching(
        &self,
        x: &SVector<f64, N>,
        regime: &Regime,
        f: &SVector<f64, N>,
    ) -> [f64; SWITCHES] {
        self.sys.switching(&six(x), regime, f[ix::Q])
    }
    fn after_switch(&self, x: &SVector<f64, N>, m_d: f64, regime: &Regime, which: usize) -> Regime {
        self.sys
            .after_switch_towed(&six(x), m_d, regime, which, self.tow(x))
    }
    fn sample(&self, t: f64, x: &SVector<f64, N>, m_d: f64) -> SeaSample {
        let mut dz = [0.0; MAX_ORDER];
        let f = self.cable(x, &mut dz[..self.cable.order]);
        let d0 = self.cable.segment0;
        // The linear cable cannot go slack: a towing-point force that no longer pulls along
        // segment 0 is where the lumped line would (flagged as one slack segment).
        let slack = f[0] * d0[0] + f[1] * d0[1] <= 0.0;
        SeaSample {
            towfish: self.sys.sample(t, &six(x), m_d),
            layback: -x[ix::XI],
            depth: x[ix::Z],
            towfish_tension: f[0].hypot(f[1]),
            ship_tension: f[2].hypot(f[3]),
            slack_segments: usize::from(slack),
            towfish_segment_slack: slack,
            heave: (self.heave)(t).0,
        }
    }
    /// Never: a pitch-plane towfish on the cable cannot turn back (MODEL.md §10).
    fn departed(&self, _: &SVector<f64, N>) -> bool {
        false
    }
    fn reported_state(x: &SVector<f64, N>) -> State {
        State::from_vector(&six(x))
    }
}

/// Hands the driver's samples to the tally and the caller's observer.
struct Watch<'a, O> {
    tally: Tally,
    observer: &'a mut O,
    go: bool,
}

impl<O: CableObserver> Observer<SeaSample> for Watch<'_, O> {
    fn observe(&mut self, k: usize, s: &SeaSample) {
        self.observer.observe(k, s, &[]);
        self.go = self.tally.take(s);
    }
    fn keep_going(&self) -> bool {
        self.go
    }
    fn end_early(&mut self, _: crate::dynamics::EarlyEnd) {
        let t = self.tally.last_time();
        self.tally.chattered(t);
    }
}

/// Runs `setup` on the condensed cable `cable` (built for `setup`'s steady tow, any
/// controller) with the ship's tow-point heave `ship(t) = (ζ, ζ̇, ζ̈)` (up), handing every grid
/// sample to `observer` (no node positions: the condensed cable has none).
pub fn run_condensed<O: CableObserver>(
    setup: &CableRunSetup,
    cable: &CondensedCable,
    ship: &impl Fn(f64) -> (f64, f64, f64),
    tol: Tolerance,
    observer: &mut O,
) -> Result<CableRunResult, CableRunError> {
    let grid = checked_grid(setup)?;
    let (coupled, y, steady) = start(setup)?;
    if steady != cable.steady {
        return Err(CableRunError::Invalid(
            "the condensed cable was built for another steady tow (another design, condition, \
             cable or speed)"
                .into(),
        ));
    }
    // The discarded modes' inertia at the towing point rides with the towfish (at θ_d; the
    // rows of the ship's force leave it out).
    let sys = coupled
        .sys
        .with_added_mass(&cable.added_mass(coupled.sys.design(), setup.sim.pitch_target))
        .ok_or_else(|| {
            CableRunError::Invalid("the towfish's mass with the cable's is singular".into())
        })?;
    let lp = Loop {
        sys: &sys,
        cable,
        heave: ship,
        speed: coupled.speed,
    };
    let mut watch = Watch {
        tally: Tally::new(setup, grid.dt),
        observer,
        go: true,
    };
    let need = Z0 + cable.order;
    let budget = step_budget(grid.steps);
    let disturbances = &coupled.disturbances;
    macro_rules! go {
        ($n:literal) => {{
            let mut x = SVector::<f64, $n>::zeros();
            x.as_mut_slice()[..Z0 - 1].copy_from_slice(&y[..Z0 - 1]);
            run(&lp, x, disturbances, grid, tol, budget, &mut watch)
        }};
    }
    let ran = match need {
        n if n <= STATE_SIZES[0] => go!(25),
        n if n <= STATE_SIZES[1] => go!(41),
        n if n <= STATE_SIZES[2] => go!(73),
        n if n <= STATE_SIZES[3] => go!(137),
        _ => {
            return Err(CableRunError::Invalid(format!(
                "the condensed cable keeps {} states, more than the {} a condensed run takes \
                 (use the lumped cable)",
                cable.order, MAX_ORDER
            )));
        }
    };
    match ran {
        Ok(_) => {}
        Err(SimError::NonFinite { time, .. } | SimError::NonFiniteRate { time, .. }) => {
            return Err(CableRunError::NonFinite { time });
        }
        Err(e) => return Err(e.into()),
    }
    let (status, metrics) = watch.tally.finish();
    Ok(CableRunResult {
        status,
        metrics,
        steady,
        substeps: 0,
        substep: 0.0,
    })
}
