//! The towfish on the dynamic cable (MODEL.md §10).

mod common;

use towfish_opt::cable::{AxialDampingOf, Cable, LumpedLine, TowedCable};
use towfish_opt::dynamics::SimSetup;
use towfish_opt::seakeeping::{CableRecorder, CableRunSetup, run_cable};

fn kim_cable() -> Cable {
    let p = common::kim2020();
    let mut c = p.cable.clone().unwrap();
    c.axial_stiffness = Some(2e7);
    c
}

fn setup(segments: usize, horizon: f64) -> CableRunSetup {
    let p = common::kim2020();
    let c = kim_cable();
    let design = towfish_opt::model::Design { r_cx: 0.05, x_g: 0.03, ..p.design() };
    let sim = SimSetup::nominal(&p, design).with_horizon(horizon);
    CableRunSetup {
        line: LumpedLine::new(&c, 300.0, segments, p.water.density, 1.1, 1.0, AxialDampingOf::Ratio(0.5)).unwrap(),
        cable: c,
        sim,
        warmup: 0.0,
    }
}

#[test]
fn calm_water_stays_steady() {
    for n in [20, 40] {
        let s = setup(n, 200.0);
        let mut rec = CableRecorder { stride: 1000, ..Default::default() };
        let t0 = std::time::Instant::now();
        let r = run_cable(&s, &|_| (0.0, 0.0), &mut rec).unwrap();
        let el = t0.elapsed();
        let qs = TowedCable::new(&s.cable, 1.5, 1024.0, r.steady.f_cx, r.steady.f_cz).at_length(300.0).unwrap();
        for x in &rec.samples { println!("N {n} t {:.0} θ {:.6}° δ {:.4}° depth {:.4} layback {:.4} T_tf {:.2} T_ship {:.2}", x.t, x.theta.to_degrees(), x.delta.to_degrees(), x.depth, x.layback, x.towfish_tension, x.ship_tension); }
        println!("steady {:?} sub {} h {:.3e} §9 depth {:.4} layback {:.4} T {:.2} elapsed {:?}", r.steady, r.substeps, r.substep, qs.depth, qs.layback, qs.tension, el);
        println!("{:?}", r.metrics);
    }
}

#[test]
fn debug_start() {
    let s = setup(20, 10.0);
    let (c, y, st) = towfish_opt::seakeeping::start(&s).unwrap();
    let (tp, _) = c.towing_point(&y);
    let k = towfish_opt::seakeeping::ix::TOWFISH;
    println!("tp {:?} node1 {:?} {:?} len {:.9}", tp, y[k], y[k+1], ((y[k]-tp[0]).powi(2)+(y[k+1]-tp[1]).powi(2)).sqrt());
    let qs = TowedCable::new(&s.cable, 1.5, 1024.0, st.f_cx, st.f_cz);
    let pts = qs.at_lengths(&[0.0, 15.0]).unwrap();
    println!("{:?}", pts);
}
