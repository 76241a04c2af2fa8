//! `aero_point`, `aero_sweep` and `aero_surface`: the panel aerodynamics of a vehicle (an
//! `ahv.Vehicle`, a configuration TOML text or file, or the default), with the CLI's JSON keys
//! and CSV column names, optionally with skin friction and heating (`viscous=True`, the CLI's
//! `--viscous`). The GIL is released while the Rust code runs.

use crate::convert::report_to_py;
use crate::errors::{InputError, aero_error};
use crate::source::vehicle_of;
use ahv::aero::MethodLaws;
use ahv::aero::sweep::{PointInputs, point_report};
use ahv::aero::vehicle::VehicleSource;
use ahv::aero::viscous::ViscousConfig;
use ahv::request::aero::{self as request, ViscousRequest};
use numpy::{IntoPyArray, PyArray1};
use pyo3::prelude::*;
use pyo3::types::PyDict;

/// The mesh source and pressure laws of a `vehicle` argument (see `source.rs`): its `[aero]`
/// methods, as `ahv aero --config` uses them.
fn prepare(vehicle: Option<&Bound<'_, PyAny>>) -> PyResult<(VehicleSource, MethodLaws)> {
    let cfg = vehicle_of(vehicle, "vehicle")?;
    let source = VehicleSource::new(&cfg.vehicle).map_err(aero_error)?;
    let laws = source.laws(&cfg.aero).map_err(aero_error)?;
    Ok((source, laws))
}

/// The viscous keywords (the CLI's flags, `_` for `-`), as the library's request.
struct ViscousKw<'a> {
    boundary_layer: &'a str,
    wall_temperature_k: Option<f64>,
    emissivity: Option<f64>,
    nose_radius_m: Option<f64>,
    transition_re_theta_over_mach: f64,
    axisymmetric: &'a str,
}

impl ViscousKw<'_> {
    /// The settings at `altitude_km` (the vehicle's nose radius unless given).
    fn config(&self, source: &VehicleSource, altitude_km: f64) -> PyResult<ViscousConfig> {
        ViscousRequest {
            boundary_layer: self.boundary_layer.to_string(),
            wall_temperature_k: self.wall_temperature_k,
            emissivity: self.emissivity,
            nose_radius_m: self.nose_radius_m,
            transition_re_theta_over_mach: self.transition_re_theta_over_mach,
            axisymmetric: self.axisymmetric.to_string(),
        }
        .config(altitude_km, Some(source.vehicle().nose_radius_m()))
        .map_err(|e| InputError::new_err(e.0))
    }
}

fn need_altitude<T>(viscous: bool, altitude_km: Option<T>) -> PyResult<Option<T>> {
    request::viscous_altitude(viscous, altitude_km).map_err(|e| InputError::new_err(e.0))
}

/// Panel aerodynamics of a vehicle at one flight condition (as ``ahv aero point --json``).
///
/// The coefficients are on the vehicle's reference quantities (``Vehicle.reference()``),
/// body and wind axes; angles in degrees. The GIL is released while the Rust code runs.
///
/// With ``viscous=True`` (needs ``altitude_km``) the coefficients include skin friction and
/// the dict gains the keys of ``ahv aero point --viscous --json``; the other viscous
/// keywords are the CLI's flags (``_`` for ``-``). With ``rates=True`` (the CLI's
/// ``--rates``) the dict gains the rate derivatives.
///
/// Parameters
/// ----------
/// vehicle : ahv.Vehicle, str, os.PathLike or None, default None
///     An ``ahv.Vehicle``, a configuration TOML text, a configuration file path, or ``None``
///     (the default vehicle); its ``[aero]`` methods are used, as by ``ahv aero --config``.
/// mach : float
///     Free-stream Mach number [1].
/// alpha_deg : float
///     Angle of attack [deg].
/// beta_deg : float, default 0.0
///     Sideslip angle [deg].
/// de1_deg, de2_deg : float, default 0.0
///     Elevon deflections [deg].
/// dr_deg : float, default 0.0
///     Rudder deflection [deg].
/// viscous : bool, default False
///     Add skin friction and heating (the CLI's ``--viscous``); needs ``altitude_km``.
/// altitude_km : float, optional
///     Altitude of the free stream [km], 0 to 86 (only with ``viscous=True``).
/// boundary_layer : {"transition", "laminar", "turbulent"}, default "transition"
///     The boundary-layer model (``--boundary-layer``).
/// wall_temperature_k : float, optional
///     A fixed wall temperature [K] (default: the radiative-equilibrium wall).
/// emissivity : float, optional
///     Emissivity of the radiative-equilibrium wall [1] (default 0.8); not with
///     ``wall_temperature_k``.
/// nose_radius_m : float, optional
///     Stagnation (nose) radius of the heating [m] (default: the vehicle's).
/// transition_re_theta_over_mach : float, default 200.0
///     Transition criterion Re_θ/M_e [1].
/// axisymmetric : {"mangler", "flat-plate"}, default "mangler"
///     The boundary layer on bodies of revolution.
/// rates : bool, default False
///     Add the rate derivatives (the CLI's ``--rates``).
/// rate_step : float, default 1e-4
///     Step of the nondimensional rates [1]; the default is
///     ``ahv.DEFAULTS["rate_step"]``, written as a literal so that Python shows it (a test
///     checks they agree).
///
/// Returns
/// -------
/// dict
///     The library's ``AeroPointReport``, the keys of ``ahv aero point --json``: the inputs
///     (``mach``, ``alpha_deg``, ...), ``c_lift``, ``c_drag``, ``c_side``, ``c_roll``,
///     ``c_pitch``, ``c_yaw`` (wind axes), ``c_x``, ``c_y``, ``c_z`` (body axes) [1],
///     ``fallback_panels`` (panels whose method used its fallback) and ``components`` (the
///     same per component). With ``viscous=True`` also ``altitude_km`` [km],
///     ``c_drag_friction`` [1], ``friction``, ``friction_components``,
///     ``stagnation_heat_flux_w_m2`` [W/m²], ``max_heat_flux_w_m2`` [W/m²], ... With
///     ``rates=True`` also ``rate_step`` and the rate derivatives ``c_lift_p``,
///     ``c_lift_q``, ..., ``c_yaw_r`` [1] (per unit p_hat = p b/2V, q_hat = q c/2V,
///     r_hat = r b/2V; ``c_pitch_q`` is C_m,q).
///
/// Raises
/// ------
/// ahv.InputError
///     For a bad flight condition, axis, method or viscous keyword, naming the field, its
///     value and the allowed range; ``viscous=True`` without ``altitude_km``, or
///     ``altitude_km`` without ``viscous=True``.
/// ahv.ConfigError
///     For an invalid vehicle configuration (every problem, with field, value and range).
///
/// Examples
/// --------
///     >>> r = ahv.aero_point(mach=8.0, alpha_deg=2.0)
///     >>> sorted(k for k in r if k.startswith("c_"))[:3]
///     ['c_drag', 'c_lift', 'c_pitch']
#[pyfunction]
#[pyo3(signature = (vehicle=None, *, mach, alpha_deg, beta_deg=0.0, de1_deg=0.0, de2_deg=0.0, dr_deg=0.0, viscous=false, altitude_km=None, boundary_layer=request::DEFAULT_BOUNDARY_LAYER, wall_temperature_k=None, emissivity=None, nose_radius_m=None, transition_re_theta_over_mach=request::DEFAULT_TRANSITION_RE_THETA_OVER_MACH, axisymmetric=request::DEFAULT_AXISYMMETRIC, rates=false, rate_step=request::DEFAULT_RATE_STEP), text_signature = "(vehicle=None, *, mach, alpha_deg, beta_deg=0.0, de1_deg=0.0, de2_deg=0.0, dr_deg=0.0, viscous=False, altitude_km=None, boundary_layer='transition', wall_temperature_k=None, emissivity=None, nose_radius_m=None, transition_re_theta_over_mach=200.0, axisymmetric='mangler', rates=False, rate_step=1e-4)")]
#[allow(clippy::too_many_arguments)]
fn aero_point<'py>(
    py: Python<'py>,
    vehicle: Option<&Bound<'py, PyAny>>,
    mach: f64,
    alpha_deg: f64,
    beta_deg: f64,
    de1_deg: f64,
    de2_deg: f64,
    dr_deg: f64,
    viscous: bool,
    altitude_km: Option<f64>,
    boundary_layer: &str,
    wall_temperature_k: Option<f64>,
    emissivity: Option<f64>,
    nose_radius_m: Option<f64>,
    transition_re_theta_over_mach: f64,
    axisymmetric: &str,
    rates: bool,
    rate_step: f64,
) -> PyResult<Bound<'py, PyDict>> {
    let (source, laws) = prepare(vehicle)?;
    let kw = ViscousKw {
        boundary_layer,
        wall_temperature_k,
        emissivity,
        nose_radius_m,
        transition_re_theta_over_mach,
        axisymmetric,
    };
    let altitude_km = need_altitude(viscous, altitude_km)?;
    let cfg = match altitude_km {
        Some(h) => Some((kw.config(&source, h)?, h)),
        None => None,
    };
    let inputs = PointInputs {
        mach,
        alpha_deg,
        beta_deg,
        de1_deg,
        de2_deg,
        dr_deg,
    };
    let report = py
        .detach(|| {
            let r = match &cfg {
                Some((c, h)) => {
                    ahv::aero::viscous::point_report_viscous(&source, &laws, c, *h, &inputs)
                }
                None => point_report(&source, &laws, &inputs),
            }?;
            match rates {
                true => r.with_rate_derivatives(&source, &laws, rate_step),
                false => Ok(r),
            }
        })
        .map_err(aero_error)?;
    report_to_py(py, &report)
}

/// Panel aerodynamics at one flight condition over the surface (as ``ahv aero surface --json``).
///
/// The point's report plus one value per panel, named as the VTU file's cell data, in the
/// file's cell order.
///
/// Parameters
/// ----------
/// vehicle : ahv.Vehicle, str, os.PathLike or None, default None
///     An ``ahv.Vehicle``, a configuration TOML text, a configuration file path, or ``None``
///     (the default vehicle); its ``[aero]`` methods are used, as by ``ahv aero --config``.
/// mach : float
///     Free-stream Mach number [1].
/// alpha_deg : float
///     Angle of attack [deg].
/// beta_deg : float, default 0.0
///     Sideslip angle [deg].
/// de1_deg, de2_deg : float, default 0.0
///     Elevon deflections [deg].
/// dr_deg : float, default 0.0
///     Rudder deflection [deg].
/// viscous : bool, default False
///     Add skin friction and heating (the CLI's ``--viscous``); needs ``altitude_km``.
/// altitude_km : float, optional
///     Altitude of the free stream [km], 0 to 86 (default 30 without ``viscous``).
/// boundary_layer : {"transition", "laminar", "turbulent"}, default "transition"
///     The boundary-layer model (``--boundary-layer``).
/// wall_temperature_k : float, optional
///     A fixed wall temperature [K] (default: the radiative-equilibrium wall).
/// emissivity : float, optional
///     Emissivity of the radiative-equilibrium wall [1] (default 0.8); not with
///     ``wall_temperature_k``.
/// nose_radius_m : float, optional
///     Stagnation (nose) radius of the heating [m] (default: the vehicle's).
/// transition_re_theta_over_mach : float, default 200.0
///     Transition criterion Re_θ/M_e [1].
/// axisymmetric : {"mangler", "flat-plate"}, default "mangler"
///     The boundary layer on bodies of revolution.
///
/// Returns
/// -------
/// dict
///     The keys of ``ahv aero surface --json``: the point's keys as ``aero_point``,
///     ``altitude_km`` [km] (default 30 without ``viscous``), ``cells``, ``cell_data``;
///     plus ``panels``: a dict of numpy arrays, one value per panel, named as the VTU file's
///     cell data: ``component`` (the panel's index into ``component_names``), ``cp`` [1],
///     ``p_pa`` [Pa], and with ``viscous=True`` ``cf`` [1], ``tau_w_pa`` [Pa],
///     ``heat_flux_w_m2`` [W/m²], ``t_wall_k`` [K], ``running_length_m`` [m],
///     ``turbulent`` (0 or 1).
///
/// Raises
/// ------
/// ahv.InputError
///     For a bad flight condition, method or viscous keyword, naming the field, its value
///     and the allowed range; ``viscous=True`` without ``altitude_km``.
/// ahv.ConfigError
///     For an invalid vehicle configuration (every problem, with field, value and range).
#[pyfunction]
#[pyo3(signature = (vehicle=None, *, mach, alpha_deg, beta_deg=0.0, de1_deg=0.0, de2_deg=0.0, dr_deg=0.0, viscous=false, altitude_km=None, boundary_layer=request::DEFAULT_BOUNDARY_LAYER, wall_temperature_k=None, emissivity=None, nose_radius_m=None, transition_re_theta_over_mach=request::DEFAULT_TRANSITION_RE_THETA_OVER_MACH, axisymmetric=request::DEFAULT_AXISYMMETRIC), text_signature = "(vehicle=None, *, mach, alpha_deg, beta_deg=0.0, de1_deg=0.0, de2_deg=0.0, dr_deg=0.0, viscous=False, altitude_km=None, boundary_layer='transition', wall_temperature_k=None, emissivity=None, nose_radius_m=None, transition_re_theta_over_mach=200.0, axisymmetric='mangler')")]
#[allow(clippy::too_many_arguments)]
fn aero_surface<'py>(
    py: Python<'py>,
    vehicle: Option<&Bound<'py, PyAny>>,
    mach: f64,
    alpha_deg: f64,
    beta_deg: f64,
    de1_deg: f64,
    de2_deg: f64,
    dr_deg: f64,
    viscous: bool,
    altitude_km: Option<f64>,
    boundary_layer: &str,
    wall_temperature_k: Option<f64>,
    emissivity: Option<f64>,
    nose_radius_m: Option<f64>,
    transition_re_theta_over_mach: f64,
    axisymmetric: &str,
) -> PyResult<Bound<'py, PyDict>> {
    let (source, laws) = prepare(vehicle)?;
    let kw = ViscousKw {
        boundary_layer,
        wall_temperature_k,
        emissivity,
        nose_radius_m,
        transition_re_theta_over_mach,
        axisymmetric,
    };
    let h = need_altitude(viscous, altitude_km)?.unwrap_or(30.0);
    let cfg = if viscous {
        Some(kw.config(&source, h)?)
    } else {
        None
    };
    let inputs = PointInputs {
        mach,
        alpha_deg,
        beta_deg,
        de1_deg,
        de2_deg,
        dr_deg,
    };
    let (sp, report) = py
        .detach(|| ahv::aero::viscous::surface_report(&source, &laws, cfg.as_ref(), h, &inputs))
        .map_err(aero_error)?;
    let out = report_to_py(py, &report)?;
    let panels = PyDict::new(py);
    for (name, col) in sp.cell_data() {
        panels.set_item(name, col.into_pyarray(py))?;
    }
    out.set_item("panels", panels)?;
    Ok(out)
}

/// Panel aerodynamics on a tensor grid (superposed), as ``ahv aero sweep``.
///
/// Rows in the nested order of the axes (Mach outermost). Runs on the rayon pool with the
/// GIL released; the result does not depend on the number of threads.
///
/// Parameters
/// ----------
/// vehicle : ahv.Vehicle, str, os.PathLike or None, default None
///     An ``ahv.Vehicle``, a configuration TOML text, a configuration file path, or ``None``
///     (the default vehicle); its ``[aero]`` methods are used, as by ``ahv aero --config``.
/// mach : sequence of float
///     Mach numbers [1].
/// alpha_deg : sequence of float
///     Angles of attack [deg].
/// beta_deg : sequence of float, default (0.0,)
///     Sideslip angles [deg].
/// de1_deg, de2_deg : sequence of float, default (0.0,)
///     Elevon deflections [deg].
/// dr_deg : sequence of float, default (0.0,)
///     Rudder deflections [deg].
/// viscous : bool, default False
///     Add skin friction and heating (the CLI's ``--viscous``); needs ``altitude_km``.
/// altitude_km : sequence of float, optional
///     Altitudes of the free stream [km], 0 to 86: the outermost axis (only with
///     ``viscous=True``).
/// boundary_layer : {"transition", "laminar", "turbulent"}, default "transition"
///     The boundary-layer model (``--boundary-layer``).
/// wall_temperature_k : float, optional
///     A fixed wall temperature [K] (default: the radiative-equilibrium wall).
/// emissivity : float, optional
///     Emissivity of the radiative-equilibrium wall [1] (default 0.8); not with
///     ``wall_temperature_k``.
/// nose_radius_m : float, optional
///     Stagnation (nose) radius of the heating [m] (default: the vehicle's).
/// transition_re_theta_over_mach : float, default 200.0
///     Transition criterion Re_θ/M_e [1].
/// axisymmetric : {"mangler", "flat-plate"}, default "mangler"
///     The boundary layer on bodies of revolution.
/// rates : bool, default False
///     Add the rate derivatives (the CLI's ``--rates``).
/// rate_step : float, default 1e-4
///     Step of the nondimensional rates [1]; the default is
///     ``ahv.DEFAULTS["rate_step"]``, written as a literal so that Python shows it (a test
///     checks they agree).
///
/// Returns
/// -------
/// dict
///     numpy arrays named as the CSV columns of ``ahv aero sweep``: ``mach`` [1],
///     ``alpha_deg``, ``beta_deg``, ``de1_deg``, ``de2_deg``, ``dr_deg`` [deg], ``c_lift``,
///     ``c_drag``, ``c_side``, ``c_roll``, ``c_pitch``, ``c_yaw`` [1] and
///     ``fallback_panels`` (int). With ``viscous=True`` and an ``altitude_km`` list the
///     columns of ``ahv aero sweep --viscous``: ``altitude_km`` [km] first and
///     ``c_drag_friction`` [1] after the coefficients (which include friction). With
///     ``rates=True`` the 18 rate-derivative columns ``c_lift_p`` ... ``c_yaw_r`` [1] of
///     ``ahv aero sweep --rates`` follow (before ``fallback_panels``).
///
/// Raises
/// ------
/// ahv.InputError
///     For a bad flight condition, axis, method or viscous keyword, naming the field, its
///     value and the allowed range; ``viscous=True`` without ``altitude_km``, or
///     ``altitude_km`` without ``viscous=True``; an empty or non-finite axis.
/// ahv.ConfigError
///     For an invalid vehicle configuration (every problem, with field, value and range).
#[pyfunction]
#[pyo3(signature = (vehicle=None, *, mach, alpha_deg, beta_deg=vec![0.0], de1_deg=vec![0.0], de2_deg=vec![0.0], dr_deg=vec![0.0], viscous=false, altitude_km=None, boundary_layer=request::DEFAULT_BOUNDARY_LAYER, wall_temperature_k=None, emissivity=None, nose_radius_m=None, transition_re_theta_over_mach=request::DEFAULT_TRANSITION_RE_THETA_OVER_MACH, axisymmetric=request::DEFAULT_AXISYMMETRIC, rates=false, rate_step=request::DEFAULT_RATE_STEP), text_signature = "(vehicle=None, *, mach, alpha_deg, beta_deg=[0.0], de1_deg=[0.0], de2_deg=[0.0], dr_deg=[0.0], viscous=False, altitude_km=None, boundary_layer='transition', wall_temperature_k=None, emissivity=None, nose_radius_m=None, transition_re_theta_over_mach=200.0, axisymmetric='mangler', rates=False, rate_step=1e-4)")]
#[allow(clippy::too_many_arguments)]
fn aero_sweep<'py>(
    py: Python<'py>,
    vehicle: Option<&Bound<'py, PyAny>>,
    mach: Vec<f64>,
    alpha_deg: Vec<f64>,
    beta_deg: Vec<f64>,
    de1_deg: Vec<f64>,
    de2_deg: Vec<f64>,
    dr_deg: Vec<f64>,
    viscous: bool,
    altitude_km: Option<Vec<f64>>,
    boundary_layer: &str,
    wall_temperature_k: Option<f64>,
    emissivity: Option<f64>,
    nose_radius_m: Option<f64>,
    transition_re_theta_over_mach: f64,
    axisymmetric: &str,
    rates: bool,
    rate_step: f64,
) -> PyResult<Bound<'py, PyDict>> {
    let (source, laws) = prepare(vehicle)?;
    let kw = ViscousKw {
        boundary_layer,
        wall_temperature_k,
        emissivity,
        nose_radius_m,
        transition_re_theta_over_mach,
        axisymmetric,
    };
    let altitudes = need_altitude(viscous, altitude_km)?;
    let cfg = match &altitudes {
        Some(alts) => {
            let mut cfg = None;
            for &h in alts {
                cfg = Some(kw.config(&source, h)?);
            }
            cfg
        }
        None => None,
    };
    let grid = ahv::pipeline::AeroGrid {
        mach,
        alpha_deg,
        beta_deg,
        de1_deg,
        de2_deg,
        dr_deg,
    };
    grid.sweep_axes().validate().map_err(aero_error)?;
    let step = if rates {
        ahv::aero::rates::validate_step(rate_step).map_err(aero_error)?;
        Some(rate_step)
    } else {
        None
    };
    let db = py
        .detach(|| match (&cfg, &altitudes) {
            (Some(c), Some(alts)) => ahv::pipeline::viscous_aero_database_with_rates(
                &source,
                &laws,
                c,
                alts,
                &grid,
                step,
                &|_| {},
            ),
            _ => ahv::pipeline::aero_database_with_rates(&source, &laws, &grid, step, &|_| {}),
        })
        .map_err(crate::errors::pipeline_error)?;
    let out = PyDict::new(py);
    for (name, col) in db.float_columns() {
        out.set_item(name, col.into_pyarray(py))?;
    }
    let fb: Vec<i64> = db.fallback_panels.iter().map(|&n| n as i64).collect();
    let fb: Bound<'py, PyArray1<i64>> = fb.into_pyarray(py);
    out.set_item("fallback_panels", fb)?;
    Ok(out)
}

/// Registers the aero functions.
pub(crate) fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(aero_point, m)?)?;
    m.add_function(wrap_pyfunction!(aero_surface, m)?)?;
    m.add_function(wrap_pyfunction!(aero_sweep, m)?)?;
    Ok(())
}
