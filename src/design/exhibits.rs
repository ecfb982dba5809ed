//! The analyses the report draws besides the design record, each run on the configuration it
//! says it shows: the file's own scenarios (the paper's cases, with the elevators as the design
//! sized them), the same again with the recommended gains, the tune's comparison, the dynamic
//! map with the recommended gains, the spectral pitch RMS of every placement in the sea set,
//! and the roll section's runs at the recommended configuration. Computed here so the report
//! only lays them out.

use super::roll::{RollReport, roll_report};
use super::{DesignError, Designed};
use crate::analysis::{RunOptions, ScenarioRun, run_scenarios};
use crate::design_map::{DesignMap, GridError, MapError, MapMetric, MapOptions, design_map};
use crate::model::ScenarioSpec;
use crate::problem::Problem;
use crate::tuning::{
    PlacementSea, Silent, TuneError, TuneReport, TuneScenario, controller_with, placement_sea,
    tuning_scenarios,
};

/// Sample interval of the stored trajectories drawn in the report, s.
pub const SAMPLE_INTERVAL_S: f64 = 0.1;

/// What the report draws besides the record.
#[derive(Debug, Clone)]
pub struct Exhibits {
    /// The file's elevators as the design sized them: the dynamic exhibits' problem.
    pub sized: Problem,
    /// `place` on the file's problem as given (its elevators): the static sections'.
    pub file_place: crate::analysis::PlaceReport,
    /// The file's pitch-plane scenarios, as the file gives them.
    pub scenarios: Vec<ScenarioRun>,
    /// The tune and its scenario set.
    pub tuning: Option<(TuneReport, Vec<TuneScenario>)>,
    /// The tune's answer (`None` without a tune): the retuned scenarios and the dynamic map
    /// run with it, whether or not the design recommends it (the report says which it does).
    pub tuned_gains: Option<[f64; 3]>,
    /// The file's scenarios that use the file's controller, before and with the tune's gains.
    pub retuned: Vec<(ScenarioRun, ScenarioRun)>,
    /// `place --sea` at the recommended placement with the file's gains, with a sea set.
    pub placement_sea: Vec<PlacementSea>,
    /// The dynamic map with the recommended gains, or why there is none (in words).
    pub map: Result<DesignMap, String>,
    pub roll: RollReport,
}

fn simulation(name: &str, source: crate::dynamics::SimError) -> DesignError {
    DesignError::Simulation {
        scenario: name.to_string(),
        source,
    }
}

/// The exhibits of design `d` of the file's problem `p`, the dynamic map on a `map_grid` grid.
pub fn exhibits(p: &Problem, d: &Designed, map_grid: usize) -> Result<Exhibits, DesignError> {
    let c = &d.record.configuration;
    let mut sized = p.clone();
    sized.elevators.area = c.elevator_area_m2;
    sized.lateral.fin_area = c.fin_area_m2;
    // The whole design point (a placement box may move h_c and z_g too).
    let design = crate::model::Design {
        r_cx: c.point_x_m,
        x_g: c.cg_x_m,
        h_c: c.point_height_m,
        z_g: c.cg_z_m,
    };
    let opts = RunOptions {
        band: sized.simulation.band,
        sample_interval: Some(SAMPLE_INTERVAL_S),
        integrator: Default::default(),
    };
    let specs: Vec<ScenarioSpec> = sized
        .scenarios
        .iter()
        .filter(|s| s.is_pitch_plane())
        .cloned()
        .collect();
    let scenarios: Vec<ScenarioRun> = run_scenarios(&sized, &specs, &opts)
        .into_iter()
        .zip(&specs)
        .map(|(r, s)| r.map_err(|e| simulation(&s.name, e)))
        .collect::<Result<_, _>>()?;
    let tuning = match (&d.tune, &sized.tuning) {
        (Some(t), Some(spec)) => {
            let mm = Some(d.place.max_margin.design);
            Some((t.clone(), tuning_scenarios(&sized, spec, mm)?))
        }
        _ => None,
    };
    let tuned_gains = d
        .tune
        .as_ref()
        .map(|t| [t.tuned.kp, t.tuned.kd, t.tuned.ki]);
    let retuned = if let Some(gains) = tuned_gains {
        let mine: Vec<(usize, ScenarioSpec)> = specs
            .iter()
            .enumerate()
            .filter(|(_, s)| s.controller == p.controller)
            .map(|(i, s)| {
                let mut s = s.clone();
                s.controller = controller_with(&p.controller, &gains);
                (i, s)
            })
            .collect();
        let again: Vec<ScenarioSpec> = mine.iter().map(|(_, s)| s.clone()).collect();
        let table_only = RunOptions {
            sample_interval: None,
            ..opts
        };
        run_scenarios(&sized, &again, &table_only)
            .into_iter()
            .zip(&mine)
            .map(|(r, (i, s))| {
                let mut before = scenarios[*i].clone();
                before.trajectory = None;
                r.map(|after| (before, after))
                    .map_err(|e| simulation(&s.name, e))
            })
            .collect::<Result<_, _>>()?
    } else {
        Vec::new()
    };
    let placement_sea = match &sized.tuning {
        Some(spec) if spec.sea.is_some() => placement_sea(&sized, design)?,
        _ => Vec::new(),
    };
    let map = match (&sized.tuning, &d.tuning_refused) {
        (Some(_), None) if tuned_gains.is_none() => Err(
            "**No dynamic map.** The tuning did not run, so there are no tuned gains to map.".to_string(),
        ),
        (None, _) => Err(
            "**No dynamic map.** The problem has no `[tuning]` section: without a scenario set there is nothing to map."
                .to_string(),
        ),
        (Some(_), Some(reason)) => Err(format!(
            "**No dynamic map.** The tuning was refused ({reason}), so there is no scenario set to map."
        )),
        (Some(_), None) => {
            let opts = MapOptions {
                grid: map_grid,
                metric: MapMetric::Settling,
            };
            let gains = tuned_gains.expect("checked above");
            match design_map(&sized, &opts, gains, "tuned", &Silent) {
                Ok(m) => Ok(m),
                Err(MapError::Grid(e @ GridError::EmptyBox { .. })) => {
                    Err(format!("**No dynamic map.** {e}."))
                }
                Err(MapError::Tune(e @ TuneError::StaticallyInfeasible { .. })) => {
                    Err(format!("**No dynamic map.** {e}."))
                }
                Err(e @ MapError::BadGain { .. }) => Err(format!(
                    "**No dynamic map.** The tuned gains cannot be mapped: {e}."
                )),
                Err(e) => return Err(e.into()),
            }
        }
    };
    // The roll section: the recommended configuration (placement, pitch gains) under the
    // file's first rolling-moment step.
    let moment = p
        .tuning
        .as_ref()
        .and_then(|s| s.roll.disturbances.first().copied());
    let roll_source = match c.roll_source {
        super::RollSource::None => "",
        super::RollSource::File => "the file's roll gains",
        super::RollSource::TunedLoopStable => {
            "recommended roll gains (roll tune, every loop stable)"
        }
        super::RollSource::TunedRollMode => "recommended roll gains (roll tune, roll mode stable)",
    };
    let roll_gains = c.roll_gains.map(|g| crate::model::RollController {
        kp: g.kp,
        kd: g.kd,
        ki: g.ki,
    });
    let mut roll = roll_report(&d.problem, design, roll_gains, roll_source, moment)?;
    roll.configuration = if d.record.meets_requirements {
        "recommended"
    } else {
        "closest design's"
    }
    .into();
    Ok(Exhibits {
        file_place: crate::analysis::place(p, None)?,
        sized,
        scenarios,
        tuning,
        retuned,
        tuned_gains,
        placement_sea,
        map,
        roll,
    })
}
