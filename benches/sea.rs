//! Cable-run cost (MODEL.md section 10): kim2020's towfish at design (c) on 300 m of its 17 mm
//! cable (EA 2·10⁷ N) in sea state 4 (200 components), the ship at 1.5 m/s:
//! - one 600 s irregular-sea run with a 40-segment cable, metrics only (target < 1 s on one
//!   core): `sea run 600 s N 40` (its 60 s warm-up and 30 s wave ramp included);
//! - 60 s of the same sea (waves ramped in over 5 s) at 10, 20, 40 and 80 segments: the cost per simulated second and its
//!   scaling with N (RK4 sub-steps grow like N and each costs ∝ N, so ∝ N²);
//! - the heave track of 600 s (200 components at dt 0.01 s).

use criterion::{BenchmarkId, Criterion, criterion_group, criterion_main};
use std::hint::black_box;
use towfish_opt::analysis::{SeaRunOptions, cable_setup, ramp_of, run_cable_scenario, ship_motion};
use towfish_opt::problem::kim2020;
use towfish_opt::sea::HeaveTrack;
use towfish_opt::seakeeping::run_cable;

fn bench(c: &mut Criterion) {
    let p = kim2020();
    let base = p.scenario("sea_ss4").expect("kim2020 has sea_ss4").clone();
    let with = |segments: usize, horizon: f64| {
        let mut s = base.clone();
        s.horizon = horizon;
        let run = s.cable_run_mut().unwrap();
        run.segments = segments;
        s
    };
    let metrics_only = SeaRunOptions {
        stride: 0,
        snapshot_stride: 0,
    };
    let mut g = c.benchmark_group("sea");
    g.sample_size(10);
    let s600 = with(40, 600.0);
    g.bench_function("sea run 600 s N 40", |b| {
        b.iter(|| run_cable_scenario(&p, black_box(&s600), metrics_only).unwrap())
    });
    for n in [10, 20, 40, 80] {
        let s = with(n, 60.0);
        let setup = cable_setup(&p, &s).unwrap();
        let (motion, _) = ship_motion(&p, &s, setup.sim.speed);
        let track = HeaveTrack::new(&motion, setup.sim.dt, setup.sim.horizon, ramp_of(0.0));
        let setup = towfish_opt::seakeeping::CableRunSetup {
            warmup: 0.0,
            ..setup
        };
        g.bench_with_input(BenchmarkId::new("sea run 60 s", n), &n, |b, _| {
            b.iter(|| run_cable(&setup, &|t| track.at(t), &mut ()).unwrap())
        });
    }
    let setup = cable_setup(&p, &s600).unwrap();
    let (motion, _) = ship_motion(&p, &s600, setup.sim.speed);
    g.bench_function("heave track 600 s 200 components", |b| {
        b.iter(|| HeaveTrack::new(black_box(&motion), 0.01, 600.0, 30.0))
    });
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
