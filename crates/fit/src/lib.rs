//! # ahv-fit: term-structured least squares and model files
//!
//! Columns and term lists in, coefficients and model files out; depends on no physics crate
//! (the reason it is a crate of its own: the fits and the model format are shared by the CLI,
//! the Python wheel and the dynamics, which must not pull in the panel methods).
//!
//! - [`terms`]: the `--terms` language (INTERFACE.md), parsed once and compiled into one
//!   expression DAG per term list (shared subexpressions computed once); evaluating a row does no
//!   string work.
//! - [`expr`]: the expression tree ([`Expr`](expr::Expr)) that the parser of [`terms`] builds and
//!   the expression DAG compiles; [`terms`] re-exports it.
//! - [`model`]: the `ahv-model/1` file ([`Model`], [`VehicleData`], [`Validity`]), evaluation of
//!   the twelve coefficients of Eqs. 2–13 and the totals of Eqs. 14–17:
//!   `C_L = C_La + C_Le`, `C_D = C_Da + C_De`, `C_m = C_ma + C_me`, `C_T = C_Tc + C_Tn`; the
//!   twelve term lists are compiled into one DAG, so [`Model::eval`] computes each shared
//!   subexpression once.
//! - [`model_data`]: the plain data of a model file, shared by the model formats and the fits
//!   ([`VARIABLES`], [`COEFFICIENTS`], [`VehicleData`], [`Validity`], [`Coefficients`],
//!   [`ModelInputs`], [`ModelOutputs`]); [`model`] re-exports it.
//! - [`kernel`]: compiled code for the paper's term structure (the built-in fit set), which
//!   [`Model::eval`] runs instead of the DAG when a model has that structure (the same bits).
//! - [`model2`]: the `ahv-model/2` file ([`ExprModel`]): one expression per coefficient over
//!   named inputs (`mach`, `alpha`, `q_hat`, ...), angles in radians or degrees as the file says,
//!   with the file's environment (atmosphere, planet) as data; compiled onto the same DAG.
//! - [`table`]: table models (`ahv-table/1`, [`TableModel`]): the databases flown by multilinear
//!   interpolation over their axes, with holes where the engine produced no value.
//! - [`any`]: [`AnyModel`], a model file of any of the three formats.
//! - [`export`]: models that leave `ahv`: a model lowered to expression trees, written as C99
//!   (`NAME.h`, `NAME.c`) or as JSBSim `<function>`s.
//! - [`paper`]: the paper's published model with its [`Readings`] switches.
//! - [`lstsq`]: weighted least squares with faer (QR; SVD minimum norm when rank-deficient), RE
//!   of Eq. 1 (`RE = ‖u − û‖₂/‖u‖₂ · 100 %`), max abs error, R², k-fold CV RE, condition number.
//! - [`constrained`]: equality/inequality constraints on coefficients or fitted values, and the
//!   LASSO, as a clarabel QP.
//! - [`columns`]: [`Table`], named numeric columns (the aero and engine tables the fits read),
//!   and the design of a term list on it; [`fitset`] re-exports it.
//! - [`fitset`]: the twelve fits as data (`data/fits.toml`), [`fit_all`] into a [`Model`], and
//!   the Markdown report with a Table 5-style RE table.
//! - [`fitsfile`]: the fits file itself ([`FitSet`]: the `[[fit]]` and `[[rate]]` entries, the
//!   built-in and extended sets), which the [`kernel`] reads; [`fitset`] and [`rates`] re-export it.
//! - [`search`]: model-structure search: per coefficient a symmetric candidate library, orthogonal
//!   matching pursuit (Gram/Cholesky updates) stopped by grouped K-fold cross-validation.
//! - [`validate`]: off-grid validation of a model (RE, largest error and where) on tables
//!   that were not fitted.
//! - [`rates`]: optional `[[rate]]` entries of a fits file: rate-damping terms (`q_hat*(...)`)
//!   fitted on the rate-derivative columns of `ahv aero sweep --rates`, as `ahv-model/2` terms.
//!
//! Everything is sequential (`faer::Par::Seq`) and deterministic: same input, same bytes.
//!
//! Angles in the fitted polynomials are in degrees (the paper's Eqs. 2–13 take degrees; STYLE.md
//! §3 exception), altitude in km, `phi` = δT.
//!
//! ```
//! use ahv_fit::{Model, ModelInputs, Readings};
//! let m = Model::paper(&Readings::default());
//! let o = m.eval(&ModelInputs { mach: 6.0, alpha_deg: 4.0, altitude_km: 30.0, phi: 0.5, ..Default::default() });
//! // paper-model.md §6: C_L = 0.4968 at Ma 6, α 4°, δT 0.5 (4 decimals).
//! assert!((o.c_lift - 0.4968).abs() < 1e-4);
//! assert_eq!(o.c_lift, o.c_lift_a + o.c_lift_e);
//! ```

pub mod any;
pub mod columns;
pub mod constrained;
#[cfg(test)]
mod dag_tests;
pub mod error;
pub mod export;
pub mod expr;
pub mod fitset;
pub mod fitsfile;
pub mod kernel;
pub mod lstsq;
pub mod model;
pub mod model2;
pub mod model_data;
pub mod paper;
mod program;
pub mod rates;
pub mod records;
pub mod search;
pub mod table;
pub mod terms;
pub mod validate;

pub use any::AnyModel;
pub use constrained::{
    ConstrainedFit, ConstrainedOptions, Constraint, ConstraintKind, FitStatus, Lasso,
    constrained_least_squares,
};
pub use error::{Error, Result};
pub use fitset::{
    FitAll, FitOutcome, FitReport, FitRows, FitSet, FitSpec, Table, TableKind, fit_all, fit_table,
    report_markdown,
};
pub use lstsq::{
    Design, FitOptions, FitStats, LeastSquares, LeastSquaresReport, least_squares,
    relative_error_percent,
};
pub use model::{
    COEFFICIENTS, CoefficientModel, Coefficients, EvalReport, Interval, Model, ModelInputs,
    ModelOutputs, VARIABLES, Validity, VehicleData,
};
pub use model2::{Angles, AtmosphereSpec, EnvironmentSpec, ExprModel};
pub use paper::{PAPER_SYMBOLS, READINGS, Readings, TABLE5_RE_PERCENT};
pub use search::{SearchAll, SearchOptions, search_all};
pub use table::{Grid, TableModel, TableOutputs};
pub use terms::{Term, TermList};
