//! Tangent wedge (gasdynamics-and-panels.md §2.4): `tangent-wedge`, the exact oblique shock at
//! θ = δ (detached → modified Newtonian), and `tangent-wedge-empirical`, the "infinite-Mach"
//! form M_ns = ((γ+1)/2)M sin δ + exp(−((γ+1)/4)M sin δ), Cp = 4(M_ns² − 1)/((γ+1)M²).

use super::table::{SinTable, segments};
use super::{FreeStream, MachConstants, PanelCp, PanelLaw};
use ahv_gas::Error;
use ahv_gas::oblique_shock::{ShockStatus, oblique_shock, theta_max};
use std::f64::consts::FRAC_PI_2;

/// The per-Mach constants and table of the exact tangent wedge.
#[derive(Clone, Debug)]
pub(super) struct Tables {
    /// sin θ_max (shock detachment).
    s_max: f64,
    table: SinTable,
}

impl Tables {
    pub(super) fn new(f: &FreeStream) -> Result<Self, Error> {
        let (t_max, _) = theta_max(f.mach, f.gamma)?;
        let s_max = t_max.sin();
        let asin = f64::asin;
        let table = SinTable::build(&segments(0.0, s_max, &[0.8 * s_max], Some(s_max)), |s| {
            direct(asin(s), f).cp
        });
        Ok(Self { s_max, table })
    }
}

/// `tangent-wedge`: the exact oblique shock.
#[derive(Clone, Copy, Debug)]
pub(super) struct Exact;

impl PanelLaw for Exact {
    #[inline(always)]
    fn cp_sin(&self, s: f64, k: &MachConstants) -> PanelCp {
        let t = &k.tangent_wedge;
        if s <= t.s_max {
            PanelCp::ok(t.table.eval(s))
        } else {
            PanelCp::fell_back(k.free.newtonian(s))
        }
    }

    fn cp_direct(&self, d: f64, k: &MachConstants) -> Option<PanelCp> {
        (d > 0.0).then(|| direct(d, &k.free))
    }
}

/// `tangent-wedge-empirical`: no detachment.
#[derive(Clone, Copy, Debug)]
pub(super) struct Empirical;

impl PanelLaw for Empirical {
    #[inline(always)]
    fn cp_sin(&self, s: f64, k: &MachConstants) -> PanelCp {
        PanelCp::ok(tangent_wedge_empirical(s, k.free.mach, k.free.gamma))
    }
}

/// The direct (untabulated) exact tangent wedge at δ.
fn direct(d: f64, f: &FreeStream) -> PanelCp {
    match oblique_shock(f.mach, d.clamp(0.0, FRAC_PI_2 - 1e-15), f.gamma) {
        Ok(sh) if sh.status == ShockStatus::Attached => PanelCp::ok(sh.cp),
        _ => PanelCp::fell_back(f.newtonian(d.sin())),
    }
}

#[inline]
fn tangent_wedge_empirical(s: f64, m: f64, g: f64) -> f64 {
    let x = m * s;
    let mns = 0.5 * (g + 1.0) * x + (-0.25 * (g + 1.0) * x).exp();
    4.0 * (mns * mns - 1.0) / ((g + 1.0) * m * m)
}
