//! Oblique shock: θ–β–M, the weak root in closed form, and detachment.
//!
//! θ–β–M (NACA Report 1135 Eq. 138): tan θ = 2 cot β·(M² sin²β − 1)/(M²(γ + cos 2β) + 2).
//! In x = sin²β this is the NACA 1135 cubic (Eq. 150) x³ + b x² + c x + d = 0 with
//! b = −(M²+2)/M² − γ sin²θ, c = (2M²+1)/M⁴ + [(γ+1)²/4 + (γ−1)/M²] sin²θ, d = −cos²θ/M⁴,
//! solved by the trigonometric (Viète) method: s = x + b/3, s³ + Ps + Q = 0,
//! s_k = 2√(−P/3) cos(φ − 2πk/3), φ = ⅓ acos[(3Q/(2P))√(−3/P)]; k = 0 is the strong root,
//! k = 1 the **weak root** used here, k = 2 the spurious one (the cubic also holds for −θ).
//! The weak root is then polished by a bracketed Newton iteration on θ–β–M in β on
//! [μ, β_max], where the relation is regular even as θ → 0 (the cubic's weak and spurious roots
//! merge there and lose half the digits).
//!
//! Detachment: sin²β_max = (1/(γM²))·[(γ+1)M²/4 − 1 + √((γ+1)((γ+1)M⁴/16 + (γ−1)M²/2 + 1))]
//! (NACA 1135 Eq. 168), θ_max = θ(β_max). For θ > θ_max the result has status
//! [`ShockStatus::Detached`] and its numbers hold the finite θ_max state (the caller chooses a
//! fallback, e.g. modified Newtonian); it is never an `Err`.
//!
//! Downstream: M_n1² − 1 is taken from θ–β–M itself, (M_n1² − 1) = tan θ tan β (M²(γ + cos 2β) + 2)/2,
//! so weak shocks keep full relative precision; then the normal-shock jump with M_n1,
//! M2 = M_n2/sin(β − θ), Cp = 4(M_n1² − 1)/((γ+1)M²).
//!
//! θ = 0 gives the Mach wave (β = μ = asin(1/M), all ratios 1, Cp = 0). θ < 0 is not a shock
//! (the surface turns away from the flow): `Err`, use [`crate::prandtl_meyer::expand`].

use crate::error::{Result, check_gamma, check_mach, out_of_range};
use crate::normal_shock::jump;
use crate::solve::newton_bracketed;
use std::f64::consts::{FRAC_PI_2, PI};

/// Whether the shock stands attached to the deflecting surface.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ShockStatus {
    /// Weak attached solution (`"attached"`).
    Attached,
    /// θ beyond the maximum deflection (`"detached"`): the numbers hold the θ_max state.
    Detached,
}

/// The flow behind an oblique shock (weak root), ratios to the upstream state.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct ObliqueShock {
    /// Attached, or detached (then every number below is the θ_max state).
    pub status: ShockStatus,
    /// Shock angle β to the upstream flow, rad.
    pub beta_rad: f64,
    /// Flow deflection of the state below (θ, or θ_max when detached), rad.
    pub theta_rad: f64,
    /// Mach number behind the shock.
    pub m2: f64,
    /// Static pressure ratio p2/p1.
    pub p2_p1: f64,
    /// Density ratio ρ2/ρ1.
    pub rho2_rho1: f64,
    /// Static temperature ratio T2/T1.
    pub t2_t1: f64,
    /// Total pressure ratio p02/p01.
    pub p02_p01: f64,
    /// Pressure coefficient behind the shock on the free-stream dynamic pressure,
    /// Cp = (p2/p1 − 1)·2/(γM1²).
    pub cp: f64,
}

/// Mach angle μ = asin(1/M), rad (M ≥ 1).
#[inline]
pub fn mach_angle(mach: f64) -> f64 {
    (1.0 / mach).asin()
}

/// Flow deflection θ for shock angle β (θ–β–M), rad; arguments validated (μ ≤ β ≤ π/2).
pub fn theta_from_beta(m1: f64, beta_rad: f64, gamma: f64) -> f64 {
    let m_sq = m1 * m1;
    let (s, c) = beta_rad.sin_cos();
    let num = 2.0 * c * (m_sq * s * s - 1.0);
    let den = s * (m_sq * (gamma + (2.0 * beta_rad).cos()) + 2.0);
    (num / den).atan().max(0.0)
}

/// Maximum deflection for an attached shock and the shock angle there:
/// `(theta_max_rad, beta_at_max_rad)` (closed form, NACA 1135 Eq. 168).
/// `Err` for `m1 < 1`, non-finite input or γ ≤ 1.
pub fn theta_max(m1: f64, gamma: f64) -> Result<(f64, f64)> {
    check_gamma(gamma)?;
    check_mach("m1", m1, 1.0)?;
    let b = beta_at_theta_max(m1, gamma);
    Ok((theta_from_beta(m1, b, gamma), b))
}

pub(crate) fn beta_at_theta_max(m1: f64, gamma: f64) -> f64 {
    let g = gamma;
    let m_sq = m1 * m1;
    let root = ((g + 1.0) * ((g + 1.0) * m_sq * m_sq / 16.0 + 0.5 * (g - 1.0) * m_sq + 1.0)).sqrt();
    let sin_sq = ((g + 1.0) * m_sq / 4.0 - 1.0 + root) / (g * m_sq);
    sin_sq.clamp(0.0, 1.0).sqrt().asin()
}

/// Weak root of the NACA 1135 cubic (trigonometric solution), as a shock angle, rad. `None`
/// when the discriminant says there are not three real roots (θ ≥ θ_max up to rounding).
pub fn weak_root_cubic(m1: f64, theta_rad: f64, gamma: f64) -> Option<f64> {
    cubic_roots(m1, theta_rad, gamma).map(|r| r[1])
}

/// All three roots of the NACA 1135 cubic as shock angles, rad: `[strong, weak, spurious]`
/// (k = 0, 1, 2 of the trigonometric solution); `None` without three real roots.
pub fn cubic_roots(m1: f64, theta_rad: f64, gamma: f64) -> Option<[f64; 3]> {
    let m_sq = m1 * m1;
    let (st, ct) = theta_rad.sin_cos();
    let st2 = st * st;
    let b = -(m_sq + 2.0) / m_sq - gamma * st2;
    let c = (2.0 * m_sq + 1.0) / (m_sq * m_sq)
        + ((gamma + 1.0) * (gamma + 1.0) / 4.0 + (gamma - 1.0) / m_sq) * st2;
    let d = -ct * ct / (m_sq * m_sq);
    let p = c - b * b / 3.0;
    let q = 2.0 * b * b * b / 27.0 - b * c / 3.0 + d;
    let disc = 4.0 * p * p * p + 27.0 * q * q;
    if !(disc < 0.0 && p < 0.0) {
        return None;
    }
    let arg = (1.5 * q / p * (-3.0 / p).sqrt()).clamp(-1.0, 1.0);
    let phi = arg.acos() / 3.0;
    let root = |k: f64| {
        let s = 2.0 * (-p / 3.0).sqrt() * (phi - 2.0 * PI * k / 3.0).cos();
        (s - b / 3.0).clamp(0.0, 1.0).sqrt().asin()
    };
    Some([root(0.0), root(1.0), root(2.0)])
}

/// The downstream state for shock angle `beta_rad` and deflection `theta_rad` on it.
fn state(m1: f64, beta_rad: f64, theta_rad: f64, gamma: f64, status: ShockStatus) -> ObliqueShock {
    let m_sq = m1 * m1;
    let s = beta_rad.sin();
    let mn1_sq = m_sq * s * s;
    // M_n1² − 1 without cancellation from θ–β–M when θ > 0 and tan β is well conditioned.
    let e = if theta_rad > 0.0 && beta_rad < FRAC_PI_2 - 1e-6 {
        0.5 * theta_rad.tan() * beta_rad.tan() * (m_sq * (gamma + (2.0 * beta_rad).cos()) + 2.0)
    } else {
        (m_sq * s * s - 1.0).max(0.0)
    };
    let ns = jump(mn1_sq, e, gamma);
    let turn = (beta_rad - theta_rad).sin();
    let m2 = if turn > 0.0 { ns.m2 / turn } else { ns.m2 };
    ObliqueShock {
        status,
        beta_rad,
        theta_rad,
        m2,
        p2_p1: ns.p2_p1,
        rho2_rho1: ns.rho2_rho1,
        t2_t1: ns.t2_t1,
        p02_p01: ns.p02_p01,
        cp: 4.0 * e / ((gamma + 1.0) * m_sq),
    }
}

/// The oblique shock for upstream Mach `m1` (≥ 1) and flow deflection `theta_rad`
/// (0 ≤ θ < π/2): weak root, or [`ShockStatus::Detached`] beyond θ_max (numbers = θ_max state).
///
/// `Err` for `m1 < 1`, θ < 0 (an expansion, not a shock), θ ≥ π/2, non-finite input, γ ≤ 1.
pub fn oblique_shock(m1: f64, theta_rad: f64, gamma: f64) -> Result<ObliqueShock> {
    check_gamma(gamma)?;
    check_mach("m1", m1, 1.0)?;
    if !(theta_rad.is_finite() && (0.0..FRAC_PI_2).contains(&theta_rad)) {
        return Err(out_of_range(
            "theta_rad",
            theta_rad,
            "0 <= theta < pi/2 (a negative deflection is an expansion: use prandtl_meyer::expand)",
        ));
    }
    let mu = mach_angle(m1);
    if theta_rad == 0.0 {
        return Ok(state(m1, mu, 0.0, gamma, ShockStatus::Attached));
    }
    let b_max = beta_at_theta_max(m1, gamma);
    let t_max = theta_from_beta(m1, b_max, gamma);
    if theta_rad > t_max {
        return Ok(state(m1, b_max, t_max, gamma, ShockStatus::Detached));
    }
    let guess = weak_root_cubic(m1, theta_rad, gamma).map_or(b_max, |b| b.clamp(mu, b_max));
    let beta = polish(m1, theta_rad, gamma, mu, b_max, guess);
    Ok(state(m1, beta, theta_rad, gamma, ShockStatus::Attached))
}

/// Newton on h(β) = 2 cot β (M² sin²β − 1) − tan θ (M²(γ + cos 2β) + 2) on [μ, β_max], where h is
/// increasing (θ(β) increases on the weak branch).
fn polish(m1: f64, theta_rad: f64, gamma: f64, lo: f64, hi: f64, guess: f64) -> f64 {
    let m_sq = m1 * m1;
    let tt = theta_rad.tan();
    let h = |b: f64| {
        let (s, c) = b.sin_cos();
        let e = m_sq * s * s - 1.0;
        let val = 2.0 * c / s * e - tt * (m_sq * (gamma + (2.0 * b).cos()) + 2.0);
        let der = -2.0 * e / (s * s) + 4.0 * m_sq * c * c + 2.0 * m_sq * tt * (2.0 * b).sin();
        (val, der)
    };
    newton_bracketed(h, lo, hi, guess, 1e-16)
}

/// The state behind a shock of given angle `beta_rad` (μ ≤ β ≤ π/2), whatever branch.
/// β = π/2 is the normal shock. `Err` for β outside [μ, π/2], `m1 < 1`, γ ≤ 1.
pub fn oblique_shock_from_beta(m1: f64, beta_rad: f64, gamma: f64) -> Result<ObliqueShock> {
    check_gamma(gamma)?;
    check_mach("m1", m1, 1.0)?;
    let mu = mach_angle(m1);
    if !(beta_rad.is_finite() && beta_rad >= mu * (1.0 - 1e-15) && beta_rad <= FRAC_PI_2) {
        return Err(out_of_range(
            "beta_rad",
            beta_rad,
            format!("asin(1/M) = {mu} <= beta <= pi/2"),
        ));
    }
    let beta = beta_rad.max(mu);
    let theta = theta_from_beta(m1, beta, gamma);
    Ok(state(m1, beta, theta, gamma, ShockStatus::Attached))
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    #[test]
    fn style_anchor_mach_2_theta_10() {
        // STYLE.md anchor (four figures, ±0.005°): β = 39.31°.
        let s = oblique_shock(2.0, 10f64.to_radians(), 1.4).unwrap();
        assert_relative_eq!(s.beta_rad.to_degrees(), 39.31, max_relative = 1.3e-4);
    }

    #[test]
    fn cubic_roots_match_reference() {
        // Reference §1.3: M 6, θ 10° roots 87.612° (strong), 17.587° (weak), 5.199° (spurious),
        // and the polished value agrees with the raw cubic to 1e-9 (no merging roots here).
        let t = 10f64.to_radians();
        let r = cubic_roots(6.0, t, 1.4).unwrap();
        assert_relative_eq!(r[0].to_degrees(), 87.612, max_relative = 1e-5);
        assert_relative_eq!(r[2].to_degrees(), 5.199, max_relative = 1e-4);
        let w = weak_root_cubic(6.0, t, 1.4).unwrap();
        assert_relative_eq!(w.to_degrees(), 17.587, max_relative = 3e-5);
        let s = oblique_shock(6.0, t, 1.4).unwrap();
        assert_relative_eq!(s.beta_rad, w, max_relative = 1e-9);
        // θ–β–M residual of the polished root: rounding only.
        assert_relative_eq!(
            theta_from_beta(6.0, s.beta_rad, 1.4),
            t,
            max_relative = 1e-13
        );
    }

    #[test]
    fn detachment_closed_form() {
        // §1.3: M 6 at 42.4° attached (weak 65.815°), 42.5° detached, θ_max 42.440°.
        let a = oblique_shock(6.0, 42.4f64.to_radians(), 1.4).unwrap();
        assert_eq!(a.status, ShockStatus::Attached);
        assert_relative_eq!(a.beta_rad.to_degrees(), 65.815, max_relative = 2e-5);
        let d = oblique_shock(6.0, 42.5f64.to_radians(), 1.4).unwrap();
        assert_eq!(d.status, ShockStatus::Detached);
        let (tm, bm) = theta_max(6.0, 1.4).unwrap();
        assert_relative_eq!(d.beta_rad, bm);
        assert_relative_eq!(d.theta_rad, tm);
        assert!(d.cp.is_finite() && d.m2.is_finite());
        // The closed form is the maximum of θ(β): a finite-difference check both sides.
        for db in [1e-4, -1e-4] {
            assert!(theta_from_beta(6.0, bm + db, 1.4) < tm);
        }
    }

    #[test]
    fn small_deflection_tends_to_mach_angle_and_linear_theory() {
        // §1.3: at θ = 1e-3° the weak root is 9.59469° (M 6). Linear (Ackeret) theory
        // Cp = 2θ/√(M²−1) holds to O(θ) relative: 1e-4 relative at θ = 1e-6 rad is generous.
        let s = oblique_shock(6.0, 1e-3f64.to_radians(), 1.4).unwrap();
        assert_relative_eq!(s.beta_rad.to_degrees(), 9.59469, max_relative = 1e-6);
        let theta = 1e-6;
        let s = oblique_shock(6.0, theta, 1.4).unwrap();
        assert_relative_eq!(s.cp, 2.0 * theta / 35f64.sqrt(), max_relative = 1e-4);
        assert_relative_eq!(s.beta_rad, mach_angle(6.0), max_relative = 1e-5);
        let z = oblique_shock(6.0, 0.0, 1.4).unwrap();
        assert_eq!(z.cp, 0.0);
        assert_eq!(z.p2_p1, 1.0);
        assert_relative_eq!(z.m2, 6.0, max_relative = 1e-14);
    }

    #[test]
    fn negative_deflection_is_an_error_that_says_so() {
        let e = oblique_shock(6.0, -0.1, 1.4).unwrap_err().to_string();
        assert!(e.contains("theta_rad") && e.contains("expansion"), "{e}");
        assert!(oblique_shock(0.9, 0.1, 1.4).is_err());
        assert!(oblique_shock(6.0, f64::NAN, 1.4).is_err());
        assert!(oblique_shock(6.0, 0.1, 1.0).is_err());
    }

    #[test]
    fn normal_shock_is_oblique_at_ninety_degrees() {
        // Same jump function, different entry: rounding only.
        for &m in &[1.1, 2.0, 6.0, 20.0] {
            let o = oblique_shock_from_beta(m, FRAC_PI_2, 1.4).unwrap();
            let n = crate::normal_shock::normal_shock(m, 1.4).unwrap();
            assert_relative_eq!(o.p2_p1, n.p2_p1, max_relative = 1e-14);
            assert_relative_eq!(o.m2, n.m2, max_relative = 1e-12);
            assert_relative_eq!(o.p02_p01, n.p02_p01, max_relative = 1e-12);
            assert!(o.theta_rad.abs() < 1e-12);
        }
    }
}
