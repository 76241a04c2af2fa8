//! One flight condition evaluated directly (no superposition): [`PreparedState`] (the geometry
//! pass of one deflection state) and [`point_with`], [`point_report`]. Re-exported from
//! [`crate::sweep`].

use crate::coefficients::{Coefficients, Condition};
use crate::error::Result;
use crate::kernel::{BodySums, GroupSums, PanelSet, velocity_direction_geometry};
use crate::laws::PressureLaws;
use crate::report::{AeroPoint, AeroPointReport, PointInputs};
use crate::source::{MeshSource, push_component, validate_deflections};
use ahv_geometry::mesh::Deflections;
use std::collections::BTreeMap;

/// [`point_with`] at `inputs` given in interface units, as its report.
///
/// # Errors
/// As [`point_with`].
pub fn point_report<S: MeshSource + ?Sized, L: PressureLaws>(
    source: &S,
    laws: &L,
    inputs: &PointInputs,
) -> Result<AeroPointReport> {
    let point = point_with(source, laws, &inputs.condition(), &inputs.deflections())?;
    Ok(AeroPointReport {
        inputs: *inputs,
        altitude_km: None,
        point,
    })
}

/// One deflection state prepared for repeated evaluation: every component's panels in one
/// [`PanelSet`] (one group per component, in component order) with its resolved methods.
/// [`point_with`] is `prepare` + [`evaluate`](Self::evaluate); benches and batch callers keep
/// the prepared state and evaluate many flight conditions.
pub struct PreparedState<L: PressureLaws> {
    set: PanelSet,
    names: Vec<String>,
    choices: Vec<L::Choice>,
}

impl<L: PressureLaws> PreparedState<L> {
    /// The geometry pass at `deflections`.
    pub fn new<S: MeshSource + ?Sized>(
        source: &S,
        laws: &L,
        deflections: &Deflections,
    ) -> Result<Self> {
        validate_deflections(deflections)?;
        let reference = source.reference();
        let comps = source.components(deflections)?;
        let mut set = PanelSet::new();
        let mut choices = Vec::with_capacity(comps.len());
        let mut names = Vec::with_capacity(comps.len());
        for (c, comp) in comps.iter().enumerate() {
            push_component(&mut set, c, comp, &reference)?;
            choices.push(laws.choice(&comp.name, comp.kind));
            names.push(comp.name.clone());
        }
        Ok(PreparedState {
            set,
            names,
            choices,
        })
    }

    /// Number of panels integrated per condition.
    pub fn panel_count(&self) -> usize {
        self.set.len()
    }

    /// The panels, one group per component in component order.
    pub fn panel_set(&self) -> &PanelSet {
        &self.set
    }

    /// Component names, in group order.
    pub fn names(&self) -> &[String] {
        &self.names
    }

    /// The resolved method choice per component, in group order.
    pub fn choices(&self) -> &[L::Choice] {
        &self.choices
    }

    /// Per-component sums at one condition (constants `k` from [`PressureLaws::at_mach`] at
    /// `condition.mach`; the condition is not validated here).
    pub fn component_sums(&self, laws: &L, k: &L::AtMach, condition: &Condition) -> Vec<GroupSums> {
        let v = velocity_direction_geometry(condition.alpha_rad, condition.beta_rad);
        (0..self.names.len())
            .map(|g| laws.integrate(k, self.choices[g], &self.set, g, v))
            .collect()
    }

    /// The whole-vehicle body-axis sums and fallback count at one condition.
    pub fn total_sums(&self, laws: &L, k: &L::AtMach, condition: &Condition) -> GroupSums {
        let mut total = GroupSums::default();
        for r in self.component_sums(laws, k, condition) {
            total.sums.add(&r.sums);
            total.fallback_panels += r.fallback_panels;
            total.friction.add(&r.friction);
        }
        total
    }

    /// The full point result at one condition (validated).
    pub fn evaluate(&self, laws: &L, condition: &Condition) -> Result<AeroPoint> {
        condition.validate()?;
        let k = laws.at_mach(condition.mach)?;
        let (a, b) = (condition.alpha_rad, condition.beta_rad);
        let mut total = BodySums::default();
        let mut fallback_panels = 0;
        let mut components = BTreeMap::new();
        for (g, r) in self
            .component_sums(laws, &k, condition)
            .into_iter()
            .enumerate()
        {
            total.add(&r.sums);
            fallback_panels += r.fallback_panels;
            components.insert(
                self.names[g].clone(),
                Coefficients::from_body(&r.sums, a, b),
            );
        }
        Ok(AeroPoint {
            total: Coefficients::from_body(&total, a, b),
            components,
            fallback_panels,
            viscous: None,
            rates: None,
        })
    }
}

/// Evaluates one flight condition directly (no superposition): builds the components at
/// `deflections`, integrates each with its laws, adds them in component order.
pub fn point_with<S: MeshSource + ?Sized, L: PressureLaws>(
    source: &S,
    laws: &L,
    condition: &Condition,
    deflections: &Deflections,
) -> Result<AeroPoint> {
    condition.validate()?;
    PreparedState::new(source, laws, deflections)?.evaluate(laws, condition)
}
