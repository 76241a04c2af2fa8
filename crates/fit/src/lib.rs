//! # ahv-fit: term-structured least squares and model files
//!
//! The `--terms` language, least squares (faer), constrained fits (clarabel), RE reports (Eq. 1,
//! Table 5), and the `ahv-model/1` file format for fitted and published models. Depends on no
//! physics crate: columns and term lists in, coefficients and model files out.
//!
//! This crate is being built (issue 5): nothing here pretends to work yet.
