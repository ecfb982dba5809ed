//! A seeded mutation fuzzer over problem files (problems/kim2020.toml and
//! tests/data/fuzz_minimal.toml), run in-process: every mutated file goes through
//! `problem::parse`, and every file that parses through `place` and one short simulation.
//! Asserted for every case: no panic; no successful parse of a mutation the validator must
//! reject (classes marked `must_reject`); no NaN or infinity in any output number. The
//! generator is in `fuzz/mutations.rs`.

use rayon::prelude::*;
use std::collections::BTreeMap;
use std::panic::{AssertUnwindSafe, catch_unwind};
use std::time::Instant;

use towfish_opt::analysis::{RunOptions, place, run_scenario};
use towfish_opt::dynamics::Integrator;
use towfish_opt::problem::{self, KIM2020_TOML};

use crate::mutations;
use mutations::{CLASSES, Line, Rng, analyse};

/// Cases run (round-robin over the mutation classes and base files).
const CASES: usize = 30_000;
const SEED: u64 = 0x7f15_2020;
/// Simulated span of the one run per accepted file, s (at most `MAX_SIM_STEPS` steps).
const SIM_SPAN_S: f64 = 2.0;
const MAX_SIM_STEPS: f64 = 20_000.0;

/// The roll block's fields that are null where the roll has no frequency (statically unstable,
/// no roll inertia) or does not oscillate (MODEL.md section 11).
const ROLL_OPTIONAL: [&str; 5] = [
    ".natural_frequency_radps",
    ".natural_frequency_hz",
    ".damping_ratio",
    ".damped_frequency_radps",
    ".damped_frequency_hz",
];

/// Paths of the non-finite numbers in a serialised result: serde_json writes NaN and ±inf as
/// null, and the only fields that may be null are a settling time that was not reached and the
/// roll block's frequencies.
fn non_finite(v: &serde_json::Value, path: &str, out: &mut Vec<String>) {
    let may_be_null = path.ends_with(".settling_time_s")
        || (path.contains(".roll.conditions[") && ROLL_OPTIONAL.iter().any(|f| path.ends_with(f)));
    match v {
        serde_json::Value::Null if !may_be_null => out.push(path.into()),
        serde_json::Value::Array(a) => {
            for (i, x) in a.iter().enumerate() {
                non_finite(x, &format!("{path}[{i}]"), out);
            }
        }
        serde_json::Value::Object(m) => {
            for (k, x) in m {
                non_finite(x, &format!("{path}.{k}"), out);
            }
        }
        _ => {}
    }
}

/// What happened to one mutated file.
#[derive(Debug, Default)]
struct Outcome {
    accepted: bool,
    /// Errors of `place` or the run (not failures: exit 3 with a message), by kind.
    errors: Vec<String>,
    /// Output fields that are NaN or infinite.
    non_finite: Vec<String>,
}

fn run_case(text: &str) -> Outcome {
    let mut o = Outcome::default();
    let Ok(p) = problem::parse(text, "fuzz.toml") else {
        return o;
    };
    o.accepted = true;
    match place(&p, None) {
        Ok(r) => non_finite(
            &serde_json::to_value(&r).unwrap(),
            "place",
            &mut o.non_finite,
        ),
        Err(e) => o.errors.push(format!("place: {e}")),
    }
    let mut s = p
        .scenarios
        .first()
        .cloned()
        .unwrap_or_else(|| p.default_scenario());
    s.horizon = s.dt * (SIM_SPAN_S / s.dt).round().clamp(1.0, MAX_SIM_STEPS);
    s.disturbances.retain(|d| d.start < s.horizon);
    let opts = RunOptions {
        band: p.simulation.band,
        sample_interval: None,
        integrator: Integrator::default(),
    };
    match run_scenario(&p, &s, &opts) {
        Ok(r) => non_finite(
            &serde_json::to_value(&r).unwrap(),
            "simulate",
            &mut o.non_finite,
        ),
        Err(e) => o.errors.push(format!("simulate: {e}")),
    }
    o
}

/// The first line of `mutated` that differs from `base`, for messages.
fn first_change(base: &str, mutated: &str) -> String {
    let mut m = mutated.lines();
    for (i, b) in base.lines().enumerate() {
        match m.next() {
            Some(l) if l == b => continue,
            Some(l) => return format!("line {}: `{l}`", i + 1),
            None => return format!("cut before line {}", i + 1),
        }
    }
    "appended".into()
}

#[derive(Default)]
struct Tally {
    cases: usize,
    accepted: usize,
    errors: usize,
}

#[test]
fn mutated_problem_files_never_panic_pass_as_valid_or_give_nan() {
    let minimal = include_str!("../data/fuzz_minimal.toml");
    let bases: Vec<(&str, &str, Vec<Line>)> = [("kim2020", KIM2020_TOML), ("minimal", minimal)]
        .into_iter()
        .map(|(n, t)| (n, t, analyse(t)))
        .collect();
    for (name, text, _) in &bases {
        let o = run_case(text);
        assert!(
            o.accepted && o.errors.is_empty() && o.non_finite.is_empty(),
            "{name}: {o:?}"
        );
    }
    let started = Instant::now();
    let mut rng = Rng::new(SEED);
    let mut tally: BTreeMap<&str, Tally> = BTreeMap::new();
    let mut failures = Vec::new();
    let mut error_kinds: BTreeMap<String, (usize, Vec<String>)> = BTreeMap::new();
    // The cases are drawn in order from the one seeded generator, run in parallel (each on its
    // own file), then tallied in order: the same cases and report on any thread count.
    let mut jobs = Vec::new();
    for case in 0..CASES {
        let class = &CLASSES[case % CLASSES.len()];
        let (base, text, lines) = &bases[(case / CLASSES.len()) % bases.len()];
        let Some(mutated) = class.apply(&mut rng, text, lines) else {
            continue;
        };
        jobs.push((case, class, *base, *text, mutated));
    }
    let outcomes: Vec<_> = jobs
        .par_iter()
        .map(|(.., mutated)| catch_unwind(AssertUnwindSafe(|| run_case(mutated))))
        .collect();
    for ((case, class, base, text, mutated), outcome) in jobs.iter().zip(outcomes) {
        let t = tally.entry(class.name).or_default();
        t.cases += 1;
        let what = format!(
            "case {case} ({}, from {base}: {})",
            class.name,
            first_change(text, mutated)
        );
        match outcome {
            Err(_) => failures.push(format!("{what}: panicked on\n{mutated}")),
            Ok(o) => {
                t.accepted += o.accepted as usize;
                t.errors += o.errors.len();
                if o.accepted && class.must_reject {
                    failures.push(format!("{what}: accepted a must-reject file\n{mutated}"));
                }
                if !o.non_finite.is_empty() {
                    failures.push(format!(
                        "{what}: non-finite {:?} in\n{mutated}",
                        o.non_finite
                    ));
                }
                for e in o.errors {
                    let kind: String = e.chars().take_while(|c| !c.is_ascii_digit()).collect();
                    let entry = error_kinds.entry(kind).or_insert((0, Vec::new()));
                    entry.0 += 1;
                    entry.1.push(what.clone());
                }
            }
        }
    }
    let elapsed = started.elapsed().as_secs_f64();
    let total: usize = tally.values().map(|t| t.cases).sum();
    println!("{total} cases in {elapsed:.1} s (seed {SEED:#x})");
    println!(
        "{:<40} {:>6} {:>9} {:>7}",
        "class", "cases", "accepted", "errors"
    );
    for c in CLASSES {
        let t = &tally[c.name];
        let mark = if c.must_reject { " (must reject)" } else { "" };
        println!(
            "{:<40} {:>6} {:>9} {:>7}{mark}",
            c.name, t.cases, t.accepted, t.errors
        );
    }
    for (kind, (n, cases)) in &error_kinds {
        println!("error {n} x `{kind}...`:");
        for c in cases.iter().take(12) {
            println!("    {c}");
        }
    }
    assert!(total >= 3000, "only {total} cases");
    // Every class ran its share (round robin), and some files of each accepted class parsed
    // and went through place and simulate.
    for c in CLASSES {
        let t = &tally[c.name];
        assert!(
            t.cases >= total / CLASSES.len() - 1,
            "{}: {} cases",
            c.name,
            t.cases
        );
        assert!(
            c.must_reject || t.accepted > 0,
            "{}: nothing parsed",
            c.name
        );
    }
    let headlines: Vec<&str> = failures.iter().filter_map(|f| f.lines().next()).collect();
    assert!(
        failures.is_empty(),
        "{} failures:\n{}\nthe first in full:\n{}",
        failures.len(),
        headlines.join("\n"),
        failures[0]
    );
}
