//! Panel storage (struct of arrays) and the force/moment integration kernel.
//!
//! A [`PanelSet`] holds, per panel, the outward unit normal in the geometry frame (for the
//! inclination sin δ = n̂·v̂) and the force and moment *per unit Cp* already in body axes and
//! already divided by the reference quantities:
//!
//! f_i = −A_i P n̂_i / S,  m_i = (P(r_i − r_ref) × f_i) ⊘ (b, c, b),  P = diag(−1, 1, −1),
//!
//! so that a flight condition costs, per panel, one dot product, one pressure coefficient and
//! six multiply-adds: C_F = Σ Cp_i f_i, (C_l, C_m, C_n) = Σ Cp_i m_i
//! (gasdynamics-and-panels.md §2.2). The geometry pass (this precomputation) is done once per
//! shape and deflection state.
//!
//! Panels are stored in *groups* (one per mesh component). A group is summed in fixed-size
//! chunks of [`CHUNK`] panels whose partial sums are added serially in chunk order, so a
//! parallel evaluation of one big group ([`PanelSet::integrate_group_par`]) gives the same bits
//! as the serial one, for any thread count.
//!
//! Pure pressure laws ([`PanelSet::integrate_group_pure`]) are called once per distinct
//! inclination: a panel whose sin δ has the same bits as its predecessor's, or as one in the
//! group's 256-slot cache, takes that result. The flat faces of the parametric vehicle make most
//! panels repeats; the result has the bits of one call per panel.

use crate::error::{Error, Result};
use nalgebra::Vector3;

/// Panels per chunk of the deterministic summation.
pub const CHUNK: usize = 1024;

/// Reference quantities of the coefficients: area, chord, span and the moment reference point
/// (geometry frame: x aft, y starboard, z up).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RefGeometry {
    /// Reference area S \[m²\].
    pub s_m2: f64,
    /// Reference chord c_A \[m\] (pitching moment).
    pub c_m: f64,
    /// Reference span b_A \[m\] (rolling and yawing moments).
    pub b_m: f64,
    /// Moment reference point in the geometry frame \[m\].
    pub moment_ref_m: Vector3<f64>,
}

impl RefGeometry {
    /// Checks that S, c and b are finite and > 0 and the reference point is finite.
    pub fn validate(&self) -> Result<()> {
        use ahv_geometry::bounds::{MAX_POSITION_M, REF_AREA_M2, REF_LENGTH_M, describe, within};
        for (name, v, range) in [
            ("s_m2", self.s_m2, REF_AREA_M2),
            ("c_m", self.c_m, REF_LENGTH_M),
            ("b_m", self.b_m, REF_LENGTH_M),
        ] {
            if !within(v, range) {
                return Err(Error::invalid(
                    name,
                    ahv_geometry::bounds::readable(v),
                    &describe(range),
                ));
            }
        }
        if !self
            .moment_ref_m
            .iter()
            .all(|v| within(*v, [-MAX_POSITION_M, MAX_POSITION_M]))
        {
            return Err(Error::invalid(
                "moment_ref_m",
                format!("{:?}", self.moment_ref_m.as_slice()),
                "finite coordinates within ±10000 m",
            ));
        }
        Ok(())
    }
}

/// One panel as the kernel needs it (geometry frame).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PanelInput {
    /// Centroid \[m\].
    pub centroid_m: Vector3<f64>,
    /// Outward unit normal.
    pub normal: Vector3<f64>,
    /// Area \[m²\].
    pub area_m2: f64,
}

/// Mangler's equivalent flat-plate length of one panel on a body of revolution, as the ratio
/// x_eq/x for the laminar (m = 1) and turbulent (m = 1/4) power laws (`crate::viscous`); both
/// 1 on a flat plate.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct EquivalentLength {
    /// x_eq/x of the laminar boundary layer.
    pub laminar: f64,
    /// x_eq/x of the turbulent boundary layer.
    pub turbulent: f64,
}

/// Force and moment coefficients in body axes (x forward, y starboard, z down): forces on S,
/// moments on (b, c, b). The sum over panels of Cp times the per-panel factors.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct BodySums {
    /// (C_X, C_Y, C_Z).
    pub f: [f64; 3],
    /// (C_l, C_m, C_n).
    pub m: [f64; 3],
}

impl BodySums {
    /// Adds `other` component-wise.
    #[inline]
    pub fn add(&mut self, other: &BodySums) {
        for k in 0..3 {
            self.f[k] += other.f[k];
            self.m[k] += other.m[k];
        }
    }
}

/// Result of integrating one group at one flight condition.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct GroupSums {
    /// Force and moment coefficients.
    pub sums: BodySums,
    /// Panels whose pressure method fell back (detached shock, expansion past ν_max, ...).
    pub fallback_panels: usize,
    /// The skin-friction part of `sums` (zero for inviscid laws; see `crate::viscous`).
    pub friction: BodySums,
}

/// A contiguous run of panels: one component of a mesh.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Group {
    /// The caller's key (the component index in the source mesh).
    pub key: usize,
    /// First panel.
    pub start: usize,
    /// One past the last panel.
    pub end: usize,
}

/// How a chunk reuses pressure-law results (pure laws only).
enum Reuse<'a> {
    /// Call the law for every panel.
    Off,
    /// Reuse the previous panel's result when sin δ has the same bits.
    Runs,
    /// As `Runs`, and look other inclinations up in the group's cache.
    Cache(&'a mut ReuseCache),
}

/// Groups from this size on use the [`ReuseCache`] (smaller ones only reuse runs).
const REUSE_CACHE_MIN_PANELS: usize = 2048;

/// Direct-mapped cache of (sin δ bits → (Cp, fallback)) for the pure laws: the faces of a
/// parametric vehicle repeat a few dozen inclinations over thousands of panels.
struct ReuseCache {
    slots: [(u64, (f64, bool)); 1 << ReuseCache::BITS],
}

impl ReuseCache {
    const BITS: u32 = 8;

    fn new() -> Self {
        // Tag u64::MAX is a NaN pattern; NaN inclinations never use the cache.
        Self {
            slots: [(u64::MAX, (0.0, false)); 1 << Self::BITS],
        }
    }

    #[inline(always)]
    fn slot(bits: u64) -> usize {
        (bits.wrapping_mul(0x9E37_79B9_7F4A_7C15) >> (64 - Self::BITS)) as usize
    }
}

/// Struct-of-arrays panel storage with the precomputed force and moment factors.
#[derive(Clone, Debug, Default)]
pub struct PanelSet {
    nx: Vec<f64>,
    ny: Vec<f64>,
    nz: Vec<f64>,
    fx: Vec<f64>,
    fy: Vec<f64>,
    fz: Vec<f64>,
    mx: Vec<f64>,
    my: Vec<f64>,
    mz: Vec<f64>,
    cx: Vec<f64>,
    cy: Vec<f64>,
    cz: Vec<f64>,
    area: Vec<f64>,
    groups: Vec<Group>,
    references: Vec<RefGeometry>,
    equivalent_length: Vec<Option<Vec<EquivalentLength>>>,
}

/// The geometry of one group's panels (geometry frame), for laws that need more than the
/// inclination (the viscous model: running length, friction direction and moment arm).
#[derive(Clone, Copy, Debug)]
pub struct GroupGeometry<'a> {
    /// Outward unit normals (x, y, z components).
    pub normal: [&'a [f64]; 3],
    /// Centroids \[m\] (x, y, z components).
    pub centroid_m: [&'a [f64]; 3],
    /// Areas \[m²\].
    pub area_m2: &'a [f64],
    /// The reference quantities the group was built with.
    pub reference: RefGeometry,
    /// Per panel, Mangler's equivalent-length ratios of a body of revolution (`None`: the
    /// flat plate).
    pub equivalent_length: Option<&'a [EquivalentLength]>,
}

/// The direction of the vehicle's velocity in the geometry frame (x aft, y starboard, z up):
/// v̂_g = (−cos α cos β, sin β, −sin α cos β) (gasdynamics-and-panels.md §2.1). A panel with
/// outward normal n̂ has sin δ = n̂·v̂; δ > 0 is windward.
pub fn velocity_direction_geometry(alpha_rad: f64, beta_rad: f64) -> [f64; 3] {
    let (sa, ca) = alpha_rad.sin_cos();
    let (sb, cb) = beta_rad.sin_cos();
    [-ca * cb, sb, -sa * cb]
}

impl PanelSet {
    /// An empty set.
    pub fn new() -> Self {
        Self::default()
    }

    /// Appends one group (component) of panels; returns its group index. Panels with a zero or
    /// non-finite area or normal are rejected with an error naming the panel.
    pub fn push_group(
        &mut self,
        key: usize,
        panels: impl IntoIterator<Item = PanelInput>,
        reference: &RefGeometry,
    ) -> Result<usize> {
        reference.validate()?;
        let start = self.nx.len();
        let inv_s = 1.0 / reference.s_m2;
        let r0 = reference.moment_ref_m;
        for (i, p) in panels.into_iter().enumerate() {
            let n_len = p.normal.norm();
            if !(p.area_m2.is_finite() && p.area_m2 >= 0.0) {
                return Err(Error::invalid(
                    &format!("panel {i} of group {key}: area_m2"),
                    p.area_m2,
                    "finite and >= 0",
                ));
            }
            if !(n_len.is_finite()
                && (n_len - 1.0).abs() < 1e-6
                && p.centroid_m.iter().all(|v| v.is_finite()))
            {
                return Err(Error::invalid(
                    &format!("panel {i} of group {key}: normal"),
                    format!("{:?}", p.normal.as_slice()),
                    "a finite unit vector and a finite centroid",
                ));
            }
            let n = p.normal / n_len;
            // Body axes through geometry's one transform (P = diag(-1, 1, -1)).
            let n_b = ahv_geometry::frames::body_from_geometry_direction(&n);
            let r_b = ahv_geometry::frames::body_from_geometry(&p.centroid_m, &r0);
            let f = -p.area_m2 * inv_s * n_b;
            let m = r_b.cross(&f);
            self.nx.push(n.x);
            self.ny.push(n.y);
            self.nz.push(n.z);
            self.fx.push(f.x);
            self.fy.push(f.y);
            self.fz.push(f.z);
            self.mx.push(m.x / reference.b_m);
            self.my.push(m.y / reference.c_m);
            self.mz.push(m.z / reference.b_m);
            self.cx.push(p.centroid_m.x);
            self.cy.push(p.centroid_m.y);
            self.cz.push(p.centroid_m.z);
            self.area.push(p.area_m2);
        }
        self.references.push(*reference);
        self.equivalent_length.push(None);
        self.groups.push(Group {
            key,
            start,
            end: self.nx.len(),
        });
        Ok(self.groups.len() - 1)
    }

    /// Number of panels.
    pub fn len(&self) -> usize {
        self.nx.len()
    }

    /// True when there are no panels.
    pub fn is_empty(&self) -> bool {
        self.nx.is_empty()
    }

    /// The groups in insertion order.
    pub fn groups(&self) -> &[Group] {
        &self.groups
    }

    /// Normals, centroids, areas and reference quantities of group `g`'s panels.
    pub fn group_geometry(&self, g: usize) -> GroupGeometry<'_> {
        let Group { start, end, .. } = self.groups[g];
        GroupGeometry {
            normal: [
                &self.nx[start..end],
                &self.ny[start..end],
                &self.nz[start..end],
            ],
            centroid_m: [
                &self.cx[start..end],
                &self.cy[start..end],
                &self.cz[start..end],
            ],
            area_m2: &self.area[start..end],
            reference: self.references[g],
            equivalent_length: self.equivalent_length[g].as_deref(),
        }
    }

    /// Gives group `g`'s panels Mangler's equivalent-length ratios (one per panel, in panel
    /// order; see [`EquivalentLength`]). Errors name the panel whose ratio is not finite and
    /// > 0, or the count when it is not the group's.
    pub fn set_equivalent_length(&mut self, g: usize, ratios: &[EquivalentLength]) -> Result<()> {
        let Group { key, start, end } = self.groups[g];
        if ratios.len() != end - start {
            return Err(Error::invalid(
                &format!("group {key}: equivalent_length"),
                ratios.len(),
                &format!("one ratio per panel ({})", end - start),
            ));
        }
        for (i, r) in ratios.iter().enumerate() {
            for v in [r.laminar, r.turbulent] {
                if !(v.is_finite() && v > 0.0) {
                    return Err(Error::invalid(
                        &format!("panel {i} of group {key}: equivalent_length"),
                        v,
                        "finite and > 0",
                    ));
                }
            }
        }
        self.equivalent_length[g] = Some(ratios.to_vec());
        Ok(())
    }

    /// Sum of area-weighted outward normals of all panels in the geometry frame, recovered from
    /// the force factors (Σ A n̂; zero for a closed surface), in units of S \[m²\]·(1/S).
    pub fn vector_area_over_s(&self) -> [f64; 3] {
        let mut a = [0.0; 3];
        for i in 0..self.len() {
            // f = -A P n / S  =>  A n / S = -P f = (fx, -fy, fz).
            a[0] += self.fx[i];
            a[1] -= self.fy[i];
            a[2] += self.fz[i];
        }
        a
    }

    /// Integrates one chunk `[lo, hi)` with the pressure laws `windward` (sin δ > 0) and
    /// `leeward` (sin δ ≤ 0); each returns (Cp, fallback used).
    ///
    /// With `reuse` (pure laws only), a panel whose sin δ has the same bits as the previous
    /// panel's, or (with a cache) as an earlier panel's still in the cache, takes that
    /// (Cp, fallback) without calling the law again: exact, because the laws are functions of
    /// sin δ alone.
    #[inline]
    fn integrate_range<W, L>(
        &self,
        lo: usize,
        hi: usize,
        v: [f64; 3],
        windward: &W,
        leeward: &L,
        reuse: Reuse<'_>,
    ) -> GroupSums
    where
        W: Fn(f64) -> (f64, bool),
        L: Fn(f64) -> (f64, bool),
    {
        let (nx, ny, nz) = (&self.nx[lo..hi], &self.ny[lo..hi], &self.nz[lo..hi]);
        let (fx, fy, fz) = (&self.fx[lo..hi], &self.fy[lo..hi], &self.fz[lo..hi]);
        let (mx, my, mz) = (&self.mx[lo..hi], &self.my[lo..hi], &self.mz[lo..hi]);
        // Three passes over the chunk (inclinations, pressure coefficients, sums) rather than
        // one: the first and last are straight-line code the compiler vectorises, and the
        // middle one carries only the pressure laws (measured: +20 % panel evaluations/s,
        // `cargo bench --bench aero`). The sums run in panel order as in a single pass.
        let n = nx.len();
        let mut buf = [0.0f64; CHUNK];
        let buf = &mut buf[..n];
        for i in 0..n {
            buf[i] = (nx[i] * v[0] + ny[i] * v[1] + nz[i] * v[2]).clamp(-1.0, 1.0);
        }
        let mut fallback = 0usize;
        let (reuse, mut cache) = match reuse {
            Reuse::Off => (false, None),
            Reuse::Runs => (true, None),
            Reuse::Cache(c) => (true, Some(c)),
        };
        if reuse {
            // The first panel never matches (`!bits` differs from `bits`).
            let mut last_bits = buf.first().map_or(0, |s| !s.to_bits());
            let mut last = (0.0, false);
            for b in buf.iter_mut() {
                let s = *b;
                let bits = s.to_bits();
                if bits != last_bits {
                    last = match cache.as_deref_mut() {
                        Some(cache) => {
                            let slot = &mut cache.slots[ReuseCache::slot(bits)];
                            if slot.0 == bits && !s.is_nan() {
                                slot.1
                            } else {
                                let r = if s > 0.0 { windward(s) } else { leeward(s) };
                                *slot = (bits, r);
                                r
                            }
                        }
                        None => {
                            if s > 0.0 {
                                windward(s)
                            } else {
                                leeward(s)
                            }
                        }
                    };
                    last_bits = bits;
                }
                fallback += last.1 as usize;
                *b = last.0;
            }
        } else {
            for b in buf.iter_mut() {
                let s = *b;
                let (cp, fb) = if s > 0.0 { windward(s) } else { leeward(s) };
                fallback += fb as usize;
                *b = cp;
            }
        }
        let mut acc = [0.0f64; 6];
        for i in 0..n {
            let cp = buf[i];
            acc[0] += cp * fx[i];
            acc[1] += cp * fy[i];
            acc[2] += cp * fz[i];
            acc[3] += cp * mx[i];
            acc[4] += cp * my[i];
            acc[5] += cp * mz[i];
        }
        GroupSums {
            sums: BodySums {
                f: [acc[0], acc[1], acc[2]],
                m: [acc[3], acc[4], acc[5]],
            },
            fallback_panels: fallback,
            friction: BodySums::default(),
        }
    }

    /// Integrates group `g` (index into [`groups`](Self::groups)) at the velocity direction `v`
    /// (geometry frame, [`velocity_direction_geometry`]), serially in chunk order. The laws are
    /// called once per panel.
    pub fn integrate_group<W, L>(&self, g: usize, v: [f64; 3], windward: W, leeward: L) -> GroupSums
    where
        W: Fn(f64) -> (f64, bool),
        L: Fn(f64) -> (f64, bool),
    {
        self.integrate_group_impl(g, v, windward, leeward, false)
    }

    /// As [`integrate_group`](Self::integrate_group), for pure laws (the same sin δ always gives
    /// the same result): the law is called once per distinct sin δ (bitwise) that the group's
    /// 256-slot direct-mapped cache still holds, and a run of equal inclinations costs one
    /// compare per panel. The bits of the result are those of `integrate_group`. The flat faces
    /// of the parametric vehicle repeat a few dozen inclinations over thousands of panels (the
    /// 66k-panel default mesh at α 0.25°, β −1.25°: 4 280 distinct values among 66 376 panels,
    /// most of them on the wings and tail, whose triangles' normals differ in the last bits).
    /// Only expensive laws gain (the pressure methods of [`MethodLaws`](crate::MethodLaws));
    /// a constant Cp does not use it.
    pub fn integrate_group_pure<W, L>(
        &self,
        g: usize,
        v: [f64; 3],
        windward: W,
        leeward: L,
    ) -> GroupSums
    where
        W: Fn(f64) -> (f64, bool),
        L: Fn(f64) -> (f64, bool),
    {
        self.integrate_group_impl(g, v, windward, leeward, true)
    }

    fn integrate_group_impl<W, L>(
        &self,
        g: usize,
        v: [f64; 3],
        windward: W,
        leeward: L,
        reuse: bool,
    ) -> GroupSums
    where
        W: Fn(f64) -> (f64, bool),
        L: Fn(f64) -> (f64, bool),
    {
        let Group { start, end, .. } = self.groups[g];
        let mut total = GroupSums::default();
        // Small groups (the control surfaces of a coarse mesh in a sweep) keep only the
        // run-of-equal-inclinations reuse: the cache's set-up would cost more than it saves.
        let mut cache = (reuse && end - start >= REUSE_CACHE_MIN_PANELS).then(ReuseCache::new);
        let mut lo = start;
        while lo < end {
            let hi = (lo + CHUNK).min(end);
            let mode = match (&mut cache, reuse) {
                (Some(c), _) => Reuse::Cache(c),
                (None, true) => Reuse::Runs,
                (None, false) => Reuse::Off,
            };
            let part = self.integrate_range(lo, hi, v, &windward, &leeward, mode);
            total.sums.add(&part.sums);
            total.fallback_panels += part.fallback_panels;
            lo = hi;
        }
        total
    }

    /// Integrates group `g` with the vehicle rotating about the group's moment reference at the
    /// body rates `rates_hat` = (p̂, q̂, r̂) = (p b/2V, q c/2V, r b/2V) (body axes, b and c of
    /// the group's reference), serially in the chunk order of
    /// [`integrate_group`](Self::integrate_group).
    ///
    /// Each panel sees the local velocity (geometry frame, in units of V)
    /// u = v̂ + (ω/V) × (r − r_ref), ω/V = P(2p̂/b, 2q̂/c, 2r̂/b) = (−2p̂/b, 2q̂/c, −2r̂/b);
    /// its inclination is sin δ = n̂·u/|u| and its pressure coefficient on the free-stream
    /// dynamic pressure is |u|² Cp(sin δ): the local dynamic pressure is |u|² q∞. The laws keep
    /// the free-stream Mach number (the local Mach number M|u| is not passed to them; at
    /// hypersonic speed Cp at a given inclination depends weakly on Mach). Every panel calls its
    /// law: rotation makes the inclinations of a flat face differ, so nothing is reused. At
    /// zero rates u = v̂ and the result equals `integrate_group`'s to round-off (|v̂| = 1 to an
    /// ulp); the zero-rate evaluations of points and sweeps never come here.
    pub fn integrate_group_rotating<W, L>(
        &self,
        g: usize,
        v: [f64; 3],
        rates_hat: [f64; 3],
        windward: W,
        leeward: L,
    ) -> GroupSums
    where
        W: Fn(f64) -> (f64, bool),
        L: Fn(f64) -> (f64, bool),
    {
        let Group { start, end, .. } = self.groups[g];
        let r = &self.references[g];
        let w = [
            -2.0 * rates_hat[0] / r.b_m,
            2.0 * rates_hat[1] / r.c_m,
            -2.0 * rates_hat[2] / r.b_m,
        ];
        let r0 = [r.moment_ref_m.x, r.moment_ref_m.y, r.moment_ref_m.z];
        let mut total = GroupSums::default();
        let mut lo = start;
        while lo < end {
            let hi = (lo + CHUNK).min(end);
            let part = self.integrate_range_rotating(lo, hi, v, w, r0, &windward, &leeward);
            total.sums.add(&part.sums);
            total.fallback_panels += part.fallback_panels;
            lo = hi;
        }
        total
    }

    /// One chunk of [`integrate_group_rotating`](Self::integrate_group_rotating): `w` = ω/V in
    /// the geometry frame \[1/m\], `r0` the moment reference.
    #[allow(clippy::too_many_arguments)]
    fn integrate_range_rotating<W, L>(
        &self,
        lo: usize,
        hi: usize,
        v: [f64; 3],
        w: [f64; 3],
        r0: [f64; 3],
        windward: &W,
        leeward: &L,
    ) -> GroupSums
    where
        W: Fn(f64) -> (f64, bool),
        L: Fn(f64) -> (f64, bool),
    {
        let mut acc = [0.0f64; 6];
        let mut fallback = 0usize;
        for i in lo..hi {
            let d = [self.cx[i] - r0[0], self.cy[i] - r0[1], self.cz[i] - r0[2]];
            let u = [
                v[0] + (w[1] * d[2] - w[2] * d[1]),
                v[1] + (w[2] * d[0] - w[0] * d[2]),
                v[2] + (w[0] * d[1] - w[1] * d[0]),
            ];
            let q2 = u[0] * u[0] + u[1] * u[1] + u[2] * u[2];
            let (cp, fb) = if q2 > 0.0 && q2.is_finite() {
                let s = ((self.nx[i] * u[0] + self.ny[i] * u[1] + self.nz[i] * u[2]) / q2.sqrt())
                    .clamp(-1.0, 1.0);
                let (cp, fb) = if s > 0.0 { windward(s) } else { leeward(s) };
                (cp * q2, fb)
            } else {
                // A point moving with the air (|u| = 0): no pressure; only absurd rates reach it.
                (0.0, true)
            };
            fallback += fb as usize;
            acc[0] += cp * self.fx[i];
            acc[1] += cp * self.fy[i];
            acc[2] += cp * self.fz[i];
            acc[3] += cp * self.mx[i];
            acc[4] += cp * self.my[i];
            acc[5] += cp * self.mz[i];
        }
        GroupSums {
            sums: BodySums {
                f: [acc[0], acc[1], acc[2]],
                m: [acc[3], acc[4], acc[5]],
            },
            fallback_panels: fallback,
            friction: BodySums::default(),
        }
    }

    /// As [`integrate_group`](Self::integrate_group), with the chunks evaluated in parallel on
    /// the current rayon pool and added serially in chunk order: the same bits for any number of
    /// threads. Worth it for one condition on a large mesh (≳ 10⁵ panels).
    #[cfg(feature = "rayon")]
    pub fn integrate_group_par<W, L>(
        &self,
        g: usize,
        v: [f64; 3],
        windward: W,
        leeward: L,
    ) -> GroupSums
    where
        W: Fn(f64) -> (f64, bool) + Sync,
        L: Fn(f64) -> (f64, bool) + Sync,
    {
        use rayon::prelude::*;
        let Group { start, end, .. } = self.groups[g];
        let starts: Vec<usize> = (start..end).step_by(CHUNK).collect();
        let parts: Vec<GroupSums> = starts
            .par_iter()
            .map(|&lo| {
                self.integrate_range(
                    lo,
                    (lo + CHUNK).min(end),
                    v,
                    &windward,
                    &leeward,
                    Reuse::Off,
                )
            })
            .collect();
        let mut total = GroupSums::default();
        for part in &parts {
            total.sums.add(&part.sums);
            total.fallback_panels += part.fallback_panels;
        }
        total
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn unit_ref() -> RefGeometry {
        RefGeometry {
            s_m2: 1.0,
            c_m: 1.0,
            b_m: 1.0,
            moment_ref_m: Vector3::zeros(),
        }
    }

    #[test]
    fn flat_bottom_panel_inclination_is_alpha() {
        // A bottom panel (outward normal -z in the geometry frame) sees sin δ = sin α cos β.
        let (a, b) = (0.2f64, 0.1f64);
        let v = velocity_direction_geometry(a, b);
        let s = -v[2];
        assert!((s - a.sin() * b.cos()).abs() < 1e-15);
    }

    #[test]
    fn single_panel_force_direction() {
        // A bottom panel with Cp = 1 pushes the vehicle up: body C_Z = -A/S (z down).
        let mut set = PanelSet::new();
        set.push_group(
            0,
            [PanelInput {
                centroid_m: Vector3::new(1.0, 0.0, -0.5),
                normal: Vector3::new(0.0, 0.0, -1.0),
                area_m2: 2.0,
            }],
            &unit_ref(),
        )
        .unwrap();
        let r = set.integrate_group(
            0,
            velocity_direction_geometry(0.1, 0.0),
            |_| (1.0, false),
            |_| (0.0, false),
        );
        assert_eq!(r.sums.f, [0.0, 0.0, -2.0]);
        // Panel 1 m aft of the reference (body x = -1), force up (body -z): nose-down? The force
        // acts aft of the reference pushing up, so the nose goes down: C_m < 0.
        // m = r_b x f = (-1, 0, 0.5) x (0, 0, -2) = (0*(-2) - 0.5*0, 0.5*0 - (-1)(-2), 0) = (0, -2, 0).
        assert_eq!(r.sums.m, [0.0, -2.0, 0.0]);
    }

    #[test]
    fn pure_integration_reuses_runs_with_the_same_bits() {
        // Runs of equal normals (flat faces), isolated ones, ±0 inclinations and chunk
        // boundaries: the reusing loop gives the bits of the per-panel loop, and calls the law
        // once per run of bitwise-equal sin δ.
        let mut panels = Vec::new();
        let mut seed = 12345u64;
        let mut rnd = || {
            seed = seed
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (seed >> 11) as f64 / (1u64 << 53) as f64
        };
        while panels.len() < 3 * CHUNK + 17 {
            let n = Vector3::new(rnd() - 0.5, rnd() - 0.5, rnd() - 0.5).normalize();
            let n = if rnd() < 0.1 {
                Vector3::new(0.0, 1.0, 0.0)
            } else {
                n
            };
            let run = if rnd() < 0.5 {
                1
            } else {
                1 + (rnd() * 40.0) as usize
            };
            for _ in 0..run {
                panels.push(PanelInput {
                    centroid_m: Vector3::new(rnd(), rnd(), rnd()),
                    normal: n,
                    area_m2: rnd(),
                });
            }
        }
        // Group 0 is large enough for the cache, group 1 reuses runs only.
        let mut set = PanelSet::new();
        set.push_group(0, panels.iter().copied(), &unit_ref())
            .unwrap();
        set.push_group(1, panels[..1500].iter().copied(), &unit_ref())
            .unwrap();
        assert!(panels.len() >= REUSE_CACHE_MIN_PANELS && 1500 < REUSE_CACHE_MIN_PANELS);
        let calls = std::cell::Cell::new(0usize);
        let wind = |s: f64| {
            calls.set(calls.get() + 1);
            (1.7 * s * s + 0.1 * s, s > 0.8)
        };
        let lee = |s: f64| {
            calls.set(calls.get() + 1);
            (0.3 * s, s < -0.9)
        };
        for ((a, b), g) in [(0.1, 0.0), (0.4, -0.3), (-1.0, 0.7)]
            .into_iter()
            .flat_map(|ab| [(ab, 0), (ab, 1)])
        {
            let v = velocity_direction_geometry(a, b);
            let n = set.groups()[g].end - set.groups()[g].start;
            calls.set(0);
            let plain = set.integrate_group(g, v, wind, lee);
            assert_eq!(calls.get(), n);
            calls.set(0);
            let pure = set.integrate_group_pure(g, v, wind, lee);
            let bits = |g: &GroupSums| {
                let BodySums { f, m } = g.sums;
                f.iter().chain(&m).map(|x| x.to_bits()).collect::<Vec<_>>()
            };
            assert_eq!(bits(&plain), bits(&pure));
            assert_eq!(plain.fallback_panels, pure.fallback_panels);
            assert!(calls.get() < n / 2, "group {g}: {} calls", calls.get());
        }
    }

    #[test]
    fn bad_panels_are_errors() {
        let mut set = PanelSet::new();
        let bad = PanelInput {
            centroid_m: Vector3::zeros(),
            normal: Vector3::new(0.0, 0.0, 0.0),
            area_m2: 1.0,
        };
        assert!(set.push_group(0, [bad], &unit_ref()).is_err());
        let mut r = unit_ref();
        r.c_m = 0.0;
        assert!(set.push_group(0, [], &r).is_err());
    }
}
