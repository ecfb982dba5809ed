//! The foil at one Reynolds number: the two bracketing blocks interpolated linearly in α, then
//! linearly in log₁₀ Re (clamped to the first/last block outside the table's range), on the
//! union of their α nodes (MODEL.md section 8); the stall angle and the inverse of C_L.

use super::table::{FoilTable, ReynoldsBlock};

/// One block's (C_L, C_D) at ascending α, walking its segments forward: `interp` without the
/// search.
struct Walk<'a> {
    b: &'a ReynoldsBlock,
    i: usize,
}

impl<'a> Walk<'a> {
    fn new(b: &'a ReynoldsBlock) -> Self {
        Walk { b, i: 0 }
    }

    /// (C_L, C_D) at `x`, no smaller than the previous call's.
    fn at(&mut self, x: f64) -> (f64, f64) {
        let (xs, cl, cd) = (&self.b.alpha, &self.b.cl, &self.b.cd);
        let n = xs.len();
        if x <= xs[0] {
            return (cl[0], cd[0]);
        }
        if x >= xs[n - 1] {
            return (cl[n - 1], cd[n - 1]);
        }
        while xs[self.i + 1] <= x {
            self.i += 1;
        }
        let i = self.i;
        let w = (x - xs[i]) / (xs[i + 1] - xs[i]);
        (
            cl[i] + w * (cl[i + 1] - cl[i]),
            cd[i] + w * (cd[i + 1] - cd[i]),
        )
    }
}

/// Section coefficients C_L(α), C_D(α) for α ≥ 0 at one Reynolds number, piecewise linear.
#[derive(Debug, Clone, PartialEq)]
pub struct Section {
    pub reynolds: f64,
    /// α nodes, rad, ascending from 0.
    pub alpha: Vec<f64>,
    pub cl: Vec<f64>,
    pub cd: Vec<f64>,
}

/// Stall of a section (MODEL.md section 8).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Stall {
    /// α_s: the first node after which C_L falls (the last node of a plateau), rad.
    pub angle: f64,
    /// C_L(α_s).
    pub lift: f64,
}

/// C_L does not rise from 0 to a stall at this Reynolds number.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error(
    "at Re = {reynolds:.0} C_L does not rise from 0 to a stall (C_L = {lift:.4} at α = {alpha_deg:.1}°)"
)]
pub struct StallError {
    pub reynolds: f64,
    pub alpha_deg: f64,
    pub lift: f64,
}

/// The segment of ascending `xs` holding `x` and the weight in it: `ys[i] + w (ys[i+1] − ys[i])`
/// interpolates (clamped to the ends: w = 0 at the first node, w = 1 at the last). A NaN `x`
/// gives a NaN weight, so the value is NaN (the integrator then reports a non-finite state).
#[inline(always)]
fn segment(xs: &[f64], x: f64) -> (usize, f64) {
    let n = xs.len();
    if x.is_nan() {
        return (0, f64::NAN);
    }
    if x <= xs[0] {
        return (0, 0.0);
    }
    if x >= xs[n - 1] {
        return (n - 2, 1.0);
    }
    let i = xs.partition_point(|&a| a <= x) - 1;
    (i, (x - xs[i]) / (xs[i + 1] - xs[i]))
}

/// `ys` at a [`segment`] (exactly the node's value at either end of it).
#[inline(always)]
fn at_segment(ys: &[f64], (i, w): (usize, f64)) -> f64 {
    if w == 1.0 {
        ys[i + 1]
    } else {
        ys[i] + w * (ys[i + 1] - ys[i])
    }
}

/// Linear interpolation of `ys` over ascending `xs` at `x` (clamped to the ends; NaN at NaN).
#[inline(always)]
fn interp(xs: &[f64], ys: &[f64], x: f64) -> f64 {
    at_segment(ys, segment(xs, x))
}

impl FoilTable {
    /// The blocks that bracket Reynolds number `re` and the weight of the upper one, linear in
    /// log₁₀ Re (MODEL.md section 8); outside the table's range the first or last block alone
    /// (weight 0).
    #[inline(always)]
    fn bracket(&self, re: f64) -> (&ReynoldsBlock, &ReynoldsBlock, f64) {
        let b = &self.blocks;
        let k = b.partition_point(|x| x.reynolds <= re);
        if k == 0 || k == b.len() {
            let only = &b[k.saturating_sub(1)];
            return (only, only, 0.0);
        }
        let (lo, hi) = (&b[k - 1], &b[k]);
        let w = (re.log10() - lo.log10_reynolds) / (hi.log10_reynolds - lo.log10_reynolds);
        (lo, hi, w)
    }
}

impl FoilTable {
    /// The section at Reynolds number `re`.
    pub fn section(&self, re: f64) -> Section {
        let (lo, hi, w) = self.bracket(re);
        if w == 0.0 {
            return Section {
                reynolds: re,
                alpha: lo.alpha.clone(),
                cl: lo.cl.clone(),
                cd: lo.cd.clone(),
            };
        }
        // The union of the two strictly ascending node sets, merged; each block walked once
        // along it (the same segment and formula as `interp`, so the same bits).
        let (mut i, mut j) = (0, 0);
        let n = lo.alpha.len() + hi.alpha.len();
        let (mut alpha, mut cl, mut cd) = (
            Vec::with_capacity(n),
            Vec::with_capacity(n),
            Vec::with_capacity(n),
        );
        let (mut wlo, mut whi) = (Walk::new(lo), Walk::new(hi));
        while i < lo.alpha.len() || j < hi.alpha.len() {
            let (x, y) = (lo.alpha.get(i).copied(), hi.alpha.get(j).copied());
            let a = match (x, y) {
                (Some(x), Some(y)) if x == y => {
                    (i, j) = (i + 1, j + 1);
                    x
                }
                (Some(x), Some(y)) if x < y => {
                    i += 1;
                    x
                }
                (Some(x), None) => {
                    i += 1;
                    x
                }
                (_, Some(y)) => {
                    j += 1;
                    y
                }
                (None, None) => unreachable!("the loop runs while a node is left"),
            };
            let ((cl_lo, cd_lo), (cl_hi, cd_hi)) = (wlo.at(a), whi.at(a));
            alpha.push(a);
            cl.push(cl_lo + w * (cl_hi - cl_lo));
            cd.push(cd_lo + w * (cd_hi - cd_lo));
        }
        Section {
            reynolds: re,
            alpha,
            cl,
            cd,
        }
    }
}

impl FoilTable {
    /// (C_L(α), C_D(α)) at Reynolds number `re` (α in rad) without building a [`Section`]:
    /// the same interpolation as `self.section(re)` (MODEL.md section 8), for a speed that
    /// changes every step; equal to it up to rounding.
    #[inline(always)]
    pub fn coefficients(&self, alpha: f64, re: f64) -> (f64, f64) {
        let at = |blk: &ReynoldsBlock| {
            let seg = segment(&blk.alpha, alpha.abs());
            let cl = at_segment(&blk.cl, seg);
            (if alpha < 0.0 { -cl } else { cl }, at_segment(&blk.cd, seg))
        };
        let (lo, hi, w) = self.bracket(re);
        let (l0, d0) = at(lo);
        if w == 0.0 {
            return (l0, d0);
        }
        let (l1, d1) = at(hi);
        (l0 + w * (l1 - l0), d0 + w * (d1 - d0))
    }
}

impl Section {
    /// C_L(α), odd in α (α in rad; MODEL.md section 8, symmetric foil).
    #[inline(always)]
    pub fn lift(&self, alpha: f64) -> f64 {
        let c = interp(&self.alpha, &self.cl, alpha.abs());
        if alpha < 0.0 { -c } else { c }
    }

    /// C_D(α), even in α (α in rad; MODEL.md section 8, symmetric foil).
    #[inline(always)]
    pub fn drag(&self, alpha: f64) -> f64 {
        interp(&self.alpha, &self.cd, alpha.abs())
    }

    /// (C_L(α), C_D(α)) with one segment search (α in rad): what the dynamics evaluate.
    #[inline(always)]
    pub fn lift_drag(&self, alpha: f64) -> (f64, f64) {
        let seg = segment(&self.alpha, alpha.abs());
        let cl = at_segment(&self.cl, seg);
        (
            if alpha < 0.0 { -cl } else { cl },
            at_segment(&self.cd, seg),
        )
    }

    /// The stall (MODEL.md section 8): the first node α_k > 0 after which C_L falls, the last
    /// node of a plateau; C_L must be positive and non-decreasing from the first node above 0
    /// up to it.
    pub fn stall(&self) -> Result<Stall, StallError> {
        let n = self.alpha.len();
        let bad = |i: usize| StallError {
            reynolds: self.reynolds,
            alpha_deg: self.alpha[i].to_degrees(),
            lift: self.cl[i],
        };
        let mut k = None;
        for i in 1..n {
            if self.cl[i] <= 0.0 {
                return Err(bad(i));
            }
            if i + 1 == n || self.cl[i + 1] < self.cl[i] {
                k = Some(i);
                break;
            }
        }
        let k = k.ok_or_else(|| bad(n - 1))?;
        Ok(Stall {
            angle: self.alpha[k],
            lift: self.cl[k],
        })
    }

    /// The smallest α in [0, `limit`] with C_L(α) = `lift` ≥ 0 (C_L is non-decreasing there);
    /// `None` when even C_L(limit) is below it.
    pub fn angle_for_lift(&self, lift: f64, limit: f64) -> Option<f64> {
        if lift <= 0.0 {
            return Some(0.0);
        }
        if lift > self.lift(limit) {
            return None;
        }
        let mut a = 0.0;
        for i in 1..self.alpha.len() {
            let b = self.alpha[i].min(limit);
            let (ca, cb) = (self.lift(a), self.lift(b));
            // C_L(a) < lift ≤ C_L(b) here; a node's own C_L gives the node exactly (a + (b − a)
            // can be an ulp off b, and δ_trim must not pass δ_u by rounding).
            if cb >= lift {
                return Some(if cb == lift {
                    b
                } else {
                    a + (lift - ca) / (cb - ca) * (b - a)
                });
            }
            if self.alpha[i] >= limit {
                break;
            }
            a = b;
        }
        Some(limit)
    }
}
