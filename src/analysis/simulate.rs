//! `simulate`: run a problem's scenarios (in parallel, output in the problem's order) and
//! summarise each with the metrics of MODEL.md section 6 and its linear stability.

use rayon::prelude::*;
use serde::Serialize;

use super::header::{RunHeader, RunKind, RunStatus};
use crate::dynamics::{
    InitialState, Integrator, Metrics, MetricsAccumulator, MetricsSpec, Recorder, SettlingStatus,
    SimError, SimSetup, Stability, Trajectory, analyse_stability_at, disturbance_at, max_rate_at,
    simulate_with,
};
use crate::model::ScenarioSpec;
use crate::problem::Problem;

/// The simulation set-up of a scenario of `p`.
pub fn setup_of(p: &Problem, s: &ScenarioSpec) -> SimSetup {
    let mut setup = SimSetup::new(p, &s.condition, s.design);
    setup.disturbances = s.disturbances.clone();
    setup.mode = s.mode();
    setup.initial = if s.initial_trim {
        InitialState::Trim
    } else {
        InitialState::Zero
    };
    setup.horizon = s.horizon;
    setup.dt = s.dt;
    setup.controller = s.controller.clone();
    setup.actuator = s.actuator.clone();
    setup
}

/// |λ|·dt above which a fixed-step RK4 run is flagged as too stiff for its step: RK4 is
/// unstable on a real mode beyond about 2.8.
pub const STIFF_STEP: f64 = 2.5;

/// |λ|·dt from which a fixed-step RK4 run is flagged as too coarse: its error on a mode
/// grows like (|λ|·dt)⁵ per step and is above 1e-5° on kim2020-sized responses from here
/// (the accuracy the default adaptive integrator is held to is 1e-6°).
pub const COARSE_STEP: f64 = 0.2;

/// One eigenmode for reports: λ = re + i·im.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ModeSummary {
    pub re_per_s: f64,
    pub im_rad_per_s: f64,
    pub damping_ratio: f64,
    pub natural_frequency_rad_per_s: f64,
}

/// Linear stability about the scenario's final equilibrium (trim under the summed
/// disturbance), or why there is none.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(tag = "status", rename_all = "snake_case")]
pub enum StabilitySummary {
    Linearised {
        stable: bool,
        /// −max Re λ, 1/s.
        decay_rate_per_s: f64,
        slowest: ModeSummary,
        least_damped: ModeSummary,
        /// max |λ|, 1/s: the fastest mode.
        max_rate_per_s: f64,
    },
    /// No unsaturated trim to linearise about (the elevators cannot hold the target).
    NoTrim { reason: String },
}

impl StabilitySummary {
    /// From a linearisation.
    pub fn of(result: Result<Stability, SimError>) -> Self {
        let mode = |m: &crate::dynamics::Eigenmode| ModeSummary {
            re_per_s: m.re,
            im_rad_per_s: m.im,
            damping_ratio: m.damping_ratio,
            natural_frequency_rad_per_s: m.natural_frequency,
        };
        match result {
            Ok(s) => StabilitySummary::Linearised {
                stable: s.stable,
                decay_rate_per_s: s.decay_rate,
                slowest: mode(&s.slowest),
                least_damped: mode(&s.least_damped),
                max_rate_per_s: s.max_rate(),
            },
            Err(e) => StabilitySummary::NoTrim {
                reason: e.to_string(),
            },
        }
    }
}

/// How a run was integrated.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(tag = "method", rename_all = "snake_case")]
pub enum IntegrationSummary {
    /// The default: adaptive Dormand–Prince with switch events.
    Adaptive { rtol: f64, atol: f64 },
    /// Fixed-step RK4 at `dt_s`, with how well the step resolves the loop's fastest mode.
    FixedStep {
        dt_s: f64,
        /// max |λ|·dt of the linearised loop (about the trim, or about the run's end state
        /// when there is no unsaturated trim).
        max_eigenvalue_times_dt: f64,
        /// Where λ comes from.
        estimated_at: EstimatedAt,
        verdict: StepVerdict,
    },
}

/// Where the fastest mode of a fixed-step run's loop was linearised.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, serde::Deserialize)]
pub enum EstimatedAt {
    /// About the unsaturated trim.
    #[serde(rename = "trim")]
    Trim,
    /// About the run's end state (no unsaturated trim).
    #[serde(rename = "end state")]
    EndState,
    /// About a 6-DOF run's end state, in its pitch plane.
    #[serde(rename = "end state (pitch plane)")]
    EndStatePitchPlane,
}

impl EstimatedAt {
    /// The words `--json` writes, for text.
    pub fn as_str(self) -> &'static str {
        match self {
            EstimatedAt::Trim => "trim",
            EstimatedAt::EndState => "end state",
            EstimatedAt::EndStatePitchPlane => "end state (pitch plane)",
        }
    }
}

/// How well a fixed step resolves the loop's fastest mode.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum StepVerdict {
    /// max |λ|·dt < [`COARSE_STEP`].
    Fine,
    /// max |λ|·dt ≥ [`COARSE_STEP`]: visible error.
    Coarse,
    /// max |λ|·dt > [`STIFF_STEP`]: RK4 near or past its stability limit.
    TooStiff,
}

impl IntegrationSummary {
    /// The verdict on a fixed step `dt` for a loop whose fastest mode is `rate` 1/s.
    pub fn fixed_step(dt: f64, rate: f64, estimated_at: EstimatedAt) -> Self {
        let z = rate * dt;
        IntegrationSummary::FixedStep {
            dt_s: dt,
            max_eigenvalue_times_dt: z,
            estimated_at,
            verdict: if z > STIFF_STEP {
                StepVerdict::TooStiff
            } else if z >= COARSE_STEP {
                StepVerdict::Coarse
            } else {
                StepVerdict::Fine
            },
        }
    }
}

/// The metrics of one run, in report units.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct MetricsSummary {
    /// t_s − t_d, s; `None` when θ did not settle within the horizon.
    pub settling_time_s: Option<f64>,
    /// Chattering: θ in the band, the elevator slamming between its limits (see
    /// [`crate::dynamics::Settling::Chattering`]). Departed and switch_chatter: the run ended
    /// early at `ended_s`, a departure ([`crate::dynamics::EarlyEnd`]).
    pub settling_status: SettlingStatus,
    /// When a run that ended early ended, s (absent for a run to its horizon).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub ended_s: Option<f64>,
    /// Limit-to-limit elevator reversals while θ was in the band at the end.
    pub elevator_reversals: usize,
    pub band_deg: f64,
    /// Where settling is measured from (the last disturbance step), s.
    pub measured_from_s: f64,
    pub peak_deviation_deg: f64,
    /// max |θ − θ_d| over the final 10 s, deg.
    pub tail_max_deviation_deg: f64,
    pub final_pitch_deg: f64,
    pub iae_deg_s: f64,
    pub saturated_time_s: f64,
    /// Time with |δ| past the foil's stall angle, s (absent for the paper's linear foil).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub stalled_time_s: Option<f64>,
    pub final_elevator_deg: f64,
}

impl MetricsSummary {
    pub fn of(m: &Metrics) -> Self {
        Self {
            settling_time_s: m.settling_time().map(|t| t - m.from),
            settling_status: m.settling.status(),
            ended_s: m.settling.ended_early(),
            elevator_reversals: m.elevator_reversals,
            band_deg: m.band.to_degrees(),
            measured_from_s: m.from,
            peak_deviation_deg: m.peak_deviation.to_degrees(),
            tail_max_deviation_deg: m.tail_max_deviation.to_degrees(),
            final_pitch_deg: m.final_angle.to_degrees(),
            iae_deg_s: m.iae.to_degrees(),
            saturated_time_s: m.saturated_time,
            stalled_time_s: m.stall_angle.map(|_| m.stalled_time),
            final_elevator_deg: m.final_deflection.to_degrees(),
        }
    }

    /// [`MetricsSummary::of`] a run integrated as `integration` says: RK4 past its stability
    /// limit on a saturating loop bangs between the limits inside its steps, so a θ that
    /// looks settled while the elevator saturates is chattering.
    pub fn checked(m: &Metrics, integration: &IntegrationSummary) -> Self {
        let mut metrics = Self::of(m);
        if let IntegrationSummary::FixedStep {
            verdict: StepVerdict::TooStiff,
            ..
        } = integration
            && metrics.settling_status == SettlingStatus::Settled
            && m.saturated_since_settled > 0.0
        {
            metrics.settling_status = SettlingStatus::Chattering;
            metrics.settling_time_s = None;
        }
        metrics
    }
}

/// One scenario's answer.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ScenarioRun {
    /// Its status is `metrics.settling_status`.
    #[serde(flatten)]
    pub header: RunHeader,
    pub condition: String,
    pub r_cx_m: f64,
    pub x_g_m: f64,
    pub kp: f64,
    pub kd: f64,
    pub ki: f64,
    pub horizon_s: f64,
    pub metrics: MetricsSummary,
    pub stability: StabilitySummary,
    pub integration: IntegrationSummary,
    /// Stored samples (every `sample_interval` s) when asked for; not serialised.
    #[serde(skip)]
    pub trajectory: Option<Trajectory>,
}

/// What to compute for each scenario.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RunOptions {
    /// Settling band, rad.
    pub band: f64,
    /// Keep the time series, sampled at this interval (s; a whole number of steps).
    pub sample_interval: Option<f64>,
    /// The integrator (the default adaptive one unless asked otherwise).
    pub integrator: Integrator,
}

/// Run one scenario: simulate (metrics, and the trajectory if asked), then linearise.
pub fn run_scenario(
    p: &Problem,
    s: &ScenarioSpec,
    opts: &RunOptions,
) -> Result<ScenarioRun, SimError> {
    let mut setup = setup_of(p, s);
    setup.integrator = opts.integrator;
    let spec = MetricsSpec {
        band: opts.band,
        ..MetricsSpec::default()
    };
    let metrics = MetricsAccumulator::new(&setup, &spec);
    let mut observers = (metrics, recorder_for(&mut setup, opts.sample_interval)?);
    simulate_with(&setup, &mut observers)?;
    let (m, end) = (observers.0.finish(), observers.0.final_state());
    let trajectory = observers.1.map(|r| r.trajectory);
    let final_md = disturbance_at(&setup.disturbances, f64::INFINITY);
    let stability = analyse_stability_at(&setup, final_md);
    let integration = integration_summary(
        &setup,
        stability.as_ref().ok().map(Stability::max_rate),
        || max_rate_at(&setup, &end, final_md),
        EstimatedAt::EndState,
    )?;
    let metrics = MetricsSummary::checked(&m, &integration);
    Ok(ScenarioRun {
        header: RunHeader {
            name: s.name.clone(),
            description: s.description.clone(),
            kind: RunKind::of(&s.kind),
            status: RunStatus::Settling(metrics.settling_status),
        },
        condition: s.condition.name.clone(),
        r_cx_m: s.design.r_cx,
        x_g_m: s.design.x_g,
        kp: s.controller.kp,
        kd: s.controller.kd,
        ki: s.controller.ki,
        horizon_s: s.horizon,
        metrics,
        stability: StabilitySummary::of(stability),
        integration,
        trajectory,
    })
}

/// A recorder of the samples every `sample_interval` s (set as `setup`'s output interval), or
/// none when no samples are asked for.
pub(super) fn recorder_for<S>(
    setup: &mut SimSetup,
    sample_interval: Option<f64>,
) -> Result<Option<Recorder<S>>, SimError> {
    let Some(interval) = sample_interval else {
        return Ok(None);
    };
    setup.output_interval = Some(interval);
    let grid = setup.grid()?;
    Ok(Some(Recorder::new(grid.steps, grid.stride)))
}

/// How `setup` was integrated: with a fixed step, the verdict on it for the loop's fastest
/// mode, `trim_rate` (max |λ| about the trim, 1/s) or, when there is no linearisation about
/// the trim, `end_rate()`'s, estimated `at_end`.
pub(super) fn integration_summary(
    setup: &SimSetup,
    trim_rate: Option<f64>,
    end_rate: impl FnOnce() -> Result<f64, SimError>,
    at_end: EstimatedAt,
) -> Result<IntegrationSummary, SimError> {
    Ok(match setup.integrator {
        Integrator::DormandPrince { rtol, atol } => IntegrationSummary::Adaptive { rtol, atol },
        Integrator::Rk4 => match trim_rate {
            Some(rate) => IntegrationSummary::fixed_step(setup.dt, rate, EstimatedAt::Trim),
            None => IntegrationSummary::fixed_step(setup.dt, end_rate()?, at_end),
        },
    })
}

/// Run scenarios in parallel (rayon); results in the order given, each its own `Result`.
pub fn run_scenarios(
    p: &Problem,
    scenarios: &[ScenarioSpec],
    opts: &RunOptions,
) -> Vec<Result<ScenarioRun, SimError>> {
    scenarios
        .par_iter()
        .map(|s| run_scenario(p, s, opts))
        .collect()
}
