//! Range checks and conversion of a parsed [`ProblemFile`] into the validated SI [`Problem`].
//! Every rejected value is reported with its key path, the value, and the reason.

use super::bounds::Num;
use super::checker::Checker;
use super::file::*;
use super::keys::{Key, actuator as A, controller as K, elevators as E, envelope as N};
use super::keys::{placement as P, point as PT, simulation as S};
use super::keys::{tow as T, vehicle as V, water as W};
use super::{FieldError, NamedPoint, Problem};
use crate::model::*;
use crate::units::{deg_to_rad, per_deg_to_per_rad};

/// Validate and convert. Returns every field error found, not just the first.
/// `base` is the problem file's directory (relative foil-table paths start there).
pub fn validate(
    f: ProblemFile,
    base: Option<&std::path::Path>,
) -> Result<Problem, Vec<FieldError>> {
    let mut c = Checker::default();
    if f.name.trim().is_empty() {
        c.fail("name", "\"\"", "must not be empty");
    }

    let v = &f.vehicle;
    let vehicle = Vehicle {
        mass: c.key(&V::MASS_KG, v.mass_kg),
        length: c.opt_key(&V::LENGTH_M, v.length_m).unwrap_or(0.0),
        diameter: c.opt_key(&V::DIAMETER_M, v.diameter_m).unwrap_or(0.0),
        inertia_y: c.key(&V::INERTIA_PITCH_KGM2, v.inertia_pitch_kgm2),
        x_udot: c.key(&V::ADDED_MASS_SURGE_KG, v.added_mass_surge_kg),
        z_wdot: c.key(&V::ADDED_MASS_HEAVE_KG, v.added_mass_heave_kg),
        m_qdot: c.key(&V::ADDED_MASS_PITCH_KGM2, v.added_mass_pitch_kgm2),
        x_u: c.key(&V::DAMPING_SURGE_KGPS, v.damping_surge_kgps),
        z_w: c.key(&V::DAMPING_HEAVE_KGPS, v.damping_heave_kgps),
        m_q: c.key(&V::DAMPING_PITCH_KGM2PS, v.damping_pitch_kgm2ps),
        x_uu: c.key(&V::QUAD_DAMPING_SURGE_KGPM, v.quad_damping_surge_kgpm),
        z_ww: c.key(&V::QUAD_DAMPING_HEAVE_KGPM, v.quad_damping_heave_kgpm),
        m_qq: c.key(&V::QUAD_DAMPING_PITCH_KGM2, v.quad_damping_pitch_kgm2),
        weight: c.key(&V::WEIGHT_N, v.weight_n),
        buoyancy: c.key(&V::BUOYANCY_N, v.buoyancy_n),
        x_g: c.key(&V::CG_X_M, v.cg_x_m),
        z_g: c.key(&V::CG_Z_M, v.cg_z_m),
    };
    if v.mass_kg.is_finite() && v.weight_n.is_finite() && v.mass_kg > 0.0 {
        // W = m g with g between the poles' and the equator's values (±1 %).
        let g = v.weight_n / v.mass_kg;
        if !(9.7..=9.9).contains(&g) {
            c.fail(
                V::WEIGHT_N.path,
                Num(v.weight_n),
                "must equal mass_kg x g (g = 9.7..9.9 m/s^2)",
            );
        }
    }
    let water = Water {
        density: c.key(&W::DENSITY_KGPM3, f.water.density_kgpm3),
        kinematic_viscosity: c.key(
            &W::KINEMATIC_VISCOSITY_M2PS,
            f.water.kinematic_viscosity_m2ps,
        ),
    };

    let t = &f.tow;
    let tow = Tow {
        speed: c.key(&T::SPEED_MPS, t.speed_mps),
        f_cx: c.key(&T::FORCE_FORWARD_N, t.force_forward_n),
        f_cz: c.key(&T::FORCE_UP_N, t.force_up_n),
        r_cx: c.key(&T::POINT_X_M, t.point_x_m),
        h_c: c.key(&T::POINT_HEIGHT_M, t.point_height_m),
    };

    let e = &f.elevators;
    let count = c.int_key(&E::COUNT, e.count);
    let max_defl = c.key(&E::MAX_DEFLECTION_DEG, e.max_deflection_deg);
    let mut elevators = Elevators {
        count: count as u32,
        area: c.key(&E::AREA_M2, e.area_m2),
        lift_slope: per_deg_to_per_rad(
            c.key(
                &E::LIFT_SLOPE_PER_DEG,
                e.lift_slope_per_deg
                    .unwrap_or(E::LIFT_SLOPE_PER_DEG.bound().lo),
            ),
        ),
        drag_slope: per_deg_to_per_rad(
            c.key(&E::DRAG_SLOPE_PER_DEG, e.drag_slope_per_deg.unwrap_or(0.0)),
        ),
        delta_max: deg_to_rad(max_defl),
        lever_arm: c.key(&E::LEVER_ARM_M, e.lever_arm_m),
        foil: ElevatorFoil::Linear,
    };
    let (foil, foil_source) = super::foil::validate_foil(&mut c, e, base, elevators.delta_max);
    elevators.foil = foil;

    let k = &f.controller;
    let controller = Controller {
        kp: c.key(&K::KP, k.kp),
        kd: c.key(&K::KD, k.kd),
        ki: c.key(&K::KI, k.ki),
        anti_windup: k.anti_windup,
    };
    let actuator = validate_actuator(&mut c, "actuator", &f.actuator);
    let lateral = super::lateral::validate_lateral(&mut c, &f);

    let mut placement = validate_placement(&mut c, &f.placement, &tow, &vehicle, max_defl);
    let cable = f
        .cable
        .as_ref()
        .and_then(|cf| super::cable::validate_cable(&mut c, cf, &water));
    let cables = Cables {
        file: f.cable.as_ref(),
        cable: cable.as_ref(),
        density: water.density,
    };
    let envelope = validate_envelope(&mut c, f.envelope.as_deref(), &tow, &cables);
    super::foil::check_stall(&mut c, &elevators, &water, &envelope);

    let mut points = Vec::with_capacity(f.point.len());
    for (i, p) in f.point.iter().enumerate() {
        let key = super::checker::entry_key("point", i, &p.name);
        if p.name.trim().is_empty() {
            c.fail(format!("{key}.name"), "\"\"", "must not be empty");
        }
        if f.point[..i].iter().any(|q| q.name == p.name) {
            c.fail(
                format!("{key}.name"),
                format!("{:?}", p.name),
                "duplicate point name",
            );
        }
        points.push(NamedPoint {
            name: p.name.clone(),
            r_cx: c.key_at(&key, &PT::POINT_X_M, p.point_x_m),
            x_g: c.key_at(&key, &PT::CG_X_M, p.cg_x_m),
        });
    }

    let simulation = SimulationDefaults {
        dt: c.key(&S::DT_S, f.simulation.dt_s),
        horizon: c.key(&S::HORIZON_S, f.simulation.horizon_s),
        band: deg_to_rad(c.key(&S::BAND_DEG, f.simulation.band_deg)),
    };
    let base = Design {
        r_cx: tow.r_cx,
        x_g: vehicle.x_g,
        h_c: tow.h_c,
        z_g: vehicle.z_g,
    };
    let sea_states = super::sea::validate_sea_states(&mut c, &f.sea_state);
    let ctx = super::scenario::Context {
        envelope: &envelope,
        controller: &controller,
        actuator: &actuator,
        simulation: &simulation,
        base,
        cables: super::cable_run::CableContext {
            cable: f.cable.as_ref(),
            sea_states: &sea_states,
        },
    };
    let scenarios = super::scenario::validate_scenarios(&mut c, &f.scenario, &ctx);
    let tuning = f.tuning.as_ref().map(|t| {
        super::tuning::validate_tuning(&mut c, t, &envelope, &points, &simulation, &ctx.cables)
    });

    let requirements = super::requirements::validate_requirements(
        &mut c,
        &f.requirements,
        &super::requirements::Context {
            tuning: tuning.as_ref(),
            cable: f.cable.as_ref(),
            sea_states: &sea_states,
            lateral_offset: f.elevators.lateral_offset_m,
            placement_margin: f.placement.required_margin_nm,
        },
    );
    // `margin_nm` and its alias `placement.required_margin_nm` set both.
    if let Some(m) = requirements.margin {
        placement.required_margin = m;
    }

    // Cross-key checks need every value they combine to be valid on its own.
    if c.errors.is_empty() {
        super::mass::check_mass_matrices(
            &mut c,
            &vehicle,
            &f.scenario,
            &scenarios,
            &points,
            &placement,
            tuning.as_ref(),
        );
        super::lateral::check_reserve_below_usable(
            &mut c,
            placement.roll_reserve,
            &elevators,
            &water,
            &envelope,
        );
    }
    if !c.errors.is_empty() {
        return Err(c.errors);
    }
    let lateral = lateral.resolve(&vehicle, &elevators, &water, tow.speed);
    Ok(Problem {
        name: f.name,
        title: f.title.unwrap_or_default(),
        vehicle,
        water,
        tow,
        lateral,
        elevators,
        controller,
        actuator,
        placement,
        envelope,
        points,
        simulation,
        scenarios,
        tuning,
        foil_source,
        cable,
        sea_states,
        requirements,
    })
}

/// An actuator table (`[actuator]` or a scenario's `actuator = {..}`).
pub(super) fn validate_actuator(c: &mut Checker, key: &str, a: &ActuatorFile) -> Actuator {
    Actuator {
        time_constant: a
            .time_constant_s
            .map(|x| c.key_at(key, &A::TIME_CONSTANT_S, x)),
        rate_limit: a
            .rate_limit_degps
            .map(|x| deg_to_rad(c.key_at(key, &A::RATE_LIMIT_DEGPS, x))),
    }
}

fn validate_placement(
    c: &mut Checker,
    p: &PlacementFile,
    tow: &Tow,
    vehicle: &Vehicle,
    max_deflection_deg: f64,
) -> PlacementSpec {
    let r_cx = c.interval_key(&P::POINT_X_RANGE_M, &p.point_x_range_m);
    let x_g = c.interval_key(&P::CG_X_RANGE_M, &p.cg_x_range_m);
    let h_c = p
        .point_height_range_m
        .as_ref()
        .map(|r| c.interval_key(&P::POINT_HEIGHT_RANGE_M, r));
    let z_g = p
        .cg_z_range_m
        .as_ref()
        .map(|r| c.interval_key(&P::CG_Z_RANGE_M, r));
    let pick = |c: &mut Checker,
                key: &Key,
                given: Option<f64>,
                range: Option<Interval>,
                fixed: f64| match (given, range) {
        (Some(v), Some(r)) => {
            let v = c.key(key, v);
            let key = key.path;
            if v.is_finite() && r.lo <= r.hi && !r.contains(v) {
                c.fail(
                    key,
                    Num(v),
                    &format!(
                        "must lie in its placement range [{}, {}]",
                        Num(r.lo),
                        Num(r.hi)
                    ),
                );
            }
            v
        }
        (Some(v), None) => {
            c.fail(
                key.path,
                Num(v),
                "has no placement range to lie in (set the matching *_range_m)",
            );
            fixed
        }
        (None, Some(r)) => r.centre(),
        (None, None) => fixed,
    };
    let preferred = Design {
        r_cx: pick(
            c,
            &P::PREFERRED_POINT_X_M,
            p.preferred_point_x_m,
            Some(r_cx),
            tow.r_cx,
        ),
        x_g: pick(
            c,
            &P::PREFERRED_CG_X_M,
            p.preferred_cg_x_m,
            Some(x_g),
            vehicle.x_g,
        ),
        h_c: pick(
            c,
            &P::PREFERRED_POINT_HEIGHT_M,
            p.preferred_point_height_m,
            h_c,
            tow.h_c,
        ),
        z_g: pick(
            c,
            &P::PREFERRED_CG_Z_M,
            p.preferred_cg_z_m,
            z_g,
            vehicle.z_g,
        ),
    };
    PlacementSpec {
        required_margin: c.key(
            &P::REQUIRED_MARGIN_NM,
            p.required_margin_nm
                .unwrap_or(P::REQUIRED_MARGIN_NM.real_default()),
        ),
        r_cx,
        x_g,
        h_c,
        z_g,
        preferred,
        margin_tolerance: c.key(&P::MARGIN_TOLERANCE_NM, p.margin_tolerance_nm),
        roll_reserve: super::lateral::roll_reserve(c, p, max_deflection_deg),
    }
}

/// The cable the envelope's entries may refer to: the file's `[cable]` (present at all), the
/// cable when its values are valid, and the water it hangs in.
struct Cables<'a> {
    file: Option<&'a CableFile>,
    cable: Option<&'a crate::cable::Cable>,
    density: f64,
}

impl Cables<'_> {
    /// The valid cable, when every value checked so far is valid too (cross-key results need
    /// every value they combine).
    fn usable(&self, c: &Checker) -> Option<&crate::cable::Cable> {
        self.cable.filter(|_| !c.has_errors())
    }
}

fn validate_envelope(
    c: &mut Checker,
    conds: Option<&[ConditionFile]>,
    tow: &Tow,
    cables: &Cables,
) -> Vec<OperatingCondition> {
    let nominal = |c: &mut Checker| OperatingCondition {
        name: "nominal".into(),
        speed: tow.speed,
        f_cx: tow.f_cx,
        f_cz: tow.f_cz,
        pitch_target: 0.0,
        disturbance: 0.0,
        cable: cables.usable(c).and_then(|cable| {
            super::cable::cable_at(
                c,
                "cable",
                cable,
                cables.density,
                (tow.speed, tow.f_cx, tow.f_cz),
                (None, None),
            )
        }),
    };
    let Some(conds) = conds else {
        return vec![nominal(c)];
    };
    if conds.is_empty() {
        c.fail(
            "envelope",
            "[]",
            "must list at least one condition (leave it out for the nominal tow alone)",
        );
        return vec![nominal(c)];
    }
    let mut out = Vec::with_capacity(conds.len());
    for (i, k) in conds.iter().enumerate() {
        let key = super::checker::entry_key("envelope", i, &k.name);
        if k.name.trim().is_empty() {
            c.fail(format!("{key}.name"), "\"\"", "must not be empty");
        }
        if conds[..i].iter().any(|q| q.name == k.name) {
            c.fail(
                format!("{key}.name"),
                format!("{:?}", k.name),
                "duplicate condition name",
            );
        }
        let rule = match k.force_forward_rule {
            ForwardRuleFile::SpeedSquared => ForwardForceRule::SpeedSquared,
            ForwardRuleFile::Constant => ForwardForceRule::Constant,
        };
        let f_cx_given = k
            .force_forward_n
            .map(|f| c.key_at(&key, &N::FORCE_FORWARD_N, f));
        let f_cz = k
            .force_up_n
            .map_or(tow.f_cz, |f| c.key_at(&key, &N::FORCE_UP_N, f));
        let cable_keys = super::cable::entry_keys(c, &key, k, cables.file);
        let speed = match (k.speed_mps, cable_keys, cables.usable(c)) {
            (None, (Some(length), Some(depth)), Some(cable)) => {
                super::cable::speed_for(c, &key, cable, cables.density, (length, depth), |u| {
                    (f_cx_given.unwrap_or(forward_force_at(rule, tow, u)), f_cz)
                })
            }
            (given, ..) => given.map_or(tow.speed, |u| c.key_at(&key, &N::SPEED_MPS, u)),
        };
        let f_cx = match f_cx_given {
            Some(f) => f,
            None => {
                // Derived: only worth a message about the speed when the scaling is what put
                // it out of range (a bad tow.force_forward_n is reported on its own key).
                let f = forward_force_at(rule, tow, speed);
                if rule == ForwardForceRule::SpeedSquared
                    && T::FORCE_FORWARD_N.bound().contains(tow.f_cx)
                    && f.is_finite()
                    && !T::FORCE_FORWARD_N.bound().contains(f)
                {
                    c.fail(
                        format!("{key}.speed_mps"),
                        Num(speed),
                        &format!(
                            "scales tow.force_forward_n to f_cx = {} N by the speed-squared \
                             rule; f_cx must be in {}",
                            Num(f),
                            T::FORCE_FORWARD_N.bound()
                        ),
                    );
                }
                f
            }
        };
        let pitch = c.key_at(&key, &N::PITCH_TARGET_DEG, k.pitch_target_deg);
        let disturbance = c.key_at(&key, &N::DISTURBANCE_NM, k.disturbance_nm);
        let cable = cables.usable(c).and_then(|cable| {
            super::cable::cable_at(
                c,
                &key,
                cable,
                cables.density,
                (speed, f_cx, f_cz),
                cable_keys,
            )
        });
        out.push(OperatingCondition {
            name: k.name.clone(),
            speed,
            f_cx,
            f_cz,
            pitch_target: deg_to_rad(pitch),
            disturbance,
            cable,
        });
    }
    out
}

/// The forward tow force of a condition at speed u when the file does not give it.
pub fn forward_force_at(rule: ForwardForceRule, tow: &Tow, speed: f64) -> f64 {
    match rule {
        ForwardForceRule::SpeedSquared => tow.f_cx * (speed / tow.speed).powi(2),
        ForwardForceRule::Constant => tow.f_cx,
    }
}
