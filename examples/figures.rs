//! Render the kim2020 region map and a made-up damped pitch response to SVG files:
//! `cargo run --release --example figures -- OUT_DIR` (default /tmp).

use towfish_opt::analysis::place;
use towfish_opt::figures::{Series, pitch_and_elevator, region_map};
use towfish_opt::problem::kim2020;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let dir = std::env::args().nth(1).unwrap_or_else(|| "/tmp".into());
    let p = kim2020();
    let report = place(&p, None)?;
    std::fs::write(format!("{dir}/region_map.svg"), region_map(&p, &report)?)?;

    // A damped oscillation sampled at 0.01 s for 60 s, and a second, slower one.
    let n = 6001;
    let wave = |zeta: f64, amp: f64| -> Vec<(f64, f64)> {
        (0..n)
            .map(|i| {
                let t = i as f64 * 0.01;
                (t, amp * (-zeta * t).exp() * (1.2 * t).cos())
            })
            .collect()
    };
    let theta = [
        Series::solid("tuned", wave(0.3, 7.6)),
        Series::dashed("paper gains", wave(0.05, 7.6)),
    ];
    let delta = [
        Series::solid("tuned", wave(0.3, -23.5)),
        Series::dashed("paper gains", wave(0.05, -23.5)),
    ];
    let svg = pitch_and_elevator("Damped pitch response (made-up data)", &theta, &delta)?;
    std::fs::write(format!("{dir}/pitch_elevator.svg"), svg)?;
    Ok(())
}
