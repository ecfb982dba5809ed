//! The one gains-report type of both loops (issue 24) prints each loop's historical JSON
//! names, fields and order: the pitch rows without the roll-only fields, the roll rows with
//! `peak_heel_deg`, `final_heel_deg`, `roll_damping_ratio`, `roll_frequency_radps`,
//! `max_real_per_s`, and the roll report with `least_roll_damping_ratio`.

use std::marker::PhantomData;

use towfish_opt::tuning::{AngleLoop, GainsReport, Pitch, Roll, ScenarioPerformance, TuneError};

fn row<L>() -> ScenarioPerformance<L> {
    ScenarioPerformance {
        scenario: "c/slow/+20/ideal".into(),
        settling_time_s: Some(1.5),
        peak_deviation_deg: 2.25,
        final_deviation_deg: -0.5,
        saturated_time_s: 0.0,
        damping_ratio: Some(0.75),
        frequency_radps: Some(3.0),
        max_real_per_s: Some(-0.25),
        stable: Some(true),
        angle_loop: PhantomData,
    }
}

fn report<L: AngleLoop>() -> GainsReport<L> {
    let mut second = row::<L>();
    second.damping_ratio = Some(0.5);
    second.settling_time_s = Some(2.5);
    let runs = [Ok((1.5, row::<L>())), Ok((2.5, second))];
    GainsReport::collect(&[1.0, 2.0, 0.5], runs).unwrap()
}

#[test]
fn pitch_rows_print_the_pitch_names_and_no_roll_fields() {
    let json = serde_json::to_string(&row::<Pitch>()).unwrap();
    assert_eq!(
        json,
        r#"{"scenario":"c/slow/+20/ideal","settling_time_s":1.5,"peak_deviation_deg":2.25,"saturated_time_s":0.0,"damping_ratio":0.75,"stable":true}"#
    );
}

#[test]
fn roll_rows_print_the_heel_and_roll_mode_names_in_their_order() {
    let json = serde_json::to_string(&row::<Roll>()).unwrap();
    assert_eq!(
        json,
        r#"{"scenario":"c/slow/+20/ideal","settling_time_s":1.5,"peak_heel_deg":2.25,"final_heel_deg":-0.5,"saturated_time_s":0.0,"roll_damping_ratio":0.75,"roll_frequency_radps":3.0,"max_real_per_s":-0.25,"stable":true}"#
    );
}

#[test]
fn one_collect_gives_worst_cost_settling_and_least_damping_for_both_loops() {
    let (pitch, roll) = (report::<Pitch>(), report::<Roll>());
    for (worst, settled, least) in [
        (
            pitch.worst_cost,
            pitch.worst_settling_time_s,
            pitch.least_damping_ratio,
        ),
        (
            roll.worst_cost,
            roll.worst_settling_time_s,
            roll.least_damping_ratio,
        ),
    ] {
        assert_eq!(worst, 2.5);
        assert_eq!(settled, Some(2.5));
        assert_eq!(least, Some(0.5));
    }
    let pitch = serde_json::to_string(&pitch).unwrap();
    let roll = serde_json::to_string(&roll).unwrap();
    let head =
        r#"{"kp":1.0,"kd":2.0,"ki":0.5,"worst_cost":2.5,"worst_settling_time_s":2.5,"settled":2,"#;
    assert!(
        pitch.starts_with(&format!(r#"{head}"scenarios":[{{"#)),
        "{pitch}"
    );
    assert!(
        roll.starts_with(&format!(
            r#"{head}"least_roll_damping_ratio":0.5,"scenarios":[{{"#
        )),
        "{roll}"
    );
}

#[test]
fn a_failing_scenario_is_the_collect_answer() {
    let runs: Vec<Result<(f64, ScenarioPerformance<Roll>), TuneError>> =
        vec![Ok((1.0, row())), Err(TuneError::NoSpec)];
    assert!(matches!(
        GainsReport::collect(&[1.0, 1.0, 1.0], runs),
        Err(TuneError::NoSpec)
    ));
}
