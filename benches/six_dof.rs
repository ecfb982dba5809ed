//! Six-degree-of-freedom runs (MODEL.md §11) beside the pitch plane's: one 60 s run of Table 3
//! case (c) (r_cx 0.05 m, x_g 0.03 m, y_e 0.35 m), 50 N·m pitching step from t = 0, metrics
//! only, on the default adaptive integrator — in 6-DOF (target < 3 ms), and the same run in
//! the pitch plane's free mode; then the 6-DOF run from trim under a 20 N·m rolling step with
//! and without roll control, and its linearisation.

use criterion::{Criterion, criterion_group, criterion_main};
use std::hint::black_box;
use towfish_opt::dynamics::{
    InitialState, MetricsSpec, SimSetup, TranslationMode, simulate_metrics,
};
use towfish_opt::model::{Lateral, RollController};
use towfish_opt::problem::kim2020;
use towfish_opt::six_dof::{SixDofSetup, analyse_stability6, simulate6_metrics};

fn setups() -> (SimSetup, Lateral) {
    let p = kim2020();
    let lateral = Lateral::symmetric(&p.vehicle, &p.elevators, &p.water, p.tow.speed, 0.35);
    let base = SimSetup::nominal(&p, p.design_at(0.05, 0.03)).with_disturbance(50.0, 0.0);
    (base, lateral)
}

fn bench(c: &mut Criterion) {
    let spec = MetricsSpec::default();
    let (base, lateral) = setups();
    let six = SixDofSetup::new(base.clone(), lateral.clone());
    c.bench_function("6dof case c 60 s 50 Nm", |b| {
        b.iter(|| simulate6_metrics(black_box(&six), &spec).unwrap())
    });
    let free = base.clone().with_mode(TranslationMode::Free);
    c.bench_function("3dof free case c 60 s 50 Nm", |b| {
        b.iter(|| simulate_metrics(black_box(&free), &spec).unwrap())
    });
    let trimmed = SixDofSetup::new(base.with_initial(InitialState::Trim), lateral)
        .with_roll_moment(20.0, 0.0);
    let controlled = trimmed.clone().with_roll_gains(RollController {
        kp: 2.0,
        kd: 0.5,
        ki: 1.0,
    });
    for (label, s) in [("paper", &trimmed), ("roll control", &controlled)] {
        c.bench_function(&format!("6dof case c 60 s 20 Nm roll {label}"), |b| {
            b.iter(|| simulate6_metrics(black_box(s), &spec).unwrap())
        });
    }
    c.bench_function("6dof linearisation case c", |b| {
        b.iter(|| analyse_stability6(black_box(&trimmed)).unwrap())
    });
}

criterion_group!(benches, bench);
criterion_main!(benches);
