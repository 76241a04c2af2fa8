//! Models that leave `ahv`: the twelve coefficients of a model file as code for other tools.
//!
//! A model (`ahv-model/1` term lists or `ahv-model/2` expressions) is first **lowered** to one
//! form, [`Lowered`]: the twelve coefficients of Eqs. 2–13 ([`crate::model::COEFFICIENTS`]
//! order) as expression trees over the inputs [`EXPORT_INPUTS`] (degrees, km, δT and the
//! non-dimensional rates), plus the validity box. Each target then has one generator:
//!
//! - [`c`]: a C99 header and source (`NAME.h`, `NAME.c`) that need nothing beyond `<math.h>`,
//!   for Simulink S-functions and embedded targets; the same floating-point operations as
//!   [`crate::Model::eval`] in the same order (integer powers by the binary exponentiation of
//!   `powi`, sums from 0 in term order), so the values agree to the last bits wherever the C
//!   library's `cos`, `exp`, … are the ones Rust calls (glibc on Linux);
//! - [`jsbsim`]: the coefficients as JSBSim `<function>` elements of JSBSim properties (the
//!   aircraft file around them is written by `ahv-dynamics`, which knows the atmosphere and the
//!   trim).
//!
//! Lowering an `ahv-model/2` model maps its eight outputs onto the twelve: `c_lift` →
//! `c_lift_a`, `c_drag` → `c_drag_a`, `c_pitch` → `c_pitch_a`, `c_thrust` → `c_thrust_c`,
//! `fuel_flow_kg_s` → `fuel_flow`, and `c_thrust_n`, `c_lift_e`, `c_drag_e`, `c_pitch_e` zero,
//! so that the totals of Eqs. 14–17 are the model's. Its inputs in the file's angle unit are
//! bound first ([`Lowered::bindings`]): `alpha = alpha_deg·k`, `de = 0.5·(de1_deg + de2_deg)·k`,
//! `da = 0.5·(de1_deg − de2_deg)·k` (k = 1 for degrees, π/180 for radians), as the dynamics
//! forms them (`ahv_dynamics::fit_model::expression_inputs`, there from radians).
//!
//! Table models (`ahv-table/1`) are not lowered: they are data on a grid, not expressions, and
//! a JSBSim or C export of them would be a table interpolation of its own ([`lower`] says so).

pub mod c;
pub mod jsbsim;

use crate::any::AnyModel;
use crate::error::{Error, Result};
use crate::model::{COEFFICIENTS, Model};
use crate::model2::{Angles, ExprModel};
use crate::terms::{Expr, Term};

/// The inputs of an exported model, in the order of the C struct's fields: the fit variables
/// of `ahv-model/1` ([`crate::VARIABLES`]), the non-dimensional rates p̂ = p b/2V, q̂ = q c/2V,
/// r̂ = r b/2V, then speed \[m/s\] and dynamic pressure \[Pa\] (used by `ahv-model/2` only).
pub const EXPORT_INPUTS: [&str; 13] = [
    "mach",
    "alpha_deg",
    "beta_deg",
    "de1_deg",
    "de2_deg",
    "dr_deg",
    "altitude_km",
    "phi",
    "p_hat",
    "q_hat",
    "r_hat",
    "speed_m_s",
    "dynamic_pressure_pa",
];

/// One lowered coefficient.
#[derive(Clone, Debug, PartialEq)]
pub enum Coefficient {
    /// `Σ value_k · term_k`, summed from 0 in this order (an `ahv-model/1` coefficient).
    Sum(Vec<(f64, Expr)>),
    /// One expression (an `ahv-model/2` coefficient).
    Expr(Expr),
    /// Identically zero.
    Zero,
}

/// A model lowered for export (see the module docs).
#[derive(Clone, Debug, PartialEq)]
pub struct Lowered {
    /// Where the model comes from (`source` or `name` of the file).
    pub source: String,
    /// The file format that was lowered.
    pub format: &'static str,
    /// Named intermediate values, each an expression over [`EXPORT_INPUTS`] and the names
    /// bound before it (the `ahv-model/2` inputs in the file's angle unit).
    pub bindings: Vec<(String, Expr)>,
    /// The twelve coefficients ([`COEFFICIENTS`] order) over the inputs and the bindings.
    pub coefficients: [Coefficient; 12],
    /// The validity box: (input or binding name, min, max), in that name's unit.
    pub ranges: Vec<(String, f64, f64)>,
}

/// Lowers a model file for export.
///
/// # Errors
/// [`Error::Invalid`] for a table model (field `model`, with the reason); a term of an
/// `ahv-model/1` file that does not parse (it parsed when the model was built, so this does
/// not happen for a model from [`Model::new`]).
pub fn lower(model: &AnyModel) -> Result<Lowered> {
    match model {
        AnyModel::Terms(m) => lower_terms(m),
        AnyModel::Expressions(m) => Ok(lower_expressions(m)),
        AnyModel::Table(m) => Err(Error::invalid(
            "model",
            format!("{:?} (format ahv-table/1)", m.source),
            "an ahv-model/1 or ahv-model/2 file: a table model is data interpolated on a grid, \
             not an expression, and is not exported; fit it (`ahv fit`) or write it as \
             ahv-model/2 to export it",
        )),
    }
}

fn lower_terms(m: &Model) -> Result<Lowered> {
    let mut coefficients: [Coefficient; 12] = std::array::from_fn(|_| Coefficient::Zero);
    for (k, c) in m.coefficients().as_array().into_iter().enumerate() {
        if c.terms.is_empty() {
            continue;
        }
        let mut sum = Vec::with_capacity(c.terms.len());
        for (i, (text, v)) in c.terms.iter().zip(&c.values).enumerate() {
            let t = Term::parse_indexed(text, i + 1).map_err(|e| {
                Error::invalid(
                    format!("coefficients.{}", COEFFICIENTS[k]),
                    e,
                    "a term over the model variables",
                )
            })?;
            sum.push((*v, t.expr));
        }
        coefficients[k] = Coefficient::Sum(sum);
    }
    let names = crate::model::VARIABLES;
    let ranges = m
        .validity
        .as_array()
        .iter()
        .zip(names)
        .filter_map(|(r, n)| r.map(|r| (n.to_string(), r.min, r.max)))
        .collect();
    Ok(Lowered {
        source: m.source.clone(),
        format: crate::model::FORMAT,
        bindings: Vec::new(),
        coefficients,
        ranges,
    })
}

fn var(name: &str) -> Box<Expr> {
    Box::new(Expr::Var(name.to_string()))
}

fn lower_expressions(m: &ExprModel) -> Lowered {
    let scaled = |e: Expr| match m.angles {
        Angles::Deg => e,
        Angles::Rad => Expr::Mul(
            Box::new(e),
            Box::new(Expr::Num(1.0 / Angles::Deg.per_rad())),
        ),
    };
    let half = |op: fn(Box<Expr>, Box<Expr>) -> Expr| {
        scaled(Expr::Mul(
            Box::new(Expr::Num(0.5)),
            Box::new(op(var("de1_deg"), var("de2_deg"))),
        ))
    };
    let bindings = vec![
        ("alpha".to_string(), scaled(Expr::Var("alpha_deg".into()))),
        ("beta".to_string(), scaled(Expr::Var("beta_deg".into()))),
        ("de".to_string(), half(Expr::Add)),
        ("da".to_string(), half(Expr::Sub)),
        ("dr".to_string(), scaled(Expr::Var("dr_deg".into()))),
    ];
    // Parsed again from the file's text (they parsed when the model was built).
    let trig_degrees = m.angles == Angles::Deg;
    let expr = |name: &str| {
        m.expressions()
            .get(name)
            .and_then(|t| Term::parse_expression(t, trig_degrees).ok())
            .map_or(Coefficient::Zero, |t| Coefficient::Expr(t.expr))
    };
    let coefficients = [
        expr("c_lift"),
        expr("c_drag"),
        expr("c_side"),
        expr("c_roll"),
        expr("c_pitch"),
        expr("c_yaw"),
        expr("c_thrust"),
        Coefficient::Zero,
        Coefficient::Zero,
        Coefficient::Zero,
        Coefficient::Zero,
        expr("fuel_flow_kg_s"),
    ];
    let ranges = m
        .validity
        .iter()
        .map(|(k, [lo, hi])| (k.clone(), *lo, *hi))
        .collect();
    Lowered {
        source: m.name.clone(),
        format: crate::model2::FORMAT2,
        bindings,
        coefficients,
        ranges,
    }
}

/// Checks an export name: a C identifier (letters, digits, `_`, not starting with a digit), at
/// most 64 characters; it prefixes the C symbols and names the JSBSim aircraft's folder.
///
/// # Errors
/// [`Error::Invalid`] naming the field `name`.
pub fn check_name(name: &str) -> Result<()> {
    let ok = !name.is_empty()
        && name.len() <= 64
        && name.chars().all(|c| c.is_ascii_alphanumeric() || c == '_')
        && !name.starts_with(|c: char| c.is_ascii_digit());
    if ok {
        Ok(())
    } else {
        Err(Error::invalid(
            "name",
            format!("{name:?}"),
            "a C identifier of 1 to 64 characters: letters, digits and '_', not starting with a \
             digit (e.g. ahv_model)",
        ))
    }
}

/// The text of a finite number that C and JSBSim's XML read back to the same `f64` (Rust's
/// shortest round-trip form, with `.0` for integers).
pub fn number(v: f64) -> String {
    let s = format!("{v:?}");
    if s.contains(['.', 'e', 'E', 'i', 'N']) {
        s
    } else {
        format!("{s}.0")
    }
}

/// Every number of a lowered model must be finite to be written as code.
fn check_finite(l: &Lowered) -> Result<()> {
    fn walk(e: &Expr) -> Option<f64> {
        match e {
            Expr::Num(v) if !v.is_finite() => Some(*v),
            Expr::Pow(_, p) if !p.is_finite() => Some(*p),
            Expr::Num(_) | Expr::Var(_) => None,
            Expr::Neg(a) | Expr::Pow(a, _) | Expr::Call(_, a, _) => walk(a),
            Expr::Add(a, b)
            | Expr::Sub(a, b)
            | Expr::Mul(a, b)
            | Expr::Div(a, b)
            | Expr::Call2(_, a, b) => walk(a).or_else(|| walk(b)),
        }
    }
    for (k, c) in l.coefficients.iter().enumerate() {
        let bad = match c {
            Coefficient::Sum(s) => s
                .iter()
                .find_map(|(v, e)| if v.is_finite() { walk(e) } else { Some(*v) }),
            Coefficient::Expr(e) => walk(e),
            Coefficient::Zero => None,
        };
        if let Some(v) = bad {
            return Err(Error::invalid(
                format!("coefficients.{}", COEFFICIENTS[k]),
                v,
                "finite numbers (a model with an infinite or NaN constant cannot be exported)",
            ));
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_and_numbers() {
        assert!(check_name("ahv_model").is_ok());
        assert!(check_name("_x9").is_ok());
        for bad in ["", "9a", "a-b", "a b", &"x".repeat(65)] {
            let e = check_name(bad).unwrap_err().to_string();
            assert!(e.contains("name") && e.contains("identifier"), "{e}");
        }
        for v in [1.0, -2.0, 0.1, 1e-7, 6.02e23, -0.0, 0.6203, 1e300] {
            let s = number(v);
            assert_eq!(s.parse::<f64>().unwrap().to_bits(), v.to_bits(), "{s}");
            assert!(s.contains(['.', 'e']), "{s}");
        }
    }

    #[test]
    fn a_table_model_is_refused_with_the_reason() {
        use crate::table::{AERO_AXES, AERO_COLUMNS, Axis, Grid, TableModel};
        let axes = AERO_AXES
            .iter()
            .map(|n| Axis {
                name: n.to_string(),
                values: vec![0.0],
            })
            .collect();
        let names = AERO_COLUMNS.iter().map(|s| s.to_string()).collect();
        let cols = (0..AERO_COLUMNS.len()).map(|_| vec![Some(0.0)]).collect();
        let g = Grid::new(axes, names, cols).unwrap();
        let t = TableModel::new("t", crate::VehicleData::paper(43.0), g, None).unwrap();
        let e = lower(&AnyModel::Table(t)).unwrap_err().to_string();
        assert!(
            e.contains("ahv-table/1") && e.contains("not exported"),
            "{e}"
        );
    }
}
