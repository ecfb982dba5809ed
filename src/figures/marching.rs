//! Contours of a function sampled on a rectangular grid (marching squares).
//!
//! Each grid cell whose four corners all have a value is cut by the level: the corners above
//! the level are told from those below, and every cell edge with one of each holds a contour
//! point, placed by linear interpolation along the edge. A cell with two opposite corners above
//! and two below (a saddle) is resolved by the mean of its four corners. Cells with a corner
//! without a value are skipped: the contour stops there.

use super::geometry::Pt;

/// The contour segments of `values` at `level`, in data coordinates. `values[j * xs.len() + i]`
/// is the value at (xs[i], ys[j]); `None` where there is none.
pub fn grid_contours(xs: &[f64], ys: &[f64], values: &[Option<f64>], level: f64) -> Vec<(Pt, Pt)> {
    let nx = xs.len();
    assert_eq!(values.len(), nx * ys.len(), "one value per grid point");
    let mut out = Vec::new();
    for j in 0..ys.len().saturating_sub(1) {
        for i in 0..nx.saturating_sub(1) {
            // Corners counter-clockwise from (i, j): their positions and values.
            let idx = [(i, j), (i + 1, j), (i + 1, j + 1), (i, j + 1)];
            let Some(v) = idx
                .iter()
                .map(|&(a, b)| values[b * nx + a])
                .collect::<Option<Vec<f64>>>()
            else {
                continue;
            };
            let p: Vec<Pt> = idx.iter().map(|&(a, b)| (xs[a], ys[b])).collect();
            out.extend(cell_segments(&p, &v, level));
        }
    }
    out
}

/// The contour segments in one cell: corners `p` (counter-clockwise) with values `v`.
fn cell_segments(p: &[Pt], v: &[f64], level: f64) -> Vec<(Pt, Pt)> {
    let above: Vec<bool> = v.iter().map(|&x| x >= level).collect();
    // The crossing on each edge k (corner k to corner k + 1), if it is cut.
    let cross: Vec<Option<Pt>> = (0..4)
        .map(|k| {
            let m = (k + 1) % 4;
            (above[k] != above[m]).then(|| {
                let t = (level - v[k]) / (v[m] - v[k]);
                (
                    p[k].0 + t * (p[m].0 - p[k].0),
                    p[k].1 + t * (p[m].1 - p[k].1),
                )
            })
        })
        .collect();
    let cut: Vec<usize> = (0..4).filter(|&k| cross[k].is_some()).collect();
    let at = |k: usize| cross[k].expect("a cut edge");
    match cut.len() {
        2 => vec![(at(cut[0]), at(cut[1]))],
        4 => {
            // A saddle: join the crossings around the corners that agree with the centre.
            let centre_above = v.iter().sum::<f64>() / 4.0 >= level;
            if above[0] == centre_above {
                // Corner 0's side joins the centre: cut off corners 1 and 3.
                vec![(at(0), at(1)), (at(2), at(3))]
            } else {
                vec![(at(3), at(0)), (at(1), at(2))]
            }
        }
        _ => Vec::new(),
    }
}
