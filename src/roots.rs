//! Bracketed scalar root finding (Illinois regula falsi), shared by the event location of the
//! adaptive integrator and the trim solve.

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
