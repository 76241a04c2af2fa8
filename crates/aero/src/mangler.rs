//! Mangler's equivalent length of a body of revolution (the derivation is item 5 of the
//! [`crate::viscous`] module docs): per panel station, the ratios the boundary layer of a
//! `kind = "revolution"` component runs at. Re-exported from [`crate::viscous`]; the vehicle
//! source computes them per panel.

use crate::kernel::EquivalentLength;
use ahv_geometry::components::RevolutionProfile;

/// Exponent m of the laminar power law c_f ∝ Re_θ^{−m} (Blasius: c_f Re_θ = 0.441).
pub const MANGLER_M_LAMINAR: f64 = 1.0;
/// Exponent m of the turbulent power law c_f ∝ Re_θ^{−m} (the 1/7-power profile's law, which
/// on a plate gives c_f ∝ Re_x^{−1/5}).
pub const MANGLER_M_TURBULENT: f64 = 0.25;

/// Mangler's equivalent flat-plate length over the arc length, x_eq/x, at axial station `x_m`
/// (from the nose) of the body of revolution `profile`, for the power law c_f ∝ Re_θ^{−m}:
/// x_eq = ∫₀ˣ r(ξ)^{1+m} dξ / r(x)^{1+m}, ξ and x arc lengths along the meridian (module docs).
/// At the nose (x = 0) the limit: 1/(2 + m) for a pointed nose, 1 for a blunt one; 1 where the
/// ratio is not finite (a station with r = 0 behind the nose, where there is no surface).
pub fn mangler_length_ratio(profile: &RevolutionProfile, x_m: f64, m: f64) -> f64 {
    let p = 1.0 + m;
    let arc = profile.arc_length_m(x_m);
    if arc <= 0.0 {
        return if profile.radius_m(0.0) == 0.0 {
            1.0 / (1.0 + p)
        } else {
            1.0
        };
    }
    let ratio = profile.radius_power_integral(x_m, p) / (profile.radius_m(x_m).powf(p) * arc);
    if ratio.is_finite() && ratio > 0.0 {
        ratio
    } else {
        1.0
    }
}

/// [`mangler_length_ratio`] of the laminar (m = 1) and turbulent (m = 1/4) laws at `x_m`.
pub fn equivalent_length(profile: &RevolutionProfile, x_m: f64) -> EquivalentLength {
    EquivalentLength {
        laminar: mangler_length_ratio(profile, x_m, MANGLER_M_LAMINAR),
        turbulent: mangler_length_ratio(profile, x_m, MANGLER_M_TURBULENT),
    }
}
