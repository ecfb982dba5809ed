//! `[elevators] foil`: the linear model, the built-in NACA 0018 table, or a CSV file relative
//! to the problem file, with its chord and optional finite span (MODEL.md section 8).

use std::path::{Path, PathBuf};
use std::sync::Arc;

use super::bounds::Num;
use super::checker::Checker;
use super::file::ElevatorsFile;
use super::keys::elevators as E;
use crate::foil::FoilTable;
use crate::model::ElevatorFoil;

/// The default span efficiency of the finite-span transform (MODEL.md section 8).
pub const DEFAULT_SPAN_EFFICIENCY: f64 = E::SPAN_EFFICIENCY.real_default();

/// The foil of `[elevators]`, and the file it was read from (an input of the run). Errors are
/// reported on `c`; `Linear` is returned in their place.
pub fn validate_foil(
    c: &mut Checker,
    e: &ElevatorsFile,
    base: Option<&Path>,
    delta_max: f64,
) -> (ElevatorFoil, Option<PathBuf>) {
    let name = e.foil.as_deref().unwrap_or("linear");
    if name == "linear" {
        for (key, v) in [
            (E::CHORD_M.path, e.chord_m),
            (E::ASPECT_RATIO.path, e.aspect_ratio),
            (E::SPAN_EFFICIENCY.path, e.span_efficiency),
        ] {
            if let Some(v) = v {
                c.fail(key, Num(v), "only with a foil table (elevators.foil)");
            }
        }
        for (key, v) in [
            (E::LIFT_SLOPE_PER_DEG.path, e.lift_slope_per_deg),
            (E::DRAG_SLOPE_PER_DEG.path, e.drag_slope_per_deg),
        ] {
            if v.is_none() {
                c.fail(key, "(missing)", "required with the linear foil");
            }
        }
        return (ElevatorFoil::Linear, None);
    }
    for (key, v) in [
        (E::LIFT_SLOPE_PER_DEG.path, e.lift_slope_per_deg),
        (E::DRAG_SLOPE_PER_DEG.path, e.drag_slope_per_deg),
    ] {
        if let Some(v) = v {
            c.fail(
                key,
                v,
                "not used with a foil table (its C_L and C_D replace the slopes): remove it",
            );
        }
    }
    let (table, source) = match load(name, base) {
        Ok(t) => t,
        Err(reason) => {
            c.fail("elevators.foil", format!("\"{name}\""), &reason);
            return (ElevatorFoil::Linear, None);
        }
    };
    let Some(chord) = e.chord_m else {
        c.fail(
            E::CHORD_M.path,
            "(missing)",
            "required with a foil table (Re = u·c/ν)",
        );
        return (ElevatorFoil::Linear, source);
    };
    let chord = c.key(&E::CHORD_M, chord);
    let table = match e.aspect_ratio {
        None => {
            if let Some(v) = e.span_efficiency {
                c.fail(
                    E::SPAN_EFFICIENCY.path,
                    v,
                    "only with elevators.aspect_ratio",
                );
            }
            table
        }
        Some(a) => {
            let a = c.key(&E::ASPECT_RATIO, a);
            let eff = e.span_efficiency.unwrap_or(DEFAULT_SPAN_EFFICIENCY);
            let eff = c.key(&E::SPAN_EFFICIENCY, eff);
            match table.with_finite_span(a, eff) {
                Ok(t) => Arc::new(t),
                Err(err) => {
                    c.fail(E::ASPECT_RATIO.path, Num(a), &err.to_string());
                    table
                }
            }
        }
    };
    // Coverage of the table as used (after the finite-span transform, which moves α).
    if table.coverage() < delta_max {
        c.fail(
            "elevators.foil",
            format!("\"{name}\""),
            &format!(
                "the table covers |α| ≤ {:.2}° at some Reynolds number, less than max_deflection_deg = {:.2}",
                table.coverage().to_degrees(),
                delta_max.to_degrees()
            ),
        );
    }
    (ElevatorFoil::Table { table, chord }, source)
}

/// The named table: `naca0018` built in, else a CSV file (relative paths from `base`).
fn load(name: &str, base: Option<&Path>) -> Result<(Arc<FoilTable>, Option<PathBuf>), String> {
    if name == "naca0018" {
        return Ok((FoilTable::naca0018(), None));
    }
    let path = match base {
        Some(dir) if Path::new(name).is_relative() => dir.join(name),
        _ => PathBuf::from(name),
    };
    let text = super::read_text_capped(&path)
        .map_err(|e| format!("cannot read {}: {e}", path.display()))?;
    let table = FoilTable::parse(&text, &path.display().to_string()).map_err(|e| e.to_string())?;
    Ok((Arc::new(table), Some(path)))
}

/// Every envelope condition's Reynolds number must have a stall (C_L rising from 0 to a
/// maximum, MODEL.md section 8): otherwise the condition's speed is bad input.
pub fn check_stall(
    c: &mut Checker,
    elevators: &crate::model::Elevators,
    water: &crate::model::Water,
    envelope: &[crate::model::OperatingCondition],
) {
    if matches!(elevators.foil, ElevatorFoil::Linear) || c.has_errors() {
        return;
    }
    for (i, cond) in envelope.iter().enumerate() {
        if let Err(e) = elevators.usable(cond.speed, water.kinematic_viscosity) {
            c.fail(
                format!(
                    "{}.speed_mps",
                    super::checker::entry_key("envelope", i, &cond.name)
                ),
                Num(cond.speed),
                &e.to_string(),
            );
        }
    }
}
