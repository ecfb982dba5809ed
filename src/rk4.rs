//! Classical fixed-step Runge–Kutta 4 on a state of any length (a slice), allocation-free after
//! [`Rk4::new`]: the integrator of the lumped-mass cable (MODEL.md section 10), whose fast axial
//! modes set a step the explicit scheme must stay under (see `seakeeping`).

/// Work space for one state length.
#[derive(Debug, Clone)]
pub struct Rk4 {
    k1: Vec<f64>,
    k2: Vec<f64>,
    k3: Vec<f64>,
    k4: Vec<f64>,
    stage: Vec<f64>,
}

impl Rk4 {
    pub fn new(len: usize) -> Self {
        Self {
            k1: vec![0.0; len],
            k2: vec![0.0; len],
            k3: vec![0.0; len],
            k4: vec![0.0; len],
            stage: vec![0.0; len],
        }
    }

    /// One step of size `h` from (t, y) of ẏ = f(t, y) (f writes ẏ into its last argument);
    /// y is overwritten with y(t + h).
    pub fn step<F: FnMut(f64, &[f64], &mut [f64])>(
        &mut self,
        f: &mut F,
        t: f64,
        y: &mut [f64],
        h: f64,
    ) {
        f(t, y, &mut self.k1);
        for ((s, &y), &k) in self.stage.iter_mut().zip(y.iter()).zip(&self.k1) {
            *s = y + 0.5 * h * k;
        }
        f(t + 0.5 * h, &self.stage, &mut self.k2);
        for ((s, &y), &k) in self.stage.iter_mut().zip(y.iter()).zip(&self.k2) {
            *s = y + 0.5 * h * k;
        }
        f(t + 0.5 * h, &self.stage, &mut self.k3);
        for ((s, &y), &k) in self.stage.iter_mut().zip(y.iter()).zip(&self.k3) {
            *s = y + h * k;
        }
        f(t + h, &self.stage, &mut self.k4);
        let h6 = h / 6.0;
        for (i, y) in y.iter_mut().enumerate() {
            *y += h6 * (self.k1[i] + 2.0 * (self.k2[i] + self.k3[i]) + self.k4[i]);
        }
    }
}

/// Sub-steps per interval `dt` so that each is at most `max_step`, ≥ 1.
pub fn substeps(dt: f64, max_step: f64) -> usize {
    ((dt / max_step).ceil() as usize).max(1)
}
