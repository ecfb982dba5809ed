//! Scratch: spectral vs time-domain for chosen gains.
use rayon::prelude::*;
use towfish_opt::model::SeaTuningSpec;
use towfish_opt::tuning::{check_case, controller_with, sea_loops};

fn main() {
    let mut p = towfish_opt::problem::kim2020();
    let t = p.tuning.as_mut().unwrap();
    t.sea = Some(SeaTuningSpec {
        sea_states: vec!["ss3".into(), "ss4".into()],
        cable_lengths: vec![300.0, 300.0],
        segments: 40,
        max_settling: 5.0,
        max_elevator_rate_rms: None,
        check_horizon: 600.0,
        check_warmup: 60.0,
    });
    t.points = vec!["c".into()];
    t.include_max_margin = false;
    let spec = p.tuning.clone().unwrap();
    let loops = sea_loops(&p, &spec, spec.sea.as_ref().unwrap(), None).unwrap();
    let gains: Vec<[f64; 3]> = vec![
        [3.0, 5.0, 0.01],
        [1.0, 0.5, 0.1],
        [3.0, 1.0, 0.5],
        [6.0, 2.0, 1.0],
        [11.3, 3.05, 10.0],
        [2.0, 0.3, 0.3],
        [6.0, 0.5, 1.0],
    ];
    for g in gains {
        let c = controller_with(&p.controller, &g);
        let rows: Vec<String> = loops
            .par_iter()
            .flat_map(|l| (0..l.seas.len()).into_par_iter().map(move |k| (l, k)))
            .map(|(l, k)| {
                let b = l.linear.towfish_block(&c);
                let r = l.seas[k]
                    .condensed
                    .rms(&b, &l.seas[k].realisation.amplitude);
                let ch = check_case(l, k, &c).unwrap();
                format!(
                    "  {:26} spec θ {:.3} δ {:.2} δ̇ {:.2} | td θ {:.3} δ̇ {:.2} sat {:.1}",
                    l.scenario(k),
                    r.pitch.to_degrees(),
                    r.elevator.to_degrees(),
                    r.elevator_rate.to_degrees(),
                    ch.pitch_rms_deg,
                    ch.elevator_rate_rms_degps,
                    ch.saturated_time_s
                )
            })
            .collect();
        println!("{g:?}");
        for r in rows {
            println!("{r}");
        }
    }
}
