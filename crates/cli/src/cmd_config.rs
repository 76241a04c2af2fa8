//! `ahv config default | check FILE` (issue 2).

use anyhow::{Result, bail};
use clap::Subcommand;

/// `ahv config` subcommands.
#[derive(Subcommand)]
pub(crate) enum ConfigCommand {
    /// Print the default vehicle configuration as TOML.
    Default,
    /// Check a configuration file and print every problem (field, value, allowed range).
    Check {
        /// The TOML file to check.
        file: std::path::PathBuf,
    },
}

pub(crate) fn run(_cmd: ConfigCommand) -> Result<()> {
    bail!("`ahv config` is not built yet (issue 2)")
}
