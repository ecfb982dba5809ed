//! The six-degree-of-freedom loop's switching structure (MODEL.md section 11), the pitch
//! plane's ([`crate::dynamics::Regime`]) per elevator: each elevator's command crosses ±δ_max,
//! its lag's rate ±δ̇_max and its angle 0 (drag on |δ_i|); the pitch integral clamps while both
//! elevators are saturated on one side and the pitch error would push them further, and slides
//! as in the pitch plane when the elevators move as one; the roll integral clamps while an
//! elevator its error pushes outward is saturated.
//!
//! When the roll PID is off the elevators move as one: the right elevator's regime mirrors
//! the left's, its switching functions are unused, and the first five switching functions are
//! the pitch plane's in its order, so that a symmetric run switches exactly as §5's.

use super::closed_loop::ClosedLoop6;
use super::state::{StateVector6, idx};
use super::terms::Wrench;
use crate::dynamics::{Integration, command_rate_without_integral};

/// One elevator's side of its switches.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct ElevatorRegime {
    /// −1, 0, +1: command below −δ_max, inside, above +δ_max.
    pub saturation: i8,
    /// −1, 0, +1: actuator rate limited downwards, not limited, limited upwards.
    pub rate: i8,
    /// ±1: the sign of δ taken for the drag on |δ|.
    pub drag_sign: i8,
}

/// Which side of every switch the loop is on.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Regime6 {
    /// Left, right.
    pub elevator: [ElevatorRegime; 2],
    /// The pitch integral e_θ.
    pub pitch: Integration,
    /// The roll integral e_φ (running or clamped).
    pub roll: Integration,
}

/// Switching functions, in this order (positive while the regime holds, +∞ when unused).
pub const SWITCHES: usize = 9;
pub mod switch {
    pub const SATURATION_L: usize = 0;
    pub const RATE_L: usize = 1;
    pub const PITCH_INTEGRATION: usize = 2;
    pub const SLIDE_EXIT: usize = 3;
    pub const DRAG_L: usize = 4;
    pub const SATURATION_R: usize = 5;
    pub const RATE_R: usize = 6;
    pub const DRAG_R: usize = 7;
    pub const ROLL_INTEGRATION: usize = 8;
    /// (saturation, rate, drag) of elevator i.
    pub const ELEVATOR: [[usize; 3]; 2] = [
        [SATURATION_L, RATE_L, DRAG_L],
        [SATURATION_R, RATE_R, DRAG_R],
    ];
}

fn sign(x: f64) -> i8 {
    if x < 0.0 { -1 } else { 1 }
}

fn side(raw: f64, limit: f64) -> i8 {
    if raw > limit {
        1
    } else if raw < -limit {
        -1
    } else {
        0
    }
}

impl ClosedLoop6 {
    /// The regime the unfrozen right-hand side is in at `x`.
    pub fn regime_at(&self, x: &StateVector6) -> Regime6 {
        let c = self.elevator_commands(x);
        let dm = self.delta_max();
        let elevator: [ElevatorRegime; 2] = std::array::from_fn(|i| {
            let saturation = side(c[i], dm);
            let target = self.target(c[i], saturation);
            let rate = match self.actuator.rate_limit() {
                Some(lim) => side(self.actuator.lag_rate(target, x[idx::DELTA_L + i]), lim),
                None => 0,
            };
            ElevatorRegime {
                saturation,
                rate,
                drag_sign: sign(self.delta_in(x, i, target)),
            }
        });
        let mut r = Regime6 {
            elevator,
            pitch: Integration::Running,
            roll: Integration::Running,
        };
        r.pitch = self.pitch_integration(x, &r);
        r.roll = self.roll_integration(x, &r);
        r
    }

    /// The side both elevators are saturated on (0 if they are not both saturated on one).
    fn pitch_saturation(&self, r: &Regime6) -> i8 {
        let [l, rt] = r.elevator;
        if l.saturation == rt.saturation {
            l.saturation
        } else {
            0
        }
    }

    /// Clamping anti-windup of the pitch integral (MODEL.md section 5 per elevator): stopped
    /// while both elevators are saturated on side s and s·(θ_d − θ) > 0.
    fn pitch_integration(&self, x: &StateVector6, r: &Regime6) -> Integration {
        let s = self.pitch_saturation(r);
        let error = self.theta_d - x[idx::THETA];
        if self.controller.anti_windup && s != 0 && f64::from(s) * error > 0.0 {
            Integration::Clamped
        } else {
            Integration::Running
        }
    }

    /// Whether the roll integral clamps for an error of sign `e_sign` under `r`: integrating
    /// e > 0 raises δ_a, so the right elevator's command and lowers the left's.
    fn roll_clamps(&self, r: &Regime6, e_sign: i8) -> bool {
        let [l, rt] = r.elevator;
        self.controller.anti_windup
            && !self.coupled
            && (rt.saturation == e_sign || l.saturation == -e_sign)
    }

    /// The roll integral's side under `r`: clamped when integrating the error pushes an elevator
    /// further out — whatever the error's sign when both are saturated on one side (then no
    /// switching function is needed until a saturation switch), else by the error's sign.
    fn roll_integration(&self, x: &StateVector6, r: &Regime6) -> Integration {
        let e = self.phi_d - x[idx::PHI];
        let either = self.roll_clamps(r, 1) && self.roll_clamps(r, -1);
        if either || (e != 0.0 && self.roll_clamps(r, sign(e))) {
            Integration::Clamped
        } else {
            Integration::Running
        }
    }

    /// The switching functions of `regime` at `x`, where ẋ = `f` under it (see [`switch`]).
    pub fn switching(
        &self,
        x: &StateVector6,
        regime: &Regime6,
        f: &StateVector6,
    ) -> [f64; SWITCHES] {
        let mut g = [f64::INFINITY; SWITCHES];
        let c = self.elevator_commands(x);
        let dm = self.delta_max();
        let s = f64::from(self.pitch_saturation(regime));
        let error = self.theta_d - x[idx::THETA];
        let sides = if self.coupled { 1 } else { 2 };
        if regime.pitch == Integration::Sliding {
            let d = command_rate_without_integral(&self.controller, f[idx::THETA], f[idx::Q]);
            g[switch::PITCH_INTEGRATION] = -s * d;
            g[switch::SLIDE_EXIT] = s * (d + self.controller.ki * error);
        } else {
            for (i, ci) in c.iter().enumerate().take(sides) {
                let sat = regime.elevator[i].saturation;
                g[switch::ELEVATOR[i][0]] = if sat == 0 {
                    dm - ci.abs()
                } else {
                    f64::from(sat) * ci - dm
                };
            }
            if self.controller.anti_windup && s != 0.0 {
                g[switch::PITCH_INTEGRATION] = match regime.pitch {
                    Integration::Clamped => s * error,
                    _ => -s * error,
                };
            }
        }
        for i in 0..sides {
            let e = &regime.elevator[i];
            let target = self.target(c[i], e.saturation);
            if let Some(lim) = self.actuator.rate_limit() {
                let r = self.actuator.lag_rate(target, x[idx::DELTA_L + i]);
                g[switch::ELEVATOR[i][1]] = if e.rate == 0 {
                    lim - r.abs()
                } else {
                    f64::from(e.rate) * r - lim
                };
            }
            g[switch::ELEVATOR[i][2]] = f64::from(e.drag_sign) * self.delta_in(x, i, target);
        }
        let (up, down) = (self.roll_clamps(regime, 1), self.roll_clamps(regime, -1));
        if up != down {
            let e = self.phi_d - x[idx::PHI];
            let clamped_side = if up { 1.0 } else { -1.0 };
            g[switch::ROLL_INTEGRATION] = match regime.roll {
                Integration::Clamped => clamped_side * e,
                _ => -clamped_side * e,
            };
        }
        g
    }

    /// The regime after switching function `which` of `regime` reached zero at `x` under load
    /// `load`.
    pub fn after_switch(
        &self,
        x: &StateVector6,
        load: &Wrench,
        regime: &Regime6,
        which: usize,
    ) -> Regime6 {
        let mut r = *regime;
        let c = self.elevator_commands(x);
        // Elevator i's switch `which` = (saturation, rate, drag)[kind].
        let elevator = (0..2).find_map(|i| {
            switch::ELEVATOR[i]
                .iter()
                .position(|&j| j == which)
                .map(|kind| (i, kind))
        });
        match (which, elevator) {
            (_, Some((i, 0))) if regime.elevator[i].saturation == 0 => {
                r.elevator[i].saturation = sign(c[i]);
                self.mirror(&mut r, i);
                r.pitch = self.pitch_integration(x, &r);
                if r.pitch == Integration::Clamped && self.pushed_back(x, load, &r) {
                    r.pitch = Integration::Sliding;
                }
                r.roll = self.roll_integration(x, &r);
            }
            (_, Some((i, 0))) => {
                let was_clamped = regime.pitch == Integration::Clamped;
                r.elevator[i].saturation = 0;
                self.mirror(&mut r, i);
                r.pitch = Integration::Running;
                let mut sliding = *regime;
                sliding.pitch = Integration::Sliding;
                if was_clamped && self.pushed_back(x, load, &sliding) {
                    r = sliding;
                }
                r.roll = self.roll_integration(x, &r);
            }
            (_, Some((i, 1))) => {
                let e = &regime.elevator[i];
                r.elevator[i].rate = if e.rate == 0 {
                    let target = self.target(c[i], e.saturation);
                    sign(self.actuator.lag_rate(target, x[idx::DELTA_L + i]))
                } else {
                    0
                };
                self.mirror(&mut r, i);
            }
            (_, Some((i, _))) => {
                r.elevator[i].drag_sign = -regime.elevator[i].drag_sign;
                self.mirror(&mut r, i);
            }
            (switch::PITCH_INTEGRATION, None) if regime.pitch == Integration::Sliding => {
                r.pitch = Integration::Clamped;
            }
            (switch::PITCH_INTEGRATION, None) => {
                r.pitch = match regime.pitch {
                    Integration::Clamped => Integration::Running,
                    _ => Integration::Clamped,
                };
            }
            (switch::SLIDE_EXIT, None) => {
                for e in &mut r.elevator {
                    e.saturation = 0;
                }
                r.pitch = Integration::Running;
                r.roll = self.roll_integration(x, &r);
            }
            _ => {
                r.roll = match regime.roll {
                    Integration::Clamped => Integration::Running,
                    _ => Integration::Clamped,
                };
            }
        }
        r
    }

    /// With the elevators moving as one, the right elevator's regime is the left's.
    fn mirror(&self, r: &mut Regime6, i: usize) {
        if self.coupled && i == 0 {
            r.elevator[1] = r.elevator[0];
        }
    }

    /// Whether, at the limit in `sliding`'s saturation, the clamped side pushes the pitch
    /// command back inside while the running side pushes it out: the condition for a slide
    /// (the elevators moving as one, K_i > 0; MODEL.md section 5).
    fn pushed_back(&self, x: &StateVector6, load: &Wrench, sliding: &Regime6) -> bool {
        if !self.coupled || self.controller.ki <= 0.0 {
            return false;
        }
        let mut probe = *sliding;
        probe.pitch = Integration::Sliding;
        let f = self.derivative_in(x, load, &probe);
        let g = self.switching(x, &probe, &f);
        g[switch::PITCH_INTEGRATION] > 0.0 && g[switch::SLIDE_EXIT] > 0.0
    }
}
