//! Design studies: the chunk-level calls that the pure-Python `ahv.study` maps over local
//! threads or a Dask cluster. A study travels as its plan (one JSON document with the resolved
//! base configuration and every design), so a worker on another machine needs no file; a chunk
//! travels as its JSON document. The table and summary are rendered here from the chunk
//! documents, by the same library functions as `ahv study`: the same bytes.

use crate::errors::{AhvError, InputError};
use ahv::study::{Chunk, Study};
use pyo3::prelude::*;
use std::sync::{Arc, Mutex, PoisonError};

fn study_error(e: ahv::study::Error) -> PyErr {
    InputError::new_err(e.to_string())
}

fn plan(text: &str) -> PyResult<Study> {
    Study::from_plan_json(text).map_err(study_error)
}

/// The local rayon pool of `threads` threads this process built last (reused while the count
/// stays the same: a Dask worker's tasks share one pool of the worker's thread count).
static POOL: Mutex<Option<(usize, Arc<rayon::ThreadPool>)>> = Mutex::new(None);

fn pool(threads: i64) -> PyResult<Arc<rayon::ThreadPool>> {
    let n = ahv::request::check_threads(threads).map_err(|e| InputError::new_err(e.0))?;
    let mut last = POOL.lock().unwrap_or_else(PoisonError::into_inner);
    if let Some((m, p)) = last.as_ref()
        && *m == n
    {
        return Ok(Arc::clone(p));
    }
    let p = Arc::new(
        rayon::ThreadPoolBuilder::new()
            .num_threads(n)
            .build()
            .map_err(|e| AhvError::new_err(format!("a pool of {threads} threads: {e}")))?,
    );
    *last = Some((n, Arc::clone(&p)));
    Ok(p)
}

/// Checks a thread count as every front end does (`ahv::request::check_threads`): an integer
/// 1 to 1024 (not a bool, not a float).
#[pyfunction]
fn _check_threads(threads: &Bound<'_, PyAny>) -> PyResult<usize> {
    let int = if threads.is_instance_of::<pyo3::types::PyBool>() {
        None
    } else {
        threads.extract::<i64>().ok()
    };
    match int {
        Some(n) => ahv::request::check_threads(n).map_err(|e| InputError::new_err(e.0)),
        None => Err(InputError::new_err(
            ahv::request::invalid(
                "threads",
                threads.repr()?,
                "an integer 1 to 1024 (or None for one thread per core)",
            )
            .0,
        )),
    }
}

/// Reads and validates a study file; returns its plan and its number of chunks.
///
/// Parameters
/// ----------
/// path : str or os.PathLike
///     The study file (TOML; a base configuration file relative to the study file's folder).
///
/// Returns
/// -------
/// plan_json : str
///     The plan (JSON text: the resolved base configuration and every design).
/// chunks : int
///     The number of chunks.
///
/// Raises
/// ------
/// ahv.InputError
///     When the file cannot be read or is invalid (every problem: field, value, range).
#[pyfunction]
fn _study_plan(path: std::path::PathBuf) -> PyResult<(String, usize)> {
    let text = std::fs::read_to_string(&path)
        .map_err(|e| InputError::new_err(format!("study {}: {e}", path.display())))?;
    let dir = path
        .parent()
        .map(std::path::Path::to_path_buf)
        .unwrap_or_default();
    let s = Study::from_toml_str(&text, &|base| std::fs::read_to_string(dir.join(base)))
        .map_err(|e| InputError::new_err(format!("study {}: {e}", path.display())))?;
    let n = s.chunk_count();
    Ok((s.plan_json() + "\n", n))
}

/// Runs one chunk of a study (its designs in parallel, the GIL released).
///
/// Parameters
/// ----------
/// plan_json : str
///     The study's plan (JSON text from ``_study_plan``).
/// chunk : int
///     The chunk's index.
/// threads : int, optional
///     Threads of the pool, 1 to 1024 (``None``: the global pool, every core).
///
/// Returns
/// -------
/// str
///     The chunk's JSON document, the same bytes for any thread count.
///
/// Raises
/// ------
/// ahv.InputError
///     For a bad plan or argument (naming the value and the allowed range).
#[pyfunction]
#[pyo3(signature = (plan_json, chunk, threads=None))]
fn _study_run_chunk(
    py: Python<'_>,
    plan_json: &str,
    chunk: usize,
    threads: Option<i64>,
) -> PyResult<String> {
    let pool = threads.map(pool).transpose()?;
    let s = plan(plan_json)?;
    py.detach(|| match pool {
        Some(p) => p.install(|| s.run_chunk(chunk, &|_| {})),
        None => s.run_chunk(chunk, &|_| {}),
    })
    .map(|c| c.to_json())
    .map_err(study_error)
}

/// Whether a text is the given chunk of the study (a finished chunk a rerun may reuse).
///
/// Parameters
/// ----------
/// plan_json : str
///     The study's plan (JSON text from ``_study_plan``).
/// chunk : int
///     The chunk's index.
/// text : str
///     The candidate chunk document.
///
/// Returns
/// -------
/// bool
///
/// Raises
/// ------
/// ahv.InputError
///     For a bad plan or argument (naming the value and the allowed range).
#[pyfunction]
fn _study_chunk_ok(plan_json: &str, chunk: usize, text: &str) -> PyResult<bool> {
    Ok(plan(plan_json)?.read_chunk(chunk, text).is_ok())
}

/// The file name of a chunk inside the output folder's ``chunks/``.
///
/// Parameters
/// ----------
/// chunk : int
///     The chunk's index.
///
/// Returns
/// -------
/// str
#[pyfunction]
fn _study_chunk_file_name(chunk: usize) -> String {
    Study::chunk_file_name(chunk)
}

/// Renders ``designs.csv`` and ``study.json`` from every chunk's document, in chunk order.
///
/// Parameters
/// ----------
/// plan_json : str
///     The study's plan (JSON text from ``_study_plan``).
/// chunks : list of str
///     Every chunk's JSON document, in chunk order.
///
/// Returns
/// -------
/// designs_csv : str
///     The text of ``designs.csv``.
/// study_json : str
///     The text of ``study.json``.
///
/// Raises
/// ------
/// ahv.InputError
///     For a bad plan or argument (naming the value and the allowed range).
#[pyfunction]
fn _study_outputs(plan_json: &str, chunks: Vec<String>) -> PyResult<(String, String)> {
    let s = plan(plan_json)?;
    let chunks: Vec<Chunk> = chunks
        .iter()
        .enumerate()
        .map(|(k, t)| s.read_chunk(k, t))
        .collect::<Result<_, _>>()
        .map_err(study_error)?;
    let designs = s.collect(&chunks).map_err(study_error)?;
    Ok((s.designs_csv(&designs), s.study_json(&designs)))
}

/// The base configuration's own values of the study's parameters.
///
/// Parameters
/// ----------
/// plan_json : str
///     The study's plan (JSON text from ``_study_plan``).
///
/// Returns
/// -------
/// list of float
///     One value per parameter, in its configuration unit.
///
/// Raises
/// ------
/// ahv.InputError
///     For a bad plan or argument (naming the value and the allowed range).
#[pyfunction]
fn _study_base_values(plan_json: &str) -> PyResult<Vec<f64>> {
    Ok(plan(plan_json)?.base_values())
}

/// Evaluates one design at given parameter values (the GIL released).
///
/// Parameters
/// ----------
/// plan_json : str
///     The study's plan (JSON text from ``_study_plan``).
/// values : list of float
///     One finite value per parameter, in its configuration unit.
///
/// Returns
/// -------
/// str
///     JSON text with ``status``, ``error``, ``numbers`` (every numeric metric column: a
///     number or null) and ``words`` (the status columns).
///
/// Raises
/// ------
/// ahv.InputError
///     For a bad plan or argument (naming the value and the allowed range).
#[pyfunction]
fn _study_evaluate(py: Python<'_>, plan_json: &str, values: Vec<f64>) -> PyResult<String> {
    let s = plan(plan_json)?;
    if values.len() != s.parameters.len() || !values.iter().all(|v| v.is_finite()) {
        return Err(InputError::new_err(format!(
            "values: {} finite numbers expected (one per parameter), got {values:?}",
            s.parameters.len()
        )));
    }
    let d = py.detach(|| s.evaluate(0, &values));
    let mut numbers = serde_json::Map::new();
    let mut words = serde_json::Map::new();
    for (name, cell) in s.metric_columns().into_iter().zip(s.metric_cells(&d)) {
        match cell {
            ahv::study::Cell::Word(w) => {
                words.insert(name, serde_json::json!(w));
            }
            c => {
                numbers.insert(name, serde_json::json!(c.number()));
            }
        }
    }
    Ok(serde_json::json!({
        "status": d.status, "error": d.error, "numbers": numbers, "words": words,
    })
    .to_string())
}

/// Central-difference sensitivities of metrics to every parameter, as ``ahv study sensitivity``.
///
/// The GIL is released.
///
/// Parameters
/// ----------
/// plan_json : str
///     The study's plan (JSON text from ``_study_plan``).
/// values : list of float
///     The design: one value per parameter.
/// metrics : list of str
///     Metric columns.
/// fractions : list of float
///     Step fractions of each parameter's range, at least one, each in (0, 0.5].
///
/// Returns
/// -------
/// str
///     JSON text, as ``ahv study sensitivity``.
///
/// Raises
/// ------
/// ahv.InputError
///     For a bad plan or argument (naming the value and the allowed range).
#[pyfunction]
fn _study_sensitivities(
    py: Python<'_>,
    plan_json: &str,
    values: Vec<f64>,
    metrics: Vec<String>,
    fractions: Vec<f64>,
) -> PyResult<String> {
    let s = plan(plan_json)?;
    if values.len() != s.parameters.len()
        || fractions.is_empty()
        || !fractions.iter().all(|f| *f > 0.0 && *f <= 0.5)
    {
        return Err(InputError::new_err(
            "values: one per parameter; fractions: at least one, each in (0, 0.5]",
        ));
    }
    let r = py
        .detach(|| s.sensitivities(&values, &metrics, &fractions))
        .map_err(study_error)?;
    serde_json::to_string(&r).map_err(|e| InputError::new_err(e.to_string()))
}

/// The compass search of the study's ``[optimize]`` section, as ``ahv study optimize``.
///
/// The GIL is released.
///
/// Parameters
/// ----------
/// plan_json : str
///     The study's plan (JSON text from ``_study_plan``).
/// threads : int, optional
///     Threads of the pool, 1 to 1024 (``None``: the global pool, every core).
///
/// Returns
/// -------
/// optimize_json : str
///     The text of ``optimize.json`` (the CLI's bytes).
/// optimize_md : str
///     The text of ``optimize.md`` (the CLI's bytes).
///
/// Raises
/// ------
/// ahv.InputError
///     Without an ``[optimize]`` section, or for a bad plan or ``threads``.
#[pyfunction]
#[pyo3(signature = (plan_json, threads=None))]
fn _study_optimize(
    py: Python<'_>,
    plan_json: &str,
    threads: Option<i64>,
) -> PyResult<(String, String)> {
    let s = plan(plan_json)?;
    let pool = threads.map(pool).transpose()?;
    let r = py
        .detach(|| match pool {
            Some(p) => p.install(|| s.optimize(&|_| {})),
            None => s.optimize(&|_| {}),
        })
        .ok_or_else(|| {
            InputError::new_err("study: no [optimize] section (objective, constraints)")
        })?;
    let json = serde_json::to_string_pretty(&r).map_err(|e| InputError::new_err(e.to_string()))?;
    Ok((json + "\n", s.optimize_report(&r)))
}

/// The non-dominated points of a set of (x, y) points (the library's ``pareto_front``).
///
/// As the study's ``pareto_*.svg``.
///
/// Parameters
/// ----------
/// points : list of (float, float)
///     The points (x, y).
/// senses : (str, str)
///     ``"maximize"`` or ``"minimize"`` for x and for y.
///
/// Returns
/// -------
/// list of int
///     The indices of the non-dominated points, in increasing x.
///
/// Raises
/// ------
/// ahv.InputError
///     For an unknown sense.
#[pyfunction]
fn _pareto_front(points: Vec<(f64, f64)>, senses: (String, String)) -> PyResult<Vec<usize>> {
    use ahv::study::optimize::Sense;
    let sense = |s: &str| match s {
        "maximize" => Ok(Sense::Maximize),
        "minimize" => Ok(Sense::Minimize),
        other => Err(InputError::new_err(format!(
            "sense {other:?}: expected \"maximize\" or \"minimize\""
        ))),
    };
    Ok(ahv::study::plots::pareto_front(
        &points,
        (sense(&senses.0)?, sense(&senses.1)?),
    ))
}

/// Adds the functions to the module.
pub(crate) fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(_check_threads, m)?)?;
    m.add_function(wrap_pyfunction!(_study_plan, m)?)?;
    m.add_function(wrap_pyfunction!(_study_run_chunk, m)?)?;
    m.add_function(wrap_pyfunction!(_study_chunk_ok, m)?)?;
    m.add_function(wrap_pyfunction!(_study_chunk_file_name, m)?)?;
    m.add_function(wrap_pyfunction!(_study_outputs, m)?)?;
    m.add_function(wrap_pyfunction!(_study_base_values, m)?)?;
    m.add_function(wrap_pyfunction!(_study_evaluate, m)?)?;
    m.add_function(wrap_pyfunction!(_study_sensitivities, m)?)?;
    m.add_function(wrap_pyfunction!(_study_optimize, m)?)?;
    m.add_function(wrap_pyfunction!(_pareto_front, m)?)?;
    Ok(())
}
