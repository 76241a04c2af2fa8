//! # ahv-aero: inviscid hypersonic panel (local-inclination) aerodynamics
//!
//! Dahlem–Buck / Prandtl–Meyer on the airframe, tangent cone / expansion on wings and tail (the
//! paper's §4.2 mix), Newtonian and tangent wedge selectable; forces and moments; superposed
//! parallel sweeps over Mach, α, β, δe1, δe2, δr.
//!
//! ## Equations (gasdynamics-and-panels.md §2)
//! Frames: geometry x aft, y starboard, z up (nose at the origin); body x forward, y starboard,
//! z down, r_b = P(r_g − r_ref), P = diag(−1, 1, −1). The vehicle's velocity direction in the
//! geometry frame is v̂ = (−cos α cos β, sin β, −sin α cos β); a panel with outward unit normal n̂
//! has the impact angle sin δ = n̂·v̂ (δ > 0 windward: compression method; δ ≤ 0 leeward:
//! expansion method). Per panel ΔC_F = −Cp A P n̂ / S and ΔC_M = P(r − r_ref) × ΔC_F, divided by
//! (b, c, b) for (C_l, C_m, C_n). Wind axes: C_D = −(C_X cos α cos β + C_Y sin β + C_Z sin α cos β),
//! C_L = C_X sin α − C_Z cos α, C_side = −C_X cos α sin β + C_Y cos β − C_Z sin α sin β.
//! Cp (p − p∞), not p, is integrated, so open meshes and partial partitions are valid.
//!
//! ## Viscous forces and heating ([`viscous`], [`surface`])
//! Optional and local: each panel's boundary layer is a flat plate at the edge state of its
//! inviscid pressure (the shock its method implies, isentropic to the local pressure), with a
//! running length from the component's leading edge along the projected flow direction;
//! reference-temperature laminar and Van Driest II turbulent friction, transition by Re_θ/M_e,
//! Reynolds-analogy heating, fixed or radiative-equilibrium wall, Fay–Riddell stagnation heating
//! (relations in `ahv_gas::boundary_layer`). The shear per panel is added to the component sums
//! ([`viscous::ViscousLaws`] is a [`sweep::PressureLaws`]), so sweeps stay superposed and exact;
//! [`surface::write_vtu`] writes the per-panel fields for ParaView.
//!
//! ## Rate derivatives ([`rates`])
//! Body rates p, q, r add ω × (r − r_ref) to each panel's velocity (local inclination from the
//! local velocity, local dynamic pressure from its magnitude); C_l,p, C_m,q, C_n,r and the cross
//! terms are central differences in p̂ = p b/2V, q̂ = q c/2V, r̂ = r b/2V. The zero-rate
//! evaluations (points, sweeps) do not take this path.
#![warn(missing_docs)]

pub mod cases;
pub mod coefficients;
pub mod config;
pub mod error;
pub mod kernel;
mod laws;
mod mangler;
pub mod methods;
mod point;
pub mod rates;
mod report;
mod source;
pub mod surface;
pub mod sweep;
pub mod tm102610;
pub mod vehicle;
pub mod viscous;
mod viscous_config;

pub use nalgebra;

pub use coefficients::{Coefficients, Condition};
pub use config::{AeroConfig, MethodLaws, SideMethods};
pub use error::{Error, Result};
pub use kernel::{BodySums, PanelInput, PanelSet, RefGeometry};
