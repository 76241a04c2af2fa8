//! The coefficients of a lowered model as JSBSim `<function>` elements.
//!
//! Every input `NAME` of [`super::EXPORT_INPUTS`] and every binding is read from the property
//! `PREFIX/inputs/NAME` (the aircraft file defines the inputs from JSBSim's own properties, see
//! `ahv_dynamics::jsbsim`); each binding becomes the function `PREFIX/inputs/NAME` and each of
//! the twelve coefficients the function `PREFIX/coefficients/NAME`
//! ([`crate::model::COEFFICIENTS`]). JSBSim evaluates a model's functions in file order, so
//! these come before anything that reads them.
//!
//! The operations map one to one: `+ - * /` to `<sum>`, `<difference>`, `<product>`,
//! `<quotient>`, `x^p` to `<pow>`, `sqrt exp ln abs sin cos tan min max` to the JSBSim
//! functions of the same meaning, a degree argument of a trigonometric function through
//! `<toradians>`, and an `ahv-model/1` coefficient `Σ value_k · term_k` to a `<sum>` of
//! `<product>`s. JSBSim evaluates in `double` and in the same order, but its `<pow>` is `pow`
//! (not the multiplications of `powi`) and `<toradians>` its own constant, so the values agree
//! with [`crate::Model::eval`] to round-off (about 1e-15 relative), not bit for bit.

use super::{Coefficient, Lowered, check_finite, number};
use crate::error::Result;
use crate::model::COEFFICIENTS;
use crate::terms::{Expr, Func, Func2};

/// The `<function>` elements of the bindings and the twelve coefficients, indented by
/// `indent` spaces, reading inputs from `PREFIX/inputs/NAME`.
///
/// # Errors
/// [`crate::Error::Invalid`] for a non-finite constant.
pub fn functions(l: &Lowered, prefix: &str, indent: usize) -> Result<String> {
    check_finite(l)?;
    let pad = " ".repeat(indent);
    let mut out = String::new();
    for (n, e) in &l.bindings {
        out.push_str(&format!(
            "{pad}<function name=\"{prefix}/inputs/{n}\">\n{}{pad}</function>\n",
            xml(e, prefix, indent + 2)
        ));
    }
    for (k, c) in l.coefficients.iter().enumerate() {
        let body = match c {
            Coefficient::Zero => format!("{pad}  <value>0.0</value>\n"),
            Coefficient::Expr(e) => xml(e, prefix, indent + 2),
            Coefficient::Sum(s) => {
                let p2 = " ".repeat(indent + 2);
                let p4 = " ".repeat(indent + 4);
                let mut b = format!("{p2}<sum>\n{p4}<value>0.0</value>\n");
                for (w, e) in s {
                    b.push_str(&format!(
                        "{p4}<product>\n{p4}  <value>{}</value>\n{}{p4}</product>\n",
                        number(*w),
                        xml(e, prefix, indent + 6)
                    ));
                }
                b.push_str(&format!("{p2}</sum>\n"));
                b
            }
        };
        out.push_str(&format!(
            "{pad}<function name=\"{prefix}/coefficients/{}\">\n{body}{pad}</function>\n",
            COEFFICIENTS[k]
        ));
    }
    Ok(out)
}

/// One expression as nested JSBSim function elements, one element per line.
fn xml(e: &Expr, prefix: &str, indent: usize) -> String {
    let pad = " ".repeat(indent);
    let r = |a: &Expr| xml(a, prefix, indent + 2);
    let wrap = |tag: &str, inner: String| format!("{pad}<{tag}>\n{inner}{pad}</{tag}>\n");
    match e {
        Expr::Num(v) => format!("{pad}<value>{}</value>\n", number(*v)),
        Expr::Var(n) => format!("{pad}<property>{prefix}/inputs/{n}</property>\n"),
        Expr::Neg(a) => wrap("product", format!("{pad}  <value>-1.0</value>\n{}", r(a))),
        Expr::Add(a, b) => wrap("sum", r(a) + &r(b)),
        Expr::Sub(a, b) => wrap("difference", r(a) + &r(b)),
        Expr::Mul(a, b) => wrap("product", r(a) + &r(b)),
        Expr::Div(a, b) => wrap("quotient", r(a) + &r(b)),
        Expr::Pow(a, p) => wrap(
            "pow",
            r(a) + &format!("{pad}  <value>{}</value>\n", number(*p)),
        ),
        Expr::Call(f, a, deg) => {
            let trig = matches!(f, Func::Cos | Func::Sin | Func::Tan);
            let arg = if *deg && trig {
                let p2 = " ".repeat(indent + 2);
                format!(
                    "{p2}<toradians>\n{}{p2}</toradians>\n",
                    xml(a, prefix, indent + 4)
                )
            } else {
                r(a)
            };
            let tag = match f {
                Func::Sqrt => "sqrt",
                Func::Cos => "cos",
                Func::Sin => "sin",
                Func::Tan => "tan",
                Func::Exp => "exp",
                Func::Ln => "ln",
                Func::Abs => "abs",
            };
            wrap(tag, arg)
        }
        Expr::Call2(f, a, b) => {
            let tag = match f {
                Func2::Min => "min",
                Func2::Max => "max",
                Func2::Pow => "pow",
            };
            wrap(tag, r(a) + &r(b))
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{AnyModel, Model, Readings};

    #[test]
    fn every_coefficient_is_a_function_and_every_term_a_product() {
        let m = Model::paper(&Readings::default());
        let l = super::super::lower(&AnyModel::Terms(m.clone())).unwrap();
        let x = functions(&l, "ahv", 4).unwrap();
        for c in COEFFICIENTS {
            assert!(x.contains(&format!("<function name=\"ahv/coefficients/{c}\">")));
        }
        let n_terms: usize = m
            .coefficients()
            .as_array()
            .iter()
            .map(|c| c.terms.len())
            .sum();
        // One product per term, plus those of the terms themselves (each `a*b` a product).
        assert!(x.matches("<product>").count() >= n_terms);
        assert_eq!(
            x.matches("<function").count(),
            x.matches("</function>").count()
        );
        assert!(x.contains("<property>ahv/inputs/alpha_deg</property>"));
    }
}
