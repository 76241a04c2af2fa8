//! # ahv-aero: inviscid hypersonic panel (local-inclination) aerodynamics
//!
//! Dahlem–Buck / Prandtl–Meyer on the airframe, tangent cone / expansion on wings and tail (the
//! paper's §4.2 mix), Newtonian and tangent wedge selectable; forces and moments; superposed
//! parallel sweeps over Mach, α, β, δe1, δe2, δr.
//!
//! This crate is being built (issue 3): nothing here pretends to work yet.

pub mod methods;
