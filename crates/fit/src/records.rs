//! The per-coefficient records that a fit report carries beside its statistics: the structure
//! search's selection ([`crate::search`]) and the off-grid validation ([`crate::validate`]).
//! A leaf module (it imports nothing of the crate), so that the report in `fitset` can hold
//! them without an import circle; `search` and `validate` re-export them.

use std::collections::BTreeMap;

/// The search of one coefficient.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct CoefficientSearch {
    /// Coefficient name ([`crate::model::COEFFICIENTS`]).
    pub name: String,
    /// Candidates in the library.
    pub library: usize,
    /// The selected terms, in selection order.
    pub terms: Vec<String>,
    /// Cross-validated RE in percent after 1, 2, ... terms (the OMP path on the folds); for a
    /// relative-weighted coefficient (the drag) the RE of the weighted rows, i.e. the RMS
    /// relative error in percent.
    pub cv_re_path_percent: Vec<f64>,
}

/// The validation statistics of one coefficient.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct CoefficientValidation {
    /// Validation points.
    pub points: usize,
    /// RE of Eq. 1 in percent on the validation points (`None` for an all-zero target).
    pub re_percent: Option<f64>,
    /// The largest absolute error.
    pub max_abs_error: f64,
    /// Where it occurs (variable name → value, the model's units).
    pub at: BTreeMap<String, f64>,
}
