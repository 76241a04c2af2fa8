//! # ahv-dynamics: 6-DOF flight over a curved Earth
//!
//! Eqs. 18–43 of Li, Lin & Xu (2011) with the corrected readings, integrators, trim, the flight
//! corridor (Eqs. 44–50), linearization and simulation logged to MCAP.
//!
//! This crate is being built (issue 6): nothing here pretends to work yet.
