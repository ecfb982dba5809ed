//! `design --json` and `--write-design FILE` through the CLI: the record, the written file (it
//! parses and `design` on it gives the same verdicts; kim2020-naca0018, about 2 CPU-s a run),
//! and the refusals before any work (timed on kim2020, whose design takes about a minute).

use towfish_opt::design::{DesignRecord, RequirementKind};
use towfish_opt::problem::{KIM2020_TOML, parse_at};

use super::fixtures::{naca0018, problems_dir};
use crate::common::{cli, stderr, stdout};

fn record_of(o: &std::process::Output) -> DesignRecord {
    serde_json::from_str(&stdout(o)).unwrap_or_else(|e| panic!("--json is the record: {e}"))
}

/// (requirement, quantity, pass) of each verdict, in order.
fn pass_list(r: &DesignRecord) -> Vec<(RequirementKind, String, bool)> {
    r.verdicts
        .iter()
        .map(|v| (v.requirement, v.quantity.clone(), v.pass))
        .collect()
}

#[test]
fn naca0018_written_design_parses_and_designs_to_the_same_verdicts() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("design.toml");
    let problem = problems_dir().join("kim2020-naca0018.toml");
    let run = cli(&[
        "design",
        problem.to_str().unwrap(),
        "--json",
        "--write-design",
        out.to_str().unwrap(),
    ]);
    assert_eq!(run.status.code(), Some(0), "{}", stderr(&run));
    let r = record_of(&run);
    assert!(r.meets_requirements);
    assert_eq!(r.meets_requirements, r.verdicts.iter().all(|v| v.pass));
    assert_eq!(r.problem, "kim2020-naca0018");
    // The CLI's record is the library's (the same pipeline, whatever the thread count).
    let lib = naca0018();
    assert_eq!(pass_list(&r), pass_list(&lib.record));
    assert_eq!(
        r.configuration.elevator_area_m2,
        lib.record.configuration.elevator_area_m2
    );
    // The written file is `written_design` of the record, and parses where it was written.
    let written = std::fs::read_to_string(&out).expect("the file was written");
    assert_eq!(
        written, lib.written,
        "the CLI wrote what written_design makes"
    );
    let p = parse_at(&written, "design.toml", Some(dir.path())).expect("the written file parses");
    assert!(
        (p.elevators.area - 0.055).abs() < 1e-12,
        "{}",
        p.elevators.area
    );
    assert!((p.tow.r_cx - r.configuration.point_x_m).abs() < 1e-12);
    assert!((p.controller.kp - r.configuration.gains.kp).abs() < 1e-9);
    // `design` on the written file: no resizing left to do, the same verdicts pass.
    let again = cli(&["design", out.to_str().unwrap(), "--json"]);
    assert_eq!(again.status.code(), Some(0), "{}", stderr(&again));
    let r2 = record_of(&again);
    assert_eq!(pass_list(&r2), pass_list(&r));
    assert_eq!(r2.configuration.elevator_area_m2, 0.055);
    assert_eq!(
        r2.configuration.file_elevator_area_m2, 0.055,
        "the written elevators hold the margin as they are"
    );
}

#[test]
fn write_design_onto_the_problem_file_is_refused_before_any_work() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("problem.toml");
    std::fs::write(&path, KIM2020_TOML).unwrap();
    let p = path.to_str().unwrap();
    let run = cli(&["design", p, "--write-design", p]);
    assert_eq!(run.status.code(), Some(2), "{}", stderr(&run));
    assert!(
        stderr(&run).contains("refusing to overwrite an input"),
        "{}",
        stderr(&run)
    );
    assert!(
        stdout(&run).is_empty(),
        "no design printed: {}",
        stdout(&run)
    );
    assert_eq!(
        std::fs::read_to_string(&path).unwrap(),
        KIM2020_TOML,
        "the input is untouched"
    );
}

#[test]
fn write_design_into_a_missing_directory_is_refused_before_any_work() {
    let dir = tempfile::tempdir().unwrap();
    let missing = dir.path().join("missing");
    let out = missing.join("design.toml");
    let run = cli(&["design", "--write-design", out.to_str().unwrap()]);
    assert_eq!(run.status.code(), Some(2), "{}", stderr(&run));
    assert!(stderr(&run).contains("--write-design"), "{}", stderr(&run));
    assert!(
        stderr(&run).contains("its directory does not exist"),
        "{}",
        stderr(&run)
    );
    assert!(
        stdout(&run).is_empty(),
        "no design printed: {}",
        stdout(&run)
    );
    assert!(!missing.exists(), "nothing written");
}

#[test]
fn the_reports_design_record_is_the_design_the_library_makes() {
    // The report renders the design it ran: its summary.json's record, read back, equals the
    // pipeline's own in-process record field by field (every f64 to the bit).
    assert_eq!(naca0018().record, super::fixtures::naca0018_in_process());
}
