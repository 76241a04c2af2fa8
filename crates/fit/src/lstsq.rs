//! Weighted linear least squares with faer, and the fit statistics of the paper's §5.1.
//!
//! Solves `min ‖W^½ (A x − b)‖₂` for a dense design `A` (rows × terms):
//! 1. Householder QR of the augmented matrix `[W^½A | W^½b]` (faer, `Par::Seq`), which gives
//!    `R` and `c = Qᵀ W^½ b` in one factorisation;
//! 2. the singular values of `R` (faer SVD, `Par::Seq`) give the rank (σ > rcond·σ_max, with
//!    numpy's default rcond = ε·max(rows, terms)) and the condition number σ_max/σ_min;
//! 3. full rank: back substitution `R x = c`; rank-deficient: the minimum-norm solution
//!    `x = V Σ⁺ Uᵀ c` from the SVD of `R` and a warning (never a panic).
//!
//! Statistics (unweighted, on the fitted data): RE of Eq. 1, `RE = ‖u − û‖₂ / ‖u‖₂ · 100 %`,
//! the largest absolute error, `R² = 1 − SS_res/SS_tot`, and a k-fold cross-validated RE
//! (row i in fold i mod k; each fold predicted by a fit on the others).
//!
//! Weak points: the QR does not pivot, so a rank-deficient design relies on the SVD of `R`
//! (exact in exact arithmetic; accurate to cond·ε otherwise); data are held in memory.

use crate::error::{Error, Result};
use faer::dyn_stack::{MemBuffer, MemStack};
use faer::linalg::qr::no_pivoting::factor as qr;
use faer::linalg::svd::{ComputeSvdVectors, svd, svd_scratch};
use faer::{Mat, Par};

/// Options of a least-squares fit.
#[derive(Clone, Debug, Default)]
pub struct FitOptions {
    /// Row weights (≥ 0, one per row); `None`: all 1.
    pub weights: Option<Vec<f64>>,
    /// Number of cross-validation folds (0 or 1: no cross-validation).
    pub folds: usize,
    /// Relative singular-value cut-off for the rank; `None`: ε·max(rows, terms) (numpy's default).
    pub rcond: Option<f64>,
}

/// Statistics of a fit on its data.
#[derive(Clone, Debug, PartialEq)]
pub struct FitStats {
    /// Rows fitted.
    pub rows: usize,
    /// RE of Eq. 1 in percent (`None` when the target is all zero).
    pub re_percent: Option<f64>,
    /// Largest absolute error.
    pub max_abs_error: f64,
    /// Coefficient of determination (`None` when the target is constant).
    pub r2: Option<f64>,
    /// k-fold cross-validated RE in percent (`None` without folds or with a zero target).
    pub cv_re_percent: Option<f64>,
}

/// The result of a least-squares fit.
#[derive(Clone, Debug, PartialEq)]
pub struct LeastSquares {
    /// One coefficient per term.
    pub coefficients: Vec<f64>,
    /// Numerical rank of the (weighted) design.
    pub rank: usize,
    /// Singular values of the weighted design, largest first.
    pub singular_values: Vec<f64>,
    /// σ_max/σ_min of the weighted design (`None` when σ_min = 0).
    pub condition_number: Option<f64>,
    /// Warnings (rank deficiency).
    pub warnings: Vec<String>,
    /// Fitted values `A x`, one per row.
    pub predicted: Vec<f64>,
    /// Fit statistics.
    pub stats: FitStats,
}

impl LeastSquares {
    /// True when the design was rank-deficient (the minimum-norm solution was returned).
    pub fn rank_deficient(&self) -> bool {
        self.rank < self.coefficients.len()
    }
}

/// The report of a least-squares fit that `ahv fit --data ... --json` prints and `ahv.fit_terms`
/// returns (the wheel adds the numpy column `predicted`): `coefficients` (term order), `terms`,
/// `rows`, `re_percent`, `max_abs_error`, `r2`, `cv_re_percent`, `rank`, `singular_values`,
/// `condition_number` and `warnings`.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct LeastSquaresReport {
    /// One coefficient per term.
    pub coefficients: Vec<f64>,
    /// The terms, as text in the `--terms` syntax.
    pub terms: Vec<String>,
    /// Rows fitted.
    pub rows: usize,
    /// RE of Eq. 1 in percent (`None` when the target is all zero).
    pub re_percent: Option<f64>,
    /// Largest absolute error.
    pub max_abs_error: f64,
    /// Coefficient of determination (`None` when the target is constant).
    pub r2: Option<f64>,
    /// k-fold cross-validated RE in percent.
    pub cv_re_percent: Option<f64>,
    /// Numerical rank of the (weighted) design.
    pub rank: usize,
    /// Singular values of the weighted design, largest first.
    pub singular_values: Vec<f64>,
    /// σ_max/σ_min of the weighted design (`None` when σ_min = 0).
    pub condition_number: Option<f64>,
    /// Warnings (rank deficiency).
    pub warnings: Vec<String>,
}

impl LeastSquares {
    /// The report of this fit on the terms named `terms`.
    pub fn report(&self, terms: Vec<String>) -> LeastSquaresReport {
        LeastSquaresReport {
            coefficients: self.coefficients.clone(),
            terms,
            rows: self.stats.rows,
            re_percent: self.stats.re_percent,
            max_abs_error: self.stats.max_abs_error,
            r2: self.stats.r2,
            cv_re_percent: self.stats.cv_re_percent,
            rank: self.rank,
            singular_values: self.singular_values.clone(),
            condition_number: self.condition_number,
            warnings: self.warnings.clone(),
        }
    }
}

/// A dense design matrix, row-major.
#[derive(Clone, Debug, PartialEq)]
pub struct Design {
    /// Number of rows.
    pub rows: usize,
    /// Number of columns (terms).
    pub cols: usize,
    /// `rows × cols` values, row-major.
    pub data: Vec<f64>,
}

impl Design {
    /// A design from row-major data; checks the size and that every value is finite.
    pub fn new(rows: usize, cols: usize, data: Vec<f64>) -> Result<Design> {
        if cols == 0 {
            return Err(Error::invalid("design columns", 0, "at least one term"));
        }
        if data.len() != rows * cols {
            return Err(Error::invalid(
                "design values",
                data.len(),
                format!("rows × cols = {}", rows * cols),
            ));
        }
        if let Some(k) = data.iter().position(|v| !v.is_finite()) {
            return Err(Error::invalid(
                format!("design row {} column {}", k / cols + 1, k % cols + 1),
                data[k],
                "a finite number",
            ));
        }
        Ok(Design { rows, cols, data })
    }

    /// Row `i`.
    pub fn row(&self, i: usize) -> &[f64] {
        &self.data[i * self.cols..(i + 1) * self.cols]
    }

    /// `A x`.
    pub fn predict(&self, x: &[f64]) -> Vec<f64> {
        (0..self.rows)
            .map(|i| self.row(i).iter().zip(x).map(|(a, b)| a * b).sum())
            .collect()
    }
}

pub(crate) fn check_vec(name: &str, v: &[f64], rows: usize) -> Result<()> {
    if v.len() != rows {
        return Err(Error::invalid(
            format!("{name} length"),
            v.len(),
            format!("one per design row ({rows})"),
        ));
    }
    if let Some(k) = v.iter().position(|x| !x.is_finite()) {
        return Err(Error::invalid(
            format!("{name} row {}", k + 1),
            v[k],
            "a finite number",
        ));
    }
    Ok(())
}

/// `R` (k × n, upper) and `c = Qᵀ W^½ b` (k) from the QR of `[W^½A | W^½b]` over `rows`.
pub(crate) fn qr_reduce(
    a: &Design,
    b: &[f64],
    w: Option<&[f64]>,
    rows: &[usize],
) -> (Mat<f64>, Vec<f64>) {
    let m = rows.len();
    let n = a.cols;
    // The design is row-major and the QR wants columns: filling column by column over all
    // rows would read the design with a stride of n (a cache line per element, n passes over
    // the whole matrix). Blocks of rows stay in cache across the n + 1 column passes. Same
    // values, same allocation, so the QR's bits do not change.
    const BLOCK: usize = 256;
    let mut aug = Mat::<f64>::from_fn(m, n + 1, |_, _| 0.0);
    let mut scale = [1.0f64; BLOCK];
    for i0 in (0..m).step_by(BLOCK) {
        let i1 = (i0 + BLOCK).min(m);
        let block = &rows[i0..i1];
        if let Some(w) = w {
            for (s, &r) in scale.iter_mut().zip(block) {
                *s = w[r].sqrt();
            }
        }
        for j in 0..=n {
            let col = &mut aug.col_as_slice_mut(j)[i0..i1];
            for ((o, &r), s) in col.iter_mut().zip(block).zip(&scale) {
                *o = s * if j < n { a.data[r * n + j] } else { b[r] };
            }
        }
    }
    qr_of_augmented(aug, n)
}

/// The reduction of several row blocks from their own reductions: `[R_j | c_j]` stacked for
/// every block `j` but `skip`, and reduced again. The least-squares problem of the stacked
/// reductions equals that of the blocks' rows (‖A x − b‖² = Σ_j ‖R_j x − c_j‖² + const), so a
/// k-fold cross-validation costs one QR of the data plus k small ones.
pub(crate) fn qr_reduce_blocks(
    blocks: &[(Mat<f64>, Vec<f64>)],
    skip: usize,
    n: usize,
) -> (Mat<f64>, Vec<f64>) {
    let rows: usize = blocks
        .iter()
        .enumerate()
        .filter(|(j, _)| *j != skip)
        .map(|(_, (r, _))| r.nrows())
        .sum();
    let mut aug = Mat::<f64>::zeros(rows, n + 1);
    let mut at = 0;
    for (_, (r, c)) in blocks.iter().enumerate().filter(|(j, _)| *j != skip) {
        for i in 0..r.nrows() {
            for j in 0..n {
                aug[(at + i, j)] = r[(i, j)];
            }
            aug[(at + i, n)] = c[i];
        }
        at += r.nrows();
    }
    qr_of_augmented(aug, n)
}

/// `R` and `c` from the in-place QR of an augmented matrix `[A | b]` with `n` columns in `A`.
fn qr_of_augmented(mut aug: Mat<f64>, n: usize) -> (Mat<f64>, Vec<f64>) {
    let m = aug.nrows();
    let size = m.min(n + 1);
    let bs = qr::recommended_block_size::<f64>(m, n + 1);
    let mut coeff = Mat::<f64>::zeros(bs, size);
    let mut mem = MemBuffer::new(qr::qr_in_place_scratch::<f64>(
        m,
        n + 1,
        bs,
        Par::Seq,
        Default::default(),
    ));
    qr::qr_in_place(
        aug.as_mut(),
        coeff.as_mut(),
        Par::Seq,
        MemStack::new(&mut mem),
        Default::default(),
    );
    let k = m.min(n);
    let r = Mat::<f64>::from_fn(k, n, |i, j| if j >= i { aug[(i, j)] } else { 0.0 });
    let c: Vec<f64> = (0..k).map(|i| aug[(i, n)]).collect();
    (r, c)
}

/// Solves `R x ≈ c` for the `k × n` upper-trapezoidal `R`: back substitution when full rank,
/// minimum norm via the SVD otherwise. Returns `(x, rank, singular values)`.
pub(crate) fn solve_reduced(
    r: &Mat<f64>,
    c: &[f64],
    rcond: f64,
) -> Result<(Vec<f64>, usize, Vec<f64>)> {
    let (k, n) = (r.nrows(), r.ncols());
    let mut s = faer::diag::Diag::<f64>::zeros(k.min(n));
    let mut u = Mat::<f64>::zeros(k, k.min(n));
    let mut v = Mat::<f64>::zeros(n, k.min(n));
    let mut mem = MemBuffer::new(svd_scratch::<f64>(
        k,
        n,
        ComputeSvdVectors::Thin,
        ComputeSvdVectors::Thin,
        Par::Seq,
        Default::default(),
    ));
    svd(
        r.as_ref(),
        s.as_mut(),
        Some(u.as_mut()),
        Some(v.as_mut()),
        Par::Seq,
        MemStack::new(&mut mem),
        Default::default(),
    )
    .map_err(|e| Error::Numerical(format!("SVD of R: {e:?}")))?;
    let sv: Vec<f64> = (0..k.min(n)).map(|i| s[i]).collect();
    let smax = sv.iter().cloned().fold(0.0, f64::max);
    let tol = rcond * smax;
    let rank = sv.iter().filter(|&&x| x > tol).count();
    let mut sorted = sv.clone();
    sorted.sort_by(|a, b| b.total_cmp(a));
    if rank == n && k == n {
        let mut x = vec![0.0; n];
        for i in (0..n).rev() {
            let mut acc = c[i];
            for (j, xj) in x.iter().enumerate().skip(i + 1) {
                acc -= r[(i, j)] * xj;
            }
            x[i] = acc / r[(i, i)];
        }
        return Ok((x, rank, sorted));
    }
    let mut x = vec![0.0; n];
    for (p, &sp) in sv.iter().enumerate() {
        if sp <= tol || sp == 0.0 {
            continue;
        }
        let mut utc = 0.0;
        for i in 0..k {
            utc += u[(i, p)] * c[i];
        }
        let f = utc / sp;
        for (j, xj) in x.iter_mut().enumerate() {
            *xj += v[(j, p)] * f;
        }
    }
    Ok((x, rank, sorted))
}

fn norm(v: impl Iterator<Item = f64>) -> f64 {
    v.map(|x| x * x).sum::<f64>().sqrt()
}

/// RE of Eq. 1 in percent: `‖u − û‖₂ / ‖u‖₂ · 100` (`None` when `‖u‖ = 0`).
pub fn relative_error_percent(data: &[f64], predicted: &[f64]) -> Option<f64> {
    let nu = norm(data.iter().copied());
    if nu == 0.0 {
        return None;
    }
    Some(norm(data.iter().zip(predicted).map(|(u, p)| u - p)) / nu * 100.0)
}

/// Statistics of `predicted` against `data` (no cross-validation).
pub fn stats(data: &[f64], predicted: &[f64]) -> FitStats {
    let n = data.len();
    let max_abs_error = data
        .iter()
        .zip(predicted)
        .map(|(u, p)| (u - p).abs())
        .fold(0.0, f64::max);
    let mean = if n > 0 {
        data.iter().sum::<f64>() / n as f64
    } else {
        0.0
    };
    let ss_tot: f64 = data.iter().map(|u| (u - mean) * (u - mean)).sum();
    let ss_res: f64 = data
        .iter()
        .zip(predicted)
        .map(|(u, p)| (u - p) * (u - p))
        .sum();
    FitStats {
        rows: n,
        re_percent: relative_error_percent(data, predicted),
        max_abs_error,
        r2: (ss_tot > 0.0).then(|| 1.0 - ss_res / ss_tot),
        cv_re_percent: None,
    }
}

/// Fits `target ≈ design · x` by weighted least squares (module docs).
pub fn least_squares(design: &Design, target: &[f64], opts: &FitOptions) -> Result<LeastSquares> {
    let m = design.rows;
    let n = design.cols;
    if m == 0 {
        return Err(Error::invalid("rows", 0, "at least one data row"));
    }
    check_vec("target", target, m)?;
    let w = opts.weights.as_deref();
    if let Some(w) = w {
        check_vec("weights", w, m)?;
        if let Some(k) = w.iter().position(|x| *x < 0.0) {
            return Err(Error::invalid(
                format!("weights row {}", k + 1),
                w[k],
                ">= 0",
            ));
        }
    }
    let rcond = match opts.rcond {
        Some(r) if r.is_finite() && r >= 0.0 => r,
        Some(r) => return Err(Error::invalid("rcond", r, "a finite number >= 0")),
        None => f64::EPSILON * m.max(n) as f64,
    };
    let all: Vec<usize> = (0..m).collect();
    let (r, c) = qr_reduce(design, target, w, &all);
    let (x, rank, sv) = solve_reduced(&r, &c, rcond)?;
    let mut warnings = Vec::new();
    if rank < n {
        warnings.push(format!(
            "rank-deficient design: rank {rank} of {n} terms (singular values below {:e} × \
             the largest); the minimum-norm solution is returned",
            rcond
        ));
    }
    let smin = if sv.len() == n {
        sv.last().copied().unwrap_or(0.0)
    } else {
        0.0
    };
    let condition_number = (smin > 0.0).then(|| sv[0] / smin);
    let predicted = design.predict(&x);
    let mut st = stats(target, &predicted);
    if opts.folds >= 2 && m >= opts.folds {
        // Fold f holds the rows i ≡ f (mod k). Each fold is reduced once; the training set
        // of fold f is the stack of the other folds' reductions (`qr_reduce_blocks`).
        let k = opts.folds;
        let blocks: Vec<(Mat<f64>, Vec<f64>)> = (0..k)
            .map(|f| {
                let rows: Vec<usize> = (f..m).step_by(k).collect();
                qr_reduce(design, target, w, &rows)
            })
            .collect();
        let mut cv = vec![0.0; m];
        for f in 0..k {
            let (rf, cf) = qr_reduce_blocks(&blocks, f, n);
            let (xf, _, _) = solve_reduced(&rf, &cf, rcond)?;
            for i in (f..m).step_by(k) {
                cv[i] = design.row(i).iter().zip(&xf).map(|(a, b)| a * b).sum();
            }
        }
        st.cv_re_percent = relative_error_percent(target, &cv);
    }
    Ok(LeastSquares {
        coefficients: x,
        rank,
        singular_values: sv,
        condition_number,
        warnings,
        predicted,
        stats: st,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A small deterministic generator (xorshift) for test data.
    pub(crate) fn rng(seed: u64) -> impl FnMut() -> f64 {
        let mut s = seed.max(1);
        move || {
            s ^= s << 13;
            s ^= s >> 7;
            s ^= s << 17;
            (s >> 11) as f64 / (1u64 << 53) as f64
        }
    }

    fn random_design(m: usize, n: usize, seed: u64) -> Design {
        let mut r = rng(seed);
        Design::new(m, n, (0..m * n).map(|_| 2.0 * r() - 1.0).collect()).unwrap()
    }

    /// Normal equations residual ‖Aᵀ(Ax − b)‖ ≤ c·ε·‖A‖²‖x‖ (faer's style: check the optimality
    /// condition, not stored numbers); tolerance ∝ ε·m·n.
    #[test]
    fn residual_is_orthogonal_to_the_columns() {
        for (m, n, seed) in [(50, 3, 1), (400, 8, 2), (1000, 12, 3)] {
            let a = random_design(m, n, seed);
            let mut r = rng(seed + 100);
            let b: Vec<f64> = (0..m).map(|_| r()).collect();
            let fit = least_squares(&a, &b, &FitOptions::default()).unwrap();
            assert_eq!(fit.rank, n);
            let res: Vec<f64> = fit.predicted.iter().zip(&b).map(|(p, b)| p - b).collect();
            let mut worst = 0.0f64;
            for j in 0..n {
                let g: f64 = (0..m).map(|i| a.row(i)[j] * res[i]).sum();
                worst = worst.max(g.abs());
            }
            let tol = 10.0 * f64::EPSILON * (m * n) as f64;
            assert!(worst < tol, "‖Aᵀr‖∞ = {worst} > {tol}");
        }
    }

    /// The cross-validation from stacked fold reductions equals the direct one (the training
    /// rows reduced from scratch) to rounding, with weights and with folds smaller than n.
    #[test]
    fn stacked_fold_reductions_equal_direct_training_fits() {
        for (m, n, k, seed) in [(400, 6, 5, 21), (37, 4, 3, 22), (12, 5, 4, 23)] {
            let a = random_design(m, n, seed);
            let mut r = rng(seed + 7);
            let b: Vec<f64> = (0..m).map(|_| r()).collect();
            let w: Vec<f64> = (0..m).map(|_| 0.5 + r()).collect();
            let rcond = f64::EPSILON * m as f64;
            let blocks: Vec<_> = (0..k)
                .map(|f| {
                    let rows: Vec<usize> = (f..m).step_by(k).collect();
                    qr_reduce(&a, &b, Some(&w), &rows)
                })
                .collect();
            for f in 0..k {
                let train: Vec<usize> = (0..m).filter(|i| i % k != f).collect();
                let (rd, cd) = qr_reduce(&a, &b, Some(&w), &train);
                let (xd, _, _) = solve_reduced(&rd, &cd, rcond).unwrap();
                let (rs, cs) = qr_reduce_blocks(&blocks, f, n);
                let (xs, _, _) = solve_reduced(&rs, &cs, rcond).unwrap();
                for (p, q) in xd.iter().zip(&xs) {
                    assert!((p - q).abs() <= 1e-10 * (1.0 + p.abs()), "{p} vs {q}");
                }
            }
        }
    }

    /// Noise-free synthetic data are recovered exactly (to cond·ε·n), with RE ≈ 0 and R² ≈ 1.
    #[test]
    fn exact_recovery_from_noise_free_data() {
        let (m, n) = (300, 6);
        let a = random_design(m, n, 7);
        let truth = [1.5, -2.0, 0.25, 0.0, 3.0, -0.125];
        let b = a.predict(&truth);
        let fit = least_squares(
            &a,
            &b,
            &FitOptions {
                folds: 5,
                ..Default::default()
            },
        )
        .unwrap();
        for (x, t) in fit.coefficients.iter().zip(truth) {
            assert!((x - t).abs() < 1e-13, "{x} vs {t}");
        }
        assert!(fit.stats.re_percent.unwrap() < 1e-11);
        assert!(fit.stats.cv_re_percent.unwrap() < 1e-11);
        assert!((fit.stats.r2.unwrap() - 1.0).abs() < 1e-14);
        assert!(fit.condition_number.unwrap() >= 1.0);
    }

    /// A duplicated column: rank n − 1, a warning, and the minimum-norm solution, which splits
    /// the coefficient equally between the two copies.
    #[test]
    fn rank_deficient_gives_minimum_norm() {
        let m = 100;
        let mut r = rng(11);
        let mut data = Vec::new();
        for _ in 0..m {
            let x = r();
            let y = r();
            data.extend([1.0, x, x, y]);
        }
        let a = Design::new(m, 4, data).unwrap();
        let b = a.predict(&[0.5, 2.0, 0.0, -1.0]);
        let fit = least_squares(&a, &b, &FitOptions::default()).unwrap();
        assert_eq!(fit.rank, 3);
        assert!(fit.rank_deficient());
        assert!(fit.condition_number.is_none());
        assert!(fit.warnings[0].contains("rank-deficient"));
        let x = &fit.coefficients;
        assert!(
            (x[1] - 1.0).abs() < 1e-12 && (x[2] - 1.0).abs() < 1e-12,
            "{x:?}"
        );
        assert!(
            (x[0] - 0.5).abs() < 1e-12 && (x[3] + 1.0).abs() < 1e-12,
            "{x:?}"
        );
        // Underdetermined: 2 rows, 3 terms.
        let a = Design::new(2, 3, vec![1.0, 0.0, 1.0, 0.0, 1.0, 0.0]).unwrap();
        let fit = least_squares(&a, &[2.0, 1.0], &FitOptions::default()).unwrap();
        assert_eq!(fit.rank, 2);
        let x = &fit.coefficients;
        assert!(
            (x[0] - 1.0).abs() < 1e-14 && (x[1] - 1.0).abs() < 1e-14 && (x[2] - 1.0).abs() < 1e-14
        );
    }

    /// Weights: a zero weight removes a row (same result as dropping it).
    #[test]
    fn weights_drop_rows() {
        let a = random_design(40, 3, 5);
        let mut r = rng(9);
        let b: Vec<f64> = (0..40).map(|_| r()).collect();
        let mut w = vec![1.0; 40];
        w[0] = 0.0;
        let fw = least_squares(
            &a,
            &b,
            &FitOptions {
                weights: Some(w),
                ..Default::default()
            },
        )
        .unwrap();
        let a2 = Design::new(39, 3, a.data[3..].to_vec()).unwrap();
        let f2 = least_squares(&a2, &b[1..], &FitOptions::default()).unwrap();
        for (x, y) in fw.coefficients.iter().zip(&f2.coefficients) {
            assert!((x - y).abs() < 1e-13);
        }
    }

    #[test]
    fn bad_input_is_an_error() {
        let a = random_design(5, 2, 1);
        assert!(least_squares(&a, &[1.0; 4], &FitOptions::default()).is_err());
        assert!(
            least_squares(&a, &[1.0, 2.0, f64::NAN, 0.0, 0.0], &FitOptions::default()).is_err()
        );
        let w = Some(vec![1.0, -1.0, 1.0, 1.0, 1.0]);
        assert!(
            least_squares(
                &a,
                &[1.0; 5],
                &FitOptions {
                    weights: w,
                    ..Default::default()
                }
            )
            .is_err()
        );
        assert!(Design::new(1, 2, vec![1.0, f64::INFINITY]).is_err());
        assert!(
            Design::new(0, 2, vec![])
                .and_then(|d| least_squares(&d, &[], &FitOptions::default()))
                .is_err()
        );
        // RE is None for a zero target, never NaN.
        let f = least_squares(&a, &[0.0; 5], &FitOptions::default()).unwrap();
        assert!(f.stats.re_percent.is_none());
    }
}
