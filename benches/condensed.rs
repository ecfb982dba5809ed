//! The condensed cable (MODEL.md §10.1) against the lumped line: kim2020's towfish at design (c)
//! on 300 m of its 17 mm cable in sea state 4 (200 components), the ship at 1.5 m/s, one 600 s
//! run (60 s warm-up), metrics only, the same heave track for both:
//! - `condensed run 600 s` and `lumped run 600 s`, paper gains and the realistic actuator
//!   (T_a 0.05 s, 20 °/s) — issue 26's target: ≤ 10 ms on one core, ≥ 70× the lumped run;
//! - `condensed cable build`: the linearisation, eigen-decomposition and order choice.

use criterion::{Criterion, criterion_group, criterion_main};
use std::hint::black_box;
use towfish_opt::analysis::{cable_setup, condensed_band, ramp_of, ship_motion};
use towfish_opt::problem::kim2020;
use towfish_opt::sea::HeaveTrack;
use towfish_opt::seakeeping::{CONDENSED_TOLERANCE, CondensedCable, run_cable, run_condensed};

fn bench(c: &mut Criterion) {
    let p = kim2020();
    let mut s = p.scenario("sea_ss4").expect("kim2020 has sea_ss4").clone();
    s.horizon = 600.0;
    let mut setup = cable_setup(&p, &s).unwrap();
    setup.sim.actuator.time_constant = Some(0.05);
    setup.sim.actuator.rate_limit = Some(20f64.to_radians());
    let (motion, _) = ship_motion(&p, &s, setup.sim.speed);
    let band = condensed_band(&motion);
    let track = HeaveTrack::new(&motion, setup.sim.dt, 600.0, ramp_of(setup.warmup));
    let cable = CondensedCable::new(&setup, band).unwrap();
    let mut g = c.benchmark_group("condensed");
    g.sample_size(10);
    g.bench_function("condensed run 600 s", |b| {
        b.iter(|| {
            run_condensed(
                black_box(&setup),
                &cable,
                &|t| track.with_acceleration(t),
                CONDENSED_TOLERANCE,
                &mut (),
            )
            .unwrap()
        })
    });
    g.bench_function("lumped run 600 s", |b| {
        b.iter(|| run_cable(black_box(&setup), &|t| track.at(t), &mut ()).unwrap())
    });
    g.bench_function("condensed cable build", |b| {
        b.iter(|| CondensedCable::new(black_box(&setup), band).unwrap())
    });
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
