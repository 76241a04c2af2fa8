//! The viscous model's settings ([`ViscousConfig`], [`ViscousInputs`] and their enums, defaults
//! and ranges): data and validation only, below the results that carry them
//! ([`crate::viscous::ViscousSummary`]). Re-exported from [`crate::viscous`], whose module docs
//! describe the model.

use crate::error::{Error, Result};
use serde::{Deserialize, Serialize};

/// Default emissivity of the radiative-equilibrium wall (a typical ceramic/TPS surface).
pub const DEFAULT_EMISSIVITY: f64 = 0.8;
/// Default transition criterion Re_θ/M_e.
pub const DEFAULT_TRANSITION_RE_THETA_OVER_MACH: f64 = 200.0;

/// Which boundary layer the panels carry.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum BoundaryLayerModel {
    /// Laminar everywhere.
    Laminar,
    /// Turbulent everywhere (from the leading edge).
    Turbulent,
    /// Laminar until Re_θ/M_e reaches the criterion, turbulent after (sudden transition).
    Transition,
}

impl std::str::FromStr for BoundaryLayerModel {
    type Err = String;
    fn from_str(s: &str) -> std::result::Result<Self, String> {
        match s {
            "laminar" => Ok(Self::Laminar),
            "turbulent" => Ok(Self::Turbulent),
            "transition" => Ok(Self::Transition),
            _ => Err(format!("{s:?}: allowed laminar, turbulent or transition")),
        }
    }
}

/// The boundary layer of the panels of a body of revolution.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum AxisymmetricModel {
    /// The flat-plate law at Mangler's equivalent length (see the module docs).
    #[default]
    Mangler,
    /// The 2-D flat plate at the running length, as on any other panel.
    FlatPlate,
}

impl std::str::FromStr for AxisymmetricModel {
    type Err = String;
    fn from_str(s: &str) -> std::result::Result<Self, String> {
        match s {
            "mangler" => Ok(Self::Mangler),
            "flat_plate" | "flat-plate" => Ok(Self::FlatPlate),
            _ => Err(format!("{s:?}: allowed mangler or flat-plate")),
        }
    }
}

/// The wall's thermal boundary condition.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum WallModel {
    /// A fixed wall temperature \[K\].
    FixedTemperature {
        /// Wall temperature \[K\].
        t_wall_k: f64,
    },
    /// Radiative equilibrium: the convective heat flux is radiated, ε σ T_w⁴ = q_w.
    RadiativeEquilibrium {
        /// Surface emissivity (0 < ε ≤ 1).
        emissivity: f64,
    },
}

/// The range of a fixed wall temperature \[K\]: 50 K (below it the Sutherland viscosity and
/// the reference-temperature method leave their range; at 1e-300 K the friction is NaN) to
/// 5000 K (above every material's melting point).
pub const WALL_TEMPERATURE_K: [f64; 2] = [50.0, 5000.0];

/// The range of the radiative-equilibrium emissivity ε: 0.01 (a polished metal is ~0.05; at
/// ε → 0 the equilibrium wall temperature diverges) to 1 (a black body).
pub const EMISSIVITY: [f64; 2] = [0.01, 1.0];

/// The range of the transition criterion Re_θ/M_e: 1 (transition at once) to 1e5 (never, on
/// any vehicle here); the literature's values are 100 to 1000.
pub const TRANSITION_RE_THETA_OVER_MACH: [f64; 2] = [1.0, 1e5];

/// The viscous model's settings.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct ViscousConfig {
    /// Geometric altitude \[m\] (US76; 0 to 86 km).
    pub altitude_m: f64,
    /// Laminar, turbulent or transition.
    pub boundary_layer: BoundaryLayerModel,
    /// Wall temperature model.
    pub wall: WallModel,
    /// Transition criterion Re_θ/M_e (with `transition`).
    pub transition_re_theta_over_mach: f64,
    /// Stagnation-point (nose) radius \[m\] for Fay–Riddell and Sutton–Graves; `None`: no
    /// stagnation heating.
    pub nose_radius_m: Option<f64>,
    /// The boundary layer on bodies of revolution (default Mangler's transformation).
    #[serde(default)]
    pub axisymmetric: AxisymmetricModel,
}

impl ViscousConfig {
    /// The defaults at `altitude_m`: transition at Re_θ/M_e = 200, radiative-equilibrium wall
    /// with ε = 0.8, no nose radius.
    pub fn at_altitude(altitude_m: f64) -> Self {
        ViscousConfig {
            altitude_m,
            boundary_layer: BoundaryLayerModel::Transition,
            wall: WallModel::RadiativeEquilibrium {
                emissivity: DEFAULT_EMISSIVITY,
            },
            transition_re_theta_over_mach: DEFAULT_TRANSITION_RE_THETA_OVER_MACH,
            nose_radius_m: None,
            axisymmetric: AxisymmetricModel::Mangler,
        }
    }

    /// Checks every field (names as the CLI flags: `altitude_km`, `wall_temperature_k`,
    /// `emissivity`, `transition_re_theta_over_mach`, `nose_radius_m`).
    pub fn validate(&self) -> Result<()> {
        let km = self.altitude_m / 1000.0;
        if !(self.altitude_m.is_finite() && (0.0..=86_000.0).contains(&self.altitude_m)) {
            return Err(Error::invalid("altitude_km", km, "0 to 86 (US76)"));
        }
        match self.wall {
            WallModel::FixedTemperature { t_wall_k } => {
                let [lo, hi] = WALL_TEMPERATURE_K;
                if !(t_wall_k.is_finite() && (lo..=hi).contains(&t_wall_k)) {
                    return Err(Error::invalid(
                        "wall_temperature_k",
                        ahv_geometry::bounds::readable(t_wall_k),
                        &format!("{lo} to {hi} K"),
                    ));
                }
            }
            WallModel::RadiativeEquilibrium { emissivity } => {
                let [lo, hi] = EMISSIVITY;
                if !(emissivity.is_finite() && (lo..=hi).contains(&emissivity)) {
                    return Err(Error::invalid(
                        "emissivity",
                        ahv_geometry::bounds::readable(emissivity),
                        &format!("{lo} to {hi}"),
                    ));
                }
            }
        }
        let k = self.transition_re_theta_over_mach;
        let [lo, hi] = TRANSITION_RE_THETA_OVER_MACH;
        if !(k.is_finite() && (lo..=hi).contains(&k)) {
            return Err(Error::invalid(
                "transition_re_theta_over_mach",
                ahv_geometry::bounds::readable(k),
                &format!("{lo} to {hi}"),
            ));
        }
        if let Some(r) = self.nose_radius_m {
            let range = ahv_geometry::bounds::NOSE_RADIUS_M;
            if !ahv_geometry::bounds::within(r, range) {
                return Err(Error::invalid(
                    "nose_radius_m",
                    ahv_geometry::bounds::readable(r),
                    &format!("{} to {} m", range[0], range[1]),
                ));
            }
        }
        Ok(())
    }
}

/// The viscous options as the front ends take them (the CLI's `--boundary-layer`,
/// `--wall-temperature-k`, `--emissivity`, `--nose-radius-m`,
/// `--transition-re-theta-over-mach`, `--axisymmetric`; the wheel's keywords of the same
/// names): the one place where they become a [`ViscousConfig`].
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct ViscousInputs {
    /// Laminar, turbulent or transition.
    pub boundary_layer: BoundaryLayerModel,
    /// A fixed wall temperature \[K\]; `None`: radiative equilibrium.
    pub wall_temperature_k: Option<f64>,
    /// Emissivity of the radiative-equilibrium wall (`None`: [`DEFAULT_EMISSIVITY`]); not
    /// with `wall_temperature_k`.
    pub emissivity: Option<f64>,
    /// Stagnation radius \[m\]; `None`: the vehicle's (the `default` of [`Self::config`]).
    pub nose_radius_m: Option<f64>,
    /// Transition criterion Re_θ/M_e.
    pub transition_re_theta_over_mach: f64,
    /// The boundary layer on bodies of revolution.
    #[serde(default)]
    pub axisymmetric: AxisymmetricModel,
}

impl Default for ViscousInputs {
    /// Transition at Re_θ/M_e = 200, radiative-equilibrium wall with ε = 0.8, the vehicle's
    /// nose radius, Mangler's transformation on bodies of revolution.
    fn default() -> Self {
        ViscousInputs {
            boundary_layer: BoundaryLayerModel::Transition,
            wall_temperature_k: None,
            emissivity: None,
            nose_radius_m: None,
            transition_re_theta_over_mach: DEFAULT_TRANSITION_RE_THETA_OVER_MACH,
            axisymmetric: AxisymmetricModel::Mangler,
        }
    }
}

impl ViscousInputs {
    /// The validated settings at `altitude_km`; `default_nose_radius_m` (the vehicle's) where
    /// no nose radius was given (`None` for a mesh: no stagnation heating).
    ///
    /// # Errors
    /// [`Error::Invalid`] naming the field (`altitude_km`, `emissivity` when given with
    /// `wall_temperature_k`, and those of [`ViscousConfig::validate`]).
    pub fn config(
        &self,
        altitude_km: f64,
        default_nose_radius_m: Option<f64>,
    ) -> Result<ViscousConfig> {
        let wall = match (self.wall_temperature_k, self.emissivity) {
            (Some(_), Some(e)) => {
                return Err(Error::invalid(
                    "emissivity",
                    e,
                    "not with wall_temperature_k (a fixed wall, or radiative equilibrium \
                     with an emissivity: one of the two)",
                ));
            }
            (Some(t_wall_k), None) => WallModel::FixedTemperature { t_wall_k },
            (None, e) => WallModel::RadiativeEquilibrium {
                emissivity: e.unwrap_or(DEFAULT_EMISSIVITY),
            },
        };
        let cfg = ViscousConfig {
            altitude_m: altitude_km * 1000.0,
            boundary_layer: self.boundary_layer,
            wall,
            transition_re_theta_over_mach: self.transition_re_theta_over_mach,
            nose_radius_m: self.nose_radius_m.or(default_nose_radius_m),
            axisymmetric: self.axisymmetric,
        };
        if !altitude_km.is_finite() {
            return Err(Error::invalid("altitude_km", altitude_km, "0 to 86 (US76)"));
        }
        cfg.validate()?;
        Ok(cfg)
    }
}
