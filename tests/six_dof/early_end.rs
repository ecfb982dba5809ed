//! Runs that once exhausted the adaptive driver's step budget (exit 3, "too stiff") end early
//! with an answer (docs/MODEL.md, note N2, "Runs that end early"): r014 of issue 26
//! (tests/data/chatter_6dof.toml) departs — the towfish turned about, u ≤ 0 under a forward tow — and a slide of
//! one elevator's command on its limit under the clamp, which no 6-DOF regime holds, ends as
//! switch chatter. Both in a bounded number of steps, both infeasible to the roll tuner.

use crate::common;
use towfish_opt::analysis::{RunOptions, run_six_dof_scenario, six_dof_setup_of};
use towfish_opt::dynamics::{MetricsSpec, PILED_SWITCHES, Recorder, Settling, SettlingStatus};
use towfish_opt::model::Actuator;
use towfish_opt::problem::{Problem, load};
use towfish_opt::six_dof::{
    Metrics6, MetricsAccumulator6, Sample6, SixDofSetup, simulate6_counting,
};
use towfish_opt::tuning::{INFEASIBLE, RollScenario, roll_scenario_cost};

fn r014() -> Problem {
    let path = format!(
        "{}/tests/data/chatter_6dof.toml",
        env!("CARGO_MANIFEST_DIR")
    );
    load(std::path::Path::new(&path)).expect("tests/data/chatter_6dof.toml loads")
}

fn r014_setup(p: &Problem) -> SixDofSetup {
    six_dof_setup_of(p, p.scenario("r014").expect("the file's scenario"))
}

/// r014 with the pitch gains (6.35, 21.93, 1.36), anti-windup on and a 10 ms, 50 °/s
/// actuator: the roll PID on, the left elevator's command slides on −δ_max at t = 13.01 s
/// with the pitch integral flipping between clamped and running at every switch.
fn sliding_one_elevator(p: &Problem) -> SixDofSetup {
    let mut s = r014_setup(p);
    let c = &mut s.base.controller;
    (c.kp, c.kd, c.ki, c.anti_windup) = (6.35, 21.93, 1.36, true);
    s.base.actuator = Actuator {
        time_constant: Some(0.01),
        rate_limit: Some(50f64.to_radians()),
    };
    s.base.horizon = 60.0;
    s
}

/// The run's metrics, stored samples (every grid step) and Dormand–Prince steps tried.
fn run(setup: &SixDofSetup) -> (Metrics6, Vec<Sample6>, usize) {
    let grid = setup.base.grid().unwrap();
    let mut obs = (
        MetricsAccumulator6::new(setup, &MetricsSpec::default()),
        Recorder::<Sample6>::new(grid.steps, 1),
    );
    let steps = simulate6_counting(setup, &mut obs).expect("the run ends with an answer");
    (obs.0.finish(), obs.1.trajectory.samples, steps)
}

#[test]
fn r014_departs_backwards_at_32_3_s_in_a_few_thousand_steps() {
    let p = r014();
    let setup = r014_setup(&p);
    let (m, samples, steps) = run(&setup);
    let Settling::Departed { time } = m.pitch.settling else {
        panic!("r014 should depart, got {:?}", m.pitch.settling);
    };
    assert!((time - 32.32).abs() < 0.02, "departed at {time} s");
    assert_eq!(m.roll.settling, Settling::Departed { time });
    // The budget for its 39 s is 1,039,000 steps, all spent by 34.9 s before: now < 1 %.
    assert!(steps < 7_000, "{steps} steps");
    // Why: u fell through zero with the yaw run away past 100°, the elevators pinned.
    let last = samples.last().unwrap();
    assert!(
        (last.t - time).abs() <= setup.base.dt + 1e-12,
        "last sample {}",
        last.t
    );
    assert!(last.nu[0].abs() < 0.01, "u = {} m/s at the end", last.nu[0]);
    assert!(
        last.angles[2].to_degrees() < -100.0,
        "ψ = {}°",
        last.angles[2].to_degrees()
    );
    let early = samples.iter().find(|s| s.t >= 30.0).unwrap();
    assert!(early.nu[0] > 0.5, "u = {} m/s at 30 s", early.nu[0]);
    let dm = setup.base.elevators.delta_max;
    assert!((last.delta[0] + dm).abs() < 1e-6 && (last.delta[1] + dm).abs() < 1e-6);
}

#[test]
fn simulate_reports_r014_as_departed_with_its_end_time() {
    let p = r014();
    let opts = RunOptions {
        band: 0.1f64.to_radians(),
        sample_interval: None,
        integrator: Default::default(),
    };
    let r = run_six_dof_scenario(&p, p.scenario("r014").unwrap(), &opts).unwrap();
    assert_eq!(r.metrics.settling_status, SettlingStatus::Departed);
    assert_eq!(r.roll.settling_status, SettlingStatus::Departed);
    let ended = r.metrics.ended_s.expect("an end time");
    assert!((ended - 32.32).abs() < 0.02, "ended at {ended} s");
    assert_eq!(r.metrics.settling_time_s, None);
}

#[test]
fn one_elevator_sliding_on_its_limit_ends_as_switch_chatter_at_13_s() {
    let p = r014();
    let setup = sliding_one_elevator(&p);
    let (m, _, steps) = run(&setup);
    let Settling::SwitchChatter { time, switches } = m.pitch.settling else {
        panic!(
            "should end on piled-up switches, got {:?}",
            m.pitch.settling
        );
    };
    assert!((time - 13.009).abs() < 0.005, "ended at {time} s");
    assert_eq!(switches, PILED_SWITCHES + 1);
    assert_eq!(
        m.pitch.horizon,
        (time / setup.base.dt).floor() * setup.base.dt
    );
    // Each switch is one trial; before, the pile took the whole budget (1,059,001 steps).
    assert!(steps < 6_000, "{steps} steps");
}

#[test]
fn the_roll_tuner_ranks_departed_and_chattering_runs_infeasible() {
    let p = r014();
    for setup in [r014_setup(&p), sliding_one_elevator(&p)] {
        let roll = setup.lateral.roll;
        let s = RollScenario {
            name: "r014".into(),
            setup,
        };
        let (cost, m) = roll_scenario_cost(&s, roll, 0.1f64.to_radians(), f64::INFINITY)
            .expect("a departure is an answer, not an error");
        assert!(cost >= INFEASIBLE, "cost {cost}");
        assert!(m.unwrap().settling.ended_early().is_some());
    }
}

#[test]
fn simulate_prints_r014_departed_and_exits_0() {
    let path = format!(
        "{}/tests/data/chatter_6dof.toml",
        env!("CARGO_MANIFEST_DIR")
    );
    let out = common::cli(&["simulate", &path, "--scenario", "r014"]);
    assert_eq!(out.status.code(), Some(0), "{}", common::stderr(&out));
    let table = common::stdout(&out);
    assert!(table.contains("departed at 32.32 s"), "{table}");
    let json = common::cli(&["simulate", &path, "--scenario", "r014", "--json"]);
    let v: serde_json::Value = serde_json::from_slice(&json.stdout).unwrap();
    let m = &v["six_dof_runs"][0]["metrics"];
    assert_eq!(m["settling_status"], "departed");
    assert!((m["ended_s"].as_f64().unwrap() - 32.32).abs() < 0.01, "{m}");
}
