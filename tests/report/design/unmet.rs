//! A requirement no gains can meet: kim2020 cut down to a pitch RMS of 0.01° in sea state 3
//! (one realisation, small swarms, a 70 s check on 10 cable segments: a few CPU-s), through
//! the CLI. It exits 1, names the requirement, and prints the best value found.

use towfish_opt::design::{DesignRecord, RequirementKind};
use towfish_opt::report::design::value_text;

use super::fixtures::{small_kim2020, the};
use crate::common::{cli, stdout, temp_problem};

/// kim2020 with `[requirements]` a pitch RMS of `limit_deg` in ss3 (the only sea state of the
/// sea set) over one seed, and every costly setting cut.
fn pitch_rms_only(limit_deg: f64) -> String {
    small_kim2020(
        &format!("pitch_rms_deg = {limit_deg:?}\nseeds = 1\n"),
        &[
            (
                "seed = 2020\n",
                "seed = 2020\nhorizon_s = 30.0\nsegments = 10\n",
            ),
            ("sea_states = [\"ss3\", \"ss4\"]", "sea_states = [\"ss3\"]"),
            ("check_horizon_s = 400.0", "check_horizon_s = 70.0"),
        ],
    )
}

#[test]
fn an_unreachable_pitch_rms_exits_1_naming_it_with_the_best_value_found() {
    let (_dir, path) = temp_problem(&pitch_rms_only(0.01));
    let path = path.to_str().unwrap();
    let json = cli(&["design", path, "--json"]);
    assert_eq!(
        json.status.code(),
        Some(1),
        "{}",
        crate::common::stderr(&json)
    );
    let r: DesignRecord = serde_json::from_str(&stdout(&json)).expect("--json is the record");
    assert!(!r.meets_requirements);
    let v = the(&r, RequirementKind::PitchRms);
    assert_eq!(v.quantity, "pitch RMS in ss3");
    assert!(!v.pass && (v.limit - 0.01).abs() < 1e-12, "{v:?}");
    // The best value found is a real pitch RMS (the sea runs of kim2020 in ss3 are tenths of a
    // degree), well above 0.01°, and the margin says by how much it misses.
    let value = v.value.expect("a pitch RMS");
    assert!(value > 0.1 && value < 5.0, "{value}");
    assert!((v.margin.unwrap() - (0.01 - value)).abs() < 1e-12);
    assert!(v.detail.contains("over 1 seeds"), "{}", v.detail);
    // The verification step and the answer say which requirement failed.
    assert!(
        r.failures()
            .any(|f| f.requirement == RequirementKind::PitchRms)
    );

    let text = cli(&["design", path]);
    assert_eq!(text.status.code(), Some(1));
    let out = stdout(&text);
    assert!(
        out.contains("No design found that meets every requirement"),
        "{out}"
    );
    assert!(out.contains("pitch RMS in ss3 (`pitch_rms_deg`)"), "{out}");
    // The answer line names it with the value found against the limit.
    let named = format!("pitch RMS in ss3 ({} against ≤ 0.010 deg)", value_text(v));
    assert!(out.contains(&named), "{named:?} not in:\n{out}");
}
