//! The towfish on a dynamic cable behind a heaving ship (MODEL.md section 10): section 5's
//! free-mode towfish with its position integrated, the lumped-mass cable of
//! [`crate::cable::LumpedLine`] from its towing point (node 0, carried by the towfish) to the
//! ship's tow point (node N, moved by the ship), one state vector.
//!
//! Frame: earth axes (x forward, z down) moving forward with the ship at U (a steady tow is a
//! fixed point): a position ξ = x − U t has ξ̇ = v_x − U; velocities stay earth-frame ones (the
//! water is still). The ship's tow point is at (0, −ζ(t)) with velocity (U, −ζ̇). The tow force
//! on the towfish is the cable's force on node 0 (segment 0's tension and node 0's half
//! segment of weight and drag); node 0's half-segment mass is carried by the towfish (added to
//! its mass and I_y when the run starts, see `run.rs`).

pub use crate::cable::Scratch;
use crate::cable::{LumpedLine, Vec2};
use crate::dynamics::{ClosedLoop, DisturbanceStep, Sample, StateVector, disturbance_at};

/// Positions in the state vector.
pub mod ix {
    /// Towfish u, w, q, θ, e_I, δ: the closed loop's own states, first.
    pub use crate::dynamics::idx::{DELTA, E_I, Q, THETA, U, W};
    /// The towfish's CO, ξ = x − U t (forward) and z (down), m.
    pub const XI: usize = 6;
    pub const Z: usize = 7;
    /// Towfish states; inner node i (1 ≤ i < N) follows at TOWFISH + 4(i − 1) as (ξ, z, v_x, v_z).
    pub const TOWFISH: usize = 8;
}

/// One instant of a cable run, SI: the towfish's closed-loop sample and what the cable adds.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct SeaSample {
    /// t, the towfish's body velocities, pitch, elevator, integral and disturbance, as in a
    /// constant-tow run.
    pub towfish: Sample,
    /// How far the ship's mean tow point is ahead of the towfish's CO, m.
    pub layback: f64,
    /// The towfish's CO below the ship's mean tow point, m.
    pub depth: f64,
    /// The force the cable puts on the towing point, |F|, N.
    pub towfish_tension: f64,
    /// The force the cable puts on the ship's tow point, |F|, N.
    pub ship_tension: f64,
    /// Slack segments.
    pub slack_segments: usize,
    /// Is the towfish's own segment slack?
    pub towfish_segment_slack: bool,
    /// ζ, the ship's tow-point heave (up), m.
    pub heave: f64,
}

/// The coupled system.
#[derive(Debug, Clone)]
pub struct Coupled {
    pub sys: ClosedLoop,
    pub line: LumpedLine,
    /// U, m/s.
    pub speed: f64,
    pub disturbances: Vec<DisturbanceStep>,
}

/// The towfish's six loop states.
fn towfish_vector(y: &[f64]) -> StateVector {
    StateVector::from_column_slice(&y[..6])
}

/// The earth-frame velocity of the towfish's CO from its body velocities at pitch θ
/// (MODEL.md section 1: x_n = cθ x_b + sθ z_b, z_n = −sθ x_b + cθ z_b), m/s.
pub fn earth_velocity(u: f64, w: f64, theta: f64) -> Vec2 {
    let (s, c) = theta.sin_cos();
    [c * u + s * w, -s * u + c * w]
}

/// The towing point (r_cx, −h_c in body axes) of `design` in the moving earth frame, m, and
/// its velocity, m/s, from a state `y` laid out as [`ix`] (towfish u, w, q, θ, …, ξ, z): the
/// CO plus R(θ)·r_p, and v_CO + q·dR/dθ·r_p (MODEL.md §1's rotation).
pub fn towing_point(d: &crate::model::Design, y: &[f64]) -> (Vec2, Vec2) {
    let (xb, zb) = (d.r_cx, -d.h_c);
    let theta = y[ix::THETA];
    let (s, c) = theta.sin_cos();
    let q = y[ix::Q];
    let v = earth_velocity(y[ix::U], y[ix::W], theta);
    (
        [y[ix::XI] + c * xb + s * zb, y[ix::Z] - s * xb + c * zb],
        [v[0] + q * (-s * xb + c * zb), v[1] + q * (-c * xb - s * zb)],
    )
}

impl Coupled {
    /// State length: 8 towfish states and 4 per inner node.
    pub fn len(&self) -> usize {
        ix::TOWFISH + 4 * (self.line.segments - 1)
    }

    /// Whether the state is empty (never).
    pub fn is_empty(&self) -> bool {
        false
    }

    /// The towing point in the moving earth frame and its velocity ([`towing_point`]).
    pub fn towing_point(&self, y: &[f64]) -> (Vec2, Vec2) {
        towing_point(self.sys.design(), y)
    }

    /// Node positions and velocities into `sc`, then the line's forces.
    fn evaluate(&self, ship: (f64, f64), y: &[f64], sc: &mut Scratch) {
        let n = self.line.segments;
        sc.r.clear();
        sc.v.clear();
        let (r0, v0) = self.towing_point(y);
        sc.r.push(r0);
        sc.v.push(v0);
        for i in 1..n {
            let k = ix::TOWFISH + 4 * (i - 1);
            sc.r.push([y[k], y[k + 1]]);
            sc.v.push([y[k + 2], y[k + 3]]);
        }
        sc.r.push([0.0, -ship.0]);
        sc.v.push([self.speed, -ship.1]);
        self.line.evaluate(&sc.r, &sc.v, &mut sc.forces);
    }

    /// ẏ at time `t` with the ship's heave (ζ, ζ̇) = `ship`.
    pub fn rate(&self, t: f64, ship: (f64, f64), y: &[f64], dy: &mut [f64], sc: &mut Scratch) {
        self.evaluate(ship, y, sc);
        let f = sc.forces.force[0];
        let x = towfish_vector(y);
        let m_d = disturbance_at(&self.disturbances, t);
        let regime = self.sys.regime_at(&x);
        let d = self.sys.derivative_towed(&x, m_d, &regime, (f[0], -f[1]));
        dy[..6].copy_from_slice(d.as_slice());
        let v = earth_velocity(y[ix::U], y[ix::W], y[ix::THETA]);
        dy[ix::XI] = v[0] - self.speed;
        dy[ix::Z] = v[1];
        for i in 1..self.line.segments {
            let k = ix::TOWFISH + 4 * (i - 1);
            let a = self.line.inner_acceleration(i, &sc.forces);
            dy[k] = y[k + 2] - self.speed;
            dy[k + 1] = y[k + 3];
            dy[k + 2] = a[0];
            dy[k + 3] = a[1];
        }
    }

    /// The recorded quantities at time `t` (node positions left in `sc.r`).
    pub fn sample(&self, t: f64, ship: (f64, f64), y: &[f64], sc: &mut Scratch) -> SeaSample {
        self.evaluate(ship, y, sc);
        let m_d = disturbance_at(&self.disturbances, t);
        let f = &sc.forces;
        let n = self.line.segments;
        SeaSample {
            towfish: self.sys.sample(t, &towfish_vector(y), m_d),
            layback: -y[ix::XI],
            depth: y[ix::Z],
            towfish_tension: f.force[0][0].hypot(f.force[0][1]),
            ship_tension: f.force[n][0].hypot(f.force[n][1]),
            slack_segments: f.tension.iter().filter(|&&t| t == 0.0).count(),
            towfish_segment_slack: f.tension[0] == 0.0,
            heave: ship.0,
        }
    }
}
