//! One exception hierarchy at the boundary: `TowfishError` and its subclasses. Bad input
//! (what the CLI exits 2 on) is a `ProblemError` carrying the message and the key paths;
//! a negative answer that the library reports as an error (exit 1: no trim, a statically
//! infeasible tuning set) an `InfeasibleError`; a failing solver or integrator (exit 3) a
//! `SolverError`. Statuses that are values in the library stay values on the results.

use pyo3::create_exception;
use pyo3::exceptions::{PyException, PyOSError};
use pyo3::prelude::*;
use towfish_opt::analysis::TowError;
use towfish_opt::dynamics::SimError;
use towfish_opt::problem::ProblemError as LibProblemError;
use towfish_opt::report::ReportError;
use towfish_opt::seakeeping::CableRunError;
use towfish_opt::tuning::TuneError;

create_exception!(
    towfish_opt,
    TowfishError,
    PyException,
    "Base of every towfish-opt error."
);
create_exception!(
    towfish_opt,
    ProblemError,
    TowfishError,
    "Bad input: a problem file or dict, or an argument. `keys` lists the key paths rejected, \
     `errors` the (key, value, reason) of each."
);
create_exception!(
    towfish_opt,
    SolverError,
    TowfishError,
    "A solver or integrator failed (clarabel, the tuner's search, a non-finite state)."
);
create_exception!(
    towfish_opt,
    InfeasibleError,
    TowfishError,
    "The analysis has no answer for this design (no unsaturated trim, a statically \
     infeasible tuning scenario): the CLI's exit code 1 when it is an error."
);

/// A `ProblemError` with its key paths and (key, value, reason) triples.
pub fn bad_input(message: String, errors: Vec<(String, String, String)>) -> PyErr {
    Python::with_gil(|py| {
        let err = ProblemError::new_err(message);
        let keys: Vec<String> = errors.iter().map(|e| e.0.clone()).collect();
        let value = err.value(py);
        // Setting attributes on a fresh exception instance cannot fail.
        let _ = value.setattr("keys", keys);
        let _ = value.setattr("errors", errors);
        err
    })
}

/// A bad argument `key` = `value`: `reason`, worded as the library words a bad file value.
pub fn bad_arg(key: &str, value: impl std::fmt::Display, reason: &str) -> PyErr {
    let value = value.to_string();
    bad_input(
        format!("{key} = {value}: {reason}"),
        vec![(key.to_string(), value, reason.to_string())],
    )
}

pub fn problem(e: &LibProblemError) -> PyErr {
    let errors = match e {
        LibProblemError::Syntax { key, .. } => key
            .iter()
            .map(|k| (k.clone(), String::new(), e.to_string()))
            .collect(),
        LibProblemError::Invalid { errors, .. } => errors
            .iter()
            .map(|f| (f.key.clone(), f.value.clone(), f.reason.clone()))
            .collect(),
        LibProblemError::Read { .. } | LibProblemError::TooLarge { .. } => Vec::new(),
    };
    bad_input(e.to_string(), errors)
}

/// As the CLI's exit codes: bad set-up is bad input, no trim a negative answer, else failure.
pub fn sim(scenario: &str, e: &SimError) -> PyErr {
    let message = format!("scenario {scenario}: {e}");
    match e {
        SimError::InvalidSetup { field, value, .. } => bad_input(
            message.clone(),
            vec![(field.to_string(), value.to_string(), message)],
        ),
        SimError::RateLimitWithoutLag { .. } | SimError::TrimWithoutIntegral { .. } => {
            bad_input(message, Vec::new())
        }
        SimError::TrimInfeasible { .. }
        | SimError::TrimBeyondStall { .. }
        | SimError::NoTrim { .. } => InfeasibleError::new_err(message),
        _ => SolverError::new_err(message),
    }
}

pub fn cable(scenario: &str, e: &CableRunError) -> PyErr {
    match e {
        CableRunError::Sim(s) => sim(scenario, s),
        CableRunError::Invalid(_) => bad_input(format!("scenario {scenario}: {e}"), Vec::new()),
        CableRunError::Cable(_) | CableRunError::NonFinite { .. } => {
            SolverError::new_err(format!("scenario {scenario}: {e}"))
        }
    }
}

pub fn tune(e: &TuneError) -> PyErr {
    match e {
        TuneError::StaticallyInfeasible { .. } => InfeasibleError::new_err(e.to_string()),
        TuneError::Simulation {
            source, scenario, ..
        } => sim(scenario, source),
        TuneError::Sea { scenario, source } => cable(scenario, source),
        TuneError::Search { .. } | TuneError::Placement(_) => SolverError::new_err(e.to_string()),
        TuneError::NoSeaSet
        | TuneError::NoSpec
        | TuneError::UnknownPoint { .. }
        | TuneError::UnknownCondition { .. }
        | TuneError::MissingMaxMargin
        | TuneError::NoRollAuthority { .. } => bad_input(e.to_string(), Vec::new()),
    }
}

pub fn tow(e: &TowError) -> PyErr {
    match e {
        TowError::Cable(_) => SolverError::new_err(e.to_string()),
        _ => bad_input(e.to_string(), Vec::new()),
    }
}

pub fn report(e: &ReportError) -> PyErr {
    match e {
        ReportError::Tune(t) => tune(t),
        ReportError::Placement(_) | ReportError::Figure(_) => SolverError::new_err(e.to_string()),
        ReportError::Simulation { scenario, source } => sim(scenario, source),
        ReportError::Sea { scenario, source } => cable(scenario, source),
        ReportError::Tow(t) => tow(t),
        ReportError::Io { .. } => PyOSError::new_err(e.to_string()),
        ReportError::ForeignDirectory { .. } | ReportError::NotADirectory { .. } => {
            bad_input(e.to_string(), Vec::new())
        }
        ReportError::Map(m) => map(m),
        ReportError::Design(d) => design(d),
    }
}

/// A design-map error: a bad grid, bad gains or no sea set are bad input, a tune's error as
/// [`tune`].
pub fn map(e: &towfish_opt::design_map::MapError) -> PyErr {
    use towfish_opt::design_map::MapError;
    match e {
        MapError::Tune(t) => tune(t),
        MapError::Grid(_) | MapError::BadGain { .. } | MapError::NoSeaSet => {
            bad_input(e.to_string(), Vec::new())
        }
    }
}

/// A design error: as the analysis it came from (the CLI's exit codes); a failed edit of the
/// problem text is bad input.
pub fn design(e: &towfish_opt::design::DesignError) -> PyErr {
    use towfish_opt::design::DesignError;
    match e {
        DesignError::Placement(_) => SolverError::new_err(e.to_string()),
        DesignError::Tune(t) => tune(t),
        DesignError::Tow(t) => tow(t),
        DesignError::Map(m) => map(m),
        DesignError::Edit(_) => bad_input(e.to_string(), Vec::new()),
        DesignError::Simulation { scenario, source } => sim(scenario, source),
        DesignError::OtherProblem { .. } | DesignError::OtherVersion { .. } => {
            bad_input(e.to_string(), Vec::new())
        }
    }
}
