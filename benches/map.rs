//! The dynamic design map of kim2020 (issue 16) with the settling-tuned gains (11.3358, 3.0537,
//! 9.9999): the default 61 × 61 grid on 1 and 2 threads (target: ≤ 10 s on 2 cores), and the
//! grid sizes 11, 21, 41 on 2 threads to show how the cost grows with N (the simulated points
//! are the statically feasible ones, about 42 % of the box, 8 runs of 60 s each).

use criterion::{Criterion, criterion_group, criterion_main};
use towfish_opt::design_map::{MapMetric, MapOptions, design_map};
use towfish_opt::problem::kim2020;
use towfish_opt::tuning::Silent;

const TUNED: [f64; 3] = [11.3358, 3.0537, 9.9999];

fn bench_map(c: &mut Criterion) {
    let p = kim2020();
    let mut g = c.benchmark_group("map_kim2020");
    g.sample_size(10);
    for (grid, threads) in [(61, 1), (61, 2), (11, 2), (21, 2), (41, 2)] {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .expect("pool");
        let opts = MapOptions {
            grid,
            metric: MapMetric::Settling,
        };
        g.bench_function(format!("grid_{grid}_threads_{threads}"), |b| {
            b.iter(|| {
                pool.install(|| design_map(&p, &opts, TUNED, "given", &Silent))
                    .expect("map")
            })
        });
    }
    g.finish();
}

criterion_group!(benches, bench_map);
criterion_main!(benches);
