//! One grid point of the settling map: the `[tuning]` set's conditions × disturbances ×
//! actuators with the point as the design, run in lanes, worst settling time (MODEL.md
//! section 6).

use crate::dynamics::{MetricsSpec, SimSetup, simulate_metrics_batch};
use crate::model::{Design, TuningSpec};
use crate::problem::Problem;
use crate::tuning::{TuneError, TuneScenario, design_scenarios};

use super::{MapPoint, PointStatus};

/// The name the point's scenarios are built under (stripped from their names).
const POINT: &str = "point";

/// The scenarios of the map at `design`, named design-free (`slow/+50/realistic`): the tuning
/// set's, each from trim with its step at t = 0 and the problem's controller.
pub fn point_scenarios(
    p: &Problem,
    spec: &TuningSpec,
    design: &Design,
) -> Result<Vec<TuneScenario>, TuneError> {
    let mut v = design_scenarios(p, spec, POINT, design)?;
    for s in &mut v {
        s.name = design_free(&s.name);
    }
    Ok(v)
}

/// `point/slow/+50/ideal` → `slow/+50/ideal`.
fn design_free(name: &str) -> String {
    name.strip_prefix(POINT)
        .and_then(|r| r.strip_prefix('/'))
        .unwrap_or(name)
        .to_string()
}

/// The names of a point's scenarios, in the order of [`point_scenarios`].
pub fn scenario_names(spec: &TuningSpec) -> Vec<String> {
    let mut v = Vec::new();
    for c in &spec.conditions {
        for m_d in &spec.disturbances {
            for a in &spec.actuators {
                v.push(format!("{c}/{m_d:+}/{}", a.name));
            }
        }
    }
    v
}

/// The settling value of the point at `design` (statically feasible over the envelope):
/// `blank` filled in. The scenarios run grouped by actuator, an actuator with dynamics first
/// (its runs settle slowest), each group in lanes; the point stops at the first group with a
/// run that does not settle or fails.
pub fn settling_point(
    p: &Problem,
    spec: &TuningSpec,
    design: &Design,
    blank: MapPoint,
) -> MapPoint {
    let scenarios = match point_scenarios(p, spec, design) {
        Ok(s) => s,
        Err(TuneError::StaticallyInfeasible { scenario, .. }) => {
            return MapPoint {
                status: PointStatus::Unholdable,
                scenario: Some(design_free(&scenario)),
                ..blank
            };
        }
        Err(e) => {
            return MapPoint {
                status: PointStatus::Failed,
                failure: Some(e.to_string()),
                ..blank
            };
        }
    };
    let metrics = MetricsSpec {
        band: spec.band,
        ..MetricsSpec::default()
    };
    let mut order: Vec<usize> = (0..spec.actuators.len()).collect();
    order.sort_by_key(|&a| spec.actuators[a].actuator.time_constant.is_none());
    let per_actuator = spec.actuators.len();
    let mut point = MapPoint {
        status: PointStatus::Ok,
        ..blank
    };
    let mut worst: Option<(f64, usize)> = None;
    for a in order {
        let group: Vec<usize> = (a..scenarios.len()).step_by(per_actuator).collect();
        let setups: Vec<SimSetup> = group.iter().map(|&k| scenarios[k].setup.clone()).collect();
        let results = simulate_metrics_batch(&setups, &metrics);
        point.runs += setups.len() as u32;
        for (&k, r) in group.iter().zip(results) {
            let name = || Some(scenarios[k].name.clone());
            match r {
                Err(e) => {
                    return MapPoint {
                        status: PointStatus::Failed,
                        scenario: name(),
                        failure: Some(e.to_string()),
                        value: None,
                        ..point
                    };
                }
                Ok(m) => match m.settling_time() {
                    None => {
                        return MapPoint {
                            status: PointStatus::Unsettled,
                            scenario: name(),
                            value: None,
                            ..point
                        };
                    }
                    Some(t) => {
                        let v = t - m.from;
                        if worst.is_none_or(|(w, i)| v > w || (v == w && k < i)) {
                            worst = Some((v, k));
                        }
                    }
                },
            }
        }
    }
    let (value, k) = worst.map_or((None, None), |(v, k)| (Some(v), Some(k)));
    MapPoint {
        value,
        scenario: k.map(|k| scenarios[k].name.clone()),
        ..point
    }
}
