//! Max-margin placement and elevator capacity: the LPs against brute force and closed forms.

use crate::common;
use common::*;
use rand::rngs::StdRng;
use rand::{Rng, SeedableRng};
use towfish_opt::model::{Design, Interval, OperatingCondition};
use towfish_opt::placement::{
    DesignSpace, MaxMarginResult, PlacementStatus, max_margin, minimum_area, moment_scale,
    worst_case_lp,
};
use towfish_opt::problem::Problem;
use towfish_opt::statics::Balance;

/// M_trim + M_d of a design under one condition, written out independently of the library
/// from MODEL.md section 3, N·m.
fn moment_by_hand(p: &Problem, c: &OperatingCondition, d: &Design) -> f64 {
    let (s, co) = c.pitch_target.sin_cos();
    let w = p.vehicle.weight;
    d.r_cx * (c.f_cz * co - c.f_cx * s)
        - d.h_c * (c.f_cx * co + c.f_cz * s)
        - d.x_g * w * co
        - d.z_g * w * s
        + c.disturbance
}

/// M_e,max under one condition, N·m.
fn capacity_by_hand(p: &Problem, c: &OperatingCondition) -> f64 {
    let e = &p.elevators;
    e.count as f64
        * e.lever_arm
        * 0.5
        * p.water.density
        * e.area
        * c.speed
        * c.speed
        * e.lift_slope
        * e.delta_max
}

/// Margin of a design under one condition (MODEL.md section 3).
fn margin_by_hand(p: &Problem, c: &OperatingCondition, d: &Design) -> f64 {
    capacity_by_hand(p, c) - moment_by_hand(p, c, d).abs()
}

fn worst_by_hand(p: &Problem, d: &Design) -> f64 {
    p.envelope
        .iter()
        .map(|c| margin_by_hand(p, c, d))
        .fold(f64::INFINITY, f64::min)
}

/// A random variation of the paper's problem: tow forces, h_c, area, a random envelope of 1–6
/// conditions and a random placement box.
fn random_problem(rng: &mut StdRng) -> Problem {
    let mut p = kim2020();
    p.tow.f_cx = rng.random_range(50.0..250.0);
    p.tow.f_cz = rng.random_range(1500.0..3000.0);
    p.tow.h_c = rng.random_range(0.0..0.4);
    p.elevators.area = rng.random_range(0.01..0.05);
    let n = rng.random_range(1..=6);
    p.envelope = (0..n)
        .map(|i| {
            let speed: f64 = rng.random_range(0.8..2.5);
            OperatingCondition {
                name: format!("k{i}"),
                speed,
                f_cx: p.tow.f_cx * (speed / p.tow.speed).powi(2),
                f_cz: p.tow.f_cz,
                pitch_target: rng.random_range(-5f64..5.0).to_radians(),
                disturbance: rng.random_range(-150.0..150.0),
                cable: None,
            }
        })
        .collect();
    let r0 = rng.random_range(-0.2..0.2);
    let x0 = rng.random_range(-0.15..0.15);
    p.placement.r_cx = Interval::new(r0, r0 + rng.random_range(0.01..0.3));
    p.placement.x_g = Interval::new(x0, x0 + rng.random_range(0.01..0.2));
    p.placement.preferred = Design {
        r_cx: rng.random_range(-0.3..0.3),
        x_g: rng.random_range(-0.2..0.2),
        ..p.design()
    };
    p
}

#[test]
fn max_margin_lp_equals_grid_search_on_200_random_problems() {
    let mut rng = StdRng::seed_from_u64(20201005);
    let n_grid = 201;
    let mut seen = std::collections::HashSet::new();
    for trial in 0..200 {
        let p = random_problem(&mut rng);
        let balances = Balance::of_envelope(&p);
        let space = DesignSpace::from_spec(&p.placement, p.design());
        let tol = if trial % 2 == 0 { 0.0 } else { 2.0 };
        // A required margin in a third of the trials, so that every status occurs.
        let required = if trial % 3 == 0 {
            rng.random_range(0.0..200.0)
        } else {
            0.0
        };
        let res =
            max_margin(&balances, &space, &p.placement.preferred, tol, required).expect("solved");
        let (rb, xb) = (p.placement.r_cx, p.placement.x_g);
        let (hr, hx) = (
            rb.width() / (n_grid - 1) as f64,
            xb.width() / (n_grid - 1) as f64,
        );
        let mut grid = Vec::with_capacity(n_grid * n_grid);
        for i in 0..n_grid {
            for j in 0..n_grid {
                let d = p.design_at(rb.lo + i as f64 * hr, xb.lo + j as f64 * hx);
                grid.push(worst_by_hand(&p, &d));
            }
        }
        let grid_best = grid.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        // The optimum lies within half a cell of a grid point; each margin is Lipschitz with
        // |∂/∂r_cx| ≤ f_cz + f_cx and |∂/∂x_g| ≤ W.
        let lip = 0.5 * (hr * (p.tow.f_cz + p.tow.f_cx) + hx * p.vehicle.weight);
        let t = res.best_margin_nm;
        // The interior-point optimum is accurate to about 1e-8 relative.
        assert!(
            grid_best <= t + 1e-6 + 1e-8 * t.abs(),
            "trial {trial}: grid {grid_best} beats LP {t}"
        );
        assert!(
            t - grid_best <= lip + 1e-6,
            "trial {trial}: LP {t} vs grid {grid_best}, resolution {lip}"
        );
        // The second-stage point is in the box, has the reported margin, keeps the target
        // margin and is the nearest point that does.
        let d = res.design;
        assert!(
            rb.lo - 1e-12 <= d.r_cx
                && d.r_cx <= rb.hi + 1e-12
                && xb.lo - 1e-12 <= d.x_g
                && d.x_g <= xb.hi + 1e-12
        );
        let w = worst_by_hand(&p, &d);
        assert_close(
            &format!("trial {trial}: reported worst margin"),
            res.worst_margin_nm,
            w,
            1e-9,
        );
        assert_second_stage(&p, &res, tol, required, &format!("trial {trial}"));
        let want_status = if t < 0.0 {
            PlacementStatus::Infeasible
        } else if t < required {
            PlacementStatus::BelowRequiredMargin
        } else {
            PlacementStatus::Feasible
        };
        assert_eq!(res.status, want_status, "trial {trial}");
        seen.insert(format!("{want_status:?}"));
        assert!(
            !res.binding.is_empty(),
            "trial {trial}: some condition binds"
        );
    }
    assert_eq!(
        seen.len(),
        3,
        "every status occurs among the trials: {seen:?}"
    );
}

/// How far below its target margin the reported point may be, as a fraction of the moment
/// scale: twice the second stage's widening δ (at most 1e-8 on these problems) plus the
/// stage-1 LP's accuracy (docs/cli.md, `place`).
const STAGE2_ACCURACY_REL: f64 = 3e-8;

/// The second stage's promise (docs/cli.md, `place`): with the target t* − tol, raised to the
/// required margin when t* reaches it, the reported point keeps the target to within
/// [`STAGE2_ACCURACY_REL`] of the moment scale, and no point of the box keeping the target (or
/// the point's own margin, when that is lower) is nearer the preferred point (against the
/// exact nearest point, found by hand).
#[track_caller]
fn assert_second_stage(p: &Problem, res: &MaxMarginResult, tol: f64, required: f64, what: &str) {
    let scale = moment_scale(
        &Balance::of_envelope(p),
        &DesignSpace::from_spec(&p.placement, p.design()),
    );
    let t = res.best_margin_nm;
    let target = if t >= required {
        (t - tol).max(required)
    } else {
        t - tol
    };
    let w = worst_by_hand(p, &res.design);
    assert!(
        w >= target - STAGE2_ACCURACY_REL * scale && w <= t + 1e-8 * scale,
        "{what}: point margin {w} not between the target {target} and the best {t}"
    );
    // (Where the point misses the target by the solver's error, it must be the nearest point
    // keeping its own margin.)
    let (nearest, at) = nearest_by_hand(p, target.min(w), 1e-10 * scale)
        .unwrap_or_else(|| panic!("{what}: no point keeps {}", target.min(w)));
    let got = distance_from_preferred(p, &res.design);
    assert!(
        got <= nearest + 1e-6,
        "{what}: ({}, {}) at {nearest} is nearer the preferred point than the reported ({}, {}) at {got}",
        at.r_cx,
        at.x_g,
        res.design.r_cx,
        res.design.x_g
    );
}

/// `trials` seeded random problems with margin tolerance `tol` and the required margin that
/// `required` makes of the best margin and the moment scale; each must keep its promise.
fn second_stage_on_random_problems(
    seed: u64,
    trials: usize,
    tol: f64,
    required: impl Fn(f64, f64) -> f64,
) {
    let mut rng = StdRng::seed_from_u64(seed);
    for trial in 0..trials {
        let p = random_problem(&mut rng);
        let balances = Balance::of_envelope(&p);
        let space = DesignSpace::from_spec(&p.placement, p.design());
        let best = worst_case_lp(&balances, &space)
            .expect("solved")
            .best_margin;
        let req = required(best, moment_scale(&balances, &space));
        let res = max_margin(&balances, &space, &p.placement.preferred, tol, req).expect("solved");
        assert_second_stage(&p, &res, tol, req, &format!("trial {trial}"));
    }
}

#[test]
fn zero_margin_tolerance_gives_the_nearest_point_keeping_the_best_margin() {
    second_stage_on_random_problems(13, 300, 0.0, |_, _| 0.0);
}

#[test]
fn a_required_margin_at_the_best_still_gets_the_nearest_point_that_keeps_it() {
    // Just below the best (feasible: the target is the required margin) and just above it
    // (below required: the target is the best less the tolerance).
    for (seed, tol, offset) in [
        (14, 2.0, -1e-7),
        (15, 0.0, -1e-7),
        (16, 2.0, 1e-7),
        (17, 0.0, 0.0),
    ] {
        second_stage_on_random_problems(seed, 150, tol, |best, scale| best + offset * scale);
    }
}

#[test]
fn second_stage_picks_the_preferred_point_when_it_is_optimal() {
    // One condition with a wide zero-elevator band: the whole zero line is optimal, and the
    // preferred point on it must come back.
    let mut p = kim2020();
    p.envelope.truncate(1);
    let balances = Balance::of_envelope(&p);
    let space = DesignSpace::from_spec(&p.placement, p.design());
    let on_line = Design {
        r_cx: 0.009388 + 1.2 * 0.02,
        x_g: 0.02,
        ..p.design()
    };
    let res = max_margin(&balances, &space, &on_line, 1e-3, 50.0).expect("solved");
    assert_eq!(res.status, PlacementStatus::Feasible);
    assert_close("best margin = capacity", res.best_margin_nm, 323.136, 1e-4);
    assert_close("r_cx", res.design.r_cx, on_line.r_cx, 2e-5);
    assert_close("x_g", res.design.x_g, on_line.x_g, 2e-5);
}

#[test]
fn kim2020_max_margin_point_and_its_binding_conditions() {
    let p = kim2020();
    let r = towfish_opt::analysis::place(&p, None).expect("place");
    let m = &r.max_margin;
    assert_eq!(m.status, PlacementStatus::Feasible);
    // slow_dist_±: capacity at 1.2 m/s is 323.136 × 0.64 = 206.807 N·m; the best worst case
    // balances +50 and −50 around a trim moment of zero: 206.807 − 50 = 156.807.
    assert_close(
        "best worst-case margin",
        m.best_margin_nm,
        206.807 - 50.0,
        1e-3,
    );
    assert_eq!(
        m.binding,
        vec!["slow_dist_pos".to_string(), "slow_dist_neg".to_string()]
    );
    assert!(m.worst_margin_nm >= m.best_margin_nm - 1.0 - 1e-6);
    assert_close(
        "worst at the point",
        m.worst_margin_nm,
        worst_by_hand(&p, &m.design),
        1e-9,
    );
}

#[test]
fn minimum_area_at_a_fixed_point_equals_the_closed_form() {
    // s_min = max_k (M_req + |M_k + M_d,k|) / κ_k with κ_k = M_e,max,k / s.
    let p = kim2020();
    let balances = Balance::of_envelope(&p);
    for (r, x) in [(0.05, 0.03), (-0.07, 0.04), (0.0, 0.0)] {
        let d = p.design_at(r, x);
        let a = minimum_area(
            &balances,
            p.elevators.area,
            &DesignSpace::fixed(d),
            &d,
            0.0,
            50.0,
        )
        .expect("solved");
        let want = balances
            .iter()
            .map(|b| (50.0 + b.required_moment(&d).abs()) / (b.capacity / p.elevators.area))
            .fold(0.0, f64::max);
        assert_close(
            &format!("s_min at ({r}, {x})"),
            a.area_m2,
            want,
            want * 1e-6,
        );
        assert_close(
            "margin with s_min (1 + 1e-4)",
            a.placement.worst_margin_nm,
            50.0,
            0.05,
        );
        assert!(a.placement.worst_margin_nm >= 50.0);
    }
}

#[test]
fn minimum_area_with_free_placement_is_no_larger_than_any_fixed_one_and_holds_the_margin() {
    let p = kim2020();
    let r = towfish_opt::analysis::place(&p, None).expect("place");
    let free = &r.minimum_area;
    assert_eq!(free.placement.status, PlacementStatus::Feasible);
    // Placed with s_min × (1 + 1e-4), the margin is kept to within the solver's accuracy.
    assert!(
        free.placement.worst_margin_nm >= 50.0 - 1e-6,
        "margin {}",
        free.placement.worst_margin_nm
    );
    assert_close(
        "margin at s_min",
        free.placement.worst_margin_nm,
        50.0,
        0.05,
    );
    for f in &r.fixed_areas {
        assert!(
            free.area_m2 <= f.minimum_area.area_m2 + 1e-9,
            "{}: {} < {}",
            f.name,
            f.minimum_area.area_m2,
            free.area_m2
        );
    }
    // The binding pair slow_dist_± needs 2·50 + 2·50 = 2 × 50 of margin around zero trim:
    // κ(1.2) s = 100 N·m with κ(1.2) = 206.807 / 0.025.
    assert_close("s_min free", free.area_m2, 100.0 / (206.807 / 0.025), 1e-6);
}

#[test]
fn freeing_towing_point_height_and_cg_height_never_lowers_the_margin() {
    let mut p = kim2020();
    let balances = Balance::of_envelope(&p);
    let two = max_margin(
        &balances,
        &DesignSpace::from_spec(&p.placement, p.design()),
        &p.placement.preferred,
        0.0,
        0.0,
    )
    .unwrap();
    p.placement.h_c = Some(Interval::new(0.05, 0.3));
    p.placement.z_g = Some(Interval::new(0.0, 0.05));
    let space = DesignSpace::from_spec(&p.placement, p.design());
    assert_eq!(space.free.len(), 4);
    let four = max_margin(&balances, &space, &p.placement.preferred, 0.0, 0.0).unwrap();
    assert!(four.best_margin_nm >= two.best_margin_nm - 1e-6);
    // Coarse 4-D grid: the LP is at least as good as every grid point.
    let mut grid_best = f64::NEG_INFINITY;
    let n = 9;
    let lin = |r: Interval, i: usize| r.lo + r.width() * i as f64 / (n - 1) as f64;
    for a in 0..n {
        for b in 0..n {
            for c in 0..n {
                for e in 0..n {
                    let d = Design {
                        r_cx: lin(p.placement.r_cx, a),
                        x_g: lin(p.placement.x_g, b),
                        h_c: lin(p.placement.h_c.unwrap(), c),
                        z_g: lin(p.placement.z_g.unwrap(), e),
                    };
                    grid_best = grid_best.max(worst_by_hand(&p, &d));
                }
            }
        }
    }
    assert!(grid_best <= four.best_margin_nm + 1e-6);
    assert_close(
        "4-D worst margin at the point",
        four.worst_margin_nm,
        worst_by_hand(&p, &four.design),
        1e-9,
    );
}

#[test]
fn infeasible_envelope_gives_the_status_and_names_the_condition() {
    let mut p = kim2020();
    p.envelope.push(OperatingCondition {
        name: "storm".into(),
        speed: 1.5,
        f_cx: 115.0,
        f_cz: 2450.0,
        pitch_target: 0.0,
        disturbance: 1000.0,
        cable: None,
    });
    let r = towfish_opt::analysis::place(&p, None)
        .expect("an infeasible envelope is an answer, not an error");
    let m = &r.max_margin;
    assert_eq!(m.status, PlacementStatus::Infeasible);
    assert!(m.best_margin_nm < 0.0);
    assert_eq!(m.unmeetable, vec!["storm".to_string()]);
    assert!(
        m.binding.contains(&"storm".to_string()),
        "binding: {:?}",
        m.binding
    );
    // The most negative trim moment in the box is −(2450·0.15 + 23 + 2940·0.08) = −625.7 N·m,
    // so |M + 1000| ≥ 374.3 > 323.136 everywhere: best alone = 323.136 − 374.3.
    let storm = m.margins.iter().find(|c| c.condition == "storm").unwrap();
    assert_close(
        "storm best alone",
        storm.best_alone_nm,
        323.136 - (1000.0 - 625.7),
        1e-3,
    );
}

#[test]
fn jointly_infeasible_envelope_names_the_binding_pair() {
    // At 1.2 m/s the capacity is 206.807 N·m. ±250 N·m can each be trimmed somewhere in the
    // box, but no single placement holds both: the best worst case is 206.807 − 250.
    let mut p = kim2020();
    let mk = |name: &str, md: f64| OperatingCondition {
        name: name.into(),
        speed: 1.2,
        f_cx: 73.6,
        f_cz: 2450.0,
        pitch_target: 0.0,
        disturbance: md,
        cable: None,
    };
    p.envelope = vec![mk("push", 250.0), mk("pull", -250.0)];
    let r = towfish_opt::analysis::place(&p, None).unwrap();
    let m = &r.max_margin;
    assert_eq!(m.status, PlacementStatus::Infeasible);
    assert_close("best margin", m.best_margin_nm, 206.807 - 250.0, 1e-3);
    assert!(
        m.unmeetable.is_empty(),
        "each alone is meetable: {:?}",
        m.unmeetable
    );
    assert_eq!(m.binding, vec!["push".to_string(), "pull".to_string()]);
}

/// The point of {(r_cx, x_g) in the box : every margin ≥ floor − slack} nearest the problem's
/// preferred point in box-normalised distance, found exactly and independently of the
/// library: the preferred point itself, its projection onto one edge line of the polygon, or a
/// vertex (two edge lines), whichever is feasible and nearest. `None` when the set is empty.
fn nearest_by_hand(p: &Problem, floor: f64, slack: f64) -> Option<(f64, Design)> {
    let (rb, xb) = (p.placement.r_cx, p.placement.x_g);
    let at = |y: [f64; 2]| p.design_at(rb.lo + y[0] * rb.width(), xb.lo + y[1] * xb.width());
    // Half-planes g·y ≤ h in normalised coordinates y: the box, then ±(M_trim + M_d) ≤ M_e,max
    // − floor per condition (M_trim + M_d is linear in y).
    let mut lines: Vec<([f64; 2], f64)> = vec![
        ([1.0, 0.0], 1.0),
        ([-1.0, 0.0], 0.0),
        ([0.0, 1.0], 1.0),
        ([0.0, -1.0], 0.0),
    ];
    for c in &p.envelope {
        let m0 = moment_by_hand(p, c, &at([0.0, 0.0]));
        let g = [
            moment_by_hand(p, c, &at([1.0, 0.0])) - m0,
            moment_by_hand(p, c, &at([0.0, 1.0])) - m0,
        ];
        let room = capacity_by_hand(p, c) - floor;
        lines.push((g, room - m0));
        lines.push(([-g[0], -g[1]], room + m0));
    }
    let pref = [
        (p.placement.preferred.r_cx - rb.lo) / rb.width(),
        (p.placement.preferred.x_g - xb.lo) / xb.width(),
    ];
    let mut candidates = vec![pref];
    for (i, (g, h)) in lines.iter().enumerate() {
        let gg = g[0] * g[0] + g[1] * g[1];
        let s = (g[0] * pref[0] + g[1] * pref[1] - h) / gg;
        candidates.push([pref[0] - s * g[0], pref[1] - s * g[1]]);
        for (g2, h2) in &lines[i + 1..] {
            let det = g[0] * g2[1] - g[1] * g2[0];
            if det.abs() > 1e-14 * gg.sqrt() * (g2[0].hypot(g2[1])) {
                candidates.push([(h * g2[1] - g[1] * h2) / det, (g[0] * h2 - h * g2[0]) / det]);
            }
        }
    }
    let inside = |y: &[f64; 2]| {
        y.iter().all(|v| (-1e-12..=1.0 + 1e-12).contains(v))
            && worst_by_hand(p, &at(*y)) >= floor - slack
    };
    candidates
        .iter()
        .filter(|y| inside(y))
        .map(|y| ((y[0] - pref[0]).hypot(y[1] - pref[1]), at(*y)))
        .min_by(|a, b| a.0.total_cmp(&b.0))
}

/// Box-normalised distance of a design from the problem's preferred point.
fn distance_from_preferred(p: &Problem, d: &Design) -> f64 {
    let (rb, xb) = (p.placement.r_cx, p.placement.x_g);
    ((d.r_cx - p.placement.preferred.r_cx) / rb.width())
        .hypot((d.x_g - p.placement.preferred.x_g) / xb.width())
}
