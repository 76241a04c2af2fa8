//! The [`PressureLaws`] interface (per-Mach constants, per-component method choice, group
//! integration) and two closed-form laws for tests and benches ([`ConstantCp`],
//! [`PlainNewtonian`]). The configured methods ([`crate::MethodLaws`]) and the viscous laws
//! ([`crate::viscous::ViscousLaws`]) implement it; points, rates and sweeps run on it.

use crate::error::Result;
use crate::kernel::{GroupSums, PanelSet};
use crate::source::PartKind;

/// Pressure laws: per-Mach hoisted constants and the per-component integration.
pub trait PressureLaws: Sync {
    /// Constants hoisted per Mach number (Cp_max, ν(M∞), tables).
    type AtMach: Sync + Send;
    /// The resolved method choice of one component (windward and leeward laws).
    type Choice: Copy + Sync + Send;
    /// The constants at `mach` (an `Err` for a Mach number the laws cannot handle).
    fn at_mach(&self, mach: f64) -> Result<Self::AtMach>;
    /// The choice for a component named `name` of kind `kind`.
    fn choice(&self, name: &str, kind: PartKind) -> Self::Choice;
    /// Integrates group `g` of `set` at velocity direction `v` with `choice`.
    fn integrate(
        &self,
        k: &Self::AtMach,
        choice: Self::Choice,
        set: &PanelSet,
        g: usize,
        v: [f64; 3],
    ) -> GroupSums;
    /// As [`integrate`](Self::integrate), with the vehicle rotating at the non-dimensional
    /// body rates `rates_hat` = (p b/2V, q c/2V, r b/2V) about the moment reference: each
    /// panel at its local velocity ([`PanelSet::integrate_group_rotating`]). Used only for the
    /// rate derivatives ([`crate::rates`]).
    fn integrate_rotating(
        &self,
        k: &Self::AtMach,
        choice: Self::Choice,
        set: &PanelSet,
        g: usize,
        v: [f64; 3],
        rates_hat: [f64; 3],
    ) -> GroupSums;
}

/// A constant Cp on windward panels and another on leeward ones: the cost floor of the kernel
/// (streaming panels and summing forces), and a simple law for tests.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ConstantCp {
    /// Cp where sin δ > 0.
    pub windward: f64,
    /// Cp where sin δ ≤ 0.
    pub leeward: f64,
}

impl PressureLaws for ConstantCp {
    type AtMach = ();
    type Choice = ();
    fn at_mach(&self, _mach: f64) -> Result<()> {
        Ok(())
    }
    fn choice(&self, _name: &str, _kind: PartKind) {}
    fn integrate(&self, _k: &(), _c: (), set: &PanelSet, g: usize, v: [f64; 3]) -> GroupSums {
        let (w, l) = (self.windward, self.leeward);
        set.integrate_group(g, v, move |_| (w, false), move |_| (l, false))
    }
    fn integrate_rotating(
        &self,
        _k: &(),
        _c: (),
        set: &PanelSet,
        g: usize,
        v: [f64; 3],
        rates_hat: [f64; 3],
    ) -> GroupSums {
        let (w, l) = (self.windward, self.leeward);
        set.integrate_group_rotating(g, v, rates_hat, move |_| (w, false), move |_| (l, false))
    }
}

/// Newtonian Cp = 2 sin²δ windward, 0 leeward (no Mach dependence): a closed-form law for
/// tests that need inclination-dependent pressures without the `methods` module.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct PlainNewtonian;

impl PressureLaws for PlainNewtonian {
    type AtMach = ();
    type Choice = ();
    fn at_mach(&self, _mach: f64) -> Result<()> {
        Ok(())
    }
    fn choice(&self, _name: &str, _kind: PartKind) {}
    fn integrate(&self, _k: &(), _c: (), set: &PanelSet, g: usize, v: [f64; 3]) -> GroupSums {
        set.integrate_group(g, v, |s| (2.0 * s * s, false), |_| (0.0, false))
    }
    fn integrate_rotating(
        &self,
        _k: &(),
        _c: (),
        set: &PanelSet,
        g: usize,
        v: [f64; 3],
        rates_hat: [f64; 3],
    ) -> GroupSums {
        set.integrate_group_rotating(g, v, rates_hat, |s| (2.0 * s * s, false), |_| (0.0, false))
    }
}
