//! Taylor–Maccoll flow about a sharp cone at zero incidence, and a per-Mach table of its
//! surface pressure coefficient for per-panel (tangent-cone) lookups.
//!
//! Non-dimensional speed V' = V/V_max, radial component V_r(θ), V_θ = dV_r/dθ,
//! a'² = ½(γ−1)(1 − V_r² − V_θ²) (Taylor & Maccoll 1933; Anderson, *Modern Compressible Flow*,
//! ch. 10):
//! d²V_r/dθ² = [V_θ² V_r − a'²(2V_r + V_θ cot θ)]/(a'² − V_θ²).
//!
//! **Shooting on the shock angle.** For a trial shock angle β_s: the wedge deflection θ_w and the
//! Mach number M2 behind the shock from the oblique-shock relations, V' = [2/((γ−1)M2²) + 1]^{−1/2},
//! V_r = V' cos(β_s − θ_w), V_θ = −V' sin(β_s − θ_w) at θ = β_s; integrate inward in θ until V_θ
//! changes sign, the last step's length solved so that V_θ = 0 exactly: that θ is the cone half-angle θ_c(β_s). θ_c(β_s) rises from 0 at the Mach angle
//! to the largest cone angle for an attached shock δ* (found by golden section) and falls on the
//! strong branch; the weak solution for a cone δ ≤ δ* is the root of θ_c(β_s) = δ on [μ, β*]
//! (Illinois regula falsi), bracketed above by the wedge shock angle when the wedge is attached
//! (θ_c > θ_w along the weak branch). Surface: M_c² = (2/(γ−1))·V_c²/(1 − V_c²),
//! p_c/p∞ = (p2/p∞)·[ψ(M2)/ψ(M_c)]^{γ/(γ−1)}, Cp = (p_c/p∞ − 1)·2/(γM∞²).
//! δ > δ*: status [`ShockStatus::Detached`], the numbers hold the δ* state.
//!
//! The integration is adaptive Dormand–Prince 5(4) (error per step ≤ 1e-12): the start is nearly
//! singular for weak shocks (a'² − V_θ² ∝ 1 − M_n2² at the shock), which fixed-step RK4 does not
//! resolve (it then finds a spurious cone of several degrees as β_s → μ). Shooting starts at
//! β_s = μ + 1e-12, so cone angles below about 0.005° (M 20) to 0.03° (M 1.5) are `Err`;
//! [`ConeTable`] uses second-order slender-body theory (the HABP form) scaled to its first
//! tabulated angle below that.
//!
//! **[`ConeTable`]** tabulates Cp against s = sin δ (what a panel loop has) with four-point cubic
//! interpolation: uniform in s up to δ* − 5°, then uniform in w = √(s* − s) up to the detachment
//! angle δ* (the solution folds there: Cp − Cp* ∝ √(δ* − δ), smooth in w). Accurate to 1e-4
//! relative to the direct solve (tested).

use crate::error::{Result, check_gamma, check_mach, out_of_range};
use crate::isentropic::psi;
use crate::oblique_shock::{ShockStatus, mach_angle, oblique_shock, oblique_shock_from_beta};
use crate::solve::illinois;
use crate::table::{LnTable, UniformCubic};
use std::f64::consts::FRAC_PI_2;
use std::sync::LazyLock;

/// The conical flow over a sharp cone.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct ConeFlow {
    /// Attached, or detached (δ > δ*: the numbers hold the δ* state).
    pub status: ShockStatus,
    /// Cone half-angle of the state below (δ, or δ* when detached), rad.
    pub cone_half_angle_rad: f64,
    /// Conical shock angle, rad.
    pub shock_angle_rad: f64,
    /// Surface pressure coefficient on the free-stream dynamic pressure.
    pub cp: f64,
    /// Surface Mach number.
    pub mach_surface: f64,
    /// Surface static pressure over free-stream static pressure.
    pub p_surface_over_p_inf: f64,
    /// Surface static temperature over free-stream static temperature.
    pub t_surface_over_t_inf: f64,
}

/// One shot: the cone that a shock angle `beta` produces.
#[derive(Clone, Copy, Debug)]
struct Shot {
    theta_c: f64,
    flow: ConeFlow,
}

const STEPS: f64 = 40.0;

#[inline]
fn rhs(theta: f64, vr: f64, vt: f64, gm1_half: f64) -> (f64, f64) {
    let a2 = gm1_half * (1.0 - vr * vr - vt * vt);
    let num = vt * vt * vr - a2 * (2.0 * vr + vt / theta.tan());
    (vt, num / (a2 - vt * vt))
}

/// One Dormand–Prince 5(4) step from (θ, V_r, V_θ) by `h`: (5th-order state, error estimate).
#[inline]
fn dp45(theta: f64, y: [f64; 2], h: f64, k: f64) -> ([f64; 2], f64) {
    const C: [f64; 6] = [1.0 / 5.0, 3.0 / 10.0, 4.0 / 5.0, 8.0 / 9.0, 1.0, 1.0];
    const A: [[f64; 6]; 6] = [
        [1.0 / 5.0, 0.0, 0.0, 0.0, 0.0, 0.0],
        [3.0 / 40.0, 9.0 / 40.0, 0.0, 0.0, 0.0, 0.0],
        [44.0 / 45.0, -56.0 / 15.0, 32.0 / 9.0, 0.0, 0.0, 0.0],
        [
            19372.0 / 6561.0,
            -25360.0 / 2187.0,
            64448.0 / 6561.0,
            -212.0 / 729.0,
            0.0,
            0.0,
        ],
        [
            9017.0 / 3168.0,
            -355.0 / 33.0,
            46732.0 / 5247.0,
            49.0 / 176.0,
            -5103.0 / 18656.0,
            0.0,
        ],
        [
            35.0 / 384.0,
            0.0,
            500.0 / 1113.0,
            125.0 / 192.0,
            -2187.0 / 6784.0,
            11.0 / 84.0,
        ],
    ];
    // 5th-order weights = last row of A; error weights b5 − b4.
    const E: [f64; 7] = [
        71.0 / 57600.0,
        0.0,
        -71.0 / 16695.0,
        71.0 / 1920.0,
        -17253.0 / 339200.0,
        22.0 / 525.0,
        -1.0 / 40.0,
    ];
    let mut kk = [[0.0f64; 2]; 7];
    let (a, b) = rhs(theta, y[0], y[1], k);
    kk[0] = [a, b];
    for st in 0..6 {
        let mut yy = y;
        for (j, kj) in kk.iter().enumerate().take(st + 1) {
            yy[0] += h * A[st][j] * kj[0];
            yy[1] += h * A[st][j] * kj[1];
        }
        if st == 5 {
            let (a, b) = rhs(theta + h, yy[0], yy[1], k);
            kk[6] = [a, b];
            let mut err = [0.0f64; 2];
            for (j, kj) in kk.iter().enumerate() {
                err[0] += h * E[j] * kj[0];
                err[1] += h * E[j] * kj[1];
            }
            return (yy, err[0].abs().max(err[1].abs()));
        }
        let (a, b) = rhs(theta + C[st] * h, yy[0], yy[1], k);
        kk[st + 1] = [a, b];
    }
    unreachable!("the loop returns at its last stage")
}

/// Adaptive DP45 step that is accepted (error ≤ TOL) or `None` if the state leaves the domain.
const TOL: f64 = 1e-12;

/// Integrates inward from the shock at `beta` (validated: μ < β < π/2).
fn shoot(m_inf: f64, beta: f64, gamma: f64) -> Shot {
    let g = gamma;
    let sh = oblique_shock_from_beta(m_inf, beta, g).expect("validated shock angle");
    let m2 = sh.m2;
    let v = 1.0 / (2.0 / ((g - 1.0) * m2 * m2) + 1.0).sqrt();
    let d = beta - sh.theta_rad;
    let mut y = [v * d.cos(), -v * d.sin()];
    let k = 0.5 * (g - 1.0);
    // The start is nearly singular for weak shocks (a'² − V_θ² ∝ 1 − M_n2²): begin small.
    let mut h = -(d / STEPS).min(1e-3 * (1.0 - sh.m2 * d.sin()).max(1e-9));
    let mut theta = beta;
    let mut crossed = false;
    for _ in 0..100_000 {
        if theta + h <= 1e-9 {
            h = 1e-9 - theta;
            if h >= 0.0 {
                break;
            }
        }
        let (ny, err) = dp45(theta, y, h, k);
        let ok = ny[0].is_finite() && ny[1].is_finite() && err.is_finite() && {
            let a2 = k * (1.0 - ny[0] * ny[0] - ny[1] * ny[1]);
            a2 > ny[1] * ny[1]
        };
        if !ok || err > TOL {
            let fac = if ok {
                (0.9 * (TOL / err).powf(0.2)).clamp(0.1, 0.9)
            } else {
                0.25
            };
            h *= fac;
            if h.abs() < 1e-15 {
                break;
            }
            continue;
        }
        if ny[1] >= 0.0 {
            // Solve for the partial step s ∈ [h, 0) with V_θ(θ + s) = 0.
            let s = illinois(|s| dp45(theta, y, s, k).0[1], h, 0.0, 1e-17);
            let (sy, _) = dp45(theta, y, s, k);
            theta += s;
            y = [sy[0], 0.0];
            crossed = true;
            break;
        }
        theta += h;
        y = ny;
        let grow = if err > 0.0 {
            (0.9 * (TOL / err).powf(0.2)).clamp(1.0, 4.0)
        } else {
            4.0
        };
        h = (h * grow).max(-d / STEPS * 4.0);
    }
    if !crossed {
        // Degenerate shot (β at the Mach angle): report no cone.
        theta = 0.0;
    }
    let vr = y[0];
    let vc2 = vr * vr;
    let mc2 = 2.0 / (g - 1.0) * vc2 / (1.0 - vc2);
    let mc = mc2.sqrt();
    let t_ratio = psi(m2, g) / psi(mc, g);
    let p_ratio = sh.p2_p1 * t_ratio.powf(g / (g - 1.0));
    Shot {
        theta_c: theta,
        flow: ConeFlow {
            status: ShockStatus::Attached,
            cone_half_angle_rad: theta,
            shock_angle_rad: beta,
            cp: (p_ratio - 1.0) * 2.0 / (g * m_inf * m_inf),
            mach_surface: mc,
            p_surface_over_p_inf: p_ratio,
            t_surface_over_t_inf: sh.t2_t1 * t_ratio,
        },
    }
}

/// The lowest usable shock angle for shooting (just above the Mach angle).
fn beta_floor(m_inf: f64) -> f64 {
    let mu = mach_angle(m_inf);
    mu + 1e-12
}

/// Golden-section search for the largest cone angle with an attached shock: (β*, shot at β*).
fn max_cone(m_inf: f64, gamma: f64) -> (f64, Shot) {
    let inv_phi = 0.5 * (5f64.sqrt() - 1.0);
    let (mut a, mut b) = (beta_floor(m_inf), FRAC_PI_2 - 1e-9);
    let mut c = b - inv_phi * (b - a);
    let mut d = a + inv_phi * (b - a);
    let mut fc = shoot(m_inf, c, gamma);
    let mut fd = shoot(m_inf, d, gamma);
    for _ in 0..80 {
        if fc.theta_c > fd.theta_c {
            b = d;
            d = c;
            fd = fc;
            c = b - inv_phi * (b - a);
            fc = shoot(m_inf, c, gamma);
        } else {
            a = c;
            c = d;
            fc = fd;
            d = a + inv_phi * (b - a);
            fd = shoot(m_inf, d, gamma);
        }
        if b - a < 1e-12 {
            break;
        }
    }
    if fc.theta_c > fd.theta_c {
        (c, fc)
    } else {
        (d, fd)
    }
}

/// Weak solution for cone angle `delta` given a bracket [lo, hi] with θ_c(lo) ≤ δ ≤ θ_c(hi).
fn solve_weak(m_inf: f64, delta: f64, gamma: f64, lo: f64, hi: f64) -> Shot {
    let beta = illinois(|b| shoot(m_inf, b, gamma).theta_c - delta, lo, hi, 1e-14);
    shoot(m_inf, beta, gamma)
}

/// Upper bracket: the wedge shock angle for δ when the wedge is attached, else β*.
fn upper_bracket(m_inf: f64, delta: f64, gamma: f64) -> Option<f64> {
    let w = oblique_shock(m_inf, delta, gamma).ok()?;
    (w.status == ShockStatus::Attached).then_some(w.beta_rad)
}

/// Taylor–Maccoll flow over a cone of half-angle `cone_half_angle_rad` (0 < δ < π/2) at free-stream
/// Mach `m_inf` (> 1). δ beyond the attached-shock maximum δ* → status `Detached`, numbers at δ*.
/// `Err` for `m_inf <= 1`, δ outside (0, π/2), non-finite input, γ ≤ 1.
pub fn taylor_maccoll(m_inf: f64, cone_half_angle_rad: f64, gamma: f64) -> Result<ConeFlow> {
    check_gamma(gamma)?;
    check_mach("m_inf", m_inf, 1.0)?;
    if m_inf == 1.0 {
        return Err(out_of_range("m_inf", m_inf, "a finite value > 1"));
    }
    let delta = cone_half_angle_rad;
    if !(delta.is_finite() && delta > 0.0 && delta < FRAC_PI_2) {
        return Err(out_of_range(
            "cone_half_angle_rad",
            delta,
            "0 < delta < pi/2",
        ));
    }
    let lo = beta_floor(m_inf);
    if shoot(m_inf, lo, gamma).theta_c >= delta {
        return Err(out_of_range(
            "cone_half_angle_rad",
            delta,
            "an angle above the shooting floor (0.005 deg at M 20 to 0.03 deg at M 1.5); use slender-body theory below",
        ));
    }
    let hi = match upper_bracket(m_inf, delta, gamma) {
        Some(b) if shoot(m_inf, b, gamma).theta_c >= delta => b,
        _ => {
            let (b_star, s_star) = max_cone(m_inf, gamma);
            if s_star.theta_c < delta {
                let mut f = s_star.flow;
                f.status = ShockStatus::Detached;
                return Ok(f);
            }
            b_star
        }
    };
    Ok(solve_weak(m_inf, delta, gamma, lo, hi).flow)
}

/// Second-order slender-body cone Cp (Van Dyke; HABP form): B = √(M²−1), t = tan δ,
/// Φ = ln 2 − ln(Bt), A_m = 3.25M² + 0.5 + (γ+1)M⁴/B², B5 = 5M² − 1,
/// Cp = t²[2Φ − 1 + t²(3(BΦ)² − B5Φ + A_m)].
pub fn slender_cone_cp(m_inf: f64, tan_delta: f64, gamma: f64) -> f64 {
    let c = SlenderCone::new(m_inf, gamma);
    c.cp_with_ln(tan_delta, tan_delta.ln())
}

/// [`slender_cone_cp`] with its per-Mach constants hoisted, for panel loops: ln t comes from
/// the exponent-split [`LnTable`] (≈ 1e−12 absolute against `ln`), so one evaluation is algebra
/// and one table lookup.
#[derive(Clone, Copy, Debug)]
pub struct SlenderCone {
    /// ln 2 − ln B.
    c0: f64,
    /// B² = M² − 1.
    b2: f64,
    /// 5M² − 1.
    b5: f64,
    am: f64,
    ln: &'static LnTable,
}

impl SlenderCone {
    /// Constants for free-stream Mach `m_inf` (> 1) and γ.
    pub fn new(m_inf: f64, gamma: f64) -> Self {
        static LN: LazyLock<LnTable> = LazyLock::new(LnTable::new);
        let m2 = m_inf * m_inf;
        let b2 = m2 - 1.0;
        Self {
            c0: std::f64::consts::LN_2 - 0.5 * b2.ln(),
            b2,
            b5: 5.0 * m2 - 1.0,
            am: 3.25 * m2 + 0.5 + (gamma + 1.0) * m2 * m2 / b2,
            ln: &LN,
        }
    }

    /// Cp at t = tan δ > 0.
    #[inline(always)]
    pub fn cp(&self, tan_delta: f64) -> f64 {
        self.cp_with_ln(tan_delta, self.ln.eval(tan_delta))
    }

    #[inline(always)]
    fn cp_with_ln(&self, t: f64, ln_t: f64) -> f64 {
        let phi = self.c0 - ln_t;
        t * t * (2.0 * phi - 1.0 + t * t * (3.0 * self.b2 * phi * phi - self.b5 * phi + self.am))
    }
}

/// Per-Mach table of the Taylor–Maccoll surface Cp against s = sin δ (see the module doc).
#[derive(Clone, Debug)]
pub struct ConeTable {
    m_inf: f64,
    gamma: f64,
    s_split: f64,
    s_sb: f64,
    ratio_sb: UniformCubic,
    s_star: f64,
    delta_star: f64,
    low: UniformCubic,
    high: UniformCubic,
}

const LOW_NODES: usize = 241;
const HIGH_NODES: usize = 41;

impl ConeTable {
    /// Builds the table for free-stream Mach `m_inf` (> 1): about 300 weak-root solves.
    /// `Err` as [`taylor_maccoll`].
    pub fn new(m_inf: f64, gamma: f64) -> Result<Self> {
        check_gamma(gamma)?;
        check_mach("m_inf", m_inf, 1.0)?;
        if m_inf == 1.0 {
            return Err(out_of_range("m_inf", m_inf, "a finite value > 1"));
        }
        let (b_star, s_star_shot) = max_cone(m_inf, gamma);
        let delta_star = s_star_shot.theta_c;
        let s_star = delta_star.sin();
        let delta_split = (delta_star - 5f64.to_radians()).max(0.6 * delta_star);
        let s_split = delta_split.sin();
        // Low part: uniform in s on [0, s_split].
        let mut lo = beta_floor(m_inf);
        let mut low = vec![0.0; LOW_NODES];
        let mut last_low = s_star_shot;
        for (j, cp) in low.iter_mut().enumerate().skip(1) {
            let s = s_split * j as f64 / (LOW_NODES - 1) as f64;
            let delta = s.asin();
            let hi = upper_bracket(m_inf, delta, gamma)
                .filter(|&b| b > lo && shoot(m_inf, b, gamma).theta_c >= delta)
                .unwrap_or(b_star);
            let shot = solve_weak(m_inf, delta, gamma, lo, hi);
            lo = shot.flow.shock_angle_rad;
            *cp = shot.flow.cp;
            last_low = shot;
        }
        // High part: uniform in w = √(s* − s), w from w_split down to 0 (s up to s*).
        let w_split = (s_star - s_split).sqrt();
        let mut high = vec![0.0; HIGH_NODES];
        high[0] = s_star_shot.flow.cp;
        for j in (1..HIGH_NODES).rev() {
            let w = w_split * j as f64 / (HIGH_NODES - 1) as f64;
            let delta = (s_star - w * w).asin();
            let shot = if j == HIGH_NODES - 1 {
                // The first high node is the last low node (δ_split).
                last_low
            } else {
                solve_weak(m_inf, delta, gamma, lo, b_star)
            };
            lo = shot.flow.shock_angle_rad;
            high[j] = shot.flow.cp;
        }
        // Smallest angles: Cp = Cp_SB(δ)·r(s), r tabulated on [s_sb/16, s_sb] (r → const as δ → 0,
        // second-order slender-body theory being asymptotically exact); K = B tan δ ≤ 0.5 there.
        let bb = (m_inf * m_inf - 1.0).sqrt();
        let s_sb = (8.0 * s_split / (LOW_NODES - 1) as f64).min(0.5 / bb.hypot(0.5));
        let mut lo_sb = beta_floor(m_inf);
        let ratios: Vec<f64> = (1..=16)
            .map(|j| {
                let s = s_sb * j as f64 / 16.0;
                let shot = solve_weak(m_inf, s.asin(), gamma, lo_sb, b_star);
                lo_sb = shot.flow.shock_angle_rad;
                shot.flow.cp / slender_cone_cp(m_inf, s / (1.0 - s * s).sqrt(), gamma)
            })
            .collect();
        Ok(Self {
            m_inf,
            gamma,
            s_split,
            s_sb,
            ratio_sb: UniformCubic::from_samples(s_sb / 16.0, s_sb, &ratios),
            s_star,
            delta_star,
            low: UniformCubic::from_samples(0.0, s_split, &low),
            high: UniformCubic::from_samples(0.0, w_split, &high),
        })
    }

    /// Free-stream Mach number of the table.
    pub fn mach(&self) -> f64 {
        self.m_inf
    }

    /// Largest cone half-angle with an attached shock δ*, rad.
    pub fn max_cone_half_angle_rad(&self) -> f64 {
        self.delta_star
    }

    /// Surface Cp of the cone of half-angle `delta_rad`; `None` beyond δ* (detached), 0 for δ ≤ 0.
    pub fn cp(&self, delta_rad: f64) -> Option<f64> {
        self.cp_sin(delta_rad.sin())
    }

    /// [`ConeTable::cp`] from s = sin δ (no inverse trigonometry per call).
    #[inline]
    pub fn cp_sin(&self, sin_delta: f64) -> Option<f64> {
        let s = sin_delta;
        if s <= 0.0 {
            Some(0.0)
        } else if s < self.s_sb {
            let t = s / (1.0 - s * s).sqrt();
            Some(self.ratio_sb.eval(s) * slender_cone_cp(self.m_inf, t, self.gamma))
        } else if s <= self.s_split {
            Some(self.low.eval(s))
        } else if s <= self.s_star {
            Some(self.high.eval((self.s_star - s).sqrt()))
        } else {
            None
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    #[test]
    fn reference_cone_mach_6_ten_degrees() {
        // Reference §5 (5 figures): shock 14.352°, Cp 0.07183, M_c 4.9928.
        let f = taylor_maccoll(6.0, 10f64.to_radians(), 1.4).unwrap();
        assert_eq!(f.status, ShockStatus::Attached);
        assert_relative_eq!(f.shock_angle_rad.to_degrees(), 14.352, max_relative = 5e-5);
        assert_relative_eq!(f.cp, 0.07183, max_relative = 1e-4);
        assert_relative_eq!(f.mach_surface, 4.9928, max_relative = 2e-5);
        assert_relative_eq!(
            f.cone_half_angle_rad,
            10f64.to_radians(),
            max_relative = 1e-12
        );
    }

    #[test]
    fn detached_beyond_max_cone_angle() {
        let t = ConeTable::new(2.0, 1.4).unwrap();
        let dmax = t.max_cone_half_angle_rad();
        // M 2: δ* ≈ 40.6° (Sims, NASA SP-3004 charts; here a sanity window).
        assert!(
            dmax.to_degrees() > 39.0 && dmax.to_degrees() < 42.0,
            "{}",
            dmax.to_degrees()
        );
        let f = taylor_maccoll(2.0, dmax + 0.01, 1.4).unwrap();
        assert_eq!(f.status, ShockStatus::Detached);
        assert!(f.cp.is_finite());
        assert!(t.cp(dmax + 0.01).is_none());
    }

    #[test]
    fn table_matches_direct_solve() {
        // Four-point cubic on 240 + 40 nodes, slender-body × tabulated ratio below ≈1°: 1e-4
        // relative to the direct solve everywhere from 0.05° to δ* (the task's bar).
        for &m in &[1.5, 2.0, 4.0, 6.0, 10.0, 20.0] {
            let t = ConeTable::new(m, 1.4).unwrap();
            let dmax = t.max_cone_half_angle_rad().to_degrees();
            let mut d = 0.05;
            let mut worst: f64 = 0.0;
            while d < dmax - 1e-3 {
                let direct = taylor_maccoll(m, d.to_radians(), 1.4).unwrap();
                let tab = t.cp(d.to_radians()).unwrap();
                let rel = (tab - direct.cp).abs() / direct.cp;
                worst = worst.max(rel);
                d += if d < 2.0 { 0.09 } else { 0.37 };
            }
            eprintln!("M {m}: worst {worst:e}");
            assert!(worst <= 1e-4);
        }
    }
}
