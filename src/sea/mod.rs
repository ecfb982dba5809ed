//! Ship motion in a seaway (MODEL.md section 10): the JONSWAP spectrum normalised to its
//! significant height ([`spectrum`]), the tow point's heave RAO ([`rao`]), the encounter
//! frequency ([`encounter`]), sea states and their frequency grid ([`sea_state`]), and the
//! tow point's heave ζ(t) — calm, regular or a seeded irregular realisation — with its
//! precomputed track for integrators ([`heave`]).
//!
//! Below the model layer, like [`crate::foil`] and [`crate::cable`]: it knows waves and
//! ships' tow points, not towfish. SI units and radians throughout.

pub mod encounter;
pub mod heave;
pub mod rao;
pub mod sea_state;
pub mod spectrum;

pub use encounter::encounter_frequency;
pub use heave::{HeaveTrack, RESYNC_POINTS, Realisation, ShipMotion, amplitude_ramp, ramped};
pub use rao::{RaoError, RaoTable};
pub use sea_state::{
    Amplitudes, BAND_HIGH_PEAKS, BAND_LOW_PEAKS, DEFAULT_COMPONENTS, DEFAULT_GAMMA,
    DEFAULT_HEADING, GammaRule, SeaState,
};
pub use spectrum::{
    DNV_STEEP_K, DNV_SWELL_K, Jonswap, dnv_peak_factor, jonswap, jonswap_variance_factor,
    peak_enhancement, pierson_moskowitz,
};
