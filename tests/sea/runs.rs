//! The towfish on the dynamic cable behind a heaving ship (MODEL.md §10): calm water stays
//! steady and tends to §9's shape as the segments get shorter, a tiny regular heave gives the
//! linearised system's frequency response, the response converges as N doubles and does not
//! depend on the RK4 sub-step.

use crate::common;

use towfish_opt::cable::{AxialDamping, Cable, LumpedLine, TowedCable};
use towfish_opt::dynamics::SimSetup;
use towfish_opt::seakeeping::{
    CableRecorder, CableRunSetup, CableRunStatus, STABLE_RATE_STEP, SeaSample, ix, run_cable, start,
};

const U: f64 = 1.5;
const L: f64 = 300.0;
const RHO: f64 = 1024.0;

/// kim2020's 17 mm, 1.1 kg/m cable with EA = 2e7 N.
fn kim_cable() -> Cable {
    let mut c = common::kim2020().cable.unwrap();
    c.axial_stiffness = Some(2e7);
    c.axial_damping = AxialDamping::Ratio(0.5);
    c.added_mass_coefficient = 1.0;
    assert!((c.mass_per_length - 1.1).abs() < 1e-12);
    c
}

/// kim2020 at design (c) (r_cx 0.05 m, x_g 0.03 m) on 300 m of cable in `segments`.
fn setup(segments: usize, horizon: f64) -> CableRunSetup {
    let p = common::kim2020();
    let c = kim_cable();
    let design = towfish_opt::model::Design {
        r_cx: 0.05,
        x_g: 0.03,
        ..p.design()
    };
    CableRunSetup {
        line: LumpedLine::new(&c, L, segments, RHO).unwrap(),
        cable: c,
        sim: SimSetup::nominal(&p, design).with_horizon(horizon),
        warmup: 0.0,
        rate_step: STABLE_RATE_STEP,
    }
}

fn samples(
    s: &CableRunSetup,
    ship: &impl Fn(f64) -> (f64, f64),
) -> (Vec<SeaSample>, CableRunStatus) {
    let mut rec = CableRecorder {
        stride: 1,
        ..Default::default()
    };
    let r = run_cable(s, ship, &mut rec).unwrap();
    (rec.samples, r.status)
}

/// ζ = a cos ωt, its amplitude ramped in over the first 100 s.
fn regular(amp: f64, period: f64) -> impl Fn(f64) -> (f64, f64) {
    move |t| {
        let omega = 2.0 * std::f64::consts::PI / period;
        let r = towfish_opt::sea::amplitude_ramp(t, 100.0);
        let z = [
            amp * (omega * t).cos(),
            -amp * omega * (omega * t).sin(),
            -amp * omega * omega * (omega * t).cos(),
        ];
        let [z, zd, _] = towfish_opt::sea::ramped(z, r);
        (z, zd)
    }
}

/// Least-squares fit of mean + amplitude·cos(ωt + phase) to (t, y): (mean, amplitude, phase).
fn harmonic(ts: &[f64], ys: &[f64], omega: f64) -> (f64, f64, f64) {
    use nalgebra::{Matrix3, Vector3};
    let mut m = Matrix3::zeros();
    let mut r = Vector3::zeros();
    for (&t, &y) in ts.iter().zip(ys) {
        let phi = Vector3::new(1.0, (omega * t).cos(), (omega * t).sin());
        m += phi * phi.transpose();
        r += phi * y;
    }
    let x = m.lu().solve(&r).unwrap();
    (x[0], x[1].hypot(x[2]), (-x[2]).atan2(x[1]))
}

#[test]
fn calm_water_stays_steady_and_tends_to_the_quasi_static_cable() {
    // §9 for the towfish's own steady tow force: the towing point's depth and layback.
    let s = setup(40, 10.0);
    let (_, _, steady) = start(&s).unwrap();
    let qs = TowedCable::new(&s.cable, U, RHO, steady.f_cx, steady.f_cz)
        .at_length(L)
        .unwrap();
    // The towing point is 0.2 m above and 0.05 m ahead of the CO at θ = 0.
    let (depth9, layback9) = (qs.depth + 0.2, qs.layback + 0.05);
    let mut errors = Vec::new();
    for n in [10, 20, 40, 80] {
        let s = setup(n, 200.0);
        let (run, status) = samples(&s, &|_| (0.0, 0.0));
        assert_eq!(status, CableRunStatus::Completed);
        let (first, last) = (run[0], *run.last().unwrap());
        for x in &run {
            assert!(
                x.towfish.theta.abs() < 1e-11,
                "N {n}: θ {} rad at {} s",
                x.towfish.theta,
                x.towfish.t
            );
            assert!(
                (x.depth - first.depth).abs() < 1e-8,
                "N {n}: depth moved at {} s",
                x.towfish.t
            );
            assert!((x.ship_tension - first.ship_tension).abs() < 1e-6);
            assert_eq!(x.slack_segments, 0);
        }
        println!(
            "N {n}: depth {:.4} m (§9 {depth9:.4}), layback {:.4} m (§9 {layback9:.4}), ship \
             tension {:.3} N (§9 {:.3}), towfish {:.3} N (steady {:.3})",
            last.depth,
            last.layback,
            last.ship_tension,
            qs.tension,
            last.towfish_tension,
            steady.f_cx.hypot(steady.f_cz)
        );
        assert!((last.towfish_tension - steady.f_cx.hypot(steady.f_cz)).abs() < 1e-6);
        assert!((last.ship_tension / qs.tension - 1.0).abs() < 0.002 * 40.0 / n as f64);
        errors.push(((last.depth - depth9).abs(), (last.layback - layback9).abs()));
    }
    // Second order in the segment length: 0.26, 0.07, 0.018, 0.005 m in depth.
    assert!(
        errors[2].0 < 0.08 && errors[2].1 < 0.12,
        "N 40: {:?}",
        errors[2]
    );
    assert!(
        errors[3].0 < 0.02 && errors[3].1 < 0.03,
        "N 80: {:?}",
        errors[3]
    );
    for w in errors.windows(2) {
        let ratio = w[0].0 / w[1].0;
        assert!(
            (3.0..5.0).contains(&ratio),
            "depth error ratio {ratio} as N doubles"
        );
    }
}

/// The linearised coupled system (finite-difference Jacobian about the steady tow, moving
/// frame) driven by ζ = a cos ωt: the complex amplitudes of θ and depth.
fn linear_response(
    s: &CableRunSetup,
    amp: f64,
    omega: f64,
) -> (nalgebra::Complex<f64>, nalgebra::Complex<f64>) {
    use nalgebra::{Complex, DMatrix, DVector};
    let (c, y0, _) = start(s).unwrap();
    let n = y0.len();
    let mut sc = towfish_opt::seakeeping::Scratch::default();
    let mut rate = |y: &[f64], ship: (f64, f64)| {
        let mut dy = vec![0.0; n];
        c.rate(1.0, ship, y, &mut dy, &mut sc);
        dy
    };
    let h = 1e-6;
    let mut m = DMatrix::<Complex<f64>>::zeros(n, n);
    for j in 0..n {
        let hj = h * y0[j].abs().max(1.0);
        let (mut yp, mut ym) = (y0.clone(), y0.clone());
        yp[j] += hj;
        ym[j] -= hj;
        let (fp, fm) = (rate(&yp, (0.0, 0.0)), rate(&ym, (0.0, 0.0)));
        for i in 0..n {
            m[(i, j)] = Complex::new(
                -(fp[i] - fm[i]) / (2.0 * hj),
                if i == j { omega } else { 0.0 },
            );
        }
    }
    let (zp, zm) = (rate(&y0, (h, 0.0)), rate(&y0, (-h, 0.0)));
    let (dp, dm) = (rate(&y0, (0.0, h)), rate(&y0, (0.0, -h)));
    let rhs = DVector::from_iterator(
        n,
        (0..n).map(|i| {
            Complex::new(
                (zp[i] - zm[i]) / (2.0 * h),
                omega * (dp[i] - dm[i]) / (2.0 * h),
            ) * amp
        }),
    );
    let x = m.lu().solve(&rhs).unwrap();
    (x[ix::THETA], x[ix::Z])
}

#[test]
fn tiny_regular_heave_matches_the_linearised_frequency_response() {
    let (amp, period) = (0.01, 8.0);
    let omega = 2.0 * std::f64::consts::PI / period;
    let s = setup(20, 600.0);
    let (lin_theta, lin_depth) = linear_response(&s, amp, omega);
    let (run, _) = samples(&s, &regular(amp, period));
    let tail: Vec<_> = run
        .iter()
        .filter(|x| x.towfish.t >= 600.0 - 10.0 * period)
        .collect();
    let ts: Vec<f64> = tail.iter().map(|x| x.towfish.t).collect();
    for (name, lin, ys) in [
        (
            "θ",
            lin_theta,
            tail.iter().map(|x| x.towfish.theta).collect::<Vec<_>>(),
        ),
        (
            "depth",
            lin_depth,
            tail.iter().map(|x| x.depth).collect::<Vec<_>>(),
        ),
    ] {
        let (_, am, ph) = harmonic(&ts, &ys, omega);
        println!(
            "{name}: run {am:.6e} at {:.3}°, linearised {:.6e} at {:.3}°",
            ph.to_degrees(),
            lin.norm(),
            lin.arg().to_degrees()
        );
        // Measured: 0.03 % and 0.003° (the ramp's transient and O(a²) terms).
        assert!((am / lin.norm() - 1.0).abs() < 0.005, "{name} amplitude");
        let dphase = (ph - lin.arg() + std::f64::consts::PI).rem_euclid(2.0 * std::f64::consts::PI)
            - std::f64::consts::PI;
        assert!(
            dphase.abs().to_degrees() < 0.2,
            "{name} phase off by {dphase} rad"
        );
    }
    // kim2020 (c) on 300 m at 1.5 m/s, 8 s heave: about 2.8° of pitch per metre of heave.
    let per_metre = lin_theta.norm().to_degrees() / amp;
    assert!(
        (2.0..4.0).contains(&per_metre),
        "pitch per metre of heave {per_metre}"
    );
}

/// Pitch RMS over the last 200 s of a 1 m, 8 s regular heave.
fn pitch_rms(s: &CableRunSetup) -> f64 {
    let (run, _) = samples(s, &regular(1.0, 8.0));
    let tail: Vec<_> = run
        .iter()
        .filter(|x| x.towfish.t >= s.sim.horizon - 200.0)
        .collect();
    (tail
        .iter()
        .map(|x| x.towfish.theta * x.towfish.theta)
        .sum::<f64>()
        / tail.len() as f64)
        .sqrt()
}

#[test]
fn the_response_converges_as_the_segments_halve_and_does_not_depend_on_the_sub_step() {
    // Measured: 2.0537, 2.0663, 2.0708 (and 2.0720 at 160) degrees: differences 0.0125, 0.0045
    // (0.0012), approaching second order in the segment length.
    let rms: Vec<f64> = [20, 40, 80]
        .iter()
        .map(|&n| pitch_rms(&setup(n, 400.0)))
        .collect();
    println!(
        "pitch RMS at N 20/40/80: {:?} deg",
        rms.iter().map(|r| r.to_degrees()).collect::<Vec<_>>()
    );
    let (d1, d2) = ((rms[1] - rms[0]).abs(), (rms[2] - rms[1]).abs());
    assert!(d2 < 0.45 * d1, "differences {d1} then {d2}");
    assert!(
        d2 / rms[2] < 0.003,
        "N 40 → 80 changes the pitch RMS by {}",
        d2 / rms[2]
    );
    assert!(
        (rms[2].to_degrees() - 2.07).abs() < 0.02,
        "{}",
        rms[2].to_degrees()
    );
    // Half the sub-step (twice the RK4 steps): the same answer to 1e-6 relative.
    let mut fine = setup(20, 400.0);
    fine.rate_step = 0.5 * STABLE_RATE_STEP;
    let (a, b) = (rms[0], pitch_rms(&fine));
    println!("sub-step halved: {a:.12e} → {b:.12e} rad");
    assert!((a / b - 1.0).abs() < 1e-6);
}

#[test]
fn a_jerked_cable_that_stays_slack_ends_the_run_with_a_status() {
    // The ship's tow point jumps 1 m up at t = 0 (no ramp): the snap flings the top nodes,
    // the lumped cable (no bending stiffness) folds into slack segments that its weight and
    // drag do not straighten within 30 s, and the run stops with a status, not a NaN.
    let s = setup(40, 200.0);
    let (run, status) = samples(&s, &|_| (1.0, 0.0));
    let CableRunStatus::SlackForGood { since, stopped } = status else {
        panic!("{status:?}");
    };
    assert!(
        since < 1.0 && (stopped - since - 30.0).abs() < 0.011,
        "{since} {stopped}"
    );
    assert!((run.last().unwrap().towfish.t - stopped).abs() < 1e-9);
    assert!(
        run.iter()
            .all(|x| x.towfish.theta.is_finite() && x.towfish_tension.is_finite())
    );
    // Stopped inside a 60 s warm-up: its metrics are from t = 0, all finite.
    let mut warm = setup(40, 200.0);
    warm.warmup = 60.0;
    let r = run_cable(&warm, &|_| (1.0, 0.0), &mut ()).unwrap();
    let m = r.metrics;
    assert_eq!(m.warmup, 0.0);
    assert!((m.analysed - 30.0).abs() < 0.05, "{}", m.analysed);
    for v in [
        m.pitch_rms,
        m.depth_mean,
        m.towfish_tension_min,
        m.ship_tension_max,
        m.slack_time,
    ] {
        assert!(v.is_finite(), "{m:?}");
    }
    // The same tow point ramped up over 30 s stays taut.
    let (run, status) = samples(&s, &|t| {
        let [r, rd, _] = towfish_opt::sea::amplitude_ramp(t, 30.0);
        (r, rd)
    });
    assert_eq!(status, CableRunStatus::Completed);
    assert!(run.iter().skip(1).all(|x| x.slack_segments == 0));
}

#[test]
fn cable_runs_are_bit_identical_for_any_thread_count() {
    let mut p = common::kim2020();
    for s in p.scenarios.iter_mut().filter(|s| s.is_cable()) {
        s.horizon = 90.0;
        s.cable_run_mut().unwrap().warmup = 30.0;
    }
    let scenarios = towfish_opt::analysis::cable_scenarios(&p);
    assert_eq!(scenarios.len(), 4);
    let opts = towfish_opt::analysis::SeaRunOptions {
        stride: 10,
        snapshot_stride: 1000,
    };
    let runs = |threads: usize| {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap();
        pool.install(|| towfish_opt::analysis::run_cable_scenarios(&p, &scenarios, opts))
            .into_iter()
            .map(|r| r.unwrap())
            .collect::<Vec<_>>()
    };
    let (one, two) = (runs(1), runs(2));
    for (a, b) in one.iter().zip(&two) {
        assert_eq!(a, b, "{}", a.scenario);
        assert_eq!(
            a.samples
                .iter()
                .map(|s| s.towfish.theta.to_bits())
                .collect::<Vec<_>>(),
            b.samples
                .iter()
                .map(|s| s.towfish.theta.to_bits())
                .collect::<Vec<_>>()
        );
    }
    // Different sea states give different records.
    assert_ne!(one[0].metrics.pitch_rms, one[1].metrics.pitch_rms);
}

#[test]
fn a_fast_actuator_lag_sets_the_sub_step_when_it_is_faster_than_the_cable() {
    // T_a = 0.1 ms: 1/T_a = 10⁴ s⁻¹ beats the cable's 3·10² s⁻¹ (20 segments), so 40 sub-steps
    // per 0.01 s instead of 3; the run stays finite.
    let mut s = setup(20, 20.0);
    s.sim.actuator.time_constant = Some(1e-4);
    let r = run_cable(&s, &regular(0.5, 8.0), &mut ()).unwrap();
    assert_eq!(r.substeps, 40);
    assert!(r.metrics.pitch_rms.is_finite());
    s.sim.actuator.time_constant = Some(0.05);
    assert_eq!(
        run_cable(&s, &regular(0.5, 8.0), &mut ()).unwrap().substeps,
        3
    );
}
