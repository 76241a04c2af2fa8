//! Shared reference cases: analytic meshes (sphere, sharp cone, thin flat plate) with their
//! reference quantities and the results they must give, reused by unit tests, integration
//! tests, benches and pytest.
//!
//! | case | expected | tolerance (reason) | source |
//! |---|---|---|---|
//! | [`sphere`], modified Newtonian | C_D = Cp_max/2 on πr², side force and moments 0 | 0.5 % (faceting, O(1/n²)) | Lees; gasdynamics-and-panels.md §5 (Tudat test) |
//! | [`sphere`], any method | Σ A n̂ = 0 | 1e-12 of the area (round-off) | closed surface |
//! | [`cone`] at α = 0, tangent cone | C_D (on the base area) = Taylor–Maccoll Cp | 1.5 % (HABP fit ≤ 1 % + faceting) | §1.5, §2.4 |
//! | [`flat_plate`], tangent wedge / Prandtl–Meyer | C_N = Cp_lower − Cp_upper, C_L = C_N cos α, C_D = C_N sin α | 1e-12 (same closed forms) | §5: M 6, α 10° → C_N 0.13823 |

use crate::kernel::{PanelInput, RefGeometry};
use nalgebra::Vector3;
use std::f64::consts::PI;

/// A mesh of analytic test bodies: panels grouped by part, plus reference quantities.
#[derive(Clone, Debug)]
pub struct CaseMesh {
    /// (part name, panels) in order.
    pub parts: Vec<(String, Vec<PanelInput>)>,
    /// Reference area, lengths and moment reference point.
    pub reference: RefGeometry,
}

impl CaseMesh {
    /// Total number of panels.
    pub fn panel_count(&self) -> usize {
        self.parts.iter().map(|(_, p)| p.len()).sum()
    }
}

impl crate::source::MeshSource for CaseMesh {
    fn reference(&self) -> RefGeometry {
        self.reference
    }

    /// Every part as a fixed airframe component (deflections are ignored).
    fn components(
        &self,
        _d: &ahv_geometry::mesh::Deflections,
    ) -> crate::error::Result<Vec<crate::source::ComponentPanels>> {
        Ok(self
            .parts
            .iter()
            .map(|(name, panels)| crate::source::ComponentPanels {
                name: name.clone(),
                moves: crate::source::Moves::Fixed,
                kind: crate::source::PartKind::Airframe,
                panels: panels.clone(),
                equivalent_length: None,
            })
            .collect())
    }
}

/// A quad panel from four corners in order around the face: centroid = mean of the corners,
/// area and normal from the diagonals (A = ½|d1 × d2|, exact vector area even when the quad is
/// not planar). `outward` is any vector on the outward side; the normal is flipped to it.
/// Returns `None` for a degenerate (zero-area) quad.
pub fn quad_panel(
    a: Vector3<f64>,
    b: Vector3<f64>,
    c: Vector3<f64>,
    d: Vector3<f64>,
    outward: Vector3<f64>,
) -> Option<PanelInput> {
    let cr = (c - a).cross(&(d - b));
    let len = cr.norm();
    if len <= 1e-300 {
        return None;
    }
    let mut n = cr / len;
    if n.dot(&outward) < 0.0 {
        n = -n;
    }
    Some(PanelInput {
        centroid_m: (a + b + c + d) / 4.0,
        normal: n,
        area_m2: 0.5 * len,
    })
}

/// A sphere of radius `radius_m` centred at the origin, `n_theta` × `n_phi` latitude–longitude
/// quads (poles on the z axis; the polar quads are triangles). Reference: S = πr², c = b = 2r,
/// moment reference at the centre.
pub fn sphere(radius_m: f64, n_theta: usize, n_phi: usize) -> CaseMesh {
    let p = |t: f64, f: f64| radius_m * Vector3::new(t.sin() * f.cos(), t.sin() * f.sin(), t.cos());
    let mut panels = Vec::with_capacity(n_theta * n_phi);
    for i in 0..n_theta {
        let (t0, t1) = (
            PI * i as f64 / n_theta as f64,
            PI * (i + 1) as f64 / n_theta as f64,
        );
        for j in 0..n_phi {
            let (f0, f1) = (
                2.0 * PI * j as f64 / n_phi as f64,
                2.0 * PI * (j + 1) as f64 / n_phi as f64,
            );
            let (a, b, c, d) = (p(t0, f0), p(t1, f0), p(t1, f1), p(t0, f1));
            if let Some(q) = quad_panel(a, b, c, d, (a + b + c + d) / 4.0) {
                panels.push(q);
            }
        }
    }
    CaseMesh {
        parts: vec![("sphere".to_string(), panels)],
        reference: RefGeometry {
            s_m2: PI * radius_m * radius_m,
            c_m: 2.0 * radius_m,
            b_m: 2.0 * radius_m,
            moment_ref_m: Vector3::zeros(),
        },
    }
}

/// A sharp circular cone, nose at the origin, axis along +x (aft), half-angle
/// `half_angle_rad`, length `length_m`; `n_x` × `n_phi` quads on the conical surface (part
/// `"cone"`) and a flat base of `n_phi` triangles facing aft (part `"base"`). Reference:
/// S = base area πR², c = b = 2R, moment reference at the nose.
pub fn cone(half_angle_rad: f64, length_m: f64, n_x: usize, n_phi: usize) -> CaseMesh {
    let t = half_angle_rad.tan();
    let radius = length_m * t;
    let p = |x: f64, f: f64| Vector3::new(x, x * t * f.cos(), x * t * f.sin());
    let mut surface = Vec::with_capacity(n_x * n_phi);
    let mut base = Vec::with_capacity(n_phi);
    for j in 0..n_phi {
        let (f0, f1) = (
            2.0 * PI * j as f64 / n_phi as f64,
            2.0 * PI * (j + 1) as f64 / n_phi as f64,
        );
        let fm = 0.5 * (f0 + f1);
        let radial = Vector3::new(0.0, fm.cos(), fm.sin());
        for i in 0..n_x {
            let (x0, x1) = (
                length_m * i as f64 / n_x as f64,
                length_m * (i + 1) as f64 / n_x as f64,
            );
            if let Some(q) = quad_panel(p(x0, f0), p(x1, f0), p(x1, f1), p(x0, f1), radial) {
                surface.push(q);
            }
        }
        let centre = Vector3::new(length_m, 0.0, 0.0);
        if let Some(q) = quad_panel(
            centre,
            p(length_m, f0),
            p(length_m, f1),
            centre,
            Vector3::new(1.0, 0.0, 0.0),
        ) {
            // A triangle as a quad with a repeated corner: the diagonals still give its exact
            // vector area, but the corner mean is not its centroid; use the true centroid.
            let c = (centre + p(length_m, f0) + p(length_m, f1)) / 3.0;
            base.push(PanelInput { centroid_m: c, ..q });
        }
    }
    CaseMesh {
        parts: vec![("cone".to_string(), surface), ("base".to_string(), base)],
        reference: RefGeometry {
            s_m2: PI * radius * radius,
            c_m: 2.0 * radius,
            b_m: 2.0 * radius,
            moment_ref_m: Vector3::zeros(),
        },
    }
}

/// A thin (zero-thickness) rectangular flat plate in the z = 0 plane, leading edge at x = 0,
/// chord `chord_m` along x, span `span_m` along y, centred on y = 0: a lower face (part
/// `"lower"`, normal −z) and an upper face (part `"upper"`, normal +z), `n_x` × `n_y` quads each.
/// Reference: S = c·b, c, b, moment reference at the leading edge.
pub fn flat_plate(chord_m: f64, span_m: f64, n_x: usize, n_y: usize) -> CaseMesh {
    let mut lower = Vec::with_capacity(n_x * n_y);
    let mut upper = Vec::with_capacity(n_x * n_y);
    for i in 0..n_x {
        let (x0, x1) = (
            chord_m * i as f64 / n_x as f64,
            chord_m * (i + 1) as f64 / n_x as f64,
        );
        for j in 0..n_y {
            let (y0, y1) = (
                span_m * (j as f64 / n_y as f64 - 0.5),
                span_m * ((j + 1) as f64 / n_y as f64 - 0.5),
            );
            let (a, b, c, d) = (
                Vector3::new(x0, y0, 0.0),
                Vector3::new(x1, y0, 0.0),
                Vector3::new(x1, y1, 0.0),
                Vector3::new(x0, y1, 0.0),
            );
            if let Some(q) = quad_panel(a, b, c, d, Vector3::new(0.0, 0.0, -1.0)) {
                lower.push(q);
            }
            if let Some(q) = quad_panel(a, b, c, d, Vector3::new(0.0, 0.0, 1.0)) {
                upper.push(q);
            }
        }
    }
    CaseMesh {
        parts: vec![("lower".to_string(), lower), ("upper".to_string(), upper)],
        reference: RefGeometry {
            s_m2: chord_m * span_m,
            c_m: chord_m,
            b_m: span_m,
            moment_ref_m: Vector3::zeros(),
        },
    }
}

/// A toy vehicle for tests and benches of the sweep machinery: a sharp 8° cone body (fixed,
/// 4 m) with its base, two all-moving thin flat-plate wings (left on δe1, right on δe2, hinge
/// at x = 3 m) and an all-moving thin vertical tail plate on top (δr, hinge at x = 3.5 m).
/// Signs follow the contract: +δe trailing edge down, +δr trailing edge to port.
/// Reference: S = 1 m², c = 1 m, b = 2 m, moment reference (2.5, 0, 0) m.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ToyVehicle {
    /// Panels per edge of each surface (resolution).
    pub n: usize,
}

/// Rotates `p` about the axis through `hinge` along unit `axis` by `angle_rad` (right hand).
fn rotate(
    p: Vector3<f64>,
    hinge: Vector3<f64>,
    axis: Vector3<f64>,
    angle_rad: f64,
) -> Vector3<f64> {
    let r = nalgebra::Rotation3::from_axis_angle(&nalgebra::Unit::new_normalize(axis), angle_rad);
    hinge + r * (p - hinge)
}

/// Thin plate (two faces) spanning corners `o + u s + w t`, s, t in [0, 1], n × n quads per
/// face, rotated about (`hinge`, `axis`) by `angle_rad`; the first face's outward normal is
/// along u × w.
fn thin_plate(
    o: Vector3<f64>,
    u: Vector3<f64>,
    w: Vector3<f64>,
    n: usize,
    hinge: Vector3<f64>,
    axis: Vector3<f64>,
    angle_rad: f64,
) -> Vec<PanelInput> {
    let nrm = rotate(u.cross(&w), Vector3::zeros(), axis, angle_rad);
    let pt = |i: usize, j: usize| {
        rotate(
            o + u * (i as f64 / n as f64) + w * (j as f64 / n as f64),
            hinge,
            axis,
            angle_rad,
        )
    };
    let mut out = Vec::with_capacity(2 * n * n);
    for side in [1.0, -1.0] {
        for i in 0..n {
            for j in 0..n {
                if let Some(q) = quad_panel(
                    pt(i, j),
                    pt(i + 1, j),
                    pt(i + 1, j + 1),
                    pt(i, j + 1),
                    side * nrm,
                ) {
                    out.push(q);
                }
            }
        }
    }
    out
}

impl crate::source::MeshSource for ToyVehicle {
    fn reference(&self) -> RefGeometry {
        RefGeometry {
            s_m2: 1.0,
            c_m: 1.0,
            b_m: 2.0,
            moment_ref_m: Vector3::new(2.5, 0.0, 0.0),
        }
    }

    fn components(
        &self,
        d: &ahv_geometry::mesh::Deflections,
    ) -> crate::error::Result<Vec<crate::source::ComponentPanels>> {
        use crate::source::{ComponentPanels, Moves, PartKind};
        let n = self.n.max(1);
        let body = cone(8f64.to_radians(), 4.0, 2 * n, 4 * n);
        let mut parts = body.parts.into_iter();
        let (_, cone_panels) = parts.next().unwrap_or_default();
        let (_, base_panels) = parts.next().unwrap_or_default();
        let y_axis = Vector3::new(0.0, 1.0, 0.0);
        let z_axis = Vector3::new(0.0, 0.0, 1.0);
        let wing_hinge = Vector3::new(3.0, 0.0, 0.0);
        // +δe (trailing edge down, toward -z) is a rotation of +δ about +y in this frame.
        let left = thin_plate(
            Vector3::new(2.5, -1.4, 0.0),
            Vector3::new(1.0, 0.0, 0.0),
            Vector3::new(0.0, 0.8, 0.0),
            n,
            wing_hinge,
            y_axis,
            d.de1_rad,
        );
        let right = thin_plate(
            Vector3::new(2.5, 0.6, 0.0),
            Vector3::new(1.0, 0.0, 0.0),
            Vector3::new(0.0, 0.8, 0.0),
            n,
            wing_hinge,
            y_axis,
            d.de2_rad,
        );
        // +δr (trailing edge to port, toward -y) is a rotation of -δ about +z.
        let tail = thin_plate(
            Vector3::new(3.0, 0.0, 0.6),
            Vector3::new(1.0, 0.0, 0.0),
            Vector3::new(0.0, 0.0, 0.6),
            n,
            Vector3::new(3.5, 0.0, 0.0),
            z_axis,
            -d.dr_rad,
        );
        let mk = |name: &str, moves, kind, panels| ComponentPanels {
            name: name.to_string(),
            moves,
            kind,
            panels,
            equivalent_length: None,
        };
        Ok(vec![
            mk("body", Moves::Fixed, PartKind::Airframe, cone_panels),
            mk("base", Moves::Fixed, PartKind::Base, base_panels),
            mk("left_wing", Moves::De1, PartKind::LiftingSurface, left),
            mk("right_wing", Moves::De2, PartKind::LiftingSurface, right),
            mk("tail", Moves::Dr, PartKind::LiftingSurface, tail),
        ])
    }
}

/// The default vehicle ([`ahv_geometry::Vehicle::default`], the paper's Tables 1-2), meshed at
/// about `target_panels` panels in all (0: its default resolution): the geometry of the benches.
pub fn bench_vehicle(target_panels: usize) -> crate::error::Result<crate::vehicle::VehicleSource> {
    let v = ahv_geometry::Vehicle::default();
    let v = if target_panels == 0 {
        v
    } else {
        v.with_target_panels(target_panels)
    };
    crate::vehicle::VehicleSource::new(&v)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::coefficients::Coefficients;
    use crate::kernel::{PanelSet, velocity_direction_geometry};

    fn set_of(mesh: &CaseMesh) -> PanelSet {
        let mut set = PanelSet::new();
        for (k, (_, panels)) in mesh.parts.iter().enumerate() {
            set.push_group(k, panels.iter().copied(), &mesh.reference)
                .unwrap();
        }
        set
    }

    #[test]
    fn closed_meshes_have_zero_vector_area() {
        // Σ A n̂ = 0 for a closed surface; tolerance 1e-12 of the total area (round-off).
        for mesh in [
            sphere(1.3, 40, 80),
            cone(0.2, 2.0, 30, 64),
            flat_plate(1.0, 2.0, 8, 8),
        ] {
            let set = set_of(&mesh);
            let total: f64 = mesh
                .parts
                .iter()
                .flat_map(|(_, p)| p.iter().map(|q| q.area_m2))
                .sum();
            let a = set.vector_area_over_s();
            for v in a {
                assert!(v.abs() * mesh.reference.s_m2 < 1e-12 * total, "{a:?}");
            }
        }
    }

    #[test]
    fn newtonian_sphere_drag_is_one() {
        // Cp = 2 sin²δ on a sphere: C_D = 1 on πr² exactly in the limit; 31×31 facets within
        // 1 % (the Tudat check), 100×200 within 0.1 % (faceting error O(1/n²)).
        let newton = |s: f64| (2.0 * s * s, false);
        let shadow = |_s: f64| (0.0, false);
        for (nt, np, tol) in [(31usize, 31usize, 1e-2), (100, 200, 1e-3)] {
            let mesh = sphere(0.7, nt, np);
            let set = set_of(&mesh);
            for &(a, b) in &[(0.0f64, 0.0f64), (0.3, 0.2), (-1.0, 0.5)] {
                let r = set.integrate_group(0, velocity_direction_geometry(a, b), newton, shadow);
                let c = Coefficients::from_body(&r.sums, a, b);
                assert!(
                    (c.c_drag - 1.0).abs() < tol,
                    "{nt}x{np} α {a} β {b}: C_D {}",
                    c.c_drag
                );
                assert!(c.c_lift.abs() < tol && c.c_side.abs() < tol);
                // Every panel force passes through the centre: moments vanish to the
                // offset of the corner mean from the facet centre (< 0.1 of the drag tolerance).
                for m in r.sums.m {
                    assert!(m.abs() < 0.1 * tol, "moment {m}");
                }
            }
        }
    }

    #[test]
    fn moments_shift_by_the_lever_arm() {
        // C_M(r2) = C_M(r1) + (r1 - r2)_body × C_F, exact up to round-off (1e-13).
        let mut mesh = cone(0.25, 1.5, 20, 48);
        let v = velocity_direction_geometry(0.2, -0.1);
        let law = |s: f64| (1.9 * s * s, false);
        let lee = |s: f64| (-0.01 * (1.0 + s), false);
        let r1 = set_of(&mesh).integrate_group(0, v, law, lee);
        let shift = Vector3::new(0.7, -0.1, 0.3);
        mesh.reference.moment_ref_m += shift;
        let r2 = set_of(&mesh).integrate_group(0, v, law, lee);
        assert_eq!(r1.sums.f, r2.sums.f);
        // r1 - r2 in the geometry frame is -shift; in body axes P(-shift).
        let d_b = Vector3::new(shift.x, -shift.y, shift.z);
        let f = Vector3::from(r1.sums.f);
        let dm = d_b.cross(&f);
        let rf = &mesh.reference;
        let expect = [
            r1.sums.m[0] + dm.x / rf.b_m,
            r1.sums.m[1] + dm.y / rf.c_m,
            r1.sums.m[2] + dm.z / rf.b_m,
        ];
        for (got, want) in r2.sums.m.iter().zip(expect) {
            assert!((got - want).abs() < 1e-13, "{got} vs {want}");
        }
    }

    #[test]
    fn flat_plate_normal_force() {
        // Uniform Cp on each face: C_N = Cp_l - Cp_u exactly, C_L = C_N cos α, C_D = C_N sin α.
        let mesh = flat_plate(1.0, 1.0, 4, 3);
        let set = set_of(&mesh);
        let a = 10f64.to_radians();
        let v = velocity_direction_geometry(a, 0.0);
        let (cl_, cu_) = (0.10586, -0.03237);
        let lo = set.integrate_group(0, v, |_| (cl_, false), |_| (f64::NAN, false));
        let up = set.integrate_group(1, v, |_| (f64::NAN, false), |_| (cu_, false));
        let mut s = lo.sums;
        s.add(&up.sums);
        let c = Coefficients::from_body(&s, a, 0.0);
        let cn = cl_ - cu_;
        assert!((c.c_lift - cn * a.cos()).abs() < 1e-15);
        assert!((c.c_drag - cn * a.sin()).abs() < 1e-15);
        // Centre of pressure at mid-chord, 0.5 m aft of the leading edge: C_m = -C_N·0.5/c.
        assert!((c.c_pitch + 0.5 * cn).abs() < 1e-15);
    }

    #[cfg(feature = "rayon")]
    #[test]
    fn parallel_chunks_equal_serial_bits() {
        let mesh = sphere(1.0, 80, 160);
        let set = set_of(&mesh);
        let v = velocity_direction_geometry(0.3, 0.1);
        let law = |s: f64| (1.8 * s * s, false);
        let lee = |s: f64| (-0.03 * s, s < -0.9);
        let a = set.integrate_group(0, v, law, lee);
        for threads in [1, 2, 3] {
            let pool = rayon::ThreadPoolBuilder::new()
                .num_threads(threads)
                .build()
                .unwrap();
            let b = pool.install(|| set.integrate_group_par(0, v, law, lee));
            assert_eq!(a, b);
        }
    }
}
