//! Validation of `[tuning]`'s roll keys (MODEL.md section 11): the roll gain box, the
//! rolling-moment steps, the roll-mode damping constraint and the roll search's swarm. They are
//! written flat in `[tuning]` (`roll = true`, `roll_kp_range = …`) or as a `[tuning.roll]` table
//! (`enabled = true`, `kp_range = …`), or both, one spelling per key.

use serde::Deserialize;

use super::bounds as b;
use super::checker::Checker;
use super::file::{self as f, TuningFile};
use super::tuning::gain_range;
use crate::model::RollTuningSpec;

/// `[tuning] roll`: the flag `roll = true | false` or the table `[tuning.roll]`.
#[derive(Debug)]
pub enum RollKey {
    Flag(bool),
    Table(RollTableFile),
}

impl Default for RollKey {
    fn default() -> Self {
        RollKey::Flag(false)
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
    let kp = key!(roll_kp_range, kp_range, f::default_roll_kp_range());
    let kd = key!(roll_kd_range, kd_range, f::default_roll_kd_range());
    let ki = key!(roll_ki_range, ki_range, f::default_roll_ki_range());
    let steps = key!(
        roll_disturbances_nm,
        disturbances_nm,
        f::default_roll_disturbances()
    );
    // Unset: the pitch constraint's.
    let zeta = key!(roll_min_damping_ratio, min_damping_ratio);
    let loop_stable = key!(roll_loop_stable, loop_stable, true);
    let particles = key!(roll_particles, particles, f::default_roll_particles());
    let iterations = key!(roll_iterations, iterations, f::default_roll_iterations());
    let polish = key!(
        roll_polish_iterations,
        polish_iterations,
        f::default_roll_polish()
    );

    let returns = "the roll must return to φ_d under a held rolling moment, which needs K_iφ > 0";
    let kp = gain_range(c, kp.key, &kp.value, None);
    let kd = gain_range(c, kd.key, &kd.value, None);
    let ki = gain_range(c, ki.key, &ki.value, Some(returns));
    if steps.value.is_empty() {
        c.fail(
            format!("tuning.{}", steps.key),
            "[]",
            "must list at least one rolling-moment step",
        );
    }
    for (i, &m) in steps.value.iter().enumerate() {
        c.bounded(&format!("tuning.{}[{i}]", steps.key), m, &b::MOMENT_NM);
    }
    let min_damping_ratio = zeta.map_or(min_damping_ratio, |z| {
        c.bounded(&format!("tuning.{}", z.key), z.value, &b::DAMPING_RATIO)
    });
    let mut integer =
        |g: Given<i64>, bound| c.integer(&format!("tuning.{}", g.key), g.value, bound);
    RollTuningSpec {
        enabled,
        kp,
        kd,
        ki,
        disturbances: steps.value,
        min_damping_ratio,
        loop_stable: loop_stable.value,
        particles: integer(particles, b::PARTICLES) as usize,
        iterations: integer(iterations, b::ITERATIONS) as u64,
        polish_iterations: integer(polish, b::ITERATIONS) as u64,
    }
}
