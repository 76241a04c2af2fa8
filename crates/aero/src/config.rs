//! The `[aero]` section of the vehicle configuration: which pressure method on which surface.
//!
//! Default = the paper's §4.2 mix (gasdynamics-and-panels.md §3): Dahlem–Buck (HABP form with
//! the Mach correction) windward and Prandtl–Meyer from free stream leeward on the airframe;
//! tangent cone (HABP improved) windward and Prandtl–Meyer leeward ("expansion-wave method") on
//! wings and tail; Prandtl–Meyer on the base faces, which reaches the vacuum floor
//! Cp = −2/(γM∞²) for M∞ ≥ 2.56. Per-component overrides by component name.

use crate::error::{Error, Result};
use crate::kernel::{GroupSums, PanelSet};
use crate::laws::PressureLaws;
use crate::methods::{MachConstants, Method, pressure_coefficient_sin};
use crate::source::PartKind;
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;

/// The windward (sin δ > 0) and leeward (sin δ ≤ 0) method of a surface.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SideMethods {
    /// Method where the panel faces the flow (δ > 0).
    pub windward: Method,
    /// Method where the panel faces away (δ ≤ 0).
    pub leeward: Method,
}

/// The `[aero]` configuration section.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct AeroConfig {
    /// Ratio of specific heats of the free stream (1 < γ ≤ 3; air 1.4).
    pub gamma: f64,
    /// Airframe: forebody and ramps, upper and side surfaces, cowl and engine outer surfaces.
    pub airframe: SideMethods,
    /// Wings and vertical tail.
    pub lifting_surfaces: SideMethods,
    /// Method on base faces (both sides; a base face is leeward at any α, β below 90°).
    pub base_pressure: Method,
    /// Overrides by component name (`forebody`, `left_wing`, ...).
    pub components: BTreeMap<String, SideMethods>,
}

impl Default for AeroConfig {
    fn default() -> Self {
        AeroConfig {
            gamma: 1.4,
            airframe: SideMethods {
                windward: Method::DahlemBuck,
                leeward: Method::PrandtlMeyer,
            },
            lifting_surfaces: SideMethods {
                windward: Method::TangentCone,
                leeward: Method::PrandtlMeyer,
            },
            base_pressure: Method::PrandtlMeyer,
            components: BTreeMap::new(),
        }
    }
}

/// The commented default `[aero]` section, for `ahv config default`.
pub fn default_toml_section() -> String {
    r#"[aero]
# Panel (local-inclination) pressure methods, per side of each surface: "windward" where the
# panel faces the flow (impact angle > 0), "leeward" where it faces away. Method names:
#   newtonian       modified Newtonian, Cp = Cp_max sin^2(delta)
#   dahlem-buck     Dahlem-Buck (HABP form) with its Mach correction
#   tangent-wedge   exact oblique shock at the panel angle (modified Newtonian when detached)
#   tangent-cone    tangent cone (HABP improved form)
#   prandtl-meyer   Prandtl-Meyer expansion from free stream, floored at vacuum
#   vacuum          Cp = -2/(gamma M^2)
#   zero            Cp = 0 (Newtonian shadow)
# The defaults are the paper's section 4.2 mix.
# Ratio of specific heats of the free stream (1 < gamma <= 3).
gamma = 1.4
# Base faces (both sides): prandtl-meyer reaches the vacuum floor at these Mach numbers.
base_pressure = "prandtl-meyer"

# Forebody and ramps, upper and side surfaces, cowl and engine outer surfaces.
[aero.airframe]
windward = "dahlem-buck"
leeward = "prandtl-meyer"

# Wings and vertical tail ("cone method" and "expansion-wave method").
[aero.lifting_surfaces]
windward = "tangent-cone"
leeward = "prandtl-meyer"

# Overrides by component name, for example:
# [aero.components.tail]
# windward = "tangent-wedge"
# leeward = "prandtl-meyer"
[aero.components]
"#
    .to_string()
}

impl AeroConfig {
    /// Checks γ; component override names are checked against a mesh by
    /// [`MethodLaws::new`].
    pub fn validate(&self) -> Result<()> {
        if !(self.gamma.is_finite() && self.gamma > 1.0 && self.gamma <= 3.0) {
            return Err(Error::invalid("aero.gamma", self.gamma, "1 < gamma <= 3"));
        }
        Ok(())
    }

    /// The methods of a component named `name` of kind `kind`: its override, else the kind's.
    pub fn methods_for(&self, name: &str, kind: PartKind) -> SideMethods {
        if let Some(m) = self.components.get(name) {
            return *m;
        }
        match kind {
            PartKind::Airframe => self.airframe,
            PartKind::LiftingSurface => self.lifting_surfaces,
            PartKind::Base => SideMethods {
                windward: self.base_pressure,
                leeward: self.base_pressure,
            },
        }
    }
}

/// The pressure laws of an [`AeroConfig`]: per-Mach constants from
/// [`MachConstants::new`], per-panel Cp from [`pressure_coefficient_sin`].
#[derive(Clone, Debug)]
pub struct MethodLaws {
    config: AeroConfig,
}

impl MethodLaws {
    /// Validates `config` and checks that every override names one of `component_names`.
    pub fn new<'a>(
        config: &AeroConfig,
        component_names: impl IntoIterator<Item = &'a str>,
    ) -> Result<Self> {
        config.validate()?;
        let names: Vec<&str> = component_names.into_iter().collect();
        for key in config.components.keys() {
            if !names.contains(&key.as_str()) {
                return Err(Error::invalid(
                    &format!("aero.components.{key}"),
                    key,
                    &format!("one of the mesh's components: {}", names.join(", ")),
                ));
            }
        }
        Ok(MethodLaws {
            config: config.clone(),
        })
    }

    /// The configuration.
    pub fn config(&self) -> &AeroConfig {
        &self.config
    }
}

impl PressureLaws for MethodLaws {
    type AtMach = MachConstants;
    type Choice = SideMethods;

    fn at_mach(&self, mach: f64) -> Result<MachConstants> {
        Ok(MachConstants::new(mach, self.config.gamma)?)
    }

    fn choice(&self, name: &str, kind: PartKind) -> SideMethods {
        self.config.methods_for(name, kind)
    }

    fn integrate(
        &self,
        k: &MachConstants,
        c: SideMethods,
        set: &PanelSet,
        g: usize,
        v: [f64; 3],
    ) -> GroupSums {
        // The common pairs get a panel loop of their own with the methods as constants, so
        // that the method dispatch folds away (measured: `cargo bench --bench aero`); every
        // other pair runs the same code with the dispatch per panel.
        macro_rules! run {
            ($w:expr, $l:expr) => {
                set.integrate_group_pure(
                    g,
                    v,
                    move |s| {
                        let p = pressure_coefficient_sin($w, s, k);
                        (p.cp, p.fallback)
                    },
                    move |s| {
                        let p = pressure_coefficient_sin($l, s, k);
                        (p.cp, p.fallback)
                    },
                )
            };
        }
        use Method::{DahlemBuck, Newtonian, PrandtlMeyer, TangentCone, TangentWedge};
        match (c.windward, c.leeward) {
            (DahlemBuck, PrandtlMeyer) => run!(DahlemBuck, PrandtlMeyer),
            (TangentCone, PrandtlMeyer) => run!(TangentCone, PrandtlMeyer),
            (TangentWedge, PrandtlMeyer) => run!(TangentWedge, PrandtlMeyer),
            (Newtonian, PrandtlMeyer) => run!(Newtonian, PrandtlMeyer),
            (PrandtlMeyer, PrandtlMeyer) => run!(PrandtlMeyer, PrandtlMeyer),
            (w, l) => run!(w, l),
        }
    }

    fn integrate_rotating(
        &self,
        k: &MachConstants,
        c: SideMethods,
        set: &PanelSet,
        g: usize,
        v: [f64; 3],
        rates_hat: [f64; 3],
    ) -> GroupSums {
        let (w, l) = (c.windward, c.leeward);
        set.integrate_group_rotating(
            g,
            v,
            rates_hat,
            move |s| {
                let p = pressure_coefficient_sin(w, s, k);
                (p.cp, p.fallback)
            },
            move |s| {
                let p = pressure_coefficient_sin(l, s, k);
                (p.cp, p.fallback)
            },
        )
    }
}
