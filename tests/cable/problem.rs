//! `[cable]` and the cable keys of envelope entries (MODEL.md section 9) through the library:
//! the cable's values and defaults, the messages naming each rejected key, and each
//! condition's cable resolved from a length, a depth, or both (the speed then follows).

use crate::common;
use common::*;
use towfish_opt::cable::{CablePoint, TowedCable};
use towfish_opt::model::{CableAtCondition, CableGiven, OperatingCondition};
use towfish_opt::problem::{self, KIM2020_TOML, Problem, ProblemError};

/// The built-in file's envelope[0] as written.
const NOMINAL: &str =
    "[[envelope]]\nname = \"nominal\"                  # Table 2 as it stands\nspeed_mps = 1.5";

/// The cable of the MODEL.md section 9 table: C_t = 0, inextensible, 300 m out.
const CT0: &str =
    "diameter_m = 0.017\nmass_kgpm = 1.1\ntangential_drag_coefficient = 0.0\nlength_m = 300.0";

/// A [cable] table: [`CT0`] with the `;`-separated edits applied (`key = value` sets a key,
/// `-key` removes it).
fn ct0(edits: &str) -> String {
    let mut lines: Vec<String> = CT0.lines().map(String::from).collect();
    for edit in edits.split(';').map(str::trim).filter(|e| !e.is_empty()) {
        let key = edit.trim_start_matches('-').split(" =").next().unwrap();
        let before = lines.len();
        lines.retain(|l| !l.starts_with(&format!("{key} =")));
        let removed = lines.len() < before;
        assert!(removed || !edit.starts_with('-'), "fixture: no {key}");
        if !edit.starts_with('-') {
            lines.push(edit.to_string());
        }
    }
    format!("[cable]\n{}\n", lines.join("\n"))
}

/// The built-in file with `cable` in place of its [cable] table ("" for none) and, when given,
/// the `;`-separated `entry` keys as envelope[0] ("nominal") in place of `speed_mps = 1.5`.
fn file(cable: &str, entry: Option<&str>) -> String {
    let head = &KIM2020_TOML[..KIM2020_TOML.find("[cable]").expect("kim2020 has [cable]")];
    assert!(head.contains(NOMINAL), "fixture: envelope[0] moved");
    let head = match entry {
        Some(keys) => {
            let keys = keys.replace("; ", "\n");
            head.replacen(
                NOMINAL,
                &format!("[[envelope]]\nname = \"nominal\"\n{keys}"),
                1,
            )
        }
        None => head.to_string(),
    };
    format!("{head}{cable}")
}

/// The file with the [`CT0`] cable and envelope[0] given by `entry`.
fn entry(keys: &str) -> String {
    file(&ct0(""), Some(keys))
}

#[track_caller]
fn ok(text: &str) -> Problem {
    problem::parse(text, "problem.toml").unwrap_or_else(|e| panic!("rejected: {e}"))
}

/// The messages of a rejected file, or a panic if it was accepted.
#[track_caller]
fn errors_of(text: &str) -> Vec<String> {
    match problem::parse(text, "problem.toml") {
        Err(ProblemError::Invalid { errors, .. }) => errors.iter().map(|e| e.to_string()).collect(),
        Err(other) => panic!("expected a validation error, got: {other}"),
        Ok(_) => panic!("accepted a file that must be rejected:\n{}", tail(text)),
    }
}

/// The file's [cable] table and after (what a test changed), for messages.
fn tail(text: &str) -> &str {
    text.find("[cable]").map_or("(no [cable])", |i| &text[i..])
}

/// Rejected with a message (`key = value: reason`) that starts with `start`.
#[track_caller]
fn rejected(text: &str, start: &str) {
    let errors = errors_of(text);
    assert!(
        errors.iter().any(|e| e.starts_with(start)),
        "want `{start}...` among {errors:#?} for\n{}",
        tail(text)
    );
}

/// Each case is `cable edits | entry keys => message start`: the file with the cable
/// `ct0(cable edits)` (no [cable] at all for `none`) and, after `|`, envelope[0] given by the
/// entry keys, is rejected with a message starting so.
#[track_caller]
fn rejects(cases: &[&str]) {
    for case in cases {
        let (input, start) = case.split_once(" => ").expect("`input => message`");
        let (edits, keys) = input.split_once('|').unwrap_or((input, ""));
        let cable = match edits.trim() {
            "none" => String::new(),
            edits => ct0(edits),
        };
        let keys = Some(keys.trim()).filter(|k| !k.is_empty());
        rejected(&file(&cable, keys), start);
    }
}

/// The condition's resolved cable (panics when it has none).
#[track_caller]
fn cable_of(c: &OperatingCondition) -> CableAtCondition {
    c.cable
        .unwrap_or_else(|| panic!("condition {} has no cable", c.name))
}

/// The same cable integrated directly at the condition's speed and forces, at `length`.
fn direct(p: &Problem, c: &OperatingCondition, length: f64) -> CablePoint {
    let cable = p.cable.as_ref().expect("cable");
    TowedCable::new(cable, c.speed, p.water.density, c.f_cx, c.f_cz)
        .at_length(length)
        .expect("integrates")
}

// ---- [cable] -------------------------------------------------------------------------------

#[test]
fn builtin_cable_weight_in_water_follows_from_its_mass() {
    let p = kim2020();
    let c = p.cable.as_ref().expect("kim2020 has a cable");
    let w = (1.1 - 1024.0 * std::f64::consts::PI * 0.017f64.powi(2) / 4.0) * 9.8;
    assert_close("w formula", c.weight_in_water, w, 1e-12);
    assert_close("w as MODEL.md prints it", c.weight_in_water, 8.5022, 5e-5);
    assert_eq!(c.diameter, 0.017);
    assert_eq!(c.normal_drag_coefficient, 1.5);
    assert_eq!(c.tangential_drag_coefficient, 0.01);
    assert_eq!(c.length, Some(300.0));
    assert_eq!((c.axial_stiffness, c.max_length), (Some(2.0e7), None));
    assert_eq!(c.breaking_load, Some(178_000.0));
    // The dynamic cable's defaults (MODEL.md section 10).
    assert_eq!(c.mass_per_length, 1.1);
    assert_eq!(c.added_mass_coefficient, 1.0);
    assert_eq!(
        c.axial_damping,
        towfish_opt::cable::AxialDamping::Ratio(0.5)
    );
}

#[test]
fn mass_uses_the_files_water_density() {
    let text = file(&ct0(""), None).replacen("density_kgpm3 = 1024.0", "density_kgpm3 = 1000.0", 1);
    let w = ok(&text).cable.unwrap().weight_in_water;
    let want = (1.1 - 1000.0 * std::f64::consts::PI * 0.017f64.powi(2) / 4.0) * 9.8;
    assert_close("w at rho 1000", w, want, 1e-12);
    assert!((w - 8.5022).abs() > 0.05, "density must matter: {w}");
}

#[test]
fn weight_in_water_given_directly_and_the_defaults() {
    let p = ok(&file(
        "[cable]\ndiameter_m = 0.02\nweight_in_water_npm = 7.25\n",
        None,
    ));
    let c = p.cable.as_ref().unwrap();
    assert_eq!((c.weight_in_water, c.diameter), (7.25, 0.02));
    assert_eq!(c.normal_drag_coefficient, 1.5, "default C_n");
    assert_eq!(c.tangential_drag_coefficient, 0.01, "default C_t");
    assert_eq!(c.length, None);
    assert_eq!(c.axial_stiffness, None, "inextensible by default");
    // Without length_m and without entry keys no condition has a cable.
    assert!(
        p.envelope.iter().all(|k| k.cable.is_none()),
        "{:?}",
        p.envelope
    );
    let ea = ok(&file(
        &ct0("axial_stiffness_n = 2e7; breaking_load_n = 5e4"),
        None,
    ));
    let c = ea.cable.unwrap();
    assert_eq!((c.axial_stiffness, c.breaking_load), (Some(2e7), Some(5e4)));
}

#[test]
fn bad_cable_values_are_rejected_naming_the_key() {
    rejects(&[
        "diameter_m = 0 => cable.diameter_m = 0: must be in [0.0001, 1] m",
        "diameter_m = -0.017 => cable.diameter_m = -0.017: must be in",
        "diameter_m = nan => cable.diameter_m = NaN: must be a finite number",
        "length_m = 0 => cable.length_m = 0: must be in [0.001, 100000] m",
        "length_m = -300 => cable.length_m = -300: must be in",
        "length_m = nan => cable.length_m = NaN: must be a finite number",
        "mass_kgpm = nan => cable.mass_kgpm = NaN: must be a finite number",
        "mass_kgpm = -1.1 => cable.mass_kgpm = -1.1: must be in",
        "-mass_kgpm; weight_in_water_npm = -2 => cable.weight_in_water_npm = -2: must be in",
        "tangential_drag_coefficient = -0.1 => cable.tangential_drag_coefficient = -0.1: must be",
        "normal_drag_coefficient = inf => cable.normal_drag_coefficient = inf: must be a finite",
        "axial_stiffness_n = 0 => cable.axial_stiffness_n = 0: must be in [1000, 1e12] N",
        "breaking_load_n = 0 => cable.breaking_load_n = 0: must be in",
        "max_length_m = nan => cable.max_length_m = NaN: must be a finite number",
        // A mass that floats (or is neutral to the printed digits) is no cable that sinks.
        "mass_kgpm = 0.1 => cable.mass_kgpm = 0.1: gives a weight in water (m - rho pi d^2/4) g = \
         -1.29779",
        "mass_kgpm = 0.2324275908831873 => cable.mass_kgpm = 0.2324275908831873: gives a weight",
        "length_m = 400.0; max_length_m = 350.0 => cable.length_m = 400: is more than the winch \
         holds (max_length_m = 350 m)",
    ]);
    let floats = errors_of(&file(&ct0("mass_kgpm = 0.1"), None)).join("\n");
    assert!(
        floats.contains("(a cable that floats is not the cable"),
        "{floats}"
    );
}

#[test]
fn both_or_neither_weight_keys_are_rejected() {
    rejects(&[
        "weight_in_water_npm = 8.5 => cable.mass_kgpm = 1.1: give weight_in_water_npm or \
         mass_kgpm, not both",
        "-mass_kgpm => cable = {..}: needs weight_in_water_npm (N/m) or mass_kgpm (kg/m)",
    ]);
}

#[test]
fn every_bad_cable_value_is_reported_at_once_without_a_derived_message() {
    let bad = ct0("diameter_m = nan; length_m = -3; axial_stiffness_n = 0");
    let errors = errors_of(&file(&bad, None)).join("\n");
    for key in ["diameter_m = NaN", "length_m = -3", "axial_stiffness_n = 0"] {
        assert!(
            errors.contains(&format!("cable.{key}: must")),
            "{key} in {errors}"
        );
    }
    // The weight from a NaN diameter is not also reported as a floating cable.
    assert!(!errors.contains("mass_kgpm"), "{errors}");
}

#[test]
fn unknown_cable_key_is_a_syntax_error_naming_it() {
    match problem::parse(&file(&ct0("colour = 1"), None), "problem.toml") {
        Err(ProblemError::Syntax {
            key, message, line, ..
        }) => {
            assert_eq!(key.as_deref(), Some("cable.colour"));
            assert!(message.contains("unknown field `colour`"), "{message}");
            assert!(
                message.contains("mass_kgpm"),
                "lists the known keys: {message}"
            );
            assert!(line > 0, "points at the line");
        }
        other => panic!("expected a syntax error, got {other:?}"),
    }
}

// ---- envelope entries ----------------------------------------------------------------------

#[test]
fn builtin_conditions_take_the_default_length() {
    let p = kim2020();
    assert_eq!(p.envelope.len(), 9);
    for k in &p.envelope {
        let (c, top) = (cable_of(k), direct(&p, k, 300.0));
        assert_eq!((c.given, c.length), (CableGiven::DefaultLength, 300.0));
        let same =
            |what: &str, a: f64, b: f64| assert_close(&format!("{} {what}", k.name), a, b, 1e-9);
        same("depth", c.depth, top.depth);
        same("layback", c.layback, top.layback);
        same("tension", c.top_tension, top.tension);
    }
    let nominal = cable_of(&p.envelope[0]);
    // EA = 2e7 N stretches the 300 m by about 0.05 m: 211.045 and 200.735 m inextensible.
    assert_close("nominal depth", nominal.depth, 211.081, 1e-3);
    assert_close("nominal layback", nominal.layback, 200.771, 1e-3);
    assert_close("nominal top tension", nominal.top_tension, 4337.0, 1.0);
    // Slower is deeper (envelope[1] slow at 1.2, envelope[2] fast at 2.0).
    let depth = |i: usize| cable_of(&p.envelope[i]).depth;
    assert!(depth(1) > depth(0) && depth(0) > depth(2));
}

#[test]
fn ct0_default_length_reproduces_the_model_table() {
    let p = ok(&file(&ct0(""), None));
    let (nom, fast) = (cable_of(&p.envelope[0]), cable_of(&p.envelope[2]));
    assert_close("1.5 depth", nom.depth, 210.871, 5e-4);
    assert_close("1.5 layback", nom.layback, 200.873, 5e-4);
    assert_close("1.5 tension", nom.top_tension, 4245.56, 5e-3);
    assert_close("2.0 depth", fast.depth, 162.863, 5e-4);
    assert_close("2.0 layback", fast.layback, 241.083, 5e-4);
    assert_close("2.0 tension", fast.top_tension, 3843.21, 5e-3);
}

#[test]
fn cable_length_m_sets_that_conditions_depth_only() {
    // [cable] length_m = 100; the entry's own 300 m wins for it, the others keep 100 m.
    let p = ok(&file(
        &ct0("length_m = 100.0"),
        Some("speed_mps = 1.5; cable_length_m = 300.0"),
    ));
    let c = cable_of(&p.envelope[0]);
    assert_eq!((c.given, c.length), (CableGiven::Length, 300.0));
    assert_close("depth at 300 m", c.depth, 210.871, 5e-4);
    assert_close("layback at 300 m", c.layback, 200.873, 5e-4);
    assert_close("top tension", c.top_tension, 4245.56, 5e-3);
    let dist = cable_of(&p.envelope[3]);
    assert_eq!(
        (dist.given, dist.length),
        (CableGiven::DefaultLength, 100.0)
    );
    assert_close("depth at 100 m", dist.depth, 87.668, 5e-4);
    assert_close("layback at 100 m", dist.layback, 43.950, 5e-4);
}

#[test]
fn depth_m_solves_that_conditions_length() {
    let p = ok(&entry("speed_mps = 1.5; depth_m = 210.871"));
    let c = cable_of(&p.envelope[0]);
    assert_eq!(c.given, CableGiven::Depth);
    assert_close("depth is the target", c.depth, 210.871, 1e-6);
    assert_close("length for 210.871 m", c.length, 300.0, 2e-3);
    // Round trip: that length tows at the target.
    let top = direct(&p, &p.envelope[0], c.length);
    assert_close("round trip depth", top.depth, 210.871, 1e-6);
    assert_close("round trip layback", top.layback, c.layback, 1e-6);
    assert_close("round trip tension", top.tension, c.top_tension, 1e-6);
    // The same depth at a faster speed needs more cable.
    let fast = ok(&entry("speed_mps = 2.0; depth_m = 210.871"));
    assert!(cable_of(&fast.envelope[0]).length > c.length + 50.0);
}

#[test]
fn cable_length_and_depth_solve_the_speed() {
    for (depth, speed) in [(210.871, 1.5), (162.863, 2.0), (267.140, 1.0)] {
        let p = ok(&entry(&format!(
            "cable_length_m = 300.0; depth_m = {depth}"
        )));
        let k = &p.envelope[0];
        assert_close(&format!("speed for {depth} m"), k.speed, speed, 1e-4);
        assert_close(
            "f_cx by the speed-squared rule",
            k.f_cx,
            115.0 * (k.speed / 1.5).powi(2),
            1e-9,
        );
        assert_eq!(k.f_cz, 2450.0);
        let c = cable_of(k);
        assert_eq!((c.given, c.length), (CableGiven::LengthAndDepth, 300.0));
        assert_close("depth at the solved speed", c.depth, depth, 1e-6);
        assert_eq!(
            p.envelope[2].speed, 2.0,
            "the other conditions keep their speeds"
        );
    }
    // A constant forward force stays constant while the speed is solved (so 162.863 m is no
    // longer reached at 2.0 m/s).
    let rule = "force_forward_rule = \"constant\"";
    let p = ok(&entry(&format!(
        "cable_length_m = 300.0; depth_m = 162.863; {rule}"
    )));
    let k = &p.envelope[0];
    assert_eq!(k.f_cx, 115.0);
    assert!((k.speed - 2.0).abs() > 1e-2, "{}", k.speed);
    assert_close("depth, constant f_cx", cable_of(k).depth, 162.863, 1e-6);
}

#[test]
fn bad_or_unusable_entry_cable_keys_are_rejected_naming_the_key() {
    rejects(&[
        "| depth_m = 0 => envelope[0] (nominal).depth_m = 0: must be in [0.001, 100000] m",
        "| depth_m = nan => envelope[0] (nominal).depth_m = NaN: must be a finite number",
        "| cable_length_m = -300 => envelope[0] (nominal).cable_length_m = -300: must be in",
        "| cable_length_m = inf => envelope[0] (nominal).cable_length_m = inf: must be a finite",
        // Cable keys need a cable.
        "none | cable_length_m = 300.0 => envelope[0] (nominal).cable_length_m = 300: needs a [cable] table",
        "none | depth_m = 200.0 => envelope[0] (nominal).depth_m = 200: needs a [cable] table",
        // Speed, length and depth together.
        "| speed_mps = 1.5; cable_length_m = 300.0; depth_m = 210.871 => envelope[0] (nominal).speed_mps = \
         1.5: is over-determined",
        // A depth no speed reaches with the entry's cable out.
        "| cable_length_m = 300.0; depth_m = 350.0 => envelope[0] (nominal).depth_m = 350: is deeper than \
         300 m of cable tows at any speed from 0.1 m/s",
        "| cable_length_m = 300.0; depth_m = 5.0 => envelope[0] (nominal).depth_m = 5: is shallower than \
         300 m of cable tows at any speed up to 50 m/s",
    ]);
    // A later entry is named by its index and name.
    let text = file(&ct0(""), None).replacen(
        "name = \"dist_pos\"\n",
        "name = \"dist_pos\"\nspeed_mps = 1.5\ncable_length_m = 300.0\ndepth_m = 200.0\n",
        1,
    );
    rejected(
        &text,
        "envelope[3] (dist_pos).speed_mps = 1.5: is over-determined",
    );
    // Without any [cable] the problem has none.
    let p = ok(&file("", None));
    assert!(p.cable.is_none() && p.envelope.iter().all(|k| k.cable.is_none()));
}

#[test]
fn cable_beyond_the_winch_is_rejected() {
    rejects(&[
        "max_length_m = 350.0 | speed_mps = 2.0; depth_m = 300.0 => envelope[0] (nominal).depth_m = 300: \
         needs more cable than the winch's max_length_m = 350 m at 2 m/s",
        // Like cable.length_m, an entry's cable out must fit on the winch.
        "max_length_m = 350.0 | speed_mps = 2.0; cable_length_m = 400.0 => \
         envelope[0] (nominal).cable_length_m = 400: is more than the winch holds (max_length_m = 350 m)",
        "max_length_m = 350.0 | cable_length_m = 400.0; depth_m = 250.0 => \
         envelope[0] (nominal).cable_length_m = 400: is more than the winch holds",
    ]);
    // Without the winch the same depth is reached, on more than 350 m; a full winch is fine.
    let c = cable_of(&ok(&entry("speed_mps = 2.0; depth_m = 300.0")).envelope[0]);
    assert_close("depth", c.depth, 300.0, 1e-6);
    assert!(c.length > 350.0, "{}", c.length);
    let full = "speed_mps = 2.0; cable_length_m = 350.0";
    let p = ok(&file(&ct0("max_length_m = 350.0"), Some(full)));
    assert_eq!(cable_of(&p.envelope[0]).length, 350.0);
}

#[test]
fn without_length_m_only_entries_with_keys_have_a_cable() {
    let p = ok(&file(
        &ct0("-length_m"),
        Some("speed_mps = 1.5; cable_length_m = 300.0"),
    ));
    assert_eq!(p.cable.as_ref().unwrap().length, None);
    assert_eq!(cable_of(&p.envelope[0]).given, CableGiven::Length);
    let rest = &p.envelope[1..];
    assert!(rest.iter().all(|k| k.cable.is_none()), "{rest:?}");
}
