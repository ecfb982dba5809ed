//! Problem files that must be accepted or refused, and commands that must exit 2: the shared
//! assertions of the validation tests.

use super::{cli, stderr, stdout};
use towfish_opt::problem::{self, Problem, ProblemError};

/// `text` parsed, or a panic naming why it was rejected.
#[track_caller]
pub fn parsed(text: &str) -> Problem {
    problem::parse(text, "problem.toml").unwrap_or_else(|e| panic!("rejected: {e}"))
}

/// The messages of a rejected file (one per bad value), or a panic if it was accepted.
#[track_caller]
pub fn errors_of(text: &str) -> Vec<String> {
    match problem::parse(text, "problem.toml") {
        Err(ProblemError::Invalid { errors, .. }) => errors.iter().map(|e| e.to_string()).collect(),
        Err(other) => panic!("expected a validation error, got: {other}"),
        Ok(_) => panic!("accepted a file that must be rejected"),
    }
}

/// `text` is rejected with a message that starts with `prefix` and contains `reason`.
#[track_caller]
pub fn rejected_with(text: &str, prefix: &str, reason: &str) {
    let errors = errors_of(text);
    assert!(
        errors
            .iter()
            .any(|e| e.starts_with(prefix) && e.contains(reason)),
        "want `{prefix} ... {reason}` among {errors:#?}"
    );
}

/// Run the binary; assert exit 2, every `needle` in stderr, nothing on stdout.
#[track_caller]
pub fn exits_2(args: &[&str], needles: &[&str]) {
    let out = cli(args);
    let err = stderr(&out);
    assert_eq!(out.status.code(), Some(2), "{args:?}: {err}");
    for needle in needles {
        assert!(err.contains(needle), "{args:?}: want `{needle}` in: {err}");
    }
    assert!(stdout(&out).is_empty(), "{args:?}: {}", stdout(&out));
}
