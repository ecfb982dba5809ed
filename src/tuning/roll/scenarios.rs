//! The roll scenario set: the tuning set's designs × conditions × rolling-moment steps ×
//! actuators, each a six-degree-of-freedom run from trim with the step at t = 0 and the pitch
//! gains held (MODEL.md section 11).

use crate::dynamics::SimSetup;
use crate::model::{Controller, Design, TuningSpec};
use crate::problem::Problem;
use crate::six_dof::SixDofSetup;
use crate::tuning::{Scenario, TuneError, design_scenarios, scenario_name, tuning_designs};

/// One scenario the roll gains must settle, named `design/condition/rolling
/// moment/actuator`, e.g. `c/slow/+20/realistic`.
pub type RollScenario = Scenario<SixDofSetup>;

/// Refuses a problem whose elevators have no roll authority (y_e = 0): no roll gains can
/// change anything.
pub fn roll_authority(p: &Problem) -> Result<(), TuneError> {
    let y_e = p.lateral.elevator_offset;
    if y_e > 0.0 {
        Ok(())
    } else {
        Err(TuneError::NoRollAuthority {
            elevator_offset: y_e,
        })
    }
}

/// Build the roll scenario set with the pitch PID `pitch`: each run is the pitch tuning set's
/// run of its design, condition and actuator (the same trim, horizon, step and refusal of a
/// trim the elevators cannot hold statically) without its pitching-moment step, in six
/// degrees of freedom with the problem's lateral data and the rolling-moment step at t = 0.
pub fn roll_scenarios(
    p: &Problem,
    spec: &TuningSpec,
    max_margin: Option<Design>,
    pitch: &Controller,
) -> Result<Vec<RollScenario>, TuneError> {
    roll_authority(p)?;
    // One pitch scenario per condition × actuator (in that order): the trim only.
    let trim_only = TuningSpec {
        disturbances: vec![0.0],
        ..spec.clone()
    };
    let actuators = spec.actuators.len();
    let mut out = Vec::new();
    for (dname, design) in &tuning_designs(p, spec, max_margin)? {
        let bases = design_scenarios(p, &trim_only, dname, design)?;
        for (ci, cname) in spec.conditions.iter().enumerate() {
            for &k in &spec.roll.disturbances {
                for (ai, variant) in spec.actuators.iter().enumerate() {
                    let base = SimSetup {
                        controller: pitch.clone(),
                        disturbances: Vec::new(),
                        ..bases[ci * actuators + ai].setup.clone()
                    };
                    let setup = SixDofSetup::new(base, p.lateral.clone()).with_roll_moment(k, 0.0);
                    out.push(RollScenario {
                        name: scenario_name(dname, cname, k, &variant.name),
                        setup,
                    });
                }
            }
        }
    }
    Ok(out)
}
