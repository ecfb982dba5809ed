//! One cable run (MODEL.md section 10): the steady start, the time loop and its outcome.
//!
//! Integration: classical RK4 ([`crate::rk4`]) on the whole coupled state with a fixed
//! sub-step h = dt/k, k the fewest sub-steps per grid interval dt that keep the cable's
//! fastest axial mode (and a fast actuator lag) inside RK4's stability region (|λ|·h ≤
//! [`STABLE_RATE_STEP`]; [`fastest_rate`]). The axial modes are stiff (a 40-segment
//! 300 m cable of EA 2·10⁷ N: |λ| ≈ 1.2·10³ s⁻¹, h ≈ 1.7 ms) but few and cheap; an explicit
//! step under them keeps every node's drag, slack and the towfish's switches explicit.
//! Accuracy: halving h changes the pitch RMS of a 400 s, 1 m regular-heave run (20 segments)
//! by 1e-9 relative (tests/sea_runs.rs), so the step is set by stability, not accuracy.

use super::coupled::{Coupled, Scratch, SeaSample, ix};
use super::steady::{SteadyTow, steady_tow};
pub use crate::cable::point_body::STABLE_RATE_STEP;
use crate::cable::{Cable, CableError, LumpedLine, Vec2};
use crate::dynamics::{ClosedLoop, SimError, SimSetup, TranslationMode};
use crate::rk4::{Rk4, substeps};

/// Continuous slack (some segment slack at every sample) after which a run stops: the cable
/// no longer hangs taut between ship and towfish (a tow point falling faster than the towfish
/// sinks, a towfish overrunning its cable), s.
pub const SLACK_FOR_GOOD_S: f64 = 30.0;

/// A cable run, fully specified. `sim` gives the towfish, controller, actuator,
/// disturbances, dt and horizon (its mode is taken as free, its f_cx, f_cz are ignored: the
/// cable decides the tow force; its speed is the ship's U).
#[derive(Debug, Clone)]
pub struct CableRunSetup {
    pub sim: SimSetup,
    pub cable: Cable,
    pub line: LumpedLine,
    /// Samples before this time are left out of the metrics, s.
    pub warmup: f64,
    /// |λ|·h of the fastest axial mode per RK4 sub-step ([`STABLE_RATE_STEP`] by default;
    /// smaller for an accuracy check).
    pub rate_step: f64,
}

/// Why a cable run could not be made (not an outcome: those are [`CableRunStatus`]).
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum CableRunError {
    #[error(transparent)]
    Sim(#[from] SimError),
    #[error("the quasi-static start: {0}")]
    Cable(#[from] CableError),
    #[error("the cable run became non-finite at t = {time} s")]
    NonFinite { time: f64 },
    #[error("invalid cable run: {0}")]
    Invalid(String),
}

/// How a cable run ended.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum CableRunStatus {
    /// The whole horizon was run.
    Completed,
    /// Some segment went slack at `since` s and the cable had a slack segment at every sample
    /// for [`SLACK_FOR_GOOD_S`]: the run stopped at `stopped` s.
    SlackForGood { since: f64, stopped: f64 },
    /// The run's switches piled up at one instant (the adaptive driver's
    /// [`crate::dynamics::EarlyEnd::SwitchChatter`], a condensed run only): stopped at
    /// `stopped` s, counted as a departure.
    Chattering { stopped: f64 },
}

impl CableRunStatus {
    /// How it ended, without the times.
    pub fn outcome(&self) -> CableRunOutcome {
        match self {
            CableRunStatus::Completed => CableRunOutcome::Ok,
            CableRunStatus::SlackForGood { .. } => CableRunOutcome::Slack,
            CableRunStatus::Chattering { .. } => CableRunOutcome::Chattering,
        }
    }
}

/// [`CableRunStatus`] without its times, as the run records write it.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum CableRunOutcome {
    /// The whole horizon was run.
    Ok,
    /// The cable went slack for good and the run stopped.
    Slack,
    /// The loop's switches piled up at one instant and the run stopped.
    Chattering,
}

impl CableRunOutcome {
    /// The word `--json` writes.
    pub fn as_str(self) -> &'static str {
        match self {
            CableRunOutcome::Ok => "ok",
            CableRunOutcome::Slack => "slack",
            CableRunOutcome::Chattering => "chattering",
        }
    }
}

/// The metrics of a cable run over t ≥ warm-up (MODEL.md section 10), SI. Each grid sample
/// after the warm-up counts for dt. A run that stopped (slack) before its warm-up ended is
/// measured from t = 0, and says so with `warmup` = 0: every field is finite.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SeaMetrics {
    /// Warm-up left out, s.
    pub warmup: f64,
    /// Time analysed, s.
    pub analysed: f64,
    /// RMS of θ − θ_d, rad.
    pub pitch_rms: f64,
    /// max |θ − θ_d|, rad.
    pub pitch_max_deviation: f64,
    /// Mean depth below the ship's mean tow point, m.
    pub depth_mean: f64,
    /// RMS of the depth about its mean, m.
    pub depth_rms: f64,
    /// Force at the towing point, min and max, N.
    pub towfish_tension_min: f64,
    pub towfish_tension_max: f64,
    /// Force at the ship's tow point, min and max, N.
    pub ship_tension_min: f64,
    pub ship_tension_max: f64,
    /// Time with at least one segment slack, s.
    pub slack_time: f64,
    /// RMS of the elevator rate (δ_k − δ_{k−1})/dt between grid samples, rad/s.
    pub elevator_rate_rms: f64,
    /// Time with the elevator command at or beyond ±δ_max, s.
    pub saturated_time: f64,
    /// Time with |δ| past the foil's stall at U (0 for the linear foil), s.
    pub stalled_time: f64,
    /// Time with the elevator moving at its actuator's rate limit (|δ_k − δ_{k−1}|/dt at
    /// [`RATE_LIMITED_SHARE`] of it or more; 0 without a rate limit), s.
    pub rate_limited_time: f64,
}

/// A grid interval whose elevator moved at this share of the rate limit or more counts as
/// rate-limited.
pub const RATE_LIMITED_SHARE: f64 = 0.99;

/// What a run hands its observer.
pub trait CableObserver {
    /// Grid sample `k` and the node positions then (moving earth frame).
    fn observe(&mut self, k: usize, sample: &SeaSample, nodes: &[Vec2]);
}

/// Keeps every `stride`-th sample and every `snapshot_stride`-th node set (0: none).
#[derive(Debug, Clone, Default)]
pub struct CableRecorder {
    pub stride: usize,
    pub snapshot_stride: usize,
    pub samples: Vec<SeaSample>,
    /// (t, node positions).
    pub snapshots: Vec<(f64, Vec<Vec2>)>,
}

impl CableObserver for CableRecorder {
    fn observe(&mut self, k: usize, s: &SeaSample, nodes: &[Vec2]) {
        if k.is_multiple_of(self.stride.max(1)) {
            self.samples.push(*s);
        }
        if self.snapshot_stride > 0 && k.is_multiple_of(self.snapshot_stride) {
            self.snapshots.push((s.towfish.t, nodes.to_vec()));
        }
    }
}

impl CableObserver for () {
    fn observe(&mut self, _: usize, _: &SeaSample, _: &[Vec2]) {}
}

/// The outcome of a run.
#[derive(Debug, Clone, PartialEq)]
pub struct CableRunResult {
    pub status: CableRunStatus,
    pub metrics: SeaMetrics,
    /// The steady tow it started from.
    pub steady: SteadyTow,
    /// RK4 sub-steps per grid interval, and the sub-step, s.
    pub substeps: usize,
    pub substep: f64,
}

/// The coupled system of a setup and its steady start: towfish at θ_d moving at U with its
/// own steady tow force, the nodes on the quasi-static shape for that force (MODEL.md §9),
/// the ship's tow point at the origin.
pub fn start(setup: &CableRunSetup) -> Result<(Coupled, Vec<f64>, SteadyTow), CableRunError> {
    let mut sim = setup.sim.clone();
    sim.mode = TranslationMode::Free;
    carry_half_segment(&mut sim, &setup.line);
    sim.grid()?;
    let sys = ClosedLoop::new(&sim)?;
    let ki = sim.controller.ki;
    if ki == 0.0 || !ki.is_finite() {
        return Err(SimError::TrimWithoutIntegral { ki }.into());
    }
    let m0 = crate::dynamics::disturbance_at(&sim.disturbances, 0.0);
    let steady = steady_tow(&sys, sim.speed, m0)?;
    let coupled = Coupled {
        sys,
        line: setup.line.clone(),
        speed: sim.speed,
        disturbances: sim.disturbances.clone(),
    };
    let nodes = setup
        .line
        .steady_shape(sim.speed, [steady.f_cx, -steady.f_cz], [0.0, 0.0])
        .ok_or_else(|| {
            CableRunError::Invalid(format!(
                "the towfish's steady tow force ({:.1} N forward, {:.1} N up) gives the cable no \
                 steady shape rising from the towfish to the ship (a slack segment or a towfish \
                 pulled down)",
                steady.f_cx, steady.f_cz
            ))
        })?;
    let mut y = vec![0.0; coupled.len()];
    y[ix::U] = steady.u;
    y[ix::W] = steady.w;
    y[ix::THETA] = sim.pitch_target;
    y[ix::E_I] = steady.delta / ki;
    y[ix::DELTA] = steady.delta;
    // The CO from the towing point at node 0.
    let (tp, _) = coupled.towing_point(&y);
    y[ix::XI] = nodes[0][0] - tp[0];
    y[ix::Z] = nodes[0][1] - tp[1];
    for (i, p) in nodes.iter().enumerate().take(setup.line.segments).skip(1) {
        let k = ix::TOWFISH + 4 * (i - 1);
        y[k..k + 4].copy_from_slice(&[p[0], p[1], sim.speed, 0.0]);
    }
    Ok((coupled, y, steady))
}

/// Node 0's half segment (its mass m_c·l/2) moves with the towing point: it is added to the
/// towfish's rigid-body mass, and m_c·l/2·|r_p|² to I_y (r_p the towing point from the CO),
/// MODEL.md §10's lumped masses. Its first moment m_c·l/2·r_p (under 1 kg·m at 40 segments on
/// 300 m of a 1.1 kg/m cable) and its transverse added mass (under 1 kg) are left out; its
/// weight is in the cable's force already, so x_g and the weight stay the towfish's own.
/// Without it the towfish's inertia would be off by O(l): the pitch RMS of a 1 m heave moved
/// by 1 % from 20 to 40 segments.
fn carry_half_segment(sim: &mut SimSetup, line: &LumpedLine) {
    let m = 0.5 * line.node_mass;
    let d = sim.design;
    sim.vehicle.inertia_y += m * (d.r_cx * d.r_cx + d.h_c * d.h_c);
    sim.vehicle.mass += m;
}

/// The fastest rate the explicit step must resolve, 1/s: the cable's top axial mode
/// ([`LumpedLine::fastest_rate`]) or the actuator's lag 1/T_a, whichever is faster.
pub fn fastest_rate(setup: &CableRunSetup) -> f64 {
    let lag = setup
        .sim
        .actuator
        .time_constant
        .filter(|t| *t > 0.0)
        .map_or(0.0, |t| 1.0 / t);
    setup.line.fastest_rate().max(lag)
}

/// Running sums of the metrics.
#[derive(Debug, Clone, Copy)]
struct Sums {
    n: usize,
    pitch2: f64,
    pitch_max: f64,
    /// The first depth (sums are of depth − shift, against cancellation).
    shift: Option<f64>,
    depth: f64,
    depth2: f64,
    tf: (f64, f64),
    ship: (f64, f64),
    slack: usize,
    saturated: usize,
    stalled: usize,
    rate_limited: usize,
    /// Σ δ̇² and how many samples had a predecessor.
    rate2: f64,
    rates: usize,
}

impl Sums {
    fn new() -> Self {
        Self {
            n: 0,
            pitch2: 0.0,
            pitch_max: 0.0,
            shift: None,
            depth: 0.0,
            depth2: 0.0,
            tf: (f64::INFINITY, f64::NEG_INFINITY),
            ship: (f64::INFINITY, f64::NEG_INFINITY),
            slack: 0,
            saturated: 0,
            stalled: 0,
            rate_limited: 0,
            rate2: 0.0,
            rates: 0,
        }
    }

    /// Sample `s`; `rate` is the elevator rate since the previous sample (none at t = 0).
    fn add(
        &mut self,
        s: &SeaSample,
        rate: Option<f64>,
        theta_d: f64,
        delta_max: f64,
        stall: Option<f64>,
        rate_limit: Option<f64>,
    ) {
        if let Some(r) = rate {
            self.rate2 += r * r;
            self.rates += 1;
            self.rate_limited +=
                usize::from(rate_limit.is_some_and(|l| r.abs() >= RATE_LIMITED_SHARE * l));
        }
        let e = s.towfish.theta - theta_d;
        self.n += 1;
        self.pitch2 += e * e;
        self.pitch_max = self.pitch_max.max(e.abs());
        let z = s.depth - *self.shift.get_or_insert(s.depth);
        self.depth += z;
        self.depth2 += z * z;
        self.tf = (
            self.tf.0.min(s.towfish_tension),
            self.tf.1.max(s.towfish_tension),
        );
        self.ship = (
            self.ship.0.min(s.ship_tension),
            self.ship.1.max(s.ship_tension),
        );
        self.slack += usize::from(s.slack_segments > 0);
        self.saturated += usize::from(s.towfish.delta_cmd.abs() >= delta_max);
        self.stalled += usize::from(stall.is_some_and(|a| s.towfish.delta.abs() > a));
    }

    fn finish(&self, dt: f64, warmup: f64) -> SeaMetrics {
        let n = self.n.max(1) as f64;
        let mean = self.depth / n;
        SeaMetrics {
            warmup,
            analysed: self.n as f64 * dt,
            pitch_rms: (self.pitch2 / n).sqrt(),
            pitch_max_deviation: self.pitch_max,
            depth_mean: mean + self.shift.unwrap_or(0.0),
            depth_rms: (self.depth2 / n - mean * mean).max(0.0).sqrt(),
            towfish_tension_min: self.tf.0,
            towfish_tension_max: self.tf.1,
            ship_tension_min: self.ship.0,
            ship_tension_max: self.ship.1,
            slack_time: self.slack as f64 * dt,
            elevator_rate_rms: (self.rate2 / self.rates.max(1) as f64).sqrt(),
            saturated_time: self.saturated as f64 * dt,
            stalled_time: self.stalled as f64 * dt,
            rate_limited_time: self.rate_limited as f64 * dt,
        }
    }
}

/// A run's grid samples reduced to its metrics and status (MODEL.md section 10): the sums
/// after the warm-up and from t = 0, the elevator rate between samples, and the stop after
/// [`SLACK_FOR_GOOD_S`] of continuous slack. Shared by the lumped and the condensed run.
#[derive(Debug, Clone)]
pub(super) struct Tally {
    dt: f64,
    warmup: f64,
    theta_d: f64,
    delta_max: f64,
    stall: Option<f64>,
    rate_limit: Option<f64>,
    sums: Sums,
    /// From t = 0, for a run that stops (slack) before its warm-up ends.
    whole: Sums,
    slack_since: Option<f64>,
    last_delta: Option<f64>,
    status: CableRunStatus,
    /// The last sample's time, s.
    last_t: f64,
}

impl Tally {
    pub(super) fn new(setup: &CableRunSetup, dt: f64) -> Self {
        Self {
            dt,
            warmup: setup.warmup,
            theta_d: setup.sim.pitch_target,
            delta_max: setup.sim.elevators.delta_max,
            stall: setup
                .sim
                .elevators
                .usable(setup.sim.speed, setup.sim.water.kinematic_viscosity)
                .ok()
                .and_then(|u| u.stall),
            rate_limit: setup
                .sim
                .actuator
                .rate_limit
                .filter(|_| setup.sim.actuator.time_constant.is_some_and(|t| t > 0.0)),
            sums: Sums::new(),
            whole: Sums::new(),
            slack_since: None,
            last_delta: None,
            status: CableRunStatus::Completed,
            last_t: 0.0,
        }
    }

    /// The last sample's time, s.
    pub(super) fn last_time(&self) -> f64 {
        self.last_t
    }

    /// Takes the next grid sample; `false` once the run should stop (slack for good).
    pub(super) fn take(&mut self, s: &SeaSample) -> bool {
        let t = s.towfish.t;
        self.last_t = t;
        let rate = self.last_delta.map(|d| (s.towfish.delta - d) / self.dt);
        self.last_delta = Some(s.towfish.delta);
        let (theta_d, delta_max, stall, lim) =
            (self.theta_d, self.delta_max, self.stall, self.rate_limit);
        self.whole.add(s, rate, theta_d, delta_max, stall, lim);
        if t >= self.warmup - 1e-9 * self.dt {
            self.sums.add(s, rate, theta_d, delta_max, stall, lim);
        }
        self.slack_since = match (s.slack_segments > 0, self.slack_since) {
            (false, _) => None,
            (true, None) => Some(t),
            (true, since) => since,
        };
        if let Some(since) = self.slack_since
            && t - since >= SLACK_FOR_GOOD_S
        {
            self.status = CableRunStatus::SlackForGood { since, stopped: t };
            return false;
        }
        true
    }

    /// The run was ended by the integrator at `t` (switches piling up).
    pub(super) fn chattered(&mut self, t: f64) {
        self.status = CableRunStatus::Chattering { stopped: t };
    }

    /// How the run ended and its metrics (from t = 0 if it stopped before its warm-up ended).
    pub(super) fn finish(&self) -> (CableRunStatus, SeaMetrics) {
        let metrics = if self.sums.n > 0 {
            self.sums.finish(self.dt, self.warmup)
        } else {
            self.whole.finish(self.dt, 0.0)
        };
        (self.status, metrics)
    }
}

/// The grid of `setup`, its warm-up checked against the horizon.
pub(super) fn checked_grid(setup: &CableRunSetup) -> Result<crate::dynamics::Grid, CableRunError> {
    let grid = setup.sim.grid()?;
    if !(setup.warmup >= 0.0 && setup.warmup < setup.sim.horizon) {
        return Err(CableRunError::Invalid(format!(
            "warmup_s = {} s must be in [0, horizon {} s) (the scenario's horizon_s or --horizon)",
            setup.warmup, setup.sim.horizon
        )));
    }
    Ok(grid)
}

/// Runs `setup` with the ship's tow-point heave `ship(t) = (ζ, ζ̇)` (up), handing every grid
/// sample to `observer`.
pub fn run_cable<O: CableObserver>(
    setup: &CableRunSetup,
    ship: &impl Fn(f64) -> (f64, f64),
    observer: &mut O,
) -> Result<CableRunResult, CableRunError> {
    let grid = checked_grid(setup)?;
    let (coupled, mut y, steady) = start(setup)?;
    let dt = grid.dt;
    if !(setup.rate_step > 0.0 && setup.rate_step <= STABLE_RATE_STEP) {
        return Err(CableRunError::Invalid(format!(
            "rate step |λ|·h = {} must be in (0, {STABLE_RATE_STEP}]",
            setup.rate_step
        )));
    }
    let sub = substeps(dt, setup.rate_step / fastest_rate(setup));
    if grid.steps.saturating_mul(sub) > crate::model::MAX_STEPS {
        return Err(CableRunError::Invalid(format!(
            "{} grid steps of {sub} RK4 sub-steps each is more than MAX_STEPS = 2e8 (a stiffer or \
             finer cable needs a shorter horizon)",
            grid.steps
        )));
    }
    let h = dt / sub as f64;
    let mut tally = Tally::new(setup, dt);
    let mut sc = Scratch::default();
    let mut rk = Rk4::new(y.len());
    for k in 0..=grid.steps {
        let t = k as f64 * dt;
        if k > 0 {
            let t0 = (k - 1) as f64 * dt;
            for j in 0..sub {
                let mut f =
                    |t: f64, y: &[f64], dy: &mut [f64]| coupled.rate(t, ship(t), y, dy, &mut sc);
                rk.step(&mut f, t0 + j as f64 * h, &mut y, h);
            }
            if !y.iter().all(|v| v.is_finite()) {
                return Err(CableRunError::NonFinite { time: t });
            }
        }
        let s = coupled.sample(t, ship(t), &y, &mut sc);
        observer.observe(k, &s, &sc.r);
        if !tally.take(&s) {
            break;
        }
    }
    let (status, metrics) = tally.finish();
    Ok(CableRunResult {
        status,
        metrics,
        steady,
        substeps: sub,
        substep: h,
    })
}
