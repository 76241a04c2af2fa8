//! Property tests of the gas relations: no NaN anywhere in the documented domain, round trips
//! and limits that hold for every input (proptest; failing seeds go to `proptest-regressions/`).

use ahv_gas::oblique_shock::{
    ShockStatus, mach_angle, oblique_shock, oblique_shock_from_beta, theta_from_beta, theta_max,
};
use ahv_gas::{cone, normal_shock, prandtl_meyer, rayleigh};
use proptest::prelude::*;
use std::f64::consts::FRAC_PI_2;

fn finite_shock(s: &ahv_gas::oblique_shock::ObliqueShock) -> bool {
    [
        s.beta_rad,
        s.theta_rad,
        s.m2,
        s.p2_p1,
        s.rho2_rho1,
        s.t2_t1,
        s.p02_p01,
        s.cp,
    ]
    .iter()
    .all(|v| v.is_finite())
}

proptest! {
    #[test]
    fn oblique_shock_never_nan(m in 1.0001f64..50.0, theta_deg in 0.0f64..60.0, g in 1.1f64..1.67) {
        let s = oblique_shock(m, theta_deg.to_radians(), g).unwrap();
        prop_assert!(finite_shock(&s), "{s:?}");
        let (tmax, bmax) = theta_max(m, g).unwrap();
        prop_assert_eq!(s.status == ShockStatus::Detached, theta_deg.to_radians() > tmax);
        prop_assert!(s.beta_rad >= mach_angle(m) * (1.0 - 1e-12) && s.beta_rad <= bmax * (1.0 + 1e-12));
        prop_assert!(s.p02_p01 <= 1.0 + 1e-12 && s.p2_p1 >= 1.0 - 1e-12);
        if s.status == ShockStatus::Attached {
            // The polished weak root satisfies θ–β–M: rounding only, amplified near θ_max.
            let back = theta_from_beta(m, s.beta_rad, g);
            prop_assert!((back - theta_deg.to_radians()).abs() <= 1e-9, "{back} vs {theta_deg}");
        }
    }

    #[test]
    fn oblique_shock_tends_to_mach_angle(m in 1.0001f64..50.0, theta in 0.0f64..1e-9) {
        // Linearised θ–β–M at β = μ: β − μ ≈ θ(γ+1)M²/(4(M²−1)); allow twice that (the
        // quadratic term matters only right at M → 1) plus rounding.
        let s = oblique_shock(m, theta, 1.4).unwrap();
        let mu = mach_angle(m);
        let bound = 2.0 * theta * 2.4 * m * m / (4.0 * (m * m - 1.0)) + 1e-14;
        prop_assert!(s.beta_rad >= mu - 1e-15 && s.beta_rad - mu <= bound, "{} vs {mu}", s.beta_rad);
        prop_assert!(s.cp.abs() <= 10.0 * theta / (m * m - 1.0).sqrt() + 1e-15);
    }

    #[test]
    fn normal_shock_is_oblique_at_ninety(m in 1.0f64..50.0, g in 1.1f64..1.67) {
        let o = oblique_shock_from_beta(m, FRAC_PI_2, g).unwrap();
        let n = normal_shock::normal_shock(m, g).unwrap();
        prop_assert!((o.p2_p1 / n.p2_p1 - 1.0).abs() < 1e-13);
        prop_assert!((o.rho2_rho1 / n.rho2_rho1 - 1.0).abs() < 1e-13);
        prop_assert!((o.m2 / n.m2 - 1.0).abs() < 1e-12);
        prop_assert!((o.p02_p01 / n.p02_p01 - 1.0).abs() < 1e-12);
    }

    #[test]
    fn prandtl_meyer_round_trip(m in 1.0001f64..50.0, g in 1.1f64..1.67) {
        let back = prandtl_meyer::mach_from_nu(prandtl_meyer::nu(m, g), g).unwrap().unwrap();
        prop_assert!((back / m - 1.0).abs() <= 1e-12, "{back} vs {m}");
    }

    #[test]
    fn expansion_never_nan(m in 1.0f64..50.0, turn_deg in 0.0f64..180.0) {
        let e = prandtl_meyer::expand(m, turn_deg.to_radians(), 1.4).unwrap();
        prop_assert!(e.p2_p1.is_finite() && e.t2_t1.is_finite());
        prop_assert!(e.p2_p1 >= 0.0 && e.p2_p1 <= 1.0);
        prop_assert_eq!(e.vacuum, e.m2.is_none());
        if let Some(m2) = e.m2 { prop_assert!(m2.is_finite() && m2 >= m * (1.0 - 1e-12)); }
    }

    #[test]
    fn rayleigh_never_nan(m in 0.01f64..20.0, tau in 0.6f64..3.0) {
        if let Ok(r) = rayleigh::heat_addition(m, tau, 1.4) {
            prop_assert!([r.m2, r.p2_p1, r.t2_t1, r.pt2_pt1].iter().all(|v| v.is_finite()));
            prop_assert_eq!(r.status == rayleigh::RayleighStatus::Choked,
                rayleigh::tt_over_tt_star(m, 1.4) * tau > 1.0);
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(24))]
    #[test]
    fn cone_never_nan(m in 1.2f64..30.0, delta_deg in 0.5f64..70.0) {
        let c = cone::taylor_maccoll(m, delta_deg.to_radians(), 1.4).unwrap();
        prop_assert!([c.cp, c.shock_angle_rad, c.mach_surface, c.p_surface_over_p_inf]
            .iter().all(|v| v.is_finite()), "{c:?}");
        if c.status == ShockStatus::Attached {
            prop_assert!((c.cone_half_angle_rad - delta_deg.to_radians()).abs() < 1e-10);
            // The cone shock lies between the Mach angle and the wedge shock for the same angle.
            prop_assert!(c.shock_angle_rad > mach_angle(m));
            let w = oblique_shock(m, delta_deg.to_radians(), 1.4).unwrap();
            if w.status == ShockStatus::Attached {
                prop_assert!(c.shock_angle_rad < w.beta_rad && c.cp < w.cp);
            }
        }
    }
}
