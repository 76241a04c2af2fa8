//! The `\[engine\]` section of the vehicle file: fuel, combustion, gas model, capture, combustor
//! level, nozzle law and the model's validity range. User units (`_deg`, `_m`, `_j_kg`).

use crate::error::{Error, Problem, Result};
use serde::{Deserialize, Serialize};

/// Fuel: sets the default stoichiometric fuel/air ratio and heating value.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Fuel {
    /// Hydrogen–air: f_st 0.02935 (21/79 O2/N2), LHV 119.96 MJ/kg (Cantera, `scramjet.md` §4.3).
    Hydrogen,
    /// n-dodecane as a hydrocarbon (JP-class) surrogate: f_st 0.0670, LHV 44.1 MJ/kg.
    Hydrocarbon,
}

impl Fuel {
    /// Stoichiometric fuel/air mass ratio.
    pub fn f_st(self) -> f64 {
        match self {
            Fuel::Hydrogen => 0.02935,
            Fuel::Hydrocarbon => 0.0670,
        }
    }
    /// Lower heating value \[J/kg\].
    pub fn heating_value_j_kg(self) -> f64 {
        match self {
            Fuel::Hydrogen => 119.96e6,
            Fuel::Hydrocarbon => 44.1e6,
        }
    }
}

/// How much air the inlet captures.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Capture {
    /// Fixed cowl at the Table 1 lip: spillage when the ramp shocks pass ahead of the lip
    /// (the paper's fixed geometry; default).
    FixedCowl,
    /// Bolender & Doman's translating cowl door keeps the bow shock on the lip: the free-stream
    /// tube of the lip height is captured at every condition (no spillage).
    ShockOnLip,
}

/// Combustor model level.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum CombustorModel {
    /// Level 0: constant-area Rayleigh heat addition, perfect gas (closed form; the default of
    /// the first releases, kept so that their results can be regenerated).
    Rayleigh,
    /// Level 1: Shapiro's generalised quasi-1-D flow (area change, heat-release distribution,
    /// friction, mass addition), integrated in x.
    Shapiro,
    /// Dual mode (`dual_mode`): constant-area isolator and diverging burner with thermally
    /// perfect H2–air (NASA-7, complete combustion with η_c); scram while the supersonic burner
    /// passes the heat, else a shock train and a thermal throat (ram), `unstarted` when the
    /// isolator cannot hold the back-pressure (`crate::dualmode`). The default: the most
    /// physical level that still trims the paper vehicle at every Table 6 point.
    DualMode,
}

/// Control volume of the uninstalled thrust T_c (`scramjet.md` §7; never mix the two).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ThrustBookkeeping {
    /// Internal walls only, cowl plane to nozzle exit, relative to p∞:
    /// T_c = (F_e − p∞A_e) − (F_1 − p∞A_1), F = ṁV + pA (default). The forebody's compression of
    /// the captured air is in the aerodynamic forebody pressures, so nothing is counted twice.
    Internal,
    /// Bolender & Doman's T_c = ṁ_e V_e − ṁ_a V∞ + (p_e − p∞)A_e − (p_1 − p∞)A_1: the internal
    /// force minus the captured stream's momentum loss ṁ_a(V∞ − V_1) on the forebody. Use only
    /// with an aero database that leaves the forebody under the captured stream tube out.
    BolenderDoman,
}

/// External-nozzle (afterbody) pressure law.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum NozzleLaw {
    /// The paper's expansion-wave theory: the exhaust turns by the afterbody angle (default).
    PrandtlMeyer,
    /// Chavez–Schmidt / Bolender–Doman plume law p(s) = p_e/(1 + (s/L_a)(p_e/p∞ − 1)).
    Plume,
}

/// The `\[engine\]` configuration (raw, user units). Validate with [`EngineConfig::validate`].
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct EngineConfig {
    /// Fuel (`hydrogen` default, `hydrocarbon`).
    pub fuel: Fuel,
    /// Stoichiometric fuel/air ratio; `None` → the fuel's default.
    pub f_st: Option<f64>,
    /// Lower heating value \[J/kg\]; `None` → the fuel's default.
    pub heating_value_j_kg: Option<f64>,
    /// Combustion efficiency η_c (0, 1]; 0.95 as LOGAN (HyperSIM 0.85, SUAVE 0.9).
    pub combustion_efficiency: f64,
    /// c_p used for the heat release ΔTt = η_c f H/(c_p(1+f)) \[J/(kg·K)\]; 1004.5 (air, default)
    /// or ≈ 1510 (burner products, closer to equilibrium chemistry, §4.4).
    pub cp_j_kg_k: f64,
    /// Ratio of specific heats of every flow relation (shocks, expansions, Rayleigh, nozzle).
    pub gamma: f64,
    /// Capture mode (`fixed_cowl` default, `shock_on_lip`).
    pub capture: Capture,
    /// Isolator/diffuser area ratio A2/A1 (isentropic); 1 → the combustor inlet is the ramp-2 state.
    pub diffuser_area_ratio: f64,
    /// Combustor model (`dual_mode` default, `rayleigh`, `shapiro`).
    pub combustor: CombustorModel,
    /// Combustor exit/entry area ratio A3/A2 (Shapiro only; Rayleigh needs 1).
    pub combustor_area_ratio: f64,
    /// Combustor length \[m\] (Shapiro only); `None` → ramp-2 end to x_nozzle.
    pub combustor_length_m: Option<f64>,
    /// Heat-release shape θ_b ∈ [1, 10] of Tt(χ) (Shapiro only; 1 linear, 10 front-loaded).
    pub heat_release_shape: f64,
    /// Skin-friction coefficient C_f (Shapiro only; 0 = inviscid, 0.002–0.003 typical).
    pub friction_coefficient: f64,
    /// Add the fuel mass (zero axial momentum) to the flow: ṁ = ṁ_a(1+f) downstream.
    pub mass_addition: bool,
    /// Fixed RK4 steps of the Shapiro integration.
    pub shapiro_steps: usize,
    /// Burner exit/entry area ratio A4/A3 of the dual-mode level (diverging burner, ≥ 1).
    pub burner_area_ratio: f64,
    /// Isolator length \[m\] of the dual-mode level (from the ramp-2 end; the burner fills the
    /// rest of the duct to x_nozzle); `None` → a third of the duct.
    pub isolator_length_m: Option<f64>,
    /// Hydrogen injection temperature \[K\] (dual mode).
    pub fuel_temperature_k: f64,
    /// Marching steps of the dual-mode supersonic burner.
    pub dual_mode_steps: usize,
    /// Chemistry of the dual-mode burner (`complete` default, or `equilibrium_exit`).
    pub burner_chemistry: crate::modes::BurnerChemistry,
    /// Internal-nozzle area ratio A_e/A_3; `None` → the geometry (cowl end vs afterbody line).
    pub nozzle_area_ratio: Option<f64>,
    /// External-nozzle law (`prandtl-meyer` default, `plume`).
    pub nozzle_law: NozzleLaw,
    /// Control volume of T_c (`internal` default, `bolender_doman`).
    pub thrust_bookkeeping: ThrustBookkeeping,
    /// Report `no_ignition` when the combustor entry is colder than `ignition_temperature_k`.
    pub ignition_check: bool,
    /// Ignition threshold \[K\] (845 K for H2, LOGAN).
    pub ignition_temperature_k: f64,
    /// Lowest engine Mach number M∞ cos β of the model's range.
    pub mach_min: f64,
    /// Highest engine Mach number of the model's range.
    pub mach_max: f64,
    /// Largest |α| of the model's range \[deg\].
    pub alpha_max_deg: f64,
    /// Largest |β| of the model's range \[deg\].
    pub beta_max_deg: f64,
}

impl Default for EngineConfig {
    fn default() -> Self {
        Self {
            fuel: Fuel::Hydrogen,
            f_st: None,
            heating_value_j_kg: None,
            combustion_efficiency: 0.95,
            cp_j_kg_k: 1004.5,
            gamma: 1.4,
            capture: Capture::FixedCowl,
            diffuser_area_ratio: 1.0,
            combustor: CombustorModel::DualMode,
            combustor_area_ratio: 1.0,
            combustor_length_m: None,
            heat_release_shape: 1.0,
            friction_coefficient: 0.0,
            mass_addition: false,
            shapiro_steps: 200,
            burner_area_ratio: 2.0,
            isolator_length_m: None,
            fuel_temperature_k: 300.0,
            dual_mode_steps: 40,
            burner_chemistry: crate::modes::BurnerChemistry::Complete,
            nozzle_area_ratio: None,
            nozzle_law: NozzleLaw::PrandtlMeyer,
            thrust_bookkeeping: ThrustBookkeeping::Internal,
            ignition_check: false,
            ignition_temperature_k: 845.0,
            mach_min: 2.5,
            mach_max: 15.0,
            alpha_max_deg: 20.0,
            beta_max_deg: 20.0,
        }
    }
}

impl EngineConfig {
    /// The perfect-gas constant-area level (`combustor = "rayleigh"`) with every other value at
    /// its default: the default of the first releases, whose results it regenerates, and the
    /// level of the closed-form checks (Rayleigh line, constant-c_p enthalpy, thermal choking).
    pub fn perfect_gas() -> Self {
        Self {
            combustor: CombustorModel::Rayleigh,
            ..Self::default()
        }
    }

    /// Stoichiometric fuel/air ratio in use.
    pub fn f_st(&self) -> f64 {
        self.f_st.unwrap_or(self.fuel.f_st())
    }

    /// Heating value in use \[J/kg\].
    pub fn heating_value_j_kg(&self) -> f64 {
        self.heating_value_j_kg
            .unwrap_or(self.fuel.heating_value_j_kg())
    }

    /// Checks every value, collecting all problems (field, value, allowed range).
    pub fn validate(&self) -> Result<()> {
        let mut p = Vec::new();
        let mut chk = |ok: bool, field: &str, v: f64, allowed: &str| {
            if !(ok && v.is_finite()) {
                p.push(Problem::new(field, v, allowed));
            }
        };
        let f_st = self.f_st();
        chk(
            f_st > 0.0 && f_st < 1.0,
            "engine.f_st",
            f_st,
            "0 < f_st < 1",
        );
        let h = self.heating_value_j_kg();
        chk(
            h > 0.0 && h < 1e9,
            "engine.heating_value_j_kg",
            h,
            "0 < H < 1e9",
        );
        let eta = self.combustion_efficiency;
        chk(
            eta > 0.0 && eta <= 1.0,
            "engine.combustion_efficiency",
            eta,
            "0 < η_c ≤ 1",
        );
        chk(
            self.cp_j_kg_k > 100.0 && self.cp_j_kg_k < 10_000.0,
            "engine.cp_j_kg_k",
            self.cp_j_kg_k,
            "100 < c_p < 10000",
        );
        chk(
            self.gamma > 1.0 && self.gamma <= 5.0 / 3.0,
            "engine.gamma",
            self.gamma,
            "1 < γ ≤ 5/3",
        );
        let ad = self.diffuser_area_ratio;
        chk(
            ad > 0.1 && ad <= 10.0,
            "engine.diffuser_area_ratio",
            ad,
            "0.1 < A2/A1 ≤ 10",
        );
        let ac = self.combustor_area_ratio;
        match self.combustor {
            CombustorModel::Rayleigh => chk(
                ac == 1.0,
                "engine.combustor_area_ratio",
                ac,
                "1 with combustor = \"rayleigh\" (use \"shapiro\" for area change)",
            ),
            CombustorModel::Shapiro => chk(
                (0.5..=5.0).contains(&ac),
                "engine.combustor_area_ratio",
                ac,
                "0.5 ≤ A3/A2 ≤ 5",
            ),
            CombustorModel::DualMode => chk(
                ac == 1.0,
                "engine.combustor_area_ratio",
                ac,
                "1 with combustor = \"dual_mode\" (its burner uses burner_area_ratio)",
            ),
        }
        let rb = self.burner_area_ratio;
        chk(
            (1.0..=5.0).contains(&rb),
            "engine.burner_area_ratio",
            rb,
            "1 ≤ A4/A3 ≤ 5",
        );
        if let Some(l) = self.isolator_length_m {
            chk(
                l > 0.0 && l < 100.0,
                "engine.isolator_length_m",
                l,
                "0 < L_iso < the duct length (ramp-2 end to x_nozzle)",
            );
        }
        chk(
            (150.0..=1500.0).contains(&self.fuel_temperature_k),
            "engine.fuel_temperature_k",
            self.fuel_temperature_k,
            "150 ≤ T_f ≤ 1500",
        );
        let nd = self.dual_mode_steps as f64;
        chk(
            (1.0..=100_000.0).contains(&nd),
            "engine.dual_mode_steps",
            nd,
            "1 to 100000",
        );
        if let Some(l) = self.combustor_length_m {
            chk(
                l > 0.0 && l < 100.0,
                "engine.combustor_length_m",
                l,
                "0 < L_c < 100",
            );
        }
        let th = self.heat_release_shape;
        chk(
            (1.0..=10.0).contains(&th),
            "engine.heat_release_shape",
            th,
            "1 ≤ θ_b ≤ 10",
        );
        let cf = self.friction_coefficient;
        chk(
            (0.0..=0.02).contains(&cf),
            "engine.friction_coefficient",
            cf,
            "0 ≤ C_f ≤ 0.02",
        );
        let n = self.shapiro_steps as f64;
        chk(
            (10.0..=100_000.0).contains(&n),
            "engine.shapiro_steps",
            n,
            "10 to 100000",
        );
        if let Some(r) = self.nozzle_area_ratio {
            chk(
                (1.0..=50.0).contains(&r),
                "engine.nozzle_area_ratio",
                r,
                "1 ≤ A_e/A_3 ≤ 50",
            );
        }
        chk(
            self.ignition_temperature_k > 0.0,
            "engine.ignition_temperature_k",
            self.ignition_temperature_k,
            "> 0",
        );
        chk(
            self.mach_min >= 1.2,
            "engine.mach_min",
            self.mach_min,
            "≥ 1.2",
        );
        chk(
            self.mach_max > self.mach_min && self.mach_max <= 30.0,
            "engine.mach_max",
            self.mach_max,
            "mach_min < mach_max ≤ 30",
        );
        chk(
            self.alpha_max_deg > 0.0 && self.alpha_max_deg <= 45.0,
            "engine.alpha_max_deg",
            self.alpha_max_deg,
            "0 < |α|max ≤ 45",
        );
        chk(
            self.beta_max_deg > 0.0 && self.beta_max_deg <= 45.0,
            "engine.beta_max_deg",
            self.beta_max_deg,
            "0 < |β|max ≤ 45",
        );
        if self.combustor == CombustorModel::DualMode {
            if self.fuel != Fuel::Hydrogen {
                p.push(Problem::new(
                    "engine.fuel",
                    "\"hydrocarbon\"",
                    "\"hydrogen\" with combustor = \"dual_mode\" (its thermo data are H2–air; set combustor = \"rayleigh\" or \"shapiro\" for a hydrocarbon)",
                ));
            }
            if let Some(v) = self.f_st {
                p.push(Problem::new(
                    "engine.f_st",
                    v,
                    "unset with combustor = \"dual_mode\" (the H2–air thermo data fix f_st = 0.029348)",
                ));
            }
            if let Some(v) = self.heating_value_j_kg {
                p.push(Problem::new(
                    "engine.heating_value_j_kg",
                    v,
                    "unset with combustor = \"dual_mode\" (the NASA-7 formation enthalpies fix the heat release)",
                ));
            }
        }
        if p.is_empty() {
            Ok(())
        } else {
            Err(Error::Config(p))
        }
    }
}

/// The commented default `\[engine\]` section (TOML), for `ahv config default`.
pub fn default_toml_section() -> String {
    r#"[engine]
# Scramjet model (issue 4; docs/scramjet.md). The paper does not name its fuel.
fuel = "hydrogen"                # "hydrogen" (f_st 0.02935, LHV 119.96 MJ/kg) or "hydrocarbon" (n-dodecane: 0.0670, 44.1 MJ/kg)
# f_st = 0.02935                 # stoichiometric fuel/air mass ratio (default: the fuel's)
# heating_value_j_kg = 119.96e6  # lower heating value [J/kg] (default: the fuel's)
combustion_efficiency = 0.95     # η_c (LOGAN 0.95, HyperSIM 0.85, SUAVE 0.9)
cp_j_kg_k = 1004.5               # c_p of the heat release ΔTt = η_c f H/(c_p (1+f)); ~1510 is closer to equilibrium
gamma = 1.4                      # γ of every flow relation (perfect gas, R = 287.05 J/(kg K))
capture = "fixed_cowl"           # "fixed_cowl" (spillage when the shocks miss the lip) or "shock_on_lip" (cowl door)
diffuser_area_ratio = 1.0        # isolator A2/A1, isentropic (1: combustor inlet = ramp-2 state)
combustor = "dual_mode"          # "dual_mode" (isolator + diverging burner, thermally perfect, scram/ram), "rayleigh" (level 0, constant area, perfect gas) or "shapiro" (level 1, quasi-1-D)
combustor_area_ratio = 1.0       # A3/A2 (shapiro only)
# combustor_length_m = 1.4945    # shapiro only (default: ramp-2 end to x_nozzle)
heat_release_shape = 1.0         # θ_b in [1, 10] of Tt(χ) (shapiro only; 1 linear, 10 front-loaded)
friction_coefficient = 0.0       # C_f (shapiro only; 0.002-0.003 typical)
mass_addition = false            # add the fuel mass (zero axial momentum) to the stream
shapiro_steps = 200              # fixed RK4 steps of the shapiro integration
burner_area_ratio = 2.0          # dual_mode only: burner exit/entry area A4/A3 (Heiser & Pratt: 2-4; 1 = no ram mode)
# isolator_length_m = 0.498      # dual_mode only: isolator length from the ramp-2 end (default: a third of the duct)
fuel_temperature_k = 300.0       # dual_mode only: H2 injection temperature [K]
dual_mode_steps = 40             # dual_mode only: marching steps of the supersonic burner
burner_chemistry = "complete"    # dual_mode only: "complete" (complete combustion) or "equilibrium_exit" (H2-air equilibrium at the burner exit; docs/dual-mode.md)
# nozzle_area_ratio = 1.2375     # internal nozzle A_e/A_3 (default: cowl end vs afterbody line)
nozzle_law = "prandtl-meyer"     # "prandtl-meyer" (the paper's) or "plume" (Chavez-Schmidt / Bolender-Doman)
thrust_bookkeeping = "internal"  # "internal" (cowl plane to nozzle exit; forebody is aero) or "bolender_doman" (adds the ram drag)
ignition_check = false           # status "no_ignition" when T2 < ignition_temperature_k
ignition_temperature_k = 845.0
mach_min = 2.5                   # model range in engine Mach M cos(beta): outside -> status "out_of_range"
mach_max = 15.0
alpha_max_deg = 20.0
beta_max_deg = 20.0
"#
    .to_string()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn default_section_parses_to_default() {
        let text = default_toml_section();
        let body = text.trim_start_matches("[engine]\n");
        let cfg = toml::from_str::<EngineConfig>(body).unwrap();
        assert_eq!(cfg, EngineConfig::default());
        cfg.validate().unwrap();
    }

    #[test]
    fn serde_words() {
        let cfg: EngineConfig = toml::from_str("nozzle_law = \"plume\"\ncapture = \"shock_on_lip\"\ncombustor = \"shapiro\"\nfuel = \"hydrocarbon\"").unwrap();
        assert_eq!(cfg.nozzle_law, NozzleLaw::Plume);
        assert_eq!(cfg.capture, Capture::ShockOnLip);
        assert_eq!(cfg.combustor, CombustorModel::Shapiro);
        assert_eq!(cfg.f_st(), 0.0670);
        assert!(toml::from_str::<EngineConfig>("nozzle_law = \"bogus\"").is_err());
        assert!(toml::from_str::<EngineConfig>("no_such_key = 1").is_err());
    }

    #[test]
    fn every_problem_is_listed() {
        let cfg = EngineConfig {
            gamma: 0.9,
            combustion_efficiency: 1.5,
            combustor_area_ratio: 2.0,
            ..Default::default()
        };
        match cfg.validate() {
            Err(Error::Config(p)) => {
                let fields: Vec<&str> = p.iter().map(|p| p.field.as_str()).collect();
                assert_eq!(
                    fields,
                    [
                        "engine.combustion_efficiency",
                        "engine.gamma",
                        "engine.combustor_area_ratio"
                    ]
                );
            }
            other => panic!("expected Config error, got {other:?}"),
        }
    }
}
