//! The cable condensed (MODEL.md §10.1): the lumped-mass line of §10 alone, its lower end
//! (the towfish's towing point) and its upper end (the ship's tow point) prescribed,
//! linearised about the steady tow and reduced to r states, for nonlinear sea runs in
//! milliseconds ([`super::condensed_run`]).
//!
//! Linearisation: the inner nodes' states x (ξ, z, v_x, v_z per node, moving earth frame) with
//! inputs u = (towing point's displacement and velocity from its steady path, earth x and z;
//! the ship's heave ζ and ζ̇) and outputs y = (the force on the towfish, the force on the ship;
//! earth x and z down), deviations from the steady tow: ẋ = A x + B u, y = C x + D u, by
//! central differences of [`LumpedLine::evaluate`].
//!
//! Reduction: modal truncation with a static correction. A = V Λ V⁻¹; mode k contributes
//! c_k b_kᵀ/(s − λ_k) to the transfer matrix, c_k = C v_k, b_kᵀ = (V⁻¹ B)_k. Modes are kept
//! in order of |λ| (a complex pair as one, its two real states (Re z, Im z)); a discarded one
//! is replaced by its zero-frequency value −c_k b_kᵀ/λ_k in D, so the static gain stays exact.
//! The order is the smallest for which the towfish force's frequency response from each
//! physical input (towing point x, towing point z, ship heave: displacement and its rate
//! together, H_j(ω) = G_j,pos + iω G_j,vel) is within [`TOLERANCE`] of the full line's, relative
//! per input column, at every frequency of a grid over [0, band]; the full line's response is
//! solved exactly at each frequency (block-tridiagonal elimination of the 4×4 node blocks), not
//! taken from the modes, so the reported error also covers the eigen-decomposition.
//!
//! What it leaves out: the cable's own nonlinearity (slack, the drag's growth with the motion,
//! large shape changes). A towing-point force that turns away from the cable (the line would go
//! slack) is flagged, not modelled.

use faer::Mat;
use nalgebra::{Complex, DMatrix, Matrix4, SMatrix};

use super::coupled::{Scratch, ix};
use super::run::{CableRunError, CableRunSetup, start};
use super::steady::SteadyTow;
use crate::cable::{LumpedLine, Vec2};

type C = Complex<f64>;
/// Inputs: towing point δx, δz, δv_x, δv_z; ship ζ, ζ̇.
pub const INPUTS: usize = 6;
/// Outputs: force on the towfish (x, z down), force on the ship (x, z down), N.
pub const OUTPUTS: usize = 4;
/// The relative frequency-response error the order is chosen for (MODEL.md §10.1: < 1 %).
pub const TOLERANCE: f64 = 0.01;
/// Modes faster than this many times the band are always stood in for (their value and slope
/// at s = 0), never kept: kept, they would set the step of every run.
pub const STAND_IN_FACTOR: f64 = 3.0;
/// Frequencies of the error grid over [0, band].
const GRID: usize = 241;
/// Relative central-difference step (of max(1, |value|)).
const FD_STEP: f64 = 1e-6;

/// One retained mode: a real eigenvalue (one state) or a complex pair (two states, Re z and
/// Im z of the mode with Im λ > 0).
#[derive(Debug, Clone, PartialEq)]
pub enum Mode {
    Real {
        lambda: f64,
        b: [f64; INPUTS],
        c: [f64; OUTPUTS],
    },
    Pair {
        sigma: f64,
        omega: f64,
        b_re: [f64; INPUTS],
        b_im: [f64; INPUTS],
        /// 2·Re c and 2·Im c: y += c2_re·p − c2_im·q.
        c2_re: [f64; OUTPUTS],
        c2_im: [f64; OUTPUTS],
    },
}

impl Mode {
    /// Real states.
    pub fn states(&self) -> usize {
        match self {
            Mode::Real { .. } => 1,
            Mode::Pair { .. } => 2,
        }
    }
}

/// The condensed cable of one steady tow.
#[derive(Debug, Clone, PartialEq)]
pub struct CondensedCable {
    /// The towfish's steady tow the line is linearised about.
    pub steady: SteadyTow,
    /// The towing point's steady position and velocity (moving earth frame).
    pub towing_point: (Vec2, Vec2),
    /// The steady outputs (force on the towfish, force on the ship; earth x, z down), N.
    pub y0: [f64; OUTPUTS],
    /// Direction of segment 0 at the steady tow (towfish to node 1).
    pub segment0: Vec2,
    /// The retained modes, slowest first.
    pub modes: Vec<Mode>,
    /// D with the discarded modes' stand-ins: their values S₀, and their slopes S₁ on the
    /// displacement inputs folded onto the rate inputs.
    pub feedthrough: [[f64; INPUTS]; OUTPUTS],
    /// The discarded modes' slopes on the rate inputs: output per towing-point acceleration
    /// (x, z) and per ζ̈ (N·s²/m). The towfish rows' towing-point part acts as added mass
    /// ([`CondensedCable::added_mass`]).
    pub acceleration: [[f64; 3]; OUTPUTS],
    /// Real states r (Σ of the modes' states) and the line's own 4(N − 1).
    pub order: usize,
    pub full_order: usize,
    /// The frequency band the order was chosen over, rad/s, and the largest relative error
    /// of the towfish force's response there.
    pub band: f64,
    pub frequency_error: f64,
    /// The smallest error any number of the slow modes (|λ| ≤ [`STAND_IN_FACTOR`]·band) reaches.
    pub frequency_error_floor: f64,
    /// The largest |λ| kept, 1/s (0 when none).
    pub fastest_kept: f64,
}

/// The line alone: its inner nodes' rates and the end forces for given ends.
struct Alone<'a> {
    line: &'a LumpedLine,
    speed: f64,
}

impl Alone<'_> {
    /// ẋ of the inner nodes and the outputs at absolute inputs `u` and states `x`.
    fn rates(&self, u: &[f64; INPUTS], x: &[f64], dx: &mut [f64], sc: &mut Scratch) -> [f64; 4] {
        let n = self.line.segments;
        sc.r.clear();
        sc.v.clear();
        sc.r.push([u[0], u[1]]);
        sc.v.push([u[2], u[3]]);
        for i in 1..n {
            let k = 4 * (i - 1);
            sc.r.push([x[k], x[k + 1]]);
            sc.v.push([x[k + 2], x[k + 3]]);
        }
        sc.r.push([0.0, -u[4]]);
        sc.v.push([self.speed, -u[5]]);
        self.line.evaluate(&sc.r, &sc.v, &mut sc.forces);
        for i in 1..n {
            let k = 4 * (i - 1);
            let a = self.line.inner_acceleration(i, &sc.forces);
            dx[k] = x[k + 2] - self.speed;
            dx[k + 1] = x[k + 3];
            dx[k + 2] = a[0];
            dx[k + 3] = a[1];
        }
        let f = &sc.forces.force;
        [f[0][0], f[0][1], f[n][0], f[n][1]]
    }
}

/// The linearised line: A (n × n, row-major), B (n × 6), C (4 × n), D (4 × 6).
struct Linear {
    n: usize,
    a: Vec<f64>,
    b: Vec<[f64; INPUTS]>,
    c: [Vec<f64>; OUTPUTS],
    d: [[f64; INPUTS]; OUTPUTS],
}

fn linearise(alone: &Alone, u0: &[f64; INPUTS], x0: &[f64]) -> Linear {
    let n = x0.len();
    let mut sc = Scratch::default();
    let (mut fp, mut fm) = (vec![0.0; n], vec![0.0; n]);
    let mut a = vec![0.0; n * n];
    let mut c: [Vec<f64>; OUTPUTS] = std::array::from_fn(|_| vec![0.0; n]);
    let mut x = x0.to_vec();
    for j in 0..n {
        let h = FD_STEP * x0[j].abs().max(1.0);
        x[j] = x0[j] + h;
        let yp = alone.rates(u0, &x, &mut fp, &mut sc);
        x[j] = x0[j] - h;
        let ym = alone.rates(u0, &x, &mut fm, &mut sc);
        x[j] = x0[j];
        for i in 0..n {
            a[i * n + j] = (fp[i] - fm[i]) / (2.0 * h);
        }
        for (o, row) in c.iter_mut().enumerate() {
            row[j] = (yp[o] - ym[o]) / (2.0 * h);
        }
    }
    let mut b = vec![[0.0; INPUTS]; n];
    let mut d = [[0.0; INPUTS]; OUTPUTS];
    let mut u = *u0;
    for j in 0..INPUTS {
        let h = FD_STEP * u0[j].abs().max(1.0);
        u[j] = u0[j] + h;
        let yp = alone.rates(&u, x0, &mut fp, &mut sc);
        u[j] = u0[j] - h;
        let ym = alone.rates(&u, x0, &mut fm, &mut sc);
        u[j] = u0[j];
        for i in 0..n {
            b[i][j] = (fp[i] - fm[i]) / (2.0 * h);
        }
        for o in 0..OUTPUTS {
            d[o][j] = (yp[o] - ym[o]) / (2.0 * h);
        }
    }
    Linear { n, a, b, c, d }
}

/// Physical input columns: towing point x, towing point z, ship heave (each its displacement
/// and rate inputs together at s = iω).
const PHYSICAL: [(usize, usize); 3] = [(0, 2), (1, 3), (4, 5)];

/// The towfish force's response (2 × 3, physical inputs) of a transfer matrix G(iω) (4 × 6).
fn physical(g: &[[C; INPUTS]; OUTPUTS], w: f64) -> [[C; 3]; 2] {
    let iw = C::new(0.0, w);
    std::array::from_fn(|o| std::array::from_fn(|j| g[o][PHYSICAL[j].0] + iw * g[o][PHYSICAL[j].1]))
}

impl Linear {
    /// The full line's transfer matrix at s = iω: D + C (iω − A)⁻¹ B, the nodes' 4×4 blocks
    /// eliminated from the ship down to node 1 and substituted back (A couples only
    /// neighbouring nodes).
    fn response(&self, w: f64) -> [[C; INPUTS]; OUTPUTS] {
        let m = self.n / 4;
        let mut g = self.d.map(|row| row.map(C::from));
        if m == 0 {
            return g;
        }
        let iw = C::new(0.0, w);
        let blk = |r: usize, c: usize| -> Matrix4<C> {
            Matrix4::from_fn(|i, j| {
                let v = -C::from(self.a[(4 * r + i) * self.n + 4 * c + j]);
                if r == c && i == j { v + iw } else { v }
            })
        };
        let rhs = |r: usize| SMatrix::<C, 4, INPUTS>::from_fn(|i, j| C::from(self.b[4 * r + i][j]));
        // Forward: S_0 = D_0, S_k = D_k − L_k S_{k−1}⁻¹ U_{k−1}; R likewise. Then back.
        let mut s_inv: Vec<Matrix4<C>> = Vec::with_capacity(m);
        let mut r: Vec<SMatrix<C, 4, INPUTS>> = Vec::with_capacity(m);
        for k in 0..m {
            let (mut s, mut rk) = (blk(k, k), rhs(k));
            if k > 0 {
                let l = blk(k, k - 1);
                let x = l * s_inv[k - 1];
                s -= x * blk(k - 1, k);
                rk -= x * r[k - 1];
            }
            s_inv.push(
                s.try_inverse()
                    .unwrap_or_else(|| Matrix4::from_element(C::new(f64::NAN, 0.0))),
            );
            r.push(rk);
        }
        let mut xs = vec![SMatrix::<C, 4, INPUTS>::zeros(); m];
        for k in (0..m).rev() {
            let mut rk = r[k];
            if k + 1 < m {
                rk -= blk(k, k + 1) * xs[k + 1];
            }
            xs[k] = s_inv[k] * rk;
        }
        for (o, row) in g.iter_mut().enumerate() {
            for (j, cell) in row.iter_mut().enumerate() {
                let mut acc = C::new(0.0, 0.0);
                for (k, xk) in xs.iter().enumerate() {
                    for i in 0..4 {
                        acc += C::from(self.c[o][4 * k + i]) * xk[(i, j)];
                    }
                }
                *cell += acc;
            }
        }
        g
    }
}

/// A mode in complex form: λ, c = C v (4), b = (V⁻¹ B)_k (6); `pair` when Im λ > 0 (its
/// conjugate implied).
#[derive(Debug, Clone)]
struct Complexmode {
    lambda: C,
    c: [C; OUTPUTS],
    b: [C; INPUTS],
    pair: bool,
}

impl Complexmode {
    /// Its contribution to G(s): c bᵀ/(s − λ) (+ the conjugate's for a pair).
    fn at(&self, s: C) -> [[C; INPUTS]; OUTPUTS] {
        std::array::from_fn(|o| {
            std::array::from_fn(|j| {
                let v = self.c[o] * self.b[j] / (s - self.lambda);
                if self.pair {
                    v + (self.c[o] * self.b[j]).conj() / (s - self.lambda.conj())
                } else {
                    v
                }
            })
        })
    }

    /// What stands in for it when discarded: its value S₀ = −c bᵀ/λ and slope
    /// S₁ = −c bᵀ/λ² at s = 0 (c bᵀ/(s − λ) ≈ S₀ + s S₁ for |s| ≪ |λ|; each with the
    /// conjugate's for a pair).
    fn quasi_static(&self) -> ([[C; INPUTS]; OUTPUTS], [[C; INPUTS]; OUTPUTS]) {
        let s0 = self.at(C::new(0.0, 0.0));
        let s1 = std::array::from_fn(|o| {
            std::array::from_fn(|j| {
                let v = -self.c[o] * self.b[j] / (self.lambda * self.lambda);
                if self.pair { v + v.conj() } else { v }
            })
        });
        (s0, s1)
    }

    /// Its error as a stand-in at s: the mode's response minus S₀ + s S₁.
    fn stand_in_error(&self, s: C) -> [[C; INPUTS]; OUTPUTS] {
        let (s0, s1) = self.quasi_static();
        let g = self.at(s);
        std::array::from_fn(|o| std::array::from_fn(|j| g[o][j] - s0[o][j] - s * s1[o][j]))
    }

    fn to_mode(&self) -> Mode {
        if self.pair {
            Mode::Pair {
                sigma: self.lambda.re,
                omega: self.lambda.im,
                b_re: self.b.map(|v| v.re),
                b_im: self.b.map(|v| v.im),
                c2_re: self.c.map(|v| 2.0 * v.re),
                c2_im: self.c.map(|v| 2.0 * v.im),
            }
        } else {
            Mode::Real {
                lambda: self.lambda.re,
                b: self.b.map(|v| v.re),
                c: self.c.map(|v| v.re),
            }
        }
    }
}

fn modes_of(lin: &Linear) -> Result<Vec<Complexmode>, CableRunError> {
    let n = lin.n;
    let a = Mat::<f64>::from_fn(n, n, |i, j| lin.a[i * n + j]);
    let eig = a
        .eigen()
        .map_err(|e| CableRunError::Invalid(format!("the cable's eigen-decomposition: {e:?}")))?;
    let (u, values) = (eig.U(), eig.S().column_vector());
    let v = DMatrix::<C>::from_fn(n, n, |i, j| {
        let z = u[(i, j)];
        C::new(z.re, z.im)
    });
    let b = DMatrix::<C>::from_fn(n, INPUTS, |i, j| C::from(lin.b[i][j]));
    let wb =
        v.clone().lu().solve(&b).ok_or_else(|| {
            CableRunError::Invalid("the cable's eigenvectors are singular".into())
        })?;
    let mut out = Vec::new();
    for k in 0..n {
        let l = values[k];
        if l.im < 0.0 {
            continue;
        }
        let pair = l.im > 0.0;
        let mut c = [C::new(0.0, 0.0); OUTPUTS];
        for (o, co) in c.iter_mut().enumerate() {
            for i in 0..n {
                *co += C::from(lin.c[o][i]) * v[(i, k)];
            }
        }
        let mut bk: [C; INPUTS] = std::array::from_fn(|j| wb[(k, j)]);
        // Scale the modal coordinate so that |c| (towfish force) is 1 N: states in newtons.
        let scale = c[0].norm().hypot(c[1].norm());
        if scale > 0.0 && scale.is_finite() {
            c.iter_mut().for_each(|x| *x /= scale);
            bk.iter_mut().for_each(|x| *x *= scale);
        }
        out.push(Complexmode {
            lambda: C::new(l.re, l.im),
            c,
            b: bk,
            pair,
        });
    }
    let states: usize = out.iter().map(|m| if m.pair { 2 } else { 1 }).sum();
    if states != n {
        return Err(CableRunError::Invalid(format!(
            "the cable's eigenvalues do not pair up ({states} real states for {n})"
        )));
    }
    if let Some(m) = out.iter().find(|m| m.lambda.re >= 0.0) {
        return Err(CableRunError::Invalid(format!(
            "the cable linearised about its steady tow has a mode that does not decay (λ = {:.4} \
             {:+.4}i 1/s): it cannot be condensed",
            m.lambda.re, m.lambda.im
        )));
    }
    out.sort_by(|p, q| p.lambda.norm().total_cmp(&q.lambda.norm()));
    Ok(out)
}

/// The largest relative error (per physical input column) of `approx` against `exact` over
/// the frequencies.
fn relative_error(exact: &[[[C; 3]; 2]], approx: &[[[C; 3]; 2]]) -> f64 {
    let mut worst = 0.0_f64;
    for (e, a) in exact.iter().zip(approx) {
        for j in 0..3 {
            let (mut num, mut den) = (0.0, 0.0);
            for o in 0..2 {
                num += (e[o][j] - a[o][j]).norm_sqr();
                den += e[o][j].norm_sqr();
            }
            if den > 0.0 {
                worst = worst.max((num / den).sqrt());
            } else if num > 0.0 {
                worst = f64::INFINITY;
            }
        }
    }
    worst
}

impl CondensedCable {
    /// The condensed cable of `setup`'s steady tow, its order chosen over [0, `band`] rad/s
    /// (MODEL.md §10.1: 3× the highest encounter frequency of the sea state).
    pub fn new(setup: &CableRunSetup, band: f64) -> Result<Self, CableRunError> {
        if !(band.is_finite() && band > 0.0) {
            return Err(CableRunError::Invalid(format!(
                "the condensed cable's frequency band must be > 0 rad/s, got {band}"
            )));
        }
        let (coupled, y0, steady) = start(setup)?;
        let speed = coupled.speed;
        let alone = Alone {
            line: &coupled.line,
            speed,
        };
        let (tp, vtp) = coupled.towing_point(&y0);
        let u0 = [tp[0], tp[1], vtp[0], vtp[1], 0.0, 0.0];
        let x0 = &y0[ix::TOWFISH..];
        let mut sc = Scratch::default();
        let mut dx = vec![0.0; x0.len()];
        let y_steady = alone.rates(&u0, x0, &mut dx, &mut sc);
        let segment0 = sc.forces.direction[0];
        let lin = linearise(&alone, &u0, x0);
        let omegas: Vec<f64> = (0..GRID)
            .map(|i| band * i as f64 / (GRID - 1) as f64)
            .collect();
        let exact: Vec<[[C; 3]; 2]> = omegas
            .iter()
            .map(|&w| physical(&lin.response(w), w))
            .collect();
        let mut modes = if lin.n > 0 {
            modes_of(&lin)?
        } else {
            Vec::new()
        };
        // Each mode's error when discarded (its dynamic part beyond its static value), relative
        // per input column and frequency: modes are kept in order of it, largest first.
        let discarded = |m: &Complexmode| -> f64 {
            let approx: Vec<[[C; 3]; 2]> = omegas
                .iter()
                .zip(&exact)
                .map(|(&w, e)| {
                    let p = physical(&m.stand_in_error(C::new(0.0, w)), w);
                    std::array::from_fn(|o| std::array::from_fn(|j| e[o][j] + p[o][j]))
                })
                .collect();
            relative_error(&exact, &approx)
        };
        let mut weight: Vec<(f64, Complexmode)> =
            modes.drain(..).map(|m| (discarded(&m), m)).collect();
        weight.sort_by(|a, b| b.0.total_cmp(&a.0));
        let zero = [[C::new(0.0, 0.0); INPUTS]; OUTPUTS];
        let (mut modes, fast): (Vec<Complexmode>, Vec<Complexmode>) = weight
            .into_iter()
            .map(|(_, m)| m)
            .partition(|m| m.lambda.norm() <= STAND_IN_FACTOR * band);
        let slow = modes.len();
        modes.extend(fast);
        // Every mode's response on the grid and its stand-in's (S₀ + iω S₁), once.
        let at: Vec<Vec<[[C; INPUTS]; OUTPUTS]>> = modes
            .iter()
            .map(|m| {
                omegas
                    .iter()
                    .map(|&w| m.stand_in_error(C::new(0.0, w)))
                    .collect()
            })
            .collect();
        let stand_ins: Vec<_> = modes.iter().map(Complexmode::quasi_static).collect();
        let (all0, all1) = stand_ins.iter().fold((zero, zero), |(a0, a1), (s0, s1)| {
            (add(a0, *s0), add(a1, *s1))
        });
        let d = lin.d.map(|row| row.map(C::from));
        // The model with every mode discarded, then each kept mode's correction added.
        let mut approx_g: Vec<[[C; INPUTS]; OUTPUTS]> = omegas
            .iter()
            .map(|&w| {
                let iw = C::new(0.0, w);
                std::array::from_fn(|o| {
                    std::array::from_fn(|j| d[o][j] + all0[o][j] + iw * all1[o][j])
                })
            })
            .collect();
        // The error after each kept mode (slowest-to-discard first), then the order: the
        // fewest within TOLERANCE of the best the slow modes reach.
        let mut errors = Vec::with_capacity(slow + 1);
        #[allow(clippy::needless_range_loop)]
        for keep in 0..=slow {
            let approx: Vec<[[C; 3]; 2]> = approx_g
                .iter()
                .zip(&omegas)
                .map(|(g, &w)| physical(g, w))
                .collect();
            errors.push(relative_error(&exact, &approx));
            if let Some(next) = at.get(keep).filter(|_| keep < slow) {
                for (g, a) in approx_g.iter_mut().zip(next) {
                    *g = add(*g, *a);
                }
            }
        }
        let floor = errors.iter().copied().fold(f64::INFINITY, f64::min);
        let keep = errors
            .iter()
            .position(|&e| e < TOLERANCE || e <= floor + TOLERANCE)
            .unwrap_or(slow);
        let error = errors[keep];
        let (mut s0, mut s1) = (all0, all1);
        for (k0, k1) in &stand_ins[..keep] {
            s0 = sub(s0, *k0);
            s1 = sub(s1, *k1);
        }
        // Time domain: s·(displacement) is the rate input, folded onto it; s·(rate) is an
        // acceleration (the towing point's, taken as added mass on the towfish; ζ̈).
        let mut feedthrough = add(d, s0).map(|row| row.map(|v| v.re));
        for (o, row) in feedthrough.iter_mut().enumerate() {
            for &(pos, rate) in &PHYSICAL {
                row[rate] += s1[o][pos].re;
            }
        }
        let acceleration =
            std::array::from_fn(|o| std::array::from_fn(|j| s1[o][PHYSICAL[j].1].re));
        let mut chosen: Vec<&Complexmode> = modes[..keep].iter().collect();
        chosen.sort_by(|p, q| p.lambda.norm().total_cmp(&q.lambda.norm()));
        let retained: Vec<Mode> = chosen.iter().map(|m| m.to_mode()).collect();
        Ok(Self {
            steady,
            towing_point: (tp, vtp),
            y0: y_steady,
            segment0,
            order: retained.iter().map(Mode::states).sum(),
            full_order: lin.n,
            modes: retained,
            feedthrough,
            acceleration,
            band,
            frequency_error: error,
            frequency_error_floor: floor,
            fastest_kept: modes[..keep]
                .iter()
                .map(|m| m.lambda.norm())
                .fold(0.0, f64::max),
        })
    }

    /// The discarded modes' towing-point inertia as a mass matrix on the towfish's (u, w, q)
    /// at pitch θ: −Jᵀ M_a J, M_a the towfish rows' acceleration slopes (N per m/s², earth
    /// x and z down) and J the towing point's velocity in ν (MODEL.md §1's rotation of r_p =
    /// (r_cx, −h_c)); the generalized force of an earth force at the towing point is Jᵀ F.
    pub fn added_mass(&self, design: &crate::model::Design, theta: f64) -> nalgebra::Matrix3<f64> {
        let (xb, zb) = (design.r_cx, -design.h_c);
        let (s, c) = theta.sin_cos();
        let j = nalgebra::Matrix2x3::new(c, s, -s * xb + c * zb, -s, c, -c * xb - s * zb);
        let ma = nalgebra::Matrix2::new(
            self.acceleration[0][0],
            self.acceleration[0][1],
            self.acceleration[1][0],
            self.acceleration[1][1],
        );
        -(j.transpose() * ma * j)
    }

    /// ż of the reduced states `z` and the outputs y (N) at input deviations `u`.
    #[inline(always)]
    pub fn rates(&self, z: &[f64], u: &[f64; INPUTS], dz: &mut [f64]) -> [f64; OUTPUTS] {
        let mut y = self.y0;
        for (o, yo) in y.iter_mut().enumerate() {
            let d = &self.feedthrough[o];
            *yo += d.iter().zip(u).map(|(a, b)| a * b).sum::<f64>();
        }
        let dot = |b: &[f64; INPUTS]| b.iter().zip(u).map(|(a, b)| a * b).sum::<f64>();
        let mut k = 0;
        for m in &self.modes {
            match m {
                Mode::Real { lambda, b, c } => {
                    dz[k] = lambda * z[k] + dot(b);
                    for o in 0..OUTPUTS {
                        y[o] += c[o] * z[k];
                    }
                    k += 1;
                }
                Mode::Pair {
                    sigma,
                    omega,
                    b_re,
                    b_im,
                    c2_re,
                    c2_im,
                } => {
                    let (p, q) = (z[k], z[k + 1]);
                    dz[k] = sigma * p - omega * q + dot(b_re);
                    dz[k + 1] = omega * p + sigma * q + dot(b_im);
                    for o in 0..OUTPUTS {
                        y[o] += c2_re[o] * p - c2_im[o] * q;
                    }
                    k += 2;
                }
            }
        }
        y
    }
}

fn add(a: [[C; INPUTS]; OUTPUTS], b: [[C; INPUTS]; OUTPUTS]) -> [[C; INPUTS]; OUTPUTS] {
    std::array::from_fn(|o| std::array::from_fn(|j| a[o][j] + b[o][j]))
}

fn sub(a: [[C; INPUTS]; OUTPUTS], b: [[C; INPUTS]; OUTPUTS]) -> [[C; INPUTS]; OUTPUTS] {
    std::array::from_fn(|o| std::array::from_fn(|j| a[o][j] - b[o][j]))
}

/// MODEL.md §10.1's band for a ship heave with components at encounter frequencies
/// `omega_e` (rad/s) of amplitudes `amplitude`: 3× the highest |ω_e| that carries any
/// amplitude, rad/s (`None` for calm water).
pub fn band_of(omega_e: &[f64], amplitude: &[f64]) -> Option<f64> {
    omega_e
        .iter()
        .zip(amplitude)
        .filter(|(_, a)| **a > 0.0)
        .map(|(w, _)| 3.0 * w.abs())
        .reduce(f64::max)
}
