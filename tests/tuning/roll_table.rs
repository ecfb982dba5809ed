//! `[tuning]`'s roll keys written flat (`roll = true`, `roll_kp_range = …`) or as a
//! `[tuning.roll]` table (`enabled = true`, `kp_range = …`): the same spec from either spelling
//! or a mix, a key given both ways refused naming both, an unknown key in the table refused.

use towfish_opt::model::RollTuningSpec;
use towfish_opt::problem::{KIM2020_TOML, ProblemError, parse};

/// kim2020.toml with its two flat roll keys replaced by `flat` (in `[tuning]`) and `table` (as
/// `[tuning.roll]`, when not empty).
fn kim2020_with(flat: &str, table: &str) -> String {
    let roll = "roll_disturbances_nm = [15.0, -15.0]\nroll_loop_stable = false\n";
    assert!(
        KIM2020_TOML.contains(roll),
        "kim2020.toml's roll keys moved"
    );
    let table = if table.is_empty() {
        String::new()
    } else {
        format!("\n[tuning.roll]\n{table}\n")
    };
    KIM2020_TOML.replacen(roll, &format!("{flat}{table}"), 1)
}

fn roll_spec(text: &str) -> RollTuningSpec {
    match parse(text, "test.toml") {
        Ok(p) => p.tuning.expect("kim2020 has [tuning]").roll,
        Err(e) => panic!("{e}"),
    }
}

fn refused(text: &str) -> String {
    match parse(text, "test.toml") {
        Ok(_) => panic!("accepted:\n{text}"),
        Err(e) => e.to_string(),
    }
}

const FLAT: &str = "roll = true\nroll_kp_range = [0.5, 8.0]\nroll_ki_range = [0.1, 4.0]\n\
    roll_disturbances_nm = [15.0, -12.5]\nroll_min_damping_ratio = 0.45\n\
    roll_loop_stable = false\nroll_particles = 12\nroll_iterations = 7\n\
    roll_polish_iterations = 9\n";

const TABLE: &str = "enabled = true\nkp_range = [0.5, 8.0]\nki_range = [0.1, 4.0]\n\
    disturbances_nm = [15.0, -12.5]\nmin_damping_ratio = 0.45\nloop_stable = false\n\
    particles = 12\niterations = 7\npolish_iterations = 9\n";

#[test]
fn flat_roll_keys_and_the_tuning_roll_table_give_the_same_spec() {
    let flat = roll_spec(&kim2020_with(FLAT, ""));
    // The values given, not the defaults (kp 0–10, ki 0.05–20, ±20 N·m, 0.3, true, …).
    assert!(flat.enabled && !flat.loop_stable);
    assert_eq!((flat.kp.lo, flat.kp.hi), (0.5, 8.0));
    assert_eq!((flat.ki.lo, flat.ki.hi), (0.1, 4.0));
    assert_eq!(flat.disturbances, vec![15.0, -12.5]);
    assert!((flat.min_damping_ratio - 0.45).abs() < 1e-15);
    assert_eq!(
        (flat.particles, flat.iterations, flat.polish_iterations),
        (12, 7, 9)
    );
    assert_eq!(roll_spec(&kim2020_with("", TABLE)), flat);
    // A mix: some keys flat, the others in the table.
    let mixed_flat = "roll_kp_range = [0.5, 8.0]\nroll_particles = 12\nroll_iterations = 7\n";
    let mixed_table = "enabled = true\nki_range = [0.1, 4.0]\ndisturbances_nm = [15.0, -12.5]\n\
        min_damping_ratio = 0.45\nloop_stable = false\npolish_iterations = 9\n";
    assert_eq!(roll_spec(&kim2020_with(mixed_flat, mixed_table)), flat);
}

#[test]
fn unset_roll_keys_take_the_same_defaults_in_either_spelling() {
    let none = roll_spec(&kim2020_with("", ""));
    let empty_table = roll_spec(&kim2020_with("", "enabled = false"));
    assert_eq!(none, empty_table);
    assert!(!none.enabled && none.loop_stable);
    assert_eq!((none.kp.lo, none.kp.hi), (0.0, 10.0));
    assert_eq!(none.disturbances, vec![20.0, -20.0]);
    // Unset, the roll-mode damping is the pitch constraint's (kim2020: 0.3).
    assert!((none.min_damping_ratio - 0.3).abs() < 1e-15);
}

#[test]
fn a_roll_key_given_both_ways_is_refused_naming_both() {
    let e = refused(&kim2020_with("roll_particles = 12\n", "particles = 14"));
    assert!(
        e.contains("tuning.roll_particles") && e.contains("tuning.roll.particles"),
        "{e}"
    );
    assert!(e.contains("give one of the two"), "{e}");
    // A bad value in the table is named by its table key.
    let e = refused(&kim2020_with("", "ki_range = [0.0, 4.0]"));
    assert!(e.contains("tuning.roll.ki_range[0]"), "{e}");
    assert!(e.contains("must be > 0"), "{e}");
}

#[test]
fn an_unknown_key_in_tuning_roll_is_refused() {
    let e = refused(&kim2020_with("", "kp_rnage = [0.5, 8.0]"));
    assert!(e.contains("unknown field `kp_rnage`"), "{e}");
    // The flat spelling of a key is not a key of the table.
    let e = refused(&kim2020_with("", "roll_particles = 12"));
    assert!(e.contains("unknown field `roll_particles`"), "{e}");
    assert!(matches!(
        parse(&kim2020_with("", "kp_rnage = [0.5, 8.0]"), "test.toml"),
        Err(ProblemError::Syntax { .. })
    ));
}
