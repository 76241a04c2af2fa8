//! Prandtl–Meyer expansion from the free stream (gasdynamics-and-panels.md §2.5):
//! `prandtl-meyer`, by |δ|; past ν_max → Cp_vac (fallback).

use super::table::{SinTable, segments};
use super::{FreeStream, MachConstants, PanelCp, PanelLaw};
use ahv_gas::prandtl_meyer::{expand_unchecked, nu_max};
use std::f64::consts::FRAC_PI_2;

/// The per-Mach constants and table of Prandtl–Meyer.
#[derive(Clone, Debug)]
pub(super) struct Tables {
    /// sin δ where the expansion reaches vacuum (−1 if it never does).
    s_vac: f64,
    table: SinTable,
}

impl Tables {
    pub(super) fn new(f: &FreeStream) -> Self {
        let turn_vac = nu_max(f.gamma) - f.nu_inf;
        let s_vac = if turn_vac < FRAC_PI_2 {
            -turn_vac.sin()
        } else {
            -1.0
        };
        let asin = f64::asin;
        // s from s_vac (or −1) to 0; the approach to vacuum is smooth (p ∝ Δν^7). Finer
        // segments next to δ = 0, where the expansion from a low M∞ varies on the scale ν(M∞).
        let table = SinTable::build(&segments(s_vac, 0.0, &[-0.9, -0.1, -0.02], None), |s| {
            direct(asin(s), f).cp
        });
        Self { s_vac, table }
    }
}

/// `prandtl-meyer`: the vacuum floor past ν_max.
#[derive(Clone, Copy, Debug)]
pub(super) struct PrandtlMeyer;

impl PanelLaw for PrandtlMeyer {
    #[inline(always)]
    fn cp_sin(&self, s: f64, k: &MachConstants) -> PanelCp {
        let t = &k.prandtl_meyer;
        if s >= t.s_vac {
            PanelCp::ok(t.table.eval(s).max(k.free.cp_vac))
        } else {
            PanelCp::fell_back(k.free.cp_vac)
        }
    }

    fn cp_direct(&self, d: f64, k: &MachConstants) -> Option<PanelCp> {
        (d < 0.0).then(|| direct(d, &k.free))
    }
}

/// The direct (untabulated) expansion by |δ|.
fn direct(d: f64, f: &FreeStream) -> PanelCp {
    let e = expand_unchecked(f.mach, d.abs(), f.gamma);
    if e.vacuum {
        PanelCp::fell_back(f.cp_vac)
    } else {
        PanelCp::ok(f.q_factor * (e.p2_p1 - 1.0))
    }
}
