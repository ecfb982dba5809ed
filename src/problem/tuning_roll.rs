//! Validation of `[tuning]`'s roll keys (MODEL.md section 11): the roll gain box, the
//! rolling-moment steps, the roll-mode damping constraint and the roll search's swarm.

use super::bounds as b;
use super::checker::Checker;
use super::file::TuningFile;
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
    let kp = gain_range(c, "roll_kp_range", &t.roll_kp_range, None);
    let kd = gain_range(c, "roll_kd_range", &t.roll_kd_range, None);
    let ki = gain_range(c, "roll_ki_range", &t.roll_ki_range, Some(returns));
    if t.roll_disturbances_nm.is_empty() {
        c.fail(
            "tuning.roll_disturbances_nm",
            "[]",
            "must list at least one rolling-moment step",
        );
    }
    for (i, &m) in t.roll_disturbances_nm.iter().enumerate() {
        c.bounded(
            &format!("tuning.roll_disturbances_nm[{i}]"),
            m,
            &b::MOMENT_NM,
        );
    }
    let min_damping_ratio = t.roll_min_damping_ratio.map_or(min_damping_ratio, |z| {
        c.bounded("tuning.roll_min_damping_ratio", z, &b::DAMPING_RATIO)
    });
    RollTuningSpec {
        enabled: t.roll,
        kp,
        kd,
        ki,
        disturbances: t.roll_disturbances_nm.clone(),
        min_damping_ratio,
        loop_stable: t.roll_loop_stable,
        particles: c.integer("tuning.roll_particles", t.roll_particles, b::PARTICLES) as usize,
        iterations: c.integer("tuning.roll_iterations", t.roll_iterations, b::ITERATIONS) as u64,
        polish_iterations: c.integer(
            "tuning.roll_polish_iterations",
            t.roll_polish_iterations,
            b::ITERATIONS,
        ) as u64,
    }
}
