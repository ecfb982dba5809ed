//! A reference integrator for the tests: Hairer's explicit Runge–Kutta 8(5,3) "DOP853"
//! (Hairer, Nørsett & Wanner, *Solving ODEs I*, 2nd ed., section II.10, and `dop853.f`), written
//! here independently of the crate's integrators. Same tableau, same error estimator (the 5th-
//! and 3rd-order embedded solutions combined as err5² / √(err5² + 0.01 err3²)) and same step-size
//! control (safety 0.9, new/old step ratio within [1/3, 6], no growth right after a rejection) as
//! `dop853.f` with its default parameters. No dense output: it stops exactly at every break time
//! (where the right-hand side may jump) and at every output time, by shortening the step.
//!
//! Checked against SciPy's `solve_ivp(method="DOP853")` (the same coefficients) in
//! `scripts/dop853_crosscheck.py`, and against the independent reference files in tests/data in
//! tests/dynamics_accuracy_reference.rs.
#![allow(clippy::too_many_arguments, clippy::neg_cmp_op_on_partial_ord)]
#![allow(dead_code)]

use nalgebra::SVector;

/// Nodes c_i of the 12 stages.
const C: [f64; 12] = [
    0.0,
    0.05260015195876773,
    0.0789002279381516,
    0.1183503419072274,
    0.2816496580927726,
    0.3333333333333333,
    0.25,
    0.3076923076923077,
    0.6512820512820513,
    0.6,
    0.8571428571428571,
    1.0,
];
/// a_ij, row i holds the coefficients of stages 0..i (zeros written out).
#[rustfmt::skip]
const A: [[f64; 12]; 12] = [
    [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
    [0.05260015195876773, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
    [0.0197250569845379, 0.0591751709536137, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
    [0.02958758547680685, 0.0, 0.08876275643042054, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
    [0.2413651341592667, 0.0, -0.8845494793282861, 0.924834003261792, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
    [0.037037037037037035, 0.0, 0.0, 0.17082860872947386, 0.12546768756682242, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
    [0.037109375, 0.0, 0.0, 0.17025221101954405, 0.06021653898045596, -0.017578125, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
    [0.03709200011850479, 0.0, 0.0, 0.17038392571223998, 0.10726203044637328, -0.015319437748624402, 0.008273789163814023, 0.0, 0.0, 0.0, 0.0, 0.0],
    [0.6241109587160757, 0.0, 0.0, -3.3608926294469414, -0.868219346841726, 27.59209969944671, 20.154067550477894, -43.48988418106996, 0.0, 0.0, 0.0, 0.0],
    [0.47766253643826434, 0.0, 0.0, -2.4881146199716677, -0.590290826836843, 21.230051448181193, 15.279233632882423, -33.28821096898486, -0.020331201708508627, 0.0, 0.0, 0.0],
    [-0.9371424300859873, 0.0, 0.0, 5.186372428844064, 1.0914373489967295, -8.149787010746927, -18.52006565999696, 22.739487099350505, 2.4936055526796523, -3.0467644718982196, 0.0, 0.0],
    [2.273310147516538, 0.0, 0.0, -10.53449546673725, -2.0008720582248625, -17.9589318631188, 27.94888452941996, -2.8589982771350235, -8.87285693353063, 12.360567175794303, 0.6433927460157636, 0.0],
];
/// 8th-order weights b_j.
const B: [f64; 12] = [
    0.054293734116568765,
    0.0,
    0.0,
    0.0,
    0.0,
    4.450312892752409,
    1.8915178993145003,
    -5.801203960010585,
    0.3111643669578199,
    -0.1521609496625161,
    0.20136540080403034,
    0.04471061572777259,
];
/// Error weights of the 5th-order embedded solution.
const E5: [f64; 12] = [
    0.01312004499419488,
    0.0,
    0.0,
    0.0,
    0.0,
    -1.2251564463762044,
    -0.4957589496572502,
    1.6643771824549864,
    -0.35032884874997366,
    0.3341791187130175,
    0.08192320648511571,
    -0.022355307863886294,
];
/// Error weights of the 3rd-order embedded solution.
const E3: [f64; 12] = [
    -0.18980075407240762,
    0.0,
    0.0,
    0.0,
    0.0,
    4.450312892752409,
    1.8915178993145003,
    -5.801203960010585,
    -0.4226823213237919,
    -0.1521609496625161,
    0.20136540080403034,
    0.02265179219836082,
];

/// Safety factor, step ratio bounds and exponent of `dop853.f` (its defaults, β = 0).
const SAFE: f64 = 0.9;
const FAC_MIN: f64 = 0.333;
const FAC_MAX: f64 = 6.0;
const EXPO: f64 = 1.0 / 8.0;
/// Width of the bracket a located switch is crossed in, relative to max(|t|, 1): wide enough
/// that the state after it is on the new branch beyond rounding (|δ_cmd| changes by ~1e-13
/// rad), narrow enough that straddling a jump of the right-hand side across it costs nothing
/// visible (a jump J in ė_I moves e_I by ≤ J·1e-13·t).
const SWITCH_GAP: f64 = 1e-13;

/// Tolerances and limits of one integration.
#[derive(Debug, Clone, Copy)]
pub struct Options {
    /// Relative tolerance on every component.
    pub rtol: f64,
    /// Absolute tolerance on every component.
    pub atol: f64,
    /// Work limit: steps tried (accepted + rejected) over the whole interval.
    pub max_steps: usize,
    /// Limit on located branch switches (a solution sliding along a switching surface
    /// switches at every step: no reference exists there without a sliding-mode treatment).
    pub max_switches: usize,
}

impl Options {
    pub fn new(rtol: f64, atol: f64) -> Self {
        Self {
            rtol,
            atol,
            max_steps: 300_000,
            max_switches: 20_000,
        }
    }
}

/// What an integration cost.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Stats {
    pub evaluations: usize,
    pub accepted: usize,
    pub rejected: usize,
    /// Branch switches located.
    pub switches: usize,
}

/// Why an integration stopped, where, and in which state.
#[derive(Debug, Clone)]
pub struct Failure<const N: usize> {
    pub reason: String,
    pub t: f64,
    pub x: SVector<f64, N>,
}

impl<const N: usize> std::fmt::Display for Failure<N> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "{} at t = {} (state {:?})",
            self.reason,
            self.t,
            self.x.as_slice()
        )
    }
}

/// Integrates ẋ = f(t_seg, t, x) from `t0` to `t_end` and returns the state at each of
/// `out_times` (sorted, within [t0, t_end]; an output time equal to t0 gives x0).
///
/// The right-hand side is smooth on each segment between consecutive `breaks` (times in
/// (t0, t_end), sorted or not); it is called with `t_seg`, the start of the segment the step
/// lies in (t0 or a break), so a right-hand side that jumps at a break is evaluated with the
/// segment's own value even at the segment's right end. The integration stops exactly at each
/// break (and restarts without the first-same-as-last stage) and at each output time.
///
/// Kinks and jumps of a piecewise-defined right-hand side inside a segment (HNW I, section
/// II.6) are located through `branch(t_seg, x)`, a code for the branch of the right-hand side
/// at x (which side of each switching surface; constant 0 for a smooth f): after an accepted
/// step whose end lies on another branch, the first change is bracketed by bisection on the
/// step size to [τ⁻, τ⁺], τ⁺ − τ⁻ ≤ 1e-13·max(|t|, 1); the integration lands on τ⁻ with
/// error control, crosses the bracket in one tiny step and restarts there, so no accepted step
/// straddles a switch by more than the bracket (DOP853's error estimator assumes a smooth
/// solution within a step and underestimates a step across a kink).
pub fn integrate<const N: usize>(
    f: impl Fn(f64, f64, &SVector<f64, N>) -> SVector<f64, N>,
    branch: impl Fn(f64, &SVector<f64, N>) -> u64,
    x0: SVector<f64, N>,
    t0: f64,
    t_end: f64,
    opts: Options,
    breaks: &[f64],
    out_times: &[f64],
) -> Result<(Vec<SVector<f64, N>>, Stats), Failure<N>> {
    let fail = |reason: String, t: f64, x: SVector<f64, N>| Err(Failure { reason, t, x });
    if !(t_end > t0) || !t0.is_finite() || !t_end.is_finite() {
        return fail(format!("bad interval [{t0}, {t_end}]"), t0, x0);
    }
    if !(opts.rtol > 0.0 && opts.atol >= 0.0) {
        let msg = format!("bad tolerances rtol {} atol {}", opts.rtol, opts.atol);
        return fail(msg, t0, x0);
    }
    if out_times.windows(2).any(|w| w[1] < w[0])
        || out_times.iter().any(|&t| !(t >= t0 && t <= t_end))
    {
        return fail("output times not sorted within [t0, t_end]".into(), t0, x0);
    }
    let mut breaks: Vec<f64> = breaks
        .iter()
        .copied()
        .filter(|&b| b > t0 && b < t_end)
        .collect();
    breaks.sort_by(f64::total_cmp);
    breaks.dedup();
    // Every time the integration must land on: breaks, output times, t_end.
    let mut stops: Vec<f64> = breaks
        .iter()
        .copied()
        .chain(out_times.iter().copied())
        .collect();
    stops.push(t_end);
    stops.retain(|&s| s > t0);
    stops.sort_by(f64::total_cmp);
    stops.dedup();

    let mut sp = Stepper {
        f: &f,
        seg: t0,
        opts,
        stats: Stats::default(),
    };
    let mut out = Vec::with_capacity(out_times.len());
    let mut next_out = 0;
    while next_out < out_times.len() && out_times[next_out] == t0 {
        out.push(x0);
        next_out += 1;
    }

    let mut t = t0;
    let mut x = x0;
    let mut k0 = sp.eval(t, &x);
    let mut h = sp.initial_step(t, &x, &k0, t_end - t0);
    let mut rejected_last = false;
    let mut next_break = 0;
    let mut branch_old = branch(sp.seg, &x);

    for &stop in &stops {
        while t < stop {
            if sp.stats.accepted + sp.stats.rejected >= opts.max_steps {
                let msg = format!("work limit of {} steps (h = {h:e})", opts.max_steps);
                return fail(msg, t, x);
            }
            if 0.1 * h <= t.abs() * f64::EPSILON {
                return fail(format!("step size too small (h = {h:e})"), t, x);
            }
            // Land on the stop when the step would reach it (or leave only a sliver).
            let landing = t + 1.01 * h >= stop;
            let h_try = if landing { stop - t } else { h };
            let (x_new, err) = sp.step(t, &x, &k0, h_try);
            if !err.is_finite() || !x_new.iter().all(|v| v.is_finite()) {
                return fail(format!("non-finite state or error (h = {h_try:e})"), t, x);
            }
            let fac11 = err.powf(EXPO);
            let mut bracket = None;
            if err <= 1.0 && branch(sp.seg, &x_new) != branch_old {
                // Bracket the first switch in (t, t + h_try).
                let (mut lo, mut hi) = (0.0, h_try);
                let gap = SWITCH_GAP * t.abs().max(1.0);
                while hi - lo > gap {
                    let mid = 0.5 * (lo + hi);
                    let (xm, _) = sp.step(t, &x, &k0, mid);
                    if branch(sp.seg, &xm) != branch_old {
                        hi = mid;
                    } else {
                        lo = mid;
                    }
                }
                // A switch within the gap of the start: the step began on the surface (to
                // rounding), after a switch just crossed or at a state resting on it; the
                // accepted step stands.
                bracket = (lo > 0.0).then_some((lo, hi));
            }
            if let Some((lo, hi)) = bracket {
                sp.stats.switches += 1;
                if sp.stats.switches > opts.max_switches {
                    let msg = format!("switch limit of {} switches", opts.max_switches);
                    return fail(msg, t, x);
                }
                let (x_lo, err_lo) = sp.step(t, &x, &k0, lo);
                if err_lo > 1.0 {
                    // Not expected on a smooth piece; retry the piece with normal control.
                    sp.stats.rejected += 1;
                    rejected_last = true;
                    h = 0.5 * lo;
                    continue;
                }
                let k_lo = sp.eval(t + lo, &x_lo);
                let (x_hi, _) = sp.step(t + lo, &x_lo, &k_lo, hi - lo);
                sp.stats.accepted += 2;
                t = if landing && hi == h_try { stop } else { t + hi };
                x = x_hi;
                k0 = sp.eval(t, &x);
                branch_old = branch(sp.seg, &x);
                rejected_last = false;
                // The proposal h stands: the step that found the switch was accepted.
            } else if err <= 1.0 {
                sp.stats.accepted += 1;
                let fac = (fac11 / SAFE).clamp(1.0 / FAC_MAX, 1.0 / FAC_MIN);
                let mut h_new = h_try / fac;
                if rejected_last {
                    h_new = h_new.min(h_try);
                }
                rejected_last = false;
                // A step shortened to land does not shrink the next proposal.
                h = if landing { h_new.max(h) } else { h_new };
                t = if landing { stop } else { t + h_try };
                x = x_new;
                k0 = sp.eval(t, &x); // first same as last
                branch_old = branch(sp.seg, &x);
            } else {
                sp.stats.rejected += 1;
                rejected_last = true;
                h = h_try / (1.0 / FAC_MIN).min(fac11 / SAFE);
            }
        }
        while next_out < out_times.len() && out_times[next_out] == stop {
            out.push(x);
            next_out += 1;
        }
        if next_break < breaks.len() && breaks[next_break] == stop {
            next_break += 1;
            sp.seg = stop;
            k0 = sp.eval(t, &x);
            branch_old = branch(sp.seg, &x);
        }
    }
    debug_assert_eq!(out.len(), out_times.len());
    Ok((out, sp.stats))
}

/// The right-hand side on the current segment, the tolerances, and the work counters.
struct Stepper<'a, F, const N: usize> {
    f: &'a F,
    seg: f64,
    opts: Options,
    stats: Stats,
}

impl<F: Fn(f64, f64, &SVector<f64, N>) -> SVector<f64, N>, const N: usize> Stepper<'_, F, N> {
    fn eval(&mut self, t: f64, x: &SVector<f64, N>) -> SVector<f64, N> {
        self.stats.evaluations += 1;
        (self.f)(self.seg, t, x)
    }

    /// One DOP853 step of size `h` from (t, x) with k0 = f(t, x): the 8th-order state and the
    /// error norm of `dop853.f` (≤ 1 accepts).
    #[inline]
    fn step(
        &mut self,
        t: f64,
        x: &SVector<f64, N>,
        k0: &SVector<f64, N>,
        h: f64,
    ) -> (SVector<f64, N>, f64) {
        let mut k = [SVector::<f64, N>::zeros(); 12];
        k[0] = *k0;
        for s in 1..12 {
            let mut xs = *x;
            for j in 0..s {
                if A[s][j] != 0.0 {
                    xs += k[j] * (h * A[s][j]);
                }
            }
            k[s] = self.eval(t + C[s] * h, &xs);
        }
        let mut x_new = *x;
        let mut e5 = SVector::<f64, N>::zeros();
        let mut e3 = SVector::<f64, N>::zeros();
        for j in 0..12 {
            if B[j] != 0.0 {
                x_new += k[j] * (h * B[j]);
            }
            if E5[j] != 0.0 {
                e5 += k[j] * E5[j];
            }
            if E3[j] != 0.0 {
                e3 += k[j] * E3[j];
            }
        }
        let (mut err5, mut err3) = (0.0, 0.0);
        for i in 0..N {
            let sk = self.opts.atol + self.opts.rtol * x[i].abs().max(x_new[i].abs());
            err5 += (e5[i] / sk).powi(2);
            err3 += (e3[i] / sk).powi(2);
        }
        let deno = err5 + 0.01 * err3;
        let err = if deno > 0.0 {
            h.abs() * err5 / (deno * N as f64).sqrt()
        } else {
            0.0
        };
        (x_new, err)
    }

    /// The starting step of `dop853.f` (HINIT) for an 8th-order method.
    fn initial_step(
        &mut self,
        t: f64,
        x: &SVector<f64, N>,
        k0: &SVector<f64, N>,
        h_max: f64,
    ) -> f64 {
        let (rtol, atol) = (self.opts.rtol, self.opts.atol);
        let sk = x.map(|v| atol + rtol * v.abs());
        let dnf: f64 = (0..N).map(|i| (k0[i] / sk[i]).powi(2)).sum();
        let dny: f64 = (0..N).map(|i| (x[i] / sk[i]).powi(2)).sum();
        let mut h = if dnf <= 1e-10 || dny <= 1e-10 {
            1e-6
        } else {
            (dny / dnf).sqrt() * 0.01
        };
        h = h.min(h_max);
        let k1 = self.eval(t + h, &(x + k0 * h));
        let der2 = (0..N)
            .map(|i| ((k1[i] - k0[i]) / sk[i]).powi(2))
            .sum::<f64>()
            .sqrt()
            / h;
        let der12 = der2.abs().max(dnf.sqrt());
        let h1 = if der12 <= 1e-15 {
            1e-6f64.max(h * 1e-3)
        } else {
            (0.01 / der12).powf(1.0 / 8.0)
        };
        (100.0 * h).min(h1).min(h_max)
    }
}
