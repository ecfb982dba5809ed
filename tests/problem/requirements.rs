//! `[requirements]`: parsed into SI and radians, `margin_nm` and its alias
//! `placement.required_margin_nm`, `pitch_rms_deg` per sea state of the tuning set, and every
//! requirement refused (naming its key and what is missing) when the problem cannot judge it.

use crate::common;
use common::validation::{errors_of, parsed, rejected_with};
use common::{bare_edited as kim2020_edited, kim2020_bare, kim2020_without_sea};
use towfish_opt::model::{DEFAULT_SEEDS, SeaStateLimit};
use towfish_opt::problem::{self, ProblemError};

const TOL: f64 = 1e-12;

/// `text` with a `[requirements]` table of `body` at its end.
fn with_requirements(text: &str, body: &str) -> String {
    format!("{text}\n[requirements]\n{body}\n")
}

/// kim2020 with `[requirements]` of `body`.
fn kim(body: &str) -> String {
    with_requirements(&kim2020_bare(), body)
}

/// kim2020 without `[placement] required_margin_nm` (the alias of `margin_nm`).
fn kim2020_without_placement_margin() -> String {
    kim2020_edited("required_margin_nm = 50.0", "")
}

/// kim2020 without `[tuning]` (and its `[[tuning.actuator]]`s).
fn kim2020_without_tuning() -> String {
    let bare = kim2020_bare();
    let from = bare
        .find("# tune-gains: the worst case")
        .expect("kim2020.toml has [tuning]");
    let to = bare
        .find("\n[simulation]")
        .expect("kim2020.toml has [simulation]");
    format!("{}{}", &bare[..from], &bare[to..])
}

/// kim2020 without `[cable]`, sea states and cable runs.
fn kim2020_without_cable() -> String {
    let text = kim2020_without_sea();
    let cut = text
        .find("# The tow cable (MODEL.md section 9")
        .expect("kim2020.toml has [cable]");
    text[..cut].to_string()
}

fn close(got: f64, want: f64, what: &str) {
    assert!(
        (got - want).abs() <= TOL,
        "{what}: got {got}, want {want} (±{TOL})"
    );
}

#[test]
fn kim2020_with_every_requirement_parses_to_si_and_radians() {
    let text = with_requirements(
        &kim2020_edited(
            "axial_stiffness_n = 2.0e7",
            "axial_stiffness_n = 2.0e7\nbreaking_load_n = 2.0e5",
        ),
        "margin_nm = 50.0\n\
         settling_s = 5.0\n\
         pitch_rms_deg = { ss4 = 1.0, ss3 = 0.5 }\n\
         seeds = 8\n\
         peak_pitch_deg = 3.0\n\
         elevator_rate_rms_degps = 10.0\n\
         heel_deg = 1.0\n\
         heading_stable = true\n\
         cable_safety_factor = 3.0\n\
         design_depth_m = 100.0\n\
         max_cable_m = 400.0",
    );
    let p = parsed(&text);
    let r = &p.requirements;
    close(r.margin.expect("margin"), 50.0, "margin, N·m");
    close(p.placement.required_margin, 50.0, "placement margin, N·m");
    close(r.settling.expect("settling"), 5.0, "settling, s");
    // In the order of tuning.sea_states (ss3, ss4), not the table's.
    let names: Vec<&str> = r.pitch_rms.iter().map(|l| l.sea_state.as_str()).collect();
    assert_eq!(names, ["ss3", "ss4"]);
    close(
        r.pitch_rms[0].limit,
        0.5f64.to_radians(),
        "ss3 pitch RMS, rad",
    );
    close(
        r.pitch_rms[1].limit,
        1.0f64.to_radians(),
        "ss4 pitch RMS, rad",
    );
    assert_eq!(r.seeds, 8);
    close(
        r.peak_pitch.expect("peak"),
        3.0f64.to_radians(),
        "peak, rad",
    );
    close(
        r.elevator_rate_rms.expect("rate"),
        10.0f64.to_radians(),
        "elevator rate RMS, rad/s",
    );
    close(r.heel.expect("heel"), 1.0f64.to_radians(), "heel, rad");
    assert_eq!(r.heading_stable, Some(true));
    close(r.cable_safety_factor.expect("factor"), 3.0, "safety factor");
    close(r.design_depth.expect("depth"), 100.0, "design depth, m");
    close(r.max_cable.expect("cable"), 400.0, "max cable, m");
    assert!(r.needs_sea_runs());
}

#[test]
fn an_empty_table_or_none_states_nothing_but_the_placement_alias() {
    let none = parsed(&kim2020_without_placement_margin()).requirements;
    assert_eq!(none, towfish_opt::model::Requirements::default());
    assert_eq!(none.seeds, DEFAULT_SEEDS);
    let empty = parsed(&with_requirements(&kim2020_without_placement_margin(), ""));
    assert_eq!(empty.requirements, none);
    close(
        empty.placement.required_margin,
        0.0,
        "default placement margin",
    );
    assert!(!empty.requirements.needs_sea_runs());
}

#[test]
fn margin_nm_and_placement_required_margin_nm_set_each_other() {
    // margin_nm alone sets the placement's.
    let p = parsed(&with_requirements(
        &kim2020_without_placement_margin(),
        "margin_nm = 70.0",
    ));
    close(p.requirements.margin.expect("margin"), 70.0, "margin, N·m");
    close(p.placement.required_margin, 70.0, "placement margin, N·m");
    // The placement's alone (kim2020 as shipped: 50 N·m) is the requirement.
    let p = parsed(&kim2020_bare());
    close(p.requirements.margin.expect("margin"), 50.0, "margin, N·m");
    close(p.placement.required_margin, 50.0, "placement margin, N·m");
    // Both, equal: accepted.
    let p = parsed(&kim("margin_nm = 50.0"));
    close(p.requirements.margin.expect("margin"), 50.0, "margin, N·m");
}

#[test]
fn margin_nm_differing_from_its_alias_is_refused_naming_both() {
    rejected_with(
        &kim("margin_nm = 60.0"),
        "requirements.margin_nm = 60:",
        "placement.required_margin_nm = 50",
    );
}

#[test]
fn one_pitch_rms_number_applies_to_every_sea_state_of_the_tuning_set() {
    let r = parsed(&kim("pitch_rms_deg = 0.75")).requirements;
    let want = 0.75f64.to_radians();
    assert_eq!(
        r.pitch_rms,
        vec![
            SeaStateLimit {
                sea_state: "ss3".into(),
                limit: want
            },
            SeaStateLimit {
                sea_state: "ss4".into(),
                limit: want
            },
        ]
    );
    // Unset tuning.sea_states: every [[sea_state]], in file order.
    let text = with_requirements(
        &kim2020_edited("sea_states = [\"ss3\", \"ss4\"]\n", ""),
        "pitch_rms_deg = 1",
    );
    let r = parsed(&text).requirements;
    let names: Vec<&str> = r.pitch_rms.iter().map(|l| l.sea_state.as_str()).collect();
    assert_eq!(names, ["ss3", "ss4", "ss5"]);
    for l in &r.pitch_rms {
        close(l.limit, 1.0f64.to_radians(), &l.sea_state);
    }
}

#[test]
fn pitch_rms_table_naming_a_sea_state_outside_the_tuning_set_is_refused_naming_it() {
    rejected_with(
        &kim("pitch_rms_deg = { ss3 = 0.5, ss9 = 1.0 }"),
        "requirements.pitch_rms_deg.ss9 = 1:",
        "names no [[sea_state]] of tuning.sea_states",
    );
    // ss5 is a [[sea_state]], but not one of tuning.sea_states.
    rejected_with(
        &kim("pitch_rms_deg = { ss5 = 1.0 }"),
        "requirements.pitch_rms_deg.ss5 = 1:",
        "is not in tuning.sea_states",
    );
    rejected_with(
        &kim("pitch_rms_deg = {}"),
        "requirements.pitch_rms_deg = {}:",
        "at least one sea state",
    );
}

#[test]
fn each_requirement_the_problem_cannot_judge_is_refused_naming_its_key() {
    let no_tuning = kim2020_without_tuning();
    let no_sea = kim2020_without_sea();
    let no_stiffness = kim2020_edited("axial_stiffness_n = 2.0e7", "");
    let centred = kim2020_edited("lateral_offset_m = 0.35", "lateral_offset_m = 0.0");
    let cases: &[(&str, &str, &str, &str)] = &[
        (
            &no_tuning,
            "settling_s = 5",
            "requirements.settling_s = 5:",
            "[tuning]",
        ),
        (
            &no_tuning,
            "pitch_rms_deg = 1",
            "requirements.pitch_rms_deg = 1:",
            "[tuning]",
        ),
        (
            &no_sea,
            "pitch_rms_deg = { ss3 = 1 }",
            "requirements.pitch_rms_deg = { ss3 = 1 }:",
            "[[sea_state]]",
        ),
        (
            &no_sea,
            "peak_pitch_deg = 2",
            "requirements.peak_pitch_deg = 2:",
            "[[sea_state]]",
        ),
        (
            &no_stiffness,
            "elevator_rate_rms_degps = 5",
            "requirements.elevator_rate_rms_degps = 5:",
            "axial_stiffness_n",
        ),
        (
            &no_tuning,
            "heel_deg = 1",
            "requirements.heel_deg = 1:",
            "roll steps",
        ),
        (
            &centred,
            "heel_deg = 1",
            "requirements.heel_deg = 1:",
            "lateral_offset_m > 0",
        ),
        (
            &kim2020_bare(),
            "cable_safety_factor = 3",
            "requirements.cable_safety_factor = 3:",
            "cable.breaking_load_n",
        ),
        (
            &kim2020_bare(),
            "design_depth_m = 100",
            "requirements.max_cable_m = unset:",
            "with design_depth_m = 100",
        ),
        (
            &kim2020_bare(),
            "max_cable_m = 400",
            "requirements.design_depth_m = unset:",
            "with max_cable_m = 400",
        ),
        (
            &kim2020_without_cable(),
            "design_depth_m = 100\nmax_cable_m = 400",
            "requirements.design_depth_m = 100:",
            "[cable]",
        ),
        (
            &kim2020_bare(),
            "design_depth_m = 100\nmax_cable_m = 50",
            "requirements.max_cable_m = 50:",
            "at least design_depth_m = 100",
        ),
    ];
    for (text, body, prefix, reason) in cases {
        rejected_with(&with_requirements(text, body), prefix, reason);
    }
    // The same requirements are accepted where the problem can judge them.
    parsed(&kim(
        "settling_s = 5\npeak_pitch_deg = 2\nelevator_rate_rms_degps = 5\nheel_deg = 1",
    ));
}

#[test]
fn nan_negative_and_out_of_range_values_are_refused_with_their_bound() {
    let cases = [
        (
            "settling_s = nan",
            "requirements.settling_s = NaN:",
            "finite",
        ),
        (
            "settling_s = 0.0",
            "requirements.settling_s = 0:",
            "(0, 1e6] s",
        ),
        (
            "margin_nm = -1.0",
            "requirements.margin_nm = -1:",
            "[0, 1e15] N·m",
        ),
        (
            "heel_deg = -1.0",
            "requirements.heel_deg = -1:",
            "(0, 90] deg",
        ),
        (
            "pitch_rms_deg = nan",
            "requirements.pitch_rms_deg = NaN:",
            "finite",
        ),
        (
            "pitch_rms_deg = { ss3 = -0.5 }",
            "requirements.pitch_rms_deg.ss3 = -0.5:",
            "(0, 90] deg",
        ),
        (
            "elevator_rate_rms_degps = -2",
            "requirements.elevator_rate_rms_degps = -2:",
            "(0, 1e6] deg/s",
        ),
        (
            "cable_safety_factor = 1.0",
            "requirements.cable_safety_factor = 1:",
            "(1, 1000]",
        ),
        ("seeds = 0", "requirements.seeds = 0:", "[1, 64]"),
        ("seeds = 65", "requirements.seeds = 65:", "[1, 64]"),
    ];
    for (body, prefix, reason) in cases {
        // The alias is taken out so that a bad margin_nm is refused for its value alone, and
        // the cable given a breaking load so that a bad safety factor is.
        let base = kim2020_without_placement_margin().replacen(
            "axial_stiffness_n = 2.0e7",
            "axial_stiffness_n = 2.0e7\nbreaking_load_n = 2.0e5",
            1,
        );
        let text = with_requirements(&base, body);
        rejected_with(&text, prefix, reason);
        assert_eq!(errors_of(&text).len(), 1, "{body}: {:?}", errors_of(&text));
    }
}

#[test]
fn an_unknown_requirements_key_is_refused_listing_the_known_ones() {
    match problem::parse(&kim("pitch_rms = 0.5"), "problem.toml") {
        Err(ProblemError::Syntax { key, message, .. }) => {
            assert_eq!(key.as_deref(), Some("requirements.pitch_rms"));
            assert!(message.contains("unknown field `pitch_rms`"), "{message}");
            assert!(
                message.contains("pitch_rms_deg"),
                "lists the keys: {message}"
            );
        }
        other => panic!("expected a syntax error, got {other:?}"),
    }
}
