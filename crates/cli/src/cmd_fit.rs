//! `ahv fit` (issue 5): the twelve fits of Eqs. 2-13 into a model file, or a generic fit of one
//! column on any terms.

use crate::cmd_model::fit_error;
use crate::util::{input_error, pipeline_error, print_json, print_text};
use ahv::fit::search::SearchOptions;
use ahv::fit::validate::{CoefficientValidation, validate};
use ahv::fit::{AnyModel, FitAll, FitOptions, FitSet, Table, VehicleData, fit_all, fit_table};
use ahv::fitcheck::{ControlSummary, FitColumn, comparison_markdown, control_markdown};
use ahv::outputs::fit::{VALIDATION_SEED, write_outputs_with};
use ahv::pipeline::{AeroGrid, EngineGrid, FlightModel, Pipeline};
use anyhow::Result;
use clap::Args;
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

const FIT_AFTER: &str = "Modes:
  1. The twelve fits of Eqs. 2-13 (term structures of data/fits.toml, the paper's reading B):
       ahv fit --aero aero.csv --engine engine.csv --out model.json [--report fit.md] [--json]
     Engine rows are used only where `status` is `ok`. --json prints `re_percent` (Eq. 1,
     RE = ||u - u_fit|| / ||u|| x 100) for c_lift_a, c_drag_a, c_side, c_roll, c_pitch_a, c_yaw,
     c_thrust_c, c_thrust_n, c_lift_e, c_drag_e, c_pitch_e, fuel_flow. --report writes a
     Markdown report with the RE table beside the paper's Table 5 and a predicted-vs-data SVG.
     With --search the structure of each coefficient is searched instead (see docs/fit-search.md):
       ahv fit --aero aero.csv --engine engine.csv --search [--max-terms 12] [--degree 3] [--folds 5] --out model.json
     per coefficient a library of products of its variables up to --degree (symmetric: C_Y, C_l,
     C_n odd and C_L, C_D, C_m even under the joint flip of beta, dr, de1-de2; engine terms in
     Ma cos(beta), even in beta), sqrt(M), hinges max(0, dT - k) at interior dT levels, and for
     fuel flow the US76 factor rho*V; orthogonal matching pursuit picks terms one at a time and
     5-fold cross-validation holding out whole grid lines ((Mach level + alpha level) mod K)
     picks how many (at most --max-terms). The output is an ordinary ahv-model/1 file.
     --report adds, for the paper structures (and the searched ones with --search): training RE
     and held-out RE on --validation-points random points inside the tables' box computed by the
     aero and engine code of --config (the vehicle the CSVs came from), the largest error and
     where, and the control effect: trim, short-period pole and corridor area at the Table 6
     points against the table model of the same CSVs.
  2. One column on any terms:
       ahv fit --data T.csv --target COLUMN --terms \"1, mach, alpha_deg, alpha_deg*mach, mach^2\" --json
     prints `coefficients` (in term order), `re_percent`, `rows`.

Terms: products (*) and quotients (/) of column names and numbers, powers (^), sqrt(x), cos(x),
sin(x) (degrees when the variables in x end in _deg), sums or differences in parentheses such as
(de1_deg+de2_deg). A rank-deficient design gives a warning and the minimum-norm solution.

Examples:
  ahv fit --aero aero.csv --engine engine.csv --out model.json --report fit.md
  ahv fit --data aero.csv --target c_lift --terms \"1, mach, alpha_deg, (de1_deg+de2_deg)\" --json";

/// Arguments of `ahv fit`.
#[derive(Args)]
#[command(after_help = FIT_AFTER)]
pub(crate) struct FitArgs {
    /// Aerodynamic table (CSV of `ahv aero sweep`).
    #[arg(long, value_name = "CSV", requires_all = ["engine", "out"], conflicts_with = "data")]
    aero: Option<PathBuf>,
    /// Engine table (CSV of `ahv engine sweep`; rows with status `ok` only).
    #[arg(long, value_name = "CSV", requires = "aero")]
    engine: Option<PathBuf>,
    /// Output model file (ahv-model/1 JSON, written atomically).
    #[arg(long, value_name = "FILE")]
    out: Option<PathBuf>,
    /// Markdown report (plus `<stem>-predicted.svg` beside it).
    #[arg(long, value_name = "FILE.md")]
    report: Option<PathBuf>,
    /// Term-list file replacing the built-in twelve fits (TOML, format of data/fits.toml).
    #[arg(long, value_name = "FILE.toml")]
    fits: Option<PathBuf>,
    /// Number of cross-validation folds (0: none); with --search, the folds of the structure
    /// search too (2 or more; whole grid lines held out).
    #[arg(long, default_value_t = 5)]
    folds: usize,
    /// Search the term structure of each coefficient (orthogonal matching pursuit over a
    /// symmetric library of products, physical features and δT hinges, stopped by grouped
    /// cross-validation) instead of the paper's fixed structures.
    #[arg(long, conflicts_with = "fits")]
    search: bool,
    /// With --search: most terms per coefficient.
    #[arg(long, default_value_t = 12, requires = "search")]
    max_terms: usize,
    /// With --search: total degree of the library's products.
    #[arg(long, default_value_t = 3, requires = "search")]
    degree: u32,
    /// With --report: off-grid validation points (aero and engine each), computed with the
    /// vehicle of --config at seeded random points inside the tables' box (0: none).
    #[arg(long, default_value_t = 400)]
    validation_points: usize,
    /// Vehicle TOML the tables came from (default: the default vehicle): its aero and engine
    /// code computes the validation points, and its engine the control-effect corridor.
    #[arg(long, value_name = "FILE.toml")]
    config: Option<PathBuf>,
    /// Generic mode: any CSV table.
    #[arg(long, value_name = "CSV", requires_all = ["target", "terms"])]
    data: Option<PathBuf>,
    /// Generic mode: the column to fit.
    #[arg(long, value_name = "COLUMN", requires = "data")]
    target: Option<String>,
    /// Generic mode: comma-separated terms over the table's columns.
    #[arg(
        long,
        value_name = "TERMS",
        requires = "data",
        allow_hyphen_values = true
    )]
    terms: Option<String>,
    /// Generic mode: a column of row weights (>= 0).
    #[arg(long, value_name = "COLUMN", requires = "data")]
    weights: Option<String>,
    /// Print one JSON object on stdout.
    #[arg(long)]
    json: bool,
}

/// Reads a CSV into numeric columns. With `ok_only`, keeps rows whose `status` is `ok`. Columns
/// with a non-numeric or empty cell on a kept row are left out (`status` always is).
fn read_table(path: &Path, ok_only: bool) -> Result<(Table, usize)> {
    let mut rdr = csv::ReaderBuilder::new()
        .trim(csv::Trim::All)
        .from_path(path)
        .map_err(|e| input_error(format!("{}: {e}", path.display())))?;
    let header: Vec<String> = rdr
        .headers()
        .map_err(|e| input_error(format!("{}: {e}", path.display())))?
        .iter()
        .map(str::to_string)
        .collect();
    let status_col = header.iter().position(|h| h == "status");
    if ok_only && status_col.is_none() {
        return Err(input_error(format!(
            "{}: no `status` column (an engine table of `ahv engine sweep` has one)",
            path.display()
        )));
    }
    let mut cols: Vec<Option<Vec<f64>>> = vec![Some(Vec::new()); header.len()];
    let mut total = 0usize;
    for rec in rdr.records() {
        let rec = rec.map_err(|e| input_error(format!("{}: {e}", path.display())))?;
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

pub(crate) fn run(a: FitArgs) -> Result<()> {
    if let Some(data) = &a.data {
        return run_generic(&a, data);
    }
    let (Some(aero), Some(engine), Some(out)) = (&a.aero, &a.engine, &a.out) else {
        return Err(input_error(
            "give --aero A.csv --engine E.csv --out model.json, or --data T.csv --target COL --terms ... (see --help)",
        ));
    };
    let set = match &a.fits {
        Some(p) => {
            let text = std::fs::read_to_string(p)
                .map_err(|e| input_error(format!("{}: {e}", p.display())))?;
            FitSet::from_toml_str(&text).map_err(fit_error)?
        }
        None => FitSet::builtin(),
    };
    let (aero_t, aero_rows) = read_table(aero, false)?;
    let (engine_t, engine_rows) = read_table(engine, true)?;
    let opts = FitOptions {
        folds: a.folds,
        ..Default::default()
    };
    let describe = |what: &str, t: &Table, e: &Table| {
        format!(
            "{what} on {} ({} rows) and {} ({} of {} rows with status ok)",
            aero.display(),
            t.rows(),
            engine.display(),
            e.rows(),
            engine_rows
        )
    };
    let _ = aero_rows;
    // Vehicle data: the paper's Table 2 (the default vehicle's mass and reference values).
    let fixed = |set: &FitSet| -> Result<FitAll> {
        let mut all =
            fit_all(&aero_t, &engine_t, set, VehicleData::paper(43.0), &opts).map_err(fit_error)?;
        all.model.description = describe("least-squares fits of Eqs. 2-13", &aero_t, &engine_t);
        Ok(all)
    };
    let search = if a.search {
        let so = SearchOptions {
            max_terms: a.max_terms,
            degree: a.degree,
            folds: a.folds,
            mass_flow_scale: None,
        };
        so.check().map_err(fit_error)?;
        let mut s =
            ahv::fitcheck::search_tables(&aero_t, &engine_t, &so, &opts).map_err(pipeline_error)?;
        s.fits.model.description = describe(
            &format!(
                "searched structures (OMP, <= {} terms, degree {}, {}-fold grouped CV)",
                a.max_terms, a.degree, a.folds
            ),
            &aero_t,
            &engine_t,
        );
        Some(s)
    } else {
        None
    };
    // The paper structures: the model without --search, the comparison in the report with it.
    let paper_all = if search.is_none() || a.report.is_some() {
        Some(fixed(&set)?)
    } else {
        None
    };
    let all: &FitAll = match (&search, &paper_all) {
        (Some(s), _) => &s.fits,
        (None, Some(p)) => p,
        (None, None) => unreachable!("one of the two is computed"),
    };
    let mut extra = String::new();
    let mut validation = BTreeMap::new();
    if let Some(report) = &a.report {
        let pipeline = load_pipeline(a.config.as_deref())?;
        let mut cols: Vec<(&str, &FitAll)> = Vec::new();
        if let Some(p) = &paper_all {
            cols.push(("paper structure", p));
        }
        if let Some(s) = &search {
            cols.push(("searched", &s.fits));
        }
        let vals: Vec<Option<BTreeMap<String, CoefficientValidation>>> = if a.validation_points > 0
        {
            let (ag, eg) = boxes(&aero_t, &engine_t)?;
            let vs = ahv::fitcheck::validation_set(
                &pipeline,
                &ag,
                &eg,
                a.validation_points,
                a.validation_points,
                VALIDATION_SEED,
            )
            .map_err(pipeline_error)?;
            cols.iter()
                .map(|(_, f)| Some(validate(&f.model, &vs.aero, &vs.engine)))
                .collect()
        } else {
            vec![None; cols.len()]
        };
        let note = if a.validation_points > 0 {
            format!(
                "on {} aero and {} engine points drawn uniformly inside the tables' box (ChaCha8 \
                 seed {VALIDATION_SEED}; engine points with status ok only), computed by the \
                 aero and engine code of {}.",
                a.validation_points,
                a.validation_points,
                a.config
                    .as_ref()
                    .map_or("the default vehicle".to_string(), |p| p
                        .display()
                        .to_string())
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
        extra.push_str("\n## Training and held-out RE\n\n");
        extra.push_str(&comparison_markdown(&fc, &note));
        if let Some(Some(v)) = vals.last() {
            validation = v.clone();
        }
        // The control effect: the fitted models against the table model of the same CSVs.
        if pipeline.has_engine() {
            extra.push_str(&control_section(&pipeline, aero, engine, &cols, all)?);
        }
        let _ = report;
    }
    write_outputs_with(all, out, a.report.as_deref(), &extra)?;
    crate::util::warn(&all.model.warnings);
    if a.json {
        let mut r = all.report(&aero_t, &engine_t);
        r.validation = validation;
        if let Some(s) = &search {
            r.search = s.searches.clone();
        }
        let mut v = serde_json::to_value(r)?;
        if let serde_json::Value::Object(m) = &mut v {
            m.insert("out".into(), out.display().to_string().into());
        }
        print_json(&v)?;
    }
    Ok(())
}

fn load_pipeline(config: Option<&Path>) -> Result<Pipeline> {
    Pipeline::new(ahv::request::read_config(config)?).map_err(pipeline_error)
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

/// The control-effect section of the report: each fitted model and the table model of the
/// same CSVs at the Table 6 points (corridor on the standard-fidelity grid).
fn control_section(
    p: &Pipeline,
    aero: &Path,
    engine: &Path,
    cols: &[(&str, &FitAll)],
    written: &FitAll,
) -> Result<String> {
    let head = "\n## Control effect of the fit error (Table 6 points)\n\n";
    // The reference is the table model of the same CSVs; CSVs that are not a full grid (a
    // filtered or hand-made table) make none, and the fit itself stands without this section.
    let table =
        match crate::cmd_model::table_model_of(aero, Some(engine), written.model.vehicle.clone()) {
            Ok(t) => t,
            Err(e) => {
                return Ok(format!(
                    "{head}Not computed: the CSVs make no table model to compare with ({e:#}).\n"
                ));
            }
        };
    let eng = p.engine().map_err(pipeline_error)?.clone();
    let (v, h) = ahv::study::Fidelity::Standard.corridor_axes();
    let summary = |m: AnyModel| -> Result<ControlSummary> {
        let f =
            FlightModel::new(m, &Default::default(), Some(eng.clone())).map_err(pipeline_error)?;
        ahv::fitcheck::control_summary(&f, &v, &h).map_err(pipeline_error)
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

fn run_generic(a: &FitArgs, data: &Path) -> Result<()> {
    let (Some(target), Some(terms)) = (&a.target, &a.terms) else {
        return Err(input_error(
            "--data needs --target COLUMN and --terms TERMS",
        ));
    };
    let (table, _) = read_table(data, false)?;
    let weights = match &a.weights {
        Some(c) => Some(table.column(c).map_err(fit_error)?.to_vec()),
        None => None,
    };
    let opts = FitOptions {
        weights,
        folds: a.folds,
        ..Default::default()
    };
    let (list, fit) = fit_table(&table, target, terms, &opts).map_err(fit_error)?;
    crate::util::warn(&fit.warnings);
    if a.json {
        print_json(&serde_json::to_value(fit.report(list.texts()))?)?;
    } else {
        let mut s = String::new();
        for (t, c) in list.texts().iter().zip(&fit.coefficients) {
            s.push_str(&format!("{c:>24}  {t}\n"));
        }
        s.push_str(&format!(
            "rows {}, RE {} %, R² {}, rank {}\n",
            fit.stats.rows,
            fit.stats.re_percent.map_or("-".into(), |r| format!("{r}")),
            fit.stats.r2.map_or("-".into(), |r| format!("{r}")),
            fit.rank
        ));
        print_text(&s)?;
    }
    Ok(())
}
