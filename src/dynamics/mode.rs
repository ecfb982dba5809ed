//! How much of the body's translation the model lets go (MODEL.md section 5).

use super::terms::mass_matrix;
use crate::model::{Design, Vehicle};
use nalgebra::{Matrix2, Matrix3};

pub use crate::model::TranslationMode;

impl TranslationMode {
    /// The inverse of the mass matrix restricted to the free rows, padded with zeros: ν̇ =
    /// M_mode⁻¹ (τ − Cν − Dν) leaves the held components exactly constant. `None` if the free
    /// block of M is singular.
    pub fn projected_inverse_mass(self, v: &Vehicle, d: &Design) -> Option<Matrix3<f64>> {
        let m = mass_matrix(v, d);
        match self {
            TranslationMode::Held => {
                let mqq = m[(2, 2)];
                (mqq != 0.0).then(|| Matrix3::from_diagonal(&[0.0, 0.0, 1.0 / mqq].into()))
            }
            TranslationMode::Heave => {
                let block = Matrix2::new(m[(1, 1)], m[(1, 2)], m[(2, 1)], m[(2, 2)]);
                let inv = block.try_inverse()?;
                let mut out = Matrix3::zeros();
                out.fixed_view_mut::<2, 2>(1, 1).copy_from(&inv);
                Some(out)
            }
            TranslationMode::Free => m.try_inverse(),
        }
    }
}
