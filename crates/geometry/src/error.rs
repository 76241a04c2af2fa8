//! The crate's error type.

/// One problem found in a configuration: which field, what value it had, what is allowed.
#[derive(Clone, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub struct Problem {
    /// Dotted TOML path of the field, e.g. `vehicle.wing.span_m`.
    pub field: String,
    /// The offending value as written (or the values involved in a cross-field check).
    pub value: String,
    /// The allowed range or rule.
    pub allowed: String,
}

impl std::fmt::Display for Problem {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "{} = {}: allowed {}",
            self.field, self.value, self.allowed
        )
    }
}

/// Errors of `ahv-geometry`.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum Error {
    /// The TOML text could not be parsed into a configuration (syntax error, unknown key, wrong
    /// type). The message names the key and the line.
    #[error("configuration TOML: {0}")]
    Toml(String),
    /// The configuration parsed but some values are out of range or inconsistent: every problem
    /// found, not only the first.
    #[error("invalid vehicle configuration ({} problem(s)): {}", .0.len(), join_problems(.0))]
    Invalid(Vec<Problem>),
    /// An STL file could not be read (truncated binary, malformed ASCII, non-finite coordinates,
    /// no usable triangle).
    #[error("STL: {0}")]
    Stl(String),
}

fn join_problems(problems: &[Problem]) -> String {
    problems
        .iter()
        .map(Problem::to_string)
        .collect::<Vec<_>>()
        .join("; ")
}

/// `Result` with this crate's [`Error`].
pub type Result<T> = std::result::Result<T, Error>;

impl Error {
    /// Whether the error is bad input: always (an invalid or unparsable configuration, an
    /// unreadable STL file); the front ends report it as the user's (CLI exit code 2).
    pub fn is_input(&self) -> bool {
        match self {
            Error::Toml(_) | Error::Invalid(_) | Error::Stl(_) => true,
        }
    }
}
