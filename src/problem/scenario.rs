//! Validation of `[[scenario]]` entries: closed-loop runs named in the problem file.

use super::checker::{Checker, entry_key};
use super::file::{InitialFile, ModeFile, ScenarioFile};
use super::keys::{disturbances as D, scenario as K};
use super::validate::validate_actuator;
use crate::model::*;

/// What a scenario inherits from the rest of the problem.
pub(super) struct Context<'a> {
    pub envelope: &'a [OperatingCondition],
    pub controller: &'a Controller,
    pub actuator: &'a Actuator,
    pub simulation: &'a SimulationDefaults,
    pub base: Design,
    pub cables: super::cable_run::CableContext<'a>,
}

/// Scenarios resolved against the envelope and defaults: unset position keys take the
/// problem's design, unset `condition` the first envelope condition, unset `disturbances` the
/// condition's disturbance as a step at t = 0, unset gains and actuator the problem's.
pub(super) fn validate_scenarios(
    c: &mut Checker,
    scenarios: &[ScenarioFile],
    ctx: &Context,
) -> Vec<ScenarioSpec> {
    let mut out = Vec::with_capacity(scenarios.len());
    for (i, s) in scenarios.iter().enumerate() {
        let key = entry_key("scenario", i, &s.name);
        if s.name.trim().is_empty() {
            c.fail(format!("{key}.name"), "\"\"", "must not be empty");
        }
        if scenarios[..i].iter().any(|q| q.name == s.name) {
            c.fail(
                format!("{key}.name"),
                format!("{:?}", s.name),
                "duplicate scenario name",
            );
        }
        let condition = match &s.condition {
            None => ctx.envelope[0].clone(),
            Some(name) => match ctx.envelope.iter().find(|k| &k.name == name) {
                Some(k) => k.clone(),
                None => {
                    c.fail(
                        format!("{key}.condition"),
                        format!("{name:?}"),
                        "names no [[envelope]] condition",
                    );
                    ctx.envelope[0].clone()
                }
            },
        };
        let design = Design {
            r_cx: c.key_at_or(&key, &K::POINT_X_M, s.point_x_m, ctx.base.r_cx),
            x_g: c.key_at_or(&key, &K::CG_X_M, s.cg_x_m, ctx.base.x_g),
            ..ctx.base
        };
        let dt = ctx.simulation.dt;
        let horizon = c.key_at_or(&key, &K::HORIZON_S, s.horizon_s, ctx.simulation.horizon);
        c.whole_steps(&format!("{key}.{}", K::HORIZON_S.leaf()), horizon, dt);
        let disturbances = match &s.disturbances {
            None if condition.disturbance != 0.0 => vec![DisturbanceStep {
                magnitude: condition.disturbance,
                start: 0.0,
            }],
            None => Vec::new(),
            Some(steps) => steps
                .iter()
                .enumerate()
                .map(|(j, d)| {
                    let dk = format!("{key}.disturbances[{j}]");
                    DisturbanceStep {
                        magnitude: c.key_at(&dk, &D::MOMENT_NM, d.moment_nm),
                        start: c.check(
                            &format!("{dk}.{}", D::START_S.leaf()),
                            d.start_s,
                            |t| t >= 0.0 && t < horizon,
                            "must be in [0, horizon_s)",
                        ),
                    }
                })
                .collect(),
        };
        let controller = Controller {
            kp: c.key_at_or(&key, &K::KP, s.kp, ctx.controller.kp),
            kd: c.key_at_or(&key, &K::KD, s.kd, ctx.controller.kd),
            ki: c.key_at_or(&key, &K::KI, s.ki, ctx.controller.ki),
            anti_windup: s.anti_windup.unwrap_or(ctx.controller.anti_windup),
        };
        let actuator = s.actuator.as_ref().map_or_else(
            || ctx.actuator.clone(),
            |a| validate_actuator(c, &format!("{key}.actuator"), a),
        );
        let cable_run =
            super::cable_run::validate_cable_run(c, &key, s, &ctx.cables, horizon, &condition);
        let six_dof = super::six_dof_run::validate_six_dof(c, &key, s, horizon);
        let initial_trim = matches!(s.initial, InitialFile::Trim);
        if initial_trim && controller.ki == 0.0 {
            c.fail(
                format!("{key}.initial"),
                "\"trim\"",
                "needs ki > 0 (the integrator holds the trim elevator angle)",
            );
        }
        let pitch_plane = |mode| ScenarioKind::PitchPlane { mode };
        // A cable or 6-DOF run whose keys were rejected (`None`) stands as a free pitch-plane
        // run: the problem is refused with their errors anyway.
        let kind = match s.mode {
            ModeFile::Held => pitch_plane(TranslationMode::Held),
            ModeFile::Heave => pitch_plane(TranslationMode::Heave),
            ModeFile::Free => pitch_plane(TranslationMode::Free),
            ModeFile::Cable => {
                cable_run.map_or(pitch_plane(TranslationMode::Free), ScenarioKind::Cable)
            }
            ModeFile::SixDof => {
                six_dof.map_or(pitch_plane(TranslationMode::Free), ScenarioKind::SixDof)
            }
        };
        out.push(ScenarioSpec {
            name: s.name.clone(),
            description: s.description.clone().unwrap_or_default(),
            kind,
            design,
            condition,
            disturbances,
            initial_trim,
            horizon,
            dt,
            controller,
            actuator,
            figures: s.figures.clone(),
        });
    }
    out
}
