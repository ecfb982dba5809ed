//! `towfish-opt place`: print the [`PlaceReport`] as tables or JSON.

use std::path::PathBuf;

use clap::Args;
use towfish_opt::analysis::{PlaceReport, place};
use towfish_opt::placement::{MaxMarginResult, PlacementStatus};

use super::table::{Table, f};
use super::{CliError, Outcome, finite_flag, load_problem};

#[derive(Args, Debug)]
pub struct PlaceArgs {
    /// Problem file (TOML); the built-in paper problem (kim2020) when omitted.
    problem: Option<PathBuf>,
    /// Print one JSON document instead of tables.
    #[arg(long)]
    json: bool,
    /// Fixed towing-point position r_cx (m forward of CB) for the fixed-placement elevator size.
    #[arg(long, allow_negative_numbers = true)]
    rcx: Option<f64>,
    /// Fixed CG position x_g (m forward of CB) for the fixed-placement elevator size.
    #[arg(long, allow_negative_numbers = true)]
    xg: Option<f64>,
}

pub fn run(a: PlaceArgs) -> Result<Outcome, CliError> {
    let p = load_problem(&a.problem)?;
    let mut fixed = p.design();
    if let Some(r) = finite_flag("--rcx", a.rcx)? {
        fixed.r_cx = r;
    }
    if let Some(x) = finite_flag("--xg", a.xg)? {
        fixed.x_g = x;
    }
    let report = place(&p, Some(fixed))?;
    if a.json {
        println!(
            "{}",
            serde_json::to_string_pretty(&report).expect("a report serialises")
        );
    } else {
        print!("{}", render(&report));
    }
    Ok(match report.status() {
        PlacementStatus::Feasible => Outcome::Ok,
        _ => Outcome::DesignInfeasible,
    })
}

fn render(r: &PlaceReport) -> String {
    let mut out = format!("Problem {} — {}\n\n", r.problem, r.title);

    out.push_str(
        "1. Elevator capacity and the paper's analytic limits (seed Eq. 7-9), per condition\n",
    );
    let mut t = Table::new(&[
        "condition",
        "u m/s",
        "f_cx N",
        "theta_d deg",
        "M_d N.m",
        "M_e,max N.m",
        "r_cx@CG=CB m",
        "x_g@r_cx=0 m",
        "r_cx@x_g,min m",
        "r_cx@x_g,max m",
        "zero line r_cx m",
    ]);
    let iv = |i: &towfish_opt::model::Interval| format!("[{:.5}, {:.5}]", i.lo, i.hi);
    for c in &r.conditions {
        t.row(vec![
            c.name.clone(),
            f(c.speed_mps, 2),
            f(c.force_forward_n, 1),
            f(c.pitch_target_deg, 1),
            f(c.disturbance_nm, 1),
            f(c.capacity_nm, 3),
            iv(&c.rcx_at_cg_cb_m),
            iv(&c.xg_at_rcx_zero_m),
            iv(&c.rcx_at_xg_min_m),
            iv(&c.rcx_at_xg_max_m),
            format!(
                "{:.6} + {:.4} x_g",
                c.zero_line_rcx_at_cg_cb_m, c.zero_line_slope
            ),
        ]);
    }
    out.push_str(&t.render());

    if !r.points.is_empty() {
        out.push_str("\n2. Case table (MODEL.md section 4): trim moment, trim elevator, margin\n");
        let mut t = Table::new(&[
            "point",
            "case",
            "r_cx m",
            "x_g m",
            "condition",
            "M_trim N.m",
            "delta_trim deg",
            "margin N.m",
            "margin deg",
            "holds",
        ]);
        for pt in &r.points {
            for e in &pt.entries {
                t.row(vec![
                    pt.name.clone(),
                    format!("({})", pt.case),
                    f(pt.r_cx_m, 4),
                    f(pt.x_g_m, 4),
                    e.condition.clone(),
                    f(e.trim_moment_nm, 2),
                    f(e.trim_elevator_deg, 2),
                    f(e.margin_nm, 2),
                    f(e.margin_deg, 2),
                    if e.holds { "yes".into() } else { "NO".into() },
                ]);
            }
        }
        out.push_str(&t.render());
    }

    out.push_str(&format!(
        "\n3. Max-margin placement (clarabel LP, then the point nearest the preferred ({:.4}, {:.4}) within {} N.m)\n",
        r.preferred.r_cx, r.preferred.x_g, r.margin_tolerance_nm
    ));
    out.push_str(&render_placement(&r.max_margin, r.required_margin_nm));

    out.push_str(&format!(
        "\n4. Smallest elevator keeping {} N.m at every condition (current area {} m^2 each)\n",
        r.required_margin_nm, r.elevator_area_m2
    ));
    let mut t = Table::new(&[
        "placement",
        "r_cx m",
        "x_g m",
        "h_c m",
        "z_g m",
        "area m^2",
        "x current",
        "worst margin N.m",
    ]);
    let mut row = |name: &str, a: &towfish_opt::placement::AreaResult| {
        let d = a.placement.design;
        t.row(vec![
            name.to_string(),
            f(d.r_cx, 5),
            f(d.x_g, 5),
            f(d.h_c, 4),
            f(d.z_g, 4),
            f(a.area_m2, 6),
            f(a.area_ratio, 3),
            f(a.placement.worst_margin_nm, 2),
        ]);
    };
    row("free in box", &r.minimum_area);
    for fa in &r.fixed_areas {
        row(&format!("fixed: {}", fa.name), &fa.minimum_area);
    }
    out.push_str(&t.render());
    out
}

fn render_placement(m: &MaxMarginResult, required: f64) -> String {
    let d = m.design;
    let mut out = format!(
        "status: {}\npoint: r_cx = {:.5} m, x_g = {:.5} m, h_c = {:.4} m, z_g = {:.4} m\n\
         worst-case margin: {:.2} N.m ({:.2} deg); best possible {:.2} N.m; required {:.1} N.m\n\
         binding: {}\n",
        status_text(m.status),
        d.r_cx,
        d.x_g,
        d.h_c,
        d.z_g,
        m.worst_margin_nm,
        m.worst_margin_deg,
        m.best_margin_nm,
        required,
        m.binding.join(", "),
    );
    if !m.unmeetable.is_empty() {
        out.push_str(&format!(
            "cannot be met anywhere in the box: {}\n",
            m.unmeetable.join(", ")
        ));
    }
    if m.reduced_accuracy {
        out.push_str("note: clarabel reported reduced accuracy (AlmostSolved)\n");
    }
    let mut t = Table::new(&[
        "condition",
        "margin N.m",
        "margin deg",
        "delta_trim deg",
        "best alone N.m",
        "binding",
    ]);
    for c in &m.margins {
        t.row(vec![
            c.condition.clone(),
            f(c.margin_nm, 2),
            f(c.margin_deg, 2),
            f(c.trim_elevator_deg, 2),
            f(c.best_alone_nm, 2),
            if c.binding { "*".into() } else { String::new() },
        ]);
    }
    out.push_str(&t.render());
    out
}

fn status_text(s: PlacementStatus) -> &'static str {
    match s {
        PlacementStatus::Feasible => "feasible (every condition keeps the required margin)",
        PlacementStatus::BelowRequiredMargin => {
            "BELOW REQUIRED MARGIN (every condition can be held, not all with the margin)"
        }
        PlacementStatus::Infeasible => "INFEASIBLE (no placement in the box holds every condition)",
    }
}
