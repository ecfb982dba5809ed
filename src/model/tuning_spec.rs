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
}
