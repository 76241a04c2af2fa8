//! Normal shock relations (NACA Report 1135, Eqs. 93–101) and the stagnation pressure behind
//! a normal shock (Rayleigh pitot formula, NACA 1135 Eq. 100), which sets the modified
//! Newtonian Cp_max.
//!
//! p2/p1 = 1 + 2γ(M²−1)/(γ+1); ρ2/ρ1 = (γ+1)M²/(2+(γ−1)M²); T2/T1 = (p2/p1)/(ρ2/ρ1);
//! M2² = ψ(M)/(γM² − ½(γ−1)); p02/p01 = (ρ2/ρ1)^{γ/(γ−1)}·(p1/p2)^{1/(γ−1)}.
//! The jump is evaluated from M²−1 with `ln_1p`, so weak shocks keep full relative precision.

use crate::error::{Result, check_gamma, check_mach};
use crate::isentropic::{p0_over_p, psi};

/// The state behind a normal shock, as ratios to the state ahead.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct NormalShock {
    /// Static pressure ratio p2/p1.
    pub p2_p1: f64,
    /// Density ratio ρ2/ρ1.
    pub rho2_rho1: f64,
    /// Static temperature ratio T2/T1.
    pub t2_t1: f64,
    /// Mach number behind the shock.
    pub m2: f64,
    /// Total pressure ratio p02/p01.
    pub p02_p01: f64,
}

/// The jump for an upstream normal Mach number squared `mn1_sq`, given `e = mn1_sq − 1`
/// computed by the caller without cancellation.
pub(crate) fn jump(mn1_sq: f64, e: f64, gamma: f64) -> NormalShock {
    let g = gamma;
    let dp = 2.0 * g / (g + 1.0) * e;
    let p2_p1 = 1.0 + dp;
    let drho = 2.0 * e / (2.0 + (g - 1.0) * mn1_sq);
    let rho2_rho1 = 1.0 + drho;
    let t2_t1 = p2_p1 / rho2_rho1;
    let m2_sq = psi(mn1_sq.sqrt(), g) / (g * mn1_sq - 0.5 * (g - 1.0));
    let ln_p0 = (g * drho.ln_1p() - dp.ln_1p()) / (g - 1.0);
    NormalShock {
        p2_p1,
        rho2_rho1,
        t2_t1,
        m2: m2_sq.sqrt(),
        p02_p01: ln_p0.exp(),
    }
}

/// The normal shock at upstream Mach `m1` (≥ 1; `m1 = 1` is the identity).
/// `Err` for `m1 < 1`, non-finite input or γ ≤ 1.
pub fn normal_shock(m1: f64, gamma: f64) -> Result<NormalShock> {
    check_gamma(gamma)?;
    check_mach("m1", m1, 1.0)?;
    Ok(jump(m1 * m1, (m1 - 1.0) * (m1 + 1.0), gamma))
}

/// Pitot (stagnation) pressure behind a normal shock over the free-stream static pressure,
/// p02/p1 = [(γ+1)²M²/(4γM² − 2(γ−1))]^{γ/(γ−1)}·(1 − γ + 2γM²)/(γ+1) (Rayleigh pitot formula)
/// for M ≥ 1; the isentropic p0/p for M < 1 (no shock). Arguments already validated (γ > 1).
pub fn pitot_p02_over_p1(m1: f64, gamma: f64) -> f64 {
    let g = gamma;
    if m1 < 1.0 {
        return p0_over_p(m1, g);
    }
    let m_sq = m1 * m1;
    let a = (g + 1.0) * (g + 1.0) * m_sq / (4.0 * g * m_sq - 2.0 * (g - 1.0));
    a.powf(g / (g - 1.0)) * (1.0 - g + 2.0 * g * m_sq) / (g + 1.0)
}

/// Stagnation-point pressure coefficient Cp_max = (2/(γM²))(p02/p∞ − 1), the modified Newtonian
/// constant (Lees). Tends to 1.8394 as M → ∞ for γ = 1.4. Arguments already validated (M > 0).
pub fn cp_max(m_inf: f64, gamma: f64) -> f64 {
    2.0 / (gamma * m_inf * m_inf) * (pitot_p02_over_p1(m_inf, gamma) - 1.0)
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    #[test]
    fn style_anchor_pressure_ratio_at_mach_2() {
        // STYLE.md anchor, exact: 1 + 2.8·3/2.4 = 4.5; rounding only.
        assert_relative_eq!(
            normal_shock(2.0, 1.4).unwrap().p2_p1,
            4.5,
            max_relative = 1e-14
        );
    }

    #[test]
    fn pitot_equals_shock_then_isentropic() {
        // Independent path: p02/p1 = (p02/p01)·(p01/p1); two formulas, rounding only (1e-12).
        for &m in &[1.0, 1.2, 2.0, 5.0, 12.0, 30.0] {
            for &g in &[1.15, 1.4, 5.0 / 3.0] {
                let ns = normal_shock(m, g).unwrap();
                assert_relative_eq!(
                    pitot_p02_over_p1(m, g),
                    ns.p02_p01 * p0_over_p(m, g),
                    max_relative = 1e-12
                );
            }
        }
    }

    #[test]
    fn cp_max_hypersonic_limit() {
        // M → ∞: Cp_max → (4/(γ+1))·[(γ+1)²/(4γ)]^{γ/(γ−1)} = 1.8394 (reference §1.2); at
        // M = 1e4 the O(1/M²) remainder is far below 1e-6.
        let g: f64 = 1.4;
        let limit = 4.0 / (g + 1.0) * ((g + 1.0).powi(2) / (4.0 * g)).powf(g / (g - 1.0));
        assert_relative_eq!(limit, 1.8394, max_relative = 2e-5);
        assert_relative_eq!(cp_max(1e4, g), limit, max_relative = 1e-6);
    }

    #[test]
    fn weak_shock_keeps_precision() {
        // Entropy rise is third order: 1 − p02/p01 ≈ (2γ/(γ+1)²)·(2/3)ε³·... > 0 and tiny; the
        // ln_1p form must not round it to exactly 1 or above.
        let ns = normal_shock(1.0 + 1e-3, 1.4).unwrap();
        assert!(ns.p02_p01 < 1.0 && ns.p02_p01 > 1.0 - 1e-8);
        assert!(normal_shock(0.99, 1.4).is_err());
        assert!(normal_shock(2.0, 0.9).is_err());
        assert!(normal_shock(f64::INFINITY, 1.4).is_err());
    }
}
