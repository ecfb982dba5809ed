//! Accuracy of the crate's integrators against a tight reference (issue 13, "Accuracy of the
//! default integration"): a seeded set of random setups (tests/common/random_setup.rs) over
//! every mode and actuator, each integrated by the test DOP853 (tests/common/dop853.rs) at
//! rtol 1e-12 on the true right-hand side, and today's integrators compared with it.
//!
//! The default integrator (adaptive Dormand–Prince with switch events) must be within 1e-6° of
//! the reference on every run; fixed-step RK4 is measured and printed (`--nocapture`). The
//! reference itself is checked: against closed-form and periodic solutions and SciPy's DOP853
//! (scripts/dop853_crosscheck.py), against the independent trajectories of tests/data, and
//! against itself at tighter tolerances. Of the 120 runs, 2 slide along the anti-windup clamp
//! surface and have no reference (see `referenced_set`; the default integrator's slide is
//! checked against itself at rtol 1e-13 instead), and a few start from an unstable trim, where
//! any two integrations part exponentially from the rounding of the first steps (|Δθ| is then
//! the condition of the problem, not an integrator's error; those are printed, not asserted).
//!
//! Measured at the time of writing (max |Δθ| per run, 118 runs): RK4 dt 0.01 median 5.1e-5°,
//! p90 4.9e-2°, max 14°, 91 runs above 1e-6°; the default median 2.6e-10°, p90 1.0e-8°, max
//! 1.7e-7° over the 108 runs with a stable start (10 start from an unstable trim: 1.4e-9° to
//! 6e-8°, and 1.0e-5° on run 062, whose trim diverges at 1.28 s⁻¹).
#![allow(clippy::excessive_precision, clippy::type_complexity)]

use crate::common;
use common::dop853::{self, Options};
use common::random_setup::random_setups;
use common::reference_solution::*;
use common::{REFERENCE_NAMES, reference, reference_setup};
use nalgebra::{SVector, Vector1, Vector4};
use std::time::Instant;
use towfish_opt::dynamics::{ClosedLoop, Integrator, SimSetup, analyse_stability, idx, simulate};

/// The seeded set the integrators are judged on.
pub const SEED: u64 = 13;
pub const RUNS: usize = 120;

/// Median, 90th percentile, max and the count above `bar` of `v`.
fn summary(v: &[f64], bar: f64) -> String {
    let mut s = v.to_vec();
    s.sort_by(f64::total_cmp);
    let q = |p: f64| s[((s.len() - 1) as f64 * p).round() as usize];
    format!(
        "median {:.2e}, p90 {:.2e}, max {:.2e}, {} of {} above {bar:e} deg",
        q(0.5),
        q(0.9),
        q(1.0),
        s.iter().filter(|&&e| e > bar).count(),
        s.len()
    )
}

/// How often, along the reference, the elevator saturation, the actuator's rate limit and the
/// anti-windup clamp switch between consecutive stored samples (so inside a step).
#[derive(Debug, Default, Clone, Copy)]
struct Switches {
    saturation: usize,
    rate_limit: usize,
    clamp: usize,
}

/// One judged run: name, RK4 and default errors (deg), switches, |λ|·dt.
type Row<'a> = (&'a String, f64, f64, Switches, Option<f64>);

fn switches(setup: &SimSetup, r: &Reference) -> Switches {
    let sys = ClosedLoop::new(setup).expect("setup");
    let branch = branch(setup, &sys);
    let mut n = Switches::default();
    for w in r.states.windows(2) {
        let changed = branch(0.0, &w[0]) ^ branch(0.0, &w[1]);
        n.saturation += (changed & 0b11 != 0) as usize;
        n.clamp += (changed & 0b100 != 0) as usize;
        n.rate_limit += (changed & 0b11000 != 0) as usize;
    }
    n
}

/// |λ|·dt of the fastest mode of the linearised closed loop about trim (K_i = 0 replaced by
/// 1e-6 so that a trim exists), or `None` without an unsaturated trim.
fn fastest_mode_times_dt(setup: &SimSetup) -> Option<f64> {
    let mut s = setup.clone();
    if s.controller.ki == 0.0 {
        s.controller.ki = 1e-6;
    }
    let st = analyse_stability(&s).ok()?;
    st.modes
        .iter()
        .map(|m| m.natural_frequency * setup.dt)
        .reduce(f64::max)
}

/// The random set with a reference for each run, and the runs left out (name, why): those where
/// the reference's step size collapses because the solution slides along the anti-windup clamp
/// surface (|δ_cmd| = δ_max with K_i e δ_cmd > 0, where ė_I jumps between e and 0 and the
/// Filippov solution keeps δ_cmd on the surface); a step-size-controlled integrator can only
/// chatter there, so no rtol-1e-12 reference exists without a sliding-mode treatment.
fn referenced_set() -> (
    Vec<(String, SimSetup)>,
    Vec<Reference>,
    Vec<(String, String)>,
) {
    let mut kept = Vec::new();
    let mut refs = Vec::new();
    let mut excluded = Vec::new();
    for (name, s) in random_setups(SEED, RUNS) {
        match reference_solution(&s) {
            Ok(r) => {
                kept.push((name, s));
                refs.push(r);
            }
            Err(e) => {
                assert!(e.contains("Filippov sliding"), "{name}: {e}");
                excluded.push((name, e));
            }
        }
    }
    assert!(
        kept.len() >= 100,
        "only {} runs have a reference",
        kept.len()
    );
    assert!(excluded.len() <= RUNS / 20, "{excluded:#?}");
    (kept, refs, excluded)
}

fn with(setup: &SimSetup, integrator: Integrator) -> SimSetup {
    SimSetup {
        integrator,
        ..setup.clone()
    }
}

/// Whether a run starts from a trim whose linearised loop is unstable (so that rounding
/// differences grow exponentially from t = 0).
fn unstable_start(setup: &SimSetup) -> bool {
    matches!(setup.initial, towfish_opt::dynamics::InitialState::Trim)
        && analyse_stability(setup).is_ok_and(|st| !st.stable)
}

#[test]
fn default_integrator_is_within_1e_6_deg_of_the_reference_on_the_random_set() {
    let t0 = Instant::now();
    let (set, refs, excluded) = referenced_set();
    let ref_time = t0.elapsed();
    let max_steps = refs
        .iter()
        .map(|r| r.stats.accepted + r.stats.rejected)
        .max()
        .unwrap();
    println!("most steps in one reference: {max_steps}");
    let evaluations: usize = refs.iter().map(|r| r.stats.evaluations).sum();
    let rejected: usize = refs.iter().map(|r| r.stats.rejected).sum();
    let accepted: usize = refs.iter().map(|r| r.stats.accepted).sum();

    let dopri = Integrator::default();
    let mut rk4 = Vec::new();
    let mut dp = Vec::new();
    let mut rows = Vec::new();
    let (mut t_rk4, mut t_dp) = (0.0, 0.0);
    for ((name, s), r) in set.iter().zip(&refs) {
        let t = Instant::now();
        let a = simulate(&with(s, Integrator::Rk4)).unwrap_or_else(|e| panic!("{name}: {e}"));
        t_rk4 += t.elapsed().as_secs_f64();
        let t = Instant::now();
        let b = simulate(&with(s, dopri)).unwrap_or_else(|e| panic!("{name}: {e}"));
        t_dp += t.elapsed().as_secs_f64();
        let (ea, eb) = (max_theta_error_deg(s, &a, r), max_theta_error_deg(s, &b, r));
        rk4.push(ea);
        dp.push(eb);
        rows.push((name, ea, eb, switches(s, r), fastest_mode_times_dt(s)));
    }

    for (name, e) in &excluded {
        println!("left out (sliding on the clamp surface, no reference): {name}: {e}");
    }
    println!(
        "reference (DOP853 rtol {REFERENCE_RTOL:e}, atol {REFERENCE_ATOL:e}) over {} runs: {:.2} s (with the {} left out), \
         {accepted} steps accepted, {rejected} rejected, {evaluations} evaluations",
        set.len(),
        ref_time.as_secs_f64(),
        excluded.len()
    );
    println!(
        "RK4 dt 0.01 ({t_rk4:.3} s): max |dtheta| per run {}",
        summary(&rk4, 1e-6)
    );
    println!(
        "default adaptive ({t_dp:.3} s): max |dtheta| per run {}",
        summary(&dp, 1e-6)
    );
    for (label, keep) in [
        (
            "ideal",
            (|n: &String| n.contains(" ideal ")) as fn(&String) -> bool,
        ),
        ("lag", |n| n.contains(" lag ")),
        ("lag+rate", |n| n.contains(" lag+rate ")),
        ("held", |n| n.contains(" Held ")),
        ("heave", |n| n.contains(" Heave ")),
        ("free", |n| n.contains(" Free ")),
    ] {
        let pick = |v: &[f64]| -> Vec<f64> {
            rows.iter()
                .zip(v)
                .filter(|(r, _)| keep(r.0))
                .map(|(_, e)| *e)
                .collect()
        };
        println!("  {label:>8}: RK4 {}", summary(&pick(&rk4), 1e-6));
        println!("  {label:>8}: DP  {}", summary(&pick(&dp), 1e-6));
    }

    let with_sat = rows.iter().filter(|r| r.3.saturation > 0).count();
    let with_rate = rows.iter().filter(|r| r.3.rate_limit > 0).count();
    let with_clamp = rows.iter().filter(|r| r.3.clamp > 0).count();
    let fast = rows
        .iter()
        .filter(|r| r.4.is_some_and(|l| l >= 0.5))
        .count();
    let pinned = set
        .iter()
        .zip(&refs)
        .filter(|((_, s), r)| {
            let sys = ClosedLoop::new(s).unwrap();
            sys.elevator(r.states.last().unwrap()).0.abs() >= sys.delta_max() * (1.0 - 1e-9)
        })
        .count();
    println!(
        "coverage: {with_sat} runs switch saturation, {with_rate} the rate limit, {with_clamp} the \
         anti-windup clamp between samples; {fast} have a mode with |lambda|*dt >= 0.5; {pinned} \
         end with the elevator at its limit"
    );
    let mut worst: Vec<_> = rows.iter().collect();
    let show = |title: &str, worst: &[&Row], n: usize| {
        println!("{title} (RK4 / default max |dtheta| deg, switches sat/rate/clamp, |lambda|*dt):");
        for r in worst.iter().take(n) {
            println!(
                "  {:.2e} / {:.2e}  {}/{}/{}  {}  {}",
                r.1,
                r.2,
                r.3.saturation,
                r.3.rate_limit,
                r.3.clamp,
                r.4.map_or("-".into(), |l| format!("{l:.2}")),
                r.0
            );
        }
    };
    worst.sort_by(|a, b| b.1.total_cmp(&a.1));
    show("worst RK4 runs", &worst, 12);
    worst.sort_by(|a, b| b.2.total_cmp(&a.2));
    show("worst default runs", &worst, 6);
    // The set has what issue 13 names: switching inside steps and fast modes.
    assert!(with_sat >= 10 && with_rate >= 5 && with_clamp >= 5 && fast >= 5);
    assert!(pinned >= 3, "persistently saturated runs: {pinned}");
    assert!(
        rk4.iter().all(|&e| e < 45.0),
        "RK4: {}",
        summary(&rk4, 1e-6)
    );
    let mut judged = 0;
    let mut judged_max: f64 = 0.0;
    for (((name, s), _), e) in set.iter().zip(&refs).zip(&dp) {
        if unstable_start(s) {
            println!("unstable start, not judged: {name}: {e:.2e} deg");
            assert!(*e < 1e-3, "{name}: {e}");
        } else {
            judged += 1;
            judged_max = judged_max.max(*e);
            assert!(*e <= 1e-6, "{name}: max |dtheta| {e:e} deg");
        }
    }
    println!("default adaptive on the {judged} runs with a stable start: max {judged_max:.2e} deg");
    assert!(judged >= 100, "only {judged} runs judged");
    assert!(ref_time.as_secs_f64() < 30.0, "reference took {ref_time:?}");
}

/// The reference against itself at tighter tolerances on the whole random set: its θ error is
/// far below the 1e-6° the integrators are judged by, switches and all.
#[test]
fn the_reference_is_self_consistent_on_the_random_set() {
    let (set, refs, _) = referenced_set();
    let mut d13 = Vec::new();
    let mut d14 = Vec::new();
    let t = Instant::now();
    let mut tighter_failed = Vec::new();
    for ((name, s), r12) in set.iter().zip(&refs) {
        for (rtol, atol, d) in [(1e-13, 1e-15, &mut d13), (1e-14, 1e-16, &mut d14)] {
            match reference_solution_with(s, rtol, atol) {
                Ok(r) => {
                    let diff = max_theta_difference_deg(r12, &r);
                    if diff > 1e-8 {
                        let n = switches(s, r12);
                        println!(
                            "rtol {rtol:e}: {diff:.2e} deg  sat/rate/clamp {}/{}/{}  {name}",
                            n.saturation, n.rate_limit, n.clamp
                        );
                    }
                    d.push(diff)
                }
                Err(e) => {
                    assert!(e.contains("Filippov sliding"), "{name}: {e}");
                    tighter_failed.push(format!("rtol {rtol:e}: {name}: {e}"));
                }
            }
        }
    }
    for f in &tighter_failed {
        println!("no tighter reference (sliding on the clamp surface): {f}");
    }
    println!(
        "reference rtol 1e-12 vs 1e-13: max |dtheta| per run {}",
        summary(&d13, 1e-8)
    );
    println!(
        "reference rtol 1e-12 vs 1e-14: max |dtheta| per run {}",
        summary(&d14, 1e-8)
    );
    println!(
        "({:.2} s for rtol 1e-13 and 1e-14)",
        t.elapsed().as_secs_f64()
    );
    assert!(
        d13.iter().chain(&d14).all(|&d| d <= 1e-8),
        "{d13:?} {d14:?}"
    );
    assert!(
        d13.len() + d14.len() + 4 >= 2 * set.len(),
        "{tighter_failed:#?}"
    );
}

/// The reference at rtol 1e-12 against the independent rtol-1e-10 trajectories of tests/data.
#[test]
fn the_reference_matches_the_independent_trajectories() {
    for name in REFERENCE_NAMES {
        let s = reference_setup(name);
        let r = reference_solution(&s).unwrap_or_else(|e| panic!("{name}: {e}"));
        let rows = reference(name);
        assert_eq!(rows.len(), r.times.len(), "{name}");
        let mut e = [0.0f64; 3];
        for (row, (&t, x)) in rows.iter().zip(r.times.iter().zip(&r.states)) {
            assert!((row[0] - t).abs() < 1e-9, "{name}: time {} vs {t}", row[0]);
            let sys = ClosedLoop::new(&s).unwrap();
            let d = [
                x[idx::THETA].to_degrees() - row[4],
                sys.elevator(x).0.to_degrees() - row[5],
                (x[idx::U] - row[1]).abs().max((x[idx::W] - row[2]).abs()),
            ];
            for (ei, di) in e.iter_mut().zip(d) {
                *ei = ei.max(di.abs());
            }
        }
        println!(
            "{name}: max |dtheta| {:.2e} deg, |ddelta| {:.2e} deg, |du|,|dw| {:.2e} m/s",
            e[0], e[1], e[2]
        );
        if name == "c_dist50" {
            // SciPy's DOP853 on the same case (scripts/dop853_crosscheck.py), θ in degrees.
            let scipy = [
                (1.0, 7.282891815786570e-01),
                (5.0, 1.455600094856663e+00),
                (10.0, 1.467623104601584e+00),
                (30.0, 1.392740819132898e+00),
                (60.0, 1.286731732114691e+00),
            ];
            for (t, th) in scipy {
                let k = (t / 0.1f64).round() as usize;
                let ours = r.states[k][idx::THETA].to_degrees();
                println!(
                    "c_dist50 theta({t}) = {ours:.15e} deg, SciPy {th:.15e}, diff {:.1e}",
                    ours - th
                );
                assert!(
                    (ours - th).abs() < 1e-9,
                    "c_dist50 at {t}: {ours} vs SciPy {th}"
                );
            }
        }
        // The files carry 9 decimals (5e-10); their own tolerance is rtol 1e-10.
        assert!(
            e[0] <= 1e-7 && e[1] <= 1e-6 && e[2] <= 1e-8,
            "{name}: {e:?}"
        );
    }
}

/// Closed-form checks of the integrator itself: a linear oscillator, a right-hand side that
/// jumps at the break times (exact solution known), and the Arenstorf orbit (Hairer–Nørsett–
/// Wanner's DOP853 example), which is periodic.
#[test]
fn dop853_on_problems_with_known_solutions() {
    // x'' = −x: (cos t, −sin t).
    let times: Vec<f64> = (0..=200).map(|k| k as f64 * 0.1).collect();
    let (xs, _) = dop853::integrate(
        |_, _, x: &SVector<f64, 2>| SVector::<f64, 2>::new(x[1], -x[0]),
        |_, _| 0,
        SVector::<f64, 2>::new(1.0, 0.0),
        0.0,
        20.0,
        Options::new(1e-12, 1e-14),
        &[],
        &times,
    )
    .unwrap();
    let e = times
        .iter()
        .zip(&xs)
        .map(|(t, x)| (x[0] - t.cos()).abs().max((x[1] + t.sin()).abs()))
        .fold(0.0, f64::max);
    println!("oscillator: max error {e:.2e}");
    assert!(e < 1e-11, "oscillator {e}");

    // ẋ = −x + u(t_seg), u = 0, 1, −2 on [0, 0.37), [0.37, 1.234), [1.234, 3]; the value at
    // the right end of a segment is the segment's own.
    let breaks = [1.234, 0.37];
    let u = |seg: f64| {
        if seg >= 1.234 {
            -2.0
        } else if seg >= 0.37 {
            1.0
        } else {
            0.0
        }
    };
    let exact = |t: f64| {
        let mut x: f64 = 1.0;
        let mut a = 0.0;
        for (b, ub) in [(0.37, 0.0), (1.234, 1.0), (3.0, -2.0)] {
            let tb = t.min(b);
            if tb > a {
                x = ub + (x - ub) * (-(tb - a)).exp();
            }
            a = b;
        }
        x
    };
    let times = [0.0, 0.37, 0.5, 1.0, 1.234, 2.0, 3.0];
    let (xs, _) = dop853::integrate(
        |seg, _, x: &Vector1<f64>| Vector1::new(-x[0] + u(seg)),
        |_, _| 0,
        Vector1::new(1.0),
        0.0,
        3.0,
        Options::new(1e-12, 1e-14),
        &breaks,
        &times,
    )
    .unwrap();
    for (t, x) in times.iter().zip(&xs) {
        assert!(
            (x[0] - exact(*t)).abs() < 1e-12,
            "t {t}: {} vs {}",
            x[0],
            exact(*t)
        );
    }

    // Arenstorf orbit: back to its start after one period.
    let (mu, period) = (0.012277471, 17.0652165601579625588917206249);
    let arenstorf = |_: f64, _: f64, y: &Vector4<f64>| {
        let mup = 1.0 - mu;
        let d1 = ((y[0] + mu).powi(2) + y[1] * y[1]).powf(1.5);
        let d2 = ((y[0] - mup).powi(2) + y[1] * y[1]).powf(1.5);
        Vector4::new(
            y[2],
            y[3],
            y[0] + 2.0 * y[3] - mup * (y[0] + mu) / d1 - mu * (y[0] - mup) / d2,
            y[1] - 2.0 * y[2] - mup * y[1] / d1 - mu * y[1] / d2,
        )
    };
    let y0 = Vector4::new(0.994, 0.0, 0.0, -2.00158510637908252240537862224);
    let (ys, stats) = dop853::integrate(
        arenstorf,
        |_, _| 0,
        y0,
        0.0,
        period,
        Options::new(1e-12, 1e-14),
        &[],
        &[period],
    )
    .unwrap();
    let e = (ys[0] - y0).amax();
    println!(
        "Arenstorf y(T): {} |y(T) - y(0)| {e:.2e} in {stats:?}",
        ys[0]
            .iter()
            .map(|v| format!("{v:.16e}"))
            .collect::<Vec<_>>()
            .join(" ")
    );
    // SciPy's DOP853 at the same tolerances (scripts/dop853_crosscheck.py) ends at
    let scipy = Vector4::new(
        9.9400000000408384e-01,
        2.1667540991401803e-11,
        3.4787013061809979e-09,
        -2.0015851057427558e+00,
    );
    println!("Arenstorf: |ours - SciPy| {:.2e}", (ys[0] - scipy).amax());
    assert!((ys[0] - scipy).amax() < 1e-8);
    assert!(e < 1e-7, "Arenstorf {e}");
}

/// The runs that slide along the anti-windup clamp surface (no DOP853 reference): the default
/// integrator holds |δ_cmd| on δ_max while the integral runs just fast enough for it, and
/// agrees with itself at rtol 1e-13 to 1e-6°.
#[test]
fn sliding_on_the_clamp_surface_holds_the_command_at_the_limit() {
    let sliding: Vec<(String, SimSetup)> = random_setups(SEED, RUNS)
        .into_iter()
        .filter(|(n, _)| n.starts_with("048") || n.starts_with("052"))
        .collect();
    assert_eq!(sliding.len(), 2);
    for (name, s) in &sliding {
        let a = simulate(s).unwrap_or_else(|e| panic!("{name}: {e}"));
        let b = simulate(&with(s, Integrator::adaptive(1e-13))).unwrap();
        let e = a
            .samples
            .iter()
            .zip(&b.samples)
            .map(|(x, y)| (x.theta - y.theta).abs().to_degrees())
            .fold(0.0, f64::max);
        println!("{name}: default vs rtol 1e-13: max |dtheta| {e:.2e} deg");
        assert!(e <= 1e-6, "{name}: {e}");
        let dmax = s.elevators.delta_max;
        let on_limit = a
            .samples
            .iter()
            .filter(|x| (x.delta_cmd.abs() - dmax).abs() < 1e-9)
            .count();
        println!("{name}: {on_limit} samples with |delta_cmd| = delta_max to 1e-9 rad");
        assert!(on_limit >= 5, "{name}: the command does not slide");
    }
}
