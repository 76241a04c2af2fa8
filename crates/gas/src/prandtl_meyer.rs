//! Prandtl–Meyer expansion (NACA Report 1135, Eq. 171) and its inverse.
//!
//! ν(M) = √((γ+1)/(γ−1))·atan√((γ−1)(M²−1)/(γ+1)) − atan√(M²−1),
//! ν_max = (π/2)(√((γ+1)/(γ−1)) − 1) (130.454° for γ = 1.4; expansion to vacuum).
//! In b = √(M²−1), k = (γ−1)/(γ+1): ν(b) = k^{−1/2} atan(√k b) − atan b,
//! dν/db = (1−k)b²/((1+kb²)(1+b²)).
//!
//! Inverse: for γ = 1.4 the start is Hall's closed form (I. M. Hall, Aeronautical Journal,
//! Sept. 1975, p. 417): y = (ν/ν_max)^{2/3},
//! M = (1 + 1.3604y + 0.0962y² − 0.5127y³)/(1 − 0.6722y − 0.3278y²) (max. relative error 5.4e-4),
//! polished by Newton in b to machine precision (two steps reach ≈ 1e-13, the loop stops at the
//! rounding floor). For other γ the start comes from the small-ν (ν ≈ (1−k)b³/3)
//! and large-ν (ν_max − ν ≈ (1/k − 1)/b) asymptotes, and the same Newton iteration runs
//! safeguarded by bisection on a bracket. Past ν_max there is no Mach number (vacuum): `None`.
//!
//! Expansion by a turn Δθ ≥ 0 from state 1: ν2 = ν(M1) + Δθ, M2 = ν⁻¹(ν2),
//! p2/p1 = [ψ(M1)/ψ(M2)]^{γ/(γ−1)}, T2/T1 = ψ(M1)/ψ(M2) (p0 and T0 constant).

use crate::error::{Result, check_gamma, check_mach, out_of_range};
use crate::isentropic::psi;
use crate::solve::newton_bracketed;
use std::f64::consts::FRAC_PI_2;

/// Prandtl–Meyer function ν(M), rad. ν = 0 for M ≤ 1. Arguments validated (γ > 1).
#[inline]
pub fn nu(mach: f64, gamma: f64) -> f64 {
    let b = (mach * mach - 1.0).max(0.0).sqrt();
    nu_of_b(b, (gamma - 1.0) / (gamma + 1.0))
}

#[inline]
fn nu_of_b(b: f64, k: f64) -> f64 {
    (k.sqrt() * b).atan() / k.sqrt() - b.atan()
}

/// Maximum turning angle ν_max = (π/2)(√((γ+1)/(γ−1)) − 1), rad.
#[inline]
pub fn nu_max(gamma: f64) -> f64 {
    FRAC_PI_2 * (((gamma + 1.0) / (gamma - 1.0)).sqrt() - 1.0)
}

/// Hall's (1975) closed-form inverse for γ = 1.4 (no polish; about 4 significant figures).
/// `nu_rad` in [0, ν_max).
pub fn hall_inverse(nu_rad: f64) -> f64 {
    let y = (nu_rad / nu_max(1.4)).powf(2.0 / 3.0);
    (1.0 + y * (1.3604 + y * (0.0962 - 0.5127 * y))) / (1.0 - y * (0.6722 + 0.3278 * y))
}

/// Mach number with ν(M) = `nu_rad`, to machine precision; `Ok(None)` for ν ≥ ν_max (vacuum).
/// `Err` for negative or non-finite ν, or γ ≤ 1.
pub fn mach_from_nu(nu_rad: f64, gamma: f64) -> Result<Option<f64>> {
    check_gamma(gamma)?;
    if !(nu_rad.is_finite() && nu_rad >= 0.0) {
        return Err(out_of_range("nu_rad", nu_rad, "a finite value >= 0"));
    }
    Ok(mach_from_nu_unchecked(nu_rad, gamma))
}

/// [`mach_from_nu`] for validated arguments (0 ≤ ν, γ > 1): the panel-loop entry point.
pub fn mach_from_nu_unchecked(nu_rad: f64, gamma: f64) -> Option<f64> {
    let nmax = nu_max(gamma);
    if nu_rad >= nmax {
        return None;
    }
    if nu_rad == 0.0 {
        return Some(1.0);
    }
    let k = (gamma - 1.0) / (gamma + 1.0);
    let b0 = if gamma == 1.4 {
        let m = hall_inverse(nu_rad).max(1.0);
        (m * m - 1.0).sqrt()
    } else {
        // ν ≈ (1−k)/(3k)·... small-b series: ν ≈ (1 − k) b³/3 (leading term); large b:
        // ν_max − ν ≈ (1/k − 1)/b. Take the smaller (both over-estimate b in their far range).
        let small = (3.0 * nu_rad / (1.0 - k)).cbrt();
        let large = (1.0 / k - 1.0) / (nmax - nu_rad);
        small.min(large)
    };
    // Bracket [lo, hi] with ν(lo) ≤ ν ≤ ν(hi).
    let mut hi = b0.max(1e-300);
    while nu_of_b(hi, k) < nu_rad {
        hi *= 2.0;
        if !hi.is_finite() {
            return None;
        }
    }
    let f = |b: f64| {
        let b2 = b * b;
        (
            nu_of_b(b, k) - nu_rad,
            (1.0 - k) * b2 / ((1.0 + k * b2) * (1.0 + b2)),
        )
    };
    let b = newton_bracketed(f, 0.0, hi, b0, 1e-16);
    Some((1.0 + b * b).sqrt())
}

/// The result of a Prandtl–Meyer expansion.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Expansion {
    /// Mach number after the turn; `None` when the turn reaches ν_max (vacuum).
    pub m2: Option<f64>,
    /// Static pressure ratio p2/p1 (0 at vacuum).
    pub p2_p1: f64,
    /// Static temperature ratio T2/T1 (0 at vacuum).
    pub t2_t1: f64,
    /// Whether the expansion reached vacuum (ν(M1) + Δθ ≥ ν_max).
    pub vacuum: bool,
}

/// Expands a flow at Mach `m1` (≥ 1) around a convex corner of `turn_rad` (≥ 0).
/// `Err` for `m1 < 1`, a negative or non-finite turn (compression: use an oblique shock), γ ≤ 1.
pub fn expand(m1: f64, turn_rad: f64, gamma: f64) -> Result<Expansion> {
    check_gamma(gamma)?;
    check_mach("m1", m1, 1.0)?;
    if !(turn_rad.is_finite() && turn_rad >= 0.0) {
        return Err(out_of_range(
            "turn_rad",
            turn_rad,
            "a finite value >= 0 (a compression is an oblique shock)",
        ));
    }
    Ok(expand_unchecked(m1, turn_rad, gamma))
}

/// [`expand`] for validated arguments.
pub fn expand_unchecked(m1: f64, turn_rad: f64, gamma: f64) -> Expansion {
    match mach_from_nu_unchecked(nu(m1, gamma) + turn_rad, gamma) {
        None => Expansion {
            m2: None,
            p2_p1: 0.0,
            t2_t1: 0.0,
            vacuum: true,
        },
        Some(m2) => {
            let t = psi(m1, gamma) / psi(m2, gamma);
            Expansion {
                m2: Some(m2),
                p2_p1: t.powf(gamma / (gamma - 1.0)),
                t2_t1: t,
                vacuum: false,
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    #[test]
    fn style_anchor_nu_of_2() {
        // STYLE.md anchor: ν(2) = 26.380° (five figures).
        assert_relative_eq!(nu(2.0, 1.4).to_degrees(), 26.380, max_relative = 2e-5);
        assert_relative_eq!(nu_max(1.4).to_degrees(), 130.454, max_relative = 1e-5);
    }

    #[test]
    fn inverse_round_trips_all_gammas() {
        // Newton to the rounding floor: 1e-12 relative in M.
        for &g in &[1.1, 1.2, 1.3, 1.4, 5.0 / 3.0, 2.0] {
            for &m in &[1.0001, 1.01, 1.3, 2.0, 4.0, 10.0, 30.0, 50.0] {
                let back = mach_from_nu(nu(m, g), g).unwrap().unwrap();
                assert_relative_eq!(back, m, max_relative = 1e-12);
            }
        }
    }

    #[test]
    fn vacuum_past_nu_max() {
        assert_eq!(mach_from_nu(nu_max(1.4), 1.4), Ok(None));
        let e = expand(6.0, 1.0, 1.4).unwrap();
        assert!(e.vacuum && e.m2.is_none() && e.p2_p1 == 0.0);
        assert!(expand(6.0, -0.1, 1.4).is_err());
        assert!(mach_from_nu(-1.0, 1.4).is_err());
    }
}
