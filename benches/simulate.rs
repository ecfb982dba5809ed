//! One 60 s closed-loop run at dt 0.01 s (6000 RK4 steps): Table 3 case (c) (r_cx 0.05 m,
//! x_g 0.03 m), 50 N·m from t = 0, held mode — stored every step, and metrics only.

use criterion::{Criterion, criterion_group, criterion_main};
use std::hint::black_box;
use towfish_opt::dynamics::{MetricsSpec, SimSetup, simulate, simulate_metrics};
use towfish_opt::problem::kim2020;

fn case_c_dist50() -> SimSetup {
    let p = kim2020();
    SimSetup::nominal(&p, p.design_at(0.05, 0.03)).with_disturbance(50.0, 0.0)
}

fn bench(c: &mut Criterion) {
    let s = case_c_dist50();
    let spec = MetricsSpec::default();
    c.bench_function("simulate_metrics case c 60 s dt 0.01", |b| {
        b.iter(|| simulate_metrics(black_box(&s), &spec).unwrap())
    });
    c.bench_function("simulate (stored every step) case c 60 s dt 0.01", |b| {
        b.iter(|| simulate(black_box(&s)).unwrap())
    });
}

criterion_group!(benches, bench);
criterion_main!(benches);
