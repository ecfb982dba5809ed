//! The static margin, the cable safety factor and the cable for the design depth of each
//! design, re-evaluated on its written problem file with `place` and `tow` (not with
//! src/design/verify.rs).

use towfish_opt::analysis::{TowRequest, TowStatus, place, tow};
use towfish_opt::design::{RequirementKind, Sense};

use super::fixtures::{Made, assert_rel, kim2020, naca0018, num, the, verdicts, with_blocks};

/// The written file is the record's configuration (positions and gains as f64, exactly).
fn assert_written_is_the_configuration(m: &Made) {
    let c = &m.record.configuration;
    let d = m.problem.design();
    assert_eq!(
        [d.r_cx, d.x_g, d.h_c, d.z_g],
        [c.point_x_m, c.cg_x_m, c.point_height_m, c.cg_z_m],
        "the written placement"
    );
    assert_eq!(
        m.problem.elevators.area, c.elevator_area_m2,
        "the written elevator area"
    );
    assert_eq!(
        m.problem.lateral.fin_area, c.fin_area_m2,
        "the written fin area"
    );
    let k = &m.problem.controller;
    assert_eq!([k.kp, k.kd, k.ki], c.gains.array(), "the written gains");
}

/// The margin verdict against `place`'s case table for a `[[point]]` at the written design.
fn check_margin(m: &Made) {
    assert_written_is_the_configuration(m);
    let d = m.problem.design();
    let point = format!(
        "[[point]]\nname = \"written\"\npoint_x_m = {}\ncg_x_m = {}\n",
        num(d.r_cx),
        num(d.x_g)
    );
    let p = with_blocks(&m.written, &[point]);
    let report = place(&p, None).expect("place runs");
    let cases = report
        .points
        .iter()
        .find(|pt| pt.name == "written")
        .expect("the written point's cases");
    assert_eq!((cases.r_cx_m, cases.x_g_m), (d.r_cx, d.x_g));
    assert_eq!(
        cases.entries.len(),
        p.envelope.len(),
        "one entry per condition"
    );
    let worst = cases
        .entries
        .iter()
        .min_by(|a, b| a.margin_nm.total_cmp(&b.margin_nm))
        .expect("entries");
    let v = the(&m.record, RequirementKind::Margin);
    println!(
        "{}: margin case table {} N·m ({}), verdict {:?} N·m; max-margin LP {} N·m",
        m.record.problem,
        worst.margin_nm,
        worst.condition,
        v.value,
        report.max_margin.worst_margin_nm
    );
    // The same M_e,max − |M_trim| of each condition: to rounding.
    assert_rel(
        "worst margin, N·m",
        worst.margin_nm,
        v.value.expect("a margin"),
        1e-12,
    );
    assert_eq!(
        v.decided_by,
        format!("envelope condition {}", worst.condition)
    );
    assert_eq!(v.sense, Sense::AtLeast);
    assert_eq!(
        v.limit, p.placement.required_margin,
        "the limit is margin_nm"
    );
    assert_eq!(v.pass, worst.margin_nm >= v.limit, "{v:?}");
    // Not moved by a settling requirement, the written placement is `place`'s max-margin one
    // on the written file (the same LP on the same data: to 1e-9 m).
    if !m
        .record
        .steps
        .iter()
        .any(|s| s.outcome.starts_with("moved to"))
    {
        let mm = report.max_margin.design;
        assert!(
            (mm.r_cx - d.r_cx).abs() < 1e-9 && (mm.x_g - d.x_g).abs() < 1e-9,
            "max-margin {mm:?} against the written {d:?}"
        );
    }
}

#[test]
fn kim2020_margin_verdict_matches_the_place_case_table_of_the_written_design() {
    check_margin(kim2020());
}

#[test]
fn naca0018_margin_verdict_matches_the_place_case_table_of_the_written_design() {
    let m = naca0018();
    // The elevators step resized them (0.025 → 0.055 m²): the written file holds 50 N·m.
    assert_eq!(m.record.configuration.file_elevator_area_m2, 0.025);
    assert!(
        (m.problem.elevators.area - 0.055).abs() < 1e-12,
        "{}",
        m.problem.elevators.area
    );
    check_margin(m);
    let v = the(&m.record, RequirementKind::Margin);
    assert!(v.pass && v.value.unwrap() < 52.0, "{v:?}");
}

#[test]
fn kim2020_cable_safety_factor_matches_the_tow_table_of_the_written_design() {
    let m = kim2020();
    let v = the(&m.record, RequirementKind::CableSafetyFactor);
    let t = tow(&m.problem, &TowRequest::default()).expect("tow runs");
    let breaking = m
        .problem
        .cable
        .as_ref()
        .and_then(|c| c.breaking_load)
        .expect("kim2020's cable has a breaking load");
    // Breaking load over each point's top tension, computed here.
    let worst = t
        .points
        .iter()
        .max_by(|a, b| a.top_tension_n.total_cmp(&b.top_tension_n))
        .expect("tow points");
    let sf = breaking / worst.top_tension_n;
    println!("kim2020: safety factor {sf} (tow), verdict {:?}", v.value);
    assert_rel("safety factor", sf, v.value.expect("a value"), 1e-12);
    assert!(
        v.decided_by
            .contains(&format!("{:.0} N at the ship", worst.top_tension_n))
    );
    assert_eq!(v.pass, sf >= v.limit);
    assert_eq!(v.limit, 3.0);
}

#[test]
fn kim2020_cable_for_the_design_depth_matches_tow_with_that_depth() {
    let m = kim2020();
    let r = &m.problem.requirements;
    let (depth, max) = (r.design_depth.unwrap(), r.max_cable.unwrap());
    let v = the(&m.record, RequirementKind::DesignDepth);
    let t = tow(
        &m.problem,
        &TowRequest {
            depth: Some(depth),
            ..TowRequest::default()
        },
    )
    .expect("tow --depth runs");
    assert!(!t.points.is_empty());
    for pt in &t.points {
        assert_eq!(pt.status, TowStatus::Ok, "{pt:?}");
        // The solved length tows at the depth (the quasi-static cable's own tolerance).
        assert!((pt.depth_m - depth).abs() < 1e-6, "{pt:?}");
    }
    let worst = t
        .points
        .iter()
        .max_by(|a, b| a.length_m.total_cmp(&b.length_m))
        .unwrap();
    println!(
        "kim2020: cable for {depth} m {} m at {} m/s (tow --depth), verdict {:?}",
        worst.length_m, worst.speed_mps, v.value
    );
    // The same length-for-depth solve at each envelope speed: to rounding.
    assert_rel(
        "cable for the depth, m",
        worst.length_m,
        v.value.expect("a length"),
        1e-9,
    );
    assert_eq!(v.decided_by, format!("{:.2} m/s", worst.speed_mps));
    assert_eq!((v.limit, v.pass), (max, worst.length_m <= max));
}

#[test]
fn every_verdict_kind_is_re_evaluated() {
    // The kinds the modules of this binary re-evaluate; a new kind in a record fails here
    // until a test re-evaluates it.
    use RequirementKind::*;
    let checked = [
        Margin,
        Settling,
        PitchRms,
        Heel,
        HeadingStable,
        CableSafetyFactor,
        DesignDepth,
    ];
    for m in [kim2020(), naca0018()] {
        for v in &m.record.verdicts {
            assert!(
                checked.contains(&v.requirement),
                "{v:?} is not re-evaluated"
            );
        }
        assert_eq!(
            m.record.meets_requirements,
            m.record.verdicts.iter().all(|v| v.pass)
        );
    }
    // kim2020 states seven requirements (pitch RMS in two sea states), kim2020-naca0018 two.
    let k = &kim2020().record;
    assert_eq!(k.verdicts.len(), 7, "{:?}", k.verdicts);
    assert_eq!(verdicts(k, PitchRms).len(), 2);
    assert_eq!(naca0018().record.verdicts.len(), 2);
}

#[test]
fn a_placement_box_that_moves_the_towing_point_height_carries_it_through() {
    // With h_c free in [0.1, 0.3] m the max-margin point has its own towing-point height: the
    // configuration, the design's problem (what verification and the roll exhibit run) and
    // the roll exhibit must all use it, not the file's 0.2 m.
    use towfish_opt::design::{DesignOptions, design, exhibits};
    let text = super::fixtures::small_kim2020(
        "",
        &[(
            "cg_x_range_m = [-0.08, 0.08]      # CG travel from ballast (x_g)",
            "cg_x_range_m = [-0.08, 0.08]\npoint_height_range_m = [0.1, 0.3]\npreferred_point_height_m = 0.3",
        )],
    );
    let p =
        towfish_opt::problem::parse_at(&text, "h_c free", Some(&super::fixtures::problems_dir()))
            .expect("parses");
    let placed = place(&p, None).unwrap().max_margin.design;
    assert!(
        (placed.h_c - p.tow.h_c).abs() > 1e-3,
        "the box moves h_c: {} vs the file's {}",
        placed.h_c,
        p.tow.h_c
    );
    let opts = DesignOptions {
        seed: None,
        map_grid: 5,
    };
    let d = design(&p, &text, &opts, &towfish_opt::tuning::Silent).expect("design");
    let c = &d.record.configuration;
    assert_eq!(c.point_height_m, placed.h_c);
    assert_eq!(d.problem.tow.h_c, placed.h_c);
    let ex = exhibits(&p, &d, 5).expect("exhibits");
    assert_eq!(ex.roll.design.h_c, placed.h_c);
}
