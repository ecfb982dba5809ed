//! Elevator foil section data with stall (MODEL.md section 8): lift and drag coefficient tables
//! per Reynolds number, read from a CSV ([`table`]), interpolated in α and log₁₀ Re
//! ([`section`]), optionally transformed to a finite span ([`FoilTable::with_finite_span`]),
//! with the stall angle, the usable lift and the inverse of C_L on its pre-stall branch
//! ([`Section::stall`], [`Section::angle_for_lift`]).
//!
//! Coefficients are referred to the elevator's planform area; angles are radians inside.
//! Elevators are symmetric foils: C_L(−α) = −C_L(α), C_D(−α) = C_D(α), from the rows with α ≥ 0.

mod section;
mod table;

pub use section::{Section, Stall, StallError};
pub use table::{FoilError, FoilTable, NACA0018_CSV, ReynoldsBlock};

/// The Reynolds number u·c/ν of a chord `c` m at speed `u` m/s in water of kinematic viscosity
/// `nu` m²/s (MODEL.md section 8).
pub fn reynolds_number(u: f64, chord: f64, nu: f64) -> f64 {
    u.abs() * chord / nu
}
