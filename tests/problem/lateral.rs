//! The six-degree-of-freedom keys of a problem file (MODEL.md section 11): the sway, roll and
//! yaw coefficients of `[vehicle]` and their body-of-revolution defaults,
//! `elevators.lateral_offset_m`, `[fins]`, the roll gains and `placement.roll_reserve_deg`.

use crate::common;
use common::validation::{errors_of, parsed, rejected_with};
use common::*;
use towfish_opt::analysis::place;
use towfish_opt::model::{KIM2020_ELEVATOR_OFFSET_M, roll_fin_damping};
use towfish_opt::problem::{self, KIM2020_TOML, Problem, ProblemError};

const TOL: f64 = 1e-12;

#[track_caller]
fn close(got: f64, want: f64, tol: f64, what: &str) {
    assert!(
        (got - want).abs() <= tol,
        "{what}: got {got}, want {want} (±{tol})"
    );
}

/// kim2020 with lines added after the first line that starts with `anchor`.
fn kim2020_with(anchor: &str, added: &str) -> String {
    let line = KIM2020_TOML
        .lines()
        .find(|l| l.starts_with(anchor))
        .unwrap_or_else(|| panic!("fixture: no line starting {anchor:?}"));
    bare_edited(line, &format!("{line}\n{added}"))
}

/// The elevators' roll damping of kim2020 at offset `y_e`, from MODEL.md §11's formula with
/// the file's numbers: −n ½ρ u₀ s C_Lα y_e², C_Lα = 0.11/deg in 1/rad.
fn kim2020_roll_damping(y_e: f64) -> f64 {
    let c_l_alpha = 0.11 * 180.0 / std::f64::consts::PI;
    -2.0 * 0.5 * 1024.0 * 1.5 * 0.025 * c_l_alpha * y_e * y_e
}

#[test]
fn kim2020_lateral_takes_the_model_section_11_symmetry_defaults() {
    let p = kim2020();
    let l = &p.lateral;
    close(l.y_vdot, -276.2693, TOL, "Y_vdot = Z_wdot");
    close(l.n_rdot, -144.4516, TOL, "N_rdot = M_qdot");
    close(l.y_v, -200.0, TOL, "Y_v = Z_w");
    close(l.n_r, -200.0, TOL, "N_r = M_q");
    close(l.y_vv, -300.0, TOL, "Y_|v|v = Z_|w|w");
    close(l.n_rr, -300.0, TOL, "N_|r|r = M_|q|q");
    close(l.inertia_z, 309.25, TOL, "I_z = I_y");
    close(
        l.inertia_x,
        0.5 * 300.0 * 0.2 * 0.2,
        TOL,
        "I_x = m (D/2)^2 / 2",
    );
    close(l.inertia_x, 6.0, TOL, "I_x");
    close(l.k_pdot, 0.0, 0.0, "K_pdot");
    close(l.k_pp, 0.0, 0.0, "K_|p|p");
    close(l.y_g, 0.0, 0.0, "y_g");
    close(l.elevator_offset, 0.35, TOL, "y_e");
    close(
        l.elevator_offset,
        KIM2020_ELEVATOR_OFFSET_M,
        0.0,
        "y_e is the model's",
    );
    close(l.fin_area, 0.05, TOL, "s_v = 2 s");
    close(l.fin_lever, 1.7, TOL, "l_v = l_e");
    close(l.k_p, kim2020_roll_damping(0.35), TOL, "K_p = K_p,roll");
    close(l.k_p, -29.647, 1e-3, "K_p, kg m^2/s");
    assert_eq!((l.roll.kp, l.roll.kd, l.roll.ki), (0.0, 0.0, 0.0));
    assert!(l.roll.is_off());
    assert_eq!(p.placement.roll_reserve, 0.0);
}

#[test]
fn the_elevator_offset_changes_no_three_dof_result() {
    let with = parsed(&kim2020_bare());
    let without = parsed(&bare_edited("lateral_offset_m = 0.35", "# no offset"));
    assert_eq!(without.lateral.elevator_offset, 0.0);
    assert_eq!(without.lateral.k_p, 0.0, "no offset, no roll damping");
    let (mut a, b) = (with.clone(), without);
    a.lateral = b.lateral.clone();
    assert_eq!(a, b, "only the lateral data differ");
    // Everything `place` says but its roll block (whose damping is the offset's) is the same.
    let placed = |p: &Problem| {
        let mut v = serde_json::to_value(place(p, None).unwrap()).unwrap();
        v.as_object_mut()
            .unwrap()
            .remove("roll")
            .expect("a roll block");
        v
    };
    assert_eq!(placed(&with), placed(&b));
}

#[test]
fn each_lateral_key_overrides_its_default() {
    let text = kim2020_with(
        "cg_z_m",
        "added_mass_sway_kg = -250.0\n\
         added_mass_roll_kgm2 = -1.5\n\
         added_mass_yaw_kgm2 = -130.0\n\
         damping_sway_kgps = -180.0\n\
         damping_roll_kgm2ps = -12.0\n\
         damping_yaw_kgm2ps = -190.0\n\
         quad_damping_sway_kgpm = -280.0\n\
         quad_damping_roll_kgm2 = -2.5\n\
         quad_damping_yaw_kgm2 = -290.0\n\
         inertia_roll_kgm2 = 7.5\n\
         inertia_yaw_kgm2 = 320.0\n\
         cg_y_m = 0.01",
    );
    let text = text.replace("lateral_offset_m = 0.35", "lateral_offset_m = 0.4");
    let text = text.replace(
        "\n[controller]",
        "\n[fins]\narea_m2 = 0.08\nlever_arm_m = 1.9\n\n[controller]",
    );
    let text = text.replace(
        "anti_windup = false",
        "anti_windup = false\nroll_kp = 2.0\nroll_kd = 0.5\nroll_ki = 0.1",
    );
    let text = text.replace(
        "margin_tolerance_nm = 1.0",
        "margin_tolerance_nm = 1.0\nroll_reserve_deg = 5.0",
    );
    let p = parsed(&text);
    let l = &p.lateral;
    let got = [
        l.y_vdot,
        l.k_pdot,
        l.n_rdot,
        l.y_v,
        l.k_p,
        l.n_r,
        l.y_vv,
        l.k_pp,
        l.n_rr,
        l.inertia_x,
        l.inertia_z,
        l.y_g,
        l.elevator_offset,
        l.fin_area,
        l.fin_lever,
        l.roll.kp,
        l.roll.kd,
        l.roll.ki,
    ];
    let want = [
        -250.0, -1.5, -130.0, -180.0, -12.0, -190.0, -280.0, -2.5, -290.0, 7.5, 320.0, 0.01, 0.4,
        0.08, 1.9, 2.0, 0.5, 0.1,
    ];
    assert_eq!(got, want);
    close(
        p.placement.roll_reserve,
        5.0f64.to_radians(),
        TOL,
        "roll reserve, rad",
    );
    // The pitch-plane data are the file's own.
    assert_eq!(p.vehicle, kim2020().vehicle);
}

#[test]
fn unset_coefficients_follow_the_keys_they_default_from() {
    // K_p,roll scales with y_e^2; the fins follow the elevators; I_x follows the diameter.
    let text = bare_edited("lateral_offset_m = 0.35", "lateral_offset_m = 0.5")
        .replace("area_m2 = 0.025", "area_m2 = 0.03")
        .replace("lever_arm_m = 1.7 ", "lever_arm_m = 1.6 ")
        .replace("diameter_m = 0.4", "diameter_m = 0.5");
    let l = parsed(&text).lateral;
    close(l.fin_area, 0.06, TOL, "s_v = 2 s");
    close(l.fin_lever, 1.6, TOL, "l_v = l_e");
    close(
        l.inertia_x,
        0.5 * 300.0 * 0.25 * 0.25,
        TOL,
        "I_x = m (D/2)^2 / 2",
    );
    close(
        l.k_p,
        kim2020_roll_damping(0.5) * 0.03 / 0.025,
        TOL,
        "K_p,roll at y_e = 0.5 m, s = 0.03 m^2",
    );
    close(l.k_p, -72.605, 1e-3, "K_p, kg m^2/s");
    // Only one fin key given: the other keeps its default.
    let l = parsed(&bare_edited(
        "\n[controller]",
        "\n[fins]\nlever_arm_m = 2.0\n\n[controller]",
    ))
    .lateral;
    close(l.fin_area, 0.05, TOL, "s_v default");
    close(l.fin_lever, 2.0, TOL, "l_v given");
    // No fins at all is allowed.
    let l = parsed(&bare_edited(
        "\n[controller]",
        "\n[fins]\narea_m2 = 0.0\n\n[controller]",
    ))
    .lateral;
    assert_eq!(l.fin_area, 0.0);
}

#[test]
fn roll_inertia_is_zero_without_the_diameter_or_its_key() {
    let no_diameter = bare_edited("diameter_m = 0.4\n", "");
    assert_eq!(parsed(&no_diameter).lateral.inertia_x, 0.0);
    let given = no_diameter.replace("cg_z_m = 0.0", "cg_z_m = 0.0\ninertia_roll_kgm2 = 5.5");
    close(parsed(&given).lateral.inertia_x, 5.5, 0.0, "I_x given");
}

#[test]
fn table_foil_roll_damping_uses_the_tables_slope_at_zero() {
    let p = kim2020_naca0018();
    let e = &p.elevators;
    let slope = e.lift_slope_at_zero(p.tow.speed, p.water.kinematic_viscosity);
    let linear = 0.11 * 180.0 / std::f64::consts::PI;
    close(
        slope,
        6.2758,
        1e-4,
        "C_L,alpha of NACA 0018 at Re 157,563, 1/rad",
    );
    assert!(
        (slope - linear).abs() > 0.02,
        "the table's slope {slope}/rad is not the paper's {linear}/rad"
    );
    let want = roll_fin_damping(e, p.water.density, p.tow.speed, slope, 0.35);
    close(p.lateral.k_p, want, TOL, "K_p,roll with the table's slope");
    close(p.lateral.k_p, -29.521, 1e-3, "K_p, kg m^2/s");
    assert!(
        (p.lateral.k_p - kim2020_roll_damping(0.35)).abs() > 0.1,
        "differs from the linear foil's"
    );
    close(p.lateral.elevator_offset, 0.35, 0.0, "y_e");
}

#[test]
fn bad_lateral_values_are_rejected_naming_the_key() {
    let vehicle = |line: &str| kim2020_with("cg_z_m", line);
    let controller = |line: &str| kim2020_with("anti_windup", line);
    let placement = |line: &str| kim2020_with("margin_tolerance_nm", line);
    let fins = |line: &str| {
        bare_edited(
            "\n[controller]",
            &format!("\n[fins]\n{line}\n\n[controller]"),
        )
    };
    let cases = [
        (
            vehicle("inertia_roll_kgm2 = -6.0"),
            "vehicle.inertia_roll_kgm2 = -6",
            "must be in [1e-6, 1e12] kg m^2",
        ),
        (
            vehicle("inertia_yaw_kgm2 = 0.0"),
            "vehicle.inertia_yaw_kgm2 = 0",
            "must be in [1e-6, 1e12] kg m^2",
        ),
        (
            vehicle("added_mass_sway_kg = nan"),
            "vehicle.added_mass_sway_kg = NaN",
            "must be a finite number",
        ),
        (
            vehicle("added_mass_roll_kgm2 = 1.0"),
            "vehicle.added_mass_roll_kgm2 = 1",
            "must be in [-1e12, 0] kg m^2 (SNAME sign convention",
        ),
        (
            vehicle("damping_roll_kgm2ps = 5.0"),
            "vehicle.damping_roll_kgm2ps = 5",
            "must be in [-1e12, 0] kg m^2/s",
        ),
        (
            vehicle("quad_damping_yaw_kgm2 = inf"),
            "vehicle.quad_damping_yaw_kgm2 = inf",
            "must be a finite number",
        ),
        (
            vehicle("damping_sway_kgps = -1e300"),
            "vehicle.damping_sway_kgps = -1e300",
            "must be in [-1e8, 0] kg/s",
        ),
        (
            vehicle("cg_y_m = 1e300"),
            "vehicle.cg_y_m = 1e300",
            "must be in [-100, 100] m",
        ),
        (
            bare_edited("lateral_offset_m = 0.35", "lateral_offset_m = -0.35"),
            "elevators.lateral_offset_m = -0.35",
            "must be in [0, 100] m",
        ),
        (
            fins("area_m2 = -0.01"),
            "fins.area_m2 = -0.01",
            "must be in [0, 100] m^2",
        ),
        (
            fins("lever_arm_m = -1.0"),
            "fins.lever_arm_m = -1",
            "must be in [0, 100] m",
        ),
        (
            controller("roll_kd = -1.0"),
            "controller.roll_kd = -1",
            "must be in [0, 10000]",
        ),
        (
            placement("roll_reserve_deg = 30.0"),
            "placement.roll_reserve_deg = 30",
            "must be below elevators.max_deflection_deg = 30",
        ),
        (
            placement("roll_reserve_deg = -1.0"),
            "placement.roll_reserve_deg = -1",
            "must be in [0, 90] deg",
        ),
    ];
    for (text, prefix, reason) in &cases {
        rejected_with(text, prefix, reason);
        assert_eq!(errors_of(text).len(), 1, "{prefix}: {:?}", errors_of(text));
    }
}

#[test]
fn a_roll_gain_without_an_elevator_offset_is_rejected_naming_the_gain() {
    const NO_AUTHORITY: &str =
        "needs elevators.lateral_offset_m > 0 (the elevators have no roll authority)";
    for offset in ["# no offset", "lateral_offset_m = 0.0"] {
        let text = bare_edited("lateral_offset_m = 0.35", offset).replace(
            "anti_windup = false",
            "anti_windup = false\nroll_kp = 2.0\nroll_ki = 0.1",
        );
        let errors = errors_of(&text);
        assert_eq!(
            errors,
            [
                format!("controller.roll_kp = 2: {NO_AUTHORITY}"),
                format!("controller.roll_ki = 0.1: {NO_AUTHORITY}"),
            ],
            "{offset}"
        );
    }
    // Zero gains need no offset (the paper's case).
    let text = bare_edited("lateral_offset_m = 0.35", "# no offset")
        .replace("anti_windup = false", "anti_windup = false\nroll_kp = 0.0");
    assert!(parsed(&text).lateral.roll.is_off());
}

#[test]
fn reserve_just_below_the_deflection_limit_is_accepted() {
    let text = bare_edited(
        "margin_tolerance_nm = 1.0",
        "margin_tolerance_nm = 1.0\nroll_reserve_deg = 29.5",
    );
    close(
        parsed(&text).placement.roll_reserve,
        29.5f64.to_radians(),
        TOL,
        "roll reserve, rad",
    );
}

#[test]
fn unknown_fins_key_is_a_syntax_error_naming_it() {
    let text = bare_edited("\n[controller]", "\n[fins]\nspan_m = 0.3\n\n[controller]");
    match problem::parse(&text, "problem.toml") {
        Err(ProblemError::Syntax { key, message, .. }) => {
            assert_eq!(key.as_deref(), Some("fins.span_m"));
            assert!(message.contains("unknown field `span_m`"), "{message}");
            assert!(
                message.contains("lever_arm_m"),
                "lists the known keys: {message}"
            );
        }
        other => panic!("expected a syntax error, got {other:?}"),
    }
}

/// A foil table stalls below δ_max: the reserve must leave pitch some of the usable deflection
/// at every condition (NACA 0018 at 1.5 m/s: δ_u = 10°), else `place`'s minimum area would have
/// no capacity to scale.
#[test]
fn reserve_beyond_the_stall_is_rejected_naming_the_condition() {
    let naca = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/problems/kim2020-naca0018.toml"
    ))
    .unwrap();
    let with = |deg: f64| {
        let text = naca.replacen(
            "[placement]\n",
            &format!("[placement]\nroll_reserve_deg = {deg}\n"),
            1,
        );
        problem::parse(&text, "p.toml")
    };
    match with(12.0) {
        Err(ProblemError::Invalid { errors, .. }) => {
            let e: Vec<String> = errors.iter().map(|e| e.to_string()).collect();
            assert!(
                e.iter()
                    .any(|e| e.starts_with("placement.roll_reserve_deg = 12")
                        && e.contains("usable deflection 10.000 deg")
                        && e.contains("\"nominal\"")),
                "{e:#?}"
            );
        }
        other => panic!("expected rejection, got {other:?}"),
    }
    close(
        with(3.0).unwrap().placement.roll_reserve,
        3f64.to_radians(),
        TOL,
        "3 deg accepted",
    );
}
