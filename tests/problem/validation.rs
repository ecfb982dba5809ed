//! Problem-file validation in-process: `[lo, hi]` arrays, integer ranges, physical
//! plausibility bounds, positive definiteness of the mass matrix and the size cap on reading.

use crate::common;
use common::validation::{errors_of, rejected_with};
use common::*;
use towfish_opt::problem::{self, ProblemError};

#[test]
fn kim2020_is_valid() {
    problem::parse(problem::KIM2020_TOML, "kim2020.toml").expect("kim2020 is valid");
}

#[test]
fn range_arrays_with_extra_or_missing_elements_are_rejected_naming_the_key() {
    let with_ranges = |extra: &str| {
        kim2020_edited(
            "margin_tolerance_nm = 1.0",
            &format!("margin_tolerance_nm = 1.0\n{extra}"),
        )
    };
    let cases = [
        (
            kim2020_edited("[-0.15, 0.15]", "[-0.15, 0.15, 99.0]"),
            "placement.point_x_range_m = [-0.15, 0.15, 99]",
            "got 3",
        ),
        (
            kim2020_edited("[-0.08, 0.08]", "[-0.08]"),
            "placement.cg_x_range_m = [-0.08]",
            "got 1",
        ),
        (
            with_ranges("point_height_range_m = [0.1, 0.2, 0.3]"),
            "placement.point_height_range_m",
            "got 3",
        ),
        (
            with_ranges("cg_z_range_m = []"),
            "placement.cg_z_range_m = []",
            "got 0",
        ),
        (
            kim2020_edited("[0.5, 60.0]", "[0.5, 60.0, 1.0]"),
            "tuning.kp_range",
            "got 3",
        ),
        (
            kim2020_edited("[0.0, 30.0]", "[0.0, 30.0, 1.0, 2.0]"),
            "tuning.kd_range",
            "got 4",
        ),
        (
            kim2020_edited("[0.001, 10.0]", "[0.001]"),
            "tuning.ki_range",
            "got 1",
        ),
    ];
    for (text, prefix, got) in &cases {
        rejected_with(text, prefix, "must be [lo, hi] (2 numbers)");
        rejected_with(text, prefix, got);
    }
}

#[test]
fn out_of_range_integers_are_rejected_not_clamped() {
    let cases = [
        (
            "count = 2",
            "count = 99999999999",
            "elevators.count = 99999999999",
        ),
        ("count = 2", "count = -1", "elevators.count = -1"),
        (
            "particles = 24",
            "particles = 99999999999",
            "tuning.particles",
        ),
        (
            "iterations = 25",
            "iterations = 99999999999",
            "tuning.iterations",
        ),
        (
            "polish_iterations = 40",
            "polish_iterations = 99999999999",
            "tuning.polish_iterations",
        ),
        ("seed = 2020", "seed = -5", "tuning.seed"),
    ];
    for (from, to, prefix) in cases {
        rejected_with(&kim2020_edited(from, to), prefix, "must be in [");
    }
    rejected_with(
        &kim2020_edited("count = 2", "count = 0"),
        "elevators.count = 0",
        "must be in [1, 100]",
    );
    rejected_with(
        &kim2020_edited("particles = 24", "particles = 1"),
        "tuning.particles = 1",
        "must be in [2, 10000]",
    );
    let p = problem::parse(&kim2020_edited("count = 2", "count = 4"), "p").expect("4 is fine");
    assert_eq!(p.elevators.count, 4);
}

#[test]
fn implausible_values_are_rejected_naming_the_key_and_its_bound() {
    let cases = [
        (
            "[-0.15, 0.15]",
            "[-1e300, 1e300]",
            "placement.point_x_range_m[0] = -1e300",
            "[-100, 100] m",
        ),
        (
            "area_m2 = 0.025",
            "area_m2 = 1e300",
            "elevators.area_m2",
            "must be in [1e-6, 100] m^2",
        ),
        (
            "speed_mps = 1.5 ",
            "speed_mps = 1e300 ",
            "tow.speed_mps = 1e300",
            "must be in [0.1, 50] m/s",
        ),
        (
            "cg_x_m = 0.0 ",
            "cg_x_m = 1e308 ",
            "vehicle.cg_x_m",
            "[-100, 100] m",
        ),
        (
            "lever_arm_m = 1.7",
            "lever_arm_m = 1e308",
            "elevators.lever_arm_m",
            "must be in [0.001, 100] m",
        ),
        (
            "mass_kg = 300.0",
            "mass_kg = 1e300",
            "vehicle.mass_kg",
            "must be in [0.1, 1e7] kg",
        ),
        (
            "kp = 3.0",
            "kp = 1e12",
            "controller.kp = 1e12",
            "[0, 10000]",
        ),
        (
            "kp = 20.0",
            "kp = 1e12",
            "scenario[13] (c_actuator).kp",
            "[0, 10000]",
        ),
        (
            "disturbance_nm = 50.0",
            "disturbance_nm = 1e300",
            "envelope[3] (dist_pos).disturbance_nm",
            "[-1e15, 1e15] N·m",
        ),
        (
            "dt_s = 0.01",
            "dt_s = 1e-300",
            "simulation.dt_s",
            "[1e-6, 100] s",
        ),
        (
            "horizon_s = 60.0 ",
            "horizon_s = 1e300 ",
            "simulation.horizon_s",
            "must be in [1e-6, 1e6] s",
        ),
        (
            "force_up_n = 2450.0",
            "force_up_n = 1e300",
            "tow.force_up_n",
            "N",
        ),
        (
            "inertia_pitch_kgm2 = 309.25",
            "inertia_pitch_kgm2 = 1e300",
            "vehicle.inertia",
            "kg m^2",
        ),
        (
            "damping_heave_kgps = -200.0",
            "damping_heave_kgps = -1e300",
            "vehicle.damping_heave_kgps",
            "kg/s",
        ),
        (
            "density_kgpm3 = 1024.0",
            "density_kgpm3 = 1e-300",
            "water.density_kgpm3",
            "kg/m^3",
        ),
        (
            "rate_limit_degps = 20.0 }",
            "rate_limit_degps = 1e300 }",
            "scenario[13] (c_actuator).actuator.rate_limit_degps",
            "deg/s",
        ),
        (
            "[0.5, 60.0]",
            "[0.5, 1e12]",
            "tuning.kp_range[1]",
            "[0, 10000]",
        ),
        (
            "required_margin_nm = 50.0",
            "required_margin_nm = 1e300",
            "placement.required_margin_nm",
            "N·m",
        ),
    ];
    for (from, to, prefix, bound) in cases {
        rejected_with(&kim2020_edited(from, to), prefix, bound);
    }
}

#[test]
fn every_implausible_value_is_reported_at_once() {
    let text = kim2020_edited("mass_kg = 300.0", "mass_kg = 1e300")
        .replacen("speed_mps = 1.5 ", "speed_mps = 1e300 ", 1)
        .replacen("count = 2", "count = 99999999999", 1)
        .replacen("[-0.08, 0.08]", "[-0.08, 0.08, 1.0]", 1);
    let errors = errors_of(&text);
    for key in [
        "vehicle.mass_kg",
        "tow.speed_mps",
        "elevators.count",
        "placement.cg_x_range_m",
    ] {
        assert!(
            errors.iter().any(|e| e.starts_with(key)),
            "{key} missing from {errors:#?}"
        );
    }
}

#[test]
fn heave_and_free_scenarios_need_a_positive_definite_mass_matrix() {
    // kim2020: m − Z_ẇ = 576.27 kg, I_y − M_q̇ = 453.70 kg·m²; at x_g = 2 m the heave block's
    // Schur complement is 453.70 − 300²·2²/576.27 < 0.
    let heave = kim2020_edited(
        "cg_x_m = 0.03\nmode = \"heave\"",
        "cg_x_m = 2.0\nmode = \"heave\"",
    );
    rejected_with(
        &heave,
        "scenario[11] (c_dist50_heave).cg_x_m = 2",
        "mass matrix not positive definite in heave mode",
    );
    rejected_with(
        &heave,
        "scenario[11] (c_dist50_heave).cg_x_m",
        "I_y - M_qdot = 453.7",
    );
    // The same CG in held mode only uses I_y − M_q̇: fine.
    let held = kim2020_edited(
        "cg_x_m = 0.03\nhorizon_s = 1500.0",
        "cg_x_m = 2.0\nhorizon_s = 1500.0",
    );
    problem::parse(&held, "held").expect("held mode only needs I_y - M_qdot > 0");
    // Free mode also couples surge through z_g.
    let free = kim2020_edited("cg_z_m = 0.0 ", "cg_z_m = 3.0 ");
    rejected_with(
        &free,
        "vehicle.cg_z_m = 3",
        "mass matrix not positive definite in free mode",
    );
}

#[test]
fn tuning_in_heave_mode_checks_its_designs_mass_matrix() {
    let text = kim2020_edited("seed = 2020", "seed = 2020\nmode = \"heave\"").replacen(
        "cg_x_m = -0.03",
        "cg_x_m = -2.5",
        1,
    );
    rejected_with(
        &text,
        "point[3] (h).cg_x_m = -2.5",
        "mass matrix not positive definite in heave mode",
    );
    rejected_with(
        &text,
        "point[3] (h).cg_x_m",
        "needed by tuning.mode = \"heave\"",
    );
    let boxed = kim2020_edited("seed = 2020", "seed = 2020\nmode = \"heave\"").replacen(
        "[-0.08, 0.08]",
        "[-0.08, 3.0]",
        1,
    );
    rejected_with(
        &boxed,
        "placement.cg_x_range_m[1] = 3",
        "needed by tuning.mode = \"heave\"",
    );
}

#[test]
fn mass_matrix_check_is_a_library_function() {
    use towfish_opt::model::{MassMatrixError, TranslationMode, check_mass_matrix};
    let p = kim2020();
    let d = p.design_at(0.0, 2.0);
    assert!(check_mass_matrix(&p.vehicle, &d, TranslationMode::Held).is_ok());
    let e: MassMatrixError =
        check_mass_matrix(&p.vehicle, &d, TranslationMode::Heave).expect_err("not PD");
    assert_eq!(e.mode, TranslationMode::Heave);
    assert_close("I_y - M_qdot", e.pitch_inertia, 453.7016, 1e-9);
    assert_close(
        "coupling",
        e.coupling(),
        300.0f64.powi(2) * 4.0 / 576.2693,
        1e-9,
    );
    assert!(check_mass_matrix(&p.vehicle, &p.design_at(0.0, 0.5), TranslationMode::Free).is_ok());
}

#[test]
fn a_problem_file_over_16_mib_is_refused_naming_the_path() {
    let mut text = problem::KIM2020_TOML.to_string();
    let line = format!("# {}\n", "x".repeat(1021));
    while text.len() <= 16 << 20 {
        text.push_str(&line);
    }
    let (_d, path) = temp_problem(&text);
    match problem::load(&path) {
        Err(e @ ProblemError::TooLarge { .. }) => {
            let msg = e.to_string();
            assert!(msg.contains("problem.toml: larger than 16 MiB"), "{msg}");
        }
        other => panic!("expected TooLarge, got {other:?}"),
    }
}

#[test]
fn tables_written_as_arrays_are_type_errors_naming_the_key() {
    let cases = [
        (
            kim2020_edited(
                "actuator = { time_constant_s = 0.05, rate_limit_degps = 20.0 }",
                "actuator = [0.05, 20.0]",
            ),
            "scenario[13] (c_actuator).actuator",
        ),
        (
            kim2020_edited(
                "disturbances = [{ moment_nm = 50.0, start_s = 5.0 }]",
                "disturbances = [[50.0, 5.0]]",
            ),
            "scenario[13] (c_actuator).disturbances[0]",
        ),
    ];
    for (text, key) in &cases {
        match problem::parse(text, "problem.toml") {
            Err(ProblemError::Syntax {
                key: Some(k),
                message,
                ..
            }) => {
                assert_eq!(&k, key);
                assert!(message.contains("expected a table"), "{message}");
            }
            other => panic!("{key}: expected a type error, got {other:?}"),
        }
    }
    // A whole section as an array of its values in field order.
    let text = "name = \"x\"\ncontroller = [3.0, 5.0, 0.01]\n";
    let err = problem::parse(text, "p.toml")
        .expect_err("rejected")
        .to_string();
    assert!(
        err.contains("expected a table") && err.contains("controller"),
        "{err}"
    );
}

#[test]
fn errors_name_the_entry_as_well_as_its_index() {
    // Checked values, mass-matrix checks and type errors alike: `scenario[8] (c_dist50).…`.
    let text = kim2020_edited(
        "cg_x_m = 0.03\ndisturbances = [{ moment_nm = 50.0",
        "cg_x_m = 1e9\ndisturbances = [{ moment_nm = 50.0",
    );
    rejected_with(&text, "scenario[8] (c_dist50).cg_x_m = 1e9", "must be in");
    let text = kim2020_edited("speed_mps = 1.2", "speed_mps = -1.2");
    rejected_with(&text, "envelope[1] (slow).speed_mps = -1.2", "must be in");
    let text = kim2020_edited("name = \"c_dist50\"", "name = \"c_dist50\"\nkp = \"high\"");
    match problem::parse(&text, "p.toml") {
        Err(ProblemError::Syntax { key: Some(k), .. }) => {
            assert_eq!(k, "scenario[8] (c_dist50).kp")
        }
        other => panic!("expected a type error, got {other:?}"),
    }
}

#[test]
fn a_duplicate_key_is_named_with_its_table() {
    let text = kim2020_edited("[controller]", "[controller]\nkd = 1.0");
    match problem::parse(&text, "p.toml") {
        Err(e @ ProblemError::Syntax { .. }) => {
            let msg = e.to_string();
            assert!(msg.contains("duplicate key `kd` in [controller]"), "{msg}");
        }
        other => panic!("expected a syntax error, got {other:?}"),
    }
    let text = kim2020_edited("[controller]", "[water]\n[controller]");
    let msg = problem::parse(&text, "p.toml").unwrap_err().to_string();
    assert!(msg.contains("duplicate key `water`"), "{msg}");
}

#[test]
fn a_file_that_is_not_utf8_is_refused_with_the_position_of_the_bad_byte() {
    let mut bytes = problem::KIM2020_TOML.as_bytes().to_vec();
    let at = problem::KIM2020_TOML.find("[controller]").unwrap();
    let line = problem::KIM2020_TOML[..at].matches('\n').count() + 1;
    bytes.splice(at..at, b"# caf\xe9\n".iter().copied());
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("latin1.toml");
    std::fs::write(&path, &bytes).unwrap();
    let msg = problem::load(&path).unwrap_err().to_string();
    assert!(
        msg.contains(&format!(
            "invalid UTF-8 at line {line}, column 6 (byte {}, 0xe9)",
            at + 5
        )),
        "{msg}"
    );
}
