//! Report section of the inputs: the problem's parameters with units, its hash, the envelope.

use super::document::Document;
use super::fmt::f;
use super::tables::{Column, Columns};
use crate::model::OperatingCondition;
use crate::problem::Problem;
use crate::problem::keys::{
    Key, controller as K, elevators as E, envelope as N, joined_name, placement as P, tow as T,
    vehicle as V, water as W,
};

/// A row of the inputs table for one or more keys of one unit: their name and symbols from
/// the declarations (`added mass surge / heave`, `X_u̇ / Z_ẇ`), the value cell as given.
fn keyed(keys: &[&Key], value: String) -> [String; 4] {
    debug_assert!(keys.iter().all(|k| k.unit == keys[0].unit));
    let symbols: Vec<&str> = keys.iter().map(|k| k.symbol).collect();
    [
        joined_name(keys),
        symbols.join(" / "),
        value,
        keys[0].unit.to_string(),
    ]
}

/// One field of each key, joined by ", " (`K_p, K_d, K_i`).
fn listed(keys: &[&Key], field: fn(&Key) -> &'static str) -> String {
    keys.iter().map(|k| field(k)).collect::<Vec<_>>().join(", ")
}

pub fn inputs_section(doc: &mut Document, p: &Problem, sha256: &str) {
    doc.heading(1, "Inputs");
    doc.para(format!(
        "Problem `{}` ({}); problem file SHA-256 `{sha256}`; towfish-opt {}. SI units, angles in degrees; positions relative to \
         the centre of buoyancy CB, x forward, heights up (MODEL.md §1–2).",
        p.name,
        if p.title.is_empty() { "untitled" } else { p.title.as_str() },
        env!("CARGO_PKG_VERSION")
    ));
    let v = &p.vehicle;
    let e = &p.elevators;
    let k = &p.controller;
    let row = |name: &str, sym: &str, value: String, unit: &str| {
        [name.to_string(), sym.to_string(), value, unit.to_string()]
    };
    let mut rows = vec![
        keyed(&[&V::MASS_KG], f(v.mass, 2)),
        keyed(&[&V::INERTIA_PITCH_KGM2], f(v.inertia_y, 2)),
        keyed(
            &[&V::ADDED_MASS_SURGE_KG, &V::ADDED_MASS_HEAVE_KG],
            format!("{} / {}", v.x_udot, v.z_wdot),
        ),
        keyed(&[&V::ADDED_MASS_PITCH_KGM2], v.m_qdot.to_string()),
        keyed(
            &[&V::DAMPING_SURGE_KGPS, &V::DAMPING_HEAVE_KGPS],
            format!("{} / {}", v.x_u, v.z_w),
        ),
        keyed(&[&V::DAMPING_PITCH_KGM2PS], v.m_q.to_string()),
        keyed(
            &[&V::QUAD_DAMPING_SURGE_KGPM, &V::QUAD_DAMPING_HEAVE_KGPM],
            format!("{} / {}", v.x_uu, v.z_ww),
        ),
        keyed(&[&V::QUAD_DAMPING_PITCH_KGM2], v.m_qq.to_string()),
        keyed(
            &[&V::WEIGHT_N, &V::BUOYANCY_N],
            format!("{} / {}", v.weight, v.buoyancy),
        ),
        keyed(&[&V::CG_X_M, &V::CG_Z_M], format!("{} / {}", v.x_g, v.z_g)),
        keyed(&[&W::DENSITY_KGPM3], f(p.water.density, 1)),
        keyed(&[&T::SPEED_MPS], f(p.tow.speed, 2)),
        keyed(
            &[&T::FORCE_FORWARD_N, &T::FORCE_UP_N],
            format!("{} / {}", p.tow.f_cx, p.tow.f_cz),
        ),
        keyed(
            &[&T::POINT_X_M, &T::POINT_HEIGHT_M],
            format!("{} / {}", p.tow.r_cx, p.tow.h_c),
        ),
        row(
            "elevators",
            &format!("{} × {}", E::COUNT.symbol, E::AREA_M2.symbol),
            format!("{} × {}", e.count, e.area),
            E::AREA_M2.unit,
        ),
        match &e.foil {
            crate::model::ElevatorFoil::Linear => keyed(
                &[&E::LIFT_SLOPE_PER_DEG, &E::DRAG_SLOPE_PER_DEG],
                format!(
                    "{:.4} / {:.4}",
                    e.lift_slope.to_radians(),
                    e.drag_slope.to_radians()
                ),
            ),
            crate::model::ElevatorFoil::Table { chord, .. } => row(
                &format!("foil table, {}", E::CHORD_M.name),
                E::CHORD_M.symbol,
                format!(
                    "{}, {chord}",
                    crate::figures::foil_table_name(p).unwrap_or_default()
                ),
                E::CHORD_M.unit,
            ),
        },
        keyed(&[&E::MAX_DEFLECTION_DEG], f(e.delta_max.to_degrees(), 1)),
        keyed(&[&E::LEVER_ARM_M], e.lever_arm.to_string()),
        row(
            "PID gains",
            &listed(&[&K::KP, &K::KD, &K::KI], |k| k.symbol),
            format!("{}, {}, {}", k.kp, k.kd, k.ki),
            &listed(&[&K::KP, &K::KD, &K::KI], |k| k.unit),
        ),
    ];
    let b = &p.placement;
    rows.push(keyed(
        &[&P::POINT_X_RANGE_M],
        format!("[{}, {}]", b.r_cx.lo, b.r_cx.hi),
    ));
    rows.push(keyed(
        &[&P::CG_X_RANGE_M],
        format!("[{}, {}]", b.x_g.lo, b.x_g.hi),
    ));
    rows.push(keyed(&[&P::REQUIRED_MARGIN_NM], f(b.required_margin, 1)));
    doc.table(
        Columns::<[String; 4]>::new()
            .cols(Column::group(
                ["quantity", "symbol", "value", "unit"],
                |r: &[String; 4]| r.clone(),
            ))
            .table(rows),
    );
    doc.heading(2, "Operating envelope");
    doc.table(
        Columns::<&OperatingCondition>::new()
            .col("condition", |c| c.name.clone())
            .col(N::SPEED_MPS.head(), |c| f(c.speed, 2))
            .col(N::FORCE_FORWARD_N.head(), |c| f(c.f_cx, 1))
            .col(N::FORCE_UP_N.head(), |c| f(c.f_cz, 1))
            .col(N::PITCH_TARGET_DEG.head(), |c| {
                f(c.pitch_target.to_degrees(), 1)
            })
            .col(N::DISTURBANCE_NM.head(), |c| f(c.disturbance, 1))
            .table(&p.envelope),
    );
}
