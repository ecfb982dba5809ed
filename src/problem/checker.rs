//! The collector of rejected values: every check of a file records its failure here (key
//! path, value, reason) and carries on, so one run reports every bad value at once.

use super::bounds::{Bound, Num};
use super::keys::Key;
use crate::model::Interval;

/// One rejected value: `key = value: reason`.
#[derive(Debug, Clone, PartialEq)]
pub struct FieldError {
    pub key: String,
    pub value: String,
    pub reason: String,
}

impl std::fmt::Display for FieldError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{} = {}: {}", self.key, self.value, self.reason)
    }
}

/// The key of entry `i` of an array of named tables, with its name when it has one:
/// `scenario[13] (c_dist50)`, so a message says which entry without counting.
pub(super) fn entry_key(table: &str, i: usize, name: &str) -> String {
    if name.trim().is_empty() {
        format!("{table}[{i}]")
    } else {
        format!("{table}[{i}] ({name})")
    }
}

/// Collects every problem with the values of a file, so one run reports them all.
#[derive(Default)]
pub(super) struct Checker {
    pub(super) errors: Vec<FieldError>,
}

impl Checker {
    /// Whether any value was rejected so far.
    pub(super) fn has_errors(&self) -> bool {
        !self.errors.is_empty()
    }

    pub(super) fn fail(
        &mut self,
        key: impl Into<String>,
        value: impl std::fmt::Display,
        reason: &str,
    ) {
        self.errors.push(FieldError {
            key: key.into(),
            value: value.to_string(),
            reason: reason.into(),
        });
    }

    /// Finite, and satisfying `ok`; returns the value for chaining.
    pub(super) fn check(
        &mut self,
        key: &str,
        v: f64,
        ok: impl Fn(f64) -> bool,
        reason: &str,
    ) -> f64 {
        if !v.is_finite() {
            self.fail(key, Num(v), "must be a finite number");
        } else if !ok(v) {
            self.fail(key, Num(v), reason);
        }
        v
    }

    /// Finite and inside `bound`; returns the value.
    pub(super) fn bounded(&mut self, key: &str, v: f64, bound: &Bound) -> f64 {
        if let Err(reason) = bound.check(v) {
            self.fail(key, Num(v), &reason);
        }
        v
    }

    /// Key `k` (at its own path) finite and inside its bound; returns the value.
    pub(super) fn key(&mut self, k: &Key, v: f64) -> f64 {
        self.bounded(k.path, v, k.bound())
    }

    /// An optional key: checked when given.
    pub(super) fn opt_key(&mut self, k: &Key, v: Option<f64>) -> Option<f64> {
        v.map(|v| self.key(k, v))
    }

    /// Key `k` of the table or entry at `at` (`scenario[2] (x)`, `tuning.actuator[0]`): its
    /// message names `{at}.{leaf}`.
    pub(super) fn key_at(&mut self, at: &str, k: &Key, v: f64) -> f64 {
        self.bounded(&format!("{at}.{}", k.leaf()), v, k.bound())
    }

    /// An optional key `k` of the entry at `at`: checked when given, else `inherited` (the
    /// value the entry takes from the problem when it leaves the key out).
    pub(super) fn key_at_or(&mut self, at: &str, k: &Key, v: Option<f64>, inherited: f64) -> f64 {
        v.map_or(inherited, |v| self.key_at(at, k, v))
    }

    /// Integer key `k` inside its range; returns it clamped into range.
    pub(super) fn int_key(&mut self, k: &Key, v: i64) -> i64 {
        self.integer(k.path, v, k.int_range())
    }

    /// Integer key `k` of the entry at `at`.
    pub(super) fn int_key_at(&mut self, at: &str, k: &Key, v: i64) -> i64 {
        self.integer(&format!("{at}.{}", k.leaf()), v, k.int_range())
    }

    /// Interval key `k` (`[lo, hi]`, each end inside its bound).
    pub(super) fn interval_key(&mut self, k: &Key, r: &[f64]) -> Interval {
        self.interval(k.path, r, k.bound())
    }

    /// An integer inside [lo, hi]; returns it clamped into range (only used when valid).
    pub(super) fn integer(&mut self, key: &str, v: i64, (lo, hi): (i64, i64)) -> i64 {
        if !(lo..=hi).contains(&v) {
            self.fail(key, v, &format!("must be in [{lo}, {hi}]"));
        }
        v.clamp(lo, hi)
    }

    /// A horizon that is a whole number of RK4 steps `dt` (and at most [`MAX_STEPS`] of them).
    ///
    /// [`MAX_STEPS`]: crate::model::MAX_STEPS
    pub(super) fn whole_steps(&mut self, key: &str, horizon: f64, dt: f64) {
        if !(horizon.is_finite() && dt.is_finite() && dt > 0.0) {
            return;
        }
        let n = (horizon / dt).round();
        if (n * dt - horizon).abs() > 1e-9 * horizon {
            self.fail(
                key,
                Num(horizon),
                &format!("must be a whole number of steps of simulation.dt_s = {dt}"),
            );
        } else if n > crate::model::MAX_STEPS as f64 {
            self.fail(
                key,
                Num(horizon),
                &format!(
                    "needs {n:.0} steps of {dt} s; at most {} are allowed",
                    crate::model::MAX_STEPS
                ),
            );
        }
    }

    /// A `[lo, hi]` array: exactly two numbers, each inside `bound`, lo ≤ hi.
    pub(super) fn interval(&mut self, key: &str, r: &[f64], bound: &Bound) -> Interval {
        let &[lo, hi] = r else {
            let shown: Vec<String> = r.iter().map(|&x| Num(x).to_string()).collect();
            self.fail(
                key,
                format!("[{}]", shown.join(", ")),
                &format!("must be [lo, hi] (2 numbers), got {}", r.len()),
            );
            // No interval: NaN ends make every check against it (preferred point) pass.
            return Interval::new(f64::NAN, f64::NAN);
        };
        self.bounded(&format!("{key}[0]"), lo, bound);
        self.bounded(&format!("{key}[1]"), hi, bound);
        if lo.is_finite() && hi.is_finite() && lo > hi {
            self.fail(
                key,
                format!("[{}, {}]", Num(lo), Num(hi)),
                "lower end must not exceed upper end",
            );
        }
        Interval::new(lo, hi)
    }
}
