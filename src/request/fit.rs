//! The twelve fits as the front ends ask for them (`ahv fit --aero --engine`, `ahv.fit`,
//! `ahv.fit_with_report`): the folds, a fit set or the structure search, the tables read from
//! CSV, and the report's held-out RE and control-effect sections.

use super::invalid;
use crate::error::{InputError, fit_error, input_error, pipeline_error};
use crate::fitcheck::{ControlSummary, FitColumn, comparison_markdown, control_markdown};
use crate::pipeline::{AeroGrid, EngineGrid, FlightModel, Pipeline};
use ahv_fit::search::{SearchAll, SearchOptions};
use ahv_fit::table::{AERO_AXES, AERO_COLUMNS, ENGINE_AXES, ENGINE_COLUMNS};
use ahv_fit::validate::{CoefficientValidation, validate};
use ahv_fit::{
    AnyModel, FitAll, FitOptions, FitSet, Grid, Table, TableModel, VehicleData, fit_all,
};
use anyhow::Result;
use std::collections::BTreeMap;
use std::path::Path;

/// Folds of the cross-validation (`cv_re_percent`, and the search's grouped folds).
pub const DEFAULT_FOLDS: usize = 5;
/// Most terms per coefficient of the structure search (`--max-terms`).
pub use ahv_fit::search::DEFAULT_MAX_TERMS;
/// Total degree of the search library's products.
pub const DEFAULT_DEGREE: u32 = 3;

/// How to fit the twelve coefficients.
#[derive(Clone, Debug)]
pub struct FitRequest {
    /// Cross-validation folds (0: none).
    pub folds: usize,
    /// The term structures (the built-in set unless given); with `search`, the structures the
    /// report compares the search with.
    pub fits: FitSet,
    /// Search the structures instead (`None`: the fit set's).
    pub search: Option<SearchOptions>,
}

/// The fits of a [`FitRequest`].
#[derive(Clone, Debug)]
pub struct Fits {
    /// The model's fits: the searched ones with a search, else the fit set's.
    pub model: FitAll,
    /// The fit set's fits beside a search (for the report's comparison).
    pub fixed: Option<FitAll>,
    /// Each coefficient's search (empty without one).
    pub searches: Vec<ahv_fit::search::CoefficientSearch>,
}

impl FitRequest {
    /// A request from the front ends' options: `fits_toml` (a fit set's TOML text) and
    /// `search` with its `max_terms` and `degree`.
    ///
    /// # Errors
    /// A fit set that does not parse, search options out of range, or a fit set with a search
    /// when nothing compares them (`compare`: the CLI's `--report`).
    pub fn new(
        folds: usize,
        fits_toml: Option<&str>,
        search: bool,
        max_terms: usize,
        degree: u32,
        compare: bool,
    ) -> Result<FitRequest> {
        if search && fits_toml.is_some() && !compare {
            return Err(InputError(
                "fits: the search chooses the structures; a fit set beside it is only the \
                 report's comparison (give one of the two)"
                    .to_string(),
            )
            .into());
        }
        let fits = match fits_toml {
            Some(t) => FitSet::from_toml_str(t).map_err(fit_error)?,
            None => FitSet::builtin(),
        };
        let search = if search {
            let so = SearchOptions {
                max_terms,
                degree,
                folds,
                mass_flow_scale: None,
            };
            so.check().map_err(fit_error)?;
            Some(so)
        } else {
            None
        };
        Ok(FitRequest {
            folds,
            fits,
            search,
        })
    }

    /// Fits `aero` and `engine` (the `ok` rows); with `compare`, the fit set's fits too beside
    /// a search. The model's description is `describe(method)`. The vehicle data are the
    /// paper's Table 2 (the default vehicle's mass and reference values).
    ///
    /// # Errors
    /// A fit or search that fails (bad input or numerical).
    pub fn run(
        &self,
        aero: &Table,
        engine: &Table,
        compare: bool,
        describe: &dyn Fn(&str) -> String,
    ) -> Result<Fits> {
        let opts = FitOptions {
            folds: self.folds,
            ..Default::default()
        };
        let fixed = || -> Result<FitAll> {
            let mut all = fit_all(aero, engine, &self.fits, VehicleData::paper(43.0), &opts)
                .map_err(fit_error)?;
            all.model.description = describe("least-squares fits of Eqs. 2-13");
            Ok(all)
        };
        match &self.search {
            None => Ok(Fits {
                model: fixed()?,
                fixed: None,
                searches: Vec::new(),
            }),
            Some(so) => {
                let SearchAll {
                    mut fits, searches, ..
                } = crate::fitcheck::search_tables(
                    aero,
                    engine,
                    VehicleData::paper(43.0),
                    so,
                    &opts,
                )
                .map_err(pipeline_error)?;
                fits.model.description = describe(&format!(
                    "searched structures (OMP, <= {} terms, degree {}, {}-fold grouped CV)",
                    so.max_terms, so.degree, so.folds
                ));
                Ok(Fits {
                    model: fits,
                    fixed: if compare { Some(fixed()?) } else { None },
                    searches,
                })
            }
        }
    }
}

impl Fits {
    /// The fits the report compares: the fit set's (`paper structure`) and the searched.
    pub fn columns(&self) -> Vec<(&'static str, &FitAll)> {
        match (&self.fixed, self.searches.is_empty()) {
            (_, true) => vec![("paper structure", &self.model)],
            (Some(f), false) => vec![("paper structure", f), ("searched", &self.model)],
            (None, false) => vec![("searched", &self.model)],
        }
    }
}

/// A CSV reader on `path` (cells trimmed) and its header.
fn open_csv(path: &Path) -> Result<(csv::Reader<std::fs::File>, Vec<String>)> {
    let bad = |e: &dyn std::fmt::Display| input_error(format!("{}: {e}", path.display()));
    let mut rdr = csv::ReaderBuilder::new()
        .trim(csv::Trim::All)
        .from_path(path)
        .map_err(|e| bad(&e))?;
    let header = rdr
        .headers()
        .map_err(|e| bad(&e))?
        .iter()
        .map(str::to_string)
        .collect();
    Ok((rdr, header))
}

/// Reads a CSV into numeric columns and its row count. With `ok_only`, keeps rows whose
/// `status` is `ok`. Columns with a non-numeric or empty cell on a kept row are left out
/// (`status` always is).
///
/// # Errors
/// A file that cannot be read or parsed (bad input, naming the file).
pub fn read_table(path: &Path, ok_only: bool) -> Result<(Table, usize)> {
    let bad = |e: &dyn std::fmt::Display| input_error(format!("{}: {e}", path.display()));
    let (mut rdr, header) = open_csv(path)?;
    let status_col = header.iter().position(|h| h == "status");
    if ok_only && status_col.is_none() {
        return Err(bad(
            &"no `status` column (an engine table of `ahv engine sweep` has one)",
        ));
    }
    let mut cols: Vec<Option<Vec<f64>>> = vec![Some(Vec::new()); header.len()];
    let mut total = 0usize;
    for rec in rdr.records() {
        let rec = rec.map_err(|e| bad(&e))?;
        total += 1;
        if ok_only && status_col.and_then(|k| rec.get(k)) != Some("ok") {
            continue;
        }
        for (k, col) in cols.iter_mut().enumerate() {
            if Some(k) == status_col {
                *col = None;
                continue;
            }
            if let Some(c) = col {
                match rec.get(k).and_then(|s| s.parse::<f64>().ok()) {
                    Some(v) if v.is_finite() => c.push(v),
                    _ => *col = None,
                }
            }
        }
    }
    let map: BTreeMap<String, Vec<f64>> = header
        .into_iter()
        .zip(cols)
        .filter_map(|(h, c)| c.map(|c| (h, c)))
        .collect();
    Ok((Table::new(map).map_err(fit_error)?, total))
}

/// Reads a database CSV into a grid over `axes` with value columns `columns`; with
/// `status`, a row whose `status` is not `ok` is a hole (and an empty value cell is one too).
///
/// # Errors
/// A file that cannot be read, a missing column, a cell that is not a finite number, or rows
/// that are not a full grid (bad input, naming the file).
pub fn read_grid(path: &Path, axes: &[&str], columns: &[&str], status: bool) -> Result<Grid> {
    let bad = |e: &dyn std::fmt::Display| input_error(format!("{}: {e}", path.display()));
    let (mut rdr, header) = open_csv(path)?;
    let find = |name: &str| {
        header.iter().position(|h| h == name).ok_or_else(|| {
            bad(&format!(
                "no column `{name}` (a table model needs {} and {})",
                axes.join(", "),
                columns.join(", ")
            ))
        })
    };
    let ax: Vec<usize> = axes.iter().map(|n| find(n)).collect::<Result<_>>()?;
    let co: Vec<usize> = columns.iter().map(|n| find(n)).collect::<Result<_>>()?;
    let st = if status { Some(find("status")?) } else { None };
    let number = |cell: &str, r: usize, col: &str| -> Result<f64> {
        cell.parse::<f64>()
            .ok()
            .filter(|v| v.is_finite())
            .ok_or_else(|| {
                bad(&format!(
                    "row {}, column {col}: {cell:?} is not a finite number",
                    r + 1
                ))
            })
    };
    let mut coords: Vec<Vec<f64>> = vec![Vec::new(); axes.len()];
    let mut values: Vec<Vec<Option<f64>>> = vec![Vec::new(); columns.len()];
    for (r, rec) in rdr.records().enumerate() {
        let rec = rec.map_err(|e| bad(&e))?;
        for (k, &i) in ax.iter().enumerate() {
            coords[k].push(number(rec.get(i).unwrap_or(""), r, axes[k])?);
        }
        let ok = st.is_none_or(|i| rec.get(i) == Some("ok"));
        for (k, &i) in co.iter().enumerate() {
            let cell = rec.get(i).unwrap_or("");
            values[k].push(if ok && !cell.is_empty() {
                Some(number(cell, r, columns[k])?)
            } else {
                None
            });
        }
    }
    let refs: Vec<&[f64]> = coords.iter().map(Vec::as_slice).collect();
    Grid::from_rows(axes, &refs, columns, &values)
        .map_err(|e| fit_error(e).context(path.display().to_string()))
}

/// The table model (`ahv model table`) of an aero database CSV and optionally an engine one,
/// with `vehicle`.
///
/// # Errors
/// As [`read_grid`], and tables the model refuses.
pub fn table_model_of(
    aero: &Path,
    engine: Option<&Path>,
    vehicle: VehicleData,
) -> Result<TableModel> {
    let a = read_grid(aero, &AERO_AXES, &AERO_COLUMNS, false)?;
    let e = match engine {
        Some(p) => Some(read_grid(p, &ENGINE_AXES, &ENGINE_COLUMNS, true)?),
        None => None,
    };
    let source = match engine {
        Some(e) => format!("table: {} + {}", aero.display(), e.display()),
        None => format!("table: {}", aero.display()),
    };
    TableModel::new(source, vehicle, a, e).map_err(fit_error)
}

/// The tables' box as two-level grids (each axis [min, max]).
fn boxes(aero: &Table, engine: &Table) -> Result<(AeroGrid, EngineGrid)> {
    let r = |t: &Table, c: &str| -> Result<Vec<f64>> {
        let v = t.column(c).map_err(fit_error)?;
        let lo = v.iter().cloned().fold(f64::INFINITY, f64::min);
        let hi = v.iter().cloned().fold(f64::NEG_INFINITY, f64::max);
        Ok(vec![lo, hi])
    };
    Ok((
        AeroGrid {
            mach: r(aero, "mach")?,
            alpha_deg: r(aero, "alpha_deg")?,
            beta_deg: r(aero, "beta_deg")?,
            de1_deg: r(aero, "de1_deg")?,
            de2_deg: r(aero, "de2_deg")?,
            dr_deg: r(aero, "dr_deg")?,
        },
        EngineGrid {
            mach: r(engine, "mach")?,
            alpha_deg: r(engine, "alpha_deg")?,
            beta_deg: r(engine, "beta_deg")?,
            altitude_km: r(engine, "altitude_km")?,
            phi: r(engine, "phi")?,
        },
    ))
}

/// The report's sections beyond the training RE of CSV fits (`ahv fit --report`): the
/// training and held-out RE of each compared fit (`validation_points` seeded points inside the
/// tables' box computed by `pipeline`'s aero and engine code, `vehicle_label` naming it), and
/// the control effect at the Table 6 points against the table model of the same CSVs. Returns
/// the Markdown and the last fit's held-out validation.
///
/// # Errors
/// A validation set or a control summary that cannot be computed (the table model's own
/// failure is a sentence in the report, not an error: CSVs that are not a full grid).
pub fn report_sections(
    pipeline: &Pipeline,
    aero_t: &Table,
    engine_t: &Table,
    csvs: (&Path, &Path),
    fits: &Fits,
    validation_points: usize,
    vehicle_label: &str,
) -> Result<(String, BTreeMap<String, CoefficientValidation>)> {
    let cols = fits.columns();
    let vals: Vec<Option<BTreeMap<String, CoefficientValidation>>> = if validation_points > 0 {
        let (ag, eg) = boxes(aero_t, engine_t)?;
        let vs = crate::fitcheck::validation_set(
            pipeline,
            &ag,
            &eg,
            validation_points,
            validation_points,
            crate::outputs::fit::VALIDATION_SEED,
        )
        .map_err(pipeline_error)?;
        cols.iter()
            .map(|(_, f)| Some(validate(&f.model, &vs.aero, &vs.engine)))
            .collect()
    } else {
        vec![None; cols.len()]
    };
    let note = if validation_points > 0 {
        format!(
            "on {validation_points} aero and {validation_points} engine points drawn uniformly \
             inside the tables' box (ChaCha8 seed {}; engine points with status ok only), \
             computed by the aero and engine code of {vehicle_label}.",
            crate::outputs::fit::VALIDATION_SEED
        )
    } else {
        "not computed (--validation-points 0).".to_string()
    };
    let fc: Vec<FitColumn<'_>> = cols
        .iter()
        .zip(&vals)
        .map(|((label, fits), v)| FitColumn {
            label,
            fits,
            validation: v.as_ref(),
        })
        .collect();
    let mut md = String::from("\n## Training and held-out RE\n\n");
    md.push_str(&comparison_markdown(&fc, &note));
    if pipeline.has_engine() {
        md.push_str(&control_section(pipeline, csvs, &cols, &fits.model)?);
    }
    let last = vals.last().cloned().flatten().unwrap_or_default();
    Ok((md, last))
}

/// The control-effect section: each fitted model and the table model of the same CSVs at the
/// Table 6 points (corridor on the standard-fidelity grid).
fn control_section(
    p: &Pipeline,
    (aero, engine): (&Path, &Path),
    cols: &[(&str, &FitAll)],
    written: &FitAll,
) -> Result<String> {
    let head = "\n## Control effect of the fit error (Table 6 points)\n\n";
    // The reference is the table model of the same CSVs; CSVs that are not a full grid (a
    // filtered or hand-made table) make none, and the fit itself stands without this section.
    let table = match table_model_of(aero, Some(engine), written.model.vehicle.clone()) {
        Ok(t) => t,
        Err(e) => {
            return Ok(format!(
                "{head}Not computed: the CSVs make no table model to compare with ({e:#}).\n"
            ));
        }
    };
    let eng = p.engine().map_err(pipeline_error)?.clone();
    let (v, h) = crate::study::Fidelity::Standard.corridor_axes();
    let summary = |m: AnyModel| -> Result<ControlSummary> {
        let f =
            FlightModel::new(m, &Default::default(), Some(eng.clone())).map_err(pipeline_error)?;
        crate::fitcheck::control_summary(&f, &v, &h).map_err(pipeline_error)
    };
    let reference = summary(AnyModel::Table(table))?;
    let models: Vec<(&str, ControlSummary)> = cols
        .iter()
        .map(|(l, f)| Ok((*l, summary(AnyModel::Terms(f.model.clone()))?)))
        .collect::<Result<_>>()?;
    let refs: Vec<(&str, &ControlSummary)> = models.iter().map(|(l, m)| (*l, m)).collect();
    Ok(format!(
        "{head}Level trim (`ahv trim`), the \
         short-period pole (`ahv linearize`) and the corridor area (cells inside x dV x dH on \
         the 50 m/s x 0.5 km grid of 1400-2200 m/s, 18-36 km) of each fitted model against \
         the table model of the same CSVs (`ahv model table`: no fit error). Targets: \
         |dalpha| <= 0.1 deg, |d de| <= 0.5 deg, |d dT| <= 0.01, pole within 3 %.\n\n{}",
        control_markdown(("table", &reference), &refs)
    ))
}

/// `folds` for the wheel, which takes any integer: 0 or more.
///
/// # Errors
/// A negative count.
pub fn check_folds(folds: i64) -> Result<usize, InputError> {
    usize::try_from(folds).map_err(|_| invalid("folds", folds, "0 (none) or more"))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_fit_set_beside_a_search_needs_a_comparison() {
        let toml = ahv_fit::fitset::BUILTIN_FITS_TOML;
        let e = FitRequest::new(5, Some(toml), true, 12, 3, false).unwrap_err();
        assert!(
            crate::error::is_input(&e) && e.to_string().starts_with("fits: "),
            "{e}"
        );
        assert!(FitRequest::new(5, Some(toml), true, 12, 3, true).is_ok());
        assert!(FitRequest::new(5, None, true, 0, 3, false).is_err());
        assert!(check_folds(-1).unwrap_err().0.starts_with("folds = -1"));
    }
}
