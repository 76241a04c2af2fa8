//! Python wrappers of `ahv-fit`: the model file (`Model`), the twelve fits (`fit`), the generic
//! and constrained least squares. No numerics here; the GIL is released around every fit.

use crate::convert::{json_to_py, report_to_py};
use crate::errors::fit_error;
use ahv::fit::search::SearchOptions;
use ahv::fit::{
    AnyModel, ConstrainedOptions, Constraint, ConstraintKind, Design, FitOptions, FitStatus, Lasso,
    Model, ModelInputs, Readings, Table, TermList,
};
use ahv::request::fit::{DEFAULT_DEGREE, DEFAULT_FOLDS, DEFAULT_MAX_TERMS, FitRequest};
use numpy::{PyArray1, PyArrayMethods, PyReadonlyArray1, PyReadonlyArray2};
use pyo3::exceptions::PyRuntimeWarning;
use pyo3::prelude::*;
use pyo3::types::PyDict;
use std::collections::BTreeMap;
use std::ffi::CString;
use std::path::PathBuf;

fn input(msg: impl Into<String>) -> PyErr {
    crate::errors::InputError::new_err(msg.into())
}

/// A numeric column from a numpy array or any sequence of numbers, with the mask of a
/// `numpy.ma.MaskedArray` (`None` for anything else).
fn column_and_mask(name: &str, obj: &Bound<'_, PyAny>) -> PyResult<(Vec<f64>, Option<Vec<bool>>)> {
    let ma = obj.py().import("numpy.ma")?;
    if obj.is_instance(&ma.getattr("MaskedArray")?)? {
        let data = ma.call_method1("getdata", (obj,))?;
        let mask = ma.call_method1("getmaskarray", (obj,))?;
        let mask = mask
            .extract::<PyReadonlyArray1<'_, bool>>()
            .map_err(|_| input(format!("column {name:?}: expected a 1-D array of numbers")))?
            .as_array()
            .to_vec();
        return Ok((plain_column(name, &data)?, Some(mask)));
    }
    Ok((plain_column(name, obj)?, None))
}

fn plain_column(name: &str, obj: &Bound<'_, PyAny>) -> PyResult<Vec<f64>> {
    if let Ok(a) = obj.extract::<PyReadonlyArray1<'_, f64>>() {
        return Ok(a.as_array().to_vec());
    }
    obj.extract::<Vec<f64>>()
        .map_err(|_| input(format!("column {name:?}: expected a 1-D array of numbers")))
}

/// A numeric column (numpy array or sequence); a masked (missing) cell is an `InputError`.
fn column(name: &str, obj: &Bound<'_, PyAny>) -> PyResult<Vec<f64>> {
    let (c, mask) = column_and_mask(name, obj)?;
    if let Some(k) = mask.and_then(|m| m.iter().position(|&x| x)) {
        return Err(input(format!(
            "column {name:?} row {}: masked (missing value), expected a number",
            k + 1
        )));
    }
    Ok(c)
}

/// The entries of `x` whose `keep` is true.
fn kept_rows<T>(x: Vec<T>, keep: &[bool]) -> Vec<T> {
    x.into_iter()
        .zip(keep)
        .filter_map(|(x, &k)| k.then_some(x))
        .collect()
}

/// Whether a column holds words, not numbers: a numpy array of strings or bytes, or a sequence
/// with a `str`/`bytes` element or of `None` only (the dual-mode engine's `mode` column, with
/// `None` where no mode was found). `ahv fit` leaves a CSV column with such cells out; so does
/// [`read_table`].
fn is_text_column(obj: &Bound<'_, PyAny>) -> PyResult<bool> {
    if let Ok(kind) = obj
        .getattr("dtype")
        .and_then(|d| d.getattr("kind"))
        .and_then(|k| k.extract::<String>())
    {
        if kind == "U" || kind == "S" {
            return Ok(true);
        }
        if kind != "O" {
            return Ok(false);
        }
    }
    if obj.is_instance_of::<pyo3::types::PyString>() {
        return Ok(false);
    }
    let Ok(iter) = obj.try_iter() else {
        return Ok(false);
    };
    let (mut words, mut all_none, mut any) = (false, true, false);
    for x in iter {
        let x = x?;
        any = true;
        if x.is_instance_of::<pyo3::types::PyString>() || x.is_instance_of::<pyo3::types::PyBytes>()
        {
            words = true;
        }
        all_none &= x.is_none();
    }
    Ok(words || (any && all_none))
}

/// Reads a dict of columns into a table; with `ok_only`, keeps the rows whose `status` is "ok".
/// A column with a masked cell (a `numpy.ma.MaskedArray`) on a kept row is left out, as
/// `ahv fit` leaves out a CSV column with an empty cell; so is a column of words
/// ([`is_text_column`], e.g. the engine sweep's `mode`), never an error.
fn read_table(d: &Bound<'_, PyDict>, ok_only: bool) -> PyResult<Table> {
    let status: Option<Vec<String>> = match d.get_item("status")? {
        Some(s) => Some(
            s.extract::<Vec<String>>()
                .map_err(|_| input("column \"status\": expected a sequence of strings"))?,
        ),
        None => None,
    };
    let keep: Option<Vec<bool>> = if ok_only {
        status.map(|s| s.iter().map(|x| x == "ok").collect())
    } else {
        None
    };
    let mut cols = BTreeMap::new();
    for (k, v) in d.iter() {
        let name: String = k
            .extract()
            .map_err(|_| input("table keys must be column names (str)"))?;
        if name == "status" {
            continue;
        }
        let (mut c, mut mask) = match column_and_mask(&name, &v) {
            Ok(c) => c,
            Err(_) if is_text_column(&v)? => continue,
            Err(e) => return Err(e),
        };
        if let Some(m) = &mask
            && m.len() != c.len()
        {
            return Err(input(format!(
                "column {name:?}: the mask has {} rows, the data {}",
                m.len(),
                c.len()
            )));
        }
        if let Some(keep) = &keep {
            if keep.len() != c.len() {
                return Err(input(format!(
                    "column {name:?} has {} rows, status has {}",
                    c.len(),
                    keep.len()
                )));
            }
            c = kept_rows(c, keep);
            mask = mask.map(|m| kept_rows(m, keep));
        }
        if mask.is_some_and(|m| m.contains(&true)) {
            continue;
        }
        cols.insert(name, c);
    }
    Table::new(cols).map_err(fit_error)
}

fn design_from(a: &PyReadonlyArray2<'_, f64>) -> PyResult<Design> {
    let v = a.as_array();
    let (m, n) = (v.shape()[0], v.shape()[1]);
    let mut data = Vec::with_capacity(m * n);
    for i in 0..m {
        for j in 0..n {
            data.push(v[[i, j]]);
        }
    }
    Design::new(m, n, data).map_err(fit_error)
}

fn warn_all(py: Python<'_>, warnings: &[String]) -> PyResult<()> {
    for w in warnings {
        let msg = CString::new(w.replace('\0', " ")).unwrap_or_default();
        PyErr::warn(py, &py.get_type::<PyRuntimeWarning>(), &msg, 1)?;
    }
    Ok(())
}

/// The library's `LeastSquaresReport` as a dict (the keys of `ahv fit --data ... --json`), with
/// `coefficients` as a numpy array and the numpy column `predicted` added; without `terms` (a
/// bare design matrix) the `terms` key is left out.
fn lstsq_dict<'py>(
    py: Python<'py>,
    fit: &ahv::fit::LeastSquares,
    terms: Option<Vec<String>>,
) -> PyResult<Bound<'py, PyDict>> {
    let has_terms = terms.is_some();
    let d = report_to_py(py, &fit.report(terms.unwrap_or_default()))?;
    if !has_terms {
        d.del_item("terms")?;
    }
    d.set_item("coefficients", PyArray1::from_slice(py, &fit.coefficients))?;
    d.set_item("predicted", PyArray1::from_slice(py, &fit.predicted))?;
    Ok(d)
}

/// A control-oriented model of any format.
///
/// ``ahv-model/1`` (vehicle data, the twelve coefficients of Eqs. 2-13, validity),
/// ``ahv-model/2`` (one expression per coefficient, with its environment) or
/// ``ahv-table/1`` (the databases interpolated). Make one with ``Model.paper``,
/// ``Model.load``, ``Model.from_json`` or ``ahv.fit``; the dynamics functions (``trim``,
/// ``corridor``, ``linearize``, ``simulate``, the exports) take it as their ``model``.
#[pyclass(name = "Model", module = "ahv._ahv", frozen)]
pub(crate) struct PyModel {
    inner: AnyModel,
}

impl PyModel {
    /// The Rust model (for the dynamics functions, which take an `ahv.Model` as their `model`).
    pub(crate) fn model(&self) -> &AnyModel {
        &self.inner
    }

    fn terms(&self, what: &str) -> PyResult<&Model> {
        self.inner.terms().ok_or_else(|| {
            input(format!(
                "Model.{what}: defined for ahv-model/1 models; this one is {}",
                self.inner.format()
            ))
        })
    }
}

#[pymethods]
impl PyModel {
    /// The paper's published model (ahv-model/1).
    ///
    /// Parameters
    /// ----------
    /// **readings : str or float
    ///     Reading switches: the alternative readings of the paper's printed coefficients
    ///     (e.g. ``Model.paper(c_de_alpha_phi=-0.0063557, c_le="ocr")``).
    ///
    /// Returns
    /// -------
    /// Model
    ///
    /// Raises
    /// ------
    /// ahv.InputError
    ///     For an unknown reading or a bad value, naming it.
    ///
    /// Warns
    /// -----
    /// RuntimeWarning
    ///     For each warning attached to the model.
    ///
    /// Examples
    /// --------
    ///     >>> m = ahv.Model.paper()
    ///     >>> m.format
    ///     'ahv-model/1'
    ///     >>> ahv.trim(m, speed_m_s=1788.2, altitude_km=24.4)["status"]
    ///     'trimmed'
    #[staticmethod]
    #[pyo3(signature = (**readings))]
    fn paper(readings: Option<&Bound<'_, PyDict>>) -> PyResult<PyModel> {
        let mut r = Readings::default();
        if let Some(d) = readings {
            for (k, v) in d.iter() {
                let name: String = k.extract()?;
                let value: String = v.str()?.extract()?;
                r.set(&name, &value).map_err(fit_error)?;
            }
        }
        let inner = Model::paper(&r);
        Python::attach(|py| warn_all(py, &inner.warnings))?;
        Ok(PyModel {
            inner: inner.into(),
        })
    }

    /// Loads a model file of any format.
    ///
    /// Parameters
    /// ----------
    /// path : str or os.PathLike
    ///     The model file: ``ahv-model/1``, ``ahv-model/2`` or ``ahv-table/1`` (the file's
    ///     ``format`` tag decides).
    ///
    /// Returns
    /// -------
    /// Model
    ///
    /// Raises
    /// ------
    /// ahv.InputError
    ///     When the file cannot be read or is not a valid model (naming the field).
    #[staticmethod]
    fn load(path: PathBuf) -> PyResult<PyModel> {
        Ok(PyModel {
            inner: AnyModel::load(&path).map_err(fit_error)?,
        })
    }

    /// Parses a model of any format from JSON text.
    ///
    /// Parameters
    /// ----------
    /// text : str
    ///     The model file's JSON text (``ahv-model/1``, ``ahv-model/2`` or ``ahv-table/1``).
    ///
    /// Returns
    /// -------
    /// Model
    ///
    /// Raises
    /// ------
    /// ahv.InputError
    ///     When the text is not a valid model (naming the field).
    #[staticmethod]
    fn from_json(text: &str) -> PyResult<PyModel> {
        Ok(PyModel {
            inner: AnyModel::from_json_str(text).map_err(fit_error)?,
        })
    }

    /// The file format: "ahv-model/1", "ahv-model/2" or "ahv-table/1".
    #[getter]
    fn format(&self) -> &'static str {
        self.inner.format()
    }

    /// Saves the model file (atomically: a temporary file and a rename).
    ///
    /// Parameters
    /// ----------
    /// path : str or os.PathLike
    ///     The file to write.
    ///
    /// Raises
    /// ------
    /// ahv.AhvError
    ///     When the file cannot be written.
    fn save(&self, path: PathBuf) -> PyResult<()> {
        ahv::io::atomic_write(&path, self.inner.to_json_string().as_bytes())
            .map_err(|e| crate::errors::AhvError::new_err(e.to_string()))
    }

    /// The model file as JSON text.
    ///
    /// Returns
    /// -------
    /// str
    ///     The text that ``Model.from_json`` reads back (and ``Model.save`` writes).
    fn to_json(&self) -> String {
        self.inner.to_json_string()
    }

    /// The model file as a dict.
    ///
    /// Returns
    /// -------
    /// dict
    ///     The model file's JSON document (``format``, ``source``, ``vehicle``, ``validity``,
    ///     ``coefficients``, ...).
    fn to_dict<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        let v: serde_json::Value =
            serde_json::from_str(&self.inner.to_json_string()).map_err(|e| input(e.to_string()))?;
        json_to_py(py, &v)
    }

    /// Where the model comes from ("paper", "fit", a table's database files; an ahv-model/2
    /// file's ``name``).
    #[getter]
    fn source(&self) -> String {
        self.inner.source().to_string()
    }

    /// Warnings attached to the model (ahv-model/1; empty for the other formats).
    #[getter]
    fn warnings(&self) -> Vec<String> {
        self.inner
            .terms()
            .map(|m| m.warnings.clone())
            .unwrap_or_default()
    }

    /// Vehicle data: ``s_m2`` [m²], ``c_m`` [m], ``b_m`` [m], ``mass_kg`` [kg], ``ix_kg_m2``
    /// [kg m²], ...
    #[getter]
    fn vehicle<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        let v = serde_json::to_value(self.inner.vehicle()).map_err(|e| input(e.to_string()))?;
        json_to_py(py, &v)
    }

    /// Evaluates every coefficient and the totals at one point (as ``ahv model eval --json``).
    ///
    /// Defined for ahv-model/1 models.
    ///
    /// Parameters
    /// ----------
    /// mach : float
    ///     Mach number [1].
    /// alpha_deg : float
    ///     Angle of attack [deg].
    /// altitude_km : float
    ///     Geometric altitude [km].
    /// beta_deg : float, default 0.0
    ///     Sideslip angle [deg].
    /// de1_deg, de2_deg : float, default 0.0
    ///     Elevon deflections [deg].
    /// dr_deg : float, default 0.0
    ///     Rudder deflection [deg].
    /// phi : float, default 0.0
    ///     Throttle δT (fuel equivalence ratio) [1].
    ///
    /// Returns
    /// -------
    /// dict
    ///     The twelve coefficients of Eqs. 2-13 (``c_lift_a``, ``c_drag_a``, ``c_side``,
    ///     ``c_roll``, ``c_pitch_a``, ``c_yaw``, ``c_thrust_c``, ``c_thrust_n``, ``c_lift_e``,
    ///     ``c_drag_e``, ``c_pitch_e``, ``fuel_flow``), the totals ``c_lift``, ``c_drag``,
    ///     ``c_pitch``, ``c_thrust`` [1] and ``outside_validity`` (the names of the inputs
    ///     outside the model's validity ranges).
    ///
    /// Raises
    /// ------
    /// ahv.InputError
    ///     For a model of another format, or a bad input (naming it).
    ///
    /// Examples
    /// --------
    ///     >>> r = ahv.Model.paper().eval(mach=8.0, alpha_deg=2.0, altitude_km=26.0)
    ///     >>> sorted(r)[:2]
    ///     ['c_drag', 'c_drag_a']
    #[pyo3(signature = (*, mach, alpha_deg, altitude_km, beta_deg=0.0, de1_deg=0.0, de2_deg=0.0, dr_deg=0.0, phi=0.0))]
    #[allow(clippy::too_many_arguments)]
    fn eval<'py>(
        &self,
        py: Python<'py>,
        mach: f64,
        alpha_deg: f64,
        altitude_km: f64,
        beta_deg: f64,
        de1_deg: f64,
        de2_deg: f64,
        dr_deg: f64,
        phi: f64,
    ) -> PyResult<Bound<'py, PyDict>> {
        let x = ModelInputs {
            mach,
            alpha_deg,
            beta_deg,
            de1_deg,
            de2_deg,
            dr_deg,
            altitude_km,
            phi,
        };
        let report = self.terms("eval")?.eval_report(&x).map_err(fit_error)?;
        report_to_py(py, &report)
    }

    fn __repr__(&self) -> String {
        format!(
            "Model(format={:?}, source={:?})",
            self.inner.format(),
            self.inner.source()
        )
    }
}

/// The twelve fits of Eqs. 2-13 on an aero and an engine table, as ``ahv fit``.
///
/// A column with a masked cell (a ``numpy.ma.MaskedArray``) on a kept row is left out, as
/// ``ahv fit`` leaves out a CSV column with an empty cell; so is a column of words (e.g. the
/// engine sweep's ``mode``). The GIL is released during the fits.
///
/// Parameters
/// ----------
/// aero_table : dict of str to array-like
///     An aero table: numpy columns named as the CSV columns of ``ahv aero sweep`` (e.g. an
///     ``aero_sweep`` result).
/// engine_table : dict of str to array-like
///     An engine table: columns named as those of ``ahv engine sweep`` (e.g. an
///     ``engine_sweep`` result); the rows with status "ok" only are used.
/// folds : int, default 5
///     Folds of the cross-validation (``cv_re_percent``).
/// fits_toml : str, optional
///     A fit set as TOML text (the terms of each coefficient; default: the built-in set).
/// search : bool, default False
///     Search each coefficient's structure, as ``ahv fit --search`` (not with
///     ``fits_toml``).
/// max_terms : int, default 14
///     Most terms per coefficient of the search.
/// degree : int, default 3
///     Highest polynomial degree of the search's candidate library.
///
/// Returns
/// -------
/// Model
///     The fitted ahv-model/1 model.
///
/// Raises
/// ------
/// ahv.InputError
///     For bad input (columns, terms, values, a fit-set TOML, ``search`` with
///     ``fits_toml``), naming the column or field.
/// ahv.AhvError
///     When a fit fails otherwise.
///
/// Warns
/// -----
/// RuntimeWarning
///     For each warning attached to the fitted model (e.g. rank deficiency).
#[pyfunction]
#[pyo3(signature = (aero_table, engine_table, *, folds=DEFAULT_FOLDS as i64, fits_toml=None, search=false, max_terms=DEFAULT_MAX_TERMS, degree=DEFAULT_DEGREE), text_signature = "(aero_table, engine_table, *, folds=5, fits_toml=None, search=False, max_terms=14, degree=3)")]
#[allow(clippy::too_many_arguments)]
fn fit(
    py: Python<'_>,
    aero_table: &Bound<'_, PyDict>,
    engine_table: &Bound<'_, PyDict>,
    folds: i64,
    fits_toml: Option<String>,
    search: bool,
    max_terms: usize,
    degree: u32,
) -> PyResult<PyModel> {
    let search = search.then_some((max_terms, degree));
    Ok(fit_tables(py, aero_table, engine_table, folds, fits_toml, search)?.0)
}

/// The twelve fits of [`fit`] and their report; `search` = `(max_terms, degree)` for the
/// structure search of `ahv fit --search`.
fn fit_tables<'py>(
    py: Python<'py>,
    aero_table: &Bound<'py, PyDict>,
    engine_table: &Bound<'py, PyDict>,
    folds: i64,
    fits_toml: Option<String>,
    search: Option<(usize, u32)>,
) -> PyResult<(PyModel, Bound<'py, PyDict>)> {
    let aero = read_table(aero_table, false)?;
    let engine = read_table(engine_table, true)?;
    let folds = ahv::request::fit::check_folds(folds).map_err(|e| input(e.0))?;
    let (max_terms, degree) = search.unwrap_or((DEFAULT_MAX_TERMS, DEFAULT_DEGREE));
    let req = FitRequest::new(
        folds,
        fits_toml.as_deref(),
        search.is_some(),
        max_terms,
        degree,
        false,
    )
    .map_err(crate::errors::anyhow_error)?;
    let fits = py
        .detach(|| {
            req.run(&aero, &engine, false, &|what| {
                format!("{what} on two tables")
            })
        })
        .map_err(crate::errors::anyhow_error)?;
    let (all, searches) = (fits.model, fits.searches);
    warn_all(py, &all.model.warnings)?;
    let mut r = all.report(&aero, &engine);
    r.search = searches;
    let report = report_to_py(py, &r)?;
    Ok((
        PyModel {
            inner: all.model.into(),
        },
        report,
    ))
}

/// The twelve fits of ``fit`` and their report.
///
/// Parameters
/// ----------
/// aero_table : dict of str to array-like
///     An aero table: numpy columns named as the CSV columns of ``ahv aero sweep`` (e.g. an
///     ``aero_sweep`` result).
/// engine_table : dict of str to array-like
///     An engine table: columns named as those of ``ahv engine sweep`` (e.g. an
///     ``engine_sweep`` result); the rows with status "ok" only are used.
/// folds : int, default 5
///     Folds of the cross-validation (``cv_re_percent``).
/// fits_toml : str, optional
///     A fit set as TOML text (the terms of each coefficient; default: the built-in set).
/// search : bool, default False
///     Search each coefficient's structure, as ``ahv fit --search`` (not with
///     ``fits_toml``).
/// max_terms : int, default 14
///     Most terms per coefficient of the search.
/// degree : int, default 3
///     Highest polynomial degree of the search's candidate library.
///
/// Returns
/// -------
/// model : Model
///     The fitted ahv-model/1 model.
/// report : dict
///     The library's ``FitReport``, the keys of ``ahv fit --json``: ``re_percent`` and
///     ``cv_re_percent`` per coefficient [%] (Eq. 1), ``rows`` of the two tables,
///     ``warnings``, ``rate_terms``, ``validation``; with ``search``, ``search``.
///
/// Raises
/// ------
/// ahv.InputError
///     For bad input (columns, terms, values, a fit-set TOML, ``search`` with
///     ``fits_toml``), naming the column or field.
/// ahv.AhvError
///     When a fit fails otherwise.
///
/// Warns
/// -----
/// RuntimeWarning
///     For each warning attached to the fitted model (e.g. rank deficiency).
#[pyfunction]
#[pyo3(signature = (aero_table, engine_table, *, folds=DEFAULT_FOLDS as i64, fits_toml=None, search=false, max_terms=DEFAULT_MAX_TERMS, degree=DEFAULT_DEGREE), text_signature = "(aero_table, engine_table, *, folds=5, fits_toml=None, search=False, max_terms=14, degree=3)")]
#[allow(clippy::too_many_arguments)]
fn fit_with_report<'py>(
    py: Python<'py>,
    aero_table: &Bound<'py, PyDict>,
    engine_table: &Bound<'py, PyDict>,
    folds: i64,
    fits_toml: Option<String>,
    search: bool,
    max_terms: usize,
    degree: u32,
) -> PyResult<(PyModel, Bound<'py, PyDict>)> {
    let search = search.then_some((max_terms, degree));
    fit_tables(py, aero_table, engine_table, folds, fits_toml, search)
}

/// The candidate library of one coefficient in the structure search (``ahv fit --search``).
///
/// Parameters
/// ----------
/// aero_table : dict of str to array-like
///     An aero table: numpy columns named as the CSV columns of ``ahv aero sweep`` (e.g. an
///     ``aero_sweep`` result).
/// engine_table : dict of str to array-like
///     An engine table: columns named as those of ``ahv engine sweep`` (e.g. an
///     ``engine_sweep`` result); the rows with status "ok" only are used.
/// coefficient : str
///     One of the twelve coefficient names (``c_lift_a``, ``c_drag_a``, ...).
/// degree : int, default 3
///     Highest polynomial degree of the candidates.
///
/// Returns
/// -------
/// list of str
///     Term texts over the table columns, in library order.
///
/// Raises
/// ------
/// ahv.InputError
///     For an unknown coefficient (listing the allowed ones), a bad ``degree`` or bad
///     tables.
#[pyfunction]
#[pyo3(signature = (aero_table, engine_table, coefficient, *, degree=3))]
fn search_library(
    aero_table: &Bound<'_, PyDict>,
    engine_table: &Bound<'_, PyDict>,
    coefficient: &str,
    degree: u32,
) -> PyResult<Vec<String>> {
    if !ahv::fit::COEFFICIENTS.contains(&coefficient) {
        return Err(input(format!(
            "coefficient {coefficient:?}: allowed one of {}",
            ahv::fit::COEFFICIENTS.join(", ")
        )));
    }
    let aero = read_table(aero_table, false)?;
    let engine = read_table(engine_table, true)?;
    let so = SearchOptions {
        degree,
        ..Default::default()
    };
    so.check().map_err(fit_error)?;
    let so =
        ahv::fitcheck::search_options_for(&engine, &so).map_err(crate::errors::pipeline_error)?;
    Ok(ahv::fit::search::library(coefficient, &aero, &engine, &so))
}

/// Orthogonal matching pursuit on a design matrix.
///
/// The selection of the structure search, Gram form. The design matrix is used as given:
/// pass unit-norm columns to compare with ``sklearn.linear_model.orthogonal_mp``.
///
/// Parameters
/// ----------
/// design : numpy.ndarray of float, shape (rows, terms)
///     The design matrix, used as given.
/// target : array-like of float, shape (rows,)
///     The target column (a masked cell is an ``InputError``).
/// n_nonzero_coefs : int
///     Most steps (terms selected).
///
/// Returns
/// -------
/// list of (list of int, list of float)
///     The path, one ``(support, coefficients)`` per step, at most ``n_nonzero_coefs``
///     steps.
///
/// Raises
/// ------
/// ahv.InputError
///     For mismatched shapes or non-finite values.
#[pyfunction]
fn omp<'py>(
    py: Python<'py>,
    design: PyReadonlyArray2<'py, f64>,
    target: &Bound<'py, PyAny>,
    n_nonzero_coefs: usize,
) -> PyResult<Vec<(Vec<usize>, Vec<f64>)>> {
    let a = design_from(&design)?;
    let b = column("target", target)?;
    let path = py
        .detach(|| ahv::fit::search::omp(&a.data, a.rows, &b, n_nonzero_coefs))
        .map_err(fit_error)?;
    Ok(path
        .into_iter()
        .map(|s| (s.support, s.coefficients))
        .collect())
}

/// Weighted least squares on a design matrix (QR).
///
/// Minimum norm, with a ``RuntimeWarning``, when the matrix is rank-deficient.
///
/// Parameters
/// ----------
/// design : numpy.ndarray of float, shape (rows, terms)
///     The design matrix, used as given.
/// target : array-like of float, shape (rows,)
///     The target column (a masked cell is an ``InputError``).
/// weights : array-like of float, optional
///     Row weights (default: 1 for every row).
/// folds : int, default 5
///     Folds of the cross-validation (0: none).
/// rcond : float, optional
///     Relative cutoff of the singular values for the rank.
///
/// Returns
/// -------
/// dict
///     ``coefficients`` (numpy array), ``rank``, ``singular_values``,
///     ``condition_number``, ``warnings``, ``rows``, ``re_percent`` [%] (Eq. 1),
///     ``max_abs_error`` (in the target's unit), ``r2`` [1], ``cv_re_percent`` [%] and
///     ``predicted`` (numpy array).
///
/// Raises
/// ------
/// ahv.InputError
///     For mismatched shapes, masked or non-finite values, bad weights or folds.
///
/// Warns
/// -----
/// RuntimeWarning
///     For each warning of the fit (rank deficiency, ...).
#[pyfunction]
#[pyo3(signature = (design, target, *, weights=None, folds=DEFAULT_FOLDS, rcond=None), text_signature = "(design, target, *, weights=None, folds=5, rcond=None)")]
fn lstsq<'py>(
    py: Python<'py>,
    design: PyReadonlyArray2<'py, f64>,
    target: &Bound<'py, PyAny>,
    weights: Option<&Bound<'py, PyAny>>,
    folds: usize,
    rcond: Option<f64>,
) -> PyResult<Bound<'py, PyDict>> {
    let a = design_from(&design)?;
    let b = column("target", target)?;
    let w = weights.map(|w| column("weights", w)).transpose()?;
    let opts = FitOptions {
        weights: w,
        folds,
        rcond,
    };
    let fit = py
        .detach(|| ahv::fit::least_squares(&a, &b, &opts))
        .map_err(fit_error)?;
    warn_all(py, &fit.warnings)?;
    lstsq_dict(py, &fit, None)
}

/// The design matrix of terms over a dict of columns.
///
/// Parameters
/// ----------
/// data : dict of str to array-like
///     The columns.
/// terms : str
///     Comma-separated terms over the column names (as ``ahv fit --terms``).
///
/// Returns
/// -------
/// numpy.ndarray of float, shape (rows, terms)
///
/// Raises
/// ------
/// ahv.InputError
///     For an unknown column or a bad term, naming it.
#[pyfunction]
fn design_matrix<'py>(
    py: Python<'py>,
    data: &Bound<'py, PyDict>,
    terms: &str,
) -> PyResult<Bound<'py, PyAny>> {
    let t = read_table(data, false)?;
    let list = TermList::parse_with(terms, &t.names()).map_err(fit_error)?;
    let d = t.design(&list).map_err(fit_error)?;
    let arr = PyArray1::from_vec(py, d.data).reshape([d.rows, d.cols])?;
    Ok(arr.into_any())
}

/// The generic fit of ``ahv fit --data --target --terms``.
///
/// Column ``target`` of a dict of columns on comma-separated ``terms``.
///
/// Parameters
/// ----------
/// data : dict of str to array-like
///     The columns.
/// target : str
///     The name of the target column.
/// terms : str
///     Comma-separated terms over the column names.
/// weights : array-like of float, optional
///     Row weights (default: 1 for every row).
/// folds : int, default 5
///     Folds of the cross-validation (0: none).
///
/// Returns
/// -------
/// dict
///     The keys of ``ahv fit --data ... --json``: those of ``lstsq`` plus ``terms``.
///
/// Raises
/// ------
/// ahv.InputError
///     For an unknown column, a bad term or bad values, naming it.
///
/// Warns
/// -----
/// RuntimeWarning
///     For each warning of the fit.
#[pyfunction]
#[pyo3(signature = (data, target, terms, *, weights=None, folds=DEFAULT_FOLDS), text_signature = "(data, target, terms, *, weights=None, folds=5)")]
fn fit_terms<'py>(
    py: Python<'py>,
    data: &Bound<'py, PyDict>,
    target: &str,
    terms: &str,
    weights: Option<&Bound<'py, PyAny>>,
    folds: usize,
) -> PyResult<Bound<'py, PyDict>> {
    let t = read_table(data, false)?;
    let w = weights.map(|w| column("weights", w)).transpose()?;
    let opts = FitOptions {
        weights: w,
        folds,
        rcond: None,
    };
    let (list, fit) = py
        .detach(|| ahv::fit::fit_table(&t, target, terms, &opts))
        .map_err(fit_error)?;
    warn_all(py, &fit.warnings)?;
    lstsq_dict(py, &fit, Some(list.texts()))
}

/// Least squares with linear constraints and an optional L1 penalty.
///
/// Parameters
/// ----------
/// design : numpy.ndarray of float, shape (rows, terms)
///     The design matrix, used as given.
/// target : array-like of float, shape (rows,)
///     The target column (a masked cell is an ``InputError``).
/// constraints : sequence of (sequence of float, str, float), default ()
///     Linear constraints ``(row, kind, rhs)``: ``row · x`` ``kind`` ``rhs`` with kind
///     ``"eq"``, ``"le"`` or ``"ge"``.
/// lasso_lambda : float, optional
///     L1 penalty weight (on column-scaled coefficients).
/// unpenalized : sequence of int, default ()
///     Term indices free of the penalty.
/// weights : array-like of float, optional
///     Row weights (default: 1 for every row).
///
/// Returns
/// -------
/// dict
///     ``status`` (``"solved"``, ``"infeasible"``, ``"not_converged"``), ``coefficients``
///     (numpy array, or ``None``), ``active`` (constraint indices), ``max_violation``,
///     ``selected`` (terms kept) and ``re_percent`` [%].
///
/// Raises
/// ------
/// ahv.InputError
///     For an unknown constraint kind (naming the constraint), mismatched shapes or bad
///     values.
#[pyfunction]
#[pyo3(signature = (design, target, *, constraints=Vec::new(), lasso_lambda=None, unpenalized=Vec::new(), weights=None), text_signature = "(design, target, *, constraints=(), lasso_lambda=None, unpenalized=(), weights=None)")]
#[allow(clippy::too_many_arguments)]
fn constrained_lstsq<'py>(
    py: Python<'py>,
    design: PyReadonlyArray2<'py, f64>,
    target: &Bound<'py, PyAny>,
    constraints: Vec<(Vec<f64>, String, f64)>,
    lasso_lambda: Option<f64>,
    unpenalized: Vec<usize>,
    weights: Option<&Bound<'py, PyAny>>,
) -> PyResult<Bound<'py, PyDict>> {
    let a = design_from(&design)?;
    let b = column("target", target)?;
    let w = weights.map(|w| column("weights", w)).transpose()?;
    let mut cs = Vec::new();
    for (i, (row, kind, rhs)) in constraints.into_iter().enumerate() {
        let kind = match kind.as_str() {
            "eq" => ConstraintKind::Eq,
            "le" => ConstraintKind::Le,
            "ge" => ConstraintKind::Ge,
            other => {
                return Err(input(format!(
                    "constraint {i}: kind {other:?}, expected \"eq\", \"le\" or \"ge\""
                )));
            }
        };
        cs.push(Constraint {
            row,
            kind,
            rhs,
            label: format!("constraint {i}"),
        });
    }
    let opts = ConstrainedOptions {
        weights: w,
        constraints: cs,
        lasso: lasso_lambda.map(|lambda| Lasso {
            lambda,
            unpenalized,
        }),
    };
    let f = py
        .detach(|| ahv::fit::constrained_least_squares(&a, &b, &opts))
        .map_err(fit_error)?;
    let d = PyDict::new(py);
    d.set_item(
        "status",
        match f.status {
            FitStatus::Solved => "solved",
            FitStatus::Infeasible => "infeasible",
            FitStatus::NotConverged => "not_converged",
        },
    )?;
    match &f.coefficients {
        Some(c) => d.set_item("coefficients", PyArray1::from_slice(py, c))?,
        None => d.set_item("coefficients", py.None())?,
    }
    d.set_item("active", f.active.clone())?;
    d.set_item("max_violation", f.max_violation)?;
    d.set_item("selected", f.selected.clone())?;
    d.set_item("re_percent", f.stats.as_ref().and_then(|s| s.re_percent))?;
    Ok(d)
}

/// Registers the fit functions and the `Model` class.
pub(crate) fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<PyModel>()?;
    m.add_function(wrap_pyfunction!(fit, m)?)?;
    m.add_function(wrap_pyfunction!(fit_with_report, m)?)?;
    m.add_function(wrap_pyfunction!(lstsq, m)?)?;
    m.add_function(wrap_pyfunction!(design_matrix, m)?)?;
    m.add_function(wrap_pyfunction!(fit_terms, m)?)?;
    m.add_function(wrap_pyfunction!(search_library, m)?)?;
    m.add_function(wrap_pyfunction!(omp, m)?)?;
    m.add_function(wrap_pyfunction!(constrained_lstsq, m)?)?;
    Ok(())
}
