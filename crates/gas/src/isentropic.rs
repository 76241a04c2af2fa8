//! Isentropic relations of a calorically perfect gas (NACA Report 1135, Eqs. 43–45 and 80).
//!
//! With ψ(M) = 1 + ½(γ−1)M²: T0/T = ψ, p0/p = ψ^{γ/(γ−1)}, ρ0/ρ = ψ^{1/(γ−1)},
//! A/A* = (1/M)·[2ψ/(γ+1)]^{(γ+1)/(2(γ−1))}.
//!
//! The ratio functions are plain algebra and take already-validated arguments (γ > 1, M ≥ 0;
//! use [`crate::check_gamma`] and [`crate::check_mach`] on user input). The inverse
//! [`mach_from_area_ratio`] validates its input and solves with a bracketed Newton iteration.

use crate::error::{Result, check_gamma, out_of_range};
use crate::solve::newton_bracketed;

/// ψ(M) = 1 + ½(γ−1)M² (= T0/T).
#[inline]
pub fn psi(mach: f64, gamma: f64) -> f64 {
    1.0 + 0.5 * (gamma - 1.0) * mach * mach
}

/// Total-to-static temperature ratio T0/T = ψ(M).
#[inline]
pub fn t0_over_t(mach: f64, gamma: f64) -> f64 {
    psi(mach, gamma)
}

/// Total-to-static pressure ratio p0/p = ψ^{γ/(γ−1)}.
#[inline]
pub fn p0_over_p(mach: f64, gamma: f64) -> f64 {
    psi(mach, gamma).powf(gamma / (gamma - 1.0))
}

/// Total-to-static density ratio ρ0/ρ = ψ^{1/(γ−1)}.
#[inline]
pub fn rho0_over_rho(mach: f64, gamma: f64) -> f64 {
    psi(mach, gamma).powf(1.0 / (gamma - 1.0))
}

/// Area ratio A/A* = (1/M)·[2ψ/(γ+1)]^{(γ+1)/(2(γ−1))} (M > 0; infinite at M = 0).
#[inline]
pub fn area_ratio(mach: f64, gamma: f64) -> f64 {
    (2.0 * psi(mach, gamma) / (gamma + 1.0)).powf((gamma + 1.0) / (2.0 * (gamma - 1.0))) / mach
}

/// Which solution of A/A* = const is wanted.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Branch {
    /// 0 < M ≤ 1.
    Subsonic,
    /// M ≥ 1.
    Supersonic,
}

/// Mach number with A/A* = `a_over_astar` on the chosen branch.
///
/// Solves ln(A/A*(M)) = ln(a) by Newton's method on a bracket (d ln(A/A*)/dM = (M²−1)/(Mψ)),
/// to about 1e-15 relative. `Err` if `a_over_astar` is not finite or below 1, or γ ≤ 1.
pub fn mach_from_area_ratio(a_over_astar: f64, gamma: f64, branch: Branch) -> Result<f64> {
    check_gamma(gamma)?;
    if !(a_over_astar.is_finite() && a_over_astar >= 1.0) {
        return Err(out_of_range(
            "a_over_astar",
            a_over_astar,
            "a finite value >= 1",
        ));
    }
    if a_over_astar == 1.0 {
        return Ok(1.0);
    }
    let target = a_over_astar.ln();
    let f = |m: f64| {
        let p = psi(m, gamma);
        (area_ratio(m, gamma).ln() - target, (m * m - 1.0) / (m * p))
    };
    let m = match branch {
        Branch::Subsonic => {
            // A/A* ≈ (2/(γ+1))^{(γ+1)/(2(γ−1))} / M for small M: a good start and a bracket.
            let c = (2.0 / (gamma + 1.0)).powf((gamma + 1.0) / (2.0 * (gamma - 1.0)));
            let guess = (c / a_over_astar).min(0.5);
            let lo = guess * 0.5;
            newton_bracketed(f, lo, 1.0, guess, 1e-15)
        }
        Branch::Supersonic => {
            let mut hi = 2.0;
            while area_ratio(hi, gamma) < a_over_astar {
                hi *= 2.0;
            }
            newton_bracketed(f, 1.0, hi, 0.5 * (1.0 + hi), 1e-15)
        }
    };
    Ok(m)
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    #[test]
    fn style_anchor_p0_over_p_at_mach_2() {
        // STYLE.md anchor: 7.824 at M 2 (four figures).
        assert_relative_eq!(p0_over_p(2.0, 1.4), 7.824, max_relative = 1e-4);
    }

    #[test]
    fn area_ratio_round_trip_both_branches() {
        // Newton to 1e-15 on a smooth monotone function: round trip to 1e-12.
        for &m in &[0.05, 0.3, 0.7, 0.99, 1.01, 1.5, 3.0, 8.0, 25.0] {
            for &g in &[1.2, 1.3, 1.4, 5.0 / 3.0] {
                let a = area_ratio(m, g);
                let branch = if m < 1.0 {
                    Branch::Subsonic
                } else {
                    Branch::Supersonic
                };
                let back = mach_from_area_ratio(a, g, branch).unwrap();
                assert_relative_eq!(back, m, max_relative = 1e-12);
            }
        }
    }

    #[test]
    fn area_ratio_rejects_bad_input() {
        assert!(mach_from_area_ratio(0.5, 1.4, Branch::Supersonic).is_err());
        assert!(mach_from_area_ratio(f64::NAN, 1.4, Branch::Supersonic).is_err());
        assert!(mach_from_area_ratio(2.0, 1.0, Branch::Supersonic).is_err());
        assert_eq!(mach_from_area_ratio(1.0, 1.4, Branch::Subsonic), Ok(1.0));
    }
}
