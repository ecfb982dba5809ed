//! The scenarios a run asks for and what it changes in them: `simulate`'s flags (CLI) and
//! keyword arguments (Python) both come here, so that both run the same set-up.

use crate::dynamics::DisturbanceStep;
use crate::model::{MAX_STEPS, ScenarioSpec, TranslationMode};
use crate::problem::Problem;
use crate::problem::bounds::Num;

/// Changes to a scenario, SI (the rate limit in rad/s). Unset fields leave the scenario's own.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct ScenarioOverrides {
    pub r_cx: Option<f64>,
    pub x_g: Option<f64>,
    /// Not applied to cable runs (their towfish is free, MODEL.md §10).
    pub mode: Option<TranslationMode>,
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
}

impl ScenarioOverrides {
    /// `s` with these changes.
    pub fn apply(&self, s: &mut ScenarioSpec) {
        s.design.r_cx = self.r_cx.unwrap_or(s.design.r_cx);
        s.design.x_g = self.x_g.unwrap_or(s.design.x_g);
        if !s.is_cable() {
            s.mode = self.mode.unwrap_or(s.mode);
            s.initial_trim = self.initial_trim.unwrap_or(s.initial_trim);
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
    if let Some(d) = s.disturbances.iter().find(|d| d.start >= s.horizon) {
        return err(
            GridField::Disturbance,
            format!("{}@{}", Num(d.magnitude), Num(d.start)),
            format!(
                "scenario {}: starts at or after the horizon {} s",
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
