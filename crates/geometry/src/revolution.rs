//! Bodies of revolution: the segment shapes of a `kind = "revolution"` component and the
//! meridian ([`RevolutionProfile`]) its lateral surface carries for the boundary layer. A leaf
//! of the crate: [`crate::mesh::Patch`] holds a profile, and [`crate::components`] builds and
//! meshes the bodies.

use nalgebra::Vector3;
use serde::{Deserialize, Serialize};

/// Shape of one segment of a body of revolution.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum SegmentShape {
    /// Radius linear in x from 0 (a cone) or from the previous end (then the same as frustum).
    Cone,
    /// Constant radius.
    Cylinder,
    /// Radius linear in x (a boattail when it shrinks).
    Frustum,
    /// Circular arc tangent to the axis direction at its end.
    Ogive,
}

/// Gauss–Legendre nodes and weights on [−1, 1], 8 points (exact for degree 15).
pub(crate) const GL8: [(f64, f64); 8] = [
    (-0.960_289_856_497_536_3, 0.101_228_536_290_376_26),
    (-0.796_666_477_413_626_7, 0.222_381_034_453_374_47),
    (-0.525_532_409_916_329, 0.313_706_645_877_887_3),
    (-0.183_434_642_495_649_8, 0.362_683_783_378_362),
    (0.183_434_642_495_649_8, 0.362_683_783_378_362),
    (0.525_532_409_916_329, 0.313_706_645_877_887_3),
    (0.796_666_477_413_626_7, 0.222_381_034_453_374_47),
    (0.960_289_856_497_536_3, 0.101_228_536_290_376_26),
];

/// A validated segment.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Segment {
    pub(crate) shape: SegmentShape,
    pub(crate) length_m: f64,
    pub(crate) r0_m: f64,
    pub(crate) r1_m: f64,
}

impl Segment {
    /// Radius at distance `s` from the segment start.
    pub(crate) fn radius(&self, s: f64) -> f64 {
        let (l, r0, r1) = (self.length_m, self.r0_m, self.r1_m);
        match self.shape {
            SegmentShape::Cylinder => r0,
            SegmentShape::Cone | SegmentShape::Frustum => {
                if s >= l {
                    r1
                } else {
                    r0 + (r1 - r0) * (s / l)
                }
            }
            SegmentShape::Ogive => {
                let dr = r1 - r0;
                if dr == 0.0 || s >= l {
                    return if s >= l { r1 } else { r0 };
                }
                let rho = (dr * dr + l * l) / (2.0 * dr);
                let q = (rho * rho - (l - s) * (l - s)).max(0.0);
                r0 + rho.signum() * q.sqrt() - (rho - dr)
            }
        }
    }

    /// The ogive's arc: (a, ρ, φ0) with r = a + ρ cos φ, φ = asin((L − s)/|ρ|) ∈ [0, φ0], and
    /// dσ = |ρ| dφ (ρ < 0 for a shrinking ogive).
    fn ogive_arc(&self) -> (f64, f64, f64) {
        let (l, r0, dr) = (self.length_m, self.r0_m, self.r1_m - self.r0_m);
        let rho = (dr * dr + l * l) / (2.0 * dr);
        let phi0 = (l / rho.abs()).clamp(-1.0, 1.0).asin();
        (r0 - (rho - dr), rho, phi0)
    }

    /// Meridian arc length from the segment start to distance `s` (0 ≤ s ≤ L) along x.
    fn arc_length(&self, s: f64) -> f64 {
        let s = s.clamp(0.0, self.length_m);
        match self.shape {
            SegmentShape::Cylinder => s,
            SegmentShape::Cone | SegmentShape::Frustum => {
                let t = (self.r1_m - self.r0_m) / self.length_m;
                s * (1.0 + t * t).sqrt()
            }
            SegmentShape::Ogive => {
                let (_, rho, phi0) = self.ogive_arc();
                let phi = ((self.length_m - s) / rho.abs()).clamp(-1.0, 1.0).asin();
                rho.abs() * (phi0 - phi)
            }
        }
    }

    /// ∫ r^p dσ along the meridian from the segment start to distance `s` along x: exact for
    /// cylinders, cones and frustums; the ogive by 32 × 8-point Gauss–Legendre in the arc angle
    /// (relative error below 1e-7 where r vanishes at an end, 1e-14 elsewhere).
    fn power_integral(&self, s: f64, p: f64) -> f64 {
        let s = s.clamp(0.0, self.length_m);
        let (r0, l) = (self.r0_m, self.length_m);
        match self.shape {
            SegmentShape::Cylinder => r0.powf(p) * s,
            SegmentShape::Cone | SegmentShape::Frustum => {
                let t = (self.r1_m - r0) / l;
                let c = (1.0 + t * t).sqrt();
                let r = self.radius(s);
                let dr = r - r0;
                if dr.abs() <= 1e-6 * r.max(r0) {
                    // (r^{p+1} − r0^{p+1})/((p+1)(r − r0)) = r̄^p (1 + O((Δr/r̄)²)).
                    c * s * (0.5 * (r + r0)).powf(p)
                } else {
                    c * s * (r.powf(p + 1.0) - r0.powf(p + 1.0)) / ((p + 1.0) * dr)
                }
            }
            SegmentShape::Ogive => {
                let (a, rho, phi0) = self.ogive_arc();
                let phi = ((l - s) / rho.abs()).clamp(-1.0, 1.0).asin();
                const N: usize = 32;
                let w = (phi0 - phi) / N as f64;
                let mut sum = 0.0;
                for k in 0..N {
                    let mid = phi + (k as f64 + 0.5) * w;
                    for (x, wt) in GL8 {
                        let r = (a + rho * (mid + 0.5 * w * x).cos()).max(0.0);
                        sum += wt * r.powf(p);
                    }
                }
                rho.abs() * 0.5 * w * sum
            }
        }
    }
}

/// The meridian of a body of revolution (`kind = "revolution"`): its radius r(x) along the axis
/// from the nose point, for the boundary layer's axisymmetric (Mangler) transformation in
/// `ahv_aero::viscous`. Stations are axial distances from the nose; the meridian arc starts at
/// the first segment's start radius (a blunt front disk is not part of it).
#[derive(Clone, Debug, PartialEq)]
pub struct RevolutionProfile {
    pub(crate) nose_m: Vector3<f64>,
    pub(crate) segments: Vec<Segment>,
}

impl RevolutionProfile {
    /// The nose point (geometry frame; the axis is parallel to x through it) (m).
    pub fn nose_m(&self) -> Vector3<f64> {
        self.nose_m
    }

    /// Nose to base along x (m).
    pub fn length_m(&self) -> f64 {
        self.segments.iter().map(|g| g.length_m).sum()
    }

    /// The segment holding station `x` (clamped to the body) and the distance into it, with the
    /// arc length and ∫ r^p dσ of the segments before it (`p` only when `Some`).
    fn locate(&self, x: f64, p: Option<f64>) -> (&Segment, f64, f64, f64) {
        let mut x0 = 0.0;
        let (mut arc, mut int) = (0.0, 0.0);
        let last = self.segments.len() - 1;
        for (j, g) in self.segments.iter().enumerate() {
            if x <= x0 + g.length_m || j == last {
                return (g, (x - x0).clamp(0.0, g.length_m), arc, int);
            }
            arc += g.arc_length(g.length_m);
            if let Some(p) = p {
                int += g.power_integral(g.length_m, p);
            }
            x0 += g.length_m;
        }
        unreachable!("a validated body has at least one segment")
    }

    /// Radius at axial distance `x_m` from the nose (clamped to the body) (m).
    pub fn radius_m(&self, x_m: f64) -> f64 {
        let (g, s, _, _) = self.locate(x_m, None);
        g.radius(s)
    }

    /// Meridian arc length from the nose to station `x_m` (m).
    pub fn arc_length_m(&self, x_m: f64) -> f64 {
        let (g, s, arc, _) = self.locate(x_m, None);
        arc + g.arc_length(s)
    }

    /// ∫₀^σ(x) r(σ')^p dσ' along the meridian to station `x_m` (m^{p+1}): exact per segment for
    /// cylinders, cones and frustums, Gauss–Legendre on ogives (see `Segment::power_integral`).
    pub fn radius_power_integral(&self, x_m: f64, p: f64) -> f64 {
        let (g, s, _, int) = self.locate(x_m, Some(p));
        int + g.power_integral(s, p)
    }
}
