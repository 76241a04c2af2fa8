//! `ahv geometry` (issue 2).

use anyhow::{Result, bail};
use clap::Args;

/// Arguments of `ahv geometry`.
#[derive(Args)]
pub(crate) struct GeometryArgs {
    /// Vehicle configuration (TOML); the built-in default vehicle without it.
    #[arg(long)]
    config: Option<std::path::PathBuf>,
    /// Output folder.
    #[arg(long)]
    out: std::path::PathBuf,
}

pub(crate) fn run(_a: GeometryArgs) -> Result<()> {
    bail!("`ahv geometry` is not built yet (issue 2)")
}
