//! Problem files: parse (TOML, `deny_unknown_fields`), validate, and convert to the SI model.
//! The paper's problem (`problems/kim2020.toml`) is compiled in and used when no file is given.

pub mod bounds;
mod cable;
mod cable_run;
mod checker;
mod edit;
mod file;
mod foil;
pub mod keys;
mod lateral;
mod mass;
mod requirements;
mod scenario;
mod sea;
mod six_dof_run;
mod table;
mod tuning;
mod tuning_roll;
mod validate;

pub use checker::FieldError;
pub use edit::{with_gains, with_values};
pub use file::{
    DEFAULT_BAND_DEG, DEFAULT_DENSITY_KGPM3, DEFAULT_DT_S, DEFAULT_HORIZON_S,
    DEFAULT_MARGIN_TOLERANCE_NM,
};
pub use validate::forward_force_at;

use crate::model::*;
use std::path::Path;

/// The paper's problem file, as shipped in `problems/kim2020.toml`.
pub const KIM2020_TOML: &str = include_str!("../../problems/kim2020.toml");

/// A named (r_cx, x_g) point to evaluate, such as the paper's Table 3 cases.
#[derive(Debug, Clone, PartialEq)]
pub struct NamedPoint {
    pub name: String,
    /// r_cx, m.
    pub r_cx: f64,
    /// x_g, m.
    pub x_g: f64,
}

/// A validated problem: one vehicle, its tow, elevators, controller, placement goals and
/// operating envelope, all SI with angles in radians.
#[derive(Debug, Clone, PartialEq)]
pub struct Problem {
    pub name: String,
    pub title: String,
    pub vehicle: Vehicle,
    pub water: Water,
    pub tow: Tow,
    pub elevators: Elevators,
    /// Sway, roll and yaw data, the elevators' lateral offset, the fins and the roll PID
    /// (MODEL.md section 11), defaults resolved.
    pub lateral: Lateral,
    pub controller: Controller,
    pub actuator: Actuator,
    pub placement: PlacementSpec,
    pub envelope: Vec<OperatingCondition>,
    pub points: Vec<NamedPoint>,
    pub simulation: SimulationDefaults,
    pub scenarios: Vec<ScenarioSpec>,
    /// `[tuning]`, when the file has one.
    pub tuning: Option<TuningSpec>,
    /// The foil table file the problem read (`elevators.foil`), an input of every run.
    pub foil_source: Option<std::path::PathBuf>,
    /// `[cable]`, when the file has one (MODEL.md section 9).
    pub cable: Option<crate::cable::Cable>,
    /// `[[sea_state]]` entries, the irregular seas cable runs name (MODEL.md section 10).
    pub sea_states: Vec<crate::sea::SeaState>,
    /// `[requirements]` (all optional), what `design` verifies.
    pub requirements: crate::model::Requirements,
}

impl Problem {
    /// The vehicle's own design point: towing point and CG as given in the file.
    pub fn design(&self) -> Design {
        Design {
            r_cx: self.tow.r_cx,
            x_g: self.vehicle.x_g,
            h_c: self.tow.h_c,
            z_g: self.vehicle.z_g,
        }
    }

    /// A scenario at the problem's own design and first envelope condition, with the file's
    /// controller, actuator and simulation defaults: what `simulate` runs when the file names
    /// no scenario.
    pub fn default_scenario(&self) -> ScenarioSpec {
        let condition = self.envelope[0].clone();
        let disturbances = if condition.disturbance != 0.0 {
            vec![DisturbanceStep {
                magnitude: condition.disturbance,
                start: 0.0,
            }]
        } else {
            Vec::new()
        };
        ScenarioSpec {
            name: "default".into(),
            description: "the problem's design at its first operating condition".into(),
            design: self.design(),
            kind: ScenarioKind::PitchPlane {
                mode: TranslationMode::Held,
            },
            condition,
            disturbances,
            initial_trim: false,
            horizon: self.simulation.horizon,
            dt: self.simulation.dt,
            controller: self.controller.clone(),
            actuator: self.actuator.clone(),
            figures: Vec::new(),
        }
    }

    /// The sea state named `name`.
    pub fn sea_state(&self, name: &str) -> Option<&crate::sea::SeaState> {
        self.sea_states.iter().find(|s| s.name == name)
    }

    /// The scenario named `name`.
    pub fn scenario(&self, name: &str) -> Option<&ScenarioSpec> {
        self.scenarios.iter().find(|s| s.name == name)
    }

    /// A named point at the file's towing-point height and CG height.
    pub fn design_at(&self, r_cx: f64, x_g: f64) -> Design {
        Design {
            r_cx,
            x_g,
            ..self.design()
        }
    }
}

/// Why a problem file was rejected. Every variant maps to exit code 2 at the CLI.
#[derive(Debug, thiserror::Error)]
pub enum ProblemError {
    #[error("cannot read problem file {path}: {source}")]
    Read {
        path: String,
        source: std::io::Error,
    },
    #[error("{path}: larger than {} MiB", MAX_FILE_BYTES >> 20)]
    TooLarge { path: String },
    #[error("{source_name}:{line}:{column}: {message}{}", key.as_ref().map(|k| format!(" (at key `{k}`)")).unwrap_or_default())]
    Syntax {
        source_name: String,
        line: usize,
        column: usize,
        key: Option<String>,
        message: String,
    },
    #[error("{source_name}: invalid problem:\n{}", errors.iter().map(|e| format!("  {e}")).collect::<Vec<_>>().join("\n"))]
    Invalid {
        source_name: String,
        errors: Vec<FieldError>,
    },
}

/// The built-in paper problem.
pub fn kim2020() -> Problem {
    parse(KIM2020_TOML, "kim2020.toml (built in)").expect("the built-in problem file is valid")
}

/// Read and validate a problem file.
pub fn load(path: &Path) -> Result<Problem, ProblemError> {
    load_with_text(path).map(|(p, _)| p)
}

/// The largest problem file read (16 MiB): a bound on memory for `/dev/zero` or a wrong path.
pub const MAX_FILE_BYTES: u64 = 16 << 20;

/// Read and validate a problem file, keeping its text (for its hash, or to edit a copy).
pub fn load_with_text(path: &Path) -> Result<(Problem, String), ProblemError> {
    let text = read_capped(path)?;
    let p = parse_at(&text, &path.display().to_string(), path.parent())?;
    Ok((p, text))
}

/// Why [`read_text_capped`] failed.
pub(crate) enum CappedRead {
    Io(std::io::Error),
    TooLarge,
}

impl std::fmt::Display for CappedRead {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            CappedRead::Io(e) => e.fmt(f),
            CappedRead::TooLarge => write!(f, "larger than {} MiB", MAX_FILE_BYTES >> 20),
        }
    }
}

/// A file's text, refused beyond [`MAX_FILE_BYTES`] (reads at most one byte more).
pub(crate) fn read_text_capped(path: &Path) -> Result<String, CappedRead> {
    use std::io::Read;
    let file = std::fs::File::open(path).map_err(CappedRead::Io)?;
    let mut bytes = Vec::new();
    file.take(MAX_FILE_BYTES + 1)
        .read_to_end(&mut bytes)
        .map_err(CappedRead::Io)?;
    if bytes.len() as u64 > MAX_FILE_BYTES {
        return Err(CappedRead::TooLarge);
    }
    String::from_utf8(bytes).map_err(|e| {
        let at = e.utf8_error().valid_up_to();
        let bytes = e.as_bytes();
        let message = invalid_utf8_message(bytes, at);
        CappedRead::Io(std::io::Error::new(
            std::io::ErrorKind::InvalidData,
            message,
        ))
    })
}

/// Where the first invalid byte of a text that is not UTF-8 is: "invalid UTF-8 at line 44,
/// column 6 (byte 1693, 0xe9)"; the column counts characters of the valid text before it.
fn invalid_utf8_message(bytes: &[u8], at: usize) -> String {
    let before = std::str::from_utf8(&bytes[..at]).unwrap_or_default();
    let (line, column) = line_column(before, at);
    let shown = bytes
        .get(at)
        .map_or_else(String::new, |b| format!(", 0x{b:02x}"));
    format!(
        "invalid UTF-8 at line {line}, column {column} (byte {at}{shown}); the file must be UTF-8 text"
    )
}

/// The problem file's text, or the error naming it.
fn read_capped(path: &Path) -> Result<String, ProblemError> {
    read_text_capped(path).map_err(|e| match e {
        CappedRead::TooLarge => ProblemError::TooLarge {
            path: path.display().to_string(),
        },
        CappedRead::Io(source) => ProblemError::Read {
            path: path.display().to_string(),
            source,
        },
    })
}

/// Parse and validate problem-file text; `source_name` labels messages. A foil table named by
/// a relative path is looked up from the current directory (see [`parse_at`]).
pub fn parse(text: &str, source_name: &str) -> Result<Problem, ProblemError> {
    parse_at(text, source_name, None)
}

/// [`parse`] for a file in directory `base`: relative foil-table paths are resolved from it.
pub fn parse_at(
    text: &str,
    source_name: &str,
    base: Option<&Path>,
) -> Result<Problem, ProblemError> {
    let syntax = |e: toml::de::Error, key: Option<String>| {
        let (line, column) = e.span().map_or((0, 0), |s| line_column(text, s.start));
        let message = match e.span() {
            Some(span) if e.message() == "duplicate key" => duplicate_key_message(text, span),
            _ => e.message().to_string(),
        };
        ProblemError::Syntax {
            source_name: source_name.to_string(),
            line,
            column,
            key,
            message,
        }
    };
    let de = toml::de::Deserializer::parse(text).map_err(|e| syntax(e, None))?;
    let raw: file::ProblemFile = serde_path_to_error::deserialize(de).map_err(|e| {
        let path = named_entry_path(text, &e.path().to_string());
        syntax(e.into_inner(), (path != ".").then_some(path))
    })?;
    validate::validate(raw, base).map_err(|errors| ProblemError::Invalid {
        source_name: source_name.to_string(),
        errors,
    })
}

/// A key path into an array of named tables with the entry's name, as validation messages
/// write it: `scenario[13].actuator` → `scenario[13] (c_actuator).actuator`.
fn named_entry_path(text: &str, path: &str) -> String {
    for table in [
        "scenario",
        "envelope",
        "point",
        "sea_state",
        "tuning.actuator",
    ] {
        let Some(rest) = path.strip_prefix(table).and_then(|r| r.strip_prefix('[')) else {
            continue;
        };
        let Some((index, tail)) = rest.split_once(']') else {
            continue;
        };
        let Ok(i) = index.parse::<usize>() else {
            continue;
        };
        let Ok(doc) = toml::from_str::<toml::Table>(text) else {
            break;
        };
        let mut node = Some(&doc);
        let mut keys: Vec<&str> = table.split('.').collect();
        let last = keys.pop().expect("a table name");
        for k in keys {
            node = node.and_then(|t| t.get(k)).and_then(|v| v.as_table());
        }
        let name = node
            .and_then(|t| t.get(last))
            .and_then(|v| v.as_array())
            .and_then(|a| a.get(i))
            .and_then(|v| v.get("name"))
            .and_then(|v| v.as_str())
            .unwrap_or("");
        return format!("{}{tail}", checker::entry_key(table, i, name));
    }
    path.to_string()
}

/// "duplicate key `kp` in [controller]": the key the parser's span points at, and the table
/// header above it (none for a top-level key).
fn duplicate_key_message(text: &str, span: std::ops::Range<usize>) -> String {
    let Some(key) = text
        .get(span.clone())
        .map(str::trim)
        .filter(|k| !k.is_empty())
    else {
        return "duplicate key".into();
    };
    let before = &text[..span.start];
    let line_start = before.rfind('\n').map_or(0, |i| i + 1);
    let header = text[..line_start]
        .lines()
        .rev()
        .map(str::trim)
        .find(|l| {
            let name = l.trim_start_matches('[').trim_start();
            l.starts_with('[')
                && name.starts_with(|c: char| c.is_alphabetic() || "_\"'".contains(c))
        })
        .map(|l| match l.find('#') {
            Some(i) => l[..i].trim_end(),
            None => l,
        });
    let is_header = text[line_start..].trim_start().starts_with('[');
    match header {
        Some(h) if !is_header => format!("duplicate key `{key}` in {h}"),
        _ => format!("duplicate key `{key}`"),
    }
}

/// 1-based line and column of a byte offset.
fn line_column(text: &str, offset: usize) -> (usize, usize) {
    let before = &text[..offset.min(text.len())];
    let line = before.matches('\n').count() + 1;
    let column = before
        .rfind('\n')
        .map_or(before.len(), |i| before.len() - i - 1)
        + 1;
    (line, column)
}
