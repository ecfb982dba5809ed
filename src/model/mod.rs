//! The physical model of one towfish: validated, SI, radians. Built from a problem file by
//! [`crate::problem`]; consumed by the statics, placement and dynamics layers.

mod condition;
mod controller;
mod design;
mod elevators;
mod lateral;
mod mass_matrix;
mod placement_spec;
mod requirements;
mod scenario;
mod six_dof_spec;
mod tow;
mod tuning_spec;
mod vehicle;

pub use condition::{CableAtCondition, CableGiven, ForwardForceRule, OperatingCondition};
pub use controller::{Actuator, Controller};
pub use design::Design;
pub use elevators::{ElevatorFoil, Elevators, UsableLift};
pub use lateral::{KIM2020_ELEVATOR_OFFSET_M, Lateral, RollController, roll_fin_damping};
pub use mass_matrix::{MassMatrixError, check_mass_matrix};
pub use placement_spec::{Interval, PlacementSpec};
pub use requirements::{DEFAULT_SEEDS, Requirements, SeaStateLimit};
pub use scenario::{
    CableModel, CableRunSpec, DisturbanceStep, MAX_STEPS, MotionSpec, ScenarioKind, ScenarioSpec,
    SimulationDefaults, TranslationMode,
};
pub use six_dof_spec::{LateralStep, SixDofSpec};
pub use tow::Tow;
pub use tuning_spec::{
    ActuatorVariant, Objective, RollTuningSpec, SeaEvaluation, SeaTuningSpec, TuningSpec,
};
pub use vehicle::{Vehicle, Water};
