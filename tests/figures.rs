//! Figures: SVG structure, labels, determinism, geometry of the region map, decimation.

use towfish_opt::analysis::place;
use towfish_opt::figures::geometry::{PlaneBalance, View, contour_edges, level_polygon};
use towfish_opt::figures::{
    Series, YScale, convergence, decimate, pitch_and_elevator, region_map, time_series,
};
use towfish_opt::problem::kim2020;
use towfish_opt::statics::Balance;

fn kim_region_map() -> String {
    let p = kim2020();
    let report = place(&p, None).expect("place runs");
    region_map(&p, &report).expect("region map draws")
}

fn nominal_plane() -> PlaneBalance {
    let p = kim2020();
    let b = Balance::of_envelope(&p)
        .into_iter()
        .find(|b| b.name == "nominal")
        .expect("kim2020 has a nominal condition");
    PlaneBalance::new(&b, &p.design())
}

fn assert_svg(svg: &str) {
    assert!(svg.starts_with("<svg"), "starts with <svg");
    assert!(svg.trim_end().ends_with("</svg>"), "ends with </svg>");
}

#[test]
fn region_map_has_axes_cases_and_condition_legend() {
    let svg = kim_region_map();
    assert_svg(&svg);
    for needle in ["r_cx [m]", "x_g [m]", "(c)", "(e)", "(f)", "(h)"] {
        assert!(svg.contains(needle), "region map lacks {needle:?}");
    }
    for c in &kim2020().envelope {
        assert!(
            svg.contains(&format!(">{}<", c.name)) || svg.contains(&c.name),
            "legend lacks {}",
            c.name
        );
    }
}

#[test]
fn region_map_is_deterministic() {
    assert_eq!(kim_region_map(), kim_region_map());
}

#[test]
fn zero_elevator_line_passes_model_section_7_value() {
    // MODEL.md section 7: r_cx = h_c f_cx / f_cz = 0.009388 m at x_g = 0.
    let b = nominal_plane();
    assert!((b.rcx_at(0.0, 0.0) - 0.009388).abs() < 5e-7);
    // Band edges at x_g = 0 are the paper's r_cx limits (seed Eq. 7).
    assert!((b.rcx_at(b.capacity, 0.0) - 0.14128).abs() < 5e-6);
    assert!((b.rcx_at(-b.capacity, 0.0) + 0.12250).abs() < 5e-6);
}

#[test]
fn nominal_feasible_polygon_spans_paper_limits_on_both_axes() {
    let b = nominal_plane();
    let view = View {
        r_cx: (-0.3, 0.3),
        x_g: (-0.15, 0.15),
    };
    let poly = level_polygon(std::slice::from_ref(&b), 0.0, &view);
    assert!(poly.len() >= 3);
    // Every vertex is feasible (margin ≥ 0 up to rounding).
    for &p in &poly {
        assert!(b.margin(p) > -1e-9, "vertex {p:?} margin {}", b.margin(p));
    }
    // Contour edges lie on the band edges: |M_trim| = M_e,max within 1e-9 N·m.
    let edges = contour_edges(&poly, &view);
    assert_eq!(edges.len(), 2, "a strip has two contour edges in view");
    for (p, q) in edges {
        for v in [p, q] {
            assert!((b.required(v).abs() - b.capacity).abs() < 1e-9);
        }
    }
    // The 100 N·m contour of the nominal condition alone: margin exactly 100 on its edges.
    let poly = level_polygon(std::slice::from_ref(&b), 100.0, &view);
    for (p, q) in contour_edges(&poly, &view) {
        assert!((b.margin(p) - 100.0).abs() < 1e-9 && (b.margin(q) - 100.0).abs() < 1e-9);
    }
}

#[test]
fn envelope_feasible_polygon_holds_max_margin_point_and_excludes_f() {
    let p = kim2020();
    let report = place(&p, None).unwrap();
    let planes: Vec<_> = Balance::of_envelope(&p)
        .iter()
        .map(|b| PlaneBalance::new(b, &p.design()))
        .collect();
    let view = View {
        r_cx: (-0.3, 0.3),
        x_g: (-0.15, 0.15),
    };
    let poly = level_polygon(&planes, 150.0, &view);
    let d = report.max_margin.design;
    assert!(
        inside(&poly, (d.r_cx, d.x_g)),
        "max-margin point has ≥ 150 N·m"
    );
    let all = level_polygon(&planes, 0.0, &view);
    // (f) = (0.08, −0.04) fails dist_pos (MODEL.md section 7: margin −17.46 N·m).
    assert!(!inside(&all, (0.08, -0.04)));
    assert!(inside(&all, (0.05, 0.03)), "(c) holds every condition");
}

/// Point in a counter-clockwise convex polygon.
fn inside(poly: &[(f64, f64)], p: (f64, f64)) -> bool {
    let n = poly.len();
    n >= 3
        && (0..n).all(|i| {
            let (a, b) = (poly[i], poly[(i + 1) % n]);
            (b.0 - a.0) * (p.1 - a.1) - (b.1 - a.1) * (p.0 - a.0) >= 0.0
        })
}

fn long_wave(n: usize) -> Vec<(f64, f64)> {
    (0..n)
        .map(|i| {
            let t = i as f64 * 0.01;
            (
                t,
                5.0 * (-0.002 * t).exp() * (3.0 * t).sin() + if i == 77_777 { 9.0 } else { 0.0 },
            )
        })
        .collect()
}

#[test]
fn decimation_keeps_extremes_and_endpoints() {
    let pts = long_wave(150_000);
    let d = decimate(&pts, 700);
    assert!(d.len() <= 4 * 700, "{} points", d.len());
    let max = |v: &[(f64, f64)]| v.iter().map(|p| p.1).fold(f64::NEG_INFINITY, f64::max);
    let min = |v: &[(f64, f64)]| v.iter().map(|p| p.1).fold(f64::INFINITY, f64::min);
    assert_eq!(max(&d), max(&pts));
    assert_eq!(min(&d), min(&pts));
    assert_eq!(d.first(), pts.first());
    assert_eq!(d.last(), pts.last());
    assert!(d.windows(2).all(|w| w[0].0 < w[1].0), "order kept");
    // Short series pass through unchanged.
    assert_eq!(decimate(&pts[..100], 700), pts[..100].to_vec());
}

#[test]
fn long_time_series_stays_small() {
    let s = [
        Series::solid("tuned", long_wave(150_000)),
        Series::dashed("paper gains", long_wave(150_000)),
    ];
    let one = time_series("Pitch", "θ [deg]", &s).unwrap();
    assert_svg(&one);
    assert!(one.len() < 300_000, "{} bytes", one.len());
    assert!(one.contains("t [s]") && one.contains("θ [deg]") && one.contains("paper gains"));
    assert!(
        one.contains("stroke-dasharray"),
        "dashed series drawn with an SVG dash pattern"
    );
    eprintln!(
        "one panel {} bytes, two panels {} bytes",
        one.len(),
        two_len(&s)
    );
    let two = pitch_and_elevator("Pitch and elevator", &s, &s).unwrap();
    assert_svg(&two);
    assert!(two.len() < 300_000, "{} bytes", two.len());
    assert!(two.contains("θ [deg]") && two.contains("δ_s [deg]"));
    assert_eq!(
        two,
        pitch_and_elevator("Pitch and elevator", &s, &s).unwrap()
    );
}

#[test]
fn time_series_rejects_nan_and_empty() {
    let bad = [Series::solid("x", vec![(0.0, 1.0), (1.0, f64::NAN)])];
    assert!(time_series("t", "y [m]", &bad).is_err());
    assert!(time_series("t", "y [m]", &[]).is_err());
}

#[test]
fn convergence_draws_linear_and_log() {
    let pts: Vec<(usize, f64)> = (0..50)
        .map(|i| (i, 100.0 / (1.0 + i as f64) + (i % 3) as f64))
        .collect();
    for scale in [YScale::Linear, YScale::Log] {
        let svg = convergence(&pts, "best cost [deg·s]", scale).unwrap();
        assert_svg(&svg);
        assert!(svg.contains("candidates evaluated") && svg.contains("best cost [deg·s]"));
    }
    assert!(convergence(&[(0, -1.0)], "c", YScale::Log).is_err());
}

fn two_len(s: &[Series]) -> usize {
    pitch_and_elevator("Pitch and elevator", s, s)
        .unwrap()
        .len()
}
