//! `[cable]` and the cable keys of envelope entries (MODEL.md section 9): the cable's values,
//! and each condition's cable resolved (its depth from a length, its length from a depth, or
//! its speed from both).

use super::bounds::{self as b, Num};
use super::checker::Checker;
use super::file::{CableFile, ConditionFile};
use super::keys::cable as K;
use crate::cable::{
    AxialDamping, Cable, LengthForDepth, SpeedForDepth, TowedCable, length_for_depth,
    mass_from_weight_in_water, speed_for_depth, weight_in_water_from_mass,
};
use crate::model::{CableAtCondition, CableGiven, Water};

/// `[cable]`, checked; `None` when any of its values is rejected (or the water it needs is).
pub(super) fn validate_cable(c: &mut Checker, f: &CableFile, water: &Water) -> Option<Cable> {
    let before = c.errors.len();
    let diameter = c.key(&K::DIAMETER_M, f.diameter_m);
    let weight_in_water = match (f.weight_in_water_npm, f.mass_kgpm) {
        (Some(w), None) => c.key(&K::WEIGHT_IN_WATER_NPM, w),
        (None, Some(m)) => {
            let m = c.key(&K::MASS_KGPM, m);
            let w = weight_in_water_from_mass(m, diameter, water.density);
            if c.errors.len() == before
                && b::DENSITY_KGPM3.contains(water.density)
                && !b::CABLE_WEIGHT_NPM.contains(w)
            {
                c.fail(
                    "cable.mass_kgpm",
                    Num(m),
                    &format!(
                        "gives a weight in water (m - rho pi d^2/4) g = {} N/m; it must be in {} \
                         (a cable that floats is not the cable MODEL.md section 9 tows)",
                        Num(w),
                        b::CABLE_WEIGHT_NPM
                    ),
                );
            }
            w
        }
        (Some(_), Some(m)) => {
            c.fail(
                "cable.mass_kgpm",
                Num(m),
                "give weight_in_water_npm or mass_kgpm, not both",
            );
            f64::NAN
        }
        (None, None) => {
            c.fail(
                "cable",
                "{..}",
                "needs weight_in_water_npm (N/m) or mass_kgpm (kg/m)",
            );
            f64::NAN
        }
    };
    let mass_per_length = f
        .mass_kgpm
        .unwrap_or_else(|| mass_from_weight_in_water(weight_in_water, diameter, water.density));
    let cable = Cable {
        diameter,
        weight_in_water,
        normal_drag_coefficient: c.key(&K::NORMAL_DRAG_COEFFICIENT, f.normal_drag_coefficient),
        tangential_drag_coefficient: c.key(
            &K::TANGENTIAL_DRAG_COEFFICIENT,
            f.tangential_drag_coefficient,
        ),
        axial_stiffness: c.opt_key(&K::AXIAL_STIFFNESS_N, f.axial_stiffness_n),
        length: c.opt_key(&K::LENGTH_M, f.length_m),
        breaking_load: c.opt_key(&K::BREAKING_LOAD_N, f.breaking_load_n),
        max_length: c.opt_key(&K::MAX_LENGTH_M, f.max_length_m),
        mass_per_length,
        added_mass_coefficient: c.key(&K::ADDED_MASS_COEFFICIENT, f.added_mass_coefficient),
        axial_damping: axial_damping(c, f),
    };
    if let (Some(l), Some(max)) = (cable.length, cable.max_length) {
        within_winch(c, "cable.length_m", l, max);
    }
    (c.errors.len() == before).then_some(cable)
}

/// `axial_damping_ns` (B) or `axial_damping_ratio` (ζ; the default when neither is given).
fn axial_damping(c: &mut Checker, f: &CableFile) -> AxialDamping {
    match (f.axial_damping_ns, f.axial_damping_ratio) {
        (Some(ns), None) => AxialDamping::Coefficient(c.key(&K::AXIAL_DAMPING_NS, ns)),
        (None, ratio) => AxialDamping::Ratio(c.key(
            &K::AXIAL_DAMPING_RATIO,
            ratio.unwrap_or(super::file::DEFAULT_AXIAL_DAMPING_RATIO),
        )),
        (Some(_), Some(r)) => {
            c.fail(
                "cable.axial_damping_ratio",
                Num(r),
                "give axial_damping_ns or axial_damping_ratio, not both",
            );
            AxialDamping::Ratio(r)
        }
    }
}

/// A cable length `l` at `key` no longer than the winch's `max` (when both are valid lengths;
/// otherwise their own keys say so).
pub(super) fn within_winch(c: &mut Checker, key: &str, l: f64, max: f64) {
    let valid = |x: f64| b::CABLE_LENGTH_M.contains(x);
    if valid(l) && valid(max) && l > max {
        c.fail(
            key,
            Num(l),
            &format!(
                "is more than the winch holds (max_length_m = {} m)",
                Num(max)
            ),
        );
    }
}

/// An envelope entry's own cable keys, checked: (cable_length_m, depth_m).
pub(super) fn entry_keys(
    c: &mut Checker,
    key: &str,
    k: &ConditionFile,
    cable: Option<&CableFile>,
) -> (Option<f64>, Option<f64>) {
    let length = k
        .cable_length_m
        .map(|l| c.key_at(key, &super::keys::envelope::CABLE_LENGTH_M, l));
    let depth = k
        .depth_m
        .map(|d| c.key_at(key, &super::keys::envelope::DEPTH_M, d));
    if let (Some(l), Some(max)) = (length, cable.and_then(|f| f.max_length_m)) {
        within_winch(c, &format!("{key}.cable_length_m"), l, max);
    }
    if cable.is_none() {
        for (name, v) in [("cable_length_m", length), ("depth_m", depth)] {
            if let Some(v) = v {
                c.fail(
                    format!("{key}.{name}"),
                    Num(v),
                    "needs a [cable] table (diameter_m, weight_in_water_npm or mass_kgpm, ...)",
                );
            }
        }
    }
    if let (Some(u), Some(_), Some(_)) = (k.speed_mps, length, depth) {
        c.fail(
            format!("{key}.speed_mps"),
            Num(u),
            "is over-determined: cable_length_m and depth_m together set the speed (leave \
             speed_mps out, or drop one of them)",
        );
    }
    (length, depth)
}

/// The speed at which `length` of cable tows the towfish at `depth`, within the speed bounds;
/// `forces(u)` are the entry's (f_cx, f_cz) at speed u. Records why on `{key}.depth_m` and
/// returns NaN when no speed does.
pub(super) fn speed_for(
    c: &mut Checker,
    key: &str,
    cable: &Cable,
    density: f64,
    (length, depth): (f64, f64),
    forces: impl Fn(f64) -> (f64, f64),
) -> f64 {
    let at = |u: f64| {
        let (f_cx, f_cz) = forces(u);
        TowedCable::new(cable, u, density, f_cx, f_cz)
    };
    let key = format!("{key}.depth_m");
    let (lo, hi) = (b::SPEED_MPS.lo, b::SPEED_MPS.hi);
    match speed_for_depth(at, length, depth, (lo, hi)) {
        Ok(SpeedForDepth::Reached { speed, .. }) => return speed,
        Ok(miss) => c.fail(&key, Num(depth), &miss.why_not(length).unwrap_or_default()),
        Err(e) => c.fail(
            &key,
            Num(depth),
            &format!("the cable integration failed: {e}"),
        ),
    }
    f64::NAN
}

/// The cable at a condition of speed `speed` and tow force (`f_cx`, `f_cz`): from the entry's
/// length or depth (or the cable's default length); `None` when there is neither. Records why
/// on the entry's key when a depth needs more cable than there is.
#[allow(clippy::too_many_arguments)]
pub(super) fn cable_at(
    c: &mut Checker,
    key: &str,
    cable: &Cable,
    density: f64,
    (speed, f_cx, f_cz): (f64, f64, f64),
    (length, depth): (Option<f64>, Option<f64>),
) -> Option<CableAtCondition> {
    let towed = TowedCable::new(cable, speed, density, f_cx, f_cz);
    let (given, result) = match (length, depth) {
        (Some(l), Some(_)) => (CableGiven::LengthAndDepth, towed.at_length(l).map(Some)),
        (Some(l), None) => (CableGiven::Length, towed.at_length(l).map(Some)),
        (None, Some(d)) => (
            CableGiven::Depth,
            length_for_depth(cable, &towed, d).map(|r| match r {
                LengthForDepth::Reached(p) => Some(p),
                miss => {
                    let why = miss.why_not(speed, cable.max_length.is_some());
                    c.fail(format!("{key}.depth_m"), Num(d), &why.unwrap_or_default());
                    None
                }
            }),
        ),
        (None, None) => match cable.length {
            Some(l) => (CableGiven::DefaultLength, towed.at_length(l).map(Some)),
            None => return None,
        },
    };
    match result {
        Ok(p) => p.map(|p| CableAtCondition {
            given,
            length: p.arc_length,
            depth: p.depth,
            layback: p.layback,
            top_tension: p.tension,
        }),
        Err(e) => {
            c.fail(key, "{..}", &format!("the cable integration failed: {e}"));
            None
        }
    }
}
