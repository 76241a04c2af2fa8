//! Rayleigh flow: constant-area, frictionless duct with heat addition (NACA Report 1135,
//! Eqs. 51–55 by way of Shapiro 1953, Vol. I, ch. 8).
//!
//! Star ratios (state at M = 1 with the same mass flux and impulse):
//! Tt/Tt* = (γ+1)M²(2+(γ−1)M²)/(1+γM²)², p/p* = (γ+1)/(1+γM²), T/T* = (γ+1)²M²/(1+γM²)²,
//! pt/pt* = (p/p*)·[2ψ(M)/(γ+1)]^{γ/(γ−1)}.
//!
//! Heat addition Tt2/Tt1 = τ from M1: r = τ·Tt1/Tt* must satisfy r ≤ 1; then M2² solves the
//! quadratic [(γ²−1) − rγ²]x² + 2(γ+1−rγ)x − r = 0, whose discriminant is 4(γ+1)²(1−r), so
//! x = [(γ+1−rγ) ∓ (γ+1)√(1−r)]/(rγ² − γ² + 1): the smaller root is the subsonic branch, the
//! larger the supersonic one; the branch of M1 is kept (no shock is inserted). r > 1 is thermal
//! choking: status [`RayleighStatus::Choked`] with the numbers at the choke point M2 = 1.
//! Cooling on the supersonic branch is bounded by M → ∞, r ≥ (γ²−1)/γ²: beyond it `Err`.

use crate::error::{Result, check_gamma, check_mach, out_of_range};
use crate::isentropic::psi;

/// Tt/Tt* = (γ+1)M²(2+(γ−1)M²)/(1+γM²)².
#[inline]
pub fn tt_over_tt_star(mach: f64, gamma: f64) -> f64 {
    let m_sq = mach * mach;
    let d = 1.0 + gamma * m_sq;
    (gamma + 1.0) * m_sq * (2.0 + (gamma - 1.0) * m_sq) / (d * d)
}

/// p/p* = (γ+1)/(1+γM²).
#[inline]
pub fn p_over_p_star(mach: f64, gamma: f64) -> f64 {
    (gamma + 1.0) / (1.0 + gamma * mach * mach)
}

/// T/T* = (γ+1)²M²/(1+γM²)².
#[inline]
pub fn t_over_t_star(mach: f64, gamma: f64) -> f64 {
    let r = p_over_p_star(mach, gamma) * mach;
    r * r
}

/// pt/pt* = (p/p*)·[2ψ(M)/(γ+1)]^{γ/(γ−1)}.
#[inline]
pub fn pt_over_pt_star(mach: f64, gamma: f64) -> f64 {
    p_over_p_star(mach, gamma)
        * (2.0 * psi(mach, gamma) / (gamma + 1.0)).powf(gamma / (gamma - 1.0))
}

/// Whether the heat addition fits in the duct.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum RayleighStatus {
    /// The exit state exists on the entry branch (`"ok"`).
    Ok,
    /// More heat than brings the flow to M = 1 (`"choked"`): numbers at the choke point.
    Choked,
}

/// Exit state of a Rayleigh heat addition, ratios exit/entry.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Rayleigh {
    /// Ok, or choked (the numbers then hold the M2 = 1 state).
    pub status: RayleighStatus,
    /// Exit Mach number (1 when choked).
    pub m2: f64,
    /// Static pressure ratio p2/p1.
    pub p2_p1: f64,
    /// Static temperature ratio T2/T1.
    pub t2_t1: f64,
    /// Total pressure ratio pt2/pt1.
    pub pt2_pt1: f64,
    /// Total temperature ratio that chokes the flow from M1, Tt*/Tt1.
    pub tt_choke_over_tt1: f64,
}

/// Heat addition (τ = `tt2_over_tt1` > 1) or removal (τ < 1) at constant area from Mach `m1`,
/// staying on the branch of `m1` (M1 = 1 counts as supersonic).
/// `Err` for `m1 <= 0`, τ ≤ 0 or non-finite, γ ≤ 1, or supersonic cooling beyond M → ∞.
pub fn heat_addition(m1: f64, tt2_over_tt1: f64, gamma: f64) -> Result<Rayleigh> {
    check_gamma(gamma)?;
    check_mach("m1", m1, 0.0)?;
    if m1 == 0.0 {
        return Err(out_of_range("m1", m1, "a finite value > 0"));
    }
    if !(tt2_over_tt1.is_finite() && tt2_over_tt1 > 0.0) {
        return Err(out_of_range(
            "tt2_over_tt1",
            tt2_over_tt1,
            "a finite value > 0",
        ));
    }
    let g = gamma;
    let t1 = tt_over_tt_star(m1, g);
    let r = t1 * tt2_over_tt1;
    let supersonic = m1 >= 1.0;
    let (status, m2) = if r >= 1.0 {
        (
            if r > 1.0 {
                RayleighStatus::Choked
            } else {
                RayleighStatus::Ok
            },
            1.0,
        )
    } else {
        let bb = g + 1.0 - r * g;
        let root = (g + 1.0) * (1.0 - r).sqrt();
        let x = if supersonic {
            let a = r * g * g - g * g + 1.0; // = −(A of the quadratic)
            if a <= 0.0 {
                let allowed = format!(
                    "a value >= {} (supersonic cooling is bounded by M -> infinity)",
                    (g * g - 1.0) / (g * g) / t1
                );
                return Err(out_of_range("tt2_over_tt1", tt2_over_tt1, allowed));
            }
            (bb + root) / a
        } else {
            // Smaller root in the cancellation-free form r/(bb + root).
            r / (bb + root)
        };
        (RayleighStatus::Ok, x.sqrt())
    };
    let pr = p_over_p_star(m2, g) / p_over_p_star(m1, g);
    Ok(Rayleigh {
        status,
        m2,
        p2_p1: pr,
        t2_t1: t_over_t_star(m2, g) / t_over_t_star(m1, g),
        pt2_pt1: pt_over_pt_star(m2, g) / pt_over_pt_star(m1, g),
        tt_choke_over_tt1: 1.0 / t1,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    #[test]
    fn exit_mach_solves_the_star_relation_on_both_branches() {
        // Closed-form root, checked against the forward relation: rounding only (1e-12).
        for &(m1, tau) in &[
            (3.0, 1.2),
            (3.0, 1.5),
            (2.0, 0.8),
            (0.3, 2.0),
            (0.5, 0.7),
            (0.9, 1.005),
        ] {
            let out = heat_addition(m1, tau, 1.4).unwrap();
            assert_eq!(out.status, RayleighStatus::Ok);
            assert_relative_eq!(
                tt_over_tt_star(out.m2, 1.4),
                tt_over_tt_star(m1, 1.4) * tau,
                max_relative = 1e-12
            );
            assert_eq!(out.m2 > 1.0, m1 > 1.0);
        }
    }

    #[test]
    fn choking_status_and_choke_point() {
        let out = heat_addition(3.0, 2.0, 1.4).unwrap();
        assert_eq!(out.status, RayleighStatus::Choked);
        assert_eq!(out.m2, 1.0);
        assert_relative_eq!(out.p2_p1, p_over_p_star(1.0, 1.4) / p_over_p_star(3.0, 1.4));
        assert!(heat_addition(3.0, 0.1, 1.4).is_err());
        assert!(heat_addition(3.0, -1.0, 1.4).is_err());
        assert!(heat_addition(0.0, 1.1, 1.4).is_err());
    }
}
