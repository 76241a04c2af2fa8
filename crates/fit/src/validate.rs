//! Off-grid validation of a fitted model: the RE of Eq. 1 and the largest error, per
//! coefficient, on a validation set that was not fitted (the facade computes it with the same
//! aerodynamic and engine code at seeded random points inside the fitted box, off the grid
//! nodes).
//!
//! The tables have the columns of the fit tables ([`crate::fitset::Table`]: `mach`,
//! `alpha_deg`, ..., and the targets `c_lift`, ..., `fuel_flow_kg_s`); aerodynamic
//! coefficients are checked on the aero table, engine coefficients on the engine table.

use crate::fitset::Table;
use crate::model::{COEFFICIENTS, Model, ModelInputs, VARIABLES};
pub use crate::records::CoefficientValidation;
use std::collections::BTreeMap;

/// The target column of each coefficient and whether it reads the engine table.
pub fn target_of(name: &str) -> (&'static str, bool) {
    match name {
        "c_lift_a" => ("c_lift", false),
        "c_drag_a" => ("c_drag", false),
        "c_side" => ("c_side", false),
        "c_roll" => ("c_roll", false),
        "c_pitch_a" => ("c_pitch", false),
        "c_yaw" => ("c_yaw", false),
        "c_thrust_c" => ("c_thrust_c", true),
        "c_thrust_n" => ("c_thrust_n", true),
        "c_lift_e" => ("c_lift_e", true),
        "c_drag_e" => ("c_drag_e", true),
        "c_pitch_e" => ("c_pitch_e", true),
        _ => ("fuel_flow_kg_s", true),
    }
}

fn value(o: &crate::model::ModelOutputs, name: &str) -> f64 {
    match name {
        "c_lift_a" => o.c_lift_a,
        "c_drag_a" => o.c_drag_a,
        "c_side" => o.c_side,
        "c_roll" => o.c_roll,
        "c_pitch_a" => o.c_pitch_a,
        "c_yaw" => o.c_yaw,
        "c_thrust_c" => o.c_thrust_c,
        "c_thrust_n" => o.c_thrust_n,
        "c_lift_e" => o.c_lift_e,
        "c_drag_e" => o.c_drag_e,
        "c_pitch_e" => o.c_pitch_e,
        _ => o.fuel_flow,
    }
}

/// Validates `model` on the tables (rows in order; sums in row order, deterministic). A
/// coefficient whose table lacks its target column or has no rows is left out.
pub fn validate(
    model: &Model,
    aero: &Table,
    engine: &Table,
) -> BTreeMap<String, CoefficientValidation> {
    let inputs = |t: &Table| -> Vec<ModelInputs> {
        let zeros = vec![0.0; t.rows()];
        let cols: Vec<&[f64]> = VARIABLES
            .iter()
            .map(|v| t.column(v).unwrap_or(&zeros))
            .collect();
        (0..t.rows())
            .map(|r| ModelInputs {
                mach: cols[0][r],
                alpha_deg: cols[1][r],
                beta_deg: cols[2][r],
                de1_deg: cols[3][r],
                de2_deg: cols[4][r],
                dr_deg: cols[5][r],
                altitude_km: cols[6][r],
                phi: cols[7][r],
            })
            .collect()
    };
    let (xa, xe) = (inputs(aero), inputs(engine));
    let (oa, oe): (Vec<_>, Vec<_>) = (
        xa.iter().map(|x| model.eval(x)).collect(),
        xe.iter().map(|x| model.eval(x)).collect(),
    );
    let mut out = BTreeMap::new();
    for name in COEFFICIENTS {
        let (col, is_engine) = target_of(name);
        let (t, x, o) = if is_engine {
            (engine, &xe, &oe)
        } else {
            (aero, &xa, &oa)
        };
        let Ok(y) = t.column(col) else { continue };
        if y.is_empty() {
            continue;
        }
        let (mut se, mut sy, mut worst, mut at) = (0.0, 0.0, -1.0, 0);
        for (r, (yv, ov)) in y.iter().zip(o).enumerate() {
            let e = value(ov, name) - yv;
            se += e * e;
            sy += yv * yv;
            if e.abs() > worst {
                worst = e.abs();
                at = r;
            }
        }
        let xs = x[at].as_array();
        out.insert(
            name.to_string(),
            CoefficientValidation {
                points: y.len(),
                re_percent: (sy > 0.0).then(|| (se / sy).sqrt() * 100.0),
                max_abs_error: worst.max(0.0),
                at: VARIABLES
                    .iter()
                    .zip(xs)
                    .filter(|(v, _)| t.column(v).is_ok())
                    .map(|(v, x)| (v.to_string(), x))
                    .collect(),
            },
        );
    }
    out
}

/// "Ma 6.12, α 3.4°, ..." for a point of [`CoefficientValidation::at`].
pub fn describe_point(at: &BTreeMap<String, f64>) -> String {
    VARIABLES
        .iter()
        .filter_map(|v| at.get(*v).map(|x| (v, x)))
        .map(|(v, x)| {
            let label = match *v {
                "mach" => "Ma",
                "alpha_deg" => "α°",
                "beta_deg" => "β°",
                "de1_deg" => "δe1°",
                "de2_deg" => "δe2°",
                "dr_deg" => "δr°",
                "altitude_km" => "H km",
                _ => "δT",
            };
            format!("{label} {x:.3}")
        })
        .collect::<Vec<_>>()
        .join(", ")
}
