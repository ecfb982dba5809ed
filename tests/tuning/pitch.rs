//! `tune-gains`: robust settling-time-optimal gains (issue 4).

use crate::common;
use common::*;
use std::sync::OnceLock;
use towfish_opt::analysis::place;
use towfish_opt::tuning::{
    INFEASIBLE, Silent, TuneError, TuneReport, evaluate, infeasible_cost, scenario_cost, tune,
    tuning_scenarios,
};

/// The default tune of kim2020, on a 2-thread pool.
fn tuned() -> &'static TuneReport {
    static R: OnceLock<TuneReport> = OnceLock::new();
    R.get_or_init(|| run_tune(2))
}

fn run_tune(threads: usize) -> TuneReport {
    let p = kim2020();
    let mm = place(&p, None).unwrap().max_margin.design;
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .unwrap();
    pool.install(|| tune(&p, Some(mm), None, &Silent))
        .expect("tune")
}

#[test]
fn tuned_gains_settle_every_default_scenario_under_5_s_and_the_papers_settle_none() {
    let r = tuned();
    assert_eq!(
        r.scenario_count, 24,
        "3 designs x 2 speeds x 2 signs x 2 actuators"
    );
    assert_eq!(r.tuned.settled, 24);
    let worst = r.tuned.worst_settling_time_s.expect("all settled");
    assert!(worst < 5.0, "worst-case settling time {worst} s");
    assert_eq!(
        r.paper.settled, 0,
        "K_i = 0.01 is far too slow for 0.1 deg in 60 s"
    );
    assert!(r.paper.worst_settling_time_s.is_none());
    assert!(r.paper.worst_cost > r.tuned.worst_cost);
}

#[test]
fn tuned_gains_respect_the_bounds_and_the_damping_constraint() {
    let r = tuned();
    let spec = kim2020().tuning.unwrap();
    for (g, b) in [
        (r.tuned.kp, spec.kp),
        (r.tuned.kd, spec.kd),
        (r.tuned.ki, spec.ki),
    ] {
        assert!(b.lo <= g && g <= b.hi, "{g} outside [{}, {}]", b.lo, b.hi);
    }
    for s in &r.tuned.scenarios {
        assert_eq!(s.stable, Some(true), "{}", s.scenario);
        let z = s.damping_ratio.unwrap();
        assert!(
            z >= spec.min_damping_ratio - 1e-12,
            "{}: zeta {z}",
            s.scenario
        );
    }
}

#[test]
fn same_seed_gives_the_same_gains_bit_for_bit_with_1_and_2_threads() {
    let one = run_tune(1);
    let two = tuned();
    assert_eq!(one.tuned.kp.to_bits(), two.tuned.kp.to_bits());
    assert_eq!(one.tuned.kd.to_bits(), two.tuned.kd.to_bits());
    assert_eq!(one.tuned.ki.to_bits(), two.tuned.ki.to_bits());
    assert_eq!(one.simulations, two.simulations);
    assert_eq!(one.convergence, two.convergence);
}

#[test]
fn cost_ranks_unsettled_runs_after_settled_ones_and_orders_them() {
    let p = kim2020();
    let spec = p.tuning.clone().unwrap();
    let s = &tuning_scenarios(&p, &spec, Some(p.design_at(0.05, 0.03))).unwrap()[0];
    let ctl = |kp, kd, ki| towfish_opt::model::Controller {
        kp,
        kd,
        ki,
        anti_windup: false,
    };
    let band = 0.1f64.to_radians();
    let (settled, m) = scenario_cost(s, &ctl(10.0, 3.0, 10.0), band, f64::INFINITY).unwrap();
    assert!(m.unwrap().settling_time().is_some());
    let (slow, m_slow) = scenario_cost(s, &ctl(3.0, 5.0, 0.01), band, f64::INFINITY).unwrap();
    let (slower, m_slower) = scenario_cost(s, &ctl(3.0, 5.0, 0.002), band, f64::INFINITY).unwrap();
    assert!(
        m_slow.unwrap().settling_time().is_none() && m_slower.unwrap().settling_time().is_none()
    );
    // Unsettled: (horizon − t_d)(1 + tail deviation / band) > 60 s > any settled cost.
    assert!(
        settled < 5.0 && slow > 60.0 && slower > 60.0,
        "{settled} {slow} {slower}"
    );
    assert!(
        slower > slow,
        "the run ending further from settled ranks worse: {slower} vs {slow}"
    );
    // Early stopping returns a lower bound above the bar, never below it.
    let (pruned, none) = scenario_cost(s, &ctl(3.0, 5.0, 0.01), band, 2.0).unwrap();
    assert!(none.is_none() && pruned > 2.0 && pruned <= slow);
}

#[test]
fn constraint_violations_are_infeasible_not_a_tie() {
    let p = kim2020();
    let spec = p.tuning.clone().unwrap();
    let sc = tuning_scenarios(&p, &spec, Some(p.design_at(0.05, 0.03))).unwrap();
    let base = p.controller.clone();
    // Out of the box: worse than any in-box gains.
    let out = evaluate(&sc, &spec, &base, &[100.0, 3.0, 1.0], f64::INFINITY, 0);
    assert!(out.cost >= infeasible_cost(1, 0.0));
    // No derivative action, stiff integral: lightly damped (zeta < 0.3) → infeasible.
    let weak = evaluate(&sc, &spec, &base, &[1.0, 0.0, 10.0], f64::INFINITY, 0);
    assert!(
        weak.cost >= INFEASIBLE && weak.cost < infeasible_cost(1, 0.0),
        "cost {}",
        weak.cost
    );
    // The paper's gains are feasible (stable, overdamped) but settle nowhere.
    let paper = evaluate(&sc, &spec, &base, &[3.0, 5.0, 0.01], f64::INFINITY, 0);
    assert!(paper.feasible() && paper.cost > 60.0);
    assert!(weak.cost > paper.cost);
}

#[test]
fn statically_infeasible_scenarios_are_refused() {
    let mut p = kim2020();
    let spec = p.tuning.as_mut().unwrap();
    spec.points.push("f".into());
    let err = tuning_scenarios(&p, p.tuning.as_ref().unwrap(), None).unwrap_err();
    // include_max_margin needs the placement: given none, that is said first.
    assert!(matches!(err, TuneError::MissingMaxMargin));
    let err =
        tuning_scenarios(&p, p.tuning.as_ref().unwrap(), Some(p.design_at(0.0, 0.0))).unwrap_err();
    match err {
        TuneError::StaticallyInfeasible {
            scenario,
            margin_nm,
            ..
        } => {
            assert!(scenario.starts_with("f/slow/"), "{scenario}");
            assert!(margin_nm < 0.0);
        }
        other => panic!("{other:?}"),
    }
}

#[test]
fn cli_refuses_an_infeasible_scenario_set_with_exit_1() {
    let text = kim2020_edited("points = [\"c\", \"h\"]", "points = [\"c\", \"h\", \"f\"]");
    let (_d, path) = temp_problem(&text);
    let out = cli(&["tune-gains", path.to_str().unwrap(), "--quiet"]);
    assert_eq!(out.status.code(), Some(1), "{}", stderr(&out));
    assert!(
        stderr(&out).contains("statically infeasible"),
        "{}",
        stderr(&out)
    );
    assert!(stdout(&out).is_empty());
}

#[test]
fn cli_write_gains_writes_a_valid_copy_and_never_the_input() {
    let dir = tempfile::tempdir().unwrap();
    let out_path = dir.path().join("tuned.toml");
    let out = cli(&[
        "tune-gains",
        "--quiet",
        "--json",
        "--write-gains",
        out_path.to_str().unwrap(),
    ]);
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let written = towfish_opt::problem::load(&out_path).expect("a valid problem file");
    assert_eq!(written.controller.kp, v["tuned"]["kp"].as_f64().unwrap());
    assert_eq!(written.controller.ki, v["tuned"]["ki"].as_f64().unwrap());
    let text = std::fs::read_to_string(&out_path).unwrap();
    assert!(
        text.contains("# deg of elevator per deg of pitch error"),
        "comments kept"
    );
    // Pointing --write-gains at the problem file itself is refused before any work.
    let (_d, input) = temp_problem(towfish_opt::problem::KIM2020_TOML);
    let before = std::fs::read(&input).unwrap();
    let out = cli(&[
        "tune-gains",
        input.to_str().unwrap(),
        "--quiet",
        "--write-gains",
        input.to_str().unwrap(),
    ]);
    assert_eq!(out.status.code(), Some(2));
    assert!(
        stderr(&out).contains("--write-gains") && stderr(&out).contains("is the problem file"),
        "{}",
        stderr(&out)
    );
    assert_eq!(std::fs::read(&input).unwrap(), before);
}

#[test]
fn cli_write_gains_never_writes_the_input_through_a_link() {
    let (dir, input) = temp_problem(towfish_opt::problem::KIM2020_TOML);
    let before = std::fs::read(&input).unwrap();
    let link = dir.path().join("tuned.toml");
    std::os::unix::fs::symlink(&input, &link).unwrap();
    let out = cli(&[
        "tune-gains",
        input.to_str().unwrap(),
        "--quiet",
        "--write-gains",
        link.to_str().unwrap(),
    ]);
    assert_eq!(out.status.code(), Some(2), "{}", stderr(&out));
    assert!(
        stderr(&out).contains(&format!(
            "--write-gains {}: is the problem file",
            link.display()
        )),
        "{}",
        stderr(&out)
    );
    assert!(stdout(&out).is_empty(), "refused before any work");
    assert_eq!(std::fs::read(&input).unwrap(), before);
}

#[test]
fn cli_write_gains_without_problem_never_writes_the_builtin_source_file() {
    let repo_file = towfish_opt::paths::BUILTIN_PROBLEM_SOURCE;
    let before = std::fs::read(repo_file).unwrap();
    let out = cli(&["tune-gains", "--quiet", "--write-gains", repo_file]);
    let after = std::fs::read(repo_file).unwrap();
    if after != before {
        // Put the repository's file back before failing.
        std::fs::write(repo_file, &before).unwrap();
        panic!("tune-gains overwrote {repo_file}");
    }
    assert_eq!(out.status.code(), Some(2), "{}", stderr(&out));
    assert!(
        stderr(&out).contains("is the built-in problem's source file"),
        "{}",
        stderr(&out)
    );
}

#[test]
fn a_sustained_oscillation_is_infeasible_even_when_the_linear_loop_is_stable() {
    // K_p 60, K_d 5, K_i 5 with the 20 deg/s rate-limited actuator: the linearised loop is
    // stable (zeta ≈ 0.15) but the rate limit drives a large limit cycle.
    let p = kim2020();
    let spec = p.tuning.clone().unwrap();
    let sc = tuning_scenarios(&p, &spec, Some(p.design_at(0.05, 0.03))).unwrap();
    let s = &sc[1];
    assert!(s.name.ends_with("/realistic"), "{}", s.name);
    let ctl = towfish_opt::model::Controller {
        kp: 60.0,
        kd: 5.0,
        ki: 5.0,
        anti_windup: false,
    };
    assert!(
        towfish_opt::tuning::stability_violation(s, &ctl, 0.0) == 0.0,
        "linearly stable"
    );
    let (cost, m) = scenario_cost(s, &ctl, 0.1f64.to_radians(), f64::INFINITY).unwrap();
    assert!(m.unwrap().settling_time().is_none());
    assert!(cost >= INFEASIBLE, "oscillation ranked infeasible: {cost}");
}

#[test]
fn a_scenario_whose_starting_trim_is_infeasible_is_refused() {
    // At 2.0 m/s, (0.15, -0.093) needs 600.03 N·m of trim against a 574.46 N·m capacity,
    // although with the -50 N·m disturbance only 550 N·m: the run could never start from trim.
    let mut p = kim2020();
    p.points.push(towfish_opt::problem::NamedPoint {
        name: "z".into(),
        r_cx: 0.15,
        x_g: -0.093,
    });
    let spec = p.tuning.as_mut().unwrap();
    spec.points = vec!["z".into()];
    spec.include_max_margin = false;
    spec.conditions = vec!["fast".into()];
    spec.disturbances = vec![-50.0];
    match tuning_scenarios(&p, p.tuning.as_ref().unwrap(), None).unwrap_err() {
        TuneError::StaticallyInfeasible {
            scenario,
            what,
            margin_nm,
        } => {
            assert_eq!(scenario, "z/fast/-50/ideal");
            assert_eq!(what, "the trim it starts from");
            assert_close(
                "trim margin",
                margin_nm,
                574.464 - (2450.0 * 0.15 - 0.2 * 115.0 * (2.0f64 / 1.5).powi(2) + 2940.0 * 0.093),
                1e-6,
            );
        }
        other => panic!("{other:?}"),
    }
}

#[test]
fn a_tuning_horizon_off_the_step_grid_is_bad_input() {
    let text = kim2020_edited("seed = 2020", "seed = 2020\nhorizon_s = 60.005");
    let (_d, path) = temp_problem(&text);
    let out = cli(&["tune-gains", path.to_str().unwrap(), "--quiet"]);
    assert_eq!(out.status.code(), Some(2));
    assert!(
        stderr(&out).contains("tuning.horizon_s = 60.005: must be a whole number of steps"),
        "{}",
        stderr(&out)
    );
}

#[test]
fn infeasible_and_unsettled_costs_never_meet() {
    use towfish_opt::tuning::{UNSETTLED_MAX, infeasible_cost};
    // (UNSETTLED_MAX < INFEASIBLE is checked at compile time in the library.)
    // Small violations stay distinct from each other and above every feasible cost.
    assert!(infeasible_cost(0, 1e-9) > infeasible_cost(0, 0.0));
    assert!(infeasible_cost(0, 0.0) > UNSETTLED_MAX);
    assert!(infeasible_cost(0, f64::INFINITY) < infeasible_cost(1, 0.0));
}

/// Records the progress steps the search reports.
#[derive(Default)]
struct Steps(std::sync::Mutex<Vec<(&'static str, u64)>>);

impl towfish_opt::tuning::Progress for Steps {
    fn step(&self, phase: &'static str, step: u64, _best: f64) {
        self.0.lock().unwrap().push((phase, step));
    }
}

#[test]
fn progress_steps_never_pass_the_bars_length_and_end_at_it() {
    // A short search: 6 particles, 3 swarm iterations, 8 polish iterations (each of which
    // evaluates 1–5 candidates: counting candidates ran the bar past its end, 114/106).
    let text = kim2020_edited("particles = 24", "particles = 6")
        .replacen("iterations = 25", "iterations = 3", 1)
        .replacen("polish_iterations = 40", "polish_iterations = 8", 1);
    let p = towfish_opt::problem::parse(&text, "short.toml").unwrap();
    let spec = p.tuning.clone().unwrap();
    let total = towfish_opt::tuning::progress_steps(&spec);
    assert_eq!(total, 3 + 1 + 8);
    let steps = Steps::default();
    let report = towfish_opt::tuning::tune_problem(&p, None, &steps).expect("tune");
    let seen = steps.0.into_inner().unwrap();
    let swarm: Vec<u64> = seen
        .iter()
        .filter(|s| s.0 == "swarm")
        .map(|s| s.1)
        .collect();
    assert_eq!(swarm, [1, 2, 3, 4], "one step per swarm iteration");
    let polish: Vec<u64> = seen
        .iter()
        .filter(|s| s.0 == "polish")
        .map(|s| s.1)
        .collect();
    assert!(
        polish.len() as u64 > total - 4,
        "more polish evaluations ({}) than polish iterations: the old count overran",
        polish.len()
    );
    assert!(polish.windows(2).all(|w| w[0] <= w[1]), "{polish:?}");
    assert!(*polish.last().unwrap() <= total, "{polish:?} past {total}");
    assert_eq!(*polish.first().unwrap(), 5, "{polish:?}");
    assert!(report.evaluations > total);
}
