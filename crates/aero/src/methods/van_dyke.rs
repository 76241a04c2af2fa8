//! Van Dyke's unified hypersonic small-disturbance theory: `van-dyke`, δ²[(γ+1)/2 +
//! √(((γ+1)/2)² + 4/K²)], and `van-dyke-expansion`, (2δ²/(γK²))[(1 − ½(γ−1)|K|)^{2γ/(γ−1)} − 1]
//! floored at Cp_vac (fallback); K = √(M²−1) δ.

use super::{MachConstants, PanelCp, PanelLaw};

/// `van-dyke`: the compression.
#[derive(Clone, Copy, Debug)]
pub(super) struct Compression;

impl PanelLaw for Compression {
    #[inline(always)]
    fn cp_sin(&self, s: f64, k: &MachConstants) -> PanelCp {
        PanelCp::ok(van_dyke_compression(s.asin(), k.free.mach, k.free.gamma))
    }
}

/// `van-dyke-expansion`: the expansion, floored at Cp_vac.
#[derive(Clone, Copy, Debug)]
pub(super) struct Expansion;

impl PanelLaw for Expansion {
    #[inline(always)]
    fn cp_sin(&self, s: f64, k: &MachConstants) -> PanelCp {
        let cp = van_dyke_expansion(s.asin(), k.free.mach, k.free.gamma);
        if cp <= k.free.cp_vac {
            PanelCp::fell_back(k.free.cp_vac)
        } else {
            PanelCp::ok(cp)
        }
    }
}

fn van_dyke_compression(d: f64, m: f64, g: f64) -> f64 {
    let kk = (m * m - 1.0).sqrt() * d;
    let h = 0.5 * (g + 1.0);
    d * d * (h + (h * h + 4.0 / (kk * kk)).sqrt())
}

fn van_dyke_expansion(d: f64, m: f64, g: f64) -> f64 {
    let kk = (m * m - 1.0).sqrt() * d;
    let base = 1.0 - 0.5 * (g - 1.0) * kk.abs();
    if base <= 0.0 {
        return f64::NEG_INFINITY;
    }
    2.0 * d * d / (g * kk * kk) * (base.powf(2.0 * g / (g - 1.0)) - 1.0)
}
