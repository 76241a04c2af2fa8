//! # ahv: control-oriented modeling of air-breathing hypersonic vehicles
//!
//! A thin facade over the workspace crates, so that root `tests/` and `benches/` and downstream
//! users reach the whole toolchain through one dependency:
//!
//! | module | crate | what it holds |
//! |---|---|---|
//! | [`gas`] | `ahv-gas` | perfect-gas relations, US76 atmosphere |
//! | [`geometry`] | `ahv-geometry` | configuration, surfaces, panel meshes, PLOT3D/STL/SVG |
//! | [`aero`] | `ahv-aero` | panel pressure methods, forces and moments, sweeps |
//! | [`scramjet`] | `ahv-scramjet` | inlet, combustor, nozzle, engine tables |
//! | [`fit`] | `ahv-fit` | term-structured least squares, model files |
//! | [`dynamics`] | `ahv-dynamics` | 6-DOF, trim, corridor, linearization, MCAP |
//!
//! [`config`] holds the whole-file configuration (one TOML document, a section per crate);
//! [`operability`] joins the scramjet to the corridor (Eq. 48); [`pipeline`] chains the steps
//! (configuration → mesh → aero and engine databases → fits → trim, corridor, linearization,
//! simulation) as library calls, for the CLI, `ahv reproduce`, the wheel and design studies;
//! [`study`] runs design studies on it (sampling, per-design metrics, chunks for resume).
//! [`montecarlo`] flies seeded dispersed copies of a model with the nominal controller.
//! [`export`] writes a model file as a JSBSim aircraft or as C99 (issue 24).
//! [`io`] holds the one atomic file write that the front ends (CLI, Python wheel) share.
//! [`reproduce`] is `ahv reproduce` (the whole paper into a folder and `report.md`) as a call;
//! [`outputs`] writes the files the subcommands and [`reproduce`] share (figures drawn by
//! [`plot`]), [`progress`] is the progress hook of long work and [`error`] marks bad input.
//! [`request`] is the input side of the front ends: the options both the CLI and the wheel
//! take, validated and defaulted once (the same bad value gets the same message from both).

pub mod config;
pub mod error;
pub mod export;
pub mod fitcheck;
pub mod io;
pub mod montecarlo;
pub mod operability;
pub mod outputs;
pub mod pipeline;
pub mod plot;
pub mod progress;
pub mod reproduce;
pub mod request;
pub mod study;

pub use ahv_aero as aero;
pub use ahv_dynamics as dynamics;
pub use ahv_fit as fit;
pub use ahv_gas as gas;
pub use ahv_geometry as geometry;
pub use ahv_scramjet as scramjet;
