//! Uniform-grid piecewise-cubic tables for per-panel lookups (no transcendental functions per
//! evaluation: one multiply, one floor, one cubic).
//!
//! On each interval the cubic is the Lagrange interpolant through the four nearest samples
//! (shifted inward at the ends), so the error is O(h⁴ f'''') everywhere including the end
//! intervals; the table is continuous (C⁰), with O(h³) slope jumps.
//!
//! [`PowTable`] (x^p) and [`LnTable`] (ln x) split x into its binary exponent and mantissa
//! (read from the bits) and tabulate only the mantissa on [1, 2], so that power laws with a
//! singular derivative at 0 (Dahlem–Buck's δ^{2+n}, the slender cone's δ² ln δ) cost a table
//! lookup, not a `powf`/`ln`, per panel; both agree with the library functions to ≈ 1e−12.

/// A function of one variable tabulated on a uniform grid, cubic per interval.
#[derive(Clone, Debug, PartialEq)]
pub struct UniformCubic {
    x0: f64,
    x1: f64,
    inv_h: f64,
    /// Per interval: y = c[0] + u (c[1] + u (c[2] + u c[3])), u ∈ [0, 1].
    coef: Vec<[f64; 4]>,
}

impl UniformCubic {
    /// Builds the table from samples `ys[i] = f(x0 + i (x1 − x0)/(n − 1))`, `n = ys.len() ≥ 4`.
    ///
    /// # Panics
    /// If fewer than 4 samples are given or `x1 <= x0` (a bug in the caller).
    pub fn from_samples(x0: f64, x1: f64, ys: &[f64]) -> Self {
        assert!(
            ys.len() >= 4 && x1 > x0,
            "UniformCubic needs >= 4 samples on x0 < x1"
        );
        let n = ys.len();
        let intervals = n - 1;
        let mut coef = Vec::with_capacity(intervals);
        for i in 0..intervals {
            // Stencil start: i−1, clamped so that the four nodes exist.
            let start = i.saturating_sub(1).min(n - 4);
            let offs = [0, 1, 2, 3].map(|k| (start + k) as f64 - i as f64);
            let mut c = [0.0; 4];
            for k in 0..4 {
                // Basis polynomial L_k(u) = Π_{j≠k} (u − p_j)/(p_k − p_j), expanded.
                let mut poly = [1.0, 0.0, 0.0, 0.0];
                let mut denom = 1.0;
                for j in 0..4 {
                    if j == k {
                        continue;
                    }
                    // poly *= (u − p_j)
                    let p = offs[j];
                    let mut next = [0.0; 4];
                    for d in 0..3 {
                        next[d + 1] += poly[d];
                        next[d] -= p * poly[d];
                    }
                    poly = next;
                    denom *= offs[k] - p;
                }
                let w = ys[start + k] / denom;
                for d in 0..4 {
                    c[d] += w * poly[d];
                }
            }
            coef.push(c);
        }
        Self {
            x0,
            x1,
            inv_h: intervals as f64 / (x1 - x0),
            coef,
        }
    }

    /// Lower end of the table.
    pub fn x_min(&self) -> f64 {
        self.x0
    }

    /// Upper end of the table.
    pub fn x_max(&self) -> f64 {
        self.x1
    }

    /// The interpolated value at `x`, clamped to the table's range.
    #[inline]
    pub fn eval(&self, x: f64) -> f64 {
        let t = ((x - self.x0) * self.inv_h).max(0.0);
        let last = self.coef.len() - 1;
        // `as usize` saturates; NaN maps to 0 (callers never pass NaN).
        let i = (t as usize).min(last);
        let u = t - i as f64;
        let c = &self.coef[i];
        c[0] + u * (c[1] + u * (c[2] + u * c[3]))
    }
}

/// Exponent and mantissa of a positive normal `x`: `x = 2^e · m`, `m ∈ [1, 2)`.
#[inline]
fn split_exponent(x: f64) -> (i64, f64) {
    let bits = x.to_bits();
    let e = ((bits >> 52) & 0x7ff) as i64 - 1023;
    let m = f64::from_bits((bits & ((1u64 << 52) - 1)) | (1023u64 << 52));
    (e, m)
}

/// Intervals of the mantissa tables of [`PowTable`] and [`LnTable`] (error ≈ 1e-12 relative).
const MANTISSA_INTERVALS: usize = 512;

/// Smallest binary exponent the per-exponent table of [`PowTable`] covers (x ≥ 2^−64 ≈ 5e−20);
/// below it, and above 1, [`PowTable::eval`] calls `powf`.
const POW_MIN_EXPONENT: i64 = -64;
/// 2^−64.
const POW_MIN_X: f64 = 1.0 / 18_446_744_073_709_551_616.0;

/// x^p for x ∈ (0, 1] without `powf` per call: with x = 2^e·m (m ∈ [1, 2), read from the bits),
/// x^p = (2^p)^e · m^p, the first factor from a table over e ∈ [−64, 0] and m^p from a
/// [`UniformCubic`] on [1, 2] (512 intervals, ≈ 1e−12 relative; tested against `powf`).
/// Used for the Dahlem–Buck small-angle law, Cp ∝ δ^{2+n} with a per-Mach exponent.
#[derive(Clone, Debug, PartialEq)]
pub struct PowTable {
    p: f64,
    /// `pow2[k] = 2^(−k p)`.
    pow2: Vec<f64>,
    mantissa: UniformCubic,
}

impl PowTable {
    /// The table of x ↦ x^p (any finite p).
    ///
    /// # Panics
    /// If `p` is not finite (a bug in the caller: the exponents are per-Mach constants).
    pub fn new(p: f64) -> Self {
        assert!(p.is_finite(), "PowTable needs a finite exponent");
        let pow2 = (0..=-POW_MIN_EXPONENT)
            .map(|k| 2f64.powf(-(k as f64) * p))
            .collect();
        let ys: Vec<f64> = (0..=MANTISSA_INTERVALS)
            .map(|j| (1.0 + j as f64 / MANTISSA_INTERVALS as f64).powf(p))
            .collect();
        Self {
            p,
            pow2,
            mantissa: UniformCubic::from_samples(1.0, 2.0, &ys),
        }
    }

    /// The exponent p.
    pub fn exponent(&self) -> f64 {
        self.p
    }

    /// x^p; `powf` outside [2^−64, 1] (and for NaN).
    #[inline]
    pub fn eval(&self, x: f64) -> f64 {
        if !(POW_MIN_X..=1.0).contains(&x) {
            return x.powf(self.p);
        }
        let (e, m) = split_exponent(x);
        self.pow2[(-e) as usize] * self.mantissa.eval(m)
    }
}

/// ln x without `ln` per call: with x = 2^e·m (m ∈ [1, 2)), ln x = e ln 2 + ln m, ln m from a
/// [`UniformCubic`] on [1, 2] (512 intervals, ≈ 2e−12 absolute; tested against `ln`). Used for
/// the slender-body cone law, Cp ∝ δ² ln δ. Zero, subnormal, infinite and NaN arguments go to `ln`.
#[derive(Clone, Debug, PartialEq)]
pub struct LnTable {
    mantissa: UniformCubic,
}

impl Default for LnTable {
    fn default() -> Self {
        Self::new()
    }
}

impl LnTable {
    /// The table (about 16 kB).
    pub fn new() -> Self {
        let ys: Vec<f64> = (0..=MANTISSA_INTERVALS)
            .map(|j| (1.0 + j as f64 / MANTISSA_INTERVALS as f64).ln())
            .collect();
        Self {
            mantissa: UniformCubic::from_samples(1.0, 2.0, &ys),
        }
    }

    /// ln x.
    #[inline]
    pub fn eval(&self, x: f64) -> f64 {
        if !(x.is_normal() && x > 0.0) {
            return x.ln();
        }
        let (e, m) = split_exponent(x);
        e as f64 * std::f64::consts::LN_2 + self.mantissa.eval(m)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    #[test]
    fn reproduces_cubics_exactly_and_converges_fourth_order() {
        // A cubic is reproduced to rounding by a four-point interpolant.
        let f = |x: f64| 1.0 - 2.0 * x + 0.5 * x * x * x;
        let ys: Vec<f64> = (0..11).map(|i| f(i as f64 * 0.1)).collect();
        let t = UniformCubic::from_samples(0.0, 1.0, &ys);
        for k in 0..=100 {
            let x = k as f64 * 0.01;
            assert_relative_eq!(t.eval(x), f(x), epsilon = 1e-14);
        }
        // sin on [0, 1]: error ≈ h⁴/24·|f''''|·(stencil factor) ≤ 1e-6 at h = 0.05.
        let ys: Vec<f64> = (0..21).map(|i| (i as f64 * 0.05).sin()).collect();
        let t = UniformCubic::from_samples(0.0, 1.0, &ys);
        for k in 0..=1000 {
            let x = k as f64 * 1e-3;
            assert!((t.eval(x) - x.sin()).abs() < 1e-6);
        }
    }

    #[test]
    fn pow_table_matches_powf() {
        for p in [0.3, 0.48, 0.85, 1.0, 2.5, -0.7] {
            let t = PowTable::new(p);
            let mut worst = 0.0f64;
            for k in 0..=20_000 {
                // x from 1e-21 to 1, log-spaced, off the binary boundaries and on them.
                let x = 10f64.powf(-21.0 * k as f64 / 20_000.0);
                for x in [x, 2f64.powi(-(k % 70))] {
                    let r = x.powf(p);
                    worst = worst.max((t.eval(x) - r).abs() / r);
                }
            }
            assert!(worst < 1e-11, "p {p}: worst relative error {worst:e}");
            assert_eq!(t.eval(1.0), 1.0);
            assert!(t.eval(f64::NAN).is_nan());
        }
    }

    #[test]
    fn ln_table_matches_ln() {
        let t = LnTable::new();
        let mut worst = 0.0f64;
        for k in 0..=20_000 {
            let x = 10f64.powf(-300.0 + 600.0 * k as f64 / 20_000.0);
            for x in [x, 2f64.powi(k % 200 - 100), 1.0 + k as f64 * 5e-5] {
                worst = worst.max((t.eval(x) - x.ln()).abs());
            }
        }
        assert!(worst < 1e-11, "worst absolute error {worst:e}");
        assert_eq!(t.eval(1.0), 0.0);
        assert_eq!(t.eval(0.0), f64::NEG_INFINITY);
        assert!(t.eval(-1.0).is_nan());
    }
}
