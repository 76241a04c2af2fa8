//! The twelve fits of Eqs. 2–13 as data (`data/fits.toml`, read by [`crate::fitsfile`] and
//! re-exported here), tables of columns, fitting a whole set into a [`Model`], and the Markdown
//! report with a Table 5-style RE table.

pub use crate::columns::Table;
use crate::error::{Error, Result};
pub use crate::fitsfile::{
    BUILTIN_FITS_TOML, EXTENDED_FITS_TOML, FitSet, FitSpec, FitWeight, TableKind,
};
use crate::lstsq::{Design, FitOptions, LeastSquares, least_squares};
use crate::model::{
    COEFFICIENTS, CoefficientModel, Coefficients, Interval, Model, VARIABLES, Validity, VehicleData,
};
use crate::model2::Angles;
use crate::paper::TABLE5_RE_PERCENT;
use crate::rates::RateFit;
use crate::terms::TermList;
use std::collections::BTreeMap;

/// Fits column `target` of `table` on `terms` (the generic `ahv fit --data --target --terms`).
/// `terms` are parsed against the table's column names.
pub fn fit_table(
    table: &Table,
    target: &str,
    terms: &str,
    opts: &FitOptions,
) -> Result<(TermList, LeastSquares)> {
    let names = table.names();
    let list = TermList::parse_with(terms, &names)?;
    let design = table.design(&list)?;
    let y = table.column(target)?;
    let fit = least_squares(&design, y, opts)?;
    Ok((list, fit))
}

/// One of the twelve fits, done.
#[derive(Clone, Debug)]
pub struct FitOutcome {
    /// The spec it came from.
    pub spec: FitSpec,
    /// The least-squares result (coefficients, statistics, predictions).
    pub result: LeastSquares,
    /// The data fitted (the target column).
    pub data: Vec<f64>,
}

/// The result of fitting a whole set.
#[derive(Clone, Debug)]
pub struct FitAll {
    /// The model file.
    pub model: Model,
    /// The twelve fits in [`COEFFICIENTS`] order.
    pub fits: Vec<FitOutcome>,
    /// The rate terms of the set's `[[rate]]` entries, in file order (empty without them).
    pub rates: Vec<RateFit>,
}

/// Rows of the two tables the twelve fits read (`rows` of [`FitReport`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize)]
pub struct FitRows {
    /// Rows of the aerodynamic table.
    pub aero: usize,
    /// Rows of the engine table (status `ok` only).
    pub engine: usize,
}

/// The report of the twelve fits that `ahv fit --json` prints and `ahv.Model.fit_report()`
/// returns: `re_percent` and `cv_re_percent` per coefficient name (RE of Eq. 1; `None` for an
/// all-zero target or without folds), the table `rows` and the `warnings`.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct FitReport {
    /// RE of Eq. 1 in percent, per coefficient name of [`COEFFICIENTS`].
    pub re_percent: BTreeMap<String, Option<f64>>,
    /// k-fold cross-validated RE in percent, per coefficient name.
    pub cv_re_percent: BTreeMap<String, Option<f64>>,
    /// Rows of the tables fitted.
    pub rows: FitRows,
    /// Warnings of the fits (rank deficiency, ...).
    pub warnings: Vec<String>,
    /// With `[[rate]]` entries in the fits file: per coefficient, the `ahv-model/2` rate terms
    /// to add to it (angles in radians, [`RateFit::expression`]); absent without them.
    #[serde(skip_serializing_if = "BTreeMap::is_empty")]
    pub rate_terms: BTreeMap<String, String>,
    /// Off-grid validation per coefficient name (RE, largest error and where), when the front
    /// end computed a validation set ([`crate::validate`]); absent otherwise.
    #[serde(skip_serializing_if = "BTreeMap::is_empty")]
    pub validation: BTreeMap<String, crate::records::CoefficientValidation>,
    /// With a structure search (`ahv fit --search`): per coefficient the library size, the
    /// selected terms and the cross-validated RE path ([`crate::search`]); absent otherwise.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub search: Vec<crate::records::CoefficientSearch>,
}

impl FitAll {
    /// The report of these fits on the tables `aero` and `engine` (the ones given to
    /// [`fit_all`]).
    pub fn report(&self, aero: &Table, engine: &Table) -> FitReport {
        let per = |f: fn(&FitOutcome) -> Option<f64>| {
            COEFFICIENTS
                .iter()
                .zip(&self.fits)
                .map(|(name, o)| (name.to_string(), f(o)))
                .collect()
        };
        FitReport {
            re_percent: per(|o| o.result.stats.re_percent),
            cv_re_percent: per(|o| o.result.stats.cv_re_percent),
            rows: FitRows {
                aero: aero.rows(),
                engine: engine.rows(),
            },
            warnings: self.model.warnings.clone(),
            rate_terms: self.rate_terms(Angles::Rad),
            validation: BTreeMap::new(),
            search: Vec::new(),
        }
    }

    /// The rate terms per coefficient in an `ahv-model/2` file with `angles` (two entries for
    /// one coefficient are joined with ` + `).
    pub fn rate_terms(&self, angles: Angles) -> BTreeMap<String, String> {
        let mut out: BTreeMap<String, String> = BTreeMap::new();
        for r in &self.rates {
            let e = r.expression(angles);
            out.entry(r.spec.name.clone())
                .and_modify(|t| {
                    t.push_str(" + ");
                    t.push_str(&e);
                })
                .or_insert(e);
        }
        out
    }
}

fn range_of(c: &[f64]) -> Option<Interval> {
    let lo = c.iter().cloned().fold(f64::INFINITY, f64::min);
    let hi = c.iter().cloned().fold(f64::NEG_INFINITY, f64::max);
    (lo <= hi).then(|| Interval::new(lo, hi))
}

/// One fit of a set: `spec` on its table (`aero` or `engine`, as the spec says).
fn fit_spec(
    spec: &FitSpec,
    aero: &Table,
    engine: &Table,
    opts: &FitOptions,
) -> Result<(CoefficientModel, FitOutcome)> {
    let name = spec.name.as_str();
    let spec = spec.clone();
    let (table, which) = match spec.table {
        TableKind::Aero => (aero, "aero"),
        TableKind::Engine => (engine, "engine"),
    };
    if table.rows() == 0 {
        return Err(Error::invalid(
            format!("{which} table (for {name})"),
            "0 rows",
            "at least one data row",
        ));
    }
    let list = TermList::from_strings(&spec.terms, &VARIABLES)?;
    for t in list.terms() {
        for v in t.variables() {
            if table.column(&v).is_err() {
                return Err(Error::invalid(
                    format!("fit {name}, term {:?}", t.text),
                    format!("variable {v:?}"),
                    format!("a column of the {which} table"),
                ));
            }
        }
    }
    // Columns in VARIABLES order; variables the table lacks are unused by these terms.
    let zeros = vec![0.0; table.rows()];
    let cols: Vec<&[f64]> = VARIABLES
        .iter()
        .map(|v| table.column(v).unwrap_or(&zeros))
        .collect();
    let (rows, data) = list.design_row_major(&cols)?;
    let design = Design::new(rows, list.len(), data)?;
    let y = table.column(&spec.target).map_err(|_| {
        Error::invalid(
            format!("fit {name}: target column"),
            format!("{:?}", spec.target),
            format!("a column of the {which} table"),
        )
    })?;
    let weighted;
    let opts = match spec.weight.row_weights(&format!("fit {name}"), y)? {
        None => opts,
        Some(mut w) => {
            if let Some(base) = &opts.weights {
                crate::lstsq::check_vec("weights", base, w.len())?;
                w.iter_mut().zip(base).for_each(|(w, b)| *w *= b);
            }
            weighted = FitOptions {
                weights: Some(w),
                ..opts.clone()
            };
            &weighted
        }
    };
    let result = least_squares(&design, y, opts)?;
    let mut cm = CoefficientModel::new(
        spec.terms.clone(),
        result.coefficients.clone(),
        result.stats.re_percent,
    );
    cm.max_abs_error = Some(result.stats.max_abs_error);
    cm.r2 = result.stats.r2;
    cm.cv_re_percent = result.stats.cv_re_percent;
    cm.condition_number = result.condition_number;
    cm.rows = Some(rows);
    Ok((
        cm,
        FitOutcome {
            spec,
            data: y.to_vec(),
            result,
        },
    ))
}

/// The fits of `set` that read the aerodynamic table, each on `aero`, in [`COEFFICIENTS`]
/// order: the aerodynamic half of the model (Eqs. 2–7) for a vehicle without an engine. The
/// same least squares as [`fit_all`], one fit after another.
pub fn fit_aero(aero: &Table, set: &FitSet, opts: &FitOptions) -> Result<Vec<FitOutcome>> {
    let empty = Table::default();
    COEFFICIENTS
        .iter()
        .filter_map(|name| set.get(name))
        .filter(|spec| spec.table == TableKind::Aero)
        .map(|spec| fit_spec(spec, aero, &empty, opts).map(|(_, outcome)| outcome))
        .collect()
}

/// Fits every coefficient of `set` on its table and builds the model (`source = "fit"`).
/// The validity is, per variable, the range covered by every table that has that column
/// (the intersection where both have it).
pub fn fit_all(
    aero: &Table,
    engine: &Table,
    set: &FitSet,
    vehicle: VehicleData,
    opts: &FitOptions,
) -> Result<FitAll> {
    // One fit per coefficient, each sequential (faer `Par::Seq`); with the `rayon` feature
    // the twelve run in parallel on the current pool, collected in order: the same result for
    // any thread count.
    let one = |name: &&str| -> Result<(CoefficientModel, FitOutcome)> {
        let spec = set
            .get(name)
            .ok_or_else(|| Error::invalid("fits", *name, "a fit for every coefficient"))?;
        fit_spec(spec, aero, engine, opts)
    };
    #[cfg(feature = "rayon")]
    let done: Vec<Result<(CoefficientModel, FitOutcome)>> = {
        use rayon::prelude::*;
        COEFFICIENTS.par_iter().map(one).collect()
    };
    #[cfg(not(feature = "rayon"))]
    let done: Vec<Result<(CoefficientModel, FitOutcome)>> = COEFFICIENTS.iter().map(one).collect();
    let mut outcomes = Vec::with_capacity(12);
    let mut models = Vec::with_capacity(12);
    for d in done {
        let (cm, outcome) = d?;
        models.push(cm);
        outcomes.push(outcome);
    }
    let arr: [CoefficientModel; 12] = models
        .try_into()
        .map_err(|_| Error::Numerical("twelve fits expected".into()))?;
    let mut validity = Validity::default();
    for (i, v) in VARIABLES.iter().enumerate() {
        let mut r: Option<Interval> = None;
        for t in [aero, engine] {
            if let Some(x) = t.column(v).ok().and_then(range_of) {
                r = Some(match r {
                    None => x,
                    Some(p) => Interval::new(p.min.max(x.min), p.max.min(x.max)),
                });
            }
        }
        validity.set(i, r);
    }
    let mut model = Model::new("fit", vehicle, validity, Coefficients::from_array(arr))?;
    model.warnings = outcomes
        .iter()
        .flat_map(|o| {
            o.result
                .warnings
                .iter()
                .map(move |w| format!("{}: {w}", o.spec.name))
        })
        .collect();
    model.description = format!(
        "least-squares fits of Eqs. 2-13 on {} aero rows and {} engine rows",
        aero.rows(),
        engine.rows()
    );
    let rates = crate::rates::fit_rates(aero, &set.rate, opts)?;
    for r in &rates {
        model.warnings.extend(
            r.result
                .warnings
                .iter()
                .map(|w| format!("{} ({}): {w}", r.spec.name, r.spec.rate)),
        );
    }
    Ok(FitAll {
        model,
        fits: outcomes,
        rates,
    })
}

fn opt(v: Option<f64>, digits: usize) -> String {
    match v {
        Some(x) => format!("{x:.digits$}"),
        None => "–".to_string(),
    }
}

/// The Markdown report: a Table 5-style RE table beside the paper's values, then per fit its
/// terms and coefficients. `figures` are (coefficient, file name) pairs of predicted-vs-data plots.
pub fn report_markdown(all: &FitAll, inputs: &str, figures: &[(String, String)]) -> String {
    let mut s = String::new();
    s.push_str("# Fits of Eqs. 2-13\n\n");
    s.push_str(&format!("Data: {inputs}.\n\n"));
    s.push_str(
        "RE is Eq. 1 of the paper, RE = ||u - u_fit||_2 / ||u||_2 x 100 %, on the fitted rows; \
         CV RE is the 5-fold cross-validated RE when computed.\n\n",
    );
    s.push_str("| coefficient | equation | rows | terms | RE % | paper Table 5 RE % | CV RE % | max abs error | R² | condition number |\n");
    s.push_str("|---|---|---|---|---|---|---|---|---|---|\n");
    for (k, o) in all.fits.iter().enumerate() {
        let st = &o.result.stats;
        s.push_str(&format!(
            "| {} | {} | {} | {} | {} | {:.2} | {} | {} | {} | {} |\n",
            o.spec.name,
            o.spec.equation,
            st.rows,
            o.spec.terms.len(),
            opt(st.re_percent, 2),
            TABLE5_RE_PERCENT[k],
            opt(st.cv_re_percent, 2),
            format_args!("{:.3e}", st.max_abs_error),
            opt(st.r2, 5),
            o.result
                .condition_number
                .map_or("∞ (rank-deficient)".to_string(), |c| format!("{c:.3e}")),
        ));
    }
    if !all.model.warnings.is_empty() {
        s.push_str("\n## Warnings\n\n");
        for w in &all.model.warnings {
            s.push_str(&format!("- {w}\n"));
        }
    }
    s.push_str("\n## Coefficients\n\n");
    for o in &all.fits {
        s.push_str(&format!(
            "### {} ({}, column `{}`)\n\n| term | value |\n|---|---|\n",
            o.spec.name, o.spec.equation, o.spec.target
        ));
        for (t, v) in o.spec.terms.iter().zip(&o.result.coefficients) {
            s.push_str(&format!("| `{t}` | {v} |\n"));
        }
        s.push('\n');
    }
    if !all.rates.is_empty() {
        s.push_str("## Rate terms (`ahv-model/2`, angles in radians)\n\n| coefficient | rate | column | RE % | term |\n|---|---|---|---|---|\n");
        for r in &all.rates {
            s.push_str(&format!(
                "| {} | {} | `{}` | {} | `{}` |\n",
                r.spec.name,
                r.spec.rate,
                r.spec.target(),
                opt(r.result.stats.re_percent, 2),
                r.expression(Angles::Rad)
            ));
        }
        s.push('\n');
    }
    if !figures.is_empty() {
        s.push_str("## Predicted vs data\n\n");
        for (name, file) in figures {
            s.push_str(&format!("![{name}]({file})\n\n"));
        }
    }
    s
}

#[cfg(test)]
mod tests {

    use super::*;
    use crate::model::ModelInputs;
    use crate::paper::Readings;

    /// `weight = "relative"` is the weighted least squares with row weights 1/y² (the same
    /// coefficients as explicit weights, to rounding), which fits the relative error better
    /// than the uniform fit; RE stays the unweighted Eq. 1. A target of 0 is an error naming
    /// the row.
    #[test]
    fn relative_weight_is_least_squares_of_the_relative_error() {
        let mach: Vec<f64> = (0..40).map(|k| 5.0 + 0.05 * k as f64).collect();
        let y: Vec<f64> = mach.iter().map(|m| (0.8 * m).exp() * 1e-3).collect();
        let table = Table::new(BTreeMap::from([
            ("mach".to_string(), mach.clone()),
            ("c_drag".to_string(), y.clone()),
        ]))
        .unwrap();
        let spec = |weight| FitSpec {
            name: "c_drag_a".into(),
            equation: String::new(),
            table: TableKind::Aero,
            target: "c_drag".into(),
            terms: vec!["1".into(), "mach".into()],
            weight,
        };
        let empty = Table::default();
        let opts = FitOptions::default();
        let (rel, out) = fit_spec(&spec(FitWeight::Relative), &table, &empty, &opts).unwrap();
        let explicit = FitOptions {
            weights: Some(y.iter().map(|v| 1.0 / (v * v)).collect()),
            ..FitOptions::default()
        };
        let (by_hand, _) = fit_spec(&spec(FitWeight::Uniform), &table, &empty, &explicit).unwrap();
        let (plain, _) = fit_spec(&spec(FitWeight::Uniform), &table, &empty, &opts).unwrap();
        for (a, b) in rel.values.iter().zip(&by_hand.values) {
            assert!((a - b).abs() <= 1e-12 * b.abs().max(1.0), "{a} {b}");
        }
        let worst = |c: &[f64]| {
            mach.iter()
                .zip(&y)
                .map(|(m, y)| ((c[0] + c[1] * m - y) / y).abs())
                .fold(0.0, f64::max)
        };
        assert!(worst(&rel.values) < worst(&plain.values));
        // RE is still Eq. 1, unweighted.
        let fitted: Vec<f64> = mach
            .iter()
            .map(|m| rel.values[0] + rel.values[1] * m)
            .collect();
        let re = crate::lstsq::relative_error_percent(&y, &fitted).unwrap();
        assert!((out.result.stats.re_percent.unwrap() - re).abs() < 1e-9);
        let mut zero = y.clone();
        zero[7] = 0.0;
        let table = Table::new(BTreeMap::from([
            ("mach".to_string(), mach.clone()),
            ("c_drag".to_string(), zero),
        ]))
        .unwrap();
        let err = fit_spec(&spec(FitWeight::Relative), &table, &empty, &opts)
            .unwrap_err()
            .to_string();
        assert!(
            err.contains("fit c_drag_a (weight \"relative\"), row 8"),
            "{err}"
        );
    }

    #[test]
    fn builtin_set_has_the_paper_structures() {
        let set = FitSet::builtin();
        let paper = Model::paper(&Readings::default());
        for name in COEFFICIENTS {
            assert_eq!(
                set.get(name).unwrap().terms,
                paper.coefficients().get(name).unwrap().terms,
                "{name}"
            );
        }
    }

    /// Fitting the paper model's own values on a grid recovers the paper's coefficients (noise-free
    /// data, the same term structures): relative 1e-9 (conditioning of the degree-scaled designs).
    #[test]
    fn recovers_the_paper_model_from_its_own_tables() {
        let paper = Model::paper(&Readings::default());
        let mut aero: BTreeMap<String, Vec<f64>> = BTreeMap::new();
        for mach in [5.0, 6.0, 7.0] {
            for alpha in [-2.0, 2.0, 6.0, 10.0] {
                for beta in [-4.0, 0.0, 4.0] {
                    for de1 in [-10.0, 0.0, 15.0] {
                        for de2 in [-20.0, 5.0] {
                            for dr in [-10.0, -3.0, 5.0, 10.0] {
                                let x = ModelInputs {
                                    mach,
                                    alpha_deg: alpha,
                                    beta_deg: beta,
                                    de1_deg: de1,
                                    de2_deg: de2,
                                    dr_deg: dr,
                                    altitude_km: 30.0,
                                    phi: 0.0,
                                };
                                let o = paper.eval(&x);
                                for (k, v) in [
                                    ("mach", mach),
                                    ("alpha_deg", alpha),
                                    ("beta_deg", beta),
                                    ("de1_deg", de1),
                                    ("de2_deg", de2),
                                    ("dr_deg", dr),
                                    ("c_lift", o.c_lift_a),
                                    ("c_drag", o.c_drag_a),
                                    ("c_side", o.c_side),
                                    ("c_roll", o.c_roll),
                                    ("c_pitch", o.c_pitch_a),
                                    ("c_yaw", o.c_yaw),
                                ] {
                                    aero.entry(k.into()).or_default().push(v);
                                }
                            }
                        }
                    }
                }
            }
        }
        let mut engine: BTreeMap<String, Vec<f64>> = BTreeMap::new();
        for mach in [5.0, 5.5, 6.0, 6.5, 7.0] {
            for alpha in [-2.0, 2.0, 6.0, 10.0] {
                for beta in [-4.0, 0.0, 3.0] {
                    for h in [25.0, 30.0, 35.0] {
                        for phi in [0.0, 0.5, 1.0] {
                            let x = ModelInputs {
                                mach,
                                alpha_deg: alpha,
                                beta_deg: beta,
                                altitude_km: h,
                                phi,
                                ..Default::default()
                            };
                            let o = paper.eval(&x);
                            for (k, v) in [
                                ("mach", mach),
                                ("alpha_deg", alpha),
                                ("beta_deg", beta),
                                ("altitude_km", h),
                                ("phi", phi),
                                ("c_thrust_c", o.c_thrust_c),
                                ("c_thrust_n", o.c_thrust_n),
                                ("c_lift_e", o.c_lift_e),
                                ("c_drag_e", o.c_drag_e),
                                ("c_pitch_e", o.c_pitch_e),
                                ("fuel_flow_kg_s", o.fuel_flow),
                            ] {
                                engine.entry(k.into()).or_default().push(v);
                            }
                        }
                    }
                }
            }
        }
        let aero = Table::new(aero).unwrap();
        let opts = FitOptions {
            folds: 3,
            ..Default::default()
        };
        let all = fit_all(
            &aero,
            &Table::new(engine).unwrap(),
            &FitSet::builtin(),
            VehicleData::paper(43.0),
            &opts,
        )
        .unwrap();
        // The aero-only fits (a vehicle without an engine) are the same six fits, bit for bit.
        let aero_only = fit_aero(&aero, &FitSet::builtin(), &opts).unwrap();
        let aero_names: Vec<&str> = aero_only.iter().map(|o| o.spec.name.as_str()).collect();
        assert_eq!(aero_names.len(), 6, "{aero_names:?}");
        for o in &aero_only {
            let i = COEFFICIENTS.iter().position(|n| *n == o.spec.name).unwrap();
            assert_eq!(o.result.coefficients, all.fits[i].result.coefficients);
        }
        for name in COEFFICIENTS {
            let got = &all.model.coefficients().get(name).unwrap().values;
            let want = &paper.coefficients().get(name).unwrap().values;
            for (g, w) in got.iter().zip(want) {
                assert!(
                    (g - w).abs() <= 1e-9 * w.abs().max(1e-3),
                    "{name}: {g} vs {w}"
                );
            }
            let re = all
                .model
                .coefficients()
                .get(name)
                .unwrap()
                .re_percent
                .unwrap();
            assert!(re < 1e-8, "{name}: RE {re}");
        }
        assert_eq!(all.model.validity.mach, Some(Interval::new(5.0, 7.0)));
        assert_eq!(all.model.validity.beta_deg, Some(Interval::new(-4.0, 3.0)));
        let md = report_markdown(&all, "test grid", &[]);
        assert!(
            md.contains("| c_lift_a | Eq. 2 |") && md.contains("| 4.91 |"),
            "{md}"
        );
        // Model file round trip of a fitted model.
        let back = Model::from_json_str(&all.model.to_json_string()).unwrap();
        assert_eq!(back, all.model);
        // The fitted model's one-DAG evaluation gives the per-term interpreter's bits.
        crate::dag_tests::assert_bit_identical(&all.model, "fitted model", 2000, 5);
        crate::dag_tests::assert_bit_identical(&back, "reloaded fitted model", 500, 6);
    }

    #[test]
    fn generic_fit_of_a_table() {
        let x: Vec<f64> = (0..20).map(|i| i as f64 * 0.5).collect();
        let y: Vec<f64> = x.iter().map(|x| 1.0 + 2.0 * x - 0.25 * x * x).collect();
        let t = Table::new(BTreeMap::from([("x".to_string(), x), ("y".to_string(), y)])).unwrap();
        let (list, f) = fit_table(&t, "y", "1, x, x^2", &FitOptions::default()).unwrap();
        assert_eq!(list.len(), 3);
        for (g, w) in f.coefficients.iter().zip([1.0, 2.0, -0.25]) {
            assert!((g - w).abs() < 1e-12);
        }
        assert!(fit_table(&t, "z", "1, x", &FitOptions::default()).is_err());
        assert!(fit_table(&t, "y", "1, q", &FitOptions::default()).is_err());
    }
}
