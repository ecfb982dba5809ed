//! A sequential colour scale for a map's values, and round contour levels over a range.
//!
//! The scale runs from yellow (the smallest value) to dark purple (the largest) through the
//! viridis anchors, logarithmic in the value: a map's values crowd near its best and spread over
//! an order of magnitude where it degrades, and equal ratios get equal steps of colour.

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
    /// Whether the scale spans a positive range (else every value sits at its low end).
    fn spans(&self) -> bool {
        self.lo > 0.0 && self.hi > self.lo
    }

    /// Where `v` sits on the scale, 0 at `lo` to 1 at `hi` (clamped), logarithmic.
    pub fn fraction(&self, v: f64) -> f64 {
        if !self.spans() {
            return 0.0;
        }
        ((v / self.lo).ln() / (self.hi / self.lo).ln()).clamp(0.0, 1.0)
    }

    /// The value at fraction `t` of the scale (the inverse of [`Self::fraction`]).
    pub fn value_at(&self, t: f64) -> f64 {
        if !self.spans() {
            return self.lo;
        }
        self.lo * (self.hi / self.lo).powf(t)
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

/// Most contour levels drawn.
const MAX_LEVELS: usize = 4;

/// Round levels strictly inside `lo..hi`: the 1-2-5 series, thinned to 1-5 and then to the
/// powers of ten while there are more than [`MAX_LEVELS`]; empty for an empty range.
pub fn round_levels(lo: f64, hi: f64) -> Vec<f64> {
    if !(lo > 0.0 && hi > lo && hi.is_finite()) {
        return Vec::new();
    }
    let (k0, k1) = (lo.log10().floor() as i32, hi.log10().ceil() as i32);
    let mut levels = Vec::new();
    for mantissas in [&[1.0, 2.0, 5.0][..], &[1.0, 5.0], &[1.0]] {
        levels = (k0..=k1)
            .flat_map(|k| mantissas.iter().map(move |m| m * 10f64.powi(k)))
            .filter(|&l| l > lo && l < hi)
            .collect();
        if levels.len() <= MAX_LEVELS {
            break;
        }
    }
    levels
}
