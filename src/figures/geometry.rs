//! Plane geometry of the static balance in the (r_cx, x_g) plane (MODEL.md section 3).
//!
//! With h_c and z_g fixed, the moment the elevators must cancel is linear in the plane,
//! M_trim + M_d = a_r r_cx + a_x x_g + k, so each condition's feasible band is a strip between
//! two parallel lines and every level set {min_k margin_k ≥ m} of the worst-case margin is a
//! convex polygon: the view rectangle clipped by two half-planes per condition. Contours are
//! computed exactly this way, with no grid.

use crate::model::Design;
use crate::statics::Balance;

/// A point (r_cx, x_g), m.
pub type Pt = (f64, f64);

/// The viewed part of the plane, m.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct View {
    pub r_cx: (f64, f64),
    pub x_g: (f64, f64),
}

impl View {
    /// Corners, counter-clockwise from (r_lo, x_lo).
    pub fn corners(&self) -> Vec<Pt> {
        let ((r0, r1), (x0, x1)) = (self.r_cx, self.x_g);
        vec![(r0, x0), (r1, x0), (r1, x1), (r0, x1)]
    }

    /// Whether a point lies on the frame (within a relative 1e-9).
    fn on_frame(&self, p: Pt) -> [bool; 4] {
        let tol_r = 1e-9 * (self.r_cx.1 - self.r_cx.0);
        let tol_x = 1e-9 * (self.x_g.1 - self.x_g.0);
        [
            (p.0 - self.r_cx.0).abs() <= tol_r,
            (p.0 - self.r_cx.1).abs() <= tol_r,
            (p.1 - self.x_g.0).abs() <= tol_x,
            (p.1 - self.x_g.1).abs() <= tol_x,
        ]
    }
}

/// One condition's balance restricted to the plane: M_trim + M_d = a_r r_cx + a_x x_g + k.
#[derive(Debug, Clone, PartialEq)]
pub struct PlaneBalance {
    pub name: String,
    /// ∂M/∂r_cx, N.
    pub a_r: f64,
    /// ∂M/∂x_g, N.
    pub a_x: f64,
    /// The required moment at r_cx = x_g = 0 (tow height, CG height, disturbance), N·m.
    pub k: f64,
    /// M_e,max, N·m.
    pub capacity: f64,
}

impl PlaneBalance {
    /// Restrict `b` to the plane through `base` (its h_c and z_g are kept).
    pub fn new(b: &Balance, base: &Design) -> Self {
        let origin = Design {
            r_cx: 0.0,
            x_g: 0.0,
            ..*base
        };
        Self {
            name: b.name.clone(),
            a_r: b.coeffs[0],
            a_x: b.coeffs[1],
            k: b.required_moment(&origin),
            capacity: b.capacity,
        }
    }

    /// M_trim + M_d at a point, N·m.
    pub fn required(&self, p: Pt) -> f64 {
        self.a_r * p.0 + self.a_x * p.1 + self.k
    }

    /// Margin M_e,max − |M_trim + M_d| at a point, N·m.
    pub fn margin(&self, p: Pt) -> f64 {
        self.capacity - self.required(p).abs()
    }

    /// r_cx on the line M_trim + M_d = `moment` at the given x_g, m (the zero-elevator line for
    /// `moment` = 0, the band edges for ±M_e,max).
    pub fn rcx_at(&self, moment: f64, x_g: f64) -> f64 {
        (moment - self.k - self.a_x * x_g) / self.a_r
    }

    /// The segment of the line M_trim + M_d = `moment` inside the view, if any.
    pub fn line_in_view(&self, moment: f64, view: &View) -> Option<(Pt, Pt)> {
        line_in_view(self.a_r, self.a_x, moment - self.k, view)
    }
}

/// A half-plane a·r + b·x ≤ c.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HalfPlane {
    pub a: f64,
    pub b: f64,
    pub c: f64,
}

impl HalfPlane {
    fn excess(&self, p: Pt) -> f64 {
        self.a * p.0 + self.b * p.1 - self.c
    }
}

/// Clip a convex polygon by a half-plane (Sutherland–Hodgman, one edge).
pub fn clip(poly: &[Pt], h: HalfPlane) -> Vec<Pt> {
    let mut out = Vec::with_capacity(poly.len() + 1);
    for i in 0..poly.len() {
        let (p, q) = (poly[i], poly[(i + 1) % poly.len()]);
        let (ep, eq) = (h.excess(p), h.excess(q));
        if ep <= 0.0 {
            out.push(p);
        }
        if (ep < 0.0 && eq > 0.0) || (ep > 0.0 && eq < 0.0) {
            let t = ep / (ep - eq);
            out.push((p.0 + t * (q.0 - p.0), p.1 + t * (q.1 - p.1)));
        }
    }
    out
}

/// The part of the view where the worst-case margin over `balances` is at least `level` N·m:
/// a convex polygon (counter-clockwise), empty when no point of the view reaches the level.
pub fn level_polygon(balances: &[PlaneBalance], level: f64, view: &View) -> Vec<Pt> {
    let mut poly = view.corners();
    for b in balances {
        let c = b.capacity - level;
        poly = clip(
            &poly,
            HalfPlane {
                a: b.a_r,
                b: b.a_x,
                c: c - b.k,
            },
        );
        poly = clip(
            &poly,
            HalfPlane {
                a: -b.a_r,
                b: -b.a_x,
                c: c + b.k,
            },
        );
        if poly.len() < 3 {
            return Vec::new();
        }
    }
    poly
}

/// The edges of a polygon from [`level_polygon`] that are contour, not frame: those whose two
/// ends do not lie on the same side of the view.
pub fn contour_edges(poly: &[Pt], view: &View) -> Vec<(Pt, Pt)> {
    let n = poly.len();
    (0..n)
        .map(|i| (poly[i], poly[(i + 1) % n]))
        .filter(|&(p, q)| {
            let (fp, fq) = (view.on_frame(p), view.on_frame(q));
            !(0..4).any(|s| fp[s] && fq[s])
        })
        .collect()
}

/// The segment of the line a·r + b·x = c inside the view, if it crosses it.
pub fn line_in_view(a: f64, b: f64, c: f64, view: &View) -> Option<(Pt, Pt)> {
    let ((r0, r1), (x0, x1)) = (view.r_cx, view.x_g);
    let mut hits: Vec<Pt> = Vec::new();
    if b != 0.0 {
        for r in [r0, r1] {
            let x = (c - a * r) / b;
            if x >= x0 && x <= x1 {
                hits.push((r, x));
            }
        }
    }
    if a != 0.0 {
        for x in [x0, x1] {
            let r = (c - b * x) / a;
            if r >= r0 && r <= r1 {
                hits.push((r, x));
            }
        }
    }
    hits.sort_by(|p, q| p.partial_cmp(q).unwrap_or(std::cmp::Ordering::Equal));
    match (hits.first(), hits.last()) {
        (Some(&p), Some(&q)) if p != q => Some((p, q)),
        _ => None,
    }
}
