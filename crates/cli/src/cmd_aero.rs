//! `ahv aero point | sweep | plot` (issue 3).

use anyhow::{Result, bail};
use clap::Subcommand;

/// `ahv aero` subcommands.
#[derive(Subcommand)]
pub(crate) enum AeroCommand {
    /// One flight condition.
    Point,
    /// A tensor-grid sweep into CSV.
    Sweep,
}

pub(crate) fn run(_cmd: AeroCommand) -> Result<()> {
    bail!("`ahv aero` is not built yet (issue 3)")
}
