//! The ACM empirical shadow (PDAS expansion option 11): `acm-empirical`,
//! Cp = max(δ_deg/(16M²), −1/M²).

use super::{MachConstants, PanelCp, PanelLaw};

/// `acm-empirical`.
#[derive(Clone, Copy, Debug)]
pub(super) struct AcmEmpirical;

impl PanelLaw for AcmEmpirical {
    #[inline(always)]
    fn cp_sin(&self, s: f64, k: &MachConstants) -> PanelCp {
        let m = k.free.mach;
        let d_deg = s.asin().to_degrees();
        PanelCp::ok((d_deg / (16.0 * m * m)).max(-1.0 / (m * m)))
    }
}
