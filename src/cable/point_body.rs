//! A lumped-mass cable (MODEL.md section 10) towed at speed U by a ship's tow point that heaves
//! with ζ(t), ending below in a point body (mass, volume, drag area): the case MoorDyn v2 can
//! also run, for the cross-check of tests/moordyn/point_body_heave.py. No towfish.
//!
//! Frame: earth axes (x forward, z down) moving forward with the ship at U, so that a steady
//! tow is a fixed point: a node at ξ = x − U t has ξ̇ = v_x − U, its velocity v stays the
//! earth-frame one the drag sees (still water). The ship's tow point is node N at (0, −ζ(t)).
//! Integrated with classical RK4 ([`crate::rk4`]) at a step under the line's axial stability
//! limit ([`LumpedLine::fastest_rate`]).

use super::lumped::{LumpedLine, Scratch};
use super::{Cable, CableError, GRAVITY_MPS2};
use crate::rk4::{Rk4, substeps};

/// |λ|·h of the fastest axial mode per RK4 step. RK4 is stable to 2.78 on the real axis and
/// 2.83 on the imaginary one, and within a radius of about 2.6 in every direction of the left
/// half-plane between: 2.5 keeps a few per cent of margin for the drag's small extra rates.
pub const STABLE_RATE_STEP: f64 = 2.5;

/// A body at the cable's lower end, SI.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PointBody {
    /// kg.
    pub mass: f64,
    /// m³ (buoyancy ρ V g).
    pub volume: f64,
    /// C_D·A, m²: drag ½ρ C_D A |v| v.
    pub drag_area: f64,
}

/// One sample of a point-body run.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PointBodySample {
    /// s.
    pub t: f64,
    /// How far the ship's tow point is ahead of the body, m.
    pub layback: f64,
    /// The body below the ship's mean tow point, m.
    pub depth: f64,
    /// Tension of the lowest segment (at the body), N.
    pub bottom_tension: f64,
    /// Tension of the highest segment (at the ship), N.
    pub top_tension: f64,
    /// ζ, the ship's tow-point heave (up), m.
    pub heave: f64,
}

/// The towed line and body of one run.
#[derive(Debug, Clone)]
pub struct PointBodyTow {
    pub line: LumpedLine,
    pub cable: Cable,
    pub body: PointBody,
    /// U, m/s.
    pub speed: f64,
    /// ρ, kg/m³.
    pub density: f64,
}

impl PointBodyTow {
    /// The body's weight in water, (m − ρV)·g, N.
    pub fn net_weight(&self) -> f64 {
        (self.body.mass - self.density * self.body.volume) * GRAVITY_MPS2
    }

    /// The steady tow force the cable must give the body (forward drag, upward net weight), N.
    pub fn steady_force(&self) -> (f64, f64) {
        (
            0.5 * self.density * self.body.drag_area * self.speed * self.speed,
            self.net_weight(),
        )
    }

    /// The state of a steady tow: the line's own steady shape
    /// ([`LumpedLine::steady_shape`], MODEL.md §10) for the body's steady force, every node
    /// moving at U. Layout: node i at 4i.. as (ξ, z, v_x, v_z), i < N. `None` when the shape
    /// would have a slack segment.
    pub fn steady_state(&self) -> Option<Vec<f64>> {
        let (f_cx, f_cz) = self.steady_force();
        let r = self
            .line
            .steady_shape(self.speed, [f_cx, -f_cz], [0.0, 0.0])?;
        let mut y = vec![0.0; 4 * self.line.segments];
        for (i, p) in r.iter().take(self.line.segments).enumerate() {
            y[4 * i..4 * i + 4].copy_from_slice(&[p[0], p[1], self.speed, 0.0]);
        }
        Some(y)
    }

    /// Node positions and velocities from `y` and the ship's heave (ζ, ζ̇) = `ship` into `sc`,
    /// then the line's forces.
    fn evaluate(&self, ship: (f64, f64), y: &[f64], sc: &mut Scratch) {
        sc.r.clear();
        sc.v.clear();
        for node in y.chunks_exact(4) {
            sc.r.push([node[0], node[1]]);
            sc.v.push([node[2], node[3]]);
        }
        sc.r.push([0.0, -ship.0]);
        sc.v.push([self.speed, -ship.1]);
        self.line.evaluate(&sc.r, &sc.v, &mut sc.forces);
    }

    /// ẏ with the ship's heave (ζ, ζ̇) = `ship`.
    fn rate(&self, ship: (f64, f64), y: &[f64], dy: &mut [f64], sc: &mut Scratch) {
        self.evaluate(ship, y, sc);
        let (v, forces) = (&sc.v, &sc.forces);
        for i in 0..self.line.segments {
            let a = if i == 0 {
                let vb = v[0];
                let c = 0.5 * self.density * self.body.drag_area * vb[0].hypot(vb[1]);
                let f = [
                    forces.force[0][0] - c * vb[0],
                    forces.force[0][1] - c * vb[1] + self.net_weight(),
                ];
                LumpedLine::accelerate(
                    f,
                    forces.tangent[0],
                    self.body.mass + 0.5 * self.line.node_mass,
                    0.5 * self.line.node_added_mass,
                )
            } else {
                self.line.inner_acceleration(i, forces)
            };
            dy[4 * i] = v[i][0] - self.speed;
            dy[4 * i + 1] = v[i][1];
            dy[4 * i + 2] = a[0];
            dy[4 * i + 3] = a[1];
        }
    }

    /// Runs from the steady state for `steps` intervals of `dt` with the ship's heave
    /// `ship(t) = (ζ, ζ̇)`, sampling every interval.
    pub fn run(
        &self,
        ship: impl Fn(f64) -> (f64, f64),
        dt: f64,
        steps: usize,
    ) -> Result<Vec<PointBodySample>, CableError> {
        let (forward, up) = self.steady_force();
        let mut y = self
            .steady_state()
            .ok_or(CableError::NoSteadyShape { forward, up })?;
        let sub = substeps(dt, STABLE_RATE_STEP / self.line.fastest_rate());
        let h = dt / sub as f64;
        let mut sc = Scratch::default();
        let mut rk = Rk4::new(y.len());
        let mut out = Vec::with_capacity(steps + 1);
        let sample = |t: f64, y: &[f64], sc: &mut Scratch| {
            let s = ship(t);
            self.evaluate(s, y, sc);
            PointBodySample {
                t,
                layback: -y[0],
                depth: y[1],
                bottom_tension: sc.forces.tension[0],
                top_tension: sc.forces.tension[self.line.segments - 1],
                heave: s.0,
            }
        };
        out.push(sample(0.0, &y, &mut sc));
        for k in 0..steps {
            for j in 0..sub {
                let t = k as f64 * dt + j as f64 * h;
                let mut f = |t: f64, y: &[f64], dy: &mut [f64]| self.rate(ship(t), y, dy, &mut sc);
                rk.step(&mut f, t, &mut y, h);
            }
            let t = (k + 1) as f64 * dt;
            if !y.iter().all(|x| x.is_finite()) {
                return Err(CableError::NonFinite {
                    arc_length: 0.0,
                    tension: f64::NAN,
                });
            }
            out.push(sample(t, &y, &mut sc));
        }
        Ok(out)
    }
}
