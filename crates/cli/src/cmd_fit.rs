//! `ahv fit` (issue 5).

use anyhow::{Result, bail};
use clap::Args;

/// Arguments of `ahv fit`.
#[derive(Args)]
pub(crate) struct FitArgs {
    /// Aerodynamic table (CSV of `ahv aero sweep`).
    #[arg(long)]
    aero: Option<std::path::PathBuf>,
}

pub(crate) fn run(_a: FitArgs) -> Result<()> {
    bail!("`ahv fit` is not built yet (issue 5)")
}
