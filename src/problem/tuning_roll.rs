//! Validation of `[tuning]`'s roll keys (MODEL.md section 11): the roll gain box, the
//! rolling-moment steps, the roll-mode damping constraint and the roll search's swarm. They are
//! written flat in `[tuning]` (`roll = true`, `roll_kp_range = …`) or as a `[tuning.roll]` table
//! (`enabled = true`, `kp_range = …`), or both, one spelling per key.

use serde::Deserialize;

use super::checker::Checker;
use super::file::{TuningFile, d};
use super::keys::{Key, tuning as K};
use super::tuning::{ROLL_KEYS, gain_box, load_steps, swarm};
use crate::model::RollTuningSpec;

/// `[tuning] roll`: the flag `roll = true | false` or the table `[tuning.roll]`.
#[derive(Debug)]
pub enum RollKey {
    Flag(bool),
    Table(RollTableFile),
}

impl Default for RollKey {
    fn default() -> Self {
        RollKey::Flag(d::roll())
    }
}

impl<'de> Deserialize<'de> for RollKey {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct Either;
        impl<'de> serde::de::Visitor<'de> for Either {
            type Value = RollKey;
            fn expecting(&self, out: &mut std::fmt::Formatter) -> std::fmt::Result {
                out.write_str("a boolean or a [tuning.roll] table")
            }
            fn visit_bool<E>(self, v: bool) -> Result<RollKey, E> {
                Ok(RollKey::Flag(v))
            }
            fn visit_map<A: serde::de::MapAccess<'de>>(self, m: A) -> Result<RollKey, A::Error> {
                let table = serde::de::value::MapAccessDeserializer::new(m);
                RollTableFile::deserialize(table).map(RollKey::Table)
            }
        }
        d.deserialize_any(Either)
    }
}

/// `[tuning.roll]`: the roll keys without their `roll_` prefix (`enabled` is the flat `roll`).
#[derive(Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RollTableFile {
    pub enabled: Option<bool>,
    pub kp_range: Option<Vec<f64>>,
    pub kd_range: Option<Vec<f64>>,
    pub ki_range: Option<Vec<f64>>,
    pub disturbances_nm: Option<Vec<f64>>,
    pub min_damping_ratio: Option<f64>,
    pub loop_stable: Option<bool>,
    pub particles: Option<i64>,
    pub iterations: Option<i64>,
    pub polish_iterations: Option<i64>,
}

/// One roll key's value with the key it was given under (relative to `tuning.`), its default's
/// flat key when unset.
struct Given<T> {
    key: &'static str,
    value: T,
}

/// A roll key given as `roll_<name>` in `[tuning]` (`flat`) or as `<name>` in `[tuning.roll]`
/// (`table`), or `None`; both spellings are an error naming the two.
fn one<T: Clone + std::fmt::Debug>(
    c: &mut Checker,
    (flat_key, table_key): (&'static str, &'static str),
    flat: &Option<T>,
    table: Option<&Option<T>>,
) -> Option<Given<T>> {
    let given = |key, v: &T| {
        Some(Given {
            key,
            value: v.clone(),
        })
    };
    match (flat, table.and_then(Option::as_ref)) {
        (Some(v), Some(_)) => {
            c.fail(
                format!("tuning.{flat_key}"),
                format!("{v:?}"),
                &format!("is also given as tuning.{table_key}: give one of the two"),
            );
            given(flat_key, v)
        }
        (Some(v), None) => given(flat_key, v),
        (None, Some(v)) => given(table_key, v),
        (None, None) => None,
    }
}

/// The roll keys, checked (always, whether `roll` is on or not: `tune-gains --roll` may turn
/// the roll tune on). `min_damping_ratio` is the pitch constraint, the default of
/// `roll_min_damping_ratio`.
pub(super) fn validate_roll(
    c: &mut Checker,
    t: &TuningFile,
    min_damping_ratio: f64,
) -> RollTuningSpec {
    let (enabled, table) = match &t.roll {
        RollKey::Flag(on) => (*on, None),
        RollKey::Table(r) => (r.enabled.unwrap_or(false), Some(r)),
    };
    // [`one`] of the key `$flat` of `[tuning]`, `$name` of `[tuning.roll]`; with a `$default`,
    // that (under the flat key) when neither is given.
    macro_rules! key {
        ($flat:ident, $name:ident) => {
            one(
                c,
                (stringify!($flat), concat!("roll.", stringify!($name))),
                &t.$flat,
                table.map(|r: &RollTableFile| &r.$name),
            )
        };
        ($flat:ident, $name:ident, $default:expr) => {
            key!($flat, $name).unwrap_or_else(|| Given {
                key: stringify!($flat),
                value: $default,
            })
        };
    }
    let kp = key!(roll_kp_range, kp_range, d::roll_kp_range());
    let kd = key!(roll_kd_range, kd_range, d::roll_kd_range());
    let ki = key!(roll_ki_range, ki_range, d::roll_ki_range());
    let steps = key!(
        roll_disturbances_nm,
        disturbances_nm,
        d::roll_disturbances_nm()
    );
    // Unset: the pitch constraint's.
    let zeta = key!(roll_min_damping_ratio, min_damping_ratio);
    let loop_stable = key!(roll_loop_stable, loop_stable, d::roll_loop_stable());
    let particles = key!(roll_particles, particles, d::roll_particles());
    let iterations = key!(roll_iterations, iterations, d::roll_iterations());
    let polish = key!(
        roll_polish_iterations,
        polish_iterations,
        d::roll_polish_iterations()
    );

    // Each roll key's path as given, for messages (`tuning.roll_kp_range` or
    // `tuning.roll.kp_range`).
    let spelled = [
        (&K::ROLL_KP_RANGE, kp.key),
        (&K::ROLL_KD_RANGE, kd.key),
        (&K::ROLL_KI_RANGE, ki.key),
        (&K::ROLL_DISTURBANCES_NM, steps.key),
        (&K::ROLL_PARTICLES, particles.key),
        (&K::ROLL_ITERATIONS, iterations.key),
        (&K::ROLL_POLISH_ITERATIONS, polish.key),
    ];
    let at = |k: &Key| -> String {
        spelled
            .iter()
            .find(|(d, _)| d.path == k.path)
            .map_or_else(|| k.path.to_string(), |(_, s)| format!("tuning.{s}"))
    };
    let [kp, kd, ki] = gain_box(
        c,
        &ROLL_KEYS,
        &at,
        [&kp.value, &kd.value, &ki.value],
        "the roll must return to φ_d under a held rolling moment, which needs K_iφ > 0",
    );
    load_steps(c, &ROLL_KEYS, &at, &steps.value, "rolling-moment step");
    let min_damping_ratio = zeta.map_or(min_damping_ratio, |z| {
        let k = &K::ROLL_MIN_DAMPING_RATIO;
        c.bounded(&format!("tuning.{}", z.key), z.value, k.bound())
    });
    let swarm = swarm(
        c,
        &ROLL_KEYS,
        &at,
        [particles.value, iterations.value, polish.value],
    );
    RollTuningSpec {
        enabled,
        kp,
        kd,
        ki,
        disturbances: steps.value,
        min_damping_ratio,
        loop_stable: loop_stable.value,
        particles: swarm.particles,
        iterations: swarm.iterations,
        polish_iterations: swarm.polish_iterations,
    }
}
