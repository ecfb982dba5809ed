//! The scenarios a run asks for and what it changes in them: `simulate`'s flags (CLI) and
//! keyword arguments (Python) both come here, so that both run the same set-up.

use crate::dynamics::DisturbanceStep;
use crate::model::{
    LateralStep, MAX_STEPS, ScenarioKind, ScenarioSpec, SixDofSpec, TranslationMode,
};
use crate::problem::Problem;
use crate::problem::bounds::Num;

/// The kind of run an override asks for (`simulate --mode`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ModeOverride {
    /// The pitch plane alone in this mode: a 6-DOF scenario becomes a pitch-plane run.
    PitchPlane(TranslationMode),
    /// Six degrees of freedom (MODEL.md §11): a pitch-plane scenario becomes a 6-DOF run with
    /// the lateral state zero and no lateral steps.
    SixDof,
}

/// Changes to a scenario, SI (the rate limit in rad/s). Unset fields leave the scenario's own.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct ScenarioOverrides {
    pub r_cx: Option<f64>,
    pub x_g: Option<f64>,
    /// Not applied to cable runs (their towfish is free, MODEL.md §10, and they have no 6-DOF
    /// form: [`super::override_scenarios`] refuses [`ModeOverride::SixDof`] on one).
    pub mode: Option<ModeOverride>,
    /// Changes to the 6-DOF runs (after `mode`); the other runs ignore them.
    pub lateral: SixDofOverrides,
    /// Not applied to cable runs (they start from their steady tow).
    pub initial_trim: Option<bool>,
    /// Replace the scenario's disturbance steps.
    pub disturbances: Option<Vec<DisturbanceStep>>,
    pub kp: Option<f64>,
    pub kd: Option<f64>,
    pub ki: Option<f64>,
    /// Turns anti-windup on (never off).
    pub anti_windup: bool,
    pub time_constant: Option<f64>,
    pub rate_limit: Option<f64>,
    pub horizon: Option<f64>,
    pub dt: Option<f64>,
    /// The cable of the cable runs (the others ignore it).
    pub cable_model: Option<crate::model::CableModel>,
}

impl ScenarioOverrides {
    /// `s` with these changes.
    pub fn apply(&self, s: &mut ScenarioSpec) {
        s.design.r_cx = self.r_cx.unwrap_or(s.design.r_cx);
        s.design.x_g = self.x_g.unwrap_or(s.design.x_g);
        match &mut s.kind {
            ScenarioKind::Cable(run) => {
                run.cable_model = self.cable_model.unwrap_or(run.cable_model);
            }
            kind => {
                match self.mode {
                    Some(ModeOverride::SixDof) if !matches!(kind, ScenarioKind::SixDof(_)) => {
                        *kind = ScenarioKind::SixDof(SixDofSpec::default());
                    }
                    Some(ModeOverride::PitchPlane(mode)) => {
                        *kind = ScenarioKind::PitchPlane { mode };
                    }
                    Some(ModeOverride::SixDof) | None => {}
                }
                s.initial_trim = self.initial_trim.unwrap_or(s.initial_trim);
            }
        }
        if let ScenarioKind::SixDof(spec) = &mut s.kind {
            self.lateral.apply(spec);
        }
        if let Some(d) = &self.disturbances {
            s.disturbances = d.clone();
        }
        s.controller.kp = self.kp.unwrap_or(s.controller.kp);
        s.controller.kd = self.kd.unwrap_or(s.controller.kd);
        s.controller.ki = self.ki.unwrap_or(s.controller.ki);
        s.controller.anti_windup |= self.anti_windup;
        if self.time_constant.is_some() {
            s.actuator.time_constant = self.time_constant;
        }
        if self.rate_limit.is_some() {
            s.actuator.rate_limit = self.rate_limit;
        }
        s.horizon = self.horizon.unwrap_or(s.horizon);
        s.dt = self.dt.unwrap_or(s.dt);
    }
}

/// Changes to a six-degree-of-freedom run, SI (angles in rad, rates in rad/s). Unset fields
/// leave the scenario's own.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct SixDofOverrides {
    pub initial_roll: Option<f64>,
    pub initial_yaw: Option<f64>,
    pub initial_roll_rate: Option<f64>,
    pub initial_yaw_rate: Option<f64>,
    /// Replace the scenario's rolling-moment steps (N·m).
    pub roll_moments: Option<Vec<LateralStep>>,
    /// Replace the scenario's yawing-moment steps (N·m).
    pub yaw_moments: Option<Vec<LateralStep>>,
    /// Replace the scenario's side-force steps (N).
    pub side_forces: Option<Vec<LateralStep>>,
    pub roll_kp: Option<f64>,
    pub roll_kd: Option<f64>,
    pub roll_ki: Option<f64>,
}

impl SixDofOverrides {
    /// Whether nothing is changed.
    pub fn is_empty(&self) -> bool {
        *self == Self::default()
    }

    /// `s` with these changes.
    pub fn apply(&self, s: &mut SixDofSpec) {
        let set = |v: &mut f64, by: Option<f64>| *v = by.unwrap_or(*v);
        set(&mut s.initial_roll, self.initial_roll);
        set(&mut s.initial_yaw, self.initial_yaw);
        set(&mut s.initial_roll_rate, self.initial_roll_rate);
        set(&mut s.initial_yaw_rate, self.initial_yaw_rate);
        for (list, by) in [
            (&mut s.roll_moments, &self.roll_moments),
            (&mut s.yaw_moments, &self.yaw_moments),
            (&mut s.side_forces, &self.side_forces),
        ] {
            if let Some(steps) = by {
                list.clone_from(steps);
            }
        }
        s.roll_kp = self.roll_kp.or(s.roll_kp);
        s.roll_kd = self.roll_kd.or(s.roll_kd);
        s.roll_ki = self.roll_ki.or(s.roll_ki);
    }
}

/// A scenario name the problem does not have.
#[derive(Debug, Clone, PartialEq)]
pub struct UnknownScenario {
    pub name: String,
    /// The problem's scenario names, comma-separated.
    pub known: String,
}

/// The scenarios of `p` named in `names` (in that order), or all of them when `names` is
/// empty (the default run when the file has none).
pub fn select_scenarios(
    p: &Problem,
    names: &[String],
) -> Result<Vec<ScenarioSpec>, UnknownScenario> {
    if names.is_empty() {
        return Ok(if p.scenarios.is_empty() {
            vec![p.default_scenario()]
        } else {
            p.scenarios.clone()
        });
    }
    names
        .iter()
        .map(|name| {
            p.scenario(name).cloned().ok_or_else(|| UnknownScenario {
                name: name.clone(),
                known: p
                    .scenarios
                    .iter()
                    .map(|s| s.name.as_str())
                    .collect::<Vec<_>>()
                    .join(", "),
            })
        })
        .collect()
}

/// Which value a [`GridError`] is about.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum GridField {
    Horizon,
    Disturbance,
    /// A 6-DOF run's roll-moment, yaw-moment or side-force step.
    LateralStep,
    SampleInterval,
}

/// A time grid an overridden scenario cannot run on.
#[derive(Debug, Clone, PartialEq)]
pub struct GridError {
    pub field: GridField,
    /// The value as given.
    pub value: String,
    pub reason: String,
}

/// The horizon is a whole number of steps dt (and at most [`MAX_STEPS`]), every disturbance
/// starts inside it, and a sample interval is a whole number (≥ 1) of steps.
pub fn check_grid(s: &ScenarioSpec, sample_interval: Option<f64>) -> Result<(), GridError> {
    let whole = |x: f64| ((x / s.dt).round() * s.dt - x).abs() <= 1e-9 * x.max(s.dt);
    let err = |field, value: String, reason: String| {
        Err(GridError {
            field,
            value,
            reason,
        })
    };
    if !whole(s.horizon) {
        return err(
            GridField::Horizon,
            Num(s.horizon).to_string(),
            format!(
                "scenario {}: must be a whole number of steps of dt = {} s",
                s.name, s.dt
            ),
        );
    }
    if s.horizon / s.dt > MAX_STEPS as f64 {
        return err(
            GridField::Horizon,
            Num(s.horizon).to_string(),
            format!(
                "scenario {}: needs more than {MAX_STEPS} steps of dt = {} s",
                s.name, s.dt
            ),
        );
    }
    // Every step, pitching and (6-DOF) lateral, with the list it is in ("" for the former).
    let pitch = s
        .disturbances
        .iter()
        .map(|d| (GridField::Disturbance, "", d.magnitude, d.start));
    let lateral = s
        .six_dof()
        .into_iter()
        .flat_map(SixDofSpec::steps)
        .map(|(list, d)| (GridField::LateralStep, list, d.magnitude, d.start));
    if let Some((field, list, magnitude, start)) =
        pitch.chain(lateral).find(|step| step.3 >= s.horizon)
    {
        let which = if list.is_empty() {
            String::new()
        } else {
            format!("its {list} step ")
        };
        return err(
            field,
            format!("{}@{}", Num(magnitude), Num(start)),
            format!(
                "scenario {}: {which}starts at or after the horizon {} s",
                s.name, s.horizon
            ),
        );
    }
    if let Some(i) = sample_interval
        && (!whole(i) || i < s.dt)
    {
        return err(
            GridField::SampleInterval,
            Num(i).to_string(),
            format!("must be a whole number (>= 1) of steps of dt = {} s", s.dt),
        );
    }
    Ok(())
}
