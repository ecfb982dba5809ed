//! Data series for line figures, and their decimation for SVG.

use super::FigureError;

/// How a series is stroked.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum LineStyle {
    Solid,
    Dashed,
    /// A reference line such as a limit (±δ_max): thin, dotted and neutral grey in every
    /// figure, taking no palette colour; limit lines with the same label share one legend
    /// entry.
    Limit,
}

/// One named line: (x, y) points in increasing x, in the axis units.
#[derive(Debug, Clone, PartialEq)]
pub struct Series {
    /// Legend entry.
    pub label: String,
    pub points: Vec<(f64, f64)>,
    pub style: LineStyle,
}

impl Series {
    pub fn solid(label: impl Into<String>, points: Vec<(f64, f64)>) -> Self {
        Self {
            label: label.into(),
            points,
            style: LineStyle::Solid,
        }
    }

    pub fn dashed(label: impl Into<String>, points: Vec<(f64, f64)>) -> Self {
        Self {
            label: label.into(),
            points,
            style: LineStyle::Dashed,
        }
    }

    /// A reference line (see [`LineStyle::Limit`]).
    pub fn limit(label: impl Into<String>, points: Vec<(f64, f64)>) -> Self {
        Self {
            label: label.into(),
            points,
            style: LineStyle::Limit,
        }
    }
}

/// Reduce a series in increasing x to at most four points per column of `columns` equal
/// x-bins: the first, the minimum, the maximum and the last point of each bin, in their
/// original order. At one column per pixel the drawn line looks the same as the full series
/// (every bin's vertical extent and the joins between bins are kept), and the global minimum
/// and maximum always survive. Series with no more than 4·`columns` points come back unchanged.
pub fn decimate(points: &[(f64, f64)], columns: usize) -> Vec<(f64, f64)> {
    let columns = columns.max(1);
    if points.len() <= 4 * columns {
        return points.to_vec();
    }
    let x0 = points[0].0;
    let x1 = points[points.len() - 1].0;
    let width = x1 - x0;
    #[allow(clippy::neg_cmp_op_on_partial_ord)] // also catches NaN
    if !(width > 0.0) {
        return points.to_vec();
    }
    let bin_of = |x: f64| (((x - x0) / width * columns as f64) as usize).min(columns - 1);
    let mut out = Vec::with_capacity(4 * columns);
    let mut start = 0;
    while start < points.len() {
        let bin = bin_of(points[start].0);
        let mut end = start + 1;
        while end < points.len() && bin_of(points[end].0) == bin {
            end += 1;
        }
        let chunk = &points[start..end];
        let (mut imin, mut imax) = (0, 0);
        for (i, p) in chunk.iter().enumerate() {
            if p.1 < chunk[imin].1 {
                imin = i;
            }
            if p.1 > chunk[imax].1 {
                imax = i;
            }
        }
        let mut keep = [0, imin, imax, chunk.len() - 1];
        keep.sort_unstable();
        let mut last = usize::MAX;
        for k in keep {
            if k != last {
                out.push(chunk[k]);
                last = k;
            }
        }
        start = end;
    }
    out
}

/// Check every series is finite and at least one has points.
pub(crate) fn validate(figure: &str, series: &[Series]) -> Result<(), FigureError> {
    for s in series {
        if let Some(index) = s
            .points
            .iter()
            .position(|(x, y)| !x.is_finite() || !y.is_finite())
        {
            return Err(FigureError::NonFinite {
                series: s.label.clone(),
                index,
            });
        }
    }
    if series.iter().all(|s| s.points.is_empty()) {
        return Err(FigureError::NoData {
            figure: figure.to_string(),
        });
    }
    Ok(())
}

/// The smallest range holding every point of every series: ((x_lo, x_hi), (y_lo, y_hi)), the
/// y range padded by 5 % and widened to ±1 around a constant.
pub(crate) fn bounds(series: &[Series]) -> ((f64, f64), (f64, f64)) {
    let mut x = (f64::INFINITY, f64::NEG_INFINITY);
    let mut y = (f64::INFINITY, f64::NEG_INFINITY);
    for (px, py) in series.iter().flat_map(|s| s.points.iter()) {
        x = (x.0.min(*px), x.1.max(*px));
        y = (y.0.min(*py), y.1.max(*py));
    }
    if x.1 <= x.0 {
        x = (x.0 - 1.0, x.0 + 1.0);
    }
    let pad = 0.05 * (y.1 - y.0);
    y = if pad > 0.0 {
        (y.0 - pad, y.1 + pad)
    } else {
        (y.0 - 1.0, y.0 + 1.0)
    };
    (x, y)
}
