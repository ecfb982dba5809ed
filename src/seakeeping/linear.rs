//! The towfish–cable loop linearised about its steady tow (MODEL.md section 10) and its
//! response to the ship's heave in the frequency domain: the pitch, depth and elevator RMS a
//! sea state gives, without a time-domain run.
//!
//! The coupled state y (towfish u, w, q, θ, e_I, δ, ξ, z, then 4 per inner node) obeys
//! ẏ ≈ A (y − y*) + b₀ ζ + b₁ ζ̇ near the steady tow y* ([`super::start`]); A and b are
//! central differences of [`Coupled::rate`]. A heave ζ = Re(ζ̂ e^{iωt}) gives
//! (iω − A) ŷ = (b₀ + iω b₁) ζ̂. The cable's rows couple only neighbouring nodes (a
//! node's tangent, tension and drag involve its neighbours), and the towfish meets the cable
//! only through node 1: so the inner nodes are eliminated from the ship down to node 1
//! (block-tridiagonal elimination, 4×4 blocks) once per frequency, leaving an 8×8 complex
//! system for the towfish per frequency. The controller enters only the towfish's rows, so a
//! gain search re-solves only that small system ([`Eliminated::response`]).
//!
//! Statistics: for ζ = Σ a_i cos(ω_e,i t + ε_i) (a sea state's components, [`Realisation`])
//! the linear response's long-time mean square is Σ a_i²/2 |ŷ(ω_e,i)|² whatever the phases
//! (distinct frequencies: the cross terms average out): the spectral RMS is the time-domain
//! RMS of the linearised loop over a long record.
//! It leaves out what is not linear: saturation, the rate limit, stall, slack, and the drag's
//! growth with the motion (quadratic drag is linearised about the steady flow).

use faer::Mat;
use nalgebra::{Complex, Matrix4, SMatrix, SVector, Vector4};

use super::coupled::{Coupled, Scratch, ix};
use super::run::{CableRunError, CableRunSetup, start};
use super::steady::SteadyTow;
use crate::dynamics::StateVector;
use crate::model::Controller;
use crate::sea::Realisation;

type C = Complex<f64>;
/// Towfish states in the coupled vector (u, w, q, θ, e_I, δ, ξ, z).
const F: usize = ix::TOWFISH;
/// Relative central-difference step (of max(1, |y_j|)).
const FD_STEP: f64 = 1e-6;

/// The towfish's rows of the Jacobian for one controller: what a gain search changes.
#[derive(Debug, Clone, PartialEq)]
pub struct TowfishBlock {
    /// ∂ẏ_f/∂y_f (8×8); an inactive δ (ideal actuator) has the row −e_δ (decoupled, decays).
    pub a_ff: SMatrix<f64, F, F>,
    /// ∂ẏ_f/∂(node 1's ξ, z, v_x, v_z) (zero with a single segment).
    pub a_f1: SMatrix<f64, F, 4>,
    /// ∂δ/∂y_f: the elevator angle as a linear output.
    pub c_delta: SVector<f64, F>,
}

/// The coupled loop linearised about its steady tow.
#[derive(Debug, Clone)]
pub struct LinearTow {
    coupled: Coupled,
    /// y*.
    y0: Vec<f64>,
    pub steady: SteadyTow,
    /// Dense A, row-major (n × n), for the base controller.
    jacobian: Vec<f64>,
    /// b₀ = ∂ẏ/∂ζ and b₁ = ∂ẏ/∂ζ̇.
    heave_input: [Vec<f64>; 2],
    /// ∂(node 1's rates)/∂y_f.
    a_1f: SMatrix<f64, 4, F>,
    /// A_ii, A_{i,i+1}, A_{i+1,i} of the inner nodes (index i − 1).
    diag: Vec<Matrix4<f64>>,
    upper: Vec<Matrix4<f64>>,
    lower: Vec<Matrix4<f64>>,
}

/// Central differences of the coupled rate at `y` in the columns `cols` (all rows).
fn columns(
    c: &Coupled,
    y: &[f64],
    cols: impl Iterator<Item = usize>,
    sc: &mut Scratch,
) -> Vec<(usize, Vec<f64>)> {
    let n = y.len();
    let (mut fp, mut fm) = (vec![0.0; n], vec![0.0; n]);
    let mut yy = y.to_vec();
    cols.map(|j| {
        let h = FD_STEP * y[j].abs().max(1.0);
        yy[j] = y[j] + h;
        c.rate(0.0, (0.0, 0.0), &yy, &mut fp, sc);
        yy[j] = y[j] - h;
        c.rate(0.0, (0.0, 0.0), &yy, &mut fm, sc);
        yy[j] = y[j];
        (
            j,
            fp.iter()
                .zip(&fm)
                .map(|(p, m)| (p - m) / (2.0 * h))
                .collect(),
        )
    })
    .collect()
}

/// Where inner node `k` (1-based) starts in the state vector.
fn node(k: usize) -> usize {
    F + 4 * (k - 1)
}

impl LinearTow {
    /// Linearise `setup` about its steady tow (its controller is the base one).
    pub fn new(setup: &CableRunSetup) -> Result<Self, CableRunError> {
        let (coupled, y0, steady) = start(setup)?;
        let n = y0.len();
        let mut sc = Scratch::default();
        let mut jacobian = vec![0.0; n * n];
        for (j, col) in columns(&coupled, &y0, 0..n, &mut sc) {
            for (i, v) in col.into_iter().enumerate() {
                jacobian[i * n + j] = v;
            }
        }
        let h = FD_STEP;
        let heave_input = [0, 1].map(|k| {
            let (mut fp, mut fm) = (vec![0.0; n], vec![0.0; n]);
            let (plus, minus) = if k == 0 {
                ((h, 0.0), (-h, 0.0))
            } else {
                ((0.0, h), (0.0, -h))
            };
            coupled.rate(0.0, plus, &y0, &mut fp, &mut sc);
            coupled.rate(0.0, minus, &y0, &mut fm, &mut sc);
            fp.iter()
                .zip(&fm)
                .map(|(p, m)| (p - m) / (2.0 * h))
                .collect::<Vec<f64>>()
        });
        let m = coupled.line.segments - 1;
        let at = |i: usize, j: usize| jacobian[i * n + j];
        let block = |r: usize, c: usize| Matrix4::from_fn(|i, j| at(r + i, c + j));
        let a_1f = if m > 0 {
            SMatrix::<f64, 4, F>::from_fn(|i, j| at(node(1) + i, j))
        } else {
            SMatrix::zeros()
        };
        let diag = (1..=m).map(|k| block(node(k), node(k))).collect();
        let upper = (1..m).map(|k| block(node(k), node(k + 1))).collect();
        let lower = (1..m).map(|k| block(node(k + 1), node(k))).collect();
        Ok(Self {
            coupled,
            y0,
            steady,
            jacobian,
            heave_input,
            a_1f,
            diag,
            upper,
            lower,
        })
    }

    /// State length n.
    pub fn len(&self) -> usize {
        self.y0.len()
    }

    /// Whether the state is empty (never).
    pub fn is_empty(&self) -> bool {
        false
    }

    /// The steady state y* linearised about.
    pub fn equilibrium(&self) -> &[f64] {
        &self.y0
    }

    /// The dense Jacobian A (row-major) with the base controller.
    pub fn jacobian(&self) -> &[f64] {
        &self.jacobian
    }

    /// b₀ = ∂ẏ/∂ζ and b₁ = ∂ẏ/∂ζ̇.
    pub fn heave_input(&self) -> &[Vec<f64>; 2] {
        &self.heave_input
    }

    /// The largest |A_ij| outside the block-tridiagonal pattern the elimination assumes
    /// (towfish ↔ node 1, node k ↔ nodes k ± 1): zero up to rounding.
    pub fn outside_pattern(&self) -> f64 {
        let n = self.len();
        let group = |i: usize| if i < F { 0 } else { 1 + (i - F) / 4 };
        let mut worst = 0.0_f64;
        for i in 0..n {
            for j in 0..n {
                if group(i).abs_diff(group(j)) > 1 {
                    worst = worst.max(self.jacobian[i * n + j].abs());
                }
            }
        }
        worst
    }

    /// The towfish's rows under `controller` (same vehicle, actuator and steady tow: the
    /// steady state's only gain-dependent part, e_I = δ*/K_i, is moved with it).
    pub fn towfish_block(&self, controller: &Controller) -> TowfishBlock {
        let mut c = self.coupled.clone();
        c.sys.controller = controller.clone();
        let mut y = self.y0.clone();
        y[ix::E_I] = self.steady.delta / controller.ki;
        let mut sc = Scratch::default();
        let node1 = if c.line.segments > 1 {
            node(1)..node(1) + 4
        } else {
            0..0
        };
        let cols = columns(&c, &y, (0..F).chain(node1), &mut sc);
        let mut a_ff = SMatrix::<f64, F, F>::zeros();
        let mut a_f1 = SMatrix::<f64, F, 4>::zeros();
        for (j, col) in cols {
            for i in 0..F {
                if j < F {
                    a_ff[(i, j)] = col[i];
                } else {
                    a_f1[(i, j - node(1))] = col[i];
                }
            }
        }
        if !c.sys.actuator.has_state() {
            a_ff.row_mut(ix::DELTA).fill(0.0);
            a_ff[(ix::DELTA, ix::DELTA)] = -1.0;
        }
        let mut c_delta = SVector::<f64, F>::zeros();
        for j in 0..6 {
            let h = FD_STEP * y[j].abs().max(1.0);
            let mut x = StateVector::from_column_slice(&y[..6]);
            x[j] = y[j] + h;
            let p = c.sys.elevator(&x).0;
            x[j] = y[j] - h;
            let m = c.sys.elevator(&x).0;
            c_delta[j] = (p - m) / (2.0 * h);
        }
        TowfishBlock {
            a_ff,
            a_f1,
            c_delta,
        }
    }

    /// The cable eliminated at `omegas` (rad/s, ≥ 0): what the towfish sees of it.
    pub fn eliminate(&self, omegas: &[f64]) -> Eliminated {
        let m = self.diag.len();
        let b = |i: usize, w: f64| C::new(self.heave_input[0][i], w * self.heave_input[1][i]);
        let entries = omegas
            .iter()
            .map(|&w| {
                let iw = C::new(0.0, w);
                let b_f = SVector::<C, F>::from_fn(|i, _| b(i, w));
                if m == 0 {
                    return Frequency {
                        omega: w,
                        p: SMatrix::zeros(),
                        r: SVector::zeros(),
                        b_f,
                    };
                }
                let d = |k: usize| -> Matrix4<C> {
                    Matrix4::<C>::identity() * iw - self.diag[k - 1].map(C::from)
                };
                let rhs = |k: usize| Vector4::<C>::from_fn(|i, _| b(node(k) + i, w));
                // From the ship (node m) down to node 1: S_k = D_k − U_k S_{k+1}⁻¹ L_{k+1},
                // R_k = b_k − U_k S_{k+1}⁻¹ R_{k+1}, with U_k = −A_{k,k+1}, L_{k+1} = −A_{k+1,k}.
                let mut s = d(m);
                let mut r = rhs(m);
                for k in (1..m).rev() {
                    let inv = s.try_inverse().unwrap_or_else(singular);
                    let u = -self.upper[k - 1].map(C::from);
                    let l = -self.lower[k - 1].map(C::from);
                    let x = u * inv;
                    s = d(k) - x * l;
                    r = rhs(k) - x * r;
                }
                let inv = s.try_inverse().unwrap_or_else(singular);
                Frequency {
                    omega: w,
                    p: inv * self.a_1f.map(C::from),
                    r: inv * r,
                    b_f,
                }
            })
            .collect();
        Eliminated { entries }
    }

    /// Eigen-analysis of the whole linearised loop (towfish, controller and cable) with the
    /// towfish's rows of `block`: the largest real part, 1/s (< 0: stable). An ideal
    /// actuator's δ (no state) is left out.
    pub fn max_real_part(&self, block: &TowfishBlock) -> Result<f64, String> {
        let n = self.len();
        let mut a = self.jacobian.clone();
        for i in 0..F {
            for j in 0..F {
                a[i * n + j] = block.a_ff[(i, j)];
            }
            if n > F {
                for j in 0..4 {
                    a[i * n + node(1) + j] = block.a_f1[(i, j)];
                }
            }
        }
        let keep: Vec<usize> = (0..n)
            .filter(|&i| i != ix::DELTA || self.coupled.sys.actuator.has_state())
            .collect();
        let k = keep.len();
        let mat = Mat::<f64>::from_fn(k, k, |i, j| a[keep[i] * n + keep[j]]);
        let eig = mat.eigenvalues().map_err(|e| format!("{e:?}"))?;
        Ok(eig.iter().map(|l| l.re).fold(f64::NEG_INFINITY, f64::max))
    }
}

/// A block that cannot be inverted (the cable resonant without damping at this frequency):
/// NaN, so that every response through it is NaN and a search ranks it infeasible.
fn singular() -> Matrix4<C> {
    Matrix4::from_element(C::new(f64::NAN, f64::NAN))
}

/// The cable eliminated at one frequency: node 1 = P ŷ_f + r ζ̂.
#[derive(Debug, Clone, PartialEq)]
struct Frequency {
    omega: f64,
    p: SMatrix<C, 4, F>,
    r: SVector<C, 4>,
    /// The heave's direct forcing of the towfish's rows (only with a single segment).
    b_f: SVector<C, F>,
}

/// The cable eliminated at a list of frequencies ([`LinearTow::eliminate`]).
#[derive(Debug, Clone, PartialEq)]
pub struct Eliminated {
    entries: Vec<Frequency>,
}

/// The towfish's complex amplitudes per unit heave at one frequency.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Response {
    /// rad/s.
    pub omega: f64,
    /// θ̂, rad per m.
    pub pitch: C,
    /// ẑ, the CO's depth, m per m.
    pub depth: C,
    /// δ̂, rad per m.
    pub elevator: C,
}

/// RMS values of the linearised loop in a sea state (SI: rad, m, rad/s).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SpectralRms {
    /// RMS of θ − θ_d, rad.
    pub pitch: f64,
    /// RMS of the CO's depth about its mean, m.
    pub depth: f64,
    /// RMS of δ − δ*, rad.
    pub elevator: f64,
    /// RMS of δ̇, rad/s.
    pub elevator_rate: f64,
}

impl Eliminated {
    /// The frequencies, rad/s.
    pub fn omegas(&self) -> Vec<f64> {
        self.entries.iter().map(|e| e.omega).collect()
    }

    /// The towfish's response per unit heave at each frequency under `block`:
    /// (iω − A_ff − A_f1 P) ŷ_f = b_f + A_f1 r.
    pub fn response(&self, block: &TowfishBlock) -> Vec<Response> {
        let a_ff = block.a_ff.map(C::from);
        let a_f1 = block.a_f1.map(C::from);
        let c_delta = block.c_delta.map(C::from);
        self.entries
            .iter()
            .map(|e| {
                let m = SMatrix::<C, F, F>::identity() * C::new(0.0, e.omega) - a_ff - a_f1 * e.p;
                let rhs = e.b_f + a_f1 * e.r;
                let y = m
                    .lu()
                    .solve(&rhs)
                    .unwrap_or_else(|| SVector::from_element(C::new(f64::NAN, f64::NAN)));
                Response {
                    omega: e.omega,
                    pitch: y[ix::THETA],
                    depth: y[ix::Z],
                    elevator: c_delta.dot(&y),
                }
            })
            .collect()
    }

    /// The RMS values (rad, m, rad, rad/s) for heave components of amplitudes `amplitudes`
    /// (m) at these frequencies: MODEL.md §10's ζ = Σ a_i cos(ω_e,i t + ε_i) through the
    /// linearised loop has the long-time mean square σ² = Σ a_i²/2 |ŷ(ω_i)|² (δ̇: |iω δ̂|).
    pub fn rms(&self, block: &TowfishBlock, amplitudes: &[f64]) -> SpectralRms {
        assert_eq!(
            amplitudes.len(),
            self.entries.len(),
            "one amplitude per frequency"
        );
        let mut s = [0.0; 4];
        for (r, &a) in self.response(block).iter().zip(amplitudes) {
            let w = 0.5 * a * a;
            s[0] += w * r.pitch.norm_sqr();
            s[1] += w * r.depth.norm_sqr();
            s[2] += w * r.elevator.norm_sqr();
            s[3] += w * r.omega * r.omega * r.elevator.norm_sqr();
        }
        SpectralRms {
            pitch: s[0].sqrt(),
            depth: s[1].sqrt(),
            elevator: s[2].sqrt(),
            elevator_rate: s[3].sqrt(),
        }
    }
}

/// A sea state's heave components as the linearised loop sees them (MODEL.md §10): |ω_e,i|,
/// rad/s (a component met at a negative encounter frequency, ω_e = ω − ω²U cos β/g < 0 in
/// following seas, is the same cosine at |ω_e|), and a_i, m.
pub fn components(r: &Realisation) -> (Vec<f64>, Vec<f64>) {
    (
        r.omega_e.iter().map(|w| w.abs()).collect(),
        r.amplitude.clone(),
    )
}
