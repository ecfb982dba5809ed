//! One six-degree-of-freedom run, fully specified (MODEL.md section 11): the pitch-plane
//! setup it extends, the lateral data, the side force, the roll target, wrench steps and the
//! lateral initial state. SI, radians.

use super::terms::Wrench;
use crate::dynamics::{SimError, SimSetup};
use crate::model::{Design, Lateral, OperatingCondition, RollController};
use crate::problem::Problem;

/// A body-axis wrench step (X, Y, Z, K, M, N), N / N·m, acting from `start` s on.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LoadStep {
    pub wrench: Wrench,
    /// s.
    pub start: f64,
}

/// The lateral part of the initial state, added to whichever initial state the pitch-plane
/// setup chooses (zero or trim; MODEL.md section 11).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct LateralInitial {
    /// v, m/s.
    pub v: f64,
    /// p, rad/s.
    pub p: f64,
    /// r, rad/s.
    pub r: f64,
    /// φ, rad.
    pub phi: f64,
    /// ψ, rad.
    pub psi: f64,
}

/// A six-degree-of-freedom setup. `base` gives the vehicle, water, elevators, design, speed,
/// tow force, pitch target, pitch PID, the actuator of each elevator, the pitching-moment steps,
/// the initial state, horizon, grid and integrator; its translation mode is not used (all six
/// degrees of freedom are free, C₀ at the current u).
#[derive(Debug, Clone, PartialEq)]
pub struct SixDofSetup {
    pub base: SimSetup,
    /// Sway, roll and yaw data, elevator offset, fins and the roll PID.
    pub lateral: Lateral,
    /// f_cy, the tow force to starboard (earth frame), N.
    pub side_force: f64,
    /// φ_d, the roll target, rad.
    pub roll_target: f64,
    /// Wrench steps, on top of `base`'s pitching-moment steps.
    pub loads: Vec<LoadStep>,
    pub initial_lateral: LateralInitial,
}

impl SixDofSetup {
    /// `base` in six degrees of freedom with the lateral data `lateral`: no side force, φ_d = 0,
    /// no extra steps, lateral initial state zero.
    pub fn new(base: SimSetup, lateral: Lateral) -> Self {
        Self {
            base,
            lateral,
            side_force: 0.0,
            roll_target: 0.0,
            loads: Vec::new(),
            initial_lateral: LateralInitial::default(),
        }
    }

    /// A run of problem `p` at condition `cond` with design `design` (as [`SimSetup::new`],
    /// the problem's lateral data and roll PID).
    pub fn from_problem(p: &Problem, cond: &OperatingCondition, design: Design) -> Self {
        Self::new(SimSetup::new(p, cond, design), p.lateral.clone())
    }

    /// Adds the wrench step `wrench` (X, Y, Z, K, M, N) from `start` s.
    pub fn with_load(mut self, wrench: Wrench, start: f64) -> Self {
        self.loads.push(LoadStep { wrench, start });
        self
    }

    /// Adds a rolling-moment step of `magnitude` N·m (starboard down positive) from `start` s.
    pub fn with_roll_moment(self, magnitude: f64, start: f64) -> Self {
        let mut w = Wrench::zeros();
        w[3] = magnitude;
        self.with_load(w, start)
    }

    pub fn with_initial_lateral(mut self, initial: LateralInitial) -> Self {
        self.initial_lateral = initial;
        self
    }

    pub fn with_roll_gains(mut self, roll: RollController) -> Self {
        self.lateral.roll = roll;
        self
    }

    /// Every step of the run in one list: `base`'s pitching moments (in their order), then
    /// the wrench steps.
    pub fn steps(&self) -> Vec<LoadStep> {
        let pitch = self.base.disturbances.iter().map(|s| {
            let mut w = Wrench::zeros();
            w[4] = s.magnitude;
            LoadStep {
                wrench: w,
                start: s.start,
            }
        });
        pitch.chain(self.loads.iter().copied()).collect()
    }

    /// Checks what `base` does not: finite lateral inputs and steps, a roll inertia.
    pub(crate) fn check(&self) -> Result<(), SimError> {
        let bad = |field, value, reason| {
            Err(SimError::InvalidSetup {
                field,
                value,
                reason,
            })
        };
        let i = &self.initial_lateral;
        for (field, v) in [
            ("side_force", self.side_force),
            ("roll_target", self.roll_target),
            ("initial v", i.v),
            ("initial p", i.p),
            ("initial r", i.r),
            ("initial phi", i.phi),
            ("initial psi", i.psi),
        ] {
            if !v.is_finite() {
                return bad(field, v, "must be finite");
            }
        }
        for s in &self.loads {
            if let Some(v) = s.wrench.iter().find(|v| !v.is_finite()) {
                return bad("loads.wrench", *v, "must be finite");
            }
            if !s.start.is_finite() {
                return bad("loads.start", s.start, "must be finite");
            }
        }
        let lat = &self.lateral;
        let roll_inertia = lat.inertia_x - lat.k_pdot;
        if roll_inertia.is_nan() || roll_inertia <= 0.0 {
            return bad(
                "vehicle.inertia_roll_kgm2",
                lat.inertia_x,
                "I_x − K_ṗ must be > 0: give inertia_roll_kgm2 (or diameter_m for its default)",
            );
        }
        Ok(())
    }
}
