//! `towfish-opt design`: one recommended towfish that meets the problem's `[requirements]`,
//! verified end to end. A pipeline of steps, each recorded with its reason:
//!
//! 1. **placement** — the max-margin point of `place` (MODEL.md section 4);
//! 2. **elevators** — when no placement holds the required margin (or the envelope at all),
//!    the smallest area that does (the capacity LP), rounded up to [`AREA_STEP_M2`], and the
//!    placement again;
//! 3. **gains** — the settling tune over the tuning set and, with sea requirements, the sea
//!    tune; every gain set (file's, settling-tuned, sea-tuned) is screened on the tuning set's
//!    step runs and one nonlinear cable run per sea scenario, and the one that misses least is
//!    kept; with a settling requirement the max-margin point misses, the fastest point of the
//!    dynamic map that keeps the margin replaces it;
//! 4. **roll** — when the file asks for roll control (`[tuning] roll` or `heel_deg`), roll
//!    gains tuned on the chosen design (every linearised loop stable when `heading_stable`
//!    holds), weighed against no roll control;
//! 5. **verification** — every requirement judged on the final configuration with the
//!    nonlinear models ([`verify`]).
//!
//! Nothing is recommended that fails its own checks: the record's `meets_requirements` is
//! computed from the verdicts, and the report and the CLI only render the record.

pub mod exhibits;
mod pipeline;
pub mod record;
mod replay;
pub mod roll;
pub mod verify;
mod write;

pub use exhibits::{Exhibits, exhibits};
pub use pipeline::{AREA_STEP_M2, DesignOptions, Designed, design};
pub use record::{
    Configuration, DesignRecord, GainCandidate, GainsSource, PidGains, RequirementKind, RollSource,
    Sense, Step, StepKind, Verdict,
};
pub use replay::replay;
pub use verify::{Candidate, SeaRuns, mean_and_standard_error, on_design, verify, worst_margin};
pub use write::written_design;

/// Why a design could not be made (the requirements' failures are verdicts, not errors).
#[derive(Debug, thiserror::Error)]
pub enum DesignError {
    #[error(transparent)]
    Placement(#[from] crate::placement::PlacementError),
    #[error(transparent)]
    Tune(#[from] crate::tuning::TuneError),
    #[error("tow: {0}")]
    Tow(#[from] crate::analysis::TowError),
    #[error("dynamic map: {0}")]
    Map(#[from] crate::design_map::MapError),
    #[error("scenario {scenario}: {source}")]
    Simulation {
        scenario: String,
        source: crate::dynamics::SimError,
    },
    #[error(
        "the design record was made from another problem file (its SHA-256 {record}, this file's {file}): give the problem it was made from"
    )]
    OtherProblem { record: String, file: String },
    #[error(
        "the design record was made by towfish-opt {record}, this is {tool}: run `design` again"
    )]
    OtherVersion { record: String, tool: String },
    #[error("writing the design into the problem file: {0}")]
    Edit(String),
}
