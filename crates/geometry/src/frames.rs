//! Frames and the one transform between them, stated once for the whole workspace.
//!
//! - **Geometry frame** (meshes, PLOT3D, STL, config coordinates): x aft, y starboard, z up, the
//!   nose tip at the origin, so that Table 1's coordinates read directly (engine bottom at
//!   z = −0.4 m, upper surface at z = +0.2 m).
//! - **Body axes** (forces, moments, dynamics): x forward, y starboard, z down, origin at the
//!   moment reference point (centre of mass).
//!
//! `body_from_geometry`: r_b = P (r_g − r_ref) with P = diag(−1, 1, −1), a proper rotation (π
//! about y); directions (normals, forces) transform with P alone.

use nalgebra::{Matrix3, Vector3};

/// P = diag(−1, 1, −1): the rotation from geometry-frame to body-axis directions.
pub fn body_from_geometry_rotation() -> Matrix3<f64> {
    Matrix3::from_diagonal(&Vector3::new(-1.0, 1.0, -1.0))
}

/// A geometry-frame point as a body-axis position relative to `moment_ref_m` (geometry frame).
pub fn body_from_geometry(
    r_in_geometry: &Vector3<f64>,
    moment_ref_m: &Vector3<f64>,
) -> Vector3<f64> {
    let d = r_in_geometry - moment_ref_m;
    Vector3::new(-d.x, d.y, -d.z)
}

/// A geometry-frame direction (normal, force) in body axes.
pub fn body_from_geometry_direction(v_in_geometry: &Vector3<f64>) -> Vector3<f64> {
    Vector3::new(-v_in_geometry.x, v_in_geometry.y, -v_in_geometry.z)
}

/// A body-axis position relative to the moment reference back in the geometry frame.
pub fn geometry_from_body(r_in_body: &Vector3<f64>, moment_ref_m: &Vector3<f64>) -> Vector3<f64> {
    Vector3::new(-r_in_body.x, r_in_body.y, -r_in_body.z) + moment_ref_m
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn round_trip_and_rotation() {
        let r = Vector3::new(1.0, 2.0, 3.0);
        let o = Vector3::new(1.9, 0.0, 0.0);
        let b = body_from_geometry(&r, &o);
        assert!((b - Vector3::new(0.9, 2.0, -3.0)).norm() < 1e-15);
        assert!((geometry_from_body(&b, &o) - r).norm() < 1e-15);
        let p = body_from_geometry_rotation();
        assert!((p.determinant() - 1.0).abs() < 1e-15);
        assert_eq!(p * r, body_from_geometry_direction(&r));
        // The nose (aft = −x in geometry) is forward (+x) in body axes.
        assert!(body_from_geometry(&Vector3::zeros(), &o).x > 0.0);
    }
}
