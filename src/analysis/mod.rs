//! Whole analyses of a problem, gathered into serialisable results that the CLI prints as
//! tables or JSON (and the report renders). Field names carry their units; degrees appear
//! only here and above.

mod csv;
mod header;
mod overrides;
mod place;
mod roll;
mod sea;
mod sea_seeds;
mod selection;
mod simulate;
mod six_dof;
mod tow;

pub use csv::{CSV_HEADER, SIX_DOF_CSV_HEADER, six_dof_csv, trajectories_csv};
pub use header::{RunHeader, RunKind};
pub use overrides::{
    GridError, GridField, ModeOverride, ScenarioOverrides, SixDofOverrides, UnknownScenario,
    check_grid, select_scenarios,
};
pub use place::{
    CaseEntry, ConditionCable, ConditionSummary, FixedArea, FoilSummary, PlaceReport, PointCases,
    case_entry, place,
};
pub use roll::{RollEntry, RollSummary, roll_summary};
pub use sea::{
    CABLE_CSV_HEADER, CALM_BAND_RADPS, CableIntegrationSummary, CondensedSummary, MotionSummary,
    SEA_CSV_HEADER, SeaRun, SeaRunOptions, SeaRunSummary, SpreadSummary, SteadySummary, cable_csv,
    cable_scenarios, cable_setup, condensed_band, ramp_of, run_cable_scenario, run_cable_scenarios,
    run_cable_scenarios_each, sea_csv, ship_motion, ship_motion_of_seed,
};
pub use sea_seeds::{SeedRun, SeedSpread, mean_and_standard_error, pooled};
pub use selection::{
    ByKind, OverrideError, RunnableError, check_runnable, names, override_scenarios,
};
pub use simulate::{
    COARSE_STEP, EstimatedAt, IntegrationSummary, MetricsSummary, ModeSummary, RunOptions,
    STIFF_STEP, ScenarioRun, StabilitySummary, StepVerdict, run_scenario, run_scenarios, setup_of,
};
pub use six_dof::{
    RollModeSummary, RollResponse, SixDofRun, Stability6Summary, run_six_dof_scenario,
    run_six_dof_scenarios, six_dof_setup_of,
};
pub use tow::{
    CableSummary, ChartCurve, LengthForDepthAt, Solved, TowError, TowPoint, TowReport, TowRequest,
    TowSpeed, TowStatus, envelope_cables, envelope_speeds, length_for_depth_at, speed_at,
    speed_by_rule, tow, tow_chart, tow_csv,
};
