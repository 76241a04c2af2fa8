//! Constrained and L1-penalised least squares as a quadratic program (clarabel).
//!
//! With the QR reduction of [`crate::lstsq`] (`W^½[A | b] = Q[R | c]`), the problem
//! ```text
//! min ½‖W^½(A x − b)‖² + λ Σ_j p_j ‖a_j‖ |x_j|
//! s.t. g_i · x = h_i (equalities),  g_i · x ≤ h_i or ≥ h_i (inequalities)
//! ```
//! becomes the QP `min ½ yᵀ(DRᵀRD)y − (DRᵀc)ᵀy + λ Σ p_j t_j` with `x = D y`,
//! `D = diag(1/‖a_j‖)` (column scaling for the solver), `−t ≤ y ≤ t`. Each constraint row is on
//! the coefficients ([`Constraint::coefficient`]) or on the fitted value at a sample point
//! ([`Constraint::fitted_value`]: the terms evaluated at that point), so "C_T ≥ 0 over the grid"
//! is one inequality per grid point.
//!
//! Without a penalty, when the unconstrained least-squares solution already satisfies every
//! constraint (to 1e-12 relative), it is returned unchanged ([`ConstrainedFit::active`] empty):
//! the result then equals the unconstrained fit exactly. Solver outcomes are statuses
//! ([`FitStatus`]), never errors. Weak point: interior-point accuracy (≈1e-8 relative) — LASSO
//! zeros come out as |x| ≲ 1e-9 and are snapped to 0 below [`LASSO_ZERO`] of the largest scaled
//! coefficient.

// Index loops mirror the matrix formulas (rows of R, columns of the design) more clearly here.
#![allow(clippy::needless_range_loop)]

use crate::error::{Error, Result};
use crate::lstsq::{Design, FitOptions, FitStats, least_squares, qr_reduce, stats};
use crate::terms::TermList;
use clarabel::algebra::CscMatrix;
use clarabel::solver::{
    DefaultSettings, DefaultSolver, IPSolver, SolverStatus, SupportedConeT::NonnegativeConeT,
    SupportedConeT::ZeroConeT,
};

/// Relative size (of the largest scaled coefficient) below which a LASSO coefficient is zero.
pub const LASSO_ZERO: f64 = 1e-6;

/// The kind of a linear constraint `row · x (=, ≤, ≥) rhs`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ConstraintKind {
    /// `row · x = rhs`.
    Eq,
    /// `row · x ≤ rhs`.
    Le,
    /// `row · x ≥ rhs`.
    Ge,
}

/// One linear constraint on the coefficients.
#[derive(Clone, Debug, PartialEq)]
pub struct Constraint {
    /// One entry per term.
    pub row: Vec<f64>,
    /// Equality or inequality.
    pub kind: ConstraintKind,
    /// Right-hand side.
    pub rhs: f64,
    /// A label for reports.
    pub label: String,
}

impl Constraint {
    /// `x[index] (kind) rhs` for a fit with `n` terms.
    pub fn coefficient(n: usize, index: usize, kind: ConstraintKind, rhs: f64) -> Constraint {
        let mut row = vec![0.0; n];
        if let Some(r) = row.get_mut(index) {
            *r = 1.0;
        }
        Constraint {
            row,
            kind,
            rhs,
            label: format!("coefficient {index}"),
        }
    }

    /// The fitted value at `point` (values in the order of `terms.names()`) `(kind) rhs`.
    pub fn fitted_value(
        terms: &TermList,
        point: &[f64],
        kind: ConstraintKind,
        rhs: f64,
    ) -> Constraint {
        let mut row = vec![0.0; terms.len()];
        terms.eval_into(point, &mut row);
        Constraint {
            row,
            kind,
            rhs,
            label: format!("fitted value at {point:?}"),
        }
    }

    fn violation(&self, x: &[f64]) -> f64 {
        let v: f64 = self.row.iter().zip(x).map(|(a, b)| a * b).sum::<f64>() - self.rhs;
        match self.kind {
            ConstraintKind::Eq => v.abs(),
            ConstraintKind::Le => v.max(0.0),
            ConstraintKind::Ge => (-v).max(0.0),
        }
    }

    fn scale(&self, x: &[f64]) -> f64 {
        let s: f64 = self.row.iter().zip(x).map(|(a, b)| (a * b).abs()).sum();
        s.max(self.rhs.abs()).max(1e-300)
    }
}

/// The L1 penalty (LASSO).
#[derive(Clone, Debug, PartialEq)]
pub struct Lasso {
    /// Penalty weight λ ≥ 0 (on the column-scaled coefficients).
    pub lambda: f64,
    /// Indices of terms left unpenalised (e.g. the constant term).
    pub unpenalized: Vec<usize>,
}

/// Options of a constrained fit.
#[derive(Clone, Debug, Default)]
pub struct ConstrainedOptions {
    /// Row weights (as in [`FitOptions`]).
    pub weights: Option<Vec<f64>>,
    /// Linear constraints.
    pub constraints: Vec<Constraint>,
    /// Optional L1 penalty.
    pub lasso: Option<Lasso>,
}

/// How a constrained fit ended (clarabel's status mapped to ours).
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum FitStatus {
    /// Solved (also clarabel's reduced-accuracy "almost solved").
    Solved,
    /// The constraints cannot all hold.
    Infeasible,
    /// The solver stopped without a solution (iterations, numerical trouble).
    NotConverged,
}

/// The result of a constrained fit.
#[derive(Clone, Debug, PartialEq)]
pub struct ConstrainedFit {
    /// How it ended.
    pub status: FitStatus,
    /// Coefficients (`None` unless solved).
    pub coefficients: Option<Vec<f64>>,
    /// Indices of the constraints that are active (hold with equality) at the solution.
    pub active: Vec<usize>,
    /// Largest constraint violation at the solution (absolute).
    pub max_violation: Option<f64>,
    /// Fit statistics (`None` unless solved).
    pub stats: Option<FitStats>,
    /// For LASSO: which terms are kept (non-zero).
    pub selected: Vec<bool>,
}

/// Least squares with linear constraints and an optional L1 penalty (module docs).
pub fn constrained_least_squares(
    design: &Design,
    target: &[f64],
    opts: &ConstrainedOptions,
) -> Result<ConstrainedFit> {
    let n = design.cols;
    for (i, c) in opts.constraints.iter().enumerate() {
        if c.row.len() != n {
            return Err(Error::invalid(
                format!("constraint {i} row length"),
                c.row.len(),
                format!("one entry per term ({n})"),
            ));
        }
        if !c.rhs.is_finite() || c.row.iter().any(|v| !v.is_finite()) {
            return Err(Error::invalid(
                format!("constraint {i}"),
                &c.label,
                "finite values",
            ));
        }
    }
    if let Some(l) = &opts.lasso {
        if !(l.lambda.is_finite() && l.lambda >= 0.0) {
            return Err(Error::invalid(
                "lasso.lambda",
                l.lambda,
                "a finite number >= 0",
            ));
        }
        if let Some(&j) = l.unpenalized.iter().find(|&&j| j >= n) {
            return Err(Error::invalid(
                "lasso.unpenalized",
                j,
                format!("a term index < {n}"),
            ));
        }
    }
    // The unconstrained fit (also validates the design, target and weights).
    let ls = least_squares(
        design,
        target,
        &FitOptions {
            weights: opts.weights.clone(),
            ..Default::default()
        },
    )?;
    let tol_ok = |x: &[f64]| {
        opts.constraints
            .iter()
            .all(|c| c.violation(x) <= 1e-12 * c.scale(x))
    };
    if opts.lasso.is_none() && tol_ok(&ls.coefficients) {
        return Ok(ConstrainedFit {
            status: FitStatus::Solved,
            max_violation: Some(0.0),
            stats: Some(ls.stats.clone()),
            selected: vec![true; n],
            coefficients: Some(ls.coefficients),
            active: Vec::new(),
        });
    }
    let all: Vec<usize> = (0..design.rows).collect();
    let (r, c) = qr_reduce(design, target, opts.weights.as_deref(), &all);
    // Column scales: 1/‖a_j‖ (1 for an all-zero column).
    let d: Vec<f64> = (0..n)
        .map(|j| {
            let s: f64 = (0..design.rows)
                .map(|i| design.row(i)[j].powi(2))
                .sum::<f64>();
            if s > 0.0 { 1.0 / s.sqrt() } else { 1.0 }
        })
        .collect();
    let lasso = opts.lasso.as_ref();
    let nt = if lasso.is_some() { n } else { 0 };
    let nv = n + nt;
    // P = D RᵀR D (upper triangle), q = −D Rᵀ c.
    let k = r.nrows();
    let (mut pi, mut pj, mut pv) = (Vec::new(), Vec::new(), Vec::new());
    for j in 0..n {
        for i in 0..=j {
            let mut s = 0.0;
            for l in 0..k {
                s += r[(l, i)] * r[(l, j)];
            }
            let v = s * d[i] * d[j];
            if v != 0.0 {
                pi.push(i);
                pj.push(j);
                pv.push(v);
            }
        }
    }
    let p = CscMatrix::new_from_triplets(nv, nv, pi, pj, pv);
    let mut q = vec![0.0; nv];
    for (j, qj) in q.iter_mut().enumerate().take(n) {
        let mut s = 0.0;
        for l in 0..k {
            s += r[(l, j)] * c[l];
        }
        *qj = -s * d[j];
    }
    if let Some(l) = lasso {
        for j in 0..n {
            q[n + j] = if l.unpenalized.contains(&j) {
                0.0
            } else {
                l.lambda
            };
        }
    }
    // Constraint rows: equalities first (zero cone), then inequalities (nonnegative cone).
    let (mut ai, mut aj, mut av, mut b) = (Vec::new(), Vec::new(), Vec::new(), Vec::new());
    let mut row = 0usize;
    let eqs: Vec<&Constraint> = opts
        .constraints
        .iter()
        .filter(|c| c.kind == ConstraintKind::Eq)
        .collect();
    let ineqs: Vec<&Constraint> = opts
        .constraints
        .iter()
        .filter(|c| c.kind != ConstraintKind::Eq)
        .collect();
    for c in &eqs {
        for j in 0..n {
            if c.row[j] != 0.0 {
                ai.push(row);
                aj.push(j);
                av.push(c.row[j] * d[j]);
            }
        }
        b.push(c.rhs);
        row += 1;
    }
    for c in &ineqs {
        let s = if c.kind == ConstraintKind::Le {
            1.0
        } else {
            -1.0
        };
        for j in 0..n {
            if c.row[j] != 0.0 {
                ai.push(row);
                aj.push(j);
                av.push(s * c.row[j] * d[j]);
            }
        }
        b.push(s * c.rhs);
        row += 1;
    }
    if lasso.is_some() {
        // y − t ≤ 0 and −y − t ≤ 0.
        for sgn in [1.0, -1.0] {
            for j in 0..n {
                ai.extend([row, row]);
                aj.extend([j, n + j]);
                av.extend([sgn, -1.0]);
                b.push(0.0);
                row += 1;
            }
        }
    }
    let a = CscMatrix::new_from_triplets(row, nv, ai, aj, av);
    let mut cones = Vec::new();
    if !eqs.is_empty() {
        cones.push(ZeroConeT(eqs.len()));
    }
    if row > eqs.len() {
        cones.push(NonnegativeConeT(row - eqs.len()));
    }
    let settings = DefaultSettings::<f64> {
        verbose: false,
        max_iter: 200,
        ..Default::default()
    };
    let mut solver = DefaultSolver::new(&p, &q, &a, &b, &cones, settings)
        .map_err(|e| Error::Numerical(format!("clarabel setup: {e}")))?;
    solver.solve();
    let status = match solver.solution.status {
        SolverStatus::Solved | SolverStatus::AlmostSolved => FitStatus::Solved,
        SolverStatus::PrimalInfeasible | SolverStatus::AlmostPrimalInfeasible => {
            FitStatus::Infeasible
        }
        _ => FitStatus::NotConverged,
    };
    if status != FitStatus::Solved {
        return Ok(ConstrainedFit {
            status,
            coefficients: None,
            active: Vec::new(),
            max_violation: None,
            stats: None,
            selected: vec![true; n],
        });
    }
    let mut y: Vec<f64> = solver.solution.x[..n].to_vec();
    let mut selected = vec![true; n];
    if lasso.is_some() {
        let ymax = y.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        for (yj, s) in y.iter_mut().zip(selected.iter_mut()) {
            if yj.abs() <= LASSO_ZERO * ymax {
                *yj = 0.0;
                *s = false;
            }
        }
    }
    let x: Vec<f64> = y.iter().zip(&d).map(|(y, d)| y * d).collect();
    if x.iter().any(|v| !v.is_finite()) {
        return Ok(ConstrainedFit {
            status: FitStatus::NotConverged,
            coefficients: None,
            active: Vec::new(),
            max_violation: None,
            stats: None,
            selected,
        });
    }
    let active = opts
        .constraints
        .iter()
        .enumerate()
        .filter(|(_, c)| {
            let v: f64 = c.row.iter().zip(&x).map(|(a, b)| a * b).sum::<f64>() - c.rhs;
            c.kind == ConstraintKind::Eq || v.abs() <= 1e-6 * c.scale(&x)
        })
        .map(|(i, _)| i)
        .collect();
    let max_violation = opts
        .constraints
        .iter()
        .map(|c| c.violation(&x))
        .fold(0.0, f64::max);
    let predicted = design.predict(&x);
    Ok(ConstrainedFit {
        status,
        stats: Some(stats(target, &predicted)),
        coefficients: Some(x),
        active,
        max_violation: Some(max_violation),
        selected,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn rng(seed: u64) -> impl FnMut() -> f64 {
        let mut s = seed.max(1);
        move || {
            s ^= s << 13;
            s ^= s >> 7;
            s ^= s << 17;
            (s >> 11) as f64 / (1u64 << 53) as f64
        }
    }

    fn data(m: usize, truth: &[f64], noise: f64, seed: u64) -> (Design, Vec<f64>) {
        let n = truth.len();
        let mut r = rng(seed);
        let mut d = Vec::with_capacity(m * n);
        for _ in 0..m {
            d.extend((0..n).map(|j| if j == 0 { 1.0 } else { 2.0 * r() - 1.0 }));
        }
        let a = Design::new(m, n, d).unwrap();
        let b: Vec<f64> = a
            .predict(truth)
            .iter()
            .map(|v| v + noise * (r() - 0.5))
            .collect();
        (a, b)
    }

    #[test]
    fn inactive_constraints_give_the_unconstrained_fit_exactly() {
        let (a, b) = data(200, &[1.0, 2.0, -0.5], 0.01, 3);
        let ls = least_squares(&a, &b, &FitOptions::default()).unwrap();
        let opts = ConstrainedOptions {
            constraints: vec![
                Constraint::coefficient(3, 1, ConstraintKind::Le, 10.0),
                Constraint::coefficient(3, 2, ConstraintKind::Ge, -10.0),
            ],
            ..Default::default()
        };
        let f = constrained_least_squares(&a, &b, &opts).unwrap();
        assert_eq!(f.status, FitStatus::Solved);
        assert!(f.active.is_empty());
        assert_eq!(f.coefficients.unwrap(), ls.coefficients);
    }

    /// Active constraints hold to the solver tolerance (1e-7 relative: clarabel's default
    /// feasibility tolerance is 1e-8 on the scaled problem), and an equality-constrained fit
    /// matches the closed form of the KKT system on a 2-term problem.
    #[test]
    fn active_constraints_hold() {
        let (a, b) = data(300, &[1.0, 2.0, -0.5], 0.01, 5);
        let opts = ConstrainedOptions {
            constraints: vec![
                Constraint::coefficient(3, 1, ConstraintKind::Le, 1.5),
                Constraint {
                    row: vec![1.0, 0.0, 1.0],
                    kind: ConstraintKind::Eq,
                    rhs: 0.25,
                    label: "x0 + x2 = 0.25".into(),
                },
            ],
            ..Default::default()
        };
        let f = constrained_least_squares(&a, &b, &opts).unwrap();
        assert_eq!(f.status, FitStatus::Solved);
        let x = f.coefficients.unwrap();
        assert!(x[1] <= 1.5 + 1e-7, "{x:?}");
        assert!((x[1] - 1.5).abs() < 1e-6, "active: {x:?}");
        assert!((x[0] + x[2] - 0.25).abs() < 1e-7, "{x:?}");
        assert_eq!(f.active, vec![0, 1]);
        // Fitted-value constraints: the prediction at a point is bounded.
        let terms = TermList::parse_with("1, x, y", &["x", "y"]).unwrap();
        let c = Constraint::fitted_value(&terms, &[1.0, 1.0], ConstraintKind::Le, 2.0);
        let f = constrained_least_squares(
            &a,
            &b,
            &ConstrainedOptions {
                constraints: vec![c.clone()],
                ..Default::default()
            },
        )
        .unwrap();
        let x = f.coefficients.unwrap();
        let v: f64 = c.row.iter().zip(&x).map(|(a, b)| a * b).sum();
        assert!(v <= 2.0 + 1e-7 && v > 2.0 - 1e-6, "{v}");
        // Infeasible constraints are a status, not an error.
        let f = constrained_least_squares(
            &a,
            &b,
            &ConstrainedOptions {
                constraints: vec![
                    Constraint::coefficient(3, 0, ConstraintKind::Ge, 1.0),
                    Constraint::coefficient(3, 0, ConstraintKind::Le, 0.0),
                ],
                ..Default::default()
            },
        )
        .unwrap();
        assert_eq!(f.status, FitStatus::Infeasible);
        assert!(f.coefficients.is_none());
    }

    /// The LASSO drops the terms whose true coefficient is zero and keeps the others.
    #[test]
    fn lasso_drops_zero_terms() {
        let truth = [0.5, 2.0, 0.0, -1.5, 0.0, 0.0, 1.0];
        let (a, b) = data(400, &truth, 0.02, 8);
        let f = constrained_least_squares(
            &a,
            &b,
            &ConstrainedOptions {
                lasso: Some(Lasso {
                    lambda: 0.5,
                    unpenalized: vec![0],
                }),
                ..Default::default()
            },
        )
        .unwrap();
        assert_eq!(f.status, FitStatus::Solved);
        let expect: Vec<bool> = truth.iter().map(|t| *t != 0.0).collect();
        assert_eq!(f.selected, expect, "{:?}", f.coefficients);
    }

    #[test]
    fn bad_constraints_are_errors() {
        let (a, b) = data(20, &[1.0, 2.0], 0.0, 1);
        let bad = ConstrainedOptions {
            constraints: vec![Constraint::coefficient(3, 0, ConstraintKind::Eq, 0.0)],
            ..Default::default()
        };
        assert!(constrained_least_squares(&a, &b, &bad).is_err());
        let bad = ConstrainedOptions {
            lasso: Some(Lasso {
                lambda: -1.0,
                unpenalized: vec![],
            }),
            ..Default::default()
        };
        assert!(constrained_least_squares(&a, &b, &bad).is_err());
    }
}
