//! `ahv reproduce` (issue 7).

use anyhow::{Result, bail};
use clap::Args;

/// Arguments of `ahv reproduce`.
#[derive(Args)]
pub(crate) struct ReproduceArgs {
    /// Output folder for report.md and its figures and tables.
    #[arg(long)]
    out: std::path::PathBuf,
    /// Coarse grids that finish in seconds.
    #[arg(long)]
    quick: bool,
}

pub(crate) fn run(_a: ReproduceArgs) -> Result<()> {
    bail!("`ahv reproduce` is not built yet (issue 7)")
}
