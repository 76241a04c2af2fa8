//! Newtonian impact theory: `newtonian`, modified (Lees), Cp = Cp_max(M∞) sin²δ, and
//! `newtonian-plain`, Cp = 2 sin²δ.

use super::{MachConstants, PanelCp, PanelLaw};

/// `newtonian`: Cp = Cp_max(M∞) sin²δ.
#[derive(Clone, Copy, Debug)]
pub(super) struct Modified;

impl PanelLaw for Modified {
    #[inline(always)]
    fn cp_sin(&self, s: f64, k: &MachConstants) -> PanelCp {
        PanelCp::ok(k.free.newtonian(s))
    }
}

/// `newtonian-plain`: Cp = 2 sin²δ.
#[derive(Clone, Copy, Debug)]
pub(super) struct Plain;

impl PanelLaw for Plain {
    #[inline(always)]
    fn cp_sin(&self, s: f64, _k: &MachConstants) -> PanelCp {
        PanelCp::ok(2.0 * s * s)
    }
}
