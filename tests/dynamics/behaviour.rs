//! Structured errors, translation-mode invariants, the actuator, anti-windup and the metrics.

use crate::common;
use common::*;
use towfish_opt::dynamics::*;
use towfish_opt::model::{Actuator, Controller};

#[test]
fn nan_gain_stops_the_run_with_a_non_finite_state_error() {
    let s = case_c().with_controller(Controller {
        kp: f64::NAN,
        kd: 5.0,
        ki: 0.01,
        anti_windup: false,
    });
    match simulate(&s.clone().with_integrator(Integrator::Rk4)) {
        Err(SimError::NonFinite { time, state }) => {
            assert!((time - 0.01).abs() < 1e-12, "stopped at {time}");
            assert!(state.q.is_nan() && state.theta.is_nan());
        }
        other => panic!("expected NonFinite, got {other:?}"),
    }
    // The adaptive integrator sees it before stepping: the rate is NaN at the finite start.
    match simulate(&s) {
        Err(SimError::NonFiniteRate { time, state }) => {
            assert_eq!(time, 0.0);
            assert!(state.q == 0.0 && state.theta == 0.0);
        }
        other => panic!("expected NonFiniteRate, got {other:?}"),
    }
}

#[test]
fn bad_grids_and_a_bare_rate_limit_are_rejected() {
    assert!(matches!(
        simulate(&case_c().with_dt(0.0)),
        Err(SimError::InvalidSetup { field: "dt", .. })
    ));
    assert!(matches!(
        simulate(&case_c().with_horizon(60.005)),
        Err(SimError::InvalidSetup {
            field: "horizon",
            ..
        })
    ));
    assert!(matches!(
        simulate(&case_c().with_output_interval(0.015)),
        Err(SimError::InvalidSetup {
            field: "output_interval",
            ..
        })
    ));
    let bare = Actuator {
        time_constant: None,
        rate_limit: Some(0.3),
    };
    assert_eq!(
        simulate(&case_c().with_actuator(bare)),
        Err(SimError::RateLimitWithoutLag { rate_limit: 0.3 })
    );
}

#[test]
fn held_mode_keeps_u_and_w_exactly_and_heave_keeps_u() {
    let tr = simulate(&case_c().with_disturbance(50.0, 0.0)).unwrap();
    assert!(tr.samples.iter().all(|s| s.u == 1.5 && s.w == 0.0));
    let tr = simulate(
        &case_c()
            .with_disturbance(50.0, 0.0)
            .with_mode(TranslationMode::Heave),
    )
    .unwrap();
    assert!(tr.samples.iter().all(|s| s.u == 1.5));
    assert!(tr.last().unwrap().w < -0.05, "heave drifts");
}

#[test]
fn disturbance_step_starts_exactly_at_its_time_off_the_grid() {
    let on = simulate(&case_c().with_disturbance(50.0, 5.0)).unwrap();
    let off = simulate(&case_c().with_disturbance(50.0, 5.005)).unwrap();
    let at = |tr: &Trajectory, t: f64| tr.at(t).unwrap().disturbance;
    assert_eq!((at(&on, 4.99), at(&on, 5.0)), (0.0, 50.0));
    assert_eq!((at(&off, 5.0), at(&off, 5.01)), (0.0, 50.0));
    // Half a step later: the responses differ but by far less than the step's effect.
    let d = (on.at(10.0).unwrap().theta - off.at(10.0).unwrap().theta).abs();
    assert!(d > 0.0 && d < 1e-5, "{d}");
}

#[test]
fn lag_actuator_respects_its_rate_limit() {
    let s = reference_setup("c_actuator");
    let s = SimSetup {
        output_interval: None,
        ..s
    };
    let tr = simulate(&s).unwrap();
    let max_rate = tr
        .samples
        .windows(2)
        .map(|w| (w[1].delta - w[0].delta).abs() / (w[1].t - w[0].t))
        .fold(0.0, f64::max);
    assert!(
        max_rate <= 20f64.to_radians() * (1.0 + 1e-9),
        "{} deg/s",
        max_rate.to_degrees()
    );
    assert!(
        max_rate >= 19.9f64.to_radians(),
        "the limit is reached: {} deg/s",
        max_rate.to_degrees()
    );
}

#[test]
fn anti_windup_freezes_the_integral_in_saturation() {
    let run = |aw: bool| {
        let gains = Controller {
            anti_windup: aw,
            ..paper().controller
        };
        let s = case_f()
            .with_disturbance(50.0, 0.0)
            .with_controller(gains)
            .with_horizon(1500.0);
        simulate(&s.with_output_interval(1.0)).unwrap()
    };
    let (wound, clamped) = (run(false), run(true));
    let cmd = |tr: &Trajectory| tr.last().unwrap().delta_cmd.to_degrees();
    assert!(cmd(&wound) < -45.0, "winds up: {}", cmd(&wound));
    assert!(
        cmd(&clamped) > -30.1 && cmd(&clamped) < -30.0,
        "clamped: {}",
        cmd(&clamped)
    );
    // Same stuck attitude either way: the elevator is pinned at −30°.
    let th = |tr: &Trajectory| tr.last().unwrap().theta.to_degrees();
    assert!((th(&wound) - th(&clamped)).abs() < 1e-3);
}

#[test]
fn paper_gains_do_not_settle_in_60s_and_say_so() {
    let m = simulate_metrics(
        &case_c().with_disturbance(50.0, 0.0),
        &MetricsSpec::default(),
    )
    .unwrap();
    assert_eq!(m.settling_time(), None);
    match m.settling {
        Settling::NotSettled {
            last_outside,
            tail_max_deviation,
        } => {
            assert_eq!(last_outside, 60.0);
            assert!(
                (tail_max_deviation.to_degrees() - 1.32).abs() < 0.01,
                "{}",
                tail_max_deviation.to_degrees()
            );
        }
        s => panic!("{s:?}"),
    }
    assert!(m.settling_cost() > 60.0);
    assert!((m.final_angle.to_degrees() - 1.2867).abs() < 1e-3);
    assert!((m.final_deflection.to_degrees() + 4.6585).abs() < 1e-3);
    assert_eq!(m.saturated_time, 0.0);
}

#[test]
fn stiff_gains_settle_and_the_fast_path_equals_the_stored_metrics() {
    let gains = Controller {
        kp: 20.0,
        kd: 6.0,
        ki: 0.5,
        anti_windup: false,
    };
    let s = case_c()
        .with_disturbance(50.0, 5.0)
        .with_controller(gains)
        .with_initial(InitialState::Trim);
    let spec = MetricsSpec::default();
    let fast = simulate_metrics(&s, &spec).unwrap();
    let tr = simulate(&s).unwrap();
    assert_eq!(evaluate(&tr, &s, &spec), fast);
    let ts = fast.settling_time().expect("settles");
    assert!(ts > 5.0 && ts < 60.0, "t_s = {ts}");
    let band = spec.band;
    assert!(
        tr.samples
            .iter()
            .filter(|x| x.t >= ts)
            .all(|x| x.theta.abs() <= band)
    );
    let before = tr.samples.iter().rev().find(|x| x.t < ts - 1e-9).unwrap();
    assert!(before.theta.abs() > band);
    assert!(fast.peak_deviation > band && fast.iae > 0.0 && fast.settling_cost() < 55.0);
    // The trim start is quiet before the disturbance.
    assert!(
        tr.samples
            .iter()
            .filter(|x| x.t < 5.0)
            .all(|x| x.theta.abs() < 1e-12)
    );
}
