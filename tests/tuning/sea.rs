//! The sea objective of `tune-gains` (issue #11, MODEL.md §10 linearised): on a reduced kim2020
//! set, the sea-tuned gains beat the settling-tuned ones on the tuning seeds and on fresh seeds
//! (time domain), the constraints hold at the answer, the answer is the same for 1 and 2
//! threads, and the settling objective is untouched.

use crate::common;

use std::sync::OnceLock;

use towfish_opt::model::Objective;
use towfish_opt::problem::{Problem, parse};
use towfish_opt::tuning::{
    GainSetLabel, SeaCheckStatus, SeaGainSet, Silent, TuneReport, sea_gain_set, sea_loops, tune,
    tune_with,
};

/// kim2020 reduced: design (c) at 2 m/s with the ideal actuator, in ss3 and ss4 on 300 m of
/// cable; a short swarm; a 700 s check (640 s analysed).
fn reduced() -> Problem {
    let mut text = common::kim2020_edited("points = [\"c\", \"h\"]", "points = [\"c\"]");
    for (from, to) in [
        ("include_max_margin = true", "include_max_margin = false"),
        (
            "conditions = [\"slow\", \"fast\"]",
            "conditions = [\"fast\"]",
        ),
        ("particles = 24", "particles = 10"),
        ("iterations = 25", "iterations = 8"),
        ("polish_iterations = 40", "polish_iterations = 20"),
        ("check_horizon_s = 400.0", "check_horizon_s = 700.0"),
    ] {
        assert!(text.contains(from), "{from}");
        text = text.replacen(from, to, 1);
    }
    // Only the ideal actuator: drop the realistic variant's table.
    let a = text
        .find("[[tuning.actuator]]\nname = \"realistic\"")
        .expect("realistic");
    let b = a + text[a..].find("\n\n").expect("blank line after it");
    text.replace_range(a..b, "");
    parse(&text, "reduced.toml").expect("reduced problem parses")
}

fn run(threads: usize) -> TuneReport {
    let p = reduced();
    rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .unwrap()
        .install(|| tune_with(&p, None, None, Objective::Sea, false, &Silent).unwrap())
}

fn answer() -> &'static TuneReport {
    static R: OnceLock<TuneReport> = OnceLock::new();
    R.get_or_init(|| run(2))
}

fn set<'a>(r: &'a TuneReport, label: &str) -> &'a SeaGainSet {
    r.sea
        .as_ref()
        .unwrap()
        .gain_sets
        .iter()
        .find(|g| g.label.as_str() == label)
        .unwrap()
}

#[test]
fn sea_tuned_gains_beat_the_settling_tuned_ones_in_the_spectrum_and_the_time_domain() {
    let r = answer();
    assert_eq!(r.objective, Objective::Sea);
    let (settling, sea) = (set(r, "settling"), set(r, "sea"));
    for g in &r.sea.as_ref().unwrap().gain_sets {
        println!(
            "{:8} ({:.3}, {:.3}, {:.3}): t_s {:?}, spectral {:.4}°, time domain {:?}°",
            g.label.as_str(),
            g.kp,
            g.kd,
            g.ki,
            g.worst_settling_time_s,
            g.worst_spectral_pitch_rms_deg,
            g.worst_check_pitch_rms_deg
        );
    }
    // The answer is the sea gain set.
    assert_eq!(
        [r.tuned.kp, r.tuned.kd, r.tuned.ki],
        [sea.kp, sea.kd, sea.ki]
    );
    // Measured: 0.041° against 0.107° (spectral), the time domain within 10 %.
    assert!(r.sea.as_ref().unwrap().feasible);
    assert!(sea.worst_spectral_pitch_rms_deg < 0.6 * settling.worst_spectral_pitch_rms_deg);
    let (td_sea, td_settling) = (
        sea.worst_check_pitch_rms_deg.unwrap(),
        settling.worst_check_pitch_rms_deg.unwrap(),
    );
    assert!(td_sea < 0.6 * td_settling, "{td_sea} vs {td_settling}");
    for g in [settling, sea] {
        for s in &g.scenarios {
            let c = s.check.as_ref().unwrap();
            let ratio = c.pitch_rms_deg / s.spectral_pitch_rms_deg;
            assert!(
                (0.85..1.15).contains(&ratio),
                "{}: time domain / spectral {ratio}",
                s.scenario
            );
            assert_eq!(c.status, SeaCheckStatus::Ok);
        }
    }
}

#[test]
fn sea_tuned_gains_stay_better_on_fresh_seeds() {
    let r = answer();
    let mut p = reduced();
    for s in &mut p.sea_states {
        s.seed += 1000;
    }
    let spec = p.tuning.clone().unwrap();
    let loops = sea_loops(&p, &spec, spec.sea.as_ref().unwrap(), None).unwrap();
    let worst = |label: &str| {
        let g = set(r, label);
        sea_gain_set(
            GainSetLabel::Sea,
            &loops,
            &p.controller,
            &[g.kp, g.kd, g.ki],
            &r.tuned,
            true,
            &|| {},
        )
        .unwrap()
        .worst_check_pitch_rms_deg
        .unwrap()
    };
    let (sea, settling) = (worst("sea"), worst("settling"));
    println!("fresh seeds: sea {sea:.4}°, settling {settling:.4}°");
    assert!(sea < 0.6 * settling);
    // And the fresh record's value is within 15 % of the spectral one (not the tuning record's
    // noise).
    let spectral = set(r, "sea").worst_spectral_pitch_rms_deg;
    assert!((sea / spectral - 1.0).abs() < 0.15, "{sea} vs {spectral}");
}

#[test]
fn the_constraints_hold_at_the_sea_answer() {
    let r = answer();
    let p = reduced();
    let spec = p.tuning.as_ref().unwrap();
    let sea = set(r, "sea");
    assert!(sea.worst_settling_time_s.unwrap() <= spec.sea.as_ref().unwrap().max_settling);
    assert_eq!(sea.settled, sea.steps);
    for s in &r.tuned.scenarios {
        assert!(
            s.damping_ratio.unwrap() >= spec.min_damping_ratio - 1e-12,
            "{}",
            s.scenario
        );
        assert_eq!(s.stable, Some(true));
    }
    for s in &sea.scenarios {
        assert!(s.max_real_part_per_s.unwrap() < 0.0, "{}", s.scenario);
    }
    for (g, (lo, hi)) in [sea.kp, sea.kd, sea.ki].iter().zip([
        (spec.kp.lo, spec.kp.hi),
        (spec.kd.lo, spec.kd.hi),
        (spec.ki.lo, spec.ki.hi),
    ]) {
        assert!((lo..=hi).contains(g));
    }
}

/// A rate limit just below the free answer's RMS elevator rate: the answer either meets it
/// (and pays in pitch) or says it is infeasible and names a violated constraint. (The rate the
/// sea asks for hardly depends on the gains that regulate it: 2.43°/s for the sea-tuned, 2.47°/s
/// for the settling-tuned gains in ss4 at 2 m/s.)
#[test]
fn an_elevator_rate_limit_is_met_or_reported() {
    let r = answer();
    let free = set(r, "sea");
    let worst_rate = |g: &SeaGainSet| {
        g.scenarios
            .iter()
            .map(|s| s.spectral_elevator_rate_rms_degps)
            .fold(0.0, f64::max)
    };
    let limit = 0.97 * worst_rate(free);
    let mut p = reduced();
    let t = p.tuning.as_mut().unwrap();
    t.sea.as_mut().unwrap().max_elevator_rate_rms = Some(limit.to_radians());
    t.sea.as_mut().unwrap().check_horizon = 100.0;
    let limited = tune_with(&p, None, None, Objective::Sea, false, &Silent).unwrap();
    let s = limited.sea.as_ref().unwrap();
    let g = set(&limited, "sea");
    println!(
        "limit {limit:.3}°/s: answer {:.3}°/s, pitch {:.4}° (free {:.4}°), feasible {}: {:?}",
        worst_rate(g),
        g.worst_spectral_pitch_rms_deg,
        free.worst_spectral_pitch_rms_deg,
        s.feasible,
        s.violations
    );
    if s.feasible {
        assert!(worst_rate(g) <= limit * (1.0 + 1e-9));
        assert!(s.violations.is_empty());
    } else {
        assert!(!s.violations.is_empty());
    }
    assert!(g.worst_spectral_pitch_rms_deg >= free.worst_spectral_pitch_rms_deg);
}

/// A guard no gains can meet with the step settling in 5 s: the answer says it is infeasible
/// and names what binds.
#[test]
fn an_impossible_rate_guard_is_an_infeasible_answer_naming_it() {
    let mut p = reduced();
    let t = p.tuning.as_mut().unwrap();
    let sea = t.sea.as_mut().unwrap();
    sea.max_elevator_rate_rms = Some(0.01_f64.to_radians());
    sea.check_horizon = 100.0;
    let r = tune_with(&p, None, None, Objective::Sea, false, &Silent).unwrap();
    let s = r.sea.as_ref().unwrap();
    println!("{:?}", s.violations);
    assert!(!s.feasible);
    assert!(
        s.violations.iter().any(|v| v.starts_with("elevator rate:")),
        "{:?}",
        s.violations
    );
}

#[test]
fn the_sea_answer_is_the_same_for_1_and_2_threads() {
    assert_eq!(&run(1), answer());
}

#[test]
fn the_settling_objective_is_untouched_by_the_sea_set() {
    let p = common::kim2020();
    let plain = tune(
        &p,
        Some(
            towfish_opt::analysis::place(&p, None)
                .unwrap()
                .max_margin
                .design,
        ),
        None,
        &Silent,
    )
    .unwrap();
    assert_eq!(plain.objective, Objective::Settling);
    assert!(plain.sea.is_none());
    // Today's answer (tests/tuning/pitch.rs asserts its properties).
    for (got, want) in [
        (plain.tuned.kp, 11.3358),
        (plain.tuned.kd, 3.0537),
        (plain.tuned.ki, 9.9999),
    ] {
        assert!((got - want).abs() < 5e-5, "{got} vs {want}");
    }
    // Today's worst settling time (1.826 s, tests/tuning/pitch.rs asserts < 5 s).
    let t = plain
        .tuned
        .worst_settling_time_s
        .expect("every step settles");
    assert!((t - 1.8255).abs() < 1e-3, "worst settling time {t} s");
}
