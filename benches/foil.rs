//! Foil table cost (MODEL.md section 8), NACA 0018 at a kim2020 speed (chord 0.125 m,
//! ν 1.19e-6 m²/s, u 1.5 m/s, Re 157 563, between the 160 000 and 80 000 blocks):
//! - `Section::lift(α) + Section::drag(α)` over 1 000 α in [−30°, 30°] (δ_max), in sweep order
//!   and shuffled; criterion's time divided by 1 000 is the cost of one (lift + drag)
//!   evaluation (the throughput line gives evaluations per second), beside the linear model's;
//! - `FoilTable::section(re)`, built once per run (held and heave modes; free mode looks the
//!   table up per evaluation with `FoilTable::coefficients` instead), between two blocks and at
//!   a block.

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use std::hint::black_box;
use towfish_opt::foil::{FoilTable, reynolds_number};

const N: usize = 1000;

fn bench(c: &mut Criterion) {
    let table = FoilTable::naca0018();
    let re = reynolds_number(1.5, 0.125, 1.19e-6);
    let s = table.section(re);
    let max = 30f64.to_radians();
    let sweep: Vec<f64> = (0..N)
        .map(|i| -max + 2.0 * max * i as f64 / (N - 1) as f64)
        .collect();
    // A fixed shuffle (a multiplicative stride coprime with N) of the same angles.
    let shuffled: Vec<f64> = (0..N).map(|i| sweep[(i * 389) % N]).collect();

    let mut g = c.benchmark_group("foil lift+drag per 1000 evaluations");
    g.throughput(Throughput::Elements(N as u64));
    for (label, alphas) in [("sweep", &sweep), ("shuffled", &shuffled)] {
        g.bench_function(format!("NACA 0018 Re 157563 {label}"), |b| {
            b.iter(|| {
                let mut acc = 0.0;
                for &a in black_box(alphas.as_slice()) {
                    acc += s.lift(a) + s.drag(a);
                }
                acc
            })
        });
    }
    // The paper's linear foil (C_Lδ 0.11/deg, C_Dδ 0.065/deg) for scale.
    let (cl_d, cd_d) = (0.11f64.to_degrees(), 0.065f64.to_degrees());
    g.bench_function("linear sweep", |b| {
        b.iter(|| {
            let mut acc = 0.0;
            for &a in black_box(sweep.as_slice()) {
                acc += black_box(cl_d) * a + black_box(cd_d) * a.abs();
            }
            acc
        })
    });
    g.finish();

    let mut g = c.benchmark_group("foil section construction");
    for (label, re) in [
        ("Re 157563 (between blocks)", re),
        ("Re 160000 (a block)", 1.6e5),
    ] {
        g.bench_function(label, |b| b.iter(|| table.section(black_box(re))));
    }
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
