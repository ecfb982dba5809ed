//! The report's tow chart (MODEL.md section 9): depth against cable out per envelope speed, the
//! cable's shape at the design speed, and the tow table, when the problem has a `[cable]`.

use super::ReportError;
use super::document::Document;
use super::fmt::f;
use super::tables::{self, Columns};
use crate::analysis::{
    CableSummary, LengthForDepthAt, TowError, TowReport, TowRequest, TowSpeed, envelope_speeds,
    length_for_depth_at, speed_at, tow, tow_chart,
};
use crate::cable::RTOL;
use crate::figures::{
    cable_shapes, cable_shapes_caption, speed_label, speed_text, tow_chart as chart_figure,
    tow_chart_caption,
};
use crate::problem::Problem;

/// Points per tow-chart line.
const CHART_POINTS: usize = 60;

/// The tow chart's extent without a winch or a cable length, m.
const DEFAULT_REACH_M: f64 = 600.0;

/// The section, and the tow table it prints (`None` without a `[cable]`).
pub fn tow_section(doc: &mut Document, p: &Problem) -> Result<Option<TowReport>, ReportError> {
    let Some(cable) = &p.cable else {
        return Ok(None);
    };
    // The chart spans the winch, else twice the cable out, else DEFAULT_REACH_M.
    let reach = cable
        .max_length
        .or(cable.length.map(|l| 2.0 * l))
        .unwrap_or(DEFAULT_REACH_M);
    let mut lengths: Vec<f64> = (0..=CHART_POINTS)
        .map(|i| reach * i as f64 / CHART_POINTS as f64)
        .chain(cable.length)
        .collect();
    lengths.sort_by(f64::total_cmp);
    lengths.dedup();
    let speeds = envelope_speeds(p);
    let curves = tow_chart(p, cable, &speeds, &lengths).map_err(TowError::from)?;

    doc.heading(1, "Tow chart: depth, layback and tension from the cable");
    doc.para(format!(
        "Beyond the paper, which stops at the towfish: the tow cable in steady tow, quasi-static (MODEL.md §9). Cable \
         {}, in water of {} kg/m³. At its lower end the cable pulls the towfish with each condition's tow force f_cx \
         forward and f_cz up (the figure's caption lists them), which sets the cable's tension and angle there; the \
         equations are integrated up the cable to the ship (adaptive Dormand–Prince 5(4), relative tolerance {RTOL:e}). \
         Depth is below the ship's tow point: add the tow point's own height for the depth below the sea surface.",
        tables::cable_text(&CableSummary::of(cable)),
        p.water.density,
    ));
    doc.figure(
        "tow_chart.svg",
        chart_figure(&curves, cable.length)?,
        tow_chart_caption(&curves, cable.length),
    );

    // The chart as a manual's table: depth / layback per cable length and speed.
    let rows_at: Vec<f64> = (1..=6).map(|i| reach * i as f64 / 6.0).collect();
    let grid = tow_chart(p, cable, &speeds, &rows_at).map_err(TowError::from)?;
    let mut columns = Columns::<(usize, &f64)>::new().col("cable out [m]", |(_, l)| f(**l, 0));
    for (s, c) in speeds.iter().zip(&grid) {
        columns = columns.col(
            format!("depth / layback at {} m/s [m]", speed_text(s.speed)),
            move |(j, _)| {
                let t = c.tops[*j];
                format!("{} / {}", f(t.depth, 1), f(t.layback, 1))
            },
        );
    }
    doc.table(columns.table(rows_at.iter().enumerate()));

    let design = speed_at(p, p.tow.speed);
    // Half, once and twice the cable out (within the chart), else a quarter, half and all of it.
    let shape_lengths = match cable.length {
        Some(l) => [0.5 * l, l, (2.0 * l).min(reach)],
        None => [0.25 * reach, 0.5 * reach, reach],
    };
    let towed = design.towed(p, cable);
    let shapes = shape_lengths
        .iter()
        .map(|&l| {
            let grid: Vec<f64> = (0..=100).map(|i| l * i as f64 / 100.0).collect();
            towed.at_lengths(&grid)
        })
        .collect::<Result<Vec<_>, _>>()
        .map_err(TowError::from)?;
    doc.figure(
        "cable_shapes.svg",
        cable_shapes(&design, &shapes)?,
        cable_shapes_caption(&design, towed.critical_angle().to_degrees()),
    );

    let report = match tow(p, &TowRequest::default()) {
        Ok(r) => r,
        Err(TowError::NoLength) => {
            doc.para(format!(
                "The cable has no `length_m` and no condition gives one, so there is no tow table at a cable length; \
                 the chart above covers lengths up to {} m{}.",
                f(reach, 0),
                if cable.max_length.is_some() {
                    ", the winch's"
                } else {
                    ""
                }
            ));
            return Ok(None);
        }
        Err(e) => return Err(e.into()),
    };
    doc.para(
        "Each envelope condition at its own cable out (its `cable_length_m` or `depth_m`, else the cable's `length_m`; \
         status `overloaded` when the top tension exceeds the breaking load):"
            .to_string(),
    );
    doc.table(tables::tow_table(&report));
    doc.para(conclusion(p, &report)?);
    Ok(Some(report))
}

/// What the table means for the operator: the design speed's depth and tension, and the cable
/// the fastest speed needs for the same depth.
fn conclusion(p: &Problem, r: &TowReport) -> Result<String, ReportError> {
    let Some(design) = r
        .points
        .iter()
        .find(|q| q.speed_mps == p.tow.speed)
        .or(r.points.first())
    else {
        return Ok(String::new());
    };
    let sf = design.safety_factor.map_or(String::new(), |s| {
        format!(", a safety factor of {}", f(s, 2))
    });
    let mut text = format!(
        "**Conclusion.** At {} m/s with {} m of cable out the towfish tows {} m below the ship's tow point and {} m \
         behind it; the cable's top tension is {} N{sf}, {} times the towfish's own pull.",
        speed_text(design.speed_mps),
        f(design.length_m, 0),
        f(design.depth_m, 1),
        f(design.layback_m, 1),
        f(design.top_tension_n, 0),
        f(design.top_tension_n / design.towfish_tension_n, 2),
    );
    if let Some(fast) = r.points.last().filter(|q| q.speed_mps > design.speed_mps) {
        let s = TowSpeed {
            conditions: fast.conditions.clone(),
            speed: fast.speed_mps,
            f_cx: fast.force_forward_n,
            f_cz: fast.force_up_n,
        };
        match length_for_depth_at(p, &s, design.depth_m)? {
            LengthForDepthAt::Reached(l) => text.push_str(&format!(
                " Holding that depth at {} needs {} m of cable; with {} m out it tows at {} m.",
                speed_label(&s),
                f(l, 0),
                f(fast.length_m, 0),
                f(fast.depth_m, 1)
            )),
            LengthForDepthAt::Beyond(max) => text.push_str(&format!(
                " Holding that depth at {} would need more than {} m of cable{}.",
                speed_label(&s),
                f(max, 0),
                if p.cable.as_ref().is_some_and(|c| c.max_length.is_some()) {
                    ", all the winch holds"
                } else {
                    ""
                }
            )),
        }
    }
    Ok(text)
}
