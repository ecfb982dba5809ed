//! `towfish_opt._native`: the PyO3 module under the `towfish_opt` Python package. A thin
//! boundary: each function calls the library functions the CLI calls and returns the same
//! serde JSON the CLI prints (`--json`), which the pure-Python layer wraps into result
//! objects; time series leave as NumPy arrays. Long analyses release the GIL.

mod analyses;
mod errors;
mod simulate;

use std::path::PathBuf;

use pyo3::prelude::*;
use towfish_opt::problem::{self, KIM2020_TOML, Problem};

/// A validated problem with the TOML text it was read from (and its path, when a file).
#[pyclass(module = "towfish_opt._native", frozen)]
pub struct NativeProblem {
    pub problem: Problem,
    pub text: String,
    pub path: Option<PathBuf>,
}

#[pymethods]
impl NativeProblem {
    /// Read and validate a problem file (a relative foil table is found beside it).
    #[staticmethod]
    fn load(path: PathBuf) -> PyResult<Self> {
        let (problem, text) = problem::load_with_text(&path).map_err(|e| errors::problem(&e))?;
        Ok(Self {
            problem,
            text,
            path: Some(path),
        })
    }

    /// A built-in problem by name: `kim2020`, the paper's vehicle.
    #[staticmethod]
    fn builtin(name: &str) -> PyResult<Self> {
        match name {
            "kim2020" => Ok(Self {
                problem: problem::kim2020(),
                text: KIM2020_TOML.to_string(),
                path: None,
            }),
            other => Err(errors::bad_arg(
                "name",
                other,
                "no such built-in problem (known: kim2020)",
            )),
        }
    }

    /// Parse and validate TOML text; `source_name` labels messages, `base_dir` is where a
    /// relative foil table is looked up (the current directory when `None`).
    #[staticmethod]
    #[pyo3(signature = (text, source_name = "<string>", base_dir = None))]
    fn from_toml(text: String, source_name: &str, base_dir: Option<PathBuf>) -> PyResult<Self> {
        let problem = problem::parse_at(&text, source_name, base_dir.as_deref())
            .map_err(|e| errors::problem(&e))?;
        Ok(Self {
            problem,
            text,
            path: None,
        })
    }

    #[getter]
    fn text(&self) -> &str {
        &self.text
    }

    #[getter]
    fn name(&self) -> &str {
        &self.problem.name
    }

    #[getter]
    fn title(&self) -> &str {
        &self.problem.title
    }

    #[getter]
    fn path(&self) -> Option<PathBuf> {
        self.path.clone()
    }

    /// The names of the `[[scenario]]`s, in the file's order.
    fn scenario_names(&self) -> Vec<String> {
        self.problem
            .scenarios
            .iter()
            .map(|s| s.name.clone())
            .collect()
    }

    /// The problem file's TOML as JSON text (tables as objects, keys sorted).
    fn to_json(&self) -> PyResult<String> {
        let value: serde_json::Value = toml::from_str(&self.text)
            .map_err(|e| errors::bad_input(format!("problem text: {e}"), Vec::new()))?;
        Ok(value.to_string())
    }
}

/// JSON text of a problem dict as TOML text (not validated here: `from_toml` does that).
#[pyfunction]
fn json_to_toml(json: &str) -> PyResult<String> {
    let value: serde_json::Value = serde_json::from_str(json)
        .map_err(|e| errors::bad_input(format!("problem dict: {e}"), Vec::new()))?;
    toml::to_string(&value).map_err(|e| {
        errors::bad_input(
            format!("problem dict: not representable as TOML ({e}); None has no TOML form"),
            Vec::new(),
        )
    })
}

#[pymodule]
fn _native(m: &Bound<'_, PyModule>) -> PyResult<()> {
    let py = m.py();
    m.add_class::<NativeProblem>()?;
    m.add_function(wrap_pyfunction!(json_to_toml, m)?)?;
    m.add_function(wrap_pyfunction!(analyses::place, m)?)?;
    m.add_function(wrap_pyfunction!(analyses::tune_gains, m)?)?;
    m.add_function(wrap_pyfunction!(analyses::report, m)?)?;
    m.add_function(wrap_pyfunction!(analyses::tow, m)?)?;
    m.add_function(wrap_pyfunction!(analyses::design_map, m)?)?;
    m.add_function(wrap_pyfunction!(analyses::design, m)?)?;
    m.add_function(wrap_pyfunction!(simulate::simulate, m)?)?;
    m.add("TowfishError", py.get_type::<errors::TowfishError>())?;
    m.add("ProblemError", py.get_type::<errors::ProblemError>())?;
    m.add("SolverError", py.get_type::<errors::SolverError>())?;
    m.add("InfeasibleError", py.get_type::<errors::InfeasibleError>())?;
    m.add("KIM2020_TOML", KIM2020_TOML)?;
    Ok(())
}
