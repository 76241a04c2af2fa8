//! Mesh invariants: closed, consistently wound, outward, Σ A n = 0, divergence volume equal to
//! the cross-section volume, for the default vehicle and deflections.

use ahv_geometry::{Deflections, Vehicle};
use approx::assert_relative_eq;

fn check(v: &Vehicle, d: &Deflections) {
    let m = v.mesh(d);
    let r = m.edge_report();
    assert!(r.is_closed_and_consistent(), "{r:?}");
    let vol = m.volume_m3();
    let sec = m.section_volume_m3.unwrap();
    assert!(vol > 0.0, "outward winding gives a positive volume");
    // Both are sums of O(1e4) terms of size ≤ 1 m³: 1e-10 relative is rounding.
    assert_relative_eq!(vol, sec, max_relative = 1e-10);
    let va = m.vector_area();
    let scale = m.wetted_area_m2();
    assert!(va.norm() < 1e-12 * scale, "Σ A n = {va:?}");
    for p in &m.panels {
        assert!(p.area_m2 > 0.0 && p.area_m2.is_finite());
        assert!((p.normal.norm() - 1.0).abs() < 1e-12);
    }
}

#[test]
fn default_mesh_is_closed() {
    let v = Vehicle::default();
    check(&v, &Deflections::default());
    check(&v, &Deflections::from_deg(20.0, -20.0, 20.0));
    check(&v, &Deflections::from_deg(-13.0, 7.0, -10.0));
}

#[test]
fn resolution_tracks_the_target() {
    let v = Vehicle::default();
    for target in [5000, 20000] {
        let n = v
            .with_target_panels(target)
            .mesh(&Deflections::default())
            .panels
            .len();
        let ratio = n as f64 / target as f64;
        assert!((0.85..1.15).contains(&ratio), "target {target}: {n} panels");
    }
}
