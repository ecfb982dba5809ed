//! The six-degree-of-freedom closed-loop right-hand side (MODEL.md section 11): the plant of
//! [`super::terms`], the pitch PID (seed Eq. 11) and the roll PID on differential elevators,
//! each elevator with its own saturation and actuator.

use super::regime::Regime6;
use super::setup::SixDofSetup;
use super::state::{Sample6, StateVector6, idx};
use super::terms::*;
use crate::dynamics::{
    ActuatorLaw, Integration, RunFoil, SimError, pid_command, saturate, saturated_on,
};
use crate::model::{Controller, Design, Elevators, Lateral, RollController, Vehicle};
use nalgebra::{Matrix6, Vector3, Vector6};

/// The sines and cosines (s, c) of φ and θ, computed once per evaluation.
#[derive(Debug, Clone, Copy)]
pub struct Trig {
    pub phi: (f64, f64),
    pub theta: (f64, f64),
}

/// Everything the right-hand side needs, resolved once per run.
#[derive(Debug, Clone)]
pub struct ClosedLoop6 {
    pub(crate) vehicle: Vehicle,
    pub(crate) design: Design,
    pub(crate) lateral: Lateral,
    pub(crate) elevators: Elevators,
    pub(crate) density: f64,
    /// r_g, m.
    r_g: Vector3<f64>,
    /// (f_cx, f_cy, f_cz), earth frame, N.
    pub(crate) tow: (f64, f64, f64),
    pub(crate) theta_d: f64,
    pub(crate) phi_d: f64,
    pub(crate) controller: Controller,
    pub(crate) roll: RollController,
    pub(crate) actuator: ActuatorLaw,
    /// M = M_RB + M_A and its inverse.
    pub(crate) mass: Matrix6<f64>,
    m_inv: Matrix6<f64>,
    foil: RunFoil,
    /// C_Lα of the fins (the elevator foil's slope at 0 at u₀), per rad.
    fin_slope: f64,
    /// n/2: elevators on each side.
    per_side: f64,
    /// The roll PID is off (δ_a ≡ 0): both elevators get the pitch command and, from the same
    /// angle with the same actuator, move as one (the paper's case, and §5's elevator).
    pub(crate) coupled: bool,
}

impl ClosedLoop6 {
    pub fn new(s: &SixDofSetup) -> Result<Self, SimError> {
        s.check()?;
        let b = &s.base;
        let mass = mass_matrix(&b.vehicle, &b.design, &s.lateral);
        let m_inv = mass
            .cholesky()
            .map(|c| c.inverse())
            .ok_or_else(|| SimError::InvalidSetup {
                field: "6-DOF mass matrix M_RB + M_A (smallest eigenvalue)",
                value: mass.symmetric_eigenvalues().min(),
                reason: "must be positive definite: check the added masses, \
                         inertia_roll_kgm2 / inertia_yaw_kgm2 and the CG offsets",
            })?;
        Ok(Self {
            vehicle: b.vehicle.clone(),
            design: b.design,
            lateral: s.lateral.clone(),
            elevators: b.elevators.clone(),
            density: b.water.density,
            r_g: cg(&b.design, &s.lateral),
            tow: (b.f_cx, s.side_force, b.f_cz),
            theta_d: b.pitch_target,
            phi_d: s.roll_target,
            controller: b.controller.clone(),
            roll: s.lateral.roll,
            actuator: ActuatorLaw::from_model(&b.actuator)?,
            mass,
            m_inv,
            foil: RunFoil::new(&b.elevators, &b.water, b.speed, true),
            fin_slope: b
                .elevators
                .lift_slope_at_zero(b.speed, b.water.kinematic_viscosity),
            per_side: f64::from(b.elevators.count) / 2.0,
            coupled: s.lateral.roll.is_off(),
        })
    }

    /// δ_max, rad.
    pub fn delta_max(&self) -> f64 {
        self.elevators.delta_max
    }

    /// The raw pitch and roll commands (δ_s, δ_a) at `x`, rad (MODEL.md section 11).
    #[inline(always)]
    pub fn commands(&self, x: &StateVector6) -> (f64, f64) {
        let ds = pid_command(
            &self.controller,
            self.theta_d,
            x[idx::THETA],
            x[idx::Q],
            x[idx::E_THETA],
        );
        let da = if self.coupled {
            0.0
        } else {
            roll_command(
                &self.roll,
                self.phi_d,
                x[idx::PHI],
                x[idx::P],
                x[idx::E_PHI],
            )
        };
        (ds, da)
    }

    /// The commands of the left and right elevators before saturation, δ_s − δ_a and
    /// δ_s + δ_a, rad.
    #[inline(always)]
    pub fn elevator_commands(&self, x: &StateVector6) -> [f64; 2] {
        let (ds, da) = self.commands(x);
        if self.coupled {
            [ds, ds]
        } else {
            [ds - da, ds + da]
        }
    }

    /// sat(c) on the regime's side: c inside, ±δ_max outside.
    #[inline(always)]
    pub(crate) fn target(&self, raw: f64, saturation: i8) -> f64 {
        saturated_on(raw, saturation, self.delta_max())
    }

    /// The saturated targets of both elevators under `regime`.
    #[inline(always)]
    pub(crate) fn targets(&self, x: &StateVector6, regime: &Regime6) -> [f64; 2] {
        let c = self.elevator_commands(x);
        [
            self.target(c[0], regime.elevator[0].saturation),
            self.target(c[1], regime.elevator[1].saturation),
        ]
    }

    /// The angle acting on elevator `i` (0 left, 1 right): its actuator state with a lag, its
    /// target when ideal.
    #[inline(always)]
    pub(crate) fn delta_in(&self, x: &StateVector6, i: usize, target: f64) -> f64 {
        if self.actuator.has_state() {
            x[idx::DELTA_L + i]
        } else {
            target
        }
    }

    /// τ − C(ν)ν − D(ν)ν at state `x` with elevator angles `delta` (|δ| for the drag taken
    /// with the signs `drag_sign`) and load `load` (MODEL.md section 11), N / N·m. `trig`: the
    /// sines and cosines of φ and θ at `x`.
    #[inline(always)]
    pub fn generalized_force(
        &self,
        x: &StateVector6,
        delta: [f64; 2],
        drag_sign: [i8; 2],
        load: &Wrench,
        trig: Trig,
    ) -> Wrench {
        let (v, lat) = (&self.vehicle, &self.lateral);
        let nu = Vector6::from_fn(|i, _| x[i]);
        let rot = body_to_earth(x[idx::PHI], x[idx::THETA], x[idx::PSI]);
        let u = nu[0];
        let c0 = self.per_side * self.elevators.dynamic_force(self.density, u);
        let mut tau = restoring(v, &self.r_g, trig.phi, trig.theta)
            + tow_wrench(self.tow, &self.design, &rot);
        for (i, y_i) in [-lat.elevator_offset, lat.elevator_offset]
            .into_iter()
            .enumerate()
        {
            let abs = f64::from(drag_sign[i]) * delta[i];
            let (cl, cd) = self.foil.lift_drag(&self.elevators, u, delta[i], abs);
            tau += elevator_wrench(self.elevators.lever_arm, y_i, c0, cl, cd);
        }
        tau += fin_wrench(lat, self.density, self.fin_slope, &nu) + load;
        tau - coriolis(&self.mass, &nu) - damping(v, lat, &nu)
    }

    /// ẋ with every switch held on the side `regime` says, under load `load`.
    #[inline(always)]
    pub fn derivative_in(&self, x: &StateVector6, load: &Wrench, regime: &Regime6) -> StateVector6 {
        let t = self.targets(x, regime);
        let delta = [self.delta_in(x, 0, t[0]), self.delta_in(x, 1, t[1])];
        let drag = [regime.elevator[0].drag_sign, regime.elevator[1].drag_sign];
        let (phi, theta) = (x[idx::PHI], x[idx::THETA]);
        let trig = Trig {
            phi: phi.sin_cos(),
            theta: theta.sin_cos(),
        };
        let nu_dot = self.m_inv * self.generalized_force(x, delta, drag, load, trig);
        let rates = euler_rates(trig.phi, trig.theta, x[idx::P], x[idx::Q], x[idx::R]);
        let e_theta = match regime.pitch {
            Integration::Running => self.theta_d - theta,
            Integration::Clamped => 0.0,
            Integration::Sliding => {
                crate::dynamics::sliding_integral_rate(&self.controller, rates.y, nu_dot[4])
            }
        };
        let e_phi = match regime.roll {
            Integration::Running => self.phi_d - phi,
            _ => 0.0,
        };
        let mut out = StateVector6::zeros();
        out.fixed_rows_mut::<6>(0).copy_from(&nu_dot);
        out[idx::PHI] = rates.x;
        out[idx::THETA] = rates.y;
        out[idx::PSI] = rates.z;
        out[idx::E_THETA] = e_theta;
        out[idx::E_PHI] = e_phi;
        for i in 0..2 {
            let e = &regime.elevator[i];
            let d = x[idx::DELTA_L + i];
            out[idx::DELTA_L + i] = match (e.rate, self.actuator.rate_limit()) {
                (0, _) | (_, None) => self.actuator.lag_rate(t[i], d),
                (r, Some(lim)) => f64::from(r) * lim,
            };
        }
        out
    }

    /// The recorded quantities at time `t` under load `load` (the regime taken from `x`).
    pub fn sample(&self, t: f64, x: &StateVector6, load: &Wrench) -> Sample6 {
        let targets = self
            .elevator_commands(x)
            .map(|c| saturate(c, self.delta_max()));
        let (ds, da) = self.commands(x);
        Sample6 {
            t,
            nu: std::array::from_fn(|i| x[i]),
            angles: [x[idx::PHI], x[idx::THETA], x[idx::PSI]],
            delta: [
                self.delta_in(x, 0, targets[0]),
                self.delta_in(x, 1, targets[1]),
            ],
            command: [ds, da],
            integrals: [x[idx::E_THETA], x[idx::E_PHI]],
            load: std::array::from_fn(|i| load[i]),
        }
    }

    /// The kinetic energy ½ νᵀ M ν, J (MODEL.md section 11's conservation check).
    pub fn kinetic_energy(&self, x: &StateVector6) -> f64 {
        let nu = Vector6::from_fn(|i, _| x[i]);
        0.5 * nu.dot(&(self.mass * nu))
    }

    /// Indices of the integrated states: ν, the angles, e_θ, e_φ when the roll PID is on, and
    /// δ_l, δ_r when the actuator has a lag.
    pub fn active_states(&self) -> Vec<usize> {
        let mut v: Vec<usize> = (0..=idx::E_THETA).collect();
        if !self.coupled {
            v.push(idx::E_PHI);
        }
        if self.actuator.has_state() {
            v.extend([idx::DELTA_L, idx::DELTA_R]);
        }
        v
    }
}

/// The roll PID's raw command δ_a = K_pφ(φ_d − φ) − K_dφ p + K_iφ e_φ, rad (MODEL.md
/// section 11; the gains are angle ratios).
#[inline(always)]
pub fn roll_command(c: &RollController, phi_d: f64, phi: f64, p: f64, e_phi: f64) -> f64 {
    c.kp * (phi_d - phi) - c.kd * p + c.ki * e_phi
}
