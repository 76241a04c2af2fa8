//! # ahv-geometry: parameterized AHV configuration, surfaces and panel meshes
//!
//! Table 1 / Table 2 parameters of Li, Lin & Xu (2011) → validated configuration → structured
//! surface patches → panels (centroid, outward unit normal, area) in the geometry frame
//! (x aft, y starboard, z up, nose at the origin), PLOT3D / STL / SVG output.
//!
//! This crate is being built (issue 2): nothing here pretends to work yet.
