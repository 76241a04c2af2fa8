//! Requests: the inputs both front ends fill, with their validation and defaults in one place.
//!
//! The CLI declares flags and the wheel declares keywords; both turn them into the values of
//! this module (or the crates' option structs it builds), so that an option means the same,
//! defaults to the same and is refused with the same message from either front end. A message
//! names the field as the interface spells it (`nose_radius_m`, `threads`: the wheel's
//! keyword; the flag is the same word with dashes, `--nose-radius-m`), its value and what is
//! allowed, and the error is an [`InputError`] (CLI exit code 2, `ahv.InputError`).
//!
//! - [`thread_pool`]: the worker pool of `--threads N` / `threads=N`.
//! - [`read_config`]: a vehicle configuration file, read and parsed (one reader for every
//!   command and keyword that takes one).
//! - [`aero`]: the viscous and rate options of the aero commands.
//! - [`dynamics`]: the vehicle options, the heating model, the corridor limits and the
//!   simulation's controller, inputs and gusts.
//! - [`fit`]: the twelve fits (folds, fit set or structure search), the CSV tables they read,
//!   and the report's held-out RE and control-effect sections.

pub mod aero;
pub mod dynamics;
pub mod fit;

use crate::error::InputError;
use std::path::Path;

/// The most worker threads a pool may have.
pub const MAX_THREADS: usize = 1024;

/// Every option default of the front ends, by the interface's name of the option (the wheel's
/// keyword; the CLI's flag is the same word with dashes): what `--help` shows and what the
/// wheel's signatures show (`ahv.DEFAULTS`; tests check both against this list).
pub fn defaults() -> Vec<(&'static str, serde_json::Value)> {
    use serde_json::json;
    let sigma = crate::montecarlo::Dispersion::DEFAULT;
    vec![
        ("boundary_layer", json!(aero::DEFAULT_BOUNDARY_LAYER)),
        ("axisymmetric", json!(aero::DEFAULT_AXISYMMETRIC)),
        (
            "transition_re_theta_over_mach",
            json!(aero::DEFAULT_TRANSITION_RE_THETA_OVER_MACH),
        ),
        ("rate_step", json!(aero::DEFAULT_RATE_STEP)),
        ("heating", json!(dynamics::HeatingKind::default().as_str())),
        ("q_max_pa", json!(dynamics::DEFAULT_Q_MAX_PA)),
        (
            "heating_max_w_m2",
            json!(dynamics::DEFAULT_HEATING_MAX_W_M2),
        ),
        ("dt_s", json!(dynamics::DEFAULT_DT_S)),
        ("rate_hz", json!(dynamics::DEFAULT_RATE_HZ)),
        ("step_time_s", json!(dynamics::DEFAULT_STEP_TIME_S)),
        ("ramp_s", json!(dynamics::DEFAULT_RAMP_S)),
        ("seed", json!(dynamics::DEFAULT_SEED)),
        ("sigma_lift", json!(sigma.c_lift)),
        ("sigma_drag", json!(sigma.c_drag)),
        ("sigma_thrust", json!(sigma.c_thrust)),
        ("sigma_pitch", json!(sigma.c_pitch)),
        ("folds", json!(fit::DEFAULT_FOLDS)),
        ("max_terms", json!(fit::DEFAULT_MAX_TERMS)),
        ("degree", json!(fit::DEFAULT_DEGREE)),
    ]
}

/// `field = value: allowed ...`, the one shape of a refused option.
pub fn invalid(field: &str, value: impl std::fmt::Display, allowed: &str) -> InputError {
    InputError(format!("{field} = {value}: allowed {allowed}"))
}

/// Checks that `value` is finite and inside `[lo, hi]` (`unit` follows the range in the
/// message).
pub fn within(field: &str, value: f64, lo: f64, hi: f64, unit: &str) -> Result<f64, InputError> {
    if value.is_finite() && value >= lo && value <= hi {
        Ok(value)
    } else {
        Err(invalid(field, value, &format!("{lo} to {hi}{unit}")))
    }
}

/// A thread count: 1 to [`MAX_THREADS`].
///
/// # Errors
/// Any other count (0 is refused: omit the option for one thread per core).
pub fn check_threads(n: i64) -> Result<usize, InputError> {
    match usize::try_from(n) {
        Ok(k) if (1..=MAX_THREADS).contains(&k) => Ok(k),
        _ => Err(invalid(
            "threads",
            n,
            &format!("1 to {MAX_THREADS} (omit it for one thread per core)"),
        )),
    }
}

/// The worker pool of `threads` threads (`None`: one per core). The outputs are the same for
/// any count (every parallel step is order-preserving).
///
/// # Errors
/// `threads` outside 1 to [`MAX_THREADS`] (0 is refused: omit the option for every core), or
/// a pool the system cannot start.
pub fn thread_pool(threads: Option<usize>) -> anyhow::Result<rayon::ThreadPool> {
    let mut b = rayon::ThreadPoolBuilder::new();
    if let Some(n) = threads {
        b = b.num_threads(check_threads(i64::try_from(n).unwrap_or(i64::MAX))?);
    }
    b.build()
        .map_err(|e| anyhow::anyhow!("starting a pool of {threads:?} threads: {e}"))
}

/// The configuration in the file `path` as written (parsed, not validated), or the default
/// vehicle's for `None`.
///
/// # Errors
/// A file that cannot be read or parsed, as `PATH: why` (bad input).
pub fn read_config(path: Option<&Path>) -> Result<crate::config::Config, InputError> {
    let Some(path) = path else {
        return Ok(crate::config::Config::default());
    };
    let text = std::fs::read_to_string(path)
        .map_err(|e| InputError(format!("{}: {e}", path.display())))?;
    crate::config::Config::from_toml_str(&text)
        .map_err(|e| InputError(format!("{}: {e}", path.display())))
}

/// [`read_config`], validated (every problem listed).
///
/// # Errors
/// As [`read_config`], and an invalid configuration.
pub fn read_valid_config(path: Option<&Path>) -> Result<crate::config::ValidConfig, InputError> {
    let name = path.map_or_else(
        || "default configuration".to_string(),
        |p| p.display().to_string(),
    );
    read_config(path)?
        .validate()
        .map_err(|e| InputError(format!("{name}: {e}")))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn threads_zero_and_too_many_are_refused_with_the_field() {
        for n in [0, MAX_THREADS + 1] {
            let e = thread_pool(Some(n)).unwrap_err().to_string();
            assert!(
                e.starts_with(&format!("threads = {n}: allowed 1 to 1024")),
                "{e}"
            );
            assert!(crate::error::is_input(&thread_pool(Some(n)).unwrap_err()));
        }
        assert_eq!(thread_pool(Some(2)).unwrap().current_num_threads(), 2);
        assert!(thread_pool(None).is_ok());
    }

    #[test]
    fn a_missing_config_file_is_bad_input_naming_the_path() {
        let e = read_config(Some(Path::new("/nonexistent/v.toml"))).unwrap_err();
        assert!(e.0.starts_with("/nonexistent/v.toml: "), "{}", e.0);
        assert!(read_config(None).is_ok());
    }
}
