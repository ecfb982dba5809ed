//! Our side of the MoorDyn cross-check `tests/moordyn/point_body_heave.py` (MODEL.md §10): a
//! lumped-mass cable towed at U behind a heaving ship's tow point, ending in a point body (mass,
//! volume, drag area; no towfish).
//!
//! ```text
//! cargo build --release --example point_body_tow
//! target/release/examples/point_body_tow [--json] [--segments 40] [--amplitudes 1.0,0.05] ...
//! ```
//!
//! The flags and the protocol are the script's (its docstring is the reference): calm water
//! from the quasi-static shape until the Aitken limits of depth, layback and the two end
//! tensions (samples 20 s apart) agree to 1 mm and 0.05 N three times running; then, for each
//! amplitude A, ζ(τ) = A r(τ) sin ωτ with a half-cosine ramp r over `--ramp-periods`, run
//! `--settle-periods` periods and fit y = a + b cos ωτ + c sin ωτ over the last `--fit-periods`
//! periods (phase = atan2(b, c): y₁ = amp·sin(ωτ + phase)). Quantities: ship_tension_n (segment
//! N − 1), body_tension_n (segment 0), body_z_m (height relative to the ship point's mean),
//! body_x_m (x relative to the ship point). `--json` prints one run object (the script's RUN
//! JSON); without it, a table. Our model has g = 9.8 and no axial added mass: `--g` other than
//! 9.8 and `--caax` other than 0 are refused (exit 2).

use std::time::Instant;

use clap::Parser;
use serde_json::{Value, json};
use towfish_opt::cable::{
    AxialDamping, Cable, GRAVITY_MPS2, LumpedLine, PointBody, PointBodySample, PointBodyTow,
    weight_in_water_from_mass,
};

#[derive(Parser, Debug)]
#[command(about = "Point body on a lumped-mass cable behind a heaving ship (MoorDyn cross-check)")]
struct Args {
    /// Print one JSON object (tests/moordyn/point_body_heave.py's RUN JSON).
    #[arg(long)]
    json: bool,
    /// Cable segments N.
    #[arg(long, default_value_t = 40)]
    segments: usize,
    /// Heave amplitudes, m, comma separated.
    #[arg(long, value_delimiter = ',', default_value = "1.0,0.05")]
    amplitudes: Vec<f64>,
    /// Cable length L, m.
    #[arg(long, default_value_t = 100.0)]
    length: f64,
    /// Cable diameter d, m.
    #[arg(long, default_value_t = 0.017)]
    diameter: f64,
    /// Cable mass, kg/m.
    #[arg(long, default_value_t = 1.1)]
    mass_per_length: f64,
    /// Axial stiffness EA, N.
    #[arg(long, default_value_t = 2e7)]
    ea: f64,
    /// Axial damping B, N·s (tension EA ε + B ε̇).
    #[arg(long, default_value_t = 2e4)]
    ba: f64,
    /// Normal drag coefficient (on d).
    #[arg(long, default_value_t = 1.5)]
    cd: f64,
    /// Tangential drag coefficient (on π d).
    #[arg(long, default_value_t = 0.01)]
    cdax: f64,
    /// Normal added-mass coefficient.
    #[arg(long, default_value_t = 1.0)]
    ca: f64,
    /// Axial added-mass coefficient: our model has none, only 0 is accepted.
    #[arg(long, default_value_t = 0.0)]
    caax: f64,
    /// Point body mass, kg.
    #[arg(long, default_value_t = 200.0)]
    body_mass: f64,
    /// Point body volume, m³.
    #[arg(long, default_value_t = 0.05)]
    body_volume: f64,
    /// Point body drag area C_D·A, m².
    #[arg(long, default_value_t = 0.5)]
    body_cda: f64,
    /// Tow speed U, m/s.
    #[arg(long, default_value_t = 1.5)]
    speed: f64,
    /// Heave period T, s.
    #[arg(long, default_value_t = 8.0)]
    period: f64,
    /// Gravity, m/s² (ours is 9.8; anything else is refused).
    #[arg(long, default_value_t = 9.8)]
    g: f64,
    /// Water density, kg/m³.
    #[arg(long, default_value_t = 1024.0)]
    rho: f64,
    /// Sample interval, s.
    #[arg(long, default_value_t = 0.005)]
    dt_out: f64,
    /// Half-cosine ramp of the heave amplitude, periods.
    #[arg(long, default_value_t = 2.0)]
    ramp_periods: f64,
    /// Periods run before the fit window.
    #[arg(long, default_value_t = 40.0)]
    settle_periods: f64,
    /// Whole periods in the fit window.
    #[arg(long, default_value_t = 5.0)]
    fit_periods: f64,
}

const SAMPLE_DT: f64 = 20.0;
const CALM_MIN: f64 = 120.0;
const CALM_HORIZONS: [f64; 2] = [400.0, 1500.0];
const TOL_LIMIT_M: f64 = 1e-3;
const TOL_LIMIT_N: f64 = 0.05;
const HEAVE_NAMES: [&str; 4] = ["ship_tension_n", "body_tension_n", "body_z_m", "body_x_m"];

/// The geometric limit of three samples; the last one when it no longer moves (|Δ| < `tiny`).
fn aitken(x0: f64, x1: f64, x2: f64, tiny: f64) -> Option<f64> {
    let (d1, d2) = (x1 - x0, x2 - x1);
    let den = d2 - d1;
    if d2.abs() < tiny && d1.abs() < tiny || den == 0.0 {
        return Some(x2);
    }
    let r = if d1 != 0.0 { d2 / d1 } else { 0.0 };
    if !(-0.98 < r && r < 0.98) {
        return None;
    }
    Some(x2 - d2 * d2 / den)
}

/// Steady values from a calm run by the script's Aitken rule: (the limits, None if they never
/// converged; the time of the last sample used).
fn calm_limits(samples: &[PointBodySample], dt: f64) -> (Option<[f64; 4]>, f64) {
    let every = (SAMPLE_DT / dt).round() as usize;
    let rows: Vec<(f64, [f64; 4])> = samples
        .iter()
        .skip(every)
        .step_by(every)
        .map(|s| (s.t, [s.depth, s.layback, s.top_tension, s.bottom_tension]))
        .collect();
    let mut limits: Vec<Option<[f64; 4]>> = Vec::new();
    for k in 2..rows.len() {
        let t = rows[k].0;
        if t < CALM_MIN - 1e-9 {
            continue;
        }
        let mut lim = [0.0; 4];
        let mut all = true;
        for (i, l) in lim.iter_mut().enumerate() {
            let tiny = 0.1 * if i < 2 { TOL_LIMIT_M } else { TOL_LIMIT_N };
            match aitken(rows[k - 2].1[i], rows[k - 1].1[i], rows[k].1[i], tiny) {
                Some(v) => *l = v,
                None => all = false,
            }
        }
        limits.push(all.then_some(lim));
        if limits.len() >= 3 {
            let recent = &limits[limits.len() - 3..];
            if recent.iter().all(|l| l.is_some()) {
                let spread = |i: usize| {
                    let v: Vec<f64> = recent.iter().map(|l| l.unwrap()[i]).collect();
                    v.iter().cloned().fold(f64::MIN, f64::max)
                        - v.iter().cloned().fold(f64::MAX, f64::min)
                };
                if spread(0).max(spread(1)) < TOL_LIMIT_M && spread(2).max(spread(3)) < TOL_LIMIT_N
                {
                    return (Some(lim), t);
                }
            }
        }
    }
    (None, rows.last().map_or(0.0, |r| r.0))
}

/// Least squares y = a + b cos ωτ + c sin ωτ: (mean, amplitude, phase in degrees).
fn harmonic_fit(taus: &[f64], ys: &[f64], omega: f64) -> (f64, f64, f64) {
    let mut s = [[0.0f64; 4]; 3];
    for (&tau, &y) in taus.iter().zip(ys) {
        let phi = [1.0, (omega * tau).cos(), (omega * tau).sin()];
        for i in 0..3 {
            s[i][3] += phi[i] * y;
            for j in 0..3 {
                s[i][j] += phi[i] * phi[j];
            }
        }
    }
    for i in 0..3 {
        let p = (i..3)
            .max_by(|&a, &b| s[a][i].abs().total_cmp(&s[b][i].abs()))
            .unwrap();
        s.swap(i, p);
        let pivot = s[i];
        for row in s.iter_mut().skip(i + 1) {
            let f = row[i] / pivot[i];
            for (x, p) in row.iter_mut().zip(pivot).skip(i) {
                *x -= f * p;
            }
        }
    }
    let mut x = [0.0; 3];
    for i in (0..3).rev() {
        let mut acc = s[i][3];
        for j in i + 1..3 {
            acc -= s[i][j] * x[j];
        }
        x[i] = acc / s[i][i];
    }
    (x[0], x[1].hypot(x[2]), x[1].atan2(x[2]).to_degrees())
}

fn phase_diff(p: f64, q: f64) -> f64 {
    (p - q + 180.0).rem_euclid(360.0) - 180.0
}

fn fail(msg: &str) -> ! {
    eprintln!("point_body_tow: {msg}");
    std::process::exit(2)
}

fn main() {
    let a = Args::parse();
    if (a.g - GRAVITY_MPS2).abs() > 1e-12 {
        fail(&format!(
            "our model's g is {GRAVITY_MPS2} m/s²; --g {} is not supported",
            a.g
        ));
    }
    if a.caax != 0.0 {
        fail("our model has no axial added mass: --caax must be 0");
    }
    let positive = [
        ("--length", a.length),
        ("--diameter", a.diameter),
        ("--mass-per-length", a.mass_per_length),
        ("--ea", a.ea),
        ("--speed", a.speed),
        ("--period", a.period),
        ("--rho", a.rho),
        ("--dt-out", a.dt_out),
        ("--fit-periods", a.fit_periods),
        ("--body-mass", a.body_mass),
    ];
    for (name, v) in positive {
        if !(v.is_finite() && v > 0.0) {
            fail(&format!("{name} must be a positive number (got {v})"));
        }
    }
    for (name, v) in [
        ("--ba", a.ba),
        ("--cd", a.cd),
        ("--cdax", a.cdax),
        ("--ca", a.ca),
        ("--body-volume", a.body_volume),
        ("--body-cda", a.body_cda),
        ("--ramp-periods", a.ramp_periods),
        ("--settle-periods", a.settle_periods),
    ] {
        if !(v.is_finite() && v >= 0.0) {
            fail(&format!("{name} must be a number ≥ 0 (got {v})"));
        }
    }
    if a.segments < 2 {
        fail("--segments must be at least 2");
    }
    if a.amplitudes.iter().any(|&x| !(x.is_finite() && x > 0.0)) {
        fail("--amplitudes must be positive numbers");
    }
    let wall0 = Instant::now();
    let cable = Cable {
        diameter: a.diameter,
        weight_in_water: weight_in_water_from_mass(a.mass_per_length, a.diameter, a.rho),
        normal_drag_coefficient: a.cd,
        tangential_drag_coefficient: a.cdax,
        axial_stiffness: Some(a.ea),
        length: Some(a.length),
        breaking_load: None,
        max_length: None,
        mass_per_length: a.mass_per_length,
        added_mass_coefficient: a.ca,
        axial_damping: AxialDamping::Coefficient(a.ba),
    };
    let line = LumpedLine::new(&cable, a.length, a.segments, a.rho).expect("EA is given");
    let tow = PointBodyTow {
        line,
        cable,
        body: PointBody {
            mass: a.body_mass,
            volume: a.body_volume,
            drag_area: a.body_cda,
        },
        speed: a.speed,
        density: a.rho,
    };
    let dt = a.dt_out;
    let mut t_sim = 0.0;

    // ---- calm water
    let mut steady = None;
    let mut calm_s = 0.0;
    for horizon in CALM_HORIZONS {
        let steps = (horizon / dt).round() as usize;
        let samples = tow
            .run(|_| (0.0, 0.0), dt, steps)
            .unwrap_or_else(|e| fail(&format!("calm run failed: {e}")));
        t_sim += horizon;
        let (lim, t) = calm_limits(&samples, dt);
        calm_s = t;
        if let Some(l) = lim {
            steady = Some((l, true));
            break;
        }
        let s = samples.last().unwrap();
        steady = Some(([s.depth, s.layback, s.top_tension, s.bottom_tension], false));
    }
    let (st, converged) = steady.unwrap();

    // ---- heave
    let omega = 2.0 * std::f64::consts::PI / a.period;
    let ramp = a.ramp_periods * a.period;
    let per_period = (a.period / dt).round() as usize;
    let n_fit = a.fit_periods.round() as usize * per_period;
    let steps = ((a.settle_periods + a.fit_periods) * a.period / dt).round() as usize;
    let mut heave = Vec::new();
    for &amp in &a.amplitudes {
        let ship = |t: f64| -> (f64, f64) {
            if t <= 0.0 {
                return (0.0, 0.0);
            }
            let (r, dr) = if t >= ramp || ramp == 0.0 {
                (1.0, 0.0)
            } else {
                let x = std::f64::consts::PI / ramp;
                (0.5 * (1.0 - (x * t).cos()), 0.5 * x * (x * t).sin())
            };
            let (s, c) = (omega * t).sin_cos();
            (amp * r * s, amp * (dr * s + r * omega * c))
        };
        let samples = tow
            .run(ship, dt, steps)
            .unwrap_or_else(|e| fail(&format!("heave run (A = {amp} m) failed: {e}")));
        t_sim += steps as f64 * dt;
        let taus: Vec<f64> = samples.iter().map(|s| s.t).collect();
        let series: [Vec<f64>; 4] = [
            samples.iter().map(|s| s.top_tension).collect(),
            samples.iter().map(|s| s.bottom_tension).collect(),
            samples.iter().map(|s| -s.depth).collect(),
            samples.iter().map(|s| -s.layback).collect(),
        ];
        let m = taus.len();
        let fits: Vec<(f64, f64, f64)> = series
            .iter()
            .map(|y| harmonic_fit(&taus[m - n_fit..], &y[m - n_fit..], omega))
            .collect();
        // settle: the script's rule, on per-period fits of the samples after τ = 0
        let n_per = (m - 1) / per_period;
        let mut settle = 0.0;
        'periods: for p in (0..n_per).rev() {
            let sl = 1 + p * per_period..1 + (p + 1) * per_period;
            for (y, f) in series.iter().zip(&fits) {
                let (_, amp_p, ph_p) = harmonic_fit(&taus[sl.clone()], &y[sl.clone()], omega);
                if (amp_p - f.1).abs() > 2e-3 * f.1 || phase_diff(ph_p, f.2).abs() > 0.1 {
                    settle = (p + 1) as f64 * a.period;
                    break 'periods;
                }
            }
        }
        let min_tension = series[0]
            .iter()
            .chain(&series[1])
            .cloned()
            .fold(f64::INFINITY, f64::min);
        let mut q = serde_json::Map::new();
        for (name, f) in HEAVE_NAMES.iter().zip(&fits) {
            q.insert(
                name.to_string(),
                json!({"mean": f.0, "amplitude": f.1, "phase_deg": f.2}),
            );
        }
        heave.push(json!({
            "amplitude_m": amp, "period_s": a.period, "quantities": Value::Object(q),
            "settle_s": settle, "min_tension_n": min_tension,
        }));
    }
    let wall = wall0.elapsed().as_secs_f64();
    let out = json!({
        "model": "towfish-opt lumped-mass cable (MODEL.md §10)",
        "segments": a.segments,
        "steady": {"depth_m": st[0], "layback_m": st[1], "ship_tension_n": st[2],
                   "body_tension_n": st[3]},
        "converged": converged,
        "calm_s": calm_s,
        "heave": heave,
        "t_sim_s": t_sim,
        "wall_s": wall,
    });
    if a.json {
        println!("{}", serde_json::to_string_pretty(&out).unwrap());
        return;
    }
    println!(
        "N {}: steady depth {:.3} m, layback {:.3} m, ship tension {:.2} N, body tension {:.2} N{}",
        a.segments,
        st[0],
        st[1],
        st[2],
        st[3],
        if converged {
            ""
        } else {
            " (calm run not converged)"
        }
    );
    for h in out["heave"].as_array().unwrap() {
        for name in HEAVE_NAMES {
            let q = &h["quantities"][name];
            println!(
                "A {} {name:<15} mean {:10.3} amp {:9.4} phase {:+8.2} deg",
                h["amplitude_m"],
                q["mean"].as_f64().unwrap(),
                q["amplitude"].as_f64().unwrap(),
                q["phase_deg"].as_f64().unwrap()
            );
        }
        println!(
            "A {}: settled {} s after the heave start; min tension {:.1} N",
            h["amplitude_m"],
            h["settle_s"],
            h["min_tension_n"].as_f64().unwrap()
        );
    }
    println!("simulated {t_sim:.0} s in {wall:.1} s wall");
}
