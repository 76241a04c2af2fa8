//! Rate-damping terms of a fit set: `[[rate]]` entries of a fits file fit a rate-derivative
//! column of the aerodynamic table (`ahv aero sweep --rates`: `c_pitch_q` = ∂C_m/∂q̂, ...) on
//! a term list, and become `ahv-model/2` expression terms `q_hat*(...)` added to a coefficient,
//! which every dynamics command flies.
//!
//! ```toml
//! [[rate]]
//! name = "c_pitch"          # the ahv-model/2 coefficient the term adds to
//! rate = "q_hat"            # p_hat, q_hat or r_hat
//! target = "c_pitch_q"      # optional: the column (default: name + "_" + the rate's letter)
//! terms = ["1", "mach", "alpha_deg", "alpha_deg^2"]
//! ```
//!
//! The term of a fit with coefficients a_k on terms t_k is `RATE*(a_0*(t_0) + a_1*(t_1) + ...)`
//! with the fit's variables written as `ahv-model/2` inputs ([`RateFit::expression`]): in a
//! file with `"angles": "deg"`, `alpha_deg` is `alpha`, `beta_deg` `beta`, `de1_deg` `(de+da)`,
//! `de2_deg` `(de-da)`, `dr_deg` `dr`; with `"angles": "rad"` each angle is converted to degrees
//! in the expression. The terms must be polynomials of the variables (no functions: the
//! trigonometric-unit rule of the `--terms` language differs from the model files').

use crate::columns::Table;
use crate::error::{Error, Result};
pub use crate::fitsfile::{RATE_COEFFICIENTS, RATES, RateFitSpec};
use crate::lstsq::{Design, FitOptions, LeastSquares, least_squares};
use crate::model::VARIABLES;
use crate::model2::{Angles, ExprModel};
use crate::terms::TermList;

/// A fitted rate term.
#[derive(Clone, Debug)]
pub struct RateFit {
    /// The entry it came from.
    pub spec: RateFitSpec,
    /// The least-squares result on the target column.
    pub result: LeastSquares,
}

/// The `ahv-model/2` input text of a fit variable in a file whose angles are `angles`.
fn input_text(var: &str, angles: Angles) -> String {
    let deg = |s: &str| match angles {
        Angles::Deg => s.to_string(),
        Angles::Rad => format!("({s}*57.29577951308232)"),
    };
    match var {
        "alpha_deg" => deg("alpha"),
        "beta_deg" => deg("beta"),
        "dr_deg" => deg("dr"),
        "de1_deg" => deg("(de+da)"),
        "de2_deg" => deg("(de-da)"),
        other => other.to_string(),
    }
}

/// `text` with each whole identifier replaced by `f(identifier)`.
fn replace_identifiers(text: &str, f: impl Fn(&str) -> String) -> String {
    let mut out = String::with_capacity(text.len() + 16);
    let chars: Vec<char> = text.chars().collect();
    let mut i = 0;
    while i < chars.len() {
        let c = chars[i];
        let starts_number = i > 0 && (chars[i - 1].is_ascii_digit() || chars[i - 1] == '.');
        if (c.is_ascii_alphabetic() || c == '_') && !starts_number {
            let j = (i..chars.len())
                .find(|&k| !(chars[k].is_ascii_alphanumeric() || chars[k] == '_'))
                .unwrap_or(chars.len());
            let id: String = chars[i..j].iter().collect();
            out.push_str(&f(&id));
            i = j;
        } else {
            out.push(c);
            i += 1;
        }
    }
    out
}

impl RateFit {
    /// The term as an `ahv-model/2` expression in a file with `angles`:
    /// `RATE*((a_0)*(t_0) + (a_1)*(t_1) + ...)`, coefficients as shortest round-trip decimals.
    pub fn expression(&self, angles: Angles) -> String {
        let sum: Vec<String> = self
            .spec
            .terms
            .iter()
            .zip(&self.result.coefficients)
            .map(|(t, a)| {
                let t = replace_identifiers(t, |id| {
                    if VARIABLES.contains(&id) {
                        input_text(id, angles)
                    } else {
                        id.to_string()
                    }
                });
                format!("({a:?})*({t})")
            })
            .collect();
        format!("{}*({})", self.spec.rate, sum.join(" + "))
    }
}

/// Fits every rate entry on the aerodynamic table `aero`.
///
/// # Errors
/// [`Error::Invalid`] for a bad entry or a missing column (a table swept without `--rates`);
/// the least-squares errors.
pub fn fit_rates(aero: &Table, specs: &[RateFitSpec], opts: &FitOptions) -> Result<Vec<RateFit>> {
    specs
        .iter()
        .map(|spec| {
            spec.check()?;
            let target = spec.target();
            let y = aero.column(&target).map_err(|_| {
                Error::invalid(
                    format!("rate fit {} ({})", spec.name, spec.rate),
                    format!("target column {target:?}"),
                    "a column of the aero table (sweep it with `ahv aero sweep --rates`)",
                )
            })?;
            let list = TermList::from_strings(&spec.terms, &VARIABLES)?;
            let zeros = vec![0.0; aero.rows()];
            let cols: Vec<&[f64]> = VARIABLES
                .iter()
                .map(|v| aero.column(v).unwrap_or(&zeros))
                .collect();
            for t in list.terms() {
                for v in t.variables() {
                    if aero.column(&v).is_err() {
                        return Err(Error::invalid(
                            format!("rate fit {}, term {:?}", spec.name, t.text),
                            format!("variable {v:?}"),
                            "a column of the aero table",
                        ));
                    }
                }
            }
            let (rows, data) = list.design_row_major(&cols)?;
            let design = Design::new(rows, list.len(), data)?;
            let result = least_squares(&design, y, opts)?;
            Ok(RateFit {
                spec: spec.clone(),
                result,
            })
        })
        .collect()
}

/// `model` with `terms` (coefficient → expression, e.g. [`crate::FitAll::rate_terms`] at the
/// model's angles) added to its coefficients: `(OLD) + (TERM)`, or the term alone for a
/// coefficient the model lacks. Name, vehicle, environment and validity are kept; the
/// description says what was added.
///
/// # Errors
/// As [`ExprModel::new`] (an unknown coefficient name, a term that does not parse).
pub fn add_terms(
    model: &ExprModel,
    terms: &std::collections::BTreeMap<String, String>,
) -> Result<ExprModel> {
    let mut coefficients = model.expressions().clone();
    for (name, term) in terms {
        let e = match coefficients.get(name) {
            Some(old) => format!("({old}) + ({term})"),
            None => term.clone(),
        };
        coefficients.insert(name.clone(), e);
    }
    let mut m = ExprModel::new(
        model.name.clone(),
        model.angles,
        model.vehicle.clone(),
        model.environment,
        coefficients,
        model.validity.clone(),
    )?;
    let added: Vec<&str> = terms.keys().map(String::as_str).collect();
    m.description = if model.description.is_empty() {
        format!("rate terms added to {}", added.join(", "))
    } else {
        format!(
            "{}; rate terms added to {}",
            model.description,
            added.join(", ")
        )
    };
    Ok(m)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::VehicleData;
    use crate::model2::EnvironmentSpec;
    use std::collections::BTreeMap;

    fn spec(terms: &[&str]) -> RateFitSpec {
        RateFitSpec {
            name: "c_pitch".into(),
            rate: "q_hat".into(),
            target: None,
            terms: terms.iter().map(|s| s.to_string()).collect(),
        }
    }

    #[test]
    fn fits_a_rate_column_and_writes_a_model2_term_that_evaluates_to_it() {
        // c_pitch_q = -0.3 + 0.02 mach - 0.01 alpha_deg + 0.001 alpha_deg^2 - 0.002 de1_deg:
        // recovered to round-off, and the term in a rad file and a deg file evaluates to
        // q_hat times it.
        let mut cols: BTreeMap<String, Vec<f64>> = BTreeMap::new();
        let f = |m: f64, a: f64, d: f64| -0.3 + 0.02 * m - 0.01 * a + 0.001 * a * a - 0.002 * d;
        for m in [5.0, 6.0, 7.0] {
            for a in [-2.0, 0.0, 3.0, 6.0, 10.0] {
                for d in [-10.0, 0.0, 10.0] {
                    cols.entry("mach".into()).or_default().push(m);
                    cols.entry("alpha_deg".into()).or_default().push(a);
                    cols.entry("de1_deg".into()).or_default().push(d);
                    cols.entry("c_pitch_q".into()).or_default().push(f(m, a, d));
                }
            }
        }
        let table = Table::new(cols).unwrap();
        let s = spec(&["1", "mach", "alpha_deg", "alpha_deg^2", "de1_deg"]);
        let fits = fit_rates(&table, &[s], &FitOptions::default()).unwrap();
        let want = [-0.3, 0.02, -0.01, 0.001, -0.002];
        for (c, w) in fits[0].result.coefficients.iter().zip(want) {
            assert!((c - w).abs() < 1e-12, "{c} vs {w}");
        }
        let vehicle = VehicleData::paper(0.0);
        for angles in [Angles::Rad, Angles::Deg] {
            let e = fits[0].expression(angles);
            let mut co = BTreeMap::new();
            co.insert("c_pitch".to_string(), e.clone());
            let m = ExprModel::new(
                "t",
                angles,
                vehicle.clone(),
                EnvironmentSpec::default(),
                co,
                BTreeMap::new(),
            )
            .unwrap();
            let k = angles.per_rad();
            let (a_deg, de_deg, da_deg): (f64, f64, f64) = (4.0, 3.0, 1.0);
            let mut x = [0.0; 13];
            x[0] = 6.0;
            x[1] = a_deg.to_radians() * k;
            x[3] = de_deg.to_radians() * k;
            x[4] = da_deg.to_radians() * k;
            x[11] = 2e-3;
            let got = m.eval(&x)[4];
            let want = 2e-3 * f(6.0, a_deg, de_deg + da_deg);
            assert!(
                (got - want).abs() < 1e-14,
                "{angles:?} {e}: {got} vs {want}"
            );
            // Added to an existing C_m: the sum.
            let mut base = BTreeMap::new();
            base.insert("c_pitch".to_string(), "0.01*mach".to_string());
            let m0 = ExprModel::new(
                "t",
                angles,
                vehicle.clone(),
                EnvironmentSpec::default(),
                base,
                BTreeMap::new(),
            )
            .unwrap();
            let terms = BTreeMap::from([("c_pitch".to_string(), e.clone())]);
            let m1 = add_terms(&m0, &terms).unwrap();
            assert!((m1.eval(&x)[4] - (0.06 + want)).abs() < 1e-14);
            assert!(m1.description.contains("c_pitch"));
        }
    }

    #[test]
    fn bad_entries_and_missing_columns_are_errors() {
        let table = Table::new(BTreeMap::from([
            ("mach".to_string(), vec![5.0, 6.0]),
            ("alpha_deg".to_string(), vec![0.0, 1.0]),
        ]))
        .unwrap();
        let e = fit_rates(&table, &[spec(&["1", "mach"])], &FitOptions::default())
            .unwrap_err()
            .to_string();
        assert!(e.contains("c_pitch_q") && e.contains("--rates"), "{e}");
        let e = spec(&["cos(alpha_deg)"]).check().unwrap_err().to_string();
        assert!(e.contains("no function calls"), "{e}");
        let mut s = spec(&["1"]);
        s.rate = "w_hat".into();
        assert!(s.check().unwrap_err().to_string().contains("q_hat"));
        let mut s = spec(&["1"]);
        s.name = "c_thrust".into();
        assert!(s.check().is_err());
    }
}
