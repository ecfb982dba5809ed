//! The cable-run keys of a `[[scenario]]` (`mode = "cable"`, MODEL.md section 10): the ship's
//! heave (a sea state or a regular heave), the cable out, its segments, the warm-up and the
//! number of sea realisations.

use super::bounds::Num;
use super::checker::Checker;
use super::file::{CableFile, DEFAULT_SEGMENTS, DEFAULT_WARMUP_S, ModeFile, ScenarioFile};
use super::keys::{heave as H, scenario as K};
use crate::model::{CableGiven, CableRunSpec, MotionSpec, OperatingCondition};
use crate::sea::SeaState;

/// What a cable run refers to outside its scenario.
pub(super) struct CableContext<'a> {
    /// `[cable]` as written (present at all).
    pub cable: Option<&'a CableFile>,
    pub sea_states: &'a [SeaState],
}

/// The scenario's cable run, checked: `None` for any other mode (whose cable-run keys are
/// then errors naming them) and when a value is rejected.
pub(super) fn validate_cable_run(
    c: &mut Checker,
    key: &str,
    s: &ScenarioFile,
    ctx: &CableContext,
    horizon: f64,
    condition: &OperatingCondition,
) -> Option<CableRunSpec> {
    if !matches!(s.mode, ModeFile::Cable) {
        only_with_cable_mode(c, key, s);
        return None;
    }
    let before = c.errors.len();
    match ctx.cable {
        None => c.fail(
            format!("{key}.mode"),
            "\"cable\"",
            "needs a [cable] table with axial_stiffness_n (EA, N): the dynamic cable is elastic",
        ),
        Some(f) if f.axial_stiffness_n.is_none() => c.fail(
            format!("{key}.mode"),
            "\"cable\"",
            "needs cable.axial_stiffness_n (EA, N) in [cable]: the dynamic cable is elastic",
        ),
        Some(_) => {}
    }
    let motion = motion(c, key, s, ctx.sea_states);
    // Unset: the condition's own cable (its cable_length_m, or the length its depth_m needs),
    // else [cable] length_m.
    let condition_length = condition.cable.as_ref().map(|k| k.length);
    let cable_length = match (
        s.cable_length_m,
        condition_length.or(ctx.cable.and_then(|f| f.length_m)),
    ) {
        (Some(l), _) => {
            let at = format!("{key}.{}", K::CABLE_LENGTH_M.leaf());
            let l = c.key_at(key, &K::CABLE_LENGTH_M, l);
            if let Some(max) = ctx.cable.and_then(|f| f.max_length_m) {
                super::cable::within_winch(c, &at, l, max);
            }
            spans_depth(c, &at, l, condition);
            l
        }
        (None, Some(l)) => l,
        (None, None) => {
            if ctx.cable.is_some() {
                c.fail(
                    format!("{key}.{}", K::CABLE_LENGTH_M.leaf()),
                    "(none)",
                    "a cable run needs cable_length_m here or length_m in [cable]",
                );
            }
            f64::NAN
        }
    };
    let segments = c.int_key_at(key, &K::SEGMENTS, s.segments.unwrap_or(DEFAULT_SEGMENTS)) as usize;
    let warmup = c.check(
        &format!("{key}.{}", K::WARMUP_S.leaf()),
        s.warmup_s.unwrap_or(DEFAULT_WARMUP_S),
        |w| w >= 0.0 && w < horizon,
        &format!(
            "must be in [0, horizon_s = {} s): statistics start after the warm-up{}",
            Num(horizon),
            if s.warmup_s.is_none() {
                " (default 60 s; set warmup_s or a longer horizon_s)"
            } else {
                ""
            }
        ),
    );
    let seeds = c.int_key_at(key, &K::SEEDS, s.seeds.unwrap_or(K::SEEDS.int_default())) as usize;
    if seeds > 1 && !matches!(motion, MotionSpec::SeaState(_)) {
        c.fail(
            format!("{key}.{}", K::SEEDS.leaf()),
            seeds,
            "needs sea_state: only a sea state's realisations have seeds",
        );
    }
    (c.errors.len() == before).then_some(CableRunSpec {
        motion,
        cable_length,
        segments,
        warmup,
        seeds,
        cable_model: s.cable_model.unwrap_or_default(),
    })
}

/// A cable length `l` at `key` that spans the depth of a condition towing at a given depth.
pub(super) fn spans_depth(c: &mut Checker, key: &str, l: f64, condition: &OperatingCondition) {
    if let Some(k) = &condition.cable
        && matches!(k.given, CableGiven::Depth | CableGiven::LengthAndDepth)
        && l <= k.depth
    {
        c.fail(
            key,
            Num(l),
            &format!(
                "is shorter than the depth it must span: condition {:?} tows at depth_m = {:.3} m \
                 below the ship's tow point",
                condition.name, k.depth
            ),
        );
    }
}

/// `name` at `key` names one of the `[[sea_state]]`s `seas`.
pub(super) fn names_sea_state(c: &mut Checker, key: &str, name: &str, seas: &[SeaState]) {
    if !seas.iter().any(|q| q.name == name) {
        let known: Vec<&str> = seas.iter().map(|q| q.name.as_str()).collect();
        c.fail(
            key,
            format!("{name:?}"),
            &format!(
                "names no [[sea_state]] entry (known: {})",
                if known.is_empty() {
                    "none".to_string()
                } else {
                    known.join(", ")
                }
            ),
        );
    }
}

/// `sea_state = NAME`, `heave = { amplitude_m, period_s }`, or neither (calm water).
fn motion(c: &mut Checker, key: &str, s: &ScenarioFile, seas: &[SeaState]) -> MotionSpec {
    match (&s.sea_state, &s.heave) {
        (Some(_), Some(_)) => {
            c.fail(
                format!("{key}.heave"),
                "{..}",
                "give sea_state or heave, not both",
            );
            MotionSpec::Calm
        }
        (Some(name), None) => {
            names_sea_state(c, &format!("{key}.sea_state"), name, seas);
            MotionSpec::SeaState(name.clone())
        }
        (None, Some(h)) => {
            let at = format!("{key}.heave");
            MotionSpec::Regular {
                amplitude: c.key_at(&at, &H::AMPLITUDE_M, h.amplitude_m),
                period: c.key_at(&at, &H::PERIOD_S, h.period_s),
            }
        }
        (None, None) => MotionSpec::Calm,
    }
}

/// The cable-run keys of a scenario that is not a cable run: each an error naming it.
fn only_with_cable_mode(c: &mut Checker, key: &str, s: &ScenarioFile) {
    let given: [(&str, Option<String>); 7] = [
        ("sea_state", s.sea_state.as_ref().map(|n| format!("{n:?}"))),
        ("heave", s.heave.as_ref().map(|_| "{..}".to_string())),
        (
            K::CABLE_LENGTH_M.leaf(),
            s.cable_length_m.map(|v| Num(v).to_string()),
        ),
        (K::SEGMENTS.leaf(), s.segments.map(|v| v.to_string())),
        (K::WARMUP_S.leaf(), s.warmup_s.map(|v| Num(v).to_string())),
        (K::SEEDS.leaf(), s.seeds.map(|v| v.to_string())),
        (
            K::CABLE_MODEL.leaf(),
            s.cable_model.map(|m| format!("{:?}", m.as_str())),
        ),
    ];
    for (name, value) in given {
        if let Some(v) = value {
            c.fail(
                format!("{key}.{name}"),
                v,
                "is only valid with mode = \"cable\" (a run on the dynamic cable)",
            );
        }
    }
}
