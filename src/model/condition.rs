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
    /// Where the tow cable puts the towfish at this condition (MODEL.md section 9), when the
    /// problem has a `[cable]` and a length or depth for it.
    pub cable: Option<CableAtCondition>,
}

/// What an envelope entry said about its cable, and so what was solved for.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum CableGiven {
    /// `[cable] length_m`: the depth follows.
    DefaultLength,
    /// `cable_length_m`: the depth follows.
    Length,
    /// `depth_m`: the cable length follows.
    Depth,
    /// `cable_length_m` and `depth_m`: the speed follows.
    LengthAndDepth,
}

/// The quasi-static cable at one operating condition (MODEL.md section 9), SI.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CableAtCondition {
    pub given: CableGiven,
    /// Cable out (unstretched), m.
    pub length: f64,
    /// Towfish below the ship's tow point, m.
    pub depth: f64,
    /// Ship's tow point ahead of the towfish, m.
    pub layback: f64,
    /// Tension at the ship, N.
    pub top_tension: f64,
}
