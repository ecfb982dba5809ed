//! `towfish-opt report`: the committed results/kim2020 and results/kim2020-naca0018 are what
//! the code produces now, the report is self-contained, a foil table gets its comparison with
//! the paper's linear foil, and a failed or refused run leaves the previous report intact.

use crate::common;
use crate::fresh::{self, Fresh};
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

/// A file of the committed report results/`dir`.
fn committed_in(dir: &str, file: &str) -> String {
    let path = format!("{}/results/{dir}/{file}", env!("CARGO_MANIFEST_DIR"));
    std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{path}: {e}"))
}

fn committed(file: &str) -> String {
    committed_in("kim2020", file)
}

/// Checks the report of `problem` (a path relative to the crate; the built-in problem when
/// `None`) made now, `fresh`, against the committed results/`dir`: exit code `code`, summary.json number by number, report.md, report.html, the CSVs
/// and every figure byte for byte (output is deterministic, so any change in a table, a sentence or a
/// figure shows here), and the same figure names. Returns the fresh summary.
fn assert_committed_report_is_fresh(
    fresh: &Fresh,
    problem: Option<&str>,
    dir: &str,
    code: i32,
) -> Value {
    let regenerate = match problem {
        None => "cargo run --release -- report".to_string(),
        Some(p) => format!("cargo run --release -- report {p}"),
    };
    let (out, run) = (&fresh.dir, &fresh.run);
    assert_eq!(run.status.code(), Some(code), "{}", stderr(run));
    let now: Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).unwrap()).unwrap();
    let then: Value = serde_json::from_str(&committed_in(dir, "summary.json")).unwrap();
    let mut diffs = Vec::new();
    same_numbers("summary", &now, &then, &mut diffs);
    assert!(
        diffs.is_empty(),
        "results/{dir} is stale; regenerate it with `{regenerate}`:\n{}",
        diffs.join("\n")
    );
    for file in [
        "report.md",
        "report.html",
        "design_map.csv",
        "roll_response.csv",
    ] {
        assert!(
            std::fs::read_to_string(out.join(file)).unwrap() == committed_in(dir, file),
            "results/{dir}/{file} is stale; regenerate it with `{regenerate}`"
        );
    }
    for entry in std::fs::read_dir(out.join("figures")).unwrap() {
        let name = entry.unwrap().file_name().to_string_lossy().into_owned();
        let now = std::fs::read_to_string(out.join("figures").join(&name)).unwrap();
        assert!(
            now == committed_in(dir, &format!("figures/{name}")),
            "results/{dir}/figures/{name} is stale; regenerate it with `{regenerate}`"
        );
    }
    let figs = |d: &std::path::Path| {
        let mut v: Vec<String> = std::fs::read_dir(d.join("figures"))
            .unwrap()
            .map(|e| e.unwrap().file_name().to_string_lossy().into())
            .collect();
        v.sort();
        v
    };
    let results = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("results")
        .join(dir);
    assert_eq!(figs(out), figs(&results), "the same figures, same names");
    now
}

#[test]
fn committed_kim2020_results_are_not_stale() {
    // kim2020 misses its requirements (exit 1: settling, pitch RMS, heel; issue 26 is the
    // actuator-aware sea tune that would change that).
    let now = assert_committed_report_is_fresh(fresh::kim2020(), None, "kim2020", 1);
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
    // The paper's linear foil has no foil comparison.
    assert!(
        !md.contains("Paper's linear foil vs"),
        "kim2020 has no foil section"
    );
}

#[test]
fn committed_kim2020_naca0018_results_are_not_stale() {
    // Exit 0: the envelope is infeasible with the file's elevators (the static and foil
    // sections say so, on the file's elevators), and the design resizes them to 0.055 m².
    assert_committed_report_is_fresh(
        fresh::kim2020_naca0018(),
        Some("problems/kim2020-naca0018.toml"),
        "kim2020-naca0018",
        0,
    );
    let md = committed_in("kim2020-naca0018", "report.md");
    let at = |h: &str| md.find(h).unwrap_or_else(|| panic!("report.md lacks {h}"));
    let foil = at("\n## Paper's linear foil vs NACA 0018\n");
    assert!(
        at("\n### Smallest elevator\n") < foil && foil < at("\n## Closed-loop scenarios\n"),
        "the foil section comes after the static sections, before the scenarios"
    );
    for needle in [
        "figures/foil_coefficients.svg",
        "figures/foil_region_map.svg",
        "C_Lδ = 0.11/deg and C_Dδ = 0.065/deg",
        "keep 22–25 % of the linear model's capacity",
        "best worst-case margin -3.77 N·m",
        "elevators of 0.0541 m² each (2.16×) restore 50 N·m",
    ] {
        assert!(
            md[foil..].contains(needle),
            "the foil section lacks {needle:?}"
        );
    }
}

#[test]
fn foil_capacity_table_gives_model_section_8_numbers() {
    use towfish_opt::report::foil::{foil_section_title, paper_linear_problem};
    use towfish_opt::report::tables::foil_capacity_table;
    let p = kim2020_naca0018();
    assert_eq!(
        foil_section_title(&p).as_deref(),
        Some("Paper's linear foil vs NACA 0018")
    );
    assert_eq!(
        foil_section_title(&kim2020()),
        None,
        "the linear foil has no section"
    );
    let table = towfish_opt::analysis::place(&p, None).unwrap();
    let linear = towfish_opt::analysis::place(&paper_linear_problem(&p), None).unwrap();
    let t = foil_capacity_table(&table, &linear);
    let col = |name: &str| t.header().iter().position(|h| h == name).unwrap();
    let (u, lin, tab, stall) = (
        col("u [m/s]"),
        col("linear M_e,max [N·m]"),
        col("table M_e,max [N·m]"),
        col("α_s [deg]"),
    );
    // MODEL.md section 8: (u, table, linear, α_s).
    for (speed, want_table, want_linear, want_stall) in [
        ("1.20", 46.23, 206.81, 9.0),
        ("1.50", 77.47, 323.14, 10.0),
        ("2.00", 144.86, 574.46, 11.0),
    ] {
        let rows: Vec<&Vec<String>> = t.rows().iter().filter(|r| r[u] == speed).collect();
        assert!(!rows.is_empty(), "a condition at {speed} m/s");
        // The cells carry two decimals: at 2.0 m/s 144.855 prints as 144.85 (MODEL.md, from
        // C_L 0.8321, prints 144.86; tests/problem/foil_tables.rs), 0.01 away up to float rounding.
        let tol = 0.01 + 1e-9;
        for r in rows {
            let num = |i: usize| r[i].parse::<f64>().unwrap();
            assert_close(&format!("{} table", r[0]), num(tab), want_table, tol);
            assert_close(&format!("{} linear", r[0]), num(lin), want_linear, tol);
            assert_close(&format!("{} α_s", r[0]), num(stall), want_stall, 1e-9);
        }
    }
    // And the numbers behind the cells.
    for (c, l) in table.conditions.iter().zip(&linear.conditions) {
        let (want_table, want_linear) = if c.speed_mps < 1.3 {
            (46.23, 206.81)
        } else if c.speed_mps < 1.7 {
            (77.47, 323.14)
        } else {
            (144.86, 574.46)
        };
        assert_close(&c.name, c.capacity_nm, want_table, 0.01);
        assert_close(&l.name, l.capacity_nm, want_linear, 0.01);
    }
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
    let (_s, small) = temp_problem(&fresh::small_kim2020());
    let run = report_into(&small, &out);
    // Written, though the small kim2020 misses its requirements (exit 1).
    assert_eq!(run.status.code(), Some(1), "{}", stderr(&run));
    let before = std::fs::read(out.join("summary.json")).unwrap();
    // A scenario that cannot start from trim (r_cx = 0.2 m is beyond r_cx,max) fails the run
    // after the design ran (on the small kim2020: the full one's design costs ~100 CPU-s).
    let text = format!(
        "{}\n[[scenario]]\nname = \"beyond\"\npoint_x_m = 0.2\ninitial = \"trim\"\n",
        fresh::small_kim2020()
    );
    let (_d, path) = temp_problem(&text);
    let run = report_into(&path, &out);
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
    // The cheap kim2020: the same sections, swarms, map and sea runs spread over the threads.
    let dir = tempfile::tempdir().unwrap();
    let (_s, small) = temp_problem(&fresh::small_kim2020());
    let small = small.to_str().unwrap();
    let (a, b) = (dir.path().join("a"), dir.path().join("b"));
    for (threads, out) in [("1", &a), ("2", &b)] {
        let run = cli(&[
            "report",
            small,
            "--threads",
            threads,
            "--map-grid",
            "5",
            "--out",
            out.to_str().unwrap(),
        ]);
        // The small kim2020 misses its requirements: exit 1, the report written.
        assert_eq!(run.status.code(), Some(1), "{}", stderr(&run));
    }
    for f in ["report.md", "report.html", "summary.json", "design_map.csv"] {
        assert_eq!(
            std::fs::read(a.join(f)).unwrap(),
            std::fs::read(b.join(f)).unwrap(),
            "{f}"
        );
    }
}

#[test]
fn report_exits_1_and_still_writes_when_the_design_misses_its_requirements() {
    // A 200 N·m margin the file's elevators cannot keep at 1.2 m/s: the static sections say so
    // (on the file's elevators), the design resizes the elevators to keep it, and the report
    // is written though the design misses another requirement (the heel: exit 1).
    let small = fresh::small_kim2020();
    let edit = |from: &str, to: &str| {
        assert!(small.contains(from), "{from}");
        small.replacen(from, to, 1)
    };
    let text = edit("required_margin_nm = 50.0", "required_margin_nm = 200.0");
    let (_d, path) = temp_problem(&text);
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("r");
    // A 5 × 5 dynamic map: the map is not what this test is about.
    let small_map = |path: &std::path::Path, out: &std::path::Path| {
        cli(&[
            "report",
            path.to_str().unwrap(),
            "--map-grid",
            "5",
            "--out",
            out.to_str().unwrap(),
        ])
    };
    let run = small_map(&path, &out);
    assert_eq!(run.status.code(), Some(1), "{}", stderr(&run));
    let md = std::fs::read_to_string(out.join("report.md")).unwrap();
    assert!(
        md.contains("not all with the required 200 N·m"),
        "the report says why"
    );
    assert!(
        md.contains("**elevators**: elevators resized 0.0250 → "),
        "the design resizes them"
    );
    let summary: Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).unwrap()).unwrap();
    let margin = summary["design"]["verdicts"]
        .as_array()
        .unwrap()
        .iter()
        .find(|v| v["requirement"] == "margin")
        .unwrap();
    assert_eq!(margin["limit"].as_f64(), Some(200.0));
    assert_eq!(margin["pass"].as_bool(), Some(true), "{margin}");
    // And so does the command, then where to read it.
    let said = stdout(&run);
    assert!(
        said.contains(
            "the design misses its requirements (exit 1):\n  largest |φ| after the roll steps"
        ),
        "{said}"
    );
    assert!(
        said.ends_with(&format!("open {}\n", out.join("report.html").display())),
        "{said}"
    );
    // Elevators too small to hold a disturbance the tuning asks for: the static sections say
    // what the file's cannot hold, the design resizes them, the rest of the report written.
    let text = edit("area_m2 = 0.025", "area_m2 = 0.005");
    let (_d2, path) = temp_problem(&text);
    let out2 = dir.path().join("r2");
    let run = small_map(&path, &out2);
    assert_eq!(run.status.code(), Some(1), "{}", stderr(&run));
    let md = std::fs::read_to_string(out2.join("report.md")).unwrap();
    assert!(
        md.contains("cannot hold"),
        "placement verdict names what cannot be held"
    );
    assert!(
        md.contains("**elevators**: elevators resized 0.0050 → "),
        "the design resizes them"
    );
    let said = stdout(&run);
    assert!(
        said.contains("the design misses its requirements (exit 1):")
            && said.contains(&format!("open {}", out2.join("report.html").display())),
        "{said}"
    );
}

#[test]
fn report_tables_fit_a_1280_px_page_and_100_columns_of_markdown() {
    let md = committed("report.md");
    let html = committed("report.html");
    // Capacity and the paper's limits are two tables, each readable at about 100 columns
    // (105: the limits' four intervals keep their five decimals).
    for header in [
        "| condition | u [m/s] | f_cx [N] | θ_d [deg] | M_d [N·m] | M_e,max [N·m] | zero-elevator r_cx [m] |",
        "| condition | r_cx at CG = CB [m] | x_g at r_cx = 0 [m] | r_cx at x_g,min [m] | r_cx at x_g,max [m] |",
    ] {
        let at = md
            .find(header)
            .unwrap_or_else(|| panic!("no table {header}"));
        for line in md[at..].lines().take_while(|l| l.starts_with('|')) {
            assert!(
                line.chars().count() <= 105,
                "{} columns: {line}",
                line.chars().count()
            );
        }
    }
    // Stability in columns of its own, not one long sentence per row.
    assert!(md.contains("| linear loop | decay [1/s] | ζ_min | ω at ζ_min [rad/s] |"));
    assert!(!md.contains("stable, decay"));
    // HTML headers put the unit under the name and may wrap; long lists of names wrap.
    assert!(html.contains("<th>u<br><span class=\"unit\">[m/s]</span></th>"));
    assert!(html.contains("th{background:#f3f3f3;white-space:normal"));
    assert!(
        html.contains("<td class=\"wrap\">nominal, dist_pos, dist_neg, pitch_up, pitch_down</td>")
    );
}

#[test]
fn the_report_cites_the_paper_not_the_seed() {
    let md = committed("report.md");
    for needle in [
        "the analytic limits of Kim et al. 2020, Eq. 7–9",
        "reads Kim et al. 2020, Fig. 3",
        "the PID of Kim et al. 2020, Eq. 11",
        "(Kim et al. 2020, Fig. 6)",
    ] {
        assert!(
            md.to_lowercase().contains(&needle.to_lowercase()),
            "report.md lacks {needle}"
        );
    }
    for stale in ["seed Eq. 11", "seed Fig. 3", "seed Fig. 6", "seed Table"] {
        assert!(!md.contains(stale), "report.md still says {stale}");
    }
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
        let run = report_into(&input, target);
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
    let run = report_into(&path, dir.path());
    assert_eq!(run.status.code(), Some(2), "{}", stderr(&run));
    assert!(
        stderr(&run).contains("which a report does not write"),
        "{}",
        stderr(&run)
    );
}

#[test]
fn foil_and_stall_columns_appear_only_with_a_foil_table() {
    use towfish_opt::report::tables::*;
    let p = kim2020();
    let placed = towfish_opt::analysis::place(&p, None).unwrap();
    let opts = towfish_opt::analysis::RunOptions {
        band: p.simulation.band,
        sample_interval: None,
        integrator: Default::default(),
    };
    let naca = towfish_opt::analysis::place(&kim2020_naca0018(), None).unwrap();
    let naca_linear = towfish_opt::analysis::place(
        &towfish_opt::report::foil::paper_linear_problem(&kim2020_naca0018()),
        None,
    )
    .unwrap();
    let runs: Vec<_> = towfish_opt::analysis::run_scenarios(&p, &p.scenarios[..2], &opts)
        .into_iter()
        .map(|r| r.unwrap())
        .collect();
    let np = kim2020_naca0018();
    let naca_runs: Vec<_> = towfish_opt::analysis::run_scenarios(&np, &np.scenarios[..2], &opts)
        .into_iter()
        .map(|r| r.unwrap())
        .collect();
    // Every row has a cell per column by construction (`report::columns`); what can still go
    // wrong is which columns a table chooses.
    let has = |t: TableData, head: &str| t.header().iter().any(|h| h == head);
    assert!(has(capacity_table(&naca), "α_s [deg]"));
    assert!(!has(capacity_table(&placed), "α_s [deg]"));
    assert!(has(case_table(&naca), "δ_u [deg]"));
    assert!(!has(case_table(&placed), "δ_u [deg]"));
    assert!(has(scenarios_table(&naca_runs), "past stall [s]"));
    assert!(!has(scenarios_table(&runs), "past stall [s]"));
    assert!(has(foil_capacity_table(&naca, &naca_linear), "α_s [deg]"));
}

#[test]
fn sea_state_section_has_its_figures_and_table_numbers_from_summary_json() {
    let md = committed("report.md");
    let summary: Value = serde_json::from_str(&committed("summary.json")).unwrap();
    let at = md
        .find("## Sea state: the towfish on the dynamic cable")
        .expect("a Sea state section");
    // After the tow chart, with its three figures.
    assert!(md.find("## Tow chart").unwrap() < at);
    let section = &md[at..];
    for fig in [
        "figures/sea_pitch_rms.svg",
        "figures/sea_time_series.svg",
        "figures/sea_cable_snapshots.svg",
    ] {
        assert!(section.contains(fig), "{fig}");
        assert!(committed(fig).starts_with("<svg"), "{fig}");
    }
    let sea = summary["sea"].as_array().expect("summary.json sea");
    let names: Vec<&str> = sea
        .iter()
        .map(|r| r["scenario"].as_str().unwrap())
        .collect();
    assert_eq!(names, ["sea_ss3", "sea_ss4", "sea_ss5", "heave_1m_8s"]);
    let num = |r: &Value, k: &str| r[k].as_f64().unwrap();
    for r in sea {
        let name = r["scenario"].as_str().unwrap();
        let row = section
            .lines()
            .find(|l| l.starts_with(&format!("| {name} |")))
            .unwrap_or_else(|| panic!("no row {name}"));
        let cells: Vec<&str> = row.trim_matches('|').split(" | ").map(str::trim).collect();
        // scenario, motion, H_m0, U, L, N, θ RMS, max, depth, depth RMS, T towfish, T ship,
        // slack, saturated, stalled, status.
        let realised = r["motion"]["realised_height_m"]
            .as_f64()
            .map_or("—".to_string(), |h| format!("{h:.2}"));
        assert_eq!(cells[2], realised, "{name}");
        assert_eq!(
            cells[6],
            format!("{:.3}", num(r, "pitch_rms_deg")),
            "{name}"
        );
        assert_eq!(
            cells[7],
            format!("{:.2}", num(r, "pitch_max_deviation_deg")),
            "{name}"
        );
        assert_eq!(cells[8], format!("{:.2}", num(r, "depth_mean_m")), "{name}");
        assert_eq!(
            cells[11],
            format!(
                "{:.0}–{:.0}",
                num(r, "ship_tension_min_n"),
                num(r, "ship_tension_max_n")
            ),
            "{name}"
        );
        assert_eq!(
            cells[13],
            format!("{:.1}", num(r, "saturated_time_s")),
            "{name}"
        );
        assert_eq!(cells[15], "ok", "{name}");
    }
    // Pitch RMS 0.43 / 1.10 / 1.91 deg in ss3 / ss4 / ss5 with kim2020's tow-point RAO
    // (0.71 / 1.46 / 2.84 with RAO 1, before issue 11), 2.07 deg in the 1 m, 8 s heave.
    for (r, want) in sea.iter().zip([0.43, 1.10, 1.91, 2.07]) {
        assert_close("pitch RMS", num(r, "pitch_rms_deg"), want, 0.01);
    }
    // Pitch RMS grows with H_s, and the text names the largest.
    assert!(section.contains("The largest pitch RMS is heave_1m_8s's, 2.07°"));
    // The naca0018 problem has no cable runs: no section, no `sea` key.
    let naca: Value =
        serde_json::from_str(&committed_in("kim2020-naca0018", "summary.json")).unwrap();
    assert!(naca.get("sea").is_none());
    assert!(!committed_in("kim2020-naca0018", "report.md").contains("## Sea state"));
}
