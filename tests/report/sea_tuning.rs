//! The report's sea comparison of the gain sets and the per-placement spectral pitch RMS, read
//! from the committed kim2020 results (tests/report/report.rs checks that they are fresh).

use serde_json::Value;

fn committed(file: &str) -> String {
    let path = format!("{}/results/kim2020/{file}", env!("CARGO_MANIFEST_DIR"));
    std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{path}: {e}"))
}

#[test]
fn kim2020_report_compares_paper_settling_and_sea_gains_in_the_sea() {
    let md = committed("report.md");
    let at = md
        .find("\n### Gains for the sea: settling-tuned versus sea-tuned\n")
        .expect("the sea subsection");
    let section = &md[at..md[at..].find("\n## ").map_or(md.len(), |e| at + e)];
    for row in ["| paper | 3.0000 |", "| settling-tuned |", "| sea-tuned |"] {
        assert!(section.contains(row), "the sea subsection lacks {row}");
    }
    assert!(section.contains("**Conclusion.**"));
    // Judged in the time domain (issue 26): no gains of the box keep the 5 s settling and run
    // ss4 without a departure on the 20 °/s actuator; the answer says which actuator would do.
    assert!(
        section.contains("Time-domain judgement (MODEL.md §10.1)"),
        "{section}"
    );
    assert!(
        section.contains("would need a ≥ 23°/s actuator"),
        "{section}"
    );
    // The rate-limited actuator's oscillation is named, not hidden.
    assert!(
        section.contains("The linearised objective does not hold for actuator realistic"),
        "{section}"
    );
    assert!(section.contains("a rate-limited oscillation"));
    assert!(md.contains("\n### Pitch RMS each placement would see (paper gains, spectral)\n"));
    // (e) and (f) cannot trim on the cable at 1.2 m/s: the cell says so, as `place --sea` does.
    let placements = md
        .split("\n### Pitch RMS each placement would see")
        .nth(1)
        .expect("placement section");
    for d in ["| e |", "| f |"] {
        let row = placements.lines().find(|l| l.starts_with(d)).expect(d);
        assert_eq!(row.matches("no trim at 1.2 m/s").count(), 2, "{row}");
    }
    for line in section.lines().filter(|l| l.starts_with('|')) {
        assert!(
            line.chars().count() <= 125,
            "{} columns: {line}",
            line.chars().count()
        );
    }
}

#[test]
fn kim2020_summary_has_the_sea_gain_sets_and_placement_sea() {
    let s: Value = serde_json::from_str(&committed("summary.json")).unwrap();
    let sets = s["tuning"]["sea"]["gain_sets"]
        .as_array()
        .expect("tuning.sea.gain_sets");
    let labels: Vec<&str> = sets.iter().map(|g| g["label"].as_str().unwrap()).collect();
    assert_eq!(labels, ["paper", "settling", "sea"]);
    // The tuned gains stay the file objective's (settling) answer.
    assert_eq!(s["tuning"]["objective"], "settling");
    assert_eq!(s["tuning"]["tuned"]["kp"], sets[1]["kp"]);
    // The sea answer is the time-domain judgement's choice, and no judged gain set (the
    // file's included) does better on its objective unless the answer is feasible.
    let td = &s["tuning"]["sea"]["time_domain"];
    let chosen = &td["candidates"][td["chosen"].as_u64().unwrap() as usize];
    assert_eq!(sets[2]["kp"], chosen["kp"]);
    let worst = |g: &Value| g["time_domain"]["worst_pitch_rms_deg"].as_f64().unwrap();
    let departed = |g: &Value| -> u64 {
        g["time_domain"]["scenarios"]
            .as_array()
            .unwrap()
            .iter()
            .map(|x| x["departed_runs"].as_u64().unwrap())
            .sum()
    };
    for g in &sets[..2] {
        assert!(
            departed(g) > departed(&sets[2])
                || (departed(g) == departed(&sets[2]) && worst(g) >= worst(&sets[2])),
            "{} is better than the answer",
            g["label"]
        );
    }
    assert_eq!(td["rate"]["answer"], "needs");
    let rate = td["rate"]["rate_limit_degps"].as_f64().unwrap();
    assert!(rate > 20.0 && rate <= 160.0, "needed rate {rate}");
    let placements = s["placement_sea"].as_array().expect("placement_sea");
    assert_eq!(placements.len(), 10, "5 designs × 2 sea states");
    let mm = &placements[0];
    assert_eq!(mm["design"], "max_margin");
    assert!(mm["spectral_pitch_rms_deg"].as_f64().unwrap() > 0.0);
}
