//! Report sections of the static balance: analytic limits, the case table, the region map,
//! the max-margin placement and the elevator size.

use super::ReportError;
use super::document::Document;
use super::fmt::f;
use super::tables;
use crate::analysis::PlaceReport;
use crate::figures::{region_map, region_map_caption};
use crate::placement::PlacementStatus;
use crate::problem::Problem;

pub fn limits_section(doc: &mut Document, r: &PlaceReport) {
    doc.heading(1, "Static balance: capacity and the paper's limits");
    doc.para(
        "Elevator capacity M_e,max = n·l_e·½ρsu²·C_Lδ·δ_max, and the analytic limits of seed Eq. 7–9 generalised to each \
         condition's speed, tow force, pitch target and disturbance (MODEL.md §3): the towing-point range with CG = CB, the \
         CG range with the towing point over CB, the towing-point ranges at those CG limits, and the zero-elevator line.",
    );
    doc.table_data(tables::limits_table(r));
    if let Some(n) = r.conditions.first() {
        let weakest = r
            .conditions
            .iter()
            .min_by(|a, b| a.capacity_nm.total_cmp(&b.capacity_nm))
            .expect("non-empty");
        doc.para(format!(
            "**Conclusion.** At `{}` the elevators hold the towfish with CG = CB for towing points between {:.5} m and {:.5} m \
             (the paper rounds these to −0.12 and 0.14 m), and with the towing point over CB for CG positions between {:.5} m \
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
    doc.para("Case letters as MODEL.md §4 reads seed Fig. 3. Margin = M_e,max − |M_trim + M_d|; negative means the elevators cannot hold the condition there.");
    doc.table_data(tables::case_table(r));
    let req = p.placement.required_margin;
    let mut lines = Vec::new();
    for pt in &r.points {
        let short: Vec<String> = pt
            .entries
            .iter()
            .filter(|e| e.margin_nm < req)
            .map(|e| format!("`{}` ({:.1} N·m)", e.condition, e.margin_nm))
            .collect();
        let worst = pt
            .entries
            .iter()
            .map(|e| e.margin_nm)
            .fold(f64::INFINITY, f64::min);
        lines.push(if short.is_empty() {
            format!(
                "({}) keeps at least {:.1} N·m everywhere, above the required {req} N·m.",
                pt.name, worst
            )
        } else {
            format!(
                "({}) leaves less than the required {req} N·m at {}.",
                pt.name,
                short.join(", ")
            )
        });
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
        &[
            "status",
            "r_cx [m]",
            "x_g [m]",
            "h_c [m]",
            "z_g [m]",
            "worst margin [N·m]",
            "worst margin [deg]",
            "best possible [N·m]",
            "binding",
        ],
        vec![vec![
            status_text(m.status).into(),
            f(m.design.r_cx, 5),
            f(m.design.x_g, 5),
            f(m.design.h_c, 4),
            f(m.design.z_g, 4),
            f(m.worst_margin_nm, 2),
            f(m.worst_margin_deg, 2),
            f(m.best_margin_nm, 2),
            m.binding.join(", "),
        ]],
    );
    doc.table_data(tables::margins_table(m));
    let verdict = match m.status {
        PlacementStatus::Feasible => format!(
            "keeps every condition above the required {} N·m",
            r.required_margin_nm
        ),
        PlacementStatus::BelowRequiredMargin => format!(
            "holds every condition, but not all with the required {} N·m",
            r.required_margin_nm
        ),
        PlacementStatus::Infeasible => format!("cannot hold {}", m.unmeetable.join(", ")),
    };
    doc.para(format!(
        "**Conclusion.** The best placement in the box {verdict}; its worst case is {:.1} N·m ({:.1}° of elevator left), set by {}. \
         Moving ballast or the tow point along the zero-elevator line changes little; moving across it costs margin at about \
         f_cz ≈ {:.0} N·m per metre of r_cx.",
        m.worst_margin_nm,
        m.worst_margin_deg,
        m.binding.join(" and "),
        r.conditions.first().map_or(0.0, |c| c.force_up_n)
    ));

    doc.heading(2, "Smallest elevator");
    doc.table_data(tables::area_table(r));
    doc.para(format!(
        "**Conclusion.** With the placement free in the box, elevators of {:.4} m² each ({:.0} % of the current {:.4} m²) still keep \
         {} N·m at every condition. {}",
        r.minimum_area.area_m2,
        100.0 * r.minimum_area.area_ratio,
        r.elevator_area_m2,
        r.required_margin_nm,
        r.fixed_areas
            .iter()
            .filter(|fa| fa.minimum_area.area_ratio > 1.0)
            .map(|fa| format!("At `{}` the elevators would have to grow {:.2}×.", fa.name, fa.minimum_area.area_ratio))
            .collect::<Vec<_>>()
            .join(" ")
    ));
}

pub fn status_text(s: PlacementStatus) -> &'static str {
    match s {
        PlacementStatus::Feasible => "feasible",
        PlacementStatus::BelowRequiredMargin => "below required margin",
        PlacementStatus::Infeasible => "infeasible",
    }
}
