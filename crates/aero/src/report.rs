//! The results of one flight condition: [`AeroPoint`] (coefficients, per component, fallback
//! count, and optionally the [`ViscousSummary`] and the [`RateDerivatives`]), the front ends'
//! [`PointInputs`] and [`AeroPointReport`]. Data only (serde), shared by the point, rate, sweep
//! and viscous evaluations (re-exported from [`crate::sweep`], [`crate::rates`] and
//! [`crate::viscous`]).

use crate::coefficients::{Coefficients, Condition};
use crate::kernel::BodySums;
use crate::viscous_config::ViscousConfig;
use ahv_geometry::mesh::Deflections;
use serde::Serialize;
use std::collections::BTreeMap;

/// The result of one flight condition. Serializes (serde) as the CLI's JSON object: the
/// whole-vehicle coefficients at the top level (`c_lift`, ..., `c_z`), `components` (name →
/// coefficients) and `fallback_panels`.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct AeroPoint {
    /// The whole (aerodynamic-system) vehicle.
    #[serde(flatten)]
    pub total: Coefficients,
    /// Per component, by name.
    pub components: BTreeMap<String, Coefficients>,
    /// Panels whose method fell back (detached shock, expansion past ν_max, ...).
    pub fallback_panels: usize,
    /// With the viscous model: skin friction and heating (`c_drag_friction`, ...; see
    /// [`crate::viscous::ViscousSummary`]); its keys join the top level of the JSON object.
    #[serde(flatten)]
    pub viscous: Option<ViscousSummary>,
    /// With rates requested: the rate derivatives (`rate_step`, `c_lift_p`, ..., `c_yaw_r`;
    /// [`crate::rates::RateDerivatives`]); its keys join the top level of the JSON object.
    #[serde(flatten)]
    pub rates: Option<RateDerivatives>,
}

/// One flight condition and deflection state in the interface units (degrees), as the front
/// ends take it: the one place where their degrees become the library's radians
/// ([`condition`](Self::condition), [`deflections`](Self::deflections)).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, serde::Deserialize)]
pub struct PointInputs {
    /// Free-stream Mach number.
    pub mach: f64,
    /// Angle of attack \[deg\].
    pub alpha_deg: f64,
    /// Sideslip \[deg\].
    pub beta_deg: f64,
    /// Left (port) wing deflection \[deg\], + trailing edge down.
    pub de1_deg: f64,
    /// Right (starboard) wing deflection \[deg\], + trailing edge down.
    pub de2_deg: f64,
    /// Tail deflection \[deg\], + trailing edge to port.
    pub dr_deg: f64,
}

impl PointInputs {
    /// The free stream (radians).
    pub fn condition(&self) -> Condition {
        Condition {
            mach: self.mach,
            alpha_rad: self.alpha_deg.to_radians(),
            beta_rad: self.beta_deg.to_radians(),
        }
    }

    /// The deflections (radians).
    pub fn deflections(&self) -> Deflections {
        Deflections {
            de1_rad: self.de1_deg.to_radians(),
            de2_rad: self.de2_deg.to_radians(),
            dr_rad: self.dr_deg.to_radians(),
        }
    }
}

/// The report of one point that `ahv aero point --json` prints and `ahv.aero_point` returns:
/// the inputs as given ([`PointInputs`] keys: `mach`, `alpha_deg`, ...) beside the
/// [`AeroPoint`] keys (`c_lift` ... `c_z`, `components`, `fallback_panels`).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct AeroPointReport {
    /// The inputs, in interface units.
    #[serde(flatten)]
    pub inputs: PointInputs,
    /// The free stream's altitude \[km\] of a viscous point (or a surface's `p_pa`); absent
    /// from the JSON of an inviscid point (which has no altitude).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub altitude_km: Option<f64>,
    /// The result.
    #[serde(flatten)]
    pub point: AeroPoint,
}

/// The friction and heating of one component.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct ComponentViscous {
    /// The friction part of the component's c_drag.
    pub c_drag_friction: f64,
    /// The friction part of every coefficient of the component.
    pub friction: Coefficients,
    /// The largest panel heat flux of the component \[W/m²\] (`None` without a boundary layer).
    pub max_heat_flux_w_m2: Option<f64>,
}

/// The viscous part of a point result (its keys join the top level of [`AeroPoint`]'s JSON).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct ViscousSummary {
    /// The friction part of `c_drag` (included in it).
    pub c_drag_friction: f64,
    /// The friction part of every coefficient (included in the totals).
    pub friction: Coefficients,
    /// Fay–Riddell stagnation-point heat flux \[W/m²\] (`None` without a nose radius).
    pub stagnation_heat_flux_w_m2: Option<f64>,
    /// Sutton–Graves stagnation-point heat flux \[W/m²\] (`None` without a nose radius).
    pub stagnation_heat_flux_sutton_graves_w_m2: Option<f64>,
    /// Stagnation-point wall temperature \[K\] (`None` without a nose radius).
    pub stagnation_wall_temperature_k: Option<f64>,
    /// The largest heat flux: the stagnation point's and every panel's \[W/m²\].
    pub max_heat_flux_w_m2: Option<f64>,
    /// Panels with a turbulent boundary layer.
    pub turbulent_panels: usize,
    /// Free-stream dynamic pressure \[Pa\].
    pub dynamic_pressure_pa: f64,
    /// Free-stream unit Reynolds number ρV/μ \[1/m\].
    pub reynolds_per_m: f64,
    /// The viscous settings used.
    pub viscous_model: ViscousConfig,
    /// Per component, by name.
    pub friction_components: BTreeMap<String, ComponentViscous>,
}

/// The rate derivatives of the six coefficients (per unit non-dimensional rate, i.e. per
/// radian of p̂, q̂, r̂): `c_pitch_q` is C_m,q, `c_roll_p` C_l,p, `c_yaw_r` C_n,r, the others
/// the cross terms. Serializes flat (`rate_step`, `c_lift_p`, ..., `c_yaw_r`): the keys that
/// `ahv aero point --rates --json` adds and the columns of `ahv aero sweep --rates`.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize)]
pub struct RateDerivatives {
    /// The central-difference step in each non-dimensional rate.
    pub rate_step: f64,
    /// ∂C_L (wind axes, + up)/∂p̂ = p b/2V [1/rad].
    pub c_lift_p: f64,
    /// ∂C_L (wind axes, + up)/∂q̂ = q c/2V [1/rad].
    pub c_lift_q: f64,
    /// ∂C_L (wind axes, + up)/∂r̂ = r b/2V [1/rad].
    pub c_lift_r: f64,
    /// ∂C_D (wind axes)/∂p̂ = p b/2V [1/rad].
    pub c_drag_p: f64,
    /// ∂C_D (wind axes)/∂q̂ = q c/2V [1/rad].
    pub c_drag_q: f64,
    /// ∂C_D (wind axes)/∂r̂ = r b/2V [1/rad].
    pub c_drag_r: f64,
    /// ∂C_side (wind axes, + starboard)/∂p̂ = p b/2V [1/rad].
    pub c_side_p: f64,
    /// ∂C_side (wind axes, + starboard)/∂q̂ = q c/2V [1/rad].
    pub c_side_q: f64,
    /// ∂C_side (wind axes, + starboard)/∂r̂ = r b/2V [1/rad].
    pub c_side_r: f64,
    /// ∂C_l (body x, on b)/∂p̂ = p b/2V [1/rad].
    pub c_roll_p: f64,
    /// ∂C_l (body x, on b)/∂q̂ = q c/2V [1/rad].
    pub c_roll_q: f64,
    /// ∂C_l (body x, on b)/∂r̂ = r b/2V [1/rad].
    pub c_roll_r: f64,
    /// ∂C_m (body y, on c)/∂p̂ = p b/2V [1/rad].
    pub c_pitch_p: f64,
    /// ∂C_m (body y, on c)/∂q̂ = q c/2V [1/rad].
    pub c_pitch_q: f64,
    /// ∂C_m (body y, on c)/∂r̂ = r b/2V [1/rad].
    pub c_pitch_r: f64,
    /// ∂C_n (body z, on b)/∂p̂ = p b/2V [1/rad].
    pub c_yaw_p: f64,
    /// ∂C_n (body z, on b)/∂q̂ = q c/2V [1/rad].
    pub c_yaw_q: f64,
    /// ∂C_n (body z, on b)/∂r̂ = r b/2V [1/rad].
    pub c_yaw_r: f64,
}

impl RateDerivatives {
    /// The names of [`values`](Self::values): the JSON keys and CSV columns.
    pub const NAMES: [&'static str; 18] = [
        "c_lift_p",
        "c_lift_q",
        "c_lift_r",
        "c_drag_p",
        "c_drag_q",
        "c_drag_r",
        "c_side_p",
        "c_side_q",
        "c_side_r",
        "c_roll_p",
        "c_roll_q",
        "c_roll_r",
        "c_pitch_p",
        "c_pitch_q",
        "c_pitch_r",
        "c_yaw_p",
        "c_yaw_q",
        "c_yaw_r",
    ];

    /// From the body-axis derivative sums (p̂, q̂, r̂) at α, β.
    pub fn from_body(d: &[BodySums; 3], alpha_rad: f64, beta_rad: f64, step: f64) -> Self {
        let c = d.map(|s| Coefficients::from_body(&s, alpha_rad, beta_rad));
        RateDerivatives {
            rate_step: step,
            c_lift_p: c[0].c_lift,
            c_lift_q: c[1].c_lift,
            c_lift_r: c[2].c_lift,
            c_drag_p: c[0].c_drag,
            c_drag_q: c[1].c_drag,
            c_drag_r: c[2].c_drag,
            c_side_p: c[0].c_side,
            c_side_q: c[1].c_side,
            c_side_r: c[2].c_side,
            c_roll_p: c[0].c_roll,
            c_roll_q: c[1].c_roll,
            c_roll_r: c[2].c_roll,
            c_pitch_p: c[0].c_pitch,
            c_pitch_q: c[1].c_pitch,
            c_pitch_r: c[2].c_pitch,
            c_yaw_p: c[0].c_yaw,
            c_yaw_q: c[1].c_yaw,
            c_yaw_r: c[2].c_yaw,
        }
    }

    /// The eighteen derivatives in [`NAMES`](Self::NAMES) order.
    pub fn values(&self) -> [f64; 18] {
        [
            self.c_lift_p,
            self.c_lift_q,
            self.c_lift_r,
            self.c_drag_p,
            self.c_drag_q,
            self.c_drag_r,
            self.c_side_p,
            self.c_side_q,
            self.c_side_r,
            self.c_roll_p,
            self.c_roll_q,
            self.c_roll_r,
            self.c_pitch_p,
            self.c_pitch_q,
            self.c_pitch_r,
            self.c_yaw_p,
            self.c_yaw_q,
            self.c_yaw_r,
        ]
    }
}
