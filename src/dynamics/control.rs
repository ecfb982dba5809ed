//! The pitch PID of Kim et al. 2020, Eq. 11 and the elevator actuator (MODEL.md section 5).

use super::error::SimError;
use crate::model::{Actuator, Controller};

/// Raw PID command δ_cmd = K_p(θ_d − θ) − K_d q + K_i e_I, rad, before saturation (seed
/// Eq. 11; the gains are angle ratios, so the paper's numbers hold in radians).
pub fn pid_command(c: &Controller, theta_d: f64, theta: f64, q: f64, e_i: f64) -> f64 {
    c.kp * (theta_d - theta) - c.kd * q + c.ki * e_i
}

/// dδ_cmd/dt without the integral's part, −K_p q − K_d q̇ (Kim et al. 2020, Eq. 11 differentiated with
/// θ_d constant), rad/s; q in rad/s, q̇ in rad/s².
#[inline(always)]
pub fn command_rate_without_integral(c: &Controller, q: f64, q_dot: f64) -> f64 {
    -c.kp * q - c.kd * q_dot
}

/// ė_I while the command slides on ±δ_max under the clamp (the Filippov solution of MODEL.md
/// section 5's clamping anti-windup): dδ_cmd/dt = −K_p q − K_d q̇ + K_i ė_I = 0, so
/// ė_I = (K_p q + K_d q̇)/K_i, rad (needs K_i > 0).
#[inline(always)]
pub fn sliding_integral_rate(c: &Controller, q: f64, q_dot: f64) -> f64 {
    -command_rate_without_integral(c, q, q_dot) / c.ki
}

/// sat(x) = clamp to ±δ_max (MODEL.md section 5). NaN stays NaN.
pub fn saturate(x: f64, delta_max: f64) -> f64 {
    if x > delta_max {
        delta_max
    } else if x < -delta_max {
        -delta_max
    } else {
        x
    }
}

/// sat(c) on the side `saturation` (−1, 0, +1) a switching regime holds: c inside, ±δ_max
/// outside (MODEL.md section 5; the adaptive integrator freezes the side within a step).
#[inline(always)]
pub fn saturated_on(raw: f64, saturation: i8, delta_max: f64) -> f64 {
    if saturation == 0 {
        raw
    } else {
        f64::from(saturation) * delta_max
    }
}

/// The elevator actuator law (MODEL.md section 5).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum ActuatorLaw {
    /// The paper's: δ = sat(δ_cmd), no state.
    Ideal,
    /// δ̇ = (sat(δ_cmd) − δ)/T_a, then clipped to ±δ̇_max when a rate limit is given.
    Lag {
        /// T_a, s.
        time_constant: f64,
        /// δ̇_max, rad/s.
        rate_limit: Option<f64>,
    },
}

impl ActuatorLaw {
    /// From the model's actuator. A rate limit without a time constant is rejected: a pure
    /// rate limiter has no well-defined ODE right-hand side (give a small T_a instead).
    pub fn from_model(a: &Actuator) -> Result<Self, SimError> {
        match (a.time_constant, a.rate_limit) {
            (None, None) => Ok(ActuatorLaw::Ideal),
            (None, Some(rate_limit)) => Err(SimError::RateLimitWithoutLag { rate_limit }),
            (Some(time_constant), rate_limit) => {
                if !(time_constant.is_finite() && time_constant > 0.0) {
                    return Err(SimError::InvalidSetup {
                        field: "actuator.time_constant",
                        value: time_constant,
                        reason: "must be finite and > 0",
                    });
                }
                if let Some(r) = rate_limit.filter(|r| !(r.is_finite() && *r > 0.0)) {
                    return Err(SimError::InvalidSetup {
                        field: "actuator.rate_limit",
                        value: r,
                        reason: "must be finite and > 0",
                    });
                }
                Ok(ActuatorLaw::Lag {
                    time_constant,
                    rate_limit,
                })
            }
        }
    }

    /// Whether δ is a state of the closed loop.
    pub fn has_state(&self) -> bool {
        matches!(self, ActuatorLaw::Lag { .. })
    }

    /// δ̇_max, rad/s, when the actuator has a rate limit.
    pub fn rate_limit(&self) -> Option<f64> {
        match *self {
            ActuatorLaw::Lag { rate_limit, .. } => rate_limit,
            ActuatorLaw::Ideal => None,
        }
    }

    /// The lag's unlimited rate (target − δ)/T_a, rad/s (MODEL.md section 5); 0 for the ideal
    /// actuator.
    #[inline(always)]
    pub fn lag_rate(&self, target: f64, delta: f64) -> f64 {
        match *self {
            ActuatorLaw::Ideal => 0.0,
            ActuatorLaw::Lag { time_constant, .. } => (target - delta) / time_constant,
        }
    }

    /// δ̇ for the lag actuator at commanded (saturated) angle `target` and actual `delta`:
    /// the lag's rate clipped to ±δ̇_max when a rate limit is given, rad/s (MODEL.md section 5);
    /// 0 for the ideal actuator.
    pub fn rate(&self, target: f64, delta: f64) -> f64 {
        let r = self.lag_rate(target, delta);
        match self.rate_limit() {
            Some(lim) => saturate(r, lim),
            None => r,
        }
    }
}
