/// Rigid-body, added-mass, damping and hydrostatic data of the towfish (Kim et al. 2020, Table 1 and 2).
/// SNAME names; every field in SI. Positions are relative to CO = CB (MODEL.md section 1).
#[derive(Debug, Clone, PartialEq)]
pub struct Vehicle {
    /// m, kg.
    pub mass: f64,
    /// L, m (informational).
    pub length: f64,
    /// D, m (informational).
    pub diameter: f64,
    /// I_y about CO, kg·m².
    pub inertia_y: f64,
    /// X_u̇, kg (negative).
    pub x_udot: f64,
    /// Z_ẇ, kg (negative).
    pub z_wdot: f64,
    /// M_q̇, kg·m² (negative).
    pub m_qdot: f64,
    /// X_u, kg/s (negative).
    pub x_u: f64,
    /// Z_w, kg/s (negative).
    pub z_w: f64,
    /// M_q, kg·m²/s (negative).
    pub m_q: f64,
    /// X_|u|u, kg/m (negative).
    pub x_uu: f64,
    /// Z_|w|w, kg/m (negative).
    pub z_ww: f64,
    /// M_|q|q, kg·m² (negative).
    pub m_qq: f64,
    /// W, N.
    pub weight: f64,
    /// B, N.
    pub buoyancy: f64,
    /// x_g: CG forward of CB, m.
    pub x_g: f64,
    /// z_g: CG below CB, m.
    pub z_g: f64,
}

impl Vehicle {
    /// W′ = W − B, the net (in-water) weight, N.
    pub fn net_weight(&self) -> f64 {
        self.weight - self.buoyancy
    }
}

/// The water the towfish runs in.
#[derive(Debug, Clone, PartialEq)]
pub struct Water {
    /// ρ, kg/m³.
    pub density: f64,
    /// ν, kinematic viscosity, m²/s (sets the elevators' Reynolds number, MODEL.md section 8).
    pub kinematic_viscosity: f64,
}
