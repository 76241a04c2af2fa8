//! The crate's error type: bad input or work that could not start. Physics outcomes (no trim,
//! divergence, leaving the model's range) are statuses, never errors.

/// Errors of `ahv-dynamics`.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum Error {
    /// An input value is outside its allowed range (field, value, allowed range).
    #[error("{field} = {} is invalid: allowed {allowed}", readable(*.value))]
    Invalid {
        /// Name of the field (with its unit suffix).
        field: String,
        /// The value given.
        value: f64,
        /// The allowed range, in words.
        allowed: String,
    },
    /// The inertia tensor is not physical (Γ = IxIz − Ixz² ≤ 0 or a triangle inequality fails)
    /// and the caller did not opt in to it.
    #[error(
        "inertia is not physical: ix = {ix_kg_m2}, iy = {iy_kg_m2}, iz = {iz_kg_m2}, ixz = {ixz_kg_m2} kg·m² \
         ({why}); |ixz| must be < sqrt(ix·iz) = {limit_kg_m2:.4} kg·m² — the paper prints 430, most likely a \
         misprint of 43; pass the explicit opt-in to use it anyway"
    )]
    NonPhysicalInertia {
        /// I_x [kg·m²].
        ix_kg_m2: f64,
        /// I_y [kg·m²].
        iy_kg_m2: f64,
        /// I_z [kg·m²].
        iz_kg_m2: f64,
        /// I_xz [kg·m²].
        ixz_kg_m2: f64,
        /// √(I_x I_z) [kg·m²].
        limit_kg_m2: f64,
        /// Which condition failed.
        why: String,
    },
    /// The atmosphere cannot be evaluated at this altitude.
    #[error(transparent)]
    Atmosphere(#[from] ahv_gas::atmosphere::AtmosphereError),
    /// The LQR design failed (the Riccati equation has no stabilizing solution here).
    #[error("LQR design failed: {0}")]
    Lqr(String),
    /// The trim needed by the request was not found (status given).
    #[error(
        "no usable trim at speed_m_s = {speed_m_s}, altitude_km = {altitude_km}: status {status}"
    )]
    NoTrim {
        /// Speed [m/s].
        speed_m_s: f64,
        /// Altitude \[km\].
        altitude_km: f64,
        /// The trim status word.
        status: String,
    },
    /// Writing the MCAP log failed.
    #[error("MCAP: {0}")]
    Mcap(#[from] mcap::McapError),
    /// JSON serialization failed.
    #[error("JSON: {0}")]
    Json(#[from] serde_json::Error),
}

/// `Result` with this crate's [`Error`].
pub type Result<T> = std::result::Result<T, Error>;

impl Error {
    /// Whether the error is bad input: an invalid option, an altitude outside the atmosphere
    /// and a non-physical inertia are; an LQR design failure, a missing trim, a log that
    /// cannot be written are not (the front ends: CLI exit code 1, `ahv.AhvError`).
    pub fn is_input(&self) -> bool {
        matches!(
            self,
            Error::Invalid { .. } | Error::Atmosphere(_) | Error::NonPhysicalInertia { .. }
        )
    }
}

/// Checks that `value` is finite and within `[lo, hi]`.
/// `v` as messages quote it: exponent form when very small or very large (`5e-324`).
fn readable(v: f64) -> String {
    if v != 0.0 && v.is_finite() && (v.abs() < 1e-4 || v.abs() >= 1e16) {
        format!("{v:e}")
    } else {
        format!("{v}")
    }
}

pub(crate) fn check_range(field: &str, value: f64, lo: f64, hi: f64, unit: &str) -> Result<()> {
    if value.is_finite() && value >= lo && value <= hi {
        Ok(())
    } else {
        Err(Error::Invalid {
            field: field.to_string(),
            value,
            allowed: format!("{lo} to {hi}{unit}"),
        })
    }
}
