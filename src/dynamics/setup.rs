//! One closed-loop simulation, fully specified: vehicle, design, operating point, controller,
//! actuator, translation mode, disturbances, initial state and time grid. SI, radians.

use super::disturbance::DisturbanceStep;
use super::error::SimError;
use super::mode::TranslationMode;
use super::state::State;
use crate::model::{Actuator, Controller, Design, Elevators, OperatingCondition, Vehicle, Water};
use crate::problem::Problem;
use crate::statics::Balance;

/// Where a run starts (MODEL.md section 5).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub enum InitialState {
    /// The paper's: u = u₀, w = q = θ = e_I = δ = 0.
    #[default]
    Zero,
    /// The trim equilibrium at θ_d with the disturbances absent (see [`super::trim_state`]).
    Trim,
    /// A given state; u is reset to u₀ unless surge is free, w to 0 in held mode.
    Given(State),
}

/// How the equations are integrated.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Integrator {
    /// Classical RK4, one step per `dt` (split at disturbance starts): fixed-step, for
    /// reproducing older results. Switches inside a step (saturation, rate limit, clamp) and
    /// fast modes (|λ|·dt ≳ 0.3) cost it accuracy.
    Rk4,
    /// Dormand–Prince 5(4) with error control (per component: |local error| ≤ `atol` +
    /// `rtol`·|x|), every switch located as an event, samples on the dt grid from the dense
    /// output. The default, at [`Integrator::DEFAULT_RTOL`] and [`Integrator::DEFAULT_ATOL`].
    DormandPrince { rtol: f64, atol: f64 },
}

impl Integrator {
    /// Default relative tolerance of the adaptive integrator.
    pub const DEFAULT_RTOL: f64 = 1e-10;
    /// Default absolute tolerance of the adaptive integrator (rad, rad/s, m/s, rad·s).
    pub const DEFAULT_ATOL: f64 = 1e-13;
    /// Accepted relative tolerances, inclusive: below 1e-13 the step-size control works on
    /// rounding noise (atol = 1e-3·rtol is then 1e-16 rad), above 1e-2 the integration is too
    /// coarse to report.
    pub const RTOL_RANGE: (f64, f64) = (1e-13, 1e-2);

    /// The adaptive integrator at relative tolerance `rtol` and absolute `rtol`·10⁻³.
    pub fn adaptive(rtol: f64) -> Self {
        Integrator::DormandPrince {
            rtol,
            atol: rtol * 1e-3,
        }
    }
}

impl Default for Integrator {
    fn default() -> Self {
        Integrator::DormandPrince {
            rtol: Self::DEFAULT_RTOL,
            atol: Self::DEFAULT_ATOL,
        }
    }
}

/// A simulation setup. The vehicle's own `x_g`, `z_g` are ignored: `design` decides them.
#[derive(Debug, Clone, PartialEq)]
pub struct SimSetup {
    pub vehicle: Vehicle,
    pub water: Water,
    pub elevators: Elevators,
    /// Towing point and CG, m.
    pub design: Design,
    /// u₀, tow speed, m/s.
    pub speed: f64,
    /// f_cx, forward tow force (earth frame), N.
    pub f_cx: f64,
    /// f_cz, upward tow force (earth frame), N.
    pub f_cz: f64,
    /// θ_d, pitch target, rad.
    pub pitch_target: f64,
    pub controller: Controller,
    pub actuator: Actuator,
    pub mode: TranslationMode,
    /// Pitching-moment steps, summed.
    pub disturbances: Vec<DisturbanceStep>,
    pub initial: InitialState,
    /// Simulated time, s (a whole number of steps).
    pub horizon: f64,
    /// Grid step, s: where samples are taken (and metrics evaluated); the step of RK4.
    pub dt: f64,
    pub integrator: Integrator,
    /// Interval at which [`super::simulate`] stores samples, s (a whole number of steps);
    /// `None` stores every step.
    pub output_interval: Option<f64>,
}

/// The time grid of a run: `steps` intervals of `dt`, a sample stored every `stride` steps.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Grid {
    pub steps: usize,
    pub dt: f64,
    pub stride: usize,
}

impl SimSetup {
    /// Default horizon, s.
    pub const DEFAULT_HORIZON: f64 = 60.0;
    /// Default grid step, s.
    pub const DEFAULT_DT: f64 = 0.01;

    /// A run of problem `p` at operating condition `cond` with design `design`: held mode, zero
    /// initial state, 60 s at 0.01 s. A nonzero `cond.disturbance` becomes a step at t = 0.
    pub fn new(p: &Problem, cond: &OperatingCondition, design: Design) -> Self {
        let disturbances = if cond.disturbance != 0.0 {
            vec![DisturbanceStep {
                magnitude: cond.disturbance,
                start: 0.0,
            }]
        } else {
            Vec::new()
        };
        Self {
            vehicle: p.vehicle.clone(),
            water: p.water.clone(),
            elevators: p.elevators.clone(),
            design,
            speed: cond.speed,
            f_cx: cond.f_cx,
            f_cz: cond.f_cz,
            pitch_target: cond.pitch_target,
            controller: p.controller.clone(),
            actuator: p.actuator.clone(),
            mode: TranslationMode::Held,
            disturbances,
            initial: InitialState::Zero,
            horizon: Self::DEFAULT_HORIZON,
            dt: Self::DEFAULT_DT,
            integrator: Integrator::default(),
            output_interval: None,
        }
    }

    /// [`SimSetup::new`] at the problem's first (nominal) envelope condition.
    pub fn nominal(p: &Problem, design: Design) -> Self {
        Self::new(p, &p.envelope[0], design)
    }

    pub fn with_mode(mut self, mode: TranslationMode) -> Self {
        self.mode = mode;
        self
    }

    /// Adds a pitching-moment step of `magnitude` N·m from `start` s.
    pub fn with_disturbance(mut self, magnitude: f64, start: f64) -> Self {
        self.disturbances.push(DisturbanceStep { magnitude, start });
        self
    }

    pub fn with_initial(mut self, initial: InitialState) -> Self {
        self.initial = initial;
        self
    }

    pub fn with_horizon(mut self, horizon: f64) -> Self {
        self.horizon = horizon;
        self
    }

    pub fn with_dt(mut self, dt: f64) -> Self {
        self.dt = dt;
        self
    }

    pub fn with_integrator(mut self, integrator: Integrator) -> Self {
        self.integrator = integrator;
        self
    }

    pub fn with_output_interval(mut self, interval: f64) -> Self {
        self.output_interval = Some(interval);
        self
    }

    pub fn with_controller(mut self, controller: Controller) -> Self {
        self.controller = controller;
        self
    }

    pub fn with_actuator(mut self, actuator: Actuator) -> Self {
        self.actuator = actuator;
        self
    }

    /// The static balance (MODEL.md section 3) at this setup's operating point with a constant
    /// disturbance `m_d`, N·m.
    pub fn balance(&self, m_d: f64) -> Balance {
        let cond = OperatingCondition {
            name: String::new(),
            speed: self.speed,
            f_cx: self.f_cx,
            f_cz: self.f_cz,
            pitch_target: self.pitch_target,
            disturbance: m_d,
            cable: None,
        };
        Balance::new(&cond, self.vehicle.weight, &self.elevators, &self.water)
    }

    /// Checks the time grid and the operating point and returns the grid.
    pub fn grid(&self) -> Result<Grid, SimError> {
        let bad = |field, value, reason| {
            Err(SimError::InvalidSetup {
                field,
                value,
                reason,
            })
        };
        if !(self.dt.is_finite() && self.dt > 0.0) {
            return bad("dt", self.dt, "must be finite and > 0");
        }
        if !(self.horizon.is_finite() && self.horizon > 0.0) {
            return bad("horizon", self.horizon, "must be finite and > 0");
        }
        if !(self.speed.is_finite() && self.speed > 0.0) {
            return bad("speed", self.speed, "must be finite and > 0");
        }
        for (field, v) in [
            ("f_cx", self.f_cx),
            ("f_cz", self.f_cz),
            ("pitch_target", self.pitch_target),
        ] {
            if !v.is_finite() {
                return bad(field, v, "must be finite");
            }
        }
        for s in &self.disturbances {
            if !s.magnitude.is_finite() {
                return bad("disturbances.magnitude", s.magnitude, "must be finite");
            }
            if !s.start.is_finite() {
                return bad("disturbances.start", s.start, "must be finite");
            }
        }
        if let Integrator::DormandPrince { rtol, atol } = self.integrator {
            let (lo, hi) = Integrator::RTOL_RANGE;
            if !(rtol >= lo && rtol <= hi) {
                return bad("integrator rtol", rtol, "must be within [1e-13, 1e-2]");
            }
            if !(atol.is_finite() && atol > 0.0) {
                return bad("integrator atol", atol, "must be finite and > 0");
            }
        }
        let Some(steps) = whole_multiple(self.horizon, self.dt) else {
            return bad(
                "horizon",
                self.horizon,
                "must be a whole number of steps dt",
            );
        };
        if steps > crate::model::MAX_STEPS {
            return bad(
                "horizon",
                self.horizon,
                "needs more than MAX_STEPS = 2e8 steps of dt",
            );
        }
        let stride = match self.output_interval {
            None => 1,
            Some(i) => match whole_multiple(i, self.dt) {
                Some(n) if n >= 1 => n,
                _ => {
                    return bad(
                        "output_interval",
                        i,
                        "must be a whole number (>= 1) of steps dt",
                    );
                }
            },
        };
        Ok(Grid {
            steps,
            dt: self.dt,
            stride,
        })
    }
}

/// n if `x` = n·`dt` to 1e-9 relative, else `None`.
fn whole_multiple(x: f64, dt: f64) -> Option<usize> {
    let n = (x / dt).round();
    ((n * dt - x).abs() <= 1e-9 * x.abs().max(dt) && n >= 0.0).then_some(n as usize)
}
