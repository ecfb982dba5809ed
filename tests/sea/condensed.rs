//! The condensed cable (MODEL.md §10.1) against the full lumped-mass line: kim2020's design
//! (c) on 300 m in ss3–ss5, the paper's and a stiff sea-tuned gain set, ideal and realistic
//! (T_a 0.05 s, 20 °/s) actuators, each pair of runs on the same realisation.

use crate::common;

use towfish_opt::analysis::{cable_setup, ramp_of, ship_motion};
use towfish_opt::model::Controller;
use towfish_opt::sea::{HeaveTrack, ShipMotion};
use towfish_opt::seakeeping::{
    CONDENSED_TOLERANCE, CableRunSetup, CondensedCable, SeaMetrics, band_of, run_cable,
    run_condensed,
};

const HORIZON_S: f64 = 400.0;

/// The set-up of kim2020's `sea_<state>` scenario over 400 s, its condensed cable and track.
fn case(state: &str) -> (CableRunSetup, CondensedCable, HeaveTrack) {
    let p = common::kim2020();
    let s = p
        .scenarios
        .iter()
        .find(|s| s.name == format!("sea_{state}"))
        .unwrap();
    let mut setup = cable_setup(&p, s).unwrap();
    setup.sim.horizon = HORIZON_S;
    let (motion, _) = ship_motion(&p, s, setup.sim.speed);
    let ShipMotion::Irregular(r) = &motion else {
        panic!("a sea state")
    };
    let cable = CondensedCable::new(&setup, band_of(&r.omega_e, &r.amplitude).unwrap()).unwrap();
    let track = HeaveTrack::new(&motion, setup.sim.dt, HORIZON_S, ramp_of(setup.warmup));
    (setup, cable, track)
}

/// Both runs of `setup` with gains `gains` (none: the file's) and a realistic actuator or not.
fn both(
    (setup, cable, track): &(CableRunSetup, CondensedCable, HeaveTrack),
    gains: Option<(f64, f64, f64)>,
    realistic: bool,
) -> (SeaMetrics, SeaMetrics) {
    let mut s = setup.clone();
    if let Some((kp, kd, ki)) = gains {
        s.sim.controller = Controller {
            kp,
            kd,
            ki,
            ..s.sim.controller.clone()
        };
    }
    if realistic {
        s.sim.actuator.time_constant = Some(0.05);
        s.sim.actuator.rate_limit = Some(20f64.to_radians());
    }
    let full = run_cable(&s, &|t| track.at(t), &mut ()).unwrap();
    let fast = run_condensed(
        &s,
        cable,
        &|t| track.with_acceleration(t),
        CONDENSED_TOLERANCE,
        &mut (),
    )
    .unwrap();
    (full.metrics, fast.metrics)
}

fn close(what: &str, full: f64, fast: f64, rel: f64, abs: f64) {
    assert!(
        (full - fast).abs() <= rel * full.abs() || (full - fast).abs() <= abs,
        "{what}: lumped {full} vs condensed {fast} (tolerance {rel} relative or {abs})"
    );
}

/// MODEL.md §10.1's checks where the cable stays near its steady tow: pitch RMS, elevator-rate
/// RMS and saturated time within 2 % (or 0.02°, 0.02°/s, 0.5 s), max |θ − θ_d| within 3 %, the
/// towing point's tension range within 2 %.
fn agrees(full: &SeaMetrics, fast: &SeaMetrics) {
    let d = f64::to_degrees;
    close(
        "pitch RMS",
        d(full.pitch_rms),
        d(fast.pitch_rms),
        0.02,
        0.02,
    );
    close(
        "max |θ − θ_d|",
        d(full.pitch_max_deviation),
        d(fast.pitch_max_deviation),
        0.03,
        0.02,
    );
    close(
        "elevator rate RMS",
        d(full.elevator_rate_rms),
        d(fast.elevator_rate_rms),
        0.02,
        0.02,
    );
    close(
        "saturated time",
        full.saturated_time,
        fast.saturated_time,
        0.02,
        0.5,
    );
    close(
        "tension range",
        full.towfish_tension_max - full.towfish_tension_min,
        fast.towfish_tension_max - fast.towfish_tension_min,
        0.02,
        1.0,
    );
}

/// The sea-tuned gains of issue 26's report (stiff: they depart with the realistic actuator).
const STIFF: (f64, f64, f64) = (35.46, 20.32, 6.04);

#[test]
fn condensed_runs_match_the_lumped_line_in_ss3_and_ss4() {
    let ss3 = case("ss3");
    let ss4 = case("ss4");
    for (c, gains, realistic) in [
        (&ss3, None, false),
        (&ss3, Some(STIFF), true),
        (&ss4, None, false),
        (&ss4, None, true),
        (&ss4, Some(STIFF), true),
    ] {
        let (full, fast) = both(c, gains, realistic);
        agrees(&full, &fast);
    }
}

#[test]
fn the_departure_in_ss5_is_reproduced() {
    // The stiff gains with the realistic actuator: a rate-limited oscillation, the elevator
    // saturated most of the analysed time in both models.
    let (full, fast) = both(&case("ss5"), Some(STIFF), true);
    for m in [&full, &fast] {
        assert!(
            m.saturated_time > 0.5 * m.analysed && m.pitch_rms.to_degrees() > 10.0,
            "departed: saturated {} of {} s, pitch RMS {}°",
            m.saturated_time,
            m.analysed,
            m.pitch_rms.to_degrees()
        );
    }
    close(
        "departed pitch RMS",
        full.pitch_rms,
        fast.pitch_rms,
        0.05,
        0.0,
    );
}

#[test]
fn the_order_is_small_and_the_error_at_the_slow_modes_floor() {
    let (_, cable, _) = case("ss4");
    // kim2020's 40-segment line (156 states) keeps 14 slow modes; the fastest kept is well below
    // the axial modes (≥ 48 rad/s), which are stood in for.
    assert_eq!(cable.full_order, 156);
    assert!((10..=20).contains(&cable.order), "order {}", cable.order);
    assert!(
        cable.fastest_kept < 20.0,
        "fastest kept {}",
        cable.fastest_kept
    );
    // The error over 3× the highest encounter frequency is the floor the slow modes reach
    // (within 1 % of it), set by the axial modes' second-order terms at the band's top.
    assert!(cable.frequency_error <= cable.frequency_error_floor + 0.01);
    assert!(
        cable.frequency_error < 0.2,
        "error {}",
        cable.frequency_error
    );
}

#[test]
fn the_heave_acceleration_is_the_rate_s_derivative() {
    let (_, _, track) = case("ss4");
    for t in [61.003, 123.4567, 250.0] {
        let h = 1e-5;
        let (_, _, a) = track.with_acceleration(t);
        let fd = (track.at(t + h).1 - track.at(t - h).1) / (2.0 * h);
        assert!((a - fd).abs() <= 1e-6 * a.abs().max(1e-3), "ζ̈ {a} vs {fd}");
    }
}
