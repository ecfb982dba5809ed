//! The towed cable as an initial-value problem in arc length (MODEL.md section 9): adaptive
//! Dormand–Prince 5(4) ([`crate::dopri`]) from the towfish up, stepping exactly onto every
//! requested length, and locating a target depth by bracketing inside the step that crosses it.
//!
//! Tolerance: each step's local error is held below [`ATOL`] + [`RTOL`]·|y| per component
//! (tension in N, angle in rad, lengths in m); the MODEL.md §9 figures are reproduced to their
//! printed digits and the no-drag catenary to 1e-9 relative (tests/cable_quasi_static.rs).

use crate::dopri::{Step, step};

use super::equations::{
    CableState, Loads, angle, critical_angle, derivatives, ix, tension, towfish_end,
};
use super::line::Cable;

/// Relative tolerance of a step.
pub const RTOL: f64 = 1e-10;
/// Absolute tolerance of a step (N, rad, m).
pub const ATOL: f64 = 1e-9;
/// Steps allowed per integration before it is called a failure.
pub const MAX_STEPS: usize = 100_000;

/// Why an integration failed (not an answer: a bug or a value no cable reaches).
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum CableError {
    #[error("the cable state became non-finite at s = {arc_length} m (tension {tension} N)")]
    NonFinite { arc_length: f64, tension: f64 },
    #[error("the cable integration needed more than {MAX_STEPS} steps to reach s = {target} m")]
    StepBudget { target: f64 },
    #[error(
        "the lumped cable has no steady shape rising from its lower end to the ship for the end force ({forward:.1} N forward, {up:.1} N up)"
    )]
    NoSteadyShape { forward: f64, up: f64 },
}

/// The cable at one arc length s from the towfish.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CablePoint {
    /// s, unstretched arc length from the towfish, m.
    pub arc_length: f64,
    /// T, N.
    pub tension: f64,
    /// φ, above the horizontal, rad.
    pub angle: f64,
    /// x(s): how far this point is ahead of the towfish, m.
    pub layback: f64,
    /// h(s): how far this point is above the towfish, m.
    pub depth: f64,
    /// ∫ T/EA ds, m (0 when inextensible).
    pub stretch: f64,
}

impl CablePoint {
    fn new(arc_length: f64, y: &CableState) -> Self {
        Self {
            arc_length,
            tension: tension(y),
            angle: angle(y),
            layback: y[ix::LAYBACK],
            depth: y[ix::DEPTH],
            stretch: y[ix::STRETCH],
        }
    }
}

/// One cable towed at one speed with one towfish force: everything §9 needs to integrate.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TowedCable {
    pub loads: Loads,
    /// The state at the towfish.
    pub start: CableState,
}

/// Where an integration stands: arc length, state, slope and the next step to try.
#[derive(Clone, Copy)]
struct Cursor {
    s: f64,
    y: CableState,
    f: CableState,
    h: f64,
}

impl TowedCable {
    /// `cable` towed at `speed` (m/s) in water of `density` (kg/m³), pulling the towfish
    /// forward `f_cx` and up `f_cz` (N).
    pub fn new(cable: &Cable, speed: f64, density: f64, f_cx: f64, f_cz: f64) -> Self {
        Self {
            loads: Loads::new(cable, speed, density),
            start: towfish_end(f_cx, f_cz),
        }
    }

    /// φ_c, rad: the angle a long cable approaches.
    pub fn critical_angle(&self) -> f64 {
        critical_angle(&self.loads)
    }

    /// The cable at the towfish (s = 0).
    pub fn towfish_end(&self) -> CablePoint {
        CablePoint::new(0.0, &self.start)
    }

    /// The cable at arc length `length` (m, ≥ 0).
    pub fn at_length(&self, length: f64) -> Result<CablePoint, CableError> {
        Ok(self.at_lengths(&[length])?[0])
    }

    /// The cable at each arc length of `lengths` (m, ascending, ≥ 0), in one integration that
    /// steps exactly onto each.
    pub fn at_lengths(&self, lengths: &[f64]) -> Result<Vec<CablePoint>, CableError> {
        let mut cursor = self.cursor();
        let mut out = Vec::with_capacity(lengths.len());
        for &target in lengths {
            debug_assert!(target >= cursor.s, "lengths must ascend");
            cursor = self.advance(cursor, target, None)?.0;
            out.push(CablePoint::new(target, &cursor.y));
        }
        Ok(out)
    }

    /// The first point, up to arc length `max_length`, where the towfish is `depth` below the
    /// cable (h(s) = depth), or `None` when the cable is still shallower at `max_length`.
    pub fn where_depth(
        &self,
        depth: f64,
        max_length: f64,
    ) -> Result<Option<CablePoint>, CableError> {
        let event = |y: &CableState| y[ix::DEPTH] - depth;
        match self.advance(self.cursor(), max_length, Some(&event))? {
            (c, true) => Ok(Some(CablePoint::new(c.s, &c.y))),
            (_, false) => Ok(None),
        }
    }

    fn cursor(&self) -> Cursor {
        let f = derivatives(&self.loads, &self.start);
        // A first trial step of a tenth of the length over which φ turns by a radian:
        // dφ/ds = (H dV/ds − V dH/ds) / T².
        let (h, v) = (self.start[ix::HORIZONTAL], self.start[ix::VERTICAL]);
        let turn = ((h * f[ix::VERTICAL] - v * f[ix::HORIZONTAL]) / (h * h + v * v))
            .abs()
            .max(1e-6);
        Cursor {
            s: 0.0,
            y: self.start,
            f,
            h: 0.1 / turn,
        }
    }

    fn trial(&self, c: &Cursor, h: f64) -> Step<5> {
        step(|y| derivatives(&self.loads, y), &c.y, &c.f, h, RTOL, ATOL)
    }

    /// Integrate from `c` to arc length `target`, or until `event` (increasing through zero)
    /// crosses zero; the flag says whether it did. The event is located by bracketing on
    /// re-taken steps (Illinois), so the state there is as accurate as any step's end.
    fn advance(
        &self,
        mut c: Cursor,
        target: f64,
        event: Option<&dyn Fn(&CableState) -> f64>,
    ) -> Result<(Cursor, bool), CableError> {
        if let Some(g) = event
            && g(&c.y) >= 0.0
        {
            return Ok((c, true));
        }
        let mut steps = 0;
        while c.s < target {
            steps += 1;
            if steps > MAX_STEPS {
                return Err(CableError::StepBudget { target });
            }
            let last = c.h >= target - c.s;
            let h = if last { target - c.s } else { c.h };
            let trial = self.trial(&c, h);
            let grow = 0.9 * trial.error.powf(-0.2);
            #[allow(clippy::neg_cmp_op_on_partial_ord)] // a NaN error is a rejection too
            if !(trial.error <= 1.0) {
                if !trial.error.is_finite() && h < 1e-12 * target.max(1.0) {
                    return Err(CableError::NonFinite {
                        arc_length: c.s,
                        tension: tension(&c.y),
                    });
                }
                c.h = h * grow.clamp(0.1, 0.9);
                continue;
            }
            if !trial.x.iter().all(|v| v.is_finite()) {
                return Err(CableError::NonFinite {
                    arc_length: c.s + h,
                    tension: tension(&trial.x),
                });
            }
            if let Some(g) = event
                && g(&trial.x) >= 0.0
            {
                return Ok((self.locate(&c, h, g(&c.y), g(&trial.x), g), true));
            }
            let next_h = h * grow.clamp(0.2, 5.0);
            c = Cursor {
                s: if last { target } else { c.s + h },
                y: trial.x,
                f: trial.f,
                // Keep the controller's step, not the shortened last one.
                h: if last { c.h.max(next_h) } else { next_h },
            };
        }
        Ok((c, false))
    }

    /// The point inside the step of size `h` from `c` where `g` crosses zero (g(c) = `g0` < 0,
    /// g(end) = `g1` ≥ 0), by Illinois on re-taken steps of size θ·h.
    fn locate(
        &self,
        c: &Cursor,
        h: f64,
        g0: f64,
        g1: f64,
        g: &dyn Fn(&CableState) -> f64,
    ) -> Cursor {
        let at = |theta: f64| self.trial(c, theta * h).x;
        let theta = crate::roots::illinois(|t| g(&at(t)), 0.0, 1.0, g0, g1, 1e-15, 200);
        let y = at(theta);
        Cursor {
            s: c.s + theta * h,
            y,
            f: derivatives(&self.loads, &y),
            h,
        }
    }
}
