//! The `geometry.json` summary (keys of INTERFACE.md plus extents and per-component counts).

use std::collections::BTreeMap;

use serde::Serialize;

use crate::mesh::Mesh;
use crate::vehicle::Vehicle;

/// The summary written as `geometry.json`.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct GeometrySummary {
    /// x extent of the mesh (m).
    pub length_m: f64,
    /// y extent (wing tip to wing tip) (m).
    pub span_m: f64,
    /// z extent (engine bottom to the tail tip) (m).
    pub height_m: f64,
    /// Enclosed volume (cross-section construction; equals the divergence-theorem volume) (m³).
    pub volume_m3: f64,
    /// Total surface area of all panels (m²).
    pub wetted_area_m2: f64,
    /// Body rectangle plus both wings, projected on x-y (undeflected) (m²).
    pub planform_area_m2: f64,
    /// Number of triangular panels.
    pub panel_count: usize,
    /// Number of structured patches (PLOT3D blocks).
    pub patch_count: usize,
    /// Component name → panel count.
    pub components: BTreeMap<String, usize>,
    /// Component name → Fig. 2 system (`aerodynamic`, `propulsion`).
    pub systems: BTreeMap<String, String>,
    /// Bounding box minimum (geometry frame) (m).
    pub bbox_min_m: [f64; 3],
    /// Bounding box maximum (m).
    pub bbox_max_m: [f64; 3],
    /// Σ A n (zero to rounding for the closed surface) (m²).
    pub vector_area_m2: [f64; 3],
    /// Reference area S (m²).
    pub s_ref_m2: f64,
    /// Reference length c_A (m).
    pub c_ref_m: f64,
    /// Lateral reference length b_A (m).
    pub b_ref_m: f64,
    /// Moment reference point (m).
    pub moment_ref_m: [f64; 3],
}

impl GeometrySummary {
    /// Summarises a vehicle's mesh.
    pub fn new(vehicle: &Vehicle, mesh: &Mesh) -> Self {
        let (lo, hi) = mesh.bounding_box();
        let counts = mesh.component_panel_counts();
        let components = mesh
            .components
            .iter()
            .zip(&counts)
            .map(|(c, n)| (c.name.clone(), *n))
            .collect();
        let systems = mesh
            .components
            .iter()
            .map(|c| {
                let s = match c.system {
                    crate::System::Aerodynamic => "aerodynamic",
                    crate::System::Propulsion => "propulsion",
                };
                (c.name.clone(), s.to_string())
            })
            .collect();
        let va = mesh.vector_area();
        let r = vehicle.reference();
        GeometrySummary {
            length_m: hi.x - lo.x,
            span_m: hi.y - lo.y,
            height_m: hi.z - lo.z,
            volume_m3: mesh.section_volume_m3.unwrap_or_else(|| mesh.volume_m3()),
            wetted_area_m2: mesh.wetted_area_m2(),
            planform_area_m2: vehicle.planform_area_m2(),
            panel_count: mesh.panels.len(),
            patch_count: mesh.patches.len(),
            components,
            systems,
            bbox_min_m: [lo.x, lo.y, lo.z],
            bbox_max_m: [hi.x, hi.y, hi.z],
            vector_area_m2: [va.x, va.y, va.z],
            s_ref_m2: r.s_m2,
            c_ref_m: r.c_m,
            b_ref_m: r.b_m,
            moment_ref_m: [r.moment_ref_m.x, r.moment_ref_m.y, r.moment_ref_m.z],
        }
    }
}
