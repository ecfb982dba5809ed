//! The quasi-static tow cable (MODEL.md section 9) against the spec's figures, the no-drag
//! catenary, the critical-angle limit, the inverse problems and the stretch of a finite EA.

use towfish_opt::cable::{
    AxialDamping, Cable, LengthForDepth, SpeedForDepth, TowedCable, length_for_depth,
    speed_for_depth, weight_in_water_from_mass,
};

const RHO: f64 = 1024.0;

/// MODEL.md §9's cable: d = 0.017 m, 1.1 kg/m, C_n 1.5, C_t as given, inextensible.
fn spec_cable(tangential: f64) -> Cable {
    Cable {
        diameter: 0.017,
        weight_in_water: weight_in_water_from_mass(1.1, 0.017, RHO),
        normal_drag_coefficient: 1.5,
        tangential_drag_coefficient: tangential,
        axial_stiffness: None,
        length: Some(300.0),
        breaking_load: None,
        max_length: None,
        mass_per_length: 1.1,
        added_mass_coefficient: 1.0,
        axial_damping: AxialDamping::Ratio(0.5),
    }
}

/// The spec's towfish: f_cx = 115 (U/1.5)² N forward, f_cz = 2450 N up.
fn towed(cable: &Cable, speed: f64) -> TowedCable {
    TowedCable::new(cable, speed, RHO, 115.0 * (speed / 1.5).powi(2), 2450.0)
}

/// `x` rounds to `printed` at `decimals` places (half a unit in the last printed digit).
fn assert_printed(what: &str, x: f64, printed: f64, decimals: i32) {
    let half = 0.5 * 10f64.powi(-decimals);
    assert!(
        (x - printed).abs() <= half,
        "{what}: {x} does not print as {printed} ({decimals} decimals)"
    );
}

#[test]
fn weight_in_water_of_the_spec_cable() {
    assert_printed("w", weight_in_water_from_mass(1.1, 0.017, RHO), 8.5022, 4);
}

#[test]
fn model_section_9_table_to_the_printed_digits() {
    // U, L, depth, layback, top tension, top angle (deg), φ_c (deg).
    let rows = [
        (1.0, 300.0, 267.140, 126.354, 4721.82, 52.712, 43.442),
        (1.5, 100.0, 87.668, 43.950, 3198.07, 47.880, 30.037),
        (1.5, 300.0, 210.871, 200.873, 4245.56, 33.250, 30.037),
        (1.5, 600.0, 367.325, 456.816, 5575.77, 30.542, 30.037),
        (2.0, 300.0, 162.863, 241.083, 3843.21, 23.642, 22.794),
        (2.5, 300.0, 129.390, 262.179, 3570.84, 18.542, 18.330),
    ];
    let cable = spec_cable(0.0);
    for (u, l, depth, layback, tension, angle, critical) in rows {
        let t = towed(&cable, u);
        let top = t.at_length(l).unwrap();
        let at = format!("U {u} L {l}");
        assert_printed(&format!("{at} depth"), top.depth, depth, 3);
        assert_printed(&format!("{at} layback"), top.layback, layback, 3);
        assert_printed(&format!("{at} tension"), top.tension, tension, 2);
        assert_printed(&format!("{at} angle"), top.angle.to_degrees(), angle, 3);
        assert_printed(
            &format!("{at} φ_c"),
            t.critical_angle().to_degrees(),
            critical,
            3,
        );
    }
}

#[test]
fn model_section_9_tangential_drag_line() {
    let top = towed(&spec_cable(0.05), 1.5).at_length(300.0).unwrap();
    assert_printed("depth", top.depth, 211.729, 3);
    assert_printed("layback", top.layback, 200.188, 3);
    assert_printed("tension", top.tension, 4698.78, 2);
}

#[test]
fn no_drag_is_the_catenary_with_horizontal_tension_f_cx() {
    let mut cable = spec_cable(0.0);
    cable.normal_drag_coefficient = 0.0;
    let w = cable.weight_in_water;
    let (h, v0) = (115.0, 2450.0);
    let t = TowedCable::new(&cable, 1.5, RHO, h, v0);
    let lengths: Vec<f64> = (1..=12).map(|i| 50.0 * i as f64).collect();
    for p in t.at_lengths(&lengths).unwrap() {
        let v = v0 + w * p.arc_length;
        let x = h / w * ((v / h).asinh() - (v0 / h).asinh());
        let z = (h.hypot(v) - h.hypot(v0)) / w;
        let rel = |a: f64, b: f64| ((a - b) / b).abs();
        let at = p.arc_length;
        assert!(
            rel(p.layback, x) < 1e-9,
            "s {at}: layback {} vs {x}",
            p.layback
        );
        assert!(rel(p.depth, z) < 1e-9, "s {at}: depth {} vs {z}", p.depth);
        assert!(
            rel(p.tension, h.hypot(v)) < 1e-9,
            "s {at}: tension {}",
            p.tension
        );
        assert!(
            rel(p.angle, (v / h).atan()) < 1e-9,
            "s {at}: angle {}",
            p.angle
        );
    }
    assert_eq!(t.critical_angle(), std::f64::consts::FRAC_PI_2);
}

#[test]
fn long_cables_approach_the_critical_angle_from_either_side() {
    let cable = spec_cable(0.01);
    // From above (the spec's towfish: φ(0) = 87.3°) and from below (a towfish pulling hard
    // forward: φ(0) = 2.9°).
    for t in [
        towed(&cable, 1.5),
        TowedCable::new(&cable, 1.5, RHO, 2000.0, 100.0),
    ] {
        let critical = t.critical_angle();
        let gaps: Vec<f64> = t
            .at_lengths(&[300.0, 1000.0, 3000.0, 20_000.0])
            .unwrap()
            .iter()
            .map(|p| (p.angle - critical).abs().to_degrees())
            .collect();
        assert!(gaps.windows(2).all(|g| g[1] < g[0]), "{gaps:?}");
        assert!(gaps[3] < 1e-6, "φ(20 km) − φ_c = {} deg", gaps[3]);
    }
}

#[test]
fn length_for_depth_round_trips() {
    let cable = spec_cable(0.01);
    let t = towed(&cable, 1.5);
    for depth in [5.0, 87.0, 150.0, 400.0, 2000.0] {
        let LengthForDepth::Reached(p) = length_for_depth(&cable, &t, depth).unwrap() else {
            panic!("depth {depth} not reached");
        };
        assert!(
            (p.depth - depth).abs() < 1e-9 * depth,
            "{depth}: {}",
            p.depth
        );
        let again = t.at_length(p.arc_length).unwrap();
        assert!(
            (again.depth - depth).abs() < 1e-8 * depth,
            "{depth}: {}",
            again.depth
        );
        assert!((again.layback - p.layback).abs() < 1e-8 * depth);
    }
    // The spec's row: 300 m of C_t = 0 cable at 1.5 m/s tows at 210.871 m.
    let spec = spec_cable(0.0);
    let LengthForDepth::Reached(p) = length_for_depth(&spec, &towed(&spec, 1.5), 210.871).unwrap()
    else {
        panic!("not reached");
    };
    assert!((p.arc_length - 300.0).abs() < 0.002, "L = {}", p.arc_length);
}

#[test]
fn a_depth_beyond_the_winch_is_an_answer_with_the_depth_it_does_reach() {
    let mut cable = spec_cable(0.01);
    cable.max_length = Some(250.0);
    let t = towed(&cable, 1.5);
    match length_for_depth(&cable, &t, 250.0).unwrap() {
        LengthForDepth::BeyondMaxLength { max_length, at_max } => {
            assert_eq!(max_length, 250.0);
            assert_eq!(at_max.arc_length, 250.0);
            // The full winch's own top, shallower than asked.
            assert_eq!(at_max, t.at_length(250.0).unwrap());
            assert!((180.0..200.0).contains(&at_max.depth), "{}", at_max.depth);
        }
        other => panic!("{other:?}"),
    }
    // Within the winch it is reached.
    assert!(matches!(
        length_for_depth(&cable, &t, 150.0).unwrap(),
        LengthForDepth::Reached(_)
    ));
}

#[test]
fn speed_for_depth_round_trips_and_names_the_limit_it_misses() {
    let cable = spec_cable(0.0);
    let at = |u: f64| towed(&cable, u);
    match speed_for_depth(at, 300.0, 210.871, (0.5, 3.0)).unwrap() {
        SpeedForDepth::Reached { speed, top } => {
            assert!((speed - 1.5).abs() < 1e-5, "U = {speed}");
            assert!((top.depth - 210.871).abs() < 1e-9, "{}", top.depth);
        }
        other => panic!("{other:?}"),
    }
    // Deeper than 300 m of inextensible cable can hang.
    assert!(matches!(
        speed_for_depth(at, 300.0, 300.5, (0.1, 3.0)).unwrap(),
        SpeedForDepth::TooDeep { slowest, top } if slowest == 0.1 && top.depth < 300.0
    ));
    // Shallower than 2.5 m/s tows it (129.39 m).
    assert!(matches!(
        speed_for_depth(at, 300.0, 100.0, (0.1, 2.5)).unwrap(),
        SpeedForDepth::TooShallow { fastest, top } if fastest == 2.5 && (top.depth - 129.390).abs() < 5e-4
    ));
}

/// Composite Simpson's rule of samples `f` at equal spacing `h` (an even number of intervals).
fn simpson(f: &[f64], h: f64) -> f64 {
    let n = f.len() - 1;
    assert!(n.is_multiple_of(2));
    let inner: f64 = (1..n)
        .map(|i| if i % 2 == 1 { 4.0 * f[i] } else { 2.0 * f[i] })
        .sum();
    h / 3.0 * (f[0] + inner + f[n])
}

#[test]
fn a_finite_ea_differs_from_the_inextensible_cable_by_the_stretch_only() {
    let rigid = spec_cable(0.01);
    let ea = 2e6;
    let elastic = Cable {
        axial_stiffness: Some(ea),
        ..rigid.clone()
    };
    let (l, n) = (300.0, 2000);
    let lengths: Vec<f64> = (0..=n).map(|i| l * i as f64 / n as f64).collect();
    let a = towed(&rigid, 1.5).at_lengths(&lengths).unwrap();
    let b = towed(&elastic, 1.5).at_lengths(&lengths).unwrap();
    let (ta, tb) = (a[n], b[n]);
    // Loads per unstretched length: tension and angle along s are the same.
    assert!(((tb.tension - ta.tension) / ta.tension).abs() < 1e-12);
    assert!((tb.angle - ta.angle).abs() < 1e-12);
    assert_eq!(ta.stretch, 0.0);
    // The positions differ by ∫ (T/EA)(cos φ, sin φ) ds, the stretch by ∫ T/EA ds.
    let integral = |g: &dyn Fn(&towfish_opt::cable::CablePoint) -> f64| {
        simpson(
            &a.iter().map(|p| p.tension / ea * g(p)).collect::<Vec<_>>(),
            l / n as f64,
        )
    };
    let dx = integral(&|p| p.angle.cos());
    let dh = integral(&|p| p.angle.sin());
    let de = integral(&|_| 1.0);
    assert!(de > 0.5, "stretch {de} m should be visible");
    assert!(
        ((tb.layback - ta.layback) - dx).abs() < 1e-8 * dx,
        "{} vs {dx}",
        tb.layback - ta.layback
    );
    assert!(
        ((tb.depth - ta.depth) - dh).abs() < 1e-8 * dh,
        "{} vs {dh}",
        tb.depth - ta.depth
    );
    assert!(
        (tb.stretch - de).abs() < 1e-8 * de,
        "{} vs {de}",
        tb.stretch
    );
}
