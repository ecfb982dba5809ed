use super::{Actuator, Controller, Design, OperatingCondition, SixDofSpec};

/// Translation mode of the equations of motion (MODEL.md section 5).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum TranslationMode {
    /// The paper's stabilised tow: u ≡ u₀, w ≡ 0, only the pitch row is integrated,
    /// (I_y − M_q̇) q̇ = τ_M − C_RB,M − D_M. Its equilibria are the static balance of section 3.
    #[default]
    Held,
    /// u ≡ u₀; heave and pitch free (lower-right 2×2 block of M).
    Heave,
    /// Surge, heave and pitch all free (full M); C₀ uses the current u.
    Free,
}

impl TranslationMode {
    /// Whether surge (u) is integrated.
    pub fn surge_free(self) -> bool {
        matches!(self, TranslationMode::Free)
    }

    /// Whether heave (w) is integrated.
    pub fn heave_free(self) -> bool {
        !matches!(self, TranslationMode::Held)
    }

    pub fn name(self) -> &'static str {
        match self {
            TranslationMode::Held => "held",
            TranslationMode::Heave => "heave",
            TranslationMode::Free => "free",
        }
    }
}

/// A pitching-moment step of `magnitude` N·m (nose-up positive) acting from `start` s on.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct DisturbanceStep {
    /// M_d, N·m.
    pub magnitude: f64,
    /// t_d, s.
    pub start: f64,
}

/// The most integration steps one run may take (2 × 10⁸, e.g. 23 days at 0.01 s): a bound on
/// time and, with a stored trajectory, on memory.
pub const MAX_STEPS: usize = 200_000_000;

/// Simulation defaults of a problem (`[simulation]`).
#[derive(Debug, Clone, PartialEq)]
pub struct SimulationDefaults {
    /// Fixed RK4 step, s.
    pub dt: f64,
    /// Horizon of a scenario that gives none, s.
    pub horizon: f64,
    /// Settling band on |θ − θ_d|, rad.
    pub band: f64,
}

/// A named closed-loop scenario of a problem file (`[[scenario]]`), resolved to SI. What is
/// common to every kind of run is here; what one kind adds is in its [`ScenarioKind`].
#[derive(Debug, Clone, PartialEq)]
pub struct ScenarioSpec {
    pub name: String,
    pub description: String,
    /// What is run: the pitch plane at a constant tow force, a cable run or a 6-DOF run.
    pub kind: ScenarioKind,
    /// Towing point and CG (h_c, z_g from the problem unless given).
    pub design: Design,
    /// The operating condition it runs at (speed, tow force, pitch target).
    pub condition: OperatingCondition,
    /// Pitching-moment steps.
    pub disturbances: Vec<DisturbanceStep>,
    /// Start from trim (true) or from the paper's zero state.
    pub initial_trim: bool,
    /// s.
    pub horizon: f64,
    /// s.
    pub dt: f64,
    pub controller: Controller,
    pub actuator: Actuator,
    /// Titles of the report figures this scenario is drawn in.
    pub figures: Vec<String>,
}

/// What a scenario runs, with what that kind of run adds. The problem file writes it as
/// `mode = "held" | "heave" | "free"` (the pitch plane), `"cable"` or `"6dof"`.
#[derive(Debug, Clone, PartialEq)]
pub enum ScenarioKind {
    /// The pitch plane alone at a constant tow force (MODEL.md section 5), in `mode`.
    PitchPlane { mode: TranslationMode },
    /// A run on the dynamic cable behind the ship (MODEL.md section 10); the towfish is free in
    /// surge, heave and pitch.
    Cable(CableRunSpec),
    /// A run in six degrees of freedom (MODEL.md section 11), all of them free.
    SixDof(SixDofSpec),
}

impl ScenarioKind {
    /// The translation mode of the pitch-plane equations: the pitch plane's own, and
    /// [`TranslationMode::Free`] for a cable or 6-DOF run.
    pub fn mode(&self) -> TranslationMode {
        match self {
            ScenarioKind::PitchPlane { mode } => *mode,
            ScenarioKind::Cable(_) | ScenarioKind::SixDof(_) => TranslationMode::Free,
        }
    }

    /// The `mode` key of the problem file that asks for this kind.
    pub fn name(&self) -> &'static str {
        match self {
            ScenarioKind::PitchPlane { mode } => mode.name(),
            ScenarioKind::Cable(_) => "cable",
            ScenarioKind::SixDof(_) => "6dof",
        }
    }
}

impl ScenarioSpec {
    /// The translation mode of its pitch-plane equations ([`ScenarioKind::mode`]).
    pub fn mode(&self) -> TranslationMode {
        self.kind.mode()
    }

    /// Whether this is a cable run (MODEL.md section 10) rather than a constant-tow-force run.
    pub fn is_cable(&self) -> bool {
        matches!(self.kind, ScenarioKind::Cable(_))
    }

    /// Whether this is a six-degree-of-freedom run (MODEL.md section 11).
    pub fn is_six_dof(&self) -> bool {
        matches!(self.kind, ScenarioKind::SixDof(_))
    }

    /// Whether this is a run of the pitch plane alone at a constant tow force (MODEL.md
    /// section 5): neither a cable run nor a six-degree-of-freedom run.
    pub fn is_pitch_plane(&self) -> bool {
        matches!(self.kind, ScenarioKind::PitchPlane { .. })
    }

    /// The cable run, when it is one.
    pub fn cable_run(&self) -> Option<&CableRunSpec> {
        match &self.kind {
            ScenarioKind::Cable(run) => Some(run),
            _ => None,
        }
    }

    /// The cable run, when it is one, to change.
    pub fn cable_run_mut(&mut self) -> Option<&mut CableRunSpec> {
        match &mut self.kind {
            ScenarioKind::Cable(run) => Some(run),
            _ => None,
        }
    }

    /// The six-degree-of-freedom run, when it is one.
    pub fn six_dof(&self) -> Option<&SixDofSpec> {
        match &self.kind {
            ScenarioKind::SixDof(spec) => Some(spec),
            _ => None,
        }
    }

    /// The six-degree-of-freedom run, when it is one, to change.
    pub fn six_dof_mut(&mut self) -> Option<&mut SixDofSpec> {
        match &mut self.kind {
            ScenarioKind::SixDof(spec) => Some(spec),
            _ => None,
        }
    }
}

/// What a cable run adds to a scenario (MODEL.md section 10), SI.
#[derive(Debug, Clone, PartialEq)]
pub struct CableRunSpec {
    /// The ship's tow-point heave.
    pub motion: MotionSpec,
    /// L, cable out, m.
    pub cable_length: f64,
    /// N, segments of the lumped-mass cable.
    pub segments: usize,
    /// Time before statistics start, s (< the horizon).
    pub warmup: f64,
    /// Realisations of its sea state (1 unless the motion is a sea state): the sea state's
    /// seed and the next ones, with random amplitudes when more than one
    /// ([`crate::sea::Amplitudes::Random`]), their statistics given as mean ± standard error.
    pub seeds: usize,
    /// Which cable carries the towfish: the full lumped-mass line (MODEL.md §10) or the
    /// condensed one (§10.1).
    pub cable_model: CableModel,
}

/// The cable of a cable run (`cable_model`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum CableModel {
    /// MODEL.md §10's nonlinear lumped-mass line, every node integrated.
    #[default]
    Lumped,
    /// §10.1's reduced linear cable about the steady tow (r states), the towfish nonlinear.
    Condensed,
}

impl CableModel {
    /// The word the files and `--json` use.
    pub fn as_str(self) -> &'static str {
        match self {
            CableModel::Lumped => "lumped",
            CableModel::Condensed => "condensed",
        }
    }
}

/// The ship's tow-point heave a cable run asks for.
#[derive(Debug, Clone, PartialEq)]
pub enum MotionSpec {
    /// Calm water: ζ ≡ 0.
    Calm,
    /// ζ = A cos(2π t / T): `amplitude` A m, `period` T s.
    Regular { amplitude: f64, period: f64 },
    /// The `[[sea_state]]` of this name (in `Problem.sea_states`).
    SeaState(String),
}
