//! The batched path, `simulate_metrics_batch`, against the single path, `simulate_metrics`:
//! the same result for every setup, to the bit (metrics by `==`, errors by value, Display and
//! Debug), whatever the batch mixes (designs, speeds, gains, actuators, modes, foils,
//! horizons, disturbance times, failures, fixed-step runs) and whatever its length.

use crate::common;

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

/// The Dormand–Prince step over lanes is the scalar step lane by lane (bits of x, f, the
/// error and the dense output), for a dimension other than the dynamics' and lanes with their
/// own step sizes and tolerances, a NaN lane included (NaN for NaN).
#[test]
fn lane_step_is_the_scalar_step_in_every_lane() {
    use nalgebra::SVector;
    use towfish_opt::dopri::{step, step_lanes};
    use towfish_opt::lanes::Wide;
    type V = SVector<f64, 3>;
    let f = |y: &V| {
        V::new(
            y[1],
            -y[0].sin() - 0.3 * y[1],
            (y[0] * y[2]).exp() / (1.0 + y[1] * y[1]),
        )
    };
    let x0 = [
        V::new(0.3, -1.2, 0.1),
        V::new(-2.0, 0.5, 1e-3),
        V::new(1.0, f64::NAN, 0.0),
        V::new(0.0, 0.0, -0.0),
    ];
    let h = [0.1, 1e-3, 0.5, 2.0];
    let (rtol, atol) = ([1e-10, 1e-6, 1e-3, 1e-13], [1e-13, 1e-9, 1e-6, 1e-16]);
    let wide = |v: [V; 4]| -> [Wide<4>; 3] { std::array::from_fn(|i| Wide(v.map(|x| x[i]))) };
    let lanes = step_lanes(
        |y: &[Wide<4>; 3], k: &mut [Wide<4>; 3]| {
            for l in 0..4 {
                let kl = f(&V::from_fn(|i, _| y[i].0[l]));
                for i in 0..3 {
                    k[i].0[l] = kl[i];
                }
            }
        },
        &wide(x0),
        &wide(x0.map(|x| f(&x))),
        Wide(h),
        Wide(rtol),
        Wide(atol),
    );
    // Bits, except that a NaN is a NaN (which NaN the hardware gives depends on operand order).
    let canon = |x: f64| {
        if x.is_nan() {
            f64::NAN.to_bits()
        } else {
            x.to_bits()
        }
    };
    let bits = |v: V| v.map(canon);
    for l in 0..4 {
        let one = step(f, &x0[l], &f(&x0[l]), h[l], rtol[l], atol[l]);
        let lane = lanes.lane(l);
        assert_eq!(bits(one.x), bits(lane.x), "lane {l}");
        assert_eq!(bits(one.f), bits(lane.f), "lane {l}");
        assert_eq!(canon(one.error), canon(lane.error), "lane {l}");
        for s in [0.0, 0.17, 0.5, 0.93] {
            assert_eq!(bits(one.at(s)), bits(lane.at(s)), "lane {l} at {s}");
        }
    }
}
