//! Closed-loop performance metrics (MODEL.md section 6), computed online from the samples, on
//! one angle channel: θ about θ_d driven by the elevator (the pitch plane), or φ about φ_d
//! driven by the elevators' differential deflection (the 6-DOF roll, section 11). Both use the
//! same settling, peak, IAE, saturation and RMS code ([`ChannelAccumulator`]).

use super::disturbance::last_start;
use super::early_end::EarlyEnd;
use super::setup::SimSetup;
use super::state::State;
use super::trajectory::{Observer, Sample, Trajectory};

/// What to measure.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MetricsSpec {
    /// Settling band on the angle's deviation |θ − θ_d| (|φ − φ_d|), rad (default 0.1°).
    pub band: f64,
    /// Settling is measured from this time, s; `None`: the start of the last disturbance step
    /// (0 when there is none).
    pub from: Option<f64>,
    /// Length of the final window for [`Metrics::tail_max_deviation`], s (default 10 s).
    pub tail: f64,
}

impl Default for MetricsSpec {
    fn default() -> Self {
        Self {
            band: 0.1f64.to_radians(),
            from: None,
            tail: 10.0,
        }
    }
}

/// Whether the angle (θ, or φ) settled into the band (MODEL.md section 6).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Settling {
    /// Earliest sample time t_s ≥ t_from after which |θ − θ_d| ≤ band to the horizon, s.
    Settled { time: f64 },
    /// Not settled within the horizon. `last_outside`: the last sample time outside the band, s;
    /// `tail_max_deviation`: max |θ − θ_d| over the final window, rad.
    NotSettled {
        last_outside: f64,
        tail_max_deviation: f64,
    },
    /// θ stays in the band from `since` on, but the elevator does not settle: it slams
    /// between +δ_max and −δ_max (`reversals` times after `since`), a bang-bang limit cycle
    /// (a fixed step too coarse for the gains, or a real one). Not settled.
    Chattering { since: f64, reversals: usize },
    /// The run ended at `time` with the towfish moving backwards through the water, u ≤ 0
    /// ([`EarlyEnd::Departed`]): a departure. Not settled, and no feasible answer.
    Departed { time: f64 },
    /// The run ended at `time` on piled-up regime switches ([`EarlyEnd::SwitchChatter`]): a
    /// departure. Not settled, and no feasible answer.
    SwitchChatter { time: f64, switches: usize },
}

impl Settling {
    /// Which of the three it is, without its numbers.
    pub fn status(&self) -> SettlingStatus {
        match self {
            Settling::Settled { .. } => SettlingStatus::Settled,
            Settling::NotSettled { .. } => SettlingStatus::NotSettled,
            Settling::Chattering { .. } => SettlingStatus::Chattering,
            Settling::Departed { .. } => SettlingStatus::Departed,
            Settling::SwitchChatter { .. } => SettlingStatus::SwitchChatter,
        }
    }

    /// The run ended before its horizon ([`EarlyEnd`]), and when, s: a departure, which a
    /// tuner ranks infeasible.
    pub fn ended_early(&self) -> Option<f64> {
        match *self {
            Settling::Departed { time } | Settling::SwitchChatter { time, .. } => Some(time),
            _ => None,
        }
    }
}

impl From<EarlyEnd> for Settling {
    fn from(end: EarlyEnd) -> Self {
        match end {
            EarlyEnd::Departed { time } => Settling::Departed { time },
            EarlyEnd::SwitchChatter { time, switches } => {
                Settling::SwitchChatter { time, switches }
            }
        }
    }
}

/// [`Settling`] without its numbers, as the run records write it (`"settled"`, `"not_settled"`,
/// `"chattering"`, `"departed"`, `"switch_chatter"`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum SettlingStatus {
    Settled,
    NotSettled,
    Chattering,
    /// Ended early, the towfish moving backwards through the water (u ≤ 0).
    Departed,
    /// Ended early on regime switches piled up at one instant.
    SwitchChatter,
}

impl SettlingStatus {
    /// The JSON name (`"settled"`, `"not_settled"`, `"chattering"`, `"departed"`,
    /// `"switch_chatter"`).
    pub fn as_str(self) -> &'static str {
        match self {
            SettlingStatus::Settled => "settled",
            SettlingStatus::NotSettled => "not_settled",
            SettlingStatus::Chattering => "chattering",
            SettlingStatus::Departed => "departed",
            SettlingStatus::SwitchChatter => "switch_chatter",
        }
    }

    /// A departure: the run ended before its horizon (u ≤ 0, or piled-up switches).
    pub fn is_departure(self) -> bool {
        matches!(
            self,
            SettlingStatus::Departed | SettlingStatus::SwitchChatter
        )
    }
}

/// Limit-to-limit elevator reversals inside the band that make a run [`Settling::Chattering`].
pub const CHATTER_REVERSALS: usize = 3;

/// −1, 0 or +1: whether angle `v` is at (or beyond) −δ_max or +δ_max, to 1e-9 relative (a
/// command sliding on the limit sits there up to rounding).
fn at_limit(v: f64, delta_max: f64) -> i8 {
    let edge = delta_max * (1.0 - 1e-9);
    if v >= edge {
        1
    } else if v <= -edge {
        -1
    } else {
        0
    }
}

/// The angle a [`ChannelAccumulator`] measures and the deflection that drives it: θ about θ_d
/// and the elevator δ of the pitch plane ([`AngleChannel::pitch`]), or φ about φ_d and the
/// elevators' differential deflection (the 6-DOF roll, `crate::six_dof`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AngleChannel {
    /// The target angle (θ_d, φ_d), rad.
    pub target: f64,
    /// The deflection's limit ±δ_max, rad.
    pub delta_max: f64,
    /// α_s of the elevators' foil table at the run's speed, rad (`None`: the linear foil).
    pub stall_angle: Option<f64>,
    /// The start of the last step that disturbs the angle (the default t_from), s.
    pub last_step: f64,
    /// The run's horizon, s.
    pub horizon: f64,
}

impl AngleChannel {
    /// θ about θ_d, the elevator δ and its command δ_cmd of the pitch-plane run `setup`.
    pub fn pitch(setup: &SimSetup) -> Self {
        Self {
            target: setup.pitch_target,
            delta_max: setup.elevators.delta_max,
            stall_angle: setup
                .elevators
                .usable(setup.speed, setup.water.kinematic_viscosity)
                .ok()
                .and_then(|u| u.stall),
            last_step: last_start(&setup.disturbances),
            horizon: setup.horizon,
        }
    }
}

/// One instant of an angle channel. SI, radians.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct ChannelSample {
    /// t, s.
    pub t: f64,
    /// The angle (θ, φ), rad.
    pub angle: f64,
    /// The actual deflection driving it (δ, (δ_r − δ_l)/2), rad.
    pub deflection: f64,
    /// The raw command before saturation (δ_cmd, δ_a), rad.
    pub command: f64,
}

impl From<&Sample> for ChannelSample {
    /// The pitch channel of a pitch-plane sample: θ, δ, δ_cmd.
    fn from(s: &Sample) -> Self {
        Self {
            t: s.t,
            angle: s.theta,
            deflection: s.delta,
            command: s.delta_cmd,
        }
    }
}

/// The metrics of one angle channel of one run (θ about θ_d, or φ about φ_d; "deviation" is
/// the angle minus its target, "deflection" the elevator angle driving it). Angles in rad,
/// times in s.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Metrics {
    pub settling: Settling,
    /// t_from of the settling measure, s.
    pub from: f64,
    /// Last sample time, s.
    pub horizon: f64,
    /// Settling band, rad.
    pub band: f64,
    /// max |deviation| for t ≥ t_from, rad.
    pub peak_deviation: f64,
    /// max |deviation| over the final `tail` seconds, rad.
    pub tail_max_deviation: f64,
    /// ∫|deviation| dt over the whole run (trapezoidal on the steps), rad·s.
    pub iae: f64,
    /// √(mean deviation²) over the grid samples from t_from on, rad.
    pub rms_deviation: f64,
    /// Time during which the raw command is beyond ±δ_max, s.
    pub saturated_time: f64,
    /// α_s of the elevators' foil table at the run's speed, rad (`None`: the linear foil).
    pub stall_angle: Option<f64>,
    /// Time with the deflection past its stall, |δ| > α_s, s (0 for the linear foil).
    pub stalled_time: f64,
    /// The angle at the horizon (θ, φ), rad.
    pub final_angle: f64,
    /// The actual deflection at the horizon, rad.
    pub final_deflection: f64,
    /// Limit-to-limit deflection reversals since the angle last entered the band (0 when it
    /// is outside at the end).
    pub elevator_reversals: usize,
    /// Time with the command beyond ±δ_max since the angle last entered the band, s (0 when
    /// it is outside at the end): a settled run that is still saturated is suspect.
    pub saturated_since_settled: f64,
}

impl Metrics {
    /// The settling time, if settled.
    pub fn settling_time(&self) -> Option<f64> {
        match self.settling {
            Settling::Settled { time } => Some(time),
            Settling::NotSettled { .. }
            | Settling::Chattering { .. }
            | Settling::Departed { .. }
            | Settling::SwitchChatter { .. } => None,
        }
    }

    /// A total order for a tuner: t_s − t_from when settled; otherwise (horizon − t_from) ·
    /// (1 + tail deviation / band), always worse than any settled run (a chattering run
    /// counts its tail deviation as at least the band; a run that ended early, whose horizon
    /// is where it ended, as twice the band — the tuners rank those infeasible anyway).
    pub fn settling_cost(&self) -> f64 {
        let span = (self.horizon - self.from).max(0.0);
        match self.settling {
            Settling::Settled { time } => time - self.from,
            Settling::NotSettled {
                tail_max_deviation, ..
            } => span * (1.0 + tail_max_deviation / self.band),
            Settling::Chattering { .. } => {
                span * (1.0 + self.tail_max_deviation.max(self.band) / self.band)
            }
            Settling::Departed { .. } | Settling::SwitchChatter { .. } => {
                span * (1.0 + self.tail_max_deviation.max(2.0 * self.band) / self.band)
            }
        }
    }
}

/// Builds the [`Metrics`] of one [`AngleChannel`] from its samples as they arrive (an
/// [`Observer`] of [`ChannelSample`]s).
#[derive(Debug, Clone)]
pub struct ChannelAccumulator {
    spec: MetricsSpec,
    channel: AngleChannel,
    from: f64,
    tail_start: f64,
    candidate: Option<f64>,
    last_outside: Option<f64>,
    peak: f64,
    tail_max: f64,
    iae: f64,
    sum_sq: f64,
    count: usize,
    saturated: f64,
    stalled: f64,
    /// The limit (±1) the deflection was last seen at, and the reversals since the candidate.
    last_limit: i8,
    reversals: usize,
    saturated_in_band: f64,
    prev: Option<ChannelSample>,
    /// Why the run ended before its horizon, if it did.
    ended: Option<EarlyEnd>,
}

impl ChannelAccumulator {
    /// Settling is measured from `spec.from` or, by default, the channel's last step.
    pub fn new(channel: AngleChannel, spec: &MetricsSpec) -> Self {
        Self {
            spec: *spec,
            channel,
            from: spec.from.unwrap_or(channel.last_step),
            tail_start: channel.horizon - spec.tail,
            candidate: None,
            last_outside: None,
            peak: 0.0,
            tail_max: 0.0,
            iae: 0.0,
            sum_sq: 0.0,
            count: 0,
            saturated: 0.0,
            stalled: 0.0,
            last_limit: 0,
            reversals: 0,
            saturated_in_band: 0.0,
            prev: None,
            ended: None,
        }
    }

    /// The metrics of the samples seen so far (the last one is the horizon).
    pub fn finish(&self) -> Metrics {
        let last = self.prev.unwrap_or_default();
        let settled = self.candidate.filter(|&t| t < last.t);
        let settling = match (self.ended, settled) {
            (Some(end), _) => Settling::from(end),
            (None, Some(since)) if self.reversals >= CHATTER_REVERSALS => Settling::Chattering {
                since,
                reversals: self.reversals,
            },
            (None, Some(time)) => Settling::Settled { time },
            (None, None) => Settling::NotSettled {
                last_outside: self.last_outside.unwrap_or(last.t),
                tail_max_deviation: self.tail_max,
            },
        };
        Metrics {
            settling,
            from: self.from,
            horizon: last.t,
            band: self.spec.band,
            peak_deviation: self.peak,
            tail_max_deviation: self.tail_max,
            iae: self.iae,
            rms_deviation: if self.count > 0 {
                (self.sum_sq / self.count as f64).sqrt()
            } else {
                0.0
            },
            saturated_time: self.saturated,
            stall_angle: self.channel.stall_angle,
            stalled_time: self.stalled,
            final_angle: last.angle,
            final_deflection: last.deflection,
            elevator_reversals: if settled.is_some() { self.reversals } else { 0 },
            saturated_since_settled: if settled.is_some() {
                self.saturated_in_band
            } else {
                0.0
            },
        }
    }

    /// When the angle entered the band on the way to sample `s` (|deviation| = `dev` ≤ band
    /// there): the crossing interpolated linearly from the previous sample when that one was
    /// outside, so that the settling time of MODEL.md section 6 is continuous in the gains
    /// rather than quantised to dt; otherwise the sample's own time.
    fn band_entry(&self, s: &ChannelSample, dev: f64) -> f64 {
        match self.prev {
            Some(p) if p.t >= self.from => {
                let dev_p = (p.angle - self.channel.target).abs();
                if dev_p > self.spec.band && dev_p > dev {
                    (p.t + (s.t - p.t) * (dev_p - self.spec.band) / (dev_p - dev)).max(self.from)
                } else {
                    s.t
                }
            }
            _ => s.t,
        }
    }

    /// Every measure but the RMS (which counts grid samples only) of sample `s`.
    fn see(&mut self, s: &ChannelSample) {
        let (target, delta_max) = (self.channel.target, self.channel.delta_max);
        let dev = (s.angle - target).abs();
        if let Some(p) = self.prev {
            let h = s.t - p.t;
            self.iae += 0.5 * h * (dev + (p.angle - target).abs());
            if self
                .channel
                .stall_angle
                .is_some_and(|a| p.deflection.abs() > a)
            {
                self.stalled += h;
            }
            // A command sliding on the limit (the clamp's Filippov slide) is saturated too,
            // whatever its rounding: 1e-9 relative.
            if at_limit(p.command, delta_max) != 0 {
                self.saturated += h;
                if self.candidate.is_some() {
                    self.saturated_in_band += h;
                }
            }
        }
        if s.t >= self.from {
            self.peak = self.peak.max(dev);
            if dev > self.spec.band {
                self.candidate = None;
                self.last_outside = Some(s.t);
                self.reversals = 0;
                self.saturated_in_band = 0.0;
            } else if self.candidate.is_none() {
                self.candidate = Some(self.band_entry(s, dev));
                self.reversals = 0;
                self.saturated_in_band = 0.0;
            }
        }
        let limit = at_limit(s.deflection, delta_max);
        if limit != 0 {
            if self.last_limit == -limit && self.candidate.is_some() {
                self.reversals += 1;
            }
            self.last_limit = limit;
        }
        if s.t >= self.tail_start {
            self.tail_max = self.tail_max.max(dev);
        }
        self.prev = Some(*s);
    }
}

impl Observer<ChannelSample> for ChannelAccumulator {
    fn observe(&mut self, _k: usize, s: &ChannelSample) {
        self.see(s);
        if s.t >= self.from {
            self.sum_sq += (s.angle - self.channel.target).powi(2);
            self.count += 1;
        }
    }

    /// A disturbance start between grid times counts as a sample (not for the RMS): settling
    /// is measured from it, so an angle that never leaves the band settles in 0 s, not at the
    /// next grid time.
    fn observe_break(&mut self, s: &ChannelSample) {
        self.see(s);
    }

    fn end_early(&mut self, end: EarlyEnd) {
        self.ended = Some(end);
    }
}

/// The pitch-plane run's metrics: its θ channel ([`AngleChannel::pitch`]) and its end state.
#[derive(Debug, Clone)]
pub struct MetricsAccumulator {
    theta: ChannelAccumulator,
    last: Option<Sample>,
}

impl MetricsAccumulator {
    pub fn new(setup: &SimSetup, spec: &MetricsSpec) -> Self {
        Self {
            theta: ChannelAccumulator::new(AngleChannel::pitch(setup), spec),
            last: None,
        }
    }

    /// The θ metrics of the samples seen so far (the last one is the horizon).
    pub fn finish(&self) -> Metrics {
        self.theta.finish()
    }

    /// The state at the last sample seen (the horizon's once the run is over).
    pub fn final_state(&self) -> State {
        self.last.as_ref().map(State::from).unwrap_or_default()
    }
}

impl Observer for MetricsAccumulator {
    fn observe(&mut self, k: usize, s: &Sample) {
        self.theta.observe(k, &s.into());
        self.last = Some(*s);
    }

    fn observe_break(&mut self, s: &Sample) {
        self.theta.observe_break(&s.into());
        self.last = Some(*s);
    }

    fn end_early(&mut self, end: EarlyEnd) {
        self.theta.end_early(end);
    }
}

/// The metrics of a stored trajectory (exact when it holds every step).
pub fn evaluate(trajectory: &Trajectory, setup: &SimSetup, spec: &MetricsSpec) -> Metrics {
    let mut acc = MetricsAccumulator::new(setup, spec);
    for (k, s) in trajectory.samples.iter().enumerate() {
        acc.observe(k, s);
    }
    acc.finish()
}
