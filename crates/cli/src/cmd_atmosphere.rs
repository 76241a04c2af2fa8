//! `ahv atmosphere` (issue 6).

use anyhow::{Result, bail};
use clap::Args;

/// Arguments of `ahv atmosphere`.
#[derive(Args)]
pub(crate) struct AtmosphereArgs {
    /// Geometric altitude [km], 0 to 86.
    #[arg(long = "altitude-km", allow_hyphen_values = true)]
    altitude_km: f64,
    /// Print one JSON object.
    #[arg(long)]
    json: bool,
}

pub(crate) fn run(_a: AtmosphereArgs) -> Result<()> {
    bail!("`ahv atmosphere` is not built yet (issue 6)")
}
