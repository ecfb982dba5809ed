//! `report --from design.json`: a design record read back, with what its exhibits are drawn
//! from. The record's answer (steps, configuration, verdicts) is taken as it is; what only
//! illustrates it — the placement of the design's elevators and the tune's comparison — is
//! recomputed for its configuration, the same calls the pipeline made (the same seed), so the
//! report of a record equals the report that made it.

use super::DesignError;
use super::pipeline::Designed;
use super::record::{DesignRecord, sha256_hex};
use crate::analysis::place;
use crate::problem::Problem;
use crate::tuning::{Progress, TuneError, controller_with, tune_with};

/// The design `record` of problem `p` (file text `source`) with its exhibits' sources.
/// Refuses a record made from another problem file or by another version of the tool.
pub fn replay(
    p: &Problem,
    source: &str,
    record: &DesignRecord,
    progress: &dyn Progress,
) -> Result<Designed, DesignError> {
    let sha = sha256_hex(source);
    if record.problem_sha256 != sha {
        return Err(DesignError::OtherProblem {
            record: record.problem_sha256.clone(),
            file: sha,
        });
    }
    let version = env!("CARGO_PKG_VERSION");
    if record.tool_version != version {
        return Err(DesignError::OtherVersion {
            record: record.tool_version.clone(),
            tool: version.to_string(),
        });
    }
    let c = &record.configuration;
    let mut q = p.clone();
    q.elevators.area = c.elevator_area_m2;
    q.lateral.fin_area = c.fin_area_m2;
    let placed = place(&q, None)?;
    let (mut tune, mut tuning_refused) = (None, None);
    if let Some(spec) = &q.tuning {
        let compare_sea = q.requirements.needs_sea_runs() && spec.sea.is_some();
        match tune_with(
            &q,
            Some(placed.max_margin.design),
            record.seed,
            spec.objective,
            compare_sea,
            progress,
        ) {
            Ok(t) => tune = Some(t),
            Err(e @ TuneError::StaticallyInfeasible { .. }) => tuning_refused = Some(e.to_string()),
            Err(e) => return Err(e.into()),
        }
    }
    q.tow.r_cx = c.point_x_m;
    q.vehicle.x_g = c.cg_x_m;
    q.tow.h_c = c.point_height_m;
    q.vehicle.z_g = c.cg_z_m;
    q.controller = controller_with(&q.controller, &c.gains.array());
    if let Some(g) = c.roll_gains {
        q.lateral.roll = crate::model::RollController {
            kp: g.kp,
            kd: g.kd,
            ki: g.ki,
        };
    }
    Ok(Designed {
        record: record.clone(),
        problem: q,
        place: placed,
        tune,
        tuning_refused,
        roll_tune: None,
        settling_map: None,
    })
}
