//! `simulate` in six degrees of freedom (`mode = "6dof"` scenarios, MODEL.md section 11): run
//! them (in parallel, output in the given order) and summarise each with the pitch metrics of
//! section 6, the same metrics of the roll angle, the elevators' final angles and the roll
//! mode of the loop linearised about its trim.

use rayon::prelude::*;
use serde::Serialize;

use super::header::{RunHeader, RunKind, RunStatus};
use super::simulate::{
    EstimatedAt, IntegrationSummary, MetricsSummary, RunOptions, integration_summary, recorder_for,
    setup_of,
};
use crate::dynamics::{
    MetricsSpec, SettlingStatus, SimError, Trajectory, disturbance_at, max_rate_at,
};
use crate::model::{LateralStep, ScenarioKind, ScenarioSpec, SixDofSpec};
use crate::problem::Problem;
use crate::six_dof::{
    LateralInitial, Metrics6, MetricsAccumulator6, Sample6, SixDofSetup, Stability6, Wrench,
    analyse_stability6, simulate6_with,
};

/// Index of each load component in a [`Wrench`] (X, Y, Z, K, M, N).
const SIDE_FORCE: usize = 1;
const ROLL_MOMENT: usize = 3;
const YAW_MOMENT: usize = 5;

/// The six-degree-of-freedom set-up of a scenario of `p`: its pitch-plane set-up
/// ([`setup_of`]) with the problem's lateral data, the scenario's roll gains, roll target,
/// lateral initial state and lateral steps (roll moments, yaw moments, side forces, in that
/// order). A scenario that is not a 6-DOF run gets the defaults: lateral state zero, no
/// lateral steps, the problem's roll PID.
pub fn six_dof_setup_of(p: &Problem, s: &ScenarioSpec) -> SixDofSetup {
    let spec = match &s.kind {
        ScenarioKind::SixDof(spec) => spec.clone(),
        ScenarioKind::PitchPlane { .. } | ScenarioKind::Cable(_) => SixDofSpec::default(),
    };
    let mut setup = SixDofSetup::new(setup_of(p, s), p.lateral.clone())
        .with_roll_gains(spec.roll_gains(p.lateral.roll))
        .with_initial_lateral(LateralInitial {
            v: spec.initial_sway,
            p: spec.initial_roll_rate,
            r: spec.initial_yaw_rate,
            phi: spec.initial_roll,
            psi: spec.initial_yaw,
        });
    setup.roll_target = spec.roll_target;
    let lists: [(usize, &[LateralStep]); 3] = [
        (ROLL_MOMENT, &spec.roll_moments),
        (YAW_MOMENT, &spec.yaw_moments),
        (SIDE_FORCE, &spec.side_forces),
    ];
    for (axis, steps) in lists {
        for step in steps {
            let mut w = Wrench::zeros();
            w[axis] = step.magnitude;
            setup = setup.with_load(w, step.start);
        }
    }
    setup
}

/// The roll metrics of a run (MODEL.md sections 6 and 11), in report units: φ about φ_d,
/// measured as θ is, from the last step of any kind.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct RollResponse {
    /// φ_d, deg.
    pub target_deg: f64,
    /// t_s − t_d into |φ − φ_d| ≤ band, s; `None` when φ did not settle within the horizon.
    pub settling_time_s: Option<f64>,
    pub settling_status: SettlingStatus,
    pub band_deg: f64,
    /// Where settling is measured from (the last step of any kind), s.
    pub measured_from_s: f64,
    /// max |φ − φ_d| from `measured_from_s` on, deg.
    pub peak_deviation_deg: f64,
    /// max |φ − φ_d| over the final 10 s, deg.
    pub tail_max_deviation_deg: f64,
    /// φ at the horizon, deg.
    pub final_roll_deg: f64,
    /// |φ| at the horizon, deg.
    pub final_heel_deg: f64,
    /// √(mean (φ − φ_d)²) over the samples from `measured_from_s` on, deg.
    pub rms_deg: f64,
    pub iae_deg_s: f64,
}

impl RollResponse {
    pub fn of(m: &Metrics6, target: f64) -> Self {
        let r = &m.roll;
        Self {
            target_deg: target.to_degrees(),
            settling_time_s: r.settling_time().map(|t| t - r.from),
            settling_status: r.settling.status(),
            band_deg: r.band.to_degrees(),
            measured_from_s: r.from,
            peak_deviation_deg: r.peak_deviation.to_degrees(),
            tail_max_deviation_deg: r.tail_max_deviation.to_degrees(),
            final_roll_deg: r.final_angle.to_degrees(),
            final_heel_deg: r.final_angle.abs().to_degrees(),
            rms_deg: r.rms_deviation.to_degrees(),
            iae_deg_s: r.iae.to_degrees(),
        }
    }
}

/// The roll mode of the linearised loop (MODEL.md section 11).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct RollModeSummary {
    pub re_per_s: f64,
    /// ω_n = |λ|, rad/s.
    pub natural_frequency_rad_per_s: f64,
    /// |Im λ|, rad/s.
    pub damped_frequency_rad_per_s: f64,
    pub damping_ratio: f64,
    /// |v_φ| / ‖(v_φ, v_θ, v_ψ)‖ of its eigenvector (1: pure roll).
    pub roll_share: f64,
}

/// The six-degree-of-freedom loop linearised about its trim (no load, lateral states zero),
/// or why it could not be: a failed linearisation is not a failed run.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(tag = "status", rename_all = "snake_case")]
pub enum Stability6Summary {
    Linearised {
        /// Every Re λ < 0 (ψ may be neutral).
        stable: bool,
        /// max Re λ, 1/s.
        max_real_per_s: f64,
        /// max |λ|, 1/s: the fastest mode.
        max_rate_per_s: f64,
        /// `None` when no mode is oscillatory in roll.
        roll_mode: Option<RollModeSummary>,
    },
    /// No unsaturated, symmetric trim to linearise about, or the eigen-decomposition failed.
    NotLinearised { reason: String },
}

impl Stability6Summary {
    pub fn of(result: &Result<Stability6, SimError>) -> Self {
        match result {
            Ok(s) => Stability6Summary::Linearised {
                stable: s.stable,
                max_real_per_s: s.max_real,
                max_rate_per_s: s.max_rate(),
                roll_mode: s.roll.map(|r| RollModeSummary {
                    re_per_s: r.mode.re,
                    natural_frequency_rad_per_s: r.mode.natural_frequency,
                    damped_frequency_rad_per_s: r.damped_frequency,
                    damping_ratio: r.mode.damping_ratio,
                    roll_share: r.roll_share,
                }),
            },
            Err(e) => Stability6Summary::NotLinearised {
                reason: e.to_string(),
            },
        }
    }

    /// The roll mode, when the loop was linearised and has one.
    pub fn roll_mode(&self) -> Option<&RollModeSummary> {
        match self {
            Stability6Summary::Linearised { roll_mode, .. } => roll_mode.as_ref(),
            Stability6Summary::NotLinearised { .. } => None,
        }
    }
}

/// One six-degree-of-freedom scenario's answer.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SixDofRun {
    /// Its kind [`RunKind::SixDof`], its status θ's (`metrics.settling_status`).
    #[serde(flatten)]
    pub header: RunHeader,
    pub condition: String,
    pub r_cx_m: f64,
    pub x_g_m: f64,
    pub kp: f64,
    pub kd: f64,
    pub ki: f64,
    /// The roll PID's K_pφ, K_dφ, K_iφ.
    pub roll_kp: f64,
    pub roll_kd: f64,
    pub roll_ki: f64,
    pub horizon_s: f64,
    /// θ about θ_d as a pitch-plane run reports it (δ the left elevator), measured from the
    /// last step of any kind.
    pub metrics: MetricsSummary,
    pub roll: RollResponse,
    /// δ_l, δ_r at the horizon, deg.
    pub final_left_elevator_deg: f64,
    pub final_right_elevator_deg: f64,
    pub stability: Stability6Summary,
    /// How it was integrated; a fixed step's verdict is on the 6-DOF loop's fastest mode at
    /// the trim, or, without a linearisation, on the pitch plane's at the end state.
    pub integration: IntegrationSummary,
    /// Stored samples (every `sample_interval` s) when asked for; not serialised.
    #[serde(skip)]
    pub trajectory: Option<Trajectory<Sample6>>,
}

/// Run one scenario in six degrees of freedom: simulate (metrics, and the trajectory if
/// asked), then linearise about the trim.
pub fn run_six_dof_scenario(
    p: &Problem,
    s: &ScenarioSpec,
    opts: &RunOptions,
) -> Result<SixDofRun, SimError> {
    let mut setup = six_dof_setup_of(p, s);
    setup.base.integrator = opts.integrator;
    let spec = MetricsSpec {
        band: opts.band,
        ..MetricsSpec::default()
    };
    let metrics = MetricsAccumulator6::new(&setup, &spec);
    let mut observers = (
        metrics,
        recorder_for(&mut setup.base, opts.sample_interval)?,
    );
    simulate6_with(&setup, &mut observers)?;
    let (m, trajectory) = (observers.0.finish(), observers.1.map(|r| r.trajectory));
    let stability = analyse_stability6(&setup);
    let base = setup
        .base
        .clone()
        .with_mode(crate::model::TranslationMode::Free);
    let integration = integration_summary(
        &setup.base,
        stability.as_ref().ok().map(Stability6::max_rate),
        || {
            let final_md = disturbance_at(&base.disturbances, f64::INFINITY);
            max_rate_at(&base, &m.final_pitch_plane, final_md)
        },
        EstimatedAt::EndStatePitchPlane,
    )?;
    let roll = setup.lateral.roll;
    let metrics = MetricsSummary::checked(&m.pitch, &integration);
    Ok(SixDofRun {
        header: RunHeader {
            name: s.name.clone(),
            description: s.description.clone(),
            kind: RunKind::SixDof,
            status: RunStatus::Settling(metrics.settling_status),
        },
        condition: s.condition.name.clone(),
        r_cx_m: s.design.r_cx,
        x_g_m: s.design.x_g,
        kp: s.controller.kp,
        kd: s.controller.kd,
        ki: s.controller.ki,
        roll_kp: roll.kp,
        roll_kd: roll.kd,
        roll_ki: roll.ki,
        horizon_s: s.horizon,
        metrics,
        roll: RollResponse::of(&m, setup.roll_target),
        final_left_elevator_deg: m.final_elevators[0].to_degrees(),
        final_right_elevator_deg: m.final_elevators[1].to_degrees(),
        stability: Stability6Summary::of(&stability),
        integration,
        trajectory,
    })
}

/// Run scenarios in six degrees of freedom in parallel (rayon); results in the order given,
/// each its own `Result`.
pub fn run_six_dof_scenarios(
    p: &Problem,
    scenarios: &[ScenarioSpec],
    opts: &RunOptions,
) -> Vec<Result<SixDofRun, SimError>> {
    scenarios
        .par_iter()
        .map(|s| run_six_dof_scenario(p, s, opts))
        .collect()
}
