//! The report's dynamic map: the section, its figure's markers, its sentence and
//! `design_map.csv` carry the numbers of `design_map` called directly with the tuned gains; a
//! problem without `[tuning]` gets a sentence instead; `--map-grid` is validated.

use crate::common;
use crate::fresh;
use common::*;
use serde_json::Value;
use towfish_opt::design_map::{
    DesignMap, MapMetric, MapOptions, PointStatus, design_map, status_name,
};
use towfish_opt::figures::{dynamic_map, dynamic_map_caption};
use towfish_opt::problem::Problem;
use towfish_opt::tuning::Silent;

/// The grid the tests draw (the report's default is 61).
const GRID: usize = 11;

/// The settling map of `p` on `grid` with gains `g`, as the report draws it.
fn settling_map(p: &Problem, grid: usize, g: [f64; 3]) -> DesignMap {
    let opts = MapOptions {
        grid,
        metric: MapMetric::Settling,
    };
    design_map(p, &opts, g, "tuned", &Silent).expect("the map draws")
}

/// The start tags of class `class` in `svg`.
fn with_class<'a>(els: &'a [common::svg::Element], class: &str) -> Vec<&'a common::svg::Element> {
    els.iter().filter(|e| e.has_class(class)).collect()
}

/// The number right after `key` in `text` (up to a space, comma or parenthesis).
#[track_caller]
fn number_after(text: &str, key: &str) -> f64 {
    let at = text
        .find(key)
        .unwrap_or_else(|| panic!("{key:?} not in {text}"))
        + key.len();
    let s: String = text[at..]
        .chars()
        .take_while(|c| c.is_ascii_digit() || *c == '.' || *c == '-')
        .collect();
    s.parse()
        .unwrap_or_else(|e| panic!("{key:?} then {s:?}: {e}"))
}

#[test]
fn kim2020_report_has_the_dynamic_map_its_sentence_and_csv() {
    // The cheap kim2020 (its own tuned gains; the map's scenarios on a 30 s horizon).
    let text = fresh::small_kim2020();
    let (_p, path) = temp_problem(&text);
    let p = towfish_opt::problem::load(&path).unwrap();
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("r");
    let run = cli(&[
        "report",
        path.to_str().unwrap(),
        "--map-grid",
        &GRID.to_string(),
        "--out",
        out.to_str().unwrap(),
    ]);
    // The small kim2020 misses its requirements: exit 1, the report written.
    assert_eq!(run.status.code(), Some(1), "{}", stderr(&run));
    assert!(stdout(&run).contains("design_map.csv"), "{}", stdout(&run));
    let summary: Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).unwrap()).unwrap();
    let tuned = &summary["tuning"]["tuned"];
    let g = ["kp", "kd", "ki"].map(|k| tuned[k].as_f64().unwrap());
    let m = settling_map(&p, GRID, g);

    // summary.json: the compact map, the tuned gains, no points.
    let s = &summary["design_map"];
    assert_eq!(s["grid"], GRID);
    assert_eq!(s["gains_source"], "tuned");
    for (i, k) in g.iter().enumerate() {
        assert_close("summary gains", s["gains"][i].as_f64().unwrap(), *k, 0.0);
    }
    assert_eq!(s["runs"].as_u64().unwrap(), m.runs);
    assert!(s.get("points").is_none(), "the points are the CSV's");
    for (k, want) in [
        ("ok", m.counts.ok),
        ("unsettled", m.counts.unsettled),
        ("infeasible", m.counts.infeasible),
        ("unholdable", m.counts.unholdable),
        ("failed", m.counts.failed),
    ] {
        assert_eq!(s["counts"][k].as_u64().unwrap() as usize, want, "{k}");
    }
    let best = m.best.as_ref().expect("a grid point settles");
    assert_close(
        "summary best value",
        s["best"]["value"].as_f64().unwrap(),
        best.value.unwrap(),
        1e-12,
    );
    // The max-margin placement does not depend on the grid: today's numbers.
    let mm = &m.max_margin;
    assert_eq!(mm.status, PointStatus::Ok);
    assert_close("max-margin r_cx", mm.r_cx_m, 0.04462, 1e-5);
    assert_close("max-margin x_g", mm.x_g_m, 0.03184, 1e-5);
    assert_close("max-margin margin", mm.margin_nm, 155.81, 0.01);
    // With kim2020's own tuned gains (its report, the committed one's twin) the max-margin
    // point settles in 1.8255 s.
    let kim: Value = serde_json::from_str(
        &std::fs::read_to_string(fresh::kim2020().dir.join("summary.json")).unwrap(),
    )
    .unwrap();
    let kim_g = ["kp", "kd", "ki"].map(|k| kim["tuning"]["tuned"][k].as_f64().unwrap());
    let kim_mm = settling_map(&kim2020(), 2, kim_g).max_margin;
    assert_close("max-margin settling", kim_mm.value.unwrap(), 1.8255, 1e-3);
    assert_eq!(
        m.counts.ok + m.counts.infeasible,
        GRID * GRID,
        "{:?}",
        m.counts
    );
    assert!(
        m.counts.ok > 20 && m.counts.infeasible > 20,
        "{:?}",
        m.counts
    );

    // The section, its figure and its sentence, with the map's numbers.
    let md = std::fs::read_to_string(out.join("report.md")).unwrap();
    let at = md
        .find("\n## Dynamic map\n")
        .expect("a Dynamic map section");
    assert!(
        md.find("\n## Feasible region\n").unwrap() < at
            && at < md.find("\n## Max-margin placement\n").unwrap(),
        "next to the region map"
    );
    let section = &md[at..];
    let section = &section[..section[1..].find("\n## ").map_or(section.len(), |e| e + 1)];
    assert!(section.contains("![Figure"), "{section}");
    assert!(section.contains("figures/design_map.svg"), "{section}");
    let conclusion = section
        .lines()
        .find(|l| l.starts_with("**Conclusion.**"))
        .expect("a conclusion");
    let (mm_text, best_text) = conclusion
        .split_once("; the best grid point for settling")
        .expect("max-margin then best");
    for (what, got, want, tol) in [
        ("mm r_cx", number_after(mm_text, "r_cx "), mm.r_cx_m, 5e-5),
        ("mm x_g", number_after(mm_text, "x_g "), mm.x_g_m, 5e-5),
        (
            "mm margin",
            number_after(mm_text, ", margin "),
            mm.margin_nm,
            0.05,
        ),
        (
            "mm t_s",
            number_after(mm_text, "settles in "),
            mm.value.unwrap(),
            0.005,
        ),
        (
            "best r_cx",
            number_after(best_text, "r_cx "),
            best.r_cx_m,
            5e-5,
        ),
        (
            "best x_g",
            number_after(best_text, "x_g "),
            best.x_g_m,
            5e-5,
        ),
        (
            "best t_s",
            number_after(best_text, "settles in "),
            best.value.unwrap(),
            0.005,
        ),
        (
            "best margin",
            number_after(best_text, "margin of "),
            best.margin_nm,
            0.05,
        ),
        (
            "ok",
            number_after(conclusion, "grid points "),
            m.counts.ok as f64,
            0.0,
        ),
        (
            "infeasible",
            number_after(conclusion, "unsettled, "),
            m.counts.infeasible as f64,
            0.0,
        ),
        (
            "runs",
            number_after(conclusion, "failed; "),
            m.runs as f64,
            0.0,
        ),
    ] {
        assert_close(what, got, want, tol);
    }
    assert!(
        mm_text.contains(&format!("({})", mm.scenario.as_deref().unwrap())),
        "the max-margin point's worst scenario: {mm_text}"
    );
    assert!(
        best_text.contains(&format!("({})", best.scenario.as_deref().unwrap())),
        "the best point's worst scenario: {best_text}"
    );

    // The figure: one cell per point, the two markers with the map's values.
    let svg = std::fs::read_to_string(out.join("figures/design_map.svg")).unwrap();
    let els = common::svg::elements(&svg);
    assert_eq!(with_class(&els, "cell").len(), GRID * GRID);
    let star = with_class(&els, "max-margin");
    assert_eq!(star.len(), 1);
    assert_close(
        "star value",
        star[0].value("data-value"),
        mm.value.unwrap(),
        5e-5,
    );
    let circle = with_class(&els, "best");
    assert_eq!(circle.len(), 1);
    assert_close(
        "best value",
        circle[0].value("data-value"),
        best.value.unwrap(),
        5e-5,
    );
    assert!(
        !with_class(&els, "feasible-edge").is_empty(),
        "the static edge"
    );

    // design_map.csv: a header and one row per point, the map's numbers to its precision.
    let csv = std::fs::read_to_string(out.join("design_map.csv")).unwrap();
    let lines: Vec<&str> = csv.lines().collect();
    assert_eq!(lines[0], "r_cx_m,x_g_m,margin_nm,status,value,scenario");
    assert_eq!(lines.len(), GRID * GRID + 1);
    for (line, q) in lines[1..].iter().zip(&m.points) {
        let f: Vec<&str> = line.split(',').collect();
        assert_eq!(f.len(), 6, "{line}");
        let num = |i: usize| f[i].parse::<f64>().unwrap();
        assert_close("csv r_cx", num(0), q.r_cx_m, 5e-7 + 1e-12);
        assert_close("csv x_g", num(1), q.x_g_m, 5e-7 + 1e-12);
        assert_close("csv margin", num(2), q.margin_nm, 5e-4 + 1e-9);
        assert_eq!(f[3], status_name(q.status), "{line}");
        match q.value {
            Some(v) => assert_close("csv value", num(4), v, 5e-5 + 1e-12),
            None => assert_eq!(f[4], "", "{line}"),
        }
        assert_eq!(f[5], q.scenario.as_deref().unwrap_or(""), "{line}");
    }
}

#[test]
fn a_problem_without_tuning_gets_a_sentence_and_no_map() {
    let text = fresh::small_kim2020();
    // Without [tuning] and the [requirements] (kim2020's last table) judged on it.
    let text = &text[..text.find("\n# What a survey towfish must achieve").unwrap()];
    let (from, to) = (
        text.find("\n[tuning]").unwrap(),
        text.find("\n[simulation]").unwrap(),
    );
    let text = format!("{}{}", &text[..from], &text[to..]);
    let (_d, path) = temp_problem(&text);
    let p = towfish_opt::problem::load(&path).expect("kim2020 without [tuning] loads");
    assert!(p.tuning.is_none());
    let opts = towfish_opt::report::ReportOptions {
        seed: None,
        map_grid: GRID,
    };
    let r = towfish_opt::report::generate_with(&p, &text, &opts, &Silent).expect("report");
    let md = r.document.to_markdown();
    assert!(md.contains("\n## Dynamic map\n"), "the section is there");
    assert!(
        md.contains("**No dynamic map.** The problem has no `[tuning]` section"),
        "and says why it is empty"
    );
    assert!(!md.contains("design_map.svg"));
    assert!(r.design_map.is_none() && r.summary.design_map.is_none());
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("r");
    towfish_opt::report::write(&r, &out).unwrap();
    assert!(!out.join("design_map.csv").exists());
    let json = std::fs::read_to_string(out.join("summary.json")).unwrap();
    assert!(!json.contains("\"design_map\""));
}

#[test]
fn a_bad_map_grid_is_bad_input_before_any_work() {
    for (value, needle) in [
        ("1", "--map-grid = 1: must be at least 2"),
        (
            "402",
            "--map-grid = 402: must be at least 2 and at most 401",
        ),
        ("-3", "must be a whole number >= 0"),
    ] {
        let dir = tempfile::tempdir().unwrap();
        let out = dir.path().join("r");
        let run = cli(&[
            "report",
            "--map-grid",
            value,
            "--out",
            out.to_str().unwrap(),
        ]);
        assert_eq!(run.status.code(), Some(2), "{value}: {}", stderr(&run));
        assert!(stderr(&run).contains(needle), "{value}: {}", stderr(&run));
        assert!(!out.exists(), "nothing written");
    }
}

#[test]
fn dynamic_map_figure_has_a_cell_per_point_and_both_markers() {
    // The paper's gains on a 7 × 7 grid: a few dozen runs.
    let p = kim2020();
    let g = [p.controller.kp, p.controller.kd, p.controller.ki];
    let m = settling_map(&p, 7, g);
    let svg = dynamic_map(&p, &m).expect("the figure draws");
    assert_eq!(svg, dynamic_map(&p, &m).unwrap(), "deterministic");
    let els = common::svg::elements(&svg);
    let cells = with_class(&els, "cell");
    assert_eq!(cells.len(), 49);
    for (status, count) in [
        (PointStatus::Ok, m.counts.ok),
        (PointStatus::Unsettled, m.counts.unsettled),
        (PointStatus::Infeasible, m.counts.infeasible),
        (PointStatus::Unholdable, m.counts.unholdable),
        (PointStatus::Failed, m.counts.failed),
    ] {
        let drawn = cells
            .iter()
            .filter(|c| c.get("data-status") == Some(status_name(status)))
            .count();
        assert_eq!(drawn, count, "{status:?} cells");
    }
    // Ok cells carry their value, in grid order.
    let values: Vec<f64> = cells.iter().filter_map(|c| c.num("data-value")).collect();
    let want: Vec<f64> = m.points.iter().filter_map(|q| q.value).collect();
    assert_eq!(values.len(), want.len());
    for (a, b) in values.iter().zip(&want) {
        assert_close("cell value", *a, *b, 5e-5);
    }
    assert_eq!(with_class(&els, "max-margin").len(), 1);
    assert_eq!(
        with_class(&els, "best").len(),
        usize::from(m.best.is_some())
    );
    // Every contour's level is one the legend lists.
    let legend = els
        .iter()
        .find(|e| e.get("data-mark") == Some("contour"))
        .map(|e| e.get("data-levels").unwrap().to_string());
    for c in with_class(&els, "contour") {
        let level = c.get("data-level").unwrap();
        let listed = legend.as_deref().unwrap_or("");
        assert!(
            listed.split(' ').any(|l| l == level),
            "{level} not in {listed:?}"
        );
    }
    for mark in [
        "feasible-edge",
        "infeasible",
        "unsettled",
        "unholdable",
        "failed",
        "max-margin",
        "best",
    ] {
        assert!(
            els.iter().any(|e| e.get("data-mark") == Some(mark)),
            "legend entry {mark}"
        );
    }
    let caption = dynamic_map_caption(&m);
    assert!(caption.contains("7 × 7 grid"), "{caption}");
    assert!(caption.contains(&format!("{} runs", m.runs)), "{caption}");
}
