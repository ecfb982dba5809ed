//! Closed-loop runs, default adaptive integrator against fixed-step RK4 at dt 0.01 s:
//! - one 60 s run of Table 3 case (c) (r_cx 0.05 m, x_g 0.03 m), 50 N·m from t = 0, held mode —
//!   metrics only, and stored every grid step;
//! - every `[[scenario]]` of kim2020 (14 runs, 60 s to 1500 s, held/heave/free, ideal and
//!   rate-limited actuators), metrics only, one after another;
//! - the elevator wrench per evaluation, linear foil and NACA 0018 table (held: one section;
//!   free: looked up at the current Reynolds number), and the 60 s case (c) run with the table;
//! - the 8 tuning scenarios of the max-margin design (tuned gains), 60 s each, through
//!   `simulate_metrics_batch` and through `simulate_metrics` one by one.

use criterion::{Criterion, criterion_group, criterion_main};
use std::hint::black_box;
use towfish_opt::analysis::setup_of;
use towfish_opt::dynamics::{
    ClosedLoop, Integrator, MetricsSpec, SimSetup, TranslationMode, simulate, simulate_metrics,
    simulate_metrics_batch,
};
use towfish_opt::problem::{kim2020, parse};

#[path = "../tests/common/batch_setups.rs"]
mod batch_setups;

const NACA: &str = include_str!("../problems/kim2020-naca0018.toml");

fn case_c_dist50() -> SimSetup {
    let p = kim2020();
    SimSetup::nominal(&p, p.design_at(0.05, 0.03)).with_disturbance(50.0, 0.0)
}

fn bench(c: &mut Criterion) {
    let spec = MetricsSpec::default();
    let p = kim2020();
    for (label, integrator) in [
        ("adaptive", Integrator::default()),
        ("rk4 dt 0.01", Integrator::Rk4),
    ] {
        let s = case_c_dist50().with_integrator(integrator);
        c.bench_function(&format!("simulate_metrics case c 60 s {label}"), |b| {
            b.iter(|| simulate_metrics(black_box(&s), &spec).unwrap())
        });
        c.bench_function(&format!("simulate stored case c 60 s {label}"), |b| {
            b.iter(|| simulate(black_box(&s)).unwrap())
        });
        let all: Vec<SimSetup> = p
            .scenarios
            .iter()
            .map(|sc| setup_of(&p, sc).with_integrator(integrator))
            .collect();
        c.bench_function(&format!("kim2020 scenarios (14) {label}"), |b| {
            b.iter(|| {
                for s in &all {
                    black_box(simulate_metrics(black_box(s), &spec).unwrap());
                }
            })
        });
    }
}

/// 1000 elevator angles over ±30°: the wrench's per-evaluation cost is the time / 1000.
fn wrench(c: &mut Criterion) {
    let angles: Vec<f64> = (0..1000)
        .map(|i| (i as f64 / 999.0 * 60.0 - 30.0).to_radians())
        .collect();
    let naca = parse(NACA, "kim2020-naca0018.toml").unwrap();
    let lin = kim2020();
    for (label, p, mode) in [
        ("linear", &lin, TranslationMode::Held),
        ("naca0018 held", &naca, TranslationMode::Held),
        ("naca0018 free", &naca, TranslationMode::Free),
    ] {
        let s = SimSetup::nominal(p, p.design_at(0.05, 0.03)).with_mode(mode);
        let sys = ClosedLoop::new(&s).unwrap();
        c.bench_function(&format!("elevator wrench x1000 {label}"), |b| {
            b.iter(|| {
                let mut acc = 0.0;
                for &d in &angles {
                    acc += sys.elevator_wrench(black_box(1.5), d, d.abs()).z;
                }
                acc
            })
        });
    }
    let s = SimSetup::nominal(&naca, naca.design_at(0.05, 0.03)).with_disturbance(50.0, 0.0);
    let spec = MetricsSpec::default();
    c.bench_function("simulate_metrics case c 60 s adaptive naca0018", |b| {
        b.iter(|| simulate_metrics(black_box(&s), &spec).unwrap())
    });
}

/// The 8 tuning scenarios of one design, batched and one by one.
fn batch(c: &mut Criterion) {
    let p = kim2020();
    let design = batch_setups::max_margin_design(&p);
    let setups = batch_setups::tuning_setups(&p, design, batch_setups::TUNED);
    assert_eq!(setups.len(), 8);
    let spec = MetricsSpec::default();
    c.bench_function("batch 8 scenarios 60 s", |b| {
        b.iter(|| simulate_metrics_batch(black_box(&setups), &spec))
    });
    c.bench_function("batch 8 scenarios 60 s one by one", |b| {
        b.iter(|| {
            black_box(&setups)
                .iter()
                .map(|s| simulate_metrics(s, &spec))
                .collect::<Vec<_>>()
        })
    });
}

criterion_group!(benches, bench, wrench, batch);
criterion_main!(benches);
