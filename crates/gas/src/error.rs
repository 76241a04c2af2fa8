//! The error type of `ahv-gas`: bad input only. Physics outcomes (detached shock, thermal
//! choking, expansion to vacuum) are status values in the result structs, never `Err`.

/// Why a gas relation refused its input.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum Error {
    /// An input is non-finite or lies outside the range where the relation is defined
    /// (Mach below 1 for a shock, γ ≤ 1, a negative flow deflection for a shock, ...).
    #[error("{field} = {value} is out of range: allowed {allowed}")]
    OutOfRange {
        /// The argument's name, with its unit suffix (`theta_rad`, `mach`, `gamma`).
        field: &'static str,
        /// The value that was passed.
        value: f64,
        /// The allowed range, in words.
        allowed: String,
    },
}

/// `Result` with this crate's [`Error`].
pub type Result<T> = std::result::Result<T, Error>;

impl Error {
    /// Whether the error is bad input: always (the crate has no other kind). Every crate's
    /// error answers the same question, so a front end classifies any of them in one way.
    pub fn is_input(&self) -> bool {
        match self {
            Error::OutOfRange { .. } => true,
        }
    }
}

/// An [`Error::OutOfRange`] for `field = value`, `allowed` in words.
pub fn out_of_range(field: &'static str, value: f64, allowed: impl Into<String>) -> Error {
    Error::OutOfRange {
        field,
        value,
        allowed: allowed.into(),
    }
}

/// Checks a ratio of specific heats: finite and `> 1`.
pub fn check_gamma(gamma: f64) -> Result<()> {
    if gamma.is_finite() && gamma > 1.0 {
        Ok(())
    } else {
        Err(out_of_range("gamma", gamma, "a finite value > 1"))
    }
}

/// Checks a Mach number: finite and `>= min` (pass 0 for any flow, 1 for a shock).
pub fn check_mach(field: &'static str, mach: f64, min: f64) -> Result<()> {
    if mach.is_finite() && mach >= min {
        Ok(())
    } else {
        Err(out_of_range(
            field,
            mach,
            format!("a finite value >= {min}"),
        ))
    }
}

/// Checks that `value` is finite and within `[lo, hi]` (`allowed` describes the range).
pub fn check_closed(
    field: &'static str,
    value: f64,
    lo: f64,
    hi: f64,
    allowed: &str,
) -> Result<()> {
    if value.is_finite() && value >= lo && value <= hi {
        Ok(())
    } else {
        Err(out_of_range(field, value, allowed))
    }
}
