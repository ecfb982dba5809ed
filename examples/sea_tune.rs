//! Scratch: the sea-objective tune of kim2020 (two sea states), timed.
use towfish_opt::model::Objective;
use towfish_opt::tuning::{Silent, tune_with};

fn main() {
    if std::env::var("PLACE").is_ok() {
        place_sea();
        return;
    }
    let mut p = towfish_opt::problem::kim2020();
    let t = p.tuning.as_mut().unwrap();
    let states: Vec<String> = std::env::args().skip(1).collect();
    let sea = t.sea.as_mut().unwrap();
    if !states.is_empty() {
        sea.sea_states = states;
    }
    if let Ok(h) = std::env::var("CHECK_S") {
        sea.check_horizon = h.parse().unwrap();
    }
    let t0 = std::time::Instant::now();
    let mm = towfish_opt::analysis::place(&p, None)
        .unwrap()
        .max_margin
        .design;
    let r = tune_with(&p, Some(mm), None, Objective::Sea, false, &Silent).unwrap();
    println!("{:.1} s", t0.elapsed().as_secs_f64());
    let s = r.sea.as_ref().unwrap();
    for g in &s.gain_sets {
        println!(
            "{:9} kp {:.4} kd {:.4} ki {:.4} settle {:?} spectral {:.4}° check {:?}",
            g.label,
            g.kp,
            g.kd,
            g.ki,
            g.worst_settling_time_s,
            g.worst_spectral_pitch_rms_deg,
            g.worst_check_pitch_rms_deg
        );
        for w in &g.sea_states {
            println!(
                "   {} spec {:.4} δ̇ {:.3} check {:?} max {:?} δ̇ {:?} sat {:?} stall {:?}",
                w.sea_state,
                w.spectral_pitch_rms_deg,
                w.spectral_elevator_rate_rms_degps,
                w.check_pitch_rms_deg,
                w.check_pitch_max_deviation_deg,
                w.check_elevator_rate_rms_degps,
                w.check_saturated_time_s,
                w.check_stalled_time_s
            );
        }
    }
    println!("evaluations {} sims {}", s.evaluations, s.simulations);
    if std::env::var("DETAIL").is_ok() {
        detail(&r);
    }
    let l = towfish_opt::tuning::sea_loops(
        &p,
        p.tuning.as_ref().unwrap(),
        p.tuning.as_ref().unwrap().sea.as_ref().unwrap(),
        Some(mm),
    )
    .unwrap();
    let b = l[0].linear.towfish_block(&p.controller);
    let t1 = std::time::Instant::now();
    let _ = l[0].linear.max_real_part(&b);
    println!("eig {:?}", t1.elapsed());
}

#[allow(dead_code)]
fn detail(r: &towfish_opt::tuning::TuneReport) {
    for g in &r.sea.as_ref().unwrap().gain_sets {
        println!("== {}", g.label);
        for s in &g.scenarios {
            let c = s.check.as_ref().unwrap();
            println!(
                "{:32} spec {:.3} δ {:.2} δ̇ {:.2} re {:?} | td {:.3} max {:.2} δ̇ {:.2} sat {:.1} {}",
                s.scenario,
                s.spectral_pitch_rms_deg,
                s.spectral_elevator_rms_deg,
                s.spectral_elevator_rate_rms_degps,
                s.max_real_part_per_s.map(|x| (x * 1e4).round() / 1e4),
                c.pitch_rms_deg,
                c.pitch_max_deviation_deg,
                c.elevator_rate_rms_degps,
                c.saturated_time_s,
                c.status
            );
        }
    }
}
#[allow(dead_code)]
fn place_sea() {
    let p = towfish_opt::problem::kim2020();
    let mm = towfish_opt::analysis::place(&p, None)
        .unwrap()
        .max_margin
        .design;
    let t0 = std::time::Instant::now();
    for r in towfish_opt::tuning::placement_sea(&p, mm).unwrap() {
        println!(
            "{:10} {:.4} {:.4} {} {:?} {:?} {:?}",
            r.design,
            r.r_cx_m,
            r.x_g_m,
            r.sea_state,
            r.spectral_pitch_rms_deg,
            r.worst_scenario,
            r.failure
        );
    }
    println!("{:?}", t0.elapsed());
}
