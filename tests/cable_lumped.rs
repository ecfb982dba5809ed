//! The lumped-mass cable of MODEL.md §10 on its own (a point body at its lower end, no towfish):
//! calm water settles on the quasi-static shape of §9.

use towfish_opt::cable::{AxialDampingOf, Cable, LumpedLine, PointBody, PointBodyTow, TowedCable};

const RHO: f64 = 1024.0;

fn cable(ea: f64) -> Cable {
    Cable {
        diameter: 0.017,
        weight_in_water: towfish_opt::cable::weight_in_water_from_mass(1.1, 0.017, RHO),
        normal_drag_coefficient: 1.5,
        tangential_drag_coefficient: 0.01,
        axial_stiffness: Some(ea),
        length: Some(100.0),
        breaking_load: None,
        max_length: None,
    }
}

fn tow(segments: usize) -> PointBodyTow {
    let c = cable(2e7);
    PointBodyTow {
        line: LumpedLine::new(&c, 100.0, segments, RHO, 1.1, 1.0, AxialDampingOf::Ratio(0.5))
            .unwrap(),
        cable: c,
        body: PointBody {
            mass: 200.0,
            volume: 0.05,
            drag_area: 0.5,
        },
        speed: 1.5,
        density: RHO,
    }
}

#[test]
fn calm_water_settles_on_the_quasi_static_shape() {
    for n in [10, 20, 40] {
        let t = tow(n);
        let (fx, fz) = t.steady_force();
        let qs = TowedCable::new(&t.cable, 1.5, RHO, fx, fz).at_length(100.0).unwrap();
        let run = t.run(|_| (0.0, 0.0), 0.05, 8000).unwrap();
        let s = run.last().unwrap();
        let s0 = run[0];
        println!(
            "N {n}: start depth {:.4} layback {:.4} top T {:.3} | end depth {:.4} layback {:.4} top T {:.3} bottom T {:.3} | §9 depth {:.4} layback {:.4} T {:.3} T0 {:.3}",
            s0.depth, s0.layback, s0.top_tension, s.depth, s.layback, s.top_tension, s.bottom_tension,
            qs.depth, qs.layback, qs.tension, fx.hypot(fz)
        );
    }
}
