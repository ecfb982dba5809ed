use std::sync::Arc;

use crate::foil::{FoilTable, Section, StallError, reynolds_number};

/// The elevators' section data (MODEL.md section 8).
#[derive(Debug, Clone, PartialEq, Default)]
pub enum ElevatorFoil {
    /// The paper's: C_L = C_L,δ·α, C_D = C_D,δ·|α|, no stall.
    #[default]
    Linear,
    /// A foil table (after the finite-span transform, if any) and the chord that sets the
    /// Reynolds number u·c/ν.
    Table {
        table: Arc<FoilTable>,
        /// c, m.
        chord: f64,
    },
}

/// The deflection the elevators can use at one speed and the lift there (MODEL.md section 8).
#[derive(Debug, Clone, PartialEq)]
pub struct UsableLift {
    /// δ_u = min(δ_max, α_s), rad.
    pub deflection: f64,
    /// C_L,u = C_L(δ_u).
    pub lift: f64,
    /// α_s, rad (`None` for the linear foil, which does not stall).
    pub stall: Option<f64>,
    /// The section at this speed's Reynolds number (`None` for the linear foil).
    pub section: Option<Arc<Section>>,
}

/// The tail elevators (Kim et al. 2020, Eq. 11, Table 2), moving together (δ_l = δ_r = δ).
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
    /// The section data: the paper's linear slopes (above) or a table.
    pub foil: ElevatorFoil,
}

impl Elevators {
    /// C₀ = ½ ρ s u², N (MODEL.md section 3).
    pub fn dynamic_force(&self, density: f64, speed: f64) -> f64 {
        0.5 * density * self.area * speed * speed
    }

    /// n · C₀: the normal force of all elevators per unit force coefficient at speed u, N
    /// (MODEL.md sections 5 and 8).
    pub fn force_per_coefficient(&self, density: f64, speed: f64) -> f64 {
        f64::from(self.count) * self.dynamic_force(density, speed)
    }

    /// Normal force of all elevators per radian of δ at speed u, N/rad: n · C₀ · C_L,δ
    /// (MODEL.md section 5, τ_e heave row).
    pub fn lift_per_rad(&self, density: f64, speed: f64) -> f64 {
        self.force_per_coefficient(density, speed) * self.lift_slope
    }

    /// Drag of all elevators per radian of |δ| at speed u, N/rad: n · C₀ · C_D,δ
    /// (MODEL.md section 5, τ_e surge row).
    pub fn drag_per_rad(&self, density: f64, speed: f64) -> f64 {
        self.force_per_coefficient(density, speed) * self.drag_slope
    }

    /// n · l_e · C₀: the elevators' pitching moment per unit C_L at speed u, N·m (MODEL.md
    /// section 8: M_e = n l_e ½ρ s u² C_L).
    pub fn moment_per_lift(&self, density: f64, speed: f64) -> f64 {
        f64::from(self.count) * self.lever_arm * self.dynamic_force(density, speed)
    }

    /// Pitching moment of the elevators per radian of δ at speed u, N·m/rad:
    /// n · l_e · C₀ · C_L,δ (MODEL.md section 3, n = 2 in the paper).
    pub fn moment_per_rad(&self, density: f64, speed: f64) -> f64 {
        self.moment_per_lift(density, speed) * self.lift_slope
    }

    /// Elevator capacity M_e,max = n l_e C₀ C_L,δ δ_max of the linear foil, N·m (MODEL.md
    /// section 3); with a table see [`Elevators::capacity_at`].
    pub fn capacity(&self, density: f64, speed: f64) -> f64 {
        self.moment_per_rad(density, speed) * self.delta_max
    }

    /// Pitch capacity at speed u with the usable lift `usable` (from [`Elevators::usable`])
    /// when each elevator keeps `roll_reserve` δ_a,res rad for roll control (MODEL.md
    /// section 11: |δ_s| ≤ δ_u − δ_a,res): M_e,max = n · l_e · ½ρsu² · C_L(δ_u − δ_a,res), N·m
    /// (MODEL.md sections 3 and 8), with C_L = C_L,δ·δ for the linear foil and the table's
    /// C_L otherwise. The deflection left for pitch is clamped at 0 (no capacity). A reserve of
    /// 0 gives [`Elevators::capacity`] (section 3) and n · l_e · C₀ · C_L,u (section 8) exactly.
    pub fn capacity_at(
        &self,
        density: f64,
        speed: f64,
        usable: &UsableLift,
        roll_reserve: f64,
    ) -> f64 {
        let pitch = (usable.deflection - roll_reserve).max(0.0);
        match &usable.section {
            None => self.moment_per_rad(density, speed) * pitch,
            Some(s) => self.moment_per_lift(density, speed) * s.lift(pitch),
        }
    }

    /// The section at speed `speed` m/s in water of kinematic viscosity `nu` m²/s (`None` for
    /// the linear foil).
    pub fn section(&self, speed: f64, nu: f64) -> Option<Section> {
        match &self.foil {
            ElevatorFoil::Linear => None,
            ElevatorFoil::Table { table, chord } => {
                Some(table.section(reynolds_number(speed, *chord, nu)))
            }
        }
    }

    /// The usable deflection and lift at speed `speed` (MODEL.md section 8): δ_max and C_L,δ δ_max
    /// for the linear foil; min(δ_max, α_s) and C_L there for a table. Errs where C_L does not
    /// rise to a stall at this Reynolds number.
    pub fn usable(&self, speed: f64, nu: f64) -> Result<UsableLift, StallError> {
        match self.section(speed, nu) {
            None => Ok(UsableLift {
                deflection: self.delta_max,
                lift: self.lift_slope * self.delta_max,
                stall: None,
                section: None,
            }),
            Some(s) => {
                let stall = s.stall()?;
                let deflection = self.delta_max.min(stall.angle);
                Ok(UsableLift {
                    deflection,
                    lift: s.lift(deflection),
                    stall: Some(stall.angle),
                    section: Some(Arc::new(s)),
                })
            }
        }
    }
}

/// Half-width of the central difference that gives a table foil's lift slope at 0, rad (1°).
const SLOPE_STEP: f64 = std::f64::consts::PI / 180.0;

impl Elevators {
    /// C_Lα at α = 0, per rad, at speed `speed` in water of kinematic viscosity `nu`: the
    /// linear foil's C_L,δ; for a table the central difference of C_L over ±1° at that speed's
    /// Reynolds number (MODEL.md sections 8 and 11).
    pub fn lift_slope_at_zero(&self, speed: f64, nu: f64) -> f64 {
        match self.section(speed, nu) {
            None => self.lift_slope,
            Some(s) => (s.lift(SLOPE_STEP) - s.lift(-SLOPE_STEP)) / (2.0 * SLOPE_STEP),
        }
    }
}
