//! Pitch-plane runs and the early ends of the adaptive driver (docs/MODEL.md, note N2, "Runs
//! that end early"). Issue 26's stiff gains with a rate-limited actuator (K_p 32.4, K_d 28.3, K_i
//! 8.1, T_a 0.041 s, 20 °/s) on kim2020's (c) with a 50 N·m step depart into a rate-limited
//! oscillation; in the pitch plane the rate limit's clip is continuous, so its switches are
//! plain crossings and the run goes to its horizon in a bounded number of steps (no such run
//! exhausted the budget: 2,300 random pitch-plane runs of kim2020, kim2020-naca0018 and
//! issue 26's r014 vehicle, rate limits 3–100 °/s, T_a 2–200 ms, found none). The early ends
//! themselves are pinned in six degrees of freedom (tests/six_dof/early_end.rs).

use crate::common::case_c;
use towfish_opt::dynamics::{
    Metrics, MetricsAccumulator, MetricsSpec, Recorder, Sample, Settling, SimSetup,
    TranslationMode, simulate_counting,
};
use towfish_opt::model::{Actuator, Controller};

/// (c) with a 50 N·m step from t = 0 (kim2020's c_dist50) under issue 26's stiff gains and a 41 ms, 20 °/s actuator,
/// over 60 s in `mode`.
fn stiff_rate_limited(mode: TranslationMode) -> SimSetup {
    let c = case_c();
    let controller = Controller {
        kp: 32.4,
        kd: 28.3,
        ki: 8.1,
        ..c.controller.clone()
    };
    c.with_mode(mode)
        .with_controller(controller)
        .with_actuator(Actuator {
            time_constant: Some(0.041),
            rate_limit: Some(20f64.to_radians()),
        })
        .with_disturbance(50.0, 0.0)
        .with_horizon(60.0)
}

/// The run's metrics, its grid samples and the Dormand–Prince steps it tried.
fn run(setup: &SimSetup) -> (Metrics, Vec<Sample>, usize) {
    let grid = setup.grid().unwrap();
    let mut obs = (
        MetricsAccumulator::new(setup, &MetricsSpec::default()),
        Recorder::<Sample>::new(grid.steps, 1),
    );
    let steps = simulate_counting(setup, &mut obs).expect("the run ends with an answer");
    (obs.0.finish(), obs.1.trajectory.samples, steps)
}

#[test]
fn stiff_gains_on_a_rate_limited_actuator_run_to_the_horizon_in_bounded_steps() {
    for mode in [TranslationMode::Heave, TranslationMode::Free] {
        let setup = stiff_rate_limited(mode);
        let (m, samples, steps) = run(&setup);
        assert!(
            matches!(m.settling, Settling::NotSettled { .. }),
            "{mode:?}: {:?}",
            m.settling
        );
        assert_eq!(m.horizon, 60.0, "{mode:?} runs to its horizon");
        // The departure into the rate-limited oscillation: saturated most of the run.
        assert!(m.saturated_time > 45.0, "{mode:?}: {} s", m.saturated_time);
        // The elevator moves at (within 0.1 % of) its rate limit over many grid steps.
        let lim = 20f64.to_radians();
        let at_rate = samples
            .windows(2)
            .filter(|w| ((w[1].delta - w[0].delta) / 0.01).abs() > 0.999 * lim)
            .count();
        assert!(
            at_rate > 1000,
            "{mode:?}: {at_rate} grid steps at the rate limit"
        );
        // About 3,400 steps for 6,000 grid steps: far inside the budget of 1,060,000.
        assert!(steps < 6_000, "{mode:?}: {steps} steps");
    }
}
