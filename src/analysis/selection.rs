//! The scenarios of a `simulate` run once selected ([`super::select_scenarios`]): overridden,
//! checked to be runnable, and sorted by kind, each kind to its own runner. The CLI and Python
//! name the flag or keyword argument behind each refusal; the rules are here.

use super::overrides::{GridError, ModeOverride, ScenarioOverrides, check_grid};
use crate::model::{MassMatrixError, ScenarioKind, ScenarioSpec, check_mass_matrix};
use crate::problem::Problem;

/// Why overrides cannot be applied to a selection.
#[derive(Debug, Clone, PartialEq)]
pub enum OverrideError {
    /// [`ModeOverride::SixDof`] on a cable run (MODEL.md §10), which has no 6-DOF form.
    CableHasNoSixDofForm { scenario: String },
    /// Changes to 6-DOF runs ([`ScenarioOverrides::lateral`]) but no 6-DOF run among the
    /// `selected` scenarios (their names, comma-separated).
    LateralWithoutSixDof { selected: String },
}

/// `list` with the overrides `o` applied to each scenario, unless `o` asks for a 6-DOF run of a
/// cable run, or for changes to 6-DOF runs where there is none.
pub fn override_scenarios(
    list: &mut [ScenarioSpec],
    o: &ScenarioOverrides,
) -> Result<(), OverrideError> {
    if o.mode == Some(ModeOverride::SixDof)
        && let Some(c) = list.iter().find(|s| s.is_cable())
    {
        return Err(OverrideError::CableHasNoSixDofForm {
            scenario: c.name.clone(),
        });
    }
    for s in list.iter_mut() {
        o.apply(s);
    }
    if !o.lateral.is_empty() && !list.iter().any(ScenarioSpec::is_six_dof) {
        return Err(OverrideError::LateralWithoutSixDof {
            selected: names(list),
        });
    }
    Ok(())
}

/// Why an overridden scenario cannot run.
#[derive(Debug, Clone, PartialEq)]
pub enum RunnableError {
    /// Its time grid ([`check_grid`]).
    Grid(GridError),
    /// The mass-matrix block of its mode is not positive definite.
    MassMatrix {
        scenario: String,
        error: MassMatrixError,
    },
}

/// The overridden scenario `s` of `p` can run: its grid (with the samples every
/// `sample_interval` s, if asked) and the mass-matrix block of its mode.
pub fn check_runnable(
    p: &Problem,
    s: &ScenarioSpec,
    sample_interval: Option<f64>,
) -> Result<(), RunnableError> {
    check_grid(s, sample_interval).map_err(RunnableError::Grid)?;
    check_mass_matrix(&p.vehicle, &s.design, s.mode()).map_err(|error| RunnableError::MassMatrix {
        scenario: s.name.clone(),
        error,
    })
}

/// Scenarios sorted by kind, each list in the order given: each kind has its own runner, its
/// own table and its own CSV columns.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct ByKind {
    /// Constant tow force, the pitch plane alone (MODEL.md §5).
    pub pitch_plane: Vec<ScenarioSpec>,
    /// On the dynamic cable (MODEL.md §10).
    pub cable: Vec<ScenarioSpec>,
    /// Six degrees of freedom (MODEL.md §11).
    pub six_dof: Vec<ScenarioSpec>,
}

impl ByKind {
    pub fn of(list: Vec<ScenarioSpec>) -> Self {
        let mut out = Self::default();
        for s in list {
            match s.kind {
                ScenarioKind::PitchPlane { .. } => out.pitch_plane.push(s),
                ScenarioKind::Cable(_) => out.cable.push(s),
                ScenarioKind::SixDof(_) => out.six_dof.push(s),
            }
        }
        out
    }

    /// Each kind present, as "constant-tow-force runs (c, c_free)", "cable runs (…)",
    /// "6-DOF runs (…)", in that order.
    pub fn present(&self) -> Vec<String> {
        [
            ("constant-tow-force runs", &self.pitch_plane),
            ("cable runs", &self.cable),
            ("6-DOF runs", &self.six_dof),
        ]
        .iter()
        .filter(|(_, l)| !l.is_empty())
        .map(|(kind, l)| format!("{kind} ({})", names(l)))
        .collect()
    }
}

/// The names of `list`, comma-separated.
pub fn names(list: &[ScenarioSpec]) -> String {
    let names: Vec<&str> = list.iter().map(|s| s.name.as_str()).collect();
    names.join(", ")
}
