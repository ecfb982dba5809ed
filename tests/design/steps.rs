//! The settling verdict re-evaluated: the tuning set's step scenarios (conditions ×
//! disturbances × actuators, from trim) written as `[[scenario]]`s into the written design's
//! file and run with `analysis::run_scenarios`, as `simulate` runs them.

use towfish_opt::analysis::{RunOptions, run_scenarios};
use towfish_opt::design::{RequirementKind, Sense};
use towfish_opt::dynamics::Integrator;
use towfish_opt::model::TranslationMode;

use crate::fixtures::{Made, actuator_toml, kim2020, naca0018, num, the, variant, with_blocks};

/// Each step scenario's name (as the tuning set names it) and settling time, s.
fn step_runs(m: &Made) -> Vec<(String, Option<f64>)> {
    let spec = m.problem.tuning.as_ref().expect("[tuning]");
    let mode = match spec.mode {
        TranslationMode::Held => "held",
        TranslationMode::Heave => "heave",
        TranslationMode::Free => "free",
    };
    let mut names = Vec::new();
    let mut blocks = Vec::new();
    for cond in &spec.conditions {
        for &md in &spec.disturbances {
            for a in &spec.actuators {
                names.push(format!("design/{cond}/{md:+}/{}", a.name));
                blocks.push(format!(
                    "[[scenario]]\nname = \"check_step_{}\"\ncondition = \"{cond}\"\nmode = \"{mode}\"\n\
                     initial = \"trim\"\ndisturbances = [{{ moment_nm = {}, start_s = 0.0 }}]\n\
                     horizon_s = {}\nactuator = {}\n",
                    blocks.len(),
                    num(md),
                    num(spec.horizon),
                    actuator_toml(&a.actuator)
                ));
            }
        }
    }
    let p = with_blocks(&m.written, &blocks);
    let spec = p.tuning.as_ref().unwrap();
    let scenarios: Vec<_> = p
        .scenarios
        .iter()
        .filter(|s| s.name.starts_with("check_step_"))
        .cloned()
        .collect();
    assert_eq!(scenarios.len(), names.len());
    for (s, name) in scenarios.iter().zip(&names) {
        let a = name.rsplit('/').next().unwrap();
        assert_eq!(
            s.actuator,
            variant(spec, a).actuator,
            "{name}: the actuator as written"
        );
        assert_eq!(s.dt, p.simulation.dt);
    }
    let opts = RunOptions {
        band: spec.band,
        sample_interval: None,
        integrator: Integrator::default(),
    };
    run_scenarios(&p, &scenarios, &opts)
        .into_iter()
        .zip(names)
        .map(|(r, name)| {
            let r = r.unwrap_or_else(|e| panic!("{name}: {e}"));
            (name, r.metrics.settling_time_s)
        })
        .collect()
}

/// The settling verdict of `m` against its re-run steps.
fn check_settling(m: &Made) -> Vec<(String, Option<f64>)> {
    let runs = step_runs(m);
    let v = the(&m.record, RequirementKind::Settling);
    let settled = runs.iter().filter(|r| r.1.is_some()).count();
    let worst = (settled == runs.len()).then(|| {
        runs.iter()
            .filter_map(|r| r.1)
            .fold(f64::NEG_INFINITY, f64::max)
    });
    match (worst, v.value) {
        // The same integrator, step and band on the same set-up: to 1e-9 s.
        (Some(w), Some(x)) => assert!((w - x).abs() <= 1e-9, "worst settling {w} s, verdict {x} s"),
        (None, None) => {}
        (w, x) => panic!("worst settling {w:?}, verdict {x:?}"),
    }
    assert!(
        v.detail.starts_with(&format!(
            "{settled} of {} step scenarios settled",
            runs.len()
        )),
        "{}",
        v.detail
    );
    let decided = runs
        .iter()
        .find(|r| r.0 == v.decided_by)
        .unwrap_or_else(|| panic!("decided_by {:?} is a step scenario", v.decided_by));
    match worst {
        None => assert!(
            decided.1.is_none(),
            "the deciding run is one that never settles"
        ),
        Some(w) => assert_eq!(decided.1, Some(w), "the deciding run is the slowest"),
    }
    assert_eq!(v.sense, Sense::AtMost);
    assert_eq!(v.limit, m.problem.requirements.settling.unwrap());
    assert_eq!(v.pass, worst.is_some_and(|w| w <= v.limit));
    runs
}

#[test]
fn kim2020_settling_verdict_matches_the_step_scenarios_run_on_the_written_design() {
    let runs = check_settling(kim2020());
    // The paper's gains (K_i 0.01) leave every ±50 N·m step outside the ±0.1° band.
    assert_eq!(runs.len(), 8);
    assert!(runs.iter().all(|r| r.1.is_none()), "{runs:?}");
}

#[test]
fn naca0018_settling_verdict_matches_the_step_scenarios_run_on_the_written_design() {
    let runs = check_settling(naca0018());
    assert_eq!(runs.len(), 8);
    assert!(
        runs.iter().all(|r| r.1.is_some_and(|t| t <= 5.0)),
        "{runs:?}"
    );
}
