use crate::model::{Design, Elevators, OperatingCondition, Water};
use crate::problem::Problem;

/// Coefficients of the trim moment in the four placement quantities (MODEL.md section 3):
///
/// M_trim(θ) = r_cx (f_cz cθ − f_cx sθ) − h_c (f_cx cθ + f_cz sθ) − x_g W cθ − z_g W sθ,
///
/// returned in the order of [`Design`]: [∂/∂r_cx, ∂/∂x_g, ∂/∂h_c, ∂/∂z_g], N.
pub fn balance_coefficients(cond: &OperatingCondition, weight: f64) -> [f64; 4] {
    let (s, c) = cond.pitch_target.sin_cos();
    [
        cond.f_cz * c - cond.f_cx * s,
        -weight * c,
        -(cond.f_cx * c + cond.f_cz * s),
        -weight * s,
    ]
}

/// The static balance of one operating condition as a linear function of the design:
/// required elevator moment = coeffs·design + M_d, held iff |…| ≤ capacity.
#[derive(Debug, Clone, PartialEq)]
pub struct Balance {
    /// The operating condition's name.
    pub name: String,
    /// See [`balance_coefficients`], N.
    pub coeffs: [f64; 4],
    /// M_d, N·m.
    pub disturbance: f64,
    /// M_e,max at this condition's speed, N·m.
    pub capacity: f64,
    /// Elevator moment per radian of deflection at this speed, N·m/rad.
    pub moment_per_rad: f64,
}

impl Balance {
    pub fn new(
        cond: &OperatingCondition,
        weight: f64,
        elevators: &Elevators,
        water: &Water,
    ) -> Self {
        Self {
            name: cond.name.clone(),
            coeffs: balance_coefficients(cond, weight),
            disturbance: cond.disturbance,
            capacity: elevators.capacity(water.density, cond.speed),
            moment_per_rad: elevators.moment_per_rad(water.density, cond.speed),
        }
    }

    /// The balances of every condition of a problem's envelope, in order.
    pub fn of_envelope(p: &Problem) -> Vec<Balance> {
        p.envelope
            .iter()
            .map(|c| Balance::new(c, p.vehicle.weight, &p.elevators, &p.water))
            .collect()
    }

    /// The same condition with elevators of `factor` times the area (capacity scales with s).
    pub fn with_area_factor(&self, factor: f64) -> Self {
        Self {
            capacity: self.capacity * factor,
            moment_per_rad: self.moment_per_rad * factor,
            ..self.clone()
        }
    }

    /// M_trim(θ_d) of tow, weight and buoyancy about CO, N·m (MODEL.md section 3).
    pub fn trim_moment(&self, d: &Design) -> f64 {
        let x = [d.r_cx, d.x_g, d.h_c, d.z_g];
        self.coeffs.iter().zip(x).map(|(a, v)| a * v).sum()
    }

    /// M_trim + M_d: the moment the elevators must cancel, N·m.
    pub fn required_moment(&self, d: &Design) -> f64 {
        self.trim_moment(d) + self.disturbance
    }

    /// δ_trim = −(M_trim + M_d)/(n l_e C₀ C_L,δ), rad (MODEL.md section 3); may exceed δ_max.
    pub fn trim_elevator_angle(&self, d: &Design) -> f64 {
        -self.required_moment(d) / self.moment_per_rad
    }

    /// Elevator moment margin M_e,max − |M_trim + M_d|, N·m (MODEL.md section 3).
    pub fn margin(&self, d: &Design) -> f64 {
        self.capacity - self.required_moment(d).abs()
    }

    /// The margin as elevator deflection left, rad.
    pub fn margin_angle(&self, d: &Design) -> f64 {
        self.margin(d) / self.moment_per_rad
    }
}
