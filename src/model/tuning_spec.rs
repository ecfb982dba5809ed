use super::{Actuator, Interval, TranslationMode};

/// A named actuator variant the gains must be robust to.
#[derive(Debug, Clone, PartialEq)]
pub struct ActuatorVariant {
    pub name: String,
    pub actuator: Actuator,
}

/// What `tune-gains` optimises over and against (problem file `[tuning]`).
#[derive(Debug, Clone, PartialEq)]
pub struct TuningSpec {
    /// K_p bounds, deg/deg.
    pub kp: Interval,
    /// K_d bounds, deg/(deg/s).
    pub kd: Interval,
    /// K_i bounds, deg/(deg·s); the lower end is > 0 (runs start from trim).
    pub ki: Interval,
    /// Every scenario's least-damped linear mode must have at least this damping ratio.
    pub min_damping_ratio: f64,
    /// Disturbance steps applied at t = 0 from trim, one scenario each, N·m.
    pub disturbances: Vec<f64>,
    /// Add the max-margin placement of `place` to the designs.
    pub include_max_margin: bool,
    /// Names of `[[point]]`s to include as designs.
    pub points: Vec<String>,
    /// Names of envelope conditions (speed, tow force, pitch target) to include.
    pub conditions: Vec<String>,
    pub actuators: Vec<ActuatorVariant>,
    pub mode: TranslationMode,
    /// s.
    pub horizon: f64,
    /// Settling band, rad.
    pub band: f64,
    /// Particle swarm size and iterations.
    pub particles: usize,
    pub iterations: u64,
    /// Nelder–Mead polish iterations.
    pub polish_iterations: u64,
    pub seed: u64,
    /// The roll loop's tune, after the pitch gains (`roll*` keys; MODEL.md section 11).
    pub roll: RollTuningSpec,
    /// What the search minimises (`objective`).
    pub objective: Objective,
    /// The sea objective's set and constraints: `Some` exactly when the problem has a
    /// `[[sea_state]]`, a `[cable]` with `axial_stiffness_n` and a cable length for every one of
    /// [`Self::conditions`] (so a run may ask for the sea objective whatever the file says).
    pub sea: Option<SeaTuningSpec>,
}

/// The roll loop's tune (`[tuning] roll*` keys, MODEL.md section 11): roll PID gains that
/// minimise the worst roll settling time after rolling-moment steps, over the tuning set's
/// designs × conditions × actuators, with the pitch gains held at the tuned ones. Angle ratios
/// like the pitch gains (the same numbers in radians).
#[derive(Debug, Clone, PartialEq)]
pub struct RollTuningSpec {
    /// Run the roll tune after the pitch one (`roll`; the paper has no roll control).
    pub enabled: bool,
    /// K_pφ bounds, dimensionless.
    pub kp: Interval,
    /// K_dφ bounds, s.
    pub kd: Interval,
    /// K_iφ bounds, 1/s; the lower end is > 0 (φ must return to φ_d under a held moment).
    pub ki: Interval,
    /// Rolling-moment steps at t = 0 from trim (starboard down positive), one scenario each, N·m.
    pub disturbances: Vec<f64>,
    /// Every scenario's roll mode must have at least this damping ratio.
    pub min_damping_ratio: f64,
    /// Every mode of each scenario's linearised loop must be stable (`roll_loop_stable`, the
    /// default), or only its roll mode (another unstable mode, such as a slowly diverging
    /// heading mode no elevator gain can stabilise, is then reported, not refused).
    pub loop_stable: bool,
    /// Particle swarm size and iterations, Nelder–Mead polish iterations of the roll search.
    pub particles: usize,
    pub iterations: u64,
    pub polish_iterations: u64,
}

/// What `tune-gains` minimises (`[tuning] objective`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Objective {
    /// The worst settling time after the disturbance steps (MODEL.md section 6), the default.
    #[default]
    Settling,
    /// The worst pitch RMS in the sea states (MODEL.md section 10, linearised about the steady tow).
    Sea,
}

impl Objective {
    /// The name a problem file gives it: `"settling"` or `"sea"`.
    pub fn name(&self) -> &'static str {
        match self {
            Objective::Settling => "settling",
            Objective::Sea => "sea",
        }
    }
}

/// The sea-state set and constraints of the sea objective.
#[derive(Debug, Clone, PartialEq)]
pub struct SeaTuningSpec {
    /// Names of the `[[sea_state]]`s the gains are judged in (file default: every sea state of the problem, in file order).
    pub sea_states: Vec<String>,
    /// Cable out for each of `TuningSpec::conditions` (same order), m.
    pub cable_lengths: Vec<f64>,
    /// Lumped-mass segments of the cable.
    pub segments: usize,
    /// Worst step settling time the gains may have, s.
    pub max_settling: f64,
    /// Limit on the RMS elevator rate in any sea scenario, rad/s (None: no limit).
    pub max_elevator_rate_rms: Option<f64>,
    /// For an actuator with a rate limit δ̇_max: the RMS elevator rate may be at most
    /// δ̇_max / this (None: no such guard).
    pub rate_limit_sigmas: Option<f64>,
    /// The time-domain check of the gain sets: record length and warm-up, s.
    pub check_horizon: f64,
    pub check_warmup: f64,
    /// How candidates are judged: the spectral RMS alone, or nonlinear runs on the condensed
    /// cable after the screened spectral search (MODEL.md §10.1).
    pub evaluation: SeaEvaluation,
    /// Time-domain: realisations per sea scenario (random amplitudes, the sea state's seed and
    /// the next ones, the same for every candidate).
    pub seeds: usize,
    /// Time-domain: a run saturated or rate-limited longer than this fraction of its analysed
    /// time has departed.
    pub max_saturated_fraction: f64,
}

/// `[tuning] sea_evaluation`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum SeaEvaluation {
    #[default]
    TimeDomain,
    Spectral,
}
