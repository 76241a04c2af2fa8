//! What the panel methods integrate: a [`MeshSource`] produces the aerodynamic components'
//! panels ([`ComponentPanels`]: name, [`Moves`], [`PartKind`]) at a deflection state, and
//! optionally their triangles ([`SurfaceMesh`]). A leaf below the pressure laws, the point and
//! sweep evaluations and the vehicle (re-exported from [`crate::sweep`]).

use crate::error::{Error, Result};
use crate::kernel::{EquivalentLength, PanelInput, PanelSet, RefGeometry};
use ahv_geometry::mesh::Deflections;

/// Which deflection the panels of a component depend on.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Moves {
    /// Fixed airframe: depends on (Mach, α, β) only.
    Fixed,
    /// The left (port) wing, δe1.
    De1,
    /// The right (starboard) wing, δe2.
    De2,
    /// The vertical tail, δr.
    Dr,
}

/// What kind of surface a component is, for the default method assignment (paper §4.2).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum PartKind {
    /// Forebody, ramps, upper and side surfaces, cowl: Dahlem–Buck / Prandtl–Meyer.
    Airframe,
    /// Wings and tail: tangent cone / expansion.
    LiftingSurface,
    /// Base faces: the base-pressure option.
    Base,
}

/// One aerodynamic component's panels at one deflection state.
#[derive(Clone, Debug)]
pub struct ComponentPanels {
    /// Component name (the key of the per-component breakdown).
    pub name: String,
    /// Which deflection moves it.
    pub moves: Moves,
    /// Kind of surface.
    pub kind: PartKind,
    /// Panels (geometry frame).
    pub panels: Vec<PanelInput>,
    /// Per panel, Mangler's equivalent-length ratios when the component is a body of
    /// revolution (its end disks' panels 1); `None`: the flat-plate boundary layer (wings, the
    /// paper's vehicle, STL meshes).
    pub equivalent_length: Option<Vec<EquivalentLength>>,
}

/// Appends `comp`'s panels (and equivalent lengths) to `set` as group `key`.
pub(crate) fn push_component(
    set: &mut PanelSet,
    key: usize,
    comp: &ComponentPanels,
    reference: &RefGeometry,
) -> Result<usize> {
    let g = set.push_group(key, comp.panels.iter().copied(), reference)?;
    if let Some(r) = &comp.equivalent_length {
        set.set_equivalent_length(g, r)?;
    }
    Ok(g)
}

/// The name this crate used for [`Deflections`] before it took geometry's type: the same type.
pub type DeflectionsRad = Deflections;

/// Checks each deflection is finite with |δ| ≤ 90° (the field names are the interface's,
/// `de1_deg`, ..., the value in degrees).
///
/// # Errors
/// [`Error::Invalid`] naming the first deflection out of range.
pub fn validate_deflections(d: &Deflections) -> Result<()> {
    for (name, v) in [
        ("de1_deg", d.de1_rad),
        ("de2_deg", d.de2_rad),
        ("dr_deg", d.dr_rad),
    ] {
        if !(v.is_finite() && v.abs() <= std::f64::consts::FRAC_PI_2 + 1e-12) {
            return Err(Error::invalid(name, v.to_degrees(), "-90 to 90"));
        }
    }
    Ok(())
}

/// Something that produces the aerodynamic components' panels for a deflection state: the
/// vehicle, a user mesh, a test case. Component names, order, kinds and `moves` must not
/// depend on the deflections, and a moving component's panels must depend only on its own
/// deflection.
pub trait MeshSource: Sync {
    /// Reference area, lengths and moment reference point.
    fn reference(&self) -> RefGeometry;
    /// The aerodynamic components (only those integrated: the paper's Fig. 2 partition) at
    /// `deflections`, in a fixed order.
    fn components(&self, deflections: &Deflections) -> Result<Vec<ComponentPanels>>;
    /// The triangles of the panels of [`components`](Self::components), in the same order
    /// (component by component), for surface output (`crate::surface`). `None` when the
    /// source has no triangle mesh (test cases built from bare panels).
    fn surface_mesh(&self, _deflections: &Deflections) -> Result<Option<SurfaceMesh>> {
        Ok(None)
    }
}

/// A triangle surface: vertices and vertex-index triangles (geometry frame, metres).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct SurfaceMesh {
    /// Vertices \[m\].
    pub vertices: Vec<nalgebra::Vector3<f64>>,
    /// Triangles (indices into `vertices`), one per panel, wound outward.
    pub triangles: Vec<[usize; 3]>,
}
