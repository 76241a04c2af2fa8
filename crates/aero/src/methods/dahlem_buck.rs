//! Dahlem–Buck (HABP form, gasdynamics-and-panels.md §2.3): `dahlem-buck`, Cp_DB·η with the
//! Mark IV Mach correction η = 1 + a δ_deg^n, and `dahlem-buck-uncorrected`, Cp_DB =
//! [1 + (sin 4δ)^{−3/4}] sin²δ with the bracket in [2, 5] and 2 sin²δ above 22.5°.

use super::table::{SinTable, segments};
use super::{FreeStream, MachConstants, PanelCp, PanelLaw};
use ahv_gas::table::PowTable;
use std::f64::consts::PI;

/// The per-Mach constants and tables of Dahlem–Buck.
#[derive(Clone, Debug)]
pub(super) struct Tables {
    /// Mark IV Mach-correction constant a.
    pub(super) a: f64,
    /// Mark IV Mach-correction exponent n.
    pub(super) n: f64,
    /// sin of the clamp angle (bracket 5 below it).
    pub(super) s_clamp: f64,
    /// sin 22.5° (bracket 2 above it).
    s_kink: f64,
    /// x ↦ x^{2+n} of the Dahlem–Buck small-angle law.
    pow: PowTable,
    /// s ↦ (δ_deg/s)^n below the clamp.
    ratio: DbRatio,
    corrected: SinTable,
    uncorrected: SinTable,
}

impl Tables {
    pub(super) fn new(f: &FreeStream) -> Self {
        let (a, n) = dahlem_buck_mach_correction(f.mach);
        let s_clamp = db_clamp_angle().sin();
        let s_kink = (PI / 8.0).sin();
        let asin = f64::asin;
        let corrected = SinTable::build(&segments(s_clamp, 1.0, &[s_kink, 0.9], None), |s| {
            direct(asin(s), a, n, true)
        });
        let uncorrected = SinTable::build(&segments(s_clamp, s_kink, &[], None), |s| {
            direct(asin(s), a, n, false)
        });
        Self {
            a,
            n,
            s_clamp,
            s_kink,
            pow: PowTable::new(2.0 + n),
            ratio: DbRatio::new(n),
            corrected,
            uncorrected,
        }
    }
}

/// `dahlem-buck`: with the Mark IV Mach correction.
#[derive(Clone, Copy, Debug)]
pub(super) struct Corrected;

impl PanelLaw for Corrected {
    #[inline(always)]
    fn cp_sin(&self, s: f64, k: &MachConstants) -> PanelCp {
        let t = &k.dahlem_buck;
        // η ≥ 0: above Mach ≈ 20 the Mark IV correction's a turns negative and would
        // drive a shallow windward panel below zero (the correlation's range ends there).
        if s < t.s_clamp {
            PanelCp::ok(db_small(s, t).max(0.0))
        } else {
            PanelCp::ok(t.corrected.eval(s).max(0.0))
        }
    }

    fn cp_direct(&self, d: f64, k: &MachConstants) -> Option<PanelCp> {
        let t = &k.dahlem_buck;
        (d > 0.0).then(|| PanelCp::ok(direct(d, t.a, t.n, true)))
    }
}

/// `dahlem-buck-uncorrected`: without the Mach correction.
#[derive(Clone, Copy, Debug)]
pub(super) struct Uncorrected;

impl PanelLaw for Uncorrected {
    #[inline(always)]
    fn cp_sin(&self, s: f64, k: &MachConstants) -> PanelCp {
        let t = &k.dahlem_buck;
        if s < t.s_clamp {
            PanelCp::ok(5.0 * s * s)
        } else if s <= t.s_kink {
            PanelCp::ok(t.uncorrected.eval(s))
        } else {
            PanelCp::ok(2.0 * s * s)
        }
    }

    fn cp_direct(&self, d: f64, k: &MachConstants) -> Option<PanelCp> {
        let t = &k.dahlem_buck;
        (d > 0.0).then(|| PanelCp::ok(direct(d, t.a, t.n, false)))
    }
}

/// Dahlem–Buck clamp angle: bracket 1 + (sin 4δ)^{−3/4} = 5 ⇔ sin 4δ = 4^{−4/3} (δ ≈ 2.265°).
pub(super) fn db_clamp_angle() -> f64 {
    4f64.powf(-4.0 / 3.0).asin() / 4.0
}

/// The Mark IV Mach-correction constants (a, n) of Dahlem–Buck.
pub fn dahlem_buck_mach_correction(mach: f64) -> (f64, f64) {
    let l = mach.ln();
    let a = (6.0 - 0.3 * mach) + (PI * (l - 0.588) / 1.20).sin();
    let n = -1.15 - 0.5 * (PI * (l - 0.916) / 3.29).sin();
    (a, n)
}

/// Dahlem–Buck (corrected) below the clamp angle: Cp = 5 s² (1 + a δ_deg^n), written as
/// 5s² + 5a·s^{2+n}·(δ_deg/s)^n so that tiny s gives 0, not 0·∞; s^{2+n} from the
/// exponent-split [`PowTable`] and the smooth (δ_deg/s)^n from its series (no `powf`,
/// `asin` per panel; [`db_small_direct`] is the reference, tested to 1e−10 relative).
#[inline(always)]
pub(super) fn db_small(s: f64, t: &Tables) -> f64 {
    5.0 * s * s + 5.0 * t.a * t.pow.eval(s) * t.ratio.eval(s)
}

/// (δ_deg/s)^n = (180/π)^n (asin s / s)^n for s below the Dahlem–Buck clamp (s ≤ 0.0396,
/// w = s² ≤ 1.6e−3), as its series R₀(1 + c₁w + c₂w² + c₃w³): with asin s/s = 1 + w/6 +
/// 3w²/40 + 5w³/112 + …, ln of it L = w/6 + a₄w² + a₆w³ (a₄ = 3/40 − 1/72,
/// a₆ = 5/112 − 1/80 + 1/648) and exp(nL) to third order. Truncation O(w⁴) ≤ 1e−11 relative.
#[derive(Clone, Copy, Debug)]
struct DbRatio {
    r0: f64,
    c: [f64; 3],
}

impl DbRatio {
    fn new(n: f64) -> Self {
        let a4 = 3.0 / 40.0 - 1.0 / 72.0;
        let a6 = 5.0 / 112.0 - 1.0 / 80.0 + 1.0 / 648.0;
        Self {
            r0: (180.0 / PI).powf(n),
            c: [
                n / 6.0,
                n * a4 + n * n / 72.0,
                n * a6 + n * n * a4 / 6.0 + n * n * n / 1296.0,
            ],
        }
    }

    #[inline(always)]
    fn eval(&self, s: f64) -> f64 {
        let w = s * s;
        self.r0 * (1.0 + w * (self.c[0] + w * (self.c[1] + w * self.c[2])))
    }
}

/// [`db_small`] by `powf` and `asin` (the test reference).
#[cfg(test)]
pub(super) fn db_small_direct(s: f64, t: &Tables) -> f64 {
    let ratio = s.asin().to_degrees() / s;
    5.0 * s * s + 5.0 * t.a * s.powf(2.0 + t.n) * ratio.powf(t.n)
}

/// The direct (untabulated) Dahlem–Buck Cp at δ with the Mach-correction constants (a, n).
fn direct(d: f64, a: f64, n: f64, corrected: bool) -> f64 {
    let s = d.sin();
    let base = if d > PI / 8.0 {
        2.0 * s * s
    } else {
        let bracket = (1.0 + (4.0 * d).sin().powf(-0.75)).clamp(2.0, 5.0);
        bracket * s * s
    };
    if corrected {
        base * (1.0 + a * d.to_degrees().powf(n)).max(0.0)
    } else {
        base
    }
}
