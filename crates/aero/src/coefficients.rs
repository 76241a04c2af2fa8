//! Flight conditions and coefficients: body axes to wind axes.

use crate::error::{Error, Result};
use crate::kernel::BodySums;
use serde::{Deserialize, Serialize};

/// A flight condition (SI, radians).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Condition {
    /// Free-stream Mach number.
    pub mach: f64,
    /// Angle of attack α \[rad\].
    pub alpha_rad: f64,
    /// Sideslip angle β \[rad\].
    pub beta_rad: f64,
}

/// Allowed free-stream Mach numbers (the local-inclination methods are hypersonic/supersonic;
/// the oblique-shock and Prandtl–Meyer relations need M > 1).
pub const MACH_RANGE: (f64, f64) = (1.05, 50.0);

impl Condition {
    /// Checks Mach in [`MACH_RANGE`], |α| ≤ 90°, |β| ≤ 90°, all finite.
    pub fn validate(&self) -> Result<()> {
        if !(self.mach.is_finite() && self.mach >= MACH_RANGE.0 && self.mach <= MACH_RANGE.1) {
            return Err(Error::invalid(
                "mach",
                self.mach,
                &format!("{} to {}", MACH_RANGE.0, MACH_RANGE.1),
            ));
        }
        for (name, v) in [("alpha_deg", self.alpha_rad), ("beta_deg", self.beta_rad)] {
            if !(v.is_finite() && v.abs() <= std::f64::consts::FRAC_PI_2 + 1e-12) {
                return Err(Error::invalid(name, v.to_degrees(), "-90 to 90"));
            }
        }
        Ok(())
    }
}

/// Aerodynamic coefficients of one component or of the whole vehicle.
///
/// Body axes (x forward, y starboard, z down): `c_x, c_y, c_z` on S; `c_roll, c_pitch, c_yaw`
/// on S·b, S·c, S·b (+ right wing down, + nose up, + nose right). Wind axes
/// (gasdynamics-and-panels.md §2.2):
/// C_D = −(C_X cos α cos β + C_Y sin β + C_Z sin α cos β), C_L = C_X sin α − C_Z cos α,
/// C_side = −C_X cos α sin β + C_Y cos β − C_Z sin α sin β (+ to starboard).
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Coefficients {
    /// Lift coefficient (wind axes, + up).
    pub c_lift: f64,
    /// Drag coefficient (wind axes, + opposing the velocity).
    pub c_drag: f64,
    /// Side-force coefficient (wind axes, + to starboard).
    pub c_side: f64,
    /// Rolling-moment coefficient (body x, on b; + right wing down).
    pub c_roll: f64,
    /// Pitching-moment coefficient (body y, on c; + nose up).
    pub c_pitch: f64,
    /// Yawing-moment coefficient (body z, on b; + nose right).
    pub c_yaw: f64,
    /// Body-axis force coefficient along x (forward).
    pub c_x: f64,
    /// Body-axis force coefficient along y (starboard).
    pub c_y: f64,
    /// Body-axis force coefficient along z (down).
    pub c_z: f64,
}

impl Coefficients {
    /// From body-axis sums at angle of attack `alpha_rad` and sideslip `beta_rad`.
    pub fn from_body(s: &BodySums, alpha_rad: f64, beta_rad: f64) -> Self {
        let (sa, ca) = alpha_rad.sin_cos();
        let (sb, cb) = beta_rad.sin_cos();
        let [cx, cy, cz] = s.f;
        Coefficients {
            c_lift: cx * sa - cz * ca,
            c_drag: -(cx * ca * cb + cy * sb + cz * sa * cb),
            c_side: -cx * ca * sb + cy * cb - cz * sa * sb,
            c_roll: s.m[0],
            c_pitch: s.m[1],
            c_yaw: s.m[2],
            c_x: cx,
            c_y: cy,
            c_z: cz,
        }
    }

    /// The six coefficients of the CLI contract, in its order:
    /// `c_lift, c_drag, c_side, c_roll, c_pitch, c_yaw`.
    pub fn six(&self) -> [f64; 6] {
        [
            self.c_lift,
            self.c_drag,
            self.c_side,
            self.c_roll,
            self.c_pitch,
            self.c_yaw,
        ]
    }

    /// Names of [`six`](Self::six), as in the CLI JSON keys and CSV header.
    pub const SIX_NAMES: [&'static str; 6] =
        ["c_lift", "c_drag", "c_side", "c_roll", "c_pitch", "c_yaw"];

    /// True when every field is finite.
    pub fn is_finite(&self) -> bool {
        [
            self.c_lift,
            self.c_drag,
            self.c_side,
            self.c_roll,
            self.c_pitch,
            self.c_yaw,
            self.c_x,
            self.c_y,
            self.c_z,
        ]
        .iter()
        .all(|v| v.is_finite())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn wind_axes_are_a_rotation() {
        // |C_F| is the same in body and wind axes (C_side, -C_D, -C_L up to the handedness).
        let s = BodySums {
            f: [-0.1, 0.03, -0.4],
            m: [0.0; 3],
        };
        for &(a, b) in &[(0.0, 0.0), (0.2, 0.0), (0.1, -0.15), (1.2, 0.7)] {
            let c = Coefficients::from_body(&s, a, b);
            let nb = (s.f[0].powi(2) + s.f[1].powi(2) + s.f[2].powi(2)).sqrt();
            let nw = (c.c_lift.powi(2) + c.c_drag.powi(2) + c.c_side.powi(2)).sqrt();
            assert!((nb - nw).abs() < 1e-15, "{nb} vs {nw}");
        }
        // At α = β = 0: drag = -C_X, lift = -C_Z, side = C_Y.
        let c = Coefficients::from_body(&s, 0.0, 0.0);
        assert_eq!((c.c_drag, c.c_lift, c.c_side), (0.1, 0.4, 0.03));
    }

    #[test]
    fn condition_ranges() {
        let ok = Condition {
            mach: 6.0,
            alpha_rad: 0.1,
            beta_rad: 0.0,
        };
        assert!(ok.validate().is_ok());
        for bad in [
            Condition { mach: 0.9, ..ok },
            Condition {
                mach: f64::NAN,
                ..ok
            },
            Condition {
                alpha_rad: 2.0,
                ..ok
            },
            Condition {
                beta_rad: f64::INFINITY,
                ..ok
            },
        ] {
            let e = bad.validate().unwrap_err().to_string();
            assert!(e.contains("allowed"), "{e}");
        }
    }
}
