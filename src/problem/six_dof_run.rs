//! The six-degree-of-freedom keys of a `[[scenario]]` (`mode = "6dof"`, MODEL.md section 11):
//! the lateral initial state, the lateral load steps, the roll target and roll gains.

use super::bounds::Num;
use super::checker::Checker;
use super::file::{ModeFile, ScenarioFile};
use super::keys::{Key, roll_moments as R, scenario as K, side_forces as F, yaw_moments as Y};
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
    // Unset: the declared default (no lateral offset, no roll target).
    let mut value = |k: &Key, v: Option<f64>| c.key_at_or(key, k, v, k.real_default());
    let mut spec = SixDofSpec {
        initial_roll: value(&K::INITIAL_ROLL_DEG, s.initial_roll_deg).to_radians(),
        initial_yaw: value(&K::INITIAL_YAW_DEG, s.initial_yaw_deg).to_radians(),
        initial_roll_rate: value(&K::INITIAL_ROLL_RATE_DEGPS, s.initial_roll_rate_degps)
            .to_radians(),
        initial_yaw_rate: value(&K::INITIAL_YAW_RATE_DEGPS, s.initial_yaw_rate_degps).to_radians(),
        initial_sway: value(&K::INITIAL_SWAY_MPS, s.initial_sway_mps),
        roll_target: value(&K::ROLL_TARGET_DEG, s.roll_target_deg).to_radians(),
        ..SixDofSpec::default()
    };
    let gain = |c: &mut Checker, k: &Key, v: Option<f64>| v.map(|x| c.key_at(key, k, x));
    spec.roll_kp = gain(c, &K::ROLL_KP, s.roll_kp);
    spec.roll_kd = gain(c, &K::ROLL_KD, s.roll_kd);
    spec.roll_ki = gain(c, &K::ROLL_KI, s.roll_ki);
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
    let mut list = |magnitude: &Key, start: &Key, given: &[(f64, f64)]| {
        steps(c, key, (magnitude, start), given, horizon)
    };
    spec.roll_moments = list(&R::MOMENT_NM, &R::START_S, &moments(&s.roll_moments));
    spec.yaw_moments = list(&Y::MOMENT_NM, &Y::START_S, &moments(&s.yaw_moments));
    spec.side_forces = list(&F::FORCE_N, &F::START_S, &forces);
    (c.errors.len() == before).then_some(spec)
}

/// The steps `(magnitude, start_s)` of one list of a scenario, keyed by the list's
/// declarations `(magnitude, start)`: each magnitude inside its bound and each start in
/// [0, horizon).
fn steps(
    c: &mut Checker,
    key: &str,
    (magnitude_key, start_key): (&Key, &Key),
    given: &[(f64, f64)],
    horizon: f64,
) -> Vec<LateralStep> {
    // `scenario.roll_moments.moment_nm` is entry j of `roll_moments` in the scenario at `key`.
    let list = magnitude_key.table().rsplit('.').next().unwrap_or_default();
    given
        .iter()
        .enumerate()
        .map(|(j, &(magnitude, start))| {
            let at = format!("{key}.{list}[{j}]");
            LateralStep {
                magnitude: c.key_at(&at, magnitude_key, magnitude),
                start: c.check(
                    &format!("{at}.{}", start_key.leaf()),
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
        (K::INITIAL_ROLL_DEG.leaf(), num(s.initial_roll_deg)),
        (K::INITIAL_YAW_DEG.leaf(), num(s.initial_yaw_deg)),
        (
            K::INITIAL_ROLL_RATE_DEGPS.leaf(),
            num(s.initial_roll_rate_degps),
        ),
        (
            K::INITIAL_YAW_RATE_DEGPS.leaf(),
            num(s.initial_yaw_rate_degps),
        ),
        (K::INITIAL_SWAY_MPS.leaf(), num(s.initial_sway_mps)),
        ("roll_moments", list(s.roll_moments.is_some())),
        ("yaw_moments", list(s.yaw_moments.is_some())),
        ("side_forces", list(s.side_forces.is_some())),
        (K::ROLL_TARGET_DEG.leaf(), num(s.roll_target_deg)),
        (K::ROLL_KP.leaf(), num(s.roll_kp)),
        (K::ROLL_KD.leaf(), num(s.roll_kd)),
        (K::ROLL_KI.leaf(), num(s.roll_ki)),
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
