//! The metrics of a six-degree-of-freedom run (MODEL.md sections 6 and 11): the pitch metrics
//! of section 6 on its pitch-plane part, the same metrics of the roll angle about φ_d (peak,
//! settling into the band, final roll), and the RMS roll after the last step.

use super::setup::SixDofSetup;
use super::state::Sample6;
use crate::dynamics::{Metrics, MetricsAccumulator, MetricsSpec, Observer, Sample};

/// What a six-degree-of-freedom run measured. Angles in rad, times in s.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Metrics6 {
    /// θ about θ_d (MODEL.md section 6; δ the left elevator, δ_cmd the pitch command).
    pub pitch: Metrics,
    /// φ about φ_d, measured as θ is: `peak_deviation` the peak |φ − φ_d| after the last step,
    /// `settling` into the same band, `final_pitch` the final φ (δ = (δ_r − δ_l)/2, δ_cmd =
    /// the roll command δ_a).
    pub roll: Metrics,
    /// √(mean (φ − φ_d)²) over the samples from the last step on, rad.
    pub roll_rms: f64,
    /// The elevators' angles at the horizon (left, right), rad.
    pub final_elevators: [f64; 2],
}

/// Accumulates [`Metrics6`] online from the samples.
#[derive(Debug, Clone)]
pub struct MetricsAccumulator6 {
    pitch: MetricsAccumulator,
    roll: MetricsAccumulator,
    phi_d: f64,
    from: f64,
    sum_sq: f64,
    count: usize,
    last: Option<Sample6>,
}

impl MetricsAccumulator6 {
    /// Settling is measured from `spec.from` or, by default, the start of the last step of
    /// any kind.
    pub fn new(setup: &SixDofSetup, spec: &MetricsSpec) -> Self {
        let from = spec
            .from
            .unwrap_or_else(|| setup.steps().iter().map(|s| s.start).fold(0.0, f64::max));
        let spec = MetricsSpec {
            from: Some(from),
            ..*spec
        };
        let mut roll_setup = setup.base.clone();
        roll_setup.pitch_target = setup.roll_target;
        Self {
            pitch: MetricsAccumulator::new(&setup.base, &spec),
            roll: MetricsAccumulator::new(&roll_setup, &spec),
            phi_d: setup.roll_target,
            from,
            sum_sq: 0.0,
            count: 0,
            last: None,
        }
    }

    pub fn finish(&self) -> Metrics6 {
        Metrics6 {
            pitch: self.pitch.finish(),
            roll: self.roll.finish(),
            roll_rms: if self.count > 0 {
                (self.sum_sq / self.count as f64).sqrt()
            } else {
                0.0
            },
            final_elevators: self.last.map_or([0.0; 2], |s| s.delta),
        }
    }
}

/// The roll of `s` as a pitch-plane sample, for the section 6 metrics of φ.
fn roll_sample(s: &Sample6) -> Sample {
    Sample {
        t: s.t,
        u: s.nu[0],
        w: s.nu[1],
        q: s.nu[3],
        theta: s.angles[0],
        delta: 0.5 * (s.delta[1] - s.delta[0]),
        delta_cmd: s.command[1],
        e_i: s.integrals[1],
        disturbance: s.load[3],
    }
}

impl Observer<Sample6> for MetricsAccumulator6 {
    fn observe(&mut self, k: usize, s: &Sample6) {
        self.pitch.observe(k, &s.pitch_plane());
        self.roll.observe(k, &roll_sample(s));
        if k != usize::MAX && s.t >= self.from {
            self.sum_sq += (s.phi() - self.phi_d).powi(2);
            self.count += 1;
        }
        self.last = Some(*s);
    }

    fn observe_break(&mut self, s: &Sample6) {
        self.pitch.observe_break(&s.pitch_plane());
        self.roll.observe_break(&roll_sample(s));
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
