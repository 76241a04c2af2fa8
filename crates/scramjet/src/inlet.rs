//! Inlet: the two forebody ramps as oblique shocks (or Prandtl–Meyer expansions), and the air
//! captured by the cowl lip (`scramjet.md` §2).

use crate::config::Capture;
use crate::geometry::EngineGeometry;
use ahv_gas::oblique_shock::{ShockStatus, oblique_shock};
use ahv_gas::prandtl_meyer::expand;

/// The flow behind one ramp.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RampFlow {
    /// Deflection of this ramp relative to the upstream flow \[rad\] (> 0 compression).
    pub turn_rad: f64,
    /// Shock angle relative to the upstream flow \[rad\]; `None` for an expansion.
    pub shock_angle_rad: Option<f64>,
    /// Mach number behind.
    pub mach: f64,
    /// Static-pressure ratio across.
    pub p_ratio: f64,
    /// Static-temperature ratio across.
    pub t_ratio: f64,
}

/// Both ramps and the capture.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Inlet {
    /// Ramp 1 (from the free stream).
    pub ramp1: RampFlow,
    /// Ramp 2 (from the ramp-1 state).
    pub ramp2: RampFlow,
    /// Captured free-stream height h∞ \[m\] (ṁ_a = ρ∞V∞h∞w).
    pub capture_height_m: f64,
    /// Height of the lip above the body line in the free-stream frame \[m\] (h∞ of full capture;
    /// ≤ 0 when the lip hides behind the apex line at large negative α).
    pub lip_height_m: f64,
    /// The ramp shocks intersect ahead of the lip (shock–shock interaction; the model ignores
    /// the reflected waves, so the numbers are approximate).
    pub shock_interaction: bool,
}

/// Why the inlet cannot start.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum InletFailure {
    /// A ramp shock detaches (θ > θ_max) or the flow behind it is subsonic.
    Unstarted,
}

fn ramp(m: f64, turn: f64, g: f64) -> Result<RampFlow, InletFailure> {
    if m.is_nan() || m <= 1.0 {
        return Err(InletFailure::Unstarted);
    }
    if turn > 0.0 {
        let s = oblique_shock(m, turn, g).map_err(|_| InletFailure::Unstarted)?;
        if s.status == ShockStatus::Detached || (s.m2.is_nan() || s.m2 <= 1.0) {
            return Err(InletFailure::Unstarted);
        }
        Ok(RampFlow {
            turn_rad: turn,
            shock_angle_rad: Some(s.beta_rad),
            mach: s.m2,
            p_ratio: s.p2_p1,
            t_ratio: s.t2_t1,
        })
    } else {
        let e = expand(m, -turn, g).map_err(|_| InletFailure::Unstarted)?;
        let Some(m2) = e.m2 else {
            return Err(InletFailure::Unstarted);
        };
        Ok(RampFlow {
            turn_rad: turn,
            shock_angle_rad: None,
            mach: m2,
            p_ratio: e.p2_p1,
            t_ratio: e.t2_t1,
        })
    }
}

/// Density·velocity ratio ρV/(ρ∞V∞) behind a ramp, from its p, T and M ratios.
fn mass_flux_ratio(r: &RampFlow, m_up: f64) -> f64 {
    // ρV ∝ p M /√T.
    r.p_ratio * (r.mach / m_up) / r.t_ratio.sqrt()
}

/// Distance from point (s, y) to the line through (s0, y0) at angle `a`.
fn distance_to_line(s: f64, y: f64, s0: f64, y0: f64, a: f64) -> f64 {
    ((y - y0) * a.cos() - (s - s0) * a.sin()).abs()
}

/// Intersection parameter t ≥ 0 of the ray P − t(cos a, sin a) with the line through
/// (s0, y0) at angle b: returns the point.
fn back_trace(p: (f64, f64), a: f64, s0: f64, y0: f64, b: f64) -> (f64, f64) {
    // P − t·d = Q0 + u·e  → solve for t (2×2).
    let (dx, dy) = (a.cos(), a.sin());
    let (ex, ey) = (b.cos(), b.sin());
    let (rx, ry) = (p.0 - s0, p.1 - y0);
    // rx = t dx + u ex, ry = t dy + u ey
    let det = dx * ey - dy * ex;
    let t = (rx * ey - ry * ex) / det;
    (p.0 - t * dx, p.1 - t * dy)
}

/// The inlet at engine Mach `m` (= M∞ cos β) and angle of attack `alpha_rad`.
///
/// Coordinates: free-stream-aligned, apex at the origin, s downstream, y away from the body into
/// the flow (`scramjet.md` §2). A geometry-frame point (x aft, z up) maps to
/// s = x cos α + z sin α, y = x sin α − z cos α. The lip streamline is traced upstream region by
/// region (behind shock 2 it is parallel to ramp 2, behind shock 1 to ramp 1) to where it crosses
/// the first shock; its height there is h∞. Behind an expansion the stream tube is found from
/// continuity instead (ρV·d = ρ∞V∞h∞, d the distance from the lip to the ramp line).
pub fn inlet(
    geo: &EngineGeometry,
    capture: Capture,
    m: f64,
    alpha_rad: f64,
    g: f64,
) -> Result<Inlet, InletFailure> {
    let th1 = geo.ramp1_angle_rad + alpha_rad;
    let th2 = geo.ramp2_angle_rad - geo.ramp1_angle_rad;
    let r1 = ramp(m, th1, g)?;
    let r2 = ramp(r1.mach, th2, g)?;
    let (ca, sa) = (alpha_rad.cos(), alpha_rad.sin());
    let to_flow = |x: f64, z: f64| (x * ca + z * sa, x * sa - z * ca);
    let lip = to_flow(geo.cowl_lip_x_m, geo.cowl_z_m);
    let c1 = to_flow(geo.ramp1_end_x_m, geo.forebody_z_m(geo.ramp1_end_x_m));
    let lip_height_m = lip.1;
    let a1 = th1; // ramp-1 surface angle in the free-stream frame
    let a2 = th1 + th2; // ramp-2 surface angle
    // Region of the lip.
    let in_region2 = match r2.shock_angle_rad {
        Some(b2) => lip.0 > c1.0 && lip.1 < c1.1 + (lip.0 - c1.0) * (a1 + b2).tan(),
        None => lip.0 > c1.0,
    };
    let in_region1 = match r1.shock_angle_rad {
        Some(b1) => lip.1 < lip.0 * b1.tan(),
        None => true,
    };
    let shock_interaction = match (r1.shock_angle_rad, r2.shock_angle_rad) {
        (Some(b1), Some(b2)) => {
            // Shock 1: y = s tan b1; shock 2: y = c1.y + (s − c1.s) tan(a1 + b2).
            let (k1, k2) = (b1.tan(), (a1 + b2).tan());
            k2 > k1 && (c1.1 - c1.0 * k2) / (k1 - k2) < lip.0
        }
        _ => false,
    };
    let full = lip_height_m;
    let h_inf = match capture {
        Capture::ShockOnLip => full,
        Capture::FixedCowl if !in_region1 => full,
        Capture::FixedCowl => {
            // Walk upstream.
            let f2 = mass_flux_ratio(&r2, r1.mach) * mass_flux_ratio(&r1, m);
            let f1 = mass_flux_ratio(&r1, m);
            if in_region2 {
                match (r2.shock_angle_rad, r1.shock_angle_rad) {
                    (Some(b2), Some(b1)) => {
                        let p = back_trace(lip, a2, c1.0, c1.1, a1 + b2);
                        if p.0 >= 0.0 && p.1 < p.0 * b1.tan() {
                            let q = back_trace(p, a1, 0.0, 0.0, b1);
                            q.1
                        } else {
                            // Crossing beyond shock 1 (interaction region): continuity.
                            f2 * distance_to_line(lip.0, lip.1, c1.0, c1.1, a2)
                        }
                    }
                    _ => f2 * distance_to_line(lip.0, lip.1, c1.0, c1.1, a2),
                }
            } else {
                match r1.shock_angle_rad {
                    Some(b1) => back_trace(lip, a1, 0.0, 0.0, b1).1,
                    None => f1 * distance_to_line(lip.0, lip.1, 0.0, 0.0, a1),
                }
            }
        }
    };
    // Straight free-stream tubes cannot exceed the lip height when the first ramp compresses;
    // behind an expansion the flow turns toward the body and only continuity bounds it.
    let capture_height_m = if r1.shock_angle_rad.is_some() {
        h_inf.clamp(0.0, full.max(0.0))
    } else {
        h_inf.max(0.0)
    };
    Ok(Inlet {
        ramp1: r1,
        ramp2: r2,
        capture_height_m,
        lip_height_m,
        shock_interaction,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    #[test]
    fn seed_two_ramp_chain() {
        // scramjet.md §2 (calc), Ma 6, α 0 (1e-4 relative: printed digits).
        let g = EngineGeometry::default();
        let i = inlet(&g, Capture::FixedCowl, 6.0, 0.0, 1.4).unwrap();
        assert_relative_eq!(
            i.ramp1.shock_angle_rad.unwrap().to_degrees(),
            13.160,
            max_relative = 1e-4
        );
        assert_relative_eq!(i.ramp1.mach, 5.3157, max_relative = 1e-4);
        assert_relative_eq!(i.ramp1.p_ratio, 2.0103, max_relative = 1e-4);
        assert_relative_eq!(i.ramp1.t_ratio, 1.2328, max_relative = 1e-4);
        assert_relative_eq!(
            i.ramp2.shock_angle_rad.unwrap().to_degrees(),
            14.386,
            max_relative = 1e-4
        );
        assert_relative_eq!(i.ramp2.mach, 4.7563, max_relative = 1e-4);
        assert_relative_eq!(
            i.ramp1.p_ratio * i.ramp2.p_ratio,
            3.7557,
            max_relative = 1e-4
        );
        assert_relative_eq!(
            i.ramp1.t_ratio * i.ramp2.t_ratio,
            1.4843,
            max_relative = 1e-4
        );
    }

    #[test]
    fn single_wedge_capture_example() {
        // scramjet.md §2: M 6, θ 5°, lip (1.0, 0.2) → x_s 0.76895, h∞ 0.17979 (1e-4).
        // One wedge: the lip lies ahead of the ramp-1 end, so only shock 1 matters.
        let g = EngineGeometry {
            ramp1_end_x_m: 1.1,
            ramp2_end_x_m: 1.5,
            cowl_lip_x_m: 1.0,
            cowl_z_m: -0.2,
            ..Default::default()
        };
        let i = inlet(&g, Capture::FixedCowl, 6.0, 0.0, 1.4);
        let i = i.unwrap();
        assert_relative_eq!(i.capture_height_m, 0.17979, max_relative = 1e-4);
        assert!(!i.shock_interaction);
    }

    #[test]
    fn traced_capture_equals_continuity() {
        // Independent check of the streamline tracing: behind the shocks the captured mass
        // must pass between the lip and the ramp surface, ρ_k V_k d_k = ρ∞V∞h∞ (1e-10: same
        // shock relations, exact geometry).
        let g = EngineGeometry::default();
        let mut checked = 0;
        for (m, alpha_deg) in [
            (3.0, 0.0),
            (3.2, 2.0),
            (3.5, 0.0),
            (3.5, 4.0),
            (4.0, 8.0),
            (4.0, 0.0),
            (5.0, 0.0),
        ] {
            let a = f64::to_radians(alpha_deg);
            let i = inlet(&g, Capture::FixedCowl, m, a, 1.4).unwrap();
            assert!(i.capture_height_m < i.lip_height_m, "spillage at M {m}");
            let (ca, sa) = (a.cos(), a.sin());
            let lip = (
                g.cowl_lip_x_m * ca + g.cowl_z_m * sa,
                g.cowl_lip_x_m * sa - g.cowl_z_m * ca,
            );
            let xc = g.ramp1_end_x_m;
            let zc = g.forebody_z_m(xc);
            let c1 = (xc * ca + zc * sa, xc * sa - zc * ca);
            let a2 = g.ramp2_angle_rad + a;
            let d2 = distance_to_line(lip.0, lip.1, c1.0, c1.1, a2);
            let flux = mass_flux_ratio(&i.ramp1, m) * mass_flux_ratio(&i.ramp2, i.ramp1.mach);
            let b2 = i.ramp2.shock_angle_rad.unwrap();
            let in_region2 = lip.1 < c1.1 + (lip.0 - c1.0) * (g.ramp1_angle_rad + a + b2).tan();
            if in_region2 && !i.shock_interaction {
                checked += 1;
                assert!(
                    (flux * d2 / i.capture_height_m - 1.0).abs() < 1e-10,
                    "M {m} α {alpha_deg}: {} vs {}",
                    flux * d2,
                    i.capture_height_m
                );
            }
        }
        assert!(
            checked >= 3,
            "only {checked} cases had the lip behind shock 2"
        );
    }

    #[test]
    fn full_capture_when_shock_inside_lip() {
        let g = EngineGeometry::default();
        let i = inlet(&g, Capture::FixedCowl, 8.0, 0.0, 1.4).unwrap();
        assert_eq!(i.capture_height_m, i.lip_height_m);
        assert_relative_eq!(i.lip_height_m, 0.4, max_relative = 1e-12);
        let j = inlet(&g, Capture::ShockOnLip, 4.0, 0.0, 1.4).unwrap();
        assert_eq!(j.capture_height_m, j.lip_height_m);
    }

    #[test]
    fn detached_ramp_is_unstarted() {
        let g = EngineGeometry::default();
        // θ1 = 5° + 30° at M 3 detaches.
        assert_eq!(
            inlet(&g, Capture::FixedCowl, 3.0, 30f64.to_radians(), 1.4),
            Err(InletFailure::Unstarted)
        );
    }
}
