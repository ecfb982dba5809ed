//! The keys of the gain search: `[tuning]` (MODEL.md sections 7, 10, 11).

/// `[tuning]`: the gain box, the constraints, the swarm, and the sea objective's and the roll
/// search's keys.
pub mod tuning {
    use super::super::Default::{Int, Real, Reals};
    use super::super::Key;
    use crate::problem::bounds::{self as b, Bound};

    pub const KP_RANGE: Key = Key::real("tuning.kp_range", b::GAIN, "deg/deg")
        .shown("K_p range", "K_p")
        .doc("`[lo, hi]` of the proportional gain searched (a positive width).");
    pub const KD_RANGE: Key = Key::real("tuning.kd_range", b::GAIN, "deg/(deg/s)")
        .shown("K_d range", "K_d")
        .doc("`[lo, hi]` of the derivative gain searched.");
    pub const KI_RANGE: Key = Key::real("tuning.ki_range", b::GAIN, "deg/(deg·s)")
        .shown("K_i range", "K_i")
        .doc("`[lo, hi]` of the integral gain searched; lo > 0 (runs start from trim).");
    pub const MIN_DAMPING_RATIO: Key = Key::real("tuning.min_damping_ratio", b::DAMPING_RATIO, "")
        .or(Real(0.3))
        .shown("minimum damping ratio", "ζ_min")
        .doc("Smallest damping ratio of the tuned loop's modes.");
    pub const DISTURBANCES_NM: Key = Key::real("tuning.disturbances_nm", b::MOMENT_NM, "N·m")
        .or(Reals(&[50.0, -50.0]))
        .shown("pitching steps", "")
        .doc("Pitching-moment steps every candidate is run with (at least one).");
    pub const INCLUDE_MAX_MARGIN: Key = Key::flag("tuning.include_max_margin", true)
        .doc("Also tune at the placement's max-margin design.");
    pub const HORIZON_S: Key = Key::real("tuning.horizon_s", b::HORIZON_S, "s")
        .unset("simulation.horizon_s")
        .shown("horizon", "")
        .doc("Length of each tuning run; a whole number of steps.");
    pub const BAND_DEG: Key = Key::real("tuning.band_deg", b::BAND_DEG, "deg")
        .unset("simulation.band_deg")
        .shown("settling band", "")
        .doc("Settling band of the tuning runs.");
    pub const PARTICLES: Key = Key::int("tuning.particles", b::PARTICLES)
        .or(Int(24))
        .doc("Particle-swarm size.");
    pub const ITERATIONS: Key = Key::int("tuning.iterations", b::ITERATIONS)
        .or(Int(25))
        .doc("Particle-swarm iterations.");
    pub const POLISH_ITERATIONS: Key = Key::int("tuning.polish_iterations", b::ITERATIONS)
        .or(Int(40))
        .doc("Nelder–Mead iterations polishing the swarm's best.");
    pub const SEED: Key = Key::int("tuning.seed", b::SEED)
        .or(Int(1))
        .doc("Swarm seed.");
    pub const CABLE_LENGTH_M: Key = Key::real("tuning.cable_length_m", b::CABLE_LENGTH_M, "m")
        .unset("each condition's cable out")
        .shown("cable out", "L")
        .doc("Sea objective: cable out of the cable runs.");
    pub const SEGMENTS: Key = Key::int("tuning.segments", b::SEGMENTS)
        .or(Int(40))
        .doc("Sea objective: segments of the lumped-mass cable.");
    pub const MAX_SETTLING_S: Key = Key::real(
        "tuning.max_settling_s",
        Bound::closed(0.0, f64::INFINITY, "s"),
        "s",
    )
    .or(Real(5.0))
    .doc("Sea objective: worst step settling time the gains may have; in (0, horizon_s].");
    pub const MAX_ELEVATOR_RATE_RMS_DEGPS: Key = Key::real(
        "tuning.max_elevator_rate_rms_degps",
        b::RATE_LIMIT_DEGPS,
        "deg/s",
    )
    .unset("no limit")
    .doc("Sea objective: largest RMS elevator rate in the sea states.");
    pub const RATE_LIMIT_SIGMAS: Key =
        Key::real("tuning.rate_limit_sigmas", Bound::closed(1.0, 10.0, ""), "")
            .unset("no check of the rate limit")
            .doc("Sea objective: the rate-limited actuators' limit over the RMS elevator rate.");
    pub const CHECK_HORIZON_S: Key = Key::real("tuning.check_horizon_s", b::HORIZON_S, "s")
        .or(Real(600.0))
        .doc("Sea objective: record length of the time-domain check.");
    pub const CHECK_WARMUP_S: Key = Key::real(
        "tuning.check_warmup_s",
        Bound::closed(0.0, f64::INFINITY, "s"),
        "s",
    )
    .or(Real(60.0))
    .doc("Sea objective: warm-up of the check before its statistics; below check_horizon_s.");
    pub const SEA_EVALUATION: Key =
        Key::choice("tuning.sea_evaluation", &["time-domain", "spectral"]).doc(
            "Sea objective: `\"time-domain\"` judges the screened spectral search's best \
             candidates on nonlinear runs on the condensed cable (MODEL.md §10.1); \
             `\"spectral\"` keeps the linearised loop's spectral RMS alone.",
        );
    pub const SEA_SEEDS: Key = Key::int("tuning.sea_seeds", b::SEEDS)
        .or(Int(4))
        .doc("Sea objective, time-domain: realisations per sea scenario (random amplitudes).");
    pub const MAX_SATURATED_FRACTION: Key = Key::real(
        "tuning.max_saturated_fraction",
        Bound::closed(0.0, 1.0, ""),
        "",
    )
    .or(Real(0.05))
    .doc(
        "Sea objective, time-domain: a run whose elevator is saturated or rate-limited more \
         than this fraction of its analysed time has departed (infeasible).",
    );
    pub const ROLL: Key = Key::flag("tuning.roll", false)
        .doc("Also tune the roll PID (MODEL.md §11; `tune-gains --roll` turns it on too).");
    pub const ROLL_KP_RANGE: Key = Key::real("tuning.roll_kp_range", b::GAIN, "deg/deg")
        .or(Reals(&[0.0, 10.0]))
        .doc("`[lo, hi]` of the roll proportional gain searched.");
    pub const ROLL_KD_RANGE: Key = Key::real("tuning.roll_kd_range", b::GAIN, "deg/(deg/s)")
        .or(Reals(&[0.0, 5.0]))
        .doc("`[lo, hi]` of the roll derivative gain searched.");
    pub const ROLL_KI_RANGE: Key = Key::real("tuning.roll_ki_range", b::GAIN, "deg/(deg·s)")
        .or(Reals(&[0.05, 20.0]))
        .doc("`[lo, hi]` of the roll integral gain searched; lo > 0.");
    pub const ROLL_DISTURBANCES_NM: Key =
        Key::real("tuning.roll_disturbances_nm", b::MOMENT_NM, "N·m")
            .or(Reals(&[20.0, -20.0]))
            .doc("Rolling-moment steps every roll candidate is run with (at least one).");
    pub const ROLL_MIN_DAMPING_RATIO: Key =
        Key::real("tuning.roll_min_damping_ratio", b::DAMPING_RATIO, "")
            .unset("min_damping_ratio")
            .doc("Smallest damping ratio of the roll loop's modes.");
    pub const ROLL_LOOP_STABLE: Key = Key::flag("tuning.roll_loop_stable", true)
        .doc("Require the linearised roll loop to be stable.");
    pub const ROLL_PARTICLES: Key = Key::int("tuning.roll_particles", b::PARTICLES)
        .or(Int(24))
        .doc("Swarm size of the roll search.");
    pub const ROLL_ITERATIONS: Key = Key::int("tuning.roll_iterations", b::ITERATIONS)
        .or(Int(25))
        .doc("Swarm iterations of the roll search.");
    pub const ROLL_POLISH_ITERATIONS: Key =
        Key::int("tuning.roll_polish_iterations", b::ITERATIONS)
            .or(Int(40))
            .doc("Nelder–Mead iterations of the roll search.");

    pub const ALL: &[&Key] = &[
        &KP_RANGE,
        &KD_RANGE,
        &KI_RANGE,
        &MIN_DAMPING_RATIO,
        &DISTURBANCES_NM,
        &INCLUDE_MAX_MARGIN,
        &HORIZON_S,
        &BAND_DEG,
        &PARTICLES,
        &ITERATIONS,
        &POLISH_ITERATIONS,
        &SEED,
        &CABLE_LENGTH_M,
        &SEGMENTS,
        &MAX_SETTLING_S,
        &MAX_ELEVATOR_RATE_RMS_DEGPS,
        &RATE_LIMIT_SIGMAS,
        &CHECK_HORIZON_S,
        &CHECK_WARMUP_S,
        &SEA_EVALUATION,
        &SEA_SEEDS,
        &MAX_SATURATED_FRACTION,
        &ROLL,
        &ROLL_KP_RANGE,
        &ROLL_KD_RANGE,
        &ROLL_KI_RANGE,
        &ROLL_DISTURBANCES_NM,
        &ROLL_MIN_DAMPING_RATIO,
        &ROLL_LOOP_STABLE,
        &ROLL_PARTICLES,
        &ROLL_ITERATIONS,
        &ROLL_POLISH_ITERATIONS,
    ];
}
