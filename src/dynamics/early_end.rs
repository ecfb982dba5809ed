//! Why the adaptive driver ([`super::adaptive`]) ended a run before its horizon without an
//! error: the run left what the model describes, or its switches piled up at one instant.
//! Both are the run's answer (a departure, counted as a failure by every reader of its
//! metrics: [`super::Settling::Departed`], [`super::Settling::SwitchChatter`]), not the
//! tool's error, so a tuner ranks such gains infeasible and goes on.

/// How a run ended before its horizon.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum EarlyEnd {
    /// A six-degree-of-freedom towfish towed forward (f_cx > 0) was moving backwards through
    /// the water, u ≤ 0, at `time` (s): its tow turned it about. The fins' incidence
    /// atan2(v − l_v r, u) of MODEL.md section 11 jumps by 2π across v = l_v r once u < 0,
    /// and the state would slide along that cut with steps of 1e-10 s, so the run ends
    /// there. (The pitch plane is smooth through u = 0 and never departs this way.)
    Departed { time: f64 },
    /// More than [`PILED_SWITCHES`] regime switches fell within [`PILE_SPAN`] of `time` (s):
    /// the state slides along a switching surface (a Filippov motion) that no regime of the
    /// loop holds, and each switch moves time by rounding only. Ended there, not settled.
    SwitchChatter { time: f64, switches: usize },
}

impl EarlyEnd {
    /// When the run ended, s.
    pub fn time(&self) -> f64 {
        match *self {
            EarlyEnd::Departed { time } | EarlyEnd::SwitchChatter { time, .. } => time,
        }
    }
}

/// Switches within [`PILE_SPAN`] of one another that end a run as
/// [`EarlyEnd::SwitchChatter`]. No run of the test models or of the committed results
/// switches more than a few times per instant (the driver's grazing guard allows 8).
pub const PILED_SWITCHES: usize = 1000;

/// The time span, relative to max(1, |t|) s, within which [`PILED_SWITCHES`] switches are a
/// pile-up: a thousand switches within a nanosecond are no oscillation of a towfish.
pub const PILE_SPAN: f64 = 1e-9;
