//! The keys of the body and its tow: `[vehicle]`, `[water]`, `[tow]`, `[elevators]`, `[fins]`,
//! `[controller]` and `[actuator]`.

/// `[vehicle]`: rigid-body data and hydrodynamic coefficients (MODEL.md sections 2–5, 11).
pub mod vehicle {
    use super::super::Default::Real;
    use super::super::Key;
    use crate::problem::bounds as b;

    pub const MASS_KG: Key = Key::real("vehicle.mass_kg", b::MASS_KG, "kg")
        .shown("mass", "m")
        .doc("Mass m of the towfish.");
    pub const LENGTH_M: Key = Key::real("vehicle.length_m", b::HULL_SIZE_M, "m")
        .unset("0 (informational only)")
        .shown("hull length", "L")
        .doc("Hull length, for reports and figures.");
    pub const DIAMETER_M: Key = Key::real("vehicle.diameter_m", b::HULL_SIZE_M, "m")
        .unset("0 (informational only)")
        .shown("hull diameter", "D")
        .doc("Hull diameter; sets the default roll inertia ½ m (D/2)².");
    pub const INERTIA_PITCH_KGM2: Key =
        Key::real("vehicle.inertia_pitch_kgm2", b::INERTIA_KGM2, "kg·m²")
            .shown("pitch inertia about CB", "I_y")
            .doc("Pitch moment of inertia about CB.");
    pub const ADDED_MASS_SURGE_KG: Key =
        Key::real("vehicle.added_mass_surge_kg", b::ADDED_MASS_KG, "kg")
            .shown("added mass surge", "X_u̇")
            .doc("Added mass in surge (negative).");
    pub const ADDED_MASS_HEAVE_KG: Key =
        Key::real("vehicle.added_mass_heave_kg", b::ADDED_MASS_KG, "kg")
            .shown("added mass heave", "Z_ẇ")
            .doc("Added mass in heave (negative).");
    pub const ADDED_MASS_PITCH_KGM2: Key = Key::real(
        "vehicle.added_mass_pitch_kgm2",
        b::ADDED_INERTIA_KGM2,
        "kg·m²",
    )
    .shown("added inertia pitch", "M_q̇")
    .doc("Added inertia in pitch (negative).");
    pub const DAMPING_SURGE_KGPS: Key =
        Key::real("vehicle.damping_surge_kgps", b::DAMPING_KGPS, "kg/s")
            .shown("linear damping surge", "X_u")
            .doc("Linear damping in surge (negative).");
    pub const DAMPING_HEAVE_KGPS: Key =
        Key::real("vehicle.damping_heave_kgps", b::DAMPING_KGPS, "kg/s")
            .shown("linear damping heave", "Z_w")
            .doc("Linear damping in heave (negative).");
    pub const DAMPING_PITCH_KGM2PS: Key = Key::real(
        "vehicle.damping_pitch_kgm2ps",
        b::PITCH_DAMPING_KGM2PS,
        "kg·m²/s",
    )
    .shown("linear damping pitch", "M_q")
    .doc("Linear damping in pitch (negative).");
    pub const QUAD_DAMPING_SURGE_KGPM: Key = Key::real(
        "vehicle.quad_damping_surge_kgpm",
        b::QUAD_DAMPING_KGPM,
        "kg/m",
    )
    .shown("quadratic damping surge", "X_|u|u")
    .doc("Quadratic damping in surge (negative).");
    pub const QUAD_DAMPING_HEAVE_KGPM: Key = Key::real(
        "vehicle.quad_damping_heave_kgpm",
        b::QUAD_DAMPING_KGPM,
        "kg/m",
    )
    .shown("quadratic damping heave", "Z_|w|w")
    .doc("Quadratic damping in heave (negative).");
    pub const QUAD_DAMPING_PITCH_KGM2: Key = Key::real(
        "vehicle.quad_damping_pitch_kgm2",
        b::QUAD_PITCH_DAMPING_KGM2,
        "kg·m²",
    )
    .shown("quadratic damping pitch", "M_|q|q")
    .doc("Quadratic damping in pitch (negative).");
    pub const WEIGHT_N: Key = Key::real("vehicle.weight_n", b::FORCE_N, "N")
        .shown("weight", "W")
        .doc("Weight in air; must equal mass_kg × g (g = 9.7..9.9 m/s²).");
    pub const BUOYANCY_N: Key = Key::real("vehicle.buoyancy_n", b::FORCE_OR_ZERO_N, "N")
        .shown("buoyancy", "B")
        .doc("Buoyancy.");
    pub const CG_X_M: Key = Key::real("vehicle.cg_x_m", b::POSITION_M, "m")
        .or(Real(0.0))
        .shown("CG forward of CB", "x_g")
        .doc("The design's CG, forward of CB.");
    pub const CG_Z_M: Key = Key::real("vehicle.cg_z_m", b::POSITION_M, "m")
        .or(Real(0.0))
        .shown("CG below CB", "z_g")
        .doc("The design's CG, below CB.");
    pub const ADDED_MASS_SWAY_KG: Key =
        Key::real("vehicle.added_mass_sway_kg", b::ADDED_MASS_KG, "kg")
            .unset("Z_ẇ, the body-of-revolution value (MODEL.md §11)")
            .shown("added mass sway", "Y_v̇")
            .doc("Added mass in sway (negative).");
    pub const ADDED_MASS_ROLL_KGM2: Key = Key::real(
        "vehicle.added_mass_roll_kgm2",
        b::ADDED_INERTIA_KGM2,
        "kg·m²",
    )
    .unset("0, the body-of-revolution value (MODEL.md §11)")
    .shown("added inertia roll", "K_ṗ")
    .doc("Added inertia in roll (negative).");
    pub const ADDED_MASS_YAW_KGM2: Key = Key::real(
        "vehicle.added_mass_yaw_kgm2",
        b::ADDED_INERTIA_KGM2,
        "kg·m²",
    )
    .unset("M_q̇, the body-of-revolution value (MODEL.md §11)")
    .shown("added inertia yaw", "N_ṙ")
    .doc("Added inertia in yaw (negative).");
    pub const DAMPING_SWAY_KGPS: Key =
        Key::real("vehicle.damping_sway_kgps", b::DAMPING_KGPS, "kg/s")
            .unset("Z_w, the body-of-revolution value (MODEL.md §11)")
            .shown("linear damping sway", "Y_v")
            .doc("Linear damping in sway (negative).");
    pub const DAMPING_ROLL_KGM2PS: Key = Key::real(
        "vehicle.damping_roll_kgm2ps",
        b::PITCH_DAMPING_KGM2PS,
        "kg·m²/s",
    )
    .unset("the elevators' roll damping K_p,roll (MODEL.md §11)")
    .shown("linear damping roll", "K_p")
    .doc("Linear damping in roll (negative).");
    pub const DAMPING_YAW_KGM2PS: Key = Key::real(
        "vehicle.damping_yaw_kgm2ps",
        b::PITCH_DAMPING_KGM2PS,
        "kg·m²/s",
    )
    .unset("M_q, the body-of-revolution value (MODEL.md §11)")
    .shown("linear damping yaw", "N_r")
    .doc("Linear damping in yaw (negative).");
    pub const QUAD_DAMPING_SWAY_KGPM: Key = Key::real(
        "vehicle.quad_damping_sway_kgpm",
        b::QUAD_DAMPING_KGPM,
        "kg/m",
    )
    .unset("Z_|w|w, the body-of-revolution value (MODEL.md §11)")
    .shown("quadratic damping sway", "Y_|v|v")
    .doc("Quadratic damping in sway (negative).");
    pub const QUAD_DAMPING_ROLL_KGM2: Key = Key::real(
        "vehicle.quad_damping_roll_kgm2",
        b::QUAD_PITCH_DAMPING_KGM2,
        "kg·m²",
    )
    .unset("0, the body-of-revolution value (MODEL.md §11)")
    .shown("quadratic damping roll", "K_|p|p")
    .doc("Quadratic damping in roll (negative).");
    pub const QUAD_DAMPING_YAW_KGM2: Key = Key::real(
        "vehicle.quad_damping_yaw_kgm2",
        b::QUAD_PITCH_DAMPING_KGM2,
        "kg·m²",
    )
    .unset("M_|q|q, the body-of-revolution value (MODEL.md §11)")
    .shown("quadratic damping yaw", "N_|r|r")
    .doc("Quadratic damping in yaw (negative).");
    pub const INERTIA_ROLL_KGM2: Key =
        Key::real("vehicle.inertia_roll_kgm2", b::INERTIA_KGM2, "kg·m²")
            .unset("½ m (D/2)², the body-of-revolution value (MODEL.md §11)")
            .shown("roll inertia", "I_x")
            .doc("Roll moment of inertia.");
    pub const INERTIA_YAW_KGM2: Key =
        Key::real("vehicle.inertia_yaw_kgm2", b::INERTIA_KGM2, "kg·m²")
            .unset("I_y, the body-of-revolution value (MODEL.md §11)")
            .shown("yaw inertia", "I_z")
            .doc("Yaw moment of inertia.");
    pub const CG_Y_M: Key = Key::real("vehicle.cg_y_m", b::POSITION_M, "m")
        .or(Real(0.0))
        .shown("CG to starboard of CB", "y_g")
        .doc("The CG's offset to starboard of the centreline.");

    pub const ALL: &[&Key] = &[
        &MASS_KG,
        &LENGTH_M,
        &DIAMETER_M,
        &INERTIA_PITCH_KGM2,
        &ADDED_MASS_SURGE_KG,
        &ADDED_MASS_HEAVE_KG,
        &ADDED_MASS_PITCH_KGM2,
        &DAMPING_SURGE_KGPS,
        &DAMPING_HEAVE_KGPS,
        &DAMPING_PITCH_KGM2PS,
        &QUAD_DAMPING_SURGE_KGPM,
        &QUAD_DAMPING_HEAVE_KGPM,
        &QUAD_DAMPING_PITCH_KGM2,
        &WEIGHT_N,
        &BUOYANCY_N,
        &CG_X_M,
        &CG_Z_M,
        &ADDED_MASS_SWAY_KG,
        &ADDED_MASS_ROLL_KGM2,
        &ADDED_MASS_YAW_KGM2,
        &DAMPING_SWAY_KGPS,
        &DAMPING_ROLL_KGM2PS,
        &DAMPING_YAW_KGM2PS,
        &QUAD_DAMPING_SWAY_KGPM,
        &QUAD_DAMPING_ROLL_KGM2,
        &QUAD_DAMPING_YAW_KGM2,
        &INERTIA_ROLL_KGM2,
        &INERTIA_YAW_KGM2,
        &CG_Y_M,
    ];
}

/// `[water]` (both keys have defaults: the table may be left out).
pub mod water {
    use super::super::Default::Real;
    use super::super::Key;
    use crate::problem::bounds as b;

    pub const DENSITY_KGPM3: Key = Key::real("water.density_kgpm3", b::DENSITY_KGPM3, "kg/m³")
        .or(Real(1025.0))
        .shown("water density", "ρ")
        .doc("Water density (sea water by default).");
    pub const KINEMATIC_VISCOSITY_M2PS: Key = Key::real(
        "water.kinematic_viscosity_m2ps",
        b::KINEMATIC_VISCOSITY_M2PS,
        "m²/s",
    )
    .or(Real(1.19e-6))
    .shown("kinematic viscosity", "ν")
    .doc(
        "Kinematic viscosity (sea water at 15 °C by default); sets a foil table's Reynolds number.",
    );

    pub const ALL: &[&Key] = &[&DENSITY_KGPM3, &KINEMATIC_VISCOSITY_M2PS];
}

/// `[tow]`: the nominal tow and the design's towing point (MODEL.md sections 2–4).
pub mod tow {
    use super::super::Default::Real;
    use super::super::Key;
    use crate::problem::bounds as b;

    pub const SPEED_MPS: Key = Key::real("tow.speed_mps", b::SPEED_MPS, "m/s")
        .shown("tow speed", "u₀")
        .doc("Nominal tow speed.");
    pub const FORCE_FORWARD_N: Key = Key::real("tow.force_forward_n", b::FORCE_OR_ZERO_N, "N")
        .shown("tow force forward", "f_cx")
        .doc("Forward component of the cable force at the towing point.");
    pub const FORCE_UP_N: Key = Key::real("tow.force_up_n", b::FORCE_N, "N")
        .shown("tow force up", "f_cz")
        .doc("Upward component of the cable force at the towing point.");
    pub const POINT_X_M: Key = Key::real("tow.point_x_m", b::POSITION_M, "m")
        .or(Real(0.0))
        .shown("towing point forward of CB", "r_cx")
        .doc("The design's towing point, forward of CB.");
    pub const POINT_HEIGHT_M: Key = Key::real("tow.point_height_m", b::POSITION_M, "m")
        .shown("towing point above CB", "h_c")
        .doc("The design's towing point, above CB.");

    pub const ALL: &[&Key] = &[
        &SPEED_MPS,
        &FORCE_FORWARD_N,
        &FORCE_UP_N,
        &POINT_X_M,
        &POINT_HEIGHT_M,
    ];
}

/// `[elevators]`: the pitch (and roll) control surfaces (MODEL.md sections 3, 8, 11).
pub mod elevators {
    use super::super::Default::{Int, Real};
    use super::super::Key;
    use crate::problem::bounds as b;

    pub const COUNT: Key = Key::int("elevators.count", b::ELEVATOR_COUNT)
        .or(Int(2))
        .shown("elevator count", "n")
        .doc("Number of elevators (left and right in a 6-DOF run).");
    pub const AREA_M2: Key = Key::real("elevators.area_m2", b::AREA_M2, "m²")
        .shown("elevator area", "s")
        .doc("Area of one elevator.");
    pub const LIFT_SLOPE_PER_DEG: Key = Key::real(
        "elevators.lift_slope_per_deg",
        b::LIFT_SLOPE_PER_DEG,
        "1/deg",
    )
    .unset("required with the linear foil; not used with a foil table")
    .shown("lift slope", "C_Lδ")
    .doc("Lift slope of the linear foil.");
    pub const DRAG_SLOPE_PER_DEG: Key = Key::real(
        "elevators.drag_slope_per_deg",
        b::DRAG_SLOPE_PER_DEG,
        "1/deg",
    )
    .unset("required with the linear foil; not used with a foil table")
    .shown("drag slope", "C_Dδ")
    .doc("Drag slope of the linear foil.");
    pub const MAX_DEFLECTION_DEG: Key =
        Key::real("elevators.max_deflection_deg", b::MAX_DEFLECTION_DEG, "deg")
            .shown("deflection limit", "δ_max")
            .doc("Elevator deflection limit, either way.");
    pub const LEVER_ARM_M: Key = Key::real("elevators.lever_arm_m", b::LEVER_ARM_M, "m")
        .shown("elevator lever arm aft of CB", "l_e")
        .doc("The elevators' centre of pressure, aft of CB.");
    pub const CHORD_M: Key = Key::real("elevators.chord_m", b::CHORD_M, "m")
        .unset("required with a foil table; not used with the linear foil")
        .shown("chord", "c")
        .doc("Elevator chord (sets the Reynolds number u·c/ν of a foil table).");
    pub const ASPECT_RATIO: Key = Key::real("elevators.aspect_ratio", b::ASPECT_RATIO, "")
        .unset("no finite-span transform")
        .shown("aspect ratio", "A")
        .doc("Effective aspect ratio of a foil table's finite-span transform (MODEL.md §8).");
    pub const SPAN_EFFICIENCY: Key = Key::real("elevators.span_efficiency", b::SPAN_EFFICIENCY, "")
        .or(Real(0.9))
        .shown("span efficiency", "e")
        .doc("Span efficiency of the finite-span transform (only with aspect_ratio).");
    pub const LATERAL_OFFSET_M: Key =
        Key::real("elevators.lateral_offset_m", b::ARM_OR_ZERO_M, "m")
            .or(Real(0.0))
            .shown("elevator offset from the centreline", "y_e")
            .doc(
                "Each elevator's centre from the centreline (0: no roll authority; MODEL.md §11).",
            );

    pub const ALL: &[&Key] = &[
        &COUNT,
        &AREA_M2,
        &LIFT_SLOPE_PER_DEG,
        &DRAG_SLOPE_PER_DEG,
        &MAX_DEFLECTION_DEG,
        &LEVER_ARM_M,
        &CHORD_M,
        &ASPECT_RATIO,
        &SPAN_EFFICIENCY,
        &LATERAL_OFFSET_M,
    ];
}

/// `[fins]`: the vertical tail fins (MODEL.md section 11).
pub mod fins {
    use super::super::Key;
    use crate::problem::bounds as b;

    pub const AREA_M2: Key = Key::real("fins.area_m2", b::AREA_OR_ZERO_M2, "m²")
        .unset("2 × elevators.area_m2")
        .shown("fin area", "s_v")
        .doc("Total area of the vertical fins (0: no fins).");
    pub const LEVER_ARM_M: Key = Key::real("fins.lever_arm_m", b::ARM_OR_ZERO_M, "m")
        .unset("elevators.lever_arm_m")
        .shown("fin lever arm aft of CB", "l_v")
        .doc("The fins' centre, aft of CB.");

    pub const ALL: &[&Key] = &[&AREA_M2, &LEVER_ARM_M];
}

/// `[controller]`: the pitch PID and the roll PID (MODEL.md sections 6, 11).
pub mod controller {
    use super::super::Default::Real;
    use super::super::Key;
    use crate::problem::bounds as b;

    pub const KP: Key = Key::real("controller.kp", b::GAIN, "deg/deg")
        .shown("proportional gain", "K_p")
        .doc("Pitch PID proportional gain.");
    pub const KD: Key = Key::real("controller.kd", b::GAIN, "deg/(deg/s)")
        .shown("derivative gain", "K_d")
        .doc("Pitch PID derivative gain.");
    pub const KI: Key = Key::real("controller.ki", b::GAIN, "deg/(deg·s)")
        .shown("integral gain", "K_i")
        .doc("Pitch PID integral gain.");
    pub const ANTI_WINDUP: Key = Key::flag("controller.anti_windup", false)
        .doc("Clamp the integral while the elevators are saturated.");
    pub const ROLL_KP: Key = Key::real("controller.roll_kp", b::GAIN, "deg/deg")
        .or(Real(0.0))
        .shown("roll proportional gain", "K_p,φ")
        .doc("Roll PID proportional gain (0: the paper's, no roll control).");
    pub const ROLL_KD: Key = Key::real("controller.roll_kd", b::GAIN, "deg/(deg/s)")
        .or(Real(0.0))
        .shown("roll derivative gain", "K_d,φ")
        .doc("Roll PID derivative gain.");
    pub const ROLL_KI: Key = Key::real("controller.roll_ki", b::GAIN, "deg/(deg·s)")
        .or(Real(0.0))
        .shown("roll integral gain", "K_i,φ")
        .doc("Roll PID integral gain.");

    pub const ALL: &[&Key] = &[&KP, &KD, &KI, &ANTI_WINDUP, &ROLL_KP, &ROLL_KD, &ROLL_KI];
}

/// `[actuator]` (also a scenario's `actuator = {..}` and `[[tuning.actuator]]`).
pub mod actuator {
    use super::super::Key;
    use crate::problem::bounds as b;

    pub const TIME_CONSTANT_S: Key = Key::real("actuator.time_constant_s", b::TIME_CONSTANT_S, "s")
        .unset("no lag: the elevators follow the command at once")
        .shown("actuator lag", "T_a")
        .doc("First-order lag of the elevator actuator.");
    pub const RATE_LIMIT_DEGPS: Key =
        Key::real("actuator.rate_limit_degps", b::RATE_LIMIT_DEGPS, "deg/s")
            .unset("no rate limit")
            .shown("actuator rate limit", "")
            .doc("Largest elevator rate.");

    pub const ALL: &[&Key] = &[&TIME_CONSTANT_S, &RATE_LIMIT_DEGPS];
}
