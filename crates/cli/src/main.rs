//! `ahv`: the command line of the ahv toolchain (see `docs/cli.md` for the contract).
//!
//! Every subcommand lives in its own module; `util` holds what they share (range syntax, atomic
//! writes, JSON output, thread pools, progress bars, the exit-code mapping). The computations,
//! the files they write and their figures are the library's (`ahv::pipeline`, `ahv::outputs`,
//! `ahv::plot`, `ahv::reproduce`).

mod cmd_aero;
mod cmd_atmosphere;
mod cmd_config;
mod cmd_dynamics;
mod cmd_engine;
mod cmd_export;
mod cmd_fit;
mod cmd_geometry;
mod cmd_model;
mod cmd_reproduce;
mod cmd_study;
mod util;

use clap::{Parser, Subcommand};
use std::process::ExitCode;

/// Control-oriented modeling of air-breathing hypersonic vehicles.
///
/// From a page of configuration parameters (Li, Lin & Xu, Chinese Journal of Aeronautics 24, 2011,
/// Tables 1-2) to geometry, panel aerodynamics, a scramjet model, fitted coefficient models and a
/// flyable 6-DOF model with trim, flight corridor, linearization and simulation.
///
/// Angles on the command line and in files are in degrees, everything else SI.
/// Exit codes: 0 success, 2 bad usage or bad input, 1 any other failure.
#[derive(Parser)]
#[command(name = "ahv", version, about, long_about, propagate_version = true)]
struct Cli {
    #[command(subcommand)]
    command: Command,
    /// No progress on stderr: neither the bar (on a terminal) nor the progress line every few
    /// seconds (otherwise). Errors and warnings still print.
    #[arg(long, short, global = true)]
    quiet: bool,
}

#[derive(Subcommand)]
enum Command {
    /// Print the default vehicle configuration or check a configuration file.
    #[command(subcommand)]
    Config(cmd_config::ConfigCommand),
    /// Build the vehicle geometry and write PLOT3D, STL, SVG and geometry.json.
    Geometry(cmd_geometry::GeometryArgs),
    /// Panel-method aerodynamics: one point, sweeps into tables, plots.
    #[command(subcommand)]
    Aero(cmd_aero::AeroCommand),
    /// Scramjet model: one operating point with its stations, or sweeps into tables.
    #[command(subcommand)]
    Engine(cmd_engine::EngineCommand),
    /// Least-squares fits: the twelve fits of Eqs. 2-13, or one column on any terms.
    Fit(cmd_fit::FitArgs),
    /// Model files: the paper's published model, evaluation of any model file.
    #[command(subcommand)]
    Model(cmd_model::ModelCommand),
    /// US Standard Atmosphere 1976 at one geometric altitude.
    Atmosphere(cmd_atmosphere::AtmosphereArgs),
    /// Level, wings-level cruise trim of a model file.
    Trim(cmd_dynamics::TrimArgs),
    /// Flight corridor (Eqs. 44-50) over a speed x altitude grid.
    Corridor(cmd_dynamics::CorridorArgs),
    /// Linearize the 6-DOF model about trim: A, B and eigenvalues.
    Linearize(cmd_dynamics::LinearizeArgs),
    /// Simulate the 6-DOF model from trim and log to MCAP.
    Simulate(cmd_dynamics::SimulateArgs),
    /// Reproduce the whole paper from the default vehicle into a report.
    Reproduce(cmd_reproduce::ReproduceArgs),
    /// Export a model file: a JSBSim aircraft or C99 code.
    #[command(subcommand)]
    Export(cmd_export::ExportCommand),
    /// Design study: many vehicles (parameters by config path) through the pipeline, a table of metrics.
    Study(cmd_study::StudyArgs),
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    util::set_quiet(cli.quiet);
    let result = match cli.command {
        Command::Config(c) => cmd_config::run(c),
        Command::Geometry(a) => cmd_geometry::run(a),
        Command::Aero(c) => cmd_aero::run(c),
        Command::Engine(c) => cmd_engine::run(c),
        Command::Fit(a) => cmd_fit::run(a),
        Command::Model(c) => cmd_model::run(c),
        Command::Atmosphere(a) => cmd_atmosphere::run(a),
        Command::Trim(a) => cmd_dynamics::run_trim(a),
        Command::Corridor(a) => cmd_dynamics::run_corridor(a),
        Command::Linearize(a) => cmd_dynamics::run_linearize(a),
        Command::Simulate(a) => cmd_dynamics::run_simulate(a),
        Command::Reproduce(a) => cmd_reproduce::run(a),
        Command::Study(a) => cmd_study::run(a),
        Command::Export(c) => cmd_export::run(c),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(err) => util::report_error(&err),
    }
}
