//! What a gain set does over a scenario set, for either angle loop: the pitch loop (θ about
//! θ_d, MODEL.md section 6) or the roll loop (φ about φ_d, section 11). One row type
//! ([`ScenarioPerformance`]) and one report type ([`GainsReport`]), parameterised by the loop
//! ([`Pitch`], [`Roll`]) so that a roll report cannot be passed where a pitch one is meant; the
//! loop chooses only the names the JSON records print (their historical ones).

use std::marker::PhantomData;

use serde::Serialize;
use serde::ser::{SerializeStruct, Serializer};

use super::TuneError;
use super::cost::Gains;
use crate::dynamics::Metrics;
use crate::model::RollController;

/// An angle loop a gain set is tuned for. Its constants are the names its JSON records carry:
/// the pitch records came first; the roll records call the deviation the heel, name the roll
/// mode and print more of it. Every `tune-gains --json` keeps its bytes through them.
pub trait AngleLoop {
    /// The JSON name of [`ScenarioPerformance::peak_deviation_deg`].
    const PEAK: &'static str;
    /// The JSON name of [`ScenarioPerformance::damping_ratio`].
    const DAMPING: &'static str;
    /// Whether the records print the final deviation (`final_heel_deg`), the mode's frequency
    /// (`roll_frequency_radps`), the largest Re λ (`max_real_per_s`) and the report's least
    /// damping ratio (`least_roll_damping_ratio`): the roll's do, the pitch's never did.
    const DETAILED: bool;
}

/// The pitch loop: θ about θ_d; the damping ratio is the least-damped mode's.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Pitch;

/// The roll loop: φ about φ_d (the deviation is the heel); the damping ratio is the roll mode's.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Roll;

impl AngleLoop for Pitch {
    const PEAK: &'static str = "peak_deviation_deg";
    const DAMPING: &'static str = "damping_ratio";
    const DETAILED: bool = false;
}

impl AngleLoop for Roll {
    const PEAK: &'static str = "peak_heel_deg";
    const DAMPING: &'static str = "roll_damping_ratio";
    const DETAILED: bool = true;
}

/// A scenario's loop linearised about its trim: the mode that matters (the pitch loop's least
/// damped, the roll loop's roll mode: `None` when it has no oscillatory one), the largest Re λ
/// and stability.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Linearised {
    pub damping_ratio: Option<f64>,
    /// ω_n of that mode, rad/s.
    pub frequency: Option<f64>,
    /// 1/s.
    pub max_real: f64,
    pub stable: bool,
}

/// One scenario's performance under one gain set. Deviation = the angle minus its target
/// (θ − θ_d; for roll φ − φ_d, the heel).
#[derive(Debug, Clone, PartialEq)]
pub struct ScenarioPerformance<L = Pitch> {
    pub scenario: String,
    /// t_s − t_d into the band, s; `None` if not settled within the horizon.
    pub settling_time_s: Option<f64>,
    /// Peak |deviation| after the step, deg.
    pub peak_deviation_deg: f64,
    /// The deviation at the horizon, deg.
    pub final_deviation_deg: f64,
    /// Time with the command beyond ±δ_max, s.
    pub saturated_time_s: f64,
    /// The damping ratio and natural frequency (rad/s) of the loop's mode ([`Linearised`];
    /// `None`: no linearisation, or no such mode).
    pub damping_ratio: Option<f64>,
    pub frequency_radps: Option<f64>,
    /// The linearised loop's largest Re λ, 1/s, and whether it is stable (`None`: no
    /// linearisation).
    pub max_real_per_s: Option<f64>,
    pub stable: Option<bool>,
    pub angle_loop: PhantomData<L>,
}

impl<L> ScenarioPerformance<L> {
    /// The row of scenario `scenario` from its angle's metrics `m` about `target` (rad) and
    /// its linearisation.
    pub fn new(scenario: &str, m: &Metrics, target: f64, lin: Option<Linearised>) -> Self {
        Self {
            scenario: scenario.to_string(),
            settling_time_s: m.settling_time().map(|t| t - m.from),
            peak_deviation_deg: m.peak_deviation.to_degrees(),
            final_deviation_deg: (m.final_angle - target).to_degrees(),
            saturated_time_s: m.saturated_time,
            damping_ratio: lin.and_then(|l| l.damping_ratio),
            frequency_radps: lin.and_then(|l| l.frequency),
            max_real_per_s: lin.map(|l| l.max_real),
            stable: lin.map(|l| l.stable),
            angle_loop: PhantomData,
        }
    }
}

/// The loop's historical field names and fields ([`AngleLoop`]), in their historical order.
impl<L: AngleLoop> Serialize for ScenarioPerformance<L> {
    fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        let mut r =
            serializer.serialize_struct("ScenarioPerformance", if L::DETAILED { 9 } else { 6 })?;
        r.serialize_field("scenario", &self.scenario)?;
        r.serialize_field("settling_time_s", &self.settling_time_s)?;
        r.serialize_field(L::PEAK, &self.peak_deviation_deg)?;
        if L::DETAILED {
            r.serialize_field("final_heel_deg", &self.final_deviation_deg)?;
        }
        r.serialize_field("saturated_time_s", &self.saturated_time_s)?;
        r.serialize_field(L::DAMPING, &self.damping_ratio)?;
        if L::DETAILED {
            r.serialize_field("roll_frequency_radps", &self.frequency_radps)?;
            r.serialize_field("max_real_per_s", &self.max_real_per_s)?;
        }
        r.serialize_field("stable", &self.stable)?;
        r.end()
    }
}

/// A gain set's performance over the whole scenario set of its loop.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(bound(serialize = "L: AngleLoop"))]
pub struct GainsReport<L = Pitch> {
    /// K_p, K_d, K_i in the units of the problem file (the roll's K_pφ, K_dφ, K_iφ).
    pub kp: f64,
    pub kd: f64,
    pub ki: f64,
    /// Worst-case cost (the worst settling time when every scenario settles), s.
    pub worst_cost: f64,
    /// Worst settling time, s; `None` unless every scenario settles.
    pub worst_settling_time_s: Option<f64>,
    pub settled: usize,
    /// The least damping ratio over the scenarios (`None`: none has the mode). The pitch
    /// report never printed it; the roll's prints it under its historical name.
    #[serde(
        rename = "least_roll_damping_ratio",
        skip_serializing_if = "undetailed::<L>"
    )]
    pub least_damping_ratio: Option<f64>,
    pub scenarios: Vec<ScenarioPerformance<L>>,
}

/// Whether loop `L`'s records leave out the detailed fields ([`AngleLoop::DETAILED`]).
fn undetailed<L: AngleLoop>(_: &Option<f64>) -> bool {
    !L::DETAILED
}

impl<L> GainsReport<L> {
    /// The report of gains `g` from each scenario's cost and row, in order (the first
    /// failure is the answer).
    pub fn collect(
        g: &Gains,
        runs: impl IntoIterator<Item = Result<(f64, ScenarioPerformance<L>), TuneError>>,
    ) -> Result<Self, TuneError> {
        let mut rows = Vec::new();
        let mut worst_cost = f64::NEG_INFINITY;
        for run in runs {
            let (cost, row) = run?;
            worst_cost = worst_cost.max(cost);
            rows.push(row);
        }
        let (settled, worst_settling_time_s) =
            settled_and_worst(rows.iter().map(|r| r.settling_time_s));
        Ok(Self {
            kp: g[0],
            kd: g[1],
            ki: g[2],
            worst_cost,
            worst_settling_time_s,
            settled,
            least_damping_ratio: rows.iter().filter_map(|r| r.damping_ratio).reduce(f64::min),
            scenarios: rows,
        })
    }

    /// The gains (K_p, K_d, K_i).
    pub fn gains(&self) -> Gains {
        [self.kp, self.kd, self.ki]
    }
}

impl GainsReport<Roll> {
    /// The roll PID of these gains.
    pub fn controller(&self) -> RollController {
        super::roll::roll_controller(&self.gains())
    }
}

/// How many of the settling times are settled (`Some`), and the worst of them when all are.
pub fn settled_and_worst(times: impl Iterator<Item = Option<f64>> + Clone) -> (usize, Option<f64>) {
    let (n, settled) = times
        .clone()
        .fold((0, 0), |(n, k), t| (n + 1, k + usize::from(t.is_some())));
    let worst = if settled == n {
        times.flatten().reduce(f64::max)
    } else {
        None
    };
    (settled, worst)
}
