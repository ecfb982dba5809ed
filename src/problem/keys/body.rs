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
