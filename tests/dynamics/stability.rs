//! The linearised closed loop (faer eigenvalues) against small-perturbation nonlinear runs.

use crate::common;
use common::*;
use towfish_opt::dynamics::*;
use towfish_opt::model::Controller;

/// Trim of `s` with θ and q perturbed, as a given initial state.
fn perturbed(s: SimSetup, d_theta: f64, d_q: f64) -> SimSetup {
    let mut x = trim_state(&s, 0.0).unwrap();
    x.theta += d_theta;
    x.q += d_q;
    s.with_initial(InitialState::Given(x))
}

#[test]
fn paper_gains_are_stable_with_a_slow_integral_mode_matching_the_nonlinear_decay() {
    let s = case_c();
    let st = analyse_stability(&s).unwrap();
    assert!(st.stable);
    assert_eq!(st.states, ["q", "theta", "e_i"]);
    // Paper gains: three real modes, the slowest the integral (≈ −0.00264 /s).
    assert!(st.modes.iter().all(|m| m.im == 0.0));
    assert!((st.decay_rate - 0.002639).abs() < 1e-6, "{}", st.decay_rate);
    // Nonlinear: θ perturbed by 0.01°, the fast modes are gone after 100 s.
    let tr = simulate(&perturbed(s, 0.01f64.to_radians(), 0.0).with_horizon(300.0)).unwrap();
    let (a, b) = (tr.at(100.0).unwrap().theta, tr.at(300.0).unwrap().theta);
    let measured = -(b / a).ln() / 200.0;
    println!(
        "slow decay: linear {} /s, nonlinear {measured} /s",
        st.decay_rate
    );
    assert!(
        (measured / st.decay_rate - 1.0).abs() < 1e-5,
        "measured {measured}"
    );
}

#[test]
fn oscillatory_gains_match_nonlinear_frequency_and_decay() {
    let gains = Controller {
        kp: 20.0,
        kd: 1.0,
        ki: 0.001,
        anti_windup: false,
    };
    let s = case_c().with_controller(gains);
    let st = analyse_stability(&s).unwrap();
    let osc = st.least_damped;
    assert!(st.stable && osc.im.abs() > 1.0, "{osc:?}");
    // q kicked by 0.01°/s; q is free of the slow integral mode's offset.
    let tr = simulate(&perturbed(s, 0.0, 0.01f64.to_radians()).with_horizon(6.0)).unwrap();
    let q: Vec<(f64, f64)> = tr.samples.iter().map(|x| (x.t, x.q)).collect();
    // Zero crossings (linear interpolation) give the damped frequency.
    let crossings: Vec<f64> = q
        .windows(2)
        .filter(|w| w[0].1 * w[1].1 < 0.0)
        .map(|w| w[0].0 + (w[1].0 - w[0].0) * w[0].1 / (w[0].1 - w[1].1))
        .collect();
    let n = crossings.len().min(8);
    let omega = std::f64::consts::PI * (n - 1) as f64 / (crossings[n - 1] - crossings[0]);
    // Extremes (parabolic refinement) are half a period apart; their ratio gives the decay.
    let peaks: Vec<(f64, f64)> = q
        .windows(3)
        .filter(|w| w[1].1.abs() > w[0].1.abs() && w[1].1.abs() >= w[2].1.abs())
        .map(|w| {
            let (y0, y1, y2) = (w[0].1.abs(), w[1].1.abs(), w[2].1.abs());
            let h = w[1].0 - w[0].0;
            let off = 0.5 * (y0 - y2) / (y0 - 2.0 * y1 + y2);
            (w[1].0 + off * h, y1 - 0.25 * (y0 - y2) * off)
        })
        .collect();
    let (p0, p1) = (peaks[1], peaks[5]);
    let decay = -(p1.1 / p0.1).ln() / (p1.0 - p0.0);
    println!(
        "linear: decay {} /s, omega_d {} rad/s; nonlinear: decay {decay} /s, omega_d {omega} rad/s",
        osc.decay_rate,
        osc.im.abs()
    );
    assert!((omega / osc.im.abs() - 1.0).abs() < 1e-4, "omega {omega}");
    assert!((decay / osc.decay_rate - 1.0).abs() < 1e-4, "decay {decay}");
    assert!((osc.damping_ratio - osc.decay_rate / osc.natural_frequency).abs() < 1e-12);
}

#[test]
fn heave_free_and_lag_actuator_add_their_states() {
    let h = analyse_stability(&case_c().with_mode(TranslationMode::Heave)).unwrap();
    assert_eq!(h.states, ["w", "q", "theta", "e_i"]);
    let f = analyse_stability(&case_c().with_mode(TranslationMode::Free)).unwrap();
    assert_eq!(f.states, ["u", "w", "q", "theta", "e_i"]);
    let a = analyse_stability(&reference_setup("c_actuator")).unwrap();
    assert_eq!(a.states, ["q", "theta", "e_i", "delta"]);
    assert!(h.stable && f.stable && a.stable);
}

#[test]
fn saturated_trim_cannot_be_linearised() {
    assert!(matches!(
        analyse_stability_at(&case_f(), 50.0),
        Err(SimError::TrimInfeasible { .. })
    ));
}
