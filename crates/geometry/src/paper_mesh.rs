//! The surfaces and structured patches of the paper's parametric vehicle (the Table 1 shape) and
//! its panel mesh: [`crate::Vehicle::mesh`] (a component vehicle is meshed by
//! [`crate::components`]).
//!
//! Construction: one global set of x stations (every Table 1 station, the engine lip and
//! trailing-edge chamfers, the end of the upper nose wedge, subdivided to the mesh spacing) and
//! one set of y stations (body sides, engine outer and inner wall faces, centre line) are shared by
//! every body patch, so neighbouring patches meet node to node: the body + engine is one closed,
//! consistently wound (outward) surface of genus one (the engine channel is a through passage).
//! Each wing and the tail is a closed body of its own. Corners where a surface ends at a point
//! (the nose edge, leading and trailing edges, the chamfer triangles) are collapsed grid nodes:
//! the triangles they make degenerate are dropped.
//!
//! The patches are welded and triangulated by [`crate::mesh`] (each quad split along its
//! (i, j)–(i+1, j+1) diagonal). Every quad of this construction is planar, so the split does not
//! change the shape. Panel normals come from the winding, outward.

use nalgebra::{Rotation3, Unit, Vector3};

use crate::config::Airfoil;
use crate::mesh::{
    COMPONENT_NAMES, Component, ComponentKind, ControlSurface, Deflections, Mesh, Patch, System,
    assemble, mesh_to_target, orient,
};
use crate::vehicle::{LiftingSurface, Vehicle};

const FOREBODY: usize = 0;
const UPPER: usize = 1;
const SIDES: usize = 2;
const LOWER: usize = 3;
const COWL: usize = 4;
const ENGINE_SIDES: usize = 5;
const ENGINE_INTERNAL: usize = 6;
const AFTERBODY: usize = 7;
const BASE: usize = 8;
const LEFT_WING: usize = 9;
const RIGHT_WING: usize = 10;
const TAIL: usize = 11;

fn components() -> Vec<Component> {
    use ComponentKind as K;
    use System::{Aerodynamic as A, Propulsion as P};
    let spec: [(System, ComponentKind, Option<ControlSurface>); 12] = [
        (A, K::Forebody, None),
        (A, K::Body, None),
        (A, K::Body, None),
        (A, K::Body, None),
        (A, K::Cowl, None),
        (A, K::Body, None),
        (P, K::EngineInternal, None),
        (P, K::Afterbody, None),
        (A, K::Base, None),
        (A, K::Wing, Some(ControlSurface::LeftWing)),
        (A, K::Wing, Some(ControlSurface::RightWing)),
        (A, K::Tail, Some(ControlSurface::Tail)),
    ];
    COMPONENT_NAMES
        .iter()
        .zip(spec)
        .map(|(name, (system, kind, control))| Component {
            name: (*name).to_string(),
            system,
            kind,
            control,
        })
        .collect()
}

/// Linear interpolation that returns the end points exactly (so shared edges weld bit for bit).
fn lerp(a: f64, b: f64, s: f64) -> f64 {
    if s <= 0.0 {
        a
    } else if s >= 1.0 {
        b
    } else {
        a + s * (b - a)
    }
}

/// `n` equal steps on [0, 1], end points exact.
fn unit_steps(n: usize) -> Vec<f64> {
    (0..=n)
        .map(|k| if k == n { 1.0 } else { k as f64 / n as f64 })
        .collect()
}

/// Subdivides sorted breakpoints; `single(a, b)` forces one interval.
fn subdivide(breaks: &[f64], h: f64, single: impl Fn(f64, f64) -> bool) -> Vec<f64> {
    let mut out = vec![breaks[0]];
    for w in breaks.windows(2) {
        let (a, b) = (w[0], w[1]);
        let n = if single(a, b) {
            1
        } else {
            (((b - a) / h).ceil() as usize).max(1)
        };
        for k in 1..n {
            out.push(a + (b - a) * k as f64 / n as f64);
        }
        out.push(b);
    }
    out
}

fn dedup_sorted(mut v: Vec<f64>, tol: f64) -> Vec<f64> {
    v.sort_by(f64::total_cmp);
    let mut out: Vec<f64> = Vec::with_capacity(v.len());
    for x in v {
        match out.last() {
            Some(&last) if (x - last).abs() <= tol => {}
            _ => out.push(x),
        }
    }
    out
}

struct Builder {
    patches: Vec<Patch>,
}

impl Builder {
    /// Adds a patch, reversing i if its mean area vector points against `hint`.
    fn add(
        &mut self,
        name: String,
        component: usize,
        ni: usize,
        nj: usize,
        points: Vec<Vector3<f64>>,
        hint: Vector3<f64>,
    ) {
        debug_assert_eq!(points.len(), ni * nj);
        let mut p = Patch {
            name,
            component,
            ni,
            nj,
            points,
            wetted: true,
            revolution: None,
        };
        orient(&mut p, hint);
        self.patches.push(p);
    }
}

/// Cross-section-area integration by Simpson's rule on each interval (exact for the piecewise
/// quadratic areas of this construction when `xs` holds every corner).
fn simpson(xs: &[f64], area: impl Fn(f64) -> f64) -> f64 {
    xs.windows(2)
        .map(|w| {
            let (a, b) = (w[0], w[1]);
            (b - a) / 6.0 * (area(a) + 4.0 * area(0.5 * (a + b)) + area(b))
        })
        .sum()
}

/// Nodes along the chord of a lifting surface.
fn chord_nodes(s: &LiftingSurface, h: f64) -> Vec<f64> {
    let n_half = ((0.5 * s.root_chord_m / h).ceil() as usize).max(match s.airfoil {
        Airfoil::Diamond => 1,
        Airfoil::Biconvex => 3,
    });
    let mut xi: Vec<f64> = (0..n_half)
        .map(|k| 0.5 * k as f64 / n_half as f64)
        .collect();
    xi.push(0.5);
    for k in 1..n_half {
        xi.push(0.5 + 0.5 * k as f64 / n_half as f64);
    }
    xi.push(1.0);
    xi
}

/// A lifting surface in local terms: chord along +x, span along `span_dir`, thickness along
/// `thick_dir`; `origin` is the root leading edge.
fn lifting_surface(
    b: &mut Builder,
    s: &LiftingSurface,
    comp: usize,
    origin: Vector3<f64>,
    span_dir: Vector3<f64>,
    thick_dir: Vector3<f64>,
    h: f64,
) -> f64 {
    let xi = chord_nodes(s, h);
    let n_span = ((s.span_m / h).ceil() as usize).max(1);
    let eta = unit_steps(n_span);
    let point = |x: f64, e: f64, side: f64| -> Vector3<f64> {
        let c = s.chord_m(e);
        origin
            + Vector3::x() * (s.le_offset_m(e) + x * c)
            + span_dir * (e * s.span_m)
            + thick_dir * (side * s.half_thickness(x) * c)
    };
    let name = COMPONENT_NAMES[comp];
    let (ni, nj) = (xi.len(), eta.len());
    for (side, label) in [(1.0, "upper"), (-1.0, "lower")] {
        let pts = eta
            .iter()
            .flat_map(|&e| xi.iter().map(move |&x| (x, e)))
            .map(|(x, e)| point(x, e, side))
            .collect();
        b.add(
            format!("{name}_{label}"),
            comp,
            ni,
            nj,
            pts,
            thick_dir * side,
        );
    }
    for (e, label, hint) in [(0.0, "root", -span_dir), (1.0, "tip", span_dir)] {
        let pts = [-1.0, 1.0]
            .iter()
            .flat_map(|&side| xi.iter().map(move |&x| (x, side)))
            .map(|(x, side)| point(x, e, side))
            .collect();
        b.add(format!("{name}_{label}"), comp, ni, 2, pts, hint);
    }
    // Volume: every spanwise section is the same polygon scaled by the chord.
    let unit_area: f64 = xi
        .windows(2)
        .map(|w| (w[1] - w[0]) * (s.half_thickness(w[0]) + s.half_thickness(w[1])))
        .sum();
    let (cr, ct) = (s.root_chord_m, s.tip_chord_m);
    unit_area * s.span_m * (cr * cr + cr * ct + ct * ct) / 3.0
}

fn rotate_patch(p: &mut Patch, pivot: Vector3<f64>, axis: Vector3<f64>, angle_rad: f64) {
    if angle_rad == 0.0 {
        return;
    }
    let r = Rotation3::from_axis_angle(&Unit::new_normalize(axis), angle_rad);
    for q in &mut p.points {
        *q = pivot + r * (*q - pivot);
    }
}

impl Vehicle {
    /// The panel mesh at these deflections, at the configured resolution.
    pub fn mesh(&self, d: &Deflections) -> Mesh {
        if let Some(set) = self.components() {
            return set.mesh(d, self.target_panels);
        }
        // Spacing: start from the wetted-area estimate and rescale towards the target count.
        let area_est = 2.0 * self.length_m * (self.width_m + self.h_upsurface_m - self.z_engine_m)
            + 4.0 * self.wing.area_m2()
            + 2.0 * self.tail.area_m2();
        mesh_to_target(self.target_panels, area_est, |h| {
            self.mesh_with_spacing(d, h)
        })
    }

    /// The panel mesh with node spacing `h_m` (about; every corner is a node).
    pub fn mesh_with_spacing(&self, d: &Deflections, h_m: f64) -> Mesh {
        if let Some(set) = self.components() {
            return set.mesh_with_spacing(d, h_m);
        }
        let l = self.length_m;
        let h = h_m.max(1e-4 * l);
        let tol = 1e-9 * l;
        let (xa, xb) = (self.x1_engine_m(), self.x2_engine_m());
        let lip = self.engine_lip_length_m();
        let (xa2, xb2) = (xa + lip, xb - lip);
        let ze = self.z_engine_m;
        let zci = self.cowl_inner_z_m();
        let y_out = 0.5 * self.w_engine_m;
        let y_in = y_out - self.wall_thickness_m;
        let half_w = 0.5 * self.width_m;
        let x_up = self.x_upper * l;
        let zl = |x: f64| self.lower_surface_z_m(x);
        let zu = |x: f64| self.upper_surface_z_m(x);

        let xbreaks = dedup_sorted(
            vec![
                0.0,
                self.x1_forebody_m(),
                self.x2_forebody_m(),
                self.x_nozzle_m(),
                xa,
                xa2,
                xb2,
                xb,
                x_up,
                l,
            ],
            tol,
        );
        let near = |a: f64, b: f64| (a - b).abs() <= tol;
        let is_chamfer =
            |a: f64, b: f64| (near(a, xa) && near(b, xa2)) || (near(a, xb2) && near(b, xb));
        let xs = subdivide(&xbreaks, h, is_chamfer);
        let ybreaks = vec![-half_w, -y_out, -y_in, 0.0, y_in, y_out, half_w];
        let is_strip = |a: f64, b: f64| {
            (near(a, -y_out) && near(b, -y_in)) || (near(a, y_in) && near(b, y_out))
        };
        let ys = subdivide(&ybreaks, h, is_strip);
        let height_max = xs.iter().map(|&x| zu(x) - zl(x)).fold(0.0, f64::max);
        let s_side = unit_steps(((height_max / h).ceil() as usize).max(1));
        let wall_max = xs
            .iter()
            .filter(|&&x| x >= xa - tol && x <= xb + tol)
            .map(|&x| zl(x) - ze)
            .fold(0.0, f64::max);
        let s_wall = unit_steps(((wall_max / h).ceil() as usize).max(1));

        let mut b = Builder {
            patches: Vec::new(),
        };
        let up = Vector3::z();
        let down = -Vector3::z();

        // Upper surface: one patch over the whole x-y grid.
        let pts = ys
            .iter()
            .flat_map(|&y| xs.iter().map(move |&x| (x, y)))
            .map(|(x, y)| Vector3::new(x, y, zu(x)))
            .collect();
        b.add("upper_surface".into(), UPPER, xs.len(), ys.len(), pts, up);

        // Lower surface: one patch per (x interval, y interval) zone between breakpoints.
        let idx = |v: &[f64], x: f64| v.iter().position(|&p| near(p, x)).unwrap_or(0);
        for wx in xbreaks.windows(2) {
            let (x0, x1) = (wx[0], wx[1]);
            let (i0, i1) = (idx(&xs, x0), idx(&xs, x1));
            let xm = 0.5 * (x0 + x1);
            let engine_x = xm > xa && xm < xb;
            for (iy, wy) in ybreaks.windows(2).enumerate() {
                let (y0, y1) = (wy[0], wy[1]);
                let (j0, j1) = (idx(&ys, y0), idx(&ys, y1));
                let ay = (0.5 * (y0 + y1)).abs();
                let channel = ay < y_in;
                let strip = ay > y_in && ay < y_out;
                let forward_or_lower = if xm < self.x2_forebody_m() {
                    FOREBODY
                } else {
                    LOWER
                };
                let aft_or_lower = if xm > self.x_nozzle_m() {
                    AFTERBODY
                } else {
                    LOWER
                };
                // (component, collapsed node) for the zone.
                let (comp, collapse) = if strip && engine_x {
                    if xm < xa2 {
                        // Lip chamfer: the node (x1, inner y) is covered; collapse it outward.
                        (
                            forward_or_lower,
                            Some((
                                x1,
                                if y0 > 0.0 { y0 } else { y1 },
                                if y0 > 0.0 { y1 } else { y0 },
                            )),
                        )
                    } else if xm > xb2 {
                        (
                            aft_or_lower,
                            Some((
                                x0,
                                if y0 > 0.0 { y0 } else { y1 },
                                if y0 > 0.0 { y1 } else { y0 },
                            )),
                        )
                    } else {
                        continue;
                    }
                } else if channel && engine_x {
                    (
                        if xm < self.x_nozzle_m() {
                            ENGINE_INTERNAL
                        } else {
                            AFTERBODY
                        },
                        None,
                    )
                } else if ay < y_out {
                    (if xm < xa { FOREBODY } else { aft_or_lower }, None)
                } else {
                    (forward_or_lower, None)
                };
                let (ni, nj) = (i1 - i0 + 1, j1 - j0 + 1);
                let mut pts = Vec::with_capacity(ni * nj);
                for &y in &ys[j0..=j1] {
                    for &x in &xs[i0..=i1] {
                        let yy = match collapse {
                            Some((xc, yc, yto)) if near(x, xc) && near(y, yc) => yto,
                            _ => y,
                        };
                        pts.push(Vector3::new(x, yy, zl(x)));
                    }
                }
                let name = format!("{}_x{}_y{}", COMPONENT_NAMES[comp], idx(&xbreaks, x0), iy);
                b.add(name, comp, ni, nj, pts, down);
            }
        }

        // Sides.
        for (sign, label) in [(-1.0, "port"), (1.0, "starboard")] {
            let pts = s_side
                .iter()
                .flat_map(|&s| xs.iter().map(move |&x| (x, s)))
                .map(|(x, s)| Vector3::new(x, sign * half_w, lerp(zl(x), zu(x), s)))
                .collect();
            b.add(
                format!("sides_{label}"),
                SIDES,
                xs.len(),
                s_side.len(),
                pts,
                Vector3::y() * sign,
            );
        }

        // Base.
        let pts = s_side
            .iter()
            .flat_map(|&s| ys.iter().map(move |&y| (y, s)))
            .map(|(y, s)| Vector3::new(l, y, lerp(zl(l), zu(l), s)))
            .collect();
        b.add(
            "base".into(),
            BASE,
            ys.len(),
            s_side.len(),
            pts,
            Vector3::x(),
        );

        // Engine.
        let x_eng: Vec<f64> = xs
            .iter()
            .copied()
            .filter(|&x| x >= xa - tol && x <= xb + tol)
            .collect();
        let x_out: Vec<f64> = xs
            .iter()
            .copied()
            .filter(|&x| x >= xa2 - tol && x <= xb2 + tol)
            .collect();
        let y_c: Vec<f64> = ys
            .iter()
            .copied()
            .filter(|&y| y >= -y_in - tol && y <= y_in + tol)
            .collect();
        let y_o: Vec<f64> = ys
            .iter()
            .copied()
            .filter(|&y| y >= -y_out - tol && y <= y_out + tol)
            .collect();
        let grid = |xv: &[f64], yv: &[f64], z: f64| -> Vec<Vector3<f64>> {
            yv.iter()
                .flat_map(|&y| xv.iter().map(move |&x| Vector3::new(x, y, z)))
                .collect()
        };
        b.add(
            "engine_internal_cowl".into(),
            ENGINE_INTERNAL,
            x_eng.len(),
            y_c.len(),
            grid(&x_eng, &y_c, zci),
            up,
        );
        b.add(
            "cowl_outer".into(),
            COWL,
            x_out.len(),
            y_o.len(),
            grid(&x_out, &y_o, ze),
            down,
        );
        for (sign, label) in [(-1.0, "port"), (1.0, "starboard")] {
            let inner = s_wall
                .iter()
                .flat_map(|&s| x_eng.iter().map(move |&x| (x, s)))
                .map(|(x, s)| Vector3::new(x, sign * y_in, lerp(zci, zl(x), s)))
                .collect();
            b.add(
                format!("engine_internal_wall_{label}"),
                ENGINE_INTERNAL,
                x_eng.len(),
                s_wall.len(),
                inner,
                -Vector3::y() * sign,
            );
            let outer = s_wall
                .iter()
                .flat_map(|&s| x_out.iter().map(move |&x| (x, s)))
                .map(|(x, s)| Vector3::new(x, sign * y_out, lerp(ze, zl(x), s)))
                .collect();
            b.add(
                format!("engine_sides_{label}"),
                ENGINE_SIDES,
                x_out.len(),
                s_wall.len(),
                outer,
                Vector3::y() * sign,
            );
        }
        // Chamfered lip (front) and trailing edge (rear): inner edge at x_inner, outer at x_outer.
        for (x_inner, x_outer, dir, label) in
            [(xa, xa2, -1.0, "lip"), (xb, xb2, 1.0, "trailing_edge")]
        {
            let mut bar = Vec::with_capacity(2 * y_o.len());
            for &y in &y_o {
                bar.push(Vector3::new(x_outer, y, ze));
            }
            for &y in &y_o {
                bar.push(Vector3::new(x_inner, y.clamp(-y_in, y_in), zci));
            }
            b.add(
                format!("cowl_{label}"),
                COWL,
                y_o.len(),
                2,
                bar,
                Vector3::new(dir, 0.0, -1.0),
            );
            for (sign, side) in [(-1.0, "port"), (1.0, "starboard")] {
                let mut pts = Vec::with_capacity(2 * s_wall.len());
                for &s in &s_wall {
                    pts.push(Vector3::new(
                        x_inner,
                        sign * y_in,
                        lerp(zci, zl(x_inner), s),
                    ));
                    pts.push(Vector3::new(
                        x_outer,
                        sign * y_out,
                        lerp(ze, zl(x_outer), s),
                    ));
                }
                b.add(
                    format!("engine_sides_{label}_{side}"),
                    ENGINE_SIDES,
                    2,
                    s_wall.len(),
                    pts,
                    Vector3::new(dir, sign, 0.0),
                );
            }
        }

        // Body + engine volume from cross-section areas.
        let mut vol_x: Vec<f64> = xs.clone();
        vol_x.extend_from_slice(&[xa, xa2, xb2, xb]);
        let vol_x = dedup_sorted(vol_x, 0.0);
        let t_c = self.cowl_thickness_m;
        let t_s = self.wall_thickness_m;
        let section = |x: f64| -> f64 {
            let mut a = self.width_m * (zu(x) - zl(x));
            if x >= xa && x <= xb {
                let f = if x < xa2 {
                    (x - xa) / lip
                } else if x > xb2 {
                    (xb - x) / lip
                } else {
                    1.0
                };
                // Chamfer planes: cowl thickness grows as f·t_c, wall width as f·t_s.
                a += 2.0 * (y_in + f * t_s) * (f * t_c) + 2.0 * (f * t_s) * (zl(x) - zci);
            }
            a
        };
        let mut volume = simpson(&vol_x, section);

        // Wings and tail.
        let w = &self.wing;
        for (comp, sign, angle) in [(LEFT_WING, -1.0, d.de1_rad), (RIGHT_WING, 1.0, d.de2_rad)] {
            let first = b.patches.len();
            let origin = Vector3::new(w.root_le_x_m, sign * w.root_station_m, w.chord_plane_m);
            volume += lifting_surface(
                &mut b,
                w,
                comp,
                origin,
                Vector3::y() * sign,
                Vector3::z(),
                h,
            );
            let pivot = Vector3::new(w.hinge_x_m, 0.0, w.chord_plane_m);
            for p in &mut b.patches[first..] {
                // Trailing edge down = rotation about +y by +δ (x aft, z up).
                rotate_patch(p, pivot, Vector3::y(), angle);
            }
        }
        let t = &self.tail;
        let first = b.patches.len();
        let origin = Vector3::new(t.root_le_x_m, t.chord_plane_m, t.root_station_m);
        volume += lifting_surface(&mut b, t, TAIL, origin, Vector3::z(), Vector3::y(), h);
        let pivot = Vector3::new(t.hinge_x_m, 0.0, 0.0);
        for p in &mut b.patches[first..] {
            // Trailing edge to port (−y) = rotation about +z by −δr.
            rotate_patch(p, pivot, Vector3::z(), -d.dr_rad);
        }

        let mut mesh = assemble(b.patches, components());
        mesh.section_volume_m3 = Some(volume);
        mesh
    }
}
