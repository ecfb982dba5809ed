//! The design record: what `towfish-opt design` decided, step by step with its reasons, the
//! configuration it arrived at and every requirement's verdict on it. Serialisable both ways
//! (`design --json`, `report --from`), in the problem file's units (mm are the report's).

use serde::{Deserialize, Serialize};
use sha2::{Digest, Sha256};

/// SHA-256 of the problem file's text, hex.
pub fn sha256_hex(text: &str) -> String {
    Sha256::digest(text.as_bytes())
        .iter()
        .map(|b| format!("{b:02x}"))
        .collect()
}

/// PID gains in the problem file's units (deg/deg, deg/(deg/s), deg/(deg·s)).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct PidGains {
    pub kp: f64,
    pub kd: f64,
    pub ki: f64,
}

impl PidGains {
    pub fn of(g: &[f64; 3]) -> Self {
        Self {
            kp: g[0],
            kd: g[1],
            ki: g[2],
        }
    }

    pub fn array(&self) -> [f64; 3] {
        [self.kp, self.kd, self.ki]
    }
}

/// Where the recommended pitch gains come from.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum GainsSource {
    /// The problem file's `[controller]`.
    File,
    /// The settling objective's answer (`tune-gains`).
    SettlingTune,
    /// The sea objective's answer (`tune-gains --objective sea`).
    SeaTune,
}

impl GainsSource {
    /// In words, for tables.
    pub fn words(self) -> &'static str {
        match self {
            GainsSource::File => "the file's [controller]",
            GainsSource::SettlingTune => "the settling tune",
            GainsSource::SeaTune => "the sea tune",
        }
    }
}

/// Where the recommended roll gains come from.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum RollSource {
    /// No roll control: both elevators follow the pitch command (the paper's).
    None,
    /// The problem file's `[controller]` roll gains.
    File,
    /// The roll tune, every linearised loop required stable.
    TunedLoopStable,
    /// The roll tune, only the roll mode required stable (the heading may not be).
    TunedRollMode,
}

/// One step of the pipeline.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum StepKind {
    Placement,
    Elevators,
    Gains,
    Roll,
    Verification,
}

impl StepKind {
    pub fn words(self) -> &'static str {
        match self {
            StepKind::Placement => "placement",
            StepKind::Elevators => "elevators",
            StepKind::Gains => "gains",
            StepKind::Roll => "roll",
            StepKind::Verification => "verification",
        }
    }
}

/// What one step did and why.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Step {
    pub step: StepKind,
    /// What it chose, in one line.
    pub outcome: String,
    /// Why, in one or two sentences with the numbers that decided.
    pub reason: String,
}

/// A gain set the gains step weighed.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct GainCandidate {
    pub source: GainsSource,
    pub gains: PidGains,
    /// The screen's verdicts that fail (the settling and sea requirements on the tuning set,
    /// one realisation per sea state); empty when it passes.
    pub screen_failures: Vec<String>,
    /// Sum over failed screen verdicts of the shortfall over the limit (0 when it passes): the
    /// order in which candidates are preferred.
    pub screen_shortfall: f64,
}

/// The configuration the pipeline arrived at.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Configuration {
    /// r_cx, towing point forward of CB, m.
    pub point_x_m: f64,
    /// x_g, CG forward of CB, m.
    pub cg_x_m: f64,
    /// h_c, towing point above CB, m.
    pub point_height_m: f64,
    /// z_g, CG below CB, m.
    pub cg_z_m: f64,
    /// Area of each elevator, m².
    pub elevator_area_m2: f64,
    /// The file's area (differs when the elevators step resized them), m².
    pub file_elevator_area_m2: f64,
    /// Area of each vertical tail fin, m².
    pub fin_area_m2: f64,
    pub gains: PidGains,
    pub gains_source: GainsSource,
    /// The actuators (of the tuning set) the gains are verified with.
    pub actuators: Vec<String>,
    /// Roll gains (K_pφ, K_dφ, K_iφ), `None` without roll control.
    pub roll_gains: Option<PidGains>,
    pub roll_source: RollSource,
}

/// Which requirement a verdict judges.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum RequirementKind {
    Margin,
    Settling,
    PitchRms,
    PeakPitch,
    ElevatorRateRms,
    Heel,
    HeadingStable,
    CableSafetyFactor,
    DesignDepth,
}

impl RequirementKind {
    /// Its `[requirements]` key.
    pub fn key(self) -> &'static str {
        match self {
            RequirementKind::Margin => "margin_nm",
            RequirementKind::Settling => "settling_s",
            RequirementKind::PitchRms => "pitch_rms_deg",
            RequirementKind::PeakPitch => "peak_pitch_deg",
            RequirementKind::ElevatorRateRms => "elevator_rate_rms_degps",
            RequirementKind::Heel => "heel_deg",
            RequirementKind::HeadingStable => "heading_stable",
            RequirementKind::CableSafetyFactor => "cable_safety_factor",
            RequirementKind::DesignDepth => "max_cable_m",
        }
    }
}

/// Which way a limit binds.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Sense {
    /// value ≤ limit passes.
    AtMost,
    /// value ≥ limit passes.
    AtLeast,
    /// value < limit passes (a largest Re λ below 0).
    Below,
}

impl Sense {
    pub fn symbol(self) -> &'static str {
        match self {
            Sense::AtMost => "≤",
            Sense::AtLeast => "≥",
            Sense::Below => "<",
        }
    }
}

/// One requirement judged on the final configuration.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Verdict {
    pub requirement: RequirementKind,
    /// What is measured, in words ("pitch RMS in ss4").
    pub quantity: String,
    /// The measured value (`None`: there is none, e.g. a step that never settles: fails).
    pub value: Option<f64>,
    pub limit: f64,
    pub sense: Sense,
    /// The unit of value, limit and margin ("" for none).
    pub unit: String,
    pub pass: bool,
    /// How far inside the limit the value is (negative: by how much it misses), in `unit`.
    pub margin: Option<f64>,
    /// The run (or analysis) that decided it: the worst one.
    pub decided_by: String,
    /// How the value was formed (e.g. "mean 0.41 + 2 × 0.02 (standard error) over 4 seeds").
    pub detail: String,
}

impl Verdict {
    /// A verdict on `value` against `limit`.
    #[allow(clippy::too_many_arguments)]
    pub fn judge(
        requirement: RequirementKind,
        quantity: impl Into<String>,
        value: Option<f64>,
        limit: f64,
        sense: Sense,
        unit: &str,
        decided_by: impl Into<String>,
        detail: impl Into<String>,
    ) -> Self {
        let margin = value.map(|v| match sense {
            Sense::AtMost | Sense::Below => limit - v,
            Sense::AtLeast => v - limit,
        });
        let pass = match (value, sense) {
            (Some(v), Sense::AtMost) => v <= limit,
            (Some(v), Sense::AtLeast) => v >= limit,
            (Some(v), Sense::Below) => v < limit,
            (None, _) => false,
        };
        Self {
            requirement,
            quantity: quantity.into(),
            value,
            limit,
            sense,
            unit: unit.to_string(),
            pass,
            margin,
            decided_by: decided_by.into(),
            detail: detail.into(),
        }
    }

    /// The shortfall relative to the limit (0 when it passes, 1 when there is no value).
    pub fn shortfall(&self) -> f64 {
        if self.pass {
            return 0.0;
        }
        match self.margin {
            Some(m) if m.is_finite() => (-m).max(0.0) / self.limit.abs().max(1e-9),
            _ => 1.0,
        }
    }
}

/// `towfish-opt design`'s answer.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct DesignRecord {
    pub problem: String,
    pub problem_sha256: String,
    pub tool_version: String,
    /// The tuning seed.
    pub seed: Option<u64>,
    pub steps: Vec<Step>,
    /// The gain sets the gains step weighed, in order of preference.
    pub gain_candidates: Vec<GainCandidate>,
    pub configuration: Configuration,
    /// Every stated requirement, judged on the configuration with the nonlinear models.
    pub verdicts: Vec<Verdict>,
    /// Every verdict passes (and there is at least a placement that holds the envelope).
    pub meets_requirements: bool,
    /// What the verdicts leave out that a reader should know.
    pub risks: Vec<String>,
}

impl DesignRecord {
    /// The verdicts that fail.
    pub fn failures(&self) -> impl Iterator<Item = &Verdict> {
        self.verdicts.iter().filter(|v| !v.pass)
    }
}
