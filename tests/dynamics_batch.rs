//! The batched path, `simulate_metrics_batch`, against the single path, `simulate_metrics`:
//! the same result for every setup, to the bit (metrics by `==`, errors by value, Display and
//! Debug), whatever the batch mixes (designs, speeds, gains, actuators, modes, foils,
//! horizons, disturbance times, failures, fixed-step runs) and whatever its length.

mod common;

use common::batch_setups::{PAPER, TUNED, max_margin_design, tuning_setups, varied_setups};
use common::random_setup::random_setups;
use towfish_opt::dynamics::{
    InitialState, Integrator, LANES, Metrics, MetricsSpec, SimError, SimSetup, State,
    simulate_metrics, simulate_metrics_batch,
};
use towfish_opt::model::Actuator;

/// Asserts the batch gives each setup what the single path gives; returns how many failed.
fn assert_batch_matches(setups: &[SimSetup], spec: &MetricsSpec) -> usize {
    let batch = simulate_metrics_batch(setups, spec);
    assert_eq!(batch.len(), setups.len());
    let mut failed = 0;
    for (i, (s, b)) in setups.iter().zip(&batch).enumerate() {
        let single = simulate_metrics(s, spec);
        assert_same(i, &single, b);
        failed += usize::from(single.is_err());
    }
    failed
}

/// `single` and `batched` are the same result: metrics equal (and printed alike, so −0 and
/// +0 differ), or the same error.
fn assert_same(i: usize, single: &Result<Metrics, SimError>, batched: &Result<Metrics, SimError>) {
    match (single, batched) {
        (Ok(a), Ok(b)) => {
            assert_eq!(a, b, "setup {i}");
            assert_eq!(format!("{a:?}"), format!("{b:?}"), "setup {i}");
        }
        (Err(a), Err(b)) => {
            assert_eq!(a.to_string(), b.to_string(), "setup {i}");
            assert_eq!(format!("{a:?}"), format!("{b:?}"), "setup {i}");
        }
        _ => panic!("setup {i}: single {single:?}, batched {batched:?}"),
    }
}

#[test]
fn eight_tuning_scenarios_match_the_single_path() {
    let p = common::kim2020();
    let design = max_margin_design(&p);
    for gains in [TUNED, PAPER] {
        let setups = tuning_setups(&p, design, gains);
        assert_eq!(setups.len(), 8);
        assert_eq!(assert_batch_matches(&setups, &MetricsSpec::default()), 0);
    }
}

#[test]
fn varied_designs_modes_actuators_and_foils_match_the_single_path() {
    let p = common::kim2020();
    let naca = common::kim2020_naca0018();
    let mut setups = varied_setups(&p, Some(&naca));
    // Not a whole number of lanes.
    setups.pop();
    assert_ne!(setups.len() % LANES, 0);
    assert_batch_matches(&setups, &MetricsSpec::default());
}

#[test]
fn random_setups_with_mixed_horizons_match_the_single_path() {
    let setups: Vec<SimSetup> = random_setups(11, 45).into_iter().map(|(_, s)| s).collect();
    let horizons: std::collections::BTreeSet<u64> =
        setups.iter().map(|s| s.horizon as u64).collect();
    assert!(horizons.len() > 10, "{horizons:?}");
    assert_batch_matches(&setups, &MetricsSpec::default());
    // Another measure, and fewer setups than lanes.
    let spec = MetricsSpec {
        band: 0.5f64.to_radians(),
        from: Some(2.0),
        tail: 5.0,
    };
    assert_batch_matches(&setups[..LANES - 1], &spec);
}

/// Runs that fail (before their first step, or diverging in it) between runs that do not,
/// and fixed-step runs (the single path): the same errors and metrics.
#[test]
fn failing_and_fixed_step_setups_match_the_single_path() {
    let p = common::kim2020();
    let good = tuning_setups(&p, max_margin_design(&p), TUNED);
    let mut bad_dt = good[0].clone();
    bad_dt.dt = -0.01;
    let mut rate_without_lag = good[1].clone();
    rate_without_lag.actuator = Actuator {
        time_constant: None,
        rate_limit: Some(0.3),
    };
    let mut no_integral = good[2].clone();
    no_integral.controller.ki = 0.0;
    // Quadratic pitch damping of the wrong sign (M_q is negative), from a pitch rate of 1 rad/s: q blows up in finite time.
    let mut diverging = good[3].clone().with_initial(InitialState::Given(State {
        u: good[3].speed,
        q: 1.0,
        ..State::default()
    }));
    diverging.vehicle.m_qq = 1e4;
    let mut nan_mass = good[4].clone();
    nan_mass.vehicle.inertia_y = f64::NAN;
    let rk4 = good[5].clone().with_integrator(Integrator::Rk4);
    let setups = vec![
        good[0].clone(),
        bad_dt,
        good[1].clone(),
        rate_without_lag,
        no_integral,
        good[2].clone(),
        diverging,
        rk4,
        nan_mass,
        good[3].clone(),
        good[4].clone().with_horizon(12.0),
    ];
    let failed = assert_batch_matches(&setups, &MetricsSpec::default());
    assert_eq!(failed, 5);
}

#[test]
fn an_empty_batch_is_empty() {
    assert!(simulate_metrics_batch(&[], &MetricsSpec::default()).is_empty());
}
