//! The full default tune of kim2020 (24 scenarios: particle swarm then Nelder–Mead), on a
//! 1-thread and a 2-thread pool. Target (issue 4): under 2 s on 2 cores.
//!
//! The sea objective (issue 11): kim2020's sea set (designs max-margin, c, h × 1.2 and 2 m/s ×
//! ss3, ss4 × ideal and realistic actuators on 300 m of 40-segment cable: 24 sea scenarios),
//! the settling search, the sea search and the time-domain check of three gain sets (72 runs
//! of 400 s), on 2 threads. Target: under 60 s on 2 cores.

use criterion::{Criterion, criterion_group, criterion_main};
use towfish_opt::analysis::place;
use towfish_opt::model::Objective;
use towfish_opt::problem::kim2020;
use towfish_opt::tuning::{Silent, tune, tune_with};

fn bench_tune(c: &mut Criterion) {
    let p = kim2020();
    let mm = place(&p, None).expect("place").max_margin.design;
    let mut g = c.benchmark_group("tune_kim2020");
    g.sample_size(10);
    for threads in [1, 2] {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .expect("pool");
        g.bench_function(format!("threads_{threads}"), |b| {
            b.iter(|| {
                pool.install(|| tune(&p, Some(mm), None, &Silent))
                    .expect("tune")
            })
        });
    }
    g.finish();
}

fn bench_sea_tune(c: &mut Criterion) {
    let p = kim2020();
    let mm = place(&p, None).expect("place").max_margin.design;
    let mut g = c.benchmark_group("tune_kim2020_sea");
    g.sample_size(10);
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(2)
        .build()
        .expect("pool");
    g.bench_function("threads_2", |b| {
        b.iter(|| {
            pool.install(|| tune_with(&p, Some(mm), None, Objective::Sea, false, &Silent))
                .expect("sea tune")
        })
    });
    g.finish();
}

criterion_group!(benches, bench_tune, bench_sea_tune);
criterion_main!(benches);
