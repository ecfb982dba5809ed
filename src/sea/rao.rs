//! The tow point's heave response amplitude operator: a table of gain against wave frequency.

/// |RAO(ω)| of the ship's tow point in heave (m per m of wave amplitude), from a table of
/// (ω rad/s, gain) rows: linear between rows, constant beyond the first and the last.
#[derive(Debug, Clone, PartialEq)]
pub struct RaoTable {
    rows: Vec<(f64, f64)>,
}

/// Why an RAO table was refused; `row` counts from 0.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum RaoError {
    #[error("needs at least one row [omega_radps, gain]")]
    Empty,
    #[error("row {row}: omega {omega} rad/s and gain {gain} must be finite numbers")]
    NotFinite { row: usize, omega: f64, gain: f64 },
    #[error("row {row}: omega {omega} rad/s must not be negative")]
    NegativeFrequency { row: usize, omega: f64 },
    #[error("row {row}: gain {gain} must not be negative")]
    NegativeGain { row: usize, gain: f64 },
    #[error(
        "row {row}: omega {omega} rad/s must be above the previous row's {previous} rad/s (rows strictly ascending)"
    )]
    NotAscending {
        row: usize,
        omega: f64,
        previous: f64,
    },
}

impl RaoTable {
    /// A table from rows (ω rad/s strictly ascending, ≥ 0; gain finite, ≥ 0; at least one).
    pub fn new(rows: Vec<(f64, f64)>) -> Result<Self, RaoError> {
        if rows.is_empty() {
            return Err(RaoError::Empty);
        }
        for (row, &(omega, gain)) in rows.iter().enumerate() {
            if !(omega.is_finite() && gain.is_finite()) {
                return Err(RaoError::NotFinite { row, omega, gain });
            }
            if omega < 0.0 {
                return Err(RaoError::NegativeFrequency { row, omega });
            }
            if gain < 0.0 {
                return Err(RaoError::NegativeGain { row, gain });
            }
            if row > 0 && omega <= rows[row - 1].0 {
                return Err(RaoError::NotAscending {
                    row,
                    omega,
                    previous: rows[row - 1].0,
                });
            }
        }
        Ok(Self { rows })
    }

    /// The rows, (ω rad/s, gain).
    pub fn rows(&self) -> &[(f64, f64)] {
        &self.rows
    }

    /// |RAO(ω)|: linear interpolation, clamped (constant) outside the table.
    pub fn gain(&self, omega: f64) -> f64 {
        let rows = &self.rows;
        let (first, last) = (rows[0], rows[rows.len() - 1]);
        if omega <= first.0 {
            return first.1;
        }
        if omega >= last.0 {
            return last.1;
        }
        let i = rows.partition_point(|r| r.0 <= omega);
        let ((w0, g0), (w1, g1)) = (rows[i - 1], rows[i]);
        g0 + (g1 - g0) * (omega - w0) / (w1 - w0)
    }
}
