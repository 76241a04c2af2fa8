//! `ahv engine point | sweep` (issue 4).

use anyhow::{Result, bail};
use clap::Subcommand;

/// `ahv engine` subcommands.
#[derive(Subcommand)]
pub(crate) enum EngineCommand {
    /// One operating point with its station list.
    Point,
    /// A tensor-grid sweep into CSV.
    Sweep,
}

pub(crate) fn run(_cmd: EngineCommand) -> Result<()> {
    bail!("`ahv engine` is not built yet (issue 4)")
}
