//! One max-margin placement of kim2020 (both stages: LP then QP), set-up included:
//! balances built from the problem, programs assembled, clarabel solves.
//! Target (issue 2): under 100 µs per solve in release.

use criterion::{Criterion, criterion_group, criterion_main};
use std::hint::black_box;
use towfish_opt::placement::{DesignSpace, max_margin};
use towfish_opt::problem::kim2020;
use towfish_opt::statics::Balance;

fn bench_place(c: &mut Criterion) {
    let p = kim2020();
    c.bench_function("max_margin_kim2020", |b| {
        b.iter(|| {
            let p = black_box(&p);
            let balances = Balance::of_envelope(p);
            let space = DesignSpace::from_spec(&p.placement, p.design());
            max_margin(
                &balances,
                &space,
                &p.placement.preferred,
                p.placement.margin_tolerance,
                p.placement.required_margin,
            )
            .expect("solved")
        })
    });
}

criterion_group!(benches, bench_place);
criterion_main!(benches);
