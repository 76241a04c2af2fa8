//! `ahv trim | corridor | linearize | simulate` (issue 6).

use anyhow::{Result, bail};
use clap::Args;

/// Arguments of `ahv trim`.
#[derive(Args)]
pub(crate) struct TrimArgs {
    /// Model file (`ahv-model/1` JSON).
    #[arg(long)]
    model: std::path::PathBuf,
}

/// Arguments of `ahv corridor`.
#[derive(Args)]
pub(crate) struct CorridorArgs {
    /// Model file (`ahv-model/1` JSON).
    #[arg(long)]
    model: std::path::PathBuf,
}

/// Arguments of `ahv linearize`.
#[derive(Args)]
pub(crate) struct LinearizeArgs {
    /// Model file (`ahv-model/1` JSON).
    #[arg(long)]
    model: std::path::PathBuf,
}

/// Arguments of `ahv simulate`.
#[derive(Args)]
pub(crate) struct SimulateArgs {
    /// Model file (`ahv-model/1` JSON).
    #[arg(long)]
    model: std::path::PathBuf,
}

pub(crate) fn run_trim(_a: TrimArgs) -> Result<()> {
    bail!("`ahv trim` is not built yet (issue 6)")
}

pub(crate) fn run_corridor(_a: CorridorArgs) -> Result<()> {
    bail!("`ahv corridor` is not built yet (issue 6)")
}

pub(crate) fn run_linearize(_a: LinearizeArgs) -> Result<()> {
    bail!("`ahv linearize` is not built yet (issue 6)")
}

pub(crate) fn run_simulate(_a: SimulateArgs) -> Result<()> {
    bail!("`ahv simulate` is not built yet (issue 6)")
}
