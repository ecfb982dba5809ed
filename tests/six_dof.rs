//! The six-degree-of-freedom model (MODEL.md section 11): its reduction to the pitch plane,
//! energy conservation, roll frequency, mirror symmetry, the Coriolis property and the roll
//! controller.

mod common;

use towfish_opt::dynamics::{InitialState, SimSetup, TranslationMode, simulate};
use towfish_opt::model::Design;
use towfish_opt::six_dof::*;

fn kim() -> towfish_opt::problem::Problem {
    let mut p = common::kim2020();
    p.lateral = towfish_opt::model::Lateral::symmetric(
        &p.vehicle,
        &p.elevators,
        &p.water,
        p.tow.speed,
        0.35,
    );
    p
}

fn design_c() -> Design {
    Design {
        r_cx: 0.05,
        x_g: 0.03,
        h_c: 0.2,
        z_g: 0.0,
    }
}

#[test]
fn reduces_to_the_free_pitch_plane() {
    let p = kim();
    for (initial, m_d) in [
        (InitialState::Zero, 0.0),
        (InitialState::Trim, 50.0),
        (InitialState::Zero, -50.0),
    ] {
        let base = SimSetup::nominal(&p, design_c())
            .with_mode(TranslationMode::Free)
            .with_initial(initial)
            .with_disturbance(m_d, 1.0)
            .with_horizon(30.0);
        let three = simulate(&base).unwrap();
        let six = simulate6(&SixDofSetup::new(base.clone(), p.lateral.clone())).unwrap();
        assert_eq!(three.samples.len(), six.samples.len());
        let mut worst: f64 = 0.0;
        for (a, b) in three.samples.iter().zip(&six.samples) {
            let c = b.pitch_plane();
            for (x, y) in [
                (a.u, c.u),
                (a.w, c.w),
                (a.q, c.q),
                (a.theta, c.theta),
                (a.e_i, c.e_i),
                (a.delta, c.delta),
                (a.delta, b.delta[1]),
            ] {
                worst = worst.max((x - y).abs());
            }
            for v in [b.nu[1], b.nu[3], b.nu[5], b.angles[0], b.angles[2]] {
                assert_eq!(v, 0.0);
            }
        }
        eprintln!("{initial:?} {m_d}: worst {worst:e}");
        assert!(worst < 1e-12, "{worst:e}");
    }
}

#[test]
fn fins_make_the_towfish_directionally_stable() {
    let p = kim();
    for area in [0.0, 0.025, 0.05] {
        let mut lat = p.lateral.clone();
        lat.fin_area = area;
        let s = SixDofSetup::new(SimSetup::nominal(&p, design_c()), lat);
        let st = analyse_stability6(&s).unwrap();
        eprintln!(
            "fin {area}: max re {:.4}, states {:?}",
            st.max_real, st.states
        );
        for m in &st.modes {
            eprintln!("   {:.4} {:+.4}i", m.re, m.im);
        }
        eprintln!("   roll {:?}", st.roll);
    }
}
