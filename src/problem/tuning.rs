//! Validation of `[tuning]`: gain bounds, constraints and the robust scenario set.

use super::NamedPoint;
use super::file::{ModeFile, TuningFile};
use super::validate::{Checker, validate_actuator};
use crate::model::*;

pub(super) fn validate_tuning(
    c: &mut Checker,
    t: &TuningFile,
    envelope: &[OperatingCondition],
    points: &[NamedPoint],
    sim: &SimulationDefaults,
) -> TuningSpec {
    let mut gain = |key: &str, r: [f64; 2], positive_lo: bool| {
        let i = c.interval(&format!("tuning.{key}"), r);
        if positive_lo && i.lo.is_finite() && i.lo <= 0.0 {
            c.fail(
                format!("tuning.{key}[0]"),
                i.lo,
                "must be > 0 (runs start from trim, which needs K_i > 0)",
            );
        } else if i.lo.is_finite() && i.lo < 0.0 {
            c.fail(format!("tuning.{key}[0]"), i.lo, "must be >= 0");
        }
        if i.lo.is_finite() && i.hi.is_finite() && i.lo == i.hi {
            c.fail(
                format!("tuning.{key}"),
                format!("[{}, {}]", i.lo, i.hi),
                "must have a positive width",
            );
        }
        i
    };
    let kp = gain("kp_range", t.kp_range, false);
    let kd = gain("kd_range", t.kd_range, false);
    let ki = gain("ki_range", t.ki_range, true);
    let min_damping_ratio = c.check(
        "tuning.min_damping_ratio",
        t.min_damping_ratio,
        |z| (0.0..=1.0).contains(&z),
        "must be in [0, 1]",
    );
    if t.disturbances_nm.is_empty() {
        c.fail(
            "tuning.disturbances_nm",
            "[]",
            "must list at least one disturbance",
        );
    }
    for (i, &m) in t.disturbances_nm.iter().enumerate() {
        c.finite(&format!("tuning.disturbances_nm[{i}]"), m);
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
                let key = format!("tuning.actuator[{i}]");
                let file = super::file::ActuatorFile {
                    time_constant_s: a.time_constant_s,
                    rate_limit_degps: a.rate_limit_degps,
                };
                let actuator = validate_actuator(c, &key, &file);
                if actuator.rate_limit.is_some() && actuator.time_constant.is_none() {
                    c.fail(
                        format!("{key}.rate_limit_degps"),
                        a.rate_limit_degps.unwrap_or_default(),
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
    let count = |c: &mut Checker, key: &str, v: i64, min: i64| {
        if v < min {
            c.fail(format!("tuning.{key}"), v, &format!("must be >= {min}"));
        }
        v.max(min) as u64
    };
    let horizon = t
        .horizon_s
        .map_or(sim.horizon, |h| c.positive("tuning.horizon_s", h));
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
        },
        horizon,
        band: t
            .band_deg
            .map_or(sim.band, |b| c.positive("tuning.band_deg", b).to_radians()),
        particles: count(c, "particles", t.particles, 2) as usize,
        iterations: count(c, "iterations", t.iterations, 0),
        polish_iterations: count(c, "polish_iterations", t.polish_iterations, 0),
        seed: count(c, "seed", t.seed, 0),
    }
}
