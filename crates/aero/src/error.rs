//! The crate's error type: bad input only. Physics that cannot produce a value (a detached
//! shock, an expansion past ν_max) is a counted fallback, never an `Err`.

/// Errors of `ahv-aero`.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum Error {
    /// An input value is outside its allowed range (a flight condition, a reference length,
    /// a sweep axis). Carries the field, the value and the allowed range.
    #[error("{field} = {value}: allowed {allowed}")]
    Invalid {
        /// The field or argument name (with its unit suffix).
        field: String,
        /// The offending value, as text.
        value: String,
        /// The allowed range or set.
        allowed: String,
    },
    /// A gas-dynamics relation rejected its input (e.g. the per-Mach constants of the pressure
    /// methods at an unsupported Mach number or γ).
    #[error(transparent)]
    Gas(#[from] ahv_gas::Error),
    /// The geometry could not be built or read (an invalid STL file).
    #[error(transparent)]
    Geometry(#[from] ahv_geometry::Error),
}

impl Error {
    /// Shorthand for [`Error::Invalid`].
    pub fn invalid(field: &str, value: impl ToString, allowed: &str) -> Self {
        Error::Invalid {
            field: field.to_string(),
            value: value.to_string(),
            allowed: allowed.to_string(),
        }
    }

    /// Whether the error is bad input: always (an invalid flight condition, axis, method or
    /// viscous option, or the gas and geometry errors under them, which are input too).
    pub fn is_input(&self) -> bool {
        match self {
            Error::Invalid { .. } => true,
            Error::Gas(e) => e.is_input(),
            Error::Geometry(e) => e.is_input(),
        }
    }
}

/// Result with this crate's [`Error`].
pub type Result<T> = std::result::Result<T, Error>;
