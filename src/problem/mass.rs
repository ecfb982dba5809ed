//! Cross-key check of a problem: the mass matrix block each run integrates is positive
//! definite ([`check_mass_matrix`]) — every scenario in its mode and, when `[tuning]` runs in
//! heave or free mode, every design it tunes for (its named points and the worst corner of the
//! placement box, where the max-margin point may land).

use super::NamedPoint;
use super::bounds::Num;
use super::checker::Checker;
use super::file::ScenarioFile;
use crate::model::*;

/// Which key a failure is reported against: the offset that takes the most pitch inertia.
struct Culprit {
    x_g_key: String,
    x_g: f64,
    z_g_key: String,
    z_g: f64,
}

fn report(c: &mut Checker, e: &MassMatrixError, who: &Culprit, used_by: &str) {
    let (key, value) = if e.z_g_dominates() {
        (&who.z_g_key, who.z_g)
    } else {
        (&who.x_g_key, who.x_g)
    };
    let reason = if key.starts_with(used_by) {
        e.to_string()
    } else {
        format!("{e}, needed by {used_by}")
    };
    c.fail(key.clone(), Num(value), &reason);
}

/// The larger end of a range in magnitude, with its key: where the Schur complement is least.
fn worst_end(key: &str, r: &Interval) -> (String, f64) {
    if r.hi.abs() >= r.lo.abs() {
        (format!("{key}[1]"), r.hi)
    } else {
        (format!("{key}[0]"), r.lo)
    }
}

pub(super) fn check_mass_matrices(
    c: &mut Checker,
    vehicle: &Vehicle,
    files: &[ScenarioFile],
    scenarios: &[ScenarioSpec],
    points: &[NamedPoint],
    placement: &PlacementSpec,
    tuning: Option<&TuningSpec>,
) {
    let z_g = || (super::keys::vehicle::CG_Z_M.path.to_string(), vehicle.z_g);
    for (i, (file, s)) in files.iter().zip(scenarios).enumerate() {
        if let Err(e) = check_mass_matrix(vehicle, &s.design, s.mode()) {
            let key = super::checker::entry_key("scenario", i, &s.name);
            let x_g_key = match file.cg_x_m {
                Some(_) => format!("{key}.cg_x_m"),
                None => super::keys::vehicle::CG_X_M.path.into(),
            };
            let (z_g_key, z_g) = z_g();
            let who = Culprit {
                x_g_key,
                x_g: s.design.x_g,
                z_g_key,
                z_g,
            };
            report(c, &e, &who, &key);
        }
    }
    let Some(t) = tuning else { return };
    if t.mode == TranslationMode::Held {
        return;
    }
    let used_by = format!("tuning.mode = \"{}\"", t.mode.name());
    let fixed_z_g = Design {
        r_cx: 0.0,
        x_g: 0.0,
        h_c: 0.0,
        z_g: vehicle.z_g,
    };
    for name in &t.points {
        let Some(j) = points.iter().position(|p| &p.name == name) else {
            continue;
        };
        let design = Design {
            x_g: points[j].x_g,
            ..fixed_z_g
        };
        if let Err(e) = check_mass_matrix(vehicle, &design, t.mode) {
            let (z_g_key, z_g) = z_g();
            let who = Culprit {
                x_g_key: format!(
                    "{}.cg_x_m",
                    super::checker::entry_key("point", j, &points[j].name)
                ),
                x_g: design.x_g,
                z_g_key,
                z_g,
            };
            report(c, &e, &who, &used_by);
        }
    }
    if t.include_max_margin {
        let (x_g_key, x_g) = worst_end("placement.cg_x_range_m", &placement.x_g);
        let (z_g_key, z_g) = placement
            .z_g
            .map_or_else(z_g, |r| worst_end("placement.cg_z_range_m", &r));
        let design = Design {
            x_g,
            z_g,
            ..fixed_z_g
        };
        if let Err(e) = check_mass_matrix(vehicle, &design, t.mode) {
            let who = Culprit {
                x_g_key,
                x_g,
                z_g_key,
                z_g,
            };
            report(c, &e, &who, &used_by);
        }
    }
}
