//! # ahv-gas: perfect-gas relations and the US Standard Atmosphere 1976
//!
//! The physics every other `ahv` crate shares, one copy of each relation (γ a parameter, default 1.4):
//! isentropic flow, normal and oblique shocks (weak root, detachment as a status), Prandtl–Meyer and
//! its inverse, Taylor–Maccoll cone flow, Rayleigh flow, and US76 to 86 km geometric altitude.
//! Formulas and validation numbers: `shared/reference/gasdynamics-and-panels.md` §1,
//! `scramjet.md` §4, `dynamics.md` §3.
//!
//! This crate is being built (issue 3, issue 6): nothing here pretends to work yet.

pub mod atmosphere;
