//! The keys of the closed-loop runs: `[[scenario]]` and its sub-tables (its pitching-moment
//! `disturbances`, a cable run's `heave`, a 6-DOF run's lateral load steps).

/// `[[scenario]]`: a named closed-loop run; an unset key takes the problem's value or its default.
pub mod scenario {
    use super::super::Default::{Int, Real};
    use super::super::Key;
    use crate::problem::bounds as b;

    pub const POINT_X_M: Key = Key::real("scenario.point_x_m", b::POSITION_M, "m")
        .unset("the problem's design")
        .shown("towing point forward of CB", "r_cx")
        .doc("The run's towing point, forward of CB.");
    pub const CG_X_M: Key = Key::real("scenario.cg_x_m", b::POSITION_M, "m")
        .unset("the problem's design")
        .shown("CG forward of CB", "x_g")
        .doc("The run's CG, forward of CB.");
    pub const HORIZON_S: Key = Key::real("scenario.horizon_s", b::HORIZON_S, "s")
        .unset("simulation.horizon_s")
        .shown("horizon", "")
        .doc("Length of the run; a whole number of simulation.dt_s steps.");
    pub const KP: Key = Key::real("scenario.kp", b::GAIN, "deg/deg")
        .unset("controller.kp")
        .shown("proportional gain", "K_p")
        .doc("The run's pitch PID proportional gain.");
    pub const KD: Key = Key::real("scenario.kd", b::GAIN, "deg/(deg/s)")
        .unset("controller.kd")
        .shown("derivative gain", "K_d")
        .doc("The run's pitch PID derivative gain.");
    pub const KI: Key = Key::real("scenario.ki", b::GAIN, "deg/(deg·s)")
        .unset("controller.ki")
        .shown("integral gain", "K_i")
        .doc("The run's pitch PID integral gain (> 0 with initial = \"trim\").");
    pub const ANTI_WINDUP: Key = Key::flag("scenario.anti_windup", false)
        .unset("controller.anti_windup")
        .doc("Clamp the integral while the elevators are saturated.");
    pub const CABLE_LENGTH_M: Key = Key::real("scenario.cable_length_m", b::CABLE_LENGTH_M, "m")
        .unset("the condition's cable, else cable.length_m")
        .shown("cable out", "L")
        .doc("Cable run only: cable out; at most cable.max_length_m, longer than the depth.");
    pub const SEGMENTS: Key = Key::int("scenario.segments", b::SEGMENTS)
        .or(Int(super::super::tuning::SEGMENTS.int_default()))
        .shown("cable segments", "")
        .doc("Cable run only: segments of the lumped-mass cable.");
    pub const WARMUP_S: Key = Key::real("scenario.warmup_s", super::NOT_NEGATIVE_S, "s")
        .or(Real(60.0))
        .shown("warm-up", "")
        .doc("Cable run only: time before the statistics start; below horizon_s.");
    pub const SEEDS: Key = Key::int("scenario.seeds", b::SEEDS)
        .or(Int(1))
        .shown("sea realisations", "")
        .doc(
            "Cable run in a sea_state only: realisations (seeds seed, seed + 1, …, random \
             amplitudes when > 1); statistics as mean ± standard error.",
        );
    pub const CABLE_MODEL: Key = Key::choice("scenario.cable_model", &["lumped", "condensed"])
        .shown("cable model", "")
        .doc(
            "Cable run only: `\"lumped\"` the nonlinear lumped-mass line (MODEL.md §10), \
             `\"condensed\"` its reduction about the steady tow (§10.1, r states, ~30× faster).",
        );
    pub const INITIAL_ROLL_DEG: Key =
        Key::real("scenario.initial_roll_deg", b::ROLL_ANGLE_DEG, "deg")
            .or(Real(0.0))
            .shown("initial roll", "φ₀")
            .doc("6-DOF run only: initial roll (starboard down positive).");
    pub const INITIAL_YAW_DEG: Key = Key::real("scenario.initial_yaw_deg", b::YAW_ANGLE_DEG, "deg")
        .or(Real(0.0))
        .shown("initial yaw", "ψ₀")
        .doc("6-DOF run only: initial yaw.");
    pub const INITIAL_ROLL_RATE_DEGPS: Key = Key::real(
        "scenario.initial_roll_rate_degps",
        b::ANGULAR_RATE_DEGPS,
        "deg/s",
    )
    .or(Real(0.0))
    .shown("initial roll rate", "p₀")
    .doc("6-DOF run only: initial roll rate.");
    pub const INITIAL_YAW_RATE_DEGPS: Key = Key::real(
        "scenario.initial_yaw_rate_degps",
        b::ANGULAR_RATE_DEGPS,
        "deg/s",
    )
    .or(Real(0.0))
    .shown("initial yaw rate", "r₀")
    .doc("6-DOF run only: initial yaw rate.");
    pub const INITIAL_SWAY_MPS: Key = Key::real("scenario.initial_sway_mps", b::SWAY_MPS, "m/s")
        .or(Real(0.0))
        .shown("initial sway", "v₀")
        .doc("6-DOF run only: initial sway velocity.");
    pub const ROLL_TARGET_DEG: Key =
        Key::real("scenario.roll_target_deg", b::ROLL_TARGET_DEG, "deg")
            .or(Real(0.0))
            .shown("roll target", "φ_d")
            .doc("6-DOF run only: the roll the roll PID holds.");
    pub const ROLL_KP: Key = Key::real("scenario.roll_kp", b::GAIN, "deg/deg")
        .unset("controller.roll_kp")
        .shown("roll proportional gain", "K_p,φ")
        .doc("6-DOF run only: the run's roll PID proportional gain.");
    pub const ROLL_KD: Key = Key::real("scenario.roll_kd", b::GAIN, "deg/(deg/s)")
        .unset("controller.roll_kd")
        .shown("roll derivative gain", "K_d,φ")
        .doc("6-DOF run only: the run's roll PID derivative gain.");
    pub const ROLL_KI: Key = Key::real("scenario.roll_ki", b::GAIN, "deg/(deg·s)")
        .unset("controller.roll_ki")
        .shown("roll integral gain", "K_i,φ")
        .doc("6-DOF run only: the run's roll PID integral gain.");

    pub const ALL: &[&Key] = &[
        &POINT_X_M,
        &CG_X_M,
        &HORIZON_S,
        &KP,
        &KD,
        &KI,
        &ANTI_WINDUP,
        &CABLE_LENGTH_M,
        &SEGMENTS,
        &WARMUP_S,
        &SEEDS,
        &CABLE_MODEL,
        &INITIAL_ROLL_DEG,
        &INITIAL_YAW_DEG,
        &INITIAL_ROLL_RATE_DEGPS,
        &INITIAL_YAW_RATE_DEGPS,
        &INITIAL_SWAY_MPS,
        &ROLL_TARGET_DEG,
        &ROLL_KP,
        &ROLL_KD,
        &ROLL_KI,
    ];
}

/// A time from the run's start; the check that it is below the horizon names horizon_s.
const NOT_NEGATIVE_S: crate::problem::bounds::Bound =
    crate::problem::bounds::Bound::closed(0.0, f64::INFINITY, "s");

/// The start of a load step (0 when unset); below its scenario's horizon_s.
const fn start_s(path: &'static str) -> super::Key {
    super::Key::real(path, NOT_NEGATIVE_S, "s")
        .or(super::Default::Real(0.0))
        .shown("step start", "")
        .doc("When the step starts; below horizon_s.")
}

/// `[[scenario.disturbances]]`: pitching-moment steps (unset list: the condition's
/// disturbance_nm as a step at t = 0).
pub mod disturbances {
    use super::super::Key;
    use crate::problem::bounds as b;

    pub const MOMENT_NM: Key = Key::real("scenario.disturbances.moment_nm", b::MOMENT_NM, "N·m")
        .shown("pitching disturbance", "M_d")
        .doc("Pitching moment of the step (nose-up positive).");
    pub const START_S: Key = super::start_s("scenario.disturbances.start_s");

    pub const ALL: &[&Key] = &[&MOMENT_NM, &START_S];
}

/// `[scenario.heave]`: a cable run's regular heave of the ship's tow point (neither it nor
/// `sea_state`: calm water).
pub mod heave {
    use super::super::Key;
    use crate::problem::bounds as b;

    pub const AMPLITUDE_M: Key = Key::real("scenario.heave.amplitude_m", b::HEAVE_AMPLITUDE_M, "m")
        .shown("heave amplitude", "")
        .doc("Amplitude of the tow point's sinusoidal heave.");
    pub const PERIOD_S: Key = Key::real("scenario.heave.period_s", b::WAVE_PERIOD_S, "s")
        .shown("heave period", "")
        .doc("Period of the heave.");

    pub const ALL: &[&Key] = &[&AMPLITUDE_M, &PERIOD_S];
}

/// `[[scenario.roll_moments]]`: a 6-DOF run's rolling-moment steps (body x).
pub mod roll_moments {
    use super::super::Key;
    use crate::problem::bounds as b;

    pub const MOMENT_NM: Key = Key::real("scenario.roll_moments.moment_nm", b::MOMENT_NM, "N·m")
        .shown("rolling moment", "")
        .doc("Rolling moment of the step (starboard down positive).");
    pub const START_S: Key = super::start_s("scenario.roll_moments.start_s");

    pub const ALL: &[&Key] = &[&MOMENT_NM, &START_S];
}

/// `[[scenario.yaw_moments]]`: a 6-DOF run's yawing-moment steps (body z).
pub mod yaw_moments {
    use super::super::Key;
    use crate::problem::bounds as b;

    pub const MOMENT_NM: Key = Key::real("scenario.yaw_moments.moment_nm", b::MOMENT_NM, "N·m")
        .shown("yawing moment", "")
        .doc("Yawing moment of the step (nose to starboard positive).");
    pub const START_S: Key = super::start_s("scenario.yaw_moments.start_s");

    pub const ALL: &[&Key] = &[&MOMENT_NM, &START_S];
}

/// `[[scenario.side_forces]]`: a 6-DOF run's side-force steps (body y, to starboard).
pub mod side_forces {
    use super::super::Key;
    use crate::problem::bounds as b;

    pub const FORCE_N: Key = Key::real("scenario.side_forces.force_n", b::SIDE_FORCE_N, "N")
        .shown("side force", "")
        .doc("Side force of the step (to starboard positive).");
    pub const START_S: Key = super::start_s("scenario.side_forces.start_s");

    pub const ALL: &[&Key] = &[&FORCE_N, &START_S];
}
