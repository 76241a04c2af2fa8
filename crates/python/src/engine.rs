//! `engine_point` and `engine_sweep`: the scramjet model (`ahv-scramjet`) from Python, with the
//! CLI's keys and status words. The GIL is released while the engine runs.

use crate::convert::report_to_py;
use crate::errors::scramjet_error;
use crate::source::vehicle_of;
use ahv::scramjet::{Engine, EngineInputs};
use numpy::IntoPyArray;
use pyo3::prelude::*;
use pyo3::types::PyDict;

/// The engine of a `vehicle` argument (an `ahv.Vehicle`, a configuration TOML text, a
/// configuration file path, or `None` for the default vehicle; see `source.rs`).
pub(crate) fn engine_of(vehicle: Option<&Bound<'_, PyAny>>, arg: &str) -> PyResult<Engine> {
    vehicle_of(vehicle, arg)?.engine.ok_or_else(|| {
        crate::errors::ConfigError::new_err(format!(
            "{arg}: this vehicle has no engine (a vehicle from [[vehicle.components]], such as \
             the winged-cone preset, is aero only)"
        ))
    })
}

/// The scramjet at one operating point, as ``ahv engine point --json``.
///
/// The status is a word, never an exception: ``"ok"``, ``"choked"``, ``"unstarted"``,
/// ``"no_ignition"`` or ``"out_of_range"``; values a status leaves undefined are ``None``.
/// The GIL is released while the engine runs.
///
/// Parameters
/// ----------
/// vehicle : ahv.Vehicle, str, os.PathLike or None, default None
///     An ``ahv.Vehicle``, a configuration TOML text, a configuration file path, or ``None``
///     (the default vehicle); its ``[engine]`` model is used.
/// mach : float
///     Free-stream Mach number [1].
/// alpha_deg : float, default 0.0
///     Angle of attack [deg].
/// beta_deg : float, default 0.0
///     Sideslip angle [deg].
/// altitude_km : float
///     Geometric altitude [km], 0 to 86 (US Standard Atmosphere 1976).
/// phi : float
///     Fuel equivalence ratio (the throttle δT) [1], >= 0.
///
/// Returns
/// -------
/// dict
///     The library's ``EnginePointReport``, the keys of ``ahv engine point --json``: the
///     inputs, ``status``, ``mode`` (``"scram"``/``"ram"`` for a dual-mode engine),
///     ``unstart_reason``, ``stations`` (one dict per station: ``name``, ``x_m`` [m],
///     ``mach``, ``p_pa`` [Pa], ``t_k`` [K], ``pt_pa`` [Pa], ``tt_k`` [K],
///     ``velocity_m_s`` [m/s], ``density_kg_m3`` [kg/m³], ``area_m2`` [m²],
///     ``mass_flow_kg_s`` [kg/s], ``stream_thrust_n`` [N]), ``dynamic_pressure_pa`` [Pa],
///     the mass flows ``air_mass_flow_kg_s``, ``fuel_flow_kg_s`` [kg/s], ``phi_choke`` [1],
///     the thrusts ``thrust_uninstalled_n``, ``thrust_afterbody_n``, ``thrust_n`` [N],
///     ``isp_s`` [s] and the coefficient parts of Eqs. 8-13 (``c_thrust_c``, ``c_thrust_n``,
///     ``c_lift_e``, ``c_drag_e``, ``c_pitch_e`` [1]).
///
/// Raises
/// ------
/// ahv.InputError
///     For a bad input (Mach, angle, altitude outside 0 to 86 km, phi), naming the field,
///     its value and the allowed range.
/// ahv.ConfigError
///     For an invalid engine configuration, or a vehicle without an engine (a vehicle from
///     ``[[vehicle.components]]``, such as the winged-cone preset, is aero only).
///
/// Examples
/// --------
///     >>> ahv.engine_point(mach=8.0, altitude_km=26.0, phi=0.5)["status"]
///     'ok'
#[pyfunction]
#[pyo3(signature = (vehicle=None, *, mach, alpha_deg=0.0, beta_deg=0.0, altitude_km, phi))]
fn engine_point<'py>(
    py: Python<'py>,
    vehicle: Option<&Bound<'py, PyAny>>,
    mach: f64,
    alpha_deg: f64,
    beta_deg: f64,
    altitude_km: f64,
    phi: f64,
) -> PyResult<Bound<'py, PyDict>> {
    let engine = engine_of(vehicle, "vehicle")?;
    let inputs = EngineInputs {
        mach,
        alpha_deg,
        beta_deg,
        altitude_km,
        phi,
    };
    let report = py
        .detach(|| engine.point_report(&inputs))
        .map_err(scramjet_error)?;
    report_to_py(py, &report)
}

/// A column that can miss values: a `numpy.ma.MaskedArray` of float64, masked (mask `True`)
/// where the value is `None`; the data under the mask is 0.0, never NaN.
fn masked<'py>(
    py: Python<'py>,
    values: impl Iterator<Item = Option<f64>>,
) -> PyResult<Bound<'py, PyAny>> {
    let (data, mask): (Vec<f64>, Vec<bool>) =
        values.map(|v| (v.unwrap_or(0.0), v.is_none())).unzip();
    let kwargs = PyDict::new(py);
    kwargs.set_item("mask", mask.into_pyarray(py))?;
    py.import("numpy.ma")?
        .getattr("MaskedArray")?
        .call((data.into_pyarray(py),), Some(&kwargs))
}

/// The scramjet on a tensor grid, as ``ahv engine sweep``.
///
/// Rows nested mach, alpha, beta, altitude, phi (mach outermost). The GIL is released while
/// the engine runs.
///
/// Parameters
/// ----------
/// vehicle : ahv.Vehicle, str, os.PathLike or None, default None
///     An ``ahv.Vehicle``, a configuration TOML text, a configuration file path, or ``None``
///     (the default vehicle); its ``[engine]`` model is used.
/// mach : sequence of float
///     Free-stream Mach numbers [1].
/// alpha_deg : sequence of float
///     Angles of attack [deg].
/// beta_deg : sequence of float
///     Sideslip angles [deg].
/// altitude_km : sequence of float
///     Geometric altitudes [km], 0 to 86.
/// phi : sequence of float
///     Fuel equivalence ratios (throttle δT) [1], >= 0.
///
/// Returns
/// -------
/// dict
///     The columns with the CSV header of ``ahv engine sweep``, in its order. The inputs
///     (``mach`` [1], ``alpha_deg``, ``beta_deg`` [deg], ``altitude_km`` [km], ``phi``
///     [1]) and ``dynamic_pressure_pa`` [Pa] are numpy float64 arrays; every column a status
///     can leave without a value (``c_thrust_c``, ``c_thrust_n``, ``c_lift_e``,
///     ``c_drag_e``, ``c_pitch_e`` [1], ``fuel_flow_kg_s`` [kg/s],
///     ``thrust_uninstalled_n``, ``thrust_afterbody_n``, ``thrust_n`` [N], ``isp_s`` [s],
///     ``air_mass_flow_kg_s`` [kg/s], ``phi_choke`` [1]) is a ``numpy.ma.MaskedArray``,
///     masked where the CSV cell is empty (never NaN); ``status`` (a list of str) says why,
///     and ``mode`` (a list of str or ``None``) is the dual-mode engine's mode. The
///     coefficients and thrusts are masked exactly on the rows whose status is not "ok";
///     ``isp_s`` also where phi = 0.
///
/// Raises
/// ------
/// ahv.InputError
///     For a bad input (Mach, angle, altitude outside 0 to 86 km, phi), naming the field,
///     its value and the allowed range.
/// ahv.ConfigError
///     For an invalid engine configuration, or a vehicle without an engine (a vehicle from
///     ``[[vehicle.components]]``, such as the winged-cone preset, is aero only).
#[pyfunction]
#[pyo3(signature = (vehicle=None, *, mach, alpha_deg, beta_deg, altitude_km, phi))]
fn engine_sweep<'py>(
    py: Python<'py>,
    vehicle: Option<&Bound<'py, PyAny>>,
    mach: Vec<f64>,
    alpha_deg: Vec<f64>,
    beta_deg: Vec<f64>,
    altitude_km: Vec<f64>,
    phi: Vec<f64>,
) -> PyResult<Bound<'py, PyDict>> {
    let engine = engine_of(vehicle, "vehicle")?;
    let grid = ahv::pipeline::EngineGrid {
        mach,
        alpha_deg,
        beta_deg,
        altitude_km,
        phi,
    };
    let db = py
        .detach(|| ahv::pipeline::engine_database(&engine, &grid, &|_| {}))
        .map_err(crate::errors::pipeline_error)?;
    // The columns of `ahv engine sweep`'s CSV, in its order, from the library's one list.
    let d = PyDict::new(py);
    let n = db.rows();
    for name in ahv::pipeline::EngineDatabase::CSV_HEADER.split(',') {
        if let Some(k) = ahv::pipeline::ENGINE_AXES.iter().position(|a| *a == name) {
            let v: Vec<f64> = (0..n).map(|i| db.axis_value(k, i)).collect();
            d.set_item(name, v.into_pyarray(py))?;
        } else if name == "status" {
            let status: Vec<&str> = db.status.iter().map(|s| s.as_str()).collect();
            d.set_item(name, status)?;
        } else if name == "mode" {
            let mode: Vec<Option<&str>> = db.mode.iter().map(|m| m.map(|m| m.as_str())).collect();
            d.set_item(name, mode)?;
        } else {
            let c = db
                .column(name)
                .ok_or_else(|| crate::errors::AhvError::new_err(format!("no column {name}")))?;
            let plain: Option<Vec<f64>> = ahv::pipeline::EngineDatabase::ALWAYS_DEFINED
                .contains(&name)
                .then(|| c.iter().copied().collect())
                .flatten();
            if let Some(v) = plain {
                d.set_item(name, v.into_pyarray(py))?;
            } else {
                d.set_item(name, masked(py, c.iter().copied())?)?;
            }
        }
    }
    Ok(d)
}

/// Registers the engine functions.
pub(crate) fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(engine_point, m)?)?;
    m.add_function(wrap_pyfunction!(engine_sweep, m)?)?;
    Ok(())
}
