//! Errors of the engine crate: bad input only. Physics outcomes (detached shock, unstart,
//! thermal choking) are [`crate::EngineStatus`] values, never errors.

use ahv_gas::atmosphere::AtmosphereError;

/// One problem with an input: the field, the value given and the allowed range.
#[derive(Clone, Debug, PartialEq, Eq, serde::Serialize)]
pub struct Problem {
    /// Field name as in the TOML section or the function argument (`engine.gamma`, `mach`).
    pub field: String,
    /// The value that was given, as text.
    pub value: String,
    /// The allowed range or set, as text.
    pub allowed: String,
}

impl Problem {
    pub(crate) fn new(field: &str, value: impl std::fmt::Display, allowed: &str) -> Self {
        Self {
            field: field.to_string(),
            value: value.to_string(),
            allowed: allowed.to_string(),
        }
    }
}

impl std::fmt::Display for Problem {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "{} = {} (allowed: {})",
            self.field, self.value, self.allowed
        )
    }
}

/// Why an engine evaluation could not start.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum Error {
    /// The `\[engine\]` configuration or the engine geometry has one or more invalid values
    /// (every problem found is listed).
    #[error("invalid engine configuration: {}", join(.0))]
    Config(Vec<Problem>),
    /// A flight-state argument is not finite or out of its allowed range (`phi < 0`, ...).
    #[error("invalid engine input: {0}")]
    Input(Problem),
    /// The altitude is outside the US76 range (0–86 km geometric).
    #[error(transparent)]
    Atmosphere(#[from] AtmosphereError),
    /// A gas relation refused its arguments (a bug guard: the chain validates them first).
    #[error(transparent)]
    Gas(#[from] ahv_gas::Error),
}

fn join(p: &[Problem]) -> String {
    p.iter()
        .map(|p| p.to_string())
        .collect::<Vec<_>>()
        .join("; ")
}

/// Result with the crate's [`Error`].
pub type Result<T> = std::result::Result<T, Error>;

impl Error {
    /// Whether the error is bad input: a configuration, a flight state or an altitude out of
    /// range are; a gas relation refusing arguments the chain validated is the tool's fault.
    pub fn is_input(&self) -> bool {
        match self {
            Error::Config(_) | Error::Input(_) | Error::Atmosphere(_) => true,
            Error::Gas(_) => false,
        }
    }
}
