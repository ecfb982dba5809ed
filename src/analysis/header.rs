//! What every run record of `simulate` starts with ([`RunHeader`]): the scenario, what kind of
//! run it was and how it ended. The pitch-plane run ([`super::ScenarioRun`]) and the 6-DOF run
//! ([`super::SixDofRun`]) serialise it flattened; the cable run ([`super::SeaRunSummary`]) by
//! hand, under its historical keys.

use serde::Serialize;

use crate::dynamics::SettlingStatus;
use crate::model::{ScenarioKind, TranslationMode};
use crate::seakeeping::CableRunOutcome;

/// The kind of a run, as the problem file's `mode` names it.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum RunKind {
    /// The pitch plane at a constant tow force, u ≡ u₀ and w ≡ 0 (MODEL.md §5).
    Held,
    /// The pitch plane, u ≡ u₀, heave free.
    Heave,
    /// The pitch plane, surge and heave free.
    Free,
    /// On the dynamic cable (MODEL.md §10).
    Cable,
    /// Six degrees of freedom (MODEL.md §11).
    #[serde(rename = "6dof")]
    SixDof,
}

impl RunKind {
    pub fn of(kind: &ScenarioKind) -> Self {
        match kind {
            ScenarioKind::PitchPlane { mode } => match mode {
                TranslationMode::Held => RunKind::Held,
                TranslationMode::Heave => RunKind::Heave,
                TranslationMode::Free => RunKind::Free,
            },
            ScenarioKind::Cable(_) => RunKind::Cable,
            ScenarioKind::SixDof(_) => RunKind::SixDof,
        }
    }

    /// The problem file's `mode` of this kind ("held", …, "cable", "6dof").
    pub fn name(self) -> &'static str {
        match self {
            RunKind::Held => "held",
            RunKind::Heave => "heave",
            RunKind::Free => "free",
            RunKind::Cable => "cable",
            RunKind::SixDof => "6dof",
        }
    }
}

impl std::fmt::Display for RunKind {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

/// The scenario a run record is of, its kind and how the run ended.
///
/// Serialised flattened (pitch-plane and 6-DOF runs) as `name`, `description`, `mode` (the
/// kind): the keys those records had before the header. `status` is left out there: their JSON
/// has always carried it as `metrics.settling_status`. The cable run writes its own keys.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct RunHeader {
    /// The scenario's name (the JSON key `name`; `scenario` in a cable run's, historically).
    pub name: String,
    pub description: String,
    /// The JSON key `mode` (historical: it was the translation mode before cable and 6-DOF
    /// runs).
    #[serde(rename = "mode")]
    pub kind: RunKind,
    /// How the run ended.
    #[serde(skip)]
    pub status: RunStatus,
}

/// How a run ended: for a pitch-plane or 6-DOF run θ's settling status, for a cable run
/// whether the cable stayed taut. Serialised as the inner status's name.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(untagged)]
pub enum RunStatus {
    Settling(SettlingStatus),
    Cable(CableRunOutcome),
}

impl RunStatus {
    /// The status's name in JSON and tables ("settled", …, "ok", "slack").
    pub fn as_str(self) -> &'static str {
        match self {
            RunStatus::Settling(s) => s.as_str(),
            RunStatus::Cable(s) => s.as_str(),
        }
    }
}
