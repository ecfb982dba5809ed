//! Sea states (MODEL.md section 10): the JONSWAP normalisation, the frequency grid, the
//! variance of a realisation, seeded phases, the encounter frequency, the RAO table, and the
//! precomputed heave track against the exact sums.

use std::f64::consts::{PI, TAU};
use towfish_opt::sea::{
    Amplitudes, GammaRule, HeaveTrack, Jonswap, RaoError, RaoTable, Realisation, SeaState,
    ShipMotion, amplitude_ramp, encounter_frequency, jonswap, jonswap_variance_factor,
    pierson_moskowitz, ramped,
};

/// A sea state of the design's kind: head seas, 200 components.
fn sea(hs: f64, tp: f64, gamma: f64, seed: u64) -> SeaState {
    SeaState {
        name: "test".into(),
        significant_height: hs,
        peak_period: tp,
        gamma,
        gamma_rule: GammaRule::Given,
        heading: PI,
        components: 200,
        seed,
        amplitudes: Amplitudes::Deterministic,
        rao: None,
    }
}

/// Sea state 4 of problems/kim2020.toml: H_s 1.88 m, T_p 8.8 s.
fn ss4() -> SeaState {
    sea(1.88, 8.8, 3.3, 2)
}

/// Brute force: the trapezoidal rule of `f` on [a, b] with `n` intervals.
fn trapezoid(f: impl Fn(f64) -> f64, a: f64, b: f64, n: usize) -> f64 {
    let h = (b - a) / n as f64;
    let inner: f64 = (1..n).map(|i| f(a + i as f64 * h)).sum();
    (0.5 * (f(a) + f(b)) + inner) * h
}

/// ∫ S dω over [a, b] by brute force (2·10⁶ trapezoids per piece, split at the peak).
fn brute_integral(s: &Jonswap, a: f64, b: f64) -> f64 {
    let wp = s.peak_frequency;
    let f = |w: f64| s.density(w);
    let mid = wp.clamp(a, b);
    trapezoid(f, a, mid, 2_000_000) + trapezoid(f, mid, b, 2_000_000)
}

#[test]
fn jonswap_is_normalised_so_four_root_m0_is_hs_to_1e_6() {
    for (hs, tp) in [(0.88, 7.5), (1.88, 8.8), (3.25, 9.7), (12.0, 16.0)] {
        for gamma in [1.0, 2.0, 3.3, 7.0, 10.0] {
            let s = Jonswap::new(hs, tp, gamma);
            let wp = s.peak_frequency;
            // Below 0.1 ω_p the spectrum is e^(−12500) of its peak; above 300 ω_p lies
            // 1.25/300⁴ = 1.5e-10 of the variance.
            let m0 = brute_integral(&s, 0.1 * wp, 300.0 * wp);
            let h = 4.0 * m0.sqrt();
            assert!(
                (h / hs - 1.0).abs() < 1e-6,
                "H_s {hs}, T_p {tp}, gamma {gamma}: 4 sqrt(m0) = {h}"
            );
            // The factor itself against a brute-force integral of the unnormalised shape.
            let unnormalised = m0 / s.normalisation / (hs * hs / 16.0);
            let f = jonswap_variance_factor(gamma);
            assert!((f / unnormalised - 1.0).abs() < 1e-6, "F({gamma}) = {f}");
            // The free function is the same spectrum.
            assert_eq!(jonswap(1.1 * wp, hs, tp, gamma), s.density(1.1 * wp));
        }
    }
    // γ = 1 is Pierson–Moskowitz, whose integral is H_s²/16 in closed form.
    assert!((jonswap_variance_factor(1.0) - 1.0).abs() < 1e-12);
    // DNV's approximate normalisation A_γ = 1 − 0.287 ln γ is within 1 % at γ = 3.3.
    let a_dnv = 1.0 - 0.287 * 3.3f64.ln();
    let a = 1.0 / jonswap_variance_factor(3.3);
    assert!(
        (a / a_dnv - 1.0).abs() < 0.01,
        "1/F(3.3) = {a}, DNV {a_dnv}"
    );
    assert_eq!(pierson_moskowitz(0.0, 1.0, 1.0), 0.0);
}

#[test]
fn frequency_grid_holds_at_least_99_5_percent_of_the_variance() {
    for gamma in [1.0, 3.3, 10.0] {
        for components in [40, 200, 1000] {
            let s = SeaState {
                components,
                ..sea(1.88, 8.8, gamma, 0)
            };
            let spectrum = s.spectrum();
            let (lo, hi) = s.covered_band();
            let held = brute_integral(&spectrum, lo, hi) / spectrum.variance();
            assert!(
                held >= 0.995,
                "gamma {gamma}, n {components}: the band holds {held}"
            );
            // Bin centres a whole Δω apart, each a multiple of Δω (exact repeat).
            let w = s.frequencies();
            let dw = s.delta_omega();
            assert_eq!(w.len(), components);
            for x in &w {
                let k = x / dw;
                assert!(
                    (k - k.round()).abs() < 1e-9,
                    "{x} is not a multiple of {dw}"
                );
            }
            assert!((s.repeat_period() - TAU / dw).abs() < 1e-12);
            // The midpoint sum holds what the band holds, to 0.5 % from 200 components (3 %
            // with 40 bins across a γ = 10 peak).
            let sum: f64 = w.iter().map(|&x| spectrum.density(x) * dw).sum();
            let in_band = held * spectrum.variance();
            let tolerance = if components >= 200 { 5e-3 } else { 0.03 };
            assert!(
                (sum / in_band - 1.0).abs() < tolerance,
                "gamma {gamma}, n {components}: sum {sum}, band {in_band}"
            );
        }
    }
}

/// At a fixed point (U = 0) the record over one repeat period is exactly periodic and its
/// sample variance is the grid's to 1 %; a moving ship meets a record that is not periodic,
/// whose sample variance over one repeat period strays by up to 11 % with these seeds, so it is
/// taken over four (1760 s, within 1 % measured).
#[test]
fn sample_variance_of_a_long_record_matches_the_grid_within_5_percent() {
    let cases = [
        (0.0, None, 1.0, 0.01),
        (1.5, None, 4.0, 0.05),
        (1.5, Some(vec![(0.3, 1.0), (1.2, 0.4)]), 4.0, 0.05),
    ];
    for (speed, rao, periods, tolerance) in cases {
        let s = SeaState {
            rao: rao.map(|r| RaoTable::new(r).unwrap()),
            ..ss4()
        };
        let r = Realisation::new(&s, speed);
        let spectrum = s.spectrum();
        let dw = s.delta_omega();
        let grid: f64 = s
            .frequencies()
            .iter()
            .map(|&w| spectrum.density(w) * s.rao_gain(w).powi(2) * dw)
            .sum();
        assert!(
            (r.variance() / grid - 1.0).abs() < 1e-12,
            "sum a^2/2 {} vs grid {grid}",
            r.variance()
        );
        let n = (periods * s.repeat_period() / 0.1).floor() as usize;
        let samples: Vec<f64> = (0..n).map(|k| r.heave(k as f64 * 0.1).0).collect();
        let mean = samples.iter().sum::<f64>() / n as f64;
        let var = samples.iter().map(|z| (z - mean).powi(2)).sum::<f64>() / n as f64;
        assert!(
            (var / grid - 1.0).abs() < tolerance,
            "speed {speed}: sample variance {var} vs grid {grid}"
        );
    }
    // Without an RAO the grid's variance is the spectrum's H_s²/16 less the tails (< 0.5 %).
    let r = Realisation::new(&ss4(), 1.5);
    let m0 = 1.88f64.powi(2) / 16.0;
    assert!(
        r.variance() < m0 && r.variance() > 0.995 * m0,
        "{}",
        r.variance()
    );
}

#[test]
fn the_same_seed_gives_the_same_realisation_bit_for_bit() {
    let a = Realisation::new(&ss4(), 1.5);
    let b = Realisation::new(&ss4(), 1.5);
    assert_eq!(a, b);
    for t in [0.0, 1.234, 599.99] {
        assert_eq!(a.heave(t).0.to_bits(), b.heave(t).0.to_bits());
        assert_eq!(a.heave(t).1.to_bits(), b.heave(t).1.to_bits());
    }
    let c = Realisation::new(&SeaState { seed: 3, ..ss4() }, 1.5);
    assert_eq!(a.amplitude, c.amplitude);
    assert_eq!(a.omega_e, c.omega_e);
    let same = a.phase.iter().zip(&c.phase).filter(|(x, y)| x == y).count();
    assert_eq!(same, 0, "seeds 2 and 3 share {same} phases");
    assert!((a.heave(10.0).0 - c.heave(10.0).0).abs() > 1e-6);
    // Phases uniform in [0, 2π): every one in range, their mean near π.
    assert!(a.phase.iter().all(|&e| (0.0..TAU).contains(&e)));
    let mean = a.phase.iter().sum::<f64>() / a.phase.len() as f64;
    assert!((mean - PI).abs() < 0.5, "mean phase {mean}");
    // ChaCha8 from seed 2 gives these phases on every platform (pinned).
    assert_eq!(a.phase[0].to_bits(), FIRST_PHASE_SEED_2);
}

/// ε₁ of seed 2 (ChaCha8Rng::seed_from_u64(2), top 53 bits of next_u64 over 2⁵³, × 2π).
const FIRST_PHASE_SEED_2: u64 = 4_617_920_832_287_360_032;

#[test]
fn encounter_frequency_of_head_and_following_seas_by_hand() {
    // ω = 0.8 rad/s, U = 1.5 m/s: ω² U / g = 0.64 × 1.5 / 9.8 = 0.097959...
    let shift = 0.64 * 1.5 / 9.8;
    let head = encounter_frequency(0.8, 1.5, PI);
    let following = encounter_frequency(0.8, 1.5, 0.0);
    let beam = encounter_frequency(0.8, 1.5, PI / 2.0);
    assert!((head - 0.897_959_183_673_469_4).abs() < 1e-15, "{head}");
    assert!((head - (0.8 + shift)).abs() < 1e-15);
    assert!(
        (following - 0.702_040_816_326_530_6).abs() < 1e-15,
        "{following}"
    );
    assert!((beam - 0.8).abs() < 1e-15, "{beam}");
    assert_eq!(encounter_frequency(0.8, 0.0, PI), 0.8);
    // A realisation's encounter frequencies are these of its grid.
    let s = ss4();
    let r = Realisation::new(&s, 1.5);
    for (w, we) in s.frequencies().iter().zip(&r.omega_e) {
        assert_eq!(*we, encounter_frequency(*w, 1.5, PI));
        assert!(*we > *w);
    }
}

#[test]
fn rao_table_interpolates_linearly_and_clamps_outside() {
    let t = RaoTable::new(vec![(0.5, 0.2), (1.0, 1.0), (2.0, 0.6)]).unwrap();
    let cases = [
        (0.0, 0.2),
        (0.5, 0.2),
        (0.75, 0.6),
        (1.0, 1.0),
        (1.5, 0.8),
        (2.0, 0.6),
        (9.0, 0.6),
    ];
    for (w, g) in cases {
        assert!((t.gain(w) - g).abs() < 1e-15, "gain({w}) = {}", t.gain(w));
    }
    let one = RaoTable::new(vec![(1.0, 0.7)]).unwrap();
    assert_eq!((one.gain(0.1), one.gain(5.0)), (0.7, 0.7));
}

#[test]
fn rao_table_refuses_bad_rows_naming_them() {
    let err = |rows: Vec<(f64, f64)>| RaoTable::new(rows).unwrap_err();
    assert_eq!(err(vec![]), RaoError::Empty);
    assert_eq!(
        err(vec![(0.5, 1.0), (0.4, 1.0)]),
        RaoError::NotAscending {
            row: 1,
            omega: 0.4,
            previous: 0.5
        }
    );
    assert!(matches!(
        err(vec![(0.5, 1.0), (0.5, 1.0)]),
        RaoError::NotAscending { row: 1, .. }
    ));
    assert_eq!(
        err(vec![(0.5, 1.0), (0.6, -0.1)]),
        RaoError::NegativeGain { row: 1, gain: -0.1 }
    );
    assert!(matches!(
        err(vec![(f64::NAN, 1.0)]),
        RaoError::NotFinite { row: 0, .. }
    ));
    assert!(matches!(
        err(vec![(0.1, f64::INFINITY)]),
        RaoError::NotFinite { row: 0, .. }
    ));
    assert_eq!(
        err(vec![(-0.1, 1.0)]),
        RaoError::NegativeFrequency {
            row: 0,
            omega: -0.1
        }
    );
    let msg = err(vec![(0.5, 1.0), (0.4, 1.0)]).to_string();
    assert!(msg.contains("row 1") && msg.contains("ascending"), "{msg}");
}

#[test]
fn rao_gain_scales_the_heave_and_zero_gain_gives_calm() {
    let base = Realisation::new(&ss4(), 1.5);
    let zero = Realisation::new(
        &SeaState {
            rao: Some(RaoTable::new(vec![(0.0, 0.0)]).unwrap()),
            ..ss4()
        },
        1.5,
    );
    assert_eq!(zero.variance(), 0.0);
    for t in [0.0, 3.7, 250.0] {
        assert_eq!(zero.heave(t), (0.0, 0.0));
    }
    let half = Realisation::new(
        &SeaState {
            rao: Some(RaoTable::new(vec![(0.0, 0.5)]).unwrap()),
            ..ss4()
        },
        1.5,
    );
    assert!((half.variance() / base.variance() - 0.25).abs() < 1e-12);
    let (z, z_half) = (base.heave(42.0).0, half.heave(42.0).0);
    assert!((z_half - 0.5 * z).abs() < 1e-12 * z.abs().max(1.0));
}

#[test]
fn regular_heave_is_exact_and_calm_is_zero() {
    let m = ShipMotion::Regular {
        amplitude: 1.5,
        period: 8.0,
    };
    let w = TAU / 8.0;
    for t in [0.0, 1.0, 2.0, 3.3, 100.0] {
        let (z, zd) = m.heave(t);
        assert!((z - 1.5 * (w * t).cos()).abs() < 1e-14, "{t}: {z}");
        assert!((zd + 1.5 * w * (w * t).sin()).abs() < 1e-14, "{t}: {zd}");
    }
    assert!((m.heave(2.0).0).abs() < 1e-15); // a quarter period: ζ = 0
    assert!((m.heave(4.0).0 + 1.5).abs() < 1e-15); // half: ζ = −A
    assert_eq!(ShipMotion::Calm.heave(12.0), (0.0, 0.0));
    let calm = HeaveTrack::new(&ShipMotion::Calm, 0.01, 60.0, 10.0);
    assert_eq!(calm.at(31.234), (0.0, 0.0));
}

/// The worst |track − exact| over 20,000 seeded random times in [0, horizon], relative to
/// σ_ζ and σ_ζ̇.
fn track_error(
    motion: &ShipMotion,
    dt: f64,
    horizon: f64,
    ramp: f64,
    sd: (f64, f64),
) -> (f64, f64) {
    let track = HeaveTrack::new(motion, dt, horizon, ramp);
    let mut x: u64 = 0x2545_F491_4F6C_DD1D;
    let (mut ez, mut ezd) = (0.0f64, 0.0f64);
    for _ in 0..20_000 {
        x ^= x << 13;
        x ^= x >> 7;
        x ^= x << 17;
        let t = (x >> 11) as f64 / (1u64 << 53) as f64 * horizon;
        let [z, zd, _] = ramped(motion.state(t), amplitude_ramp(t, ramp));
        let (tz, tzd) = track.at(t);
        ez = ez.max((tz - z).abs() / sd.0);
        ezd = ezd.max((tzd - zd).abs() / sd.1);
    }
    (ez, ezd)
}

#[test]
fn heave_track_matches_the_exact_sums_within_1e_8_of_the_standard_deviation() {
    let r = Realisation::new(&ss4(), 1.5);
    let sd = (r.variance().sqrt(), r.velocity_variance().sqrt());
    let motion = ShipMotion::Irregular(r);
    for ramp in [0.0, 20.0] {
        let (ez, ezd) = track_error(&motion, 0.01, 600.0, ramp, sd);
        eprintln!("ramp {ramp}: max error {ez:.2e} sigma_zeta, {ezd:.2e} sigma_zeta_dot");
        assert!(ez < 1e-8, "ramp {ramp}: zeta error {ez:e} of sigma");
        assert!(ezd < 1e-8, "ramp {ramp}: zeta_dot error {ezd:e} of sigma");
    }
    let regular = ShipMotion::Regular {
        amplitude: 2.0,
        period: 9.0,
    };
    let w = TAU / 9.0;
    let (ez, ezd) = track_error(
        &regular,
        0.01,
        600.0,
        30.0,
        (2.0 / 2f64.sqrt(), 2.0 * w / 2f64.sqrt()),
    );
    assert!(ez < 1e-8 && ezd < 1e-8, "regular: {ez:e}, {ezd:e}");
    // The grid points themselves are the exact (ramped) values; the ramp starts from rest.
    let track = HeaveTrack::new(&motion, 0.01, 600.0, 20.0);
    assert_eq!(track.at(0.0), (0.0, 0.0));
    let t = 123.45;
    let exact = motion.heave(t);
    let at = track.at(t);
    assert!((at.0 - exact.0).abs() < 1e-10 && (at.1 - exact.1).abs() < 1e-10);
    assert!(track.end() >= 600.0);
}
