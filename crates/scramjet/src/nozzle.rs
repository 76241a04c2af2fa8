//! Internal nozzle (isentropic area change to the cowl trailing edge) and the external nozzle
//! (afterbody) pressure laws behind one trait.

use ahv_gas::isentropic::{Branch, area_ratio, mach_from_area_ratio, t0_over_t};
use ahv_gas::prandtl_meyer::expand_unchecked;

/// Isentropic internal expansion by `area_ratio_e3` = A_e/A_3 ≥ 1 from Mach `m3` (> 1):
/// returns (M_e, p_e/p_3, T_e/T_3) (`scramjet.md` §5).
pub fn internal_expansion(m3: f64, area_ratio_e3: f64, g: f64) -> Option<(f64, f64, f64)> {
    let me = mach_from_area_ratio(area_ratio(m3, g) * area_ratio_e3, g, Branch::Supersonic).ok()?;
    let t = t0_over_t(m3, g) / t0_over_t(me, g);
    Some((me, t.powf(g / (g - 1.0)), t))
}

/// Net pressure load of the exhaust on the afterbody, per unit width.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AfterbodyLoad {
    /// ∫(p − p∞) dx over the horizontal projection \[N/m\] (≥ 0): the normal (lift) force per
    /// width; the axial (thrust) force per width is this times tan(afterbody angle).
    pub net_force_per_width_n_m: f64,
    /// Centre of that net load from the start of the loaded length, as a fraction of it.
    pub centre_fraction: f64,
    /// Surface pressure at the start of the loaded length \[Pa\].
    pub p_start_pa: f64,
    /// Surface pressure at the end \[Pa\].
    pub p_end_pa: f64,
    /// Mach number on the surface after the turn (Prandtl–Meyer law only).
    pub surface_mach: Option<f64>,
}

/// An external-nozzle law: the afterbody pressure from the nozzle-exit state.
pub trait AfterbodyPressure {
    /// Load on a straight afterbody of horizontal length `length_m` inclined `angle_rad` to the
    /// exit flow, for exit Mach `m_e`, exit pressure `p_e_pa`, ambient `p_inf_pa`.
    fn load(
        &self,
        m_e: f64,
        p_e_pa: f64,
        p_inf_pa: f64,
        length_m: f64,
        angle_rad: f64,
        g: f64,
    ) -> AfterbodyLoad;
}

/// The paper's expansion-wave theory: the exhaust turns by the afterbody angle at its corner
/// (ν(M_a) = ν(M_e) + angle), a uniform surface pressure p_a = p_e (ψ_e/ψ_a)^{γ/(γ−1)} bounded
/// below by p∞ (the expansion stops at the external pressure, plume boundary).
#[derive(Clone, Copy, Debug, Default)]
pub struct PrandtlMeyerLaw;

impl AfterbodyPressure for PrandtlMeyerLaw {
    fn load(
        &self,
        m_e: f64,
        p_e_pa: f64,
        p_inf_pa: f64,
        length_m: f64,
        angle_rad: f64,
        g: f64,
    ) -> AfterbodyLoad {
        // Arguments validated by the caller: m_e ≥ 1, angle ≥ 0.
        let e = expand_unchecked(m_e.max(1.0), angle_rad.max(0.0), g);
        let p_a = if e.vacuum {
            p_inf_pa
        } else {
            (p_e_pa * e.p2_p1).max(p_inf_pa)
        };
        AfterbodyLoad {
            net_force_per_width_n_m: (p_a - p_inf_pa) * length_m,
            centre_fraction: 0.5,
            p_start_pa: p_a,
            p_end_pa: p_a,
            surface_mach: e.m2,
        }
    }
}

/// Chavez & Schmidt (1994) / Bolender & Doman (2007) plume law,
/// p(s) = p_e/(1 + (s/L_a)(r − 1)), r = p_e/p∞, s the horizontal distance from the exit:
/// ∫p ds = p∞L_a r ln r/(r − 1), centre x̄/L_a = 1/ln r − 1/(r − 1). Valid for r ≥ 1: an
/// over-expanded exit (r < 1) is clamped to r = 1 (no load).
#[derive(Clone, Copy, Debug, Default)]
pub struct PlumeLaw;

impl PlumeLaw {
    /// (∫p ds/(p∞L_a), x̄/L_a) of the absolute pressure for pressure ratio r (→ (1, ½) as r → 1).
    pub fn integrals(r: f64) -> (f64, f64) {
        if (r - 1.0).abs() < 1e-6 {
            // Series about r = 1: ∫ = 1 + (r−1)/2 − (r−1)²/6, x̄ = 1/2 − (r−1)/12.
            let e = r - 1.0;
            return (1.0 + 0.5 * e - e * e / 6.0, 0.5 - e / 12.0);
        }
        let ln = r.ln();
        (r * ln / (r - 1.0), 1.0 / ln - 1.0 / (r - 1.0))
    }
}

impl AfterbodyPressure for PlumeLaw {
    fn load(
        &self,
        _m_e: f64,
        p_e_pa: f64,
        p_inf_pa: f64,
        length_m: f64,
        _angle_rad: f64,
        _g: f64,
    ) -> AfterbodyLoad {
        let r = (p_e_pa / p_inf_pa).max(1.0);
        let (int, xbar) = Self::integrals(r);
        let l = length_m;
        let net = p_inf_pa * l * (int - 1.0);
        // Net moment about the exit: ∫(p − p∞)s ds = p∞L²(int·x̄ − ½).
        let net_moment = p_inf_pa * l * l * (int * xbar - 0.5);
        let centre = if net > 1e-12 * p_inf_pa * l {
            net_moment / (net * l)
        } else {
            0.5
        };
        AfterbodyLoad {
            net_force_per_width_n_m: net,
            centre_fraction: centre,
            p_start_pa: r * p_inf_pa,
            p_end_pa: p_inf_pa,
            surface_mach: None,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    #[test]
    fn plume_integrals_match_reference_vectors() {
        // scramjet.md §9 (calc), 4-5 digits printed: tolerance 1e-4 relative.
        for (r, int, xbar) in [
            (2.0, 1.3863, 0.4427),
            (5.0, 2.0118, 0.3713),
            (10.0, 2.5584, 0.3232),
            (20.0, 3.1534, 0.2812),
        ] {
            let (i, x) = PlumeLaw::integrals(r);
            assert_relative_eq!(i, int, max_relative = 1e-4);
            assert_relative_eq!(x, xbar, max_relative = 2e-4);
        }
        // Continuity of the series branch at r = 1 ± 1e-6 (both forms agree to rounding).
        let (a, b) = PlumeLaw::integrals(1.0 + 1.1e-6);
        let (c, d) = PlumeLaw::integrals(1.0 + 0.9e-6);
        assert_relative_eq!(a, c, max_relative = 1e-6);
        assert_relative_eq!(b, d, max_relative = 1e-6);
    }

    #[test]
    fn plume_load_equals_quadrature() {
        // Midpoint quadrature of p(s) − p∞ with 20000 cells: error ~1e-9 relative.
        let (pe, pinf, l) = (7000.0, 1000.0, 0.8);
        let load = PlumeLaw.load(3.0, pe, pinf, l, 0.2, 1.4);
        let n = 20_000;
        let (mut f, mut m) = (0.0, 0.0);
        for k in 0..n {
            let s = (k as f64 + 0.5) * l / n as f64;
            let dp = pe / (1.0 + s / l * (pe / pinf - 1.0)) - pinf;
            f += dp * l / n as f64;
            m += dp * s * l / n as f64;
        }
        assert_relative_eq!(load.net_force_per_width_n_m, f, max_relative = 1e-7);
        assert_relative_eq!(load.centre_fraction, m / f / l, max_relative = 1e-7);
        // Over-expanded exit: clamped, no load.
        assert_eq!(
            PlumeLaw
                .load(3.0, 500.0, 1000.0, l, 0.2, 1.4)
                .net_force_per_width_n_m,
            0.0
        );
    }

    #[test]
    fn prandtl_meyer_turn_vectors() {
        // scramjet.md §9: PM M 3 + 11° → M 3.6438, p2/p1 0.39332; M 4 + 11° → 4.9856, 0.29185.
        for (m, m2, pr) in [(3.0, 3.6438, 0.39332), (4.0, 4.9856, 0.29185)] {
            let load = PrandtlMeyerLaw.load(m, 1e5, 1.0, 1.0, 11f64.to_radians(), 1.4);
            assert_relative_eq!(load.surface_mach.unwrap(), m2, max_relative = 1e-4);
            assert_relative_eq!(load.p_start_pa / 1e5, pr, max_relative = 1e-4);
        }
        // Bounded below by p∞.
        let load = PrandtlMeyerLaw.load(3.0, 1000.0, 900.0, 1.0, 11f64.to_radians(), 1.4);
        assert_eq!(load.p_start_pa, 900.0);
        assert_eq!(load.net_force_per_width_n_m, 0.0);
    }

    #[test]
    fn internal_nozzle_vector() {
        // scramjet.md §9: M_i 1.5, A_e/A_i 3 → M_e 2.8085, p_e/p_i 0.13353 (1e-4).
        let (me, pr, _) = internal_expansion(1.5, 3.0, 1.4).unwrap();
        assert_relative_eq!(me, 2.8085, max_relative = 1e-4);
        assert_relative_eq!(pr, 0.13353, max_relative = 1e-4);
    }
}
