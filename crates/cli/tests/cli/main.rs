//! Tests that run the `ahv` binary: exit codes, `--help`, one JSON object on stdout, CSV headers,
//! thread parity, atomic writes. One test binary, one module per area.

mod aero;
mod anymodel;
mod common;
mod components;
mod config;
mod dynamics;
mod engine;
mod export;
mod fit;
mod geometry;
mod hostile;
mod reports;
mod reproduce;
mod study;
mod viscous;
