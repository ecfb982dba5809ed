//! Validation of `[tuning]`: gain bounds, constraints and the robust scenario set.

use super::NamedPoint;
use super::bounds::{self as b, Num};
use super::checker::Checker;
use super::file::{ModeFile, TuningFile};
use super::validate::validate_actuator;
use crate::model::*;

pub(super) fn validate_tuning(
    c: &mut Checker,
    t: &TuningFile,
    envelope: &[OperatingCondition],
    points: &[NamedPoint],
    sim: &SimulationDefaults,
) -> TuningSpec {
    let mut gain = |key: &str, r: &[f64], positive_lo: bool| {
        let i = c.interval(&format!("tuning.{key}"), r, &b::GAIN);
        if positive_lo && i.lo.is_finite() && i.lo <= 0.0 {
            c.fail(
                format!("tuning.{key}[0]"),
                Num(i.lo),
                "must be > 0 (runs start from trim, which needs K_i > 0)",
            );
        }
        if i.lo.is_finite() && i.hi.is_finite() && i.lo == i.hi {
            c.fail(
                format!("tuning.{key}"),
                format!("[{}, {}]", Num(i.lo), Num(i.hi)),
                "must have a positive width",
            );
        }
        i
    };
    let kp = gain("kp_range", &t.kp_range, false);
    let kd = gain("kd_range", &t.kd_range, false);
    let ki = gain("ki_range", &t.ki_range, true);
    let min_damping_ratio = c.bounded(
        "tuning.min_damping_ratio",
        t.min_damping_ratio,
        &b::DAMPING_RATIO,
    );
    if t.disturbances_nm.is_empty() {
        c.fail(
            "tuning.disturbances_nm",
            "[]",
            "must list at least one disturbance",
        );
    }
    for (i, &m) in t.disturbances_nm.iter().enumerate() {
        c.bounded(&format!("tuning.disturbances_nm[{i}]"), m, &b::MOMENT_NM);
    }
    for (i, name) in t.points.iter().enumerate() {
        if !points.iter().any(|p| &p.name == name) {
            c.fail(
                format!("tuning.points[{i}]"),
                format!("{name:?}"),
                "names no [[point]]",
            );
        }
    }
    for (i, name) in t.conditions.iter().enumerate() {
        if !envelope.iter().any(|k| &k.name == name) {
            c.fail(
                format!("tuning.conditions[{i}]"),
                format!("{name:?}"),
                "names no [[envelope]] condition",
            );
        }
    }
    if !t.include_max_margin && t.points.is_empty() {
        c.fail(
            "tuning.points",
            "[]",
            "no design to tune for (set include_max_margin or name points)",
        );
    }
    let actuators = if t.actuator.is_empty() {
        vec![ActuatorVariant {
            name: "ideal".into(),
            actuator: Actuator::default(),
        }]
    } else {
        t.actuator
            .iter()
            .enumerate()
            .map(|(i, a)| {
                let key = super::checker::entry_key("tuning.actuator", i, &a.name);
                let file = super::file::ActuatorFile {
                    time_constant_s: a.time_constant_s,
                    rate_limit_degps: a.rate_limit_degps,
                };
                let actuator = validate_actuator(c, &key, &file);
                if actuator.rate_limit.is_some() && actuator.time_constant.is_none() {
                    c.fail(
                        format!("{key}.rate_limit_degps"),
                        super::bounds::Num(a.rate_limit_degps.unwrap_or_default()),
                        "needs time_constant_s",
                    );
                }
                ActuatorVariant {
                    name: a.name.clone(),
                    actuator,
                }
            })
            .collect()
    };
    let horizon = t.horizon_s.map_or(sim.horizon, |h| {
        c.bounded("tuning.horizon_s", h, &b::HORIZON_S)
    });
    c.whole_steps("tuning.horizon_s", horizon, sim.dt);
    TuningSpec {
        kp,
        kd,
        ki,
        min_damping_ratio,
        disturbances: t.disturbances_nm.clone(),
        include_max_margin: t.include_max_margin,
        points: t.points.clone(),
        conditions: if t.conditions.is_empty() {
            vec![envelope[0].name.clone()]
        } else {
            t.conditions.clone()
        },
        actuators,
        mode: match t.mode {
            ModeFile::Held => TranslationMode::Held,
            ModeFile::Heave => TranslationMode::Heave,
            ModeFile::Free => TranslationMode::Free,
            ModeFile::Cable => {
                c.fail(
                    "tuning.mode",
                    "\"cable\"",
                    "tuning runs the constant-tow-force modes only (held, heave, free)",
                );
                TranslationMode::Free
            }
        },
        horizon,
        band: t.band_deg.map_or(sim.band, |x| {
            c.bounded("tuning.band_deg", x, &b::BAND_DEG).to_radians()
        }),
        particles: c.integer("tuning.particles", t.particles, b::PARTICLES) as usize,
        iterations: c.integer("tuning.iterations", t.iterations, b::ITERATIONS) as u64,
        polish_iterations: c.integer(
            "tuning.polish_iterations",
            t.polish_iterations,
            b::ITERATIONS,
        ) as u64,
        seed: c.integer("tuning.seed", t.seed, b::SEED) as u64,
    }
}
