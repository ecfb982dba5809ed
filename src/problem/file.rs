//! The problem file as written: TOML, SI units, angles in degrees, units in the key names.
//! Every table rejects unknown keys. [`super::validate`] turns this into the validated
//! [`super::Problem`].

use serde::Deserialize;

use super::keys::{self, defaults};
use super::table::{opt_table, opt_tables, table, tables};

/// The serde defaults of the keys of tables that also have required keys: each returns the
/// default its key declares.
pub(super) mod d {
    use super::defaults;
    use super::keys::{cable as c, sea_state as s, tow as t, tuning as u, vehicle as v};
    use super::keys::{controller as k, elevators as e, envelope as n, placement as p};
    use super::keys::{disturbances as sd, side_forces as sf};
    defaults! {
        cg_x_m: f64 = v::CG_X_M;
        cg_z_m: f64 = v::CG_Z_M;
        cg_y_m: f64 = v::CG_Y_M;
        point_x_m: f64 = t::POINT_X_M;
        count: i64 = e::COUNT;
        lateral_offset_m: f64 = e::LATERAL_OFFSET_M;
        anti_windup: bool = k::ANTI_WINDUP;
        roll_kp: f64 = k::ROLL_KP;
        roll_kd: f64 = k::ROLL_KD;
        roll_ki: f64 = k::ROLL_KI;
        margin_tolerance_nm: f64 = p::MARGIN_TOLERANCE_NM;
        roll_reserve_deg: f64 = p::ROLL_RESERVE_DEG;
        pitch_target_deg: f64 = n::PITCH_TARGET_DEG;
        disturbance_nm: f64 = n::DISTURBANCE_NM;
        heading_deg: f64 = s::HEADING_DEG;
        components: i64 = s::COMPONENTS;
        sea_seed: i64 = s::SEED;
        normal_drag_coefficient: f64 = c::NORMAL_DRAG_COEFFICIENT;
        tangential_drag_coefficient: f64 = c::TANGENTIAL_DRAG_COEFFICIENT;
        added_mass_coefficient: f64 = c::ADDED_MASS_COEFFICIENT;
        min_damping_ratio: f64 = u::MIN_DAMPING_RATIO;
        disturbances_nm: Vec<f64> = u::DISTURBANCES_NM;
        include_max_margin: bool = u::INCLUDE_MAX_MARGIN;
        particles: i64 = u::PARTICLES;
        iterations: i64 = u::ITERATIONS;
        polish_iterations: i64 = u::POLISH_ITERATIONS;
        seed: i64 = u::SEED;
        roll: bool = u::ROLL;
        roll_kp_range: Vec<f64> = u::ROLL_KP_RANGE;
        roll_kd_range: Vec<f64> = u::ROLL_KD_RANGE;
        roll_ki_range: Vec<f64> = u::ROLL_KI_RANGE;
        roll_disturbances_nm: Vec<f64> = u::ROLL_DISTURBANCES_NM;
        roll_loop_stable: bool = u::ROLL_LOOP_STABLE;
        roll_particles: i64 = u::ROLL_PARTICLES;
        roll_iterations: i64 = u::ROLL_ITERATIONS;
        roll_polish_iterations: i64 = u::ROLL_POLISH_ITERATIONS;
        step_start_s: f64 = sd::START_S;
        force_step_start_s: f64 = sf::START_S;
    }
}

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
    #[serde(default, deserialize_with = "table")]
    pub requirements: super::requirements::RequirementsFile,
}

/// `[[sea_state]]`: an irregular sea at the ship (MODEL.md section 10).
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SeaStateFile {
    pub name: String,
    pub significant_height_m: f64,
    pub peak_period_s: f64,
    #[serde(default)]
    pub gamma: GammaFile,
    #[serde(default = "d::heading_deg")]
    pub heading_deg: f64,
    #[serde(default = "d::components")]
    pub components: i64,
    #[serde(default = "d::sea_seed")]
    pub seed: i64,
    #[serde(default)]
    pub amplitudes: AmplitudesFile,
    /// Rows `[omega_radps, gain]`, read as any-length arrays so a short row is named.
    #[serde(default)]
    pub rao: Option<Vec<Vec<f64>>>,
}

/// `[[sea_state]] gamma`: the peak factor as a number, or a rule's name (`"dnv"`), checked
/// when the sea state is converted.
#[derive(Debug, Clone, PartialEq)]
pub enum GammaFile {
    Number(f64),
    Rule(String),
}

impl Default for GammaFile {
    fn default() -> Self {
        GammaFile::Number(keys::sea_state::GAMMA.real_default())
    }
}

impl<'de> Deserialize<'de> for GammaFile {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct Either;
        impl serde::de::Visitor<'_> for Either {
            type Value = GammaFile;
            fn expecting(&self, out: &mut std::fmt::Formatter) -> std::fmt::Result {
                out.write_str("a number (the peak factor) or \"dnv\"")
            }
            fn visit_f64<E>(self, v: f64) -> Result<GammaFile, E> {
                Ok(GammaFile::Number(v))
            }
            fn visit_i64<E>(self, v: i64) -> Result<GammaFile, E> {
                Ok(GammaFile::Number(v as f64))
            }
            fn visit_u64<E>(self, v: u64) -> Result<GammaFile, E> {
                Ok(GammaFile::Number(v as f64))
            }
            fn visit_str<E>(self, v: &str) -> Result<GammaFile, E> {
                Ok(GammaFile::Rule(v.to_string()))
            }
        }
        d.deserialize_any(Either)
    }
}

/// `[[sea_state]] amplitudes`.
#[derive(Debug, Clone, Copy, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum AmplitudesFile {
    #[default]
    Deterministic,
    Random,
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
    #[serde(default = "d::normal_drag_coefficient")]
    pub normal_drag_coefficient: f64,
    #[serde(default = "d::tangential_drag_coefficient")]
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
    #[serde(default = "d::added_mass_coefficient")]
    pub added_mass_coefficient: f64,
    /// B, N·s; or `axial_damping_ratio` (not both).
    #[serde(default)]
    pub axial_damping_ns: Option<f64>,
    #[serde(default)]
    pub axial_damping_ratio: Option<f64>,
}

/// Default damping ratio of one segment's axial mode (MODEL.md section 10).
pub const DEFAULT_AXIAL_DAMPING_RATIO: f64 = keys::cable::AXIAL_DAMPING_RATIO.real_default();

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
    #[serde(default = "d::cg_x_m")]
    pub cg_x_m: f64,
    #[serde(default = "d::cg_z_m")]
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
    #[serde(default = "d::cg_y_m")]
    pub cg_y_m: f64,
}

#[derive(Debug, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct WaterFile {
    pub density_kgpm3: f64,
    pub kinematic_viscosity_m2ps: f64,
}

impl Default for WaterFile {
    fn default() -> Self {
        Self {
            density_kgpm3: DEFAULT_DENSITY_KGPM3,
            kinematic_viscosity_m2ps: keys::water::KINEMATIC_VISCOSITY_M2PS.real_default(),
        }
    }
}

/// Sea water, kg/m³.
pub const DEFAULT_DENSITY_KGPM3: f64 = keys::water::DENSITY_KGPM3.real_default();

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TowFile {
    pub speed_mps: f64,
    pub force_forward_n: f64,
    pub force_up_n: f64,
    #[serde(default = "d::point_x_m")]
    pub point_x_m: f64,
    pub point_height_m: f64,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ElevatorsFile {
    #[serde(default = "d::count")]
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
    #[serde(default = "d::lateral_offset_m")]
    pub lateral_offset_m: f64,
}

/// `[fins]`: the vertical tail fins (MODEL.md section 11); each unset key takes its default
/// from `[elevators]`.
#[derive(Debug, Default, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct FinsFile {
    /// s_v, total area of the fins, m² (default twice `elevators.area_m2`).
    pub area_m2: Option<f64>,
    /// l_v, the fins' centre aft of CB, m (default `elevators.lever_arm_m`).
    pub lever_arm_m: Option<f64>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ControllerFile {
    pub kp: f64,
    pub kd: f64,
    pub ki: f64,
    #[serde(default = "d::anti_windup")]
    pub anti_windup: bool,
    /// The roll PID of MODEL.md section 11 (0: the paper's, no roll control).
    #[serde(default = "d::roll_kp")]
    pub roll_kp: f64,
    #[serde(default = "d::roll_kd")]
    pub roll_kd: f64,
    #[serde(default = "d::roll_ki")]
    pub roll_ki: f64,
}

#[derive(Debug, Default, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct ActuatorFile {
    pub time_constant_s: Option<f64>,
    pub rate_limit_degps: Option<f64>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PlacementFile {
    /// Unset: `requirements.margin_nm` (its alias), else the key's default.
    #[serde(default)]
    pub required_margin_nm: Option<f64>,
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
    #[serde(default = "d::margin_tolerance_nm")]
    pub margin_tolerance_nm: f64,
    /// δ_a,res, deflection each elevator keeps for roll control, deg (MODEL.md section 11).
    #[serde(default = "d::roll_reserve_deg")]
    pub roll_reserve_deg: f64,
}

/// Default second-stage tolerance on the worst-case margin, N·m.
pub const DEFAULT_MARGIN_TOLERANCE_NM: f64 = keys::placement::MARGIN_TOLERANCE_NM.real_default();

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
    #[serde(default = "d::pitch_target_deg")]
    pub pitch_target_deg: f64,
    #[serde(default = "d::disturbance_nm")]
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
#[serde(default, deny_unknown_fields)]
pub struct SimulationFile {
    pub dt_s: f64,
    pub horizon_s: f64,
    pub band_deg: f64,
}

impl Default for SimulationFile {
    fn default() -> Self {
        Self {
            dt_s: DEFAULT_DT_S,
            horizon_s: DEFAULT_HORIZON_S,
            band_deg: DEFAULT_BAND_DEG,
        }
    }
}

/// Default RK4 step, s.
pub const DEFAULT_DT_S: f64 = keys::simulation::DT_S.real_default();
/// Default scenario horizon, s.
pub const DEFAULT_HORIZON_S: f64 = keys::simulation::HORIZON_S.real_default();
/// Default settling band, deg.
pub const DEFAULT_BAND_DEG: f64 = keys::simulation::BAND_DEG.real_default();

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
    #[serde(default = "d::step_start_s")]
    pub start_s: f64,
}

/// A side-force step of a 6-DOF scenario (body-axis Y, to starboard).
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ForceStepFile {
    pub force_n: f64,
    #[serde(default = "d::force_step_start_s")]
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
    #[serde(default)]
    pub seeds: Option<i64>,
    #[serde(default)]
    pub cable_model: Option<crate::model::CableModel>,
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

/// Default number of cable segments of a cable run (and of the sea objective's).
pub const DEFAULT_SEGMENTS: i64 = keys::scenario::SEGMENTS.int_default();
/// Default warm-up of a cable run before its statistics start, s.
pub const DEFAULT_WARMUP_S: f64 = keys::scenario::WARMUP_S.real_default();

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
    #[serde(default = "d::min_damping_ratio")]
    pub min_damping_ratio: f64,
    #[serde(default = "d::disturbances_nm")]
    pub disturbances_nm: Vec<f64>,
    #[serde(default = "d::include_max_margin")]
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
    #[serde(default = "d::particles")]
    pub particles: i64,
    #[serde(default = "d::iterations")]
    pub iterations: i64,
    #[serde(default = "d::polish_iterations")]
    pub polish_iterations: i64,
    #[serde(default = "d::seed")]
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
    #[serde(default)]
    pub sea_evaluation: Option<crate::model::SeaEvaluation>,
    #[serde(default)]
    pub sea_seeds: Option<i64>,
    #[serde(default)]
    pub max_saturated_fraction: Option<f64>,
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
pub const DEFAULT_MAX_SETTLING_S: f64 = keys::tuning::MAX_SETTLING_S.real_default();
/// Default record length of the sea objective's time-domain check, s.
pub const DEFAULT_CHECK_HORIZON_S: f64 = keys::tuning::CHECK_HORIZON_S.real_default();
/// Default warm-up of the sea objective's time-domain check, s.
pub const DEFAULT_CHECK_WARMUP_S: f64 = keys::tuning::CHECK_WARMUP_S.real_default();
