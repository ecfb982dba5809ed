//! The heel and heading verdicts re-evaluated: the tuning set's roll steps (conditions ×
//! rolling moments × actuators, from trim) written as `mode = "6dof"` `[[scenario]]`s into the
//! written design's file, run with `analysis::run_six_dof_scenario`, and their loops linearised
//! with `six_dof::analyse_stability6`. A design whose linearised loop has an eigenvalue with
//! Re λ ≥ 0 is never reported as passing `heading_stable`.

use towfish_opt::analysis::{RunOptions, run_six_dof_scenario, six_dof_setup_of};
use towfish_opt::design::{DesignRecord, RequirementKind, RollSource, Sense};
use towfish_opt::dynamics::Integrator;
use towfish_opt::model::ScenarioSpec;
use towfish_opt::problem::Problem;
use towfish_opt::six_dof::analyse_stability6;

use super::fixtures::{
    Made, ROLL_MODE_ONLY_GAINS, actuator_toml, kim2020, num, the, variant, verdicts, with_blocks,
    with_roll_gains, without_roll_control,
};

/// The written file of `m` with the roll steps as 6-DOF scenarios, and their names as the
/// tuning set gives them (`design/condition/moment/actuator`).
fn roll_scenarios(m: &Made) -> (Problem, Vec<(String, ScenarioSpec)>) {
    let spec = m.problem.tuning.as_ref().expect("[tuning]");
    let mut names = Vec::new();
    let mut blocks = Vec::new();
    for cond in &spec.conditions {
        for &k in &spec.roll.disturbances {
            for a in &spec.actuators {
                names.push(format!("design/{cond}/{k:+}/{}", a.name));
                blocks.push(format!(
                    "[[scenario]]\nname = \"check_roll_{}\"\nmode = \"6dof\"\ncondition = \"{cond}\"\n\
                     initial = \"trim\"\ndisturbances = []\nroll_moments = [{{ moment_nm = {}, start_s = 0.0 }}]\n\
                     horizon_s = {}\nactuator = {}\n",
                    blocks.len(),
                    num(k),
                    num(spec.horizon),
                    actuator_toml(&a.actuator)
                ));
            }
        }
    }
    let p = with_blocks(&m.written, &blocks);
    let spec = p.tuning.as_ref().unwrap();
    let runs: Vec<(String, ScenarioSpec)> = names
        .into_iter()
        .zip(
            p.scenarios
                .iter()
                .filter(|s| s.name.starts_with("check_roll_"))
                .cloned(),
        )
        .collect();
    assert_eq!(runs.len(), blocks.len());
    for (name, s) in &runs {
        let a = name.rsplit('/').next().unwrap();
        assert_eq!(
            s.actuator,
            variant(spec, a).actuator,
            "{name}: the actuator as written"
        );
    }
    (p, runs)
}

/// The largest Re λ over the roll scenarios' linearised 6-DOF loops (`None`: one could not be
/// linearised), 1/s.
fn max_real_of(m: &Made) -> Option<f64> {
    let (p, runs) = roll_scenarios(m);
    runs.iter()
        .map(|(_, s)| {
            analyse_stability6(&six_dof_setup_of(&p, s))
                .ok()
                .map(|st| st.max_real)
        })
        .collect::<Option<Vec<f64>>>()
        .map(|v| v.into_iter().fold(f64::NEG_INFINITY, f64::max))
}

/// Every `heading_stable` verdict of `m` against the loops linearised here; the largest Re λ.
fn check_heading(m: &Made) -> Option<f64> {
    let found = verdicts(&m.record, RequirementKind::HeadingStable);
    if found.is_empty() {
        return None;
    }
    let re = max_real_of(m);
    for v in found {
        assert_eq!((v.sense, v.limit), (Sense::Below, 0.0));
        // The same linearisation of the same set-ups: to rounding.
        match (re, v.value) {
            (Some(a), Some(b)) => assert!((a - b).abs() <= 1e-12, "max Re λ {a}, verdict {b}"),
            (a, b) => panic!("max Re λ {a:?}, verdict {b:?}"),
        }
        println!(
            "{}: heading verdict {:?} 1/s ({}), re-linearised {re:?}",
            m.record.problem,
            v.value,
            if v.pass { "pass" } else { "fail" }
        );
        let stable = re.is_some_and(|r| r < 0.0);
        assert_eq!(v.pass, stable, "pass ⇔ max Re λ < 0: {v:?}");
        if !stable {
            assert!(!m.record.meets_requirements);
        }
    }
    re
}

#[test]
fn kim2020_heel_verdict_matches_six_dof_runs_of_the_roll_steps_on_the_written_design() {
    let m = kim2020();
    let v = the(&m.record, RequirementKind::Heel);
    let (p, runs) = roll_scenarios(m);
    let spec = p.tuning.as_ref().unwrap();
    let opts = RunOptions {
        band: spec.band,
        sample_interval: None,
        integrator: Integrator::default(),
    };
    let heels: Vec<(String, f64)> = runs
        .iter()
        .map(|(name, s)| {
            let r = run_six_dof_scenario(&p, s, &opts).unwrap_or_else(|e| panic!("{name}: {e}"));
            assert_eq!(r.roll.measured_from_s, 0.0);
            (name.clone(), r.roll.peak_deviation_deg)
        })
        .collect();
    let worst = heels.iter().map(|h| h.1).fold(f64::NEG_INFINITY, f64::max);
    println!(
        "kim2020: heel verdict {:?} deg; 6-DOF runs {heels:?}",
        v.value
    );
    // The same 6-DOF runs (integrator, step, set-up): to 1e-9 deg.
    let value = v.value.expect("a heel");
    assert!(
        (worst - value).abs() <= 1e-9,
        "largest heel {worst}°, verdict {value}°: {heels:?}"
    );
    let decided = heels
        .iter()
        .find(|h| h.0 == v.decided_by)
        .expect("decided_by is a roll step");
    assert_eq!(decided.1, worst, "the deciding run has the largest heel");
    assert_eq!(v.sense, Sense::AtMost);
    assert!((v.limit - 1.0).abs() < 1e-12);
    assert_eq!(v.pass, worst <= v.limit);
    // No roll control: the ±15 N·m steps heel it about 2.5°, more than the 1° allowed.
    assert_eq!(m.record.configuration.roll_source, RollSource::None);
    assert!(!v.pass && worst > 2.0, "{worst}");
}

fn roll_gains_of(r: &DesignRecord) -> Option<[f64; 3]> {
    r.configuration.roll_gains.map(|g| g.array())
}

#[test]
fn kim2020_record_judges_heading_stable_only_with_roll_control_or_when_stated() {
    // kim2020 states no heading_stable and the design has no roll control: no verdict, and the
    // record says so among its risks; a verdict there would be checked like any other.
    let m = kim2020();
    assert_eq!(m.record.configuration.roll_source, RollSource::None);
    assert_eq!(m.problem.requirements.heading_stable, None);
    assert!(verdicts(&m.record, RequirementKind::HeadingStable).is_empty());
    assert!(
        m.record
            .risks
            .iter()
            .any(|r| r.starts_with("heading stability is not judged")),
        "{:?}",
        m.record.risks
    );
    assert_eq!(check_heading(m), None);
}

#[test]
fn roll_mode_only_gains_fail_heading_stable_and_no_roll_control_passes_it() {
    let with = with_roll_gains();
    assert_eq!(with.record.configuration.roll_source, RollSource::File);
    assert_eq!(
        roll_gains_of(&with.record),
        Some(ROLL_MODE_ONLY_GAINS),
        "the file's roll gains kept"
    );
    let re_with = check_heading(with).expect("a heading_stable verdict");
    let without = without_roll_control();
    assert_eq!(without.record.configuration.roll_source, RollSource::None);
    let re_without = check_heading(without).expect("a heading_stable verdict");
    println!("heading: max Re λ {re_with:+.6} 1/s with roll gains, {re_without:+.6} 1/s without");
    // Both outcomes occur: the heading mode is unstable with the roll loop and stable without.
    assert!(
        re_with > 0.0 && re_with < 0.05,
        "with roll gains: max Re λ {re_with}"
    );
    assert!(
        re_without < 0.0,
        "without roll control: max Re λ {re_without}"
    );
    assert!(!the(&with.record, RequirementKind::HeadingStable).pass);
    assert!(the(&without.record, RequirementKind::HeadingStable).pass);
}
