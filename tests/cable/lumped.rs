//! The lumped-mass cable of MODEL.md §10 on its own, ending in a point body (no towfish): its
//! steady shape is an exact rest state of the dynamics and tends to §9's cable as N grows.

use towfish_opt::cable::{
    AxialDamping, Cable, LumpedLine, PointBody, PointBodyTow, TowedCable, weight_in_water_from_mass,
};

const RHO: f64 = 1024.0;

/// The MoorDyn cross-check's case: 100 m of 17 mm, 1.1 kg/m cable, EA 2e7 N, a 200 kg body.
fn tow(segments: usize) -> PointBodyTow {
    let c = Cable {
        diameter: 0.017,
        weight_in_water: weight_in_water_from_mass(1.1, 0.017, RHO),
        normal_drag_coefficient: 1.5,
        tangential_drag_coefficient: 0.01,
        axial_stiffness: Some(2e7),
        length: Some(100.0),
        breaking_load: None,
        max_length: None,
        mass_per_length: 1.1,
        added_mass_coefficient: 1.0,
        axial_damping: AxialDamping::Ratio(0.5),
    };
    PointBodyTow {
        line: LumpedLine::new(&c, 100.0, segments, RHO).unwrap(),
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
fn the_steady_shape_is_at_rest_and_tends_to_the_quasi_static_cable() {
    let mut errors = Vec::new();
    for n in [10, 20, 40] {
        let t = tow(n);
        let (fx, fz) = t.steady_force();
        let qs = TowedCable::new(&t.cable, 1.5, RHO, fx, fz)
            .at_length(100.0)
            .unwrap();
        let run = t.run(|_| (0.0, 0.0), 0.05, 2000).unwrap();
        let (s0, s) = (run[0], *run.last().unwrap());
        println!(
            "N {n}: depth {:.4} layback {:.4} (§9 {:.4} {:.4}); drift over 100 s {:.2e} m",
            s.depth,
            s.layback,
            qs.depth,
            qs.layback,
            (s.depth - s0.depth).abs() + (s.layback - s0.layback).abs()
        );
        assert!((s.depth - s0.depth).abs() < 1e-9 && (s.layback - s0.layback).abs() < 1e-9);
        assert!((s.top_tension - s0.top_tension).abs() < 1e-6);
        errors.push(
            (s.depth - qs.depth)
                .abs()
                .max((s.layback - qs.layback).abs()),
        );
    }
    // Measured: 0.040, 0.012, 0.0034 m (layback): about second order in the segment length.
    assert!(errors[2] < 0.005, "{errors:?}");
    assert!(
        errors[0] / errors[1] > 3.0 && errors[1] / errors[2] > 3.0,
        "{errors:?}"
    );
}
