//! Range checks and conversion of a parsed [`ProblemFile`] into the validated SI [`Problem`].
//! Every rejected value is reported with its key path, the value, and the reason.

use super::file::*;
use super::{NamedPoint, Problem};
use crate::model::*;
use crate::units::{deg_to_rad, per_deg_to_per_rad};

/// One rejected value: `key = value: reason`.
#[derive(Debug, Clone, PartialEq)]
pub struct FieldError {
    pub key: String,
    pub value: String,
    pub reason: String,
}

impl std::fmt::Display for FieldError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{} = {}: {}", self.key, self.value, self.reason)
    }
}

/// Collects every problem with the values of a file, so one run reports them all.
#[derive(Default)]
pub(super) struct Checker {
    errors: Vec<FieldError>,
}

impl Checker {
    pub(super) fn fail(
        &mut self,
        key: impl Into<String>,
        value: impl std::fmt::Display,
        reason: &str,
    ) {
        self.errors.push(FieldError {
            key: key.into(),
            value: value.to_string(),
            reason: reason.into(),
        });
    }

    /// Finite, and satisfying `ok`; returns the value for chaining.
    pub(super) fn check(
        &mut self,
        key: &str,
        v: f64,
        ok: impl Fn(f64) -> bool,
        reason: &str,
    ) -> f64 {
        if !v.is_finite() {
            self.fail(key, v, "must be a finite number");
        } else if !ok(v) {
            self.fail(key, v, reason);
        }
        v
    }

    pub(super) fn finite(&mut self, key: &str, v: f64) -> f64 {
        self.check(key, v, |_| true, "")
    }

    pub(super) fn positive(&mut self, key: &str, v: f64) -> f64 {
        self.check(key, v, |x| x > 0.0, "must be > 0")
    }

    pub(super) fn non_negative(&mut self, key: &str, v: f64) -> f64 {
        self.check(key, v, |x| x >= 0.0, "must be >= 0")
    }

    /// Hydrodynamic derivatives are negative by convention (added mass, damping).
    pub(super) fn non_positive(&mut self, key: &str, v: f64) -> f64 {
        self.check(
            key,
            v,
            |x| x <= 0.0,
            "must be <= 0 (SNAME sign convention: it opposes motion)",
        )
    }

    /// A horizon that is a whole number of RK4 steps `dt` (and at most [`MAX_STEPS`] of them).
    pub(super) fn whole_steps(&mut self, key: &str, horizon: f64, dt: f64) {
        if !(horizon.is_finite() && dt.is_finite() && dt > 0.0) {
            return;
        }
        let n = (horizon / dt).round();
        if (n * dt - horizon).abs() > 1e-9 * horizon {
            self.fail(
                key,
                horizon,
                &format!("must be a whole number of steps of simulation.dt_s = {dt}"),
            );
        } else if n > crate::model::MAX_STEPS as f64 {
            self.fail(
                key,
                horizon,
                &format!(
                    "needs {n:.0} steps of {dt} s; at most {} are allowed",
                    crate::model::MAX_STEPS
                ),
            );
        }
    }

    pub(super) fn interval(&mut self, key: &str, r: [f64; 2]) -> Interval {
        self.finite(&format!("{key}[0]"), r[0]);
        self.finite(&format!("{key}[1]"), r[1]);
        if r[0].is_finite() && r[1].is_finite() && r[0] > r[1] {
            self.fail(
                key,
                format!("[{}, {}]", r[0], r[1]),
                "lower end must not exceed upper end",
            );
        }
        Interval::new(r[0], r[1])
    }
}

/// Validate and convert. Returns every field error found, not just the first.
pub fn validate(f: ProblemFile) -> Result<Problem, Vec<FieldError>> {
    let mut c = Checker::default();
    if f.name.trim().is_empty() {
        c.fail("name", "\"\"", "must not be empty");
    }

    let v = &f.vehicle;
    let vehicle = Vehicle {
        mass: c.positive("vehicle.mass_kg", v.mass_kg),
        length: v
            .length_m
            .map_or(0.0, |x| c.positive("vehicle.length_m", x)),
        diameter: v
            .diameter_m
            .map_or(0.0, |x| c.positive("vehicle.diameter_m", x)),
        inertia_y: c.positive("vehicle.inertia_pitch_kgm2", v.inertia_pitch_kgm2),
        x_udot: c.non_positive("vehicle.added_mass_surge_kg", v.added_mass_surge_kg),
        z_wdot: c.non_positive("vehicle.added_mass_heave_kg", v.added_mass_heave_kg),
        m_qdot: c.non_positive("vehicle.added_mass_pitch_kgm2", v.added_mass_pitch_kgm2),
        x_u: c.non_positive("vehicle.damping_surge_kgps", v.damping_surge_kgps),
        z_w: c.non_positive("vehicle.damping_heave_kgps", v.damping_heave_kgps),
        m_q: c.non_positive("vehicle.damping_pitch_kgm2ps", v.damping_pitch_kgm2ps),
        x_uu: c.non_positive("vehicle.quad_damping_surge_kgpm", v.quad_damping_surge_kgpm),
        z_ww: c.non_positive("vehicle.quad_damping_heave_kgpm", v.quad_damping_heave_kgpm),
        m_qq: c.non_positive("vehicle.quad_damping_pitch_kgm2", v.quad_damping_pitch_kgm2),
        weight: c.positive("vehicle.weight_n", v.weight_n),
        buoyancy: c.non_negative("vehicle.buoyancy_n", v.buoyancy_n),
        x_g: c.finite("vehicle.cg_x_m", v.cg_x_m),
        z_g: c.finite("vehicle.cg_z_m", v.cg_z_m),
    };
    if v.mass_kg.is_finite() && v.weight_n.is_finite() && v.mass_kg > 0.0 {
        // W = m g with g between the poles' and the equator's values (±1 %).
        let g = v.weight_n / v.mass_kg;
        if !(9.7..=9.9).contains(&g) {
            c.fail(
                "vehicle.weight_n",
                v.weight_n,
                "must equal mass_kg x g (g = 9.7..9.9 m/s^2)",
            );
        }
    }
    let water = Water {
        density: c.positive("water.density_kgpm3", f.water.density_kgpm3),
    };

    let t = &f.tow;
    let tow = Tow {
        speed: c.positive("tow.speed_mps", t.speed_mps),
        f_cx: c.non_negative("tow.force_forward_n", t.force_forward_n),
        f_cz: c.positive("tow.force_up_n", t.force_up_n),
        r_cx: c.finite("tow.point_x_m", t.point_x_m),
        h_c: c.finite("tow.point_height_m", t.point_height_m),
    };

    let e = &f.elevators;
    if e.count < 1 {
        c.fail("elevators.count", e.count, "must be >= 1");
    }
    let max_defl = c.check(
        "elevators.max_deflection_deg",
        e.max_deflection_deg,
        |x| x > 0.0 && x <= 90.0,
        "must be in (0, 90]",
    );
    let elevators = Elevators {
        count: e.count.clamp(1, u32::MAX as i64) as u32,
        area: c.positive("elevators.area_m2", e.area_m2),
        lift_slope: per_deg_to_per_rad(
            c.positive("elevators.lift_slope_per_deg", e.lift_slope_per_deg),
        ),
        drag_slope: per_deg_to_per_rad(
            c.non_negative("elevators.drag_slope_per_deg", e.drag_slope_per_deg),
        ),
        delta_max: deg_to_rad(max_defl),
        lever_arm: c.positive("elevators.lever_arm_m", e.lever_arm_m),
    };

    let k = &f.controller;
    let controller = Controller {
        kp: c.non_negative("controller.kp", k.kp),
        kd: c.non_negative("controller.kd", k.kd),
        ki: c.non_negative("controller.ki", k.ki),
        anti_windup: k.anti_windup,
    };
    let actuator = Actuator {
        time_constant: f
            .actuator
            .time_constant_s
            .map(|x| c.positive("actuator.time_constant_s", x)),
        rate_limit: f
            .actuator
            .rate_limit_degps
            .map(|x| deg_to_rad(c.positive("actuator.rate_limit_degps", x))),
    };

    let placement = validate_placement(&mut c, &f.placement, &tow, &vehicle);
    let envelope = validate_envelope(&mut c, f.envelope.as_deref(), &tow);

    let mut points = Vec::with_capacity(f.point.len());
    for (i, p) in f.point.iter().enumerate() {
        let key = format!("point[{i}]");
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
            r_cx: c.finite(&format!("{key}.point_x_m"), p.point_x_m),
            x_g: c.finite(&format!("{key}.cg_x_m"), p.cg_x_m),
        });
    }

    let simulation = SimulationDefaults {
        dt: c.positive("simulation.dt_s", f.simulation.dt_s),
        horizon: c.positive("simulation.horizon_s", f.simulation.horizon_s),
        band: deg_to_rad(c.positive("simulation.band_deg", f.simulation.band_deg)),
    };
    let base = Design {
        r_cx: tow.r_cx,
        x_g: vehicle.x_g,
        h_c: tow.h_c,
        z_g: vehicle.z_g,
    };
    let ctx = super::scenario::Context {
        envelope: &envelope,
        controller: &controller,
        actuator: &actuator,
        simulation: &simulation,
        base,
    };
    let scenarios = super::scenario::validate_scenarios(&mut c, &f.scenario, &ctx);
    let tuning = f
        .tuning
        .as_ref()
        .map(|t| super::tuning::validate_tuning(&mut c, t, &envelope, &points, &simulation));

    if !c.errors.is_empty() {
        return Err(c.errors);
    }
    Ok(Problem {
        name: f.name,
        title: f.title.unwrap_or_default(),
        vehicle,
        water,
        tow,
        elevators,
        controller,
        actuator,
        placement,
        envelope,
        points,
        simulation,
        scenarios,
        tuning,
    })
}

/// An actuator table (`[actuator]` or a scenario's `actuator = {..}`).
pub(super) fn validate_actuator(c: &mut Checker, key: &str, a: &ActuatorFile) -> Actuator {
    Actuator {
        time_constant: a
            .time_constant_s
            .map(|x| c.positive(&format!("{key}.time_constant_s"), x)),
        rate_limit: a
            .rate_limit_degps
            .map(|x| deg_to_rad(c.positive(&format!("{key}.rate_limit_degps"), x))),
    }
}

fn validate_placement(
    c: &mut Checker,
    p: &PlacementFile,
    tow: &Tow,
    vehicle: &Vehicle,
) -> PlacementSpec {
    let r_cx = c.interval("placement.point_x_range_m", p.point_x_range_m);
    let x_g = c.interval("placement.cg_x_range_m", p.cg_x_range_m);
    let h_c = p
        .point_height_range_m
        .map(|r| c.interval("placement.point_height_range_m", r));
    let z_g = p
        .cg_z_range_m
        .map(|r| c.interval("placement.cg_z_range_m", r));
    let pick = |c: &mut Checker,
                key: &str,
                given: Option<f64>,
                range: Option<Interval>,
                fixed: f64| match (given, range) {
        (Some(v), Some(r)) => {
            let v = c.finite(key, v);
            if v.is_finite() && r.lo <= r.hi && !r.contains(v) {
                c.fail(
                    key,
                    v,
                    &format!("must lie in its placement range [{}, {}]", r.lo, r.hi),
                );
            }
            v
        }
        (Some(v), None) => {
            c.fail(
                key,
                v,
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
            "placement.preferred_point_x_m",
            p.preferred_point_x_m,
            Some(r_cx),
            tow.r_cx,
        ),
        x_g: pick(
            c,
            "placement.preferred_cg_x_m",
            p.preferred_cg_x_m,
            Some(x_g),
            vehicle.x_g,
        ),
        h_c: pick(
            c,
            "placement.preferred_point_height_m",
            p.preferred_point_height_m,
            h_c,
            tow.h_c,
        ),
        z_g: pick(
            c,
            "placement.preferred_cg_z_m",
            p.preferred_cg_z_m,
            z_g,
            vehicle.z_g,
        ),
    };
    PlacementSpec {
        required_margin: c.non_negative("placement.required_margin_nm", p.required_margin_nm),
        r_cx,
        x_g,
        h_c,
        z_g,
        preferred,
        margin_tolerance: c.non_negative("placement.margin_tolerance_nm", p.margin_tolerance_nm),
    }
}

fn validate_envelope(
    c: &mut Checker,
    conds: Option<&[ConditionFile]>,
    tow: &Tow,
) -> Vec<OperatingCondition> {
    let nominal = || OperatingCondition {
        name: "nominal".into(),
        speed: tow.speed,
        f_cx: tow.f_cx,
        f_cz: tow.f_cz,
        pitch_target: 0.0,
        disturbance: 0.0,
    };
    let Some(conds) = conds else {
        return vec![nominal()];
    };
    if conds.is_empty() {
        c.fail(
            "envelope",
            "[]",
            "must list at least one condition (leave it out for the nominal tow alone)",
        );
        return vec![nominal()];
    }
    let mut out = Vec::with_capacity(conds.len());
    for (i, k) in conds.iter().enumerate() {
        let key = format!("envelope[{i}]");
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
        let speed = k
            .speed_mps
            .map_or(tow.speed, |u| c.positive(&format!("{key}.speed_mps"), u));
        let rule = match k.force_forward_rule {
            ForwardRuleFile::SpeedSquared => ForwardForceRule::SpeedSquared,
            ForwardRuleFile::Constant => ForwardForceRule::Constant,
        };
        let f_cx = match k.force_forward_n {
            Some(f) => c.non_negative(&format!("{key}.force_forward_n"), f),
            None => forward_force_at(rule, tow, speed),
        };
        let f_cz = k
            .force_up_n
            .map_or(tow.f_cz, |f| c.positive(&format!("{key}.force_up_n"), f));
        let pitch = c.check(
            &format!("{key}.pitch_target_deg"),
            k.pitch_target_deg,
            |x| x.abs() < 45.0,
            "must be within (-45, 45)",
        );
        out.push(OperatingCondition {
            name: k.name.clone(),
            speed,
            f_cx,
            f_cz,
            pitch_target: deg_to_rad(pitch),
            disturbance: c.finite(&format!("{key}.disturbance_nm"), k.disturbance_nm),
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
