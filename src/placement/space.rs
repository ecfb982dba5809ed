//! Which placement quantities a program may move, and within what box.

use crate::model::{Design, Interval, PlacementSpec};

/// A placement quantity, in the order of [`Design`] and of
/// [`crate::statics::balance_coefficients`].
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Var {
    RCx,
    XG,
    HC,
    ZG,
}

impl Var {
    pub const ALL: [Var; 4] = [Var::RCx, Var::XG, Var::HC, Var::ZG];

    pub fn index(self) -> usize {
        self as usize
    }

    pub fn get(self, d: &Design) -> f64 {
        match self {
            Var::RCx => d.r_cx,
            Var::XG => d.x_g,
            Var::HC => d.h_c,
            Var::ZG => d.z_g,
        }
    }

    pub fn set(self, d: &mut Design, v: f64) {
        match self {
            Var::RCx => d.r_cx = v,
            Var::XG => d.x_g = v,
            Var::HC => d.h_c = v,
            Var::ZG => d.z_g = v,
        }
    }
}

/// The free variables of a program with their boxes, and the values of the fixed ones.
#[derive(Debug, Clone, PartialEq)]
pub struct DesignSpace {
    /// Values of every quantity; free ones are overwritten by a solution.
    pub base: Design,
    /// Free quantities with their boxes (positive width).
    pub free: Vec<(Var, Interval)>,
}

impl DesignSpace {
    /// The placement box of a problem: r_cx and x_g always, h_c and z_g when given ranges.
    /// Zero-width ranges are fixed at their value.
    pub fn from_spec(spec: &PlacementSpec, base: Design) -> Self {
        let mut s = Self {
            base,
            free: Vec::new(),
        };
        let ranges = [Some(spec.r_cx), Some(spec.x_g), spec.h_c, spec.z_g];
        for (var, range) in Var::ALL.into_iter().zip(ranges) {
            if let Some(r) = range {
                if r.width() > 0.0 {
                    s.free.push((var, r));
                } else {
                    var.set(&mut s.base, r.lo);
                }
            }
        }
        s
    }

    /// Everything fixed at one design.
    pub fn fixed(design: Design) -> Self {
        Self {
            base: design,
            free: Vec::new(),
        }
    }

    /// The design at normalised coordinates y ∈ [0, 1]ⁿ: d_k = lo_k + w_k y_k. Programs work
    /// in y, which keeps them well scaled whatever the units and widths of the box.
    pub fn design(&self, y: &[f64]) -> Design {
        let mut d = self.base;
        for (k, (var, r)) in self.free.iter().enumerate() {
            var.set(&mut d, r.lo + r.width() * y[k]);
        }
        d
    }

    /// A design's normalised coordinates (see [`DesignSpace::design`]).
    pub fn normalised(&self, d: &Design) -> Vec<f64> {
        self.free
            .iter()
            .map(|(var, r)| (var.get(d) - r.lo) / r.width())
            .collect()
    }

    /// Split coeffs·design into a·y + constant: a in normalised coordinates, the constant
    /// from the fixed quantities and the lower ends of the free ones.
    pub fn split(&self, coeffs: &[f64; 4]) -> (Vec<f64>, f64) {
        let free: Vec<f64> = self
            .free
            .iter()
            .map(|(v, r)| coeffs[v.index()] * r.width())
            .collect();
        let design_at_lo = self.design(&vec![0.0; self.free.len()]);
        let constant = Var::ALL
            .iter()
            .map(|v| coeffs[v.index()] * v.get(&design_at_lo))
            .sum();
        (free, constant)
    }

    /// Rows 0 ≤ y_k ≤ 1 for each free quantity, in a program of `n` variables.
    pub fn box_rows(&self, n: usize) -> Vec<(Vec<f64>, f64)> {
        let mut rows = Vec::with_capacity(2 * self.free.len());
        for k in 0..self.free.len() {
            let mut up = vec![0.0; n];
            up[k] = 1.0;
            rows.push((up, 1.0));
            let mut down = vec![0.0; n];
            down[k] = -1.0;
            rows.push((down, 0.0));
        }
        rows
    }

    /// Range of coeffs·design + offset over the box (exact, interval arithmetic).
    pub fn range_of(&self, coeffs: &[f64; 4], offset: f64) -> Interval {
        let (free, constant) = self.split(coeffs);
        let (mut lo, mut hi) = (constant + offset, constant + offset);
        for a in free {
            lo += a.min(0.0);
            hi += a.max(0.0);
        }
        Interval::new(lo, hi)
    }
}
