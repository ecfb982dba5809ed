//! f64 lanes: the arithmetic the Dormand–Prince step ([`crate::dopri`]) needs, for one value
//! (`f64`) or for `W` independent values side by side ([`Wide`], structure-of-arrays), so that
//! one implementation of the step serves a single run and a batch of runs. Every operation is
//! the IEEE one applied lane by lane (no fused multiply–add), so a lane of [`Wide`] computes
//! exactly the bits `f64` computes on the same inputs; the loops over a [`Wide`]'s lanes are
//! left to the compiler to vectorise.

use std::ops::{Add, Div, Mul, Sub};

/// A value of the step's arithmetic: one f64 or several side by side.
pub trait Lanes:
    Copy + Add<Output = Self> + Sub<Output = Self> + Mul<Output = Self> + Div<Output = Self>
{
    /// The same value in every lane.
    fn splat(v: f64) -> Self;
    /// |self| lane by lane.
    fn abs(self) -> Self;
    /// `f64::max` lane by lane (a NaN operand gives the other).
    fn max(self, other: Self) -> Self;
    /// The running maximum of step errors `self` with ratio `r` taken in, lane by lane: +∞
    /// where `r` is NaN, so that a NaN never passes as a small error.
    fn max_error(self, r: Self) -> Self;
}

impl Lanes for f64 {
    #[inline(always)]
    fn splat(v: f64) -> Self {
        v
    }
    #[inline(always)]
    fn abs(self) -> Self {
        f64::abs(self)
    }
    #[inline(always)]
    fn max(self, other: Self) -> Self {
        f64::max(self, other)
    }
    #[inline(always)]
    fn max_error(self, r: Self) -> Self {
        if r.is_nan() {
            f64::INFINITY
        } else {
            self.max(r)
        }
    }
}

/// `W` f64 lanes, each an independent value.
#[derive(Debug, Clone, Copy, PartialEq)]
#[repr(transparent)]
pub struct Wide<const W: usize>(pub [f64; W]);

impl<const W: usize> Wide<W> {
    /// `op` applied lane by lane to `self` and `other`.
    #[inline(always)]
    fn zip(self, other: Self, op: impl Fn(f64, f64) -> f64) -> Self {
        let mut out = self.0;
        for (o, b) in out.iter_mut().zip(other.0) {
            *o = op(*o, b);
        }
        Wide(out)
    }
}

impl<const W: usize> Add for Wide<W> {
    type Output = Self;
    #[inline(always)]
    fn add(self, other: Self) -> Self {
        self.zip(other, |a, b| a + b)
    }
}

impl<const W: usize> Sub for Wide<W> {
    type Output = Self;
    #[inline(always)]
    fn sub(self, other: Self) -> Self {
        self.zip(other, |a, b| a - b)
    }
}

impl<const W: usize> Mul for Wide<W> {
    type Output = Self;
    #[inline(always)]
    fn mul(self, other: Self) -> Self {
        self.zip(other, |a, b| a * b)
    }
}

impl<const W: usize> Div for Wide<W> {
    type Output = Self;
    #[inline(always)]
    fn div(self, other: Self) -> Self {
        self.zip(other, |a, b| a / b)
    }
}

impl<const W: usize> Lanes for Wide<W> {
    #[inline(always)]
    fn splat(v: f64) -> Self {
        Wide([v; W])
    }
    #[inline(always)]
    fn abs(self) -> Self {
        Wide(self.0.map(f64::abs))
    }
    #[inline(always)]
    fn max(self, other: Self) -> Self {
        self.zip(other, f64::max)
    }
    #[inline(always)]
    fn max_error(self, r: Self) -> Self {
        self.zip(r, <f64 as Lanes>::max_error)
    }
}
