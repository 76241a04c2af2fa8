//! Whole-list evaluation: any number of terms compiled into one expression DAG.
//!
//! [`Program::compile`] walks the parsed terms ([`Expr`]) once and hash-conses every subtree
//! (common subexpression elimination: a node is keyed on its operation, its operand node ids and
//! its constant parameter, with `f64` constants keyed by their bits), so that a subexpression that
//! recurs across terms, e.g. `cos(beta_deg)`, `mach*cos(beta_deg)`, `alpha_deg^2` or
//! `de1_deg+de2_deg`, is computed once per evaluation. The nodes live in one value buffer:
//!
//! ```text
//! [ variables (one slot per name) | constants | computed nodes, in topological order ]
//! ```
//!
//! [`Program::run`] copies the variables and constants in and evaluates each computed node once,
//! in order; a term is then just the slot of its root node ([`Program::slots`]). The nodes are
//! ordered ([`schedule`]) into runs of one kind (products, sums, differences, quotients, the
//! rest), and each run of arithmetic is one loop over operand pairs with no dispatch per node.
//! The rest (`cos`, `sqrt`, …) go first in each round of the schedule: they are the
//! long-latency nodes, and what depends on them (`mach*cos(beta_deg)` and its products) is the
//! critical path of an evaluation, so the independent products run while they complete.
//!
//! A **small** program, of at most [`SMALL_SLOTS`] = 256 slots (the paper model and the fitted
//! ones are about 45), keeps its operand slots as bytes and runs in a `[f64; 256]` buffer
//! ([`Program::with_small_values`]): a byte index needs no bounds check and no mask, and the
//! product runs take two nodes per loop iteration. A bigger program keeps `u32` slots and runs
//! into a per-thread scratch array of 512 slots (a power of two, so that masked indices, see
//! [`index_mask`], need no bounds checks). Either buffer is this thread's scratch array, reused
//! and never zeroed: every slot a program reads it has written first. Only a nested call or a
//! program of more than 512 slots takes a fresh buffer (on the stack; on the heap past 512).
//!
//! **Bit-identical to the term interpreter** ([`crate::terms::CompiledTerm::eval`]): every node
//! performs exactly the floating-point operation the interpreter performs, on the same operands
//! in the same order (no reassociation, no commutation of operands, no contraction into fused
//! multiply-adds), and IEEE operations are deterministic, so sharing a node cannot change a value.
//! (A NaN result is a NaN either way, but its sign and payload are not pinned down: Rust leaves
//! them unspecified, and the compiler may swap the operands of a product of two NaNs.)
//! Two rewrites keep this property and are checked by tests against the interpreter:
//! - An integer power `x^n`, 2 ≤ |n| ≤ 64, becomes the multiplications of binary exponentiation,
//!   in the order `powi` performs them (`r = x^(2^i)` at the lowest set bit, then
//!   `r = r * x^(2^j)` for each higher set bit `j`, the squares `x^(2^j)` by repeated squaring,
//!   then `1/r` for n < 0), which is how `powi` is implemented (compiler-builtins' `__powidf2`,
//!   and LLVM's expansion for a constant exponent). The squares are shared nodes: `alpha_deg^2`
//!   and `alpha_deg^3` cost two multiplications together. `x^0` is the constant 1 (as `powi`
//!   returns for every `x`); `x^1` and `x^-1` stay `powi` calls.
//! - A node whose operands are all constants is folded into a constant at compile time, by the
//!   same operation.

use crate::error::{Error, Result};
use crate::expr::{Expr, Func, Func2};
use std::cell::RefCell;
use std::collections::HashMap;

/// One computed node: the operation and its operand slots.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Node {
    Neg(u32),
    Add(u32, u32),
    Sub(u32, u32),
    Mul(u32, u32),
    Div(u32, u32),
    PowI(u32, i32),
    PowF(u32, f64),
    Sqrt(u32),
    Cos(u32),
    Sin(u32),
    CosDeg(u32),
    SinDeg(u32),
    Tan(u32),
    TanDeg(u32),
    Exp(u32),
    Ln(u32),
    Abs(u32),
    Min(u32, u32),
    Max(u32, u32),
    PowE(u32, u32),
}

impl Node {
    /// The value of the node, operands read through `v` (the interpreter's operations exactly).
    #[inline(always)]
    fn apply(self, v: impl Fn(u32) -> f64) -> f64 {
        match self {
            Node::Neg(a) => -v(a),
            Node::Add(a, b) => v(a) + v(b),
            Node::Sub(a, b) => v(a) - v(b),
            Node::Mul(a, b) => v(a) * v(b),
            Node::Div(a, b) => v(a) / v(b),
            Node::PowI(a, e) => v(a).powi(e),
            Node::PowF(a, e) => v(a).powf(e),
            Node::Sqrt(a) => v(a).sqrt(),
            Node::Cos(a) => v(a).cos(),
            Node::Sin(a) => v(a).sin(),
            Node::CosDeg(a) => v(a).to_radians().cos(),
            Node::SinDeg(a) => v(a).to_radians().sin(),
            Node::Tan(a) => v(a).tan(),
            Node::TanDeg(a) => v(a).to_radians().tan(),
            Node::Exp(a) => v(a).exp(),
            Node::Ln(a) => v(a).ln(),
            Node::Abs(a) => v(a).abs(),
            Node::Min(a, b) => v(a).min(v(b)),
            Node::Max(a, b) => v(a).max(v(b)),
            Node::PowE(a, b) => v(a).powf(v(b)),
        }
    }

    /// The same node with every operand passed through `f`.
    fn map(self, f: impl Fn(u32) -> u32) -> Node {
        match self {
            Node::Neg(a) => Node::Neg(f(a)),
            Node::Add(a, b) => Node::Add(f(a), f(b)),
            Node::Sub(a, b) => Node::Sub(f(a), f(b)),
            Node::Mul(a, b) => Node::Mul(f(a), f(b)),
            Node::Div(a, b) => Node::Div(f(a), f(b)),
            Node::PowI(a, e) => Node::PowI(f(a), e),
            Node::PowF(a, e) => Node::PowF(f(a), e),
            Node::Sqrt(a) => Node::Sqrt(f(a)),
            Node::Cos(a) => Node::Cos(f(a)),
            Node::Sin(a) => Node::Sin(f(a)),
            Node::CosDeg(a) => Node::CosDeg(f(a)),
            Node::SinDeg(a) => Node::SinDeg(f(a)),
            Node::Tan(a) => Node::Tan(f(a)),
            Node::TanDeg(a) => Node::TanDeg(f(a)),
            Node::Exp(a) => Node::Exp(f(a)),
            Node::Ln(a) => Node::Ln(f(a)),
            Node::Abs(a) => Node::Abs(f(a)),
            Node::Min(a, b) => Node::Min(f(a), f(b)),
            Node::Max(a, b) => Node::Max(f(a), f(b)),
            Node::PowE(a, b) => Node::PowE(f(a), f(b)),
        }
    }

    /// The operands (one or two).
    fn operands(self) -> (u32, Option<u32>) {
        match self {
            Node::Add(a, b)
            | Node::Sub(a, b)
            | Node::Mul(a, b)
            | Node::Div(a, b)
            | Node::Min(a, b)
            | Node::Max(a, b)
            | Node::PowE(a, b) => (a, Some(b)),
            Node::Tan(a) | Node::TanDeg(a) | Node::Exp(a) | Node::Ln(a) | Node::Abs(a) => (a, None),
            Node::Neg(a)
            | Node::PowI(a, _)
            | Node::PowF(a, _)
            | Node::Sqrt(a)
            | Node::Cos(a)
            | Node::Sin(a)
            | Node::CosDeg(a)
            | Node::SinDeg(a) => (a, None),
        }
    }

    /// The hash-consing key: operation tag, operands, and the parameter's bits.
    fn key(self) -> (u8, u32, u64) {
        match self {
            Node::Neg(a) => (0, a, 0),
            Node::Add(a, b) => (1, a, u64::from(b)),
            Node::Sub(a, b) => (2, a, u64::from(b)),
            Node::Mul(a, b) => (3, a, u64::from(b)),
            Node::Div(a, b) => (4, a, u64::from(b)),
            // The exponent's two's-complement bits, zero-extended: distinct for distinct `e`.
            Node::PowI(a, e) => (5, a, u64::from(e as u32)),
            Node::PowF(a, e) => (6, a, e.to_bits()),
            Node::Sqrt(a) => (7, a, 0),
            Node::Cos(a) => (8, a, 0),
            Node::Sin(a) => (9, a, 0),
            Node::CosDeg(a) => (10, a, 0),
            Node::SinDeg(a) => (11, a, 0),
            Node::Tan(a) => (12, a, 0),
            Node::TanDeg(a) => (13, a, 0),
            Node::Exp(a) => (14, a, 0),
            Node::Ln(a) => (15, a, 0),
            Node::Abs(a) => (16, a, 0),
            Node::Min(a, b) => (17, a, u64::from(b)),
            Node::Max(a, b) => (18, a, u64::from(b)),
            Node::PowE(a, b) => (19, a, u64::from(b)),
        }
    }
}

/// What a builder id stands for.
#[derive(Clone, Copy)]
enum Entry {
    Var(u32),
    Const(f64),
    Node(Node),
}

/// Hash-consing builder over builder ids (creation order, which is topological).
struct Builder<'a> {
    names: &'a [&'a str],
    entries: Vec<Entry>,
    vars: HashMap<u32, u32>,
    consts: HashMap<u64, u32>,
    nodes: HashMap<(u8, u32, u64), u32>,
}

impl Builder<'_> {
    fn push(&mut self, e: Entry) -> u32 {
        // Builder ids fit u32 (checked in `Program::compile`: far more would not fit in memory).
        let id = self.entries.len() as u32;
        self.entries.push(e);
        id
    }

    fn var(&mut self, i: u32) -> u32 {
        if let Some(&id) = self.vars.get(&i) {
            return id;
        }
        let id = self.push(Entry::Var(i));
        self.vars.insert(i, id);
        id
    }

    fn constant(&mut self, v: f64) -> u32 {
        if let Some(&id) = self.consts.get(&v.to_bits()) {
            return id;
        }
        let id = self.push(Entry::Const(v));
        self.consts.insert(v.to_bits(), id);
        id
    }

    fn const_value(&self, id: u32) -> Option<f64> {
        match self.entries[id as usize] {
            Entry::Const(v) => Some(v),
            _ => None,
        }
    }

    /// The id of `node` (operands are builder ids): folded when every operand is a constant,
    /// an existing id when the same node was built before.
    fn node(&mut self, node: Node) -> u32 {
        let (a, b) = node.operands();
        let all_const =
            self.const_value(a).is_some() && b.is_none_or(|b| self.const_value(b).is_some());
        if all_const {
            let v = node.apply(|i| self.const_value(i).unwrap_or(0.0));
            return self.constant(v);
        }
        let key = node.key();
        if let Some(&id) = self.nodes.get(&key) {
            return id;
        }
        let id = self.push(Entry::Node(node));
        self.nodes.insert(key, id);
        id
    }

    /// `x^e` for an integer `e`, |e| ≤ 64: the operations of `powi` (see the module docs).
    fn powi(&mut self, x: u32, e: i32) -> u32 {
        let n = e.unsigned_abs();
        if n == 0 {
            return self.constant(1.0);
        }
        if n == 1 {
            return self.node(Node::PowI(x, e));
        }
        let mut r: Option<u32> = None;
        let mut square = x;
        let mut bits = n;
        loop {
            if bits & 1 != 0 {
                r = Some(match r {
                    None => square,
                    Some(r) => self.node(Node::Mul(r, square)),
                });
            }
            bits >>= 1;
            if bits == 0 {
                break;
            }
            square = self.node(Node::Mul(square, square));
        }
        // `n ≥ 1`, so the lowest set bit assigned `r`.
        let r = r.unwrap_or(x);
        if e < 0 {
            let one = self.constant(1.0);
            self.node(Node::Div(one, r))
        } else {
            r
        }
    }

    /// The id of `e`, a subexpression of the term `root` (named in errors).
    fn expr(&mut self, e: &Expr, root: &Expr) -> Result<u32> {
        Ok(match e {
            Expr::Num(v) => self.constant(*v),
            Expr::Var(n) => {
                let i = self.names.iter().position(|k| k == n).ok_or_else(|| {
                    Error::UnknownVariable {
                        term: root.to_string(),
                        name: n.clone(),
                        known: self.names.join(", "),
                    }
                })?;
                self.var(i as u32)
            }
            Expr::Neg(a) => {
                let a = self.expr(a, root)?;
                self.node(Node::Neg(a))
            }
            Expr::Add(a, b) | Expr::Sub(a, b) | Expr::Mul(a, b) | Expr::Div(a, b) => {
                let (a, b) = (self.expr(a, root)?, self.expr(b, root)?);
                self.node(match e {
                    Expr::Add(..) => Node::Add(a, b),
                    Expr::Sub(..) => Node::Sub(a, b),
                    Expr::Mul(..) => Node::Mul(a, b),
                    _ => Node::Div(a, b),
                })
            }
            Expr::Pow(a, p) => {
                let a = self.expr(a, root)?;
                // The interpreter's rule: integer exponents up to 64 in magnitude use `powi`.
                if p.fract() == 0.0 && p.abs() <= 64.0 {
                    self.powi(a, *p as i32)
                } else {
                    self.node(Node::PowF(a, *p))
                }
            }
            Expr::Call(f, a, deg) => {
                let a = self.expr(a, root)?;
                self.node(match (f, deg) {
                    (Func::Sqrt, _) => Node::Sqrt(a),
                    (Func::Cos, false) => Node::Cos(a),
                    (Func::Cos, true) => Node::CosDeg(a),
                    (Func::Sin, false) => Node::Sin(a),
                    (Func::Sin, true) => Node::SinDeg(a),
                    (Func::Tan, false) => Node::Tan(a),
                    (Func::Tan, true) => Node::TanDeg(a),
                    (Func::Exp, _) => Node::Exp(a),
                    (Func::Ln, _) => Node::Ln(a),
                    (Func::Abs, _) => Node::Abs(a),
                })
            }
            Expr::Call2(f, a, b) => {
                let (a, b) = (self.expr(a, root)?, self.expr(b, root)?);
                self.node(match f {
                    Func2::Min => Node::Min(a, b),
                    Func2::Max => Node::Max(a, b),
                    Func2::Pow => Node::PowE(a, b),
                })
            }
        })
    }
}

/// How a run of nodes is evaluated: one loop of one arithmetic operation, or node by node.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Kind {
    Mul,
    Add,
    Sub,
    Div,
    Other,
}

impl Node {
    fn kind(self) -> Kind {
        match self {
            Node::Mul(..) => Kind::Mul,
            Node::Add(..) => Kind::Add,
            Node::Sub(..) => Kind::Sub,
            Node::Div(..) => Kind::Div,
            _ => Kind::Other,
        }
    }
}

/// Consecutive nodes of one kind, evaluated in order by one loop.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Run {
    kind: Kind,
    /// One past the run's last node (its first is the previous run's end).
    end: u32,
}

/// `len - 1` for a power-of-two `len`, else `usize::MAX`: `slot & index_mask(values.len())` is
/// `slot` for every slot of a program whose values are `values` (from [`Program::with_values`]),
/// and lets the compiler drop the bounds check when the length is a constant power of two.
#[inline(always)]
pub(crate) fn index_mask(len: usize) -> usize {
    if len.is_power_of_two() {
        len - 1
    } else {
        usize::MAX
    }
}

/// The nodes of `entries` (builder id and node) in evaluation order: a topological order that
/// makes long runs of one kind. In rounds, for each kind in turn (the rest first: the
/// long-latency calls, see the module docs; then products, sums, differences, quotients), it
/// takes every node of that kind whose operands are computed, again and again while there are
/// such nodes (a product of products joins the run of products); within a batch, by operation,
/// then creation.
fn schedule(entries: &[Entry]) -> Vec<(usize, Node)> {
    let n = entries.len();
    // Pending operand count and users of each entry.
    let mut pending = vec![0u8; n];
    let mut users: Vec<Vec<usize>> = vec![Vec::new(); n];
    for (id, e) in entries.iter().enumerate() {
        if let Entry::Node(node) = *e {
            let (a, b) = node.operands();
            for o in [Some(a), b].into_iter().flatten() {
                if matches!(entries[o as usize], Entry::Node(_)) {
                    pending[id] += 1;
                    users[o as usize].push(id);
                }
            }
        }
    }
    let node = |id: usize| match entries[id] {
        Entry::Node(n) => Some(n),
        _ => None,
    };
    let mut ready: Vec<usize> = (0..n)
        .filter(|&id| node(id).is_some() && pending[id] == 0)
        .collect();
    let total = (0..n).filter(|&id| node(id).is_some()).count();
    let mut order = Vec::with_capacity(total);
    let kinds = [Kind::Other, Kind::Mul, Kind::Add, Kind::Sub, Kind::Div];
    while order.len() < total {
        for kind in kinds {
            loop {
                let (mut take, rest): (Vec<usize>, Vec<usize>) = ready
                    .iter()
                    .partition(|&&id| node(id).is_some_and(|n| n.kind() == kind));
                if take.is_empty() {
                    break;
                }
                ready = rest;
                take.sort_by_key(|&id| (node(id).map_or(0, |n| n.key().0), id));
                for &id in &take {
                    for &u in &users[id] {
                        pending[u] -= 1;
                        if pending[u] == 0 {
                            ready.push(u);
                        }
                    }
                }
                order.extend(take.into_iter().filter_map(|id| Some((id, node(id)?))));
            }
        }
    }
    order
}

/// Slots of the per-thread scratch buffer of [`Program::with_values`] (a power of two).
const SCRATCH_SLOTS: usize = 512;

/// Slots of the buffer of a small program ([`Program::with_small_values`]): 256, so that a byte
/// indexes it with no bounds check.
pub(crate) const SMALL_SLOTS: usize = 256;

thread_local! {
    /// The value buffer of [`Program::with_values`] for programs of up to `SCRATCH_SLOTS` slots:
    /// reused, never zeroed (every slot is written before it is read).
    static SCRATCH: RefCell<[f64; SCRATCH_SLOTS]> = const { RefCell::new([0.0; SCRATCH_SLOTS]) };
}

/// Terms compiled into one hash-consed expression DAG over a value buffer (see the module docs).
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Program {
    /// Number of variable slots (the names compiled against): slots `0..n_vars`.
    n_vars: usize,
    /// The constants, in slots `n_vars..n_vars + consts.len()`.
    consts: Vec<f64>,
    /// The computed nodes in the slots after the constants, in a topological order that groups
    /// nodes of one kind (see [`schedule`]).
    nodes: Vec<Node>,
    /// The operand slots of each node (`(a, a)` for one operand).
    args: Vec<(u32, u32)>,
    /// The nodes in runs of one kind, in order.
    runs: Vec<Run>,
    /// The slot of each term's value, in term order.
    slots: Vec<u32>,
    /// The operand slots of each node as bytes (`[a, a]` for one operand), for a program of at most [`SMALL_SLOTS`] slots; empty for a
    /// bigger one. A byte indexes a `[f64; SMALL_SLOTS]` buffer with no bounds check or mask.
    small: Vec<[u8; 2]>,
}

impl Program {
    /// Compiles `exprs` (in order; any number, duplicates allowed) against `names` (the order of
    /// the values passed to [`Self::run`]).
    pub(crate) fn compile<'e>(
        exprs: impl IntoIterator<Item = &'e Expr>,
        names: &[&str],
    ) -> Result<Program> {
        let mut b = Builder {
            names,
            entries: Vec::new(),
            vars: HashMap::new(),
            consts: HashMap::new(),
            nodes: HashMap::new(),
        };
        let roots = exprs
            .into_iter()
            .map(|e| b.expr(e, e))
            .collect::<Result<Vec<u32>>>()?;
        let n_vars = names.len();
        if n_vars + b.entries.len() > u32::MAX as usize {
            return Err(Error::invalid(
                "terms",
                format!("{} nodes", b.entries.len()),
                "fewer than 2^32 nodes",
            ));
        }
        let order = schedule(&b.entries);
        // Final slots: variables by index, then constants in creation order, then the nodes.
        let mut consts = Vec::new();
        let mut slot = vec![0u32; b.entries.len()];
        for (id, e) in b.entries.iter().enumerate() {
            match *e {
                Entry::Var(i) => slot[id] = i,
                Entry::Const(v) => {
                    slot[id] = (n_vars + consts.len()) as u32;
                    consts.push(v);
                }
                Entry::Node(_) => {}
            }
        }
        let base = n_vars + consts.len();
        for (k, &(id, _)) in order.iter().enumerate() {
            slot[id] = (base + k) as u32;
        }
        let nodes: Vec<Node> = order
            .iter()
            .map(|&(_, n)| n.map(|o| slot[o as usize]))
            .collect();
        let args: Vec<(u32, u32)> = nodes
            .iter()
            .map(|n| {
                let (x, y) = n.operands();
                (x, y.unwrap_or(x))
            })
            .collect();
        let mut runs: Vec<Run> = Vec::new();
        for (k, n) in nodes.iter().enumerate() {
            match runs.last_mut() {
                Some(r) if r.kind == n.kind() => r.end += 1,
                _ => runs.push(Run {
                    kind: n.kind(),
                    end: k as u32 + 1,
                }),
            }
        }
        let len = base + nodes.len();
        let small = if len <= SMALL_SLOTS {
            // Every slot is below `len ≤ SMALL_SLOTS = 256`: each fits a byte.
            args.iter().map(|&(a, b)| [a as u8, b as u8]).collect()
        } else {
            Vec::new()
        };
        Ok(Program {
            n_vars,
            consts,
            nodes,
            args,
            runs,
            slots: roots.iter().map(|&r| slot[r as usize]).collect(),
            small,
        })
    }

    /// True when the program fits [`SMALL_SLOTS`] slots: [`Self::with_small_values`] runs it.
    #[inline]
    pub(crate) fn is_small(&self) -> bool {
        self.len() <= SMALL_SLOTS
    }

    /// Length of the value buffer [`Self::run`] fills.
    #[inline]
    pub(crate) fn len(&self) -> usize {
        self.n_vars + self.consts.len() + self.nodes.len()
    }

    /// Number of computed nodes (operations per evaluation).
    #[cfg(test)]
    pub(crate) fn n_nodes(&self) -> usize {
        self.nodes.len()
    }

    /// The constants, in slot order after the variables.
    #[cfg(test)]
    pub(crate) fn consts(&self) -> &[f64] {
        &self.consts
    }

    /// The slot of each term's value in the buffer, in term order.
    #[inline]
    pub(crate) fn slots(&self) -> &[u32] {
        &self.slots
    }

    /// Fills `buf[..len]` (at least [`Self::len`] long, or this panics) with every node's value
    /// at `vars`; a missing variable reads 0.
    #[inline]
    pub(crate) fn run(&self, vars: &[f64], buf: &mut [f64]) {
        self.run_masked(vars, &mut buf[..self.len()], usize::MAX);
    }

    /// [`Self::run`] on all of `buf` (at least [`Self::len`] long), every slot index taken
    /// `& mask`: the identity for the program's indices (all below `len`) when `mask` is
    /// `usize::MAX` or `buf.len() - 1` for a power-of-two length; with a fixed-size buffer the
    /// mask lets the compiler drop the bounds checks.
    #[inline(always)]
    fn run_masked(&self, vars: &[f64], buf: &mut [f64], mask: usize) {
        debug_assert!(buf.len() >= self.len() && mask >= buf.len() - 1);
        for (i, s) in buf[..self.n_vars].iter_mut().enumerate() {
            *s = vars.get(i).copied().unwrap_or(0.0);
        }
        let base = self.n_vars + self.consts.len();
        // A loop, not `copy_from_slice`: a handful of constants is cheaper than a `memcpy` call.
        for (s, &c) in buf[self.n_vars..base].iter_mut().zip(&self.consts) {
            *s = c;
        }
        let mut start = 0usize;
        for run in &self.runs {
            let end = run.end as usize;
            let args = &self.args[start..end];
            // Node `k` of the run goes to slot `base + k`; its operands were computed before it.
            let slots = base + start..;
            match run.kind {
                Kind::Mul => {
                    for (k, &(a, b)) in slots.zip(args) {
                        buf[k & mask] = buf[a as usize & mask] * buf[b as usize & mask];
                    }
                }
                Kind::Add => {
                    for (k, &(a, b)) in slots.zip(args) {
                        buf[k & mask] = buf[a as usize & mask] + buf[b as usize & mask];
                    }
                }
                Kind::Sub => {
                    for (k, &(a, b)) in slots.zip(args) {
                        buf[k & mask] = buf[a as usize & mask] - buf[b as usize & mask];
                    }
                }
                Kind::Div => {
                    for (k, &(a, b)) in slots.zip(args) {
                        buf[k & mask] = buf[a as usize & mask] / buf[b as usize & mask];
                    }
                }
                Kind::Other => {
                    for (k, n) in slots.zip(&self.nodes[start..end]) {
                        let v = n.apply(|i| buf[i as usize & mask]);
                        buf[k & mask] = v;
                    }
                }
            }
            start = end;
        }
    }

    /// [`Self::run`] for a small program ([`Self::is_small`]) into a buffer of
    /// [`SMALL_SLOTS`] slots, every node an operation on byte-indexed slots (no mask, no bounds
    /// check). Slots past [`Self::len`] may be overwritten (with variables).
    #[inline(always)]
    fn run_small(&self, vars: &[f64], buf: &mut [f64; SMALL_SLOTS]) {
        debug_assert!(self.is_small());
        let n_vars = self.n_vars;
        if vars.len() <= SMALL_SLOTS {
            // All of `vars` (a constant length when the caller's is): a variable past `n_vars`
            // lands on a constant or node slot, written below, or past the program.
            buf[..vars.len()].copy_from_slice(vars);
            for s in buf.iter_mut().take(n_vars).skip(vars.len()) {
                *s = 0.0;
            }
        } else {
            buf[..n_vars].copy_from_slice(&vars[..n_vars]);
        }
        let base = n_vars + self.consts.len();
        for (s, &c) in buf[n_vars..base].iter_mut().zip(&self.consts) {
            *s = c;
        }
        let mut start = 0usize;
        for run in &self.runs {
            let end = run.end as usize;
            let ops = &self.small[start..end];
            // Node `k` of the run goes to slot `base + k` (below `len ≤ SMALL_SLOTS`: a byte).
            let slots = base + start..;
            match run.kind {
                Kind::Mul => {
                    // Two nodes per iteration (half the loop overhead); the second may read the
                    // first, which is stored before.
                    let (twos, one) = ops.as_chunks::<2>();
                    let mut k = base + start;
                    for &[[a0, b0], [a1, b1]] in twos {
                        buf[k as u8 as usize] = buf[a0 as usize] * buf[b0 as usize];
                        buf[(k + 1) as u8 as usize] = buf[a1 as usize] * buf[b1 as usize];
                        k += 2;
                    }
                    for &[a, b] in one {
                        buf[k as u8 as usize] = buf[a as usize] * buf[b as usize];
                    }
                }
                Kind::Add => {
                    for (k, &[a, b]) in slots.zip(ops) {
                        buf[k as u8 as usize] = buf[a as usize] + buf[b as usize];
                    }
                }
                Kind::Sub => {
                    for (k, &[a, b]) in slots.zip(ops) {
                        buf[k as u8 as usize] = buf[a as usize] - buf[b as usize];
                    }
                }
                Kind::Div => {
                    for (k, &[a, b]) in slots.zip(ops) {
                        buf[k as u8 as usize] = buf[a as usize] / buf[b as usize];
                    }
                }
                Kind::Other => {
                    for (k, n) in slots.zip(&self.nodes[start..end]) {
                        let v = n.apply(|i| buf[i as usize & (SMALL_SLOTS - 1)]);
                        buf[k as u8 as usize] = v;
                    }
                }
            }
            start = end;
        }
    }

    /// Runs a small program ([`Self::is_small`], else this returns `None`) at `vars` and hands
    /// the values to `f` in a buffer of [`SMALL_SLOTS`] slots: the first [`Self::len`] are the
    /// program's, the rest are stale (a term slot is below [`Self::len`], so a byte read by `f`
    /// needs no bounds check).
    ///
    /// The buffer is this thread's scratch array (see [`Self::with_values`]); a nested call
    /// uses a zeroed one on the stack.
    #[inline]
    pub(crate) fn with_small_values<R>(
        &self,
        vars: &[f64],
        f: impl FnOnce(&[f64; SMALL_SLOTS]) -> R,
    ) -> Option<R> {
        self.is_small().then(|| self.on_small(vars, f))
    }

    /// [`Self::with_small_values`] of a small program.
    #[inline(always)]
    fn on_small<R>(&self, vars: &[f64], f: impl FnOnce(&[f64; SMALL_SLOTS]) -> R) -> R {
        let mut f = Some(f);
        let r = SCRATCH.try_with(|s| {
            let mut buf = s.try_borrow_mut().ok()?;
            let (small, _) = buf.split_first_chunk_mut::<SMALL_SLOTS>()?;
            // Opaque to the optimiser: the nodes then address the buffer through a plain
            // pointer rather than `fs`-relative (a few per cent faster on the paper model).
            let small = std::hint::black_box(small);
            self.run_small(vars, small);
            f.take().map(|f| f(small))
        });
        if let Ok(Some(r)) = r {
            return r;
        }
        let Some(f) = f.take() else {
            unreachable!("`f` is taken only by a call that returned")
        };
        self.small_on_stack(vars, f)
    }

    #[cold]
    #[inline(never)]
    fn small_on_stack<R>(&self, vars: &[f64], f: impl FnOnce(&[f64; SMALL_SLOTS]) -> R) -> R {
        let mut buf = [0.0f64; SMALL_SLOTS];
        self.run_small(vars, &mut buf);
        f(&buf)
    }

    /// Runs the program at `vars` into a value buffer and hands the values to `f`: a slice of at
    /// least [`Self::len`] values, whose length is a power of two for a buffer of up to
    /// `SCRATCH_SLOTS` slots (see [`index_mask`]).
    ///
    /// The buffer is this thread's scratch array (`SCRATCH`), so that no call zeroes one (a
    /// fresh 64-slot stack array costs a 512-byte `memset`, 7 % of an evaluation of the paper
    /// model). Nothing stale is ever read: the variables and constants are copied in and every
    /// node is written before any node or term reads it (topological order), and `f` reads only
    /// term slots. A small program ([`Self::is_small`]) runs as in [`Self::with_small_values`];
    /// a nested call on the same thread (the scratch already borrowed) and programs of more
    /// than `SCRATCH_SLOTS` slots use a fresh buffer instead, on the stack or the heap.
    #[inline]
    pub(crate) fn with_values<R>(&self, vars: &[f64], f: impl FnOnce(&[f64]) -> R) -> R {
        if self.is_small() {
            self.on_small(vars, |buf| f(&buf[..]))
        } else {
            self.with_large_values(vars, f)
        }
    }

    /// [`Self::with_values`] of a program of more than [`SMALL_SLOTS`] slots.
    #[inline(never)]
    fn with_large_values<R>(&self, vars: &[f64], f: impl FnOnce(&[f64]) -> R) -> R {
        let n = self.len();
        let mut f = Some(f);
        if n <= SCRATCH_SLOTS {
            // `try_with` fails only while the thread is being torn down, `try_borrow_mut` in a
            // nested call: both leave `f` untaken for a fresh buffer below.
            let r = SCRATCH.try_with(|s| {
                let mut buf = s.try_borrow_mut().ok()?;
                self.run_masked(vars, &mut buf[..], SCRATCH_SLOTS - 1);
                f.take().map(|f| f(&buf[..]))
            });
            if let Ok(Some(r)) = r {
                return r;
            }
        }
        let Some(f) = f.take() else {
            unreachable!("`f` is taken only by a call that returned")
        };
        if n <= SCRATCH_SLOTS {
            let mut buf = [0.0f64; SCRATCH_SLOTS];
            self.run_masked(vars, &mut buf, SCRATCH_SLOTS - 1);
            f(&buf)
        } else {
            let mut buf = vec![0.0; n];
            self.run(vars, &mut buf);
            f(&buf)
        }
    }
}

#[cfg(test)]
pub(crate) mod tests {
    //! The DAG's integer powers against `powi`, bit for bit; the generator and the NaN-blind bits
    //! that the bit-identity tests of the term lists (`terms`) and of the models (`dag_tests`)
    //! share.
    use super::*;

    /// splitmix64: a small deterministic generator for test inputs.
    pub(crate) struct Rng(pub(crate) u64);

    impl Rng {
        pub(crate) fn next(&mut self) -> u64 {
            self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
            let mut z = self.0;
            z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
            z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
            z ^ (z >> 31)
        }

        /// Uniform in `[lo, hi)`.
        pub(crate) fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
            lo + (hi - lo) * ((self.next() >> 11) as f64 / (1u64 << 53) as f64)
        }

        /// Mostly uniform in `[lo, hi)`; now and then a special value.
        pub(crate) fn value(&mut self, lo: f64, hi: f64) -> f64 {
            const SPECIAL: [f64; 10] = [
                0.0,
                -0.0,
                1.0,
                -1.0,
                1e-310,
                1e300,
                -1e300,
                f64::INFINITY,
                f64::NEG_INFINITY,
                f64::NAN,
            ];
            if self.next().is_multiple_of(16) {
                SPECIAL[(self.next() % SPECIAL.len() as u64) as usize]
            } else {
                self.uniform(lo, hi)
            }
        }
    }

    /// The bits of `x`, every NaN as one: Rust leaves the sign and payload of a NaN result
    /// unspecified (the compiler may swap the operands of `a * b` with two NaNs, and x86 returns
    /// the first), so "bit-identical" means equal bits, or NaN for NaN.
    pub(crate) fn canon(x: f64) -> u64 {
        if x.is_nan() {
            f64::NAN.to_bits()
        } else {
            x.to_bits()
        }
    }

    #[test]
    fn integer_powers_match_powi_bit_for_bit() {
        let mut rng = Rng(7);
        for e in -64i32..=64 {
            let t = Expr::Pow(Box::new(Expr::Var("x".into())), f64::from(e));
            let p = Program::compile([&t], &["x"]).unwrap();
            let mut buf = vec![0.0; p.len()];
            for i in 0..2000 {
                let x = match i {
                    0..=9 => [
                        0.0,
                        -0.0,
                        1.0,
                        -1.0,
                        1e-310,
                        -1e-310,
                        1e300,
                        f64::MAX,
                        2.0,
                        0.5,
                    ][i],
                    10..=13 => [f64::INFINITY, f64::NEG_INFINITY, f64::NAN, -f64::NAN][i - 10],
                    _ if i % 2 == 0 => rng.uniform(-3.0, 3.0),
                    _ => rng.uniform(-1.0, 1.0) * 10f64.powi((rng.next() % 40) as i32 - 20),
                };
                p.run(&[x], &mut buf);
                let got = buf[p.slots()[0] as usize];
                let want = x.powi(std::hint::black_box(e));
                assert_eq!(canon(got), canon(want), "{x:e}^{e}: {got:e} vs {want:e}");
            }
        }
    }
}
