//! The metrics of a six-degree-of-freedom run (MODEL.md sections 6 and 11): the metrics of
//! section 6 on two angle channels, θ about θ_d (the pitch plane's, δ the left elevator) and
//! φ about φ_d (peak, settling into the same band, final roll, RMS after the last step), both
//! measured from the last step of any kind.

use super::setup::SixDofSetup;
use super::state::Sample6;
use crate::dynamics::{
    AngleChannel, ChannelAccumulator, ChannelSample, Metrics, MetricsSpec, Observer, State,
};

/// What a six-degree-of-freedom run measured. Angles in rad, times in s.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Metrics6 {
    /// θ about θ_d (MODEL.md section 6; the deflection δ_l, the command the pitch command).
    pub pitch: Metrics,
    /// φ about φ_d: the deflection the elevators' differential (δ_r − δ_l)/2, the command the
    /// roll command δ_a; `rms_deviation` the RMS roll after the last step.
    pub roll: Metrics,
    /// The elevators' angles at the horizon (left, right), rad.
    pub final_elevators: [f64; 2],
    /// The pitch-plane part of the state at the horizon (δ the left elevator).
    pub final_pitch_plane: State,
}

impl AngleChannel {
    /// φ about φ_d of the run `setup`, driven by the elevators' differential deflection,
    /// from the last step of any kind.
    pub fn roll(setup: &SixDofSetup) -> Self {
        Self {
            target: setup.roll_target,
            last_step: last_step(setup),
            ..Self::pitch(&setup.base)
        }
    }

    /// θ about θ_d of the run `setup` (its pitch plane's), from the last step of any kind.
    pub fn pitch_in_6dof(setup: &SixDofSetup) -> Self {
        Self {
            last_step: last_step(setup),
            ..Self::pitch(&setup.base)
        }
    }
}

/// The start of the last step of any kind, s (0 without steps).
fn last_step(setup: &SixDofSetup) -> f64 {
    setup.steps().iter().map(|s| s.start).fold(0.0, f64::max)
}

/// The roll channel of `s`: φ, (δ_r − δ_l)/2 and the roll command δ_a.
fn roll_sample(s: &Sample6) -> ChannelSample {
    ChannelSample {
        t: s.t,
        angle: s.phi(),
        deflection: 0.5 * (s.delta[1] - s.delta[0]),
        command: s.command[1],
    }
}

/// Accumulates [`Metrics6`] online from the samples.
#[derive(Debug, Clone)]
pub struct MetricsAccumulator6 {
    pitch: ChannelAccumulator,
    roll: ChannelAccumulator,
    last: Option<Sample6>,
}

impl MetricsAccumulator6 {
    /// Settling is measured from `spec.from` or, by default, the start of the last step of
    /// any kind.
    pub fn new(setup: &SixDofSetup, spec: &MetricsSpec) -> Self {
        Self {
            pitch: ChannelAccumulator::new(AngleChannel::pitch_in_6dof(setup), spec),
            roll: ChannelAccumulator::new(AngleChannel::roll(setup), spec),
            last: None,
        }
    }

    pub fn finish(&self) -> Metrics6 {
        Metrics6 {
            pitch: self.pitch.finish(),
            roll: self.roll.finish(),
            final_elevators: self.last.map_or([0.0; 2], |s| s.delta),
            final_pitch_plane: self
                .last
                .map(|s| State::from(&s.pitch_plane()))
                .unwrap_or_default(),
        }
    }
}

impl Observer<Sample6> for MetricsAccumulator6 {
    fn observe(&mut self, k: usize, s: &Sample6) {
        self.pitch.observe(k, &(&s.pitch_plane()).into());
        self.roll.observe(k, &roll_sample(s));
        self.last = Some(*s);
    }

    fn observe_break(&mut self, s: &Sample6) {
        self.pitch.observe_break(&(&s.pitch_plane()).into());
        self.roll.observe_break(&roll_sample(s));
    }

    fn end_early(&mut self, end: crate::dynamics::EarlyEnd) {
        self.pitch.end_early(end);
        self.roll.end_early(end);
    }
}

/// Runs the setup and returns its metrics, without storing the trajectory.
pub fn simulate6_metrics(
    setup: &SixDofSetup,
    spec: &MetricsSpec,
) -> Result<Metrics6, crate::dynamics::SimError> {
    let mut acc = MetricsAccumulator6::new(setup, spec);
    super::simulate6_with(setup, &mut acc)?;
    Ok(acc.finish())
}
