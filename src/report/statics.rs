//! Report sections of the static balance: analytic limits, the case table, the region map,
//! the max-margin placement and the elevator size.

use super::ReportError;
use super::document::Document;
use super::fmt::f;
use super::tables::{self, Columns};
use crate::analysis::PlaceReport;
use crate::figures::{region_map, region_map_caption};
use crate::placement::{MaxMarginResult, PlacementStatus};
use crate::problem::Problem;

pub fn limits_section(doc: &mut Document, r: &PlaceReport) {
    doc.heading(1, "Static balance: capacity and the paper's limits");
    doc.para(
        "Elevator capacity M_e,max = n·l_e·½ρsu²·C_Lδ·δ_max and the zero-elevator line at each condition's speed, tow \
         force, pitch target and disturbance (MODEL.md §3):",
    );
    doc.table(tables::capacity_table(r));
    doc.para(
        "The analytic limits of Kim et al. 2020, Eq. 7–9, generalised the same way (MODEL.md §3): the towing-point range \
         with CG = CB, the CG range with the towing point over CB, and the towing-point ranges at the placement box's CG \
         limits:",
    );
    doc.table(tables::limits_table(r));
    if let Some(n) = r.conditions.first() {
        let weakest = r
            .conditions
            .iter()
            .min_by(|a, b| a.capacity_nm.total_cmp(&b.capacity_nm))
            .expect("non-empty");
        doc.para(format!(
            "**Conclusion.** At `{}` the elevators hold the towfish with CG = CB for towing points between {:.5} m and {:.5} m, and with the towing point over CB for CG positions between {:.5} m \
             and {:.5} m. Capacity grows with speed squared: the weakest condition is `{}` at {:.2} m/s with {:.1} N·m, {:.0} % \
             of the nominal.",
            n.name,
            n.rcx_at_cg_cb_m.lo,
            n.rcx_at_cg_cb_m.hi,
            n.xg_at_rcx_zero_m.lo,
            n.xg_at_rcx_zero_m.hi,
            weakest.name,
            weakest.speed_mps,
            weakest.capacity_nm,
            100.0 * weakest.capacity_nm / n.capacity_nm
        ));
    }
}

pub fn case_section(doc: &mut Document, p: &Problem, r: &PlaceReport) {
    if r.points.is_empty() {
        return;
    }
    doc.heading(1, "The named points and the eight cases");
    doc.para("Case letters as MODEL.md §4 reads Kim et al. 2020, Fig. 3. Margin = M_e,max − |M_trim + M_d|; negative means the elevators cannot hold the condition there.");
    doc.table(tables::case_table(r));
    let req = p.placement.required_margin;
    let mut lines = Vec::new();
    for pt in &r.points {
        let list = |keep: &dyn Fn(f64) -> bool| -> Vec<String> {
            pt.entries
                .iter()
                .filter(|e| keep(e.margin_nm))
                .map(|e| format!("`{}` ({:.1} N·m)", e.condition, e.margin_nm))
                .collect()
        };
        let lost = list(&|m| m < 0.0);
        let short = list(&|m| (0.0..req).contains(&m));
        let worst = pt
            .entries
            .iter()
            .map(|e| e.margin_nm)
            .fold(f64::INFINITY, f64::min);
        let mut line = format!("({}):", pt.name);
        if lost.is_empty() && short.is_empty() {
            line.push_str(&format!(
                " keeps at least {worst:.1} N·m everywhere, above the required {req} N·m."
            ));
        }
        if !lost.is_empty() {
            line.push_str(&format!(
                " cannot hold {} of {} conditions at all: {}.",
                lost.len(),
                pt.entries.len(),
                lost.join(", ")
            ));
        }
        if !short.is_empty() {
            line.push_str(&format!(
                " holds but with less than the required {req} N·m at {}.",
                short.join(", ")
            ));
        }
        lines.push(line);
    }
    doc.para("**Conclusion.**");
    doc.list(lines);
}

pub fn region_section(doc: &mut Document, p: &Problem, r: &PlaceReport) -> Result<(), ReportError> {
    doc.heading(1, "Feasible region");
    doc.figure(
        "region_map.svg",
        region_map(p, r)?,
        region_map_caption(p, r),
    );
    Ok(())
}

pub fn placement_section(doc: &mut Document, p: &Problem, r: &PlaceReport) {
    let m = &r.max_margin;
    doc.heading(1, "Max-margin placement");
    doc.para(format!(
        "A linear program (clarabel) chooses the placement inside the box r_cx ∈ [{}, {}] m, x_g ∈ [{}, {}] m to maximise the \
         worst-case margin over all {} conditions; a second stage picks, among points within {} N·m of the best, the one nearest \
         the preferred design (r_cx = {:.4} m, x_g = {:.4} m).",
        p.placement.r_cx.lo,
        p.placement.r_cx.hi,
        p.placement.x_g.lo,
        p.placement.x_g.hi,
        r.conditions.len(),
        r.margin_tolerance_nm,
        r.preferred.r_cx,
        r.preferred.x_g
    ));
    doc.table(
        Columns::<&MaxMarginResult>::new()
            .col("status", |m| status_text(m.status).into())
            .col("r_cx [m]", |m| f(m.design.r_cx, 5))
            .col("x_g [m]", |m| f(m.design.x_g, 5))
            .col("h_c [m]", |m| f(m.design.h_c, 4))
            .col("z_g [m]", |m| f(m.design.z_g, 4))
            .col("worst margin [N·m]", |m| f(m.worst_margin_nm, 2))
            .col("worst margin [deg]", |m| f(m.worst_margin_deg, 2))
            .col("best possible [N·m]", |m| f(m.best_margin_nm, 2))
            .col("binding", |m| m.binding.join(", "))
            .table([m]),
    );
    doc.table(tables::margins_table(m, &r.conditions));
    let verdict = match m.status {
        PlacementStatus::Feasible => format!(
            "keeps every condition above the required {} N·m",
            r.required_margin_nm
        ),
        PlacementStatus::BelowRequiredMargin => format!(
            "holds every condition, but not all with the required {} N·m",
            r.required_margin_nm
        ),
        PlacementStatus::Infeasible if m.unmeetable.is_empty() => {
            format!("cannot hold {} at the same time", m.binding.join(" and "))
        }
        PlacementStatus::Infeasible => format!("cannot hold {} anywhere", m.unmeetable.join(", ")),
    };
    let left = if m.worst_margin_deg >= 0.0 {
        format!("{:.1}° of elevator left", m.worst_margin_deg)
    } else {
        format!("{:.1}° of elevator short", -m.worst_margin_deg)
    };
    doc.para(format!(
        "**Conclusion.** The best placement in the box {verdict}; its worst case is {:.1} N·m ({left}), set by {}. \
         Moving ballast or the tow point along the zero-elevator line changes little; moving across it costs about {:.0} N·m of \
         margin per metre of r_cx (= f_cz).",
        m.worst_margin_nm,
        m.binding.join(" and "),
        r.conditions.first().map_or(0.0, |c| c.force_up_n)
    ));

    doc.heading(2, "Smallest elevator");
    doc.table(tables::area_table(r));
    let a = &r.minimum_area;
    let verb = if a.area_ratio <= 1.0 {
        "would still keep"
    } else {
        "are needed to keep"
    };
    let fixed: Vec<String> = r
        .fixed_areas
        .iter()
        .filter(|fa| fa.minimum_area.area_ratio > 1.0)
        .map(|fa| {
            let name = if fa.name == "given" {
                "the file's design".to_string()
            } else {
                format!("point {}", fa.name)
            };
            format!(
                "At {name} the elevators would have to grow {:.2}×.",
                fa.minimum_area.area_ratio
            )
        })
        .collect();
    doc.para(format!(
        "**Conclusion.** With the placement free in the box, elevators of {:.4} m² each ({:.0} % of the current {:.4} m²) {verb} \
         {} N·m at every condition. {}",
        a.area_m2,
        100.0 * a.area_ratio,
        r.elevator_area_m2,
        r.required_margin_nm,
        fixed.join(" ")
    ));
}

pub fn status_text(s: PlacementStatus) -> &'static str {
    match s {
        PlacementStatus::Feasible => "feasible",
        PlacementStatus::BelowRequiredMargin => "below required margin",
        PlacementStatus::Infeasible => "infeasible",
    }
}
