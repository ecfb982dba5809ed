//! What a run records: one [`Sample`] per stored step.

/// The closed loop at one instant. SI, radians.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Sample {
    /// t, s.
    pub t: f64,
    /// u, m/s.
    pub u: f64,
    /// w, m/s.
    pub w: f64,
    /// q, rad/s.
    pub q: f64,
    /// θ, rad.
    pub theta: f64,
    /// Actual elevator angle δ, rad.
    pub delta: f64,
    /// Raw PID command δ_cmd before saturation, rad.
    pub delta_cmd: f64,
    /// PID integral e_I, rad·s.
    pub e_i: f64,
    /// Disturbance moment M_d(t), N·m.
    pub disturbance: f64,
}

impl From<&Sample> for super::state::State {
    /// The state a sample records (δ the actual elevator angle).
    fn from(s: &Sample) -> Self {
        Self {
            u: s.u,
            w: s.w,
            q: s.q,
            theta: s.theta,
            e_i: s.e_i,
            delta: s.delta,
        }
    }
}

/// Receives the sample at every grid step `k` (t = k·dt), including k = 0.
/// `S` is the sample type: the pitch plane's [`Sample`] by default, the six-degree-of-freedom
/// loop's [`crate::six_dof::Sample6`].
pub trait Observer<S = Sample> {
    fn observe(&mut self, k: usize, s: &S);

    /// Receives the state at a disturbance start that falls between grid times (the state
    /// the new disturbance acts on). Not a grid sample: stored trajectories ignore it.
    fn observe_break(&mut self, _s: &S) {}

    /// Whether the run should go on; checked after every step. An observer that has seen
    /// enough (a tuner that knows the run is already worse than its bar) ends the run early.
    fn keep_going(&self) -> bool {
        true
    }

    /// The driver ended the run before its horizon (after the last sample observed), for the
    /// reason `end`: the run's answer, not an error (see [`super::EarlyEnd`]).
    fn end_early(&mut self, _end: super::EarlyEnd) {}
}

impl<S, A: Observer<S>, B: Observer<S>> Observer<S> for (A, B) {
    fn observe(&mut self, k: usize, s: &S) {
        self.0.observe(k, s);
        self.1.observe(k, s);
    }

    fn observe_break(&mut self, s: &S) {
        self.0.observe_break(s);
        self.1.observe_break(s);
    }

    fn keep_going(&self) -> bool {
        self.0.keep_going() && self.1.keep_going()
    }

    fn end_early(&mut self, end: super::EarlyEnd) {
        self.0.end_early(end);
        self.1.end_early(end);
    }
}

/// An observer that may be absent (a recorder only when samples are asked for): `None`
/// observes nothing and never stops the run.
impl<S, O: Observer<S>> Observer<S> for Option<O> {
    fn observe(&mut self, k: usize, s: &S) {
        if let Some(o) = self {
            o.observe(k, s);
        }
    }

    fn observe_break(&mut self, s: &S) {
        if let Some(o) = self {
            o.observe_break(s);
        }
    }

    fn keep_going(&self) -> bool {
        self.as_ref().is_none_or(O::keep_going)
    }

    fn end_early(&mut self, end: super::EarlyEnd) {
        if let Some(o) = self {
            o.end_early(end);
        }
    }
}

/// A stored time series.
#[derive(Debug, Clone, PartialEq)]
pub struct Trajectory<S = Sample> {
    pub samples: Vec<S>,
}

impl<S> Default for Trajectory<S> {
    fn default() -> Self {
        Self {
            samples: Vec::new(),
        }
    }
}

impl<S> Trajectory<S> {
    /// The last sample.
    pub fn last(&self) -> Option<&S> {
        self.samples.last()
    }
}

impl Trajectory {
    /// The stored sample nearest to time `t`.
    pub fn at(&self, t: f64) -> Option<&Sample> {
        let i = self.samples.partition_point(|s| s.t < t);
        let after = self.samples.get(i);
        let before = i.checked_sub(1).and_then(|j| self.samples.get(j));
        match (before, after) {
            (Some(b), Some(a)) => Some(if t - b.t <= a.t - t { b } else { a }),
            (b, a) => b.or(a),
        }
    }
}

/// Stores every `stride`-th step into a preallocated [`Trajectory`].
#[derive(Debug, Clone)]
pub struct Recorder<S = Sample> {
    stride: usize,
    pub trajectory: Trajectory<S>,
}

impl<S> Recorder<S> {
    pub fn new(steps: usize, stride: usize) -> Self {
        let stride = stride.max(1);
        Self {
            stride,
            trajectory: Trajectory {
                samples: Vec::with_capacity(steps / stride + 1),
            },
        }
    }
}

impl<S: Copy> Observer<S> for Recorder<S> {
    fn observe(&mut self, k: usize, s: &S) {
        if k.is_multiple_of(self.stride) {
            self.trajectory.samples.push(*s);
        }
    }
}
