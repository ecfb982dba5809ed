/// How an operating condition's forward tow force follows its speed when not given.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ForwardForceRule {
    /// f_cx = f_cx,0 · (u/u₀)²: the cable carries the hull drag.
    SpeedSquared,
    /// f_cx = f_cx,0.
    Constant,
}

/// One operating condition of the envelope, resolved to SI.
#[derive(Debug, Clone, PartialEq)]
pub struct OperatingCondition {
    pub name: String,
    /// u, m/s.
    pub speed: f64,
    /// f_cx, forward tow force, N.
    pub f_cx: f64,
    /// f_cz, upward tow force, N.
    pub f_cz: f64,
    /// θ_d, pitch target, rad.
    pub pitch_target: f64,
    /// M_d, constant disturbance moment (nose-up positive), N·m.
    pub disturbance: f64,
}
