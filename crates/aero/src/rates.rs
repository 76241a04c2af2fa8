//! Rate (damping) derivatives of the panel method: the vehicle rotating at body rates p, q, r
//! about its moment reference.
//!
//! ## Model (gasdynamics-and-panels.md §2.8)
//! A panel at r (geometry frame) of a vehicle flying at V along v̂ and turning at ω moves at
//! V v̂ + ω × (r − r_ref). In units of V, with the non-dimensional rates of the model files
//! p̂ = p b/2V, q̂ = q c/2V, r̂ = r b/2V (body axes x forward, y starboard, z down) and
//! P = diag(−1, 1, −1) from body to geometry axes:
//!
//! u = v̂ + (ω/V) × (r − r_ref),  ω/V = P (2p̂/b, 2q̂/c, 2r̂/b).
//!
//! The panel's inclination is sin δ = n̂·u/|u| and its pressure p − p∞ = |u|² q∞ Cp(sin δ)
//! (local dynamic pressure |u|² q∞; [`PanelSet::integrate_group_rotating`]). Quasi-steady:
//! no α̇ lag terms (a local-inclination method has no wake or flow history), and the laws
//! keep the free-stream Mach number (Cp at a given inclination changes weakly with Mach at
//! hypersonic speed; the local Mach number M|u| differs from M by O(rate)).
//!
//! The derivatives are central differences in each non-dimensional rate,
//! ∂C/∂q̂ = (C(+h) − C(−h))/2h, per component in component order (exactly additive, as the
//! coefficients are), then in wind axes at the point's α and β with
//! [`Coefficients::from_body`](crate::Coefficients::from_body). The step [`RATE_STEP`] = 1e-4 turns a panel at distance d from
//! the moment reference by 2·1e-4·d/c (or d/b) rad: 1.4e-3 rad at the nose of the paper vehicle
//! (c = 0.373 m, nose 2.6 m ahead of the centre of mass), 2.5e-4 rad on the winged-cone; a
//! flight rate of 0.05 rad/s is q̂ ≈ 5e-6 on the former. With Newtonian pressures every windward panel's
//! |u|² Cp = 2(n̂·u)² is quadratic in the rate and the difference is exact; with the other laws
//! the truncation error is O(h²) except where panels cross δ = 0 within ±h (the windward and
//! leeward laws meet with different slopes: the difference then averages the two slopes). The
//! tests show the step convergence and the closed forms the derivatives meet
//! (`tests/rates.rs`).
//!
//! ## Where it is weak
//! At β = 0 the paper mix's lateral derivatives are secants over ±h: the airframe's side faces
//! sit at δ = 0, where Dahlem–Buck grows as √δ against Prandtl–Meyer's linear expansion, so
//! C_l,p and C_n,r (and C_n,p, C_l,r) grow as h^(−1/2) (measured in the tests and
//! gasdynamics-and-panels.md §2.8); flat faces at α = 0 do the same to C_m,q.
//! Quasi-steady impact theory: the C_m,α̇ of a real flow (the lag of the shock layer) is not
//! modeled, so C_m,q here is the rotary derivative alone (Newtonian theory gives no α̇ term
//! either). Base and leeward panels keep their laws' small pressures: at α = 0 a sharp cone's
//! damping comes from its windward side only. Viscous points and sweeps differentiate the
//! pressures only ([`crate::viscous::ViscousLaws`]).

use crate::coefficients::Condition;
use crate::error::{Error, Result};
use crate::kernel::{BodySums, PanelSet, velocity_direction_geometry};
use crate::laws::PressureLaws;
use crate::point::PreparedState;
use crate::report::AeroPointReport;
use crate::source::MeshSource;
use ahv_geometry::mesh::Deflections;

pub use crate::report::RateDerivatives;

/// The default central-difference step in each non-dimensional rate.
pub const RATE_STEP: f64 = 1e-4;

/// Allowed steps (below 1e-7 round-off, about 1e-16/h of the coefficients, reaches 1e-9;
/// above 0.05 the rates are no longer small).
pub const RATE_STEP_RANGE: (f64, f64) = (1e-7, 0.05);

/// Checks `step` lies in [`RATE_STEP_RANGE`].
///
/// # Errors
/// [`Error::Invalid`] naming `rate_step`.
pub fn validate_step(step: f64) -> Result<()> {
    if !(step.is_finite() && step >= RATE_STEP_RANGE.0 && step <= RATE_STEP_RANGE.1) {
        return Err(Error::invalid(
            "rate_step",
            step,
            &format!("{} to {}", RATE_STEP_RANGE.0, RATE_STEP_RANGE.1),
        ));
    }
    Ok(())
}

/// The derivatives of one group's body-axis sums in (p̂, q̂, r̂) at velocity direction `v`, by
/// central differences of step `step`: index 0, 1, 2 for p̂, q̂, r̂.
#[allow(clippy::too_many_arguments)]
pub fn group_rate_sums<L: PressureLaws>(
    laws: &L,
    k: &L::AtMach,
    choice: L::Choice,
    set: &PanelSet,
    g: usize,
    v: [f64; 3],
    step: f64,
) -> [BodySums; 3] {
    let mut out = [BodySums::default(); 3];
    let inv = 1.0 / (2.0 * step);
    for (axis, d) in out.iter_mut().enumerate() {
        let mut r = [0.0; 3];
        r[axis] = step;
        let plus = laws.integrate_rotating(k, choice, set, g, v, r).sums;
        r[axis] = -step;
        let minus = laws.integrate_rotating(k, choice, set, g, v, r).sums;
        for j in 0..3 {
            d.f[j] = (plus.f[j] - minus.f[j]) * inv;
            d.m[j] = (plus.m[j] - minus.m[j]) * inv;
        }
    }
    out
}

/// Adds `b` to `a` rate by rate.
pub fn add_rate_sums(a: &mut [BodySums; 3], b: &[BodySums; 3]) {
    for (x, y) in a.iter_mut().zip(b) {
        x.add(y);
    }
}

impl<L: PressureLaws> PreparedState<L> {
    /// The whole-vehicle body-axis sums rotating at `rates_hat` = (p̂, q̂, r̂) (constants `k` from
    /// [`PressureLaws::at_mach`] at `condition.mach`; the condition is not validated here):
    /// the coefficients of a turning vehicle, e.g. to check the derivatives' linearity.
    pub fn total_sums_rotating(
        &self,
        laws: &L,
        k: &L::AtMach,
        condition: &Condition,
        rates_hat: [f64; 3],
    ) -> BodySums {
        let v = velocity_direction_geometry(condition.alpha_rad, condition.beta_rad);
        let mut total = BodySums::default();
        for (g, &choice) in self.choices().iter().enumerate() {
            total.add(
                &laws
                    .integrate_rotating(k, choice, self.panel_set(), g, v, rates_hat)
                    .sums,
            );
        }
        total
    }

    /// The rate derivatives at `condition` (validated) with central-difference step `step`.
    ///
    /// # Errors
    /// A bad condition or step; a Mach number the laws cannot handle.
    pub fn rate_derivatives(
        &self,
        laws: &L,
        condition: &Condition,
        step: f64,
    ) -> Result<RateDerivatives> {
        condition.validate()?;
        validate_step(step)?;
        let k = laws.at_mach(condition.mach)?;
        let v = velocity_direction_geometry(condition.alpha_rad, condition.beta_rad);
        let mut d = [BodySums::default(); 3];
        for (g, &choice) in self.choices().iter().enumerate() {
            let part = group_rate_sums(laws, &k, choice, self.panel_set(), g, v, step);
            add_rate_sums(&mut d, &part);
        }
        Ok(RateDerivatives::from_body(
            &d,
            condition.alpha_rad,
            condition.beta_rad,
            step,
        ))
    }
}

/// The rate derivatives of `source` at one condition and deflection state.
///
/// # Errors
/// As [`PreparedState::new`] and [`PreparedState::rate_derivatives`].
pub fn rate_derivatives<S: MeshSource + ?Sized, L: PressureLaws>(
    source: &S,
    laws: &L,
    condition: &Condition,
    deflections: &Deflections,
    step: f64,
) -> Result<RateDerivatives> {
    condition.validate()?;
    validate_step(step)?;
    PreparedState::new(source, laws, deflections)?.rate_derivatives(laws, condition, step)
}

impl AeroPointReport {
    /// The report with its rate derivatives at its own inputs (the keys of
    /// [`RateDerivatives`] join the JSON object). Pass the inviscid laws for a viscous report:
    /// the derivatives are the pressures' either way.
    ///
    /// # Errors
    /// As [`rate_derivatives`].
    pub fn with_rate_derivatives<S: MeshSource + ?Sized, L: PressureLaws>(
        mut self,
        source: &S,
        laws: &L,
        step: f64,
    ) -> Result<Self> {
        self.point.rates = Some(rate_derivatives(
            source,
            laws,
            &self.inputs.condition(),
            &self.inputs.deflections(),
            step,
        )?);
        Ok(self)
    }
}
