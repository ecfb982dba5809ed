//! Report section of the inputs: the problem's parameters with units, its hash, the envelope.

use super::document::Document;
use super::fmt::f;
use super::tables::{Column, Columns};
use crate::model::OperatingCondition;
use crate::problem::Problem;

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
        row("mass", "m", f(v.mass, 2), "kg"),
        row("pitch inertia about CB", "I_y", f(v.inertia_y, 2), "kg·m²"),
        row(
            "added mass surge / heave",
            "X_u̇ / Z_ẇ",
            format!("{} / {}", v.x_udot, v.z_wdot),
            "kg",
        ),
        row("added inertia pitch", "M_q̇", v.m_qdot.to_string(), "kg·m²"),
        row(
            "linear damping surge / heave",
            "X_u / Z_w",
            format!("{} / {}", v.x_u, v.z_w),
            "kg/s",
        ),
        row("linear damping pitch", "M_q", v.m_q.to_string(), "kg·m²/s"),
        row(
            "quadratic damping surge / heave",
            "X_|u|u / Z_|w|w",
            format!("{} / {}", v.x_uu, v.z_ww),
            "kg/m",
        ),
        row(
            "quadratic damping pitch",
            "M_|q|q",
            v.m_qq.to_string(),
            "kg·m²",
        ),
        row(
            "weight / buoyancy",
            "W / B",
            format!("{} / {}", v.weight, v.buoyancy),
            "N",
        ),
        row(
            "CG forward of / below CB",
            "x_g / z_g",
            format!("{} / {}", v.x_g, v.z_g),
            "m",
        ),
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
            .col("u [m/s]", |c| f(c.speed, 2))
            .col("f_cx [N]", |c| f(c.f_cx, 1))
            .col("f_cz [N]", |c| f(c.f_cz, 1))
            .col("θ_d [deg]", |c| f(c.pitch_target.to_degrees(), 1))
            .col("M_d [N·m]", |c| f(c.disturbance, 1))
            .table(&p.envelope),
    );
}
