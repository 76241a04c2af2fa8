//! `ahv.reproduce` (issue 25): the files and `report.md` of `ahv reproduce`, from the same
//! library call (`ahv::reproduce::reproduce`), without progress bars and with the GIL released.

use crate::errors::{AhvError, InputError};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};
use std::path::PathBuf;

/// Reproduces the paper into the folder `out`, as `ahv reproduce` does: the same steps and the
/// same files (CSV, SVG, JSON, TOML, MCAP and `report.md`; only the timing table differs between
/// two runs). `preset` is `"paper"` (the default vehicle) or `"winged-cone"` (NASA TM-102610,
/// aero only); `config` a vehicle configuration file instead (with `preset` left at `"paper"`);
/// `quick` the coarse grids; `threads` the worker threads (default: all cores).
///
/// Returns `{"out", "markdown", "files", "kind", "steps", "total_secs"}`: the folder, the path
/// of `report.md`, every file written (relative to `out`, sorted), `"paper"` or `"aero_only"`,
/// the timed steps as `(name, seconds)` and the whole run's seconds. Bad input (an unknown
/// preset, an unreadable configuration, `out` a file) is an `InputError`, a failed step an
/// `AhvError` naming the step.
#[pyfunction]
#[pyo3(signature = (out, preset="paper", quick=false, config=None, threads=None))]
fn reproduce<'py>(
    py: Python<'py>,
    out: PathBuf,
    preset: Option<&str>,
    quick: bool,
    config: Option<PathBuf>,
    threads: Option<usize>,
) -> PyResult<Bound<'py, PyDict>> {
    // `preset="paper"` is the default: with a configuration file the file is the vehicle.
    let preset = match (preset, &config) {
        (Some("paper"), Some(_)) => None,
        (p, _) => p.map(str::to_string),
    };
    let req = ahv::reproduce::ReproduceRequest {
        out,
        quick,
        config,
        preset,
        threads,
    };
    let r = py
        .detach(|| ahv::reproduce::reproduce(&req, &ahv::progress::NoProgress))
        .map_err(|e| {
            if ahv::error::is_input(&e) {
                InputError::new_err(format!("{e:#}"))
            } else {
                AhvError::new_err(format!("{e:#}"))
            }
        })?;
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
