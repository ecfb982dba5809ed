//! Placement of the towing point and CG as convex programs solved with clarabel (MODEL.md
//! section 3): the max-margin design point over an operating envelope and the smallest
//! elevator that keeps a required margin. Infeasible envelopes are a [`PlacementStatus`], not
//! an error; errors are for solver failures.

mod capacity;
mod convex;
mod max_margin;
mod space;

pub use capacity::{AREA_SLACK, AreaResult, minimum_area};
pub use convex::{ConvexProgram, ConvexSolution, Stage};
pub use max_margin::{
    BINDING_TOL_REL, ConditionMargin, MIN_STAGE2_TOL_REL, MaxMarginResult, PlacementStatus,
    WorstCaseOptimum, best_alone, max_margin, moment_scale, worst_case_lp,
};
pub use space::{DesignSpace, Var};

/// A convex program could not be solved.
#[derive(Debug, thiserror::Error)]
pub enum PlacementError {
    #[error("{stage}: clarabel ended with status {status}; {conditioning}")]
    Solver {
        stage: Stage,
        status: String,
        /// Which inputs set the data's extreme magnitudes.
        conditioning: String,
    },
    #[error("{stage}: clarabel rejected the problem data: {message}")]
    Setup { stage: Stage, message: String },
    #[error("the operating envelope has no conditions")]
    EmptyEnvelope,
}
