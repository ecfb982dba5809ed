//! `place`'s roll block: the roll statics of MODEL.md section 11 at the placement `place`
//! reports, and the pitch capacity the roll reserve costs at each condition.

use serde::Serialize;

use crate::model::Design;
use crate::problem::Problem;
use crate::statics::{Balance, RollStatics, capacity_given_up, roll_statics};

/// One condition's roll statics with the frequencies in Hz too, and its roll reserve's cost.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct RollEntry {
    /// K_φ, I, K_p, ω_φ, ζ, ω_d (SI, rad/s), stable.
    #[serde(flatten)]
    pub statics: RollStatics,
    /// ω_φ / 2π, Hz.
    pub natural_frequency_hz: Option<f64>,
    /// ω_d / 2π, Hz.
    pub damped_frequency_hz: Option<f64>,
    /// M_e,max with no roll reserve (δ_u for pitch), N·m.
    pub capacity_without_reserve_nm: f64,
    /// That less the pitch capacity at δ_u − δ_a,res (the condition's `capacity_nm`), N·m.
    pub capacity_given_up_nm: f64,
}

/// `place`'s roll block (MODEL.md section 11).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct RollSummary {
    /// The design the roll statics are of (the max-margin placement).
    pub design: Design,
    /// δ_a,res, deg.
    pub roll_reserve_deg: f64,
    pub conditions: Vec<RollEntry>,
}

/// The roll block of a problem at the design `d`; `balances` are the problem's
/// ([`Balance::of_envelope`], with its roll reserve), in envelope order.
pub fn roll_summary(p: &Problem, d: &Design, balances: &[Balance]) -> RollSummary {
    let hz = |w: f64| w / std::f64::consts::TAU;
    let conditions = roll_statics(p, d)
        .into_iter()
        .zip(&p.envelope)
        .zip(balances)
        .map(|((statics, c), b)| {
            let full = Balance::new(c, p.vehicle.weight, &p.elevators, &p.water).capacity;
            let reserve = p.placement.roll_reserve;
            debug_assert_eq!(b.roll_reserve, reserve);
            RollEntry {
                natural_frequency_hz: statics.natural_frequency.map(hz),
                damped_frequency_hz: statics.damped_frequency.map(hz),
                statics,
                capacity_without_reserve_nm: full,
                capacity_given_up_nm: capacity_given_up(
                    c,
                    p.vehicle.weight,
                    &p.elevators,
                    &p.water,
                    reserve,
                ),
            }
        })
        .collect();
    RollSummary {
        design: *d,
        roll_reserve_deg: p.placement.roll_reserve.to_degrees(),
        conditions,
    }
}
