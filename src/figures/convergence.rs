//! Best cost against iteration for a black-box tuner.

use plotters::coord::ranged1d::{AsRangedCoord, ValueFormatter};
use plotters::prelude::*;

use super::FigureError;
use super::draw::{self, PixelMap, Stroke};
use super::style::{FONT, HEIGHT, TITLE_SIZE, WIDTH, colour, house_mesh, tick_label};

/// Scale of the cost axis.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum YScale {
    Linear,
    /// Logarithmic; every cost must be > 0.
    Log,
}

/// The best-so-far cost as a step line: the running minimum of `points` (iteration, cost),
/// held until the next improvement.
pub fn best_so_far_steps(points: &[(usize, f64)]) -> Vec<(f64, f64)> {
    let mut out: Vec<(f64, f64)> = Vec::with_capacity(2 * points.len());
    let mut best = f64::INFINITY;
    for &(i, c) in points {
        let x = i as f64;
        if let Some(&(_, prev)) = out.last() {
            out.push((x, prev));
        }
        best = best.min(c);
        if out.last().is_none_or(|&(_, y)| y != best) {
            out.push((x, best));
        }
    }
    out
}

/// Best cost against progress, 800×500 px: the running minimum of the costs in `points`
/// (step, cost) as a step line, on a linear or log cost axis described by `y_label` (give
/// its unit); the steps are described by [`CONVERGENCE_X_LABEL`] (candidates evaluated). The
/// reader should look at where the curve flattens: work past that point bought little.
pub fn convergence(
    points: &[(usize, f64)],
    y_label: &str,
    scale: YScale,
) -> Result<String, FigureError> {
    let series = "best cost";
    if let Some(index) = points.iter().position(|p| !p.1.is_finite()) {
        return Err(FigureError::NonFinite {
            series: series.into(),
            index,
        });
    }
    if points.is_empty() {
        return Err(FigureError::NoData {
            figure: "convergence".into(),
        });
    }
    let steps = best_so_far_steps(points);
    let x0 = points.iter().map(|p| p.0).min().unwrap_or(0) as f64;
    let x1 = (points.iter().map(|p| p.0).max().unwrap_or(0) as f64).max(x0 + 1.0);
    let lo = steps.iter().map(|p| p.1).fold(f64::INFINITY, f64::min);
    let hi = steps.iter().map(|p| p.1).fold(f64::NEG_INFINITY, f64::max);
    let mut svg = String::new();
    let layer;
    {
        let root = SVGBackend::with_string(&mut svg, (WIDTH, HEIGHT)).into_drawing_area();
        root.fill(&WHITE).map_err(FigureError::draw)?;
        match scale {
            YScale::Linear => {
                let pad = if hi > lo { 0.05 * (hi - lo) } else { 1.0 };
                let step = (hi - lo + 2.0 * pad) / 8.0;
                let fmt = move |v: &f64| tick_label(*v, step);
                layer = draw(
                    &root,
                    (x0, x1),
                    (lo - pad)..(hi + pad),
                    (lo - pad, hi + pad, false),
                    &fmt,
                    y_label,
                    &steps,
                )?;
            }
            YScale::Log => {
                if let Some(index) = points.iter().position(|p| p.1 <= 0.0) {
                    return Err(FigureError::NonPositive {
                        series: series.into(),
                        index,
                    });
                }
                let (a, b) = if hi > lo {
                    (lo / 1.2, hi * 1.2)
                } else {
                    (lo / 2.0, hi * 2.0)
                };
                let fmt = |v: &f64| format!("{v:.3e}");
                layer = draw(
                    &root,
                    (x0, x1),
                    (a..b).log_scale(),
                    (a, b, true),
                    &fmt,
                    y_label,
                    &steps,
                )?;
            }
        }
        root.present().map_err(FigureError::draw)?;
    }
    Ok(draw::insert(svg, &layer))
}

/// The axes with plotters; the step line, at sub-pixel precision, comes back as SVG to insert.
/// `(y_lo, y_hi, log)` restate `y` for the pixel mapping.
#[allow(clippy::too_many_arguments)]
fn draw<Y>(
    root: &DrawingArea<SVGBackend, plotters::coord::Shift>,
    (x0, x1): (f64, f64),
    y: Y,
    (y_lo, y_hi, log): (f64, f64, bool),
    y_fmt: &dyn Fn(&f64) -> String,
    y_label: &str,
    steps: &[(f64, f64)],
) -> Result<String, FigureError>
where
    Y: AsRangedCoord<Value = f64>,
    Y::CoordDescType: ValueFormatter<f64>,
{
    let mut chart = ChartBuilder::on(root)
        .caption("Tuner convergence: best cost so far", (FONT, TITLE_SIZE))
        .margin(12)
        .margin_right(24)
        .x_label_area_size(45)
        .y_label_area_size(80)
        .build_cartesian_2d(x0..x1, y)
        .map_err(FigureError::draw)?;
    let x_fmt = |v: &f64| format!("{v:.0}");
    house_mesh(&mut chart.configure_mesh())
        .x_labels(10)
        .y_labels(8)
        .x_label_formatter(&x_fmt)
        .y_label_formatter(y_fmt)
        .x_desc(CONVERGENCE_X_LABEL)
        .y_desc(y_label)
        .draw()
        .map_err(FigureError::draw)?;
    let map = PixelMap::new(
        chart.plotting_area().get_pixel_range(),
        (x0, x1),
        (y_lo, y_hi),
        log,
    );
    let mut layer = String::new();
    draw::polyline(
        &mut layer,
        steps.iter().map(|&p| map.map(p)),
        &Stroke::Data {
            colour: colour(0),
            dashed: false,
        },
        None,
    );
    Ok(layer)
}

/// What the steps of a convergence figure count.
pub const CONVERGENCE_X_LABEL: &str = "candidates evaluated";

/// Caption for [`convergence`].
pub fn convergence_caption(y_label: &str) -> String {
    format!(
        "The {y_label} found so far, against the number of candidates evaluated. Where the step \
         line flattens, further search bought little."
    )
}
