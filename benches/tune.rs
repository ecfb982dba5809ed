//! The full default tune of kim2020 (24 scenarios: particle swarm then Nelder–Mead), on a
//! 1-thread and a 2-thread pool. Target (issue 4): under 2 s on 2 cores.

use criterion::{Criterion, criterion_group, criterion_main};
use towfish_opt::analysis::place;
use towfish_opt::problem::kim2020;
use towfish_opt::tuning::{Silent, tune};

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

criterion_group!(benches, bench_tune);
criterion_main!(benches);
