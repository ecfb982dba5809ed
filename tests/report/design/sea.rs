//! The sea verdicts re-evaluated: the deciding sea scenario (`design/condition/sea_state/
//! actuator`) written as a `mode = "cable"` `[[scenario]]` into the written design's file —
//! the tuning set's check horizon, warm-up, cable length of that condition and segments, no
//! pitching disturbance — and run with `analysis::run_cable_scenario` (what `simulate
//! --scenario` runs) once per realisation j, the `[[sea_state]]`'s seed changed to seed + j;
//! the value is mean + 2 standard errors of the pitch RMS over the realisations.

use rayon::prelude::*;
use towfish_opt::analysis::{SeaRunOptions, run_cable_scenario};
use towfish_opt::design::{RequirementKind, Sense};

use super::fixtures::{actuator_toml, kim2020, num, split_name, variant, verdicts, with_blocks};

/// Mean + 2 standard errors (sample standard deviation over √n), computed here.
fn mean_plus_two_se(x: &[f64]) -> f64 {
    let n = x.len() as f64;
    let mean = x.iter().sum::<f64>() / n;
    if x.len() < 2 {
        return mean;
    }
    let var = x.iter().map(|v| (v - mean) * (v - mean)).sum::<f64>() / (n - 1.0);
    mean + 2.0 * (var / n).sqrt()
}

#[test]
fn kim2020_pitch_rms_verdicts_match_cable_runs_of_the_deciding_scenario_on_the_written_design() {
    let m = kim2020();
    let spec = m.problem.tuning.as_ref().expect("[tuning]");
    let sea = spec.sea.as_ref().expect("the sea set");
    let seeds = m.problem.requirements.seeds;
    assert_eq!(seeds, 4);
    let found = verdicts(&m.record, RequirementKind::PitchRms);
    assert_eq!(found.len(), m.problem.requirements.pitch_rms.len());
    for v in found {
        let (cond, ss, act) = split_name(&v.decided_by);
        assert_eq!(v.quantity, format!("pitch RMS in {ss}"));
        let ci = spec
            .conditions
            .iter()
            .position(|c| *c == cond)
            .expect("a tuning condition");
        let block = format!(
            "[[scenario]]\nname = \"check_sea\"\nmode = \"cable\"\ncondition = \"{cond}\"\n\
             sea_state = \"{ss}\"\ndisturbances = []\nhorizon_s = {}\nwarmup_s = {}\n\
             cable_length_m = {}\nsegments = {}\nactuator = {}\n",
            num(sea.check_horizon),
            num(sea.check_warmup),
            num(sea.cable_lengths[ci]),
            sea.segments,
            actuator_toml(&variant(spec, &act).actuator)
        );
        let p = with_blocks(&m.written, &[block]);
        let s = p.scenarios.iter().find(|s| s.name == "check_sea").unwrap();
        assert_eq!(
            s.actuator,
            variant(spec, &act).actuator,
            "the actuator as written"
        );
        let k = p
            .sea_states
            .iter()
            .position(|x| x.name == ss)
            .expect("the sea state");
        let base_seed = p.sea_states[k].seed;
        let rms: Vec<f64> = (0..seeds as u64)
            .into_par_iter()
            .map(|j| {
                let mut q = p.clone();
                q.sea_states[k].seed = base_seed.wrapping_add(j);
                let opts = SeaRunOptions {
                    stride: 0,
                    snapshot_stride: 0,
                };
                match run_cable_scenario(&q, s, opts) {
                    Ok(r) => r.metrics.pitch_rms.to_degrees(),
                    Err(e) => panic!("{} seed {}: {e}", v.decided_by, base_seed + j),
                }
            })
            .collect();
        let value = mean_plus_two_se(&rms);
        println!(
            "{}: pitch RMS {rms:?} deg over seeds {base_seed}.., mean + 2 SE {value}, verdict {:?}",
            v.decided_by, v.value
        );
        // The same runs (set-up, seeds, grid, integrator) and the same statistics: to 1e-9.
        let verdict = v.value.expect("a finite pitch RMS");
        assert!(
            (value - verdict).abs() <= 1e-9 * verdict.max(1.0),
            "{}: pitch RMS {rms:?} deg, mean + 2 SE {value}, verdict {verdict}",
            v.decided_by
        );
        assert!(
            v.detail.contains(&format!("over {seeds} seeds")),
            "{}",
            v.detail
        );
        let limit = m
            .problem
            .requirements
            .pitch_rms
            .iter()
            .find(|l| l.sea_state == ss)
            .expect("a limit for the sea state")
            .limit;
        assert!((v.limit - limit.to_degrees()).abs() < 1e-12);
        assert_eq!(v.sense, Sense::AtMost);
        assert_eq!(v.pass, value <= v.limit);
    }
}
