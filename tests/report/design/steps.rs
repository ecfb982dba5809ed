//! The settling verdict re-evaluated: the tuning set's step scenarios (conditions ×
//! disturbances × actuators, from trim) written as `[[scenario]]`s into the written design's
//! file and run with `analysis::run_scenarios`, as `simulate` runs them.

use towfish_opt::analysis::{RunOptions, run_scenarios};
use towfish_opt::design::{RequirementKind, Sense};
use towfish_opt::dynamics::Integrator;
use towfish_opt::model::TranslationMode;

use super::fixtures::{
    Made, actuator_toml, kim2020, naca0018, num, the, variant, with_blocks, without_roll_control,
};

/// One step run: its name as the tuning set names it, its settling time (s) and its peak
/// |θ − θ_d| (deg).
type StepRun = (String, Option<f64>, f64);

/// The step scenarios of `m`'s tuning set run on its written file.
fn step_runs(m: &Made) -> Vec<StepRun> {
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
            (
                name,
                r.metrics.settling_time_s,
                r.metrics.peak_deviation_deg,
            )
        })
        .collect()
}

/// The settling verdict of `m` against its re-run steps.
fn check_settling(m: &Made) -> Vec<StepRun> {
    let runs = step_runs(m);
    let v = the(&m.record, RequirementKind::Settling);
    println!(
        "{}: settling verdict {:?} s; re-run {:?}",
        m.record.problem,
        v.value,
        runs.iter()
            .map(|r| (r.0.as_str(), r.1, r.2))
            .collect::<Vec<_>>()
    );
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
    let m = naca0018();
    let runs = check_settling(m);
    assert_eq!(runs.len(), 8);
    // 0 s: the tuned gains (K_p ≈ 25) on the resized elevators hold every ±20 N·m step
    // inside the ±0.1° band from the start.
    let band = m.problem.tuning.as_ref().unwrap().band.to_degrees();
    assert!(
        runs.iter().all(|r| r.1 == Some(0.0) && r.2 < band),
        "{runs:?}"
    );
}

#[test]
fn small_kim2020_settling_verdict_matches_the_step_scenarios_run_on_the_written_design() {
    // A settling time that is neither 0 nor never: the small swarm's tuned gains.
    let m = without_roll_control();
    let runs = check_settling(m);
    assert_eq!(runs.len(), 8);
    let v = the(&m.record, RequirementKind::Settling)
        .value
        .expect("settles");
    assert!(v > 0.5 && v < 30.0, "{v}");
    assert!(
        runs.iter().any(|r| r.2 > 0.1),
        "the steps leave the band: {runs:?}"
    );
}
