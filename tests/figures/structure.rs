//! Figures: SVG structure, labels, determinism, geometry of the region map, decimation.

use towfish_opt::analysis::place;
use towfish_opt::figures::geometry::{PlaneBalance, View, contour_edges, level_polygon};
use towfish_opt::figures::{
    FoilCurves, RegionComparison, RegionMapOptions, Series, YScale, convergence, decimate,
    foil_curves, foil_figure, pitch_and_elevator, region_map, region_map_with, time_series,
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
    // Band edges at x_g = 0 are the paper's r_cx limits (Kim et al. 2020, Eq. 7).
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

/// The paper's vehicle with the NACA 0018 table (problems/kim2020-naca0018.toml).
fn naca0018_problem() -> towfish_opt::problem::Problem {
    let path =
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("problems/kim2020-naca0018.toml");
    towfish_opt::problem::load(&path).expect("problems/kim2020-naca0018.toml loads")
}

/// The foil figure's data with the paper's slopes (0.11/deg, 0.065/deg).
fn naca0018_curves() -> FoilCurves {
    let paper = kim2020().elevators;
    foil_curves(&naca0018_problem(), paper.lift_slope, paper.drag_slope).expect("a table foil")
}

#[test]
fn foil_figure_has_a_lift_and_a_drag_line_per_reynolds_number_and_the_linear_model() {
    let c = naca0018_curves();
    assert_eq!(c.table, "NACA 0018");
    // kim2020's envelope has three speeds, so three Reynolds numbers, ascending, then the
    // paper's linear model.
    let want = [
        "Re 126 050 (1.2 m/s)",
        "Re 157 563 (1.5 m/s)",
        "Re 210 084 (2.0 m/s)",
        "linear (paper)",
    ];
    for lines in [&c.lift, &c.drag] {
        assert_eq!(lines.len(), 4);
        for (s, w) in lines.iter().zip(want) {
            assert!(s.label.starts_with(w), "{} is not {w}", s.label);
        }
        assert_eq!(lines[3].style, towfish_opt::figures::LineStyle::Dashed);
        for s in lines.iter() {
            let (first, last) = (s.points[0], *s.points.last().unwrap());
            assert_eq!(first.0, 0.0, "{}: α from 0", s.label);
            assert!((last.0 - 30.0).abs() < 1e-9, "{}: α to δ_max", s.label);
        }
    }
    assert_eq!(c.linear_slopes_per_deg, (0.11, 0.065));
    assert!(
        (c.lift[3].points.last().unwrap().1 - 3.3).abs() < 1e-12,
        "C_L(30°) = 3.3"
    );
    assert!(
        (c.drag[3].points.last().unwrap().1 - 1.95).abs() < 1e-12,
        "C_D(30°) = 1.95"
    );
    // C_L,u of MODEL.md section 8 on the table lines at 9, 10 and 11 degrees.
    for (i, (alpha, cl)) in [(9.0, 0.7377), (10.0, 0.7911), (11.0, 0.8321)]
        .into_iter()
        .enumerate()
    {
        let at = c.lift[i]
            .points
            .iter()
            .find(|p| (p.0 - alpha).abs() < 1e-9)
            .unwrap();
        assert!(
            (at.1 - cl).abs() < 5e-5,
            "C_L({alpha}°) = {} at {}",
            at.1,
            c.lift[i].label
        );
    }

    let svg = foil_figure(&c).unwrap();
    assert_svg(&svg);
    for w in want
        .iter()
        .chain(&["C_L [-]", "C_D [-]", "α = δ [deg]", "stall α_s"])
    {
        assert!(svg.contains(w), "foil figure lacks {w:?}");
    }
    // Each Re line once in the legend both panels share; the two linear lines are dashed
    // (plus their legend samples, C_L's and C_D's).
    for w in &want[..3] {
        assert_eq!(svg.matches(w).count(), 1, "{w} once in the shared legend");
    }
    assert_eq!(svg.matches("stroke-dasharray").count(), 4);
    assert_eq!(foil_figure(&c).unwrap(), svg, "deterministic");
}

#[test]
fn foil_figure_marks_each_stall_angle_on_its_line() {
    let c = naca0018_curves();
    let p = naca0018_problem();
    let stalls: Vec<(usize, f64)> = c.stalls.iter().map(|(i, m)| (*i, m.alpha_deg)).collect();
    assert_eq!(
        stalls,
        vec![(0, 9.0), (1, 10.0), (2, 11.0)],
        "MODEL.md section 8: 9 / 10 / 11°"
    );
    for (i, m) in &c.stalls {
        let s = p
            .elevators
            .section(m.speed_mps, p.water.kinematic_viscosity)
            .unwrap();
        let a = m.alpha_deg.to_radians();
        assert_eq!(
            (m.lift, m.drag),
            (s.lift(a), s.drag(a)),
            "the mark sits on line {i}"
        );
        let on_line = c.lift[*i]
            .points
            .iter()
            .any(|&(x, y)| x == m.alpha_deg && y == m.lift);
        assert!(on_line, "α_s is a node of its C_L line");
    }
    // One dot per stall in each panel, and one in the shared legend.
    let svg = foil_figure(&c).unwrap();
    assert_eq!(svg.matches("<circle").count(), 2 * c.stalls.len() + 1);
}

#[test]
fn the_linear_foil_has_no_foil_figure() {
    let p = kim2020();
    assert!(foil_curves(&p, p.elevators.lift_slope, p.elevators.drag_slope).is_none());
}

#[test]
fn region_map_overlays_the_compared_boundary_and_lists_only_what_it_draws() {
    let p = naca0018_problem();
    let report = place(&p, None).unwrap();
    let plain = region_map(&p, &report).unwrap();
    // With the table nothing in view holds every condition: no shading, no contours, and the
    // legend says neither.
    assert!(towfish_opt::figures::region_is_empty(&p, &report));
    for absent in [
        "all conditions held",
        "worst-case margin [N·m]",
        "linear foil",
    ] {
        assert!(
            !plain.contains(absent),
            "legend lists {absent:?}, which is not drawn"
        );
    }
    let paper = kim2020().elevators;
    let mut linear = p.clone();
    linear.elevators.foil = towfish_opt::model::ElevatorFoil::Linear;
    linear.elevators.lift_slope = paper.lift_slope;
    linear.elevators.drag_slope = paper.drag_slope;
    let opts = RegionMapOptions {
        compare: Some(RegionComparison {
            label: "all held (linear foil)".into(),
            balances: Balance::of_envelope(&linear),
        }),
        ..RegionMapOptions::default()
    };
    let svg = region_map_with(&p, &report, &opts).unwrap();
    assert_svg(&svg);
    assert!(svg.contains("all held (linear foil)"));
    assert!(!svg.contains("all conditions held"));
    // The linear region's edge, dashed grey: more grey lines than the legend sample's three.
    let grey = svg.matches("stroke=\"#6E6E6E\"").count();
    assert!(grey > 3, "{grey} grey strokes");
    // kim2020's own map draws everything and lists all of it.
    let kim = kim_region_map();
    for present in [
        "all conditions held",
        "worst-case margin [N·m]",
        "zero elevator (nominal)",
    ] {
        assert!(kim.contains(present), "{present}");
    }
}
