//! A seeded generator of varied but physically sensible closed-loop setups built from the kim2020
//! problem, for checking integrators against the reference of `reference_solution.rs`.
//!
//! Run i takes its translation mode from i mod 3 (held, heave, free), its actuator from
//! ⌊i/3⌋ mod 3 (ideal; lag; lag + rate limit) and anti-windup from ⌊i/9⌋ mod 2, so every 18
//! consecutive runs cover all combinations; everything else is drawn from a local SplitMix64
//! (deterministic for a seed, independent of the `rand` crate's algorithms):
//! - design: r_cx, x_g uniform in the placement box; 15 % of runs beyond it (r_cx up to ±0.35 m,
//!   x_g up to ±0.2 m), where the elevator cannot hold trim and saturates persistently;
//! - operating point: a random envelope condition (for its pitch target), speed 1–2.5 m/s with
//!   f_cx scaled by speed² like the envelope's default rule;
//! - vehicle: mass, I_y, each added mass, each linear and quadratic damping coefficient scaled
//!   independently by 0.7–1.3; the weight scales with the mass and f_cz = W − B carries it;
//! - gains (log-uniform): K_p ∈ [0.5, 60], K_d ∈ [0.05, 30] (0 in 10 %), K_i ∈ [0.005, 10]
//!   (0 in 25 %); half of the ideal-actuator runs are "fast": K_d ∈ [12, 30] at 2–2.5 m/s, whose
//!   fastest closed-loop mode has |λ|·dt ≥ 0.5;
//! - actuator: T_a ∈ [0.02, 0.3] s log-uniform, rate limit 5–60 °/s;
//! - initial state: trim in half of the runs with K_i > 0 when `trim_state` finds one, else zero;
//! - 1–3 pitching-moment steps of ±(10–150) N·m, a fifth of them at t = 0, the rest at random
//!   times in the first 70 % of the horizon, half on the 0.01 s grid and half off it;
//! - horizon 20–60 s (whole seconds), dt 0.01 s, every step stored.
#![allow(dead_code)]

use towfish_opt::dynamics::{InitialState, SimSetup, TranslationMode, trim_state};
use towfish_opt::model::{Actuator, Controller, DisturbanceStep};

pub use super::rng::SplitMix64;

/// `n` named setups for `seed` (see the module documentation for what is drawn).
pub fn random_setups(seed: u64, n: usize) -> Vec<(String, SimSetup)> {
    let p = towfish_opt::problem::kim2020();
    let mut rng = SplitMix64::new(seed);
    let box_r = p.placement.r_cx;
    let box_x = p.placement.x_g;
    let g = p.vehicle.weight / p.vehicle.mass;
    (0..n)
        .map(|i| {
            let mode = [
                TranslationMode::Held,
                TranslationMode::Heave,
                TranslationMode::Free,
            ][i % 3];
            let actuator_kind = (i / 3) % 3;
            let anti_windup = (i / 9) % 2 == 1;
            let fast = actuator_kind == 0 && rng.chance(0.5);

            // Placement: inside the box, or beyond it.
            let outside = rng.chance(0.15);
            let (r_cx, x_g) = if outside {
                (
                    rng.sign() * rng.uniform(box_r.hi, 0.35),
                    rng.sign() * rng.uniform(box_x.hi, 0.2),
                )
            } else {
                (
                    rng.uniform(box_r.lo, box_r.hi),
                    rng.uniform(box_x.lo, box_x.hi),
                )
            };
            let cond = &p.envelope[rng.index(p.envelope.len())];
            let mut s = SimSetup::new(&p, cond, p.design_at(r_cx, x_g)).with_mode(mode);
            s.disturbances.clear();

            let speed = if fast {
                rng.uniform(2.0, 2.5)
            } else {
                rng.uniform(1.0, 2.5)
            };
            s.f_cx = cond.f_cx * (speed / cond.speed).powi(2);
            s.speed = speed;

            // Vehicle: every inertial and damping coefficient scaled on its own.
            let v = &mut s.vehicle;
            for c in [
                &mut v.mass,
                &mut v.inertia_y,
                &mut v.x_udot,
                &mut v.z_wdot,
                &mut v.m_qdot,
                &mut v.x_u,
                &mut v.z_w,
                &mut v.m_q,
                &mut v.x_uu,
                &mut v.z_ww,
                &mut v.m_qq,
            ] {
                *c *= rng.uniform(0.7, 1.3);
            }
            v.weight = v.mass * g;
            s.f_cz = v.weight - v.buoyancy;

            // Gains.
            let kp = rng.log_uniform(0.5, 60.0);
            let kd = if fast {
                rng.uniform(12.0, 30.0)
            } else if rng.chance(0.1) {
                0.0
            } else {
                rng.log_uniform(0.05, 30.0)
            };
            let ki = if rng.chance(0.25) {
                0.0
            } else {
                rng.log_uniform(0.005, 10.0)
            };
            s.controller = Controller {
                kp,
                kd,
                ki,
                anti_windup,
            };

            s.actuator = match actuator_kind {
                0 => Actuator::default(),
                k => Actuator {
                    time_constant: Some(rng.log_uniform(0.02, 0.3)),
                    rate_limit: (k == 2).then(|| rng.uniform(5.0, 60.0).to_radians()),
                },
            };

            let horizon = (20 + rng.index(41)) as f64;
            s.horizon = horizon;
            s.dt = 0.01;
            s.output_interval = None;

            let steps = 1 + rng.index(3);
            for _ in 0..steps {
                let magnitude = rng.sign() * rng.uniform(10.0, 150.0);
                let start = if rng.chance(0.2) {
                    0.0
                } else {
                    let t = rng.uniform(0.0, 0.7 * horizon);
                    if rng.chance(0.5) {
                        // On the grid, computed as the crate computes grid times.
                        (t / s.dt).round() * s.dt
                    } else {
                        t
                    }
                };
                s.disturbances.push(DisturbanceStep { magnitude, start });
            }

            let want_trim = ki > 0.0 && rng.chance(0.5);
            s.initial = if want_trim && trim_state(&s, 0.0).is_ok() {
                InitialState::Trim
            } else {
                InitialState::Zero
            };

            let name = format!(
                "{i:03} {mode:?} {act} aw={aw} rcx={r_cx:+.3} xg={x_g:+.3} u={speed:.2} \
                 kp={kp:.2} kd={kd:.2} ki={ki:.3} {init:?}",
                act = ["ideal", "lag", "lag+rate"][actuator_kind],
                aw = anti_windup as u8,
                init = s.initial,
            );
            (name, s)
        })
        .collect()
}
