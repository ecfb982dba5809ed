//! Report section "Roll" (MODEL.md section 11): the max-margin placement in six degrees of
//! freedom at the nominal condition, from trim, under a rolling-moment step, (a) as the paper
//! has it (no roll control: both elevators follow the pitch command) and (b) with roll gains;
//! the roll stiffness, the linearised loop's roll mode, the heel numbers, the figures, and the
//! pitch capacity a roll reserve gives up. Every number comes from [`crate::six_dof`] and
//! [`crate::statics`]; this module only runs them (the layout is the report's `roll_section`).

use std::fmt::Write;

use serde::Serialize;

use super::DesignError;
use crate::dynamics::{InitialState, MetricsSpec, Observer, Recorder, SimError, SimSetup};
use crate::model::{Design, RollController};
use crate::problem::Problem;
use crate::six_dof::{
    MetricsAccumulator6, Sample6, SixDofSetup, analyse_stability6, simulate6_with,
};
use crate::statics::Balance;
use crate::statics::{capacity_given_up, roll_stiffness};

/// The report's heading of the section.
pub const HEADING: &str = "Roll";
/// When the step starts, s.
pub const STEP_START_S: f64 = 1.0;
/// Simulated time, s.
pub const HORIZON_S: f64 = 30.0;
/// Interval of the samples drawn and written to `roll_response.csv`, s (the metrics see every
/// 0.01 s grid step).
pub const SAMPLE_INTERVAL_S: f64 = 0.02;
/// The reserve whose cost is shown when the problem keeps none, deg.
pub const EXAMPLE_RESERVE_DEG: f64 = 5.0;
/// The label of case (a).
pub const PAPER_LABEL: &str = "(a) no roll control";

/// The roll mode of a linearised loop (MODEL.md section 11).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct RollModeSummary {
    /// ω_n = |λ|, rad/s.
    pub natural_frequency_radps: f64,
    /// |Im λ|, rad/s.
    pub damped_frequency_radps: f64,
    /// ζ.
    pub damping_ratio: f64,
}

/// One run of the section: its roll gains, the roll mode of its linearised loop and what the
/// heel and the elevators did.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct RollCase {
    pub label: String,
    /// (K_pφ, K_dφ, K_iφ): deg/deg, deg/(deg/s), deg/(deg·s).
    pub roll_gains: [f64; 3],
    /// The oscillatory mode most in φ of the 6-DOF loop linearised about trim (`None`: none
    /// is oscillatory).
    pub roll_mode: Option<RollModeSummary>,
    /// Every eigenvalue of that loop in the left half-plane.
    pub stable: bool,
    /// The largest Re λ of that loop, 1/s.
    pub max_real_per_s: f64,
    /// max |φ| after the step, deg.
    pub peak_heel_deg: f64,
    /// φ at the horizon, deg.
    pub final_heel_deg: f64,
    /// Into |φ| ≤ band for the rest of the horizon, s after the step (`None`: not settled).
    pub settling_time_s: Option<f64>,
    /// √(mean φ²) from the step on, deg.
    pub rms_heel_deg: f64,
    /// max |δ_l − δ_r| over the run, deg.
    pub max_elevator_split_deg: f64,
    /// Every [`SAMPLE_INTERVAL_S`].
    #[serde(skip)]
    pub samples: Vec<Sample6>,
}

/// The pitch capacity one condition gives up to the roll reserve.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ReserveRow {
    pub condition: String,
    /// M_e,max without a reserve, N·m.
    pub capacity_nm: f64,
    /// What the reserve [`RollReserve::shown_deg`] takes from it, N·m.
    pub given_up_nm: f64,
}

/// The roll reserve and its cost per envelope condition.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct RollReserve {
    /// The problem's δ_a,res, deg (0: the paper's, none).
    pub reserve_deg: f64,
    /// The reserve costed: the problem's, or [`EXAMPLE_RESERVE_DEG`] when it keeps none, deg.
    pub shown_deg: f64,
    pub conditions: Vec<ReserveRow>,
}

/// The section's numbers (`summary.json`'s `roll`) and runs.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct RollReport {
    /// The envelope condition run (the first, the nominal).
    pub condition: String,
    pub design: Design,
    /// y_e, m.
    pub elevator_offset_m: f64,
    /// y_e ≠ 0: a difference δ_r − δ_l rolls the towfish.
    pub roll_authority: bool,
    pub roll_moment_nm: f64,
    /// The pitch gains of the runs (K_p, K_d, K_i), the problem file's units.
    pub pitch_gains: [f64; 3],
    /// What the report calls the configuration run ("recommended", "closest design's"; "given"
    /// unless the design's exhibits set it).
    pub configuration: String,
    pub step_start_s: f64,
    pub horizon_s: f64,
    /// Settling band on |φ|, deg.
    pub band_deg: f64,
    /// K_φ, N·m/rad.
    pub stiffness_nm_per_rad: f64,
    /// (a), then (b) when there are roll gains and authority; empty when not simulated.
    pub cases: Vec<RollCase>,
    /// Why the runs could not be set up (no roll inertia, no trim, …).
    pub not_simulated: Option<String>,
    /// Roll gains given but not run: the elevators have no roll authority.
    pub gains_not_run: bool,
    pub reserve: RollReserve,
}

/// max |δ_l − δ_r| over every grid step, rad.
#[derive(Debug, Clone, Copy, Default)]
struct SplitMax(f64);

impl Observer<Sample6> for SplitMax {
    fn observe(&mut self, _k: usize, s: &Sample6) {
        self.0 = self.0.max((s.delta[0] - s.delta[1]).abs());
    }
}

/// The section's run with roll gains `gains`: the nominal condition, the problem's pitch PID
/// and actuator, from trim, a rolling-moment step of `moment` N·m from [`STEP_START_S`],
/// [`HORIZON_S`].
pub fn roll_setup(p: &Problem, design: Design, gains: RollController, moment: f64) -> SixDofSetup {
    let mut base = SimSetup::nominal(p, design)
        .with_initial(InitialState::Trim)
        .with_horizon(HORIZON_S);
    base.output_interval = Some(SAMPLE_INTERVAL_S);
    SixDofSetup::new(base, p.lateral.clone())
        .with_roll_gains(gains)
        .with_roll_moment(moment, STEP_START_S)
}

fn run_case(
    p: &Problem,
    design: Design,
    label: String,
    gains: RollController,
    moment: f64,
) -> Result<RollCase, SimError> {
    let setup = roll_setup(p, design, gains, moment);
    let spec = MetricsSpec {
        band: p.simulation.band,
        ..MetricsSpec::default()
    };
    let grid = setup.base.grid()?;
    let mut obs = (
        Recorder::new(grid.steps, grid.stride),
        (MetricsAccumulator6::new(&setup, &spec), SplitMax::default()),
    );
    simulate6_with(&setup, &mut obs)?;
    let stability = analyse_stability6(&setup)?;
    let m = obs.1.0.finish();
    Ok(RollCase {
        label,
        roll_gains: [gains.kp, gains.kd, gains.ki],
        roll_mode: stability.roll.map(|r| RollModeSummary {
            natural_frequency_radps: r.mode.natural_frequency,
            damped_frequency_radps: r.damped_frequency,
            damping_ratio: r.mode.damping_ratio,
        }),
        stable: stability.stable,
        max_real_per_s: stability.max_real,
        peak_heel_deg: m.roll.peak_deviation.to_degrees(),
        final_heel_deg: m.roll.final_angle.to_degrees(),
        settling_time_s: m.roll.settling_time().map(|t| t - m.roll.from),
        rms_heel_deg: m.roll.rms_deviation.to_degrees(),
        max_elevator_split_deg: obs.1.1.0.to_degrees(),
        samples: obs.0.trajectory.samples,
    })
}

/// Whether `e` says the run cannot be set up for this problem (a sentence in the report)
/// rather than that the integrator failed (an error).
fn is_refusal(e: &SimError) -> bool {
    !matches!(
        e,
        SimError::NonFinite { .. }
            | SimError::NonFiniteRate { .. }
            | SimError::StepSizeTooSmall { .. }
            | SimError::TooManySteps { .. }
    )
}

/// The roll reserve's cost per envelope condition.
fn reserve_of(p: &Problem) -> RollReserve {
    let res = p.placement.roll_reserve;
    let shown = if res > 0.0 {
        res
    } else {
        EXAMPLE_RESERVE_DEG.to_radians()
    };
    RollReserve {
        reserve_deg: res.to_degrees(),
        shown_deg: shown.to_degrees(),
        conditions: p
            .envelope
            .iter()
            .map(|c| ReserveRow {
                condition: c.name.clone(),
                capacity_nm: Balance::new(c, p.vehicle.weight, &p.elevators, &p.water).capacity,
                given_up_nm: capacity_given_up(c, p.vehicle.weight, &p.elevators, &p.water, shown),
            })
            .collect(),
    }
}

/// The section's runs and numbers for `design` (the recommended placement, `p` the problem
/// with the recommended pitch gains): case (a) without roll control always, case (b) with
/// `tuned` labelled "(b) `gains_source`" when given and the elevators have roll authority,
/// both under the rolling-moment step `moment` (N·m: the file's first roll step; `None`: the
/// file states none, nothing is run). A run that cannot be set up (no roll inertia, no trim)
/// or that the integrator cannot finish is `not_simulated`, with the reason.
pub fn roll_report(
    p: &Problem,
    design: Design,
    tuned: Option<RollController>,
    gains_source: &str,
    moment: Option<f64>,
) -> Result<RollReport, DesignError> {
    let cond = &p.envelope[0];
    let authority = p.lateral.elevator_offset != 0.0;
    let mut wanted = vec![(PAPER_LABEL.to_string(), RollController::default())];
    if let (true, Some(g)) = (authority, tuned) {
        wanted.push((format!("(b) {gains_source}"), g));
    }
    let (cases, not_simulated) = match moment {
        None => (
            Vec::new(),
            Some(
                "the problem states no rolling-moment step ([tuning] roll_disturbances_nm), so none is run"
                    .to_string(),
            ),
        ),
        Some(k) => {
            let runs: Result<Vec<RollCase>, SimError> = wanted
                .into_iter()
                .map(|(label, g)| run_case(p, design, label, g, k))
                .collect();
            match runs {
                Ok(c) => (c, None),
                Err(e) if is_refusal(&e) => (Vec::new(), Some(e.to_string())),
                // A run the integrator cannot finish (a loop too stiff for it) is the
                // configuration's answer, said in the section.
                Err(e) => (
                    Vec::new(),
                    Some(format!("a run did not finish, so none is shown: {e}")),
                ),
            }
        }
    };
    Ok(RollReport {
        condition: cond.name.clone(),
        design,
        elevator_offset_m: p.lateral.elevator_offset,
        roll_authority: authority,
        roll_moment_nm: moment.unwrap_or(0.0),
        pitch_gains: [p.controller.kp, p.controller.kd, p.controller.ki],
        configuration: "given".into(),
        step_start_s: STEP_START_S,
        horizon_s: HORIZON_S,
        band_deg: p.simulation.band.to_degrees(),
        stiffness_nm_per_rad: roll_stiffness(design.z_g, p.vehicle.weight, design.h_c, cond.f_cz),
        cases,
        not_simulated,
        gains_not_run: !authority && tuned.is_some(),
        reserve: reserve_of(p),
    })
}

/// `roll_response.csv`: t [s], then per case φ, δ_l and δ_r [deg] (columns `a_phi_deg`,
/// `a_delta_l_deg`, `a_delta_r_deg`, `b_…`), one row per sample; `None` when nothing was
/// simulated.
pub fn roll_csv(r: &RollReport) -> Option<String> {
    let first = r.cases.first()?;
    let tags = ["a", "b", "c", "d"];
    let mut out = String::from("t_s");
    for tag in tags.iter().take(r.cases.len()) {
        let _ = write!(out, ",{tag}_phi_deg,{tag}_delta_l_deg,{tag}_delta_r_deg");
    }
    out.push('\n');
    for (i, s) in first.samples.iter().enumerate() {
        let _ = write!(out, "{:.2}", s.t);
        for c in &r.cases {
            let x = &c.samples[i];
            let _ = write!(
                out,
                ",{:.6},{:.6},{:.6}",
                x.phi().to_degrees(),
                x.delta[0].to_degrees(),
                x.delta[1].to_degrees()
            );
        }
        out.push('\n');
    }
    Some(out)
}
