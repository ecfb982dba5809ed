//! The keys of the tow cable and the seas: `[cable]` and `[[sea_state]]`.

/// `[cable]`: the tow cable (MODEL.md sections 9, 10).
pub mod cable {
    use super::super::Default::Real;
    use super::super::Key;
    use crate::problem::bounds as b;

    pub const DIAMETER_M: Key = Key::real("cable.diameter_m", b::CABLE_DIAMETER_M, "m")
        .shown("cable diameter", "d")
        .doc("Cable diameter.");
    pub const WEIGHT_IN_WATER_NPM: Key =
        Key::real("cable.weight_in_water_npm", b::CABLE_WEIGHT_NPM, "N/m")
            .unset("from mass_kgpm (give exactly one of the two)")
            .shown("weight in water", "w")
            .doc("Weight in water per length (the cable sinks).");
    pub const MASS_KGPM: Key = Key::real("cable.mass_kgpm", b::CABLE_MASS_KGPM, "kg/m")
        .unset("from weight_in_water_npm (give exactly one of the two)")
        .shown("mass per length", "m_c")
        .doc("Mass per length; w = (m_c − ρπd²/4)·g must be in weight_in_water_npm's bound.");
    pub const NORMAL_DRAG_COEFFICIENT: Key = Key::real(
        "cable.normal_drag_coefficient",
        b::CABLE_DRAG_COEFFICIENT,
        "",
    )
    .or(Real(1.5))
    .shown("normal drag coefficient", "C_n")
    .doc("Normal drag coefficient, on d.");
    pub const TANGENTIAL_DRAG_COEFFICIENT: Key = Key::real(
        "cable.tangential_drag_coefficient",
        b::CABLE_DRAG_COEFFICIENT,
        "",
    )
    .or(Real(0.01))
    .shown("tangential drag coefficient", "C_t")
    .doc("Tangential drag coefficient, on π d.");
    pub const AXIAL_STIFFNESS_N: Key =
        Key::real("cable.axial_stiffness_n", b::AXIAL_STIFFNESS_N, "N")
            .unset("inextensible")
            .shown("axial stiffness", "EA")
            .doc("Axial stiffness; loads stay per unstretched length.");
    pub const LENGTH_M: Key = Key::real("cable.length_m", b::CABLE_LENGTH_M, "m")
        .unset("no cable out")
        .shown("cable out", "L")
        .doc("Cable out for `tow`, the envelope and the report; at most max_length_m.");
    pub const MAX_LENGTH_M: Key = Key::real("cable.max_length_m", b::CABLE_LENGTH_M, "m")
        .unset("100 km")
        .shown("cable on the winch", "")
        .doc("The longest length a depth may need.");
    pub const BREAKING_LOAD_N: Key = Key::real("cable.breaking_load_n", b::BREAKING_LOAD_N, "N")
        .unset("no safety factor")
        .shown("breaking load", "")
        .doc("For the safety factor (and `overloaded`).");
    pub const ADDED_MASS_COEFFICIENT: Key = Key::real(
        "cable.added_mass_coefficient",
        b::ADDED_MASS_COEFFICIENT,
        "",
    )
    .or(Real(1.0))
    .shown("transverse added-mass coefficient", "C_a")
    .doc("C_a of the dynamic cable's transverse added mass ρ C_a π d²/4 per length.");
    pub const AXIAL_DAMPING_NS: Key =
        Key::real("cable.axial_damping_ns", b::AXIAL_DAMPING_NS, "N·s")
            .unset("from axial_damping_ratio (not both)")
            .shown("axial damping", "B")
            .doc("B of a dynamic-cable segment's tension EA·ε + B·ε̇.");
    pub const AXIAL_DAMPING_RATIO: Key =
        Key::real("cable.axial_damping_ratio", b::AXIAL_DAMPING_RATIO, "")
            .or(Real(0.5))
            .shown("axial damping ratio", "ζ")
            .doc("ζ of one segment's axial mode, B = 2ζ·l·√(EA·m_c) (not with axial_damping_ns).");

    pub const ALL: &[&Key] = &[
        &DIAMETER_M,
        &WEIGHT_IN_WATER_NPM,
        &MASS_KGPM,
        &NORMAL_DRAG_COEFFICIENT,
        &TANGENTIAL_DRAG_COEFFICIENT,
        &AXIAL_STIFFNESS_N,
        &LENGTH_M,
        &MAX_LENGTH_M,
        &BREAKING_LOAD_N,
        &ADDED_MASS_COEFFICIENT,
        &AXIAL_DAMPING_NS,
        &AXIAL_DAMPING_RATIO,
    ];
}

/// `[[sea_state]]`: irregular seas at the ship (MODEL.md section 10).
pub mod sea_state {
    use super::super::Default::{Int, Real};
    use super::super::Key;
    use crate::problem::bounds as b;

    pub const SIGNIFICANT_HEIGHT_M: Key = Key::real(
        "sea_state.significant_height_m",
        b::SIGNIFICANT_HEIGHT_M,
        "m",
    )
    .shown("significant wave height", "H_s")
    .doc("H_s = 4√m₀ of the JONSWAP spectrum.");
    pub const PEAK_PERIOD_S: Key = Key::real("sea_state.peak_period_s", b::WAVE_PERIOD_S, "s")
        .shown("peak period", "T_p")
        .doc("Peak period of the spectrum.");
    pub const GAMMA: Key = Key::real("sea_state.gamma", b::JONSWAP_GAMMA, "")
        .or(Real(crate::sea::DEFAULT_GAMMA))
        .shown("peak factor", "γ")
        .doc(
            "JONSWAP peak factor (1: Pierson–Moskowitz), or `\"dnv\"`: DNV-RP-C205's rule from \
             k = T_p/√H_s (5 for k ≤ 3.6, exp(5.75 − 1.15 k) below 5, 1 from 5).",
        );
    pub const HEADING_DEG: Key = Key::real("sea_state.heading_deg", b::HEADING_DEG, "deg")
        .or(Real(180.0))
        .shown("wave heading", "β")
        .doc("Waves relative to the ship's course (180: head seas).");
    pub const COMPONENTS: Key = Key::int("sea_state.components", b::SEA_COMPONENTS)
        .or(Int(crate::sea::DEFAULT_COMPONENTS as i64))
        .shown("wave components", "")
        .doc("Wave components on [0.5, 4.5]·ω_p; the record repeats after 2π/Δω.");
    pub const SEED: Key = Key::int("sea_state.seed", b::SEED)
        .or(Int(0))
        .shown("phase seed", "")
        .doc("Seed of the components' phases (ChaCha8: the same on every machine).");
    pub const AMPLITUDES: Key = Key::choice("sea_state.amplitudes", &["deterministic", "random"])
        .shown("component amplitudes", "")
        .doc(
            "`\"deterministic\"`: a_i = √(2SΔω), the phases alone random; `\"random\"`: \
             Rayleigh amplitudes (complex Gaussian components), from the same seed.",
        );

    pub const ALL: &[&Key] = &[
        &SIGNIFICANT_HEIGHT_M,
        &PEAK_PERIOD_S,
        &GAMMA,
        &HEADING_DEG,
        &COMPONENTS,
        &SEED,
        &AMPLITUDES,
    ];
}
