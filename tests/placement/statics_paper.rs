//! MODEL.md section 7: the paper's figures from kim2020.toml, at the printed precision.

use crate::common;
use common::*;
use towfish_opt::statics::{Balance, Case, analytic_limits, case_of};

fn nominal() -> (towfish_opt::problem::Problem, Balance) {
    let p = kim2020();
    let b = Balance::of_envelope(&p)
        .into_iter()
        .find(|b| b.name == "nominal")
        .expect("nominal condition");
    (p, b)
}

#[test]
fn elevator_capacity_is_323_136_nm() {
    let (_, b) = nominal();
    assert_close("M_e,max", b.capacity, 323.136, 5e-4);
}

#[test]
fn rcx_limits_match_paper_section_4_2() {
    let (p, b) = nominal();
    let l = analytic_limits(&b, &p.design());
    assert_close("r_cx,max", l.rcx_at_cg_cb.hi, 0.14128, 5e-6);
    assert_close("r_cx,min", l.rcx_at_cg_cb.lo, -0.12250, 5e-6);
    assert_close(
        "zero-elevator r_cx at CG = CB",
        l.zero_line_rcx_at_cg_cb,
        0.009388,
        5e-7,
    );
    assert_close(
        "zero line slope W/f_cz",
        l.zero_line_slope,
        2940.0 / 2450.0,
        1e-12,
    );
}

#[test]
fn xg_limits_match_paper_section_4_3() {
    let (p, b) = nominal();
    let l = analytic_limits(&b, &p.design());
    assert_close("x_g,max", l.xg_at_rcx_zero.hi, 0.10209, 5e-6);
    assert_close("x_g,min", l.xg_at_rcx_zero.lo, -0.11773, 5e-6);
    // MODEL.md prints ±0.26380; the exact value 2 M_e,max / f_cz is 0.263784, i.e. 0.2638 at
    // the four significant digits that printed value carries.
    assert_close("r_cx end at x_g,max", l.rcx_at_xg_max.hi, 0.2638, 5e-5);
    assert_close("r_cx end at x_g,min", l.rcx_at_xg_min.lo, -0.2638, 5e-5);
    assert_close(
        "r_cx other end at x_g,max (on the zero...)",
        l.rcx_at_xg_max.lo,
        0.0,
        1e-12,
    );
}

#[test]
fn table_3_trim_moments_and_margins_match_model_section_7() {
    let (p, b) = nominal();
    let want = [
        ("c", 11.30, 311.84),
        ("h", -32.80, 290.34),
        ("e", -312.10, 11.04),
        ("f", 290.60, 32.54),
    ];
    for (name, trim, margin) in want {
        let pt = p
            .points
            .iter()
            .find(|q| q.name == name)
            .expect("Table 3 point");
        let d = p.design_at(pt.r_cx, pt.x_g);
        assert_close(
            &format!("({name}) trim moment"),
            b.trim_moment(&d),
            trim,
            5e-3,
        );
        assert_close(&format!("({name}) margin"), b.margin(&d), margin, 5e-3);
    }
}

#[test]
fn disturbance_50_makes_f_infeasible_and_c_keeps_261_84() {
    let p = kim2020();
    let b = Balance::of_envelope(&p)
        .into_iter()
        .find(|b| b.name == "dist_pos")
        .expect("dist_pos");
    assert_close("dist_pos M_d", b.disturbance, 50.0, 0.0);
    let f = p.design_at(0.08, -0.04);
    let c = p.design_at(0.05, 0.03);
    assert_close("(f) + 50 N.m margin", b.margin(&f), -17.46, 5e-3);
    assert!(
        b.trim_elevator_angle(&f).abs() > 30f64.to_radians(),
        "(f) needs more than full elevator"
    );
    assert_close("(c) + 50 N.m margin", b.margin(&c), 261.84, 5e-3);
}

#[test]
fn trim_elevator_angle_of_c_is_minus_1_05_deg() {
    // δ_trim = −M_trim / (2 l_e C0 C_Lδ): 11.30 / (323.136 / 30°) = 1.049°, nose-down.
    let (p, b) = nominal();
    let d = p.design_at(0.05, 0.03);
    assert_close(
        "(c) delta_trim deg",
        b.trim_elevator_angle(&d).to_degrees(),
        -11.30 / (323.136 / 30.0),
        1e-3,
    );
}

#[test]
fn table_3_points_fall_in_cases_c_e_f_h() {
    let p = kim2020();
    for pt in &p.points {
        let want = match pt.name.as_str() {
            "c" => Case::C,
            "e" => Case::E,
            "f" => Case::F,
            "h" => Case::H,
            other => panic!("unexpected point {other}"),
        };
        assert_eq!(case_of(pt.r_cx, pt.x_g), want, "point {}", pt.name);
    }
    assert_eq!(case_of(0.02, 0.0), Case::A);
    assert_eq!(case_of(-0.02, 0.0), Case::B);
    assert_eq!(case_of(0.01, 0.03), Case::D);
    assert_eq!(case_of(-0.01, -0.03), Case::G);
}

#[test]
fn pitch_target_changes_the_balance_as_model_section_3() {
    // M_trim(θ) = r_cx (f_cz cθ − f_cx sθ) − h_c (f_cx cθ + f_cz sθ) − x_g W cθ − z_g W sθ.
    let p = kim2020();
    let b = Balance::of_envelope(&p)
        .into_iter()
        .find(|b| b.name == "pitch_up")
        .expect("pitch_up");
    let d = p.design_at(0.05, 0.03);
    let (s, c) = 3f64.to_radians().sin_cos();
    let want = 0.05 * (2450.0 * c - 115.0 * s) - 0.2 * (115.0 * c + 2450.0 * s) - 0.03 * 2940.0 * c;
    assert_close("M_trim(3 deg) at (c)", b.trim_moment(&d), want, 1e-9);
}
