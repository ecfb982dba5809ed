//! The sea objective's `[tuning]` keys (issue #11, MODEL.md section 10): `objective`, the sea
//! states, the cable out at each tuning condition and the constraints, read with their
//! defaults and refused with messages naming the key and the reason (in-process and through
//! `tune-gains`, exit 2).

use crate::common;
use common::validation::{exits_2, parsed as ok, rejected_with};
use common::*;
use towfish_opt::model::{Objective, SeaTuningSpec};
use towfish_opt::problem::{self, ProblemError};

/// kim2020 with these keys added to `[tuning]`.
fn with_tuning(keys: &str) -> String {
    tuning_of(&kim2020_bare(), keys)
}

/// kim2020 up to the comment that starts `from` (what follows is dropped).
fn kim2020_before(from: &str) -> String {
    let t = problem::KIM2020_TOML;
    without_sea_keys(&t[..t.find(from).expect("fixture cut")])
}

/// `text` without kim2020's own sea keys in `[tuning]`.
fn without_sea_keys(text: &str) -> String {
    let mut t = text.to_string();
    for k in KIM2020_SEA_KEYS {
        t = t.replacen(k, "", 1);
    }
    t
}

/// kim2020 without its cable runs (its sea states and `[cable]`, with EA, stay).
fn without_cable_runs() -> String {
    kim2020_before("# The towfish on the dynamic cable")
}

/// kim2020 without its sea states and cable runs (its `[cable]`, with EA, stays).
fn without_sea_states() -> String {
    kim2020_before("# Sea states at the ship")
}

/// kim2020 without `[cable]`, its sea states and cable runs.
fn without_cable() -> String {
    kim2020_before("# The tow cable")
}

/// kim2020's own sea keys in `[tuning]`.
const KIM2020_SEA_KEYS: [&str; 3] = [
    "sea_states = [\"ss3\", \"ss4\"]\n",
    "max_settling_s = 5.0\n",
    "check_horizon_s = 400.0\n",
];

/// `text` without kim2020's own sea keys, with these keys added to its `[tuning]`.
fn tuning_of(text: &str, keys: &str) -> String {
    assert!(text.contains("seed = 2020"), "fixture edit");
    without_sea_keys(text).replacen("seed = 2020", &format!("seed = 2020\n{keys}"), 1)
}

/// The sea set of a problem that must have one.
#[track_caller]
fn sea_of(text: &str) -> SeaTuningSpec {
    ok(text).tuning.unwrap().sea.expect("a sea set")
}

#[test]
fn kim2020_tunes_for_settling_with_a_sea_set_of_its_three_sea_states_on_300_m() {
    let t = kim2020().tuning.unwrap();
    assert_eq!(t.objective, Objective::Settling);
    assert_eq!(t.objective.name(), "settling");
    assert_eq!(t.conditions, ["slow", "fast"]);
    let sea = t.sea.expect("kim2020 has sea states and an elastic cable");
    // Two of its three sea states, as its [tuning] says.
    assert_eq!(sea.sea_states, ["ss3", "ss4"]);
    // Neither condition gives a cable of its own: both take [cable] length_m.
    assert_eq!(sea.cable_lengths, [300.0, 300.0]);
    assert_eq!(sea.segments, 40);
    assert_eq!(sea.max_settling, 5.0);
    assert_eq!(sea.max_elevator_rate_rms, None);
    assert_eq!((sea.check_horizon, sea.check_warmup), (400.0, 60.0));
    // The defaults, without kim2020's own sea keys.
    let d = sea_of(&with_tuning(""));
    assert_eq!(d.sea_states, ["ss3", "ss4", "ss5"]);
    assert_eq!(
        (d.check_horizon, d.check_warmup, d.max_settling),
        (600.0, 60.0, 5.0)
    );
}

#[test]
fn the_sea_keys_are_stored_in_si() {
    let t = ok(&with_tuning(
        "objective = \"sea\"\nsea_states = [\"ss5\", \"ss4\"]\ncable_length_m = 250.0\n\
         segments = 20\nmax_settling_s = 8.0\nmax_elevator_rate_rms_degps = 10.0\n\
         check_horizon_s = 300.0\ncheck_warmup_s = 30.0",
    ))
    .tuning
    .unwrap();
    assert_eq!(t.objective, Objective::Sea);
    assert_eq!(t.objective.name(), "sea");
    let sea = t.sea.unwrap();
    assert_eq!(sea.sea_states, ["ss5", "ss4"]);
    assert_eq!(sea.cable_lengths, [250.0, 250.0]);
    assert_eq!((sea.segments, sea.max_settling), (20, 8.0));
    let rate = sea.max_elevator_rate_rms.expect("a rate limit");
    assert_close("10 deg/s in rad/s", rate, 10.0f64.to_radians(), 1e-15);
    assert_eq!((sea.check_horizon, sea.check_warmup), (300.0, 30.0));
    let t = ok(&with_tuning("objective = \"settling\"")).tuning.unwrap();
    assert_eq!(t.objective, Objective::Settling);
}

#[test]
fn a_condition_towing_at_a_depth_brings_its_own_cable_length() {
    let text = kim2020_edited("speed_mps = 1.2", "speed_mps = 1.2\ndepth_m = 100.0");
    let p = ok(&text);
    let slow = p.envelope.iter().find(|k| k.name == "slow").unwrap();
    let length = slow.cable.as_ref().unwrap().length;
    assert!(length > 100.0 && length != 300.0, "{length}");
    assert_eq!(
        p.tuning.unwrap().sea.unwrap().cable_lengths,
        [length, 300.0]
    );
    // tuning.cable_length_m overrides both, and must span the depth.
    assert_eq!(
        sea_of(&tuning_of(&text, "cable_length_m = 150.0")).cable_lengths,
        [150.0, 150.0]
    );
    rejected_with(
        &tuning_of(&text, "cable_length_m = 80.0"),
        "tuning.cable_length_m = 80",
        "is shorter than the depth it must span: condition \"slow\" tows at depth_m = 100.000 m",
    );
}

#[test]
fn a_problem_without_sea_states_has_no_sea_set_and_refuses_the_sea_objective() {
    for text in [without_sea_states(), without_cable()] {
        let t = ok(&text).tuning.unwrap();
        assert_eq!((t.objective, t.sea), (Objective::Settling, None));
    }
    let no_ea = without_cable_runs().replacen("axial_stiffness_n = 2.0e7", "", 1);
    let no_length = without_cable_runs().replacen("length_m = 300.0 ", "", 1);
    for text in [&no_ea, &no_length] {
        assert_eq!(ok(text).tuning.unwrap().sea, None);
    }
    let sea = |text: &str| tuning_of(text, "objective = \"sea\"");
    rejected_with(
        &sea(&without_sea_states()),
        "tuning.objective = \"sea\"",
        "needs at least one [[sea_state]]",
    );
    rejected_with(
        &sea(&without_cable()),
        "tuning.objective = \"sea\"",
        "needs at least one [[sea_state]]",
    );
    rejected_with(
        &sea(&no_ea),
        "tuning.objective = \"sea\"",
        "needs [cable] axial_stiffness_n (EA, N)",
    );
    rejected_with(
        &sea(&no_length),
        "tuning.objective = \"sea\"",
        "needs cable_length_m here or length_m in [cable]: condition \"slow\" gives no cable length",
    );
    // With the length in [tuning], the sea set is built again.
    let t = ok(&tuning_of(
        &no_length,
        "objective = \"sea\"\ncable_length_m = 300.0",
    ))
    .tuning
    .unwrap();
    assert_eq!(t.objective, Objective::Sea);
    assert_eq!(t.sea.unwrap().cable_lengths, [300.0, 300.0]);
}

#[test]
fn sea_keys_without_a_sea_set_are_ignored_by_the_settling_objective() {
    for text in [
        tuning_of(&without_sea_states(), "segments = 20"),
        tuning_of(&without_cable(), "sea_states = [\"ss4\"]"),
    ] {
        let t = ok(&text).tuning.unwrap();
        assert_eq!((t.objective, t.sea), (Objective::Settling, None));
    }
    // Their values are still checked.
    rejected_with(
        &tuning_of(&without_sea_states(), "segments = 0"),
        "tuning.segments = 0",
        "",
    );
}

#[test]
fn a_sea_state_named_twice_is_refused() {
    rejected_with(
        &with_tuning("sea_states = [\"ss4\", \"ss4\"]"),
        "tuning.sea_states[1] = \"ss4\"",
        "is named twice",
    );
}

#[test]
fn bad_sea_keys_are_refused_naming_the_key_and_the_reason() {
    let cases: Vec<(String, &str, &str)> = vec![
        (
            with_tuning("sea_states = [\"ss4\", \"ss9\"]"),
            "tuning.sea_states[1] = \"ss9\"",
            "names no [[sea_state]] entry (known: ss3, ss4, ss5)",
        ),
        (
            with_tuning("sea_states = []"),
            "tuning.sea_states = []",
            "must name at least one [[sea_state]]",
        ),
        (
            with_tuning("max_settling_s = -1.0"),
            "tuning.max_settling_s = -1",
            "must be in (0, the tuning horizon = 60 s]",
        ),
        (
            with_tuning("max_settling_s = nan"),
            "tuning.max_settling_s = NaN",
            "must be a finite number",
        ),
        (
            with_tuning("max_settling_s = 61.0"),
            "tuning.max_settling_s = 61",
            "must be in (0, the tuning horizon = 60 s]",
        ),
        (
            with_tuning("horizon_s = 4.0"),
            "tuning.max_settling_s = 5",
            "(default 5 s; set max_settling_s or a longer horizon_s)",
        ),
        (
            with_tuning("max_elevator_rate_rms_degps = 0.0"),
            "tuning.max_elevator_rate_rms_degps = 0",
            "must be in [0.001, 1e6] deg/s",
        ),
        (
            with_tuning("max_elevator_rate_rms_degps = inf"),
            "tuning.max_elevator_rate_rms_degps = inf",
            "must be a finite number",
        ),
        (
            with_tuning("check_warmup_s = 600.0"),
            "tuning.check_warmup_s = 600",
            "must be in [0, check_horizon_s = 600 s)",
        ),
        (
            with_tuning("check_warmup_s = -1.0"),
            "tuning.check_warmup_s = -1",
            "must be in [0, check_horizon_s = 600 s)",
        ),
        (
            with_tuning("check_horizon_s = 50.0"),
            "tuning.check_warmup_s = 60",
            "must be in [0, check_horizon_s = 50 s): the check's statistics start after the \
             warm-up (default 60 s",
        ),
        (
            with_tuning("check_horizon_s = 0.0"),
            "tuning.check_horizon_s = 0",
            "must be in [1e-6, 1e6] s",
        ),
        (
            with_tuning("check_horizon_s = 600.005"),
            "tuning.check_horizon_s = 600.005",
            "must be a whole number of steps of simulation.dt_s = 0.01",
        ),
        (
            with_tuning("segments = 1"),
            "tuning.segments = 1",
            "must be in [2, 1000]",
        ),
        (
            with_tuning("cable_length_m = 0.0"),
            "tuning.cable_length_m = 0",
            "must be in [0.001, 100000] m",
        ),
        (
            with_tuning("cable_length_m = 1e6"),
            "tuning.cable_length_m = 1e6",
            "must be in [0.001, 100000] m",
        ),
        (
            tuning_of(
                &kim2020_edited(
                    "axial_stiffness_n = 2.0e7",
                    "axial_stiffness_n = 2.0e7\nmax_length_m = 500.0",
                ),
                "cable_length_m = 600.0",
            ),
            "tuning.cable_length_m = 600",
            "is more than the winch holds (max_length_m = 500 m)",
        ),
    ];
    for (text, prefix, reason) in &cases {
        rejected_with(text, prefix, reason);
    }
}

#[test]
fn an_unknown_objective_is_refused_naming_the_key_and_the_choices() {
    match problem::parse(&with_tuning("objective = \"rms\""), "p.toml") {
        Err(e @ ProblemError::Syntax { .. }) => {
            let ProblemError::Syntax { key, .. } = &e else {
                unreachable!()
            };
            assert_eq!(key.as_deref(), Some("tuning.objective"));
            let msg = e.to_string();
            assert!(
                msg.contains("unknown variant `rms`, expected `settling` or `sea`"),
                "{msg}"
            );
        }
        other => panic!("want a syntax error, got {other:?}"),
    }
}

#[test]
fn tune_gains_on_a_bad_sea_key_exits_2_naming_it() {
    let (_d, path) = temp_problem(&with_tuning(
        "max_settling_s = -1.0\nsea_states = [\"ss9\"]",
    ));
    exits_2(
        &["tune-gains", path.to_str().unwrap(), "--quiet"],
        &[
            "tuning.max_settling_s = -1: must be in (0, the tuning horizon = 60 s]",
            "tuning.sea_states[0] = \"ss9\": names no [[sea_state]] entry",
        ],
    );
}

#[test]
fn rate_limit_sigmas_is_stored_and_bounded() {
    let p = ok(&with_tuning("rate_limit_sigmas = 2.5"));
    let sea = p.tuning.unwrap().sea.unwrap();
    assert_eq!(sea.rate_limit_sigmas, Some(2.5));
    assert_eq!(
        common::kim2020()
            .tuning
            .unwrap()
            .sea
            .unwrap()
            .rate_limit_sigmas,
        None
    );
    for bad in ["0.5", "11.0"] {
        rejected_with(
            &with_tuning(&format!("rate_limit_sigmas = {bad}")),
            "tuning.rate_limit_sigmas",
            "must be in [1, 10]",
        );
    }
}
