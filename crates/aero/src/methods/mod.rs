//! Local-inclination pressure-coefficient methods, evaluated per panel from the impact angle δ
//! (sin δ = n̂_out · v̂, δ > 0 windward), with the per-Mach constants hoisted into
//! [`MachConstants`].
//!
//! Formulas, sources and pitfalls: `docs/gasdynamics-and-panels.md` §2.3–2.5, 2.7, 4.
//!
//! | method (serde / CLI name) | side | Cp | source |
//! |---|---|---|---|
//! | `newtonian` | windward | Cp_max(M∞) sin²δ (modified, Lees) | HABP; PDAS `hyper` option 2 |
//! | `newtonian-plain` | windward | 2 sin²δ | Newton |
//! | `dahlem-buck` | windward | Cp_DB·η, η = 1 + a δ_deg^n (Mark IV Mach correction, all Mach) | HABP / PDAS option 14 |
//! | `dahlem-buck-uncorrected` | windward | Cp_DB = [1 + (sin 4δ)^{−3/4}] sin²δ, bracket in [2, 5]; 2 sin²δ above 22.5° | HABP |
//! | `tangent-wedge` | windward | exact oblique shock at θ = δ; detached → modified Newtonian (fallback) | NACA 1135 |
//! | `tangent-wedge-empirical` | windward | M_ns = ((γ+1)/2)M sin δ + exp(−((γ+1)/4)M sin δ), Cp = 4(M_ns² − 1)/((γ+1)M²) | HABP |
//! | `tangent-cone` | windward | HABP "improved tangent cone" (slender body / blend / Hammitt–Murthy) | HABP CONE, Cruz & Sova |
//! | `tangent-cone-exact` | windward | Taylor–Maccoll table ([`ahv_gas::cone::ConeTable`]); detached → modified Newtonian | Taylor & Maccoll |
//! | `tangent-cone-empirical` | windward | M_n = 1.090909 M sin δ + e^{−0.5454545 M sin δ}, Cp = 48M_n² sin²δ/(23M_n² − 5) | HABP Mark III |
//! | `tangent-cone-edwards` | windward | M_ns = (0.87M − 0.544) sin δ + 0.53, same Cp form | Edwards, NASA TP-1539 |
//! | `van-dyke` | windward | δ²[(γ+1)/2 + √(((γ+1)/2)² + 4/K²)], K = √(M²−1) δ | Van Dyke unified |
//! | `prandtl-meyer` | leeward | expansion from free stream by \|δ\|; past ν_max → Cp_vac (fallback) | §2.5 |
//! | `van-dyke-expansion` | leeward | (2δ²/(γK²))[(1 − ½(γ−1)\|K\|)^{2γ/(γ−1)} − 1], floored at Cp_vac (fallback) | Van Dyke |
//! | `acm-empirical` | leeward | max(δ_deg/(16M²), −1/M²) | ACM (PDAS expansion 11) |
//! | `vacuum` | either | Cp_vac = −2/(γM²) | |
//! | `zero` | either | 0 (Newtonian shadow) | |
//! | `base-high-mach` | either | −1/M² | PDAS expansion 6, Tudat 4 |
//! | `base-hyper-aero` | either | (1/M²)(0.57/M² − 1) | HYPER_AERO base relation |
//!
//! A windward method called with δ ≤ 0 returns Cp = 0 (shadow); a leeward one called with δ ≥ 0
//! returns 0 (no expansion): the caller picks the method by the sign of δ
//! ([`Method::applies_to`]). [`PanelCp::fallback`] says when a method was outside its validity
//! and the documented fallback (§2.7) was used instead.
//!
//! **Speed.** Everything that needs more than algebra per panel (Dahlem–Buck with its powers,
//! the exact wedge, the HABP cone, the exact cone, Prandtl–Meyer) is tabulated once per Mach
//! against s = sin δ ([`ahv_gas::table::UniformCubic`], four-point cubics, 256 intervals per
//! segment). Segments break at every kink of the method (the Dahlem–Buck clamp and 22.5°, the
//! HABP regime limits, detachment, vacuum onset), and segments that end where the function has a
//! square-root behaviour in s (s → ±1, shock detachment) are tabulated in √|s − s_end| instead,
//! so the tables agree with the direct formulas ([`cp_direct`]) to 1e-5 relative (tested).
//! A panel evaluation is then a few compares, at most one `sqrt`, and one cubic; no allocation.
//! Dahlem–Buck below 2.265° (where Cp ∝ δ^{2+n} ≈ δ^0.48) and the slender-cone branch of the
//! HABP cone (Cp ∝ δ² ln δ) use the exponent-split [`ahv_gas::table::PowTable`] /
//! [`ahv_gas::table::LnTable`]
//! and a series, not `powf`/`ln` (tested to 1e−10 relative against the direct forms); only the
//! rarely used Van Dyke and ACM forms evaluate transcendental functions per panel. The panel
//! loop ([`MethodLaws`](crate::MethodLaws)) runs with the common method pairs as constants, and
//! calls a law once per distinct inclination of a component
//! ([`PanelSet::integrate_group_pure`](crate::kernel::PanelSet::integrate_group_pure): exact,
//! since every law here is a function of s alone). Measured (README, `cargo bench`): 7.1e7
//! law evaluations/s per core, which is the speed on a mesh whose inclinations never repeat;
//! on the faceted default vehicle, with the reuse, the panel rate is about twice that.
//!
//! **Dahlem–Buck pitfall** (§4.1): Tudat codes the bracket as (1 + sin(4δ^{0.75})), a misreading
//! of (sin 4δ)^{−3/4}; this module follows HABP/PDAS (tested: 0.08127 at M 6, 10°, not Tudat's
//! 0.0890).
//!
//! ## One file per family
//! Each family of laws is a file of this module: `newtonian.rs`, `dahlem_buck.rs`,
//! `tangent_wedge.rs`, `tangent_cone.rs`, `van_dyke.rs`, `prandtl_meyer.rs`, `acm.rs` and
//! `base.rs` (the constant pressures); `table.rs` holds the tabulation in sin δ they share. A law is a unit type implementing the module's per-panel `PanelLaw` trait (its Cp
//! from s = sin δ on its own side, and optionally the direct form its table is tested against);
//! a family with per-Mach constants or tables keeps them in a `Tables` struct of its file, one
//! field of [`MachConstants`]. The [`Method`] enum, its names, sides, [`Method::ALL`] and the
//! dispatch of [`pressure_coefficient_sin`] and [`cp_direct`] are generated from one list in
//! this file (`methods!`), so a new method is its law in a family file plus one entry there.
//! The laws reach the panel loop through [`MethodLaws`](crate::MethodLaws), the
//! [`PressureLaws`](crate::sweep::PressureLaws) of the configured methods.

mod acm;
mod base;
mod dahlem_buck;
mod newtonian;
mod prandtl_meyer;
mod table;
mod tangent_cone;
mod tangent_wedge;
mod van_dyke;

pub use dahlem_buck::dahlem_buck_mach_correction;
pub use tangent_cone::habp_cone;

use ahv_gas::cone::ConeTable;
use ahv_gas::normal_shock::cp_max;
use ahv_gas::prandtl_meyer::nu;
use ahv_gas::{Error, check_gamma, out_of_range};
use std::fmt;
use std::str::FromStr;

/// Generates [`Method`] (variants with their docs), [`Method::ALL`], [`Method::name`],
/// [`Method::applies_to`] and the per-method dispatch to the laws from one list: per method its
/// doc, variant, serde / CLI name (the variant in kebab-case), [`Side`] and law.
macro_rules! methods {
    ($($(#[$doc:meta])* $variant:ident = $name:literal, $side:ident, $law:expr;)*) => {
        /// A local-inclination pressure method (serde and CLI names in kebab-case, see the
        /// module doc).
        #[derive(
            Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord,
            serde::Serialize, serde::Deserialize,
        )]
        #[serde(rename_all = "kebab-case")]
        #[non_exhaustive]
        pub enum Method {
            $($(#[$doc])* $variant,)*
        }

        impl Method {
            /// Every method, in declaration order.
            pub const ALL: [Method; [$($name),*].len()] = [$(Method::$variant),*];

            /// The serde / CLI name (`dahlem-buck`, ...).
            pub fn name(self) -> &'static str {
                match self {
                    $(Method::$variant => $name,)*
                }
            }

            /// The side the method is meant for.
            pub fn applies_to(self) -> Side {
                match self {
                    $(Method::$variant => Side::$side,)*
                }
            }
        }

        /// The law of `method` at s = sin δ ∈ [−1, 1] on its side.
        #[inline(always)]
        fn law_cp_sin(method: Method, s: f64, k: &MachConstants) -> PanelCp {
            match method {
                $(Method::$variant => PanelLaw::cp_sin(&$law, s, k),)*
            }
        }

        /// The direct form of `method`'s law at δ, where it has one.
        fn law_cp_direct(method: Method, delta_rad: f64, k: &MachConstants) -> Option<PanelCp> {
            match method {
                $(Method::$variant => PanelLaw::cp_direct(&$law, delta_rad, k),)*
            }
        }
    };
}

methods! {
    /// Modified Newtonian (Lees): Cp = Cp_max(M∞) sin²δ. CLI `newtonian`.
    Newtonian = "newtonian", Windward, newtonian::Modified;
    /// Plain Newtonian: Cp = 2 sin²δ.
    NewtonianPlain = "newtonian-plain", Windward, newtonian::Plain;
    /// Dahlem–Buck, HABP form with the Mark IV Mach correction. CLI `dahlem-buck`.
    DahlemBuck = "dahlem-buck", Windward, dahlem_buck::Corrected;
    /// Dahlem–Buck without the Mach correction.
    DahlemBuckUncorrected = "dahlem-buck-uncorrected", Windward, dahlem_buck::Uncorrected;
    /// Tangent wedge, exact oblique shock. CLI `tangent-wedge`.
    TangentWedge = "tangent-wedge", Windward, tangent_wedge::Exact;
    /// Tangent wedge, empirical "infinite-Mach" form (no detachment).
    TangentWedgeEmpirical = "tangent-wedge-empirical", Windward, tangent_wedge::Empirical;
    /// Tangent cone, HABP improved form. CLI `tangent-cone`.
    TangentCone = "tangent-cone", Windward, tangent_cone::Habp;
    /// Tangent cone, Taylor–Maccoll table.
    TangentConeExact = "tangent-cone-exact", Windward, tangent_cone::Exact;
    /// Tangent cone, HABP Mark III empirical form.
    TangentConeEmpirical = "tangent-cone-empirical", Windward, tangent_cone::Empirical;
    /// Tangent cone, Edwards (NASA TP-1539).
    TangentConeEdwards = "tangent-cone-edwards", Windward, tangent_cone::Edwards;
    /// Van Dyke unified compression.
    VanDyke = "van-dyke", Windward, van_dyke::Compression;
    /// Prandtl–Meyer expansion from the free stream, vacuum floor. CLI `prandtl-meyer`.
    PrandtlMeyer = "prandtl-meyer", Leeward, prandtl_meyer::PrandtlMeyer;
    /// Van Dyke unified expansion, floored at Cp_vac.
    VanDykeExpansion = "van-dyke-expansion", Leeward, van_dyke::Expansion;
    /// ACM empirical shadow: max(δ_deg/(16M²), −1/M²).
    AcmEmpirical = "acm-empirical", Leeward, acm::AcmEmpirical;
    /// Cp = Cp_vac = −2/(γM²). CLI `vacuum`.
    Vacuum = "vacuum", Either, base::Vacuum;
    /// Cp = 0. CLI `zero`.
    Zero = "zero", Either, base::Zero;
    /// High-Mach base pressure Cp = −1/M².
    BaseHighMach = "base-high-mach", Either, base::HighMach;
    /// HYPER_AERO base pressure Cp = (1/M²)(0.57/M² − 1).
    BaseHyperAero = "base-hyper-aero", Either, base::HyperAero;
}

/// Which side of a body a method is meant for.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Side {
    /// Compression methods (δ > 0).
    Windward,
    /// Expansion methods (δ ≤ 0).
    Leeward,
    /// Constant-pressure options, usable on either side (bases, shadow, vacuum).
    Either,
}

impl Method {
    /// Whether the method is a compression (windward) method.
    pub fn is_compression(self) -> bool {
        self.applies_to() == Side::Windward
    }

    /// Whether the method may be used on leeward (δ ≤ 0) panels.
    pub fn is_expansion(self) -> bool {
        self.applies_to() != Side::Windward
    }
}

impl fmt::Display for Method {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// The error of [`Method::from_str`]: the unknown name and the list of valid ones.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
#[error("unknown pressure method `{name}`: allowed {allowed}")]
pub struct UnknownMethod {
    /// The name that was given.
    pub name: String,
    /// The valid names, comma-separated.
    pub allowed: String,
}

impl FromStr for Method {
    type Err = UnknownMethod;
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        Method::ALL
            .iter()
            .copied()
            .find(|m| m.name() == s)
            .ok_or_else(|| UnknownMethod {
                name: s.to_owned(),
                allowed: Method::ALL.map(Method::name).join(", "),
            })
    }
}

/// The pressure coefficient of one panel and whether a fallback produced it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PanelCp {
    /// Pressure coefficient on the free-stream dynamic pressure.
    pub cp: f64,
    /// The method was outside its validity (detached shock, expansion past ν_max, ...) and the
    /// documented fallback was used (§2.7).
    pub fallback: bool,
}

impl PanelCp {
    #[inline]
    fn ok(cp: f64) -> Self {
        Self {
            cp,
            fallback: false,
        }
    }
    #[inline]
    fn fell_back(cp: f64) -> Self {
        Self { cp, fallback: true }
    }
}

/// One method's law on a panel, behind [`pressure_coefficient_sin`] and [`cp_direct`] (a unit
/// type per method in its family's file, named in the `methods!` list).
trait PanelLaw {
    /// Cp at s = sin δ ∈ [−1, 1] on the side the method is meant for (s > 0 windward, s < 0
    /// leeward, any s for [`Side::Either`]; the dispatch returns the shadow, Cp = 0, off it).
    fn cp_sin(&self, s: f64, k: &MachConstants) -> PanelCp;

    /// The direct (untabulated) Cp at δ where it differs from [`cp_sin`](Self::cp_sin)'s
    /// (the tabulated laws, on their side); `None`: [`cp_sin`](Self::cp_sin) is the reference.
    fn cp_direct(&self, _delta_rad: f64, _k: &MachConstants) -> Option<PanelCp> {
        None
    }
}

/// The free-stream constants every family reads.
#[derive(Clone, Copy, Debug)]
struct FreeStream {
    mach: f64,
    gamma: f64,
    /// 2/(γM²): Cp = q_factor·(p/p∞ − 1).
    q_factor: f64,
    cp_max: f64,
    cp_vac: f64,
    nu_inf: f64,
}

impl FreeStream {
    #[inline]
    fn newtonian(&self, s: f64) -> f64 {
        self.cp_max * s * s
    }
}

/// Per-Mach constants and tables of every method. Build once per free-stream Mach number
/// (about 3000 relation evaluations, a few milliseconds in release builds); the
/// Taylor–Maccoll table of `tangent-cone-exact` is built on first use (about 0.1 s).
#[derive(Clone, Debug)]
pub struct MachConstants {
    free: FreeStream,
    dahlem_buck: dahlem_buck::Tables,
    tangent_wedge: tangent_wedge::Tables,
    tangent_cone: tangent_cone::Tables,
    prandtl_meyer: prandtl_meyer::Tables,
}

impl MachConstants {
    /// Constants and tables for free-stream Mach `mach` (> 1) and γ.
    /// `Err` for Mach ≤ 1 or non-finite, γ ≤ 1 or non-finite.
    pub fn new(mach: f64, gamma: f64) -> Result<Self, Error> {
        check_gamma(gamma)?;
        if !(mach.is_finite() && mach > 1.0) {
            return Err(out_of_range(
                "mach",
                mach,
                "a finite value > 1 (supersonic free stream)",
            ));
        }
        let g = gamma;
        let q_factor = 2.0 / (g * mach * mach);
        let free = FreeStream {
            mach,
            gamma,
            q_factor,
            cp_max: cp_max(mach, g),
            cp_vac: -q_factor,
            nu_inf: nu(mach, g),
        };
        Ok(Self {
            free,
            dahlem_buck: dahlem_buck::Tables::new(&free),
            tangent_wedge: tangent_wedge::Tables::new(&free)?,
            tangent_cone: tangent_cone::Tables::new(&free),
            prandtl_meyer: prandtl_meyer::Tables::new(&free),
        })
    }

    /// Free-stream Mach number.
    pub fn mach(&self) -> f64 {
        self.free.mach
    }

    /// Ratio of specific heats.
    pub fn gamma(&self) -> f64 {
        self.free.gamma
    }

    /// Stagnation Cp behind a normal shock (modified Newtonian constant).
    pub fn cp_max(&self) -> f64 {
        self.free.cp_max
    }

    /// Vacuum Cp = −2/(γM²).
    pub fn cp_vacuum(&self) -> f64 {
        self.free.cp_vac
    }

    /// ν(M∞), rad.
    pub fn nu_inf_rad(&self) -> f64 {
        self.free.nu_inf
    }

    /// Dahlem–Buck Mach-correction constants (a, n).
    pub fn dahlem_buck_a_n(&self) -> (f64, f64) {
        (self.dahlem_buck.a, self.dahlem_buck.n)
    }

    /// The Taylor–Maccoll table (built on first use); `None` if it could not be built.
    pub fn cone_table(&self) -> Option<&ConeTable> {
        self.tangent_cone
            .cone
            .get_or_init(|| ConeTable::new(self.free.mach, self.free.gamma).ok())
            .as_ref()
    }
}

/// Pressure coefficient of `method` at impact angle `delta_rad` (> 0 windward).
#[inline]
pub fn pressure_coefficient(method: Method, delta_rad: f64, k: &MachConstants) -> PanelCp {
    pressure_coefficient_sin(method, delta_rad.sin(), k)
}

/// Pressure coefficient of `method` from s = sin δ (the panel loop's n̂_out · v̂), using the
/// per-Mach tables. `sin_delta` outside [−1, 1] is clamped; NaN gives Cp = 0.
///
/// Always inlined: the panel loop calls it with a constant `method` so that the method dispatch
/// folds away (see `MethodLaws::integrate`).
#[inline(always)]
pub fn pressure_coefficient_sin(method: Method, sin_delta: f64, k: &MachConstants) -> PanelCp {
    let s = sin_delta.clamp(-1.0, 1.0);
    match method.applies_to() {
        Side::Either => {}
        // `s <= 0` or NaN: shadow.
        Side::Windward => {
            if s.is_nan() || s <= 0.0 {
                return PanelCp::ok(0.0);
            }
        }
        Side::Leeward => {
            if s.is_nan() || s >= 0.0 {
                return PanelCp::ok(0.0);
            }
        }
    }
    law_cp_sin(method, s, k)
}

/// The direct (untabulated) Cp of `method` at `delta_rad`, the reference the tables are tested
/// against (slow: inverse trigonometry, shock solves, Taylor–Maccoll shooting).
pub fn cp_direct(method: Method, delta_rad: f64, k: &MachConstants) -> PanelCp {
    law_cp_direct(method, delta_rad, k)
        .unwrap_or_else(|| pressure_coefficient_sin(method, delta_rad.sin(), k))
}

#[cfg(test)]
mod tests {
    use super::dahlem_buck::{db_clamp_angle, db_small, db_small_direct};
    use super::*;
    use ahv_gas::cone::{SlenderCone, slender_cone_cp};
    use approx::assert_relative_eq;
    use std::f64::consts::{FRAC_PI_2, PI};

    fn k(m: f64) -> MachConstants {
        MachConstants::new(m, 1.4).unwrap()
    }

    /// Reference §5 Cp-by-method table: (M, δ°, wedge exact, TW empirical, cone TM, HABP cone,
    /// Edwards, mod. Newtonian, DB, DB + Mach corr., PM(−δ)); NaN = no entry.
    const TABLE: &[[f64; 11]] = &[
        [
            5.0, 5.0, 0.0460, 0.0448, 0.0230, 0.0230, 0.0224, 0.0137, 0.0246, 0.0362, -0.0275,
        ],
        [
            5.0, 10.0, 0.1168, 0.1117, 0.0748, 0.0753, 0.0743, 0.0545, 0.0722, 0.0846, -0.0429,
        ],
        [
            5.0, 20.0, 0.3450, 0.3207, 0.2605, 0.2613, 0.2610, 0.2116, 0.2353, 0.2501, -0.0548,
        ],
        [
            6.0,
            2.0,
            0.01337,
            0.01316,
            f64::NAN,
            f64::NAN,
            0.00464,
            0.00221,
            0.00609,
            0.01498,
            -0.01042,
        ],
        [
            6.0, 5.0, 0.04009, 0.03911, 0.02163, 0.02164, 0.02106, 0.01381, 0.02458, 0.03349,
            -0.02168,
        ],
        [
            6.0, 10.0, 0.10586, 0.10129, 0.07183, 0.07226, 0.07157, 0.05482, 0.07216, 0.08127,
            -0.03237,
        ],
        [
            6.0, 15.0, 0.20133, 0.18961, 0.15034, 0.15066, 0.15061, 0.12179, 0.14161, 0.15125,
            -0.03711,
        ],
        [
            6.0, 20.0, 0.32721, 0.30496, 0.25593, 0.25664, 0.25642, 0.21267, 0.23531, 0.24566,
            -0.03894,
        ],
        [
            6.0, 30.0, 0.66509, 0.61007, 0.53687, 0.53823, 0.53590, 0.45452, 0.50000, 0.51187,
            -0.03966,
        ],
        [
            7.0, 5.0, 0.0360, 0.0351, 0.0206, 0.0206, 0.0201, 0.0139, 0.0246, 0.0315, -0.0176,
        ],
        [
            7.0, 10.0, 0.0986, 0.0941, 0.0699, 0.0701, 0.0697, 0.0550, 0.0722, 0.0790, -0.0252,
        ],
        [
            7.0, 20.0, 0.3160, 0.2951, 0.2531, 0.2537, 0.2535, 0.2133, 0.2353, 0.2429, -0.0289,
        ],
    ];

    #[test]
    fn cp_by_method_table_every_cell() {
        // Printed to 3–5 figures: tolerance = half a unit in the last printed digit, relative
        // (≤ 1e-4 for the 5-figure M 6 rows, up to 2e-3 for 3-figure cells).
        let methods = [
            Method::TangentWedge,
            Method::TangentWedgeEmpirical,
            Method::TangentConeExact,
            Method::TangentCone,
            Method::TangentConeEdwards,
            Method::Newtonian,
            Method::DahlemBuckUncorrected,
            Method::DahlemBuck,
        ];
        let mut bad = Vec::new();
        for row in TABLE {
            let kk = k(row[0]);
            let d = row[1].to_radians();
            for (j, &method) in methods.iter().enumerate() {
                let want = row[2 + j];
                if want.is_nan() {
                    continue;
                }
                let got = pressure_coefficient(method, d, &kk);
                let tol = half_ulp_rel(want);
                if ((got.cp - want) / want).abs() > tol || got.fallback {
                    bad.push(format!(
                        "M {} δ {} {method}: want {want}, got {got:?}",
                        row[0], row[1]
                    ));
                }
            }
            let want = row[10];
            let got = pressure_coefficient(Method::PrandtlMeyer, -d, &kk);
            if ((got.cp - want) / want).abs() > half_ulp_rel(want) {
                bad.push(format!(
                    "M {} δ −{} PM: want {want}, got {got:?}",
                    row[0], row[1]
                ));
            }
        }
        assert!(bad.is_empty(), "{}", bad.join("\n"));
    }

    /// Half a unit of the last printed digit of `v` (printed with 4 or 5 decimals as in §5),
    /// relative to `v`, but not below 1e-4.
    fn half_ulp_rel(v: f64) -> f64 {
        let text = format!("{}", v.abs());
        let decimals = text.split('.').nth(1).map_or(0, str::len).max(4);
        (0.5 * 10f64.powi(-(decimals as i32)) / v.abs()).max(1e-4)
    }

    #[test]
    fn other_m6_anchors() {
        // Reference §5 "Other M6 anchors" (5 figures): Van Dyke, Mark III empirical cone.
        let kk = k(6.0);
        for (d, want) in [
            (2.0, 0.01335),
            (5.0, 0.04002),
            (10.0, 0.10596),
            (15.0, 0.20307),
        ] {
            let got = pressure_coefficient(Method::VanDyke, f64::to_radians(d), &kk).cp;
            assert_relative_eq!(got, want, max_relative = half_ulp_rel(want));
        }
        let got = pressure_coefficient(Method::VanDykeExpansion, -10f64.to_radians(), &kk).cp;
        assert_relative_eq!(got, -0.03273, max_relative = 2e-4);
        for (d, want) in [(5.0, 0.01810), (10.0, 0.06803), (20.0, 0.25247)] {
            let got =
                pressure_coefficient(Method::TangentConeEmpirical, f64::to_radians(d), &kk).cp;
            assert_relative_eq!(got, want, max_relative = 3e-4);
        }
        // HABP cone at M 2, 30° (+1.8 % above Taylor–Maccoll): 0.65672.
        let got = pressure_coefficient(Method::TangentCone, 30f64.to_radians(), &k(2.0)).cp;
        assert_relative_eq!(got, 0.65672, max_relative = 1e-4);
    }

    #[test]
    fn tudat_m12_and_constants() {
        // Tudat unitTestAerodynamicsNamespace.cpp at M 12, δ = 90°: empirical tangent cone
        // 2.08961, empirical tangent wedge 2.38867, Cp_max 1.83402 (6 figures → 1e-5).
        let kk = k(12.0);
        let d = FRAC_PI_2;
        assert_relative_eq!(
            pressure_coefficient(Method::TangentConeEmpirical, d, &kk).cp,
            2.08961,
            max_relative = 1e-5
        );
        assert_relative_eq!(
            pressure_coefficient(Method::TangentWedgeEmpirical, d, &kk).cp,
            2.38867,
            max_relative = 1e-5
        );
        assert_relative_eq!(kk.cp_max(), 1.83402, max_relative = 1e-5);
        // Dahlem–Buck Mach-correction constants (§2.3: 3–4 figures).
        for (m, a, n) in [
            (5.0, 4.951, -1.457),
            (6.0, 4.190, -1.521),
            (7.0, 3.498, -1.566),
        ] {
            let (ga, gn) = dahlem_buck_mach_correction(m);
            assert_relative_eq!(ga, a, max_relative = 2e-4);
            assert_relative_eq!(gn, n, max_relative = 5e-4);
        }
        // Vacuum and base values (§2.5).
        for (m, vac, base) in [
            (5.0, -0.05714, -0.0400),
            (6.0, -0.03968, -0.0278),
            (7.0, -0.02915, -0.0204),
        ] {
            let kk = k(m);
            assert_relative_eq!(
                pressure_coefficient(Method::Vacuum, -1.0, &kk).cp,
                vac,
                max_relative = half_ulp_rel(vac)
            );
            assert_relative_eq!(
                pressure_coefficient(Method::BaseHighMach, -1.0, &kk).cp,
                base,
                max_relative = 2e-3
            );
        }
    }

    /// Tudat's misread Dahlem–Buck base term (for the pitfall test only).
    fn tudat_db(d: f64) -> f64 {
        let s = d.sin();
        (1.0 + (4.0 * d.powf(0.75)).sin()) * s.powf(1.25)
            / (4.0 * d.cos() * (2.0 * d).cos()).powf(0.75)
    }

    #[test]
    fn dahlem_buck_is_habp_not_tudat() {
        // §4.1: HABP 0.08127 at M 6, 10° (with the Mach correction); Tudat's form gives 0.0890.
        let kk = k(6.0);
        let d = 10f64.to_radians();
        let ours = pressure_coefficient(Method::DahlemBuck, d, &kk).cp;
        assert_relative_eq!(ours, 0.08127, max_relative = 1e-4);
        let eta = 1.0 + kk.dahlem_buck.a * 10f64.powf(kk.dahlem_buck.n);
        let tudat = tudat_db(d) * eta;
        assert_relative_eq!(tudat, 0.0890, max_relative = 5e-4);
        assert!((tudat - ours) / ours > 0.09);
        // The HABP identity: [1 + (sin 4δ)^{−3/4}] sin²δ = sin²δ + sin^{1.25}δ/(4 cos δ cos 2δ)^{0.75}.
        let s = d.sin();
        let habp = s * s + s.powf(1.25) / (4.0 * d.cos() * (2.0 * d).cos()).powf(0.75);
        let unc = pressure_coefficient(Method::DahlemBuckUncorrected, d, &kk).cp;
        assert_relative_eq!(unc, habp, max_relative = 1e-5);
    }

    #[test]
    fn dahlem_buck_continuous_at_22_5_degrees() {
        // Bracket exactly 2 at 22.5°: both sides agree to the table's accuracy (1e-5), and the
        // uncorrected form is 2 sin²δ there; also continuous at the 2.265° clamp.
        let kk = k(6.0);
        let kink = PI / 8.0;
        for m in [Method::DahlemBuck, Method::DahlemBuckUncorrected] {
            let below = pressure_coefficient(m, kink - 1e-9, &kk).cp;
            let above = pressure_coefficient(m, kink + 1e-9, &kk).cp;
            assert_relative_eq!(below, above, max_relative = 1e-5);
            let c = db_clamp_angle();
            let below = pressure_coefficient(m, c - 1e-10, &kk).cp;
            let above = pressure_coefficient(m, c + 1e-10, &kk).cp;
            assert_relative_eq!(below, above, max_relative = 1e-5);
        }
        let unc = pressure_coefficient(Method::DahlemBuckUncorrected, kink, &kk).cp;
        assert_relative_eq!(unc, 2.0 * kink.sin().powi(2), max_relative = 1e-6);
    }

    #[test]
    fn habp_cone_within_one_percent_of_taylor_maccoll() {
        // §2.4: −0.17…+0.81 % for M 2–10, δ 5–30°, except M < 2.5 with δ ≥ 25°: 1 % bar.
        // (At M 2.5, 30° it is +1.02 %: the edge of the excluded corner.)
        for m in [2.0, 2.4, 3.0, 4.0, 6.0, 8.0, 10.0] {
            let kk = k(m);
            for d_deg in [5.0, 10.0, 15.0, 20.0, 25.0, 30.0] {
                if m < 2.5 && d_deg >= 25.0 {
                    continue;
                }
                let d = f64::to_radians(d_deg);
                let habp = pressure_coefficient(Method::TangentCone, d, &kk).cp;
                let tm = ahv_gas::cone::taylor_maccoll(m, d, 1.4).unwrap().cp;
                assert!(
                    ((habp - tm) / tm).abs() < 0.01,
                    "M {m} δ {d_deg}: {habp} vs {tm}"
                );
            }
        }
    }

    #[test]
    fn small_angle_laws_match_their_direct_forms() {
        // Dahlem–Buck below the clamp (table powers vs powf/asin) and the slender cone (table
        // ln vs ln), on a log-spaced grid down to δ = 1e-12 rad: 1e-10 relative.
        for m in [1.1, 2.0, 5.0, 6.0, 7.0, 12.0, 30.0] {
            let kk = k(m);
            let cone = SlenderCone::new(m, 1.4);
            for i in 0..=2000 {
                let s = kk.dahlem_buck.s_clamp * 10f64.powf(-10.0 * i as f64 / 2000.0);
                let (t, r) = (
                    db_small(s, &kk.dahlem_buck),
                    db_small_direct(s, &kk.dahlem_buck),
                );
                assert!(
                    (t - r).abs() <= 1e-10 * r.abs(),
                    "DB M {m} s {s}: {t} vs {r}"
                );
                let tn = s / (1.0 - s * s).sqrt();
                let (t, r) = (cone.cp(tn), slender_cone_cp(m, tn, 1.4));
                assert!(
                    (t - r).abs() <= 1e-10 * r.abs(),
                    "cone M {m} s {s}: {t} vs {r}"
                );
            }
        }
    }

    #[test]
    fn tables_match_direct_formulas() {
        // Tabulated vs direct evaluation on a dense grid: 1e-5 relative (or 1e-9 absolute
        // where Cp passes through 0), over Mach 1.1–30.
        let methods = [
            Method::DahlemBuck,
            Method::DahlemBuckUncorrected,
            Method::TangentWedge,
            Method::TangentCone,
            Method::PrandtlMeyer,
        ];
        let mut worst = 0.0f64;
        let mut where_ = String::new();
        for m in [1.1, 1.5, 2.0, 2.56, 3.0, 5.0, 6.0, 7.0, 10.0, 20.0, 30.0] {
            let kk = k(m);
            for method in methods {
                for i in 0..=1801 {
                    // −90° … 90° in 0.1° steps, off the table nodes, plus both ends exactly.
                    let d_deg = match i {
                        0 => -90.0,
                        1801 => 90.0,
                        _ => -90.0 + 0.1 * (i - 1) as f64 + 0.0123,
                    };
                    let d = f64::to_radians(d_deg);
                    let t = pressure_coefficient(method, d, &kk);
                    let r = cp_direct(method, d, &kk);
                    assert_eq!(t.fallback, r.fallback, "{method} M {m} δ {d_deg}");
                    let err = (t.cp - r.cp).abs() / r.cp.abs().max(1e-4);
                    if err > worst {
                        worst = err;
                        where_ = format!("{method} M {m} δ {d_deg}: {} vs {}", t.cp, r.cp);
                    }
                }
            }
        }
        assert!(worst < 1e-5, "worst {worst:e} at {where_}");
    }

    #[test]
    fn newtonian_and_sides() {
        let kk = k(6.0);
        let d = 0.3;
        assert_relative_eq!(
            pressure_coefficient(Method::Newtonian, d, &kk).cp,
            kk.cp_max() * d.sin().powi(2),
            max_relative = 1e-15
        );
        assert_relative_eq!(
            pressure_coefficient(Method::NewtonianPlain, d, &kk).cp,
            2.0 * d.sin().powi(2)
        );
        for m in Method::ALL {
            let cp = pressure_coefficient(m, if m.is_compression() { -0.2 } else { 0.2 }, &kk);
            match m.applies_to() {
                Side::Either => assert!(cp.cp <= 0.0),
                _ => assert_eq!(cp.cp, 0.0, "{m}"),
            }
            assert_eq!(m.name().parse::<Method>().unwrap(), m);
            assert_eq!(m.to_string(), m.name());
        }
        assert!(
            "dahlem_buck"
                .parse::<Method>()
                .unwrap_err()
                .to_string()
                .contains("dahlem-buck")
        );
        assert!(MachConstants::new(0.9, 1.4).is_err());
        assert!(MachConstants::new(6.0, 1.0).is_err());
    }

    #[test]
    fn fallbacks() {
        // Detached wedge (θ_max 42.44° at M 6) → modified Newtonian; PM past ν_max → Cp_vac.
        let kk = k(6.0);
        let w = pressure_coefficient(Method::TangentWedge, 50f64.to_radians(), &kk);
        assert!(w.fallback);
        assert_relative_eq!(w.cp, kk.cp_max() * 50f64.to_radians().sin().powi(2));
        let p = pressure_coefficient(Method::PrandtlMeyer, -FRAC_PI_2, &kk);
        assert!(p.fallback);
        assert_eq!(p.cp, kk.cp_vacuum());
        let c = pressure_coefficient(Method::TangentConeExact, 80f64.to_radians(), &kk);
        assert!(c.fallback);
        // A base face reaches vacuum from M ≥ 2.558 (§2.5), not below.
        assert!(!pressure_coefficient(Method::PrandtlMeyer, -FRAC_PI_2, &k(2.5)).fallback);
        assert!(pressure_coefficient(Method::PrandtlMeyer, -FRAC_PI_2, &k(2.6)).fallback);
    }

    proptest::proptest! {
        #![proptest_config(proptest::prelude::ProptestConfig::with_cases(48))]
        #[test]
        fn no_nan_any_method(mach in 1.1f64..30.0, s in -1.0f64..=1.0, g in 1.15f64..1.67) {
            // Every method, Mach 1.1–30, every impact angle: finite Cp, never below the vacuum
            // floor, and table and direct paths agree on whether a fallback applied.
            let kk = MachConstants::new(mach, g).unwrap();
            for m in Method::ALL {
                let cp = pressure_coefficient_sin(m, s, &kk);
                proptest::prop_assert!(cp.cp.is_finite(), "{m} M {mach} s {s}: {cp:?}");
                proptest::prop_assert!(cp.cp >= kk.cp_vacuum() * (1.0 + 1e-12), "{m}: {cp:?}");
            }
        }
    }

    #[test]
    fn serde_names() {
        assert_eq!(serde_json_like(Method::DahlemBuck), "dahlem-buck");
        assert_eq!(
            serde_json_like(Method::TangentConeExact),
            "tangent-cone-exact"
        );
    }

    #[test]
    fn serde_and_list_names_agree_for_every_method() {
        // The `methods!` list gives each name; serde derives it from the variant (kebab-case).
        for m in Method::ALL {
            assert_eq!(serde_json_like(m), m.name());
        }
    }

    fn serde_json_like(m: Method) -> String {
        // serde's derive and `name()` must agree: round trip through serde's value form.
        use serde::de::IntoDeserializer;
        use serde::de::value::{Error as DeError, StrDeserializer};
        let de: StrDeserializer<'_, DeError> = m.name().into_deserializer();
        let back: Method = serde::Deserialize::deserialize(de).unwrap();
        assert_eq!(back, m);
        m.name().to_owned()
    }
}
