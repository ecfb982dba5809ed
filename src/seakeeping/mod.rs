//! The towfish on a dynamic cable behind a heaving ship (MODEL.md section 10): the free-mode
//! towfish of [`crate::dynamics`] with its position integrated, on the lumped-mass cable of
//! [`crate::cable::LumpedLine`], the ship's tow point moving forward at U and heaving with
//! ζ(t) (regular, or a sea state's realisation from [`crate::sea`]). Starts from the towfish's
//! steady tow on the quasi-static shape (MODEL.md §9), so calm water stays steady; reports
//! pitch RMS, depth, tensions and slack after a warm-up.
//!
//! Above [`crate::dynamics`] and [`crate::cable`]; [`crate::analysis`] builds its runs from
//! a problem's scenarios.

mod condensed;
mod condensed_run;
mod coupled;
mod linear;
mod run;
mod steady;

pub use condensed::{CondensedCable, Mode, band_of};
pub use condensed_run::{STATE_SIZES, TOLERANCE as CONDENSED_TOLERANCE, run_condensed};
pub use coupled::{Coupled, Scratch, SeaSample, earth_velocity, ix, towing_point};
pub use linear::{Eliminated, LinearTow, Response, SpectralRms, TowfishBlock, components};
pub use run::{
    CableObserver, CableRecorder, CableRunError, CableRunOutcome, CableRunResult, CableRunSetup,
    CableRunStatus, SLACK_FOR_GOOD_S, STABLE_RATE_STEP, SeaMetrics, run_cable, start,
};
pub use steady::{SteadyTow, earth_from_body, steady_tow};
