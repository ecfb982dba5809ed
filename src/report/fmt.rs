//! Number formatting for report tables.

use crate::model::Interval;

/// Fixed decimals; a value that rounds to zero prints as 0, never as -0.
pub fn f(x: f64, decimals: usize) -> String {
    let s = format!("{x:.decimals$}");
    match s.strip_prefix('-') {
        Some(rest) if rest.chars().all(|c| c == '0' || c == '.') => rest.to_string(),
        _ => s,
    }
}

/// An interval as [lo, hi] with five decimals.
pub fn iv(i: &Interval) -> String {
    format!("[{}, {}]", f(i.lo, 5), f(i.hi, 5))
}

/// An optional settling time.
pub fn ts(t: Option<f64>) -> String {
    t.map_or_else(|| "not settled".into(), |v| f(v, 2))
}
