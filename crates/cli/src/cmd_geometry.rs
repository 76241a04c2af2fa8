//! `ahv geometry` (issue 2): PLOT3D, STL, SVG and geometry.json of the vehicle.

use anyhow::Result;
use clap::Args;

use crate::util::{input_error, print_json};
use ahv::geometry::Deflections;

/// Arguments of `ahv geometry`.
///
/// Writes into --out (created if needed), each file atomically:
///   vehicle.xyz    PLOT3D multi-block whole 3-D grid (ASCII), one block per surface patch (nk = 1)
///   vehicle.stl    binary STL: the closed body + engine and the closed wings and tail, outward normals
///   vehicle.svg    top, side and front views and an oblique view
///   geometry.json  length_m, span_m, height_m, volume_m3, wetted_area_m2, planform_area_m2,
///                  panel_count, components (name -> panel count), systems, bounding box, ...
/// Geometry frame: x aft, y starboard, z up, nose tip at the origin, metres.
///
/// Examples:
///   ahv geometry --out geom
///   ahv geometry --config vehicle.toml --de1 10 --de2 10 --dr -5 --target-panels 20000 --out geom
#[derive(Args)]
#[command(verbatim_doc_comment)]
pub(crate) struct GeometryArgs {
    /// Vehicle configuration (TOML); the built-in default vehicle without it.
    #[arg(long)]
    config: Option<std::path::PathBuf>,
    /// Output folder.
    #[arg(long)]
    out: std::path::PathBuf,
    /// Left (port) wing deflection δe1 [deg], trailing edge down positive.
    #[arg(long, default_value_t = 0.0, allow_negative_numbers = true)]
    de1: f64,
    /// Right (starboard) wing deflection δe2 [deg], trailing edge down positive.
    #[arg(long, default_value_t = 0.0, allow_negative_numbers = true)]
    de2: f64,
    /// Vertical tail deflection δr [deg], trailing edge to port positive.
    #[arg(long, default_value_t = 0.0, allow_negative_numbers = true)]
    dr: f64,
    /// Approximate number of triangles (overrides [vehicle.mesh] target_panels; 200 to 2000000).
    #[arg(long)]
    target_panels: Option<usize>,
    /// Also print geometry.json on stdout.
    #[arg(long)]
    json: bool,
}

pub(crate) fn run(a: GeometryArgs) -> Result<()> {
    for (name, v) in [("de1", a.de1), ("de2", a.de2), ("dr", a.dr)] {
        if !v.is_finite() || v.abs() > 90.0 {
            return Err(input_error(format!(
                "--{name} {v}: allowed a deflection in [-90, 90] deg"
            )));
        }
    }
    let mut vehicle = ahv::request::read_valid_config(a.config.as_deref())?.vehicle;
    if let Some(n) = a.target_panels {
        if !(200..=2_000_000).contains(&n) {
            return Err(input_error(format!(
                "--target-panels {n}: allowed [200, 2000000]"
            )));
        }
        vehicle = vehicle.with_target_panels(n);
    }
    let d = Deflections::from_deg(a.de1, a.de2, a.dr);
    let summary = ahv::outputs::geometry::write_files(&vehicle, &d, &a.out)?;
    if a.json {
        print_json(&serde_json::to_value(&summary)?)?;
    }
    Ok(())
}
