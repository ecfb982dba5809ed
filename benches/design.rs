//! `towfish-opt design` on kim2020 (issue 25), step by step on 2 threads: the placement
//! (`place`), the gains step's tune with its sea comparison (the settling and sea searches and
//! the time-domain check of three gain sets on one realisation per sea scenario), the roll tune
//! on the design, the verification (32 cable runs of 400 s, the step and roll scenarios, the
//! tow), and the whole pipeline. Target: the whole ≤ 60 s on 2 cores once the actuator-aware
//! sea issue makes the sea step cheap. Ten samples each: the whole bench takes ~15 minutes.

use criterion::{Criterion, criterion_group, criterion_main};
use towfish_opt::analysis::place;
use towfish_opt::design::{Candidate, DesignOptions, design, on_design, verify};
use towfish_opt::problem::{KIM2020_TOML, kim2020};
use towfish_opt::tuning::{Silent, controller_with, tune_roll_with, tune_with};

fn bench_design(c: &mut Criterion) {
    let p = kim2020();
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(2)
        .build()
        .expect("pool");
    let d = pool
        .install(|| design(&p, KIM2020_TOML, &DesignOptions::default(), &Silent))
        .expect("design");
    let conf = &d.record.configuration;
    let design_point = p.design_at(conf.point_x_m, conf.cg_x_m);
    let pitch = controller_with(&p.controller, &conf.gains.array());
    let spec = p.tuning.as_ref().expect("[tuning]");
    let mut g = c.benchmark_group("design_kim2020");
    g.sample_size(10);
    g.bench_function("placement", |b| b.iter(|| place(&p, None).expect("place")));
    g.bench_function("gains_tune_with_sea_comparison", |b| {
        b.iter(|| {
            pool.install(|| tune_with(&p, Some(design_point), None, spec.objective, true, &Silent))
                .expect("tune")
        })
    });
    let p_roll = on_design(&p, design_point);
    g.bench_function("roll_tune", |b| {
        b.iter(|| {
            pool.install(|| tune_roll_with(&p_roll, None, &pitch, spec.seed, &Silent))
                .expect("roll tune")
        })
    });
    let q = &d.problem;
    g.bench_function("verification", |b| {
        b.iter(|| {
            pool.install(|| {
                verify(&Candidate {
                    problem: q,
                    design: design_point,
                    pitch: pitch.clone(),
                    roll: None,
                })
            })
            .expect("verify")
        })
    });
    g.bench_function("whole", |b| {
        b.iter(|| {
            pool.install(|| design(&p, KIM2020_TOML, &DesignOptions::default(), &Silent))
                .expect("design")
        })
    });
    g.finish();
}

criterion_group!(benches, bench_design);
criterion_main!(benches);
