//! The trim initial state is an equilibrium of every translation mode, and the trim errors.

use crate::common;
use common::*;
use towfish_opt::dynamics::*;
use towfish_opt::model::Controller;

/// Largest |θ − θ_d| (rad) and |w − w₀| (m/s) over a 60 s run from trim, no disturbance.
fn drift(s: SimSetup) -> (f64, f64) {
    let tr = simulate(&s.with_initial(InitialState::Trim)).expect("runs");
    let w0 = tr.samples[0].w;
    let th = tr
        .samples
        .iter()
        .map(|x| (x.theta - tr.samples[0].theta).abs())
        .fold(0.0, f64::max);
    let w = tr
        .samples
        .iter()
        .map(|x| (x.w - w0).abs())
        .fold(0.0, f64::max);
    (th, w)
}

/// Case (c) at the "pitch_up" condition (θ_d = 3°) of the paper's envelope.
fn pitch_up() -> SimSetup {
    let p = paper();
    let cond = p.envelope.iter().find(|c| c.name == "pitch_up").unwrap();
    SimSetup::new(&p, cond, p.design_at(0.05, 0.03))
}

#[test]
fn trim_stays_in_equilibrium_in_held_mode() {
    for s in [case_c(), case_f(), pitch_up()] {
        let (th, _) = drift(s);
        assert!(th < 1e-9, "theta drift {th} rad");
    }
}

#[test]
fn trim_stays_in_equilibrium_in_heave_and_free_modes() {
    for mode in [TranslationMode::Heave, TranslationMode::Free] {
        for s in [case_c(), pitch_up()] {
            let (th, w) = drift(s.with_mode(mode));
            assert!(
                th < 1e-9 && w < 1e-9,
                "{mode:?}: theta drift {th} rad, w drift {w} m/s"
            );
        }
    }
}

#[test]
fn held_trim_is_the_static_balance() {
    let s = case_c();
    let t = trim_state(&s, 0.0).unwrap();
    let want = s.balance(0.0).trim_elevator_angle(&s.design);
    assert_eq!(t.delta, want);
    assert!((t.e_i - want / s.controller.ki).abs() < 1e-15);
    assert_eq!((t.u, t.w, t.q, t.theta), (1.5, 0.0, 0.0, 0.0));
    // Table 3 (c): M_trim = 11.30 N·m → δ_trim = −11.30/617.14 rad ≈ −1.049°.
    assert!(
        (t.delta.to_degrees() + 1.049).abs() < 1e-3,
        "{}",
        t.delta.to_degrees()
    );
}

#[test]
fn heave_trim_drifts_down_at_steady_w_and_free_trim_speeds_up() {
    let h = trim_state(&case_c().with_mode(TranslationMode::Heave), 50.0).unwrap();
    // MODEL.md section 5 quotes w ≈ −0.07 m/s at (c) with 50 N·m: the reference run has
    // w(60 s) = −0.0684 m/s and is still creeping down; the steady state is −0.0790 m/s.
    assert!((h.w + 0.0790).abs() < 5e-4, "w = {}", h.w);
    let f = trim_state(&case_c().with_mode(TranslationMode::Free), 0.0).unwrap();
    assert!(f.u > 1.6 && f.u < 1.66, "u = {}", f.u);
}

#[test]
fn trim_errors_are_structured() {
    let no_ki = case_c().with_controller(Controller {
        kp: 3.0,
        kd: 5.0,
        ki: 0.0,
        anti_windup: false,
    });
    assert_eq!(
        trim_state(&no_ki, 0.0),
        Err(SimError::TrimWithoutIntegral { ki: 0.0 })
    );
    match trim_state(&case_f(), 50.0) {
        Err(SimError::TrimInfeasible {
            delta_trim,
            delta_max,
        }) => {
            assert!(delta_trim > delta_max && (delta_max.to_degrees() - 30.0).abs() < 1e-12)
        }
        other => panic!("expected TrimInfeasible, got {other:?}"),
    }
}
