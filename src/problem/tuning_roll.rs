//! Validation of `[tuning]`'s roll keys (MODEL.md section 11): the roll gain box, the
//! rolling-moment steps, the roll-mode damping constraint and the roll search's swarm.

use super::checker::Checker;
use super::file::TuningFile;
use super::keys::tuning as K;
use super::tuning::gain_range;
use crate::model::RollTuningSpec;

/// The roll keys, checked (always, whether `roll` is on or not: `tune-gains --roll` may turn
/// the roll tune on). `min_damping_ratio` is the pitch constraint, the default of
/// `roll_min_damping_ratio`.
pub(super) fn validate_roll(
    c: &mut Checker,
    t: &TuningFile,
    min_damping_ratio: f64,
) -> RollTuningSpec {
    let returns = "the roll must return to φ_d under a held rolling moment, which needs K_iφ > 0";
    let kp = gain_range(c, &K::ROLL_KP_RANGE, &t.roll_kp_range, None);
    let kd = gain_range(c, &K::ROLL_KD_RANGE, &t.roll_kd_range, None);
    let ki = gain_range(c, &K::ROLL_KI_RANGE, &t.roll_ki_range, Some(returns));
    if t.roll_disturbances_nm.is_empty() {
        c.fail(
            K::ROLL_DISTURBANCES_NM.path,
            "[]",
            "must list at least one rolling-moment step",
        );
    }
    for (i, &m) in t.roll_disturbances_nm.iter().enumerate() {
        c.element_key(&K::ROLL_DISTURBANCES_NM, i, m);
    }
    let min_damping_ratio = t
        .roll_min_damping_ratio
        .map_or(min_damping_ratio, |z| c.key(&K::ROLL_MIN_DAMPING_RATIO, z));
    RollTuningSpec {
        enabled: t.roll,
        kp,
        kd,
        ki,
        disturbances: t.roll_disturbances_nm.clone(),
        min_damping_ratio,
        loop_stable: t.roll_loop_stable,
        particles: c.int_key(&K::ROLL_PARTICLES, t.roll_particles) as usize,
        iterations: c.int_key(&K::ROLL_ITERATIONS, t.roll_iterations) as u64,
        polish_iterations: c.int_key(&K::ROLL_POLISH_ITERATIONS, t.roll_polish_iterations) as u64,
    }
}
