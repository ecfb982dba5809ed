//! The closed-loop right-hand side: plant (MODEL.md section 5) + PID (Kim et al. 2020, Eq. 11) + actuator.

use super::control::{ActuatorLaw, saturate, sliding_integral_rate};
use super::error::SimError;
use super::mode::TranslationMode;
use super::regime::{Integration, Regime};
use super::setup::SimSetup;
use super::state::{StateVector, idx};
use super::terms::*;
use super::trajectory::Sample;
use crate::foil::{FoilTable, Section, reynolds_number};
use crate::model::{Controller, Design, ElevatorFoil, Elevators, Vehicle, Water};
use nalgebra::{Matrix3, Vector3};

/// Everything the right-hand side needs, resolved once per run.
#[derive(Debug, Clone)]
pub struct ClosedLoop {
    vehicle: Vehicle,
    design: Design,
    elevators: Elevators,
    density: f64,
    /// u₀, m/s.
    pub(crate) speed: f64,
    pub(crate) f_cx: f64,
    pub(crate) f_cz: f64,
    pub(crate) theta_d: f64,
    pub(crate) controller: Controller,
    pub(crate) actuator: ActuatorLaw,
    pub(crate) mode: TranslationMode,
    /// M restricted to the free rows and inverted (zeros elsewhere).
    m_inv: Matrix3<f64>,
    /// The elevators' section data as the right-hand side uses it.
    foil: RunFoil,
}

/// The foil of one run (MODEL.md section 8): the paper's slopes, one section (the speed is
/// held: held and heave modes), or the table looked up at the current speed's Reynolds number
/// (free mode).
#[derive(Debug, Clone)]
pub(crate) enum RunFoil {
    Linear,
    Fixed(std::sync::Arc<Section>),
    Varying {
        table: std::sync::Arc<FoilTable>,
        chord: f64,
        nu: f64,
    },
}

impl RunFoil {
    /// The foil of a run at tow speed `speed`: looked up at the current speed when surge is
    /// free, at `speed`'s section otherwise (MODEL.md section 8).
    pub(crate) fn new(e: &Elevators, water: &Water, speed: f64, surge_free: bool) -> Self {
        match &e.foil {
            ElevatorFoil::Linear => RunFoil::Linear,
            ElevatorFoil::Table { table, chord } if surge_free => RunFoil::Varying {
                table: table.clone(),
                chord: *chord,
                nu: water.kinematic_viscosity,
            },
            ElevatorFoil::Table { table, chord } => RunFoil::Fixed(std::sync::Arc::new(
                table.section(reynolds_number(speed, *chord, water.kinematic_viscosity)),
            )),
        }
    }

    /// (C_L, C_D) of one elevator at angle δ and speed `u` (MODEL.md sections 5 and 8): the
    /// paper's C_L,δ δ and C_D,δ |δ| with |δ| given as `abs_delta` (the adaptive integrator
    /// freezes its sign within a step), or the table's C_L(δ), C_D(δ).
    #[inline(always)]
    pub(crate) fn lift_drag(
        &self,
        e: &Elevators,
        u: f64,
        delta: f64,
        abs_delta: f64,
    ) -> (f64, f64) {
        match self {
            RunFoil::Linear => (e.lift_slope * delta, e.drag_slope * abs_delta),
            // C_D is even, so C_D(|δ|) = C_D(δ): one lookup gives both (`abs_delta` only
            // carries the frozen drag sign the linear foil's C_D,δ·|δ| needs).
            RunFoil::Fixed(s) => s.lift_drag(delta),
            RunFoil::Varying { table, chord, nu } => {
                table.coefficients(delta, reynolds_number(u, *chord, *nu))
            }
        }
    }
}

impl ClosedLoop {
    pub fn new(s: &SimSetup) -> Result<Self, SimError> {
        let m_inv = s
            .mode
            .projected_inverse_mass(&s.vehicle, &s.design)
            .ok_or(SimError::SingularMassMatrix { mode: s.mode })?;
        Ok(Self {
            vehicle: s.vehicle.clone(),
            design: s.design,
            elevators: s.elevators.clone(),
            density: s.water.density,
            speed: s.speed,
            f_cx: s.f_cx,
            f_cz: s.f_cz,
            theta_d: s.pitch_target,
            controller: s.controller.clone(),
            actuator: ActuatorLaw::from_model(&s.actuator)?,
            mode: s.mode,
            m_inv,
            foil: RunFoil::new(&s.elevators, &s.water, s.speed, s.mode.surge_free()),
        })
    }

    /// The same loop with `extra` added to its (free-mode) mass matrix, kg, kg·m, kg·m²: inertia
    /// that moves with the towfish (a condensed cable's, MODEL.md §10.1). `None` if the
    /// sum is singular.
    pub fn with_added_mass(&self, extra: &Matrix3<f64>) -> Option<Self> {
        let m = super::terms::mass_matrix(&self.vehicle, &self.design) + extra;
        let m_inv = match self.mode {
            TranslationMode::Free => m.try_inverse()?,
            _ => return None,
        };
        Some(Self {
            m_inv,
            ..self.clone()
        })
    }

    /// The towing point and CG of the run.
    pub fn design(&self) -> &Design {
        &self.design
    }

    /// δ_max, rad.
    pub fn delta_max(&self) -> f64 {
        self.elevators.delta_max
    }

    /// τ − C_RB(ν)ν − C_A(ν)ν − D(ν)ν at ν, θ, elevator angle δ and disturbance M_d
    /// (MODEL.md section 5). C₀ uses the current u in free mode and u₀ otherwise.
    #[inline(always)]
    pub fn generalized_force(
        &self,
        nu: &Vector3<f64>,
        theta: f64,
        delta: f64,
        m_d: f64,
    ) -> Vector3<f64> {
        self.generalized_force_at(nu, theta, delta, delta.abs(), m_d, (self.f_cx, self.f_cz))
    }

    /// [`ClosedLoop::generalized_force`] with |δ| for the drag given as `abs_delta` (the
    /// integrator freezes the sign of δ within a step) and the earth-frame tow force
    /// (f_cx forward, f_cz up) given.
    #[inline(always)]
    pub(crate) fn generalized_force_at(
        &self,
        nu: &Vector3<f64>,
        theta: f64,
        delta: f64,
        abs_delta: f64,
        m_d: f64,
        (f_cx, f_cz): (f64, f64),
    ) -> Vector3<f64> {
        let (v, d) = (&self.vehicle, &self.design);
        let u_c0 = if self.mode.surge_free() {
            nu.x
        } else {
            self.speed
        };
        let sc = theta.sin_cos();
        let tau = restoring(v, d, sc)
            + tow_wrench(f_cx, f_cz, d, sc)
            + self.elevator_wrench(u_c0, delta, abs_delta)
            + disturbance_wrench(m_d);
        tau - coriolis_rigid(v, d, nu) - coriolis_added(v, nu) - damping(v, nu)
    }

    /// τ_e at speed `u`, elevator angle δ (|δ| for the drag given as `abs_delta`): the paper's
    /// linear foil, or C_L(δ), C_D(|δ|) of the table at u's Reynolds number (MODEL.md
    /// sections 5 and 8).
    #[inline(always)]
    pub fn elevator_wrench(&self, u: f64, delta: f64, abs_delta: f64) -> Vector3<f64> {
        let e = &self.elevators;
        if let RunFoil::Linear = self.foil {
            return elevator_wrench_at(e, self.density, u, delta, abs_delta);
        }
        let (cl, cd) = self.foil.lift_drag(e, u, delta, abs_delta);
        elevator_wrench_coefficients(e, self.density, u, cl, cd)
    }

    /// (actual δ, raw command δ_cmd) at state `x`, rad.
    #[inline(always)]
    pub fn elevator(&self, x: &StateVector) -> (f64, f64) {
        let raw = self.raw_command(x);
        (self.delta_in(x, saturate(raw, self.delta_max())), raw)
    }

    /// ẋ of the closed loop under disturbance moment `m_d`, N·m.
    // Forced inlining lets RK4 fuse its four stages: 0.86 ms → 0.57 ms for the 6000-step bench.
    #[inline(always)]
    pub fn derivative(&self, x: &StateVector, m_d: f64) -> StateVector {
        self.derivative_in(x, m_d, &self.regime_at(x))
    }

    /// ẋ with every switch held on the side `regime` says (smooth in `x`): equal to
    /// [`ClosedLoop::derivative`] wherever `regime` is the state's own regime.
    #[inline(always)]
    pub fn derivative_in(&self, x: &StateVector, m_d: f64, regime: &Regime) -> StateVector {
        self.derivative_towed(x, m_d, regime, (self.f_cx, self.f_cz))
    }

    /// [`ClosedLoop::derivative_in`] under the earth-frame tow force `tow` = (f_cx forward,
    /// f_cz up), N, instead of the setup's constant one: the towfish on a dynamic cable
    /// (MODEL.md section 10).
    #[inline(always)]
    pub fn derivative_towed(
        &self,
        x: &StateVector,
        m_d: f64,
        regime: &Regime,
        tow: (f64, f64),
    ) -> StateVector {
        let target = self.target(self.raw_command(x), regime.saturation);
        let delta = self.delta_in(x, target);
        let nu = Vector3::new(x[idx::U], x[idx::W], x[idx::Q]);
        let abs_delta = f64::from(regime.drag_sign) * delta;
        let nu_dot =
            self.m_inv * self.generalized_force_at(&nu, x[idx::THETA], delta, abs_delta, m_d, tow);
        let error = self.theta_d - x[idx::THETA];
        let e_i_rate = match regime.integration {
            Integration::Running => error,
            Integration::Clamped => 0.0,
            Integration::Sliding => sliding_integral_rate(&self.controller, x[idx::Q], nu_dot.z),
        };
        let delta_rate = match (regime.rate, self.actuator.rate_limit()) {
            (0, _) | (_, None) => self.actuator.lag_rate(target, x[idx::DELTA]),
            (r, Some(lim)) => f64::from(r) * lim,
        };
        StateVector::from([
            nu_dot.x,
            nu_dot.y,
            nu_dot.z,
            x[idx::Q],
            e_i_rate,
            delta_rate,
        ])
    }

    /// The recorded quantities at time `t`.
    pub fn sample(&self, t: f64, x: &StateVector, m_d: f64) -> Sample {
        let (delta, delta_cmd) = self.elevator(x);
        Sample {
            t,
            u: x[idx::U],
            w: x[idx::W],
            q: x[idx::Q],
            theta: x[idx::THETA],
            delta,
            delta_cmd,
            e_i: x[idx::E_I],
            disturbance: m_d,
        }
    }

    /// Indices of the integrated states for this mode and actuator (held components dropped).
    pub fn active_states(&self) -> Vec<usize> {
        let mut v = Vec::with_capacity(6);
        if self.mode.surge_free() {
            v.push(idx::U);
        }
        if self.mode.heave_free() {
            v.push(idx::W);
        }
        v.extend([idx::Q, idx::THETA, idx::E_I]);
        if self.actuator.has_state() {
            v.push(idx::DELTA);
        }
        v
    }
}
