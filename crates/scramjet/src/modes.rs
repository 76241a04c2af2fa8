//! Words shared by the engine's modules: the combustion mode of a running engine and the
//! chemistry of the dual-mode burner. A leaf module (it imports nothing of the crate), so that
//! the configuration, the dual-mode duct and the engine can all name them without an import
//! circle; `engine` and `dualmode` re-export them under their old paths.

use serde::Serialize;

/// Chemistry of the dual-mode burner (`burner_chemistry`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum BurnerChemistry {
    /// Complete combustion of the burnt fraction η_c to water along the whole burner.
    Complete,
    /// Complete combustion along the burner (the wall pressures of the march), and chemical
    /// equilibrium of the exit state: its composition is the H2–air equilibrium (H2, O2, H2O,
    /// OH, H, O, N2, NO; `ahv_gas::equilibrium`, 1 − η_c of the H2 frozen) at the exit's own
    /// temperature and pressure, with the exit's mass, momentum and total enthalpy (formation
    /// enthalpies included) conserved. The nozzle downstream expands frozen at that composition.
    EquilibriumExit,
}

/// Combustion mode of a running engine (serde words are the CLI's `mode`).
#[derive(
    Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, serde::Deserialize,
)]
#[serde(rename_all = "snake_case")]
pub enum EngineMode {
    /// Supersonic combustion: the burner runs supersonic from entry to exit.
    Scram,
    /// Subsonic combustion behind a pre-combustion shock train in the isolator, with a thermal
    /// throat at the burner exit (dual-mode operation, `combustor = "dual_mode"`).
    Ram,
}

impl EngineMode {
    /// The serde/CLI word.
    pub fn as_str(self) -> &'static str {
        match self {
            EngineMode::Scram => "scram",
            EngineMode::Ram => "ram",
        }
    }
}
