//! Number formatting for report tables.

use crate::model::Interval;

/// Fixed decimals.
pub fn f(x: f64, decimals: usize) -> String {
    format!("{x:.decimals$}")
}

/// An interval as [lo, hi] with five decimals.
pub fn iv(i: &Interval) -> String {
    format!("[{:.5}, {:.5}]", i.lo, i.hi)
}

/// An optional settling time.
pub fn ts(t: Option<f64>) -> String {
    t.map_or_else(|| "not settled".into(), |v| f(v, 2))
}
