//! Physical plausibility bounds of the numeric problem-file keys, the intervals the key
//! declarations of [`super::keys`] share (every position takes [`POSITION_M`]). The validator
//! checks file values against a key's bound, and the CLI checks its overriding flags against
//! the same constants. They are generous — a towfish of a few kilograms to a ship-sized
//! body of 10,000 t — and exist so that a mistyped exponent is bad input naming its key
//! rather than a 300-digit table, a solver failure or a NaN state. Quantities that divide or
//! scale others (speed, the upward tow force, areas, slopes) have a positive lower end too,
//! so 1e-300 cannot underflow a capacity to zero. The key reference of `docs/problem-file.md`,
//! generated from the declarations, lists each key's.

/// An interval a value must lie in, with the unit for messages (`(0, 50] m/s`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Bound {
    pub lo: f64,
    /// `lo` itself is excluded.
    pub lo_open: bool,
    pub hi: f64,
    /// `hi` itself is excluded.
    pub hi_open: bool,
    /// Unit shown after the interval ("" for dimensionless).
    pub unit: &'static str,
    /// Why the interval is what it is, when that is not obvious (shown in parentheses).
    pub note: &'static str,
}

impl Bound {
    /// [lo, hi].
    pub const fn closed(lo: f64, hi: f64, unit: &'static str) -> Self {
        Self {
            lo,
            lo_open: false,
            hi,
            hi_open: false,
            unit,
            note: "",
        }
    }

    /// The same interval with a note for messages.
    pub const fn because(self, note: &'static str) -> Self {
        Self { note, ..self }
    }

    /// Whether `v` lies inside (false for NaN).
    pub fn contains(&self, v: f64) -> bool {
        let above_lo = if self.lo_open {
            v > self.lo
        } else {
            v >= self.lo
        };
        let below_hi = if self.hi_open {
            v < self.hi
        } else {
            v <= self.hi
        };
        above_lo && below_hi
    }

    /// `Ok(v)` when `v` is finite and inside, else the reason (`must be in (0, 50] m/s`).
    pub fn check(&self, v: f64) -> Result<f64, String> {
        if !v.is_finite() {
            Err("must be a finite number".into())
        } else if !self.contains(v) {
            Err(format!("must be in {self}"))
        } else {
            Ok(v)
        }
    }
}

impl std::fmt::Display for Bound {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "{}{}, {}{}",
            if self.lo_open { '(' } else { '[' },
            Num(self.lo),
            Num(self.hi),
            if self.hi_open { ')' } else { ']' }
        )?;
        if !self.unit.is_empty() {
            write!(f, " {}", self.unit)?;
        }
        if !self.note.is_empty() {
            write!(f, " ({})", self.note)?;
        }
        Ok(())
    }
}

/// A number as messages show it: plain where that is short (`0.025`, `-3`, `1500`), with an
/// exponent otherwise (`1e300`, `1e-6`), so no message carries a 300-digit number.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Num(pub f64);

impl std::fmt::Display for Num {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let a = self.0.abs();
        if a == 0.0 || !a.is_finite() || (1e-4..1e6).contains(&a) {
            write!(f, "{}", self.0)
        } else {
            write!(f, "{:e}", self.0)
        }
    }
}

const SIGN: &str = "SNAME sign convention: it opposes motion";

/// Any position relative to CB (towing point, CG, their ranges, design points), m.
pub const POSITION_M: Bound = Bound::closed(-100.0, 100.0, "m");
/// Informational hull length and diameter, m.
pub const HULL_SIZE_M: Bound = Bound::closed(1e-3, 1000.0, "m");
/// Elevator lever arm l_e (aft of CB), m.
pub const LEVER_ARM_M: Bound = Bound::closed(1e-3, 100.0, "m");
/// The elevators' lateral offset y_e and the fins' lever arm l_v, m (0 allowed: no roll
/// authority, fins at CB).
pub const ARM_OR_ZERO_M: Bound = Bound::closed(0.0, 100.0, "m");
/// Vehicle mass m, kg (100 g to 10,000 t).
pub const MASS_KG: Bound = Bound::closed(0.1, 1e7, "kg");
/// Inertias I_x, I_y, I_z about CO, kg·m².
pub const INERTIA_KGM2: Bound = Bound::closed(1e-6, 1e12, "kg m^2");
/// Added mass in surge, sway and heave, X_u̇, Y_v̇ and Z_ẇ, kg.
pub const ADDED_MASS_KG: Bound = Bound::closed(-1e8, 0.0, "kg").because(SIGN);
/// Added roll, pitch and yaw inertia K_ṗ, M_q̇ and N_ṙ, kg·m².
pub const ADDED_INERTIA_KGM2: Bound = Bound::closed(-1e12, 0.0, "kg m^2").because(SIGN);
/// Linear damping in surge, sway and heave, X_u, Y_v and Z_w, kg/s.
pub const DAMPING_KGPS: Bound = Bound::closed(-1e8, 0.0, "kg/s").because(SIGN);
/// Linear pitch damping M_q, and roll and yaw damping K_p and N_r, kg·m²/s.
pub const PITCH_DAMPING_KGM2PS: Bound = Bound::closed(-1e12, 0.0, "kg m^2/s").because(SIGN);
/// Quadratic damping in surge, sway and heave, X_|u|u, Y_|v|v and Z_|w|w, kg/m.
pub const QUAD_DAMPING_KGPM: Bound = Bound::closed(-1e8, 0.0, "kg/m").because(SIGN);
/// Quadratic pitch damping M_|q|q, and roll and yaw K_|p|p and N_|r|r, kg·m².
pub const QUAD_PITCH_DAMPING_KGM2: Bound = Bound::closed(-1e12, 0.0, "kg m^2").because(SIGN);
/// Weight W and the upward tow force f_cz, N.
pub const FORCE_N: Bound = Bound::closed(1e-3, 1e8, "N");
/// Buoyancy B and the forward tow force f_cx, N (zero allowed).
pub const FORCE_OR_ZERO_N: Bound = Bound::closed(0.0, 1e8, "N");
/// Water density ρ, kg/m³ (fresh water to heavy brine, with room).
pub const DENSITY_KGPM3: Bound = Bound::closed(500.0, 2000.0, "kg/m^3");
/// Tow speed u₀ and condition speeds, m/s (below 0.1 m/s, 0.2 kn, the body drifts).
pub const SPEED_MPS: Bound = Bound::closed(0.1, 50.0, "m/s");
/// Area of one elevator, m² (1 mm² up).
pub const AREA_M2: Bound = Bound::closed(1e-6, 100.0, "m^2");
/// Total area of the vertical tail fins s_v, m² (0: no fins).
pub const AREA_OR_ZERO_M2: Bound = Bound::closed(0.0, 100.0, "m^2");
/// Elevator lift slope C_Lδ, 1/deg (thin-aerofoil theory gives about 0.11).
pub const LIFT_SLOPE_PER_DEG: Bound = Bound::closed(1e-4, 1.0, "1/deg");
/// Elevator drag slope C_Dδ, 1/deg.
pub const DRAG_SLOPE_PER_DEG: Bound = Bound::closed(0.0, 1.0, "1/deg");
/// Elevator deflection limit δ_max, deg.
pub const MAX_DEFLECTION_DEG: Bound = Bound::closed(0.1, 90.0, "deg");
/// Roll-control reserve δ_a,res, deg (and below δ_max, checked against the file's value).
pub const ROLL_RESERVE_DEG: Bound = Bound::closed(0.0, 90.0, "deg");
/// Number of elevators.
pub const ELEVATOR_COUNT: (i64, i64) = (1, 100);
/// Elevator chord (sets the Reynolds number with a foil table).
pub const CHORD_M: Bound = Bound::closed(1e-3, 100.0, "m");
/// Effective aspect ratio of the finite-span transform.
pub const ASPECT_RATIO: Bound = Bound::closed(0.1, 100.0, "");
/// Span efficiency of the finite-span transform.
pub const SPAN_EFFICIENCY: Bound = Bound::closed(0.1, 1.0, "");
/// Kinematic viscosity of the water (sea water 1.19e-6 at 15 °C; fresh water at 0–40 °C
/// spans 1.8e-6–0.66e-6).
pub const KINEMATIC_VISCOSITY_M2PS: Bound = Bound::closed(1e-7, 1e-4, "m^2/s");
/// PID gains K_p, K_d, K_i (deg/deg, deg/(deg/s), deg/(deg·s)), in files and in
/// `simulate --kp/--kd/--ki`; tuning ranges lie inside. The roll PID's gains too.
pub const GAIN: Bound = Bound::closed(0.0, 1e4, "");
/// Actuator lag T_a, s (not below the smallest step).
pub const TIME_CONSTANT_S: Bound = Bound::closed(1e-6, 1e4, "s");
/// Actuator rate limit, deg/s.
pub const RATE_LIMIT_DEGPS: Bound = Bound::closed(1e-3, 1e6, "deg/s");
/// Moment disturbances (pitching, and a 6-DOF run's rolling and yawing), N·m: the order of the largest elevator capacity the other
/// bounds allow, so a disturbance no design can hold is still an answer (infeasible).
pub const MOMENT_NM: Bound = Bound::closed(-1e15, 1e15, "N·m");
/// Required margin and second-stage tolerance, N·m.
pub const MOMENT_OR_ZERO_NM: Bound = Bound::closed(0.0, 1e15, "N·m");
/// Pitch target θ_d, deg.
pub const PITCH_TARGET_DEG: Bound = Bound {
    lo_open: true,
    hi_open: true,
    ..Bound::closed(-45.0, 45.0, "deg")
};
/// A 6-DOF run's initial roll φ₀, deg (past ±90° the towfish is upside down).
pub const ROLL_ANGLE_DEG: Bound = Bound {
    lo_open: true,
    hi_open: true,
    ..Bound::closed(-90.0, 90.0, "deg")
};
/// A 6-DOF run's roll target φ_d, deg.
pub const ROLL_TARGET_DEG: Bound = Bound {
    lo_open: true,
    hi_open: true,
    ..Bound::closed(-45.0, 45.0, "deg")
};
/// A 6-DOF run's initial yaw ψ₀, deg.
pub const YAW_ANGLE_DEG: Bound = Bound::closed(-360.0, 360.0, "deg");
/// A 6-DOF run's initial roll and yaw rates p₀, r₀, deg/s.
pub const ANGULAR_RATE_DEGPS: Bound = Bound::closed(-1e4, 1e4, "deg/s");
/// A 6-DOF run's initial sway v₀, m/s (the tow speed's bound, either way).
pub const SWAY_MPS: Bound = Bound::closed(-50.0, 50.0, "m/s");
/// A 6-DOF run's side-force steps (body y), N (either way).
pub const SIDE_FORCE_N: Bound = Bound::closed(-1e8, 1e8, "N");
/// Cable diameter d, m.
pub const CABLE_DIAMETER_M: Bound = Bound::closed(1e-4, 1.0, "m");
/// Cable weight in water w, N/m (positive: the cable sinks; MODEL.md section 9 needs it).
pub const CABLE_WEIGHT_NPM: Bound = Bound::closed(1e-4, 1e5, "N/m");
/// Cable mass per length, kg/m.
pub const CABLE_MASS_KGPM: Bound = Bound::closed(1e-5, 1e4, "kg/m");
/// Cable drag coefficients C_n (on d) and C_t (on π d).
pub const CABLE_DRAG_COEFFICIENT: Bound = Bound::closed(0.0, 10.0, "");
/// Cable axial stiffness EA, N (1 kN up: a thin synthetic line; below it a towed cable would
/// stretch by many times its length).
pub const AXIAL_STIFFNESS_N: Bound = Bound::closed(1e3, 1e12, "N");
/// Cable lengths (cable out, the winch's, `--length`), m; 100 km is the longest any search
/// considers.
pub const CABLE_LENGTH_M: Bound = Bound::closed(1e-3, crate::cable::LENGTH_LIMIT_M, "m");
/// Towing depths (`depth_m`, `--depth`), m.
pub const DEPTH_M: Bound = Bound::closed(1e-3, crate::cable::LENGTH_LIMIT_M, "m");
/// Cable breaking load, N.
pub const BREAKING_LOAD_N: Bound = Bound::closed(1e-3, 1e10, "N");
/// Integration step dt, s.
pub const DT_S: Bound = Bound::closed(1e-6, 100.0, "s");
/// Scenario and tuning horizons, s (about 11.6 days).
pub const HORIZON_S: Bound = Bound::closed(1e-6, 1e6, "s");
/// Settling band on |θ − θ_d|, deg.
pub const BAND_DEG: Bound = Bound::closed(1e-6, 45.0, "deg");
/// Minimum damping ratio of the tuned loop.
pub const DAMPING_RATIO: Bound = Bound::closed(0.0, 1.0, "");
/// Particle-swarm size.
pub const PARTICLES: (i64, i64) = (2, 10_000);
/// Particle-swarm and Nelder–Mead iterations.
pub const ITERATIONS: (i64, i64) = (0, 100_000);
/// Swarm seed (any non-negative 64-bit integer a file can hold).
pub const SEED: (i64, i64) = (0, i64::MAX);
/// Cable transverse added-mass coefficient C_a (MODEL.md section 10).
pub const ADDED_MASS_COEFFICIENT: Bound = Bound::closed(0.0, 10.0, "");
/// Cable axial damping B, N·s.
pub const AXIAL_DAMPING_NS: Bound = Bound::closed(0.0, 1e12, "N s");
/// Damping ratio of a cable segment's axial mode (1: critical).
pub const AXIAL_DAMPING_RATIO: Bound = Bound::closed(0.0, 10.0, "");
/// Significant wave height H_s, m (positive; 30 m is beyond any recorded sea).
pub const SIGNIFICANT_HEIGHT_M: Bound = Bound::closed(1e-3, 30.0, "m");
/// Wave periods: the peak period T_p and a regular heave's period, s.
pub const WAVE_PERIOD_S: Bound = Bound::closed(0.1, 100.0, "s");
/// JONSWAP peak factor γ (1: Pierson–Moskowitz; DNV-RP-C205 uses 1 to 7).
pub const JONSWAP_GAMMA: Bound = Bound::closed(1.0, 10.0, "");
/// Wave heading β relative to the ship's course, deg (180: head seas).
pub const HEADING_DEG: Bound = Bound::closed(-360.0, 360.0, "deg");
/// Wave components of a sea state: from 40 the bins hold ≥ 99.5 % of the variance
/// ([`crate::sea::SeaState::frequencies`]).
pub const SEA_COMPONENTS: (i64, i64) = (40, 10_000);
/// Frequencies of an RAO table, rad/s.
pub const RAO_FREQUENCY_RADPS: Bound = Bound::closed(0.0, 1000.0, "rad/s");
/// Gains of an RAO table, m/m.
pub const RAO_GAIN: Bound = Bound::closed(0.0, 100.0, "");
/// A regular heave's amplitude, m (0: calm).
pub const HEAVE_AMPLITUDE_M: Bound = Bound::closed(0.0, 30.0, "m");
/// Segments of a cable run's lumped-mass cable.
pub const SEGMENTS: (i64, i64) = (2, 1000);
/// A required settling time, s.
pub const REQUIRED_TIME_S: Bound = Bound {
    lo_open: true,
    ..Bound::closed(0.0, 1e6, "s")
};
/// A required pitch or heel limit (RMS or peak), deg.
pub const REQUIRED_ANGLE_DEG: Bound = Bound {
    lo_open: true,
    ..Bound::closed(0.0, 90.0, "deg")
};
/// A required RMS elevator rate, deg/s.
pub const REQUIRED_RATE_DEGPS: Bound = Bound {
    lo_open: true,
    ..Bound::closed(0.0, 1e6, "deg/s")
};
/// A required cable safety factor (breaking load over the largest top tension).
pub const SAFETY_FACTOR: Bound = Bound {
    lo_open: true,
    ..Bound::closed(1.0, 1e3, "")
};
/// Sea realisations the sea requirements are judged over.
pub const SEEDS: (i64, i64) = (1, 64);
