//! `ahv model paper | eval` (issue 5).

use anyhow::{Result, bail};
use clap::Subcommand;

/// `ahv model` subcommands.
#[derive(Subcommand)]
pub(crate) enum ModelCommand {
    /// Write the paper's published Eqs. 2-13 as a model file.
    Paper,
    /// Evaluate a model file at one point.
    Eval,
}

pub(crate) fn run(_cmd: ModelCommand) -> Result<()> {
    bail!("`ahv model` is not built yet (issue 5)")
}
