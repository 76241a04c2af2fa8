//! The files the front ends write, in one implementation for the CLI's subcommands, the Python
//! wheel and `ahv::reproduce`: geometry files, the aero sidecar and Figs. 3-4, Fig. 6, the
//! corridor CSV and Fig. 7, the MCAP log and time histories of a simulation, the fit report and
//! its figure, the figures of a design study. Every file goes through [`write_file`] (atomic,
//! see [`crate::io::atomic_write`]); the functions return [`anyhow::Result`] whose bad-input
//! causes are [`crate::error::InputError`].

pub mod aero;
pub mod dynamics;
pub mod engine;
pub mod fit;
pub mod geometry;
pub mod study;

use anyhow::{Context, Result};
use std::path::Path;

/// Writes `bytes` to `path` atomically ([`crate::io::atomic_write`]: a temporary file in the
/// same folder, fsync, rename). An interrupted run never leaves a truncated file under the final
/// name.
///
/// # Errors
/// The I/O error, after "writing PATH".
pub fn write_file(path: &Path, bytes: &[u8]) -> Result<()> {
    crate::io::atomic_write(path, bytes).with_context(|| format!("writing {}", path.display()))
}
