//! The options of the aero commands (`ahv aero point|sweep|surface`, `ahv.aero_point`,
//! `ahv.aero_sweep`, `ahv.aero_surface`): the viscous model's words and numbers with their
//! defaults, the altitude it needs, and the rate derivatives' step.

use super::invalid;
use crate::error::InputError;
use ahv_aero::viscous::{AxisymmetricModel, BoundaryLayerModel, ViscousConfig, ViscousInputs};

/// The default boundary layer, as the front ends spell it (`ViscousInputs::default()`'s).
pub const DEFAULT_BOUNDARY_LAYER: &str = "transition";
/// The default boundary layer on bodies of revolution (`ViscousInputs::default()`'s).
pub const DEFAULT_AXISYMMETRIC: &str = "mangler";
/// The default transition criterion Re_θ/M_e.
pub const DEFAULT_TRANSITION_RE_THETA_OVER_MACH: f64 =
    ahv_aero::viscous::DEFAULT_TRANSITION_RE_THETA_OVER_MACH;
/// The default central-difference step of the rate derivatives (in p̂, q̂, r̂).
pub const DEFAULT_RATE_STEP: f64 = ahv_aero::rates::RATE_STEP;

/// The viscous options as the front ends take them: words for the two models, numbers for
/// the rest (`None`: the model's default).
#[derive(Clone, Debug, PartialEq)]
pub struct ViscousRequest {
    /// `laminar`, `turbulent` or `transition`.
    pub boundary_layer: String,
    /// A fixed wall temperature \[K\]; `None`: radiative equilibrium.
    pub wall_temperature_k: Option<f64>,
    /// Emissivity of the radiative-equilibrium wall; not with `wall_temperature_k`.
    pub emissivity: Option<f64>,
    /// Stagnation radius \[m\]; `None`: the vehicle's.
    pub nose_radius_m: Option<f64>,
    /// Transition criterion Re_θ/M_e.
    pub transition_re_theta_over_mach: f64,
    /// `mangler` or `flat-plate`.
    pub axisymmetric: String,
}

impl Default for ViscousRequest {
    fn default() -> Self {
        ViscousRequest {
            boundary_layer: DEFAULT_BOUNDARY_LAYER.to_string(),
            wall_temperature_k: None,
            emissivity: None,
            nose_radius_m: None,
            transition_re_theta_over_mach: DEFAULT_TRANSITION_RE_THETA_OVER_MACH,
            axisymmetric: DEFAULT_AXISYMMETRIC.to_string(),
        }
    }
}

impl ViscousRequest {
    /// The library's inputs (the words parsed).
    ///
    /// # Errors
    /// A word that is not one of the allowed, naming the field.
    pub fn inputs(&self) -> Result<ViscousInputs, InputError> {
        let boundary_layer = self
            .boundary_layer
            .parse::<BoundaryLayerModel>()
            .map_err(|e| InputError(format!("boundary_layer = {e}")))?;
        let axisymmetric = self
            .axisymmetric
            .parse::<AxisymmetricModel>()
            .map_err(|e| InputError(format!("axisymmetric = {e}")))?;
        Ok(ViscousInputs {
            axisymmetric,
            boundary_layer,
            wall_temperature_k: self.wall_temperature_k,
            emissivity: self.emissivity,
            nose_radius_m: self.nose_radius_m,
            transition_re_theta_over_mach: self.transition_re_theta_over_mach,
        })
    }

    /// The validated settings at `altitude_km`, the nose radius `vehicle_nose_radius_m` where
    /// none was given (`None` for a mesh: no stagnation heating).
    ///
    /// # Errors
    /// As [`Self::inputs`], and any value out of range (`ViscousInputs::config`).
    pub fn config(
        &self,
        altitude_km: f64,
        vehicle_nose_radius_m: Option<f64>,
    ) -> Result<ViscousConfig, InputError> {
        self.inputs()?
            .config(altitude_km, vehicle_nose_radius_m)
            .map_err(|e| InputError(e.to_string()))
    }
}

/// The altitude of the viscous model's free stream: required with `viscous`, refused without
/// it (the inviscid coefficients do not depend on altitude, so an altitude alone would be
/// silently unused).
///
/// # Errors
/// `viscous` without an altitude, or an altitude without `viscous`.
pub fn viscous_altitude<T>(viscous: bool, altitude_km: Option<T>) -> Result<Option<T>, InputError> {
    match (viscous, altitude_km) {
        (true, None) => Err(InputError(
            "viscous needs altitude_km (the free stream's altitude, 0 to 86 km)".to_string(),
        )),
        (false, Some(_)) => Err(InputError(
            "altitude_km is the viscous model's free stream: allowed only with viscous".to_string(),
        )),
        (_, a) => Ok(a),
    }
}

/// The rate derivatives' step: `Some(step)` with `rates`, `None` without.
///
/// # Errors
/// A step outside `ahv_aero::rates::RATE_STEP_RANGE`.
pub fn rate_step(rates: bool, step: f64) -> Result<Option<f64>, InputError> {
    if !rates {
        return Ok(None);
    }
    ahv_aero::rates::validate_step(step).map_err(|e| InputError(e.to_string()))?;
    Ok(Some(step))
}

/// `field = value: allowed finite and > 0`: a reference length or area of a mesh.
pub fn positive(field: &str, value: f64) -> Result<f64, InputError> {
    if value.is_finite() && value > 0.0 {
        Ok(value)
    } else {
        Err(invalid(field, value, "finite and > 0"))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_default_words_are_the_library_defaults() {
        let d = ViscousRequest::default().inputs().unwrap();
        assert_eq!(d, ViscousInputs::default());
    }

    #[test]
    fn the_altitude_goes_with_viscous_only() {
        assert!(viscous_altitude(true, Some(30.0)).is_ok());
        assert!(viscous_altitude::<f64>(false, None).is_ok());
        let a = viscous_altitude::<f64>(true, None).unwrap_err().0;
        let b = viscous_altitude(false, Some(30.0)).unwrap_err().0;
        assert!(
            a.contains("altitude_km") && b.contains("altitude_km"),
            "{a} / {b}"
        );
    }

    #[test]
    fn a_bad_word_names_its_field() {
        let r = ViscousRequest {
            boundary_layer: "wavy".into(),
            ..ViscousRequest::default()
        };
        assert!(
            r.inputs()
                .unwrap_err()
                .0
                .starts_with("boundary_layer = \"wavy\"")
        );
        assert!(
            rate_step(true, 0.5)
                .unwrap_err()
                .0
                .starts_with("rate_step = 0.5")
        );
        assert_eq!(rate_step(false, 0.5).unwrap(), None);
    }
}
