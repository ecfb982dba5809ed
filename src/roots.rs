//! Bracketed scalar root finding (Illinois regula falsi), shared by the event location of the
//! adaptive integrator, the trim solves and the cable's inverse problems.

/// A root of `f` in [a, b] given f(a) = `fa` > 0 ≥ f(b) = `fb` (or the reverse signs): the
/// end `b'` of the final bracket [a', b'] on f(b')'s side, once b' − a' ≤ `tol` or after
/// `max_iter` evaluations. Illinois' modification keeps the bracket shrinking from both ends.
pub fn illinois(
    f: impl Fn(f64) -> f64,
    mut a: f64,
    mut b: f64,
    mut fa: f64,
    mut fb: f64,
    tol: f64,
    max_iter: usize,
) -> f64 {
    let positive_a = fa > 0.0;
    let mut side = 0i8;
    for _ in 0..max_iter {
        if (b - a).abs() <= tol {
            break;
        }
        let mut x = (a * fb - b * fa) / (fb - fa);
        if !(x > a.min(b) && x < a.max(b)) {
            x = 0.5 * (a + b);
        }
        let fx = f(x);
        if fx.is_nan() {
            break;
        }
        if (fx > 0.0) == positive_a {
            a = x;
            fa = fx;
            if side == 1 {
                fb *= 0.5;
            }
            side = 1;
        } else {
            b = x;
            fb = fx;
            if side == -1 {
                fa *= 0.5;
            }
            side = -1;
        }
    }
    b
}

/// The root of `f` nearest `target` from a scan: `values` are f at the ascending `nodes`; of
/// the intervals where f changes sign (or starts at a zero), the one whose midpoint is nearest
/// `target`, refined by [`illinois`] to `tol`. `None` when f changes sign nowhere on the scan.
pub fn nearest_root(
    f: impl Fn(f64) -> f64,
    nodes: &[f64],
    values: &[f64],
    target: f64,
    tol: f64,
    max_iter: usize,
) -> Option<f64> {
    let best = (0..nodes.len().saturating_sub(1))
        .filter(|&i| (values[i] > 0.0) != (values[i + 1] > 0.0) || values[i] == 0.0)
        .min_by(|&i, &j| {
            let dist = |k: usize| (0.5 * (nodes[k] + nodes[k + 1]) - target).abs();
            dist(i).total_cmp(&dist(j))
        })?;
    Some(if values[best] == 0.0 {
        nodes[best]
    } else {
        illinois(
            f,
            nodes[best],
            nodes[best + 1],
            values[best],
            values[best + 1],
            tol,
            max_iter,
        )
    })
}
