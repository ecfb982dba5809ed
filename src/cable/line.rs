//! The cable itself: size, weight in water, drag coefficients, stretch and strength
//! (MODEL.md section 9), validated SI.

/// g for a cable given by its mass per length: the paper's 9.8 m/s² (MODEL.md section 9).
pub const GRAVITY_MPS2: f64 = 9.8;

/// A tow cable, SI. Loads are per **unstretched** length.
#[derive(Debug, Clone, PartialEq)]
pub struct Cable {
    /// d, m.
    pub diameter: f64,
    /// w, weight in water per unstretched length, N/m (> 0: the cable sinks).
    pub weight_in_water: f64,
    /// C_n, on the diameter d.
    pub normal_drag_coefficient: f64,
    /// C_t, on the surface π d.
    pub tangential_drag_coefficient: f64,
    /// EA, N; `None` for an inextensible cable.
    pub axial_stiffness: Option<f64>,
    /// Cable out when a command is given no length, m.
    pub length: Option<f64>,
    /// Breaking load, N (for the safety factor).
    pub breaking_load: Option<f64>,
    /// Cable on the winch, m: the longest length a depth search may answer.
    pub max_length: Option<f64>,
    /// m_c, mass per unstretched length, kg/m (given, or w/g + ρπd²/4).
    pub mass_per_length: f64,
    /// C_a, transverse added mass on ρ π d²/4 (MODEL.md section 10).
    pub added_mass_coefficient: f64,
    /// B of the segment tension EA·ε + B·ε̇ (MODEL.md section 10).
    pub axial_damping: AxialDamping,
}

/// The axial damping of the lumped-mass cable's segments (MODEL.md section 10).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum AxialDamping {
    /// B, N·s, as given.
    Coefficient(f64),
    /// ζ, the damping ratio of one segment's axial mode (B follows from EA, the mass and l).
    Ratio(f64),
}

/// MODEL.md section 9 read backwards: m_c = w/g + ρ π d²/4, the mass per length of a cable of
/// weight in water `weight_in_water` N/m and diameter `diameter` m in water of `density`.
pub fn mass_from_weight_in_water(weight_in_water: f64, diameter: f64, density: f64) -> f64 {
    weight_in_water / GRAVITY_MPS2 + density * std::f64::consts::PI * diameter * diameter / 4.0
}

/// MODEL.md section 9: w = (m_c − ρ π d²/4)·g, the weight in water of a cable of mass
/// `mass_per_length` (kg/m) and diameter `diameter` (m) in water of density `density`.
pub fn weight_in_water_from_mass(mass_per_length: f64, diameter: f64, density: f64) -> f64 {
    (mass_per_length - density * std::f64::consts::PI * diameter * diameter / 4.0) * GRAVITY_MPS2
}

impl Cable {
    /// Safety factor of a top tension: breaking load / T (None without a breaking load).
    pub fn safety_factor(&self, tension: f64) -> Option<f64> {
        self.breaking_load.map(|b| b / tension)
    }
}
