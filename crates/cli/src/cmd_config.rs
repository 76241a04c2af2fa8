//! `ahv config default | check FILE` (issue 2), and the loader every `--config` flag uses.

use anyhow::{Context, Result};
use clap::Subcommand;
use std::path::Path;

use crate::util::{input_error, print_text};
use ahv::config::{Config, Error as ConfigError, ValidConfig};

/// `ahv config` subcommands.
#[derive(Subcommand)]
pub(crate) enum ConfigCommand {
    /// Print the default vehicle configuration as commented TOML.
    ///
    /// The paper's Table 1 and Table 2 values plus every choice the paper leaves open, each with
    /// a comment. Units are in the key names (_m, _deg, _kg, _kg_m2, _m2); x1_engine and the
    /// other Table 1 stations are fractions of l_body_m. Save it, edit it, pass it with --config:
    ///
    ///   ahv config default > vehicle.toml
    ///   ahv geometry --config vehicle.toml --out geom
    #[command(verbatim_doc_comment)]
    Default,
    /// Check a configuration file and print every problem (field, value, allowed range).
    ///
    /// Exit code 0 when the file is valid, 2 when it is not TOML, has an unknown key or a wrong
    /// type, or when any value is out of range (all problems are listed, not only the first).
    /// Omitted keys take their defaults.
    ///
    ///   ahv config check vehicle.toml
    #[command(verbatim_doc_comment)]
    Check {
        /// The TOML file to check.
        file: std::path::PathBuf,
    },
}

pub(crate) fn run(cmd: ConfigCommand) -> Result<()> {
    match cmd {
        ConfigCommand::Default => print_text(&ahv::config::default_toml()),
        ConfigCommand::Check { file } => {
            let cfg = load_config(Some(&file))?;
            let v = &cfg.vehicle;
            print_text(&format!(
                "ok: {}: vehicle L = {} m, {} target panels",
                file.display(),
                v.length_m(),
                v.target_panels()
            ))
        }
    }
}

/// Reads and validates a whole-file configuration; `None` gives the built-in default vehicle.
/// Bad files are input errors (exit 2) listing every problem.
pub(crate) fn load_config(path: Option<&Path>) -> Result<ValidConfig> {
    let cfg = match path {
        None => Config::default(),
        Some(p) => {
            let text = std::fs::read_to_string(p)
                .with_context(|| format!("reading configuration {}", p.display()))
                .map_err(|e| input_error(format!("{e:#}")))?;
            Config::from_toml_str(&text)
                .map_err(|e| input_error(format!("{}: {e}", p.display())))?
        }
    };
    cfg.validate().map_err(|e| {
        let name = path.map_or_else(
            || "default configuration".to_string(),
            |p| p.display().to_string(),
        );
        match e {
            ConfigError::Invalid(_) | ConfigError::Toml(_) => input_error(format!("{name}: {e}")),
            other => input_error(format!("{name}: {other}")),
        }
    })
}
