//! `ahv.export_jsbsim` and `ahv.export_c` (issue 24): the files of `ahv export jsbsim | c`.

use crate::convert::report_to_py;
use crate::dynamics::model_of;
use crate::errors::{AhvError, InputError};
use pyo3::prelude::*;
use std::path::PathBuf;

fn export_error(e: ahv::export::Error) -> PyErr {
    if e.is_input() {
        InputError::new_err(e.to_string())
    } else {
        AhvError::new_err(e.to_string())
    }
}

/// Writes a JSBSim root folder for a model, as ``ahv export jsbsim`` does.
///
/// The folder holds the aircraft ``name``, its planet and, with ``speed_m_s`` and
/// ``altitude_km`` (both or neither), the initial state at ``ahv trim``'s solution and a
/// script.
///
/// Parameters
/// ----------
/// model : ahv.Model, str or os.PathLike
///     An ``ahv.Model``, a model file path or its JSON text (ahv-model/1 or ahv-model/2).
/// out : str or os.PathLike
///     The JSBSim root folder to write into.
/// name : str, default "ahv_model"
///     The aircraft's name (its folder and file names).
/// speed_m_s : float, optional
///     Speed of the trim point of the initial state [m/s].
/// altitude_km : float, optional
///     Altitude of the trim point of the initial state [km].
///
/// Returns
/// -------
/// dict
///     The report of ``ahv export jsbsim --json``: ``root_dir``, ``aircraft``,
///     ``aircraft_file``, ``init``, ``init_file``, ``planet``, ``script``, ``properties``,
///     ``trim`` and ``files``.
///
/// Raises
/// ------
/// ahv.InputError
///     For a table model (ahv-table/1), only one of ``speed_m_s`` and ``altitude_km``, or
///     another bad input.
/// ahv.AhvError
///     When the files cannot be written.
#[pyfunction]
#[pyo3(signature = (model, out, *, name="ahv_model", speed_m_s=None, altitude_km=None))]
fn export_jsbsim<'py>(
    py: Python<'py>,
    model: &Bound<'py, PyAny>,
    out: PathBuf,
    name: &str,
    speed_m_s: Option<f64>,
    altitude_km: Option<f64>,
) -> PyResult<Bound<'py, PyAny>> {
    let m = model_of(model)?;
    let at = match (speed_m_s, altitude_km) {
        (Some(v), Some(h)) => Some((v, h)),
        (None, None) => None,
        _ => {
            return Err(InputError::new_err(
                "speed_m_s and altitude_km: give both (the trim point of the initial state) or \
                 neither",
            ));
        }
    };
    let r = py
        .detach(|| ahv::export::export_jsbsim(&m, &out, name, at))
        .map_err(export_error)?;
    Ok(report_to_py(py, &r)?.into_any())
}

/// Writes ``NAME.h`` and ``NAME.c`` for a model into a folder, as ``ahv export c`` does.
///
/// Parameters
/// ----------
/// model : ahv.Model, str or os.PathLike
///     An ``ahv.Model``, a model file path or its JSON text (ahv-model/1 or ahv-model/2).
/// out : str or os.PathLike
///     The folder to write into.
/// name : str, default "ahv_model"
///     ``NAME``: the file names and the symbol prefix (``NAME_inputs``,
///     ``NAME_coefficients``, ``NAME_eval``).
///
/// Returns
/// -------
/// dict
///     ``{"header", "source", "name"}``: the paths ``OUT/NAME.h`` and ``OUT/NAME.c`` and
///     the symbol prefix.
///
/// Raises
/// ------
/// ahv.InputError
///     For a table model (ahv-table/1) or another bad input.
/// ahv.AhvError
///     When the files cannot be written.
#[pyfunction]
#[pyo3(signature = (model, out, *, name="ahv_model"))]
fn export_c<'py>(
    py: Python<'py>,
    model: &Bound<'py, PyAny>,
    out: PathBuf,
    name: &str,
) -> PyResult<Bound<'py, PyAny>> {
    let m = model_of(model)?;
    let r = ahv::export::export_c(&m, &out, name).map_err(export_error)?;
    Ok(report_to_py(py, &r)?.into_any())
}

pub(crate) fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(export_jsbsim, m)?)?;
    m.add_function(wrap_pyfunction!(export_c, m)?)?;
    Ok(())
}
