//! Validation of `[tuning]`: gain bounds, constraints, the robust scenario set and the sea
//! objective's set (MODEL.md section 10).

use super::NamedPoint;
use super::bounds::Num;
use super::cable_run::{CableContext, names_sea_state, spans_depth};
use super::checker::Checker;
use super::file::{
    DEFAULT_CHECK_HORIZON_S, DEFAULT_CHECK_WARMUP_S, DEFAULT_MAX_SETTLING_S, DEFAULT_SEGMENTS,
    ModeFile, ObjectiveFile, TuningFile,
};
use super::keys::{Key, tuning as K};
use super::validate::validate_actuator;
use crate::model::*;
use crate::units::deg_to_rad;

/// `[tuning]`, checked; `cables` gives the sea states and `[cable]` the sea objective needs.
pub(super) fn validate_tuning(
    c: &mut Checker,
    t: &TuningFile,
    envelope: &[OperatingCondition],
    points: &[NamedPoint],
    sim: &SimulationDefaults,
    cables: &CableContext,
) -> TuningSpec {
    let [kp, kd, ki] = gain_box(
        c,
        &PITCH_KEYS,
        &own_path,
        [&t.kp_range, &t.kd_range, &t.ki_range],
        "runs start from trim, which needs K_i > 0",
    );
    let min_damping_ratio = c.key(&K::MIN_DAMPING_RATIO, t.min_damping_ratio);
    load_steps(c, &PITCH_KEYS, &own_path, &t.disturbances_nm, "disturbance");
    for (i, name) in t.points.iter().enumerate() {
        if !points.iter().any(|p| &p.name == name) {
            c.fail(
                format!("tuning.points[{i}]"),
                format!("{name:?}"),
                "names no [[point]]",
            );
        }
    }
    for (i, name) in t.conditions.iter().enumerate() {
        if !envelope.iter().any(|k| &k.name == name) {
            c.fail(
                format!("tuning.conditions[{i}]"),
                format!("{name:?}"),
                "names no [[envelope]] condition",
            );
        }
    }
    if !t.include_max_margin && t.points.is_empty() {
        c.fail(
            "tuning.points",
            "[]",
            "no design to tune for (set include_max_margin or name points)",
        );
    }
    let actuators = if t.actuator.is_empty() {
        vec![ActuatorVariant {
            name: "ideal".into(),
            actuator: Actuator::default(),
        }]
    } else {
        t.actuator
            .iter()
            .enumerate()
            .map(|(i, a)| {
                let key = super::checker::entry_key("tuning.actuator", i, &a.name);
                let file = super::file::ActuatorFile {
                    time_constant_s: a.time_constant_s,
                    rate_limit_degps: a.rate_limit_degps,
                };
                let actuator = validate_actuator(c, &key, &file);
                if actuator.rate_limit.is_some() && actuator.time_constant.is_none() {
                    c.fail(
                        format!("{key}.rate_limit_degps"),
                        super::bounds::Num(a.rate_limit_degps.unwrap_or_default()),
                        "needs time_constant_s",
                    );
                }
                ActuatorVariant {
                    name: a.name.clone(),
                    actuator,
                }
            })
            .collect()
    };
    let horizon = t.horizon_s.map_or(sim.horizon, |h| c.key(&K::HORIZON_S, h));
    c.whole_steps(K::HORIZON_S.path, horizon, sim.dt);
    let conditions = if t.conditions.is_empty() {
        vec![envelope[0].name.clone()]
    } else {
        t.conditions.clone()
    };
    let objective = match t.objective {
        ObjectiveFile::Settling => Objective::Settling,
        ObjectiveFile::Sea => Objective::Sea,
    };
    let sea = validate_sea(
        c,
        t,
        objective,
        &SeaContext {
            conditions: &conditions,
            envelope,
            cables,
            horizon,
            dt: sim.dt,
        },
    );
    let mode = match t.mode {
        ModeFile::Held => TranslationMode::Held,
        ModeFile::Heave => TranslationMode::Heave,
        ModeFile::Free => TranslationMode::Free,
        m @ (ModeFile::Cable | ModeFile::SixDof) => {
            c.fail(
                "tuning.mode",
                if matches!(m, ModeFile::Cable) {
                    "\"cable\""
                } else {
                    "\"6dof\""
                },
                "tuning runs the constant-tow-force modes only (held, heave, free)",
            );
            TranslationMode::Free
        }
    };
    let band = t
        .band_deg
        .map_or(sim.band, |x| c.key(&K::BAND_DEG, x).to_radians());
    let swarm = swarm(
        c,
        &PITCH_KEYS,
        &own_path,
        [t.particles, t.iterations, t.polish_iterations],
    );
    TuningSpec {
        kp,
        kd,
        ki,
        min_damping_ratio,
        disturbances: t.disturbances_nm.clone(),
        include_max_margin: t.include_max_margin,
        points: t.points.clone(),
        conditions,
        actuators,
        mode,
        horizon,
        band,
        particles: swarm.particles,
        iterations: swarm.iterations,
        polish_iterations: swarm.polish_iterations,
        seed: c.int_key(&K::SEED, t.seed) as u64,
        roll: super::tuning_roll::validate_roll(c, t, min_damping_ratio),
        objective,
        sea,
    }
}

/// The declarations of one loop's search keys: its gain box, load steps and swarm.
pub(super) struct LoopKeys {
    pub gains: [&'static Key; 3],
    pub steps: &'static Key,
    pub swarm: [&'static Key; 3],
}

/// The pitch loop's search keys: `tuning.kp_range`, `tuning.particles`, …
pub(super) const PITCH_KEYS: LoopKeys = LoopKeys {
    gains: [&K::KP_RANGE, &K::KD_RANGE, &K::KI_RANGE],
    steps: &K::DISTURBANCES_NM,
    swarm: [&K::PARTICLES, &K::ITERATIONS, &K::POLISH_ITERATIONS],
};

/// The roll loop's: `tuning.roll_kp_range`, `tuning.roll_particles`, …
pub(super) const ROLL_KEYS: LoopKeys = LoopKeys {
    gains: [&K::ROLL_KP_RANGE, &K::ROLL_KD_RANGE, &K::ROLL_KI_RANGE],
    steps: &K::ROLL_DISTURBANCES_NM,
    swarm: [
        &K::ROLL_PARTICLES,
        &K::ROLL_ITERATIONS,
        &K::ROLL_POLISH_ITERATIONS,
    ],
};

/// Names a key in messages: the path it was given under (its own, or another spelling of it,
/// such as `[tuning.roll]`'s `tuning.roll.kp_range`).
pub(super) type Spelling<'a> = &'a dyn Fn(&Key) -> String;

/// A key named by its own path.
pub(super) fn own_path(k: &Key) -> String {
    k.path.to_string()
}

/// One loop's gain box (K_p, K_d, K_i): each within the gain bounds with a positive width,
/// K_i's lower end > 0 (`ki_positive` says why).
pub(super) fn gain_box(
    c: &mut Checker,
    keys: &LoopKeys,
    at: Spelling,
    ranges: [&[f64]; 3],
    ki_positive: &str,
) -> [Interval; 3] {
    let [kp, kd, ki] = ranges;
    let [kp_key, kd_key, ki_key] = keys.gains;
    [
        gain_range(c, kp_key, &at(kp_key), kp, None),
        gain_range(c, kd_key, &at(kd_key), kd, None),
        gain_range(c, ki_key, &at(ki_key), ki, Some(ki_positive)),
    ]
}

/// One loop's load steps: at least one (a `what` each), each within the moment bounds.
pub(super) fn load_steps(
    c: &mut Checker,
    keys: &LoopKeys,
    at: Spelling,
    steps: &[f64],
    what: &str,
) {
    let path = at(keys.steps);
    if steps.is_empty() {
        c.fail(&path, "[]", &format!("must list at least one {what}"));
    }
    for (i, &m) in steps.iter().enumerate() {
        c.bounded(&format!("{path}[{i}]"), m, keys.steps.bound());
    }
}

/// One loop's swarm: particles, iterations and Nelder–Mead polish iterations.
pub(super) struct Swarm {
    pub particles: usize,
    pub iterations: u64,
    pub polish_iterations: u64,
}

/// One loop's swarm keys (particles, iterations, polish iterations, given in that order),
/// checked.
pub(super) fn swarm(c: &mut Checker, keys: &LoopKeys, at: Spelling, given: [i64; 3]) -> Swarm {
    let [particles, iterations, polish] = given;
    let [p, i, n] = keys.swarm;
    let mut integer = |k: &Key, v| c.integer(&at(k), v, k.int_range());
    Swarm {
        particles: integer(p, particles) as usize,
        iterations: integer(i, iterations) as u64,
        polish_iterations: integer(n, polish) as u64,
    }
}

/// A gain range given at `path` (the key `key`'s own or another spelling): [lo, hi] within
/// the gain bounds with a positive width; with `positive_lo` (why) its lower end must be > 0.
fn gain_range(
    c: &mut Checker,
    key: &Key,
    path: &str,
    r: &[f64],
    positive_lo: Option<&str>,
) -> Interval {
    let i = c.interval(path, r, key.bound());
    let key = path;
    if let Some(why) = positive_lo
        && i.lo.is_finite()
        && i.lo <= 0.0
    {
        c.fail(
            format!("{key}[0]"),
            Num(i.lo),
            &format!("must be > 0 ({why})"),
        );
    }
    if i.lo.is_finite() && i.hi.is_finite() && i.lo == i.hi {
        c.fail(
            key,
            format!("[{}, {}]", Num(i.lo), Num(i.hi)),
            "must have a positive width",
        );
    }
    i
}

/// What the sea objective's keys are checked against.
struct SeaContext<'a> {
    /// The tuning conditions (`TuningSpec::conditions`).
    conditions: &'a [String],
    envelope: &'a [OperatingCondition],
    cables: &'a CableContext<'a>,
    /// The tuning horizon and the simulation step, s.
    horizon: f64,
    dt: f64,
}

/// Why a problem has no sea objective set.
enum NoSeaSet {
    SeaStates,
    Stiffness,
    /// The tuning condition of this name has no cable length.
    Length(String),
}

impl NoSeaSet {
    /// Why `objective = "sea"` is refused.
    fn needs(&self) -> String {
        match self {
            NoSeaSet::SeaStates => {
                "needs at least one [[sea_state]]: the sea objective judges the gains in them"
                    .into()
            }
            NoSeaSet::Stiffness => "needs [cable] axial_stiffness_n (EA, N): the sea objective \
                                    tows on the elastic cable (MODEL.md section 10)"
                .into(),
            NoSeaSet::Length(name) => format!(
                "needs cable_length_m here or length_m in [cable]: condition {name:?} gives no \
                 cable length"
            ),
        }
    }
}

/// The sea objective's keys, checked (MODEL.md section 10): `None` when the problem cannot
/// build its set ([`NoSeaSet`]); then `objective = "sea"` is an error naming it, and the
/// settling objective ignores the sea keys (their values are still range-checked). Defaults
/// are checked only when the set is built.
fn validate_sea(
    c: &mut Checker,
    t: &TuningFile,
    objective: Objective,
    ctx: &SeaContext,
) -> Option<SeaTuningSpec> {
    let seas = ctx.cables.sea_states;
    let sea_states = match &t.sea_states {
        None => seas.iter().map(|s| s.name.clone()).collect(),
        Some(names) => {
            if names.is_empty() {
                c.fail(
                    "tuning.sea_states",
                    "[]",
                    "must name at least one [[sea_state]] (unset: every one)",
                );
            }
            for (i, name) in names.iter().enumerate() {
                // With no sea states at all there is no sea set: the names are ignored then
                // (or refused through `objective = "sea"`).
                if !seas.is_empty() {
                    names_sea_state(c, &format!("tuning.sea_states[{i}]"), name, seas);
                }
                if names[..i].contains(name) {
                    c.fail(
                        format!("tuning.sea_states[{i}]"),
                        format!("{name:?}"),
                        "is named twice",
                    );
                }
            }
            names.clone()
        }
    };
    let lengths = cable_lengths(c, t.cable_length_m, ctx);
    let missing = if seas.is_empty() {
        Some(NoSeaSet::SeaStates)
    } else if ctx
        .cables
        .cable
        .is_none_or(|f| f.axial_stiffness_n.is_none())
    {
        Some(NoSeaSet::Stiffness)
    } else {
        ctx.conditions
            .iter()
            .zip(&lengths)
            .find(|(_, l)| l.is_none())
            .map(|(name, _)| NoSeaSet::Length(name.clone()))
    };
    match (&missing, objective) {
        (Some(m), Objective::Sea) => c.fail("tuning.objective", "\"sea\"", &m.needs()),
        // Without a sea set the settling objective ignores the sea keys (a problem file can
        // keep its [tuning] while its sea states or cable are taken out).
        (Some(_), Objective::Settling) | (None, _) => {}
    }
    // A default is checked only where it is used: when the set is built.
    let check = |given: bool| given || missing.is_none();
    let hint = |given: bool, default: &str| {
        if given {
            String::new()
        } else {
            format!(" (default {default})")
        }
    };
    let segments = c.int_key(&K::SEGMENTS, t.segments.unwrap_or(DEFAULT_SEGMENTS)) as usize;
    let max_settling = t.max_settling_s.unwrap_or(DEFAULT_MAX_SETTLING_S);
    if check(t.max_settling_s.is_some()) {
        let h = ctx.horizon;
        c.check(
            K::MAX_SETTLING_S.path,
            max_settling,
            |s| s > 0.0 && (s <= h || h.is_nan()),
            &format!(
                "must be in (0, the tuning horizon = {} s]: the steps must settle within the runs{}",
                Num(h),
                hint(
                    t.max_settling_s.is_some(),
                    "5 s; set max_settling_s or a longer horizon_s"
                )
            ),
        );
    }
    let max_elevator_rate_rms = t
        .max_elevator_rate_rms_degps
        .map(|r| deg_to_rad(c.key(&K::MAX_ELEVATOR_RATE_RMS_DEGPS, r)));
    let rate_limit_sigmas = t.rate_limit_sigmas.map(|k| {
        c.check(
            K::RATE_LIMIT_SIGMAS.path,
            k,
            |k| K::RATE_LIMIT_SIGMAS.bound().contains(k),
            &format!(
                "must be in {}: the rate-limited actuators' limit over the RMS elevator rate",
                K::RATE_LIMIT_SIGMAS.bound()
            ),
        )
    });
    let check_horizon = t.check_horizon_s.unwrap_or(DEFAULT_CHECK_HORIZON_S);
    if check(t.check_horizon_s.is_some()) {
        c.key(&K::CHECK_HORIZON_S, check_horizon);
        c.whole_steps(K::CHECK_HORIZON_S.path, check_horizon, ctx.dt);
    }
    let check_warmup = t.check_warmup_s.unwrap_or(DEFAULT_CHECK_WARMUP_S);
    if check(t.check_warmup_s.is_some()) {
        c.check(
            K::CHECK_WARMUP_S.path,
            check_warmup,
            |w| w >= 0.0 && (w < check_horizon || check_horizon.is_nan()),
            &format!(
                "must be in [0, check_horizon_s = {} s): the check's statistics start after the \
                 warm-up{}",
                Num(check_horizon),
                hint(
                    t.check_warmup_s.is_some(),
                    "60 s; set check_warmup_s or a longer check_horizon_s"
                )
            ),
        );
    }
    missing.is_none().then(|| SeaTuningSpec {
        sea_states,
        cable_lengths: lengths.into_iter().flatten().collect(),
        segments,
        max_settling,
        max_elevator_rate_rms,
        rate_limit_sigmas,
        check_horizon,
        check_warmup,
        evaluation: t.sea_evaluation.unwrap_or_default(),
        seeds: c.int_key(
            &K::SEA_SEEDS,
            t.sea_seeds.unwrap_or(K::SEA_SEEDS.int_default()),
        ) as usize,
        max_saturated_fraction: c.key(
            &K::MAX_SATURATED_FRACTION,
            t.max_saturated_fraction
                .unwrap_or(K::MAX_SATURATED_FRACTION.real_default()),
        ),
    })
}

/// The cable out at each tuning condition: `cable_length_m` for all (checked like a cable
/// run's), else the condition's own cable, else `[cable] length_m`; `None` where none is given.
fn cable_lengths(c: &mut Checker, given: Option<f64>, ctx: &SeaContext) -> Vec<Option<f64>> {
    let file = ctx.cables.cable;
    // An unknown condition is an error of tuning.conditions already: NaN, not a missing length.
    let conditions: Vec<Option<&OperatingCondition>> = ctx
        .conditions
        .iter()
        .map(|n| ctx.envelope.iter().find(|k| &k.name == n))
        .collect();
    let Some(l) = given else {
        return conditions
            .iter()
            .map(|k| match k {
                Some(k) => k
                    .cable
                    .as_ref()
                    .map(|x| x.length)
                    .or(file.and_then(|f| f.length_m)),
                None => Some(f64::NAN),
            })
            .collect();
    };
    let at = K::CABLE_LENGTH_M.path;
    let l = c.key(&K::CABLE_LENGTH_M, l);
    if let Some(max) = file.and_then(|f| f.max_length_m) {
        super::cable::within_winch(c, at, l, max);
    }
    // A condition towing at a given depth: the cable must at least span it.
    for k in conditions.iter().flatten() {
        spans_depth(c, at, l, k);
    }
    vec![Some(l); conditions.len()]
}
