//! The problem file as written: TOML, SI units, angles in degrees, units in the key names.
//! Every table rejects unknown keys. [`super::validate`] turns this into the validated
//! [`super::Problem`].

use serde::Deserialize;

use super::table::{opt_table, opt_tables, table, tables};

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ProblemFile {
    pub name: String,
    #[serde(default)]
    pub title: Option<String>,
    #[serde(deserialize_with = "table")]
    pub vehicle: VehicleFile,
    #[serde(default, deserialize_with = "table")]
    pub water: WaterFile,
    #[serde(deserialize_with = "table")]
    pub tow: TowFile,
    #[serde(deserialize_with = "table")]
    pub elevators: ElevatorsFile,
    #[serde(default, deserialize_with = "opt_table")]
    pub fins: Option<FinsFile>,
    #[serde(deserialize_with = "table")]
    pub controller: ControllerFile,
    #[serde(default, deserialize_with = "table")]
    pub actuator: ActuatorFile,
    #[serde(deserialize_with = "table")]
    pub placement: PlacementFile,
    #[serde(default, deserialize_with = "opt_tables")]
    pub envelope: Option<Vec<ConditionFile>>,
    #[serde(default, deserialize_with = "tables")]
    pub point: Vec<PointFile>,
    #[serde(default, deserialize_with = "table")]
    pub simulation: SimulationFile,
    #[serde(default, deserialize_with = "tables")]
    pub scenario: Vec<ScenarioFile>,
    #[serde(default, deserialize_with = "opt_table")]
    pub tuning: Option<TuningFile>,
    #[serde(default, deserialize_with = "opt_table")]
    pub cable: Option<CableFile>,
    #[serde(default, deserialize_with = "tables")]
    pub sea_state: Vec<SeaStateFile>,
}

/// `[[sea_state]]`: an irregular sea at the ship (MODEL.md section 10).
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SeaStateFile {
    pub name: String,
    pub significant_height_m: f64,
    pub peak_period_s: f64,
    #[serde(default = "default_gamma")]
    pub gamma: f64,
    #[serde(default = "default_heading")]
    pub heading_deg: f64,
    #[serde(default = "default_components")]
    pub components: i64,
    #[serde(default)]
    pub seed: i64,
    /// Rows `[omega_radps, gain]`, read as any-length arrays so a short row is named.
    #[serde(default)]
    pub rao: Option<Vec<Vec<f64>>>,
}

/// Default heading of a sea state, deg: head seas.
pub const DEFAULT_HEADING_DEG: f64 = 180.0;

fn default_gamma() -> f64 {
    crate::sea::DEFAULT_GAMMA
}

fn default_heading() -> f64 {
    DEFAULT_HEADING_DEG
}

fn default_components() -> i64 {
    crate::sea::DEFAULT_COMPONENTS as i64
}

/// A scenario's regular ship heave, `heave = { amplitude_m, period_s }`.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct HeaveFile {
    pub amplitude_m: f64,
    pub period_s: f64,
}

/// `[cable]`: the tow cable (MODEL.md section 9).
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CableFile {
    pub diameter_m: f64,
    /// w, N/m; or `mass_kgpm` (exactly one of the two).
    #[serde(default)]
    pub weight_in_water_npm: Option<f64>,
    #[serde(default)]
    pub mass_kgpm: Option<f64>,
    #[serde(default = "default_normal_drag")]
    pub normal_drag_coefficient: f64,
    #[serde(default = "default_tangential_drag")]
    pub tangential_drag_coefficient: f64,
    #[serde(default)]
    pub axial_stiffness_n: Option<f64>,
    #[serde(default)]
    pub length_m: Option<f64>,
    #[serde(default)]
    pub max_length_m: Option<f64>,
    #[serde(default)]
    pub breaking_load_n: Option<f64>,
    /// C_a, transverse added mass (MODEL.md section 10).
    #[serde(default = "default_added_mass")]
    pub added_mass_coefficient: f64,
    /// B, N·s; or `axial_damping_ratio` (not both).
    #[serde(default)]
    pub axial_damping_ns: Option<f64>,
    #[serde(default)]
    pub axial_damping_ratio: Option<f64>,
}

/// Default transverse added-mass coefficient C_a of a cable (MODEL.md section 10).
pub const DEFAULT_CABLE_ADDED_MASS: f64 = 1.0;
/// Default damping ratio of one segment's axial mode (MODEL.md section 10).
pub const DEFAULT_AXIAL_DAMPING_RATIO: f64 = 0.5;

fn default_added_mass() -> f64 {
    DEFAULT_CABLE_ADDED_MASS
}

/// Default normal drag coefficient of a cable (on d; MODEL.md section 9).
pub const DEFAULT_CABLE_NORMAL_DRAG: f64 = 1.5;
/// Default tangential drag coefficient of a cable (on π d; MODEL.md section 9).
pub const DEFAULT_CABLE_TANGENTIAL_DRAG: f64 = 0.01;

fn default_normal_drag() -> f64 {
    DEFAULT_CABLE_NORMAL_DRAG
}

fn default_tangential_drag() -> f64 {
    DEFAULT_CABLE_TANGENTIAL_DRAG
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct VehicleFile {
    pub mass_kg: f64,
    #[serde(default)]
    pub length_m: Option<f64>,
    #[serde(default)]
    pub diameter_m: Option<f64>,
    pub inertia_pitch_kgm2: f64,
    pub added_mass_surge_kg: f64,
    pub added_mass_heave_kg: f64,
    pub added_mass_pitch_kgm2: f64,
    pub damping_surge_kgps: f64,
    pub damping_heave_kgps: f64,
    pub damping_pitch_kgm2ps: f64,
    pub quad_damping_surge_kgpm: f64,
    pub quad_damping_heave_kgpm: f64,
    pub quad_damping_pitch_kgm2: f64,
    pub weight_n: f64,
    pub buoyancy_n: f64,
    #[serde(default)]
    pub cg_x_m: f64,
    #[serde(default)]
    pub cg_z_m: f64,
    /// Sway, roll and yaw coefficients (MODEL.md section 11); each unset one takes the
    /// body-of-revolution default of [`crate::model::Lateral::symmetric`].
    #[serde(default)]
    pub added_mass_sway_kg: Option<f64>,
    #[serde(default)]
    pub added_mass_roll_kgm2: Option<f64>,
    #[serde(default)]
    pub added_mass_yaw_kgm2: Option<f64>,
    #[serde(default)]
    pub damping_sway_kgps: Option<f64>,
    #[serde(default)]
    pub damping_roll_kgm2ps: Option<f64>,
    #[serde(default)]
    pub damping_yaw_kgm2ps: Option<f64>,
    #[serde(default)]
    pub quad_damping_sway_kgpm: Option<f64>,
    #[serde(default)]
    pub quad_damping_roll_kgm2: Option<f64>,
    #[serde(default)]
    pub quad_damping_yaw_kgm2: Option<f64>,
    #[serde(default)]
    pub inertia_roll_kgm2: Option<f64>,
    #[serde(default)]
    pub inertia_yaw_kgm2: Option<f64>,
    #[serde(default)]
    pub cg_y_m: f64,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct WaterFile {
    #[serde(default = "default_density")]
    pub density_kgpm3: f64,
    #[serde(default = "default_viscosity")]
    pub kinematic_viscosity_m2ps: f64,
}

impl Default for WaterFile {
    fn default() -> Self {
        Self {
            density_kgpm3: default_density(),
            kinematic_viscosity_m2ps: default_viscosity(),
        }
    }
}

/// Sea water at 15 °C, m²/s (MODEL.md section 8).
pub const DEFAULT_KINEMATIC_VISCOSITY_M2PS: f64 = 1.19e-6;

fn default_viscosity() -> f64 {
    DEFAULT_KINEMATIC_VISCOSITY_M2PS
}

/// Sea water, kg/m³.
pub const DEFAULT_DENSITY_KGPM3: f64 = 1025.0;

fn default_density() -> f64 {
    DEFAULT_DENSITY_KGPM3
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TowFile {
    pub speed_mps: f64,
    pub force_forward_n: f64,
    pub force_up_n: f64,
    #[serde(default)]
    pub point_x_m: f64,
    pub point_height_m: f64,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ElevatorsFile {
    #[serde(default = "default_count")]
    pub count: i64,
    pub area_m2: f64,
    /// Required with the linear foil, not used with a table.
    pub lift_slope_per_deg: Option<f64>,
    pub drag_slope_per_deg: Option<f64>,
    pub max_deflection_deg: f64,
    pub lever_arm_m: f64,
    /// "linear" (default), "naca0018" (built in) or a CSV path relative to the problem file.
    pub foil: Option<String>,
    pub chord_m: Option<f64>,
    pub aspect_ratio: Option<f64>,
    pub span_efficiency: Option<f64>,
    /// y_e, each elevator's centre from the centreline, m (MODEL.md section 11); 0: the
    /// elevators have no roll authority.
    #[serde(default)]
    pub lateral_offset_m: f64,
}

/// `[fins]`: the vertical tail fins (MODEL.md section 11); each unset key takes its default
/// from `[elevators]`.
#[derive(Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FinsFile {
    /// s_v, total area of the fins, m² (default twice `elevators.area_m2`).
    #[serde(default)]
    pub area_m2: Option<f64>,
    /// l_v, the fins' centre aft of CB, m (default `elevators.lever_arm_m`).
    #[serde(default)]
    pub lever_arm_m: Option<f64>,
}

fn default_count() -> i64 {
    2
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ControllerFile {
    pub kp: f64,
    pub kd: f64,
    pub ki: f64,
    #[serde(default)]
    pub anti_windup: bool,
    /// The roll PID of MODEL.md section 11 (0: the paper's, no roll control).
    #[serde(default)]
    pub roll_kp: f64,
    #[serde(default)]
    pub roll_kd: f64,
    #[serde(default)]
    pub roll_ki: f64,
}

#[derive(Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ActuatorFile {
    #[serde(default)]
    pub time_constant_s: Option<f64>,
    #[serde(default)]
    pub rate_limit_degps: Option<f64>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PlacementFile {
    #[serde(default)]
    pub required_margin_nm: f64,
    /// `[lo, hi]` ranges are read as any-length arrays so that the validator can name the key
    /// when the length is wrong (serde's `[f64; 2]` silently ignores extra elements).
    pub point_x_range_m: Vec<f64>,
    pub cg_x_range_m: Vec<f64>,
    #[serde(default)]
    pub point_height_range_m: Option<Vec<f64>>,
    #[serde(default)]
    pub cg_z_range_m: Option<Vec<f64>>,
    #[serde(default)]
    pub preferred_point_x_m: Option<f64>,
    #[serde(default)]
    pub preferred_cg_x_m: Option<f64>,
    #[serde(default)]
    pub preferred_point_height_m: Option<f64>,
    #[serde(default)]
    pub preferred_cg_z_m: Option<f64>,
    #[serde(default = "default_tolerance")]
    pub margin_tolerance_nm: f64,
    /// δ_a,res, deflection each elevator keeps for roll control, deg (MODEL.md section 11).
    #[serde(default)]
    pub roll_reserve_deg: f64,
}

/// Default second-stage tolerance on the worst-case margin, N·m.
pub const DEFAULT_MARGIN_TOLERANCE_NM: f64 = 1.0;

fn default_tolerance() -> f64 {
    DEFAULT_MARGIN_TOLERANCE_NM
}

#[derive(Debug, Clone, Copy, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum ForwardRuleFile {
    #[default]
    SpeedSquared,
    Constant,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ConditionFile {
    pub name: String,
    #[serde(default)]
    pub speed_mps: Option<f64>,
    #[serde(default)]
    pub force_forward_n: Option<f64>,
    #[serde(default)]
    pub force_forward_rule: ForwardRuleFile,
    #[serde(default)]
    pub force_up_n: Option<f64>,
    #[serde(default)]
    pub pitch_target_deg: f64,
    #[serde(default)]
    pub disturbance_nm: f64,
    /// Cable out at this condition (needs `[cable]`).
    #[serde(default)]
    pub cable_length_m: Option<f64>,
    /// Towing depth at this condition (needs `[cable]`).
    #[serde(default)]
    pub depth_m: Option<f64>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PointFile {
    pub name: String,
    pub point_x_m: f64,
    pub cg_x_m: f64,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SimulationFile {
    #[serde(default = "default_dt")]
    pub dt_s: f64,
    #[serde(default = "default_horizon")]
    pub horizon_s: f64,
    #[serde(default = "default_band")]
    pub band_deg: f64,
}

impl Default for SimulationFile {
    fn default() -> Self {
        Self {
            dt_s: default_dt(),
            horizon_s: default_horizon(),
            band_deg: default_band(),
        }
    }
}

/// Default RK4 step, s.
pub const DEFAULT_DT_S: f64 = 0.01;
/// Default scenario horizon, s.
pub const DEFAULT_HORIZON_S: f64 = 60.0;
/// Default settling band, deg.
pub const DEFAULT_BAND_DEG: f64 = 0.1;

fn default_dt() -> f64 {
    DEFAULT_DT_S
}

fn default_horizon() -> f64 {
    DEFAULT_HORIZON_S
}

fn default_band() -> f64 {
    DEFAULT_BAND_DEG
}

#[derive(Debug, Clone, Copy, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum ModeFile {
    #[default]
    Held,
    Heave,
    Free,
    /// Free mode on the lumped-mass cable behind the ship (MODEL.md section 10).
    Cable,
    /// All six degrees of freedom, left and right elevators, roll PID (MODEL.md section 11).
    #[serde(rename = "6dof")]
    SixDof,
}

#[derive(Debug, Clone, Copy, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum InitialFile {
    #[default]
    Zero,
    Trim,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct StepFile {
    pub moment_nm: f64,
    #[serde(default)]
    pub start_s: f64,
}

/// A side-force step of a 6-DOF scenario (body-axis Y, to starboard).
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ForceStepFile {
    pub force_n: f64,
    #[serde(default)]
    pub start_s: f64,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ScenarioFile {
    pub name: String,
    #[serde(default)]
    pub description: Option<String>,
    #[serde(default)]
    pub point_x_m: Option<f64>,
    #[serde(default)]
    pub cg_x_m: Option<f64>,
    #[serde(default)]
    pub condition: Option<String>,
    #[serde(default)]
    pub mode: ModeFile,
    #[serde(default)]
    pub initial: InitialFile,
    #[serde(default, deserialize_with = "opt_tables")]
    pub disturbances: Option<Vec<StepFile>>,
    #[serde(default)]
    pub horizon_s: Option<f64>,
    #[serde(default)]
    pub kp: Option<f64>,
    #[serde(default)]
    pub kd: Option<f64>,
    #[serde(default)]
    pub ki: Option<f64>,
    #[serde(default)]
    pub anti_windup: Option<bool>,
    #[serde(default, deserialize_with = "opt_table")]
    pub actuator: Option<ActuatorFile>,
    #[serde(default)]
    pub figures: Vec<String>,
    /// Cable runs (`mode = "cable"`) only, MODEL.md section 10: a `[[sea_state]]` name ...
    #[serde(default)]
    pub sea_state: Option<String>,
    /// ... or a regular heave (neither: calm water).
    #[serde(default, deserialize_with = "opt_table")]
    pub heave: Option<HeaveFile>,
    #[serde(default)]
    pub cable_length_m: Option<f64>,
    #[serde(default)]
    pub segments: Option<i64>,
    #[serde(default)]
    pub warmup_s: Option<f64>,
    /// 6-DOF runs (`mode = "6dof"`) only, MODEL.md section 11: the lateral initial state ...
    #[serde(default)]
    pub initial_roll_deg: Option<f64>,
    #[serde(default)]
    pub initial_yaw_deg: Option<f64>,
    #[serde(default)]
    pub initial_roll_rate_degps: Option<f64>,
    #[serde(default)]
    pub initial_yaw_rate_degps: Option<f64>,
    #[serde(default)]
    pub initial_sway_mps: Option<f64>,
    /// ... the lateral load steps (body axes) ...
    #[serde(default, deserialize_with = "opt_tables")]
    pub roll_moments: Option<Vec<StepFile>>,
    #[serde(default, deserialize_with = "opt_tables")]
    pub yaw_moments: Option<Vec<StepFile>>,
    #[serde(default, deserialize_with = "opt_tables")]
    pub side_forces: Option<Vec<ForceStepFile>>,
    /// ... the roll target and the scenario's roll gains (unset: the problem's).
    #[serde(default)]
    pub roll_target_deg: Option<f64>,
    #[serde(default)]
    pub roll_kp: Option<f64>,
    #[serde(default)]
    pub roll_kd: Option<f64>,
    #[serde(default)]
    pub roll_ki: Option<f64>,
}

/// Default number of cable segments of a cable run.
pub const DEFAULT_SEGMENTS: i64 = 40;
/// Default warm-up of a cable run before its statistics start, s.
pub const DEFAULT_WARMUP_S: f64 = 60.0;

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ActuatorVariantFile {
    pub name: String,
    #[serde(default)]
    pub time_constant_s: Option<f64>,
    #[serde(default)]
    pub rate_limit_degps: Option<f64>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TuningFile {
    pub kp_range: Vec<f64>,
    pub kd_range: Vec<f64>,
    pub ki_range: Vec<f64>,
    #[serde(default = "default_min_damping")]
    pub min_damping_ratio: f64,
    #[serde(default = "default_tuning_disturbances")]
    pub disturbances_nm: Vec<f64>,
    #[serde(default = "default_true")]
    pub include_max_margin: bool,
    #[serde(default)]
    pub points: Vec<String>,
    #[serde(default)]
    pub conditions: Vec<String>,
    #[serde(default, deserialize_with = "tables")]
    pub actuator: Vec<ActuatorVariantFile>,
    #[serde(default)]
    pub mode: ModeFile,
    #[serde(default)]
    pub horizon_s: Option<f64>,
    #[serde(default)]
    pub band_deg: Option<f64>,
    #[serde(default = "default_particles")]
    pub particles: i64,
    #[serde(default = "default_iterations")]
    pub iterations: i64,
    #[serde(default = "default_polish")]
    pub polish_iterations: i64,
    #[serde(default = "default_seed")]
    pub seed: i64,
    #[serde(default)]
    pub objective: ObjectiveFile,
    /// The sea objective's keys (MODEL.md section 10); each unset takes its default.
    #[serde(default)]
    pub sea_states: Option<Vec<String>>,
    #[serde(default)]
    pub cable_length_m: Option<f64>,
    #[serde(default)]
    pub segments: Option<i64>,
    #[serde(default)]
    pub max_settling_s: Option<f64>,
    #[serde(default)]
    pub max_elevator_rate_rms_degps: Option<f64>,
    #[serde(default)]
    pub rate_limit_sigmas: Option<f64>,
    #[serde(default)]
    pub check_horizon_s: Option<f64>,
    #[serde(default)]
    pub check_warmup_s: Option<f64>,
    /// The roll loop's keys (MODEL.md section 11), flat (`roll = true`, `roll_kp_range = …`)
    /// or as a `[tuning.roll]` table (`enabled`, `kp_range`, …); each unset takes its default
    /// (see `tuning_roll::RollKeys`).
    #[serde(default)]
    pub roll: super::tuning_roll::RollKey,
    #[serde(default)]
    pub roll_kp_range: Option<Vec<f64>>,
    #[serde(default)]
    pub roll_kd_range: Option<Vec<f64>>,
    #[serde(default)]
    pub roll_ki_range: Option<Vec<f64>>,
    #[serde(default)]
    pub roll_disturbances_nm: Option<Vec<f64>>,
    /// Unset: `min_damping_ratio`.
    #[serde(default)]
    pub roll_min_damping_ratio: Option<f64>,
    #[serde(default)]
    pub roll_loop_stable: Option<bool>,
    #[serde(default)]
    pub roll_particles: Option<i64>,
    #[serde(default)]
    pub roll_iterations: Option<i64>,
    #[serde(default)]
    pub roll_polish_iterations: Option<i64>,
}

/// `[tuning] objective`: what `tune-gains` minimises.
#[derive(Debug, Clone, Copy, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum ObjectiveFile {
    #[default]
    Settling,
    Sea,
}

/// Default worst step settling time the sea objective's gains may have, s.
pub const DEFAULT_MAX_SETTLING_S: f64 = 5.0;
/// Default record length of the sea objective's time-domain check, s.
pub const DEFAULT_CHECK_HORIZON_S: f64 = 600.0;
/// Default warm-up of the sea objective's time-domain check, s.
pub const DEFAULT_CHECK_WARMUP_S: f64 = 60.0;

/// Default minimum damping ratio of the tuned loop.
pub const DEFAULT_MIN_DAMPING: f64 = 0.3;

fn default_min_damping() -> f64 {
    DEFAULT_MIN_DAMPING
}

fn default_tuning_disturbances() -> Vec<f64> {
    vec![50.0, -50.0]
}

fn default_true() -> bool {
    true
}

fn default_particles() -> i64 {
    24
}

fn default_iterations() -> i64 {
    25
}

fn default_polish() -> i64 {
    40
}

fn default_seed() -> i64 {
    1
}

pub(super) fn default_roll_kp_range() -> Vec<f64> {
    vec![0.0, 10.0]
}

pub(super) fn default_roll_kd_range() -> Vec<f64> {
    vec![0.0, 5.0]
}

pub(super) fn default_roll_ki_range() -> Vec<f64> {
    vec![0.05, 20.0]
}

pub(super) fn default_roll_disturbances() -> Vec<f64> {
    vec![20.0, -20.0]
}

/// Default swarm of the roll search (the pitch search's defaults; its own keys, as a
/// six-degree-of-freedom run costs about ten pitch-plane runs).
pub const DEFAULT_ROLL_PARTICLES: i64 = 24;
/// Default swarm iterations of the roll search.
pub const DEFAULT_ROLL_ITERATIONS: i64 = 25;
/// Default Nelder–Mead iterations of the roll search.
pub const DEFAULT_ROLL_POLISH: i64 = 40;

pub(super) fn default_roll_particles() -> i64 {
    DEFAULT_ROLL_PARTICLES
}

pub(super) fn default_roll_iterations() -> i64 {
    DEFAULT_ROLL_ITERATIONS
}

pub(super) fn default_roll_polish() -> i64 {
    DEFAULT_ROLL_POLISH
}
