//! Uniform-grid piecewise-cubic tables for per-panel lookups (no transcendental functions per
//! evaluation: one multiply, one floor, one cubic).
//!
//! On each interval the cubic is the Lagrange interpolant through the four nearest samples
//! (shifted inward at the ends), so the error is O(h⁴ f'''') everywhere including the end
//! intervals; the table is continuous (C⁰), with O(h³) slope jumps.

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
}
