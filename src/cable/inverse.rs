//! The inverse problems of MODEL.md section 9, by bracketing: the cable length that puts the
//! towfish at a target depth (the depth increases with the length), and the tow speed that does
//! it at a given length (the depth falls as the speed rises). Unreachable targets are answers
//! with the limit that binds, not errors.

use super::line::Cable;
use super::shape::{CableError, CablePoint, TowedCable};

/// The longest cable any search considers, m (100 km).
pub const LENGTH_LIMIT_M: f64 = 1e5;

/// The answer to "how much cable for this depth?".
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum LengthForDepth {
    /// The cable at the ship when the towfish is at the depth; `arc_length` is the length.
    Reached(CablePoint),
    /// Even `max_length` of cable (the winch's, or [`LENGTH_LIMIT_M`]) leaves the towfish
    /// shallower: `at_max` is the cable's top there.
    BeyondMaxLength { max_length: f64, at_max: CablePoint },
}

/// The cable length that puts the towfish `depth` (m, > 0) below the ship's tow point, with
/// at most the cable's `max_length` (or [`LENGTH_LIMIT_M`]) out.
///
/// The search is one integration with the depth as its event, so it is bracketed by the step
/// that crosses it. The angle stays between φ(0) and φ_c (φ_c attracts), so
/// dh/ds ≥ sin(min(φ(0), φ_c)) and no more than depth / sin(min(φ(0), φ_c)) is ever needed.
pub fn length_for_depth(
    cable: &Cable,
    towed: &TowedCable,
    depth: f64,
) -> Result<LengthForDepth, CableError> {
    let slowest = towed.towfish_end().angle.min(towed.critical_angle()).sin();
    let enough = 1.01 * depth / slowest + 1.0;
    let cap = cable
        .max_length
        .unwrap_or(LENGTH_LIMIT_M)
        .min(LENGTH_LIMIT_M);
    // The bound needs φ(0) in (0°, 90°] (a towfish pulled up and not backwards, as validated
    // problems are); otherwise search up to the cap.
    let reach = if enough.is_finite() && slowest > 0.0 {
        enough.min(cap)
    } else {
        cap
    };
    match towed.where_depth(depth, reach)? {
        Some(p) => Ok(LengthForDepth::Reached(p)),
        None => Ok(LengthForDepth::BeyondMaxLength {
            max_length: cap,
            at_max: towed.at_length(cap)?,
        }),
    }
}

/// The answer to "how fast for this depth with this much cable out?".
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum SpeedForDepth {
    /// The speed, and the cable's top there.
    Reached { speed: f64, top: CablePoint },
    /// Even at the slowest speed the towfish is shallower (the cable cannot hang steeper).
    TooDeep { slowest: f64, top: CablePoint },
    /// Even at the fastest speed the towfish is deeper.
    TooShallow { fastest: f64, top: CablePoint },
}

/// The tow speed in `speeds` = [lo, hi] (m/s) that puts the towfish `depth` (m) below the ship
/// with `length` (m) of cable out. `towed_at(u)` is the cable at speed u (its towfish forces
/// follow the speed as the condition's rule says). Illinois on depth(u) − depth, to 1e-12 m/s.
pub fn speed_for_depth(
    towed_at: impl Fn(f64) -> TowedCable,
    length: f64,
    depth: f64,
    (lo, hi): (f64, f64),
) -> Result<SpeedForDepth, CableError> {
    let top = |u: f64| towed_at(u).at_length(length);
    let (top_lo, top_hi) = (top(lo)?, top(hi)?);
    if top_lo.depth < depth {
        return Ok(SpeedForDepth::TooDeep {
            slowest: lo,
            top: top_lo,
        });
    }
    if top_hi.depth > depth {
        return Ok(SpeedForDepth::TooShallow {
            fastest: hi,
            top: top_hi,
        });
    }
    if top_lo.depth == depth {
        return Ok(SpeedForDepth::Reached {
            speed: lo,
            top: top_lo,
        });
    }
    // A failure inside the bracket stops the search (NaN) and is the answer.
    let failure = std::cell::Cell::new(None);
    let miss = |u: f64| match top(u) {
        Ok(p) => p.depth - depth,
        Err(e) => {
            failure.set(Some(e));
            f64::NAN
        }
    };
    let speed = crate::roots::illinois(
        miss,
        lo,
        hi,
        top_lo.depth - depth,
        top_hi.depth - depth,
        1e-12,
        200,
    );
    if let Some(e) = failure.take() {
        return Err(e);
    }
    Ok(SpeedForDepth::Reached {
        speed,
        top: top(speed)?,
    })
}

impl SpeedForDepth {
    /// Why `length` (m) of cable cannot tow at the target depth, as a predicate ("is deeper
    /// than …"); `None` when it can.
    pub fn why_not(&self, length: f64) -> Option<String> {
        match self {
            SpeedForDepth::Reached { .. } => None,
            SpeedForDepth::TooDeep { slowest, top } => Some(format!(
                "is deeper than {length} m of cable tows at any speed from {slowest} m/s (at \
                 {slowest} m/s it tows at {:.3} m)",
                top.depth
            )),
            SpeedForDepth::TooShallow { fastest, top } => Some(format!(
                "is shallower than {length} m of cable tows at any speed up to {fastest} m/s (at \
                 {fastest} m/s it is still {:.3} m deep)",
                top.depth
            )),
        }
    }
}

impl LengthForDepth {
    /// Why no cable tows at the target depth at `speed` (m/s), as a predicate ("needs more
    /// cable than …"); `None` when one does. `winch` says whether the limit was the cable's
    /// `max_length` (else [`LENGTH_LIMIT_M`]).
    pub fn why_not(&self, speed: f64, winch: bool) -> Option<String> {
        match self {
            LengthForDepth::Reached(_) => None,
            LengthForDepth::BeyondMaxLength { max_length, at_max } => {
                let limit = if winch {
                    format!("the winch's max_length_m = {max_length} m")
                } else {
                    format!("{} km, the longest cable considered", LENGTH_LIMIT_M / 1e3)
                };
                Some(format!(
                    "needs more cable than {limit} at {speed} m/s ({max_length} m tows at {:.3} m)",
                    at_max.depth
                ))
            }
        }
    }
}
