//! The six-degree-of-freedom model (MODEL.md section 11): its reduction to the pitch plane,
//! energy conservation, roll frequency, mirror symmetry, the Coriolis property and the roll
//! controller.

use crate::common;

use towfish_opt::dynamics::{InitialState, SimSetup, State, TranslationMode, simulate};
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

/// With the lateral states zero and the roll PID off, a 6-DOF run is §5's free-mode run to
/// rounding on the same integrator (MODEL.md §11): the paper's case from zero, from trim under
/// ±50 N·m steps, with a lag and rate-limited actuator, with the clamping anti-windup while
/// saturated (its slides), on the NACA 0018 table and on fixed-step RK4. On the table's
/// piecewise-linear C_L(δ) the step controller's accept/reject decisions can flip at rounding
/// level, after which the two adaptive runs differ by the local error tolerance (measured
/// 6e-10): that case is held to 1e-8, and to 1e-12 on RK4.
#[test]
fn reduces_to_the_free_pitch_plane() {
    use towfish_opt::dynamics::Integrator;
    use towfish_opt::model::{Actuator, Controller};
    use towfish_opt::problem::Problem;
    let lagged = Actuator {
        time_constant: Some(0.1),
        rate_limit: Some(20f64.to_radians()),
    };
    let clamped = Controller {
        kp: 3.0,
        kd: 5.0,
        ki: 1.0,
        anti_windup: true,
    };
    let mut naca = common::kim2020_naca0018();
    naca.lateral = kim().lateral;
    let k = kim();
    let nominal = |p: &Problem| SimSetup::nominal(p, design_c());
    let saturating = |p: &Problem| {
        nominal(p)
            .with_controller(clamped.clone())
            .with_disturbance(300.0, 1.0)
            .with_disturbance(-600.0, 10.0)
    };
    let step = |p: &Problem, m: f64| nominal(p).with_disturbance(m, 1.0);
    let rk4 = Integrator::Rk4;
    let cases: Vec<(&str, &Problem, SimSetup, f64)> = vec![
        ("zero", &k, nominal(&k), 1e-12),
        (
            "trim +50",
            &k,
            step(&k, 50.0).with_initial(InitialState::Trim),
            1e-12,
        ),
        ("zero -50", &k, step(&k, -50.0), 1e-12),
        ("lag", &k, nominal(&k).with_actuator(lagged.clone()), 1e-12),
        ("saturating", &k, saturating(&k), 1e-12),
        (
            "saturating lag",
            &k,
            saturating(&k).with_actuator(lagged),
            1e-12,
        ),
        (
            "saturating rk4",
            &k,
            saturating(&k).with_integrator(rk4),
            1e-12,
        ),
        ("naca0018", &naca, step(&naca, 50.0), 1e-8),
        (
            "naca0018 rk4",
            &naca,
            step(&naca, 50.0).with_integrator(rk4),
            1e-12,
        ),
    ];
    let mut any_saturated = false;
    for (name, p, base, tolerance) in cases {
        let base = base.with_mode(TranslationMode::Free).with_horizon(30.0);
        let three = simulate(&base).unwrap();
        let six = simulate6(&SixDofSetup::new(base.clone(), p.lateral.clone())).unwrap();
        assert_eq!(three.samples.len(), six.samples.len());
        let mut worst: f64 = 0.0;
        let mut saturated = false;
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
                (a.delta_cmd, c.delta_cmd),
            ] {
                worst = worst.max((x - y).abs());
            }
            for v in [b.nu[1], b.nu[3], b.nu[5], b.angles[0], b.angles[2]] {
                assert_eq!(v, 0.0);
            }
            saturated |= a.delta_cmd.abs() > p.elevators.delta_max;
        }
        eprintln!("{name}: worst {worst:e}, saturated {saturated}");
        assert!(worst < tolerance, "{name}: {worst:e}");
        any_saturated |= saturated;
    }
    assert!(any_saturated);
}

/// MODEL.md §11: on kim2020 at (c), trimmed, the free 6-DOF linearisation has a real
/// eigenvalue +0.661 1/s with no fin, +0.113 1/s with 0.025 m², none positive with 0.05 m²
/// (the default); its roll mode is 9.037 rad/s, damped 8.69 rad/s.
#[test]
fn fins_make_the_towfish_directionally_stable() {
    let p = kim();
    let mut largest = Vec::new();
    for area in [0.0, 0.025, 0.05] {
        let mut lat = p.lateral.clone();
        lat.fin_area = area;
        let s = SixDofSetup::new(SimSetup::nominal(&p, design_c()), lat);
        let st = analyse_stability6(&s).unwrap();
        assert_eq!(st.states.len(), 10, "{:?}", st.states);
        let roll = st.roll.unwrap();
        assert!(
            (roll.mode.natural_frequency - 9.037).abs() < 1e-3,
            "{roll:?}"
        );
        assert!((roll.damped_frequency - 8.69).abs() < 5e-3, "{roll:?}");
        assert!(roll.roll_share > 0.999);
        largest.push(st.max_real);
        assert_eq!(st.stable, area == 0.05);
    }
    assert!((largest[0] - 0.661).abs() < 5e-4, "{largest:?}");
    assert!((largest[1] - 0.113).abs() < 5e-4, "{largest:?}");
    assert!(largest[2] < 0.0, "{largest:?}");
}

/// kim2020 with no forces at all: D = 0, W = B = 0, no tow, no elevator or fin area.
fn force_free() -> (SimSetup, towfish_opt::model::Lateral) {
    let mut p = kim();
    let v = &mut p.vehicle;
    (v.x_u, v.z_w, v.m_q, v.x_uu, v.z_ww, v.m_qq) = (0.0, 0.0, 0.0, 0.0, 0.0, 0.0);
    (v.weight, v.buoyancy) = (0.0, 0.0);
    p.elevators.area = 0.0;
    let mut lat = p.lateral.clone();
    (lat.y_v, lat.k_p, lat.n_r, lat.y_vv, lat.k_pp, lat.n_rr) = (0.0, 0.0, 0.0, 0.0, 0.0, 0.0);
    lat.fin_area = 0.0;
    let design = Design {
        r_cx: 0.05,
        x_g: 0.03,
        h_c: 0.2,
        z_g: 0.02,
    };
    let mut base = SimSetup::nominal(&p, design);
    (base.f_cx, base.f_cz) = (0.0, 0.0);
    (base, lat)
}

/// With D = 0, no restoring and no inputs ½νᵀMν is constant (νᵀC(ν)ν = 0): to 1e-8 of itself
/// over 100 s at the default tolerance (measured: 2e-10 and 3e-10), while the motion exchanges
/// energy between all six axes.
#[test]
fn kinetic_energy_is_conserved_without_forces() {
    let (base, lat) = force_free();
    for (u, v, p, r) in [(0.0, 0.0, 0.3, 0.2), (1.5, 0.05, 0.3, 0.1)] {
        let initial = State {
            u,
            ..Default::default()
        };
        let base = base
            .clone()
            .with_initial(InitialState::Given(initial))
            .with_horizon(100.0);
        let lateral = LateralInitial {
            v,
            p,
            r,
            ..Default::default()
        };
        let s = SixDofSetup::new(base, lat.clone()).with_initial_lateral(lateral);
        let sys = ClosedLoop6::new(&s).unwrap();
        let tr = simulate6(&s).unwrap();
        let ke = |s: &Sample6| {
            let mut x = StateVector6::zeros();
            x.fixed_rows_mut::<6>(0).copy_from_slice(&s.nu);
            sys.kinetic_energy(&x)
        };
        let k0 = ke(&tr.samples[0]);
        let dev = tr
            .samples
            .iter()
            .map(|s| (ke(s) - k0).abs())
            .fold(0.0, f64::max);
        assert!(dev / k0 < 1e-8, "{u} {v} {p} {r}: {:e}", dev / k0);
        // The motion is not trivial: every rate moved.
        let last = tr.last().unwrap();
        for i in [3, 4, 5] {
            assert!(
                (last.nu[i] - tr.samples[0].nu[i]).abs() > 1e-3,
                "{:?}",
                last.nu
            );
        }
    }
}

/// Small roll oscillations (no roll damping) have ω = √(K_φ/(I_x − K_ṗ)) = √(490/6) rad/s
/// (MODEL.md §11) to 1e-4.
#[test]
fn small_roll_oscillation_frequency() {
    let p = kim();
    let mut lat = p.lateral.clone();
    (lat.k_p, lat.k_pp) = (0.0, 0.0);
    let base = SimSetup::nominal(&p, design_c())
        .with_initial(InitialState::Trim)
        .with_horizon(10.0)
        .with_dt(0.001);
    let s = SixDofSetup::new(base, lat.clone()).with_initial_lateral(LateralInitial {
        phi: 0.01,
        ..Default::default()
    });
    let tr = simulate6(&s).unwrap();
    // Upward zero crossings of φ, interpolated.
    let mut ups = Vec::new();
    for w in tr.samples.windows(2) {
        let (a, b) = (w[0].phi(), w[1].phi());
        if a < 0.0 && b >= 0.0 {
            ups.push(w[0].t + (w[1].t - w[0].t) * (-a) / (b - a));
        }
    }
    let periods = (ups.len() - 1) as f64;
    let omega = 2.0 * std::f64::consts::PI * periods / (ups[ups.len() - 1] - ups[0]);
    let k_phi = towfish_opt::statics::roll_stiffness(0.0, p.vehicle.weight, 0.2, p.tow.f_cz);
    let expected = (k_phi / (lat.inertia_x - lat.k_pdot)).sqrt();
    assert!((expected - (490.0f64 / 6.0).sqrt()).abs() < 1e-12);
    eprintln!(
        "roll: {omega} rad/s vs {expected}: {:e}",
        (omega - expected) / expected
    );
    assert!(
        ((omega - expected) / expected).abs() < 1e-4,
        "{omega} vs {expected}"
    );
}

/// The response to mirrored lateral inputs is the mirror image (y → −y): v, p, r, φ, ψ change
/// sign, the pitch plane is unchanged, the elevators swap.
#[test]
fn mirror_symmetry() {
    let p = kim();
    let roll = towfish_opt::model::RollController {
        kp: 2.0,
        kd: 0.5,
        ki: 1.0,
    };
    let run = |sign: f64| {
        let base = SimSetup::nominal(&p, design_c())
            .with_initial(InitialState::Trim)
            .with_disturbance(50.0, 2.0)
            .with_horizon(20.0);
        let mut yaw_and_side = Wrench::zeros();
        (yaw_and_side[1], yaw_and_side[5]) = (sign * 15.0, sign * 5.0);
        let mut s = SixDofSetup::new(base, p.lateral.clone())
            .with_roll_gains(roll)
            .with_roll_moment(sign * 20.0, 1.0)
            .with_load(yaw_and_side, 3.0)
            .with_initial_lateral(LateralInitial {
                v: sign * 0.05,
                p: sign * 0.1,
                r: sign * 0.02,
                phi: sign * 0.05,
                psi: sign * 0.1,
            });
        s.base.output_interval = Some(0.1);
        simulate6(&s).unwrap()
    };
    let (a, b) = (run(1.0), run(-1.0));
    let mut worst: f64 = 0.0;
    let mut moved: f64 = 0.0;
    for (x, y) in a.samples.iter().zip(&b.samples) {
        for i in [0, 2, 4] {
            worst = worst.max((x.nu[i] - y.nu[i]).abs());
        }
        for i in [1, 3, 5] {
            worst = worst.max((x.nu[i] + y.nu[i]).abs());
        }
        worst = worst.max((x.angles[0] + y.angles[0]).abs());
        worst = worst.max((x.angles[1] - y.angles[1]).abs());
        worst = worst.max((x.angles[2] + y.angles[2]).abs());
        worst = worst.max((x.delta[0] - y.delta[1]).abs());
        worst = worst.max((x.delta[1] - y.delta[0]).abs());
        moved = moved.max((x.delta[0] - x.delta[1]).abs());
    }
    eprintln!("mirror: worst {worst:e}, differential {moved}");
    assert!(worst < 1e-10, "{worst:e}");
    assert!(moved > 0.01, "the elevators moved differentially: {moved}");
}

/// νᵀC(ν)ν = 0 for C_RB and C_A of kim2020 (any CG offset), and with the lateral velocities
/// zero C(ν)ν's surge, heave and pitch rows are §5's.
#[test]
fn coriolis_is_skew_symmetric_and_reduces() {
    use towfish_opt::six_dof::terms::*;
    let p = kim();
    let d = Design {
        r_cx: 0.05,
        x_g: 0.03,
        h_c: 0.2,
        z_g: 0.02,
    };
    let mut lat = p.lateral.clone();
    lat.y_g = -0.01;
    let (m_rb, m_a) = (
        rigid_body_mass(&p.vehicle, &d, &lat),
        added_mass(&p.vehicle, &lat),
    );
    let mut seed = 12345u64;
    let mut next = || {
        seed = seed
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (seed >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0
    };
    for _ in 0..100 {
        let nu = nalgebra::Vector6::from_fn(|_, _| next());
        for m in [&m_rb, &m_a] {
            let c = coriolis(m, &nu);
            let scale = m.norm() * nu.norm_squared();
            assert!(nu.dot(&c).abs() <= 1e-14 * scale, "{:e}", nu.dot(&c));
        }
    }
    lat.y_g = 0.0;
    let (m_rb, m_a) = (
        rigid_body_mass(&p.vehicle, &d, &lat),
        added_mass(&p.vehicle, &lat),
    );
    let nu3 = nalgebra::Vector3::new(1.4, 0.1, -0.2);
    let nu = nalgebra::Vector6::new(nu3.x, 0.0, nu3.y, 0.0, nu3.z, 0.0);
    let three = [
        towfish_opt::dynamics::terms::coriolis_rigid(&p.vehicle, &d, &nu3),
        towfish_opt::dynamics::terms::coriolis_added(&p.vehicle, &nu3),
    ];
    for (m, c3) in [&m_rb, &m_a].into_iter().zip(three) {
        let c = coriolis(m, &nu);
        for (i, j) in [(0, 0), (2, 1), (4, 2)] {
            assert!((c[i] - c3[j]).abs() < 1e-12, "{i}: {} vs {}", c[i], c3[j]);
        }
        for i in [1, 3, 5] {
            assert_eq!(c[i], 0.0);
        }
    }
    let m3 = towfish_opt::dynamics::terms::mass_matrix(&p.vehicle, &d);
    let m6 = mass_matrix(&p.vehicle, &d, &lat);
    for (a, i) in [0, 2, 4].into_iter().enumerate() {
        for (b, j) in [0, 2, 4].into_iter().enumerate() {
            assert!((m6[(i, j)] - m3[(a, b)]).abs() < 1e-12);
        }
    }
}

/// With the roll gains 0 both elevators follow the pitch command: δ_l = δ_r exactly, whatever
/// the lateral motion.
#[test]
fn roll_gains_zero_move_the_elevators_together() {
    let p = kim();
    let mut wrench = Wrench::zeros();
    (wrench[1], wrench[3], wrench[5]) = (30.0, -20.0, 8.0);
    let base = SimSetup::nominal(&p, design_c())
        .with_initial(InitialState::Trim)
        .with_disturbance(-50.0, 0.5)
        .with_horizon(20.0);
    let s = SixDofSetup::new(base, p.lateral.clone())
        .with_load(wrench, 1.0)
        .with_initial_lateral(LateralInitial {
            phi: 0.1,
            r: 0.05,
            ..Default::default()
        });
    assert!(s.lateral.roll.is_off());
    let tr = simulate6(&s).unwrap();
    let mut heel: f64 = 0.0;
    for x in &tr.samples {
        assert_eq!(x.delta[0], x.delta[1], "t = {}", x.t);
        assert_eq!(x.command[1], 0.0);
        heel = heel.max(x.phi().abs());
    }
    assert!(heel > 0.05, "{heel}");
}

/// With the clamping anti-windup and the roll PID on, the roll integral stays frozen while both
/// elevators are saturated on one side, from the instant they saturate with φ = 0 exactly
/// through a rolling-moment step (the clamp holds for either sign of the roll error then).
#[test]
fn roll_integral_is_clamped_while_both_elevators_are_saturated() {
    let p = kim();
    let controller = towfish_opt::model::Controller {
        kp: 3.0,
        kd: 5.0,
        ki: 1.0,
        anti_windup: true,
    };
    let base = SimSetup::nominal(&p, design_c())
        .with_controller(controller)
        .with_initial(InitialState::Trim)
        .with_disturbance(600.0, 0.5)
        .with_horizon(6.0);
    let roll = towfish_opt::model::RollController {
        kp: 0.5,
        kd: 0.1,
        ki: 1.0,
    };
    let s = SixDofSetup::new(base, p.lateral.clone())
        .with_roll_gains(roll)
        .with_roll_moment(20.0, 1.0);
    let tr = simulate6(&s).unwrap();
    let dm = p.elevators.delta_max;
    let both = |x: &Sample6| {
        x.delta
            .iter()
            .all(|d| (d.abs() - dm).abs() < 1e-12 && d.signum() == x.delta[0].signum())
    };
    let mut frozen = 0;
    for w in tr.samples.windows(2) {
        if both(&w[0]) && both(&w[1]) {
            assert_eq!(w[0].integrals[1], w[1].integrals[1], "t = {}", w[1].t);
            frozen += 1;
        }
    }
    let heeled = tr.samples.iter().any(|x| both(x) && x.phi().abs() > 1e-3);
    assert!(frozen > 10 && heeled, "{frozen} {heeled}");
}

/// A 6-DOF mass matrix that is not positive definite (a yaw inertia below the yaw added mass's
/// magnitude) is refused naming the matrix and its smallest eigenvalue, before any step.
#[test]
fn an_indefinite_mass_matrix_is_refused_naming_it() {
    let p = kim();
    let mut lat = p.lateral.clone();
    lat.inertia_z = -200.0; // I_z − N_ṙ = −200 + 144.4516 < 0
    // CG at CB: the yaw row is uncoupled, so the smallest eigenvalue is I_z − N_ṙ itself.
    let centred = Design {
        x_g: 0.0,
        ..design_c()
    };
    let s = SixDofSetup::new(SimSetup::nominal(&p, centred), lat);
    match simulate6(&s) {
        Err(towfish_opt::dynamics::SimError::InvalidSetup { field, value, .. }) => {
            assert!(field.starts_with("6-DOF mass matrix"), "{field}");
            assert!((value - (-200.0 + 144.4516)).abs() < 1e-9, "{value}");
        }
        other => panic!("expected refusal, got {other:?}"),
    }
}
