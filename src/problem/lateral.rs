//! The six-degree-of-freedom keys of a problem file (MODEL.md section 11): `[vehicle]`'s sway,
//! roll and yaw coefficients and `cg_y_m`, `elevators.lateral_offset_m`, `[fins]`, the roll
//! gains of `[controller]` and `placement.roll_reserve_deg`. Each given value is checked
//! against its bound; [`LateralKeys::resolve`] then starts from the body-of-revolution defaults
//! of [`Lateral::symmetric`] and overrides them with the values the file gives.

use super::bounds::{self as b, Num};
use super::checker::Checker;
use super::file::{PlacementFile, ProblemFile};
use super::keys::{controller as K, elevators as E, fins as F, placement as P, vehicle as V};
use crate::model::{Elevators, Lateral, OperatingCondition, RollController, Vehicle, Water};
use crate::units::deg_to_rad;

/// The lateral keys as given (each checked; `None`: unset, the default applies).
pub(super) struct LateralKeys {
    y_vdot: Option<f64>,
    k_pdot: Option<f64>,
    n_rdot: Option<f64>,
    y_v: Option<f64>,
    k_p: Option<f64>,
    n_r: Option<f64>,
    y_vv: Option<f64>,
    k_pp: Option<f64>,
    n_rr: Option<f64>,
    inertia_x: Option<f64>,
    inertia_z: Option<f64>,
    y_g: f64,
    elevator_offset: f64,
    fin_area: Option<f64>,
    fin_lever: Option<f64>,
    roll: RollController,
}

/// Why a roll gain needs an elevator offset.
const NO_ROLL_AUTHORITY: &str =
    "needs elevators.lateral_offset_m > 0 (the elevators have no roll authority)";

/// Check every lateral key of `f` against its bound, and the roll gains against the
/// elevators' offset (a roll PID needs y_e > 0).
pub(super) fn validate_lateral(c: &mut Checker, f: &ProblemFile) -> LateralKeys {
    let v = &f.vehicle;
    let keys = LateralKeys {
        y_vdot: c.opt_key(&V::ADDED_MASS_SWAY_KG, v.added_mass_sway_kg),
        k_pdot: c.opt_key(&V::ADDED_MASS_ROLL_KGM2, v.added_mass_roll_kgm2),
        n_rdot: c.opt_key(&V::ADDED_MASS_YAW_KGM2, v.added_mass_yaw_kgm2),
        y_v: c.opt_key(&V::DAMPING_SWAY_KGPS, v.damping_sway_kgps),
        k_p: c.opt_key(&V::DAMPING_ROLL_KGM2PS, v.damping_roll_kgm2ps),
        n_r: c.opt_key(&V::DAMPING_YAW_KGM2PS, v.damping_yaw_kgm2ps),
        y_vv: c.opt_key(&V::QUAD_DAMPING_SWAY_KGPM, v.quad_damping_sway_kgpm),
        k_pp: c.opt_key(&V::QUAD_DAMPING_ROLL_KGM2, v.quad_damping_roll_kgm2),
        n_rr: c.opt_key(&V::QUAD_DAMPING_YAW_KGM2, v.quad_damping_yaw_kgm2),
        inertia_x: c.opt_key(&V::INERTIA_ROLL_KGM2, v.inertia_roll_kgm2),
        inertia_z: c.opt_key(&V::INERTIA_YAW_KGM2, v.inertia_yaw_kgm2),
        y_g: c.key(&V::CG_Y_M, v.cg_y_m),
        elevator_offset: c.key(&E::LATERAL_OFFSET_M, f.elevators.lateral_offset_m),
        fin_area: f
            .fins
            .as_ref()
            .and_then(|fins| c.opt_key(&F::AREA_M2, fins.area_m2)),
        fin_lever: f
            .fins
            .as_ref()
            .and_then(|fins| c.opt_key(&F::LEVER_ARM_M, fins.lever_arm_m)),
        roll: RollController {
            kp: c.key(&K::ROLL_KP, f.controller.roll_kp),
            kd: c.key(&K::ROLL_KD, f.controller.roll_kd),
            ki: c.key(&K::ROLL_KI, f.controller.roll_ki),
        },
    };
    if keys.elevator_offset == 0.0 {
        let k = &keys.roll;
        for (key, gain) in [
            (K::ROLL_KP.path, k.kp),
            (K::ROLL_KD.path, k.kd),
            (K::ROLL_KI.path, k.ki),
        ] {
            // An out-of-bounds gain is reported by its bound already.
            if gain != 0.0 && b::GAIN.contains(gain) {
                c.fail(key, Num(gain), NO_ROLL_AUTHORITY);
            }
        }
    }
    keys
}

impl LateralKeys {
    /// The resolved lateral data: [`Lateral::symmetric`] at the file's elevator offset and
    /// tow speed u₀, each given key overriding its default. Needs valid `v`, `e` and `water`
    /// (the default K_p reads the foil's lift slope at 0).
    pub(super) fn resolve(&self, v: &Vehicle, e: &Elevators, water: &Water, u0: f64) -> Lateral {
        let d = Lateral::symmetric(v, e, water, u0, self.elevator_offset);
        Lateral {
            y_vdot: self.y_vdot.unwrap_or(d.y_vdot),
            k_pdot: self.k_pdot.unwrap_or(d.k_pdot),
            n_rdot: self.n_rdot.unwrap_or(d.n_rdot),
            y_v: self.y_v.unwrap_or(d.y_v),
            k_p: self.k_p.unwrap_or(d.k_p),
            n_r: self.n_r.unwrap_or(d.n_r),
            y_vv: self.y_vv.unwrap_or(d.y_vv),
            k_pp: self.k_pp.unwrap_or(d.k_pp),
            n_rr: self.n_rr.unwrap_or(d.n_rr),
            inertia_x: self.inertia_x.unwrap_or(d.inertia_x),
            inertia_z: self.inertia_z.unwrap_or(d.inertia_z),
            y_g: self.y_g,
            elevator_offset: self.elevator_offset,
            fin_area: self.fin_area.unwrap_or(d.fin_area),
            fin_lever: self.fin_lever.unwrap_or(d.fin_lever),
            roll: self.roll,
        }
    }
}

/// `placement.roll_reserve_deg` in radians: δ_a,res in [0, δ_max) (MODEL.md section 11), so
/// each elevator keeps some deflection for pitch. `max_deflection_deg` is the file's δ_max.
pub(super) fn roll_reserve(c: &mut Checker, p: &PlacementFile, max_deflection_deg: f64) -> f64 {
    let key = P::ROLL_RESERVE_DEG.path;
    let reserve = c.key(&P::ROLL_RESERVE_DEG, p.roll_reserve_deg);
    if b::ROLL_RESERVE_DEG.contains(reserve)
        && b::MAX_DEFLECTION_DEG.contains(max_deflection_deg)
        && reserve >= max_deflection_deg
    {
        c.fail(
            key,
            Num(reserve),
            &format!(
                "must be below elevators.max_deflection_deg = {} (each elevator keeps some \
                 deflection for pitch)",
                Num(max_deflection_deg)
            ),
        );
    }
    deg_to_rad(reserve)
}

/// The roll reserve leaves pitch some deflection at every condition of the envelope: below the
/// usable deflection δ_u = min(δ_max, α_s) at each condition's speed (MODEL.md sections 8 and
/// 11; a foil table can stall below δ_max). A cross-key check.
pub(super) fn check_reserve_below_usable(
    c: &mut Checker,
    reserve: f64,
    elevators: &Elevators,
    water: &Water,
    envelope: &[OperatingCondition],
) {
    if reserve <= 0.0 {
        return;
    }
    for cond in envelope {
        let Ok(u) = elevators.usable(cond.speed, water.kinematic_viscosity) else {
            continue;
        };
        if reserve >= u.deflection {
            c.fail(
                P::ROLL_RESERVE_DEG.path,
                Num((reserve.to_degrees() * 1e9).round() / 1e9),
                &format!(
                    "must be below the usable deflection {:.3} deg at envelope condition {:?} \
                     ({} m/s: the foil stalls there), so that pitch keeps some",
                    u.deflection.to_degrees(),
                    cond.name,
                    Num(cond.speed)
                ),
            );
            return;
        }
    }
}
