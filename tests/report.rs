//! `towfish-opt report`: the committed results/kim2020 are what the code produces now, the
//! report is self-contained, and a failed or refused run leaves the previous report intact.

mod common;
use common::*;
use serde_json::Value;

/// Every number in `want` equals the one at the same place in `got` (relative 1e-7, absolute
/// 1e-9); every string and key matches except the tool version.
fn same_numbers(path: &str, got: &Value, want: &Value, diffs: &mut Vec<String>) {
    match (got, want) {
        (Value::Number(a), Value::Number(b)) => {
            let (a, b) = (a.as_f64().unwrap(), b.as_f64().unwrap());
            if (a - b).abs() > 1e-9 + 1e-7 * b.abs() {
                diffs.push(format!("{path}: now {a}, committed {b}"));
            }
        }
        (Value::Object(a), Value::Object(b)) => {
            for (k, vb) in b {
                if k == "tool_version" {
                    continue;
                }
                match a.get(k) {
                    Some(va) => same_numbers(&format!("{path}.{k}"), va, vb, diffs),
                    None => diffs.push(format!("{path}.{k}: missing now")),
                }
            }
            for k in a.keys().filter(|k| !b.contains_key(*k)) {
                diffs.push(format!("{path}.{k}: new, not in the committed summary"));
            }
        }
        (Value::Array(a), Value::Array(b)) => {
            if a.len() != b.len() {
                diffs.push(format!(
                    "{path}: {} entries now, {} committed",
                    a.len(),
                    b.len()
                ));
            }
            for (i, (x, y)) in a.iter().zip(b).enumerate() {
                same_numbers(&format!("{path}[{i}]"), x, y, diffs);
            }
        }
        (a, b) if a != b => diffs.push(format!("{path}: now {a}, committed {b}")),
        _ => {}
    }
}

fn committed(file: &str) -> String {
    let path = format!("{}/results/kim2020/{file}", env!("CARGO_MANIFEST_DIR"));
    std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{path}: {e}"))
}

#[test]
fn committed_kim2020_results_are_not_stale() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("kim2020");
    let run = cli(&["report", "--out", out.to_str().unwrap()]);
    assert_eq!(run.status.code(), Some(0), "{}", stderr(&run));
    let now: Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).unwrap()).unwrap();
    let then: Value = serde_json::from_str(&committed("summary.json")).unwrap();
    let mut diffs = Vec::new();
    same_numbers("summary", &now, &then, &mut diffs);
    assert!(
        diffs.is_empty(),
        "results/kim2020 is stale; regenerate it with `cargo run --release -- report`:\n{}",
        diffs.join("\n")
    );
    // The paper's scenarios with the tuned gains: 11 of 13 settle, (f) + 50 N·m cannot.
    let tuned = now["scenarios_tuned"].as_array().unwrap();
    assert_eq!(
        tuned.len(),
        13,
        "every scenario on the file's controller (c_actuator has its own)"
    );
    let settled: Vec<&str> = tuned
        .iter()
        .filter(|r| !r["metrics"]["settling_time_s"].is_null())
        .map(|r| r["name"].as_str().unwrap())
        .collect();
    assert_eq!(settled.len(), 11, "{settled:?}");
    assert!(!settled.contains(&"f_dist50") && !settled.contains(&"f_dist50_long"));
    let f = tuned.iter().find(|r| r["name"] == "f_dist50_long").unwrap();
    assert!(
        (f["metrics"]["final_pitch_deg"].as_f64().unwrap() - 1.985).abs() < 1e-3,
        "no gains move (f) off 1.985 deg"
    );
    // The rendered report too, byte for byte: output is deterministic, so any change in a
    // table, a sentence or a figure shows here.
    for file in ["report.md", "report.html"] {
        assert!(
            std::fs::read_to_string(out.join(file)).unwrap() == committed(file),
            "results/kim2020/{file} is stale; regenerate it with `cargo run --release -- report`"
        );
    }
    for entry in std::fs::read_dir(out.join("figures")).unwrap() {
        let name = entry.unwrap().file_name().to_string_lossy().into_owned();
        let now = std::fs::read_to_string(out.join("figures").join(&name)).unwrap();
        assert!(
            now == committed(&format!("figures/{name}")),
            "results/kim2020/figures/{name} is stale"
        );
    }
    // Key numbers of MODEL.md section 7 are in the committed report as written.
    let md = committed("report.md");
    for needle in [
        "323.136",
        "[-0.12250, 0.14128]",
        "[-0.11773, 0.10209]",
        "311.84",
        "-17.46",
        "1.9848",
    ] {
        assert!(md.contains(needle), "report.md lacks {needle}");
    }
    // The same figures, same names.
    let figs = |d: &std::path::Path| {
        let mut v: Vec<String> = std::fs::read_dir(d.join("figures"))
            .unwrap()
            .map(|e| e.unwrap().file_name().to_string_lossy().into())
            .collect();
        v.sort();
        v
    };
    assert_eq!(
        figs(&out),
        figs(&std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("results/kim2020"))
    );
}

#[test]
fn html_is_self_contained_and_md_links_its_figures() {
    let html = committed("report.html");
    assert!(html.starts_with("<!DOCTYPE html>"));
    assert!(
        !html.contains("src=\"http") && !html.contains("href=\"http") && !html.contains("<link"),
        "no external assets"
    );
    let md = committed("report.md");
    let figures: Vec<&str> = md.lines().filter(|l| l.starts_with("![Figure")).collect();
    assert_eq!(
        html.matches("<svg").count(),
        figures.len(),
        "every figure inline in the HTML"
    );
    assert!(
        figures.len() >= 7,
        "region map, scenario figures, tuning response and convergence"
    );
    for l in figures {
        let file = l.split("](").nth(1).unwrap().trim_end_matches(')');
        let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("results/kim2020")
            .join(file);
        assert!(path.exists(), "{file} is beside report.md");
        let svg = std::fs::read_to_string(&path).unwrap();
        assert!(
            svg.contains("[m]") || svg.contains("[deg]") || svg.contains("[s]"),
            "{file}: axis labels with units"
        );
    }
    for caption in md.lines().filter(|l| l.starts_with("*Figure")) {
        assert!(
            caption.len() > 80,
            "a caption that says what to look at: {caption}"
        );
    }
}

/// A user's file `name` in a fresh directory; `report --out` at `out(dir, file)` must exit 2
/// with `needle` in the message and leave the file as it was, with no report beside it.
#[track_caller]
fn refused_out(
    name: &str,
    out: impl Fn(&std::path::Path, &std::path::Path) -> std::path::PathBuf,
    needle: &str,
) {
    let dir = tempfile::tempdir().unwrap();
    let mine = dir.path().join(name);
    std::fs::write(&mine, "mine").unwrap();
    let run = cli(&["report", "--out", out(dir.path(), &mine).to_str().unwrap()]);
    assert_eq!(run.status.code(), Some(2), "{}", stderr(&run));
    assert!(stderr(&run).contains(needle), "{}", stderr(&run));
    assert_eq!(std::fs::read_to_string(&mine).unwrap(), "mine");
    assert_eq!(
        std::fs::read_dir(dir.path()).unwrap().count(),
        1,
        "nothing written beside it"
    );
}

#[test]
fn a_directory_with_foreign_files_is_refused_and_left_alone() {
    refused_out("notes.txt", |dir, _| dir.to_path_buf(), "notes.txt");
}

#[test]
fn a_failed_run_leaves_the_previous_report_intact() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("r");
    assert_eq!(
        cli(&["report", "--out", out.to_str().unwrap()])
            .status
            .code(),
        Some(0)
    );
    let before = std::fs::read(out.join("summary.json")).unwrap();
    // A scenario that cannot start from trim (r_cx = 0.2 m is beyond r_cx,max) fails the run
    // after the placement ran.
    let text = format!(
        "{}\n[[scenario]]\nname = \"beyond\"\npoint_x_m = 0.2\ninitial = \"trim\"\n",
        towfish_opt::problem::KIM2020_TOML
    );
    let (_d, path) = temp_problem(&text);
    let run = cli(&[
        "report",
        path.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_eq!(run.status.code(), Some(1), "{}", stderr(&run));
    assert!(stderr(&run).contains("trim infeasible"), "{}", stderr(&run));
    assert!(
        std::fs::read(out.join("summary.json")).unwrap() == before,
        "previous report intact"
    );
    let leftovers: Vec<_> = std::fs::read_dir(dir.path())
        .unwrap()
        .map(|e| e.unwrap().file_name())
        .collect();
    assert_eq!(
        leftovers.len(),
        1,
        "no temporary directories left: {leftovers:?}"
    );
}

#[test]
fn the_report_is_the_same_whatever_the_thread_count() {
    let dir = tempfile::tempdir().unwrap();
    let (a, b) = (dir.path().join("a"), dir.path().join("b"));
    assert_eq!(
        cli(&["report", "--threads", "1", "--out", a.to_str().unwrap()])
            .status
            .code(),
        Some(0)
    );
    assert_eq!(
        cli(&["report", "--threads", "2", "--out", b.to_str().unwrap()])
            .status
            .code(),
        Some(0)
    );
    for f in ["report.md", "report.html", "summary.json"] {
        assert_eq!(
            std::fs::read(a.join(f)).unwrap(),
            std::fs::read(b.join(f)).unwrap(),
            "{f}"
        );
    }
}

#[test]
fn report_exits_1_and_still_writes_when_the_design_misses_its_requirements() {
    // A 200 N·m requirement cannot be met at 1.2 m/s: the placement is below it.
    let text = kim2020_edited("required_margin_nm = 50.0", "required_margin_nm = 200.0");
    let (_d, path) = temp_problem(&text);
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("r");
    let run = cli(&[
        "report",
        path.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_eq!(run.status.code(), Some(1), "{}", stderr(&run));
    let md = std::fs::read_to_string(out.join("report.md")).unwrap();
    assert!(
        md.contains("not all with the required 200 N·m"),
        "the report says why"
    );
    // Elevators too small to hold a disturbance the tuning asks for: the tuning is refused, the
    // rest of the report written.
    let text = kim2020_edited("area_m2 = 0.025", "area_m2 = 0.005");
    let (_d2, path) = temp_problem(&text);
    let out2 = dir.path().join("r2");
    let run = cli(&[
        "report",
        path.to_str().unwrap(),
        "--out",
        out2.to_str().unwrap(),
    ]);
    assert_eq!(run.status.code(), Some(1), "{}", stderr(&run));
    let md = std::fs::read_to_string(out2.join("report.md")).unwrap();
    assert!(
        md.contains("**Not tuned.**") && md.contains("statically infeasible"),
        "tuning refusal reported"
    );
    assert!(
        md.contains("cannot hold"),
        "placement verdict names what cannot be held"
    );
}

#[test]
fn out_naming_a_file_is_bad_input() {
    refused_out(
        "report.html",
        |_, file| file.to_path_buf(),
        "is not a directory",
    );
}

#[test]
fn out_holding_the_problem_file_or_being_it_is_refused_before_any_work() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("r");
    std::fs::create_dir_all(out.join("figures")).unwrap();
    // Deep inside (`figures/` alone would pass the foreign-file check).
    let input = out.join("figures").join("problem.toml");
    std::fs::write(&input, towfish_opt::problem::KIM2020_TOML).unwrap();
    let link = dir.path().join("r-link");
    std::os::unix::fs::symlink(&out, &link).unwrap();
    for (target, needle) in [
        (&out, "contains the problem file"),
        (&link, "contains the problem file"),
        (&input, "is the problem file"),
    ] {
        let run = cli(&[
            "report",
            input.to_str().unwrap(),
            "--out",
            target.to_str().unwrap(),
        ]);
        assert_eq!(run.status.code(), Some(2), "{}", stderr(&run));
        assert!(
            stderr(&run).contains(&format!("--out {}: {needle}", target.display())),
            "{}",
            stderr(&run)
        );
        assert!(stdout(&run).is_empty());
        assert_eq!(
            std::fs::read_to_string(&input).unwrap(),
            towfish_opt::problem::KIM2020_TOML
        );
    }
    // Without PROBLEM, the built-in problem's source directory.
    let problems = std::path::Path::new(towfish_opt::paths::BUILTIN_PROBLEM_SOURCE)
        .parent()
        .unwrap();
    let run = cli(&["report", "--out", problems.to_str().unwrap()]);
    assert_eq!(run.status.code(), Some(2), "{}", stderr(&run));
    assert!(
        stderr(&run).contains("contains the built-in problem's source file"),
        "{}",
        stderr(&run)
    );
}

#[test]
fn a_foreign_directory_is_refused_before_the_report_is_computed() {
    // Refused at once, not after placement, scenarios and tuning: a problem whose scenario
    // cannot start would fail the run (exit 1) if the work came first.
    let text = format!(
        "{}\n[[scenario]]\nname = \"beyond\"\npoint_x_m = 0.2\ninitial = \"trim\"\n",
        towfish_opt::problem::KIM2020_TOML
    );
    let (_d, path) = temp_problem(&text);
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(dir.path().join("notes.txt"), "mine").unwrap();
    let run = cli(&[
        "report",
        path.to_str().unwrap(),
        "--out",
        dir.path().to_str().unwrap(),
    ]);
    assert_eq!(run.status.code(), Some(2), "{}", stderr(&run));
    assert!(
        stderr(&run).contains("which a report does not write"),
        "{}",
        stderr(&run)
    );
}

#[test]
fn every_shared_table_has_as_many_cells_as_header_columns() {
    use towfish_opt::report::tables::*;
    let p = kim2020();
    let placed = towfish_opt::analysis::place(&p, None).unwrap();
    let opts = towfish_opt::analysis::RunOptions {
        band: p.simulation.band,
        sample_interval: None,
        integrator: Default::default(),
    };
    let runs: Vec<_> = towfish_opt::analysis::run_scenarios(&p, &p.scenarios[..2], &opts)
        .into_iter()
        .map(|r| r.unwrap())
        .collect();
    for t in [
        limits_table(&placed),
        case_table(&placed),
        margins_table(&placed.max_margin),
        area_table(&placed),
        scenarios_table(&runs),
    ] {
        assert!(!t.rows.is_empty());
        for r in &t.rows {
            assert_eq!(r.len(), t.header.len(), "{:?}", t.header);
        }
    }
}
