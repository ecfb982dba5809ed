//! The foil tables of MODEL.md section 8: the NACA 0018 figures, lookup and inverse.

use towfish_opt::foil::{FoilTable, reynolds_number};

/// (u m/s, Re, α_s deg, C_L,u, M_e,max N·m) of MODEL.md §8's table: chord 0.125 m, n = 2,
/// s = 0.025 m², l_e = 1.7 m, ρ = 1024, ν = 1.19e-6, δ_max = 30°, 2-D section.
const SECTION: [(f64, f64, f64, f64, f64); 3] = [
    (1.2, 126_050.0, 9.0, 0.7377, 46.23),
    (1.5, 157_563.0, 10.0, 0.7911, 77.47),
    (2.0, 210_084.0, 11.0, 0.8321, 144.86),
];

fn capacity(u: f64, cl: f64) -> f64 {
    2.0 * 1.7 * 0.5 * 1024.0 * 0.025 * u * u * cl
}

#[test]
fn naca0018_section_reproduces_model_section_8() {
    let t = FoilTable::naca0018();
    for (u, re_want, stall_deg, cl_want, m_want) in SECTION {
        let re = reynolds_number(u, 0.125, 1.19e-6);
        assert!((re - re_want).abs() < 1.0, "Re {re}");
        let s = t.section(re);
        let st = s.stall().unwrap();
        let du = st.angle.min(30f64.to_radians());
        let cl = s.lift(du);
        println!(
            "u {u}: alpha_s {:.4} deg, CL {cl:.5}, M {:.3}",
            st.angle.to_degrees(),
            capacity(u, cl)
        );
        assert!((st.angle.to_degrees() - stall_deg).abs() < 1e-9);
        assert!((cl - cl_want).abs() < 5e-5, "{cl}");
        // To the printed digits; at 2.0 m/s this gives 144.855 (C_L 0.83212), which MODEL.md
        // prints as 144.86 with C_L 0.8321: 0.006 N·m covers that rounding.
        assert!(
            (capacity(u, cl) - m_want).abs() <= 6e-3,
            "{}",
            capacity(u, cl)
        );
    }
}

#[test]
fn finite_span_reproduces_model_section_8() {
    let t = FoilTable::naca0018().with_finite_span(3.2, 0.9).unwrap();
    for ((u, ..), (stall_deg, m_want)) in
        SECTION
            .iter()
            .zip([(13.93, 45.49), (15.03, 76.89), (15.97, 143.68)])
    {
        let s = t.section(reynolds_number(*u, 0.125, 1.19e-6));
        let st = s.stall().unwrap();
        let cl = s.lift(st.angle.min(30f64.to_radians()));
        println!(
            "u {u}: alpha_s {:.4} deg, M {:.3}",
            st.angle.to_degrees(),
            capacity(*u, cl)
        );
        assert!((st.angle.to_degrees() - stall_deg).abs() < 5e-3);
        assert!((capacity(*u, cl) - m_want).abs() <= 5.1e-3);
    }
}
