//! The tow cable, quasi-static (MODEL.md section 9): a cable of weight w per length in a
//! uniform flow, from the towfish's towing point up to the ship's tow point, with the
//! towfish's tow force as the boundary condition at its lower end. Answers the towing depth,
//! layback, tensions and angles for a speed and a cable length, and the inverse problems
//! (length or speed for a depth).
//!
//! Below the model layer, like [`crate::foil`]: it knows cables and flows, not towfish.

mod equations;
mod inverse;
mod line;
pub mod lumped;
pub mod point_body;
mod shape;

pub use equations::{
    CableState, Loads, critical_angle, derivatives, ix, normal_drag, tangential_drag, towfish_end,
};
pub use inverse::{
    LENGTH_LIMIT_M, LengthForDepth, SpeedForDepth, length_for_depth, speed_for_depth,
};
pub use line::{
    AxialDamping, Cable, GRAVITY_MPS2, mass_from_weight_in_water, weight_in_water_from_mass,
};
pub use lumped::{LineForces, LumpedLine, Scratch, Vec2};
pub use point_body::{PointBody, PointBodySample, PointBodyTow};
pub use shape::{ATOL, CableError, CablePoint, MAX_STEPS, RTOL, TowedCable};
