//! The fits file (`data/fits.toml`): the twelve `[[fit]]` entries of Eqs. 2–13 ([`FitSpec`])
//! and the optional `[[rate]]` entries ([`RateFitSpec`]) as a [`FitSet`], with the built-in
//! and the extended set. It imports the crate's error type, the model's data and the term
//! lists only, so that the paper kernel can read the built-in structure and the fits can read
//! the file without an import circle; `fitset` and `rates` re-export it under their old paths.

use crate::error::{Error, Result};
use crate::model_data::{COEFFICIENTS, VARIABLES};
use crate::terms::TermList;
use serde::Deserialize;

/// The built-in term-list file (reading B structures of paper-model.md §4).
pub const BUILTIN_FITS_TOML: &str = include_str!("../data/fits.toml");

/// The twelve fits with an even `beta_deg^2` term added to C_La, C_Da and C_ma
/// (`data/fits_extended.toml`; the file says why). Used by `ahv reproduce`.
pub const EXTENDED_FITS_TOML: &str = include_str!("../data/fits_extended.toml");

/// Which table a fit reads.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum TableKind {
    /// The aerodynamic table (`ahv aero sweep`).
    Aero,
    /// The engine table (`ahv engine sweep`, status `ok` rows).
    Engine,
}

/// One fit: a model coefficient, its data column and its terms.
#[derive(Clone, Debug, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FitSpec {
    /// Model coefficient name (one of [`COEFFICIENTS`]).
    pub name: String,
    /// The paper's equation (for reports).
    #[serde(default)]
    pub equation: String,
    /// Which table.
    pub table: TableKind,
    /// The column fitted.
    pub target: String,
    /// Terms over [`VARIABLES`].
    pub terms: Vec<String>,
    /// Row weights of the least squares (`weight = "relative"`; default `"uniform"`).
    #[serde(default)]
    pub weight: FitWeight,
}

/// Row weights of one fit.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum FitWeight {
    /// Every row weighs 1: least squares of the absolute error (the paper's fits).
    #[default]
    Uniform,
    /// Row weight 1/y²: least squares of the relative error (y − ŷ)/y, for a target that is
    /// never zero (drag). The fit then keeps a small target (the drag at trim, where thrust
    /// balances it) as accurate as a large one; RE (Eq. 1) is still reported unweighted.
    Relative,
}

impl FitWeight {
    /// The name in a fits file.
    pub fn as_str(self) -> &'static str {
        match self {
            FitWeight::Uniform => "uniform",
            FitWeight::Relative => "relative",
        }
    }

    /// Row weights of the target `y` (`None` for uniform).
    ///
    /// # Errors
    /// [`crate::Error::Invalid`] naming `field` and the first row whose target is 0 or not
    /// finite, for relative weights.
    pub fn row_weights(self, field: &str, y: &[f64]) -> crate::Result<Option<Vec<f64>>> {
        match self {
            FitWeight::Uniform => Ok(None),
            FitWeight::Relative => y
                .iter()
                .enumerate()
                .map(|(k, v)| {
                    if v.is_finite() && *v != 0.0 {
                        Ok(1.0 / (v * v))
                    } else {
                        Err(crate::Error::invalid(
                            format!("{field} (weight \"relative\"), row {}", k + 1),
                            v,
                            "a finite target other than 0",
                        ))
                    }
                })
                .collect::<crate::Result<Vec<f64>>>()
                .map(Some),
        }
    }
}

/// The twelve fits.
#[derive(Clone, Debug, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FitSet {
    /// One per coefficient of [`COEFFICIENTS`], any order.
    pub fit: Vec<FitSpec>,
    /// Optional rate-damping terms (`[[rate]]`, [`crate::rates`]): fitted on the aero table's
    /// rate columns (`ahv aero sweep --rates`), written as `ahv-model/2` terms.
    #[serde(default)]
    pub rate: Vec<RateFitSpec>,
}

impl FitSet {
    /// The built-in set (`data/fits.toml`).
    pub fn builtin() -> FitSet {
        // The built-in file is checked by a unit test.
        FitSet::from_toml_str(BUILTIN_FITS_TOML).expect("the built-in fits.toml is valid")
    }

    /// Parses and checks a term-list file: every coefficient exactly once, terms that parse
    /// over [`VARIABLES`].
    pub fn from_toml_str(text: &str) -> Result<FitSet> {
        let set: FitSet = toml::from_str(text)?;
        for name in COEFFICIENTS {
            let n = set.fit.iter().filter(|f| f.name == name).count();
            if n != 1 {
                return Err(Error::invalid(
                    format!("fits file: fits named {name:?}"),
                    n,
                    "exactly one",
                ));
            }
        }
        for f in &set.fit {
            if !COEFFICIENTS.contains(&f.name.as_str()) {
                return Err(Error::invalid(
                    "fits file: fit name",
                    format!("{:?}", f.name),
                    format!("one of {}", COEFFICIENTS.join(", ")),
                ));
            }
            TermList::from_strings(&f.terms, &VARIABLES)?;
        }
        for r in &set.rate {
            r.check()?;
        }
        Ok(set)
    }

    /// The fit of one coefficient.
    pub fn get(&self, name: &str) -> Option<&FitSpec> {
        self.fit.iter().find(|f| f.name == name)
    }
}

/// The coefficients a rate term may add to (the aerodynamic ones of `ahv-model/2`).
pub const RATE_COEFFICIENTS: [&str; 6] =
    ["c_lift", "c_drag", "c_side", "c_roll", "c_pitch", "c_yaw"];

/// The non-dimensional rates (`ahv-model/2` inputs): p b/2V, q c/2V, r b/2V.
pub const RATES: [&str; 3] = ["p_hat", "q_hat", "r_hat"];

/// One `[[rate]]` entry of a fits file.
#[derive(Clone, Debug, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RateFitSpec {
    /// The coefficient the term adds to (one of [`RATE_COEFFICIENTS`]).
    pub name: String,
    /// The rate (one of [`RATES`]).
    pub rate: String,
    /// The aero-table column fitted; default `NAME_L` with L the rate's letter (`c_pitch_q`).
    #[serde(default)]
    pub target: Option<String>,
    /// Terms over [`VARIABLES`], polynomial (no function calls).
    pub terms: Vec<String>,
}

impl RateFitSpec {
    /// The column fitted.
    pub fn target(&self) -> String {
        self.target
            .clone()
            .unwrap_or_else(|| format!("{}_{}", self.name, self.rate.chars().next().unwrap_or('q')))
    }

    /// Checks the names and that the terms parse over [`VARIABLES`] with no function calls.
    ///
    /// # Errors
    /// [`Error::Invalid`] naming the field.
    pub fn check(&self) -> Result<()> {
        if !RATE_COEFFICIENTS.contains(&self.name.as_str()) {
            return Err(Error::invalid(
                "fits file: rate name",
                format!("{:?}", self.name),
                format!("one of {}", RATE_COEFFICIENTS.join(", ")),
            ));
        }
        if !RATES.contains(&self.rate.as_str()) {
            return Err(Error::invalid(
                format!("fits file: rate of {}", self.name),
                format!("{:?}", self.rate),
                format!("one of {}", RATES.join(", ")),
            ));
        }
        TermList::from_strings(&self.terms, &VARIABLES)?;
        for t in &self.terms {
            let mut prev_alnum = false;
            for ch in t.chars() {
                if ch == '(' && prev_alnum {
                    return Err(Error::invalid(
                        format!("fits file: rate term of {}", self.name),
                        format!("{t:?}"),
                        "a polynomial of the variables (no function calls)",
                    ));
                }
                if !ch.is_whitespace() {
                    prev_alnum = ch.is_ascii_alphanumeric() || ch == '_';
                }
            }
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn extended_set_is_the_builtin_plus_sideslip_and_rudder_terms() {
        let base = FitSet::builtin();
        let ext = FitSet::from_toml_str(EXTENDED_FITS_TOML).unwrap();
        for name in crate::COEFFICIENTS {
            let (b, e) = (base.get(name).unwrap(), ext.get(name).unwrap());
            let extra: Vec<&String> = e.terms.iter().filter(|t| !b.terms.contains(t)).collect();
            let want: Vec<&str> = match name {
                "c_lift_a" => vec!["beta_deg^2"],
                "c_drag_a" | "c_pitch_a" => vec!["beta_deg^2", "dr_deg^2"],
                _ => vec![],
            };
            if !want.is_empty() {
                assert_eq!(extra, want, "{name}");
                assert_eq!(e.terms.len(), b.terms.len() + want.len());
            } else {
                assert_eq!(e.terms, b.terms, "{name}");
            }
        }
    }

    #[test]
    fn bad_sets_are_errors() {
        let text = BUILTIN_FITS_TOML.replace("name = \"c_yaw\"", "name = \"c_lift_a\"");
        assert!(FitSet::from_toml_str(&text).is_err());
        let text = BUILTIN_FITS_TOML.replace("\"dr_deg^3\"", "\"dr_deg^\"");
        let e = FitSet::from_toml_str(&text).unwrap_err();
        assert!(e.to_string().contains("dr_deg^"), "{e}");
        assert!(FitSet::from_toml_str("fit = 3").is_err());
    }

    #[test]
    fn a_fits_file_takes_rate_entries() {
        let text = format!(
            "{}\n[[rate]]\nname = \"c_pitch\"\nrate = \"q_hat\"\nterms = [\"1\", \"mach\", \"alpha_deg\"]\n\n[[rate]]\nname = \"c_roll\"\nrate = \"p_hat\"\ntarget = \"c_roll_p\"\nterms = [\"1\"]\n",
            BUILTIN_FITS_TOML
        );
        let set = crate::FitSet::from_toml_str(&text).unwrap();
        assert_eq!(set.rate.len(), 2);
        assert_eq!(set.rate[0].target(), "c_pitch_q");
        assert_eq!(set.rate[1].target(), "c_roll_p");
        assert!(crate::FitSet::builtin().rate.is_empty());
        let bad = text.replace("\"p_hat\"", "\"x_hat\"");
        assert!(crate::FitSet::from_toml_str(&bad).is_err());
    }
}
