//! `towfish-opt place`: print the [`PlaceReport`] as tables or JSON.

use clap::Args;
use towfish_opt::analysis::{PlaceReport, place};
use towfish_opt::placement::PlacementStatus;
use towfish_opt::tuning::{PlacementSea, placement_sea};

use super::args::{OutputArgs, ProblemArg};
use super::table::Table;
use super::{CliError, Outcome, bounded_flag, load_problem};
use towfish_opt::report::tables::{self, Columns};

#[derive(Args, Debug)]
pub struct PlaceArgs {
    #[command(flatten)]
    problem: ProblemArg,
    #[command(flatten)]
    output: OutputArgs,
    /// Fixed towing-point position r_cx (m forward of CB) for the fixed-placement elevator size.
    #[arg(long, allow_hyphen_values = true)]
    rcx: Option<f64>,
    /// Fixed CG position x_g (m forward of CB) for the fixed-placement elevator size.
    #[arg(long, allow_hyphen_values = true)]
    xg: Option<f64>,
    /// Also the spectral pitch RMS each placement (max margin, every [[point]]) sees in the
    /// tuning sea states with the file's gains (MODEL.md section 10).
    #[arg(long)]
    sea: bool,
}

/// `place --json --sea`: the place report's fields, then `sea`.
#[derive(serde::Serialize)]
struct WithSea<'a> {
    #[serde(flatten)]
    report: &'a PlaceReport,
    sea: &'a [PlacementSea],
}

pub fn run(a: PlaceArgs) -> Result<Outcome, CliError> {
    let p = load_problem(&a.problem.path)?;
    let mut fixed = p.design();
    use towfish_opt::problem::bounds::POSITION_M;
    if let Some(r) = bounded_flag("--rcx", a.rcx, &POSITION_M)? {
        fixed.r_cx = r;
    }
    if let Some(x) = bounded_flag("--xg", a.xg, &POSITION_M)? {
        fixed.x_g = x;
    }
    if a.sea && p.tuning.as_ref().is_none_or(|t| t.sea.is_none()) {
        return Err(CliError::PlaceSeaNeeds);
    }
    let report = place(&p, Some(fixed))?;
    if a.sea {
        let sea = placement_sea(&p, report.max_margin.design)?;
        let both = WithSea {
            report: &report,
            sea: &sea,
        };
        super::emit(a.output.json, &both, || render(&report) + &render_sea(&sea));
    } else {
        super::emit(a.output.json, &report, || render(&report));
    }
    Ok(match report.status() {
        PlacementStatus::Feasible => Outcome::Ok,
        _ => Outcome::DesignInfeasible,
    })
}

fn render(r: &PlaceReport) -> String {
    let mut out = format!("Problem {} — {}\n\n", r.problem, r.title);

    out.push_str("1a. Elevator capacity and the zero-elevator line, per condition\n");
    out.push_str(&Table::from_data(tables::capacity_table(r)).render());
    out.push_str(
        "\n1b. The paper's analytic limits (Kim et al. 2020, Eq. 7-9, generalised in MODEL.md section 3)\n",
    );
    out.push_str(&Table::from_data(tables::limits_table(r)).render());

    if !r.points.is_empty() {
        out.push_str("\n2. Case table (MODEL.md section 4): trim moment, trim elevator, margin\n");
        let t = Table::from_data(tables::case_table(r));
        out.push_str(&t.render());
    }

    out.push_str(&format!(
        "\n3. Max-margin placement (clarabel LP; the point nearest the preferred ({:.4}, {:.4}) within {} N·m)\n",
        r.preferred.r_cx, r.preferred.x_g, r.margin_tolerance_nm
    ));
    out.push_str(&render_placement(r));

    out.push_str(&format!(
        "\n4. Smallest elevator keeping {} N·m at every condition (current area {} m² each)\n",
        r.required_margin_nm, r.elevator_area_m2
    ));
    let t = Table::from_data(tables::area_table(r));
    out.push_str(&t.render());
    out.push_str(&render_roll(r));
    out
}

/// The roll block (MODEL.md section 11): the reserve, then per condition K_φ, the frequencies
/// and the pitch capacity the reserve costs.
fn render_roll(r: &PlaceReport) -> String {
    let roll = &r.roll;
    let mut out = format!(
        "\n5. Roll statics at the max-margin placement (MODEL.md section 11; h_c = {:.4} m, \
         z_g = {:.4} m)\nroll reserve: {:.2} deg of each elevator kept for roll; the capacities \
         above are at δ_u less it\n",
        roll.design.h_c, roll.design.z_g, roll.roll_reserve_deg
    );
    out.push_str(&Table::from_data(tables::roll_table(r)).render());
    let unstable: Vec<&str> = roll
        .conditions
        .iter()
        .filter(|e| !e.statics.stable)
        .map(|e| e.statics.condition.as_str())
        .collect();
    if !unstable.is_empty() {
        out.push_str(&format!(
            "STATICALLY UNSTABLE IN ROLL (K_φ ≤ 0): {}\n",
            unstable.join(", ")
        ));
    }
    out
}

/// `--sea`: one row per design, per sea state its worst spectral pitch RMS and where.
fn render_sea(rows: &[PlacementSea]) -> String {
    let mut states: Vec<&str> = Vec::new();
    for r in rows {
        if !states.contains(&r.sea_state.as_str()) {
            states.push(&r.sea_state);
        }
    }
    // One row per design: its records, consecutive in `rows`.
    let mut designs: Vec<Vec<&PlacementSea>> = Vec::new();
    for r in rows {
        match designs.last_mut() {
            Some(d) if d[0].design == r.design => d.push(r),
            _ => designs.push(vec![r]),
        }
    }
    let mut columns = Columns::<Vec<&PlacementSea>>::new()
        .col("design", |d| d[0].design.clone())
        .col("r_cx [m]", |d| format!("{:.5}", d[0].r_cx_m))
        .col("x_g [m]", |d| format!("{:.5}", d[0].x_g_m));
    fn of<'a>(d: &[&'a PlacementSea], state: &str) -> Option<&'a PlacementSea> {
        d.iter().find(|r| r.sea_state == state).copied()
    }
    for s in &states {
        columns = columns
            .col(format!("{s} θ_rms [deg]"), move |d| match of(d, s) {
                Some(PlacementSea {
                    spectral_pitch_rms_deg: Some(rms),
                    worst_scenario: Some(_),
                    ..
                }) => format!("{rms:.4}"),
                _ => "—".into(),
            })
            .col(format!("{s} worst in"), move |d| match of(d, s) {
                Some(PlacementSea {
                    spectral_pitch_rms_deg: Some(_),
                    worst_scenario: Some(w),
                    ..
                }) => w.clone(),
                Some(r) => r.short_failure().unwrap_or_else(|| "failed".into()),
                None => "failed".into(),
            });
    }
    let mut out = format!(
        "\n6. Sea states (MODEL.md section 10): worst spectral pitch RMS over the tuning conditions and actuators, the file's gains\n{}",
        Table::from_data(columns.table(designs)).render()
    );
    // Each failure in full, once, with the designs it stops.
    let mut failures: Vec<(&str, Vec<&str>)> = Vec::new();
    for r in rows {
        if let Some(f) = &r.failure {
            match failures.iter_mut().find(|(t, _)| t == f) {
                Some((_, designs)) if designs.contains(&r.design.as_str()) => {}
                Some((_, designs)) => designs.push(&r.design),
                None => failures.push((f, vec![&r.design])),
            }
        }
    }
    for (text, designs) in failures {
        out.push_str(&format!("{}: {text}\n", designs.join(", ")));
    }
    out
}

fn render_placement(r: &PlaceReport) -> String {
    let (m, required) = (&r.max_margin, r.required_margin_nm);
    let d = m.design;
    let mut out = format!(
        "status: {}\npoint: r_cx = {:.5} m, x_g = {:.5} m, h_c = {:.4} m, z_g = {:.4} m\n\
         worst-case margin: {:.2} N·m ({:.2} deg); best possible {:.2} N·m; required {:.1} N·m\n\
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
    let t = Table::from_data(tables::margins_table(m, &r.conditions));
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
