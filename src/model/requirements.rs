//! What a design must achieve (`[requirements]` of a problem file): the numbers `towfish-opt
//! design` verifies on its recommended configuration (MODEL.md sections 3, 6, 9–11). Every
//! requirement is optional; SI and radians.

/// A pitch RMS limit for one sea state, rad.
#[derive(Debug, Clone, PartialEq)]
pub struct SeaStateLimit {
    /// A `[[sea_state]]` name.
    pub sea_state: String,
    /// The limit on mean + 2 standard errors of the pitch RMS over the seeds, rad.
    pub limit: f64,
}

/// `[requirements]`, resolved: `None` (or empty) where the file states none.
#[derive(Debug, Clone, PartialEq)]
pub struct Requirements {
    /// Static worst-case elevator margin over the envelope, N·m (`margin_nm`, or its alias
    /// `placement.required_margin_nm`).
    pub margin: Option<f64>,
    /// Worst step settling time over the tuning set, s.
    pub settling: Option<f64>,
    /// Pitch RMS per sea state (a single number applies to every sea state of the tuning set's
    /// sea set), judged on nonlinear cable runs over [`Requirements::seeds`] realisations; in
    /// the order of the tuning set's sea states (`tuning.sea_states`).
    pub pitch_rms: Vec<SeaStateLimit>,
    /// Realisations (seeds) of each sea state the sea requirements are judged over.
    pub seeds: usize,
    /// Largest |θ − θ_d| in those sea runs, rad.
    pub peak_pitch: Option<f64>,
    /// Largest |φ| after the tuning set's roll steps, rad.
    pub heel: Option<f64>,
    /// Every linearised 6-DOF loop stable (`None`: unstated; required when roll control is on).
    pub heading_stable: Option<bool>,
    /// RMS elevator rate in the sea runs, rad/s.
    pub elevator_rate_rms: Option<f64>,
    /// Breaking load over the largest top tension of the tow table.
    pub cable_safety_factor: Option<f64>,
    /// The depth the towfish must reach at every envelope speed, m (with `max_cable`).
    pub design_depth: Option<f64>,
    /// The cable the winch holds, m: reaching `design_depth` must need no more.
    pub max_cable: Option<f64>,
}

/// Sea realisations the sea requirements are judged over when the file does not say.
pub const DEFAULT_SEEDS: usize = 4;

impl Default for Requirements {
    fn default() -> Self {
        Self {
            margin: None,
            settling: None,
            pitch_rms: Vec::new(),
            seeds: DEFAULT_SEEDS,
            peak_pitch: None,
            heel: None,
            heading_stable: None,
            elevator_rate_rms: None,
            cable_safety_factor: None,
            design_depth: None,
            max_cable: None,
        }
    }
}

impl Requirements {
    /// Whether any requirement is judged on sea runs (and so needs a sea set).
    pub fn needs_sea_runs(&self) -> bool {
        !self.pitch_rms.is_empty() || self.peak_pitch.is_some() || self.elevator_rate_rms.is_some()
    }

    /// Whether `heading_stable` is required: as stated, else when roll control is on.
    pub fn heading_stable_required(&self, roll_control: bool) -> bool {
        self.heading_stable.unwrap_or(roll_control)
    }
}
