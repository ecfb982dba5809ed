//! Setups for the batched path (`simulate_metrics_batch`) and its bench: the 8 tuning
//! scenarios of a design (kim2020's `[tuning]`: slow and fast, ±50 N·m at t = 0 from trim,
//! ideal and realistic actuators) under given gains, and a varied set around them (placement
//! points, translation modes, the NACA 0018 table foil).
#![allow(dead_code)]

use towfish_opt::dynamics::{SimSetup, TranslationMode};
use towfish_opt::model::Design;
use towfish_opt::problem::Problem;

/// The tuned gains of kim2020 (K_p, K_d s, K_i 1/s).
pub const TUNED: (f64, f64, f64) = (11.3358, 3.0537, 9.9999);
/// The paper's gains.
pub const PAPER: (f64, f64, f64) = (3.0, 5.0, 0.01);

/// The max-margin design of `place` for `p`.
pub fn max_margin_design(p: &Problem) -> Design {
    towfish_opt::analysis::place(p, None)
        .expect("place runs")
        .max_margin
        .design
}

/// The tuning scenarios of `p`'s max-margin design (8 for kim2020) with `design` and `gains`
/// put in.
pub fn tuning_setups(p: &Problem, design: Design, (kp, kd, ki): (f64, f64, f64)) -> Vec<SimSetup> {
    let spec = p.tuning.as_ref().expect("a [tuning] table");
    towfish_opt::tuning::tuning_scenarios(p, spec, Some(max_margin_design(p)))
        .expect("tuning scenarios")
        .into_iter()
        .filter(|sc| sc.name.starts_with("max_margin/"))
        .map(|sc| {
            let mut s = sc.setup;
            s.design = design;
            s.controller.kp = kp;
            s.controller.kd = kd;
            s.controller.ki = ki;
            s
        })
        .collect()
}

/// The tuning scenarios (1.2 and 2.0 m/s, ±50 N·m from trim, ideal and 0.05 s / 20 °/s
/// actuators) at the max-margin design and two corners and the centre of the placement box,
/// under the tuned and the paper's gains, in held, heave and free modes (8 × 4 × 2 × 3 = 192
/// runs), then the same scenarios of the NACA 0018 table foil at its max-margin design, tuned
/// gains, held and free (16 runs, `naca` given).
pub fn varied_setups(p: &Problem, naca: Option<&Problem>) -> Vec<SimSetup> {
    let (r, x) = (p.placement.r_cx, p.placement.x_g);
    let designs = [
        max_margin_design(p),
        p.design_at(r.lo, x.lo),
        p.design_at(r.hi, x.hi),
        p.design_at(0.5 * (r.lo + r.hi), 0.5 * (x.lo + x.hi)),
    ];
    let modes = [
        TranslationMode::Held,
        TranslationMode::Heave,
        TranslationMode::Free,
    ];
    let mut out = Vec::new();
    for design in designs {
        for gains in [TUNED, PAPER] {
            for mode in modes {
                out.extend(
                    tuning_setups(p, design, gains)
                        .into_iter()
                        .map(|s| s.with_mode(mode)),
                );
            }
        }
    }
    if let Some(q) = naca {
        for mode in [TranslationMode::Held, TranslationMode::Free] {
            out.extend(
                tuning_setups(q, max_margin_design(q), TUNED)
                    .into_iter()
                    .map(|s| s.with_mode(mode)),
            );
        }
    }
    out
}
