//! The six-degree-of-freedom keys of a `[[scenario]]` (`mode = "6dof"`, MODEL.md section 11):
//! the lateral initial state, the lateral load steps, the roll target and roll gains.

use super::bounds::{self as b, Bound, Num};
use super::checker::Checker;
use super::file::{ModeFile, ScenarioFile};
use crate::model::{LateralStep, SixDofSpec};

/// The scenario's 6-DOF run, checked: `None` for any other mode (whose 6-DOF keys are then
/// errors naming them) and when a value is rejected.
pub(super) fn validate_six_dof(
    c: &mut Checker,
    key: &str,
    s: &ScenarioFile,
    horizon: f64,
) -> Option<SixDofSpec> {
    if !matches!(s.mode, ModeFile::SixDof) {
        only_with_six_dof_mode(c, key, s);
        return None;
    }
    let before = c.errors.len();
    let mut value = |name: &str, v: Option<f64>, bound: &Bound| {
        v.map_or(0.0, |x| c.bounded(&format!("{key}.{name}"), x, bound))
    };
    let mut spec = SixDofSpec {
        initial_roll: value("initial_roll_deg", s.initial_roll_deg, &b::ROLL_ANGLE_DEG)
            .to_radians(),
        initial_yaw: value("initial_yaw_deg", s.initial_yaw_deg, &b::YAW_ANGLE_DEG).to_radians(),
        initial_roll_rate: value(
            "initial_roll_rate_degps",
            s.initial_roll_rate_degps,
            &b::ANGULAR_RATE_DEGPS,
        )
        .to_radians(),
        initial_yaw_rate: value(
            "initial_yaw_rate_degps",
            s.initial_yaw_rate_degps,
            &b::ANGULAR_RATE_DEGPS,
        )
        .to_radians(),
        initial_sway: value("initial_sway_mps", s.initial_sway_mps, &b::SWAY_MPS),
        roll_target: value("roll_target_deg", s.roll_target_deg, &b::ROLL_TARGET_DEG).to_radians(),
        ..SixDofSpec::default()
    };
    let gain = |c: &mut Checker, name: &str, v: Option<f64>| {
        v.map(|x| c.bounded(&format!("{key}.{name}"), x, &b::GAIN))
    };
    spec.roll_kp = gain(c, "roll_kp", s.roll_kp);
    spec.roll_kd = gain(c, "roll_kd", s.roll_kd);
    spec.roll_ki = gain(c, "roll_ki", s.roll_ki);
    let moments = |list: &Option<Vec<super::file::StepFile>>| -> Vec<(f64, f64)> {
        list.iter()
            .flatten()
            .map(|d| (d.moment_nm, d.start_s))
            .collect()
    };
    let forces: Vec<(f64, f64)> = s
        .side_forces
        .iter()
        .flatten()
        .map(|d| (d.force_n, d.start_s))
        .collect();
    let mut list = |name, magnitude_key, given: &[(f64, f64)], bound| {
        steps(c, key, name, magnitude_key, given, bound, horizon)
    };
    spec.roll_moments = list(
        "roll_moments",
        "moment_nm",
        &moments(&s.roll_moments),
        &b::MOMENT_NM,
    );
    spec.yaw_moments = list(
        "yaw_moments",
        "moment_nm",
        &moments(&s.yaw_moments),
        &b::MOMENT_NM,
    );
    spec.side_forces = list("side_forces", "force_n", &forces, &b::SIDE_FORCE_N);
    (c.errors.len() == before).then_some(spec)
}

/// The steps `(magnitude, start_s)` of the list `list`, each magnitude inside `bound` and each
/// start in [0, horizon).
fn steps(
    c: &mut Checker,
    key: &str,
    list: &str,
    magnitude_key: &str,
    given: &[(f64, f64)],
    bound: &Bound,
    horizon: f64,
) -> Vec<LateralStep> {
    given
        .iter()
        .enumerate()
        .map(|(j, &(magnitude, start))| {
            let at = format!("{key}.{list}[{j}]");
            LateralStep {
                magnitude: c.bounded(&format!("{at}.{magnitude_key}"), magnitude, bound),
                start: c.check(
                    &format!("{at}.start_s"),
                    start,
                    |t| t >= 0.0 && t < horizon,
                    "must be in [0, horizon_s)",
                ),
            }
        })
        .collect()
}

/// The 6-DOF keys of a scenario that is not a 6-DOF run: each an error naming it.
fn only_with_six_dof_mode(c: &mut Checker, key: &str, s: &ScenarioFile) {
    let num = |v: Option<f64>| v.map(|x| Num(x).to_string());
    let list = |given: bool| given.then(|| "[..]".to_string());
    let given: [(&str, Option<String>); 12] = [
        ("initial_roll_deg", num(s.initial_roll_deg)),
        ("initial_yaw_deg", num(s.initial_yaw_deg)),
        ("initial_roll_rate_degps", num(s.initial_roll_rate_degps)),
        ("initial_yaw_rate_degps", num(s.initial_yaw_rate_degps)),
        ("initial_sway_mps", num(s.initial_sway_mps)),
        ("roll_moments", list(s.roll_moments.is_some())),
        ("yaw_moments", list(s.yaw_moments.is_some())),
        ("side_forces", list(s.side_forces.is_some())),
        ("roll_target_deg", num(s.roll_target_deg)),
        ("roll_kp", num(s.roll_kp)),
        ("roll_kd", num(s.roll_kd)),
        ("roll_ki", num(s.roll_ki)),
    ];
    for (name, value) in given {
        if let Some(v) = value {
            c.fail(
                format!("{key}.{name}"),
                v,
                "is only valid with mode = \"6dof\" (a six-degree-of-freedom run, MODEL.md §11)",
            );
        }
    }
}
