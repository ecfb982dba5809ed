//! The map's grid over the placement box: N evenly spaced values of r_cx and of x_g, the box's
//! ends included.

use crate::model::{Interval, PlacementSpec};

/// Largest grid accepted (points per axis): 401² points is already ~1.3 million runs.
pub const MAX_GRID: usize = 401;

/// A bad grid request.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum GridError {
    #[error("a grid of {n} points per axis: must be at least 2 and at most {MAX_GRID}")]
    Size { n: usize },
    #[error("map: the placement box's {field} has zero width ({lo} to {hi} m); nothing to map")]
    EmptyBox {
        field: &'static str,
        lo: f64,
        hi: f64,
    },
}

/// The grid's coordinates, m.
#[derive(Debug, Clone, PartialEq)]
pub struct Grid {
    pub n: usize,
    pub r_cx: Vec<f64>,
    pub x_g: Vec<f64>,
}

impl Grid {
    /// N × N over `spec`'s r_cx and x_g ranges.
    pub fn new(spec: &PlacementSpec, n: usize) -> Result<Self, GridError> {
        if !(2..=MAX_GRID).contains(&n) {
            return Err(GridError::Size { n });
        }
        for (field, r) in [
            ("point_x_range_m (r_cx)", spec.r_cx),
            ("cg_x_range_m (x_g)", spec.x_g),
        ] {
            if r.width() <= 0.0 {
                return Err(GridError::EmptyBox {
                    field,
                    lo: r.lo,
                    hi: r.hi,
                });
            }
        }
        Ok(Self {
            n,
            r_cx: axis(spec.r_cx, n),
            x_g: axis(spec.x_g, n),
        })
    }
}

/// `n` values from `r.lo` to `r.hi`, both exactly.
pub fn axis(r: Interval, n: usize) -> Vec<f64> {
    (0..n)
        .map(|i| {
            if i + 1 == n {
                r.hi
            } else {
                r.lo + r.width() * i as f64 / (n - 1) as f64
            }
        })
        .collect()
}
