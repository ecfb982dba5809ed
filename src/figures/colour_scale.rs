//! A sequential colour scale for a map's values, and round contour levels over a range.
//!
//! The scale runs from yellow (`lo`) to dark purple (`hi`) through the viridis anchors, linear
//! in the value; values above `hi` take its colour. A map's values crowd near its best and a
//! few edge points are an order of magnitude slower, so the map clips its scale at the 90th
//! percentile of its values ([`clipped_range`]): the structure of the bulk shows, and the
//! outliers read as "slow".

use plotters::style::RGBColor;

/// viridis at 0, ¼, ½, ¾ and 1, reversed (small values light).
const ANCHORS: [RGBColor; 5] = [
    RGBColor(253, 231, 37),
    RGBColor(94, 201, 98),
    RGBColor(33, 145, 140),
    RGBColor(59, 82, 139),
    RGBColor(68, 1, 84),
];

/// A colour scale over positive values `lo..=hi`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ColourScale {
    pub lo: f64,
    pub hi: f64,
}

impl ColourScale {
    /// Whether the scale spans a range (else every value sits at its low end).
    fn spans(&self) -> bool {
        self.hi > self.lo
    }

    /// Where `v` sits on the scale, 0 at `lo` to 1 at `hi` (clamped), linear.
    pub fn fraction(&self, v: f64) -> f64 {
        if !self.spans() {
            return 0.0;
        }
        ((v - self.lo) / (self.hi - self.lo)).clamp(0.0, 1.0)
    }

    /// The value at fraction `t` of the scale (the inverse of [`Self::fraction`]).
    pub fn value_at(&self, t: f64) -> f64 {
        if !self.spans() {
            return self.lo;
        }
        self.lo + (self.hi - self.lo) * t
    }

    /// The colour of `v`: linear between the anchors.
    pub fn colour(&self, v: f64) -> RGBColor {
        let x = self.fraction(v) * (ANCHORS.len() - 1) as f64;
        let k = (x.floor() as usize).min(ANCHORS.len() - 2);
        let t = x - k as f64;
        let (a, b) = (ANCHORS[k], ANCHORS[k + 1]);
        let mix = |p: u8, q: u8| (p as f64 + t * (q as f64 - p as f64)).round() as u8;
        RGBColor(mix(a.0, b.0), mix(a.1, b.1), mix(a.2, b.2))
    }
}

/// The fraction of the values below the top of a clipped scale.
pub const CLIP_QUANTILE: f64 = 0.9;

/// (smallest value, the [`CLIP_QUANTILE`] quantile by nearest rank) of `values`: the range a
/// map's colour scale spans; `None` without values.
pub fn clipped_range(values: &[f64]) -> Option<(f64, f64)> {
    let mut v: Vec<f64> = values.iter().copied().filter(|x| x.is_finite()).collect();
    v.sort_by(f64::total_cmp);
    let k = ((CLIP_QUANTILE * v.len() as f64).ceil() as usize).clamp(1, v.len().max(1)) - 1;
    Some((*v.first()?, v[k]))
}

/// Most contour levels drawn.
const MAX_LEVELS: usize = 4;

/// Round levels strictly inside `lo..hi`: the multiples of the smallest step of the 1-2-5
/// series (1, 2, 5 × 10^k) that leaves at most [`MAX_LEVELS`] of them; empty for an empty
/// range.
pub fn round_levels(lo: f64, hi: f64) -> Vec<f64> {
    if !(hi > lo && lo.is_finite() && hi.is_finite()) {
        return Vec::new();
    }
    let k0 = ((hi - lo) / MAX_LEVELS as f64).log10().floor() as i32 - 1;
    for k in k0..k0 + 4 {
        for m in [1.0, 2.0, 5.0] {
            let step = m * 10f64.powi(k);
            let first = (lo / step).floor() as i64 + 1;
            let levels: Vec<f64> = (first..)
                .map(|i| round_to(i as f64 * step, k))
                .take_while(|&l| l < hi)
                .filter(|&l| l > lo)
                .collect();
            if levels.len() <= MAX_LEVELS {
                return levels;
            }
        }
    }
    Vec::new()
}

/// `x` rounded to the decimal digits a step of 10^k has (so 3 × 0.01 prints as 0.03).
fn round_to(x: f64, k: i32) -> f64 {
    if k >= 0 {
        return x.round();
    }
    let f = 10f64.powi(-k);
    (x * f).round() / f
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn levels_are_round_and_few() {
        assert_eq!(round_levels(1.801, 1.836), vec![1.81, 1.82, 1.83]);
        assert_eq!(round_levels(1.8, 16.7), vec![5.0, 10.0, 15.0]);
        assert_eq!(round_levels(0.41, 2.6), vec![1.0, 2.0]);
        assert!(round_levels(2.0, 2.0).is_empty());
    }

    #[test]
    fn the_scale_clips_at_the_ninetieth_percentile() {
        let v: Vec<f64> = (1..=10).map(f64::from).collect();
        assert_eq!(clipped_range(&v), Some((1.0, 9.0)));
        assert_eq!(clipped_range(&[]), None);
        let s = ColourScale { lo: 1.0, hi: 9.0 };
        assert_eq!(s.fraction(5.0), 0.5);
        assert_eq!(s.fraction(10.0), 1.0);
        assert_eq!(s.value_at(0.25), 3.0);
    }
}
