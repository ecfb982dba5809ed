//! The design record rendered: the "Recommended design" box that opens the report and the
//! tables `towfish-opt design` prints (configuration, verdicts, steps). Every word is computed
//! from the record: the box is titled "Recommended design" only when every verdict passes.

use super::columns::{Columns, TableData};
use super::document::Document;
use crate::design::{DesignRecord, RollSource, Sense, Verdict};

/// The box's title: "Recommended design" only when every requirement passes.
pub fn box_title(r: &DesignRecord) -> &'static str {
    if r.meets_requirements {
        "Recommended design"
    } else {
        "No design found that meets every requirement: the closest one"
    }
}

/// What the report calls the configuration it arrived at: "recommended" only when every
/// verdict passes, else "closest design's".
pub fn chosen_word(r: &DesignRecord) -> &'static str {
    if r.meets_requirements {
        "recommended"
    } else {
        "closest design's"
    }
}

/// One line that says the answer.
pub fn answer_line(r: &DesignRecord) -> String {
    let n = r.verdicts.len();
    let failed: Vec<&Verdict> = r.failures().collect();
    if failed.is_empty() {
        format!(
            "The design meets {} stated.",
            if n == 1 {
                "its one requirement".to_string()
            } else {
                format!("all {n} requirements")
            }
        )
    } else {
        format!(
            "The design misses {} of {n} requirements: {}. It is not recommended; the verdict table says by how much.",
            failed.len(),
            failed
                .iter()
                .map(|v| format!(
                    "{} ({} against {} {})",
                    v.quantity,
                    value_text(v),
                    v.sense.symbol(),
                    number(v.limit, &v.unit)
                ))
                .collect::<Vec<_>>()
                .join("; ")
        )
    }
}

/// A number with the precision its unit deserves, and the unit.
pub fn number(x: f64, unit: &str) -> String {
    let digits = match unit {
        "N·m" | "m" => 1,
        "s" | "deg" => 3,
        "deg/s" | "" => 2,
        "1/s" => 4,
        _ => 3,
    };
    if unit == "1/s" {
        format!("{x:+.digits$} {unit}")
    } else if unit.is_empty() {
        format!("{x:.digits$}")
    } else {
        format!("{x:.digits$} {unit}")
    }
}

/// A verdict's value in words ("never" when there is none).
pub fn value_text(v: &Verdict) -> String {
    match v.value {
        Some(x) => number(x, &v.unit),
        None => match v.requirement {
            crate::design::RequirementKind::Settling => "never settles".into(),
            _ => "none (run failed or diverged)".into(),
        },
    }
}

/// The verdict table: requirement, value, limit, pass/fail, margin, the run that decided it.
pub fn verdict_table(r: &DesignRecord) -> TableData {
    Columns::<&Verdict>::new()
        .col("requirement", |v| {
            format!("{} (`{}`)", v.quantity, v.requirement.key())
        })
        .col("value", |v| value_text(v))
        .col("limit", |v| {
            format!("{} {}", v.sense.symbol(), number(v.limit, &v.unit))
        })
        .col("verdict", |v| {
            if v.pass { "PASS".into() } else { "FAIL".into() }
        })
        .col("margin", |v| {
            v.margin
                .filter(|m| m.is_finite())
                .map_or("—".into(), |m| match v.sense {
                    Sense::Below => format!("{:.4} 1/s", m),
                    _ => number(m, &v.unit),
                })
        })
        .col("decided by", |v| v.decided_by.clone())
        .table(&r.verdicts)
}

/// The configuration as a table of quantity and value (mm for positions).
pub fn configuration_table(r: &DesignRecord) -> TableData {
    let c = &r.configuration;
    let mut rows: Vec<(String, String)> = vec![
        (
            "towing point r_cx (forward of CB)".into(),
            format!("{:.1} mm", c.point_x_m * 1e3),
        ),
        (
            "towing point h_c (above CB)".into(),
            format!("{:.1} mm", c.point_height_m * 1e3),
        ),
        (
            "CG x_g (forward of CB)".into(),
            format!("{:.1} mm", c.cg_x_m * 1e3),
        ),
        (
            "CG z_g (below CB)".into(),
            format!("{:.1} mm", c.cg_z_m * 1e3),
        ),
        (
            "elevator area (each)".into(),
            if c.elevator_area_m2 == c.file_elevator_area_m2 {
                format!("{:.4} m² (the file's)", c.elevator_area_m2)
            } else {
                format!(
                    "{:.4} m² (resized from the file's {:.4} m²)",
                    c.elevator_area_m2, c.file_elevator_area_m2
                )
            },
        ),
        ("fin area (each)".into(), format!("{:.4} m²", c.fin_area_m2)),
        (
            "pitch gains K_p, K_d, K_i".into(),
            format!(
                "{:.4}, {:.4}, {:.4} ({}; verified with actuators {})",
                c.gains.kp,
                c.gains.kd,
                c.gains.ki,
                c.gains_source.words(),
                c.actuators.join(", ")
            ),
        ),
    ];
    rows.push((
        "roll gains K_pφ, K_dφ, K_iφ".into(),
        match (c.roll_gains, c.roll_source) {
            (Some(g), s) => format!(
                "{:.4}, {:.4}, {:.4} ({})",
                g.kp,
                g.kd,
                g.ki,
                match s {
                    RollSource::File => "the file's",
                    RollSource::TunedLoopStable => "roll tune, every loop stable",
                    RollSource::TunedRollMode => "roll tune, roll mode stable",
                    RollSource::None => "",
                }
            ),
            (None, _) => "none: no roll control (both elevators follow the pitch command)".into(),
        },
    ));
    Columns::<&(String, String)>::new()
        .col("quantity", |r| r.0.clone())
        .col("value", |r| r.1.clone())
        .table(&rows)
}

/// `text` with its first letter capitalised.
pub fn sentence(text: &str) -> String {
    let mut c = text.chars();
    match c.next() {
        Some(f) => f.to_uppercase().chain(c).collect(),
        None => String::new(),
    }
}

/// The pipeline's steps as list items.
pub fn step_items(r: &DesignRecord) -> Vec<String> {
    r.steps
        .iter()
        .map(|s| {
            format!(
                "**{}**: {}. {}.",
                s.step.words(),
                s.outcome,
                sentence(&s.reason)
            )
        })
        .collect()
}

/// The box that opens the report.
pub fn design_box(doc: &mut Document, r: &DesignRecord) {
    doc.heading(1, box_title(r));
    doc.para(answer_line(r));
    doc.table(configuration_table(r));
    doc.para("**Requirements**, each judged on the configuration above with the nonlinear models (step runs from trim, cable runs in the sea states, 6-DOF roll steps):");
    doc.table(verdict_table(r));
    if !r.risks.is_empty() {
        doc.para("**Known risks** (what the verdicts leave out):");
        doc.list(r.risks.clone());
    }
    doc.para("**How it was chosen** (`towfish-opt design`, step by step):");
    doc.list(step_items(r));
}
