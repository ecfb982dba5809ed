use super::Design;

/// A closed interval [lo, hi] of a placement variable, m.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct Interval {
    pub lo: f64,
    pub hi: f64,
}

impl Interval {
    pub fn new(lo: f64, hi: f64) -> Self {
        Self { lo, hi }
    }

    pub fn width(&self) -> f64 {
        self.hi - self.lo
    }

    pub fn centre(&self) -> f64 {
        0.5 * (self.lo + self.hi)
    }

    pub fn contains(&self, x: f64) -> bool {
        self.lo <= x && x <= self.hi
    }
}

/// The placement box and the goals of `place` (problem file `[placement]`).
#[derive(Debug, Clone, PartialEq)]
pub struct PlacementSpec {
    /// Margin every operating condition must keep, N·m.
    pub required_margin: f64,
    /// Towing-point travel on the hull (r_cx), m.
    pub r_cx: Interval,
    /// CG travel from ballast (x_g), m.
    pub x_g: Interval,
    /// Towing-point height travel (h_c), m; `None` keeps `tow.point_height_m` fixed.
    pub h_c: Option<Interval>,
    /// CG height travel (z_g), m; `None` keeps `vehicle.cg_z_m` fixed.
    pub z_g: Option<Interval>,
    /// The second stage picks the point nearest this one (box-scaled distance).
    pub preferred: Design,
    /// Points within this much of the best worst-case margin count as optimal, N·m.
    pub margin_tolerance: f64,
    /// δ_a,res: deflection each elevator keeps for roll control, rad (MODEL.md section 11);
    /// the pitch capacity is computed at δ_u − δ_a,res. 0: the paper's (no reserve).
    pub roll_reserve: f64,
}
