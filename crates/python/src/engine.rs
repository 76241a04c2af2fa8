//! `engine_point` and `engine_sweep`: the scramjet model (`ahv-scramjet`) from Python, with the
//! CLI's keys and status words. The GIL is released while the engine runs.

use crate::errors::{config_error, scramjet_error};
use ahv::scramjet::{Engine, FlightState, SweepAxes};
use numpy::IntoPyArray;
use pyo3::prelude::*;
use pyo3::types::PyDict;

/// The engine of a vehicle TOML text (`None`: the default vehicle).
fn engine_of(vehicle: Option<&str>) -> PyResult<Engine> {
    let cfg = match vehicle {
        None => ahv::config::Config::default(),
        Some(text) => ahv::config::Config::from_toml_str(text).map_err(config_error)?,
    };
    Ok(cfg.validate().map_err(config_error)?.engine)
}

/// One engine operating point: a dict with the keys of `ahv engine point --json`.
#[pyfunction]
#[pyo3(signature = (vehicle=None, *, mach, alpha_deg=0.0, beta_deg=0.0, altitude_km, phi))]
fn engine_point(
    py: Python<'_>,
    vehicle: Option<&str>,
    mach: f64,
    alpha_deg: f64,
    beta_deg: f64,
    altitude_km: f64,
    phi: f64,
) -> PyResult<Py<PyAny>> {
    let engine = engine_of(vehicle)?;
    let state = FlightState {
        mach,
        alpha_rad: alpha_deg.to_radians(),
        beta_rad: beta_deg.to_radians(),
        altitude_m: altitude_km * 1e3,
        phi,
    };
    let text = py.detach(|| -> Result<String, ahv::scramjet::Error> {
        let p = engine.point(&state)?;
        let mut v = serde_json::to_value(&p).unwrap_or(serde_json::Value::Null);
        if let Some(o) = v.as_object_mut() {
            o.insert("mach".into(), mach.into());
            o.insert("alpha_deg".into(), alpha_deg.into());
            o.insert("beta_deg".into(), beta_deg.into());
            o.insert("altitude_km".into(), altitude_km.into());
            o.insert("phi".into(), phi.into());
        }
        Ok(v.to_string())
    });
    let text = text.map_err(scramjet_error)?;
    let json = PyModule::import(py, "json")?;
    Ok(json.call_method1("loads", (text,))?.unbind())
}

/// A tensor-grid sweep (rows nested mach, alpha, beta, altitude, phi; mach outermost) as a dict
/// of numpy columns with the CSV names of `ahv engine sweep`. Values a status leaves undefined
/// are NaN in the float columns (numpy's missing-value marker); `status` says why.
#[pyfunction]
#[pyo3(signature = (vehicle=None, *, mach, alpha_deg, beta_deg, altitude_km, phi))]
fn engine_sweep<'py>(
    py: Python<'py>,
    vehicle: Option<&str>,
    mach: Vec<f64>,
    alpha_deg: Vec<f64>,
    beta_deg: Vec<f64>,
    altitude_km: Vec<f64>,
    phi: Vec<f64>,
) -> PyResult<Bound<'py, PyDict>> {
    let engine = engine_of(vehicle)?;
    let axes = SweepAxes {
        mach: mach.clone(),
        alpha_rad: alpha_deg.iter().map(|d| d.to_radians()).collect(),
        beta_rad: beta_deg.iter().map(|d| d.to_radians()).collect(),
        altitude_m: altitude_km.iter().map(|h| h * 1e3).collect(),
        phi: phi.clone(),
    };
    let rows = py
        .detach(|| ahv::scramjet::sweep(&engine, &axes))
        .map_err(scramjet_error)?;
    let d = PyDict::new(py);
    let n = rows.len();
    let (nb, nh, np) = (beta_deg.len(), altitude_km.len(), phi.len());
    let idx = |k: usize| {
        let i = k / np;
        let ih = i % nh;
        let i = i / nh;
        (i % nb, (i / nb) % alpha_deg.len().max(1), ih)
    };
    let col = |f: &dyn Fn(usize) -> f64| (0..n).map(f).collect::<Vec<f64>>();
    let nan = |v: Option<f64>| v.unwrap_or(f64::NAN);
    d.set_item("mach", col(&|k| axes.state(k).mach).into_pyarray(py))?;
    d.set_item("alpha_deg", col(&|k| alpha_deg[idx(k).1]).into_pyarray(py))?;
    d.set_item("beta_deg", col(&|k| beta_deg[idx(k).0]).into_pyarray(py))?;
    d.set_item(
        "altitude_km",
        col(&|k| altitude_km[idx(k).2]).into_pyarray(py),
    )?;
    d.set_item("phi", col(&|k| axes.state(k).phi).into_pyarray(py))?;
    d.set_item(
        "c_thrust_c",
        col(&|k| nan(rows[k].c_thrust_c)).into_pyarray(py),
    )?;
    d.set_item(
        "c_thrust_n",
        col(&|k| nan(rows[k].c_thrust_n)).into_pyarray(py),
    )?;
    d.set_item("c_lift_e", col(&|k| nan(rows[k].c_lift_e)).into_pyarray(py))?;
    d.set_item("c_drag_e", col(&|k| nan(rows[k].c_drag_e)).into_pyarray(py))?;
    d.set_item(
        "c_pitch_e",
        col(&|k| nan(rows[k].c_pitch_e)).into_pyarray(py),
    )?;
    d.set_item(
        "fuel_flow_kg_s",
        col(&|k| nan(rows[k].fuel_flow_kg_s)).into_pyarray(py),
    )?;
    d.set_item("thrust_n", col(&|k| nan(rows[k].thrust_n)).into_pyarray(py))?;
    d.set_item("isp_s", col(&|k| nan(rows[k].isp_s)).into_pyarray(py))?;
    let status: Vec<&str> = rows.iter().map(|r| r.status.as_str()).collect();
    d.set_item("status", status)?;
    Ok(d)
}

/// Registers the engine functions.
pub(crate) fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(engine_point, m)?)?;
    m.add_function(wrap_pyfunction!(engine_sweep, m)?)?;
    Ok(())
}
