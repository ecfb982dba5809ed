//! `[requirements]`, parsed and checked into [`Requirements`] (SI, radians): each key inside its
//! bound, and each with what it is judged on — the tuning set, its sea set, the roll steps, the
//! cable. A requirement the problem cannot evaluate is bad input naming the key and what is
//! missing, not a verdict.

use serde::Deserialize;

use super::bounds::Num;
use super::checker::Checker;
use super::file::CableFile;
use super::keys::requirements as K;
use crate::model::{Requirements, SeaStateLimit, TuningSpec};
use crate::sea::SeaState;
use crate::units::deg_to_rad;

/// `[requirements]` as written (every key optional).
#[derive(Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RequirementsFile {
    pub margin_nm: Option<f64>,
    pub settling_s: Option<f64>,
    pub pitch_rms_deg: Option<PitchRmsKey>,
    pub seeds: Option<i64>,
    pub peak_pitch_deg: Option<f64>,
    pub elevator_rate_rms_degps: Option<f64>,
    pub heel_deg: Option<f64>,
    pub heading_stable: Option<bool>,
    pub cable_safety_factor: Option<f64>,
    pub design_depth_m: Option<f64>,
    pub max_cable_m: Option<f64>,
}

/// `pitch_rms_deg`: one number for every sea state of the sea set, or a table of them by
/// `[[sea_state]]` name (in the order the TOML deserialiser gives).
#[derive(Debug, Clone, PartialEq)]
pub enum PitchRmsKey {
    All(f64),
    PerSeaState(Vec<(String, f64)>),
}

impl<'de> Deserialize<'de> for PitchRmsKey {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct Either;
        impl<'de> serde::de::Visitor<'de> for Either {
            type Value = PitchRmsKey;
            fn expecting(&self, out: &mut std::fmt::Formatter) -> std::fmt::Result {
                out.write_str("a number of degrees or a table of them by sea-state name")
            }
            fn visit_f64<E>(self, v: f64) -> Result<PitchRmsKey, E> {
                Ok(PitchRmsKey::All(v))
            }
            fn visit_i64<E>(self, v: i64) -> Result<PitchRmsKey, E> {
                Ok(PitchRmsKey::All(v as f64))
            }
            fn visit_u64<E>(self, v: u64) -> Result<PitchRmsKey, E> {
                Ok(PitchRmsKey::All(v as f64))
            }
            fn visit_map<A: serde::de::MapAccess<'de>>(
                self,
                mut m: A,
            ) -> Result<PitchRmsKey, A::Error> {
                let mut limits = Vec::new();
                while let Some(entry) = m.next_entry::<String, f64>()? {
                    limits.push(entry);
                }
                Ok(PitchRmsKey::PerSeaState(limits))
            }
        }
        d.deserialize_any(Either)
    }
}

/// What the requirements are checked against.
pub(super) struct Context<'a> {
    /// `[tuning]`, checked.
    pub tuning: Option<&'a TuningSpec>,
    /// `[cable]` as written.
    pub cable: Option<&'a CableFile>,
    /// Every `[[sea_state]]`.
    pub sea_states: &'a [SeaState],
    /// `elevators.lateral_offset_m` as written.
    pub lateral_offset: f64,
    /// `placement.required_margin_nm` as written (the alias of `margin_nm`).
    pub placement_margin: Option<f64>,
}

/// `[requirements]`, checked and converted. `margin` is `margin_nm` or its alias
/// `placement.required_margin_nm` (the caller sets the placement's from it).
pub(super) fn validate_requirements(
    c: &mut Checker,
    r: &RequirementsFile,
    ctx: &Context,
) -> Requirements {
    let sea_missing = sea_set_missing(ctx);
    let sea_need = |c: &mut Checker, k: &super::keys::Key, v: &dyn std::fmt::Display| {
        if let Some(why) = &sea_missing {
            c.fail(k.path, v, why);
        }
    };
    let angle =
        |c: &mut Checker, k: &super::keys::Key, v: Option<f64>| c.opt_key(k, v).map(deg_to_rad);

    let settling = c.opt_key(&K::SETTLING_S, r.settling_s);
    if let (Some(s), None) = (settling, ctx.tuning) {
        c.fail(
            K::SETTLING_S.path,
            Num(s),
            "needs a [tuning] table: it is the worst step settling time over the tuning set",
        );
    }
    let pitch_rms = pitch_rms(c, r.pitch_rms_deg.as_ref(), ctx, sea_missing.as_deref());
    let peak_pitch = angle(c, &K::PEAK_PITCH_DEG, r.peak_pitch_deg);
    if let Some(v) = r.peak_pitch_deg {
        sea_need(c, &K::PEAK_PITCH_DEG, &Num(v));
    }
    let elevator_rate_rms = c
        .opt_key(&K::ELEVATOR_RATE_RMS_DEGPS, r.elevator_rate_rms_degps)
        .map(deg_to_rad);
    if let Some(v) = r.elevator_rate_rms_degps {
        sea_need(c, &K::ELEVATOR_RATE_RMS_DEGPS, &Num(v));
    }
    let seeds = c.int_key(&K::SEEDS, r.seeds.unwrap_or(K::SEEDS.int_default())) as usize;

    let heel = angle(c, &K::HEEL_DEG, r.heel_deg);
    if let Some(v) = r.heel_deg {
        if ctx.tuning.is_none() {
            c.fail(
                K::HEEL_DEG.path,
                Num(v),
                "needs a [tuning] table: the heel is judged after its roll steps \
                 (roll_disturbances_nm)",
            );
        }
        if ctx.lateral_offset <= 0.0 || ctx.lateral_offset.is_nan() {
            c.fail(
                K::HEEL_DEG.path,
                Num(v),
                "needs elevators.lateral_offset_m > 0: elevators on the centreline cannot \
                 hold a heel",
            );
        }
    }

    let cable_safety_factor = c.opt_key(&K::CABLE_SAFETY_FACTOR, r.cable_safety_factor);
    if let Some(v) = r.cable_safety_factor {
        let why = match ctx.cable {
            None => Some("needs a [cable] table with breaking_load_n"),
            Some(f) if f.breaking_load_n.is_none() => Some(
                "needs cable.breaking_load_n: the factor is the breaking load over the largest \
                 top tension",
            ),
            Some(_) => None,
        };
        if let Some(why) = why {
            c.fail(K::CABLE_SAFETY_FACTOR.path, Num(v), why);
        }
    }
    let (design_depth, max_cable) = depth_and_cable(c, r, ctx);

    Requirements {
        margin: margin(c, r.margin_nm, ctx.placement_margin),
        settling,
        pitch_rms,
        seeds,
        peak_pitch,
        heel,
        heading_stable: r.heading_stable,
        elevator_rate_rms,
        cable_safety_factor,
        design_depth,
        max_cable,
    }
}

/// `margin_nm` or its alias `placement.required_margin_nm` (checked with the placement); both
/// with different values are refused, naming both.
fn margin(c: &mut Checker, given: Option<f64>, alias: Option<f64>) -> Option<f64> {
    let given = c.opt_key(&K::MARGIN_NM, given);
    match (given, alias) {
        (Some(m), Some(a)) => {
            if m.is_finite() && a.is_finite() && m != a {
                c.fail(
                    K::MARGIN_NM.path,
                    Num(m),
                    &format!(
                        "differs from its alias placement.required_margin_nm = {}: give one \
                         of the two",
                        Num(a)
                    ),
                );
            }
            Some(m)
        }
        (m, a) => m.or(a),
    }
}

/// Why the sea requirements cannot be judged: the tuning set's sea runs need a `[tuning]`,
/// `[[sea_state]]`s (`tuning.sea_states`), `[cable]` with `axial_stiffness_n` and a cable length
/// at every tuning condition (the sea objective's set, [`TuningSpec::sea`]). `None`: they can.
fn sea_set_missing(ctx: &Context) -> Option<String> {
    const JUDGED: &str = "it is judged on nonlinear cable runs at the tuning conditions";
    let Some(tuning) = ctx.tuning else {
        return Some(format!(
            "needs a [tuning] table with a sea set (tuning.sea_states): {JUDGED}"
        ));
    };
    if ctx.sea_states.is_empty() {
        return Some(format!(
            "needs at least one [[sea_state]] (tuning.sea_states): {JUDGED} in the tuning set's \
             sea states"
        ));
    }
    if ctx.cable.is_none_or(|f| f.axial_stiffness_n.is_none()) {
        return Some(format!(
            "needs [cable] with axial_stiffness_n (EA, N): {JUDGED}, on the elastic cable"
        ));
    }
    tuning.sea.is_none().then(|| {
        format!(
            "needs a cable length at every tuning condition (tuning.cable_length_m, the \
             condition's or [cable] length_m): {JUDGED}"
        )
    })
}

/// `pitch_rms_deg`, per sea state of the tuning set's sea set, in its order.
fn pitch_rms(
    c: &mut Checker,
    given: Option<&PitchRmsKey>,
    ctx: &Context,
    sea_missing: Option<&str>,
) -> Vec<SeaStateLimit> {
    let key = K::PITCH_RMS_DEG.path;
    let set: &[String] = ctx
        .tuning
        .and_then(|t| t.sea.as_ref())
        .map_or(&[], |s| &s.sea_states);
    let limit = |sea_state: &String, deg: f64| SeaStateLimit {
        sea_state: sea_state.clone(),
        limit: deg_to_rad(deg),
    };
    match given {
        None => Vec::new(),
        Some(PitchRmsKey::All(v)) => {
            let v = c.key(&K::PITCH_RMS_DEG, *v);
            if let Some(why) = sea_missing {
                c.fail(key, Num(v), why);
            }
            set.iter().map(|s| limit(s, v)).collect()
        }
        Some(PitchRmsKey::PerSeaState(table)) => {
            let shown = || {
                let entries: Vec<String> = table
                    .iter()
                    .map(|(n, v)| format!("{n} = {}", Num(*v)))
                    .collect();
                format!("{{ {} }}", entries.join(", "))
            };
            if table.is_empty() {
                c.fail(
                    key,
                    "{}",
                    "must name at least one sea state (or give one number for all)",
                );
            }
            if let Some(why) = sea_missing {
                c.fail(key, shown(), why);
            }
            for (name, v) in table {
                let at = format!("{key}.{name}");
                c.bounded(&at, *v, K::PITCH_RMS_DEG.bound());
                if sea_missing.is_none() && !set.contains(name) {
                    let why = if ctx.sea_states.iter().any(|s| &s.name == name) {
                        "is not in tuning.sea_states: the sea runs are in those only"
                    } else {
                        "names no [[sea_state]] of tuning.sea_states"
                    };
                    c.fail(&at, Num(*v), &format!("{why} ({set:?})"));
                }
            }
            set.iter()
                .filter_map(|s| {
                    table
                        .iter()
                        .find(|(n, _)| n == s)
                        .map(|(_, v)| limit(s, *v))
                })
                .collect()
        }
    }
}

/// `design_depth_m` with `max_cable_m`: both or neither, on a `[cable]`.
fn depth_and_cable(
    c: &mut Checker,
    r: &RequirementsFile,
    ctx: &Context,
) -> (Option<f64>, Option<f64>) {
    let depth = c.opt_key(&K::DESIGN_DEPTH_M, r.design_depth_m);
    let cable = c.opt_key(&K::MAX_CABLE_M, r.max_cable_m);
    match (depth, cable) {
        (Some(d), None) => c.fail(
            K::MAX_CABLE_M.path,
            "unset",
            &format!(
                "must be given with design_depth_m = {}: the cable reaching it may need",
                Num(d)
            ),
        ),
        (None, Some(l)) => c.fail(
            K::DESIGN_DEPTH_M.path,
            "unset",
            &format!(
                "must be given with max_cable_m = {}: the depth that cable must reach",
                Num(l)
            ),
        ),
        (Some(d), Some(l)) => {
            if ctx.cable.is_none() {
                c.fail(
                    K::DESIGN_DEPTH_M.path,
                    Num(d),
                    "needs a [cable] table: the depth is reached on the tow cable",
                );
            }
            if d.is_finite() && l.is_finite() && l < d {
                c.fail(
                    K::MAX_CABLE_M.path,
                    Num(l),
                    &format!(
                        "must be at least design_depth_m = {}: a cable reaching a depth is at \
                         least as long",
                        Num(d)
                    ),
                );
            }
        }
        (None, None) => {}
    }
    (depth, cable)
}
