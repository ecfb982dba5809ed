//! The closed loop's switching structure. The right-hand side of MODEL.md section 5 is smooth
//! except where the elevator command crosses ±δ_max (saturation), the lag actuator's rate
//! crosses ±δ̇_max (rate limit), the clamping anti-windup starts or stops integrating, and δ
//! crosses 0 (drag on |δ|, free mode). A [`Regime`] fixes which side of each switch the state is
//! on; inside one regime the right-hand side is smooth, so the adaptive integrator
//! ([`super::adaptive`]) steps with the regime frozen and stops exactly where a switching
//! function crosses zero ([`ClosedLoop::switching`]), then changes the regime
//! ([`ClosedLoop::after_switch`]).
//!
//! The one switch that is not a plain crossing is the clamp: entering saturation with the
//! integrator stopped can leave the command pushed back below δ_max, while integrating pushes
//! it above — the Filippov solution then slides along |δ_cmd| = δ_max with the integrator
//! running just fast enough to hold the command there ([`Integration::Sliding`]).

use super::closed_loop::ClosedLoop;
use super::control::{command_rate_without_integral, pid_command, saturated_on};
use super::state::{StateVector, idx};

/// What the PID integral does (MODEL.md section 5, anti-windup).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Integration {
    /// ė_I = θ_d − θ.
    Running,
    /// ė_I = 0: saturated, and integrating would push the command further out.
    Clamped,
    /// The command held at the limit: ė_I keeps dδ_cmd/dt = 0 (between 0 and θ_d − θ).
    Sliding,
}

/// Which side of every switch the closed loop is on.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Regime {
    /// −1, 0, +1: command below −δ_max, inside, above +δ_max.
    pub saturation: i8,
    /// −1, 0, +1: actuator rate limited downwards, not limited, limited upwards.
    pub rate: i8,
    pub integration: Integration,
    /// ±1: the sign of δ taken for the drag on |δ|.
    pub drag_sign: i8,
}

/// The switching functions of a regime, in this order; each is positive while the regime
/// holds and unused ones are +∞.
pub const SWITCHES: usize = 5;
pub mod switch {
    pub const SATURATION: usize = 0;
    pub const RATE: usize = 1;
    /// Clamp on/off while saturated; while sliding: leave into the saturated side.
    pub const INTEGRATION: usize = 2;
    /// While sliding: leave into the unsaturated side.
    pub const SLIDE_EXIT: usize = 3;
    pub const DRAG: usize = 4;
}

fn sign(x: f64) -> i8 {
    if x < 0.0 { -1 } else { 1 }
}

impl ClosedLoop {
    /// The regime the unfrozen right-hand side ([`ClosedLoop::derivative`]) is in at `x`.
    #[inline(always)]
    pub fn regime_at(&self, x: &StateVector) -> Regime {
        let raw = self.raw_command(x);
        let dm = self.delta_max();
        let saturation = if raw > dm {
            1
        } else if raw < -dm {
            -1
        } else {
            0
        };
        let target = self.target(raw, saturation);
        let rate = match self.actuator.rate_limit() {
            Some(lim) => {
                let r = self.actuator.lag_rate(target, x[idx::DELTA]);
                if r > lim {
                    1
                } else if r < -lim {
                    -1
                } else {
                    0
                }
            }
            None => 0,
        };
        let integration = if self.clamps(saturation, self.theta_d - x[idx::THETA]) {
            Integration::Clamped
        } else {
            Integration::Running
        };
        Regime {
            saturation,
            rate,
            integration,
            drag_sign: sign(self.delta_in(x, target)),
        }
    }

    /// The raw PID command δ_cmd at `x`, rad (Kim et al. 2020, Eq. 11).
    #[inline(always)]
    pub fn raw_command(&self, x: &StateVector) -> f64 {
        pid_command(
            &self.controller,
            self.theta_d,
            x[idx::THETA],
            x[idx::Q],
            x[idx::E_I],
        )
    }

    /// sat(δ_cmd) on the regime's side: δ_cmd inside, ±δ_max outside.
    #[inline(always)]
    pub(crate) fn target(&self, raw: f64, saturation: i8) -> f64 {
        saturated_on(raw, saturation, self.delta_max())
    }

    /// The elevator angle acting: the actuator state with a lag, the target when ideal.
    #[inline(always)]
    pub(crate) fn delta_in(&self, x: &StateVector, target: f64) -> f64 {
        if self.actuator.has_state() {
            x[idx::DELTA]
        } else {
            target
        }
    }

    /// Clamping anti-windup (MODEL.md section 5): the integral stops while the command is
    /// saturated and the error has the command's sign, so that integrating would push the
    /// command further out. Defined by the sign of the error alone, so e_I is frozen the same
    /// way whatever K_i (also K_i = 0, where it does not act on the command).
    #[inline(always)]
    pub(crate) fn clamps(&self, saturation: i8, error: f64) -> bool {
        self.controller.anti_windup && saturation != 0 && f64::from(saturation) * error > 0.0
    }

    /// The switching functions of `regime` at `x` (see [`switch`]); `q_dot` is q̇ there under
    /// the regime.
    #[inline(always)]
    pub fn switching(&self, x: &StateVector, regime: &Regime, q_dot: f64) -> [f64; SWITCHES] {
        let mut g = [f64::INFINITY; SWITCHES];
        let raw = self.raw_command(x);
        let dm = self.delta_max();
        let s = f64::from(regime.saturation);
        let error = self.theta_d - x[idx::THETA];
        if regime.integration == Integration::Sliding {
            let d = command_rate_without_integral(&self.controller, x[idx::Q], q_dot);
            g[switch::INTEGRATION] = -s * d;
            g[switch::SLIDE_EXIT] = s * (d + self.controller.ki * error);
        } else {
            g[switch::SATURATION] = if regime.saturation == 0 {
                dm - raw.abs()
            } else {
                s * raw - dm
            };
            if self.controller.anti_windup && regime.saturation != 0 {
                g[switch::INTEGRATION] = match regime.integration {
                    Integration::Clamped => s * error,
                    _ => -s * error,
                };
            }
        }
        if let Some(lim) = self.actuator.rate_limit() {
            let r = self
                .actuator
                .lag_rate(self.target(raw, regime.saturation), x[idx::DELTA]);
            g[switch::RATE] = if regime.rate == 0 {
                lim - r.abs()
            } else {
                f64::from(regime.rate) * r - lim
            };
        }
        if self.mode.surge_free() {
            let target = self.target(raw, regime.saturation);
            g[switch::DRAG] = f64::from(regime.drag_sign) * self.delta_in(x, target);
        }
        g
    }

    /// The regime after switching function `which` of `regime` reached zero at `x` (under
    /// disturbance `m_d`). Entering or leaving saturation with the clamp about to act may
    /// start a slide ([`Integration::Sliding`]).
    pub fn after_switch(&self, x: &StateVector, m_d: f64, regime: &Regime, which: usize) -> Regime {
        self.after_switch_towed(x, m_d, regime, which, (self.f_cx, self.f_cz))
    }

    /// [`ClosedLoop::after_switch`] under the earth-frame tow force `tow` (forward, up), N,
    /// instead of the setup's constant one: the towfish on a cable.
    pub fn after_switch_towed(
        &self,
        x: &StateVector,
        m_d: f64,
        regime: &Regime,
        which: usize,
        tow: (f64, f64),
    ) -> Regime {
        let mut r = *regime;
        let error = self.theta_d - x[idx::THETA];
        match which {
            switch::SATURATION if regime.saturation == 0 => {
                r.saturation = sign(self.raw_command(x));
                r.integration = if self.clamps(r.saturation, error) {
                    Integration::Clamped
                } else {
                    Integration::Running
                };
                if r.integration == Integration::Clamped && self.pushed_back(x, m_d, &r, tow) {
                    r.integration = Integration::Sliding;
                }
            }
            switch::SATURATION => {
                let was_clamped = regime.integration == Integration::Clamped;
                r.saturation = 0;
                r.integration = Integration::Running;
                let mut sliding = r;
                sliding.saturation = regime.saturation;
                sliding.integration = Integration::Sliding;
                if was_clamped && self.pushed_back(x, m_d, &sliding, tow) {
                    r = sliding;
                }
            }
            switch::INTEGRATION if regime.integration == Integration::Sliding => {
                r.integration = Integration::Clamped;
            }
            switch::INTEGRATION => {
                r.integration = match regime.integration {
                    Integration::Clamped => Integration::Running,
                    _ => Integration::Clamped,
                };
            }
            switch::SLIDE_EXIT => {
                r.saturation = 0;
                r.integration = Integration::Running;
            }
            switch::RATE => {
                r.rate = if regime.rate == 0 {
                    let raw = self.raw_command(x);
                    let rate = self
                        .actuator
                        .lag_rate(self.target(raw, regime.saturation), x[idx::DELTA]);
                    sign(rate)
                } else {
                    0
                };
            }
            _ => r.drag_sign = -regime.drag_sign,
        }
        r
    }

    /// Whether, at the limit (|δ_cmd| = δ_max) in `sliding`'s saturation, the clamped side
    /// pushes the command back inside while the running side pushes it out: the condition for
    /// a slide (needs K_i > 0, else the integral does not move the command).
    fn pushed_back(&self, x: &StateVector, m_d: f64, sliding: &Regime, tow: (f64, f64)) -> bool {
        if self.controller.ki <= 0.0 {
            return false;
        }
        let mut probe = *sliding;
        probe.integration = Integration::Sliding;
        let q_dot = self.derivative_towed(x, m_d, &probe, tow)[idx::Q];
        let g = self.switching(x, &probe, q_dot);
        g[switch::INTEGRATION] > 0.0 && g[switch::SLIDE_EXIT] > 0.0
    }
}
