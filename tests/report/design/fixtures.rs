//! The designs these tests check: kim2020's and kim2020-naca0018's read from the fresh
//! reports' `summary.json` (the report renders the design it ran; JSON keeps every f64 exactly)
//! and two small kim2020 variants asking for heading stability (about 1 CPU-s each, made
//! in-process once per run, `OnceLock`), each with the problem file `written_design` makes of
//! it and that file parsed. Helpers to add runs to a
//! written file in its own TOML and to read a verdict's scenario name.

use std::path::{Path, PathBuf};
use std::sync::OnceLock;

use towfish_opt::design::{DesignOptions, DesignRecord, RequirementKind, Verdict, design};
use towfish_opt::model::{Actuator, ActuatorVariant, TuningSpec};
use towfish_opt::problem::{KIM2020_TOML, Problem, parse_at};
use towfish_opt::tuning::Silent;

/// A design and the problem file it wrote.
pub struct Made {
    pub record: DesignRecord,
    /// `written_design(text, &record, None)`.
    pub written: String,
    /// `written`, parsed.
    pub problem: Problem,
}

/// The problems directory (foil tables are looked up from it).
pub fn problems_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("problems")
}

/// Design `text` (a file of problems/) with the CLI's defaults and write the design into it.
pub fn make(text: &str, name: &str) -> Made {
    let base = problems_dir();
    let p = parse_at(text, name, Some(&base)).expect("the problem parses");
    let d = design(&p, text, &DesignOptions::default(), &Silent).expect("design runs");
    let written = towfish_opt::design::written_design(text, &d.record, None)
        .expect("the design writes into the file");
    let problem =
        parse_at(&written, "written design", Some(&base)).expect("the written file parses");
    Made {
        record: d.record,
        written,
        problem,
    }
}

/// The design in a fresh report's `summary.json`, with the problem file `text` written from it.
fn of_report(fresh: &crate::fresh::Fresh, text: &str) -> Made {
    let summary: serde_json::Value = serde_json::from_str(
        &std::fs::read_to_string(fresh.dir.join("summary.json")).expect("summary.json"),
    )
    .expect("summary.json parses");
    let record: DesignRecord =
        serde_json::from_value(summary["design"].clone()).expect("the design record reads back");
    let base = problems_dir();
    let written = towfish_opt::design::written_design(text, &record, None)
        .expect("the design writes into the file");
    let problem =
        parse_at(&written, "written design", Some(&base)).expect("the written file parses");
    Made {
        record,
        written,
        problem,
    }
}

/// The built-in kim2020's design: the fresh report's.
pub fn kim2020() -> &'static Made {
    static M: OnceLock<Made> = OnceLock::new();
    M.get_or_init(|| of_report(crate::fresh::kim2020(), KIM2020_TOML))
}

/// problems/kim2020-naca0018.toml's text.
pub fn naca0018_text() -> String {
    std::fs::read_to_string(problems_dir().join("kim2020-naca0018.toml")).expect("read naca0018")
}

/// problems/kim2020-naca0018.toml's design: the fresh report's.
pub fn naca0018() -> &'static Made {
    static M: OnceLock<Made> = OnceLock::new();
    M.get_or_init(|| of_report(crate::fresh::kim2020_naca0018(), &naca0018_text()))
}

/// The design the library makes in-process of `text` (a problem of problems/) equals what
/// [`of_report`] read: checked on the cheap naca0018.
pub fn naca0018_in_process() -> DesignRecord {
    let base = problems_dir();
    let text = naca0018_text();
    let p = parse_at(&text, "kim2020-naca0018.toml", Some(&base)).expect("the problem parses");
    design(&p, &text, &DesignOptions::default(), &Silent)
        .expect("design runs")
        .record
}

/// kim2020's file with `[requirements]` replaced by `requirements` (TOML lines), the pitch
/// and roll swarms cut to 4 particles for 2 iterations and 3 polish steps, and then each of
/// `edits` (from, to) made once.
pub fn small_kim2020(requirements: &str, edits: &[(&str, &str)]) -> String {
    // [requirements] is kim2020's last table.
    let start = KIM2020_TOML
        .find("\n[requirements]\n")
        .expect("[requirements]");
    let mut text = format!("{}\n[requirements]\n{requirements}", &KIM2020_TOML[..start]);
    let swarms = [
        ("particles = 24\n", "particles = 4\n"),
        ("iterations = 25\n", "iterations = 2\n"),
        ("polish_iterations = 40\n", "polish_iterations = 3\n"),
    ];
    for (from, to) in swarms.iter().chain(edits) {
        assert!(text.contains(from), "kim2020 has {from:?}");
        text = text.replacen(from, to, 1);
    }
    text
}

/// The roll tune's roll-mode-only gains of kim2020's report (Roll section, case (b)): they
/// damp the roll mode but leave a slow heading mode unstable (max Re λ +0.0041 1/s there).
pub const ROLL_MODE_ONLY_GAINS: [f64; 3] = [1.6656, 0.4908, 19.9987];

/// [`small_kim2020`] asking for `heading_stable = true` and settling within 30 s (the small
/// swarm's gains settle kim2020's ±50 N·m steps in about 3 s, so no dynamic map is searched),
/// with `roll` written into `[controller]` (`roll_kp`, …). `[tuning] roll` stays off: the
/// pipeline keeps the file's roll gains. About 1 CPU-s a design.
fn heading_variant(roll: Option<[f64; 3]>) -> Made {
    let mut text = small_kim2020("heading_stable = true\nsettling_s = 30.0\n", &[]);
    if let Some(g) = roll {
        let edits = [
            ("controller", "roll_kp", Some(g[0])),
            ("controller", "roll_kd", Some(g[1])),
            ("controller", "roll_ki", Some(g[2])),
        ];
        text = towfish_opt::problem::with_values(&text, &edits, None).expect("roll gains");
    }
    make(&text, "kim2020 heading variant")
}

/// The heading variant with [`ROLL_MODE_ONLY_GAINS`].
pub fn with_roll_gains() -> &'static Made {
    static M: OnceLock<Made> = OnceLock::new();
    M.get_or_init(|| heading_variant(Some(ROLL_MODE_ONLY_GAINS)))
}

/// The heading variant without roll control.
pub fn without_roll_control() -> &'static Made {
    static M: OnceLock<Made> = OnceLock::new();
    M.get_or_init(|| heading_variant(None))
}

/// The verdicts of `kind` in `r`.
pub fn verdicts(r: &DesignRecord, kind: RequirementKind) -> Vec<&Verdict> {
    r.verdicts
        .iter()
        .filter(|v| v.requirement == kind)
        .collect()
}

/// The one verdict of `kind` in `r`.
#[track_caller]
pub fn the(r: &DesignRecord, kind: RequirementKind) -> &Verdict {
    let v = verdicts(r, kind);
    assert_eq!(v.len(), 1, "one {kind:?} verdict in {:?}", r.verdicts);
    v[0]
}

/// A float as TOML (always with a decimal point; Rust's shortest round-trip digits).
pub fn num(x: f64) -> String {
    let s = format!("{x}");
    if s.contains('.') || s.contains('e') || s.contains("inf") || s.contains("NaN") {
        s
    } else {
        format!("{s}.0")
    }
}

/// A scenario's `actuator = { … }` in the file's units (deg/s).
pub fn actuator_toml(a: &Actuator) -> String {
    let mut keys = Vec::new();
    if let Some(t) = a.time_constant {
        keys.push(format!("time_constant_s = {}", num(t)));
    }
    if let Some(r) = a.rate_limit {
        keys.push(format!("rate_limit_degps = {}", num(r.to_degrees())));
    }
    format!("{{ {} }}", keys.join(", "))
}

/// `text` with `blocks` (TOML tables) appended, parsed.
pub fn with_blocks(text: &str, blocks: &[String]) -> Problem {
    let mut t = text.to_string();
    for b in blocks {
        t.push('\n');
        t.push_str(b);
    }
    parse_at(&t, "written design with runs", Some(&problems_dir()))
        .unwrap_or_else(|e| panic!("the written file with the runs parses: {e}"))
}

/// The tuning set's actuator `name`.
#[track_caller]
pub fn variant<'a>(spec: &'a TuningSpec, name: &str) -> &'a ActuatorVariant {
    spec.actuators
        .iter()
        .find(|v| v.name == name)
        .unwrap_or_else(|| panic!("no tuning actuator {name:?}"))
}

/// A tuning-set scenario name `design/condition/X/actuator` (X a disturbance or a sea state)
/// split into (condition, X, actuator); a trailing ` seed N` is cut.
#[track_caller]
pub fn split_name(name: &str) -> (String, String, String) {
    let name = name.split(" seed ").next().unwrap_or(name);
    let parts: Vec<&str> = name.split('/').collect();
    assert_eq!(parts.len(), 4, "scenario name {name:?}");
    assert_eq!(
        parts[0], "design",
        "the design's scenarios are named design/…"
    );
    (parts[1].into(), parts[2].into(), parts[3].into())
}

/// |a − b| ≤ tol·max(1, |b|), with a message.
#[track_caller]
pub fn assert_rel(what: &str, got: f64, want: f64, tol: f64) {
    assert!(
        (got - want).abs() <= tol * want.abs().max(1.0),
        "{what}: re-evaluated {got}, verdict {want} (tolerance {tol} relative)"
    );
}
