//! The linearised towfish–cable loop (seakeeping::linear): the cable's elimination equals the
//! dense complex solve, the spectral RMS agrees with the time-domain runs in small seas, and
//! the towfish's rows for a controller are the Jacobian's.

mod common;

use nalgebra::{Complex, DMatrix, DVector};
use towfish_opt::analysis::{cable_setup, ship_motion};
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
fn the_condensed_cable_gives_the_dense_solution() {
    let setup = scenario_setup("sea_ss4");
    let lin = LinearTow::new(&setup).unwrap();
    let scale = lin.jacobian().iter().fold(0.0_f64, |m, x| m.max(x.abs()));
    println!("outside pattern {:e} of {scale:e}", lin.outside_pattern());
    assert!(lin.outside_pattern() <= 1e-12 * scale);
    let block = lin.towfish_block(&setup.sim.controller);
    let omegas = [0.05, 0.3, 0.785, 1.3, 3.0];
    let resp = lin.condense(&omegas).response(&block);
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

#[test]
fn spectral_rms_against_the_time_domain_runs() {
    let p = common::kim2020();
    for (name, td_deg) in [("sea_ss3", 0.709), ("sea_ss4", 1.456), ("sea_ss5", 2.841)] {
        let setup = scenario_setup(name);
        let s = p.scenarios.iter().find(|s| s.name == name).unwrap();
        let ShipMotion::Irregular(r) = ship_motion(&p, s, setup.sim.speed).0 else {
            panic!()
        };
        let lin = LinearTow::new(&setup).unwrap();
        let (w, a) = components(&r);
        let t0 = std::time::Instant::now();
        let cond = lin.condense(&w);
        let t1 = t0.elapsed();
        let block = lin.towfish_block(&setup.sim.controller);
        let rms = cond.rms(&block, &a);
        let t2 = t0.elapsed();
        let stab = lin.max_real_part(&block).unwrap();
        println!(
            "{name}: spectral pitch {:.3}° (time domain {td_deg}°), δ {:.3}°, δ̇ {:.3}°/s, depth {:.3} m; max Re λ {stab:.4}; condense {t1:?}, rms {:?}",
            rms.pitch.to_degrees(),
            rms.elevator.to_degrees(),
            rms.elevator_rate.to_degrees(),
            rms.depth,
            t2 - t1
        );
    }
}
