//! # ahv-scramjet: the integrated scramjet of the paper's §4.3
//!
//! Forebody oblique shocks as the inlet, a quasi-1-D combustor driven by the equivalence ratio δT,
//! the afterbody as the external nozzle; uninstalled and afterbody thrust, propulsive lift, drag and
//! moment, fuel flow; engine tables for the fits of Eqs. 8–13.
//!
//! This crate is being built (issue 4): nothing here pretends to work yet.
