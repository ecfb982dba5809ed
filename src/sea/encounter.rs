//! The encounter frequency of a wave component met by a ship under way (MODEL.md section 10).

use crate::cable::GRAVITY_MPS2;

/// ω_e = ω − ω² U cos β / g, rad/s (MODEL.md section 10; deep-water dispersion k = ω²/g):
/// the frequency at which a ship at `speed` U m/s meets waves of frequency `omega` rad/s
/// travelling at `heading` β rad relative to its course (β = π: head seas, met more often;
/// β = 0: following seas). g = 9.8 m/s², the project's.
pub fn encounter_frequency(omega: f64, speed: f64, heading: f64) -> f64 {
    omega - omega * omega * speed * heading.cos() / GRAVITY_MPS2
}
