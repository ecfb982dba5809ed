//! The report's Roll section (MODEL.md section 11): for kim2020 with its elevators 0.35 m off
//! the centreline, K_φ, the roll mode, the heel without roll control and its return with roll
//! gains (2, 0.5, 1); centreline elevators have no roll authority; the pitch capacity a roll
//! reserve gives up against the capacity computed at the reduced deflection; the figures and
//! `roll_response.csv` carry the runs, and two generations give the same bytes.

use crate::common;
use common::*;
use towfish_opt::model::{Design, Lateral, RollController};
use towfish_opt::problem::Problem;
use towfish_opt::report::Document;
use towfish_opt::report::roll::{PAPER_LABEL, RollReport, roll_csv, roll_report, roll_setup};
use towfish_opt::report::roll_section::roll_section;
use towfish_opt::six_dof::simulate6;
use towfish_opt::statics::Balance;

/// The roll gains of the MODEL.md section 11 check.
const GAINS: RollController = RollController {
    kp: 2.0,
    kd: 0.5,
    ki: 1.0,
};
const SOURCE: &str = "tuned roll gains";
/// The rolling-moment step of the MODEL.md section 11 check, N·m.
const MOMENT_NM: f64 = 20.0;

/// kim2020 with the elevators y_e = 0.35 m off the centreline (MODEL.md section 11's defaults).
fn kim2020_offset() -> Problem {
    let mut p = kim2020();
    p.lateral = Lateral::symmetric(&p.vehicle, &p.elevators, &p.water, p.tow.speed, 0.35);
    p
}

/// The report's design: the max-margin placement.
fn max_margin(p: &Problem) -> Design {
    towfish_opt::analysis::place(p, None)
        .unwrap()
        .max_margin
        .design
}

/// The section of `p` with roll gains `tuned`, and its document.
fn section(p: &Problem, tuned: Option<RollController>) -> (RollReport, Document) {
    let r = roll_report(p, max_margin(p), tuned, SOURCE, Some(MOMENT_NM)).unwrap();
    let mut doc = Document::default();
    roll_section(&mut doc, &r).unwrap();
    (r, doc)
}

#[test]
fn kim2020_with_offset_elevators_heels_without_roll_control_and_returns_with_gains() {
    let p = kim2020_offset();
    let (r, doc) = section(&p, Some(GAINS));
    assert!(r.roll_authority && r.not_simulated.is_none() && !r.gains_not_run);
    assert_close("K_φ", r.stiffness_nm_per_rad, 490.0, 1e-9);
    assert_eq!(r.cases.len(), 2);
    let (a, b) = (&r.cases[0], &r.cases[1]);
    assert_eq!(a.label, PAPER_LABEL);
    assert_eq!(b.label, format!("(b) {SOURCE}"));
    assert_eq!(b.roll_gains, [2.0, 0.5, 1.0]);

    // (a): MODEL.md section 11's roll mode; the heel stays near K/K_φ = 2.34°.
    let m = a.roll_mode.expect("an oscillatory roll mode");
    assert_close("ω_n (a)", m.natural_frequency_radps, 9.037, 1e-3);
    assert_close("ω_d (a)", m.damped_frequency_radps, 8.693, 1e-3);
    assert_close("ζ (a)", m.damping_ratio, 0.273, 1e-3);
    assert!(a.stable);
    assert_close("final heel (a)", a.final_heel_deg, 2.3837081160, 1e-6);
    assert_close("peak heel (a)", a.peak_heel_deg, 3.297, 1e-3);
    assert_eq!(a.settling_time_s, None, "no roll control: the heel stays");
    assert_eq!(a.max_elevator_split_deg, 0.0, "both follow δ_s");

    // (b): back within 0.1°, the elevators apart.
    let t = b.settling_time_s.expect("the roll gains settle the heel");
    assert_close("settling (b)", t, 23.491083533, 1e-6);
    assert!(b.final_heel_deg.abs() <= 0.1, "{}", b.final_heel_deg);
    assert!(b.peak_heel_deg < a.peak_heel_deg);
    assert!(b.rms_heel_deg < a.rms_heel_deg);
    assert_close("max split (b)", b.max_elevator_split_deg, 21.987, 1e-3);
    let mb = b.roll_mode.unwrap();
    assert_close("ω_n (b)", mb.natural_frequency_radps, 11.362, 1e-3);
    assert_close("ζ (b)", mb.damping_ratio, 0.768, 1e-3);
    // A slow real mode of the loop with roll control grows (e-folding in ≈ 250 s).
    assert!(!b.stable);
    assert_close("max Re λ (b)", b.max_real_per_s, 0.003974, 1e-5);

    // The numbers are the section's text.
    let md = doc.to_markdown();
    for needle in [
        "## Roll",
        "K_φ = z_g W + h_c f_cz = 490.0 N·m/rad",
        "heels the towfish by 2.339°",
        "| (a) no roll control | (0, 0, 0) | 9.037 | 0.273 | 8.693 |",
        "| (a) no roll control | 3.297 | 2.384 | not settled |",
        "| (b) tuned roll gains | 1.449 | 0.061 | 23.49 |",
        "With roll gains (2, 0.5, 1) the heel returns within ±0.10° in 23.49 s after the step",
        "has an unstable mode, though (max Re λ = 0.0040 1/s",
        "A 5° reserve would give up 34.5–95.7 N·m of pitch capacity per condition (16.7 %)",
        "figures/roll_response.svg",
        "figures/roll_elevators.svg",
    ] {
        assert!(md.contains(needle), "the section lacks {needle:?}:\n{md}");
    }
}

#[test]
fn centreline_elevators_have_no_roll_authority() {
    let mut p = kim2020();
    p.lateral = Lateral::symmetric(&p.vehicle, &p.elevators, &p.water, p.tow.speed, 0.0);
    let (r, doc) = section(&p, Some(GAINS));
    assert!(!r.roll_authority && r.gains_not_run);
    assert_eq!(r.cases.len(), 1, "only the paper's case");
    assert_eq!(r.cases[0].label, PAPER_LABEL);
    let md = doc.to_markdown();
    assert!(md.contains("they have **no roll authority** and only the paper's case (a) is shown (the roll gains given are not run)."), "{md}");
    assert!(md.contains("The elevators cannot change that: they have no roll authority."));
    assert!(!md.contains("(b) "), "{md}");
}

#[test]
fn the_reserve_gives_up_what_the_capacity_at_the_reduced_deflection_loses() {
    for (mut p, reserve_deg) in [(kim2020(), 3.0_f64), (kim2020_naca0018(), 4.0)] {
        // None: the section costs a 5° reserve and says the problem keeps none.
        p.placement.roll_reserve = 0.0;
        let r = roll_report(&p, max_margin(&p), None, SOURCE, Some(MOMENT_NM)).unwrap();
        assert_eq!((r.reserve.reserve_deg, r.reserve.shown_deg), (0.0, 5.0));
        let mut doc = Document::default();
        roll_section(&mut doc, &r).unwrap();
        assert!(
            doc.to_markdown()
                .contains("The problem keeps no roll reserve (δ_a,res = 0, the paper's case)")
        );
        p.placement.roll_reserve = reserve_deg.to_radians();
        let r = roll_report(&p, max_margin(&p), None, SOURCE, Some(MOMENT_NM)).unwrap();
        assert_close("reserve", r.reserve.shown_deg, reserve_deg, 1e-12);
        for (b, row) in Balance::of_envelope(&p).iter().zip(&r.reserve.conditions) {
            assert_eq!(row.condition, b.name);
            // The problem's balances carry the reserve: their capacity is the one left for
            // pitch, the capacity with the elevators' usable deflection cut by the reserve.
            let mut e = p.elevators.clone();
            e.delta_max = b.usable_deflection - reserve_deg.to_radians();
            let cond = p.envelope.iter().find(|c| c.name == b.name).unwrap();
            let reduced = Balance::new(cond, p.vehicle.weight, &e, &p.water).capacity;
            let full = Balance::new(cond, p.vehicle.weight, &p.elevators, &p.water).capacity;
            assert_close("capacity", row.capacity_nm, full, 1e-12);
            assert_close("capacity left", b.capacity, reduced, 1e-9);
            assert_close(&b.name, row.given_up_nm, full - reduced, 1e-9);
        }
        let mut doc = Document::default();
        roll_section(&mut doc, &r).unwrap();
        let md = doc.to_markdown();
        assert!(
            md.contains(&format!(
                "Each elevator keeps δ_a,res = {reserve_deg:.2}° for roll"
            )),
            "{md}"
        );
    }
    // The linear foil gives up δ_a,res/δ_max of its capacity: 3/30 of 323.136 N·m.
    let mut p = kim2020();
    p.placement.roll_reserve = 3f64.to_radians();
    let r = roll_report(&p, max_margin(&p), None, SOURCE, Some(MOMENT_NM)).unwrap();
    assert_close(
        "nominal",
        r.reserve.conditions[0].given_up_nm,
        32.3136,
        1e-9,
    );
}

#[test]
fn figures_and_csv_carry_the_runs_and_are_deterministic() {
    let p = kim2020_offset();
    let (r, doc) = section(&p, Some(GAINS));
    let (r2, doc2) = section(&p, Some(GAINS));
    assert_eq!(doc, doc2, "the same bytes twice");
    assert_eq!(roll_csv(&r), roll_csv(&r2));
    let figs = doc.figures();
    let names: Vec<&str> = figs.iter().map(|(n, _)| *n).collect();
    assert_eq!(names, ["roll_response.svg", "roll_elevators.svg"]);
    let legend = |svg: &str| -> Vec<String> {
        common::svg::elements(svg)
            .into_iter()
            .filter(|e| e.in_legend_group && e.tag == "text")
            .map(|e| e.text)
            .collect()
    };
    let series = |svg: &str| {
        common::svg::elements(svg)
            .into_iter()
            .filter(|e| e.tag == "polyline" && e.has_class("series"))
            .count()
    };
    for (_, svg) in &figs {
        assert!(svg.starts_with("<svg") && svg.trim_end().ends_with("</svg>"));
    }
    let b = "(b) tuned roll gains";
    assert_eq!(legend(figs[0].1), [PAPER_LABEL.to_string(), b.to_string()]);
    assert_eq!(series(figs[0].1), 2);
    assert_eq!(
        legend(figs[1].1),
        [
            format!("{PAPER_LABEL}: δ_l = δ_r"),
            format!("{b}: δ_l"),
            format!("{b}: δ_r"),
        ]
    );
    assert_eq!(series(figs[1].1), 3);
    assert!(figs[1].1.contains("stroke-dasharray=\"8 5\""), "δ_r dashed");

    // The CSV: t, then φ, δ_l, δ_r of each case, every 0.02 s over 30 s.
    let csv = roll_csv(&r).unwrap();
    let lines: Vec<&str> = csv.lines().collect();
    assert_eq!(
        lines[0],
        "t_s,a_phi_deg,a_delta_l_deg,a_delta_r_deg,b_phi_deg,b_delta_l_deg,b_delta_r_deg"
    );
    assert_eq!(lines.len(), 1 + 1501);
    let last: Vec<f64> = lines[1501].split(',').map(|v| v.parse().unwrap()).collect();
    assert_close("t end", last[0], 30.0, 1e-12);
    assert_close("a φ end", last[1], r.cases[0].final_heel_deg, 1e-6);
    assert_close("b φ end", last[4], r.cases[1].final_heel_deg, 1e-6);
    // The stored samples are simulate6's own.
    let traj = simulate6(&roll_setup(&p, max_margin(&p), GAINS, MOMENT_NM)).unwrap();
    assert_eq!(traj.samples, r.cases[1].samples);
}

#[test]
fn committed_kim2020_report_has_the_roll_section_its_summary_and_csv() {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("results/kim2020");
    let md = std::fs::read_to_string(dir.join("report.md")).unwrap();
    let at = |h: &str| md.find(h).unwrap_or_else(|| panic!("report.md lacks {h}"));
    let roll = at("\n## Roll\n");
    assert!(
        at("\n## PID gains tuned for settling time\n") < roll
            && roll < at("\n## Tow chart: depth, layback and tension from the cable\n"),
        "after the dynamics sections, before the tow chart"
    );
    assert!(md[roll..].contains("figures/roll_response.svg"));
    assert!(dir.join("figures/roll_response.svg").exists());
    assert!(dir.join("figures/roll_elevators.svg").exists());
    // summary.json's roll is the section's: case (a) as the library computes it for the file's
    // first roll step (15 N·m) at the recommended placement with the recommended pitch gains.
    let mut p = kim2020();
    let summary: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("summary.json")).unwrap()).unwrap();
    let s = &summary["roll"];
    let g = &summary["design"]["configuration"]["gains"];
    p.controller.kp = g["kp"].as_f64().unwrap();
    p.controller.kd = g["kd"].as_f64().unwrap();
    p.controller.ki = g["ki"].as_f64().unwrap();
    let first = p.tuning.as_ref().unwrap().roll.disturbances[0];
    assert_eq!(first, 15.0);
    assert_close("step", s["roll_moment_nm"].as_f64().unwrap(), first, 0.0);
    let c = &summary["design"]["configuration"];
    let design = p.design_at(
        c["point_x_m"].as_f64().unwrap(),
        c["cg_x_m"].as_f64().unwrap(),
    );
    let r = roll_report(&p, design, None, SOURCE, Some(first)).unwrap();
    assert_eq!(
        s["roll_authority"].as_bool().unwrap(),
        p.lateral.elevator_offset != 0.0
    );
    assert_close(
        "K_φ",
        s["stiffness_nm_per_rad"].as_f64().unwrap(),
        490.0,
        1e-9,
    );
    let a = &s["cases"][0];
    assert_eq!(a["label"], PAPER_LABEL);
    for (k, want) in [
        ("final_heel_deg", r.cases[0].final_heel_deg),
        ("peak_heel_deg", r.cases[0].peak_heel_deg),
        ("rms_heel_deg", r.cases[0].rms_heel_deg),
    ] {
        assert_close(k, a[k].as_f64().unwrap(), want, 1e-9);
    }
    assert_close(
        "ω_n",
        a["roll_mode"]["natural_frequency_radps"].as_f64().unwrap(),
        r.cases[0].roll_mode.unwrap().natural_frequency_radps,
        1e-9,
    );
    assert!(
        s["cases"][0].get("samples").is_none(),
        "the runs are the CSV's"
    );
    let csv = std::fs::read_to_string(dir.join("roll_response.csv")).unwrap();
    let columns = 1 + 3 * s["cases"].as_array().unwrap().len();
    assert!(csv.lines().all(|l| l.split(',').count() == columns));
    assert_eq!(csv.lines().count(), 1 + 1501);
}

#[test]
fn without_a_roll_step_in_the_file_nothing_is_run_and_the_section_says_why() {
    let p = kim2020_offset();
    let r = roll_report(&p, max_margin(&p), Some(GAINS), SOURCE, None).unwrap();
    assert!(r.cases.is_empty());
    let why = r.not_simulated.as_deref().unwrap();
    assert!(why.contains("roll_disturbances_nm"), "{why}");
    let mut doc = Document::default();
    roll_section(&mut doc, &r).unwrap();
    assert!(doc.figures().is_empty());
}

#[test]
fn the_roll_figure_caption_says_what_each_run_did() {
    // Without roll control the heel stays (2.3 deg of static heel under 20 N·m): the caption
    // must not say it returns to 0.
    let p = kim2020_offset();
    let (r, doc) = section(&p, Some(GAINS));
    let caption = doc
        .blocks
        .iter()
        .find_map(|b| match b {
            towfish_opt::report::Block::Figure { file, caption, .. }
                if file == "roll_response.svg" =>
            {
                Some(caption.clone())
            }
            _ => None,
        })
        .unwrap();
    let a = &r.cases[0];
    assert!(a.settling_time_s.is_none() && a.final_heel_deg.abs() > 2.0);
    assert!(
        caption.contains(&format!(
            "{PAPER_LABEL}: ends at {:.3}°, not settled",
            a.final_heel_deg
        )),
        "{caption}"
    );
    assert!(!caption.contains("returns to 0"), "{caption}");
}
