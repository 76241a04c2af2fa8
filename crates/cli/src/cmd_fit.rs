//! `ahv fit` (issue 5): the twelve fits of Eqs. 2-13 into a model file, or a generic fit of one
//! column on any terms.

use crate::cmd_model::fit_error;
use crate::util::{input_error, pipeline_error, print_json, print_text};
use ahv::fit::{FitOptions, fit_table};
use ahv::outputs::fit::write_outputs_with;
use ahv::pipeline::Pipeline;
use ahv::request::fit::{
    DEFAULT_DEGREE, DEFAULT_FOLDS, DEFAULT_MAX_TERMS, FitRequest, read_table, report_sections,
};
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
       ahv fit --aero aero.csv --engine engine.csv --search [--max-terms 14] [--degree 3] [--folds 5] --out model.json
     per coefficient a library of products of its variables up to --degree (symmetric: C_Y, C_l,
     C_n odd and C_L, C_D, C_m even under the joint flip of beta, dr, de1-de2; engine terms in
     Ma cos(beta), even in beta), sqrt(M), hinges max(0, dT - k) at interior dT levels, and for
     fuel flow the US76 factor rho*V; orthogonal matching pursuit picks terms one at a time and
     5-fold cross-validation holding out whole grid lines ((Mach level + alpha level) mod K)
     picks how many (at most --max-terms). The drag C_Da is fitted for its relative error
     (weights 1/C_D^2: it is smallest at trim, where the throttle balances it; `weight =
     \"relative\"` in the fits file). The output is an ordinary ahv-model/1 file.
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
    /// Term-list file replacing the built-in twelve fits (TOML, format of data/fits.toml); with
    /// --search (and --report) the structures the search is compared with.
    #[arg(long, value_name = "FILE.toml")]
    fits: Option<PathBuf>,
    /// Number of cross-validation folds (0: none); with --search, the folds of the structure
    /// search too (2 or more; whole grid lines held out).
    #[arg(long, default_value_t = DEFAULT_FOLDS)]
    folds: usize,
    /// Search the term structure of each coefficient (orthogonal matching pursuit over a
    /// symmetric library of products, physical features and δT hinges, stopped by grouped
    /// cross-validation) instead of the paper's fixed structures.
    #[arg(long)]
    search: bool,
    /// With --search: most terms per coefficient.
    #[arg(long, default_value_t = DEFAULT_MAX_TERMS, requires = "search")]
    max_terms: usize,
    /// With --search: total degree of the library's products.
    #[arg(long, default_value_t = DEFAULT_DEGREE, requires = "search")]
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

pub(crate) fn run(a: FitArgs) -> Result<()> {
    if let Some(data) = &a.data {
        return run_generic(&a, data);
    }
    let (Some(aero), Some(engine), Some(out)) = (&a.aero, &a.engine, &a.out) else {
        return Err(input_error(
            "give --aero A.csv --engine E.csv --out model.json, or --data T.csv --target COL --terms ... (see --help)",
        ));
    };
    let fits_toml = match &a.fits {
        Some(p) => Some(
            std::fs::read_to_string(p).map_err(|e| input_error(format!("{}: {e}", p.display())))?,
        ),
        None => None,
    };
    let compare = a.report.is_some();
    let req = FitRequest::new(
        a.folds,
        fits_toml.as_deref(),
        a.search,
        a.max_terms,
        a.degree,
        compare,
    )?;
    let (aero_t, _) = read_table(aero, false)?;
    let (engine_t, engine_rows) = read_table(engine, true)?;
    let describe = |what: &str| {
        format!(
            "{what} on {} ({} rows) and {} ({} of {} rows with status ok)",
            aero.display(),
            aero_t.rows(),
            engine.display(),
            engine_t.rows(),
            engine_rows
        )
    };
    let fits = req.run(&aero_t, &engine_t, compare, &describe)?;
    let mut extra = String::new();
    let mut validation = BTreeMap::new();
    if a.report.is_some() {
        let pipeline = Pipeline::new(ahv::request::read_config(a.config.as_deref())?)
            .map_err(pipeline_error)?;
        let label = a
            .config
            .as_ref()
            .map_or("the default vehicle".to_string(), |p| {
                p.display().to_string()
            });
        (extra, validation) = report_sections(
            &pipeline,
            &aero_t,
            &engine_t,
            (aero, engine),
            &fits,
            a.validation_points,
            &label,
        )?;
    }
    let all = &fits.model;
    write_outputs_with(all, out, a.report.as_deref(), &extra)?;
    crate::util::warn(&all.model.warnings);
    if a.json {
        let mut r = all.report(&aero_t, &engine_t);
        r.validation = validation;
        r.search = fits.searches.clone();
        let mut v = serde_json::to_value(r)?;
        if let serde_json::Value::Object(m) = &mut v {
            m.insert("out".into(), out.display().to_string().into());
        }
        print_json(&v)?;
    }
    Ok(())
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
