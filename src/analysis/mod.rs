//! Whole analyses of a problem, gathered into serialisable results that the CLI prints as
//! tables or JSON (and the report renders). Field names carry their units; degrees appear
//! only here and above.

mod place;

pub use place::{CaseEntry, ConditionSummary, FixedArea, PlaceReport, PointCases, place};
