//! `ahv reproduce`: the whole paper from the default vehicle in one run (issues 7, 14 and 25).
//!
//! The steps, the report and its Markdown live in the library (`ahv::reproduce`, which the
//! Python wheel's `ahv.reproduce` calls too); this module parses the options into an
//! `ahv::reproduce::ReproduceRequest`, hands the library the CLI's progress bars and maps its
//! errors to exit codes (bad input 2, a failed step 1 with the step's name).

use crate::util::CliProgress;
use ahv::reproduce::ReproduceRequest;
use anyhow::Result;
use clap::Args;
use std::path::PathBuf;

/// Arguments of `ahv reproduce`.
#[derive(Args)]
#[command(after_long_help = "\
Steps, in order (each timed; each is what the subcommand named beside it computes):
  geometry      as ahv geometry               → geometry/ (PLOT3D, STL, SVG = Fig. 1, geometry.json)
  aero          as ahv aero sweep --preset paper, ahv aero plot → aero.csv, Figs. 3-4
  engine        as ahv engine sweep (20-36 km: Table 6 lies below Table 3), ahv engine plot → engine.csv, Fig. 6
  fits          as ahv fit --aero --engine     → model_fitted.json, fit.md (Table 5 beside ours)
  paper model   as ahv model paper             → model_paper.json (default reading)
  per model     as ahv trim (Table 6 points), ahv corridor --check paper (Fig. 7),
                ahv linearize (eigenvalues at point 1), ahv simulate (MCAP + time histories)
  iterations    the design iteration of the default vehicle: each row a configuration patch
                through the same pipeline on the quick grids

Everything runs in this one process, the databases stay in memory (the CSVs are written for
the reader); a step that fails stops the run with exit code 1 and the step's name.

A vehicle without an engine (--preset winged-cone, or any [[vehicle.components]] config) runs
the steps that apply to it: geometry, the aero database and figures, the fits of the six aero
coefficients, and for --preset winged-cone the comparison with NASA TM-102610 (tm102610_comparison.svg).

Examples:
  ahv reproduce --out out            # the full run
  ahv reproduce --out out --quick    # coarse grids; same report structure
  ahv reproduce --preset winged-cone --out wc   # NASA's winged-cone against TM-102610")]
pub(crate) struct ReproduceArgs {
    /// Output folder for report.md and its figures (SVG) and tables (CSV, JSON, MCAP).
    #[arg(long, value_name = "DIR")]
    pub(crate) out: PathBuf,
    /// Coarse grids (same steps and report structure).
    #[arg(long)]
    pub(crate) quick: bool,
    /// Vehicle configuration (TOML); the built-in default vehicle without it.
    #[arg(long, value_name = "FILE.toml", conflicts_with = "preset")]
    pub(crate) config: Option<PathBuf>,
    /// A built-in vehicle instead of --config: `paper` (the default) or `winged-cone` (NASA
    /// TM-102610, aero only: geometry, aero database, aero fits and the comparison with the
    /// TM's published lift and pitching moment).
    #[arg(long, value_name = "NAME")]
    pub(crate) preset: Option<String>,
    /// Worker threads for the sweeps, fits and corridors (default: all cores).
    #[arg(long)]
    pub(crate) threads: Option<usize>,
}

pub(crate) fn run(a: ReproduceArgs) -> Result<()> {
    let req = ReproduceRequest {
        out: a.out,
        quick: a.quick,
        config: a.config,
        preset: a.preset,
        threads: a.threads,
    };
    ahv::reproduce::reproduce(&req, &CliProgress)?;
    Ok(())
}
