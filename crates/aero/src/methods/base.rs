//! Constant-pressure options, usable on either side (bases, shadow, vacuum): `vacuum`
//! Cp_vac = −2/(γM²), `zero`, `base-high-mach` −1/M² (PDAS expansion 6, Tudat 4) and
//! `base-hyper-aero` (1/M²)(0.57/M² − 1) (the HYPER_AERO base relation).

use super::{MachConstants, PanelCp, PanelLaw};

/// `vacuum`: Cp = Cp_vac = −2/(γM²).
#[derive(Clone, Copy, Debug)]
pub(super) struct Vacuum;

impl PanelLaw for Vacuum {
    #[inline(always)]
    fn cp_sin(&self, _s: f64, k: &MachConstants) -> PanelCp {
        PanelCp::ok(k.free.cp_vac)
    }
}

/// `zero`: Cp = 0 (Newtonian shadow).
#[derive(Clone, Copy, Debug)]
pub(super) struct Zero;

impl PanelLaw for Zero {
    #[inline(always)]
    fn cp_sin(&self, _s: f64, _k: &MachConstants) -> PanelCp {
        PanelCp::ok(0.0)
    }
}

/// `base-high-mach`: Cp = −1/M².
#[derive(Clone, Copy, Debug)]
pub(super) struct HighMach;

impl PanelLaw for HighMach {
    #[inline(always)]
    fn cp_sin(&self, _s: f64, k: &MachConstants) -> PanelCp {
        let m = k.free.mach;
        PanelCp::ok(-1.0 / (m * m))
    }
}

/// `base-hyper-aero`: Cp = (1/M²)(0.57/M² − 1).
#[derive(Clone, Copy, Debug)]
pub(super) struct HyperAero;

impl PanelLaw for HyperAero {
    #[inline(always)]
    fn cp_sin(&self, _s: f64, k: &MachConstants) -> PanelCp {
        let m = k.free.mach;
        PanelCp::ok((0.57 / (m * m) - 1.0) / (m * m))
    }
}
