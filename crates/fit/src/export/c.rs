//! The C99 export of a model: `NAME.h` and `NAME.c`, nothing beyond `<math.h>`.
//!
//! ```c
//! typedef struct { double mach, alpha_deg, beta_deg, de1_deg, de2_deg, dr_deg,
//!                  altitude_km, phi, p_hat, q_hat, r_hat, speed_m_s,
//!                  dynamic_pressure_pa; } NAME_inputs;
//! typedef struct { double c_lift_a, c_drag_a, c_side, c_roll, c_pitch_a, c_yaw, c_thrust_c,
//!                  c_thrust_n, c_lift_e, c_drag_e, c_pitch_e, fuel_flow; } NAME_coefficients;
//! int NAME_eval(const NAME_inputs *in, NAME_coefficients *out); /* 0, or 1 outside the box */
//! ```
//!
//! Angles in degrees whatever the model file uses inside, altitude in km, `phi` = δT, fuel flow
//! in kg/s; `speed_m_s` and `dynamic_pressure_pa` (the last two fields, an addition to the
//! interface of issue 24) are read only by `ahv-model/2` expressions that use them. The
//! function always fills every coefficient; it returns 1 when an input lies outside the model's
//! validity box (or is NaN), 0 otherwise.
//!
//! Each coefficient is the model's arithmetic written out: an `ahv-model/1` coefficient as
//! `s = 0; s += value_k * term_k` in term order, integer powers `x^n` (|n| ≤ 64) by the binary
//! exponentiation `powi` performs (the generated `NAME_powi`), other powers by `pow`, degree
//! arguments of `cos`/`sin`/`tan` multiplied by the `f64` nearest π/180 as Rust's `to_radians`
//! does. Compiled without `-ffast-math` (and without FMA contraction, the default of `-std=c99`
//! in GCC), the values are those of [`crate::Model::eval`] bit for bit wherever the C library's
//! transcendental functions are the ones Rust calls (glibc on Linux); elsewhere within their
//! last-bit differences. The tests compile it with the system C compiler and compare at
//! random points (`crates/python/tests/test_export.py`, 1e-12 relative).

use super::{Coefficient, EXPORT_INPUTS, Lowered, check_finite, number};
use crate::error::Result;
use crate::model::COEFFICIENTS;
use crate::terms::{Expr, Func, Func2};

/// The two files of a C export.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct CFiles {
    /// `NAME.h`.
    pub header: String,
    /// `NAME.c`.
    pub source: String,
}

/// π/180 as Rust's `f64::to_radians` multiplies by it.
const RAD_PER_DEG: f64 = std::f64::consts::PI / 180.0;

/// Writes the C export of a lowered model under the symbol prefix `name`.
///
/// # Errors
/// [`crate::Error::Invalid`] for a bad `name` ([`super::check_name`]) or a non-finite constant.
pub fn generate(l: &Lowered, name: &str) -> Result<CFiles> {
    super::check_name(name)?;
    check_finite(l)?;
    let guard = format!("{}_H", name.to_ascii_uppercase());
    let header = format!(
        "/* {name}.h: the coefficients of the model {src:?} ({fmt}), written by `ahv export c`.\n\
         *\n\
         * C99, no dependency beyond <math.h>. Inputs: angles in degrees, altitude in km, phi the\n\
         * throttle (fuel equivalence ratio), the non-dimensional rates p_hat = p b/2V,\n\
         * q_hat = q c/2V, r_hat = r b/2V, speed in m/s and dynamic pressure in Pa (the last two\n\
         * only for models that use them). Outputs: the twelve coefficients of Eqs. 2-13 (Li, Lin\n\
         * & Xu 2011); the totals are C_L = c_lift_a + c_lift_e, C_D = c_drag_a + c_drag_e,\n\
         * C_m = c_pitch_a + c_pitch_e, C_T = c_thrust_c + c_thrust_n (Eqs. 14-17); fuel_flow in\n\
         * kg/s. Forces are q S C, moments q S c C_m (pitch) and q S b C_l, q S b C_n (roll, yaw)\n\
         * about the centre of mass; thrust q S C_T along the body x axis. */\n\
         #ifndef {guard}\n#define {guard}\n\n#ifdef __cplusplus\nextern \"C\" {{\n#endif\n\n\
         typedef struct {{\n    double {inputs};\n}} {name}_inputs;\n\n\
         typedef struct {{\n    double {outputs};\n}} {name}_coefficients;\n\n\
         /* Fills every coefficient of `out`; returns 0, or 1 when an input lies outside the\n\
          * model's validity box (or is NaN): the values are then extrapolations. */\n\
         int {name}_eval(const {name}_inputs *in, {name}_coefficients *out);\n\n\
         #ifdef __cplusplus\n}}\n#endif\n\n#endif /* {guard} */\n",
        src = l.source,
        fmt = l.format,
        inputs = EXPORT_INPUTS.join(", "),
        outputs = COEFFICIENTS.join(", "),
    );
    let mut used = Vec::new();
    for c in &l.coefficients {
        match c {
            Coefficient::Sum(s) => s.iter().for_each(|(_, e)| collect(e, &mut used)),
            Coefficient::Expr(e) => collect(e, &mut used),
            Coefficient::Zero => {}
        }
    }
    used.extend(l.ranges.iter().map(|r| r.0.clone()));
    // A binding is needed when used, or when a needed binding uses it.
    let mut need = vec![false; l.bindings.len()];
    for i in (0..l.bindings.len()).rev() {
        if used.contains(&l.bindings[i].0) {
            need[i] = true;
            collect(&l.bindings[i].1, &mut used);
        }
    }
    let bound: Vec<&str> = l.bindings.iter().map(|b| b.0.as_str()).collect();
    let v = |n: &str| {
        if bound.contains(&n) {
            n.to_string()
        } else {
            format!("in->{n}")
        }
    };
    let mut body = String::new();
    body.push_str("    int outside = 0;\n    (void)in;\n");
    for (i, (n, e)) in l.bindings.iter().enumerate() {
        if need[i] {
            body.push_str(&format!(
                "    const double {n} = {};\n",
                c_expr(e, name, &v)
            ));
        }
    }
    for (n, lo, hi) in &l.ranges {
        body.push_str(&format!(
            "    if (!({x} >= {lo} && {x} <= {hi})) outside = 1;\n",
            x = v(n),
            lo = number(*lo),
            hi = number(*hi)
        ));
    }
    for (k, c) in l.coefficients.iter().enumerate() {
        let o = COEFFICIENTS[k];
        match c {
            Coefficient::Zero => body.push_str(&format!("    out->{o} = 0.0;\n")),
            Coefficient::Expr(e) => {
                body.push_str(&format!("    out->{o} = {};\n", c_expr(e, name, &v)));
            }
            Coefficient::Sum(s) => {
                body.push_str(&format!("    out->{o} = 0.0;\n"));
                for (w, e) in s {
                    body.push_str(&format!(
                        "    out->{o} += {} * {};\n",
                        paren_number(*w),
                        c_expr(e, name, &v)
                    ));
                }
            }
        }
    }
    body.push_str("    return outside;\n");
    // The helper only when a term uses it (an unused static function is a warning).
    let powi = if body.contains(&format!("{name}_powi(")) {
        format!(
            "/* x^n by binary exponentiation, in the order of Rust's powi (libgcc's __powidf2). */\n\
             static double {name}_powi(double x, int n)\n{{\n\
             \x20   unsigned int b = n < 0 ? 0u - (unsigned int)n : (unsigned int)n;\n\
             \x20   double r = (b & 1u) ? x : 1.0;\n\
             \x20   while (b >>= 1) {{\n\
             \x20       x = x * x;\n\
             \x20       if (b & 1u) r = r * x;\n\
             \x20   }}\n\
             \x20   return n < 0 ? 1.0 / r : r;\n}}\n\n"
        )
    } else {
        String::new()
    };
    let source = format!(
        "/* {name}.c: the coefficients of the model {src:?} ({fmt}), written by `ahv export c`\n\
         * (see {name}.h). Compile as C99 without -ffast-math: the arithmetic is the model's, in\n\
         * its order. */\n\
         #include <math.h>\n#include \"{name}.h\"\n\n{powi}\
         int {name}_eval(const {name}_inputs *in, {name}_coefficients *out)\n{{\n{body}}}\n",
        src = l.source,
        fmt = l.format,
    );
    Ok(CFiles { header, source })
}

fn collect(e: &Expr, out: &mut Vec<String>) {
    match e {
        Expr::Num(_) => {}
        Expr::Var(n) => {
            if !out.contains(n) {
                out.push(n.clone());
            }
        }
        Expr::Neg(a) | Expr::Pow(a, _) | Expr::Call(_, a, _) => collect(a, out),
        Expr::Add(a, b)
        | Expr::Sub(a, b)
        | Expr::Mul(a, b)
        | Expr::Div(a, b)
        | Expr::Call2(_, a, b) => {
            collect(a, out);
            collect(b, out);
        }
    }
}

fn paren_number(v: f64) -> String {
    let s = number(v);
    if v.is_sign_negative() {
        format!("({s})")
    } else {
        s
    }
}

/// The C expression of `e`, fully parenthesized (variables through `var`).
fn c_expr(e: &Expr, name: &str, var: &dyn Fn(&str) -> String) -> String {
    let r = |a: &Expr| c_expr(a, name, var);
    match e {
        Expr::Num(v) => paren_number(*v),
        Expr::Var(n) => var(n),
        Expr::Neg(a) => format!("(-{})", r(a)),
        Expr::Add(a, b) => format!("({} + {})", r(a), r(b)),
        Expr::Sub(a, b) => format!("({} - {})", r(a), r(b)),
        Expr::Mul(a, b) => format!("({} * {})", r(a), r(b)),
        Expr::Div(a, b) => format!("({} / {})", r(a), r(b)),
        Expr::Pow(a, p) => {
            // The interpreter's rule: integer exponents up to 64 in magnitude are `powi`,
            // `x^0` is 1 for every x.
            if p.fract() == 0.0 && p.abs() <= 64.0 {
                if *p == 0.0 {
                    "1.0".to_string()
                } else {
                    format!("{name}_powi({}, {})", r(a), *p as i32)
                }
            } else {
                format!("pow({}, {})", r(a), number(*p))
            }
        }
        Expr::Call(f, a, deg) => {
            let arg = if *deg && matches!(f, Func::Cos | Func::Sin | Func::Tan) {
                format!("({} * {})", r(a), number(RAD_PER_DEG))
            } else {
                r(a)
            };
            let f = match f {
                Func::Sqrt => "sqrt",
                Func::Cos => "cos",
                Func::Sin => "sin",
                Func::Tan => "tan",
                Func::Exp => "exp",
                Func::Ln => "log",
                Func::Abs => "fabs",
            };
            format!("{f}({arg})")
        }
        Expr::Call2(f, a, b) => {
            let f = match f {
                Func2::Min => "fmin",
                Func2::Max => "fmax",
                Func2::Pow => "pow",
            };
            format!("{f}({}, {})", r(a), r(b))
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{AnyModel, Model, Readings};

    #[test]
    fn the_paper_model_writes_every_term_and_the_box() {
        let m = Model::paper(&Readings::default());
        let l = super::super::lower(&AnyModel::Terms(m.clone())).unwrap();
        let f = generate(&l, "paper").unwrap();
        assert!(f.header.contains("} paper_inputs;") && f.header.contains("paper_eval("));
        let n_terms: usize = m
            .coefficients()
            .as_array()
            .iter()
            .map(|c| c.terms.len())
            .sum();
        assert_eq!(f.source.matches(" += ").count(), n_terms);
        assert!(
            f.source
                .contains("if (!(in->mach >= 5.0 && in->mach <= 7.0)) outside = 1;")
        );
        assert!(!f.source.contains("NaN") && !f.source.contains("inf"));
        assert!(generate(&l, "9bad").is_err());
    }
}
