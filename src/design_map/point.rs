//! One grid point of the settling map: the `[tuning]` set's conditions × disturbances ×
//! actuators with the point as the design, run in lanes, worst settling time (MODEL.md
//! section 6).

use crate::dynamics::{MetricsSpec, SimSetup, simulate_metrics_batch};
use crate::model::{Design, TuningSpec};
use crate::problem::Problem;
use crate::tuning::{TuneError, TuneScenario, design_scenarios, scenario_name};

use super::{MapPoint, PointStatus};

/// The name the point's scenarios are built under (stripped from their names).
pub(super) const POINT: &str = "point";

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
pub(super) fn design_free(name: &str) -> String {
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
                v.push(design_free(&scenario_name(POINT, c, *m_d, &a.name)));
            }
        }
    }
    v
}

/// One point of a row while its groups run.
struct Pending {
    point: MapPoint,
    scenarios: Vec<TuneScenario>,
    /// (worst value, its scenario's index) so far.
    worst: Option<(f64, usize)>,
    done: bool,
}

/// The settling values of a row of points (`blanks`, each with its design's static verdict;
/// infeasible ones come back as they are). A point's scenarios run grouped by actuator, an
/// actuator with dynamics first (its runs settle slowest); a point stops at the first group
/// with a run that does not settle or fails. Each group's runs of the whole row go through
/// the lanes together ([`simulate_metrics_batch`]), so that the lanes stay full; the runs,
/// and so the values, are those of [`settling_point`] point by point.
pub fn settling_points(
    p: &Problem,
    spec: &TuningSpec,
    blanks: Vec<(Design, MapPoint)>,
) -> Vec<MapPoint> {
    let metrics = MetricsSpec {
        band: spec.band,
        ..MetricsSpec::default()
    };
    let mut pending: Vec<Pending> = blanks
        .into_iter()
        .map(|(design, blank)| start(p, spec, &design, blank))
        .collect();
    let mut order: Vec<usize> = (0..spec.actuators.len()).collect();
    order.sort_by_key(|&a| spec.actuators[a].actuator.time_constant.is_none());
    let per_actuator = spec.actuators.len();
    for a in order {
        // (point, scenario) of every run of this group in the row.
        let jobs: Vec<(usize, usize)> = pending
            .iter()
            .enumerate()
            .filter(|(_, q)| !q.done)
            .flat_map(|(i, q)| {
                (a..q.scenarios.len())
                    .step_by(per_actuator)
                    .map(move |k| (i, k))
            })
            .collect();
        let setups: Vec<SimSetup> = jobs
            .iter()
            .map(|&(i, k)| pending[i].scenarios[k].setup.clone())
            .collect();
        let results = simulate_metrics_batch(&setups, &metrics);
        for (&(i, k), r) in jobs.iter().zip(results) {
            let q = &mut pending[i];
            // Every run of the group ran, also those after one that stopped the point.
            q.point.runs += 1;
            if q.done {
                continue;
            }
            let name = Some(q.scenarios[k].name.clone());
            match r {
                Err(e) => {
                    q.point.status = PointStatus::Failed;
                    q.point.scenario = name;
                    q.point.failure = Some(e.to_string());
                    q.done = true;
                }
                Ok(m) => match m.settling_time() {
                    None => {
                        q.point.status = PointStatus::Unsettled;
                        q.point.scenario = name;
                        q.done = true;
                    }
                    Some(t) => {
                        let v = t - m.from;
                        if q.worst.is_none_or(|(w, j)| v > w || (v == w && k < j)) {
                            q.worst = Some((v, k));
                        }
                    }
                },
            }
        }
    }
    pending.into_iter().map(finish).collect()
}

/// A point's scenarios, or its final status when it has none to run (infeasible, unholdable,
/// failed to set up).
fn start(p: &Problem, spec: &TuningSpec, design: &Design, blank: MapPoint) -> Pending {
    let ended = |point: MapPoint| Pending {
        point,
        scenarios: Vec::new(),
        worst: None,
        done: true,
    };
    if blank.status == PointStatus::Infeasible {
        return ended(blank);
    }
    match point_scenarios(p, spec, design) {
        Ok(scenarios) => Pending {
            point: MapPoint {
                status: PointStatus::Ok,
                ..blank
            },
            scenarios,
            worst: None,
            done: false,
        },
        Err(TuneError::StaticallyInfeasible { scenario, .. }) => ended(MapPoint {
            status: PointStatus::Unholdable,
            scenario: Some(design_free(&scenario)),
            ..blank
        }),
        Err(e) => ended(MapPoint {
            status: PointStatus::Failed,
            failure: Some(e.to_string()),
            ..blank
        }),
    }
}

/// The point with its worst value and scenario (when it is ok).
fn finish(q: Pending) -> MapPoint {
    if q.point.status != PointStatus::Ok {
        return q.point;
    }
    let (value, scenario) = q.worst.map_or((None, None), |(v, k)| {
        (Some(v), Some(q.scenarios[k].name.clone()))
    });
    MapPoint {
        value,
        scenario,
        ..q.point
    }
}

/// The settling value of the one point at `design` ([`settling_points`] of a row of one).
pub fn settling_point(
    p: &Problem,
    spec: &TuningSpec,
    design: &Design,
    blank: MapPoint,
) -> MapPoint {
    settling_points(p, spec, vec![(*design, blank)])
        .pop()
        .expect("one point in, one out")
}
