//! The static pitching-moment balance of Kim et al. 2020, Eq. 5, generalised in MODEL.md section 3, and what
//! follows from it: analytic limits (Kim et al. 2020, Eq. 7–9) and the eight cases of Kim et al. 2020, Fig. 3.

mod balance;
mod cases;
mod limits;

pub use balance::{Balance, balance_coefficients};
pub use cases::{Case, CaseRow, case_of, case_table};
pub use limits::{AnalyticLimits, analytic_limits, band_interval};
