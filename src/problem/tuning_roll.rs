//! Validation of `[tuning]`'s roll keys (MODEL.md section 11): the roll gain box, the
//! rolling-moment steps, the roll-mode damping constraint and the roll search's swarm, through
//! the same checks as the pitch loop's keys (`roll_` before each name).

use super::checker::Checker;
use super::file::TuningFile;
use super::keys::tuning as K;
use super::tuning::{ROLL_KEYS, gain_box, load_steps, swarm};
use crate::model::RollTuningSpec;

/// The roll keys, checked (always, whether `roll` is on or not: `tune-gains --roll` may turn
/// the roll tune on). `min_damping_ratio` is the pitch constraint, the default of
/// `roll_min_damping_ratio`.
pub(super) fn validate_roll(
    c: &mut Checker,
    t: &TuningFile,
    min_damping_ratio: f64,
) -> RollTuningSpec {
    let [kp, kd, ki] = gain_box(
        c,
        &ROLL_KEYS,
        [&t.roll_kp_range, &t.roll_kd_range, &t.roll_ki_range],
        "the roll must return to φ_d under a held rolling moment, which needs K_iφ > 0",
    );
    load_steps(c, &ROLL_KEYS, &t.roll_disturbances_nm, "rolling-moment step");
    let min_damping_ratio = t
        .roll_min_damping_ratio
        .map_or(min_damping_ratio, |z| c.key(&K::ROLL_MIN_DAMPING_RATIO, z));
    let swarm = swarm(
        c,
        &ROLL_KEYS,
        [
            t.roll_particles,
            t.roll_iterations,
            t.roll_polish_iterations,
        ],
    );
    RollTuningSpec {
        enabled: t.roll,
        kp,
        kd,
        ki,
        disturbances: t.roll_disturbances_nm.clone(),
        min_damping_ratio,
        loop_stable: t.roll_loop_stable,
        particles: swarm.particles,
        iterations: swarm.iterations,
        polish_iterations: swarm.polish_iterations,
    }
}
