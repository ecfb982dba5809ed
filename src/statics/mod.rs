//! The static pitching-moment balance of Kim et al. 2020, Eq. 5, generalised in MODEL.md section 3, and what
//! follows from it: analytic limits (Kim et al. 2020, Eq. 7–9) and the eight cases of Kim et al. 2020, Fig. 3;
//! and the roll statics of MODEL.md section 11 (stiffness, frequencies, the roll reserve's
//! pitch capacity).

mod balance;
mod cases;
mod limits;
mod roll;

pub use balance::{Balance, balance_coefficients};
pub use cases::{Case, CaseRow, case_of, case_table};
pub use limits::{AnalyticLimits, analytic_limits, band_interval};
pub use roll::{
    RollStatics, capacity_given_up, damped_frequency, roll_damping_ratio, roll_inertia,
    roll_natural_frequency, roll_statics, roll_stiffness,
};
