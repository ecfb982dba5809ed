//! The JONSWAP wave spectrum (MODEL.md section 10), DNV-RP-C205 shape, normalised numerically.

use std::f64::consts::PI;

/// σ of the peak factor below and at the peak (ω ≤ ω_p), DNV-RP-C205 3.5.5.
pub const SIGMA_BELOW_PEAK: f64 = 0.07;
/// σ of the peak factor above the peak (ω > ω_p).
pub const SIGMA_ABOVE_PEAK: f64 = 0.09;

/// S_PM(ω) = (5/16) H_s² ω_p⁴ ω⁻⁵ exp(−(5/4)(ω/ω_p)⁻⁴), m²·s/rad: the Pierson–Moskowitz
/// spectrum of significant height `hs` m and peak frequency `omega_p` rad/s (MODEL.md
/// section 10; DNV-RP-C205 Eq. 3.5.3). Its integral over ω > 0 is H_s²/16 exactly. Zero for
/// ω ≤ 0.
pub fn pierson_moskowitz(omega: f64, hs: f64, omega_p: f64) -> f64 {
    if omega <= 0.0 {
        return 0.0;
    }
    let x = omega / omega_p;
    5.0 / 16.0 * hs * hs / omega_p * x.powi(-5) * (-1.25 * x.powi(-4)).exp()
}

/// The peak enhancement γ^exp(−(ω − ω_p)²/(2σ²ω_p²)), σ = 0.07 for ω ≤ ω_p and 0.09 above
/// (DNV-RP-C205 Eq. 3.5.4).
pub fn peak_enhancement(omega: f64, omega_p: f64, gamma: f64) -> f64 {
    let sigma = if omega <= omega_p {
        SIGMA_BELOW_PEAK
    } else {
        SIGMA_ABOVE_PEAK
    };
    let d = (omega - omega_p) / (sigma * omega_p);
    gamma.powf((-0.5 * d * d).exp())
}

/// The variance of the unnormalised JONSWAP shape S_PM·γ^r relative to H_s²/16, a function of
/// γ alone: ∫₀^∞ 5 x⁻⁵ e^(−1.25 x⁻⁴) γ^r(x) dx with x = ω/ω_p. In u = 1.25 x⁻⁴ it is
/// ∫₀^∞ e^(−u) γ^r(x(u)) du, a smooth integrand (the Pierson–Moskowitz part alone integrates
/// to 1); composite Simpson on [0, 1.25] (above the peak) and [1.25, 60] (below it; the
/// σ change at the peak is the split), 4,000 and 24,000 intervals: error below 1e-12.
pub fn jonswap_variance_factor(gamma: f64) -> f64 {
    let integrand = |u: f64| {
        if u <= 0.0 {
            return 1.0;
        }
        let x = (1.25 / u).powf(0.25);
        (-u).exp() * peak_enhancement(x, 1.0, gamma)
    };
    simpson(integrand, 0.0, 1.25, 4_000) + simpson(integrand, 1.25, 60.0, 24_000)
}

/// DNV-RP-C205's peak factor γ for a sea state of significant height `hs` m and peak period
/// `tp` s (DNV-RP-C205 (2010) section 3.5.5.5), a function of k = T_p/√H_s (s/√m): γ = 5 for
/// k ≤ 3.6, γ = exp(5.75 − 1.15 k) for 3.6 < k < 5, γ = 1 (Pierson–Moskowitz) for k ≥ 5.
/// Continuous but for the rounding at k = 3.6 (exp(1.61) = 5.003).
pub fn dnv_peak_factor(hs: f64, tp: f64) -> f64 {
    let k = tp / hs.sqrt();
    if k <= DNV_STEEP_K {
        5.0
    } else if k < DNV_SWELL_K {
        (5.75 - 1.15 * k).exp()
    } else {
        1.0
    }
}

/// T_p/√H_s, s/√m, at and below which [`dnv_peak_factor`] is 5.
pub const DNV_STEEP_K: f64 = 3.6;
/// T_p/√H_s, s/√m, from which [`dnv_peak_factor`] is 1.
pub const DNV_SWELL_K: f64 = 5.0;

/// Composite Simpson's rule of `f` on [a, b] with `n` (even) intervals.
fn simpson(f: impl Fn(f64) -> f64, a: f64, b: f64, n: usize) -> f64 {
    let h = (b - a) / n as f64;
    let inner: f64 = (1..n)
        .map(|i| f(a + i as f64 * h) * if i % 2 == 1 { 4.0 } else { 2.0 })
        .sum();
    (f(a) + inner + f(b)) * h / 3.0
}

/// A JONSWAP spectrum with its normalisation computed once: S(ω) = S_PM(ω)·γ^r(ω) / F(γ),
/// F = [`jonswap_variance_factor`], so that ∫₀^∞ S dω = H_s²/16 exactly (4√m₀ = H_s) instead
/// of DNV's approximate A_γ = 1 − 0.287 ln γ.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Jonswap {
    /// H_s, m.
    pub significant_height: f64,
    /// ω_p = 2π/T_p, rad/s.
    pub peak_frequency: f64,
    /// γ.
    pub gamma: f64,
    /// 1/F(γ).
    pub normalisation: f64,
}

impl Jonswap {
    /// The spectrum of significant height `hs` m, peak period `tp` s and peak factor `gamma`.
    pub fn new(hs: f64, tp: f64, gamma: f64) -> Self {
        Self {
            significant_height: hs,
            peak_frequency: 2.0 * PI / tp,
            gamma,
            normalisation: 1.0 / jonswap_variance_factor(gamma),
        }
    }

    /// S(ω), m²·s/rad (MODEL.md section 10).
    pub fn density(&self, omega: f64) -> f64 {
        let wp = self.peak_frequency;
        pierson_moskowitz(omega, self.significant_height, wp)
            * peak_enhancement(omega, wp, self.gamma)
            * self.normalisation
    }

    /// m₀ = ∫₀^∞ S dω = H_s²/16, m².
    pub fn variance(&self) -> f64 {
        self.significant_height * self.significant_height / 16.0
    }
}

/// S(ω; H_s, T_p, γ), m²·s/rad: the JONSWAP spectrum of MODEL.md section 10 (DNV-RP-C205
/// shape, σ 0.07/0.09), **normalised numerically so that 4·√(∫₀^∞ S dω) = H_s exactly**.
/// Computes the normalisation on every call; use [`Jonswap`] to evaluate many frequencies.
pub fn jonswap(omega: f64, hs: f64, tp: f64, gamma: f64) -> f64 {
    Jonswap::new(hs, tp, gamma).density(omega)
}
