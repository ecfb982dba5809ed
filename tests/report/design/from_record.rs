//! `report --from DESIGN.json`: the report of a design record equals the report that made it
//! (the record's answer as it is, the exhibits recomputed for its configuration); a record of
//! another problem file is refused before any work.

use super::fixtures::problems_dir;
use crate::common::{cli, stderr, stdout};

#[test]
fn the_report_of_a_design_record_equals_the_report_that_made_it() {
    let dir = tempfile::tempdir().unwrap();
    let problem = problems_dir().join("kim2020-naca0018.toml");
    let problem = problem.to_str().unwrap();
    let design = cli(&["design", problem, "--json"]);
    assert_eq!(design.status.code(), Some(0), "{}", stderr(&design));
    let record = dir.path().join("design.json");
    std::fs::write(&record, stdout(&design)).unwrap();
    let out = dir.path().join("r");
    let run = cli(&[
        "report",
        problem,
        "--from",
        record.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_eq!(run.status.code(), Some(0), "{}", stderr(&run));
    let fresh = crate::fresh::kim2020_naca0018();
    for f in [
        "report.md",
        "report.html",
        "summary.json",
        "figures/region_map.svg",
    ] {
        assert_eq!(
            std::fs::read(out.join(f)).unwrap(),
            std::fs::read(fresh.dir.join(f)).unwrap(),
            "{f} differs from the report that ran the design"
        );
    }
    // A report's summary.json is a record too.
    let again = dir.path().join("r2");
    let run = cli(&[
        "report",
        problem,
        "--from",
        fresh.dir.join("summary.json").to_str().unwrap(),
        "--out",
        again.to_str().unwrap(),
    ]);
    assert_eq!(run.status.code(), Some(0), "{}", stderr(&run));
    assert_eq!(
        std::fs::read(again.join("report.md")).unwrap(),
        std::fs::read(fresh.dir.join("report.md")).unwrap()
    );
}

#[test]
fn a_design_record_of_another_problem_or_with_a_seed_is_refused() {
    let dir = tempfile::tempdir().unwrap();
    let fresh = crate::fresh::kim2020_naca0018();
    let record = fresh.dir.join("summary.json");
    let out = dir.path().join("r");
    // The built-in kim2020 is not the file the record was made from.
    let run = cli(&[
        "report",
        "--from",
        record.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_eq!(run.status.code(), Some(2), "{}", stderr(&run));
    assert!(
        stderr(&run).contains("made from another problem file"),
        "{}",
        stderr(&run)
    );
    assert!(!out.exists(), "nothing written");
    let run = cli(&[
        "report",
        "--from",
        record.to_str().unwrap(),
        "--seed",
        "3",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_eq!(run.status.code(), Some(2), "{}", stderr(&run));
    assert!(stderr(&run).contains("--seed"), "{}", stderr(&run));
    // Not a record at all.
    let junk = dir.path().join("junk.json");
    std::fs::write(&junk, "{\"x\": 1}").unwrap();
    let run = cli(&[
        "report",
        "--from",
        junk.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_eq!(run.status.code(), Some(2), "{}", stderr(&run));
    assert!(stderr(&run).contains("--from"), "{}", stderr(&run));
    assert!(!out.exists(), "nothing written");
}
