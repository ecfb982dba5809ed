//! `tune-gains --roll`: the roll gains tuned after the pitch gains, with them held (issue 15,
//! MODEL.md section 11). kim2020 with y_e = 0.35 m and a reduced roll swarm, so that a tune
//! takes a few seconds.

use crate::common;
use common::validation::{exits_2, rejected_with};
use common::*;
use std::sync::OnceLock;
use towfish_opt::model::{Controller, Lateral};
use towfish_opt::problem::Problem;
use towfish_opt::tuning::{RollTuneReport, Silent, TuneError, tune_roll};

/// kim2020 with the lateral data of MODEL.md §11 (y_e = 0.35 m) and a reduced roll swarm.
fn kim_roll(steps_nm: f64) -> Problem {
    let mut p = kim2020();
    p.lateral = Lateral::symmetric(&p.vehicle, &p.elevators, &p.water, p.tow.speed, 0.35);
    let roll = &mut p.tuning.as_mut().expect("[tuning]").roll;
    roll.disturbances = vec![steps_nm, -steps_nm];
    // The strict default (kim2020.toml relaxes it: see below).
    roll.loop_stable = true;
    roll.particles = 12;
    roll.iterations = 8;
    roll.polish_iterations = 20;
    p
}

/// [`kim_roll`] with 1.5 times the vertical fin area: every linearised loop stays stable
/// under roll control (with the default fins the heading mode does not; see below).
fn kim_roll_fins(steps_nm: f64) -> Problem {
    let mut p = kim_roll(steps_nm);
    p.lateral.fin_area *= 1.5;
    p
}

/// kim2020's tuned pitch gains (docs/cli.md, `tune-gains`).
fn pitch() -> Controller {
    Controller {
        kp: 11.3358,
        kd: 3.0537,
        ki: 9.9999,
        ..kim2020().controller
    }
}

fn run(p: &Problem, threads: usize) -> RollTuneReport {
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .unwrap();
    pool.install(|| tune_roll(p, &pitch(), 2020, &Silent))
        .expect("tune_roll")
}

/// The roll tune that settles: 1.5 × fins, ±15 N·m, on 2 threads.
fn settling() -> &'static RollTuneReport {
    static R: OnceLock<RollTuneReport> = OnceLock::new();
    R.get_or_init(|| run(&kim_roll_fins(15.0), 2))
}

#[test]
fn tuned_roll_gains_settle_every_scenario_and_the_papers_never_do() {
    let r = settling();
    assert_eq!(
        r.scenario_count, 24,
        "3 designs x 2 speeds x 2 rolling moments x 2 actuators"
    );
    assert!(r.feasible, "{:?}", r.violations);
    assert_eq!(r.tuned.settled, 24);
    let worst = r.tuned.worst_settling_time_s.expect("all settled");
    assert_close("worst roll settling time [s]", worst, 0.946, 0.05);
    // No roll control: the heel is held by the roll restoring alone and never returns.
    assert!(r.paper.controller().is_off());
    assert_eq!(r.paper.settled, 0);
    for s in &r.paper.scenarios {
        assert_close(&s.scenario, s.final_deviation_deg.abs(), 1.77, 0.05);
        assert_close(&s.scenario, s.peak_deviation_deg, 2.47, 0.01);
    }
    assert!(r.paper.worst_cost > 100.0 * r.tuned.worst_cost);
    for s in &r.tuned.scenarios {
        assert!(
            s.final_deviation_deg.abs() < 0.1,
            "{}: {}",
            s.scenario,
            s.final_deviation_deg
        );
    }
    // The peak heel falls from 2.47° to at most 1.73° (the rate-limited actuator at 1.2 m/s).
    let peak = r
        .tuned
        .scenarios
        .iter()
        .map(|s| s.peak_deviation_deg)
        .fold(0.0, f64::max);
    assert_close("worst tuned peak heel [deg]", peak, 1.727, 0.05);
}

#[test]
fn tuned_roll_gains_respect_the_box_the_stability_and_the_roll_damping_constraint() {
    let r = settling();
    let spec = kim_roll_fins(15.0).tuning.unwrap().roll;
    let t = &r.tuned;
    for (g, b) in [(t.kp, spec.kp), (t.kd, spec.kd), (t.ki, spec.ki)] {
        assert!(b.lo <= g && g <= b.hi, "{g} outside [{}, {}]", b.lo, b.hi);
    }
    assert_eq!(r.min_damping_ratio, 0.3, "defaults to min_damping_ratio");
    for s in &t.scenarios {
        assert_eq!(s.stable, Some(true), "{}", s.scenario);
        let z = s.damping_ratio.expect("a roll mode");
        assert!(z >= r.min_damping_ratio - 1e-12, "{}: ζ {z}", s.scenario);
    }
    let least = r.roll_mode_damping.expect("roll modes");
    assert_close("least roll-mode damping ratio", least, 0.385, 0.01);
    // The returned controller is the tuned gains.
    let c = t.controller();
    assert_eq!((c.kp, c.kd, c.ki), (t.kp, t.kd, t.ki));
    // The pitch gains were held.
    assert_eq!(
        (r.pitch.kp, r.pitch.kd, r.pitch.ki),
        (11.3358, 3.0537, 9.9999)
    );
}

#[test]
fn same_roll_tune_bytes_on_1_and_2_threads() {
    let one = serde_json::to_string(&run(&kim_roll_fins(15.0), 1)).unwrap();
    let two = serde_json::to_string(settling()).unwrap();
    assert_eq!(one, two);
}

/// With kim2020's own fins (s_v = 2 s) the heading mode (ψ and v; Re λ −0.013 to +0.0003 1/s
/// without roll control) is destabilised by any roll loop at 2 m/s, whatever its gains: the
/// roll tune finds no feasible gains and says which loops fail. `roll_loop_stable = false`
/// constrains the roll mode only, and then every scenario settles.
#[test]
fn default_fins_heading_mode_leaves_no_feasible_roll_gains_unless_only_roll_is_constrained() {
    let strict = run(&kim_roll(15.0), 2);
    assert!(!strict.feasible);
    assert!(
        strict
            .violations
            .iter()
            .any(|v| v.starts_with("c/fast/+15/ideal: the linearised loop is unstable")),
        "{:#?}",
        strict.violations
    );
    let mut p = kim_roll(15.0);
    p.tuning.as_mut().unwrap().roll.loop_stable = false;
    let relaxed = run(&p, 2);
    assert!(relaxed.feasible, "{:?}", relaxed.violations);
    assert_eq!(relaxed.tuned.settled, 24);
    assert!(
        relaxed
            .tuned
            .scenarios
            .iter()
            .any(|s| s.stable == Some(false))
    );
    for s in &relaxed.tuned.scenarios {
        let z = s.damping_ratio.expect("a roll mode");
        assert!(z >= 0.3 - 1e-12, "{}: ζ {z}", s.scenario);
    }
}

#[test]
fn elevators_without_lateral_offset_are_refused_naming_the_key() {
    let centred = bare_edited("lateral_offset_m = 0.35", "lateral_offset_m = 0.0");
    let p = towfish_opt::problem::parse(&centred, "p.toml").unwrap();
    assert_eq!(p.lateral.elevator_offset, 0.0);
    let e = tune_roll(&p, &pitch(), 1, &Silent).expect_err("no roll authority");
    assert!(matches!(e, TuneError::NoRollAuthority { .. }), "{e}");
    assert!(e.to_string().contains("elevators.lateral_offset_m"), "{e}");
    let (_c, centred_path) = temp_problem(&centred);
    exits_2(
        &[
            "tune-gains",
            centred_path.to_str().unwrap(),
            "--roll",
            "--quiet",
        ],
        &["elevators.lateral_offset_m"],
    );
    let (_d, path) =
        temp_problem(&centred.replacen("seed = 2020\n", "seed = 2020\nroll = true\n", 1));
    exits_2(
        &["tune-gains", path.to_str().unwrap(), "--json", "--quiet"],
        &["elevators.lateral_offset_m"],
    );
}

#[test]
fn roll_keys_take_their_defaults_and_bad_ones_are_refused_naming_the_key() {
    // kim2020.toml sets two roll keys; without them every key takes its default.
    let own = kim2020().tuning.unwrap().roll;
    assert_eq!(own.disturbances, [15.0, -15.0]);
    assert!(!own.loop_stable);
    let plain = kim2020_edited(
        "roll_disturbances_nm = [15.0, -15.0]\nroll_loop_stable = false\n",
        "",
    );
    let r = towfish_opt::problem::parse(&plain, "p.toml")
        .unwrap()
        .tuning
        .unwrap()
        .roll;
    assert!(!r.enabled, "off by default: the paper has no roll control");
    assert_eq!((r.kp.lo, r.kp.hi, r.kd.lo, r.kd.hi), (0.0, 10.0, 0.0, 5.0));
    assert_eq!((r.ki.lo, r.ki.hi), (0.05, 20.0));
    assert_eq!(r.disturbances, [20.0, -20.0]);
    assert_eq!(r.min_damping_ratio, 0.3);
    assert!(r.loop_stable);
    assert_eq!(
        (r.particles, r.iterations, r.polish_iterations),
        (24, 25, 40)
    );
    let with = |keys: &str| plain.replacen("seed = 2020\n", &format!("seed = 2020\n{keys}\n"), 1);
    for (keys, key, reason) in [
        (
            "roll_ki_range = [0.0, 5.0]",
            "tuning.roll_ki_range[0]",
            "must be > 0",
        ),
        (
            "roll_kp_range = [2.0, 2.0]",
            "tuning.roll_kp_range",
            "positive width",
        ),
        ("roll_kd_range = [-1.0, 5.0]", "tuning.roll_kd_range", ""),
        (
            "roll_disturbances_nm = []",
            "tuning.roll_disturbances_nm",
            "at least one",
        ),
        (
            "roll_disturbances_nm = [1e300]",
            "tuning.roll_disturbances_nm[0]",
            "",
        ),
        (
            "roll_min_damping_ratio = 1.5",
            "tuning.roll_min_damping_ratio",
            "",
        ),
        ("roll_particles = 1", "tuning.roll_particles", ""),
        ("roll_iterations = -1", "tuning.roll_iterations", ""),
        (
            "roll_polish_iterations = -1",
            "tuning.roll_polish_iterations",
            "",
        ),
    ] {
        rejected_with(&with(keys), key, reason);
    }
    let p = common::validation::parsed(&with(
        "roll = true\nroll_min_damping_ratio = 0.5\nroll_loop_stable = false",
    ));
    let r = p.tuning.unwrap().roll;
    assert!(r.enabled && !r.loop_stable);
    assert_eq!(r.min_damping_ratio, 0.5);
}

/// A small kim2020 for the CLI: one design, one condition, a reduced swarm.
fn small_problem_text(extra: &str) -> String {
    let text = kim2020_edited("include_max_margin = true ", "include_max_margin = false ")
        .replacen("points = [\"c\", \"h\"] ", "points = [\"c\"] ", 1)
        .replacen(
            "conditions = [\"slow\", \"fast\"] ",
            "conditions = [\"slow\"] ",
            1,
        )
        .replacen("particles = 24\n", "particles = 6\n", 1)
        .replacen("iterations = 25\n", "iterations = 3\n", 1)
        .replacen("polish_iterations = 40\n", "polish_iterations = 5\n", 1);
    text.replacen(
        "seed = 2020\n",
        &format!("seed = 2020\nroll_particles = 6\nroll_iterations = 3\nroll_polish_iterations = 5\n{extra}"),
        1,
    )
}

#[test]
fn tune_gains_json_has_a_null_roll_without_the_roll_tune() {
    let (_d, path) = temp_problem(&small_problem_text(""));
    let out = cli(&["tune-gains", path.to_str().unwrap(), "--json", "--quiet"]);
    let v: serde_json::Value = serde_json::from_str(&stdout(&out)).expect("JSON");
    assert!(v.get("roll").is_some_and(|r| r.is_null()), "{v}");
}

/// Needs `[elevators] lateral_offset_m` (the lateral file keys, another branch): until then no
/// problem file gives the elevators roll authority.
#[test]
fn tune_gains_roll_json_has_the_roll_tune_and_keeps_the_pitch_answer() {
    let text = small_problem_text("");
    assert!(text.contains("lateral_offset_m = 0.35"));
    let (_d, path) = temp_problem(&text);
    let p = path.to_str().unwrap();
    let plain = cli(&["tune-gains", p, "--json", "--quiet"]);
    let rolled = cli(&[
        "tune-gains",
        p,
        "--roll",
        "--json",
        "--quiet",
        "--threads",
        "2",
    ]);
    let a: serde_json::Value = serde_json::from_str(&stdout(&plain)).expect("JSON");
    let b: serde_json::Value = serde_json::from_str(&stdout(&rolled)).expect("JSON");
    assert_eq!(a["tuned"], b["tuned"], "the pitch answer is unchanged");
    let roll = &b["roll"];
    assert_eq!(
        roll["scenario_count"], 4,
        "c × slow × ±20 N·m × 2 actuators"
    );
    assert!(roll["paper"]["worst_settling_time_s"].is_null());
    assert!(roll["tuned"]["kp"].is_number());
    let one = cli(&[
        "tune-gains",
        p,
        "--roll",
        "--json",
        "--quiet",
        "--threads",
        "1",
    ]);
    assert_eq!(
        stdout(&one),
        stdout(&rolled),
        "same bytes on 1 and 2 threads"
    );
}
