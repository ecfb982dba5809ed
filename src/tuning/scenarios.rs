//! The robust scenario set of `tune-gains`: designs × conditions × disturbances × actuators,
//! each from trim with the disturbance step at t = 0 (MODEL.md sections 5–6).

use crate::dynamics::{DisturbanceStep, InitialState, SimSetup};
use crate::model::{Design, OperatingCondition, TuningSpec};
use crate::problem::Problem;
use crate::statics::Balance;

use super::TuneError;

/// One scenario a loop's gains must settle: its run `setup` (a pitch-plane [`SimSetup`], or
/// a six-degree-of-freedom one for the roll loop) and its name.
#[derive(Debug, Clone, PartialEq)]
pub struct Scenario<S> {
    /// `design/condition/disturbance/actuator`, e.g. `c/slow/+50/realistic`.
    pub name: String,
    pub setup: S,
}

/// One scenario the pitch gains must settle.
pub type TuneScenario = Scenario<SimSetup>;

/// Build the scenario set; `max_margin` is the placement of `place` (used when the spec
/// includes it). A scenario whose design cannot statically hold its disturbance, or the trim it
/// starts from (margin ≤ 0, MODEL.md section 3), is refused: no gains can settle it.
pub fn tuning_scenarios(
    p: &Problem,
    spec: &TuningSpec,
    max_margin: Option<Design>,
) -> Result<Vec<TuneScenario>, TuneError> {
    let mut out = Vec::new();
    for (dname, design) in &tuning_designs(p, spec, max_margin)? {
        out.extend(design_scenarios(p, spec, dname, design)?);
    }
    Ok(out)
}

/// The scenarios of one design (named `dname`): the spec's conditions × disturbances ×
/// actuators, in that order, refusing the first whose trim or disturbance the elevators
/// cannot hold statically (margin ≤ 0, MODEL.md section 3). Shared by the tuning set and the
/// dynamic design map (one design per grid point).
pub fn design_scenarios(
    p: &Problem,
    spec: &TuningSpec,
    dname: &str,
    design: &Design,
) -> Result<Vec<TuneScenario>, TuneError> {
    let mut out = Vec::new();
    for cname in &spec.conditions {
        let cond = tuning_condition(p, cname)?;
        for &m_d in &spec.disturbances {
            for variant in &spec.actuators {
                let name = scenario_name(dname, cname, m_d, &variant.name);
                // Runs start from trim without the disturbance and must end trimmed with
                // it: both must be within the elevators' reach (MODEL.md section 3).
                for (md, what) in [(0.0, "the trim it starts from"), (m_d, "the disturbance")] {
                    let mut balance_cond = cond.clone();
                    balance_cond.disturbance = md;
                    let b = Balance::new(&balance_cond, p.vehicle.weight, &p.elevators, &p.water);
                    let margin = b.margin(design);
                    if margin <= 0.0 {
                        return Err(TuneError::StaticallyInfeasible {
                            scenario: name,
                            what,
                            margin_nm: margin,
                        });
                    }
                }
                let mut setup = SimSetup::new(p, cond, *design);
                setup.disturbances = vec![DisturbanceStep {
                    magnitude: m_d,
                    start: 0.0,
                }];
                setup.initial = InitialState::Trim;
                setup.mode = spec.mode;
                setup.horizon = spec.horizon;
                setup.dt = p.simulation.dt;
                setup.actuator = variant.actuator.clone();
                out.push(TuneScenario { name, setup });
            }
        }
    }
    Ok(out)
}

/// A step scenario's name: `design/condition/disturbance/actuator`, e.g. `c/slow/+50/realistic`.
pub fn scenario_name(design: &str, condition: &str, disturbance_nm: f64, actuator: &str) -> String {
    format!("{design}/{condition}/{disturbance_nm:+}/{actuator}")
}

/// The designs of the tuning set, named: the max-margin placement (when the spec includes
/// it), then the spec's `[[point]]`s.
pub fn tuning_designs(
    p: &Problem,
    spec: &TuningSpec,
    max_margin: Option<Design>,
) -> Result<Vec<(String, Design)>, TuneError> {
    let mut designs: Vec<(String, Design)> = Vec::new();
    if spec.include_max_margin {
        let d = max_margin.ok_or(TuneError::MissingMaxMargin)?;
        designs.push(("max_margin".into(), d));
    }
    for name in &spec.points {
        let pt = p
            .points
            .iter()
            .find(|q| &q.name == name)
            .ok_or_else(|| TuneError::UnknownPoint { name: name.clone() })?;
        designs.push((name.clone(), p.design_at(pt.r_cx, pt.x_g)));
    }
    Ok(designs)
}

/// The envelope condition `name`.
pub fn tuning_condition<'a>(
    p: &'a Problem,
    name: &str,
) -> Result<&'a OperatingCondition, TuneError> {
    p.envelope
        .iter()
        .find(|k| k.name == name)
        .ok_or_else(|| TuneError::UnknownCondition { name: name.into() })
}
