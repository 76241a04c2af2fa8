//! The expression tree of the term language and of `ahv-model/2` expressions ([`Expr`], with
//! its functions [`Func`] and [`Func2`]) and its canonical text: what the parser of
//! `terms` produces and what the expression DAG (the crate-private `program` module)
//! compiles. A leaf module (it imports nothing of the crate), so that the parser and the DAG
//! can both name the tree without an import circle; `terms` re-exports it under its old paths.

use std::fmt;

/// A function of the term language.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Func {
    /// Square root.
    Sqrt,
    /// Cosine (degrees for `_deg` arguments).
    Cos,
    /// Sine (degrees for `_deg` arguments).
    Sin,
    /// Tangent (degrees for `_deg` arguments).
    Tan,
    /// Exponential eˣ.
    Exp,
    /// Natural logarithm.
    Ln,
    /// Absolute value.
    Abs,
}

impl Func {
    fn name(self) -> &'static str {
        match self {
            Func::Sqrt => "sqrt",
            Func::Cos => "cos",
            Func::Sin => "sin",
            Func::Tan => "tan",
            Func::Exp => "exp",
            Func::Ln => "ln",
            Func::Abs => "abs",
        }
    }

    pub(crate) fn from_name(name: &str) -> Option<Func> {
        Some(match name {
            "sqrt" => Func::Sqrt,
            "cos" => Func::Cos,
            "sin" => Func::Sin,
            "tan" => Func::Tan,
            "exp" => Func::Exp,
            "ln" => Func::Ln,
            "abs" => Func::Abs,
            _ => return None,
        })
    }

    /// Whether the function takes an angle (and so a degree argument when the rule says so).
    pub(crate) fn is_trig(self) -> bool {
        matches!(self, Func::Cos | Func::Sin | Func::Tan)
    }
}

/// A function of two arguments (the `ahv-model/2` expressions only, plus `x^y`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Func2 {
    /// The smaller argument (`f64::min`: a NaN argument yields the other).
    Min,
    /// The larger argument (`f64::max`).
    Max,
    /// `a^b` for a non-constant exponent (`f64::powf`).
    Pow,
}

/// The parsed form of one term (variables still by name).
#[derive(Clone, Debug, PartialEq)]
pub enum Expr {
    /// A number.
    Num(f64),
    /// A variable by name.
    Var(String),
    /// Negation.
    Neg(Box<Expr>),
    /// Sum of two expressions.
    Add(Box<Expr>, Box<Expr>),
    /// Difference of two expressions.
    Sub(Box<Expr>, Box<Expr>),
    /// Product.
    Mul(Box<Expr>, Box<Expr>),
    /// Quotient.
    Div(Box<Expr>, Box<Expr>),
    /// Power with a constant exponent.
    Pow(Box<Expr>, f64),
    /// A function; `deg` is true when the argument is in degrees.
    Call(Func, Box<Expr>, bool),
    /// A function of two arguments.
    Call2(Func2, Box<Expr>, Box<Expr>),
}

impl Expr {
    pub(crate) fn collect_vars<'a>(&'a self, out: &mut Vec<&'a str>) {
        match self {
            Expr::Num(_) => {}
            Expr::Var(n) => out.push(n),
            Expr::Neg(a) | Expr::Pow(a, _) | Expr::Call(_, a, _) => a.collect_vars(out),
            Expr::Add(a, b)
            | Expr::Sub(a, b)
            | Expr::Mul(a, b)
            | Expr::Div(a, b)
            | Expr::Call2(_, a, b) => {
                a.collect_vars(out);
                b.collect_vars(out);
            }
        }
    }

    /// Variables outside nested function calls (a function's result has no unit).
    pub(crate) fn collect_vars_shallow<'a>(&'a self, out: &mut Vec<&'a str>) {
        match self {
            Expr::Num(_) | Expr::Call(..) | Expr::Call2(..) => {}
            Expr::Var(n) => out.push(n),
            Expr::Neg(a) | Expr::Pow(a, _) => a.collect_vars_shallow(out),
            Expr::Add(a, b) | Expr::Sub(a, b) | Expr::Mul(a, b) | Expr::Div(a, b) => {
                a.collect_vars_shallow(out);
                b.collect_vars_shallow(out);
            }
        }
    }

    /// Precedence for printing: 1 sum, 2 product, 3 power/unary, 4 atom.
    fn prec(&self) -> u8 {
        match self {
            Expr::Add(..) | Expr::Sub(..) | Expr::Neg(_) => 1,
            Expr::Mul(..) | Expr::Div(..) => 2,
            Expr::Pow(..) | Expr::Call2(Func2::Pow, ..) => 3,
            Expr::Num(v) if *v < 0.0 => 1,
            _ => 4,
        }
    }

    fn fmt_in(&self, f: &mut fmt::Formatter<'_>, min_prec: u8) -> fmt::Result {
        let paren = self.prec() < min_prec;
        if paren {
            f.write_str("(")?;
        }
        match self {
            Expr::Num(v) => write!(f, "{v}")?,
            Expr::Var(n) => f.write_str(n)?,
            Expr::Neg(a) => {
                f.write_str("-")?;
                a.fmt_in(f, 2)?;
            }
            Expr::Add(a, b) => {
                a.fmt_in(f, 1)?;
                f.write_str("+")?;
                b.fmt_in(f, 2)?;
            }
            Expr::Sub(a, b) => {
                a.fmt_in(f, 1)?;
                f.write_str("-")?;
                b.fmt_in(f, 2)?;
            }
            Expr::Mul(a, b) => {
                a.fmt_in(f, 2)?;
                f.write_str("*")?;
                b.fmt_in(f, 3)?;
            }
            Expr::Div(a, b) => {
                a.fmt_in(f, 2)?;
                f.write_str("/")?;
                b.fmt_in(f, 3)?;
            }
            Expr::Pow(a, e) => {
                a.fmt_in(f, 4)?;
                write!(f, "^{e}")?;
            }
            Expr::Call(func, a, _) => {
                write!(f, "{}(", func.name())?;
                a.fmt_in(f, 0)?;
                f.write_str(")")?;
            }
            Expr::Call2(Func2::Pow, a, b) => {
                a.fmt_in(f, 4)?;
                f.write_str("^(")?;
                b.fmt_in(f, 0)?;
                f.write_str(")")?;
            }
            Expr::Call2(func, a, b) => {
                f.write_str(if *func == Func2::Min { "min(" } else { "max(" })?;
                a.fmt_in(f, 0)?;
                f.write_str(", ")?;
                b.fmt_in(f, 0)?;
                f.write_str(")")?;
            }
        }
        if paren {
            f.write_str(")")?;
        }
        Ok(())
    }
}

impl fmt::Display for Expr {
    /// Canonical text: parses back to the same expression.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        self.fmt_in(f, 0)
    }
}
