//! The tow point's heave ζ(t) (up positive): calm, regular, or a seeded realisation of a sea
//! state (MODEL.md section 10), and [`HeaveTrack`], its precomputed fast path for integrators.

use super::encounter::encounter_frequency;
use super::sea_state::{Amplitudes, SeaState};
use rand_chacha::ChaCha8Rng;
use rand_chacha::rand_core::{RngCore, SeedableRng};
use std::f64::consts::{PI, TAU};

/// One realisation of a sea state at the tow point: ζ(t) = Σ a_i cos(ω_e,i t + ε_i).
#[derive(Debug, Clone, PartialEq)]
pub struct Realisation {
    /// a_i, m: √(2 S(ω_i) |RAO(ω_i)|² Δω) with deterministic amplitudes, that times
    /// √(−ln(1 − v_i)) (Rayleigh) with random ones.
    pub amplitude: Vec<f64>,
    /// ω_e,i, the encounter frequencies, rad/s.
    pub omega_e: Vec<f64>,
    /// ε_i, rad, uniform in [0, 2π).
    pub phase: Vec<f64>,
}

impl Realisation {
    /// The realisation of `sea` met by a ship at `speed` m/s (MODEL.md section 10), with the
    /// sea state's own seed and amplitude mode: [`Self::for_seed`].
    pub fn new(sea: &SeaState, speed: f64) -> Self {
        Self::for_seed(sea, speed, sea.seed, sea.amplitudes)
    }

    /// The realisation of `sea` at `speed` m/s for `seed` with `amplitudes` (seed statistics
    /// ask for [`Amplitudes::Random`] whatever the sea state says): amplitudes from the
    /// spectrum and RAO on the sea state's grid, encounter frequencies for its heading.
    /// `ChaCha8Rng::seed_from_u64(seed)` gives u_1, u_2, …, each the top 53 bits of a
    /// `next_u64` over 2⁵³ (the same numbers on every platform): the phases are ε_i = 2π·u_i
    /// from the first n, whatever the amplitude mode; random amplitudes scale each
    /// deterministic one by √(−ln(1 − u_{n+i})) from the next n. Then |a_i e^{iε_i}|² / 2 is
    /// S|RAO|²Δω times an Exp(1) variable and the phase uniform and independent of it: the
    /// real and imaginary parts of a_i e^{iε_i} are independent N(0, S|RAO|²Δω).
    pub fn for_seed(sea: &SeaState, speed: f64, seed: u64, amplitudes: Amplitudes) -> Self {
        let spectrum = sea.spectrum();
        let dw = sea.delta_omega();
        let omegas = sea.frequencies();
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        let mut uniform = move || (rng.next_u64() >> 11) as f64 * (1.0 / (1u64 << 53) as f64);
        let mut amplitude: Vec<f64> = omegas
            .iter()
            .map(|&w| {
                let gain = sea.rao_gain(w);
                (2.0 * spectrum.density(w) * gain * gain * dw).sqrt()
            })
            .collect();
        let omega_e = omegas
            .iter()
            .map(|&w| encounter_frequency(w, speed, sea.heading))
            .collect();
        let phase = omegas.iter().map(|_| uniform() * TAU).collect();
        if amplitudes == Amplitudes::Random {
            for a in &mut amplitude {
                *a *= (-(1.0 - uniform()).ln()).sqrt();
            }
        }
        Self {
            amplitude,
            omega_e,
            phase,
        }
    }

    /// (ζ, ζ̇) at `t` s, m and m/s: the exact sums.
    pub fn heave(&self, t: f64) -> (f64, f64) {
        let [z, zd, _] = self.state(t);
        (z, zd)
    }

    /// [ζ, ζ̇, ζ̈] at `t` s.
    pub fn state(&self, t: f64) -> [f64; 3] {
        let mut out = [0.0; 3];
        for ((&a, &w), &e) in self.amplitude.iter().zip(&self.omega_e).zip(&self.phase) {
            let (s, c) = (w * t + e).sin_cos();
            out[0] += a * c;
            out[1] -= a * w * s;
            out[2] -= a * w * w * c;
        }
        out
    }

    /// The variance of ζ, Σ a_i²/2, m² (= Σ S(ω_i)|RAO(ω_i)|² Δω with deterministic
    /// amplitudes; its expectation with random ones).
    pub fn variance(&self) -> f64 {
        self.amplitude.iter().map(|a| a * a / 2.0).sum()
    }

    /// The variance of ζ̇, Σ a_i² ω_e,i²/2, m²/s².
    pub fn velocity_variance(&self) -> f64 {
        self.amplitude
            .iter()
            .zip(&self.omega_e)
            .map(|(a, w)| a * a * w * w / 2.0)
            .sum()
    }
}

/// The motion of the ship's tow point in heave.
#[derive(Debug, Clone, PartialEq)]
pub enum ShipMotion {
    /// ζ ≡ 0.
    Calm,
    /// ζ = A cos(2π t / T): `amplitude` A m, `period` T s, already the tow point's heave (no
    /// encounter shift).
    Regular { amplitude: f64, period: f64 },
    /// A realisation of a sea state.
    Irregular(Realisation),
}

impl ShipMotion {
    /// (ζ, ζ̇) at `t` s, m and m/s, exact (no ramp).
    pub fn heave(&self, t: f64) -> (f64, f64) {
        let [z, zd, _] = self.state(t);
        (z, zd)
    }

    /// [ζ, ζ̇, ζ̈] at `t` s, exact (no ramp).
    pub fn state(&self, t: f64) -> [f64; 3] {
        match self {
            ShipMotion::Calm => [0.0; 3],
            ShipMotion::Regular { amplitude, period } => {
                let w = TAU / period;
                let (s, c) = (w * t).sin_cos();
                [amplitude * c, -amplitude * w * s, -amplitude * w * w * c]
            }
            ShipMotion::Irregular(r) => r.state(t),
        }
    }

    /// The components (a, ω, ε) of ζ = Σ a cos(ω t + ε).
    fn components(&self) -> Vec<(f64, f64, f64)> {
        match self {
            ShipMotion::Calm => Vec::new(),
            ShipMotion::Regular { amplitude, period } => vec![(*amplitude, TAU / period, 0.0)],
            ShipMotion::Irregular(r) => r
                .amplitude
                .iter()
                .zip(&r.omega_e)
                .zip(&r.phase)
                .map(|((&a, &w), &e)| (a, w, e))
                .collect(),
        }
    }
}

/// The amplitude ramp [r, ṙ, r̈] at `t` s over `ramp` s: r = ½(1 − cos(π t/ramp)) for
/// 0 ≤ t < ramp, 1 after (and for ramp = 0), 0 before t = 0.
pub fn amplitude_ramp(t: f64, ramp: f64) -> [f64; 3] {
    if t >= ramp {
        return [1.0, 0.0, 0.0];
    }
    if t <= 0.0 {
        return [0.0; 3];
    }
    let k = PI / ramp;
    let (s, c) = (k * t).sin_cos();
    [0.5 * (1.0 - c), 0.5 * k * s, 0.5 * k * k * c]
}

/// The ramped heave [ζ_r, ζ̇_r, ζ̈_r] from the exact [ζ, ζ̇, ζ̈] and the ramp [r, ṙ, r̈]:
/// ζ_r = r ζ, ζ̇_r = r ζ̇ + ṙ ζ, ζ̈_r = r ζ̈ + 2 ṙ ζ̇ + r̈ ζ.
pub fn ramped([z, zd, zdd]: [f64; 3], [r, rd, rdd]: [f64; 3]) -> [f64; 3] {
    [r * z, r * zd + rd * z, r * zdd + 2.0 * rd * zd + rdd * z]
}

/// Points between exact re-evaluations of the phasors in [`HeaveTrack::new`].
pub const RESYNC_POINTS: usize = 256;

/// ζ, ζ̇, ζ̈ of a ship motion precomputed on the grid t_k = k·dt (k = 0..=⌈horizon/dt⌉ + 1),
/// ramped, for an integrator that asks for the heave millions of times: [`Self::at`] is a
/// cubic Hermite interpolation, allocation-free. 24 bytes per grid point.
#[derive(Debug, Clone, PartialEq)]
pub struct HeaveTrack {
    dt: f64,
    /// [ζ_r, ζ̇_r, ζ̈_r] at t_k.
    points: Vec<[f64; 3]>,
}

impl HeaveTrack {
    /// The track of `motion` on steps of `dt` s (> 0) over `horizon` s (≥ 0), its amplitude
    /// tapered in by [`amplitude_ramp`] over `ramp` s (0: none). Each component's phasor
    /// e^{i(ω t_k + ε)} advances by multiplication with e^{iω dt} and is re-evaluated exactly
    /// every [`RESYNC_POINTS`] points, so rounding cannot accumulate.
    pub fn new(motion: &ShipMotion, dt: f64, horizon: f64, ramp: f64) -> Self {
        assert!(dt.is_finite() && dt > 0.0, "dt must be positive, got {dt}");
        assert!(
            horizon.is_finite() && horizon >= 0.0,
            "bad horizon {horizon}"
        );
        assert!(ramp.is_finite() && ramp >= 0.0, "bad ramp {ramp}");
        let len = (horizon / dt).ceil() as usize + 2;
        let comps = motion.components();
        let step: Vec<(f64, f64)> = comps
            .iter()
            .map(|&(_, w, _)| {
                let (s, c) = (w * dt).sin_cos();
                (c, s)
            })
            .collect();
        let mut phasor = vec![(1.0, 0.0); comps.len()];
        let mut points = Vec::with_capacity(len);
        for k in 0..len {
            let t = k as f64 * dt;
            if k % RESYNC_POINTS == 0 {
                for (p, &(_, w, e)) in phasor.iter_mut().zip(&comps) {
                    let (s, c) = (w * t + e).sin_cos();
                    *p = (c, s);
                }
            }
            let mut exact = [0.0; 3];
            for ((p, &(a, w, _)), &(sc, ss)) in phasor.iter_mut().zip(&comps).zip(&step) {
                let (c, s) = *p;
                exact[0] += a * c;
                exact[1] -= a * w * s;
                exact[2] -= a * w * w * c;
                *p = (c * sc - s * ss, c * ss + s * sc);
            }
            points.push(ramped(exact, amplitude_ramp(t, ramp)));
        }
        Self { dt, points }
    }

    /// The grid step, s.
    pub fn dt(&self) -> f64 {
        self.dt
    }

    /// The last grid time, s (≥ the horizon); [`Self::at`] clamps t into [0, this].
    pub fn end(&self) -> f64 {
        (self.points.len() - 1) as f64 * self.dt
    }

    /// The grid interval holding `t` (clamped into [0, [`Self::end`]]): the fraction s of it
    /// and its two end points.
    fn cell(&self, t: f64) -> (f64, [f64; 3], [f64; 3]) {
        let last = self.points.len() - 1;
        let x = (t / self.dt).clamp(0.0, last as f64);
        let k = (x as usize).min(last - 1);
        (x - k as f64, self.points[k], self.points[k + 1])
    }

    /// (ζ, ζ̇) at `t` s, m and m/s: cubic Hermite between grid points, ζ from (ζ, ζ̇) and ζ̇
    /// from (ζ̇, ζ̈). `t` is clamped into [0, [`Self::end`]].
    pub fn at(&self, t: f64) -> (f64, f64) {
        let (s, p0, p1) = self.cell(t);
        let s2 = s * s;
        let s3 = s2 * s;
        let h00 = 2.0 * s3 - 3.0 * s2 + 1.0;
        let h10 = s3 - 2.0 * s2 + s;
        let h01 = 3.0 * s2 - 2.0 * s3;
        let h11 = s3 - s2;
        let h = self.dt;
        let z = h00 * p0[0] + h * h10 * p0[1] + h01 * p1[0] + h * h11 * p1[1];
        let zd = h00 * p0[1] + h * h10 * p0[2] + h01 * p1[1] + h * h11 * p1[2];
        (z, zd)
    }

    /// (ζ, ζ̇, ζ̈) at `t`: [`Self::at`] and the derivative of its ζ̇, m/s².
    pub fn with_acceleration(&self, t: f64) -> (f64, f64, f64) {
        let (z, zd) = self.at(t);
        let (s, p0, p1) = self.cell(t);
        let s2 = s * s;
        let (d00, d10, d01, d11) = (
            6.0 * s2 - 6.0 * s,
            3.0 * s2 - 4.0 * s + 1.0,
            6.0 * s - 6.0 * s2,
            3.0 * s2 - 2.0 * s,
        );
        let h = self.dt;
        let zdd = (d00 * p0[1] + h * d10 * p0[2] + d01 * p1[1] + h * d11 * p1[2]) / h;
        (z, zd, zdd)
    }
}
