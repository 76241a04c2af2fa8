//! US Standard Atmosphere 1976, 0–86 km geometric altitude.
//!
//! Source: *U.S. Standard Atmosphere, 1976* (NOAA/NASA/USAF), Part 1, Eqs. 18, 23, 33a/33b, 42
//! and Table 4; constants and layer table as in `docs/dynamics.md` §3.
//!
//! - Geopotential altitude from geometric altitude h: `H = r0 h / (r0 + h)`, r0 = 6 356 766 m.
//! - Temperature, linear in H in each of the seven layers: `T = T_b + L_b (H − H_b)`.
//! - Pressure: `p = p_b (T_b / T)^(g0 / (R L_b))` for `L_b ≠ 0`,
//!   `p = p_b exp(−g0 (H − H_b) / (R T_b))` for `L_b = 0`.
//! - Density `ρ = p / (R T)`, speed of sound `a = √(γ R T)` with γ = 1.4 and the US76 gas constant
//!   `R = R* / M0 = 8.31432 / 0.0289644 = 287.0531 J/(kg·K)` (not [`crate`]'s 287.05).
//!
//! The layer base pressures `p_b` are computed once by this same recursion from the sea-level
//! 101 325 Pa (so the profile is continuous at every layer bound to round-off); they agree with
//! the printed US76 values to 2e-7 relative (tested).
//!
//! The paper (Li, Lin & Xu 2011, Eqs. 33–34) uses `ρ = 0.003484 p/T` and `c = 20.05 √T`; both
//! agree with these exact relations to better than 2e-4 (tested), so the exact ones are used.
//!
//! Above 86 km geometric (84.852 km geopotential) the molecular-weight variation of US76 sets in
//! and this model returns an error, as it does below sea level.
//!
//! ```
//! use ahv_gas::atmosphere::us76;
//! let sl = us76(0.0).unwrap();
//! assert!((sl.pressure_pa - 101_325.0).abs() < 1e-9);
//! assert!((sl.density_kg_m3 - 1.225).abs() < 1e-4);
//! let a = us76(25_000.0).unwrap();
//! assert!((a.pressure_pa / 2549.22 - 1.0).abs() < 1e-5);
//! assert!(us76(90_000.0).is_err());
//! ```

use std::sync::LazyLock;

/// Standard gravity g0 [m/s²] (US76).
pub const G0_M_S2: f64 = 9.80665;
/// Universal gas constant R* [J/(mol·K)] as US76 uses it.
pub const R_STAR_J_MOL_K: f64 = 8.31432;
/// Sea-level mean molecular weight M0 [kg/mol] (US76).
pub const M0_KG_MOL: f64 = 0.028_964_4;
/// US76 specific gas constant of air, R*/M0 ≈ 287.0531 J/(kg·K).
pub const R_US76_J_KG_K: f64 = R_STAR_J_MOL_K / M0_KG_MOL;
/// Ratio of specific heats used for the speed of sound (US76).
pub const GAMMA_US76: f64 = 1.4;
/// Effective Earth radius r0 \[m\] for the geopotential conversion (US76).
pub const R0_M: f64 = 6_356_766.0;
/// Sea-level pressure \[Pa\].
pub const P0_PA: f64 = 101_325.0;
/// Sea-level temperature \[K\].
pub const T0_K: f64 = 288.15;
/// Highest geometric altitude this model covers \[m\] (86 km; 84.852 km geopotential).
pub const MAX_ALTITUDE_M: f64 = 86_000.0;
/// Lowest geometric altitude this model covers \[m\] (sea level).
pub const MIN_ALTITUDE_M: f64 = 0.0;

/// Layer bases: geopotential altitude H_b [m] and lapse rate L_b [K/m] (US76 Table 4).
const LAYERS: [(f64, f64); 7] = [
    (0.0, -0.0065),
    (11_000.0, 0.0),
    (20_000.0, 0.001),
    (32_000.0, 0.0028),
    (47_000.0, 0.0),
    (51_000.0, -0.0028),
    (71_000.0, -0.002),
];

/// Base temperature T_b [K] and pressure p_b [Pa] of each layer, from the recursion.
static BASES: LazyLock<[(f64, f64); 7]> = LazyLock::new(|| {
    let mut out = [(T0_K, P0_PA); 7];
    for k in 1..LAYERS.len() {
        let (hb, lb) = LAYERS[k - 1];
        let (tb, pb) = out[k - 1];
        let dh = LAYERS[k].0 - hb;
        out[k] = layer_state(&Layer::new(hb, lb, tb, pb), dh);
    }
    out
});

/// One layer with the constants [`us76`] needs, computed once: the same operations on the same
/// values as computing them per call, so the same bits, minus a division per call.
#[derive(Clone, Copy, Debug)]
struct Layer {
    /// Base geopotential altitude H_b \[m\].
    hb: f64,
    /// Lapse rate L_b [K/m].
    lb: f64,
    /// Base temperature T_b \[K\].
    tb: f64,
    /// Base pressure p_b \[Pa\].
    pb: f64,
    /// `g0 / (R L_b)` (gradient layers) or `R T_b` (isothermal layers).
    k: f64,
}

impl Layer {
    fn new(hb: f64, lb: f64, tb: f64, pb: f64) -> Self {
        let k = if lb == 0.0 {
            R_US76_J_KG_K * tb
        } else {
            G0_M_S2 / (R_US76_J_KG_K * lb)
        };
        Self { hb, lb, tb, pb, k }
    }
}

/// The seven layers of [`LAYERS`] with their bases ([`BASES`]).
static LAYER_CONSTANTS: LazyLock<[Layer; 7]> = LazyLock::new(|| {
    std::array::from_fn(|k| Layer::new(LAYERS[k].0, LAYERS[k].1, BASES[k].0, BASES[k].1))
});

/// Temperature and pressure a height `dh` [m, geopotential] above a layer base.
#[inline]
fn layer_state(l: &Layer, dh: f64) -> (f64, f64) {
    if l.lb == 0.0 {
        (l.tb, l.pb * (-G0_M_S2 * dh / l.k).exp())
    } else {
        let t = l.tb + l.lb * dh;
        (t, l.pb * (l.tb / t).powf(l.k))
    }
}

/// One US76 layer: base geopotential altitude H_b \[m\], lapse rate L_b \[K/m\], base
/// temperature T_b \[K\] and base pressure p_b \[Pa\] (the values [`us76`] uses, for exports
/// that write the atmosphere out, e.g. as JSBSim functions).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Us76Layer {
    /// H_b \[m\] (geopotential).
    pub base_geopotential_m: f64,
    /// L_b \[K/m\].
    pub lapse_rate_k_m: f64,
    /// T_b \[K\].
    pub base_temperature_k: f64,
    /// p_b \[Pa\].
    pub base_pressure_pa: f64,
}

/// The seven layers of [`us76`], lowest first.
pub fn us76_layers() -> [Us76Layer; 7] {
    std::array::from_fn(|k| {
        let l = &LAYER_CONSTANTS[k];
        Us76Layer {
            base_geopotential_m: l.hb,
            lapse_rate_k_m: l.lb,
            base_temperature_k: l.tb,
            base_pressure_pa: l.pb,
        }
    })
}

/// The atmosphere at one altitude (SI).
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Atmosphere {
    /// Static temperature \[K\].
    pub temperature_k: f64,
    /// Static pressure \[Pa\].
    pub pressure_pa: f64,
    /// Density [kg/m³].
    pub density_kg_m3: f64,
    /// Speed of sound [m/s].
    pub speed_of_sound_m_s: f64,
}

/// The report of `ahv atmosphere --json` and `ahv.atmosphere`: the altitude \[km\] (the
/// interface unit) and the [`Atmosphere`] there.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub struct AtmosphereReport {
    /// Geometric altitude \[km\].
    pub altitude_km: f64,
    /// The atmosphere at that altitude.
    #[serde(flatten)]
    pub atmosphere: Atmosphere,
}

/// Why the atmosphere could not be evaluated (bad input, never physics).
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum AtmosphereError {
    /// The geometric altitude is not finite or outside 0–86 000 m.
    #[error(
        "altitude_m = {altitude_m} is outside the US Standard Atmosphere 1976 range \
         ({MIN_ALTITUDE_M} to {MAX_ALTITUDE_M} m geometric, i.e. 0 to 86 km)"
    )]
    AltitudeOutOfRange {
        /// The altitude that was asked for \[m\].
        altitude_m: f64,
    },
    /// A density to invert is not finite or outside the range the model covers.
    #[error(
        "density_kg_m3 = {density_kg_m3} is outside the US Standard Atmosphere 1976 range \
         ({min_kg_m3} to {max_kg_m3} kg/m³ for 0 to 86 km)"
    )]
    DensityOutOfRange {
        /// The density that was asked for [kg/m³].
        density_kg_m3: f64,
        /// Density at 86 km [kg/m³].
        min_kg_m3: f64,
        /// Density at sea level [kg/m³].
        max_kg_m3: f64,
    },
}

/// Geopotential altitude \[m\] of a geometric altitude `altitude_m` \[m\] (US76 Eq. 18).
pub fn geopotential_m(altitude_m: f64) -> f64 {
    R0_M * altitude_m / (R0_M + altitude_m)
}

/// US Standard Atmosphere 1976 at geometric altitude `altitude_m` \[m\], 0 to 86 000 m.
///
/// # Errors
/// [`AtmosphereError::AltitudeOutOfRange`] for a non-finite altitude or one outside 0–86 km.
#[inline]
pub fn us76(altitude_m: f64) -> Result<Atmosphere, AtmosphereError> {
    if !altitude_m.is_finite() || !(MIN_ALTITUDE_M..=MAX_ALTITUDE_M).contains(&altitude_m) {
        return Err(AtmosphereError::AltitudeOutOfRange { altitude_m });
    }
    let h = geopotential_m(altitude_m);
    let k = LAYERS.iter().rposition(|&(hb, _)| h >= hb).unwrap_or(0);
    let layer = &LAYER_CONSTANTS[k];
    let (t, p) = layer_state(layer, h - layer.hb);
    Ok(Atmosphere {
        temperature_k: t,
        pressure_pa: p,
        density_kg_m3: p / (R_US76_J_KG_K * t),
        speed_of_sound_m_s: (GAMMA_US76 * R_US76_J_KG_K * t).sqrt(),
    })
}

/// The geometric altitude \[m\] at which the US76 density equals `density_kg_m3` (bisection; the
/// density falls monotonically with altitude). Used for the q and heating floors of the flight
/// corridor. Accurate to 1e-6 m.
///
/// # Errors
/// [`AtmosphereError::DensityOutOfRange`] when the density is not finite or not between the
/// densities at 86 km and at sea level.
pub fn altitude_from_density(density_kg_m3: f64) -> Result<f64, AtmosphereError> {
    let rho = |h: f64| us76(h).map(|a| a.density_kg_m3);
    let max = rho(MIN_ALTITUDE_M)?;
    let min = rho(MAX_ALTITUDE_M)?;
    if !density_kg_m3.is_finite() || density_kg_m3 < min || density_kg_m3 > max {
        return Err(AtmosphereError::DensityOutOfRange {
            density_kg_m3,
            min_kg_m3: min,
            max_kg_m3: max,
        });
    }
    let (mut lo, mut hi) = (MIN_ALTITUDE_M, MAX_ALTITUDE_M);
    while hi - lo > 1e-6 {
        let mid = 0.5 * (lo + hi);
        if rho(mid)? > density_kg_m3 {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    Ok(0.5 * (lo + hi))
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    /// Rows of `dynamics.md` §3 (computed from the US76 formulas, 6 significant digits printed):
    /// h m, T K, p Pa, ρ kg/m³, a m/s. Tolerance 1e-5 relative = the printed precision.
    const ROWS: [(f64, f64, f64, f64, f64); 5] = [
        (24_400.0, 220.957, 2794.68, 4.40618e-2, 297.99),
        (25_000.0, 221.552, 2549.22, 4.00839e-2, 298.39),
        (30_000.0, 226.509, 1197.03, 1.84102e-2, 301.71),
        (30_500.0, 227.004, 1110.96, 1.70492e-2, 302.04),
        (35_000.0, 236.513, 574.59, 8.46338e-3, 308.30),
    ];

    #[test]
    fn reference_rows() {
        for (h, t, p, rho, a) in ROWS {
            let s = us76(h).unwrap();
            assert_relative_eq!(s.temperature_k, t, max_relative = 5e-6);
            assert_relative_eq!(s.pressure_pa, p, max_relative = 1e-5);
            assert_relative_eq!(s.density_kg_m3, rho, max_relative = 1e-5);
            // a printed to 0.01 m/s: 2e-5 relative.
            assert_relative_eq!(s.speed_of_sound_m_s, a, max_relative = 2e-5);
        }
    }

    #[test]
    fn sea_level() {
        let s = us76(0.0).unwrap();
        assert_eq!(s.temperature_k, 288.15);
        assert_eq!(s.pressure_pa, 101_325.0);
        // US76 Table I: 1.2250 kg/m³, 340.29 m/s (printed digits).
        assert_relative_eq!(s.density_kg_m3, 1.2250, max_relative = 5e-5);
        assert_relative_eq!(s.speed_of_sound_m_s, 340.294, max_relative = 5e-6);
    }

    #[test]
    fn base_pressures_match_us76_table() {
        // Printed US76 base pressures (dynamics.md §3 table); the recursion reproduces them to
        // the printed 7 significant digits.
        let printed = [
            101_325.0, 22_632.06, 5474.889, 868.0187, 110.9063, 66.938_87, 3.956_420,
        ];
        let temps = [288.15, 216.65, 216.65, 228.65, 270.65, 270.65, 214.65];
        for k in 0..7 {
            assert_relative_eq!(BASES[k].1, printed[k], max_relative = 2e-7);
            assert_relative_eq!(BASES[k].0, temps[k], max_relative = 1e-12);
        }
        // Top of the model: 84.852 km geopotential, 186.946 K, 0.373384 Pa.
        let top = us76(MAX_ALTITUDE_M).unwrap();
        assert_relative_eq!(top.temperature_k, 186.946, max_relative = 1e-5);
        assert_relative_eq!(top.pressure_pa, 0.373_384, max_relative = 2e-5);
    }

    #[test]
    fn layer_constants_give_the_per_call_formula_bit_for_bit() {
        // The formulas with every constant computed per call, as before the layer constants.
        let per_call = |z: f64| {
            let h = geopotential_m(z);
            let k = LAYERS.iter().rposition(|&(hb, _)| h >= hb).unwrap_or(0);
            let (hb, lb) = LAYERS[k];
            let (tb, pb) = BASES[k];
            let dh = h - hb;
            if lb == 0.0 {
                (tb, pb * (-G0_M_S2 * dh / (R_US76_J_KG_K * tb)).exp())
            } else {
                let t = tb + lb * dh;
                (t, pb * (tb / t).powf(G0_M_S2 / (R_US76_J_KG_K * lb)))
            }
        };
        let mut z = 0.0;
        while z <= MAX_ALTITUDE_M {
            let a = us76(z).unwrap();
            let (t, p) = per_call(z);
            assert_eq!(a.temperature_k.to_bits(), t.to_bits(), "{z}");
            assert_eq!(a.pressure_pa.to_bits(), p.to_bits(), "{z}");
            z += 7.25;
        }
    }

    #[test]
    fn continuous_at_layer_bounds() {
        for &(hb, _) in &LAYERS[1..] {
            // Geometric altitude of the geopotential layer bound.
            let z = R0_M * hb / (R0_M - hb);
            let below = us76(z * (1.0 - 1e-13)).unwrap();
            let above = us76(z * (1.0 + 1e-13)).unwrap();
            // Step of 2e-13 relative in z: values may move by that order, far below 1e-10.
            assert_relative_eq!(
                below.temperature_k,
                above.temperature_k,
                max_relative = 1e-10
            );
            assert_relative_eq!(below.pressure_pa, above.pressure_pa, max_relative = 1e-10);
            assert_relative_eq!(
                below.density_kg_m3,
                above.density_kg_m3,
                max_relative = 1e-10
            );
        }
    }

    #[test]
    fn paper_eqs_33_34_agree() {
        // Eq. 33 ρ = 0.003484 p/T, Eq. 34 c = 20.05 √T: within 2e-4 of US76 (dynamics.md §2).
        let mut h = 0.0;
        while h <= MAX_ALTITUDE_M {
            let s = us76(h).unwrap();
            let rho33 = 0.003484 * s.pressure_pa / s.temperature_k;
            let c34 = 20.05 * s.temperature_k.sqrt();
            assert_relative_eq!(rho33, s.density_kg_m3, max_relative = 2e-4);
            assert_relative_eq!(c34, s.speed_of_sound_m_s, max_relative = 2e-4);
            h += 500.0;
        }
    }

    #[test]
    fn out_of_range_is_an_error() {
        for h in [-1.0, 86_000.1, 1e9, f64::NAN, f64::INFINITY] {
            let e = us76(h).unwrap_err();
            let msg = e.to_string();
            assert!(msg.contains("altitude_m") && msg.contains("86000"), "{msg}");
        }
        assert!(us76(86_000.0).is_ok());
    }

    #[test]
    fn density_inversion_round_trips() {
        for h in [0.0, 10_000.0, 24_400.0, 30_500.0, 60_000.0, 85_000.0] {
            let rho = us76(h).unwrap().density_kg_m3;
            let back = altitude_from_density(rho).unwrap();
            assert!((back - h).abs() < 1e-5, "{h} -> {back}");
        }
        assert!(altitude_from_density(2.0).is_err());
        assert!(altitude_from_density(f64::NAN).is_err());
        // dynamics.md §6: q floor at 1800 m/s, q_max 9e4 Pa: 22.94 km.
        let h = altitude_from_density(2.0 * 9e4 / (1800.0f64 * 1800.0)).unwrap();
        assert!((h / 1000.0 - 22.94).abs() < 0.005, "{h}");
    }

    proptest::proptest! {
        #[test]
        fn monotone_and_finite(h in 0.0f64..86_000.0) {
            let a = us76(h).unwrap();
            let b = us76((h + 1.0).min(MAX_ALTITUDE_M)).unwrap();
            proptest::prop_assert!(a.pressure_pa.is_finite() && a.pressure_pa > 0.0);
            proptest::prop_assert!(b.pressure_pa <= a.pressure_pa);
            proptest::prop_assert!(b.density_kg_m3 <= a.density_kg_m3);
        }
    }
}
