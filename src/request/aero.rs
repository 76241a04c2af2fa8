//! The options of the aero commands (`ahv aero point|sweep|surface`, `ahv.aero_point`,
//! `ahv.aero_sweep`, `ahv.aero_surface`): the viscous model's words and numbers with their
//! defaults, the altitude it needs, and the rate derivatives' step.

use super::invalid;
use crate::error::{InputError, input_error};
use ahv_aero::RefGeometry;
use ahv_aero::config::{AeroConfig, MethodLaws, SideMethods};
use ahv_aero::methods::Method;
use ahv_aero::sweep::MeshSource;
use ahv_aero::vehicle::{StlSource, VehicleSource};
use ahv_aero::viscous::{AxisymmetricModel, BoundaryLayerModel, ViscousConfig, ViscousInputs};
use anyhow::Result;
use std::collections::BTreeMap;
use std::path::PathBuf;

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

/// Where the geometry of an aero command comes from: the vehicle of a configuration file (the
/// default vehicle without one), or STL mesh parts.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct SourceRequest {
    /// The vehicle configuration file (`--config`).
    pub config: Option<PathBuf>,
    /// STL parts instead of the vehicle (`--mesh`).
    pub mesh: Option<MeshRequest>,
}

/// STL mesh parts with their reference quantities and pressure methods (`ahv aero --mesh`).
#[derive(Clone, Debug, PartialEq)]
pub struct MeshRequest {
    /// `FILE.stl` (one part named `mesh`) or `NAME=FILE.stl` per part.
    pub parts: Vec<String>,
    /// Reference area \[m²\].
    pub sref: f64,
    /// Reference chord \[m\].
    pub cref: f64,
    /// Reference span \[m\].
    pub bref: f64,
    /// Moment reference point `X,Y,Z` \[m\] in the mesh frame.
    pub moment_ref: String,
    /// Windward methods: `METHOD` for every part, `NAME=METHOD` for one.
    pub windward: Vec<String>,
    /// Leeward methods, in the same forms.
    pub leeward: Vec<String>,
}

/// A loaded geometry source with its pressure laws and a description for the sidecar.
pub struct LoadedSource {
    /// The panels.
    pub source: Box<dyn MeshSource>,
    /// The pressure laws of each component.
    pub laws: MethodLaws,
    /// What the source is (the sweep sidecar's `geometry`).
    pub description: serde_json::Value,
    /// The vehicle's stagnation radius (none for a mesh).
    pub nose_radius_m: Option<f64>,
    /// An open or degenerate STL surface (it runs, and says so).
    pub warnings: Vec<String>,
}

fn parse_method(flag: &str, text: &str) -> Result<Method> {
    text.parse::<Method>()
        .map_err(|e| input_error(format!("--{flag}: {e}")))
}

/// The parts of `--mesh`: `(name, path)`, a bare `FILE` named [`StlSource::COMPONENT`] (then
/// the only part).
fn mesh_parts(given: &[String]) -> Result<Vec<(String, PathBuf)>> {
    let parts: Vec<(String, PathBuf)> = given
        .iter()
        .map(|g| match g.split_once('=') {
            Some((name, file)) => (name.trim().to_string(), PathBuf::from(file)),
            None => (StlSource::COMPONENT.to_string(), PathBuf::from(g)),
        })
        .collect();
    if parts.len() > 1 && given.iter().any(|g| !g.contains('=')) {
        return Err(input_error(format!(
            "--mesh {given:?}: with several meshes each must be NAME=FILE.stl"
        )));
    }
    Ok(parts)
}

/// The methods of each part from `--windward` / `--leeward`: `METHOD` for every part,
/// `NAME=METHOD` for one (naming a part that exists).
fn part_methods(args: &MeshRequest, names: &[String]) -> Result<BTreeMap<String, SideMethods>> {
    let pick = |flag: &str, given: &[String], default: &str| -> Result<BTreeMap<String, Method>> {
        let mut all = parse_method(flag, default)?;
        let mut named = BTreeMap::new();
        for g in given {
            match g.split_once('=') {
                None => all = parse_method(flag, g)?,
                Some((name, m)) => {
                    let name = name.trim();
                    if !names.iter().any(|n| n == name) {
                        return Err(input_error(format!(
                            "--{flag} {g}: no mesh part named {name:?} (parts: {})",
                            names.join(", ")
                        )));
                    }
                    named.insert(name.to_string(), parse_method(flag, m)?);
                }
            }
        }
        Ok(names
            .iter()
            .map(|n| (n.clone(), named.get(n).copied().unwrap_or(all)))
            .collect())
    };
    let w = pick("windward", &args.windward, "newtonian")?;
    let l = pick("leeward", &args.leeward, "prandtl-meyer")?;
    Ok(names
        .iter()
        .map(|n| {
            (
                n.clone(),
                SideMethods {
                    windward: w[n],
                    leeward: l[n],
                },
            )
        })
        .collect())
}

/// Loads the geometry source of `req` with its pressure laws.
///
/// # Errors
/// A configuration or mesh file that cannot be read or is invalid, bad reference quantities or
/// methods (bad input).
pub fn load_source(args: &SourceRequest) -> Result<LoadedSource> {
    if let Some(args) = &args.mesh {
        let parts = mesh_parts(&args.parts)?;
        let coords: Vec<f64> = args
            .moment_ref
            .split(',')
            .map(|s| s.trim().parse::<f64>())
            .collect::<std::result::Result<_, _>>()
            .unwrap_or_default();
        if coords.len() != 3 || !coords.iter().all(|v| v.is_finite()) {
            return Err(input_error(format!(
                "--moment-ref {:?}: expected three finite numbers X,Y,Z [m]",
                args.moment_ref
            )));
        }
        let reference = RefGeometry {
            s_m2: positive("sref", args.sref)?,
            c_m: positive("cref", args.cref)?,
            b_m: positive("bref", args.bref)?,
            moment_ref_m: ahv_aero::nalgebra::Vector3::new(coords[0], coords[1], coords[2]),
        };
        let names: Vec<String> = parts.iter().map(|(n, _)| n.clone()).collect();
        let methods = part_methods(args, &names)?;
        let mut readers = Vec::with_capacity(parts.len());
        for (name, path) in &parts {
            let file = std::fs::File::open(path)
                .map_err(|e| input_error(format!("--mesh {name}={}: {e}", path.display())))?;
            readers.push((name.clone(), std::io::BufReader::new(file)));
        }
        let source = StlSource::read_parts(readers, reference)
            .map_err(|e| input_error(format!("--mesh: {e}")))?;
        let mut config = AeroConfig::default();
        config.components.extend(methods);
        let laws = MethodLaws::new(&config, source.component_names())
            .map_err(|e| input_error(e.to_string()))?;
        let files: Vec<String> = parts.iter().map(|(_, p)| p.display().to_string()).collect();
        let mut description = serde_json::json!({
            "source": "mesh",
            "mesh": if files.len() == 1 { serde_json::json!(files[0]) } else { serde_json::json!(files) },
            "panel_count": source.panel_count(),
            "reference": {
                "s_m2": reference.s_m2, "c_m": reference.c_m, "b_m": reference.b_m,
                "moment_ref_m": coords,
            },
            "aero": config,
        });
        if !source.warnings().is_empty() {
            description["warnings"] = serde_json::json!(source.warnings());
        }
        if parts.len() > 1 || parts[0].0 != StlSource::COMPONENT {
            description["parts"] = source
                .parts()
                .iter()
                .zip(&files)
                .map(|((name, n), file)| serde_json::json!({"name": name, "file": file, "panel_count": n}))
                .collect();
        }
        return Ok(LoadedSource {
            warnings: source.warnings().to_vec(),
            source: Box::new(source),
            laws,
            description,
            nose_radius_m: None,
        });
    }
    let (vehicle, aero) = match &args.config {
        Some(path) => {
            let cfg = super::read_valid_config(Some(path))?;
            (cfg.vehicle, cfg.aero)
        }
        None => (ahv_geometry::Vehicle::default(), AeroConfig::default()),
    };
    let source = VehicleSource::new(&vehicle).map_err(|e| input_error(e.to_string()))?;
    let laws = source.laws(&aero).map_err(|e| input_error(e.to_string()))?;
    let aero = laws.config().clone();
    let description =
        crate::outputs::aero::vehicle_description(args.config.as_deref(), &source, &aero);
    Ok(LoadedSource {
        warnings: Vec::new(),
        nose_radius_m: Some(source.vehicle().nose_radius_m()),
        source: Box::new(source),
        laws,
        description,
    })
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
