//! Foil tables in problem files and through every analysis (issue 8, MODEL.md §8): the
//! kim2020-naca0018 problem's placement, finite span, relative table paths, bad foil files,
//! the dynamics with a table (trim, stall time) and the tuner's ranking of stalled runs.

use crate::common;
use common::*;
use towfish_opt::analysis::{place, setup_of};
use towfish_opt::dynamics::{InitialState, MetricsSpec, simulate, simulate_metrics};
use towfish_opt::placement::PlacementStatus;
use towfish_opt::problem::{self, Problem};

const NACA: &str = include_str!("../../problems/kim2020-naca0018.toml");

fn naca() -> Problem {
    problem::parse(NACA, "kim2020-naca0018.toml").expect("valid")
}

fn capacities(p: &Problem) -> Vec<(String, f64)> {
    place(p, None)
        .unwrap()
        .conditions
        .iter()
        .map(|c| (c.name.clone(), c.capacity_nm))
        .collect()
}

#[test]
fn naca0018_placement_is_model_section_8s() {
    let r = place(&naca(), None).unwrap();
    for (name, cap, stall) in [
        ("slow", 46.23, 9.0),
        ("nominal", 77.47, 10.0),
        ("fast", 144.86, 11.0),
    ] {
        let c = r.conditions.iter().find(|c| c.name == name).unwrap();
        assert!(
            (c.capacity_nm - cap).abs() <= 6e-3,
            "{name}: {}",
            c.capacity_nm
        );
        let f = c.foil.as_ref().unwrap();
        assert!((f.stall_deg - stall).abs() < 1e-9 && f.usable_deflection_deg == stall);
    }
    let m = &r.max_margin;
    assert_eq!(m.status, PlacementStatus::Infeasible);
    assert!(
        (m.best_margin_nm + 3.771).abs() < 1e-3,
        "{}",
        m.best_margin_nm
    );
    assert_eq!(m.binding, vec!["slow_dist_pos", "slow_dist_neg"]);
    // Elevators of 0.05408 m² each (2.16x, chord and so Re held) restore 50 N·m.
    let area = r.minimum_area.area_m2;
    assert!((area - 0.05408).abs() < 1e-5, "{area}");
}

#[test]
fn finite_span_and_a_table_file_relative_to_the_problem() {
    let span = NACA.replace(
        "chord_m = 0.125",
        "chord_m = 0.125\naspect_ratio = 3.2\nspan_efficiency = 0.9",
    );
    let p = problem::parse(&span, "span.toml").unwrap();
    let caps = capacities(&p);
    for (name, want) in [("slow", 45.49), ("nominal", 76.89), ("fast", 143.68)] {
        let got = caps.iter().find(|c| c.0 == name).unwrap().1;
        assert!((got - want).abs() <= 6e-3, "{name}: {got}");
    }
    // The same table as a file beside the problem gives the built-in's numbers.
    let dir = tempfile::tempdir().unwrap();
    std::fs::create_dir(dir.path().join("foils")).unwrap();
    std::fs::copy(
        concat!(env!("CARGO_MANIFEST_DIR"), "/problems/foils/naca0018.csv"),
        dir.path().join("foils/naca0018.csv"),
    )
    .unwrap();
    let path = dir.path().join("p.toml");
    std::fs::write(
        &path,
        NACA.replace("foil = \"naca0018\"", "foil = \"foils/naca0018.csv\""),
    )
    .unwrap();
    let from_file = problem::load(&path).unwrap();
    assert_eq!(capacities(&from_file), capacities(&naca()));
    assert!(
        from_file
            .foil_source
            .unwrap()
            .ends_with("foils/naca0018.csv")
    );
}

#[test]
fn bad_foil_inputs_exit_2_naming_file_line_and_reason() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(
        dir.path().join("bad.csv"),
        "reynolds,alpha_deg,cl,cd\n1e5,0,0,0.01\n1e5,5\n",
    )
    .unwrap();
    let cases = [
        (
            NACA.replace("foil = \"naca0018\"", "foil = \"bad.csv\""),
            "bad.csv:3: expected 4 fields, found 2",
        ),
        (
            NACA.replace("foil = \"naca0018\"", "foil = \"missing.csv\""),
            "elevators.foil = \"missing.csv\": cannot read",
        ),
        (
            NACA.replace("chord_m = 0.125", ""),
            "elevators.chord_m = (missing): required with a foil table",
        ),
        (
            NACA.replace(
                "chord_m = 0.125",
                "chord_m = 0.125\nlift_slope_per_deg = 0.11",
            ),
            "elevators.lift_slope_per_deg = 0.11: not used with a foil table",
        ),
        (
            NACA.replace(
                "foil = \"naca0018\"",
                "foil = \"naca0018\"\naspect_ratio = 0.1",
            ),
            "elevators.aspect_ratio = 0.1: ",
        ),
        // ν = 2e-5 m²/s: Re 7 500 at 1.2 m/s, below the 1e4 block, whose C_L is negative
        // from 1° to 12°.
        (
            NACA.replace(
                "kinematic_viscosity_m2ps = 1.19e-6",
                "kinematic_viscosity_m2ps = 2e-5",
            ),
            "envelope[1] (slow).speed_mps = 1.2: at Re = 7500 C_L does not rise from 0 to a stall",
        ),
    ];
    for (text, needle) in cases {
        let path = dir.path().join("p.toml");
        std::fs::write(&path, &text).unwrap();
        let out = cli(&["place", path.to_str().unwrap()]);
        assert_eq!(out.status.code(), Some(2), "{needle}: {}", stderr(&out));
        assert!(stderr(&out).contains(needle), "{needle}: {}", stderr(&out));
    }
}

#[test]
fn place_prints_the_foil_columns_and_beyond_stall() {
    let out = cli(&[
        "place",
        concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/problems/kim2020-naca0018.toml"
        ),
    ]);
    assert_eq!(out.status.code(), Some(1), "infeasible envelope");
    let text = stdout(&out);
    for needle in [
        " α_s ",
        " δ_u ",
        "C_L,u",
        "46.229",
        "77.468",
        "126050",
        "NO: beyond stall",
        "INFEASIBLE",
    ] {
        assert!(text.contains(needle), "{needle}");
    }
    // The linear problem keeps its columns.
    let out = cli(&["place"]);
    assert!(!stdout(&out).contains("α_s") && !stdout(&out).contains("beyond stall"));
}

#[test]
fn dynamics_with_the_table_trims_and_counts_time_past_stall() {
    let p = naca();
    let c = p.scenario("c").unwrap();
    // From its trim the towfish stays put: the trim uses the table's inverse of C_L.
    let s = setup_of(&p, c)
        .with_initial(InitialState::Trim)
        .with_horizon(20.0);
    let tr = simulate(&s).unwrap();
    let drift = tr
        .samples
        .iter()
        .map(|x| (x.theta - s.pitch_target).abs())
        .fold(0.0, f64::max);
    assert!(drift < 1e-9, "{drift}");
    // Held at 1.5 m/s, δ_trim −1.05° (as the linear foil: C_L is 0.11/deg up to 2°).
    assert!((tr.samples[0].delta.to_degrees() + 1.05).abs() < 0.01);
    // (f) drives the elevator to its 30° limit, far past the 10° stall.
    let f = setup_of(&p, p.scenario("f").unwrap()).with_horizon(60.0);
    let m = simulate_metrics(&f, &MetricsSpec::default()).unwrap();
    assert_eq!(m.stall_angle.map(f64::to_degrees), Some(10.0));
    assert!(m.stalled_time > 55.0, "{}", m.stalled_time);
    // The linear foil never stalls.
    let lin = kim2020();
    let m = simulate_metrics(
        &setup_of(&lin, lin.scenario("f").unwrap()).with_horizon(60.0),
        &MetricsSpec::default(),
    )
    .unwrap();
    assert_eq!((m.stall_angle, m.stalled_time), (None, 0.0));
    // A trim that needs more lift than the foil gives before stall is refused: (e) needs
    // 312 N·m of the 77.5 N·m the table gives at 1.5 m/s.
    let s = towfish_opt::dynamics::SimSetup::nominal(&p, p.design_at(-0.07, 0.04))
        .with_initial(InitialState::Trim);
    let r = simulate(&s);
    assert!(
        matches!(
            r,
            Err(towfish_opt::dynamics::SimError::TrimBeyondStall { .. })
        ),
        "{r:?}"
    );
}

#[test]
fn a_settled_run_past_stall_ranks_after_every_one_below_it() {
    use towfish_opt::tuning::feasible_cost;
    let p = naca();
    let s = setup_of(&p, p.scenario("c").unwrap()).with_horizon(60.0);
    let mut m = simulate_metrics(&s, &MetricsSpec::default()).unwrap();
    m.settling = towfish_opt::dynamics::Settling::Settled { time: 59.0 };
    m.stalled_time = 0.0;
    let below = feasible_cost(&m);
    m.settling = towfish_opt::dynamics::Settling::Settled { time: 0.5 };
    m.stalled_time = 0.01;
    let past = feasible_cost(&m);
    assert!(past > below, "{past} vs {below}");
    assert!((past - (60.0 + 0.01)).abs() < 1e-12);
}

#[test]
fn the_foil_file_is_an_input_no_output_may_overwrite() {
    let dir = tempfile::tempdir().unwrap();
    let table = dir.path().join("t.csv");
    std::fs::copy(
        concat!(env!("CARGO_MANIFEST_DIR"), "/problems/foils/naca0018.csv"),
        &table,
    )
    .unwrap();
    let path = dir.path().join("p.toml");
    std::fs::write(
        &path,
        NACA.replace("foil = \"naca0018\"", "foil = \"t.csv\""),
    )
    .unwrap();
    let before = std::fs::read(&table).unwrap();
    let out = cli(&[
        "simulate",
        path.to_str().unwrap(),
        "--scenario",
        "c",
        "--horizon",
        "1",
        "--csv",
        table.to_str().unwrap(),
    ]);
    assert_eq!(out.status.code(), Some(2), "{}", stderr(&out));
    assert!(stderr(&out).contains("foil table"), "{}", stderr(&out));
    assert_eq!(std::fs::read(&table).unwrap(), before);
}

/// Random foil tables (seeded: every block's C_L and C_D scaled by its own factor in
/// [0.3, 1.5]) through the max-margin LP: its best worst-case margin equals the best over a
/// fine grid of the placement box, to the grid's resolution.
#[test]
fn random_tables_max_margin_lp_matches_brute_force() {
    use towfish_opt::foil::FoilTable;
    use towfish_opt::model::ElevatorFoil;
    use towfish_opt::placement::{DesignSpace, worst_case_lp};
    use towfish_opt::statics::Balance;
    let mut rng = common::rng::SplitMix64::new(8);
    let base = naca();
    let box_r = base.placement.r_cx;
    let box_x = base.placement.x_g;
    for case in 0..20 {
        let mut table = (*FoilTable::naca0018()).clone();
        for b in &mut table.blocks {
            let k = rng.uniform(0.3, 1.5);
            b.cl.iter_mut().for_each(|c| *c *= k);
            b.cd.iter_mut().for_each(|c| *c *= k);
        }
        let mut p = base.clone();
        p.elevators.foil = ElevatorFoil::Table {
            table: std::sync::Arc::new(table),
            chord: rng.uniform(0.08, 0.2),
        };
        let balances = Balance::of_envelope(&p);
        let space = DesignSpace::from_spec(&p.placement, p.design());
        let lp = worst_case_lp(&balances, &space).unwrap().best_margin;
        let n = 301;
        let mut grid = f64::NEG_INFINITY;
        for i in 0..n {
            for j in 0..n {
                let d = p.design_at(
                    box_r.lo + (box_r.hi - box_r.lo) * i as f64 / (n - 1) as f64,
                    box_x.lo + (box_x.hi - box_x.lo) * j as f64 / (n - 1) as f64,
                );
                let worst = balances
                    .iter()
                    .map(|b| b.margin(&d))
                    .fold(f64::INFINITY, f64::min);
                grid = grid.max(worst);
            }
        }
        // The margin moves at most (|∂/∂r_cx|·Δr + |∂/∂x_g|·Δx)/2 between grid points.
        let step = balances
            .iter()
            .map(|b| {
                b.coeffs[0].abs() * (box_r.hi - box_r.lo) / (n - 1) as f64
                    + b.coeffs[1].abs() * (box_x.hi - box_x.lo) / (n - 1) as f64
            })
            .fold(0.0, f64::max);
        assert!(
            lp >= grid - 1e-6,
            "case {case}: LP {lp} below the grid's {grid}"
        );
        assert!(
            lp <= grid + step,
            "case {case}: LP {lp} above the grid's {grid} + {step}"
        );
    }
}

/// A blown-up fixed-step run with a table ends in the integrator's non-finite-state error
/// (exit 3), as with the linear foil — a NaN angle is not an index into the table.
#[test]
fn a_diverging_run_with_a_table_is_a_non_finite_state_not_a_panic() {
    let naca = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/problems/kim2020-naca0018.toml"
    );
    let out = cli(&[
        "simulate",
        naca,
        "--scenario",
        "c",
        "--fixed-step",
        "--dt",
        "5",
        "--horizon",
        "400",
    ]);
    assert_eq!(out.status.code(), Some(3), "{}", stderr(&out));
    assert!(
        stderr(&out).contains("non-finite state"),
        "{}",
        stderr(&out)
    );
    let t = towfish_opt::foil::FoilTable::naca0018().section(1.5e5);
    assert!(t.lift(f64::NAN).is_nan() && t.drag(f64::NAN).is_nan());
    assert!(t.lift_drag(f64::NAN).0.is_nan());
}
