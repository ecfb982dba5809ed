//! Report section of the inputs: the problem's parameters with units, its hash, the envelope.

use super::document::Document;
use super::fmt::f;
use crate::problem::Problem;
use crate::problem::keys::{Key, joined_name, vehicle as V};

/// A row of the inputs table for one or more keys of one unit: their name and symbols from
/// the declarations (`added mass surge / heave`, `X_u̇ / Z_ẇ`), the value cell as given.
fn keyed(keys: &[&Key], value: String) -> Vec<String> {
    debug_assert!(keys.iter().all(|k| k.unit == keys[0].unit));
    let symbols: Vec<&str> = keys.iter().map(|k| k.symbol).collect();
    vec![
        joined_name(keys),
        symbols.join(" / "),
        value,
        keys[0].unit.to_string(),
    ]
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
        vec![name.to_string(), sym.to_string(), value, unit.to_string()]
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
        row("water density", "ρ", f(p.water.density, 1), "kg/m³"),
        row("tow speed", "u₀", f(p.tow.speed, 2), "m/s"),
        row(
            "tow force forward / up",
            "f_cx / f_cz",
            format!("{} / {}", p.tow.f_cx, p.tow.f_cz),
            "N",
        ),
        row(
            "towing point forward of / above CB",
            "r_cx / h_c",
            format!("{} / {}", p.tow.r_cx, p.tow.h_c),
            "m",
        ),
        row(
            "elevators",
            "n × s",
            format!("{} × {}", e.count, e.area),
            "m²",
        ),
        match &e.foil {
            crate::model::ElevatorFoil::Linear => row(
                "lift / drag slope",
                "C_Lδ / C_Dδ",
                format!(
                    "{:.4} / {:.4}",
                    e.lift_slope.to_radians(),
                    e.drag_slope.to_radians()
                ),
                "1/deg",
            ),
            crate::model::ElevatorFoil::Table { chord, .. } => row(
                "foil table, chord",
                "c",
                format!(
                    "{}, {chord}",
                    crate::figures::foil_table_name(p).unwrap_or_default()
                ),
                "m",
            ),
        },
        row(
            "deflection limit",
            "δ_max",
            f(e.delta_max.to_degrees(), 1),
            "deg",
        ),
        row(
            "elevator lever arm aft of CB",
            "l_e",
            e.lever_arm.to_string(),
            "m",
        ),
        row(
            "PID gains",
            "K_p, K_d, K_i",
            format!("{}, {}, {}", k.kp, k.kd, k.ki),
            "deg/deg, deg/(deg/s), deg/(deg·s)",
        ),
    ];
    let b = &p.placement;
    rows.push(row(
        "placement box r_cx",
        "",
        format!("[{}, {}]", b.r_cx.lo, b.r_cx.hi),
        "m",
    ));
    rows.push(row(
        "placement box x_g",
        "",
        format!("[{}, {}]", b.x_g.lo, b.x_g.hi),
        "m",
    ));
    rows.push(row("required margin", "", f(b.required_margin, 1), "N·m"));
    doc.table(&["quantity", "symbol", "value", "unit"], rows);
    doc.heading(2, "Operating envelope");
    doc.table(
        &[
            "condition",
            "u [m/s]",
            "f_cx [N]",
            "f_cz [N]",
            "θ_d [deg]",
            "M_d [N·m]",
        ],
        p.envelope
            .iter()
            .map(|c| {
                vec![
                    c.name.clone(),
                    f(c.speed, 2),
                    f(c.f_cx, 1),
                    f(c.f_cz, 1),
                    f(c.pitch_target.to_degrees(), 1),
                    f(c.disturbance, 1),
                ]
            })
            .collect(),
    );
}
