//! Dormand–Prince 5(4) with error control: the optional adaptive integrator. It lands on every
//! grid time (and every disturbance start) and takes as many error-controlled steps between
//! them as the tolerances need.

use super::closed_loop::ClosedLoop;
use super::error::SimError;
use super::state::{State, StateVector};

/// Smallest step before giving up, relative to the interval, s.
const MIN_STEP: f64 = 1e-12;

/// Butcher tableau of Dormand & Prince (1980), RK5(4)7M; its last row is the 5th-order
/// solution. The nodes c_i are not needed: between disturbance starts the right-hand side is
/// autonomous.
#[rustfmt::skip]
const A: [[f64; 6]; 6] = [
    [1.0 / 5.0, 0.0, 0.0, 0.0, 0.0, 0.0],
    [3.0 / 40.0, 9.0 / 40.0, 0.0, 0.0, 0.0, 0.0],
    [44.0 / 45.0, -56.0 / 15.0, 32.0 / 9.0, 0.0, 0.0, 0.0],
    [19372.0 / 6561.0, -25360.0 / 2187.0, 64448.0 / 6561.0, -212.0 / 729.0, 0.0, 0.0],
    [9017.0 / 3168.0, -355.0 / 33.0, 46732.0 / 5247.0, 49.0 / 176.0, -5103.0 / 18656.0, 0.0],
    [35.0 / 384.0, 0.0, 500.0 / 1113.0, 125.0 / 192.0, -2187.0 / 6784.0, 11.0 / 84.0],
];
/// 5th-order weights minus the embedded 4th-order ones.
const E: [f64; 7] = [
    71.0 / 57600.0,
    0.0,
    -71.0 / 16695.0,
    71.0 / 1920.0,
    -17253.0 / 339200.0,
    22.0 / 525.0,
    -1.0 / 40.0,
];

/// Step-size state carried from one interval to the next.
#[derive(Debug, Clone, Copy)]
pub struct Adaptive {
    pub rtol: f64,
    pub atol: f64,
    /// The next step to try, s.
    pub h: f64,
}

impl Adaptive {
    /// Advances `x` from `t0` to exactly `t1` under the constant disturbance `m_d`.
    pub fn advance(
        &mut self,
        sys: &ClosedLoop,
        mut x: StateVector,
        t0: f64,
        t1: f64,
        m_d: f64,
    ) -> Result<StateVector, SimError> {
        let mut t = t0;
        while t < t1 {
            let last = self.h >= t1 - t;
            let h = if last { t1 - t } else { self.h };
            let (x_new, err) = self.trial(sys, &x, h, m_d);
            if !err.is_finite() || !x_new.iter().all(|v| v.is_finite()) {
                return Err(SimError::NonFinite {
                    time: t + h,
                    state: State::from_vector(&x_new),
                });
            }
            let factor = (0.9 * err.powf(-0.2)).clamp(0.2, 5.0);
            if err <= 1.0 {
                x = x_new;
                t = if last { t1 } else { t + h };
                // A step shortened to land does not shrink the next proposal.
                self.h = if last {
                    self.h.max(h * factor)
                } else {
                    h * factor
                };
            } else {
                self.h = h * factor;
                if self.h < MIN_STEP * t1.abs().max(1.0) {
                    return Err(SimError::StepSizeTooSmall {
                        time: t,
                        step: self.h,
                    });
                }
            }
        }
        Ok(x)
    }

    /// One Dormand–Prince step of size `h`: the 5th-order state and the scaled RMS error.
    fn trial(&self, sys: &ClosedLoop, x: &StateVector, h: f64, m_d: f64) -> (StateVector, f64) {
        let mut k = [StateVector::zeros(); 7];
        k[0] = sys.derivative(x, m_d);
        let mut xs = *x;
        for (s, row) in A.iter().enumerate() {
            xs = *x;
            for (kj, aj) in k.iter().zip(row).take(s + 1) {
                xs += kj * (h * aj);
            }
            k[s + 1] = sys.derivative(&xs, m_d);
        }
        let mut e = StateVector::zeros();
        for (kj, ej) in k.iter().zip(E) {
            e += kj * (h * ej);
        }
        let sum: f64 = (0..6)
            .map(|i| (e[i] / (self.atol + self.rtol * x[i].abs().max(xs[i].abs()))).powi(2))
            .sum();
        (xs, (sum / 6.0).sqrt())
    }
}
