//! The `--terms` language (INTERFACE.md, `ahv fit`): a comma-separated list of terms, each an
//! expression over named variables, parsed once and compiled so that evaluating a row does no
//! string work.
//!
//! Evaluation: a [`TermList`] compiles its terms twice. [`TermList::eval_into`],
//! [`TermList::dot`] and [`TermList::design_row_major`] run the whole list as one hash-consed
//! expression DAG (crate-private `program` module: a subexpression shared by several terms, e.g.
//! `mach*cos(beta_deg)`, is computed once per row, into a value buffer sized to the list), and
//! [`CompiledTerm`] keeps the per-term stack interpreter ([`TermList::compiled`]), the reference
//! the DAG is tested against bit for bit.
//!
//! Grammar (whitespace is ignored):
//! ```text
//! list    := term ("," term)*
//! term    := sum
//! sum     := ["+" | "-"] product (("+" | "-") product)*
//! product := power (("*" | "/") power)*
//! power   := primary ["^" ["+" | "-"] NUMBER]
//! primary := NUMBER | NAME | FUNC "(" sum ")" | "(" sum ")"
//! FUNC    := "sqrt" | "cos" | "sin" | "tan" | "exp" | "ln" | "abs"
//! NAME    := [A-Za-z_][A-Za-z0-9_]*
//! ```
//! The expressions of `ahv-model/2` files ([`Dialect::Expression`], parsed by
//! [`Term::parse_expression`]) use the same grammar with two additions: `min(a, b)` and
//! `max(a, b)` (two arguments), and a power whose exponent is any primary (`x^y`, `x^(a+b)`,
//! `x^-1`); and one change: `cos`, `sin` and `tan` take their argument in the unit the file's
//! `angles` names, whatever the variables are called.
//! `cos(x)` and `sin(x)` take their argument in **degrees** when it refers to variables whose
//! names end in `_deg` (all of them must then end in `_deg`; variables inside a nested function
//! call do not count), and in radians otherwise; the
//! degree conversion is `x.to_radians()`. Integer exponents use exact repeated multiplication
//! (`powi`), others `powf`.
//!
//! Weak points: no implicit multiplication (`2mach` is an error), one argument per function, and
//! the degree rule is decided by variable names only.

use crate::error::{Error, Result};
pub use crate::expr::{Expr, Func, Func2};
use crate::program::{Program, index_mask};
use std::fmt;

/// Which language a text is parsed in (see the module docs).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Dialect {
    /// The `--terms` language: one-argument functions, constant exponents, trigonometric
    /// arguments in degrees when their variables end in `_deg`.
    Terms,
    /// The `ahv-model/2` expressions: also `min`, `max` and any exponent; trigonometric
    /// arguments in degrees when `trig_degrees` (the file's `"angles": "deg"`), else radians.
    Expression {
        /// Whether `cos`, `sin`, `tan` take degrees.
        trig_degrees: bool,
    },
}

/// One parsed term: its text (as given, trimmed) and its expression.
#[derive(Clone, Debug, PartialEq)]
pub struct Term {
    /// The text as given (trimmed); model files keep it.
    pub text: String,
    /// The parsed expression.
    pub expr: Expr,
}

impl Term {
    /// Parses one term; `index` (1-based) is used in error messages.
    pub fn parse_indexed(text: &str, index: usize) -> Result<Term> {
        Self::parse_in(text, index, Dialect::Terms)
    }

    /// Parses one `ahv-model/2` expression ([`Dialect::Expression`]); errors give the 1-based
    /// character position.
    pub fn parse_expression(text: &str, trig_degrees: bool) -> Result<Term> {
        Self::parse_in(text, 1, Dialect::Expression { trig_degrees })
    }

    /// Parses one term or expression in `dialect`; `index` (1-based) is used in error messages.
    pub fn parse_in(text: &str, index: usize, dialect: Dialect) -> Result<Term> {
        let trimmed = text.trim();
        let mut p = Parser {
            chars: trimmed.chars().collect(),
            pos: 0,
            term: trimmed,
            index,
            depth: 0,
            operations: 0,
            dialect,
        };
        if p.chars.is_empty() {
            return Err(p.error("empty term"));
        }
        let expr = p.sum()?;
        p.skip_ws();
        if p.pos < p.chars.len() {
            return Err(p.error(&format!("unexpected {:?}", p.chars[p.pos])));
        }
        Ok(Term {
            text: trimmed.to_string(),
            expr,
        })
    }

    /// Parses one term.
    pub fn parse(text: &str) -> Result<Term> {
        Term::parse_indexed(text, 1)
    }

    /// The variable names the term uses, in order of first appearance.
    pub fn variables(&self) -> Vec<String> {
        let mut v = Vec::new();
        self.expr.collect_vars(&mut v);
        let mut out: Vec<String> = Vec::new();
        for n in v {
            if !out.iter().any(|o| o == n) {
                out.push(n.to_string());
            }
        }
        out
    }
}

struct Parser<'a> {
    chars: Vec<char>,
    pos: usize,
    term: &'a str,
    index: usize,
    depth: usize,
    operations: usize,
    dialect: Dialect,
}

/// Deepest nesting of parentheses and function calls the parser accepts.
const MAX_NESTING: usize = 32;

/// Most operations (`+ - * / ^`, negations and function calls) in one term of a term list
/// ([`Dialect::Terms`]: `ahv-model/1` files, `ahv fit --terms`).
///
/// A sum or product is a chain as deep as it is long, and the tree is walked recursively
/// (compiling, printing, comparing, cloning, dropping) on whatever thread holds the model, so
/// its length is bounded: 256 operations fit a 512 KiB stack in a debug build (the test
/// `a_term_at_the_limit_fits_a_small_stack`); a term of a term list is a product of a few
/// factors. A longer text is refused with a parse error at the operation past the limit,
/// before any deep tree exists.
pub const MAX_TERM_OPERATIONS: usize = 256;

/// Most operations in one `ahv-model/2` expression ([`Dialect::Expression`]). The model keeps
/// no tree (only the compiled program, which runs without recursion), and
/// [`crate::model2::ExprModel::new`] parses, compiles and drops a long expression on a thread
/// of its own with a [`DEEP_STACK_BYTES`] stack: a sum of 25 000 products fits (the test
/// `a_long_expression_compiles_on_the_deep_stack`, debug build).
pub const MAX_EXPRESSION_OPERATIONS: usize = 50_000;

/// The stack of the thread that compiles long expressions (reserved, touched only as deep as
/// the expression goes).
pub const DEEP_STACK_BYTES: usize = 256 << 20;

impl Parser<'_> {
    fn error(&self, message: &str) -> Error {
        // A long text is quoted by its 80 characters around the position (the position stays
        // the one in the whole text).
        let n = self.chars.len();
        let term = if n <= 120 {
            self.term.to_string()
        } else {
            let (lo, hi) = (self.pos.saturating_sub(40), (self.pos + 40).min(n));
            let mid: String = self.chars[lo..hi].iter().collect();
            format!(
                "{}{mid}{}",
                if lo > 0 { "…" } else { "" },
                if hi < n { "…" } else { "" }
            )
        };
        Error::Parse {
            index: self.index,
            term,
            position: self.pos + 1,
            message: message.to_string(),
        }
    }

    /// Counts one more operation; an error past [`MAX_OPERATIONS`].
    fn grow(&mut self) -> Result<()> {
        self.operations += 1;
        let (max, what) = match self.dialect {
            Dialect::Terms => (MAX_TERM_OPERATIONS, "term"),
            Dialect::Expression { .. } => (MAX_EXPRESSION_OPERATIONS, "expression"),
        };
        if self.operations > max {
            return Err(self.error(&format!(
                "more than {max} operations in one {what} (split it, or use an ahv-table/1 \
                 model for very large models)"
            )));
        }
        Ok(())
    }

    fn skip_ws(&mut self) {
        while self.pos < self.chars.len() && self.chars[self.pos].is_whitespace() {
            self.pos += 1;
        }
    }

    fn peek(&mut self) -> Option<char> {
        self.skip_ws();
        self.chars.get(self.pos).copied()
    }

    fn sum(&mut self) -> Result<Expr> {
        self.depth += 1;
        if self.depth > MAX_NESTING {
            return Err(self.error(&format!("nested deeper than {MAX_NESTING} levels")));
        }
        let r = self.sum_inner();
        self.depth -= 1;
        r
    }

    fn sum_inner(&mut self) -> Result<Expr> {
        let mut lhs = match self.peek() {
            Some('-') => {
                self.pos += 1;
                self.grow()?;
                let p = self.product()?;
                match p {
                    Expr::Num(v) => Expr::Num(-v),
                    other => Expr::Neg(Box::new(other)),
                }
            }
            Some('+') => {
                self.pos += 1;
                self.product()?
            }
            _ => self.product()?,
        };
        loop {
            match self.peek() {
                Some('+') => {
                    self.pos += 1;
                    self.grow()?;
                    let rhs = self.product()?;
                    lhs = Expr::Add(Box::new(lhs), Box::new(rhs));
                }
                Some('-') => {
                    self.pos += 1;
                    self.grow()?;
                    let rhs = self.product()?;
                    lhs = Expr::Sub(Box::new(lhs), Box::new(rhs));
                }
                _ => return Ok(lhs),
            }
        }
    }

    fn product(&mut self) -> Result<Expr> {
        let mut lhs = self.power()?;
        loop {
            match self.peek() {
                Some('*') => {
                    self.pos += 1;
                    self.grow()?;
                    let rhs = self.power()?;
                    lhs = Expr::Mul(Box::new(lhs), Box::new(rhs));
                }
                Some('/') => {
                    self.pos += 1;
                    self.grow()?;
                    let rhs = self.power()?;
                    lhs = Expr::Div(Box::new(lhs), Box::new(rhs));
                }
                _ => return Ok(lhs),
            }
        }
    }

    fn power(&mut self) -> Result<Expr> {
        let mut base = self.primary()?;
        while self.peek() == Some('^') {
            self.pos += 1;
            self.grow()?;
            if matches!(self.dialect, Dialect::Expression { .. }) {
                base = self.expression_exponent(base)?;
                continue;
            }
            let neg = match self.peek() {
                Some('-') => {
                    self.pos += 1;
                    true
                }
                Some('+') => {
                    self.pos += 1;
                    false
                }
                _ => false,
            };
            self.skip_ws();
            if !matches!(self.chars.get(self.pos), Some(c) if c.is_ascii_digit() || *c == '.') {
                return Err(self.error("expected a number after '^'"));
            }
            let e = self.number()?;
            base = Expr::Pow(Box::new(base), if neg { -e } else { e });
        }
        Ok(base)
    }

    /// The power `base^e` of an expression: a signed number stays a constant exponent (the
    /// term language's `powi`/`powf` rule), anything else is [`Func2::Pow`].
    fn expression_exponent(&mut self, base: Expr) -> Result<Expr> {
        let neg = match self.peek() {
            Some('-') => {
                self.pos += 1;
                true
            }
            Some('+') => {
                self.pos += 1;
                false
            }
            _ => false,
        };
        let e = self.primary()?;
        Ok(match e {
            Expr::Num(v) => Expr::Pow(Box::new(base), if neg { -v } else { v }),
            e => {
                let e = if neg { Expr::Neg(Box::new(e)) } else { e };
                Expr::Call2(Func2::Pow, Box::new(base), Box::new(e))
            }
        })
    }

    fn number(&mut self) -> Result<f64> {
        let start = self.pos;
        let n = self.chars.len();
        let mut i = self.pos;
        while i < n && (self.chars[i].is_ascii_digit() || self.chars[i] == '.') {
            i += 1;
        }
        if i < n && (self.chars[i] == 'e' || self.chars[i] == 'E') {
            let mut j = i + 1;
            if j < n && (self.chars[j] == '+' || self.chars[j] == '-') {
                j += 1;
            }
            if j < n && self.chars[j].is_ascii_digit() {
                while j < n && self.chars[j].is_ascii_digit() {
                    j += 1;
                }
                i = j;
            }
        }
        let text: String = self.chars[start..i].iter().collect();
        match text.parse::<f64>() {
            Ok(v) if v.is_finite() => {
                self.pos = i;
                Ok(v)
            }
            _ => Err(self.error(&format!("{text:?} is not a finite number"))),
        }
    }

    /// `min(a, b)` or `max(a, b)`, the name read and the '(' next.
    fn call2(&mut self, name: &str) -> Result<Expr> {
        self.pos += 1;
        self.grow()?;
        let a = self.sum()?;
        if self.peek() != Some(',') {
            return Err(self.error(&format!(
                "expected ',' between the two arguments of {name}("
            )));
        }
        self.pos += 1;
        let b = self.sum()?;
        if self.peek() != Some(')') {
            return Err(self.error(&format!("expected ')' closing {name}(")));
        }
        self.pos += 1;
        let f = if name == "min" {
            Func2::Min
        } else {
            Func2::Max
        };
        Ok(Expr::Call2(f, Box::new(a), Box::new(b)))
    }

    fn primary(&mut self) -> Result<Expr> {
        match self.peek() {
            None => Err(self.error("expected a variable, number, function or '(' at the end")),
            Some('(') => {
                self.pos += 1;
                let e = self.sum()?;
                if self.peek() != Some(')') {
                    return Err(self.error("expected ')'"));
                }
                self.pos += 1;
                Ok(e)
            }
            Some(c) if c.is_ascii_digit() || c == '.' => Ok(Expr::Num(self.number()?)),
            Some(c) if c.is_ascii_alphabetic() || c == '_' => {
                let start = self.pos;
                while self.pos < self.chars.len()
                    && (self.chars[self.pos].is_ascii_alphanumeric() || self.chars[self.pos] == '_')
                {
                    self.pos += 1;
                }
                let name: String = self.chars[start..self.pos].iter().collect();
                let func = Func::from_name(&name);
                let expression = matches!(self.dialect, Dialect::Expression { .. });
                if expression && (name == "min" || name == "max") && self.peek() == Some('(') {
                    return self.call2(&name);
                }
                match (func, self.peek()) {
                    (Some(func), Some('(')) => {
                        let open = self.pos;
                        self.pos += 1;
                        self.grow()?;
                        let arg = self.sum()?;
                        if self.peek() != Some(')') {
                            return Err(self.error(&format!("expected ')' closing {name}(")));
                        }
                        self.pos += 1;
                        if let Dialect::Expression { trig_degrees } = self.dialect {
                            let deg = func.is_trig() && trig_degrees;
                            return Ok(Expr::Call(func, Box::new(arg), deg));
                        }
                        let mut vars = Vec::new();
                        arg.collect_vars_shallow(&mut vars);
                        let n_deg = vars.iter().filter(|v| v.ends_with("_deg")).count();
                        if func.is_trig() && n_deg > 0 && n_deg < vars.len() {
                            self.pos = open;
                            return Err(self.error(&format!(
                                "{name}() mixes `_deg` and other variables; its argument is in \
                                 degrees only when every variable in it ends in `_deg`"
                            )));
                        }
                        let deg = func.is_trig() && n_deg > 0;
                        Ok(Expr::Call(func, Box::new(arg), deg))
                    }
                    (Some(_), _) => {
                        Err(self.error(&format!("expected '(' after the function {name}")))
                    }
                    (None, Some('(')) => Err(self.error(&format!(
                        "{name:?} is not a function (known: sqrt, cos, sin, tan, exp, ln, abs{}); \
                         use '*' to multiply",
                        if expression { ", min, max" } else { "" }
                    ))),
                    (None, _) => Ok(Expr::Var(name)),
                }
            }
            Some(c) => Err(self.error(&format!(
                "expected a variable, number, function or '(', found {c:?}"
            ))),
        }
    }
}

/// One instruction of the compiled stack program.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Op {
    Const(f64),
    Load(usize),
    Neg,
    Add,
    Sub,
    Mul,
    Div,
    PowI(i32),
    PowF(f64),
    Sqrt,
    Cos,
    Sin,
    CosDeg,
    SinDeg,
    Tan,
    TanDeg,
    Exp,
    Ln,
    Abs,
    Min,
    Max,
    PowE,
}

/// Largest stack depth a compiled term may need (checked at compile time).
const MAX_STACK: usize = 128;

/// A term compiled against a list of variable names: evaluation reads `vars[index]`.
///
/// A stack interpreter, one term at a time: the reference for the whole-list evaluation of
/// [`TermList`], which gives the same bits and is several times faster.
#[derive(Clone, Debug, PartialEq)]
pub struct CompiledTerm {
    ops: Vec<Op>,
}

impl CompiledTerm {
    fn emit(expr: &Expr, names: &[&str], term: &str, ops: &mut Vec<Op>) -> Result<()> {
        match expr {
            Expr::Num(v) => ops.push(Op::Const(*v)),
            Expr::Var(n) => {
                let i =
                    names
                        .iter()
                        .position(|k| k == n)
                        .ok_or_else(|| Error::UnknownVariable {
                            term: term.to_string(),
                            name: n.clone(),
                            known: names.join(", "),
                        })?;
                ops.push(Op::Load(i));
            }
            Expr::Neg(a) => {
                Self::emit(a, names, term, ops)?;
                ops.push(Op::Neg);
            }
            Expr::Add(a, b) | Expr::Sub(a, b) | Expr::Mul(a, b) | Expr::Div(a, b) => {
                Self::emit(a, names, term, ops)?;
                Self::emit(b, names, term, ops)?;
                ops.push(match expr {
                    Expr::Add(..) => Op::Add,
                    Expr::Sub(..) => Op::Sub,
                    Expr::Mul(..) => Op::Mul,
                    _ => Op::Div,
                });
            }
            Expr::Pow(a, e) => {
                Self::emit(a, names, term, ops)?;
                if e.fract() == 0.0 && e.abs() <= 64.0 {
                    ops.push(Op::PowI(*e as i32));
                } else {
                    ops.push(Op::PowF(*e));
                }
            }
            Expr::Call(f, a, deg) => {
                Self::emit(a, names, term, ops)?;
                ops.push(match (f, deg) {
                    (Func::Sqrt, _) => Op::Sqrt,
                    (Func::Cos, false) => Op::Cos,
                    (Func::Cos, true) => Op::CosDeg,
                    (Func::Sin, false) => Op::Sin,
                    (Func::Sin, true) => Op::SinDeg,
                    (Func::Tan, false) => Op::Tan,
                    (Func::Tan, true) => Op::TanDeg,
                    (Func::Exp, _) => Op::Exp,
                    (Func::Ln, _) => Op::Ln,
                    (Func::Abs, _) => Op::Abs,
                });
            }
            Expr::Call2(f, a, b) => {
                Self::emit(a, names, term, ops)?;
                Self::emit(b, names, term, ops)?;
                ops.push(match f {
                    Func2::Min => Op::Min,
                    Func2::Max => Op::Max,
                    Func2::Pow => Op::PowE,
                });
            }
        }
        Ok(())
    }

    /// Compiles `term` against `names` (the order of the values passed to [`Self::eval`]).
    pub fn compile(term: &Term, names: &[&str]) -> Result<CompiledTerm> {
        let mut ops = Vec::new();
        Self::emit(&term.expr, names, &term.text, &mut ops)?;
        let mut depth = 0usize;
        let mut max_depth = 0usize;
        for op in &ops {
            match op {
                Op::Const(_) | Op::Load(_) => depth += 1,
                Op::Add | Op::Sub | Op::Mul | Op::Div | Op::Min | Op::Max | Op::PowE => depth -= 1,
                _ => {}
            }
            max_depth = max_depth.max(depth);
        }
        if max_depth > MAX_STACK {
            return Err(Error::invalid(
                format!("term {:?}", term.text),
                format!("nesting depth {max_depth}"),
                format!("at most {MAX_STACK} pending operands"),
            ));
        }
        Ok(CompiledTerm { ops })
    }

    /// Evaluates the term at one point. `vars` must hold at least as many values as the name list
    /// it was compiled with (a shorter slice reads 0 for the missing ones, never panics).
    #[inline]
    pub fn eval(&self, vars: &[f64]) -> f64 {
        let mut stack = [0.0f64; MAX_STACK];
        let mut sp = 0usize;
        for op in &self.ops {
            match *op {
                Op::Const(v) => {
                    stack[sp] = v;
                    sp += 1;
                }
                Op::Load(i) => {
                    stack[sp] = vars.get(i).copied().unwrap_or(0.0);
                    sp += 1;
                }
                Op::Neg => stack[sp - 1] = -stack[sp - 1],
                Op::Add | Op::Sub | Op::Mul | Op::Div | Op::Min | Op::Max | Op::PowE => {
                    let b = stack[sp - 1];
                    let a = stack[sp - 2];
                    sp -= 1;
                    stack[sp - 1] = match *op {
                        Op::Add => a + b,
                        Op::Sub => a - b,
                        Op::Mul => a * b,
                        Op::Min => a.min(b),
                        Op::Max => a.max(b),
                        Op::PowE => a.powf(b),
                        _ => a / b,
                    };
                }
                Op::PowI(e) => stack[sp - 1] = stack[sp - 1].powi(e),
                Op::PowF(e) => stack[sp - 1] = stack[sp - 1].powf(e),
                Op::Sqrt => stack[sp - 1] = stack[sp - 1].sqrt(),
                Op::Cos => stack[sp - 1] = stack[sp - 1].cos(),
                Op::Sin => stack[sp - 1] = stack[sp - 1].sin(),
                Op::CosDeg => stack[sp - 1] = stack[sp - 1].to_radians().cos(),
                Op::SinDeg => stack[sp - 1] = stack[sp - 1].to_radians().sin(),
                Op::Tan => stack[sp - 1] = stack[sp - 1].tan(),
                Op::TanDeg => stack[sp - 1] = stack[sp - 1].to_radians().tan(),
                Op::Exp => stack[sp - 1] = stack[sp - 1].exp(),
                Op::Ln => stack[sp - 1] = stack[sp - 1].ln(),
                Op::Abs => stack[sp - 1] = stack[sp - 1].abs(),
            }
        }
        stack[0]
    }
}

/// A list of terms, parsed once, compiled against a fixed list of variable names.
#[derive(Clone, Debug, PartialEq)]
pub struct TermList {
    terms: Vec<Term>,
    names: Vec<String>,
    compiled: Vec<CompiledTerm>,
    program: Program,
}

impl TermList {
    /// Parses a comma-separated list (`"1, mach, alpha_deg*mach"`) without binding variables:
    /// the variables are those the terms use, in order of first appearance.
    pub fn parse(text: &str) -> Result<TermList> {
        let terms = Self::parse_terms(text)?;
        let mut names: Vec<String> = Vec::new();
        for t in &terms {
            for v in t.variables() {
                if !names.contains(&v) {
                    names.push(v);
                }
            }
        }
        let refs: Vec<&str> = names.iter().map(String::as_str).collect();
        Self::from_terms(terms, &refs)
    }

    /// Parses a comma-separated list into terms.
    pub fn parse_terms(text: &str) -> Result<Vec<Term>> {
        if text.trim().is_empty() {
            return Err(Error::invalid(
                "terms",
                format!("{text:?}"),
                "at least one term",
            ));
        }
        text.split(',')
            .enumerate()
            .map(|(i, t)| Term::parse_indexed(t, i + 1))
            .collect()
    }

    /// Parses each string as one term and compiles them against `names`.
    pub fn from_strings<S: AsRef<str>>(terms: &[S], names: &[&str]) -> Result<TermList> {
        if terms.is_empty() {
            return Err(Error::invalid("terms", "[]", "at least one term"));
        }
        let terms = terms
            .iter()
            .enumerate()
            .map(|(i, t)| Term::parse_indexed(t.as_ref(), i + 1))
            .collect::<Result<Vec<_>>>()?;
        Self::from_terms(terms, names)
    }

    /// Compiles parsed terms against `names`.
    pub fn from_terms(terms: Vec<Term>, names: &[&str]) -> Result<TermList> {
        let compiled = terms
            .iter()
            .map(|t| CompiledTerm::compile(t, names))
            .collect::<Result<Vec<_>>>()?;
        let program = Program::compile(terms.iter().map(|t| &t.expr), names)?;
        Ok(TermList {
            terms,
            names: names.iter().map(|s| s.to_string()).collect(),
            compiled,
            program,
        })
    }

    /// Parses `text` and compiles it against `names`.
    pub fn parse_with(text: &str, names: &[&str]) -> Result<TermList> {
        Self::from_terms(Self::parse_terms(text)?, names)
    }

    /// Number of terms.
    pub fn len(&self) -> usize {
        self.terms.len()
    }

    /// True when there are no terms (never, for a list built by the constructors).
    pub fn is_empty(&self) -> bool {
        self.terms.is_empty()
    }

    /// The parsed terms.
    pub fn terms(&self) -> &[Term] {
        &self.terms
    }

    /// The term texts as given.
    pub fn texts(&self) -> Vec<String> {
        self.terms.iter().map(|t| t.text.clone()).collect()
    }

    /// The variable names the list was compiled against, in evaluation order.
    pub fn names(&self) -> &[String] {
        &self.names
    }

    /// The terms compiled one by one (the reference interpreter: [`CompiledTerm::eval`] gives
    /// the same bits as [`Self::eval_into`], more slowly).
    pub fn compiled(&self) -> &[CompiledTerm] {
        &self.compiled
    }

    /// Evaluates every term at one point (`vars` in the order of [`Self::names`]; a missing
    /// value reads 0) into `out` (as many terms as `out` holds).
    #[inline]
    pub fn eval_into(&self, vars: &[f64], out: &mut [f64]) {
        self.program.with_values(vars, |val| {
            let mask = index_mask(val.len());
            for (o, &s) in out.iter_mut().zip(self.program.slots()) {
                *o = val[s as usize & mask];
            }
        });
    }

    /// `Σ values[k] · term_k(vars)`, summed in term order (from 0, one product at a time).
    #[inline]
    pub fn dot(&self, values: &[f64], vars: &[f64]) -> f64 {
        self.program.with_values(vars, |val| {
            let mask = index_mask(val.len());
            let mut s = 0.0;
            for (v, &k) in values.iter().zip(self.program.slots()) {
                s += v * val[k as usize & mask];
            }
            s
        })
    }

    /// The design matrix, row-major (`rows × len()`), from columns given in the order of
    /// [`Self::names`]. Errors when columns differ in length or a term is not finite on a row.
    pub fn design_row_major(&self, columns: &[&[f64]]) -> Result<(usize, Vec<f64>)> {
        if columns.len() != self.names.len() {
            return Err(Error::invalid(
                "columns",
                columns.len(),
                format!("one column per variable ({})", self.names.join(", ")),
            ));
        }
        let rows = columns.first().map_or(0, |c| c.len());
        for (c, n) in columns.iter().zip(&self.names) {
            if c.len() != rows {
                return Err(Error::invalid(
                    format!("column {n:?} length"),
                    c.len(),
                    format!("the same length as the others ({rows})"),
                ));
            }
        }
        let k = self.len();
        let mut out = vec![0.0; rows * k];
        let mut vars = vec![0.0; self.names.len()];
        let mut values = vec![0.0; self.program.len()];
        for r in 0..rows {
            for (v, c) in vars.iter_mut().zip(columns) {
                *v = c[r];
            }
            let row = &mut out[r * k..(r + 1) * k];
            self.program.run(&vars, &mut values);
            for (o, &s) in row.iter_mut().zip(self.program.slots()) {
                *o = values[s as usize];
            }
            if let Some(j) = row.iter().position(|x| !x.is_finite()) {
                return Err(Error::invalid(
                    format!("term {:?} on row {}", self.terms[j].text, r + 1),
                    row[j],
                    "a finite value (check the column values and the term's domain)",
                ));
            }
        }
        Ok((rows, out))
    }
}

impl fmt::Display for TermList {
    /// The canonical text of the list (`", "`-separated canonical terms).
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        for (i, t) in self.terms.iter().enumerate() {
            if i > 0 {
                f.write_str(", ")?;
            }
            write!(f, "{}", t.expr)?;
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::program::tests::canon;
    use approx::assert_relative_eq;
    use proptest::prelude::*;

    fn eval1(text: &str, names: &[&str], vars: &[f64]) -> f64 {
        let l = TermList::parse_with(text, names).unwrap();
        let mut out = vec![0.0; l.len()];
        l.eval_into(vars, &mut out);
        out[0]
    }

    #[test]
    fn evaluates_the_grammar() {
        let n = ["mach", "alpha_deg", "beta_deg", "de1_deg", "de2_deg"];
        let v = [6.0, 4.0, 3.0, 5.0, -2.0];
        // Exact arithmetic: tolerance 1 ulp-level (1e-15 relative).
        assert_eq!(eval1("1", &n, &v), 1.0);
        assert_eq!(eval1("alpha_deg*mach", &n, &v), 24.0);
        assert_eq!(eval1("mach^2", &n, &v), 36.0);
        assert_eq!(eval1("(de1_deg+de2_deg)", &n, &v), 3.0);
        assert_eq!(eval1("(de1_deg^2-de2_deg^2)", &n, &v), 21.0);
        assert_eq!(eval1("-mach*2", &n, &v), -12.0);
        assert_eq!(eval1("mach/2 - 1", &n, &v), 2.0);
        assert_eq!(eval1("mach^-1", &n, &v), 1.0 / 6.0);
        assert_eq!(eval1("2e-1*mach", &n, &v), 0.2 * 6.0);
        // Degrees for `_deg` arguments; the reference is the same closed form.
        assert_relative_eq!(
            eval1("cos(beta_deg)", &n, &v),
            3.0f64.to_radians().cos(),
            max_relative = 1e-15
        );
        assert_relative_eq!(
            eval1("sin(mach)", &n, &v),
            6.0f64.sin(),
            max_relative = 1e-15
        );
        assert_relative_eq!(
            eval1("sqrt(mach*cos(beta_deg))", &n, &v),
            (6.0 * 3.0f64.to_radians().cos()).sqrt(),
            max_relative = 1e-15
        );
        assert_relative_eq!(
            eval1("mach^0.5", &n, &v),
            6.0f64.sqrt(),
            max_relative = 1e-15
        );
    }

    #[test]
    fn round_trips_through_display() {
        for text in [
            "1, mach, alpha_deg, alpha_deg*mach, mach^2",
            "(de1_deg+de2_deg), (de1_deg^2-de2_deg^2), -mach*(a-b)",
            "phi*(mach*cos(beta_deg))^2, sqrt(mach*cos(beta_deg)), a-(b-c), a/(b*c), -(a+b)",
            "2^-1, x^2^3, -3.5e-7*x, (x)^0.25, sin(a_deg-b_deg)",
        ] {
            let a = TermList::parse(text).unwrap();
            let printed = a.to_string();
            let b = TermList::parse(&printed).unwrap();
            let ea: Vec<&Expr> = a.terms().iter().map(|t| &t.expr).collect();
            let eb: Vec<&Expr> = b.terms().iter().map(|t| &t.expr).collect();
            assert_eq!(ea, eb, "{text} -> {printed}");
        }
    }

    #[test]
    fn errors_name_term_and_position() {
        let e = TermList::parse("1, mach*, alpha_deg").unwrap_err();
        let msg = e.to_string();
        assert!(msg.contains("term 2") && msg.contains("\"mach*\""), "{msg}");
        assert!(
            matches!(
                e,
                Error::Parse {
                    index: 2,
                    position: 6,
                    ..
                }
            ),
            "{e:?}"
        );

        let e = TermList::parse("mach, (alpha_deg+1").unwrap_err();
        assert!(matches!(e, Error::Parse { index: 2, .. }), "{e:?}");
        assert!(e.to_string().contains("expected ')'"));

        let e = TermList::parse("log(mach)").unwrap_err();
        assert!(e.to_string().contains("not a function"), "{e}");
        let e = TermList::parse("mach,,alpha_deg").unwrap_err();
        assert!(e.to_string().contains("empty term"), "{e}");
        let e = TermList::parse("cos(mach*alpha_deg)").unwrap_err();
        assert!(e.to_string().contains("mixes"), "{e}");
        let e = TermList::parse("mach^x").unwrap_err();
        assert!(e.to_string().contains("after '^'"), "{e}");
        let e = TermList::parse("mach $").unwrap_err();
        assert!(matches!(e, Error::Parse { position: 6, .. }), "{e:?}");

        let e = TermList::parse_with("mach*speed", &["mach"]).unwrap_err();
        assert!(
            matches!(&e, Error::UnknownVariable { name, .. } if name == "speed"),
            "{e:?}"
        );
        assert!(TermList::parse("").is_err());
    }

    /// A sum of `n` products: `n` + `n − 1` operations, a chain `n` deep.
    fn long_sum(n: usize) -> String {
        vec!["0.5*alpha"; n].join(" + ")
    }

    #[test]
    fn a_term_at_the_limit_fits_a_small_stack() {
        // At the limit: parse, compile (both compilers), print, compare, clone, drop, in a
        // thread of a quarter of rayon's and std's default 2 MiB stack.
        let text = long_sum(MAX_TERM_OPERATIONS / 2) + " + 1";
        let t = std::thread::Builder::new()
            .stack_size(512 * 1024)
            .spawn(move || {
                let t = Term::parse_in(&text, 1, Dialect::Terms).unwrap();
                let c = CompiledTerm::compile(&t, &["alpha"]).unwrap();
                let p = Program::compile([&t.expr], &["alpha"]).unwrap();
                let v = p.with_values(&[2.0], |v| v[p.slots()[0] as usize]);
                assert_eq!(v, c.eval(&[2.0]));
                assert_eq!(v, (MAX_TERM_OPERATIONS / 2) as f64 + 1.0);
                let back = Term::parse_in(&t.expr.to_string(), 1, Dialect::Terms).unwrap();
                assert_eq!(back.expr, t.expr.clone());
                assert!(!format!("{:?}", t.expr).is_empty());
                assert_eq!(t.variables(), vec!["alpha".to_string()]);
                let list = TermList::from_terms(vec![t, back], &["alpha"]).unwrap();
                drop(list.clone());
            })
            .unwrap()
            .join();
        assert!(t.is_ok(), "the limit does not fit a 512 KiB stack");
    }

    #[test]
    fn past_the_operation_limits_is_a_parse_error_with_a_short_quote() {
        // 100 000 terms: refused at the operation past the limit, before a deep tree exists.
        for text in [long_sum(100_000), vec!["x"; 50_002].join("*")] {
            let e = Term::parse_expression(&text, false)
                .unwrap_err()
                .to_string();
            assert!(
                e.contains("more than 50000 operations in one expression"),
                "{}",
                &e[..200]
            );
            assert!(e.len() < 400, "{} characters", e.len());
        }
        let e = TermList::parse(&long_sum(200)).unwrap_err().to_string();
        assert!(e.contains("more than 256 operations in one term"), "{e}");
        assert!(TermList::parse(&long_sum(128)).is_ok());
    }

    #[test]
    fn design_rejects_non_finite() {
        let l = TermList::parse_with("1, sqrt(x)", &["x"]).unwrap();
        let x = [1.0, 4.0, -1.0];
        let e = l.design_row_major(&[&x]).unwrap_err();
        assert!(e.to_string().contains("row 3"), "{e}");
        let (rows, d) = l.design_row_major(&[&x[..2]]).unwrap();
        assert_eq!(rows, 2);
        assert_eq!(d, vec![1.0, 1.0, 1.0, 2.0]);
    }

    proptest! {
        #[test]
        fn never_panics(s in "\\PC{0,40}") {
            if let Ok(l) = TermList::parse(&s) {
                let vars = vec![1.5; l.names().len()];
                let mut out = vec![0.0; l.len()];
                l.eval_into(&vars, &mut out);
                // Printing and re-parsing a parsed list gives the same expressions.
                let again = TermList::parse(&l.to_string()).unwrap();
                prop_assert_eq!(again.len(), l.len());
            }
        }

        #[test]
        fn never_panics_on_term_alphabet(s in "[a-z_0-9()+*/^, .eE-]{0,40}") {
            if let Ok(l) = TermList::parse(&s) {
                let vars = vec![0.5; l.names().len()];
                let mut out = vec![0.0; l.len()];
                l.eval_into(&vars, &mut out);
                let again = TermList::parse(&l.to_string()).unwrap();
                let ea: Vec<&Expr> = l.terms().iter().map(|t| &t.expr).collect();
                let eb: Vec<&Expr> = again.terms().iter().map(|t| &t.expr).collect();
                prop_assert_eq!(ea, eb);
            }
        }
    }

    #[test]
    fn constants_fold_and_nodes_are_shared() {
        let l = TermList::parse_with(
            "2^-1*x, x^2, x^3*x^2, (x+1)*(x+1), sqrt(4)+x, cos(x_deg), cos(x_deg)^2",
            &["x", "x_deg"],
        )
        .unwrap();
        let p = Program::compile(l.terms().iter().map(|t| &t.expr), &["x", "x_deg"]).unwrap();
        // 0.5*x, x^2 (shared with x^3), x^3, x^3*x^2, x+1, (x+1)*(x+1), 2+x, cos, cos^2.
        assert_eq!(p.n_nodes(), 9, "{p:?}");
        assert_eq!(p.consts(), [2.0, 0.5, 1.0, 4.0]);
        let vars = [1.7, 33.0];
        let mut out = [0.0; 7];
        l.eval_into(&vars, &mut out);
        for (o, t) in out.iter().zip(l.compiled()) {
            assert_eq!(canon(*o), canon(t.eval(&vars)));
        }
    }

    proptest! {
        /// Any term list over the term alphabet: `eval_into` and `dot` of the DAG give the
        /// interpreter's bits (shorter `vars` included: missing values read 0).
        #[test]
        fn term_lists_match_the_interpreter(
            s in "[a-z_0-9()+*/^, .E-]{0,60}",
            a in -20.0f64..20.0,
            b in -20.0f64..20.0,
            w in -3.0f64..3.0,
        ) {
            if let Ok(l) = TermList::parse(&s) {
                let all = [a, b, 0.5 * a - b, 3.0, -a * b, 1e-3 * b];
                let vars: Vec<f64> = (0..l.names().len()).map(|k| all[k % all.len()]).collect();
                for v in [&vars[..], &vars[..vars.len().saturating_sub(1)]] {
                    let mut out = vec![0.0; l.len()];
                    l.eval_into(v, &mut out);
                    let mut s = 0.0;
                    let values: Vec<f64> = (0..l.len()).map(|k| w + k as f64).collect();
                    for ((o, t), c) in out.iter().zip(l.compiled()).zip(&values) {
                        let r = t.eval(v);
                        prop_assert_eq!(canon(*o), canon(r));
                        s += c * r;
                    }
                    prop_assert_eq!(canon(l.dot(&values, v)), canon(s));
                }
            }
        }
    }
}
