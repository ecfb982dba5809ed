//! One Dormand–Prince 5(4) step (Dormand & Prince 1980, RK5(4)7M) with its error estimate and
//! Shampine's continuous extension (the dense output of Hairer's DOPRI5), for a smooth
//! autonomous right-hand side f(x) of any fixed dimension N. Shared by the pitch dynamics (the
//! driver holds the disturbance and the switching regime fixed over a step) and the tow cable
//! (arc length as the independent variable). The step is written once over [`Lanes`], so a
//! batch of runs advances its lanes' steps together ([`step_lanes`]).

use crate::lanes::{Lanes, Wide};
use nalgebra::SVector;

/// Butcher tableau; its last row is the 5th-order solution (FSAL: k₇ = f(x₁)).
#[rustfmt::skip]
const A: [[f64; 6]; 6] = [
    [1.0 / 5.0, 0.0, 0.0, 0.0, 0.0, 0.0],
    [3.0 / 40.0, 9.0 / 40.0, 0.0, 0.0, 0.0, 0.0],
    [44.0 / 45.0, -56.0 / 15.0, 32.0 / 9.0, 0.0, 0.0, 0.0],
    [19372.0 / 6561.0, -25360.0 / 2187.0, 64448.0 / 6561.0, -212.0 / 729.0, 0.0, 0.0],
    [9017.0 / 3168.0, -355.0 / 33.0, 46732.0 / 5247.0, 49.0 / 176.0, -5103.0 / 18656.0, 0.0],
    [35.0 / 384.0, 0.0, 500.0 / 1113.0, 125.0 / 192.0, -2187.0 / 6784.0, 11.0 / 84.0],
];

/// 5th-order weights minus the embedded 4th-order ones.
const E: [f64; 7] = [
    71.0 / 57600.0,
    0.0,
    -71.0 / 16695.0,
    71.0 / 1920.0,
    -17253.0 / 339200.0,
    22.0 / 525.0,
    -1.0 / 40.0,
];

/// Coefficients of the dense output (Hairer, Nørsett & Wanner, DOPRI5 `contd5`).
const D: [f64; 7] = [
    -12715105075.0 / 11282082432.0,
    0.0,
    87487479700.0 / 32700410799.0,
    -10690763975.0 / 1880347072.0,
    701980252875.0 / 199316789632.0,
    -1453857185.0 / 822651844.0,
    69997945.0 / 29380423.0,
];

/// The outcome of one trial step.
#[derive(Debug, Clone, Copy)]
pub struct Step<const N: usize> {
    /// The 5th-order state at the end.
    pub x: SVector<f64, N>,
    /// f at the end (the next step's first stage).
    pub f: SVector<f64, N>,
    /// max_i |err_i| / (atol + rtol·max(|x₀,i|, |x₁,i|)): accept when ≤ 1.
    pub error: f64,
    /// Dense output: x(t₀ + s·h) = r₀ + s(r₁ + (1−s)(r₂ + s(r₃ + (1−s) r₄))).
    r: [SVector<f64, N>; 5],
}

impl<const N: usize> Step<N> {
    /// The state at fraction `s` ∈ [0, 1] of the step (4th order; exact at s = 0 and 1).
    #[inline(always)]
    pub fn at(&self, s: f64) -> SVector<f64, N> {
        if s >= 1.0 {
            return self.x;
        }
        let r = &self.r;
        let u = 1.0 - s;
        r[0] + (r[1] + (r[2] + (r[3] + r[4] * u) * s) * u) * s
    }
}

/// One step of size `h` from `x0` with f(x0) = `f0`.
#[inline(always)]
pub fn step<const N: usize>(
    f: impl Fn(&SVector<f64, N>) -> SVector<f64, N>,
    x0: &SVector<f64, N>,
    f0: &SVector<f64, N>,
    h: f64,
    rtol: f64,
    atol: f64,
) -> Step<N> {
    let s = step_lanes(
        |y: &[f64; N], k: &mut [f64; N]| *k = f(&SVector::from(*y)).into(),
        &(*x0).into(),
        &(*f0).into(),
        h,
        rtol,
        atol,
    );
    Step {
        x: s.x.into(),
        f: s.f.into(),
        error: s.error,
        r: s.r.map(SVector::from),
    }
}

/// The outcome of one trial step over lanes ([`step_lanes`]): per component, the lanes side by
/// side. The fields mean what [`Step`]'s do.
#[derive(Debug, Clone, Copy)]
pub struct LaneStep<L, const N: usize> {
    /// The 5th-order state at the end.
    pub x: [L; N],
    /// f at the end.
    pub f: [L; N],
    /// The error norm of each lane (see [`Step::error`]).
    pub error: L,
    /// Dense-output coefficients (see [`Step`]).
    r: [[L; N]; 5],
}

impl<const W: usize, const N: usize> LaneStep<Wide<W>, N> {
    /// Lane `l` as a [`Step`]: the bits [`step`] gives on that lane's inputs.
    pub fn lane(&self, l: usize) -> Step<N> {
        let pick = |v: &[Wide<W>; N]| SVector::<f64, N>::from_fn(|i, _| v[i].0[l]);
        Step {
            x: pick(&self.x),
            f: pick(&self.f),
            error: self.error.0[l],
            r: self.r.each_ref().map(pick),
        }
    }
}

/// One step over lanes: lane by lane, the step of size `h` from `x0` with f(x0) = `f0` and
/// tolerances `rtol`, `atol` (every lane its own). `f(y, k)` puts the right-hand side of every
/// lane at `y` into `k`. The single implementation of the step: [`step`] is this on one f64 lane, and
/// a lane of [`Wide`] gives the same bits ([`crate::lanes`]).
#[inline(always)]
pub fn step_lanes<L: Lanes, const N: usize>(
    mut f: impl FnMut(&[L; N], &mut [L; N]),
    x0: &[L; N],
    f0: &[L; N],
    h: L,
    rtol: L,
    atol: L,
) -> LaneStep<L, N> {
    let zero = [L::splat(0.0); N];
    let mut k = [zero; 7];
    k[0] = *f0;
    let mut xs = zero;
    for (s, row) in A.iter().enumerate() {
        // x₀ + Σⱼ kⱼ·(h aⱼ), summed in j's order, one component at a time.
        let c = row.map(|aj| h * L::splat(aj));
        for (i, x) in xs.iter_mut().enumerate() {
            *x = k[..=s]
                .iter()
                .zip(&c)
                .fold(x0[i], |acc, (kj, &cj)| acc + kj[i] * cj);
        }
        f(&xs, &mut k[s + 1]);
    }
    let (mut e, mut dense) = (zero, zero);
    for ((kj, ej), dj) in k.iter().zip(E).zip(D) {
        let (ce, cd) = (h * L::splat(ej), h * L::splat(dj));
        for i in 0..N {
            e[i] = e[i] + kj[i] * ce;
            dense[i] = dense[i] + kj[i] * cd;
        }
    }
    let mut error = L::splat(0.0);
    for i in 0..N {
        let scale = atol + rtol * x0[i].abs().max(xs[i].abs());
        error = error.max_error((e[i] / scale).abs());
    }
    let (mut diff, mut bspl, mut r3) = (zero, zero, zero);
    for i in 0..N {
        diff[i] = xs[i] - x0[i];
        bspl[i] = k[0][i] * h - diff[i];
        r3[i] = diff[i] - k[6][i] * h - bspl[i];
    }
    LaneStep {
        x: xs,
        f: k[6],
        error,
        r: [*x0, diff, bspl, r3, dense],
    }
}
