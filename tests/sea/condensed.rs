//! The condensed cable (MODEL.md §10.1) against the full lumped-mass line.

use crate::common;

use towfish_opt::analysis::{cable_setup, ramp_of, ship_motion};
use towfish_opt::model::Controller;
use towfish_opt::sea::{HeaveTrack, ShipMotion};
use towfish_opt::seakeeping::{
    CONDENSED_TOLERANCE, CondensedCable, band_of, run_cable, run_condensed,
};

#[test]
fn explore() {
    let p = common::kim2020();
    for name in ["sea_ss4", "sea_ss5"] {
        let s = p.scenarios.iter().find(|s| s.name == name).unwrap();
        let mut setup = cable_setup(&p, s).unwrap();
        setup.sim.horizon = 660.0;
        let (motion, _) = ship_motion(&p, s, setup.sim.speed);
        let ShipMotion::Irregular(r) = &motion else { panic!() };
        let band = band_of(&r.omega_e, &r.amplitude).unwrap();
        let t0 = std::time::Instant::now();
        let cc = CondensedCable::new(&setup, band).unwrap();
        let t_build = t0.elapsed();
        println!("{name}: band {band:.3} r {} of {} err {:.2e} fastest {:.2} build {:?}", cc.order, cc.full_order, cc.frequency_error, cc.fastest_kept, t_build);
        let track = HeaveTrack::new(&motion, setup.sim.dt, setup.sim.horizon, ramp_of(setup.warmup));
        for (gname, g) in [("paper", None), ("settling", Some((11.34, 3.05, 10.0))), ("sea", Some((35.46, 20.32, 6.04)))] {
            for act in [None, Some((0.05, 20.0))] {
                let mut su = setup.clone();
                if let Some((kp, kd, ki)) = g {
                    su.sim.controller = Controller { kp, kd, ki, ..su.sim.controller.clone() };
                }
                if let Some((ta, rl)) = act {
                    su.sim.actuator.time_constant = Some(ta);
                    su.sim.actuator.rate_limit = Some(f64::to_radians(rl));
                }
                let t0 = std::time::Instant::now();
                let full = if std::env::var_os("NOFULL").is_some() { run_condensed(&su, &cc, &|t| track.with_acceleration(t), CONDENSED_TOLERANCE, &mut ()).unwrap() } else { run_cable(&su, &|t| track.at(t), &mut ()).unwrap() };
                let tf = t0.elapsed();
                let t0 = std::time::Instant::now();
                let tol = towfish_opt::dynamics::Tolerance { rtol: std::env::var("RTOL").map(|v| v.parse().unwrap()).unwrap_or(1e-7), atol: 1e-9 };
                let c = run_condensed(&su, &cc, &|t| track.with_acceleration(t), tol, &mut ()).unwrap();
                let tc = t0.elapsed();
                let (a, b) = (full.metrics, c.metrics);
                println!("  {gname} {act:?}: pitch {:.4} / {:.4}  max {:.3}/{:.3} rate {:.3}/{:.3} sat {:.2}/{:.2} T {:.0}-{:.0} / {:.0}-{:.0} time {:?} / {:?}",
                    a.pitch_rms.to_degrees(), b.pitch_rms.to_degrees(), a.pitch_max_deviation.to_degrees(), b.pitch_max_deviation.to_degrees(),
                    a.elevator_rate_rms.to_degrees(), b.elevator_rate_rms.to_degrees(), a.saturated_time, b.saturated_time,
                    a.towfish_tension_min, a.towfish_tension_max, b.towfish_tension_min, b.towfish_tension_max, tf, tc);
            }
        }
    }
}

#[test]
fn explore_build() {
    let p = common::kim2020();
    let s = p.scenarios.iter().find(|s| s.name == "sea_ss4").unwrap();
    let setup = cable_setup(&p, s).unwrap();
    let (motion, _) = ship_motion(&p, s, setup.sim.speed);
    let ShipMotion::Irregular(r) = &motion else { panic!() };
    let band = band_of(&r.omega_e, &r.amplitude).unwrap();
    let cc = CondensedCable::new(&setup, band).unwrap();
    println!("r {} err {:.3e} fastest {:.2}", cc.order, cc.frequency_error, cc.fastest_kept);
    println!("D = {:?}", cc.feedthrough);
}
