//! [`ForceModel`] for the `ahv-model/1` model files of `ahv-fit` (`ahv_fit::Model`): the one
//! place where the dynamics converts its radians and metres to the fits' degrees and kilometres
//! (`model_inputs`). Ranges missing from a model's validity block are unbounded.

use crate::model::{AirframeData, ForceCoefficients, ForceInputs, ForceModel, Interval, Validity};
use ahv_fit::{Model, ModelInputs, ModelOutputs};

/// The fit inputs (degrees, km) of dynamics inputs (radians, m).
pub fn model_inputs(x: &ForceInputs) -> ModelInputs {
    ModelInputs {
        mach: x.mach,
        alpha_deg: x.alpha_rad.to_degrees(),
        beta_deg: x.beta_rad.to_degrees(),
        de1_deg: x.de1_rad.to_degrees(),
        de2_deg: x.de2_rad.to_degrees(),
        dr_deg: x.dr_rad.to_degrees(),
        altitude_km: x.altitude_m / 1000.0,
        phi: x.phi,
    }
}

fn iv(r: Option<ahv_fit::model::Interval>, scale: f64) -> Interval {
    match r {
        Some(r) => Interval::new(r.min * scale, r.max * scale),
        None => Interval::new(f64::NEG_INFINITY, f64::INFINITY),
    }
}

/// The totals the equations of motion use, from a model evaluation.
pub fn force_coefficients(o: &ModelOutputs) -> ForceCoefficients {
    ForceCoefficients {
        c_lift: o.c_lift,
        c_drag: o.c_drag,
        c_side: o.c_side,
        c_roll: o.c_roll,
        c_pitch: o.c_pitch,
        c_yaw: o.c_yaw,
        c_thrust: o.c_thrust,
        fuel_flow_kg_s: o.fuel_flow,
    }
}

impl ForceModel for Model {
    fn coefficients(&self, x: &ForceInputs) -> ForceCoefficients {
        force_coefficients(&self.eval(&model_inputs(x)))
    }

    fn airframe(&self) -> AirframeData {
        let v = &self.vehicle;
        AirframeData {
            s_m2: v.s_m2,
            c_m: v.c_m,
            b_m: v.b_m,
            mass_kg: v.mass_kg,
            ix_kg_m2: v.ix_kg_m2,
            iy_kg_m2: v.iy_kg_m2,
            iz_kg_m2: v.iz_kg_m2,
            ixz_kg_m2: v.ixz_kg_m2,
        }
    }

    fn validity(&self) -> Validity {
        let v = &self.validity;
        let d = std::f64::consts::PI / 180.0;
        let de1 = iv(v.de1_deg, d);
        let de2 = iv(v.de2_deg, d);
        Validity {
            mach: iv(v.mach, 1.0),
            alpha_rad: iv(v.alpha_deg, d),
            beta_rad: iv(v.beta_deg, d),
            de_rad: Interval::new(de1.min.max(de2.min), de1.max.min(de2.max)),
            dr_rad: iv(v.dr_deg, d),
            altitude_m: iv(v.altitude_km, 1000.0),
            phi: iv(v.phi, 1.0),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::cases::{CLeReading, PaperEquations, TRIM_CASES_B};
    use crate::eom::{Vehicle6Dof, VehicleOptions};
    use crate::trim::{TrimOptions, TrimStatus, trim};
    use ahv_fit::Readings;
    use proptest::prelude::*;

    proptest! {
        /// The fit crate's `Model::paper` and this crate's independent transcription agree.
        #[test]
        fn paper_model_matches_independent_transcription(
            mach in 5.0f64..7.0, a in -2.0f64..10.0, b in -6.0f64..6.0, d1 in -20.0f64..20.0,
            d2 in -20.0f64..20.0, dr in -10.0f64..10.0, h in 25.0f64..35.0, t in 0.0f64..1.0,
        ) {
            let x = ForceInputs { mach, alpha_rad: a.to_radians(), beta_rad: b.to_radians(),
                de1_rad: d1.to_radians(), de2_rad: d2.to_radians(), dr_rad: dr.to_radians(),
                altitude_m: h * 1000.0, phi: t };
            for (readings, mine) in [
                (Readings::default(), PaperEquations::default()),
                (Readings { c_de_alpha_phi: -0.0063557, ..Readings::default() }, PaperEquations::reading_b_negative_kde()),
                (Readings { c_le: ahv_fit::paper::CLeReading::Ocr, ..Readings::default() }, PaperEquations { c_le: CLeReading::Ocr, ..PaperEquations::default() }),
            ] {
                let fit = Model::paper(&readings);
                let (p, q) = (ForceModel::coefficients(&fit, &x), mine.coefficients(&x));
                for (u, v) in [(p.c_lift, q.c_lift), (p.c_drag, q.c_drag), (p.c_side, q.c_side), (p.c_roll, q.c_roll),
                    (p.c_pitch, q.c_pitch), (p.c_yaw, q.c_yaw), (p.c_thrust, q.c_thrust), (p.fuel_flow_kg_s, q.fuel_flow_kg_s)] {
                    // Same polynomials summed in a different order: round-off only.
                    prop_assert!((u - v).abs() < 1e-12 * (1.0 + v.abs()), "{u} vs {v}");
                }
            }
        }
    }

    #[test]
    fn fit_paper_model_trims_at_table6() {
        let m = Model::paper(&Readings::default());
        let veh = Vehicle6Dof::from_model(&m, &VehicleOptions::default()).unwrap();
        for c in &TRIM_CASES_B {
            let r = trim(
                &veh,
                &m,
                c.speed_m_s,
                c.altitude_km * 1000.0,
                &TrimOptions::default(),
            )
            .unwrap();
            match c.expected {
                Some((a, e, t)) => {
                    assert_eq!(r.status, TrimStatus::Trimmed, "{}", c.name);
                    let root = r.root.unwrap();
                    assert!((root.alpha_rad.to_degrees() - a).abs() < 1e-3);
                    assert!((root.de_rad.to_degrees() - e).abs() < 1e-3);
                    assert!((root.phi - t).abs() < 1e-4);
                    assert!(r.residual.unwrap() < 1e-8);
                }
                None => assert_eq!(r.status, TrimStatus::NoEquilibrium, "{}", c.name),
            }
        }
    }

    #[test]
    fn printed_ixz_needs_opt_in() {
        let m = Model::paper(&Readings {
            ixz_kg_m2: 430.0,
            ..Readings::default()
        });
        assert!(Vehicle6Dof::from_model(&m, &VehicleOptions::default()).is_err());
        let o = VehicleOptions {
            allow_nonphysical_inertia: true,
            ..VehicleOptions::default()
        };
        assert!(Vehicle6Dof::from_model(&m, &o).is_ok());
    }
}
