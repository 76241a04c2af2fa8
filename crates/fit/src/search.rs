//! Model-structure search: for each of the twelve coefficients, the terms are chosen from a
//! candidate library by orthogonal matching pursuit, stopped by grouped K-fold
//! cross-validation, then fitted by the least squares of [`crate::fit_all`].
//!
//! **Library** (term texts over [`VARIABLES`], so the result is an ordinary `ahv-model/1`
//! file). Variables are centred on the middle of the data's range (`(mach-6)`,
//! `(alpha_deg-4)`, ...), which keeps the monomials well conditioned.
//! - Aerodynamic coefficients: all products of `(mach-m₀)`, `(alpha_deg-α₀)`,
//!   `(de1_deg+de2_deg)` (symmetric elevon), `beta_deg`, `(de1_deg-de2_deg)` (aileron) and
//!   `dr_deg` of total degree ≤ `degree`, filtered by the vehicle's left–right symmetry: under
//!   the joint flip (β, δr, δe1−δe2) → −(β, δr, δe1−δe2), C_Y, C_l and C_n are odd (only
//!   monomials of odd total degree in the three odd variables) and C_L, C_D, C_m even. Odd
//!   coefficients of a searched model are therefore exactly odd, for any data.
//! - Engine coefficients (Eqs. 8–12): products of `(mach*cos(beta_deg)-M₀)` (the paper's
//!   M = Ma cos β, even in β), `(alpha_deg-α₀)`, `(altitude_km-H₀)` and `(phi-φ₀)` of total
//!   degree ≤ `degree`; `(sqrt(mach*cos(beta_deg))-√M₀)` and its product with `(phi-φ₀)`; and hinges
//!   `(phi-k+abs(phi-k))` = 2 max(0, δT − k) at knots k (the interior δT levels of the data,
//!   at most seven, evenly picked), each times the products of the other three variables of
//!   degree ≤ `degree − 1`, for the kinks of the combustor's mode switch in δT; and sloped
//!   hinges at knots k + s (M − M₀), s in [`SLOPES`], each times 1 and the three centred
//!   variables, because the switches move with Mach.
//! - Fuel flow (Eq. 13): the engine library, every term times `mass_flow_scale` when the
//!   caller gives it: an expression ∝ ρ∞(H) V∞ (the facade builds one from US76, as
//!   `mach*exp(poly(altitude_km))`), because ṁ_f = δT f_st ṁ_air and ṁ_air ∝ ρ∞ V∞ A_c(Ma, α):
//!   no polynomial in H expresses the exponential density compactly.
//!
//! **Selection**: orthogonal matching pursuit (Pati, Rezaiifar & Krishnaprasad 1993; the
//! algorithm of `sklearn.linear_model.orthogonal_mp`) on unit-norm columns: start from the
//! empty set; at each step add the column most correlated with the residual, |x_jᵀ r|
//! (first index on ties), and refit all selected coefficients by least squares. The fit is the
//! Gram form (`orthogonal_mp_gram`): the Gram matrix G = XᵀX and Xᵀy are accumulated once, the
//! selected block's Cholesky factor is extended by one row per step, so no candidate is ever
//! refitted. A candidate linearly dependent on the selection (new Cholesky pivot ≤ 1e-10 of
//! its diagonal) is skipped.
//!
//! **Weights**: the aerodynamic drag is selected and fitted for its relative error (row
//! weights 1/C_D², [`weight_of`], `weight = "relative"` in the fits file): drag is smallest
//! near the trim, where the throttle balances it, so a uniform fit's absolute error of a few
//! thousandths is a large share of it there (9 % at Table 6 point 1 on the default vehicle,
//! 1.2 % weighted). The weighted Gram is XᵀWX (rows scaled by √w); the CV score of the drag is
//! then the relative one.
//!
//! **Stopping**: the number of terms k ≤ `max_terms` minimises the K-fold cross-validated
//! squared error, folds holding out whole grid lines: a row is in fold
//! (i_Ma + i_α) mod K, i_Ma and i_α its Mach and α level indices, so every held-out row has
//! training neighbours along both axes and the score measures interpolation between grid
//! lines, not memorisation of nodes. Per fold the training Gram is G − G_f and the held-out
//! error is y_fᵀy_f − 2βᵀX_fᵀy_f + βᵀG_fβ: no row is visited again. The smallest k within
//! 0.1 % (relative) or 1e-4 % RE of the best score is taken: the held-out error of the Gram
//! form cancels to ~√ε of ‖y_f‖ (1e-6 % RE), so closer scores are rounding, not structure.
//!
//! **Determinism**: rows are accumulated in fixed chunks of [`CHUNK`] rows whose partial Grams
//! are summed in chunk order (chunks in parallel with the `rayon` feature): the same bytes for
//! any thread count.
//!
//! Weak points: OMP is greedy (a pair of terms that only helps together may be missed); the
//! Gram form squares the library's condition number (the centring keeps it near 1e3 for cubic
//! libraries, so the normal equations keep ~10 digits); hinge knots sit on δT grid levels, so
//! the folds do not test between δT levels (the off-grid validation of the facade does).

use crate::error::{Error, Result};
use crate::fitset::{FitAll, FitSet, FitSpec, FitWeight, Table, TableKind, fit_all};
use crate::lstsq::FitOptions;
use crate::model::{COEFFICIENTS, VARIABLES, VehicleData};
pub use crate::records::CoefficientSearch;
use crate::terms::TermList;

/// Rows per accumulation chunk (fixed: the reduction order does not depend on threads).
pub const CHUNK: usize = 4096;

/// The default cap on terms per coefficient: 14, the fewest at which every engine
/// coefficient's held-out RE is at least half the paper structure's on the default vehicle's
/// Table 3 databases (12 leave C_Tc, C_Le and C_De just short; `docs/fit-search.md`).
pub const DEFAULT_MAX_TERMS: usize = 14;

/// Options of [`search_all`].
#[derive(Clone, Debug, PartialEq)]
pub struct SearchOptions {
    /// Most terms per coefficient (≥ 1).
    pub max_terms: usize,
    /// Total degree of the library's products (1–5).
    pub degree: u32,
    /// Cross-validation folds (≥ 2).
    pub folds: usize,
    /// An expression over [`VARIABLES`] proportional to ρ∞ V∞, multiplying the fuel-flow library
    /// (`None`: the plain engine library).
    pub mass_flow_scale: Option<String>,
}

impl Default for SearchOptions {
    fn default() -> Self {
        SearchOptions {
            max_terms: DEFAULT_MAX_TERMS,
            degree: 3,
            folds: 5,
            mass_flow_scale: None,
        }
    }
}

impl SearchOptions {
    /// Checks the ranges.
    ///
    /// # Errors
    /// [`Error::Invalid`] naming `max_terms`, `degree` or `folds`.
    pub fn check(&self) -> Result<()> {
        if !(1..=64).contains(&self.max_terms) {
            return Err(Error::invalid("max_terms", self.max_terms, "1 to 64"));
        }
        if !(1..=5).contains(&self.degree) {
            return Err(Error::invalid("degree", self.degree, "1 to 5"));
        }
        if !(2..=50).contains(&self.folds) {
            return Err(Error::invalid("folds", self.folds, "2 to 50"));
        }
        Ok(())
    }
}

/// The result of [`search_all`]: the twelve searches and the fits of the selected terms.
#[derive(Clone, Debug)]
pub struct SearchAll {
    /// Per coefficient ([`COEFFICIENTS`] order).
    pub searches: Vec<CoefficientSearch>,
    /// The selected terms as a fits file (fit it again with `ahv fit --fits`).
    pub set: FitSet,
    /// The least-squares fits of the selected terms (the model file is `fits.model`).
    pub fits: FitAll,
}

/// A fits file (`ahv fit --fits` TOML) of a set: the selected structures, reusable.
pub fn set_toml(set: &FitSet) -> String {
    let mut s = String::from(
        "# Term structures selected by `ahv fit --search` (orthogonal matching pursuit, \
         grouped cross-validation).\n",
    );
    for f in &set.fit {
        let table = match f.table {
            TableKind::Aero => "aero",
            TableKind::Engine => "engine",
        };
        let terms: Vec<String> = f.terms.iter().map(|t| format!("{t:?}")).collect();
        s.push_str(&format!(
            "\n[[fit]]\nname = {:?}\nequation = {:?}\ntable = {table:?}\ntarget = {:?}\nterms = [{}]\n",
            f.name,
            f.equation,
            f.target,
            terms.join(", ")
        ));
        if f.weight != FitWeight::Uniform {
            s.push_str(&format!("weight = {:?}\n", f.weight.as_str()));
        }
    }
    s
}

fn num(x: f64) -> String {
    // Shortest round-trip text, with a sign for centring: `(mach-6)`, `(alpha_deg+2)`.
    format!("{x}")
}

fn centred(var: &str, c: f64) -> String {
    if c == 0.0 {
        var.to_string()
    } else if c > 0.0 {
        format!("({var}-{})", num(c))
    } else {
        format!("({var}+{})", num(-c))
    }
}

/// All exponent vectors of `n` variables with total degree ≤ `d` (graded, then lexicographic).
fn exponents(n: usize, d: u32) -> Vec<Vec<u32>> {
    let mut out = vec![];
    for total in 0..=d {
        let mut e = vec![0u32; n];
        fn rec(k: usize, left: u32, e: &mut Vec<u32>, out: &mut Vec<Vec<u32>>) {
            if k + 1 == e.len() {
                e[k] = left;
                out.push(e.clone());
                return;
            }
            for p in (0..=left).rev() {
                e[k] = p;
                rec(k + 1, left - p, e, out);
            }
        }
        if n == 0 {
            if total == 0 {
                out.push(vec![]);
            }
            continue;
        }
        rec(0, total, &mut e, &mut out);
    }
    out
}

fn monomial(factors: &[String], e: &[u32]) -> String {
    let parts: Vec<String> = factors
        .iter()
        .zip(e)
        .filter(|(_, p)| **p > 0)
        .map(|(f, p)| {
            if *p == 1 {
                f.clone()
            } else {
                format!("{f}^{p}")
            }
        })
        .collect();
    if parts.is_empty() {
        "1".to_string()
    } else {
        parts.join("*")
    }
}

fn times(a: &str, b: &str) -> String {
    match (a, b) {
        ("1", _) => b.to_string(),
        (_, "1") => a.to_string(),
        _ => format!("{a}*{b}"),
    }
}

fn mid(t: &Table, col: &str) -> f64 {
    let c = t.column(col).unwrap_or(&[]);
    let lo = c.iter().cloned().fold(f64::INFINITY, f64::min);
    let hi = c.iter().cloned().fold(f64::NEG_INFINITY, f64::max);
    if lo <= hi {
        // Rounded to 1e-6 of the range for short texts.
        let m = 0.5 * (lo + hi);
        let q = ((hi - lo) * 1e-3).max(1e-12);
        let p = 10f64.powf(q.log10().floor());
        (m / p).round() * p
    } else {
        0.0
    }
}

/// Distinct values of a column, sorted.
fn levels(c: &[f64]) -> Vec<f64> {
    let mut v = c.to_vec();
    v.sort_by(f64::total_cmp);
    v.dedup();
    v
}

/// The symmetric aerodynamic library: `odd` selects the monomials odd under the flip.
pub fn aero_library(aero: &Table, degree: u32, odd: bool) -> Vec<String> {
    let f = [
        centred("mach", mid(aero, "mach")),
        centred("alpha_deg", mid(aero, "alpha_deg")),
        "(de1_deg+de2_deg)".to_string(),
        "beta_deg".to_string(),
        "(de1_deg-de2_deg)".to_string(),
        "dr_deg".to_string(),
    ];
    exponents(6, degree)
        .into_iter()
        .filter(|e| ((e[3] + e[4] + e[5]) % 2 == 1) == odd)
        .map(|e| monomial(&f, &e))
        .collect()
}

/// The hinge knots: interior δT levels of the data, at most seven, evenly picked.
pub fn knots(engine: &Table) -> Vec<f64> {
    let lv = levels(engine.column("phi").unwrap_or(&[]));
    if lv.len() < 3 {
        return vec![];
    }
    let inner = &lv[1..lv.len() - 1];
    let n = inner.len().min(7);
    (0..n)
        .map(|i| inner[(i * (inner.len() - 1)) / (n - 1).max(1)])
        .collect::<Vec<_>>()
        .into_iter()
        .fold(vec![], |mut v, k| {
            if v.last() != Some(&k) {
                v.push(k);
            }
            v
        })
}

/// Slopes dδT/dM of the sloped hinges of the engine library.
pub const SLOPES: [f64; 2] = [0.15, 0.3];

/// The engine library (Eqs. 8–12; the fuel-flow library is it times the mass-flow scale).
pub fn engine_library(engine: &Table, degree: u32) -> Vec<String> {
    let m_mid = {
        // M = Ma cos β: centre on the Mach mid-range.
        mid(engine, "mach")
    };
    let f = [
        centred("mach*cos(beta_deg)", m_mid),
        centred("alpha_deg", mid(engine, "alpha_deg")),
        centred("altitude_km", mid(engine, "altitude_km")),
        centred("phi", mid(engine, "phi")),
    ];
    let mut out: Vec<String> = exponents(4, degree)
        .into_iter()
        .map(|e| monomial(&f, &e))
        .collect();
    // √M centred on √M₀ (3 decimals): otherwise nearly constant, it would stand in for `1`.
    let root = format!(
        "(sqrt(mach*cos(beta_deg))-{})",
        num((m_mid.max(0.0).sqrt() * 1e3).round() / 1e3)
    );
    out.push(times(&root, &f[3]));
    out.push(root);
    let others = &f[..3];
    let ks = knots(engine);
    for &k in &ks {
        let h = format!("(phi-{0}+abs(phi-{0}))", num(k));
        for e in exponents(3, degree.saturating_sub(1)) {
            out.push(times(&h, &monomial(others, &e)));
        }
    }
    // Sloped hinges: the combustor's mode switches move to higher δT with Mach (thermal choking
    // near δT 0.25-0.55 rising ≈ 0.15 per Mach, the ram switch near 0.6-1 rising ≈ 0.3 per
    // Mach on the default engine), so knots k + s (M − M₀), each times 1 and the three
    // centred variables.
    for slope in SLOPES {
        for &k in &ks {
            let arg = format!("phi-{}*{}-{}", num(slope), f[0], num(k));
            let h = format!("({arg}+abs({arg}))");
            for e in exponents(3, 1.min(degree.saturating_sub(1))) {
                out.push(times(&h, &monomial(others, &e)));
            }
        }
    }
    out
}

/// The library of one coefficient.
pub fn library(name: &str, aero: &Table, engine: &Table, opts: &SearchOptions) -> Vec<String> {
    match name {
        "c_lift_a" | "c_drag_a" | "c_pitch_a" => aero_library(aero, opts.degree, false),
        "c_side" | "c_roll" | "c_yaw" => aero_library(aero, opts.degree, true),
        "fuel_flow" => {
            let lib = engine_library(engine, opts.degree);
            match &opts.mass_flow_scale {
                None => lib,
                Some(s) => lib.iter().map(|t| times(&format!("({s})"), t)).collect(),
            }
        }
        _ => engine_library(engine, opts.degree),
    }
}

/// Accumulated Gram data of one library over the folds.
struct Grams {
    p: usize,
    /// Per fold, the upper triangle stored full (p × p, row-major).
    g: Vec<Vec<f64>>,
    /// Per fold and target, Xᵀy (targets × p).
    b: Vec<Vec<Vec<f64>>>,
    /// Per fold and target, yᵀy.
    yy: Vec<Vec<f64>>,
}

impl Grams {
    fn zero(p: usize, folds: usize, targets: usize) -> Grams {
        Grams {
            p,
            g: vec![vec![0.0; p * p]; folds],
            b: vec![vec![vec![0.0; p]; targets]; folds],
            yy: vec![vec![0.0; targets]; folds],
        }
    }
    /// The full-data Gram and Xᵀy of target `t` (sum over folds, fold order).
    fn total(&self, t: usize) -> (Vec<f64>, Vec<f64>, f64) {
        let mut g = vec![0.0; self.p * self.p];
        let mut b = vec![0.0; self.p];
        let mut yy = 0.0;
        for f in 0..self.g.len() {
            g.iter_mut().zip(&self.g[f]).for_each(|(x, y)| *x += y);
            b.iter_mut().zip(&self.b[f][t]).for_each(|(x, y)| *x += y);
            yy += self.yy[f][t];
        }
        (g, b, yy)
    }
}

/// The fold of each row: (Mach level + α level) mod K.
pub fn fold_of_rows(table: &Table, folds: usize) -> Vec<usize> {
    let idx = |col: &str| -> Vec<usize> {
        let c = table.column(col).unwrap_or(&[]);
        let lv = levels(c);
        c.iter()
            .map(|v| lv.partition_point(|l| l < v))
            .collect::<Vec<_>>()
    };
    let (m, a) = (idx("mach"), idx("alpha_deg"));
    (0..table.rows())
        .map(|r| (m.get(r).copied().unwrap_or(0) + a.get(r).copied().unwrap_or(r)) % folds)
        .collect()
}

/// One set of targets of [`accumulate`] sharing row weights (`None`: all 1).
type TargetSet<'a> = (Vec<&'a [f64]>, Option<Vec<f64>>);

/// Accumulates the Grams of `terms` on `table` for each target set, rows in fold `fold[r]`: per
/// fold, chunks of [`CHUNK`] of its rows (in row order), the design X of a chunk evaluated
/// once, and per set the augmented design A = [X | Y] (each row scaled by √w when the set has
/// weights: the weighted Gram XᵀWX) and its AᵀA by faer's matmul (`Par::Seq`), summed in chunk
/// order.
fn accumulate(
    table: &Table,
    terms: &[String],
    sets: &[TargetSet<'_>],
    fold: &[usize],
    folds: usize,
) -> Result<Vec<Grams>> {
    use faer::linalg::matmul::matmul;
    use faer::{Accum, Mat, MatRef, Par};
    let list = TermList::from_strings(terms, &VARIABLES)?;
    let p = list.len();
    let n = table.rows();
    let zeros = vec![0.0; n];
    let cols: Vec<&[f64]> = VARIABLES
        .iter()
        .map(|v| table.column(v).unwrap_or(&zeros))
        .collect();
    let mut rows_of: Vec<Vec<usize>> = vec![vec![]; folds];
    for (r, f) in fold.iter().enumerate() {
        rows_of[*f].push(r);
    }
    let jobs: Vec<(usize, &[usize])> = rows_of
        .iter()
        .enumerate()
        .flat_map(|(f, rows)| rows.chunks(CHUNK).map(move |c| (f, c)))
        .collect();
    let chunk = |(f, rows): &(usize, &[usize])| -> Result<(usize, Vec<Mat<f64>>)> {
        let sub: Vec<Vec<f64>> = cols
            .iter()
            .map(|c| rows.iter().map(|&r| c[r]).collect())
            .collect();
        let refs: Vec<&[f64]> = sub.iter().map(Vec::as_slice).collect();
        let (m, x) = list.design_row_major(&refs)?;
        let mut out = Vec::with_capacity(sets.len());
        for (targets, weights) in sets {
            let q = p + targets.len();
            let mut a = Vec::with_capacity(m * q);
            for (k, &r) in rows.iter().enumerate() {
                // × 1 is exact: unweighted rows keep their bits.
                let s = weights.as_ref().map_or(1.0, |w| w[r].sqrt());
                a.extend(x[k * p..(k + 1) * p].iter().map(|v| v * s));
                a.extend(targets.iter().map(|y| y[r] * s));
            }
            let am = MatRef::from_row_major_slice(&a, m, q);
            let mut g = Mat::<f64>::zeros(q, q);
            matmul(
                g.as_mut(),
                Accum::Replace,
                am.transpose(),
                am,
                1.0,
                Par::Seq,
            );
            out.push(g);
        }
        Ok((*f, out))
    };
    #[cfg(feature = "rayon")]
    let parts: Vec<Result<(usize, Vec<Mat<f64>>)>> = {
        use rayon::prelude::*;
        jobs.par_iter().map(chunk).collect()
    };
    #[cfg(not(feature = "rayon"))]
    let parts: Vec<Result<(usize, Vec<Mat<f64>>)>> = jobs.iter().map(chunk).collect();
    let mut aug: Vec<Vec<Mat<f64>>> = sets
        .iter()
        .map(|(t, _)| {
            (0..folds)
                .map(|_| Mat::zeros(p + t.len(), p + t.len()))
                .collect()
        })
        .collect();
    for part in parts {
        let (f, gs) = part?;
        for (acc, g) in aug.iter_mut().zip(gs) {
            acc[f] += g;
        }
    }
    Ok(sets
        .iter()
        .zip(&aug)
        .map(|((targets, _), per_fold)| {
            let nt = targets.len();
            let mut total = Grams::zero(p, folds, nt);
            for (f, m) in per_fold.iter().enumerate() {
                for i in 0..p {
                    for j in 0..p {
                        // Symmetric by construction up to rounding: take the upper triangle.
                        let (a, b) = if i <= j { (i, j) } else { (j, i) };
                        total.g[f][i * p + j] = m[(a, b)];
                    }
                    for t in 0..nt {
                        total.b[f][t][i] = m[(i, p + t)];
                    }
                }
                for t in 0..nt {
                    total.yy[f][t] = m[(p + t, p + t)];
                }
            }
            total
        })
        .collect())
}

/// One step of an OMP path: the selected columns and their least-squares coefficients.
#[derive(Clone, Debug, PartialEq)]
pub struct OmpStep {
    /// Selected column indices, in selection order.
    pub support: Vec<usize>,
    /// Coefficients of the selected columns (same order).
    pub coefficients: Vec<f64>,
}

/// Orthogonal matching pursuit in Gram form: `g` the p × p Gram matrix (row-major) of
/// unit-norm columns, `b` = Xᵀy; at most `k` steps. Returns the path (one entry per step);
/// it ends early when every remaining column is linearly dependent on the selection or the
/// residual is orthogonal to all of them.
pub fn omp_gram(g: &[f64], b: &[f64], k: usize) -> Vec<OmpStep> {
    let p = b.len();
    let mut support: Vec<usize> = vec![];
    let mut excluded = vec![false; p];
    // Cholesky factor L (lower, row-major, support.len() square, grown by one row per step).
    let mut l: Vec<Vec<f64>> = vec![];
    let mut path = vec![];
    let mut beta: Vec<f64> = vec![];
    while support.len() < k.min(p) {
        // Correlations with the residual: c = b − G[:, S] β.
        let mut best: Option<(usize, f64)> = None;
        for j in 0..p {
            if excluded[j] || support.contains(&j) {
                continue;
            }
            let mut c = b[j];
            for (s, bs) in support.iter().zip(&beta) {
                c -= g[j * p + s] * bs;
            }
            let a = c.abs();
            if best.is_none_or(|(_, v)| a > v) {
                best = Some((j, a));
            }
        }
        let Some((j, corr)) = best else { break };
        if corr.partial_cmp(&0.0) != Some(std::cmp::Ordering::Greater) {
            break;
        }
        // New Cholesky row: L w = G[S, j], d = sqrt(G_jj − ‖w‖²).
        let n = support.len();
        let mut w = vec![0.0; n];
        for i in 0..n {
            let mut s = g[support[i] * p + j];
            for m in 0..i {
                s -= l[i][m] * w[m];
            }
            w[i] = s / l[i][i];
        }
        let d2 = g[j * p + j] - w.iter().map(|x| x * x).sum::<f64>();
        if d2.partial_cmp(&(1e-10 * g[j * p + j])) != Some(std::cmp::Ordering::Greater) {
            excluded[j] = true;
            continue;
        }
        w.push(d2.sqrt());
        l.push(w);
        support.push(j);
        // β = (L Lᵀ)⁻¹ b_S.
        let n = support.len();
        let mut z = vec![0.0; n];
        for i in 0..n {
            let mut s = b[support[i]];
            for m in 0..i {
                s -= l[i][m] * z[m];
            }
            z[i] = s / l[i][i];
        }
        let mut x = vec![0.0; n];
        for i in (0..n).rev() {
            let mut s = z[i];
            for m in i + 1..n {
                s -= l[m][i] * x[m];
            }
            x[i] = s / l[i][i];
        }
        beta = x;
        path.push(OmpStep {
            support: support.clone(),
            coefficients: beta.clone(),
        });
    }
    path
}

/// OMP on a dense matrix (`x` row-major, rows × p, columns used as given): the Gram form of
/// [`omp_gram`] on XᵀX and Xᵀy. The check against `sklearn.linear_model.orthogonal_mp`
/// (unit-norm columns) goes through this function.
///
/// # Errors
/// [`Error::Invalid`] when the sizes disagree.
pub fn omp(x: &[f64], rows: usize, y: &[f64], k: usize) -> Result<Vec<OmpStep>> {
    if rows == 0 || !x.len().is_multiple_of(rows) || y.len() != rows {
        return Err(Error::invalid(
            "omp: matrix",
            format!("{} values, {} rows, {} targets", x.len(), rows, y.len()),
            "rows × columns values and one target per row",
        ));
    }
    let p = x.len() / rows;
    let mut g = vec![0.0; p * p];
    let mut b = vec![0.0; p];
    for r in 0..rows {
        let row = &x[r * p..(r + 1) * p];
        for i in 0..p {
            for j in 0..p {
                g[i * p + j] += row[i] * row[j];
            }
            b[i] += row[i] * y[r];
        }
    }
    Ok(omp_gram(&g, &b, k))
}

/// Scales a Gram matrix and Xᵀy to unit-norm columns (`norms` the column norms; zero-norm
/// columns keep a zero row and column and are never selected).
fn scaled(g: &[f64], b: &[f64], norms: &[f64]) -> (Vec<f64>, Vec<f64>) {
    let p = norms.len();
    let inv: Vec<f64> = norms
        .iter()
        .map(|n| if *n > 0.0 { 1.0 / n } else { 0.0 })
        .collect();
    let mut gs = vec![0.0; p * p];
    for i in 0..p {
        for j in 0..p {
            gs[i * p + j] = g[i * p + j] * inv[i] * inv[j];
        }
    }
    let bs = b.iter().zip(&inv).map(|(b, s)| b * s).collect();
    (gs, bs)
}

/// Searches one library for several targets: per target, the selected column indices.
fn search_library(gr: &Grams, folds: usize, max_terms: usize) -> Vec<(Vec<usize>, Vec<f64>)> {
    let p = gr.p;
    let targets = gr.yy[0].len();
    let (g_all, _, _) = gr.total(0);
    let norms: Vec<f64> = (0..p).map(|j| g_all[j * p + j].max(0.0).sqrt()).collect();
    (0..targets)
        .map(|t| {
            let (_, b_all, yy_all) = gr.total(t);
            // Per fold: training path, held-out SSE per k.
            let mut sse = vec![0.0; max_terms];
            let mut reached = max_terms;
            for f in 0..folds {
                let gt: Vec<f64> = g_all.iter().zip(&gr.g[f]).map(|(a, b)| a - b).collect();
                let bt: Vec<f64> = b_all.iter().zip(&gr.b[f][t]).map(|(a, b)| a - b).collect();
                // Unit-norm columns of the training rows (OMP of the training design).
                let nf: Vec<f64> = (0..p).map(|j| gt[j * p + j].max(0.0).sqrt()).collect();
                let (gs, bs) = scaled(&gt, &bt, &nf);
                let path = omp_gram(&gs, &bs, max_terms);
                reached = reached.min(path.len());
                let (gf, bf, yyf) = (&gr.g[f], &gr.b[f][t], gr.yy[f][t]);
                for (k, step) in path.iter().enumerate() {
                    // Unscaled coefficients β_j / n_j.
                    let beta: Vec<f64> = step
                        .support
                        .iter()
                        .zip(&step.coefficients)
                        .map(|(j, c)| c / nf[*j])
                        .collect();
                    let mut e = yyf;
                    for (a, (&i, bi)) in step.support.iter().zip(&beta).enumerate() {
                        e -= 2.0 * bi * bf[i];
                        for (&j, bj) in step.support.iter().zip(&beta).skip(a) {
                            let w = if i == j { 1.0 } else { 2.0 };
                            e += w * bi * bj * gf[i * p + j];
                        }
                    }
                    sse[k] += e.max(0.0);
                }
            }
            let reached = reached.max(1);
            let cv: Vec<f64> = sse[..reached]
                .iter()
                .map(|e| {
                    if yy_all > 0.0 {
                        (e / yy_all).sqrt() * 100.0
                    } else {
                        0.0
                    }
                })
                .collect();
            // The fewest terms within 0.1 % (relative) of the best score, or within 1e-4 % RE
            // of it: the Gram-form held-out error cancels to ~√ε relative (1e-6 % RE), so
            // closer scores are rounding, not structure.
            let best = cv.iter().cloned().fold(f64::INFINITY, f64::min);
            let kbest = cv
                .iter()
                .position(|c| *c <= best * 1.001 + 1e-4)
                .unwrap_or(0);
            let (gs, bs) = scaled(&g_all, &b_all, &norms);
            let path = omp_gram(&gs, &bs, kbest + 1);
            let support = path.last().map(|s| s.support.clone()).unwrap_or_default();
            (support, cv)
        })
        .collect()
}

/// The row weights of a searched coefficient: the aerodynamic drag is fitted for its relative
/// error (it is smallest where the vehicle trims, and the trim throttle balances it there).
pub fn weight_of(name: &str) -> FitWeight {
    if name == "c_drag_a" {
        FitWeight::Relative
    } else {
        FitWeight::Uniform
    }
}

fn spec_target(name: &str) -> (&'static str, TableKind, &'static str) {
    match name {
        "c_lift_a" => ("Eq. 2", TableKind::Aero, "c_lift"),
        "c_drag_a" => ("Eq. 3", TableKind::Aero, "c_drag"),
        "c_side" => ("Eq. 4", TableKind::Aero, "c_side"),
        "c_roll" => ("Eq. 5", TableKind::Aero, "c_roll"),
        "c_pitch_a" => ("Eq. 6", TableKind::Aero, "c_pitch"),
        "c_yaw" => ("Eq. 7", TableKind::Aero, "c_yaw"),
        "c_thrust_c" => ("Eq. 8", TableKind::Engine, "c_thrust_c"),
        "c_thrust_n" => ("Eq. 9", TableKind::Engine, "c_thrust_n"),
        "c_lift_e" => ("Eq. 10", TableKind::Engine, "c_lift_e"),
        "c_drag_e" => ("Eq. 11", TableKind::Engine, "c_drag_e"),
        "c_pitch_e" => ("Eq. 12", TableKind::Engine, "c_pitch_e"),
        _ => ("Eq. 13", TableKind::Engine, "fuel_flow_kg_s"),
    }
}

/// Searches the structure of all twelve coefficients on the tables (`aero`: `ahv aero sweep`
/// columns, `engine`: `ok` rows of `ahv engine sweep`) and fits the selected terms
/// ([`fit_all`] with `fit_opts`).
///
/// # Errors
/// Bad options ([`SearchOptions::check`]), empty tables, a missing target column, a
/// mass-flow scale that does not parse or is not finite on a row.
pub fn search_all(
    aero: &Table,
    engine: &Table,
    vehicle: VehicleData,
    opts: &SearchOptions,
    fit_opts: &FitOptions,
) -> Result<SearchAll> {
    opts.check()?;
    for (t, which) in [(aero, "aero"), (engine, "engine")] {
        if t.rows() == 0 {
            return Err(Error::invalid(
                format!("{which} table"),
                "0 rows",
                "at least one data row",
            ));
        }
    }
    // Libraries shared by several targets: (library, table, coefficient names).
    let groups: [(&[&str], &Table); 4] = [
        (&["c_lift_a", "c_drag_a", "c_pitch_a"], aero),
        (&["c_side", "c_roll", "c_yaw"], aero),
        (
            &[
                "c_thrust_c",
                "c_thrust_n",
                "c_lift_e",
                "c_drag_e",
                "c_pitch_e",
            ],
            engine,
        ),
        (&["fuel_flow"], engine),
    ];
    let folds_aero = fold_of_rows(aero, opts.folds);
    let folds_engine = fold_of_rows(engine, opts.folds);
    let run = |(names, table): &(&[&str], &Table)| -> Result<Vec<(String, CoefficientSearch)>> {
        let lib = library(names[0], aero, engine, opts);
        let targets = names
            .iter()
            .map(|n| {
                let col = spec_target(n).2;
                table.column(col).map_err(|_| {
                    Error::invalid(
                        format!("search {n}: target column"),
                        format!("{col:?}"),
                        "a column of its table",
                    )
                })
            })
            .collect::<Result<Vec<_>>>()?;
        let fold = if std::ptr::eq(*table, aero) {
            &folds_aero
        } else {
            &folds_engine
        };
        // Targets sharing row weights share a Gram; the design is evaluated once for all.
        let mut classes: Vec<(FitWeight, Vec<usize>)> = vec![];
        for (k, n) in names.iter().enumerate() {
            let w = weight_of(n);
            match classes.iter_mut().find(|(c, _)| *c == w) {
                Some((_, ks)) => ks.push(k),
                None => classes.push((w, vec![k])),
            }
        }
        let sets = classes
            .iter()
            .map(|(w, ks)| {
                let ts: Vec<&[f64]> = ks.iter().map(|&k| targets[k]).collect();
                let weights = w.row_weights(&format!("search {}", names[ks[0]]), ts[0])?;
                Ok((ts, weights))
            })
            .collect::<Result<Vec<TargetSet<'_>>>>()?;
        let grams = accumulate(table, &lib, &sets, fold, opts.folds)?;
        let mut found: Vec<Option<(Vec<usize>, Vec<f64>)>> = vec![None; names.len()];
        for ((_, ks), gr) in classes.iter().zip(&grams) {
            for (&k, r) in ks
                .iter()
                .zip(search_library(gr, opts.folds, opts.max_terms))
            {
                found[k] = Some(r);
            }
        }
        Ok(names
            .iter()
            .zip(found.into_iter().flatten())
            .map(|(n, (support, cv))| {
                (
                    n.to_string(),
                    CoefficientSearch {
                        name: n.to_string(),
                        library: lib.len(),
                        terms: support.iter().map(|&j| lib[j].clone()).collect(),
                        cv_re_path_percent: cv,
                    },
                )
            })
            .collect())
    };
    #[cfg(feature = "rayon")]
    let done: Vec<Result<Vec<(String, CoefficientSearch)>>> = {
        use rayon::prelude::*;
        groups.par_iter().map(run).collect()
    };
    #[cfg(not(feature = "rayon"))]
    let done: Vec<Result<Vec<(String, CoefficientSearch)>>> = groups.iter().map(run).collect();
    let mut by_name = std::collections::BTreeMap::new();
    for d in done {
        for (n, s) in d? {
            by_name.insert(n, s);
        }
    }
    let searches: Vec<CoefficientSearch> = COEFFICIENTS
        .iter()
        .filter_map(|n| by_name.remove(*n))
        .collect();
    let set = FitSet {
        fit: searches
            .iter()
            .map(|s| {
                let (equation, table, target) = spec_target(&s.name);
                let weight = weight_of(&s.name);
                let how = match weight {
                    FitWeight::Uniform => "searched",
                    FitWeight::Relative => "searched, relative error",
                };
                FitSpec {
                    name: s.name.clone(),
                    equation: format!("{equation} ({how})"),
                    table,
                    target: target.to_string(),
                    terms: s.terms.clone(),
                    weight,
                }
            })
            .collect(),
        rate: vec![],
    };
    let mut fits = fit_all(aero, engine, &set, vehicle, fit_opts)?;
    fits.model.description = format!(
        "searched structures (OMP, ≤ {} terms, degree {}, {}-fold grouped CV) fitted on {} aero \
         rows and {} engine rows",
        opts.max_terms,
        opts.degree,
        opts.folds,
        aero.rows(),
        engine.rows()
    );
    Ok(SearchAll {
        searches,
        set,
        fits,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::collections::BTreeMap;

    /// A searched set's fits file reads back as the same set, the drag's relative weight
    /// included.
    #[test]
    fn set_toml_keeps_the_weights() {
        let spec = |name: &str| {
            let (equation, table, target) = spec_target(name);
            FitSpec {
                name: name.into(),
                equation: equation.into(),
                table,
                target: target.into(),
                terms: vec!["1".into(), "(alpha_deg-4)^2".into()],
                weight: weight_of(name),
            }
        };
        let set = FitSet {
            fit: COEFFICIENTS.iter().map(|n| spec(n)).collect(),
            rate: vec![],
        };
        let text = set_toml(&set);
        assert!(text.contains("weight = \"relative\""), "{text}");
        assert_eq!(FitSet::from_toml_str(&text).unwrap(), set);
    }

    #[test]
    fn libraries_respect_the_symmetry() {
        let mut cols = BTreeMap::new();
        for v in VARIABLES {
            cols.insert(v.to_string(), vec![1.0, 2.0, 3.0]);
        }
        let t = Table::new(cols).unwrap();
        let even = aero_library(&t, 3, false);
        let odd = aero_library(&t, 3, true);
        assert_eq!(even.len() + odd.len(), 84);
        // Every odd term flips sign under (β, δr, δe1−δe2) → −; every even one does not.
        let names = VARIABLES;
        let x = [6.3, 3.1, 2.2, 7.0, -4.0, 3.5, 30.0, 0.4];
        let mut xf = x;
        xf[2] = -x[2];
        xf[3] = x[4];
        xf[4] = x[3];
        xf[5] = -x[5];
        for (lib, sign) in [(&even, 1.0), (&odd, -1.0)] {
            let l = TermList::from_strings(lib, &names).unwrap();
            let (mut a, mut b) = (vec![0.0; l.len()], vec![0.0; l.len()]);
            l.eval_into(&x, &mut a);
            l.eval_into(&xf, &mut b);
            for (i, (a, b)) in a.iter().zip(&b).enumerate() {
                assert_eq!(*b, sign * a, "{}", lib[i]);
            }
        }
    }

    /// Tables whose targets are sparse combinations of library terms: the search finds exactly
    /// those terms (the CV stops there) and the fits reproduce the coefficients.
    #[test]
    fn search_recovers_planted_structures() {
        let mut a: BTreeMap<String, Vec<f64>> = BTreeMap::new();
        for mach in [5.0, 5.5, 6.0, 6.5, 7.0] {
            for alpha in [-2.0, 1.0, 4.0, 7.0, 10.0] {
                for beta in [-6.0, -2.0, 3.0, 6.0] {
                    for de1 in [-20.0, 0.0, 20.0] {
                        for de2 in [-20.0, 10.0] {
                            for dr in [-10.0, 0.0, 10.0] {
                                let (m, al) = (mach - 6.0, alpha - 4.0);
                                let row = [
                                    ("mach", mach),
                                    ("alpha_deg", alpha),
                                    ("beta_deg", beta),
                                    ("de1_deg", de1),
                                    ("de2_deg", de2),
                                    ("dr_deg", dr),
                                    ("c_lift", 0.1 + 0.02 * al + 0.003 * m * al),
                                    ("c_drag", 0.05 + 1e-4 * al * al),
                                    ("c_pitch", -0.01 * al + 5e-4 * (de1 + de2)),
                                    ("c_side", -0.01 * beta + 0.001 * beta * m),
                                    ("c_roll", 2e-4 * (de1 - de2) - 1e-3 * beta),
                                    ("c_yaw", 0.002 * beta + 1e-4 * dr * al),
                                ];
                                for (k, v) in row {
                                    a.entry(k.into()).or_default().push(v);
                                }
                            }
                        }
                    }
                }
            }
        }
        let mut e: BTreeMap<String, Vec<f64>> = BTreeMap::new();
        for mach in [5.0, 5.5, 6.0, 6.5, 7.0] {
            for alpha in [-2.0, 1.0, 4.0, 7.0, 10.0] {
                for h in [25.0, 27.0, 31.0, 35.0] {
                    for phi in [0.0, 0.25, 0.5, 0.75, 1.0] {
                        let k =
                            0.004 * (alpha - 4.0) + 0.01 * (phi - 0.5f64 + (phi - 0.5f64).abs());
                        let row = [
                            ("mach", mach),
                            ("alpha_deg", alpha),
                            ("beta_deg", 0.0),
                            ("altitude_km", h),
                            ("phi", phi),
                            ("c_thrust_c", k),
                            ("c_thrust_n", -0.01 + 1e-3 * (alpha - 4.0)),
                            ("c_lift_e", 0.01 * (h - 30.0)),
                            ("c_drag_e", 0.003),
                            ("c_pitch_e", 0.002 * (mach - 6.0)),
                            ("fuel_flow_kg_s", 2.0 * (phi - 0.5) + 0.1 * (alpha - 4.0)),
                        ];
                        for (k, v) in row {
                            e.entry(k.into()).or_default().push(v);
                        }
                    }
                }
            }
        }
        let (a, e) = (Table::new(a).unwrap(), Table::new(e).unwrap());
        let opts = SearchOptions {
            folds: 3,
            ..Default::default()
        };
        let s = search_all(
            &a,
            &e,
            VehicleData::paper(43.0),
            &opts,
            &FitOptions::default(),
        )
        .unwrap();
        let want: [(&str, &[&str]); 12] = [
            (
                "c_lift_a",
                &["1", "(alpha_deg-4)", "(mach-6)*(alpha_deg-4)"],
            ),
            ("c_drag_a", &["1", "(alpha_deg-4)^2"]),
            ("c_side", &["beta_deg", "(mach-6)*beta_deg"]),
            ("c_roll", &["beta_deg", "(de1_deg-de2_deg)"]),
            ("c_pitch_a", &["(alpha_deg-4)", "(de1_deg+de2_deg)"]),
            ("c_yaw", &["beta_deg", "(alpha_deg-4)*dr_deg"]),
            ("c_thrust_c", &["(alpha_deg-4)", "(phi-0.5+abs(phi-0.5))"]),
            ("c_thrust_n", &["1", "(alpha_deg-4)"]),
            ("c_lift_e", &["(altitude_km-30)"]),
            ("c_drag_e", &["1"]),
            ("c_pitch_e", &["(mach*cos(beta_deg)-6)"]),
            ("fuel_flow", &["(alpha_deg-4)", "(phi-0.5)"]),
        ];
        for ((name, terms), got) in want.iter().zip(&s.searches) {
            assert_eq!(&got.name, name);
            let mut g = got.terms.clone();
            g.sort();
            let mut w: Vec<String> = terms.iter().map(|t| t.to_string()).collect();
            w.sort();
            assert_eq!(g, w, "{name}: path {:?}", got.cv_re_path_percent);
        }
        let re = s
            .fits
            .model
            .coefficients()
            .get("c_lift_a")
            .unwrap()
            .re_percent;
        assert!(re.unwrap() < 1e-10);
    }

    #[test]
    fn omp_recovers_a_planted_sparse_model() {
        // 200 rows, 30 well-spread columns, y = 3 x_4 − 2 x_17 + 0.5 x_25 exactly.
        let (rows, p) = (200, 30);
        let mut x = vec![0.0; rows * p];
        let mut s: u64 = 12345;
        for v in x.iter_mut() {
            s = s
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            *v = ((s >> 11) as f64 / (1u64 << 53) as f64) - 0.5;
        }
        let y: Vec<f64> = (0..rows)
            .map(|r| 3.0 * x[r * p + 4] - 2.0 * x[r * p + 17] + 0.5 * x[r * p + 25])
            .collect();
        let path = omp(&x, rows, &y, 5).unwrap();
        let mut sup = path[2].support.clone();
        sup.sort();
        assert_eq!(sup, vec![4, 17, 25]);
        let c: BTreeMap<usize, f64> = path[2]
            .support
            .iter()
            .copied()
            .zip(path[2].coefficients.iter().copied())
            .collect();
        assert!((c[&4] - 3.0).abs() < 1e-10 && (c[&17] + 2.0).abs() < 1e-10);
        assert!((c[&25] - 0.5).abs() < 1e-10);
    }
}
