//! Outputs never overwrite inputs. Every command lists the files it reads ([`Input`]) and checks
//! each path it will write against them with [`refuse_overwrite`] before doing any work: the
//! same file (device and inode, so also through symbolic and hard links), the place a path that
//! does not exist yet would be created (its canonical directory and file name, following a
//! dangling symbolic link to where it points), and for a directory that is replaced whole,
//! every input inside it at any depth.

use std::os::unix::fs::MetadataExt;
use std::path::{Component, Path, PathBuf};

/// Where the built-in problem (`problems/kim2020.toml`, compiled into the binary) came from: a
/// command run without PROBLEM treats this file, when it exists, as its input.
pub const BUILTIN_PROBLEM_SOURCE: &str =
    concat!(env!("CARGO_MANIFEST_DIR"), "/problems/kim2020.toml");

/// A file a command reads.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Input {
    pub path: PathBuf,
    /// What it is, for messages: "problem file", ...
    pub role: &'static str,
}

impl Input {
    /// The inputs of a run on `problem`, or on the built-in problem (its source file, when it
    /// exists). Inputs read later (tables the problem file refers to) are pushed onto this list.
    pub fn of_problem(problem: Option<&Path>) -> Vec<Input> {
        match problem {
            Some(p) => vec![Input {
                path: p.to_path_buf(),
                role: "problem file",
            }],
            None if Path::new(BUILTIN_PROBLEM_SOURCE).exists() => vec![Input {
                path: PathBuf::from(BUILTIN_PROBLEM_SOURCE),
                role: "built-in problem's source file",
            }],
            None => Vec::new(),
        }
    }
}

/// How an output is written.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum OutputKind {
    /// One file, replaced atomically.
    File,
    /// A directory, replaced whole with everything in it.
    Directory,
}

/// An output path would overwrite an input.
#[derive(Debug, thiserror::Error)]
pub enum OverwriteError {
    #[error(
        "{flag} {output}: is the {role} {input}: refusing to overwrite an input (choose another path)"
    )]
    SameFile {
        flag: &'static str,
        output: String,
        role: &'static str,
        input: String,
    },
    #[error(
        "{flag} {output}: contains the {role} {input}, which replacing the directory would delete (choose another directory)"
    )]
    ContainsInput {
        flag: &'static str,
        output: String,
        role: &'static str,
        input: String,
    },
}

/// Refuse `output` (given with `flag`) when writing it, as `kind`, would overwrite or delete any
/// of `inputs`. Inputs that do not exist are skipped (reading them fails on its own).
pub fn refuse_overwrite(
    inputs: &[Input],
    flag: &'static str,
    output: &Path,
    kind: OutputKind,
) -> Result<(), OverwriteError> {
    let out_id = file_id(output);
    let out_place = landing_place(output);
    for input in inputs {
        let Ok(canonical) = std::fs::canonicalize(&input.path) else {
            continue;
        };
        let in_id = file_id(&canonical);
        let same = match (out_id, in_id) {
            (Some(o), Some(i)) => o == i,
            _ => out_place.as_deref() == Some(canonical.as_path()),
        };
        let error = |contains: bool| {
            let (output, role, input) = (
                output.display().to_string(),
                input.role,
                input.path.display().to_string(),
            );
            if contains {
                OverwriteError::ContainsInput {
                    flag,
                    output,
                    role,
                    input,
                }
            } else {
                OverwriteError::SameFile {
                    flag,
                    output,
                    role,
                    input,
                }
            }
        };
        if same {
            return Err(error(false));
        }
        if kind == OutputKind::Directory
            && let Some(o) = out_id
            && canonical.ancestors().skip(1).any(|a| file_id(a) == Some(o))
        {
            return Err(error(true));
        }
    }
    Ok(())
}

/// Device and inode of what `path` names (symbolic links followed), when it exists.
fn file_id(path: &Path) -> Option<(u64, u64)> {
    std::fs::metadata(path).ok().map(|m| (m.dev(), m.ino()))
}

/// The canonical path a write to `path` lands on (also when nothing exists there yet): dangling
/// symbolic links followed (at most 40, like the kernel), then the canonical parent directory
/// joined with the file name. `None` when the parent does not exist either.
pub fn landing_place(path: &Path) -> Option<PathBuf> {
    let mut p = path.to_path_buf();
    for _ in 0..40 {
        match std::fs::read_link(&p) {
            Ok(target) => p = p.parent().unwrap_or(Path::new(".")).join(target),
            Err(_) => break,
        }
    }
    let name = match p.components().next_back()? {
        Component::Normal(n) => n.to_owned(),
        _ => return std::fs::canonicalize(&p).ok(),
    };
    let parent = match p.parent() {
        Some(d) if !d.as_os_str().is_empty() => d,
        _ => Path::new("."),
    };
    Some(std::fs::canonicalize(parent).ok()?.join(name))
}
