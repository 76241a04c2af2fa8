//! Compiled code for the paper's term structure.
//!
//! The twelve term lists of the built-in fit set (`data/fits.toml`: the structures of Eqs. 2–13
//! in reading "B" of `paper-model.md`) are the structure of the published model
//! ([`crate::Model::paper`] with the default readings) and of every `ahv fit` run with the
//! built-in set. For a model whose lists are exactly these (the parsed expressions compared, so
//! spacing does not matter), [`crate::Model::eval`] runs the kernel here: the 79 terms
//! written out as Rust, with the model's own coefficient values. Every other model runs the
//! expression DAG ([`crate::Model::eval_dag`]).
//!
//! **The same bits as the DAG and the per-term interpreter.** Each term is computed by the
//! operations the interpreter performs (`x^2` as `x·x` and `x^3` as `x·(x·x)`, which is what
//! `powi` does; `cos(beta_deg)` as `beta_deg.to_radians().cos()`; products left to right, as the
//! parser groups them), and each coefficient is the sum `0 + w₁t₁ + w₂t₂ + …` in term order.
//! IEEE multiplication is commutative, so `alpha_deg*mach` and `mach*alpha_deg` agree; grouping is
//! kept as written. The bit-identity tests of the models (`dag_tests.rs`: the paper model and fits
//! with random values on the built-in set, thousands of random points each) run through this
//! kernel.
//!
//! Why: the 6-DOF simulation evaluates the model four times per RK4 step; on this structure the
//! kernel takes ≈ 46 ns where the DAG takes ≈ 130 ns (`cargo bench --bench fit -- model_eval`:
//! `paper` and `paper_dag`).

use crate::fitsfile::FitSet;
use crate::model_data::{COEFFICIENTS, ModelInputs, ModelOutputs, VARIABLES};
use crate::terms::{Expr, TermList};
use std::sync::LazyLock;

/// The built-in set's twelve term lists, parsed ([`COEFFICIENTS`] order); `None` if the built-in
/// file failed to parse (a unit test rules that out), in which case no model uses the kernel.
static PAPER_STRUCTURE: LazyLock<Option<Vec<Vec<Expr>>>> = LazyLock::new(|| {
    let set = FitSet::from_toml_str(crate::fitsfile::BUILTIN_FITS_TOML).ok()?;
    COEFFICIENTS
        .iter()
        .map(|name| {
            let spec = set.get(name)?;
            let list = TermList::from_strings(&spec.terms, &VARIABLES).ok()?;
            Some(list.terms().iter().map(|t| t.expr.clone()).collect())
        })
        .collect()
});

/// Term counts of the paper structure, [`COEFFICIENTS`] order.
const LENS: [usize; 12] = [7, 6, 5, 6, 6, 7, 5, 8, 8, 4, 8, 9];

/// The paper structure's coefficient values, one array per coefficient.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct PaperKernel {
    lift_a: [f64; 7],
    drag_a: [f64; 6],
    side: [f64; 5],
    roll: [f64; 6],
    pitch_a: [f64; 6],
    yaw: [f64; 7],
    thrust_c: [f64; 5],
    thrust_n: [f64; 8],
    lift_e: [f64; 8],
    drag_e: [f64; 4],
    pitch_e: [f64; 8],
    fuel: [f64; 9],
}

/// `0 + w₀t₀ + w₁t₁ + …` in order (the interpreter's sum).
#[inline(always)]
fn dot<const N: usize>(w: &[f64; N], t: [f64; N]) -> f64 {
    let mut s = 0.0;
    for i in 0..N {
        s += w[i] * t[i];
    }
    s
}

fn array<const N: usize>(v: &[f64]) -> Option<[f64; N]> {
    v.try_into().ok()
}

impl PaperKernel {
    /// The kernel for a model whose twelve parsed term lists are `lists` with values `values`
    /// ([`COEFFICIENTS`] order), or `None` when the lists are not the paper structure.
    pub(crate) fn new(lists: &[TermList], values: [&[f64]; 12]) -> Option<PaperKernel> {
        let structure = PAPER_STRUCTURE.as_ref()?;
        if lists.len() != 12 {
            return None;
        }
        for ((list, want), n) in lists.iter().zip(structure).zip(LENS) {
            if list.len() != n || want.len() != n {
                return None;
            }
            if !list.terms().iter().zip(want).all(|(t, w)| t.expr == *w) {
                return None;
            }
        }
        Some(PaperKernel {
            lift_a: array(values[0])?,
            drag_a: array(values[1])?,
            side: array(values[2])?,
            roll: array(values[3])?,
            pitch_a: array(values[4])?,
            yaw: array(values[5])?,
            thrust_c: array(values[6])?,
            thrust_n: array(values[7])?,
            lift_e: array(values[8])?,
            drag_e: array(values[9])?,
            pitch_e: array(values[10])?,
            fuel: array(values[11])?,
        })
    }

    /// The twelve coefficients and the totals at `x` (term lists as in `data/fits.toml`).
    #[inline]
    pub(crate) fn eval(&self, x: &ModelInputs) -> ModelOutputs {
        let (ma, a, b) = (x.mach, x.alpha_deg, x.beta_deg);
        let (d1, d2, dr) = (x.de1_deg, x.de2_deg, x.dr_deg);
        let (h, p) = (x.altitude_km, x.phi);
        // Shared subexpressions: M = Ma cos β (Eqs. 8–13), squares, control sums.
        let m = ma * b.to_radians().cos();
        let (aa, mm, hh) = (a * a, m * m, h * h);
        let (dp, dm) = (d1 + d2, d1 - d2);
        let (d1s, d2s) = (d1 * d1, d2 * d2);
        let (ma_a, ma_b, ma_dr) = (a * ma, b * ma, ma * dr);
        let (m_a, m_p, a_p, a_b) = (m * a, m * p, a * p, a * b);
        let v = [
            // c_lift_a: 1, mach, alpha, alpha*mach, mach^2, alpha^2, (de1+de2)
            dot(&self.lift_a, [1.0, ma, a, ma_a, ma * ma, aa, dp]),
            // c_drag_a: 1, mach, alpha, alpha^2, (de1+de2), (de1^2+de2^2)
            dot(&self.drag_a, [1.0, ma, a, aa, dp, d1s + d2s]),
            // c_side: beta, beta*mach, alpha*beta, dr, mach*dr
            dot(&self.side, [b, ma_b, a_b, dr, ma_dr]),
            // c_roll: beta, mach*beta, dr, mach*dr, (de1-de2), mach*(de1-de2)
            dot(&self.roll, [b, ma_b, dr, ma_dr, dm, ma * dm]),
            // c_pitch_a: 1, mach, alpha, alpha^2, (de1+de2), mach*(de1+de2)
            dot(&self.pitch_a, [1.0, ma, a, aa, dp, ma * dp]),
            // c_yaw: beta*mach, alpha*beta, beta, dr, mach*dr, dr^3, (de1^2-de2^2)
            dot(
                &self.yaw,
                [ma_b, a_b, b, dr, ma_dr, dr * (dr * dr), d1s - d2s],
            ),
            // c_thrust_c: phi, phi*M, phi*alpha, phi*alpha^2, phi*M^2
            dot(&self.thrust_c, [p, m_p, a_p, p * aa, p * mm]),
            // c_thrust_n: 1, alpha, M, M*alpha, M^2, phi, alpha*phi, M*phi
            dot(&self.thrust_n, [1.0, a, m, m_a, mm, p, a_p, m_p]),
            // c_lift_e: 1, alpha, M, M*alpha, sqrt(M), phi, alpha*phi, M*phi
            dot(&self.lift_e, [1.0, a, m, m_a, m.sqrt(), p, a_p, m_p]),
            // c_drag_e: alpha, alpha^2, M*alpha, alpha*phi
            dot(&self.drag_e, [a, aa, m_a, a_p]),
            // c_pitch_e: 1, M, alpha, M^2, M*alpha, phi, alpha*phi, M*phi
            dot(&self.pitch_e, [1.0, m, a, mm, m_a, p, a_p, m_p]),
            // fuel_flow: phi, phi*alpha, phi*alpha^2, phi*H, phi*M, phi*alpha*H, phi*H^2,
            // phi*M*alpha, phi*M*H (products left to right)
            dot(
                &self.fuel,
                [
                    p,
                    a_p,
                    p * aa,
                    p * h,
                    m_p,
                    a_p * h,
                    p * hh,
                    m_p * a,
                    m_p * h,
                ],
            ),
        ];
        ModelOutputs::from_twelve(v)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_builtin_set_parses_into_the_kernel_structure() {
        let s = PAPER_STRUCTURE.as_ref().expect("built-in fits.toml parses");
        let lens: Vec<usize> = s.iter().map(Vec::len).collect();
        assert_eq!(lens, LENS);
    }
}
