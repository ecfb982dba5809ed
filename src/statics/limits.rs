use super::Balance;
use crate::model::{Design, Interval};

/// Solutions x of |a·x + k| ≤ cap, the band of one balance along one variable. Empty bands come
/// back with lo > hi; a = 0 gives the whole line or nothing.
pub fn band_interval(a: f64, k: f64, cap: f64) -> Interval {
    if a == 0.0 {
        return if k.abs() <= cap {
            Interval::new(f64::NEG_INFINITY, f64::INFINITY)
        } else {
            Interval::new(1.0, -1.0)
        };
    }
    let (x1, x2) = ((-cap - k) / a, (cap - k) / a);
    Interval::new(x1.min(x2), x1.max(x2))
}

/// The paper's analytic limits for one operating condition (Kim et al. 2020, Eq. 7–9, generalised to any
/// θ_d, M_d, h_c and z_g in MODEL.md section 3).
#[derive(Debug, Clone, PartialEq)]
pub struct AnalyticLimits {
    /// M_e,max, N·m.
    pub capacity: f64,
    /// Seed Eq. 7: r_cx range with CG = CB (x_g = 0), m.
    pub rcx_at_cg_cb: Interval,
    /// Seed Eq. 8–9: x_g range with the towing point over CB (r_cx = 0), m.
    pub xg_at_rcx_zero: Interval,
    /// r_cx range at x_g = x_g,min (the "r_cxg" of Kim et al. 2020, Sec. 4.3), m.
    pub rcx_at_xg_min: Interval,
    /// r_cx range at x_g = x_g,max, m.
    pub rcx_at_xg_max: Interval,
    /// Zero-elevator line r_cx = r0 + slope·x_g (Kim et al. 2020, Fig. 5's dotted line): r0 in m.
    pub zero_line_rcx_at_cg_cb: f64,
    /// Its slope ∂r_cx/∂x_g, m/m.
    pub zero_line_slope: f64,
}

/// Analytic limits of one balance at the design's h_c and z_g.
pub fn analytic_limits(b: &Balance, base: &Design) -> AnalyticLimits {
    let [a_r, a_x, _, _] = b.coeffs;
    let k = b.required_moment(&Design {
        r_cx: 0.0,
        x_g: 0.0,
        ..*base
    });
    let xg = band_interval(a_x, k, b.capacity);
    AnalyticLimits {
        capacity: b.capacity,
        rcx_at_cg_cb: band_interval(a_r, k, b.capacity),
        xg_at_rcx_zero: xg,
        rcx_at_xg_min: band_interval(a_r, k + a_x * xg.lo, b.capacity),
        rcx_at_xg_max: band_interval(a_r, k + a_x * xg.hi, b.capacity),
        zero_line_rcx_at_cg_cb: -k / a_r,
        zero_line_slope: -a_x / a_r,
    }
}
