//! The lumped-mass cable of MODEL.md section 10 (the formulation of MoorDyn, Hall & Goupee
//! 2015) in the vertical plane, earth frame (x forward, z down): N segments of unstretched
//! length l = L/N between nodes 0 (the lower end: the towfish's towing point or a point body)
//! and N (the ship's tow point). Both end nodes are moved by whoever holds them; this file
//! gives the forces on every node and the accelerations of the inner ones.
//!
//! Per segment j (nodes j, j+1): strain ε = |Δr|/l − 1, tension EA·ε + B·ε̇ along the segment
//! when ε > 0, zero when slack. Per node: weight in water w·l down, drag from the relative
//! water velocity −v (still water) split along the node's tangent (the normalised mean of the
//! adjacent segment directions), normal ½ρ d C_n l |v_n| v_n and tangential ½ρ π d C_t l
//! |v_t| v_t, mass m_c·l plus the transverse added mass ρ C_a (π d²/4) l normal to the tangent;
//! half a segment's loads and mass at each end node. Loads are per unstretched length.

use super::line::{AxialDamping, Cable};

/// Fixed-point iterations per node of [`LumpedLine::steady_shape`], at most.
const STEADY_ITERATIONS: usize = 100;
/// Change of a node's direction (sum of |components|) below which its fixed point counts as
/// found.
const STEADY_TOLERANCE: f64 = 1e-12;

/// A point in the vertical plane: (x forward, z down), m (or m/s, N).
pub type Vec2 = [f64; 2];

/// One cable discretised into segments, SI, with its per-node constants resolved.
#[derive(Debug, Clone, PartialEq)]
pub struct LumpedLine {
    /// N.
    pub segments: usize,
    /// l = L/N, unstretched segment length, m.
    pub segment_length: f64,
    /// EA, N.
    pub axial_stiffness: f64,
    /// B, N·s.
    pub axial_damping: f64,
    /// m_c·l, an inner node's mass, kg.
    pub node_mass: f64,
    /// ρ C_a (π d²/4) l, an inner node's transverse added mass, kg.
    pub node_added_mass: f64,
    /// w·l, an inner node's weight in water, N.
    pub node_weight: f64,
    /// ½ρ d C_n l, N·s²/m².
    normal_drag: f64,
    /// ½ρ π d C_t l, N·s²/m².
    tangential_drag: f64,
}

/// Node positions and velocities of one instant and the forces they give: the scratch space
/// of an integration (allocation-free after the first evaluation).
#[derive(Debug, Clone, Default)]
pub struct Scratch {
    pub r: Vec<Vec2>,
    pub v: Vec<Vec2>,
    pub forces: LineForces,
}

/// What [`LumpedLine::evaluate`] leaves for one instant (allocation-free after the first).
#[derive(Debug, Clone, Default)]
pub struct LineForces {
    /// Tension of each segment, N (0 when slack).
    pub tension: Vec<f64>,
    /// Unit direction of each segment, from its lower node to its upper one.
    pub direction: Vec<Vec2>,
    /// Each node's tangent (unit).
    pub tangent: Vec<Vec2>,
    /// Total force on each node (tension, weight, drag), N. Node 0's is the force the cable
    /// puts on whatever holds its lower end (its half segment's loads included).
    pub force: Vec<Vec2>,
}

fn dot(a: Vec2, b: Vec2) -> f64 {
    a[0] * b[0] + a[1] * b[1]
}

fn norm(a: Vec2) -> f64 {
    (a[0] * a[0] + a[1] * a[1]).sqrt()
}

impl LumpedLine {
    /// `cable` of length `length` in `segments` segments, in water of density `density` (its
    /// mass per length, transverse added-mass coefficient and axial damping from the cable).
    /// `None` when the cable is inextensible (a lumped line needs EA).
    pub fn new(cable: &Cable, length: f64, segments: usize, density: f64) -> Option<Self> {
        let ea = cable.axial_stiffness?;
        let l = length / segments as f64;
        let d = cable.diameter;
        let mass_per_length = cable.mass_per_length;
        let added_mass_coefficient = cable.added_mass_coefficient;
        // ζ of one segment's axial mode (a node m_c·l on a spring EA/l, critical damping
        // 2√(EA/l · m_c l) on Δl̇ = l ε̇): B = 2ζ·l·√(EA·m_c). MoorDyn's negative BA is
        // ζ·l·√(EA·m_c), half of this for the same number.
        let b = match cable.axial_damping {
            AxialDamping::Coefficient(b) => b,
            AxialDamping::Ratio(zeta) => 2.0 * zeta * l * (ea * mass_per_length).sqrt(),
        };
        Some(Self {
            segments,
            segment_length: l,
            axial_stiffness: ea,
            axial_damping: b,
            node_mass: mass_per_length * l,
            node_added_mass: density * added_mass_coefficient * std::f64::consts::PI * d * d / 4.0
                * l,
            node_weight: cable.weight_in_water * l,
            normal_drag: 0.5 * density * d * cable.normal_drag_coefficient * l,
            tangential_drag: 0.5
                * density
                * std::f64::consts::PI
                * d
                * cable.tangential_drag_coefficient
                * l,
        })
    }

    /// Number of nodes, N + 1.
    pub fn nodes(&self) -> usize {
        self.segments + 1
    }

    /// MODEL.md §10: a segment's tension from its end points and velocities,
    /// EA·ε + B·ε̇ when ε = |Δr|/l − 1 > 0, else 0; with the unit direction Δr/|Δr|.
    pub fn segment_tension(&self, dr: Vec2, dv: Vec2) -> (f64, Vec2) {
        let len = norm(dr);
        if len == 0.0 {
            // Two nodes at one point: no direction, no stretch.
            return (0.0, [0.0, 0.0]);
        }
        let inv = 1.0 / len;
        let dir = [dr[0] * inv, dr[1] * inv];
        let inv_l = 1.0 / self.segment_length;
        let strain = len * inv_l - 1.0;
        if strain <= 0.0 {
            return (0.0, dir);
        }
        let strain_rate = dot(dir, dv) * inv_l;
        // Damping cannot push: a segment recoiling fast enough is slack.
        let t = (self.axial_stiffness * strain + self.axial_damping * strain_rate).max(0.0);
        (t, dir)
    }

    /// MODEL.md §10: drag on a node moving at `v` through still water, tangent `q`, for a
    /// share `share` of a segment (1 inner, ½ at an end): −½ρ d C_n l |v_n| v_n −
    /// ½ρ π d C_t l |v_t| v_t, N.
    pub fn node_drag(&self, v: Vec2, q: Vec2, share: f64) -> Vec2 {
        let vt = dot(v, q);
        let vtan = [vt * q[0], vt * q[1]];
        let vn = [v[0] - vtan[0], v[1] - vtan[1]];
        let cn = share * self.normal_drag * norm(vn);
        let ct = share * self.tangential_drag * vt.abs();
        [-cn * vn[0] - ct * vtan[0], -cn * vn[1] - ct * vtan[1]]
    }

    /// Tensions, tangents and node forces at positions `r` and velocities `v` (N + 1 nodes
    /// each), into `out`.
    pub fn evaluate(&self, r: &[Vec2], v: &[Vec2], out: &mut LineForces) {
        let n = self.segments;
        assert!(r.len() == n + 1 && v.len() == n + 1);
        out.tension.resize(n, 0.0);
        out.direction.resize(n, [0.0; 2]);
        out.tangent.resize(n + 1, [0.0; 2]);
        out.force.resize(n + 1, [0.0; 2]);
        for (j, (rw, vw)) in r.windows(2).zip(v.windows(2)).enumerate() {
            let dr = [rw[1][0] - rw[0][0], rw[1][1] - rw[0][1]];
            let dv = [vw[1][0] - vw[0][0], vw[1][1] - vw[0][1]];
            let (t, dir) = self.segment_tension(dr, dv);
            out.tension[j] = t;
            out.direction[j] = dir;
        }
        // End nodes: half a segment, the one segment's direction as tangent.
        let (d0, dn) = (out.direction[0], out.direction[n - 1]);
        out.tangent[0] = d0;
        out.tangent[n] = dn;
        let t0 = out.tension[0];
        let drag = self.node_drag(v[0], d0, 0.5);
        out.force[0] = [
            drag[0] + t0 * d0[0],
            drag[1] + 0.5 * self.node_weight + t0 * d0[1],
        ];
        let tn = out.tension[n - 1];
        let drag = self.node_drag(v[n], dn, 0.5);
        out.force[n] = [
            drag[0] - tn * dn[0],
            drag[1] + 0.5 * self.node_weight - tn * dn[1],
        ];
        let w = self.node_weight;
        let (dirs, tens) = (&out.direction, &out.tension);
        for (((f, q), (dw, tw)), vi) in out.force[1..n]
            .iter_mut()
            .zip(out.tangent[1..n].iter_mut())
            .zip(dirs.windows(2).zip(tens.windows(2)))
            .zip(&v[1..n])
        {
            let (a, b) = (dw[0], dw[1]);
            let s = [a[0] + b[0], a[1] + b[1]];
            let m = norm(s);
            let t = if m > 0.0 {
                let inv = 1.0 / m;
                [s[0] * inv, s[1] * inv]
            } else {
                a
            };
            *q = t;
            let drag = self.node_drag(*vi, t, 1.0);
            *f = [
                drag[0] + tw[1] * b[0] - tw[0] * a[0],
                drag[1] + w + tw[1] * b[1] - tw[0] * a[1],
            ];
        }
    }

    /// The acceleration of a node of mass `mass` and transverse added mass `added` with
    /// tangent `q` under force `f` (MODEL.md §10: the added mass acts normal to the tangent):
    /// along q f/m, normal to it f/(m + m_a), m/s² (kg, N in).
    pub fn accelerate(f: Vec2, q: Vec2, mass: f64, added: f64) -> Vec2 {
        let ft = dot(f, q);
        let (at, an) = (1.0 / mass, 1.0 / (mass + added));
        [
            an * f[0] + (at - an) * ft * q[0],
            an * f[1] + (at - an) * ft * q[1],
        ]
    }

    /// Acceleration of inner node `i` (0 < i < N) from `forces`, m/s².
    pub fn inner_acceleration(&self, i: usize, forces: &LineForces) -> Vec2 {
        Self::accelerate(
            forces.force[i],
            forces.tangent[i],
            self.node_mass,
            self.node_added_mass,
        )
    }

    /// The fastest rate of the line's linearised axial dynamics, 1/s: the highest mode of a
    /// chain of nodes m_c·l on springs EA/l with dashpots B/l, |λ| = 2√(k/m) when
    /// underdamped, (2c + 2√(c² − k m))/m when overdamped (c = B/l, k = EA/l, m = m_c·l). An
    /// explicit step must keep |λ|·h inside its stability region.
    pub fn fastest_rate(&self) -> f64 {
        let l = self.segment_length;
        let (k, c, m) = (
            self.axial_stiffness / l,
            self.axial_damping / l,
            self.node_mass,
        );
        let disc = c * c - k * m;
        if disc <= 0.0 {
            2.0 * (k / m).sqrt()
        } else {
            (2.0 * c + 2.0 * disc.sqrt()) / m
        }
    }

    /// The line's own steady tow (MODEL.md §10's start): every node moving forward at `speed`
    /// through still water and the cable pulling its lower end's holder with `bottom_force`
    /// (earth frame, z down: (f_cx, −f_cz) for a tow force f_cx forward, f_cz up). Marched
    /// node by node from the bottom, each node in equilibrium: T_j d_j = T_{j−1} d_{j−1} −
    /// drag_j − weight_j (node 0: T_0 d_0 = F − its half loads), the drag's tangent
    /// q_j = (d_{j−1} + d_j)/|…| found by fixed-point iteration, and r_{j+1} = r_j +
    /// l(1 + T_j/EA) d_j. The discrete form of §9's equations (the same shape as N → ∞; at
    /// N = 40 on a 300 m cable within a few cm), so a calm-water run starts exactly at rest.
    /// Positions with node N at `top`; `None` when a segment would be slack, the fixed point is
    /// not found, or a segment would not climb towards the ship (z falling from node j to
    /// j + 1): the cable would not hang from the ship to its lower end.
    pub fn steady_shape(&self, speed: f64, bottom_force: Vec2, top: Vec2) -> Option<Vec<Vec2>> {
        let n = self.segments;
        let v = [speed, 0.0];
        let mut r = vec![[0.0; 2]; n + 1];
        // T_{j-1} d_{j-1} carried up, and d_{j-1}.
        let mut carried = [0.0; 2];
        let mut below: Option<Vec2> = None;
        for j in 0..n {
            let share = if j == 0 { 0.5 } else { 1.0 };
            let start = |d: Vec2| match below {
                None => d,
                Some(b) => {
                    let s = [b[0] + d[0], b[1] + d[1]];
                    let m = norm(s);
                    [s[0] / m, s[1] / m]
                }
            };
            let base = if j == 0 { bottom_force } else { carried };
            let mut d = below.unwrap_or_else(|| {
                let m = norm(bottom_force);
                [bottom_force[0] / m, bottom_force[1] / m]
            });
            let mut t = 0.0;
            let mut change = f64::INFINITY;
            for _ in 0..STEADY_ITERATIONS {
                let drag = self.node_drag(v, start(d), share);
                let p = [
                    base[0] - drag[0],
                    base[1] - drag[1] - share * self.node_weight,
                ];
                t = norm(p);
                if !(t > 0.0 && t.is_finite()) {
                    return None;
                }
                let next = [p[0] / t, p[1] / t];
                change = (next[0] - d[0]).abs() + (next[1] - d[1]).abs();
                d = next;
                if change <= 1e-15 {
                    break;
                }
            }
            // Not settled, or a segment that does not climb towards the ship (a towfish
            // pulled down, a cable hanging below its lower end): no steady tow.
            if change > STEADY_TOLERANCE || d[1] >= 0.0 {
                return None;
            }
            let chord = self.segment_length * (1.0 + t / self.axial_stiffness);
            r[j + 1] = [r[j][0] + chord * d[0], r[j][1] + chord * d[1]];
            carried = [t * d[0], t * d[1]];
            below = Some(d);
        }
        let shift = [top[0] - r[n][0], top[1] - r[n][1]];
        Some(
            r.iter()
                .map(|p| [p[0] + shift[0], p[1] + shift[1]])
                .collect(),
        )
    }
}
