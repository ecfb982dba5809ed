//! Cable runs (MODEL.md section 10): a problem's `mode = "cable"` scenarios, each the towfish
//! on the lumped-mass cable behind its ship, the ship's tow point heaving in calm water, a
//! regular heave or a `[[sea_state]]`'s realisation — or, with `seeds = N`, N of them, pooled
//! ([`super::sea_seeds`]). Runs in parallel (rayon), results in the problem's order,
//! bit-identical for any thread count (each run is sequential and seeded).

use rayon::prelude::*;
use serde::Serialize;

use super::header::{RunHeader, RunKind, RunStatus};
use super::sea_seeds::{SeedRun, SeedSpread, pooled};
use super::simulate::setup_of;
use crate::cable::{LumpedLine, Vec2};
use crate::model::CableModel;
use crate::model::{MotionSpec, ScenarioKind, ScenarioSpec};
use crate::problem::Problem;
use crate::sea::{Amplitudes, GammaRule, HeaveTrack, Realisation, ShipMotion};
use crate::seakeeping::{
    CONDENSED_TOLERANCE, CableRecorder, CableRunError, CableRunSetup, CableRunStatus,
    CondensedCable, STABLE_RATE_STEP, SeaMetrics, SeaSample, band_of, run_cable, run_condensed,
};

/// What to keep of each run.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SeaRunOptions {
    /// Keep every `stride`-th grid sample (0: none).
    pub stride: usize,
    /// Keep the node positions every `snapshot_stride`-th grid sample (0: none).
    pub snapshot_stride: usize,
}

impl Default for SeaRunOptions {
    fn default() -> Self {
        Self {
            stride: 1,
            snapshot_stride: 0,
        }
    }
}

/// The ship's tow-point heave of a run, as its report names it.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum MotionSummary {
    Calm,
    Regular {
        amplitude_m: f64,
        period_s: f64,
    },
    SeaState {
        name: String,
        significant_height_m: f64,
        peak_period_s: f64,
        /// The γ used.
        gamma: f64,
        /// `"dnv"` when γ is DNV-RP-C205's (absent when the file gives it).
        #[serde(skip_serializing_if = "Option::is_none")]
        gamma_rule: Option<&'static str>,
        heading_deg: f64,
        components: usize,
        /// The seed of the realisation (the first of a seed-statistics run).
        seed: u64,
        /// `"random"` for Rayleigh amplitudes (absent for deterministic ones).
        #[serde(skip_serializing_if = "Option::is_none")]
        amplitudes: Option<&'static str>,
        /// 4√(Σ a²/2) of the (first) realisation (the RAO and the grid's band included), m.
        realised_height_m: f64,
        /// The record repeats after this time, s.
        repeat_period_s: f64,
    },
}

/// One cable run.
#[derive(Debug, Clone, PartialEq)]
pub struct SeaRun {
    pub scenario: String,
    pub description: String,
    pub motion: MotionSummary,
    /// U, m/s.
    pub speed: f64,
    /// L, m, and N.
    pub cable_length: f64,
    pub segments: usize,
    /// The run's status (of several seeds: the first that stopped for slack, else completed).
    pub status: CableRunStatus,
    /// Its metrics (of several seeds: pooled, each a mean over the seeds, [`pooled`]).
    pub metrics: SeaMetrics,
    /// Of several seeds: each realisation's run and the standard errors of the means.
    pub seeds: Option<(Vec<SeedRun>, SeedSpread)>,
    /// The condensed cable it ran on (`cable_model = "condensed"`; `None`: the lumped line).
    pub condensed: Option<CondensedSummary>,
    /// The towfish's steady tow force (forward, up), N, and elevator angle, rad, at the start.
    pub steady_force: (f64, f64),
    pub steady_delta: f64,
    /// RK4 sub-steps per grid interval, and the sub-step, s.
    pub substeps: usize,
    pub substep: f64,
    /// Grid interval, s.
    pub dt: f64,
    /// The first realisation's samples.
    pub samples: Vec<SeaSample>,
    /// (t, node positions: ξ forward of the ship's mean tow point, z down), m.
    pub snapshots: Vec<(f64, Vec<Vec2>)>,
}

/// The ship's motion of scenario `s` of `p` at speed `speed` (a sea state's realisation is
/// seen at its encounter frequencies): its first realisation, [`ship_motion_of_seed`] 0.
pub fn ship_motion(p: &Problem, s: &ScenarioSpec, speed: f64) -> (ShipMotion, MotionSummary) {
    ship_motion_of_seed(p, s, speed, 0)
}

/// The ship's motion of the `j`-th realisation of scenario `s` of `p` at speed `speed`: its sea
/// state's with seed `seed + j`, with the sea state's amplitudes for a one-seed scenario and
/// random amplitudes for a seed-statistics one (`seeds` > 1: statistics over deterministic
/// amplitudes understate the scatter of real records). Calm water and a regular heave have
/// one realisation whatever `j`.
pub fn ship_motion_of_seed(
    p: &Problem,
    s: &ScenarioSpec,
    speed: f64,
    j: usize,
) -> (ShipMotion, MotionSummary) {
    let ScenarioKind::Cable(run) = &s.kind else {
        return (ShipMotion::Calm, MotionSummary::Calm);
    };
    match &run.motion {
        MotionSpec::Calm => (ShipMotion::Calm, MotionSummary::Calm),
        MotionSpec::Regular { amplitude, period } => (
            ShipMotion::Regular {
                amplitude: *amplitude,
                period: *period,
            },
            MotionSummary::Regular {
                amplitude_m: *amplitude,
                period_s: *period,
            },
        ),
        MotionSpec::SeaState(name) => {
            let sea = p
                .sea_states
                .iter()
                .find(|x| &x.name == name)
                .expect("validated: the scenario's sea_state names a [[sea_state]]");
            let amplitudes = if run.seeds > 1 {
                Amplitudes::Random
            } else {
                sea.amplitudes
            };
            let seed = sea.seed.wrapping_add(j as u64);
            let r = Realisation::for_seed(sea, speed, seed, amplitudes);
            let summary = MotionSummary::SeaState {
                name: sea.name.clone(),
                significant_height_m: sea.significant_height,
                peak_period_s: sea.peak_period,
                gamma: sea.gamma,
                gamma_rule: match sea.gamma_rule {
                    GammaRule::Given => None,
                    GammaRule::Dnv => Some("dnv"),
                },
                heading_deg: sea.heading.to_degrees(),
                components: sea.components,
                seed,
                amplitudes: match amplitudes {
                    Amplitudes::Deterministic => None,
                    Amplitudes::Random => Some("random"),
                },
                realised_height_m: 4.0 * r.variance().sqrt(),
                repeat_period_s: sea.repeat_period(),
            };
            (ShipMotion::Irregular(r), summary)
        }
    }
}

/// The amplitude ramp of a run's ship motion, s: half its warm-up, within [5, 30] s. The waves
/// never start with a jump: ζ(0) ≠ 0 at full amplitude would jerk the cable's top (a 0.5 m step
/// stretches a 7.5 m segment of EA 2·10⁷ N by 7 %, about 1 MN) and leave it kinked and slack.
pub fn ramp_of(warmup: f64) -> f64 {
    (0.5 * warmup).clamp(MIN_RAMP_S, MAX_RAMP_S)
}

/// Shortest wave ramp, s.
pub const MIN_RAMP_S: f64 = 5.0;
/// Longest wave ramp, s.
pub const MAX_RAMP_S: f64 = 30.0;

/// The cable-run set-up of scenario `s` of `p` (a `mode = "cable"` scenario).
pub fn cable_setup(p: &Problem, s: &ScenarioSpec) -> Result<CableRunSetup, CableRunError> {
    let ScenarioKind::Cable(run) = &s.kind else {
        return Err(CableRunError::Invalid(format!(
            "scenario {:?} is not a cable run",
            s.name
        )));
    };
    let cable = p
        .cable
        .clone()
        .ok_or_else(|| CableRunError::Invalid("a cable run needs the problem's [cable]".into()))?;
    let line = LumpedLine::new(&cable, run.cable_length, run.segments, p.water.density)
        .ok_or_else(|| {
            CableRunError::Invalid("a cable run needs [cable] axial_stiffness_n".into())
        })?;
    Ok(CableRunSetup {
        sim: setup_of(p, s),
        cable,
        line,
        warmup: run.warmup,
        rate_step: STABLE_RATE_STEP,
    })
}

/// Runs cable scenario `s` of `p`: its realisations (one unless `seeds` > 1) in parallel, the
/// first keeping what `opts` asks for.
pub fn run_cable_scenario(
    p: &Problem,
    s: &ScenarioSpec,
    opts: SeaRunOptions,
) -> Result<SeaRun, CableRunError> {
    let setup = cable_setup(p, s)?;
    let seeds = s.cable_run().map_or(1, |r| r.seeds.max(1));
    let condensed = match s.cable_run().map(|r| r.cable_model) {
        Some(CableModel::Condensed) => {
            let (motion, _) = ship_motion_of_seed(p, s, setup.sim.speed, 0);
            Some(CondensedCable::new(&setup, condensed_band(&motion))?)
        }
        _ => None,
    };
    let mut runs: Vec<Result<Realised, CableRunError>> = (0..seeds)
        .into_par_iter()
        .map(|j| {
            let kept = if j == 0 {
                opts
            } else {
                SeaRunOptions {
                    stride: 0,
                    snapshot_stride: 0,
                }
            };
            run_realisation(p, s, &setup, condensed.as_ref(), j, kept)
        })
        .collect();
    let rest: Vec<Realised> = runs.drain(1..).collect::<Result<_, _>>()?;
    let first = runs.pop().expect("one run per seed")?;
    let r = &first.result;
    let seed_of = |m: &MotionSummary| match m {
        MotionSummary::SeaState { seed, .. } => *seed,
        _ => 0,
    };
    let (status, metrics, spread) = if rest.is_empty() {
        (r.status, r.metrics, None)
    } else {
        let each: Vec<SeedRun> = std::iter::once(&first)
            .chain(&rest)
            .map(|x| SeedRun {
                seed: seed_of(&x.summary),
                status: x.result.status,
                metrics: x.result.metrics,
            })
            .collect();
        let (metrics, status, spread) = pooled(&each);
        (status, metrics, Some((each, spread)))
    };
    Ok(SeaRun {
        scenario: s.name.clone(),
        description: s.description.clone(),
        motion: first.summary.clone(),
        speed: setup.sim.speed,
        cable_length: setup.line.segment_length * setup.line.segments as f64,
        segments: setup.line.segments,
        status,
        metrics,
        seeds: spread,
        condensed: condensed.as_ref().map(CondensedSummary::of),
        steady_force: (r.steady.f_cx, r.steady.f_cz),
        steady_delta: r.steady.delta,
        substeps: r.substeps,
        substep: r.substep,
        dt: setup.sim.dt,
        samples: first.samples,
        snapshots: first.snapshots,
    })
}

/// One realisation's run: its result, its motion's summary and what it kept.
struct Realised {
    result: crate::seakeeping::CableRunResult,
    summary: MotionSummary,
    samples: Vec<SeaSample>,
    snapshots: Vec<(f64, Vec<Vec2>)>,
}

/// Runs the `j`-th realisation of cable scenario `s` of `p` on `setup`, on the lumped line
/// or on `condensed`.
fn run_realisation(
    p: &Problem,
    s: &ScenarioSpec,
    setup: &CableRunSetup,
    condensed: Option<&CondensedCable>,
    j: usize,
    opts: SeaRunOptions,
) -> Result<Realised, CableRunError> {
    let (motion, summary) = ship_motion_of_seed(p, s, setup.sim.speed, j);
    let track = HeaveTrack::new(
        &motion,
        setup.sim.dt,
        setup.sim.horizon,
        ramp_of(setup.warmup),
    );
    let mut rec = CableRecorder {
        stride: opts.stride,
        snapshot_stride: opts.snapshot_stride,
        ..Default::default()
    };
    if opts.stride == 0 {
        rec.stride = usize::MAX;
    }
    let result = match condensed {
        None => run_cable(setup, &|t| track.at(t), &mut rec)?,
        Some(c) => run_condensed(
            setup,
            c,
            &|t| track.with_acceleration(t),
            CONDENSED_TOLERANCE,
            &mut rec,
        )?,
    };
    Ok(Realised {
        result,
        summary,
        samples: if opts.stride == 0 {
            Vec::new()
        } else {
            rec.samples
        },
        snapshots: rec.snapshots,
    })
}

/// The cable scenarios of `p` (those with `mode = "cable"`), in the problem's order.
pub fn cable_scenarios(p: &Problem) -> Vec<&ScenarioSpec> {
    p.scenarios.iter().filter(|s| s.is_cable()).collect()
}

/// Runs `scenarios` of `p` in parallel; results in the given order.
pub fn run_cable_scenarios(
    p: &Problem,
    scenarios: &[&ScenarioSpec],
    opts: SeaRunOptions,
) -> Vec<Result<SeaRun, CableRunError>> {
    let each: Vec<(&ScenarioSpec, SeaRunOptions)> = scenarios.iter().map(|s| (*s, opts)).collect();
    run_cable_scenarios_each(p, &each)
}

/// Runs each scenario of `p` with its own options (strides are counted in a scenario's own
/// grid samples) in parallel; results in the given order.
pub fn run_cable_scenarios_each(
    p: &Problem,
    scenarios: &[(&ScenarioSpec, SeaRunOptions)],
) -> Vec<Result<SeaRun, CableRunError>> {
    scenarios
        .par_iter()
        .map(|(s, opts)| run_cable_scenario(p, s, *opts))
        .collect()
}

/// The condensed cable of a run (MODEL.md §10.1), with units.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct CondensedSummary {
    /// r, the reduced cable's states, and the lumped line's 4(N − 1).
    pub order: usize,
    pub full_order: usize,
    /// The band the order was chosen over, rad/s.
    pub band_radps: f64,
    /// The largest relative error of the towing-point force's frequency response over the
    /// band (each physical input: towing point x, z, ship heave), and the smallest any number
    /// of the slow modes reaches.
    pub frequency_error: f64,
    pub frequency_error_floor: f64,
    /// The fastest kept mode's |λ|, 1/s.
    pub fastest_kept_per_s: f64,
}

impl CondensedSummary {
    pub fn of(c: &CondensedCable) -> Self {
        Self {
            order: c.order,
            full_order: c.full_order,
            band_radps: c.band,
            frequency_error: c.frequency_error,
            frequency_error_floor: c.frequency_error_floor,
            fastest_kept_per_s: c.fastest_kept,
        }
    }
}

/// MODEL.md §10.1's band of a ship motion: 3× its highest encounter frequency, rad/s (calm
/// water: [`CALM_BAND_RADPS`]).
pub fn condensed_band(motion: &ShipMotion) -> f64 {
    match motion {
        ShipMotion::Irregular(r) => band_of(&r.omega_e, &r.amplitude).unwrap_or(CALM_BAND_RADPS),
        ShipMotion::Regular { period, .. } => 3.0 * std::f64::consts::TAU / period,
        ShipMotion::Calm => CALM_BAND_RADPS,
    }
}

/// The band a calm-water condensed run's order is chosen over, rad/s (3× a 6 s wave's).
pub const CALM_BAND_RADPS: f64 = 3.0 * std::f64::consts::TAU / 6.0;

/// The towfish's steady tow at the start of a run, for reports.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SteadySummary {
    pub force_forward_n: f64,
    pub force_up_n: f64,
    pub elevator_deg: f64,
}

/// How a run was integrated.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct CableIntegrationSummary {
    pub method: &'static str,
    pub substeps_per_dt: usize,
    pub substep_s: f64,
    pub dt_s: f64,
}

/// A cable run's results with units in the names (MODEL.md section 10): the JSON of
/// `simulate` for a cable scenario (serialised by hand, below).
#[derive(Debug, Clone, PartialEq)]
pub struct SeaRunSummary {
    /// Its kind [`RunKind::Cable`], its status "ok" or "slack" (the cable slack for good: the
    /// run stopped).
    pub header: RunHeader,
    pub motion: MotionSummary,
    pub speed_mps: f64,
    pub cable_length_m: f64,
    pub segments: usize,
    /// When the run stopped for slack, s.
    pub stopped_s: Option<f64>,
    pub warmup_s: f64,
    pub analysed_s: f64,
    /// Of a seed-statistics run: the seeds and the standard errors of the means below.
    pub spread: Option<SpreadSummary>,
    /// Of a run on the condensed cable (absent from the JSON for the lumped line).
    pub condensed: Option<CondensedSummary>,
    pub pitch_rms_deg: f64,
    pub pitch_max_deviation_deg: f64,
    pub depth_mean_m: f64,
    pub depth_rms_m: f64,
    pub towfish_tension_min_n: f64,
    pub towfish_tension_max_n: f64,
    pub ship_tension_min_n: f64,
    pub ship_tension_max_n: f64,
    pub slack_time_s: f64,
    /// RMS of the elevator rate between grid samples, deg/s.
    pub elevator_rate_rms_degps: f64,
    pub saturated_time_s: f64,
    pub stalled_time_s: f64,
    pub steady: SteadySummary,
    pub integration: CableIntegrationSummary,
}

/// The standard errors of a seed-statistics run's means, with units in the names.
#[derive(Debug, Clone, PartialEq)]
pub struct SpreadSummary {
    /// How many seeds (the sea state's seed and the next ones).
    pub seeds: usize,
    pub pitch_rms_se_deg: f64,
    pub pitch_max_deviation_se_deg: f64,
    pub depth_rms_se_m: f64,
    pub elevator_rate_rms_se_degps: f64,
    pub saturated_time_se_s: f64,
}

impl SpreadSummary {
    pub fn of(count: usize, s: &SeedSpread) -> Self {
        Self {
            seeds: count,
            pitch_rms_se_deg: s.pitch_rms.to_degrees(),
            pitch_max_deviation_se_deg: s.pitch_max_deviation.to_degrees(),
            depth_rms_se_m: s.depth_rms,
            elevator_rate_rms_se_degps: s.elevator_rate_rms.to_degrees(),
            saturated_time_se_s: s.saturated_time,
        }
    }
}

/// By hand, to keep the bytes the cable runs' JSON had before the shared [`RunHeader`]: the
/// scenario's name under the historical key `scenario` (the other runs say `name`), no key for
/// the kind, and `status` after `segments`; every other field under its own name, in order.
impl Serialize for SeaRunSummary {
    fn serialize<S: serde::Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        use serde::ser::SerializeStruct;
        let mut m = serializer.serialize_struct("SeaRunSummary", 25)?;
        m.serialize_field("scenario", &self.header.name)?;
        m.serialize_field("description", &self.header.description)?;
        m.serialize_field("motion", &self.motion)?;
        m.serialize_field("speed_mps", &self.speed_mps)?;
        m.serialize_field("cable_length_m", &self.cable_length_m)?;
        m.serialize_field("segments", &self.segments)?;
        m.serialize_field("status", &self.header.status)?;
        m.serialize_field("stopped_s", &self.stopped_s)?;
        m.serialize_field("warmup_s", &self.warmup_s)?;
        m.serialize_field("analysed_s", &self.analysed_s)?;
        let se = self.spread.as_ref();
        if let Some(x) = se {
            m.serialize_field("seeds", &x.seeds)?;
        }
        m.serialize_field("pitch_rms_deg", &self.pitch_rms_deg)?;
        if let Some(x) = se {
            m.serialize_field("pitch_rms_se_deg", &x.pitch_rms_se_deg)?;
        }
        m.serialize_field("pitch_max_deviation_deg", &self.pitch_max_deviation_deg)?;
        if let Some(x) = se {
            m.serialize_field("pitch_max_deviation_se_deg", &x.pitch_max_deviation_se_deg)?;
        }
        m.serialize_field("depth_mean_m", &self.depth_mean_m)?;
        m.serialize_field("depth_rms_m", &self.depth_rms_m)?;
        if let Some(x) = se {
            m.serialize_field("depth_rms_se_m", &x.depth_rms_se_m)?;
        }
        m.serialize_field("towfish_tension_min_n", &self.towfish_tension_min_n)?;
        m.serialize_field("towfish_tension_max_n", &self.towfish_tension_max_n)?;
        m.serialize_field("ship_tension_min_n", &self.ship_tension_min_n)?;
        m.serialize_field("ship_tension_max_n", &self.ship_tension_max_n)?;
        m.serialize_field("slack_time_s", &self.slack_time_s)?;
        m.serialize_field("elevator_rate_rms_degps", &self.elevator_rate_rms_degps)?;
        if let Some(x) = se {
            m.serialize_field("elevator_rate_rms_se_degps", &x.elevator_rate_rms_se_degps)?;
        }
        m.serialize_field("saturated_time_s", &self.saturated_time_s)?;
        if let Some(x) = se {
            m.serialize_field("saturated_time_se_s", &x.saturated_time_se_s)?;
        }
        m.serialize_field("stalled_time_s", &self.stalled_time_s)?;
        m.serialize_field("steady", &self.steady)?;
        m.serialize_field("integration", &self.integration)?;
        if let Some(c) = &self.condensed {
            m.serialize_field("cable_model", CableModel::Condensed.as_str())?;
            m.serialize_field("condensed", c)?;
        }
        m.end()
    }
}

impl SeaRunSummary {
    pub fn of(r: &SeaRun) -> Self {
        let m = &r.metrics;
        Self {
            header: RunHeader {
                name: r.scenario.clone(),
                description: r.description.clone(),
                kind: RunKind::Cable,
                status: RunStatus::Cable(r.status.outcome()),
            },
            motion: r.motion.clone(),
            speed_mps: r.speed,
            cable_length_m: r.cable_length,
            segments: r.segments,
            stopped_s: match r.status {
                CableRunStatus::SlackForGood { stopped, .. }
                | CableRunStatus::Chattering { stopped } => Some(stopped),
                CableRunStatus::Completed => None,
            },
            warmup_s: m.warmup,
            analysed_s: m.analysed,
            spread: r
                .seeds
                .as_ref()
                .map(|(each, s)| SpreadSummary::of(each.len(), s)),
            pitch_rms_deg: m.pitch_rms.to_degrees(),
            pitch_max_deviation_deg: m.pitch_max_deviation.to_degrees(),
            depth_mean_m: m.depth_mean,
            depth_rms_m: m.depth_rms,
            towfish_tension_min_n: m.towfish_tension_min,
            towfish_tension_max_n: m.towfish_tension_max,
            ship_tension_min_n: m.ship_tension_min,
            ship_tension_max_n: m.ship_tension_max,
            slack_time_s: m.slack_time,
            elevator_rate_rms_degps: m.elevator_rate_rms.to_degrees(),
            saturated_time_s: m.saturated_time,
            stalled_time_s: m.stalled_time,
            steady: SteadySummary {
                force_forward_n: r.steady_force.0,
                force_up_n: r.steady_force.1,
                elevator_deg: r.steady_delta.to_degrees(),
            },
            condensed: r.condensed.clone(),
            integration: CableIntegrationSummary {
                method: if r.condensed.is_some() {
                    "dopri5"
                } else {
                    "rk4"
                },
                substeps_per_dt: r.substeps,
                substep_s: r.substep,
                dt_s: r.dt,
            },
        }
    }
}

/// Header of [`sea_csv`].
pub const SEA_CSV_HEADER: &str = "scenario,t_s,theta_deg,q_degps,delta_deg,delta_cmd_deg,u_mps,w_mps,x_m,depth_m,layback_m,towfish_tension_n,ship_tension_n,slack_segments,heave_m";

/// The stored samples of `runs` as CSV (one row per sample; x_m is the towfish's CO along the
/// track from the ship's tow point at t = 0, U·t − layback).
pub fn sea_csv(runs: &[&SeaRun]) -> String {
    use std::fmt::Write;
    let mut out = String::from(SEA_CSV_HEADER);
    out.push('\n');
    for r in runs {
        for s in &r.samples {
            let _ = writeln!(
                out,
                "{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}",
                r.scenario,
                s.towfish.t,
                s.towfish.theta.to_degrees(),
                s.towfish.q.to_degrees(),
                s.towfish.delta.to_degrees(),
                s.towfish.delta_cmd.to_degrees(),
                s.towfish.u,
                s.towfish.w,
                r.speed * s.towfish.t - s.layback,
                s.depth,
                s.layback,
                s.towfish_tension,
                s.ship_tension,
                s.slack_segments,
                s.heave
            );
        }
    }
    out
}

/// Header of [`cable_csv`].
pub const CABLE_CSV_HEADER: &str = "scenario,t_s,node,x_m,z_m";

/// The node snapshots of `runs` as CSV: node 0 the towing point … N the ship's tow point;
/// x_m along the track from the ship's tow point at t = 0, z_m below its mean level.
pub fn cable_csv(runs: &[&SeaRun]) -> String {
    use std::fmt::Write;
    let mut out = String::from(CABLE_CSV_HEADER);
    out.push('\n');
    for r in runs {
        for (t, nodes) in &r.snapshots {
            for (i, p) in nodes.iter().enumerate() {
                let _ = writeln!(
                    out,
                    "{},{},{},{},{}",
                    r.scenario,
                    t,
                    i,
                    p[0] + r.speed * t,
                    p[1]
                );
            }
        }
    }
    out
}
