//! `[requirements]`: what a design must achieve, the numbers `towfish-opt design` verifies on
//! its recommended configuration (every key optional; [`crate::model::Requirements`]).

use super::Default::Int;
use super::Key;
use crate::problem::bounds as b;

pub const MARGIN_NM: Key = Key::real("requirements.margin_nm", b::MOMENT_OR_ZERO_NM, "N·m")
    .unset("placement.required_margin_nm (its alias), else none")
    .shown("required margin", "")
    .doc("Static worst-case elevator margin over the envelope at the recommended placement.");
pub const SETTLING_S: Key = Key::real("requirements.settling_s", b::REQUIRED_TIME_S, "s")
    .unset("no limit")
    .shown("required settling time", "")
    .doc("Worst step settling time over the tuning set (needs `[tuning]`).");
pub const PITCH_RMS_DEG: Key =
    Key::real("requirements.pitch_rms_deg", b::REQUIRED_ANGLE_DEG, "deg")
        .unset("no limit")
        .shown("required pitch RMS", "")
        .doc(
            "One number for every sea state of tuning.sea_states, or `{ ss4 = 1.0 }` per sea \
             state: mean + 2 standard errors over `seeds` cable runs (needs a sea set).",
        );
pub const SEEDS: Key = Key::int("requirements.seeds", b::SEEDS)
    .or(Int(crate::model::DEFAULT_SEEDS as i64))
    .shown("sea realisations", "")
    .doc("Realisations of each sea state the sea requirements are judged over.");
pub const PEAK_PITCH_DEG: Key =
    Key::real("requirements.peak_pitch_deg", b::REQUIRED_ANGLE_DEG, "deg")
        .unset("no limit")
        .shown("required peak pitch", "")
        .doc("Largest absolute pitch error θ − θ_d in the sea runs (needs a sea set).");
pub const ELEVATOR_RATE_RMS_DEGPS: Key = Key::real(
    "requirements.elevator_rate_rms_degps",
    b::REQUIRED_RATE_DEGPS,
    "deg/s",
)
.unset("no limit")
.shown("required elevator rate RMS", "")
.doc("RMS elevator rate in the sea runs (needs a sea set).");
pub const HEEL_DEG: Key = Key::real("requirements.heel_deg", b::REQUIRED_ANGLE_DEG, "deg")
    .unset("no limit")
    .shown("required heel", "")
    .doc(
        "Largest absolute heel φ after the tuning set's roll steps, 6-DOF (needs `[tuning]` and \
         elevators.lateral_offset_m > 0).",
    );
pub const HEADING_STABLE: Key = Key::flag("requirements.heading_stable", true)
    .unset("required when roll control is on")
    .doc("Every linearised 6-DOF loop stable.");
pub const CABLE_SAFETY_FACTOR: Key = Key::real(
    "requirements.cable_safety_factor",
    b::SAFETY_FACTOR,
    "",
)
.unset("no limit")
.shown("required cable safety factor", "")
.doc("Breaking load over the largest top tension of the tow table (needs cable.breaking_load_n).");
pub const DESIGN_DEPTH_M: Key = Key::real("requirements.design_depth_m", b::DEPTH_M, "m")
    .unset("none")
    .shown("design depth", "")
    .doc(
        "Depth the towfish must reach at every envelope speed (with max_cable_m; needs `[cable]`).",
    );
pub const MAX_CABLE_M: Key = Key::real("requirements.max_cable_m", b::CABLE_LENGTH_M, "m")
    .unset("none")
    .shown("cable available", "")
    .doc("The most cable reaching design_depth_m may need (with design_depth_m).");

pub const ALL: &[&Key] = &[
    &MARGIN_NM,
    &SETTLING_S,
    &PITCH_RMS_DEG,
    &SEEDS,
    &PEAK_PITCH_DEG,
    &ELEVATOR_RATE_RMS_DEGPS,
    &HEEL_DEG,
    &HEADING_STABLE,
    &CABLE_SAFETY_FACTOR,
    &DESIGN_DEPTH_M,
    &MAX_CABLE_M,
];
