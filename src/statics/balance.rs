use std::sync::Arc;

use crate::foil::Section;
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
    /// M_e,max at this condition's speed, N·m: the pitch capacity at δ_u − δ_a,res
    /// (MODEL.md sections 3, 8 and 11).
    pub capacity: f64,
    /// Elevator moment per radian of deflection at this speed (linear foil), N·m/rad.
    pub moment_per_rad: f64,
    /// n · l_e · C₀: elevator moment per unit C_L at this speed, N·m (MODEL.md section 8).
    pub moment_per_lift: f64,
    /// δ_u = min(δ_max, α_s): the deflection the elevators can use here, rad.
    pub usable_deflection: f64,
    /// C_L,u = C_L(δ_u) (C_L,δ·δ_max for the linear foil).
    pub usable_lift: f64,
    /// δ_a,res: the deflection each elevator keeps for roll control, rad (MODEL.md section
    /// 11; 0 for the paper's).
    pub roll_reserve: f64,
    /// α_s at this condition's Reynolds number, rad (`None` for the linear foil).
    pub stall_angle: Option<f64>,
    /// The foil section at this condition's Reynolds number (`None` for the linear foil).
    pub section: Option<Arc<Section>>,
}

impl Balance {
    /// The balance with no roll reserve: the elevators' whole usable deflection δ_u is there
    /// for pitch. What a simulation's trim uses (`SimSetup::balance` in the dynamics).
    pub fn new(
        cond: &OperatingCondition,
        weight: f64,
        elevators: &Elevators,
        water: &Water,
    ) -> Self {
        Self::with_roll_reserve(cond, weight, elevators, water, 0.0)
    }

    /// The balance when each elevator keeps `roll_reserve` δ_a,res rad for roll control
    /// (MODEL.md section 11): the capacity is the pitch capacity at δ_u − δ_a,res
    /// ([`Elevators::capacity_at`]). A planning margin of the statics: the elevators' limit
    /// δ_max, δ_u and C_L,u stay as they are, and so does every simulation (which saturates at
    /// δ_max).
    pub fn with_roll_reserve(
        cond: &OperatingCondition,
        weight: f64,
        elevators: &Elevators,
        water: &Water,
        roll_reserve: f64,
    ) -> Self {
        let base = Self {
            name: cond.name.clone(),
            coeffs: balance_coefficients(cond, weight),
            disturbance: cond.disturbance,
            capacity: 0.0,
            moment_per_rad: elevators.moment_per_rad(water.density, cond.speed),
            moment_per_lift: elevators.moment_per_lift(water.density, cond.speed),
            usable_deflection: 0.0,
            usable_lift: 0.0,
            roll_reserve,
            stall_angle: None,
            section: None,
        };
        match elevators.usable(cond.speed, water.kinematic_viscosity) {
            Ok(u) => Self {
                capacity: elevators.capacity_at(water.density, cond.speed, &u, roll_reserve),
                usable_deflection: u.deflection,
                usable_lift: u.lift,
                stall_angle: u.stall,
                section: u.section,
                ..base
            },
            // A table without a stall at this Re (refused when a problem file is read; a
            // script can still ask): no usable lift, so nothing can be held.
            Err(_) => Self {
                section: elevators
                    .section(cond.speed, water.kinematic_viscosity)
                    .map(Arc::new),
                ..base
            },
        }
    }

    /// The balances of every condition of a problem's envelope, in order, with the problem's
    /// roll reserve (`placement.roll_reserve`, MODEL.md section 11): what `place`, the region
    /// figures and the design map see.
    pub fn of_envelope(p: &Problem) -> Vec<Balance> {
        p.envelope
            .iter()
            .map(|c| {
                Balance::with_roll_reserve(
                    c,
                    p.vehicle.weight,
                    &p.elevators,
                    &p.water,
                    p.placement.roll_reserve,
                )
            })
            .collect()
    }

    /// δ_u − δ_a,res (at least 0): the deflection each elevator may use for pitch, rad
    /// (MODEL.md section 11).
    pub fn pitch_deflection(&self) -> f64 {
        (self.usable_deflection - self.roll_reserve).max(0.0)
    }

    /// The same condition with elevators of `factor` times the area (capacity scales with s).
    pub fn with_area_factor(&self, factor: f64) -> Self {
        Self {
            capacity: self.capacity * factor,
            moment_per_rad: self.moment_per_rad * factor,
            moment_per_lift: self.moment_per_lift * factor,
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

    /// δ_trim, rad: −(M_trim + M_d)/(n l_e C₀ C_L,δ) for the linear foil (MODEL.md section 3;
    /// may exceed δ_max); with a table the α in [0, δ_u] with C_L(α) = |M_trim + M_d|/(n l_e
    /// C₀), signed like −(M_trim + M_d) (MODEL.md section 8). Beyond the usable lift it is
    /// δ_u·(needed C_L / C_L,u), a nominal angle past δ_u that scales with the demand.
    pub fn trim_elevator_angle(&self, d: &Design) -> f64 {
        let m = self.required_moment(d);
        match &self.section {
            None => -m / self.moment_per_rad,
            Some(s) => {
                let need = m.abs() / self.moment_per_lift;
                let du = self.usable_deflection;
                let alpha = s.angle_for_lift(need, du).unwrap_or_else(|| {
                    if du > 0.0 {
                        du * need / self.usable_lift
                    } else {
                        f64::INFINITY
                    }
                });
                if m > 0.0 { -alpha } else { alpha }
            }
        }
    }

    /// Elevator moment margin M_e,max − |M_trim + M_d|, N·m (MODEL.md section 3).
    pub fn margin(&self, d: &Design) -> f64 {
        self.capacity - self.required_moment(d).abs()
    }

    /// The margin as elevator deflection left for pitch, rad: margin / (moment per rad) for
    /// the linear foil, δ_u − δ_a,res − |δ_trim| with a table (MODEL.md sections 8 and 11).
    pub fn margin_angle(&self, d: &Design) -> f64 {
        match self.section {
            None => self.margin(d) / self.moment_per_rad,
            Some(_) => self.pitch_deflection() - self.trim_elevator_angle(d).abs(),
        }
    }

    /// Whether |δ_trim| is past the usable deflection δ_u (a table foil past its stall, or the
    /// linear foil past δ_max), whatever the roll reserve.
    pub fn beyond_usable(&self, d: &Design) -> bool {
        self.trim_elevator_angle(d).abs() > self.usable_deflection
    }
}
