//! One grid point of the pitch-RMS map: the worst spectral pitch RMS over the tuning
//! conditions × actuators × sea states of `[tuning]`'s sea set, the loops of `place --sea`
//! (MODEL.md section 10).

use crate::model::{Design, TuningSpec};
use crate::problem::Problem;
use crate::tuning::{design_sea, sea_scenario_name};

use super::point::{POINT, design_free};
use super::{MapPoint, PointStatus};

/// The names of a point's sea scenarios (`slow/ss3/ideal`): conditions × sea states ×
/// actuators.
pub fn scenario_names(spec: &TuningSpec) -> Vec<String> {
    let seas = spec.sea.as_ref().map_or(&[][..], |s| &s.sea_states[..]);
    let mut v = Vec::new();
    for c in &spec.conditions {
        for s in seas {
            for a in &spec.actuators {
                v.push(sea_scenario_name(c, s, &a.name));
            }
        }
    }
    v
}

/// The pitch-RMS value of the point at `design` (statically feasible over the envelope):
/// `blank` filled in, deg. A loop that does not linearise, is unstable or responds without
/// bound fails the point.
pub fn pitch_rms_point(
    p: &Problem,
    spec: &TuningSpec,
    design: &Design,
    blank: MapPoint,
) -> MapPoint {
    let Some(sea) = &spec.sea else {
        return MapPoint {
            status: PointStatus::Failed,
            failure: Some(crate::tuning::TuneError::NoSeaSet.to_string()),
            ..blank
        };
    };
    let runs = (spec.conditions.len() * spec.actuators.len()) as u32;
    let rows = match design_sea(p, spec, sea, POINT, *design) {
        Ok(rows) => rows,
        Err(e) => {
            return MapPoint {
                status: PointStatus::Failed,
                failure: Some(e.to_string()),
                runs,
                ..blank
            };
        }
    };
    let mut point = MapPoint {
        status: PointStatus::Ok,
        runs,
        ..blank
    };
    for row in rows {
        match (row.spectral_pitch_rms_deg, &row.failure) {
            (Some(v), None) if point.value.is_none_or(|w| v > w) => {
                point.value = Some(v);
                point.scenario = row.worst_scenario.as_deref().map(design_free);
            }
            (Some(_), None) => {}
            _ => {
                return MapPoint {
                    status: PointStatus::Failed,
                    value: None,
                    scenario: None,
                    failure: Some(row.failure.unwrap_or_else(|| "no pitch RMS".into())),
                    ..point
                };
            }
        }
    }
    point
}
