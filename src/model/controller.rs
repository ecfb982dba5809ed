/// The paper's PID on pitch (Kim et al. 2020, Eq. 11). The gains are ratios of angles (deg/deg,
/// deg/(deg/s), deg/(deg·s)), so they are the same numbers in radians.
#[derive(Debug, Clone, PartialEq)]
pub struct Controller {
    /// K_p, dimensionless.
    pub kp: f64,
    /// K_d, s.
    pub kd: f64,
    /// K_i, 1/s.
    pub ki: f64,
    /// Clamp the integrator while the command is saturated.
    pub anti_windup: bool,
}

/// Elevator actuator. `None` fields mean the ideal actuator of the paper.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Actuator {
    /// T_a, first-order lag time constant, s.
    pub time_constant: Option<f64>,
    /// δ̇_max, rate limit, rad/s.
    pub rate_limit: Option<f64>,
}
