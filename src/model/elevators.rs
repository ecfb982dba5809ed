/// The tail elevators (seed Eq. 11, Table 2), moving together (δ_l = δ_r = δ).
#[derive(Debug, Clone, PartialEq)]
pub struct Elevators {
    /// Number of elevators acting together (the paper: 2).
    pub count: u32,
    /// s: area of one elevator, m².
    pub area: f64,
    /// C_L,δ per radian.
    pub lift_slope: f64,
    /// C_D,δ per radian (drag uses |δ|, MODEL.md section 5).
    pub drag_slope: f64,
    /// δ_max, rad.
    pub delta_max: f64,
    /// l_e: elevator centre aft of CO, m.
    pub lever_arm: f64,
}

impl Elevators {
    /// C₀ = ½ ρ s u², N (MODEL.md section 3).
    pub fn dynamic_force(&self, density: f64, speed: f64) -> f64 {
        0.5 * density * self.area * speed * speed
    }

    /// Normal force of all elevators per radian of δ at speed u, N/rad: n · C₀ · C_L,δ
    /// (MODEL.md section 5, τ_e heave row).
    pub fn lift_per_rad(&self, density: f64, speed: f64) -> f64 {
        f64::from(self.count) * self.dynamic_force(density, speed) * self.lift_slope
    }

    /// Drag of all elevators per radian of |δ| at speed u, N/rad: n · C₀ · C_D,δ
    /// (MODEL.md section 5, τ_e surge row).
    pub fn drag_per_rad(&self, density: f64, speed: f64) -> f64 {
        f64::from(self.count) * self.dynamic_force(density, speed) * self.drag_slope
    }

    /// Pitching moment of the elevators per radian of δ at speed u, N·m/rad:
    /// n · l_e · C₀ · C_L,δ (MODEL.md section 3, n = 2 in the paper).
    pub fn moment_per_rad(&self, density: f64, speed: f64) -> f64 {
        f64::from(self.count)
            * self.lever_arm
            * self.dynamic_force(density, speed)
            * self.lift_slope
    }

    /// Elevator capacity M_e,max = n l_e C₀ C_L,δ δ_max, N·m (MODEL.md section 3).
    pub fn capacity(&self, density: f64, speed: f64) -> f64 {
        self.moment_per_rad(density, speed) * self.delta_max
    }
}
