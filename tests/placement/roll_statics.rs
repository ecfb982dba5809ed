//! Roll statics and the roll reserve (MODEL.md section 11, "Statics"): K_φ, the roll
//! frequencies and damping ratio against MODEL.md's kim2020 numbers and closed forms, and the
//! pitch capacity at δ_u − δ_a,res through the balances, the LPs and `place`.

use crate::common;
use common::*;
use towfish_opt::analysis::place;
use towfish_opt::dynamics::SimSetup;
use towfish_opt::model::{Design, KIM2020_ELEVATOR_OFFSET_M, Lateral};
use towfish_opt::problem::Problem;
use towfish_opt::statics::{
    Balance, RollStatics, damped_frequency, roll_inertia, roll_statics, roll_stiffness,
};

/// kim2020 with the elevators 0.35 m off the centreline (MODEL.md section 11): K_p ≈ −29.65.
fn kim2020_with_offset() -> Problem {
    let mut p = kim2020();
    p.lateral = Lateral::symmetric(
        &p.vehicle,
        &p.elevators,
        &p.water,
        p.tow.speed,
        KIM2020_ELEVATOR_OFFSET_M,
    );
    p
}

/// The roll statics of kim2020's first condition at its design with h_c and z_g replaced.
fn nominal_roll(p: &Problem, h_c: f64, z_g: f64) -> RollStatics {
    let d = Design {
        h_c,
        z_g,
        ..p.design()
    };
    RollStatics::new(&p.envelope[0], &p.vehicle, &p.lateral, &d)
}

#[test]
fn kim2020_roll_statics_match_model_section_11() {
    let p = kim2020_with_offset();
    // K_p = −2·½·1024·1.5·0.025·(0.11·180/π)·0.35², written out.
    let k_p =
        -2.0 * 0.5 * 1024.0 * 1.5 * 0.025 * (0.11 * 180.0 / std::f64::consts::PI) * 0.35f64.powi(2);
    assert_close("K_p", p.lateral.k_p, k_p, 1e-9);
    assert_close("K_p ≈ −29.65", p.lateral.k_p, -29.65, 5e-3);
    assert_close("I_x = ½·300·0.2²", p.lateral.inertia_x, 6.0, 1e-12);
    let all = roll_statics(&p, &p.design());
    assert_eq!(all.len(), p.envelope.len());
    for r in &all {
        assert!(r.stable, "{}", r.condition);
        assert_close("K_φ", r.stiffness, 490.0, 1e-9);
        assert_close("I_eff (z_g = 0: I_x − K_ṗ)", r.inertia, 6.0, 1e-12);
        assert_close("ω_φ", r.natural_frequency.unwrap(), 9.037, 1e-3);
        let zeta = -k_p / (2.0 * (490.0f64 * 6.0).sqrt());
        assert_close("ζ", r.damping_ratio.unwrap(), zeta, 1e-12);
        assert_close("ζ ≈ 0.273", r.damping_ratio.unwrap(), 0.2734, 5e-4);
        assert_close("ω_d", r.damped_frequency.unwrap(), 8.69, 5e-3);
    }
}

#[test]
fn roll_stiffness_is_linear_in_z_g_and_h_c() {
    let (w, f_cz) = (2940.0, 2450.0);
    let k0 = roll_stiffness(0.0, w, 0.2, f_cz);
    assert_close("K_φ(0, 0.2)", k0, 490.0, 1e-9);
    assert_close(
        "z_g = 0.01 m adds 29.4",
        roll_stiffness(0.01, w, 0.2, f_cz) - k0,
        29.4,
        1e-9,
    );
    assert_close(
        "h_c + 0.1 m adds 245",
        roll_stiffness(0.0, w, 0.3, f_cz) - k0,
        245.0,
        1e-9,
    );
    assert_close(
        "superposition",
        roll_stiffness(0.01, w, 0.3, f_cz),
        490.0 + 29.4 + 245.0,
        1e-9,
    );
    // Through the problem: the design's z_g and h_c, the condition's f_cz.
    let p = kim2020_with_offset();
    assert_close(
        "RollStatics K_φ",
        nominal_roll(&p, 0.2, 0.01).stiffness,
        519.4,
        1e-9,
    );
}

#[test]
fn roll_inertia_with_z_g_couples_sway() {
    let p = kim2020_with_offset();
    let z_g = 0.05;
    let r = nominal_roll(&p, 0.2, z_g);
    // I_x − K_ṗ − (m z_g)²/(m − Y_v̇) with Y_v̇ = Z_ẇ = −276.2693 kg, K_ṗ = 0.
    let want = 6.0 - (300.0f64 * z_g).powi(2) / (300.0 + 276.2693);
    assert_close("I_eff", r.inertia, want, 1e-9);
    assert_close("I_eff by value", r.inertia, 5.6095575, 1e-6);
    assert_close(
        "roll_inertia",
        roll_inertia(6.0, -1.5, 300.0, z_g, -276.2693),
        want + 1.5,
        1e-12,
    );
    let k = 490.0 + z_g * 2940.0;
    assert_close("K_φ", r.stiffness, k, 1e-9);
    assert_close(
        "ω_φ with the effective inertia",
        r.natural_frequency.unwrap(),
        (k / want).sqrt(),
        1e-12,
    );
    assert_close(
        "ζ with the effective inertia",
        r.damping_ratio.unwrap(),
        -p.lateral.k_p / (2.0 * (k * want).sqrt()),
        1e-12,
    );
}

#[test]
fn negative_roll_stiffness_is_unstable_with_no_frequency() {
    let p = kim2020_with_offset();
    // z_g = −0.2 m: K_φ = −588 + 490 = −98 N·m/rad.
    let r = nominal_roll(&p, 0.2, -0.2);
    assert!(!r.stable);
    assert_close("K_φ", r.stiffness, -98.0, 1e-9);
    assert_eq!(r.natural_frequency, None);
    assert_eq!(r.damping_ratio, None);
    assert_eq!(r.damped_frequency, None);
    // Exactly neutral: not stable either.
    let neutral = nominal_roll(&p, 0.0, 0.0);
    assert!(!neutral.stable && neutral.natural_frequency.is_none());
}

#[test]
fn overdamped_roll_has_no_damped_frequency() {
    let mut p = kim2020_with_offset();
    // ζ = 1.5: K_p = −3 √(K_φ I).
    p.lateral.k_p = -3.0 * (490.0f64 * 6.0).sqrt();
    let r = nominal_roll(&p, 0.2, 0.0);
    assert!(r.stable);
    assert_close("ζ", r.damping_ratio.unwrap(), 1.5, 1e-12);
    assert!(r.natural_frequency.is_some());
    assert_eq!(r.damped_frequency, None);
    assert_eq!(damped_frequency(9.0, 1.0), None);
    assert_close("ζ = 0.6", damped_frequency(10.0, 0.6).unwrap(), 8.0, 1e-12);
}

#[test]
fn zero_roll_reserve_leaves_every_balance_as_it_was() {
    for p in [kim2020(), kim2020_naca0018()] {
        assert_eq!(p.placement.roll_reserve, 0.0);
        for (c, b) in p.envelope.iter().zip(Balance::of_envelope(&p)) {
            assert_eq!(b, Balance::new(c, p.vehicle.weight, &p.elevators, &p.water));
            assert_eq!(b.roll_reserve, 0.0);
            // The capacity of MODEL.md sections 3 and 8, to the bit.
            let u = p
                .elevators
                .usable(c.speed, p.water.kinematic_viscosity)
                .unwrap();
            let before = match u.section {
                None => p.elevators.capacity(p.water.density, c.speed),
                Some(_) => p.elevators.moment_per_lift(p.water.density, c.speed) * u.lift,
            };
            assert_eq!(b.capacity.to_bits(), before.to_bits(), "{}", c.name);
        }
    }
}

#[test]
fn linear_foil_capacity_with_5_deg_reserve_is_the_capacity_at_25_deg() {
    let mut p = kim2020();
    p.placement.roll_reserve = 5f64.to_radians();
    for (c, b) in p.envelope.iter().zip(Balance::of_envelope(&p)) {
        let full = p.elevators.capacity(p.water.density, c.speed);
        assert_close("ratio 25/30", b.capacity / full, 25.0 / 30.0, 1e-12);
        let at_25 = p.elevators.moment_per_rad(p.water.density, c.speed) * 25f64.to_radians();
        assert_close("n l_e C₀ C_Lδ·25°", b.capacity, at_25, 1e-9);
        // The actuator limit and the usable deflection are untouched: a planning margin.
        assert_eq!(b.usable_deflection, p.elevators.delta_max);
        assert_close(
            "δ_u − δ_a,res",
            b.pitch_deflection().to_degrees(),
            25.0,
            1e-12,
        );
    }
    // 1.5 m/s: 323.136 × 5/6.
    assert_close(
        "nominal",
        Balance::of_envelope(&p)[0].capacity,
        269.28,
        1e-9,
    );
}

#[test]
fn roll_reserve_lowers_the_max_margin_and_raises_the_minimum_area() {
    let mut p = kim2020();
    let before = place(&p, None).unwrap();
    p.placement.roll_reserve = 5f64.to_radians();
    let after = place(&p, None).unwrap();
    let (m0, m5) = (&before.max_margin, &after.max_margin);
    assert_close("t* without reserve", m0.best_margin_nm, 156.80704, 1e-5);
    // The binding conditions are the slow ones (1.2 m/s, ±50 N·m, symmetric about the same
    // point), so t* drops by exactly their capacity given up: 206.80704 / 6 = 34.46784 N·m.
    assert_eq!(m5.binding, ["slow_dist_pos", "slow_dist_neg"]);
    assert_close("t* with 5°", m5.best_margin_nm, 156.80704 - 34.46784, 1e-5);
    assert_close(
        "margin in degrees drops by the reserve",
        m0.worst_margin_deg - m5.worst_margin_deg,
        5.0,
        1e-6,
    );
    assert_close("same r_cx", m5.design.r_cx, m0.design.r_cx, 1e-7);
    assert_close("same x_g", m5.design.x_g, m0.design.x_g, 1e-7);
    // Capacity stays linear in s: the smallest elevator is 30/25 times larger.
    assert_close(
        "minimum area × 6/5",
        after.minimum_area.area_m2 / before.minimum_area.area_m2,
        1.2,
        1e-6,
    );
    assert_close("minimum area", after.minimum_area.area_m2, 0.0145063, 1e-6);
    // The roll block says what was given up.
    assert_close("reserve deg", after.roll.roll_reserve_deg, 5.0, 1e-12);
    for ((e, c), s) in after
        .roll
        .conditions
        .iter()
        .zip(&after.conditions)
        .zip(&before.conditions)
    {
        assert_close(
            "without reserve",
            e.capacity_without_reserve_nm,
            s.capacity_nm,
            1e-9,
        );
        assert_close(
            "given up",
            e.capacity_given_up_nm,
            s.capacity_nm / 6.0,
            1e-9,
        );
        assert_close(
            "given up + kept",
            e.capacity_given_up_nm + c.capacity_nm,
            s.capacity_nm,
            1e-9,
        );
    }
    assert!(
        before
            .roll
            .conditions
            .iter()
            .all(|e| e.capacity_given_up_nm == 0.0)
    );
}

#[test]
fn table_foil_reserve_uses_the_lift_at_usable_less_reserve() {
    let mut p = kim2020_naca0018();
    let before = Balance::of_envelope(&p);
    p.placement.roll_reserve = 3f64.to_radians();
    let after = Balance::of_envelope(&p);
    let nu = p.water.kinematic_viscosity;
    for ((c, b0), b3) in p.envelope.iter().zip(&before).zip(&after) {
        let section = p.elevators.section(c.speed, nu).unwrap();
        let du = b0.usable_deflection;
        let want = p.elevators.moment_per_lift(p.water.density, c.speed)
            * section.lift(du - 3f64.to_radians());
        assert_close("n l_e C₀ C_L(δ_u − 3°)", b3.capacity, want, 1e-9);
        // Not the linear ratio: C_L is not proportional to α up to the stall.
        assert!(
            ((b3.capacity / b0.capacity) - (du.to_degrees() - 3.0) / du.to_degrees()).abs() > 1e-3
        );
        assert_eq!(b3.usable_deflection, du, "δ_u is the foil's");
        // The margin in degrees is what is left of δ_u − δ_a,res.
        let d = p.design();
        assert_close(
            "margin angle",
            b3.margin_angle(&d),
            du - 3f64.to_radians() - b3.trim_elevator_angle(&d).abs(),
            1e-12,
        );
    }
    // 1.5 m/s: δ_u = 10°, so C_L(7°) (was C_L(10°): 77.47 N·m).
    assert_close("nominal before", before[0].capacity, 77.4678, 1e-4);
    assert_close("nominal with 3°", after[0].capacity, 65.7330, 1e-4);
    let r = place(&p, None).unwrap();
    assert_close("t* with 3°", r.max_margin.best_margin_nm, -13.3933, 1e-4);
}

#[test]
fn reserve_larger_than_usable_deflection_leaves_no_capacity() {
    let mut p = kim2020_naca0018();
    p.placement.roll_reserve = 12f64.to_radians();
    for b in Balance::of_envelope(&p) {
        assert_eq!(b.pitch_deflection(), 0.0, "{}", b.name);
        assert_eq!(b.capacity, 0.0, "{}", b.name);
    }
}

#[test]
fn the_simulation_trim_ignores_the_reserve() {
    let mut p = kim2020();
    p.placement.roll_reserve = 5f64.to_radians();
    let s = SimSetup::new(&p, &p.envelope[0], p.design());
    let b = s.balance(0.0);
    assert_eq!(b.roll_reserve, 0.0);
    assert_close("full capacity", b.capacity, 323.136, 5e-4);
}

#[test]
fn place_json_has_the_roll_block() {
    let out = cli(&["place", "--json"]);
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).expect("one JSON document");
    // Appended: every existing field keeps its place.
    let raw = stdout(&out);
    let at = |k: &str| raw.find(&format!("\"{k}\":")).unwrap();
    assert!(
        at("fixed_areas") < at("roll"),
        "roll after the existing fields"
    );
    let roll = &v["roll"];
    assert_eq!(roll["roll_reserve_deg"].as_f64(), Some(0.0));
    assert_eq!(roll["design"], v["max_margin"]["design"]);
    let conditions = roll["conditions"].as_array().unwrap();
    assert_eq!(conditions.len(), v["conditions"].as_array().unwrap().len());
    for c in conditions {
        assert_close(
            "K_φ",
            c["stiffness_nm_per_rad"].as_f64().unwrap(),
            490.0,
            1e-9,
        );
        let w = c["natural_frequency_radps"].as_f64().unwrap();
        assert_close("ω_φ", w, 9.037, 1e-3);
        assert_close(
            "Hz",
            c["natural_frequency_hz"].as_f64().unwrap(),
            w / std::f64::consts::TAU,
            1e-12,
        );
        assert_eq!(c["stable"], true);
        assert_eq!(c["capacity_given_up_nm"].as_f64(), Some(0.0));
        for k in [
            "inertia_kgm2",
            "damping_ratio",
            "damped_frequency_radps",
            "capacity_without_reserve_nm",
        ] {
            assert!(c[k].is_number(), "{k}: {c}");
        }
    }
    let text = stdout(&cli(&["place"]));
    assert!(
        text.contains("5. Roll statics at the max-margin placement"),
        "{text}"
    );
    assert!(text.contains("490.00"), "{text}");
}
