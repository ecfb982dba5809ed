//! The keys of the placement problem and the runs' defaults: `[placement]`, `[[envelope]]`,
//! `[[point]]` and `[simulation]`.

/// `[placement]`: the box the towing point and CG may be placed in (MODEL.md section 4).
pub mod placement {
    use super::super::Default::Real;
    use super::super::Key;
    use crate::problem::bounds as b;

    pub const REQUIRED_MARGIN_NM: Key =
        Key::real("placement.required_margin_nm", b::MOMENT_OR_ZERO_NM, "N·m")
            .or(Real(0.0))
            .shown("required margin", "")
            .doc("Control margin every condition must keep.");
    pub const POINT_X_RANGE_M: Key = Key::real("placement.point_x_range_m", b::POSITION_M, "m")
        .shown("placement box r_cx", "")
        .doc("`[lo, hi]` of the towing point's position forward of CB.");
    pub const CG_X_RANGE_M: Key = Key::real("placement.cg_x_range_m", b::POSITION_M, "m")
        .shown("placement box x_g", "")
        .doc("`[lo, hi]` of the CG's position forward of CB.");
    pub const POINT_HEIGHT_RANGE_M: Key =
        Key::real("placement.point_height_range_m", b::POSITION_M, "m")
            .unset("fixed at tow.point_height_m")
            .shown("placement box h_c", "")
            .doc("`[lo, hi]` of the towing point's height above CB.");
    pub const CG_Z_RANGE_M: Key = Key::real("placement.cg_z_range_m", b::POSITION_M, "m")
        .unset("fixed at vehicle.cg_z_m")
        .shown("placement box z_g", "")
        .doc("`[lo, hi]` of the CG's depth below CB.");
    pub const PREFERRED_POINT_X_M: Key =
        Key::real("placement.preferred_point_x_m", b::POSITION_M, "m")
            .unset("the centre of point_x_range_m")
            .shown("preferred r_cx", "")
            .doc("The towing point the second stage stays nearest to; inside its range.");
    pub const PREFERRED_CG_X_M: Key = Key::real("placement.preferred_cg_x_m", b::POSITION_M, "m")
        .unset("the centre of cg_x_range_m")
        .shown("preferred x_g", "")
        .doc("The CG the second stage stays nearest to; inside its range.");
    pub const PREFERRED_POINT_HEIGHT_M: Key =
        Key::real("placement.preferred_point_height_m", b::POSITION_M, "m")
            .unset("the centre of point_height_range_m (needs it)")
            .shown("preferred h_c", "")
            .doc("The towing-point height the second stage stays nearest to.");
    pub const PREFERRED_CG_Z_M: Key = Key::real("placement.preferred_cg_z_m", b::POSITION_M, "m")
        .unset("the centre of cg_z_range_m (needs it)")
        .shown("preferred z_g", "")
        .doc("The CG depth the second stage stays nearest to.");
    pub const MARGIN_TOLERANCE_NM: Key =
        Key::real("placement.margin_tolerance_nm", b::MOMENT_OR_ZERO_NM, "N·m")
            .or(Real(1.0))
            .shown("margin tolerance", "")
            .doc(
                "How much worst-case margin the second stage may give up for the preferred point.",
            );
    pub const ROLL_RESERVE_DEG: Key = Key::real(
        "placement.roll_reserve_deg",
        b::ROLL_RESERVE_DEG,
        "deg",
    )
    .or(Real(0.0))
    .shown("roll reserve", "δ_a,res")
    .doc(
        "Deflection each elevator keeps for roll control; below max_deflection_deg (MODEL.md §11).",
    );

    pub const ALL: &[&Key] = &[
        &REQUIRED_MARGIN_NM,
        &POINT_X_RANGE_M,
        &CG_X_RANGE_M,
        &POINT_HEIGHT_RANGE_M,
        &CG_Z_RANGE_M,
        &PREFERRED_POINT_X_M,
        &PREFERRED_CG_X_M,
        &PREFERRED_POINT_HEIGHT_M,
        &PREFERRED_CG_Z_M,
        &MARGIN_TOLERANCE_NM,
        &ROLL_RESERVE_DEG,
    ];
}

/// `[[envelope]]`: the operating conditions (MODEL.md section 4); each unset key takes `[tow]`'s.
pub mod envelope {
    use super::super::Default::Real;
    use super::super::Key;
    use crate::problem::bounds as b;

    pub const SPEED_MPS: Key = Key::real("envelope.speed_mps", b::SPEED_MPS, "m/s")
        .unset("tow.speed_mps, or the speed that tows the cable to depth_m")
        .shown("speed", "u")
        .doc("Tow speed of the condition.");
    pub const FORCE_FORWARD_N: Key = Key::real("envelope.force_forward_n", b::FORCE_OR_ZERO_N, "N")
        .unset("tow.force_forward_n scaled by force_forward_rule")
        .shown("tow force forward", "f_cx")
        .doc("Forward tow force of the condition.");
    pub const FORCE_UP_N: Key = Key::real("envelope.force_up_n", b::FORCE_N, "N")
        .unset("tow.force_up_n")
        .shown("tow force up", "f_cz")
        .doc("Upward tow force of the condition.");
    pub const PITCH_TARGET_DEG: Key =
        Key::real("envelope.pitch_target_deg", b::PITCH_TARGET_DEG, "deg")
            .or(Real(0.0))
            .shown("pitch target", "θ_d")
            .doc("Pitch the condition holds.");
    pub const DISTURBANCE_NM: Key = Key::real("envelope.disturbance_nm", b::MOMENT_NM, "N·m")
        .or(Real(0.0))
        .shown("pitching disturbance", "M_d")
        .doc("Steady pitching-moment disturbance of the condition.");
    pub const CABLE_LENGTH_M: Key = Key::real("envelope.cable_length_m", b::CABLE_LENGTH_M, "m")
        .unset("no cable at this condition")
        .shown("cable out", "L")
        .doc("Cable out at this condition (needs `[cable]`).");
    pub const DEPTH_M: Key = Key::real("envelope.depth_m", b::DEPTH_M, "m")
        .unset("no cable at this condition")
        .shown("towing depth", "")
        .doc("Towing depth at this condition (needs `[cable]`).");

    pub const ALL: &[&Key] = &[
        &SPEED_MPS,
        &FORCE_FORWARD_N,
        &FORCE_UP_N,
        &PITCH_TARGET_DEG,
        &DISTURBANCE_NM,
        &CABLE_LENGTH_M,
        &DEPTH_M,
    ];
}

/// `[[point]]`: named designs to evaluate (the paper's Table 3 cases).
pub mod point {
    use super::super::Key;
    use crate::problem::bounds as b;

    pub const POINT_X_M: Key = Key::real("point.point_x_m", b::POSITION_M, "m")
        .shown("towing point forward of CB", "r_cx")
        .doc("The point's towing point, forward of CB.");
    pub const CG_X_M: Key = Key::real("point.cg_x_m", b::POSITION_M, "m")
        .shown("CG forward of CB", "x_g")
        .doc("The point's CG, forward of CB.");

    pub const ALL: &[&Key] = &[&POINT_X_M, &CG_X_M];
}

/// `[simulation]`: the runs' defaults (every key has one: the table may be left out).
pub mod simulation {
    use super::super::Default::Real;
    use super::super::Key;
    use crate::problem::bounds as b;

    pub const DT_S: Key = Key::real("simulation.dt_s", b::DT_S, "s")
        .or(Real(0.01))
        .shown("RK4 step", "dt")
        .doc("Integration step of the pitch-plane runs.");
    pub const HORIZON_S: Key = Key::real("simulation.horizon_s", b::HORIZON_S, "s")
        .or(Real(60.0))
        .shown("horizon", "")
        .doc("Length of a scenario run; a whole number of steps.");
    pub const BAND_DEG: Key = Key::real("simulation.band_deg", b::BAND_DEG, "deg")
        .or(Real(0.1))
        .shown("settling band", "")
        .doc("Settling band on |θ − θ_d|.");

    pub const ALL: &[&Key] = &[&DT_S, &HORIZON_S, &BAND_DEG];
}
