//! The files of `ahv geometry`: PLOT3D, binary STL, the SVG picture and `geometry.json`.

use super::write_file as atomic_write;
use crate::geometry::{Deflections, Vehicle, plot3d, stl, summary::GeometrySummary, svg};
use anyhow::{Context, Result};

/// The names of the files [`write_files`] writes, in its folder.
pub const FILES: [&str; 4] = ["vehicle.xyz", "vehicle.stl", "vehicle.svg", "geometry.json"];

/// Writes vehicle.xyz, vehicle.stl, vehicle.svg and geometry.json of `vehicle` at the
/// deflections `d` into `out`; returns the summary of geometry.json.
///
/// # Errors
/// A file that cannot be written (its path in the message).
pub fn write_files(
    vehicle: &Vehicle,
    d: &Deflections,
    out: &std::path::Path,
) -> Result<GeometrySummary> {
    let mesh = vehicle.mesh(d);
    let picture = vehicle
        .with_target_panels(3000.min(vehicle.target_panels()))
        .mesh(d);
    let summary = GeometrySummary::new(vehicle, &mesh);
    std::fs::create_dir_all(out).with_context(|| format!("creating {}", out.display()))?;
    atomic_write(&out.join("vehicle.xyz"), plot3d::write(&mesh).as_bytes())?;
    atomic_write(&out.join("vehicle.stl"), &stl::write_binary(&mesh))?;
    atomic_write(&out.join("vehicle.svg"), svg::render(&picture).as_bytes())?;
    // Through a JSON value: keys sorted, as `ahv geometry` always wrote them.
    let mut text = serde_json::to_string_pretty(&serde_json::to_value(&summary)?)?;
    text.push('\n');
    atomic_write(&out.join("geometry.json"), text.as_bytes())?;
    Ok(summary)
}
