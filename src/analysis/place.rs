//! `place`: analytic limits, the case table, max-margin placement and elevator capacity.

use serde::Serialize;

use super::roll::{RollSummary, roll_summary};
use crate::model::{Design, Interval};
use crate::placement::{
    AreaResult, DesignSpace, MaxMarginResult, PlacementError, PlacementStatus, max_margin,
    minimum_area,
};
use crate::problem::Problem;
use crate::statics::{AnalyticLimits, Balance, analytic_limits, case_of};

/// One operating condition with its capacity and the paper's analytic limits (Kim et al. 2020, Eq. 7–9).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ConditionSummary {
    pub name: String,
    pub speed_mps: f64,
    pub force_forward_n: f64,
    pub force_up_n: f64,
    pub pitch_target_deg: f64,
    pub disturbance_nm: f64,
    /// M_e,max, N·m.
    pub capacity_nm: f64,
    /// Seed Eq. 7: r_cx range with CG = CB, m.
    pub rcx_at_cg_cb_m: Interval,
    /// Seed Eq. 8–9: x_g range with the towing point over CB, m.
    pub xg_at_rcx_zero_m: Interval,
    /// r_cx range at x_g = x_g,min, m.
    pub rcx_at_xg_min_m: Interval,
    /// r_cx range at x_g = x_g,max, m.
    pub rcx_at_xg_max_m: Interval,
    /// Zero-elevator line r_cx = r0 + slope·x_g: r0, m.
    pub zero_line_rcx_at_cg_cb_m: f64,
    /// Its slope, m/m.
    pub zero_line_slope: f64,
    /// The foil table at this condition (absent for the paper's linear foil).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub foil: Option<FoilSummary>,
    /// The tow cable at this condition (MODEL.md section 9), with a `[cable]` and a length
    /// or depth for it.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub cable: Option<ConditionCable>,
}

/// The quasi-static cable at one condition (MODEL.md section 9).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ConditionCable {
    /// What the entry gave (and so what was solved for).
    pub given: crate::model::CableGiven,
    pub length_m: f64,
    /// Towfish below the ship's tow point, m.
    pub depth_m: f64,
    /// Ship's tow point ahead of the towfish, m.
    pub layback_m: f64,
    pub top_tension_n: f64,
}

/// A foil table at one condition (MODEL.md section 8).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FoilSummary {
    /// Re = u·c/ν.
    pub reynolds: f64,
    /// α_s, deg.
    pub stall_deg: f64,
    /// δ_u = min(δ_max, α_s), deg.
    pub usable_deflection_deg: f64,
    /// C_L,u = C_L(δ_u).
    pub usable_lift_coefficient: f64,
}

/// One point of the case table under one condition (MODEL.md section 4).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct CaseEntry {
    pub condition: String,
    pub trim_moment_nm: f64,
    pub trim_elevator_deg: f64,
    pub margin_nm: f64,
    pub margin_deg: f64,
    /// |δ_trim| ≤ δ_u (δ_max for the linear foil): the elevators can hold this condition here.
    pub holds: bool,
    /// With a foil table: δ_u, deg (δ_trim is "beyond stall" past it).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub usable_deflection_deg: Option<f64>,
}

/// A named point with its case letter and its entries per condition.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct PointCases {
    pub name: String,
    pub r_cx_m: f64,
    pub x_g_m: f64,
    pub case: &'static str,
    pub entries: Vec<CaseEntry>,
}

/// The smallest elevator for a fixed placement.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FixedArea {
    pub name: String,
    pub design: Design,
    pub minimum_area: AreaResult,
}

/// Everything `place` answers, in the order it prints.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct PlaceReport {
    pub problem: String,
    pub title: String,
    pub elevator_area_m2: f64,
    pub required_margin_nm: f64,
    pub margin_tolerance_nm: f64,
    pub preferred: Design,
    pub conditions: Vec<ConditionSummary>,
    pub points: Vec<PointCases>,
    pub max_margin: MaxMarginResult,
    /// Smallest elevator with the placement free in the box.
    pub minimum_area: AreaResult,
    /// Smallest elevator at fixed placements: the given one, then each named point.
    pub fixed_areas: Vec<FixedArea>,
    /// Roll statics at the max-margin placement and the roll reserve's cost (MODEL.md
    /// section 11).
    pub roll: RollSummary,
}

impl PlaceReport {
    /// The answer's status: the max-margin placement's.
    pub fn status(&self) -> PlacementStatus {
        self.max_margin.status
    }
}

/// Run every `place` analysis of a problem. `fixed` is the user's fixed placement (the
/// problem's own design when `None`).
pub fn place(p: &Problem, fixed: Option<Design>) -> Result<PlaceReport, PlacementError> {
    let balances = Balance::of_envelope(p);
    let spec = &p.placement;
    let space = DesignSpace::from_spec(spec, p.design());
    let base = p.design();
    let conditions = p
        .envelope
        .iter()
        .zip(&balances)
        .map(|(c, b)| summary(c, b, analytic_limits(b, &base)))
        .collect();
    let points = p
        .points
        .iter()
        .map(|pt| {
            let d = p.design_at(pt.r_cx, pt.x_g);
            PointCases {
                name: pt.name.clone(),
                r_cx_m: pt.r_cx,
                x_g_m: pt.x_g,
                case: case_of(pt.r_cx, pt.x_g).letter(),
                entries: balances.iter().map(|b| case_entry(b, &d)).collect(),
            }
        })
        .collect();
    let mm = max_margin(
        &balances,
        &space,
        &spec.preferred,
        spec.margin_tolerance,
        spec.required_margin,
    )?;
    let area = p.elevators.area;
    let min_area = minimum_area(
        &balances,
        area,
        &space,
        &spec.preferred,
        spec.margin_tolerance,
        spec.required_margin,
    )?;
    let given = fixed.unwrap_or(base);
    let mut fixed_areas = vec![fixed_area(
        "given",
        given,
        &balances,
        area,
        spec.required_margin,
    )?];
    for pt in &p.points {
        fixed_areas.push(fixed_area(
            &pt.name,
            p.design_at(pt.r_cx, pt.x_g),
            &balances,
            area,
            spec.required_margin,
        )?);
    }
    let roll = roll_summary(p, &mm.design, &balances);
    Ok(PlaceReport {
        problem: p.name.clone(),
        title: p.title.clone(),
        elevator_area_m2: area,
        required_margin_nm: spec.required_margin,
        margin_tolerance_nm: spec.margin_tolerance,
        preferred: spec.preferred,
        conditions,
        points,
        max_margin: mm,
        minimum_area: min_area,
        fixed_areas,
        roll,
    })
}

fn fixed_area(
    name: &str,
    d: Design,
    balances: &[Balance],
    area: f64,
    required: f64,
) -> Result<FixedArea, PlacementError> {
    let space = DesignSpace::fixed(d);
    Ok(FixedArea {
        name: name.to_string(),
        design: d,
        minimum_area: minimum_area(balances, area, &space, &d, 0.0, required)?,
    })
}

/// A case-table entry of a design under one balance.
pub fn case_entry(b: &Balance, d: &Design) -> CaseEntry {
    let margin = b.margin(d);
    CaseEntry {
        condition: b.name.clone(),
        trim_moment_nm: b.trim_moment(d),
        trim_elevator_deg: b.trim_elevator_angle(d).to_degrees(),
        margin_nm: margin,
        margin_deg: b.margin_angle(d).to_degrees(),
        holds: margin >= 0.0,
        usable_deflection_deg: b.section.as_ref().map(|_| b.usable_deflection.to_degrees()),
    }
}

fn summary(
    c: &crate::model::OperatingCondition,
    b: &Balance,
    l: AnalyticLimits,
) -> ConditionSummary {
    ConditionSummary {
        name: c.name.clone(),
        speed_mps: c.speed,
        force_forward_n: c.f_cx,
        force_up_n: c.f_cz,
        pitch_target_deg: c.pitch_target.to_degrees(),
        disturbance_nm: c.disturbance,
        capacity_nm: b.capacity,
        rcx_at_cg_cb_m: l.rcx_at_cg_cb,
        xg_at_rcx_zero_m: l.xg_at_rcx_zero,
        rcx_at_xg_min_m: l.rcx_at_xg_min,
        rcx_at_xg_max_m: l.rcx_at_xg_max,
        zero_line_rcx_at_cg_cb_m: l.zero_line_rcx_at_cg_cb,
        zero_line_slope: l.zero_line_slope,
        foil: b.section.as_ref().map(|sec| FoilSummary {
            reynolds: sec.reynolds,
            stall_deg: b.stall_angle.unwrap_or(f64::NAN).to_degrees(),
            usable_deflection_deg: b.usable_deflection.to_degrees(),
            usable_lift_coefficient: b.usable_lift,
        }),
        cable: c.cable.map(|k| ConditionCable {
            given: k.given,
            length_m: k.length,
            depth_m: k.depth,
            layback_m: k.layback,
            top_tension_n: k.top_tension,
        }),
    }
}
