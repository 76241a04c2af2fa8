//! The validated vehicle: SI units, radians, positions in metres in the geometry frame.

use nalgebra::Vector3;

use crate::components::ComponentSet;
use crate::config::{Airfoil, VehicleConfig};
use crate::error::{Error, Problem, Result};

/// Aerodynamic reference quantities (Table 2) and the moment reference point.
#[derive(Clone, Debug, PartialEq)]
pub struct Reference {
    /// Reference area S (m²).
    pub s_m2: f64,
    /// Reference length c_A (m) (pitching moments).
    pub c_m: f64,
    /// Lateral reference length b_A (m) (rolling and yawing moments).
    pub b_m: f64,
    /// Moment reference point (centre of mass) in the geometry frame (m).
    pub moment_ref_m: Vector3<f64>,
}

/// Mass properties (Table 2), body axes x forward, y starboard, z down.
#[derive(Clone, Debug, PartialEq)]
pub struct MassProperties {
    /// Mass (kg).
    pub mass_kg: f64,
    /// I_x (kg m²).
    pub ix_kg_m2: f64,
    /// I_y (kg m²).
    pub iy_kg_m2: f64,
    /// I_z (kg m²).
    pub iz_kg_m2: f64,
    /// I_xz (kg m²); J = [[Ix, 0, −Ixz], [0, Iy, 0], [−Ixz, 0, Iz]].
    pub ixz_kg_m2: f64,
}

/// A trapezoidal lifting surface (one wing or the tail), validated, SI and radians.
#[derive(Clone, Debug, PartialEq)]
pub struct LiftingSurface {
    /// Root chord (m).
    pub root_chord_m: f64,
    /// Tip chord (m).
    pub tip_chord_m: f64,
    /// Span (wing: root to tip along y; tail: height along z) (m).
    pub span_m: f64,
    /// Leading-edge sweep (rad).
    pub sweep_le_rad: f64,
    /// Thickness ratio t/c.
    pub thickness_ratio: f64,
    /// Airfoil.
    pub airfoil: Airfoil,
    /// x of the root leading edge (m).
    pub root_le_x_m: f64,
    /// Wing: |y| of the root face; tail: z of the root face (m).
    pub root_station_m: f64,
    /// Wing: z of the chord plane; tail: y of the chord plane (0) (m).
    pub chord_plane_m: f64,
    /// x of the hinge line (m) (wing: parallel to y through z = chord plane; tail: parallel to z
    /// through y = 0).
    pub hinge_x_m: f64,
}

impl LiftingSurface {
    /// Planform area of one surface (m²).
    pub fn area_m2(&self) -> f64 {
        0.5 * (self.root_chord_m + self.tip_chord_m) * self.span_m
    }

    /// Chord at spanwise fraction `eta` ∈ [0, 1] (m).
    pub fn chord_m(&self, eta: f64) -> f64 {
        self.root_chord_m + (self.tip_chord_m - self.root_chord_m) * eta
    }

    /// Leading-edge x offset from the root leading edge at spanwise fraction `eta` (m).
    pub fn le_offset_m(&self, eta: f64) -> f64 {
        eta * self.span_m * self.sweep_le_rad.tan()
    }

    /// Half thickness over chord at chord fraction `xi` ∈ [0, 1] (0 at both edges).
    pub fn half_thickness(&self, xi: f64) -> f64 {
        let t = self.thickness_ratio;
        match self.airfoil {
            Airfoil::Diamond => t * xi.min(1.0 - xi),
            Airfoil::Biconvex => 2.0 * t * xi * (1.0 - xi),
        }
        .max(0.0)
    }

    /// Mean aerodynamic chord of the trapezoid (m).
    pub fn mac_m(&self) -> f64 {
        let (cr, ct) = (self.root_chord_m, self.tip_chord_m);
        2.0 / 3.0 * (cr * cr + cr * ct + ct * ct) / (cr + ct)
    }
}

/// The validated vehicle (parse, don't validate: only [`Vehicle::try_from`] builds one).
///
/// SI and radians; positions in the geometry frame (x aft, y starboard, z up, nose tip at the
/// origin). Table 1 fractions are available both as fractions (`x1_engine()`) and as positions
/// (`x1_engine_m()`).
#[derive(Clone, Debug, PartialEq)]
pub struct Vehicle {
    pub(crate) config: VehicleConfig,
    pub(crate) length_m: f64,
    pub(crate) width_m: f64,
    pub(crate) h_upsurface_m: f64,
    pub(crate) w_engine_m: f64,
    pub(crate) z_engine_m: f64,
    pub(crate) delta1_rad: f64,
    pub(crate) delta2_rad: f64,
    pub(crate) delta_nozzle_rad: f64,
    pub(crate) x1_forebody: f64,
    pub(crate) x2_forebody: f64,
    pub(crate) x_nozzle: f64,
    pub(crate) x1_engine: f64,
    pub(crate) x2_engine: f64,
    pub(crate) x_upper: f64,
    pub(crate) cowl_thickness_m: f64,
    pub(crate) wall_thickness_m: f64,
    pub(crate) lip_angle_rad: f64,
    pub(crate) nose_radius_m: f64,
    pub(crate) wing: LiftingSurface,
    pub(crate) tail: LiftingSurface,
    pub(crate) mass: MassProperties,
    pub(crate) reference: Reference,
    pub(crate) target_panels: usize,
    pub(crate) components: Option<ComponentSet>,
}

impl Default for Vehicle {
    /// The paper's vehicle (Tables 1–2 and the documented open choices).
    fn default() -> Self {
        // The default configuration is valid (tested); failing here is a bug, not bad input.
        Vehicle::try_from(VehicleConfig::default())
            .expect("the default vehicle configuration is valid")
    }
}

/// Lower-surface z at x for the given Table 1 values (piecewise linear).
#[allow(clippy::too_many_arguments)]
fn lower_z(x: f64, l: f64, d1: f64, d2: f64, dn: f64, x1f: f64, x2f: f64, xn: f64) -> f64 {
    let (a, b, c) = (x1f * l, x2f * l, xn * l);
    let z1 = -a * d1.tan();
    let z2 = z1 - (b - a) * d2.tan();
    if x <= a {
        -x * d1.tan()
    } else if x <= b {
        z1 - (x - a) * d2.tan()
    } else if x <= c {
        z2
    } else {
        z2 + (x - c) * dn.tan()
    }
}

struct Checker {
    problems: Vec<Problem>,
}

impl Checker {
    fn push(&mut self, field: &str, value: impl std::fmt::Display, allowed: impl Into<String>) {
        self.problems.push(Problem {
            field: field.to_string(),
            value: value.to_string(),
            allowed: allowed.into(),
        });
    }

    /// lo < v <= hi (open below when `lo_open`), NaN fails. Returns whether it passed.
    fn range(
        &mut self,
        field: &str,
        v: f64,
        lo: f64,
        hi: f64,
        lo_open: bool,
        hi_open: bool,
    ) -> bool {
        let ok_lo = if lo_open { v > lo } else { v >= lo };
        let ok_hi = if hi_open { v < hi } else { v <= hi };
        if v.is_finite() && ok_lo && ok_hi {
            true
        } else {
            let (a, b) = (
                if lo_open { "(" } else { "[" },
                if hi_open { ")" } else { "]" },
            );
            self.push(
                field,
                crate::bounds::readable(v),
                format!("a finite number in {a}{lo}, {hi}{b}"),
            );
            false
        }
    }
}

impl TryFrom<VehicleConfig> for Vehicle {
    type Error = Error;

    /// Validates every field and every cross-field rule, collecting all problems.
    fn try_from(c: VehicleConfig) -> Result<Vehicle> {
        if !c.components.is_empty() {
            return Vehicle::from_components(c);
        }
        let mut k = Checker {
            problems: Vec::new(),
        };
        let v = "vehicle.";
        let f = |s: &str| format!("{v}{s}");
        // Single fields.
        let l_ok = k.range(&f("l_body_m"), c.l_body_m, 0.0, 100.0, true, false);
        let l = if l_ok { c.l_body_m } else { 1.0 };
        let w_ok = k.range(&f("w_body_m"), c.w_body_m, 0.0, l, true, false);
        k.range(&f("h_upsurface_m"), c.h_upsurface_m, 0.0, l, true, false);
        if w_ok {
            k.range(&f("w_engine_m"), c.w_engine_m, 0.0, c.w_body_m, true, true);
        } else {
            k.range(&f("w_engine_m"), c.w_engine_m, 0.0, l, true, true);
        }
        k.range(&f("y_engine_m"), c.y_engine_m, -l, 0.0, false, true);
        k.range(
            &f("delta1_forebody_deg"),
            c.delta1_forebody_deg,
            0.0,
            30.0,
            true,
            false,
        );
        k.range(
            &f("delta2_forebody_deg"),
            c.delta2_forebody_deg,
            0.0,
            45.0,
            false,
            false,
        );
        k.range(
            &f("delta_outernozzle_deg"),
            c.delta_outernozzle_deg,
            0.0,
            45.0,
            false,
            false,
        );
        let fr = [
            ("x1_forebody", c.x1_forebody),
            ("x2_forebody", c.x2_forebody),
            ("x_nozzle", c.x_nozzle),
            ("x1_engine", c.x1_engine),
            ("x_upper", c.x_upper),
        ];
        let mut fractions_ok = true;
        for (name, val) in fr {
            fractions_ok &= k.range(&f(name), val, 0.0, 1.0, true, true);
        }
        fractions_ok &= k.range(&f("x2_engine"), c.x2_engine, 0.0, 1.0, true, false);
        let x_upper_ok = c.x_upper.is_finite() && c.x_upper > 0.0 && c.x_upper <= 1.0;
        if !x_upper_ok {
            fractions_ok = false;
        }
        let tc_ok = k.range(
            &f("cowl_thickness_m"),
            c.cowl_thickness_m,
            0.001,
            0.1 * l,
            false,
            false,
        );
        let tw_ok = if c.w_engine_m.is_finite() && c.w_engine_m > 0.0 {
            k.range(
                &f("engine_wall_thickness_m"),
                c.engine_wall_thickness_m,
                0.001,
                0.25 * c.w_engine_m,
                false,
                false,
            )
        } else {
            k.range(
                &f("engine_wall_thickness_m"),
                c.engine_wall_thickness_m,
                0.001,
                0.1 * l,
                false,
                false,
            )
        };
        let lip_ok = k.range(
            &f("engine_lip_angle_deg"),
            c.engine_lip_angle_deg,
            2.0,
            80.0,
            false,
            false,
        );
        let [r0, r1] = crate::bounds::NOSE_RADIUS_M;
        k.range(&f("nose_radius_m"), c.nose_radius_m, r0, r1, false, false);

        // Cross-field: ordering of the Table 1 stations.
        if fractions_ok {
            if !(c.x1_forebody < c.x2_forebody && c.x2_forebody < c.x_nozzle) {
                k.push(
                    &f("x2_forebody"),
                    format!(
                        "x1_forebody {} / x2_forebody {} / x_nozzle {}",
                        c.x1_forebody, c.x2_forebody, c.x_nozzle
                    ),
                    "x1_forebody < x2_forebody < x_nozzle",
                );
                fractions_ok = false;
            }
            if c.x1_engine >= c.x2_engine {
                k.push(
                    &f("x2_engine"),
                    format!("x1_engine {} / x2_engine {}", c.x1_engine, c.x2_engine),
                    "x1_engine < x2_engine <= 1",
                );
                fractions_ok = false;
            }
        }
        let angles_ok = k.problems.iter().all(|p| !p.field.contains("_deg"));
        let all_body_ok = k.problems.is_empty();
        let d1 = c.delta1_forebody_deg.to_radians();
        let d2 = c.delta2_forebody_deg.to_radians();
        let dn = c.delta_outernozzle_deg.to_radians();
        let zl = |x: f64| lower_z(x, l, d1, d2, dn, c.x1_forebody, c.x2_forebody, c.x_nozzle);
        let zu = |x: f64| c.h_upsurface_m * (x / (c.x_upper * l)).min(1.0);
        let lip_len = if lip_ok && tc_ok && tw_ok {
            c.cowl_thickness_m.max(c.engine_wall_thickness_m)
                / c.engine_lip_angle_deg.to_radians().tan()
        } else {
            0.0
        };
        if all_body_ok && angles_ok && fractions_ok {
            // The lower surface must stay below the upper surface (it must not cross itself).
            let stations = [c.x1_forebody, c.x2_forebody, c.x_nozzle, c.x_upper, 1.0];
            for s in stations {
                let x = s * l;
                if zu(x) - zl(x) < 1e-3 * l {
                    k.push(
                        &f("delta_outernozzle_deg"),
                        format!("lower surface z {:.4} m vs upper z {:.4} m at x = {:.4} m", zl(x), zu(x), x),
                        "a lower surface at least 0.001 L below the upper surface everywhere behind the nose",
                    );
                    break;
                }
            }
            // Engine bottom below the lower surface with a channel left above the cowl.
            let (xa, xb) = (c.x1_engine * l, c.x2_engine * l);
            let mut zmin = zl(xa).min(zl(xb));
            for s in [c.x1_forebody, c.x2_forebody, c.x_nozzle] {
                let x = s * l;
                if x > xa && x < xb {
                    zmin = zmin.min(zl(x));
                }
            }
            let need = c.y_engine_m + c.cowl_thickness_m + 1e-3 * l;
            if zmin <= need {
                k.push(
                    &f("y_engine_m"),
                    c.y_engine_m,
                    format!(
                        "an engine bottom below the lower surface (lowest {zmin:.4} m over the engine) by more than the cowl thickness plus 0.001 L"
                    ),
                );
            }
            // The engine's chamfered edges need room and must not straddle a surface corner.
            if lip_len > 0.0 {
                if xb - xa <= 2.0 * lip_len + 1e-3 * l {
                    k.push(
                        &f("x2_engine"),
                        format!("engine length {:.4} m, lip chamfer {:.4} m", xb - xa, lip_len),
                        "an engine longer than twice the lip chamfer length (thickness / tan(lip angle))",
                    );
                }
                let corners = [
                    ("x1_forebody", c.x1_forebody),
                    ("x2_forebody", c.x2_forebody),
                    ("x_nozzle", c.x_nozzle),
                    ("x_upper", c.x_upper),
                ];
                for (name, s) in corners {
                    let x = s * l;
                    let tol = 1e-6 * l;
                    let inside = |a: f64, b: f64| x > a - tol && x < b + tol;
                    if inside(xa, xa + lip_len) || inside(xb - lip_len, xb) {
                        k.push(
                            &f(name),
                            format!("{s} (x = {x:.4} m)"),
                            format!(
                                "a station outside the engine lip and trailing-edge chamfers [{:.4}, {:.4}] and [{:.4}, {:.4}] m",
                                xa, xa + lip_len, xb - lip_len, xb
                            ),
                        );
                    }
                }
            }
        }

        // Wings.
        let wc = &c.wing;
        let w = "vehicle.wing.";
        let g = |s: &str| format!("{w}{s}");
        let mut wing_ok = true;
        wing_ok &= k.range(&g("root_chord_m"), wc.root_chord_m, 0.0, l, true, false);
        wing_ok &= k.range(&g("tip_chord_m"), wc.tip_chord_m, 0.0, l, true, false);
        wing_ok &= k.range(&g("span_m"), wc.span_m, 0.0, 10.0 * l, true, false);
        wing_ok &= k.range(
            &g("sweep_le_deg"),
            wc.sweep_le_deg,
            -60.0,
            75.0,
            false,
            false,
        );
        wing_ok &= k.range(
            &g("thickness_ratio"),
            wc.thickness_ratio,
            0.005,
            0.2,
            false,
            false,
        );
        wing_ok &= k.range(&g("root_le_x_m"), wc.root_le_x_m, 0.0, l, false, false);
        wing_ok &= k.range(&g("root_z_m"), wc.root_z_m, -l, l, false, false);
        wing_ok &= k.range(
            &g("root_gap_m"),
            wc.root_gap_m,
            0.0005,
            0.1 * l,
            false,
            false,
        );
        wing_ok &= k.range(
            &g("hinge_chord_fraction"),
            wc.hinge_chord_fraction,
            0.0,
            1.0,
            false,
            false,
        );
        if wing_ok && wc.root_le_x_m + wc.root_chord_m > l {
            k.push(
                &g("root_le_x_m"),
                wc.root_le_x_m,
                format!("a root chord on the body: root_le_x_m + root_chord_m <= l_body_m ({l})"),
            );
        } else if wing_ok && all_body_ok && angles_ok && fractions_ok {
            let half_t = 0.5 * wc.thickness_ratio * wc.root_chord_m;
            let (xa, xb) = (wc.root_le_x_m, wc.root_le_x_m + wc.root_chord_m);
            let mut xs = vec![xa, xb];
            for s in [c.x1_forebody, c.x2_forebody, c.x_nozzle, c.x_upper] {
                if s * l > xa && s * l < xb {
                    xs.push(s * l);
                }
            }
            let fits = xs
                .iter()
                .all(|&x| zl(x) < wc.root_z_m - half_t && wc.root_z_m + half_t < zu(x));
            if !fits {
                k.push(
                    &g("root_z_m"),
                    wc.root_z_m,
                    "a wing root section (chord plane ± half thickness) between the lower and upper surfaces along the root chord",
                );
            }
        }

        // Tail.
        let tcfg = &c.tail;
        let t = "vehicle.tail.";
        let h = |s: &str| format!("{t}{s}");
        let mut tail_ok = true;
        tail_ok &= k.range(&h("root_chord_m"), tcfg.root_chord_m, 0.0, l, true, false);
        tail_ok &= k.range(&h("tip_chord_m"), tcfg.tip_chord_m, 0.0, l, true, false);
        tail_ok &= k.range(&h("height_m"), tcfg.height_m, 0.0, 10.0 * l, true, false);
        tail_ok &= k.range(
            &h("sweep_le_deg"),
            tcfg.sweep_le_deg,
            -60.0,
            75.0,
            false,
            false,
        );
        tail_ok &= k.range(
            &h("thickness_ratio"),
            tcfg.thickness_ratio,
            0.005,
            0.2,
            false,
            false,
        );
        tail_ok &= k.range(&h("root_le_x_m"), tcfg.root_le_x_m, 0.0, l, false, false);
        tail_ok &= k.range(
            &h("root_gap_m"),
            tcfg.root_gap_m,
            0.0005,
            0.1 * l,
            false,
            false,
        );
        tail_ok &= k.range(
            &h("hinge_chord_fraction"),
            tcfg.hinge_chord_fraction,
            0.0,
            1.0,
            false,
            false,
        );
        if tail_ok && x_upper_ok {
            let xa = tcfg.root_le_x_m;
            if xa < c.x_upper * l || xa + tcfg.root_chord_m > l {
                k.push(
                    &h("root_le_x_m"),
                    xa,
                    format!(
                        "a tail root on the flat upper surface: x_upper * l_body_m ({:.4}) <= root_le_x_m and root_le_x_m + root_chord_m <= l_body_m ({l})",
                        c.x_upper * l
                    ),
                );
            }
        }

        // Mass and inertia.
        let m = &c.mass;
        let mm = "vehicle.mass.";
        let n = |s: &str| format!("{mm}{s}");
        k.range(&n("mass_kg"), m.mass_kg, 0.0, 1e6, true, false);
        let mut inertia_ok = true;
        inertia_ok &= k.range(&n("ix_kg_m2"), m.ix_kg_m2, 0.0, 1e12, true, false);
        inertia_ok &= k.range(&n("iy_kg_m2"), m.iy_kg_m2, 0.0, 1e12, true, false);
        inertia_ok &= k.range(&n("iz_kg_m2"), m.iz_kg_m2, 0.0, 1e12, true, false);
        inertia_ok &= k.range(&n("ixz_kg_m2"), m.ixz_kg_m2, -1e12, 1e12, false, false);
        if inertia_ok && !m.accept_nonphysical_inertia {
            let (ix, iy, iz, ixz) = (m.ix_kg_m2, m.iy_kg_m2, m.iz_kg_m2, m.ixz_kg_m2);
            let gamma = ix * iz - ixz * ixz;
            if gamma <= 0.0 {
                k.push(
                    &n("ixz_kg_m2"),
                    ixz,
                    format!(
                        "|ixz_kg_m2| < sqrt(ix_kg_m2 * iz_kg_m2) = {:.4} (positive-definite inertia); set vehicle.mass.accept_nonphysical_inertia = true to use it anyway (Table 2 prints 430)",
                        (ix * iz).sqrt()
                    ),
                );
            } else {
                // Triangle inequalities on the principal moments of the x-z block and I_y.
                let mean = 0.5 * (ix + iz);
                let rad = (0.25 * (ix - iz).powi(2) + ixz * ixz).sqrt();
                let (p1, p2, p3) = (mean - rad, mean + rad, iy);
                if p1 + p2 < p3 || p1 + p3 < p2 || p2 + p3 < p1 {
                    k.push(
                        &n("iy_kg_m2"),
                        format!("principal moments {p1:.4}, {iy:.4}, {p2:.4}"),
                        "principal moments satisfying the triangle inequalities (or accept_nonphysical_inertia = true)",
                    );
                }
            }
        }

        // Reference.
        let r = &c.reference;
        let rr = "vehicle.reference.";
        let q = |s: &str| format!("{rr}{s}");
        use crate::bounds::{REF_AREA_M2, REF_LENGTH_M};
        let [a0, a1] = REF_AREA_M2;
        let [l0, l1] = REF_LENGTH_M;
        k.range(&q("s_m2"), r.s_m2, a0, a1, false, false);
        k.range(&q("c_m"), r.c_m, l0, l1, false, false);
        k.range(&q("b_m"), r.b_m, l0, l1, false, false);
        for (i, comp) in r.moment_ref_m.iter().enumerate() {
            k.range(
                &format!("{rr}moment_ref_m[{i}]"),
                *comp,
                -10.0 * l,
                10.0 * l,
                false,
                false,
            );
        }

        // Mesh.
        if !(200..=2_000_000).contains(&c.mesh.target_panels) {
            k.push(
                "vehicle.mesh.target_panels",
                c.mesh.target_panels,
                "an integer in [200, 2000000]",
            );
        }

        if !k.problems.is_empty() {
            return Err(Error::Invalid(k.problems));
        }

        let wing = LiftingSurface {
            root_chord_m: wc.root_chord_m,
            tip_chord_m: wc.tip_chord_m,
            span_m: wc.span_m,
            sweep_le_rad: wc.sweep_le_deg.to_radians(),
            thickness_ratio: wc.thickness_ratio,
            airfoil: wc.airfoil,
            root_le_x_m: wc.root_le_x_m,
            root_station_m: 0.5 * c.w_body_m + wc.root_gap_m,
            chord_plane_m: wc.root_z_m,
            hinge_x_m: wc.root_le_x_m + wc.hinge_chord_fraction * wc.root_chord_m,
        };
        let tail = LiftingSurface {
            root_chord_m: tcfg.root_chord_m,
            tip_chord_m: tcfg.tip_chord_m,
            span_m: tcfg.height_m,
            sweep_le_rad: tcfg.sweep_le_deg.to_radians(),
            thickness_ratio: tcfg.thickness_ratio,
            airfoil: tcfg.airfoil,
            root_le_x_m: tcfg.root_le_x_m,
            root_station_m: c.h_upsurface_m + tcfg.root_gap_m,
            chord_plane_m: 0.0,
            hinge_x_m: tcfg.root_le_x_m + tcfg.hinge_chord_fraction * tcfg.root_chord_m,
        };
        Ok(Vehicle {
            length_m: c.l_body_m,
            width_m: c.w_body_m,
            h_upsurface_m: c.h_upsurface_m,
            w_engine_m: c.w_engine_m,
            z_engine_m: c.y_engine_m,
            delta1_rad: d1,
            delta2_rad: d2,
            delta_nozzle_rad: dn,
            x1_forebody: c.x1_forebody,
            x2_forebody: c.x2_forebody,
            x_nozzle: c.x_nozzle,
            x1_engine: c.x1_engine,
            x2_engine: c.x2_engine,
            x_upper: c.x_upper,
            cowl_thickness_m: c.cowl_thickness_m,
            wall_thickness_m: c.engine_wall_thickness_m,
            lip_angle_rad: c.engine_lip_angle_deg.to_radians(),
            nose_radius_m: c.nose_radius_m,
            wing,
            tail,
            mass: MassProperties {
                mass_kg: m.mass_kg,
                ix_kg_m2: m.ix_kg_m2,
                iy_kg_m2: m.iy_kg_m2,
                iz_kg_m2: m.iz_kg_m2,
                ixz_kg_m2: m.ixz_kg_m2,
            },
            reference: Reference {
                s_m2: r.s_m2,
                c_m: r.c_m,
                b_m: r.b_m,
                moment_ref_m: Vector3::new(r.moment_ref_m[0], r.moment_ref_m[1], r.moment_ref_m[2]),
            },
            target_panels: c.mesh.target_panels,
            components: None,
            config: c,
        })
    }
}

/// Keys of `[vehicle]` that a component vehicle uses besides `components`.
const COMPONENT_VEHICLE_KEYS: [&str; 5] =
    ["mass", "reference", "mesh", "nose_radius_m", "components"];

impl Vehicle {
    /// A vehicle from `[[vehicle.components]]`: validates the components, mass, reference and
    /// mesh; the paper's body keys must keep their defaults (they would be silently unused).
    fn from_components(c: VehicleConfig) -> Result<Vehicle> {
        let mut problems = Vec::new();
        // Paper keys that were set: compare with the default as TOML tables.
        let base = VehicleConfig {
            mass: c.mass.clone(),
            reference: c.reference.clone(),
            mesh: c.mesh.clone(),
            nose_radius_m: c.nose_radius_m,
            components: Vec::new(),
            ..VehicleConfig::default()
        };
        let as_table =
            |v: &VehicleConfig| -> toml::Table { toml::Table::try_from(v).unwrap_or_default() };
        let (mine, dflt) = (as_table(&c), as_table(&base));
        for (key, value) in &mine {
            if COMPONENT_VEHICLE_KEYS.contains(&key.as_str()) {
                continue;
            }
            if dflt.get(key) != Some(value) {
                problems.push(Problem {
                    field: format!("vehicle.{key}"),
                    value: value.to_string(),
                    allowed: "left out: a vehicle with [[vehicle.components]] does not use the paper vehicle's body, engine, wing and tail keys".into(),
                });
            }
        }
        let set = ComponentSet::validate(&c.components, &mut problems);
        // Mass, reference (the moment reference anywhere within 10 km) and mesh: the paper's
        // rules on a copy with the default body.
        let mut check = base.clone();
        check.reference.moment_ref_m = crate::config::ReferenceConfig::default().moment_ref_m;
        match Vehicle::try_from(check) {
            Ok(_) => {}
            Err(Error::Invalid(p)) => problems.extend(p),
            Err(e) => return Err(e),
        }
        for (i, v) in c.reference.moment_ref_m.iter().enumerate() {
            if !(v.is_finite() && v.abs() <= 1e4) {
                problems.push(Problem {
                    field: format!("vehicle.reference.moment_ref_m[{i}]"),
                    value: v.to_string(),
                    allowed: "a finite number in [-10000, 10000]".into(),
                });
            }
        }
        let (Some(set), true) = (set, problems.is_empty()) else {
            return Err(Error::Invalid(problems));
        };
        let mut v = Vehicle::try_from(base)?;
        let r = &c.reference;
        v.reference.moment_ref_m =
            Vector3::new(r.moment_ref_m[0], r.moment_ref_m[1], r.moment_ref_m[2]);
        v.components = Some(set);
        v.config = c;
        Ok(v)
    }

    /// The components of a component vehicle (`None` for the paper's vehicle).
    pub fn components(&self) -> Option<&ComponentSet> {
        self.components.as_ref()
    }

    /// Whether the vehicle has the scramjet (the paper's vehicle does; component vehicles have
    /// aero only).
    pub fn has_engine(&self) -> bool {
        self.components.is_none()
    }
}

impl Vehicle {
    /// Parses a TOML document's `[vehicle]` section and validates it.
    pub fn from_toml_str(text: &str) -> Result<Vehicle> {
        Vehicle::try_from(VehicleConfig::from_toml_str(text)?)
    }

    /// The raw configuration this vehicle was built from.
    pub fn config(&self) -> &VehicleConfig {
        &self.config
    }

    /// The same vehicle with another mesh resolution (approximate triangle count; clamped to the
    /// allowed [200, 2 000 000]).
    pub fn with_target_panels(&self, target_panels: usize) -> Vehicle {
        let mut v = self.clone();
        v.target_panels = target_panels.clamp(200, 2_000_000);
        v.config.mesh.target_panels = v.target_panels;
        v
    }

    /// Reference area, lengths and moment reference point.
    pub fn reference(&self) -> &Reference {
        &self.reference
    }

    /// Mass properties.
    pub fn mass(&self) -> &MassProperties {
        &self.mass
    }

    /// L_body (m); for a component vehicle its longest body of revolution (the fuselage).
    pub fn length_m(&self) -> f64 {
        self.components()
            .map_or(self.length_m, |set| set.body_length_m())
    }
    /// W_body (m).
    pub fn width_m(&self) -> f64 {
        self.width_m
    }
    /// H_upsurface: z of the flat upper surface (m).
    pub fn h_upsurface_m(&self) -> f64 {
        self.h_upsurface_m
    }
    /// W_engine: outer engine width (m).
    pub fn w_engine_m(&self) -> f64 {
        self.w_engine_m
    }
    /// y_engine: z of the engine bottom (cowl outer face) (m).
    pub fn y_engine_m(&self) -> f64 {
        self.z_engine_m
    }
    /// delta1_forebody: ramp 1 inclination (rad).
    pub fn delta1_forebody_rad(&self) -> f64 {
        self.delta1_rad
    }
    /// delta2_forebody: ramp 2 absolute inclination (rad).
    pub fn delta2_forebody_rad(&self) -> f64 {
        self.delta2_rad
    }
    /// delta_outernozzle: afterbody ramp inclination from the x axis (rad).
    pub fn delta_outernozzle_rad(&self) -> f64 {
        self.delta_nozzle_rad
    }
    /// x1_forebody (fraction of L).
    pub fn x1_forebody(&self) -> f64 {
        self.x1_forebody
    }
    /// x1_forebody · L (m).
    pub fn x1_forebody_m(&self) -> f64 {
        self.x1_forebody * self.length_m
    }
    /// x2_forebody (fraction of L).
    pub fn x2_forebody(&self) -> f64 {
        self.x2_forebody
    }
    /// x2_forebody · L (m).
    pub fn x2_forebody_m(&self) -> f64 {
        self.x2_forebody * self.length_m
    }
    /// x_nozzle (fraction of L).
    pub fn x_nozzle(&self) -> f64 {
        self.x_nozzle
    }
    /// x_nozzle · L (m).
    pub fn x_nozzle_m(&self) -> f64 {
        self.x_nozzle * self.length_m
    }
    /// x1_engine (fraction of L): cowl lip.
    pub fn x1_engine(&self) -> f64 {
        self.x1_engine
    }
    /// x1_engine · L (m).
    pub fn x1_engine_m(&self) -> f64 {
        self.x1_engine * self.length_m
    }
    /// x2_engine (fraction of L): cowl end.
    pub fn x2_engine(&self) -> f64 {
        self.x2_engine
    }
    /// x2_engine · L (m).
    pub fn x2_engine_m(&self) -> f64 {
        self.x2_engine * self.length_m
    }
    /// End of the upper-surface nose wedge (fraction of L).
    pub fn x_upper(&self) -> f64 {
        self.x_upper
    }
    /// Cowl thickness (m).
    pub fn cowl_thickness_m(&self) -> f64 {
        self.cowl_thickness_m
    }
    /// Engine side-wall thickness (m).
    pub fn engine_wall_thickness_m(&self) -> f64 {
        self.wall_thickness_m
    }
    /// Chamfer angle of the engine lips and trailing edges (rad).
    pub fn engine_lip_angle_rad(&self) -> f64 {
        self.lip_angle_rad
    }
    /// Length of the lip chamfer along x (m): max(cowl, wall thickness) / tan(lip angle).
    pub fn engine_lip_length_m(&self) -> f64 {
        self.cowl_thickness_m.max(self.wall_thickness_m) / self.lip_angle_rad.tan()
    }
    /// z of the cowl inner face (the engine channel floor) (m).
    pub fn cowl_inner_z_m(&self) -> f64 {
        self.z_engine_m + self.cowl_thickness_m
    }
    /// Inner width of the engine channel (between the side-wall inner faces) (m).
    pub fn channel_width_m(&self) -> f64 {
        self.w_engine_m - 2.0 * self.wall_thickness_m
    }
    /// Nose radius for heating correlations (m).
    pub fn nose_radius_m(&self) -> f64 {
        self.nose_radius_m
    }
    /// The starboard wing (the port wing is its mirror image in y).
    pub fn wing(&self) -> &LiftingSurface {
        &self.wing
    }
    /// The vertical tail (span = height along z).
    pub fn tail(&self) -> &LiftingSurface {
        &self.tail
    }
    /// Mesh resolution: approximate number of triangles.
    pub fn target_panels(&self) -> usize {
        self.target_panels
    }

    /// z of the body lower surface at x (m) (ramp 1, ramp 2, flat engine ceiling, afterbody
    /// ramp; piecewise linear; x outside [0, L] is clamped).
    pub fn lower_surface_z_m(&self, x_m: f64) -> f64 {
        let x = x_m.clamp(0.0, self.length_m);
        lower_z(
            x,
            self.length_m,
            self.delta1_rad,
            self.delta2_rad,
            self.delta_nozzle_rad,
            self.x1_forebody,
            self.x2_forebody,
            self.x_nozzle,
        )
    }

    /// z of the body upper surface at x (m) (nose wedge to `x_upper`, then flat).
    pub fn upper_surface_z_m(&self, x_m: f64) -> f64 {
        let x = x_m.clamp(0.0, self.length_m);
        self.h_upsurface_m * (x / (self.x_upper * self.length_m)).min(1.0)
    }

    /// Planform area (projection on the x-y plane): the body rectangle plus both wings (m²);
    /// of a component vehicle, its bodies' and horizontal wings' projections.
    pub fn planform_area_m2(&self) -> f64 {
        if let Some(set) = &self.components {
            return set.planform_area_m2();
        }
        self.length_m * self.width_m + 2.0 * self.wing.area_m2()
    }
}

#[cfg(test)]
#[allow(clippy::field_reassign_with_default)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    #[test]
    fn default_vehicle_reads_table_1() {
        let v = Vehicle::default();
        assert_eq!(v.length_m(), 4.27);
        // Scramjet reference §1: lip 1.4945 m, nozzle start 3.2025 m, cowl end 3.416 m.
        assert_relative_eq!(v.x1_engine_m(), 1.4945, max_relative = 1e-12);
        assert_relative_eq!(v.x_nozzle_m(), 3.2025, max_relative = 1e-12);
        assert_relative_eq!(v.x2_engine_m(), 3.416, max_relative = 1e-12);
        // Ramp 1 at 5 deg to 0.854 m, ramp 2 at 10 deg to 1.708 m.
        let z1 = -0.854 * 5f64.to_radians().tan();
        assert_relative_eq!(v.lower_surface_z_m(0.854), z1, max_relative = 1e-12);
        let z2 = z1 - 0.854 * 10f64.to_radians().tan();
        assert_relative_eq!(v.lower_surface_z_m(2.5), z2, max_relative = 1e-12);
        assert_relative_eq!(
            v.lower_surface_z_m(4.27),
            z2 + (4.27 - 3.2025) * 11f64.to_radians().tan(),
            max_relative = 1e-12
        );
        assert_eq!(v.upper_surface_z_m(3.0), 0.2);
        assert_eq!(v.mass().ixz_kg_m2, 43.0);
        // Both wings: 0.495 m² (paper-model.md §5).
        assert_relative_eq!(2.0 * v.wing().area_m2(), 0.4946, max_relative = 1e-3);
    }

    #[test]
    fn printed_ixz_needs_opt_in() {
        let mut c = VehicleConfig::default();
        c.mass.ixz_kg_m2 = 430.0;
        let Err(Error::Invalid(p)) = Vehicle::try_from(c.clone()) else {
            panic!("430 must be rejected without the opt-in")
        };
        assert_eq!(p.len(), 1);
        assert_eq!(p[0].field, "vehicle.mass.ixz_kg_m2");
        c.mass.accept_nonphysical_inertia = true;
        assert_eq!(Vehicle::try_from(c).unwrap().mass().ixz_kg_m2, 430.0);
    }

    #[test]
    fn every_problem_is_reported() {
        let mut c = VehicleConfig::default();
        c.l_body_m = -1.0;
        c.wing.span_m = f64::NAN;
        c.tail.thickness_ratio = 0.9;
        c.mesh.target_panels = 3;
        let Err(Error::Invalid(p)) = Vehicle::try_from(c) else {
            panic!("invalid config accepted")
        };
        let fields: Vec<&str> = p.iter().map(|p| p.field.as_str()).collect();
        for want in [
            "vehicle.l_body_m",
            "vehicle.wing.span_m",
            "vehicle.tail.thickness_ratio",
            "vehicle.mesh.target_panels",
        ] {
            assert!(fields.contains(&want), "{want} missing in {fields:?}");
        }
    }

    #[test]
    fn cross_field_rules() {
        let mut c = VehicleConfig::default();
        c.x2_forebody = 0.1;
        let e = Vehicle::try_from(c).unwrap_err().to_string();
        assert!(e.contains("x1_forebody < x2_forebody < x_nozzle"), "{e}");
        let mut c = VehicleConfig::default();
        c.y_engine_m = -0.2;
        let e = Vehicle::try_from(c).unwrap_err().to_string();
        assert!(e.contains("vehicle.y_engine_m"), "{e}");
        let mut c = VehicleConfig::default();
        c.x1_engine = 0.9;
        let e = Vehicle::try_from(c).unwrap_err().to_string();
        assert!(e.contains("x1_engine < x2_engine"), "{e}");
        let mut c = VehicleConfig::default();
        c.wing.root_le_x_m = 4.0;
        let e = Vehicle::try_from(c).unwrap_err().to_string();
        assert!(e.contains("vehicle.wing.root_le_x_m"), "{e}");
        let mut c = VehicleConfig::default();
        c.delta_outernozzle_deg = 40.0;
        let e = Vehicle::try_from(c).unwrap_err().to_string();
        assert!(e.contains("lower surface"), "{e}");
    }
}
