//! Sea statistics (MODEL.md section 10, issue 26): deterministic amplitudes as before, bit for
//! bit; random (Rayleigh) amplitudes, whose 600 s records scatter from seed to seed as the
//! analytic variance of the sample variance says (a Gaussian sea's when the grid does not
//! repeat within the record) while deterministic ones scatter far less; DNV-RP-C205's peak factor; the keys refused naming themselves; and cable
//! runs over several seeds reported as mean ± standard error.

use crate::common;
use common::validation::{exits_2, parsed as ok, rejected_with};
use common::*;
use rand_chacha::ChaCha8Rng;
use rand_chacha::rand_core::{RngCore, SeedableRng};
use std::f64::consts::TAU;
use towfish_opt::analysis::{
    SeaRunOptions, cable_setup, mean_and_standard_error, run_cable_scenario,
};
use towfish_opt::problem;
use towfish_opt::sea::{
    Amplitudes, DNV_STEEP_K, DNV_SWELL_K, GammaRule, Realisation, SeaState, dnv_peak_factor,
    encounter_frequency,
};

/// kim2020's ss4 and the speed its scenario sea_ss4 runs at (1.5 m/s).
fn ss4_and_speed() -> (SeaState, f64) {
    let p = kim2020();
    let s = p.scenario("sea_ss4").expect("kim2020 has sea_ss4");
    let speed = cable_setup(&p, s).expect("a cable run").sim.speed;
    (p.sea_state("ss4").expect("ss4").clone(), speed)
}

/// The realisation as the code before random amplitudes made it (its `Realisation::new`,
/// copied): a_i = √(2 S |RAO|² Δω), ε_i = 2π·(top 53 bits of next_u64)/2⁵³.
fn realisation_before_issue_26(sea: &SeaState, speed: f64) -> Realisation {
    let spectrum = sea.spectrum();
    let dw = sea.delta_omega();
    let omegas = sea.frequencies();
    let mut rng = ChaCha8Rng::seed_from_u64(sea.seed);
    Realisation {
        amplitude: omegas
            .iter()
            .map(|&w| {
                let gain = sea.rao_gain(w);
                (2.0 * spectrum.density(w) * gain * gain * dw).sqrt()
            })
            .collect(),
        omega_e: omegas
            .iter()
            .map(|&w| encounter_frequency(w, speed, sea.heading))
            .collect(),
        phase: omegas
            .iter()
            .map(|_| (rng.next_u64() >> 11) as f64 * (1.0 / (1u64 << 53) as f64) * TAU)
            .collect(),
    }
}

#[test]
fn deterministic_amplitudes_are_the_default_and_bit_identical_to_before() {
    let (sea, speed) = ss4_and_speed();
    assert_eq!(sea.amplitudes, Amplitudes::Deterministic);
    assert_eq!(sea.gamma_rule, GammaRule::Given);
    let before = realisation_before_issue_26(&sea, speed);
    let now = Realisation::new(&sea, speed);
    let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
    assert_eq!(bits(&now.amplitude), bits(&before.amplitude));
    assert_eq!(bits(&now.phase), bits(&before.phase));
    assert_eq!(bits(&now.omega_e), bits(&before.omega_e));
    let other = Realisation::for_seed(&sea, speed, sea.seed, Amplitudes::Deterministic);
    assert_eq!(now, other);
}

#[test]
fn random_amplitudes_are_rayleigh_with_the_same_phases() {
    let (sea, speed) = ss4_and_speed();
    let det = Realisation::new(&sea, speed);
    let a = Realisation::for_seed(&sea, speed, sea.seed, Amplitudes::Random);
    let b = Realisation::for_seed(&sea, speed, sea.seed, Amplitudes::Random);
    assert_eq!(a, b, "the same seed gives the same realisation");
    assert_eq!(
        a.phase, det.phase,
        "the phases do not depend on the amplitude mode"
    );
    assert_eq!(a.omega_e, det.omega_e);
    // a_i² / (2 S|RAO|²Δω) is Exp(1): over 200 seeds × the components with energy, its mean
    // is 1 and P(> 1) = e⁻¹ (3 standard errors: 1.5 % and 0.007 for 40,000 draws).
    let mut e = Vec::new();
    for j in 0..200 {
        let r = Realisation::for_seed(&sea, speed, 1000 + j, Amplitudes::Random);
        for (x, d) in r.amplitude.iter().zip(&det.amplitude) {
            if *d > 1e-9 {
                e.push((x / d).powi(2));
            }
        }
    }
    let n = e.len() as f64;
    let mean = e.iter().sum::<f64>() / n;
    let above = e.iter().filter(|&&x| x > 1.0).count() as f64 / n;
    let tol = 3.0 / n.sqrt();
    assert!((mean - 1.0).abs() < tol, "mean a²/ā² = {mean} over {n}");
    let p = (-1.0f64).exp();
    assert!(
        (above - p).abs() < 3.0 * (p * (1.0 - p) / n).sqrt(),
        "P(a² > ā²) = {above}, want {p}"
    );
}

/// Record length, s, and sample step, s, of the heave-variance statistics.
const RECORD_S: f64 = 600.0;
const SAMPLE_S: f64 = 0.1;

/// The sample variance (1/N) Σ ζ_k² of `r`'s heave at t_k = k·0.1 s, k < 6000 (600 s; ζ has
/// mean zero), each component's phasor advanced by rotation.
fn record_variance(r: &Realisation) -> f64 {
    let n = (RECORD_S / SAMPLE_S).round() as usize;
    let mut z = vec![0.0; n];
    for ((&a, &w), &e) in r.amplitude.iter().zip(&r.omega_e).zip(&r.phase) {
        let (ss, sc) = (w * SAMPLE_S).sin_cos();
        let (mut s, mut c) = e.sin_cos();
        for (k, zk) in z.iter_mut().enumerate() {
            if k % 256 == 0 {
                (s, c) = (w * k as f64 * SAMPLE_S + e).sin_cos();
            }
            *zk += a * c;
            (c, s) = (c * sc - s * ss, c * ss + s * sc);
        }
    }
    z.iter().map(|x| x * x).sum::<f64>() / n as f64
}

/// The discrete Fejér kernel |(1/N) Σ_k e^{iω t_k}|² of the record's N samples.
fn fejer(w: f64) -> f64 {
    let n = (RECORD_S / SAMPLE_S).round();
    let h = 0.5 * w * SAMPLE_S;
    if h.sin().abs() < 1e-12 {
        return 1.0;
    }
    ((n * h).sin() / (n * h.sin())).powi(2)
}

/// The variance over seeds of the record's sample variance, analytic, from the components'
/// variances σ_i² = a_i²/2 at ω_i: with Gaussian components (random amplitudes)
/// Σ_ij σ_i²σ_j² [D(ω_i − ω_j) + D(ω_i + ω_j)], D the Fejér kernel (Var of a quadratic form
/// of a Gaussian process: 2/N² Σ_kl R(t_k − t_l)²); with fixed amplitudes and uniform phases
/// the diagonal loses the amplitudes' own scatter: Σ_(i≠j) (the same) + ½ Σ_i σ_i⁴ D(2ω_i).
fn analytic_variance_of_variance(det: &Realisation) -> (f64, f64) {
    let s2: Vec<f64> = det.amplitude.iter().map(|a| a * a / 2.0).collect();
    let w = &det.omega_e;
    let (mut off, mut diag_gauss, mut diag_det) = (0.0, 0.0, 0.0);
    for i in 0..w.len() {
        for j in 0..w.len() {
            let pair = s2[i] * s2[j];
            if i == j {
                diag_gauss += pair * (1.0 + fejer(2.0 * w[i]));
                diag_det += 0.5 * pair * fejer(2.0 * w[i]);
            } else {
                off += pair * (fejer(w[i] - w[j]) + fejer(w[i] + w[j]));
            }
        }
    }
    (off + diag_gauss, off + diag_det)
}

/// The Gaussian sea's relative scatter of the record's sample variance, 1 sd over m₀, for a
/// record much longer than the correlation time: Var = (2π/T) ∫ S_e(ω_e)² dω_e with S_e the
/// tow point's heave spectrum in encounter frequency, S_e = S|RAO|²/(dω_e/dω) (so
/// ∫ S_e² dω_e = ∫ (S|RAO|²)² / (dω_e/dω) dω), m₀ = ∫ S|RAO|² dω; trapezoids on
/// [0.2, 10]·ω_p (the RAO is 0 from 2 rad/s).
fn gaussian_sea_scatter(sea: &SeaState, speed: f64) -> f64 {
    let spectrum = sea.spectrum();
    let wp = sea.peak_frequency();
    let n = 200_000;
    let (a, b) = (0.2 * wp, 10.0 * wp);
    let h = (b - a) / n as f64;
    let (mut m0, mut s2) = (0.0, 0.0);
    for k in 0..=n {
        let w = a + k as f64 * h;
        let weight = if k == 0 || k == n { 0.5 } else { 1.0 };
        let s = spectrum.density(w) * sea.rao_gain(w).powi(2);
        let dwe = (encounter_frequency(w + 1e-6, speed, sea.heading)
            - encounter_frequency(w - 1e-6, speed, sea.heading))
            / 2e-6;
        m0 += weight * s * h;
        s2 += weight * s * s / dwe * h;
    }
    (TAU / RECORD_S * s2).sqrt() / m0
}

/// The relative scatter (1 sd over m₀) and the mean over m₀ of the 600 s record's sample
/// variance over seeds 1000–1199 with `mode`.
fn monte_carlo_scatter(sea: &SeaState, speed: f64, mode: Amplitudes) -> (f64, f64) {
    let m0 = Realisation::new(sea, speed).variance();
    let seeds = 200;
    let v: Vec<f64> = (0..seeds)
        .map(|j| record_variance(&Realisation::for_seed(sea, speed, 1000 + j, mode)))
        .collect();
    let (mean, se) = mean_and_standard_error(&v);
    (se * (seeds as f64).sqrt() / m0, mean / m0)
}

/// The Monte Carlo scatter of `mode` within 15 % of `want` (relative, 1 sd over m₀), its mean
/// within 3 standard errors of m₀.
#[track_caller]
fn assert_scatter(what: &str, sea: &SeaState, speed: f64, mode: Amplitudes, want: f64) {
    let (sd, mean) = monte_carlo_scatter(sea, speed, mode);
    assert!(
        (sd / want - 1.0).abs() < 0.15,
        "{what}: scatter {sd}, analytic {want}"
    );
    assert!(
        (mean - 1.0).abs() < 3.0 * want / 200f64.sqrt(),
        "{what}: mean variance {mean} of m0"
    );
}

/// The seed-to-seed scatter of a 600 s record's heave variance in kim2020's ss4 at 1.5 m/s
/// (tow-point RAO included). A Gaussian sea's is 17.0 % (1 sd; 8.5 % of the heave RMS, half
/// of it). With kim2020's 200 components the encounter grid repeats after ~390 s, less than
/// the record, so each component's amplitude is seen whole and the analytic values over the
/// grid are 22.7 % with random amplitudes (1.34 times the Gaussian sea's) and 6.0 % with
/// deterministic ones (3.0 % of the RMS; 0.6–3.5 % over ss3–ss5); with 400 components (repeat
/// ~790 s) random amplitudes give the Gaussian sea's value to 1 %. Each Monte Carlo standard
/// deviation over 200 seeds has a standard error of about 5 % of itself: asserted within 15 %
/// of its analytic value. The mean over the seeds is the grid's m₀ = Σ S|RAO|²Δω (the
/// expectation of either mode) within 3 standard errors.
#[test]
fn random_amplitudes_scatter_as_a_gaussian_sea_and_deterministic_ones_much_less() {
    let (sea, speed) = ss4_and_speed();
    let gaussian = gaussian_sea_scatter(&sea, speed);
    assert_close("Gaussian sea's scatter", gaussian, 0.1697, 0.001);
    let det = Realisation::new(&sea, speed);
    let (var_gauss, var_det) = analytic_variance_of_variance(&det);
    let m0 = det.variance();
    let (rel_gauss, rel_det) = (var_gauss.sqrt() / m0, var_det.sqrt() / m0);
    assert_close("200 random components", rel_gauss, 0.2267, 0.001);
    assert_close("200 deterministic components", rel_det, 0.0598, 0.001);
    assert_scatter("200 random", &sea, speed, Amplitudes::Random, rel_gauss);
    assert_scatter(
        "200 deterministic",
        &sea,
        speed,
        Amplitudes::Deterministic,
        rel_det,
    );
    // A grid that does not repeat within the record: random amplitudes are the Gaussian sea.
    let fine = SeaState {
        components: 400,
        ..sea.clone()
    };
    let (var_fine, _) = analytic_variance_of_variance(&Realisation::new(&fine, speed));
    let rel_fine = var_fine.sqrt() / Realisation::new(&fine, speed).variance();
    assert_close("400 random components", rel_fine, gaussian, 0.01 * gaussian);
    assert_scatter("400 random", &fine, speed, Amplitudes::Random, gaussian);
}

#[test]
fn dnv_peak_factor_follows_dnv_rp_c205_3_5_5_5() {
    // k = T_p/√H_s: H_s = 1 m makes k = T_p.
    let cases = [
        (2.0, 5.0),
        (DNV_STEEP_K, 5.0),
        (3.6000001, (5.75f64 - 1.15 * 3.6000001).exp()),
        (4.0, 1.15f64.exp()),
        (4.5, 0.575f64.exp()),
        (4.999, (5.75f64 - 1.15 * 4.999).exp()),
        (DNV_SWELL_K, 1.0),
        (7.0, 1.0),
    ];
    for (k, want) in cases {
        assert_close(
            &format!("gamma at k = {k}"),
            dnv_peak_factor(1.0, k),
            want,
            1e-12,
        );
    }
    // Continuous to the rounding of DNV's constants at both ends.
    assert!((dnv_peak_factor(1.0, 3.6000001) - 5.0).abs() < 0.01);
    assert!((dnv_peak_factor(1.0, 4.999999) - 1.0).abs() < 1e-5);
    // The same k from another H_s: H_s 4 m, T_p 16 s is k = 8 (swell), T_p 8 s is k = 4.
    assert_eq!(dnv_peak_factor(4.0, 16.0), 1.0);
    assert_close(
        "H_s 4, T_p 8",
        dnv_peak_factor(4.0, 8.0),
        1.15f64.exp(),
        1e-12,
    );
}

/// kim2020 with `gamma = "dnv"` and random amplitudes in each of its three sea states.
fn kim2020_dnv_random() -> String {
    let mut text = problem::KIM2020_TOML.to_string();
    for name in ["ss3", "ss4", "ss5"] {
        let line = format!("name = \"{name}\"\n");
        assert!(text.contains(&line), "fixture: {name} moved");
        text = text.replacen(
            &line,
            &format!("{line}gamma = \"dnv\"\namplitudes = \"random\"\n"),
            1,
        );
    }
    text
}

#[test]
fn kim2020s_sea_states_have_dnv_gamma_1_and_the_keys_are_read() {
    let p = ok(&kim2020_dnv_random());
    for (name, k) in [("ss3", 7.995), ("ss4", 6.418), ("ss5", 5.381)] {
        let s = p.sea_state(name).unwrap();
        assert_close(
            &format!("{name} k"),
            s.peak_period / s.significant_height.sqrt(),
            k,
            1e-3,
        );
        assert_eq!((s.gamma, s.gamma_rule), (1.0, GammaRule::Dnv), "{name}");
        assert_eq!(s.amplitudes, Amplitudes::Random, "{name}");
    }
    // A steep sea takes DNV's γ > 1; a number is still a number.
    let steep = kim2020_edited(
        "peak_period_s = 7.5",
        "peak_period_s = 3.7\ngamma = \"dnv\"",
    );
    let s = ok(&steep).sea_state("ss3").unwrap().clone();
    assert_close(
        "ss3 T_p 3.7",
        s.gamma,
        (5.75 - 1.15 * 3.7 / 0.88f64.sqrt()).exp(),
        1e-12,
    );
    let given = kim2020_edited("peak_period_s = 7.5", "peak_period_s = 7.5\ngamma = 2");
    let s = ok(&given).sea_state("ss3").unwrap().clone();
    assert_eq!((s.gamma, s.gamma_rule), (2.0, GammaRule::Given));
}

#[test]
fn bad_amplitudes_gamma_and_seeds_are_refused_naming_the_key_with_exit_2() {
    let ss3 = "sea_state[0] (ss3)";
    let cases = [
        (
            kim2020_edited(
                "peak_period_s = 7.5",
                "peak_period_s = 7.5\namplitudes = \"rayleigh\"",
            ),
            vec![
                "unknown variant `rayleigh`, expected `deterministic` or `random`".to_string(),
                format!("{ss3}.amplitudes"),
            ],
        ),
        (
            kim2020_edited(
                "peak_period_s = 7.5",
                "peak_period_s = 7.5\ngamma = \"dvn\"",
            ),
            vec![format!(
                "{ss3}.gamma = \"dvn\": must be a number in [1, 10] or \"dnv\""
            )],
        ),
        (
            kim2020_edited("peak_period_s = 7.5", "peak_period_s = 7.5\ngamma = -1.0"),
            vec![format!("{ss3}.gamma = -1: must be in [1, 10]")],
        ),
        (
            kim2020_edited("peak_period_s = 7.5", "peak_period_s = 7.5\ngamma = true"),
            vec![
                format!("expected a number (the peak factor) or \"dnv\""),
                format!("{ss3}.gamma"),
            ],
        ),
        (
            kim2020_edited("sea_state = \"ss3\"\n", "sea_state = \"ss3\"\nseeds = 0\n"),
            vec!["(sea_ss3).seeds = 0: must be in [1, 64]".to_string()],
        ),
        (
            kim2020_edited("sea_state = \"ss3\"\n", "sea_state = \"ss3\"\nseeds = 65\n"),
            vec!["(sea_ss3).seeds = 65: must be in [1, 64]".to_string()],
        ),
    ];
    for (text, needles) in cases {
        let (_d, path) = temp_problem(&text);
        let needles: Vec<&str> = needles.iter().map(String::as_str).collect();
        exits_2(&["simulate", path.to_str().unwrap()], &needles);
    }
    // seeds on a cable run without a sea state, and on a run that is no cable run.
    let text = format!(
        "{}\n[[scenario]]\nname = \"heave\"\nmode = \"cable\"\n\
         heave = {{ amplitude_m = 1.0, period_s = 8.0 }}\nhorizon_s = 120.0\nseeds = 2\n\
         \n[[scenario]]\nname = \"held\"\nseeds = 2\n",
        problem::KIM2020_TOML
    );
    rejected_with(
        &text,
        "scenario[19] (heave).seeds = 2",
        "needs sea_state: only a sea state's realisations have seeds",
    );
    rejected_with(
        &text,
        "scenario[20] (held).seeds = 2",
        "is only valid with mode = \"cable\"",
    );
}

/// kim2020 with a short cable run in ss4 over `seeds` seeds (unset when `None`) and `extra`
/// keys: 100 s, statistics after 20 s.
fn short_ss4_run(seeds: Option<usize>, extra: &str) -> String {
    format!(
        "{}\n[[scenario]]\nname = \"short\"\nmode = \"cable\"\nsea_state = \"ss4\"\n\
         point_x_m = 0.05\ncg_x_m = 0.03\nhorizon_s = 100.0\nwarmup_s = 20.0\n{}\n",
        problem::KIM2020_TOML.replacen("name = \"ss4\"\n", &format!("name = \"ss4\"\n{extra}"), 1),
        seeds.map_or(String::new(), |n| format!("seeds = {n}"))
    )
}

/// Three seeds: the pooled pitch RMS is the mean of the three realisations' (seeds 2, 3, 4,
/// random amplitudes), each bit-identical to a one-seed run of that seed with
/// `amplitudes = "random"`; its standard error is the sample one; the samples are the first
/// seed's. A one-seed run has no spread.
#[test]
fn a_cable_run_over_three_seeds_reports_the_mean_and_its_standard_error() {
    let none = SeaRunOptions {
        stride: 0,
        snapshot_stride: 0,
    };
    let p = ok(&short_ss4_run(Some(3), ""));
    let run = run_cable_scenario(&p, p.scenario("short").unwrap(), SeaRunOptions::default())
        .expect("runs");
    let (each, spread) = run.seeds.as_ref().expect("a seed-statistics run");
    assert_eq!(spread.seeds, vec![2, 3, 4]);
    let mut singles = Vec::new();
    for seed in [2u64, 3, 4] {
        let text = short_ss4_run(None, "amplitudes = \"random\"\n").replacen(
            "seed = 2\n",
            &format!("seed = {seed}\n"),
            1,
        );
        let q = ok(&text);
        let one = run_cable_scenario(&q, q.scenario("short").unwrap(), none).expect("runs");
        assert!(one.seeds.is_none());
        singles.push(one);
    }
    for (e, one) in each.iter().zip(&singles) {
        assert_eq!(e.metrics, one.metrics, "seed {}", e.seed);
    }
    let rms: Vec<f64> = singles.iter().map(|r| r.metrics.pitch_rms).collect();
    let (mean, se) = mean_and_standard_error(&rms);
    assert_eq!(run.metrics.pitch_rms, mean);
    assert_eq!(spread.pitch_rms, se);
    assert!(se > 0.0 && se < 0.2 * mean, "se {se} of mean {mean}");
    let lo = singles
        .iter()
        .map(|r| r.metrics.towfish_tension_min)
        .fold(f64::INFINITY, f64::min);
    assert_eq!(run.metrics.towfish_tension_min, lo);
    assert_eq!(run.samples.len(), 10_001, "the first seed's samples at dt");
    // By hand: the standard error of three numbers.
    let (m, s) = mean_and_standard_error(&[1.0, 2.0, 4.0]);
    assert_close("mean", m, 7.0 / 3.0, 1e-15);
    assert_close("se", s, (7.0f64 / 3.0 / 3.0).sqrt(), 1e-15);
}

/// `simulate FILE --scenario short --json`.
fn short_json(path: &std::path::Path) -> std::process::Output {
    cli(&[
        "simulate",
        path.to_str().unwrap(),
        "--scenario",
        "short",
        "--json",
    ])
}

/// Through the binary: the JSON of a three-seed run has `seeds` and the standard errors, the
/// sea state says its amplitudes are random and its γ DNV's; a one-seed run's JSON has none of
/// these keys (today's bytes).
#[test]
fn simulate_json_gives_seeds_and_standard_errors_only_for_seed_statistics() {
    let (_d, path) = temp_problem(&short_ss4_run(Some(3), "gamma = \"dnv\"\n"));
    let out = short_json(&path);
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    let doc: serde_json::Value = serde_json::from_str(&stdout(&out)).unwrap();
    let run = &doc["cable_runs"][0];
    assert_eq!(run["seeds"], 3);
    assert_eq!(run["motion"]["amplitudes"], "random");
    assert_eq!(run["motion"]["gamma_rule"], "dnv");
    assert_eq!(run["motion"]["gamma"], 1.0);
    assert_eq!(run["motion"]["seed"], 2);
    let se = run["pitch_rms_se_deg"].as_f64().unwrap();
    let mean = run["pitch_rms_deg"].as_f64().unwrap();
    assert!(se > 0.0 && se < 0.2 * mean, "{se} of {mean}");
    for key in [
        "pitch_max_deviation_se_deg",
        "depth_rms_se_m",
        "elevator_rate_rms_se_degps",
    ] {
        assert!(run[key].as_f64().unwrap() > 0.0, "{key}");
    }
    let out = cli(&["simulate", path.to_str().unwrap(), "--scenario", "short"]);
    let table = stdout(&out);
    assert!(table.contains("seeds") && table.contains(" ± "), "{table}");
    assert!(table.contains("γ 1.00 (DNV)"), "{table}");

    let (_d, path) = temp_problem(&short_ss4_run(None, ""));
    let out = short_json(&path);
    let text = stdout(&out);
    for key in ["\"seeds\"", "_se_", "\"amplitudes\"", "\"gamma_rule\""] {
        assert!(!text.contains(key), "{key} in a one-seed run's JSON");
    }
}
