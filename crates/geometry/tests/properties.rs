//! Property tests: random valid configurations give closed, consistently wound meshes with
//! Σ A n = 0 and the divergence volume equal to the cross-section volume, at deflections up to
//! ±20°; random invalid values give errors naming the field; nothing panics.

use ahv_geometry::{Deflections, Error, Mesh, Vehicle, VehicleConfig};
use proptest::prelude::*;

fn assert_valid_mesh(m: &Mesh) -> Result<(), TestCaseError> {
    let r = m.edge_report();
    prop_assert!(r.is_closed_and_consistent(), "{:?}", r);
    let vol = m.volume_m3();
    let sec = m.section_volume_m3.unwrap();
    prop_assert!(vol > 0.0);
    // Sums of ~1e3 terms of magnitude ≤ the volume: 1e-9 relative is rounding.
    prop_assert!(
        (vol - sec).abs() <= 1e-9 * sec,
        "divergence {} vs section {}",
        vol,
        sec
    );
    let va = m.vector_area();
    // Σ A n: 1e-12 relative to the wetted area.
    prop_assert!(va.norm() <= 1e-12 * m.wetted_area_m2(), "Σ A n = {:?}", va);
    for p in &m.panels {
        prop_assert!(p.area_m2 > 0.0 && p.normal.iter().all(|c| c.is_finite()));
    }
    Ok(())
}

prop_compose! {
    /// Configurations inside the documented ranges around the paper's vehicle.
    fn plausible()(
        l in 3.0f64..6.0,
        w_frac in 0.1f64..0.2,
        h_frac in 0.03f64..0.07,
        we_frac in 0.4f64..0.9,
        d1 in 3.0f64..8.0,
        d2_extra in 0.0f64..8.0,
        x1f in 0.12f64..0.25,
        x2f in 0.38f64..0.45,
        xn in 0.62f64..0.74,
        dn in 4.0f64..12.0,
        x1e in 0.28f64..0.36,
        x2e in 0.78f64..1.0,
        x_up in 0.12f64..0.27,
        t in 0.004f64..0.02,
        lip in 6.0f64..45.0,
        engine_depth in 0.05f64..0.3,
        wing in (0.5f64..1.2, 0.3f64..1.0, 0.2f64..0.6, -10.0f64..60.0, 0.01f64..0.06, 0.0f64..1.0, any::<bool>()),
        tail in (0.4f64..0.9, 0.3f64..1.0, 0.15f64..0.5, 0.0f64..55.0, 0.01f64..0.06, 0.0f64..1.0, any::<bool>()),
        n in 300usize..1500,
    ) -> VehicleConfig {
        let mut c = VehicleConfig::default();
        c.l_body_m = l;
        c.w_body_m = w_frac * l;
        c.h_upsurface_m = h_frac * l;
        c.w_engine_m = we_frac * c.w_body_m;
        c.delta1_forebody_deg = d1;
        c.delta2_forebody_deg = d1 + d2_extra;
        c.x1_forebody = x1f;
        c.x2_forebody = x2f;
        c.x_nozzle = xn;
        c.delta_outernozzle_deg = dn;
        c.x1_engine = x1e;
        c.x2_engine = x2e;
        c.x_upper = x_up;
        c.cowl_thickness_m = t;
        c.engine_wall_thickness_m = t * 0.8;
        c.engine_lip_angle_deg = lip;
        // Engine bottom below the lowest lower-surface point (ramp 2 end).
        let z1 = -x1f * l * d1.to_radians().tan();
        let z2 = z1 - (x2f - x1f) * l * (d1 + d2_extra).to_radians().tan();
        c.y_engine_m = z2 - t - engine_depth;
        let airfoil = |b: bool| if b { ahv_geometry::Airfoil::Diamond } else { ahv_geometry::Airfoil::Biconvex };
        c.wing.root_chord_m = wing.0;
        c.wing.tip_chord_m = wing.0 * wing.1;
        c.wing.span_m = wing.2;
        c.wing.sweep_le_deg = wing.3;
        c.wing.thickness_ratio = wing.4;
        c.wing.hinge_chord_fraction = wing.5;
        c.wing.airfoil = airfoil(wing.6);
        c.wing.root_le_x_m = l - wing.0 - 0.05 * l;
        // Chord plane mid-way between the lower surface at the root trailing edge and the top.
        let x_te = l * 0.95;
        let zl_te = z2 + (x_te - xn * l).max(0.0) * dn.to_radians().tan();
        c.wing.root_z_m = 0.5 * (zl_te + c.h_upsurface_m);
        c.tail.root_chord_m = tail.0;
        c.tail.tip_chord_m = tail.0 * tail.1;
        c.tail.height_m = tail.2;
        c.tail.sweep_le_deg = tail.3;
        c.tail.thickness_ratio = tail.4;
        c.tail.hinge_chord_fraction = tail.5;
        c.tail.airfoil = airfoil(tail.6);
        c.tail.root_le_x_m = l - tail.0 - 0.02 * l;
        c.mesh.target_panels = n;
        c
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 48, max_global_rejects: 4096, ..ProptestConfig::default() })]

    #[test]
    fn valid_configs_give_closed_meshes(
        c in plausible(),
        de1 in -20.0f64..20.0,
        de2 in -20.0f64..20.0,
        dr in -20.0f64..20.0,
    ) {
        let v = match Vehicle::try_from(c) {
            Ok(v) => v,
            Err(e) => {
                // Only cross-field rules may reject these (e.g. a lower surface crossing the upper).
                prop_assume!(false, "rejected: {}", e);
                unreachable!()
            }
        };
        assert_valid_mesh(&v.mesh(&Deflections::default()))?;
        assert_valid_mesh(&v.mesh(&Deflections::from_deg(de1, de2, dr)))?;
    }

    #[test]
    fn invalid_values_name_their_field(which in 0usize..16, sign in prop_oneof![Just(-1.0), Just(f64::NAN), Just(1e9)]) {
        let mut c = VehicleConfig::default();
        let bad = |v: f64| if sign.is_nan() { f64::NAN } else if sign < 0.0 { -v.abs() - 1.0 } else { 1e9 };
        let field = match which {
            0 => { c.l_body_m = bad(c.l_body_m); "vehicle.l_body_m" }
            1 => { c.w_body_m = bad(c.w_body_m); "vehicle.w_body_m" }
            2 => { c.h_upsurface_m = bad(c.h_upsurface_m); "vehicle.h_upsurface_m" }
            3 => { c.delta1_forebody_deg = bad(c.delta1_forebody_deg); "vehicle.delta1_forebody_deg" }
            4 => { c.delta2_forebody_deg = bad(c.delta2_forebody_deg); "vehicle.delta2_forebody_deg" }
            5 => { c.x1_forebody = bad(c.x1_forebody); "vehicle.x1_forebody" }
            6 => { c.x_nozzle = bad(c.x_nozzle); "vehicle.x_nozzle" }
            7 => { c.x2_engine = bad(c.x2_engine); "vehicle.x2_engine" }
            8 => { c.cowl_thickness_m = bad(c.cowl_thickness_m); "vehicle.cowl_thickness_m" }
            9 => { c.wing.span_m = bad(c.wing.span_m); "vehicle.wing.span_m" }
            10 => { c.wing.thickness_ratio = bad(c.wing.thickness_ratio); "vehicle.wing.thickness_ratio" }
            11 => { c.tail.height_m = bad(c.tail.height_m); "vehicle.tail.height_m" }
            12 => { c.mass.mass_kg = bad(c.mass.mass_kg); "vehicle.mass.mass_kg" }
            13 => { c.reference.s_m2 = bad(c.reference.s_m2); "vehicle.reference.s_m2" }
            14 => { c.nose_radius_m = bad(c.nose_radius_m); "vehicle.nose_radius_m" }
            _ => { c.engine_lip_angle_deg = bad(c.engine_lip_angle_deg); "vehicle.engine_lip_angle_deg" }
        };
        match Vehicle::try_from(c) {
            Err(Error::Invalid(p)) => prop_assert!(p.iter().any(|p| p.field == field), "{} not in {:?}", field, p),
            other => prop_assert!(false, "expected Invalid naming {}, got {:?}", field, other.map(|_| ())),
        }
    }

    #[test]
    fn arbitrary_configs_never_panic_and_valid_ones_mesh(
        f in proptest::collection::vec(prop_oneof![8 => -0.5f64..2.5, 1 => Just(f64::NAN), 1 => Just(f64::INFINITY), 1 => Just(0.0)], 22),
    ) {
        let mut c = VehicleConfig::default();
        {
            let fields: [&mut f64; 22] = [
                &mut c.l_body_m, &mut c.w_body_m, &mut c.h_upsurface_m, &mut c.w_engine_m, &mut c.y_engine_m,
                &mut c.delta1_forebody_deg, &mut c.delta2_forebody_deg, &mut c.x1_forebody, &mut c.x2_forebody,
                &mut c.x_nozzle, &mut c.delta_outernozzle_deg, &mut c.x1_engine, &mut c.x2_engine, &mut c.x_upper,
                &mut c.cowl_thickness_m, &mut c.engine_wall_thickness_m, &mut c.engine_lip_angle_deg,
                &mut c.wing.root_chord_m, &mut c.wing.span_m, &mut c.wing.root_le_x_m, &mut c.tail.height_m,
                &mut c.tail.root_le_x_m,
            ];
            for (x, k) in fields.into_iter().zip(&f) {
                *x *= *k;
            }
        }
        c.mesh.target_panels = 300;
        if let Ok(v) = Vehicle::try_from(c) {
            assert_valid_mesh(&v.mesh(&Deflections::from_deg(20.0, -20.0, 20.0)))?;
        }
    }
}
