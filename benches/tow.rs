//! Tow cable cost (MODEL.md section 9), the built-in kim2020 cable (d 0.017 m, 1.1 kg/m, C_n 1.5,
//! C_t 0.01, inextensible) behind the paper's towfish:
//! - one tow-chart point: the cable's top at 300 m and 1.5 m/s, integrated from the towfish
//!   (target < 20 µs);
//! - the cable length for a 250 m depth at 1.5 m/s (one integration with the depth as event);
//! - a 50 × 6 tow chart: six speeds 1.0–2.5 m/s, 50 lengths 12–600 m each, one integration per
//!   speed stepping onto every length (target < 5 ms).

use criterion::{Criterion, criterion_group, criterion_main};
use std::hint::black_box;
use towfish_opt::analysis::{TowSpeed, tow_chart};
use towfish_opt::cable::{TowedCable, length_for_depth};
use towfish_opt::problem::kim2020;

fn bench(c: &mut Criterion) {
    let p = kim2020();
    let cable = p.cable.clone().expect("kim2020 has a [cable]");
    let towed = |u: f64| {
        TowedCable::new(
            &cable,
            u,
            p.water.density,
            115.0 * (u / 1.5).powi(2),
            2450.0,
        )
    };
    c.bench_function("tow point 1.5 m/s 300 m", |b| {
        b.iter(|| towed(black_box(1.5)).at_length(black_box(300.0)).unwrap())
    });
    c.bench_function("length for 250 m depth at 1.5 m/s", |b| {
        b.iter(|| length_for_depth(&cable, &towed(1.5), black_box(250.0)).unwrap())
    });
    let speeds: Vec<TowSpeed> = (0..6)
        .map(|i| {
            let u = 1.0 + 0.3 * i as f64;
            TowSpeed {
                conditions: Vec::new(),
                speed: u,
                f_cx: 115.0 * (u / 1.5).powi(2),
                f_cz: 2450.0,
            }
        })
        .collect();
    let lengths: Vec<f64> = (1..=50).map(|i| 12.0 * i as f64).collect();
    c.bench_function("tow chart 50 lengths x 6 speeds", |b| {
        b.iter(|| tow_chart(&p, &cable, black_box(&speeds), black_box(&lengths)).unwrap())
    });
}

criterion_group!(benches, bench);
criterion_main!(benches);
