//! A sea state: its JONSWAP spectrum, the tow point's RAO, the heading, and the discrete
//! frequency grid its realisations are summed over (MODEL.md section 10).

use super::rao::RaoTable;
use super::spectrum::Jonswap;

/// Default JONSWAP peak factor γ.
pub const DEFAULT_GAMMA: f64 = 3.3;
/// Default heading β, rad: head seas.
pub const DEFAULT_HEADING: f64 = std::f64::consts::PI;
/// Default number of wave components.
pub const DEFAULT_COMPONENTS: usize = 200;
/// Low end of the frequency band, as a multiple of ω_p.
pub const BAND_LOW_PEAKS: f64 = 0.5;
/// High end of the frequency band, as a multiple of ω_p.
pub const BAND_HIGH_PEAKS: f64 = 4.5;

/// How a realisation's component amplitudes are drawn (MODEL.md section 10).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Amplitudes {
    /// a_i = √(2 S(ω_i) |RAO(ω_i)|² Δω), the phases alone random: every realisation has the
    /// grid's variance Σ a_i²/2 exactly, so records scatter from seed to seed less than a real
    /// sea's (a 600 s record's heave variance by 0.6–3.6 % for kim2020's sea states, against
    /// about 8 % for a Gaussian sea).
    #[default]
    Deterministic,
    /// Rayleigh amplitudes: each component a_i e^{iε_i} complex Gaussian, its real and
    /// imaginary parts independent N(0, S(ω_i) |RAO(ω_i)|² Δω), so the record is a Gaussian
    /// process with the spectrum as its mean, as a real sea is. For seed statistics.
    Random,
}

/// Where a sea state's peak factor γ comes from.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum GammaRule {
    /// The number the problem file gives (or [`DEFAULT_GAMMA`]).
    #[default]
    Given,
    /// DNV-RP-C205's rule from T_p/√H_s ([`super::spectrum::dnv_peak_factor`]).
    Dnv,
}

/// An irregular sea state, SI (MODEL.md section 10).
#[derive(Debug, Clone, PartialEq)]
pub struct SeaState {
    pub name: String,
    /// H_s, m.
    pub significant_height: f64,
    /// T_p, s.
    pub peak_period: f64,
    /// JONSWAP peak factor γ (1 is Pierson–Moskowitz), the value used whatever its rule.
    pub gamma: f64,
    /// Where γ came from.
    pub gamma_rule: GammaRule,
    /// β, rad: direction of the waves relative to the ship's course (π head seas).
    pub heading: f64,
    /// Number of wave components n.
    pub components: usize,
    /// Seed of the component phases (and, with random amplitudes, their amplitudes).
    pub seed: u64,
    /// How the amplitudes of its realisations are drawn.
    pub amplitudes: Amplitudes,
    /// The tow point's heave RAO; `None`: gain 1, the tow point follows the waves.
    pub rao: Option<RaoTable>,
}

impl SeaState {
    /// The sea state's JONSWAP spectrum (its normalisation computed here, once).
    pub fn spectrum(&self) -> Jonswap {
        Jonswap::new(self.significant_height, self.peak_period, self.gamma)
    }

    /// ω_p = 2π/T_p, rad/s.
    pub fn peak_frequency(&self) -> f64 {
        2.0 * std::f64::consts::PI / self.peak_period
    }

    /// Δω = (ω_hi − ω_lo)/n, rad/s, with the band [ω_lo, ω_hi] = [0.5, 4.5]·ω_p. The band
    /// holds more than 99.5 % of the variance for any γ in [1, 10]: the Pierson–Moskowitz
    /// fraction below x·ω_p is exp(−1.25 x⁻⁴), so 2·10⁻⁹ lies below 0.5 ω_p and 0.30 % above
    /// 4.5 ω_p, and a peak factor γ > 1 only shrinks the tails' share.
    pub fn delta_omega(&self) -> f64 {
        (BAND_HIGH_PEAKS - BAND_LOW_PEAKS) * self.peak_frequency() / self.components as f64
    }

    /// The wave frequencies ω_i, rad/s, i = 1..n: equally spaced bin centres Δω apart, each a
    /// whole multiple of Δω (ω_i = (k₀ + i)·Δω, k₀ = ⌊ω_lo/Δω⌋: the bins cover the band
    /// shifted by at most half a bin), so that the record at a fixed point repeats exactly
    /// after [`Self::repeat_period`]. With n ≥ 40 the covered bins still hold ≥ 99.5 % of
    /// the variance.
    pub fn frequencies(&self) -> Vec<f64> {
        let dw = self.delta_omega();
        let k0 = (BAND_LOW_PEAKS * self.peak_frequency() / dw).floor();
        (1..=self.components)
            .map(|i| (k0 + i as f64) * dw)
            .collect()
    }

    /// The edges of the band the bins cover, rad/s: [ω_1 − Δω/2, ω_n + Δω/2].
    pub fn covered_band(&self) -> (f64, f64) {
        let w = self.frequencies();
        let half = 0.5 * self.delta_omega();
        (w[0] - half, w[w.len() - 1] + half)
    }

    /// 2π/Δω, s: the wave record at a fixed point repeats after this time (every ω_i is a
    /// whole multiple of Δω). The record a moving ship meets (encounter frequencies) is not
    /// exactly periodic, but carries no more independent information: its sample variance
    /// over one repeat period can stray by 10 % from Σ a²/2 (over four, by 1 %). Runs longer
    /// than this see the same waves again — raise `components` for longer records.
    pub fn repeat_period(&self) -> f64 {
        2.0 * std::f64::consts::PI / self.delta_omega()
    }

    /// |RAO(ω)| of the tow point (1 without a table).
    pub fn rao_gain(&self, omega: f64) -> f64 {
        self.rao.as_ref().map_or(1.0, |r| r.gain(omega))
    }
}
