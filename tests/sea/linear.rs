//! The linearised towfish–cable loop (seakeeping::linear): the cable's elimination equals the
//! dense complex solve, the spectral RMS agrees with the time-domain runs in small seas, and
//! the towfish's rows for a controller are the Jacobian's.

use crate::common;

use nalgebra::{Complex, DMatrix, DVector};
use towfish_opt::analysis::{SeaRunOptions, cable_setup, run_cable_scenario, ship_motion};
use towfish_opt::sea::ShipMotion;
use towfish_opt::seakeeping::{LinearTow, components, ix};

fn scenario_setup(name: &str) -> towfish_opt::seakeeping::CableRunSetup {
    let p = common::kim2020();
    let s = p.scenarios.iter().find(|s| s.name == name).unwrap();
    cable_setup(&p, s).unwrap()
}

/// (iω − A) ŷ = b₀ + iω b₁ solved densely: θ̂, ẑ.
fn dense(lin: &LinearTow, omega: f64) -> (Complex<f64>, Complex<f64>) {
    let n = lin.len();
    let a = lin.jacobian();
    let [b0, b1] = lin.heave_input();
    let m = DMatrix::<Complex<f64>>::from_fn(n, n, |i, j| {
        Complex::new(-a[i * n + j], if i == j { omega } else { 0.0 })
    });
    let rhs = DVector::from_fn(n, |i, _| Complex::new(b0[i], omega * b1[i]));
    let x = m.lu().solve(&rhs).unwrap();
    (x[ix::THETA], x[ix::Z])
}

#[test]
fn the_eliminated_cable_gives_the_dense_solution() {
    let setup = scenario_setup("sea_ss4");
    let lin = LinearTow::new(&setup).unwrap();
    let scale = lin.jacobian().iter().fold(0.0_f64, |m, x| m.max(x.abs()));
    println!("outside pattern {:e} of {scale:e}", lin.outside_pattern());
    assert!(lin.outside_pattern() <= 1e-12 * scale);
    let block = lin.towfish_block(&setup.sim.controller);
    let omegas = [0.05, 0.3, 0.785, 1.3, 3.0];
    let resp = lin.eliminate(&omegas).response(&block);
    for (r, &w) in resp.iter().zip(&omegas) {
        let (theta, z) = dense(&lin, w);
        println!(
            "ω {w}: θ̂ {:.6e} vs {:.6e}, ẑ {:.6e} vs {:.6e}",
            r.pitch.norm(),
            theta.norm(),
            r.depth.norm(),
            z.norm()
        );
        assert!(
            (r.pitch - theta).norm() <= 1e-7 * theta.norm(),
            "pitch at {w}"
        );
        assert!((r.depth - z).norm() <= 1e-7 * z.norm(), "depth at {w}");
    }
}

/// kim2020's sea runs (design (c), paper gains, 300 m, 1.5 m/s, the ship's tow-point RAO):
/// the linearised loop's spectral pitch RMS against the nonlinear time-domain run on the
/// seeded realisation (600 s after the warm-up). Measured: pitch 0.416 / 1.038 / 1.879° against
/// 0.429 / 1.095 / 1.913° in ss3 / ss4 / ss5 (3 %, 5 %, 2 %: a 600 s record's sampling error is
/// several %, and ss5 saturates for 1.6 s); δ̇ and depth RMS as close.
#[test]
fn spectral_rms_agrees_with_the_time_domain_runs() {
    let p = common::kim2020();
    for (name, tol) in [("sea_ss3", 0.08), ("sea_ss4", 0.08), ("sea_ss5", 0.1)] {
        let setup = scenario_setup(name);
        let s = p.scenarios.iter().find(|s| s.name == name).unwrap();
        let ShipMotion::Irregular(r) = ship_motion(&p, s, setup.sim.speed).0 else {
            panic!("{name} is a sea state run")
        };
        let lin = LinearTow::new(&setup).unwrap();
        let (w, a) = components(&r);
        let block = lin.towfish_block(&setup.sim.controller);
        let rms = lin.eliminate(&w).rms(&block, &a);
        assert!(lin.max_real_part(&block).unwrap() < 0.0);
        let run = run_cable_scenario(
            &p,
            s,
            SeaRunOptions {
                stride: 0,
                snapshot_stride: 0,
            },
        )
        .unwrap();
        let td = run.metrics.pitch_rms;
        println!(
            "{name}: spectral pitch {:.4}°, time domain {:.4}°; δ {:.3}°, δ̇ {:.3}°/s (time domain {:.3}°/s), depth {:.3} m (time domain {:.3} m)",
            rms.pitch.to_degrees(),
            td.to_degrees(),
            rms.elevator.to_degrees(),
            rms.elevator_rate.to_degrees(),
            run.metrics.elevator_rate_rms.to_degrees(),
            rms.depth,
            run.metrics.depth_rms,
        );
        assert!((rms.pitch / td - 1.0).abs() < tol, "{name} pitch");
        assert!(
            (rms.elevator_rate / run.metrics.elevator_rate_rms - 1.0).abs() < tol,
            "{name} δ̇"
        );
        assert!(
            (rms.depth / run.metrics.depth_rms - 1.0).abs() < tol,
            "{name} depth"
        );
    }
}

/// The towfish's rows for another controller (the steady e_I = δ*/K_i moved with its K_i) are
/// those of the Jacobian linearised with that controller from the start.
#[test]
fn the_towfish_block_is_the_jacobians() {
    let mut setup = scenario_setup("sea_ss4");
    let base = LinearTow::new(&setup).unwrap();
    setup.sim.controller.kp = 11.3;
    setup.sim.controller.kd = 3.05;
    setup.sim.controller.ki = 9.9;
    let lin = LinearTow::new(&setup).unwrap();
    let b = base.towfish_block(&setup.sim.controller);
    let n = lin.len();
    let a = lin.jacobian();
    for i in 0..ix::TOWFISH {
        for j in 0..ix::TOWFISH {
            let want = if setup.sim.actuator.time_constant.is_none() && i == ix::DELTA {
                if j == ix::DELTA { -1.0 } else { 0.0 }
            } else {
                a[i * n + j]
            };
            assert!(
                (b.a_ff[(i, j)] - want).abs() <= 1e-9 * want.abs().max(1.0),
                "A[{i}][{j}]"
            );
        }
        for j in 0..4 {
            let want = a[i * n + ix::TOWFISH + j];
            assert!(
                (b.a_f1[(i, j)] - want).abs() <= 1e-9 * want.abs().max(1.0),
                "A_f1[{i}][{j}]"
            );
        }
    }
}

/// Following seas (heading 0°): at 1.5 m/s a wave component above g/U = 6.54 rad/s overtakes
/// the ship backwards, met at a negative encounter frequency ω − ω²U/g. A short sea (H_s
/// 0.3 m, T_p 3 s: its band reaches 9.4 rad/s) has such components; the spectral RMS folds
/// them to |ω_e| and must still match the time-domain run (design (c), 300 m, RAO 1).
#[test]
fn following_seas_fold_negative_encounter_frequencies() {
    use towfish_opt::sea::{HeaveTrack, Realisation};
    use towfish_opt::seakeeping::{CableRecorder, run_cable};
    let p = common::kim2020();
    let mut sea = p.sea_states[0].clone();
    sea.heading = 0.0;
    sea.rao = None;
    sea.significant_height = 0.3;
    sea.peak_period = 3.0;
    let setup = scenario_setup("sea_ss3");
    let r = Realisation::new(&sea, setup.sim.speed);
    let negative = r.omega_e.iter().filter(|w| **w < 0.0).count();
    println!(
        "{negative} of {} components met at ω_e < 0",
        r.omega_e.len()
    );
    assert!(negative > 10);
    let lin = LinearTow::new(&setup).unwrap();
    let (w, a) = components(&r);
    assert!(w.iter().all(|w| *w >= 0.0));
    let rms = lin
        .eliminate(&w)
        .rms(&lin.towfish_block(&setup.sim.controller), &a);
    let track = HeaveTrack::new(
        &ShipMotion::Irregular(r),
        setup.sim.dt,
        setup.sim.horizon,
        30.0,
    );
    let mut rec = CableRecorder::default();
    let td = run_cable(&setup, &|t| track.at(t), &mut rec)
        .unwrap()
        .metrics;
    println!(
        "following seas: spectral pitch {:.4}°, time domain {:.4}°",
        rms.pitch.to_degrees(),
        td.pitch_rms.to_degrees()
    );
    // Measured: 0.2595° against 0.2605° (70 of 200 components at ω_e < 0).
    assert!((rms.pitch / td.pitch_rms - 1.0).abs() < 0.05);
}
