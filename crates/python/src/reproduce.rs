//! `ahv.reproduce` (issue 25): the files and `report.md` of `ahv reproduce`, from the same
//! library call (`ahv::reproduce::reproduce`), without progress bars and with the GIL released.

use crate::errors::InputError;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};
use std::path::PathBuf;

/// Reproduce the paper into a folder, as ``ahv reproduce`` does.
///
/// The same library call as the command line: the same steps and the same files (CSV, SVG,
/// JSON, TOML, MCAP and ``report.md``; only the timing table differs between two runs),
/// without progress bars and with the GIL released.
///
/// Parameters
/// ----------
/// out : str or os.PathLike
///     The output folder (created; an existing file there is an error).
/// preset : str or None, optional
///     ``"paper"`` or ``"winged-cone"`` (NASA TM-102610: aerodynamics only, with the TM's
///     comparison); ``None`` (the default, as without ``--preset``): the paper's vehicle, or
///     ``config``.
/// quick : bool, optional
///     The coarse grids (about 2 s in release) instead of the paper's (about 12 s).
/// config : str or os.PathLike or None, optional
///     A vehicle configuration file instead of a preset (not with ``preset``).
/// threads : int or None, optional
///     Worker threads, 1 to 1024 (default: every core); the files do not depend on it.
///
/// Returns
/// -------
/// dict
///     ``out`` (the folder), ``markdown`` (the path of ``report.md``), ``files`` (every file
///     written, relative to ``out``, sorted), ``kind`` (``"paper"`` or ``"aero_only"``),
///     ``steps`` (the timed steps as ``(name, seconds)`` [s]) and ``total_secs`` [s].
///
/// Raises
/// ------
/// InputError
///     An unknown preset, both ``preset`` and ``config``, an unreadable configuration,
///     ``threads`` outside 1 to 1024, ``out`` a file.
/// AhvError
///     A failed step (the message names it).
#[pyfunction]
#[pyo3(signature = (out, preset=None, quick=false, config=None, threads=None))]
fn reproduce<'py>(
    py: Python<'py>,
    out: PathBuf,
    preset: Option<&str>,
    quick: bool,
    config: Option<PathBuf>,
    threads: Option<i64>,
) -> PyResult<Bound<'py, PyDict>> {
    let threads = threads
        .map(ahv::request::check_threads)
        .transpose()
        .map_err(|e| InputError::new_err(e.0))?;
    let req = ahv::reproduce::ReproduceRequest {
        out,
        quick,
        config,
        preset: preset.map(str::to_string),
        threads,
    };
    let r = py
        .detach(|| ahv::reproduce::reproduce(&req, &ahv::progress::NoProgress))
        .map_err(crate::errors::anyhow_error)?;
    let d = PyDict::new(py);
    d.set_item("out", r.out.display().to_string())?;
    d.set_item("markdown", r.markdown_path.display().to_string())?;
    let files: Vec<String> = r.files.iter().map(|p| p.display().to_string()).collect();
    d.set_item("files", PyList::new(py, files)?)?;
    d.set_item(
        "kind",
        match r.report {
            ahv::reproduce::Report::Paper(_) => "paper",
            ahv::reproduce::Report::AeroOnly(_) => "aero_only",
        },
    )?;
    let steps: Vec<(String, f64)> = r
        .report
        .steps()
        .iter()
        .map(|s| (s.name.clone(), s.secs))
        .collect();
    d.set_item("steps", steps)?;
    d.set_item("total_secs", r.report.total_secs())?;
    Ok(d)
}

pub(crate) fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(reproduce, m)?)?;
    Ok(())
}
