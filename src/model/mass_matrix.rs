//! Positive definiteness of the block of the mass matrix a translation mode integrates.
//!
//! M = [[m − X_u̇, 0, m z_g], [0, m − Z_ẇ, −m x_g], [m z_g, −m x_g, I_y − M_q̇]] (MODEL.md
//! section 5; `dynamics::terms::mass_matrix`). Held mode integrates the (3,3) entry alone,
//! heave the lower-right 2×2 block, free the whole matrix. With positive diagonal entries
//! (m − X_u̇, m − Z_ẇ > 0, which validation guarantees) the block is positive definite iff
//! its Schur complement on the pitch entry is positive:
//!
//!   I_y − M_q̇ − m² x_g² / (m − Z_ẇ) [heave, free] − m² z_g² / (m − X_u̇) [free] > 0.
//!
//! Otherwise q̇ has no (or a negative) effective inertia and the run ends in NaN.

use super::{Design, TranslationMode, Vehicle};

/// A mass-matrix block that is not positive definite, with the terms that decide it.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error(
    "mass matrix not positive definite in {} mode (I_y - M_qdot = {pitch_inertia:.4} kg m^2, \
     m^2 x_g^2/(m - Z_wdot) = {x_g_term:.4}, m^2 z_g^2/(m - X_udot) = {z_g_term:.4})",
    mode.name()
)]
pub struct MassMatrixError {
    pub mode: TranslationMode,
    /// I_y − M_q̇, kg·m².
    pub pitch_inertia: f64,
    /// m² x_g² / (m − Z_ẇ), kg·m² (0 in held mode).
    pub x_g_term: f64,
    /// m² z_g² / (m − X_u̇), kg·m² (0 unless free).
    pub z_g_term: f64,
}

impl MassMatrixError {
    /// The inertia the CG offsets take away from pitch, kg·m².
    pub fn coupling(&self) -> f64 {
        self.x_g_term + self.z_g_term
    }

    /// Whether the CG height z_g (rather than x_g) is the larger part of the coupling.
    pub fn z_g_dominates(&self) -> bool {
        self.z_g_term > self.x_g_term
    }
}

/// `Ok` when the block of M that `mode` integrates is positive definite at `design`.
pub fn check_mass_matrix(
    v: &Vehicle,
    design: &Design,
    mode: TranslationMode,
) -> Result<(), MassMatrixError> {
    let m = v.mass;
    // A diagonal entry ≤ 0 makes its Schur term infinite: never positive definite.
    let term = |offset: f64, diagonal: f64| {
        if diagonal > 0.0 {
            (m * offset).powi(2) / diagonal
        } else {
            f64::INFINITY
        }
    };
    let x_g_term = if mode.heave_free() {
        term(design.x_g, m - v.z_wdot)
    } else {
        0.0
    };
    let z_g_term = if mode.surge_free() {
        term(design.z_g, m - v.x_udot)
    } else {
        0.0
    };
    let pitch_inertia = v.inertia_y - v.m_qdot;
    // Rounding: a complement within 1e-12 of the pitch inertia counts as singular.
    if pitch_inertia - x_g_term - z_g_term > 1e-12 * pitch_inertia.abs() {
        Ok(())
    } else {
        Err(MassMatrixError {
            mode,
            pitch_inertia,
            x_g_term,
            z_g_term,
        })
    }
}
