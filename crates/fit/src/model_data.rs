//! The data of an `ahv-model/1` file that the model formats and the fits share: the variables
//! ([`VARIABLES`]) and coefficients ([`COEFFICIENTS`]) of Eqs. 2–13, vehicle data, validity
//! ranges, the coefficient models (term lists with values), and the inputs and outputs of one
//! evaluation. A leaf module (it imports only the crate's error type), so that the compiled
//! model (`model`), the paper kernel, the `ahv-model/2` and table formats and the fits file can
//! all name them without an import circle; `model` re-exports them under their old paths.

use crate::error::{Error, Result};
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;

/// The variables of model terms, in the order of [`ModelInputs::as_array`].
pub const VARIABLES: [&str; 8] = [
    "mach",
    "alpha_deg",
    "beta_deg",
    "de1_deg",
    "de2_deg",
    "dr_deg",
    "altitude_km",
    "phi",
];

/// The twelve coefficient names, in file order (the keys of `ahv fit --json` `re_percent`).
pub const COEFFICIENTS: [&str; 12] = [
    "c_lift_a",
    "c_drag_a",
    "c_side",
    "c_roll",
    "c_pitch_a",
    "c_yaw",
    "c_thrust_c",
    "c_thrust_n",
    "c_lift_e",
    "c_drag_e",
    "c_pitch_e",
    "fuel_flow",
];

/// Vehicle data carried by a model file (SI; the paper's Table 2 for the paper model).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct VehicleData {
    /// Reference area S \[m²\].
    pub s_m2: f64,
    /// Mean aerodynamic chord c_A \[m\] (pitching-moment reference length).
    pub c_m: f64,
    /// Reference span b_A \[m\] (rolling- and yawing-moment reference length).
    pub b_m: f64,
    /// Mass \[kg\].
    pub mass_kg: f64,
    /// Roll moment of inertia I_x \[kg·m²\].
    pub ix_kg_m2: f64,
    /// Pitch moment of inertia I_y \[kg·m²\].
    pub iy_kg_m2: f64,
    /// Yaw moment of inertia I_z \[kg·m²\].
    pub iz_kg_m2: f64,
    /// Product of inertia I_xz \[kg·m²\] (positive as printed; the inertia tensor's xz entry is −I_xz).
    pub ixz_kg_m2: f64,
    /// Any further vehicle data (numbers with the unit in the key), kept in key order.
    #[serde(flatten)]
    pub extra: BTreeMap<String, serde_json::Value>,
}

impl VehicleData {
    /// The paper's Table 2 with I_xz = `ixz_kg_m2`.
    pub fn paper(ixz_kg_m2: f64) -> VehicleData {
        VehicleData {
            s_m2: 0.2986,
            c_m: 0.3732,
            b_m: 0.8,
            mass_kg: 671.33,
            ix_kg_m2: 34.13,
            iy_kg_m2: 1040.0,
            iz_kg_m2: 1034.0,
            ixz_kg_m2,
            extra: BTreeMap::new(),
        }
    }

    pub(crate) fn check(&self) -> Result<()> {
        let pos = [
            ("vehicle.s_m2", self.s_m2),
            ("vehicle.c_m", self.c_m),
            ("vehicle.b_m", self.b_m),
            ("vehicle.mass_kg", self.mass_kg),
            ("vehicle.ix_kg_m2", self.ix_kg_m2),
            ("vehicle.iy_kg_m2", self.iy_kg_m2),
            ("vehicle.iz_kg_m2", self.iz_kg_m2),
        ];
        for (f, v) in pos {
            if !(v.is_finite() && v > 0.0) {
                return Err(Error::invalid(f, v, "a finite number > 0"));
            }
        }
        if !self.ixz_kg_m2.is_finite() {
            return Err(Error::invalid(
                "vehicle.ixz_kg_m2",
                self.ixz_kg_m2,
                "a finite number",
            ));
        }
        Ok(())
    }
}

/// A closed interval `[min, max]`.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Interval {
    /// Lower end.
    pub min: f64,
    /// Upper end.
    pub max: f64,
}

impl Interval {
    /// `[min, max]`.
    pub fn new(min: f64, max: f64) -> Interval {
        Interval { min, max }
    }

    /// True when `min ≤ x ≤ max`.
    pub fn contains(&self, x: f64) -> bool {
        x >= self.min && x <= self.max
    }
}

/// The variable ranges a model was fitted on (or published for): outside them it extrapolates.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Validity {
    /// Mach number.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub mach: Option<Interval>,
    /// Angle of attack \[deg\].
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub alpha_deg: Option<Interval>,
    /// Sideslip \[deg\].
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub beta_deg: Option<Interval>,
    /// Left elevon \[deg\].
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub de1_deg: Option<Interval>,
    /// Right elevon \[deg\].
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub de2_deg: Option<Interval>,
    /// Rudder \[deg\].
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub dr_deg: Option<Interval>,
    /// Altitude \[km\].
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub altitude_km: Option<Interval>,
    /// Fuel equivalence ratio δT.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub phi: Option<Interval>,
}

impl Validity {
    /// The paper's Table 3 (H 25–35 km, Ma 5–7, α −2…10°, β −6…6°, δe1, δe2 −20…20°,
    /// δr −10…10°) and δT 0…1 (not printed; assumed).
    pub fn paper_table3() -> Validity {
        Validity {
            mach: Some(Interval::new(5.0, 7.0)),
            alpha_deg: Some(Interval::new(-2.0, 10.0)),
            beta_deg: Some(Interval::new(-6.0, 6.0)),
            de1_deg: Some(Interval::new(-20.0, 20.0)),
            de2_deg: Some(Interval::new(-20.0, 20.0)),
            dr_deg: Some(Interval::new(-10.0, 10.0)),
            altitude_km: Some(Interval::new(25.0, 35.0)),
            phi: Some(Interval::new(0.0, 1.0)),
        }
    }

    /// The ranges in [`VARIABLES`] order.
    pub fn as_array(&self) -> [Option<Interval>; 8] {
        [
            self.mach,
            self.alpha_deg,
            self.beta_deg,
            self.de1_deg,
            self.de2_deg,
            self.dr_deg,
            self.altitude_km,
            self.phi,
        ]
    }

    /// Sets the range of the variable at `index` in [`VARIABLES`] order.
    pub fn set(&mut self, index: usize, range: Option<Interval>) {
        let slot = match index {
            0 => &mut self.mach,
            1 => &mut self.alpha_deg,
            2 => &mut self.beta_deg,
            3 => &mut self.de1_deg,
            4 => &mut self.de2_deg,
            5 => &mut self.dr_deg,
            6 => &mut self.altitude_km,
            7 => &mut self.phi,
            _ => return,
        };
        *slot = range;
    }

    /// Checks every range: finite ends with min ≤ max.
    ///
    /// # Errors
    /// [`Error::Invalid`] naming the range (`validity.dr_deg`), its value and the rule.
    pub fn check(&self) -> Result<()> {
        for (r, n) in self.as_array().iter().zip(VARIABLES) {
            if let Some(r) = r
                && !(r.min.is_finite() && r.max.is_finite() && r.min <= r.max)
            {
                return Err(Error::invalid(
                    format!("validity.{n}"),
                    format!("{{min: {}, max: {}}}", r.min, r.max),
                    "finite min <= max",
                ));
            }
        }
        // The dynamics saturates both elevons to the common range: it must not be empty.
        if let (Some(a), Some(b)) = (self.de1_deg, self.de2_deg)
            && a.min.max(b.min) > a.max.min(b.max)
        {
            return Err(Error::invalid(
                "validity.de2_deg",
                format!(
                    "{{min: {}, max: {}}} (de1_deg {{min: {}, max: {}}})",
                    b.min, b.max, a.min, a.max
                ),
                "a range that overlaps de1_deg (the elevons share one deflection range)",
            ));
        }
        Ok(())
    }

    /// The names of the variables of `inputs` that lie outside their range (empty: inside).
    pub fn outside(&self, inputs: &ModelInputs) -> Vec<&'static str> {
        let x = inputs.as_array();
        self.as_array()
            .iter()
            .zip(x)
            .zip(VARIABLES)
            .filter_map(|((r, v), n)| match r {
                Some(r) if !r.contains(v) => Some(n),
                _ => None,
            })
            .collect()
    }
}

/// One coefficient model: `Σ values[k] · terms[k]`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct CoefficientModel {
    /// Terms in the `--terms` syntax over [`VARIABLES`].
    pub terms: Vec<String>,
    /// One value per term.
    pub values: Vec<f64>,
    /// Relative error RE (Eq. 1) in percent: of the fit, or the paper's Table 5 value.
    pub re_percent: Option<f64>,
    /// Largest absolute error of the fit on its data.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub max_abs_error: Option<f64>,
    /// Coefficient of determination R² on the fit data.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub r2: Option<f64>,
    /// k-fold cross-validated RE \[%\].
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub cv_re_percent: Option<f64>,
    /// 2-norm condition number of the design matrix.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub condition_number: Option<f64>,
    /// Number of data rows fitted.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub rows: Option<usize>,
}

impl CoefficientModel {
    /// A coefficient model with terms and values and nothing else.
    pub fn new(terms: Vec<String>, values: Vec<f64>, re_percent: Option<f64>) -> Self {
        CoefficientModel {
            terms,
            values,
            re_percent,
            max_abs_error: None,
            r2: None,
            cv_re_percent: None,
            condition_number: None,
            rows: None,
        }
    }
}

/// The twelve coefficient models (file order = [`COEFFICIENTS`]).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Coefficients {
    /// C_La, Eq. 2.
    pub c_lift_a: CoefficientModel,
    /// C_Da, Eq. 3.
    pub c_drag_a: CoefficientModel,
    /// C_Y, Eq. 4.
    pub c_side: CoefficientModel,
    /// C_l, Eq. 5.
    pub c_roll: CoefficientModel,
    /// C_ma, Eq. 6.
    pub c_pitch_a: CoefficientModel,
    /// C_n, Eq. 7.
    pub c_yaw: CoefficientModel,
    /// C_Tc, Eq. 8.
    pub c_thrust_c: CoefficientModel,
    /// C_Tn, Eq. 9.
    pub c_thrust_n: CoefficientModel,
    /// C_Le, Eq. 10.
    pub c_lift_e: CoefficientModel,
    /// C_De, Eq. 11.
    pub c_drag_e: CoefficientModel,
    /// C_me, Eq. 12.
    pub c_pitch_e: CoefficientModel,
    /// Fuel mass flow \[kg/s\], Eq. 13 times δT.
    pub fuel_flow: CoefficientModel,
}

impl Coefficients {
    /// Builds from the twelve models in [`COEFFICIENTS`] order.
    pub fn from_array(a: [CoefficientModel; 12]) -> Coefficients {
        let [c0, c1, c2, c3, c4, c5, c6, c7, c8, c9, c10, c11] = a;
        Coefficients {
            c_lift_a: c0,
            c_drag_a: c1,
            c_side: c2,
            c_roll: c3,
            c_pitch_a: c4,
            c_yaw: c5,
            c_thrust_c: c6,
            c_thrust_n: c7,
            c_lift_e: c8,
            c_drag_e: c9,
            c_pitch_e: c10,
            fuel_flow: c11,
        }
    }

    /// The twelve models in [`COEFFICIENTS`] order.
    pub fn as_array(&self) -> [&CoefficientModel; 12] {
        [
            &self.c_lift_a,
            &self.c_drag_a,
            &self.c_side,
            &self.c_roll,
            &self.c_pitch_a,
            &self.c_yaw,
            &self.c_thrust_c,
            &self.c_thrust_n,
            &self.c_lift_e,
            &self.c_drag_e,
            &self.c_pitch_e,
            &self.fuel_flow,
        ]
    }

    /// The model of one coefficient by name.
    pub fn get(&self, name: &str) -> Option<&CoefficientModel> {
        COEFFICIENTS
            .iter()
            .position(|n| *n == name)
            .map(|i| self.as_array()[i])
    }
}

/// The inputs of a model evaluation (the paper's fit variables: degrees, km, δT).
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct ModelInputs {
    /// Free-stream Mach number.
    pub mach: f64,
    /// Angle of attack \[deg\].
    pub alpha_deg: f64,
    /// Sideslip \[deg\].
    pub beta_deg: f64,
    /// Left (port) elevon, trailing edge down positive \[deg\].
    pub de1_deg: f64,
    /// Right (starboard) elevon \[deg\].
    pub de2_deg: f64,
    /// Rudder, trailing edge to port positive \[deg\].
    pub dr_deg: f64,
    /// Geometric altitude \[km\] (used by Eq. 13 only in the paper model).
    pub altitude_km: f64,
    /// Fuel equivalence ratio δT.
    pub phi: f64,
}

impl ModelInputs {
    /// The values in [`VARIABLES`] order.
    pub fn as_array(&self) -> [f64; 8] {
        [
            self.mach,
            self.alpha_deg,
            self.beta_deg,
            self.de1_deg,
            self.de2_deg,
            self.dr_deg,
            self.altitude_km,
            self.phi,
        ]
    }
}

/// Every coefficient of a model at one point, and the totals of Eqs. 14–17.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct ModelOutputs {
    /// C_La (Eq. 2).
    pub c_lift_a: f64,
    /// C_Da (Eq. 3).
    pub c_drag_a: f64,
    /// C_Y (Eq. 4).
    pub c_side: f64,
    /// C_l (Eq. 5).
    pub c_roll: f64,
    /// C_ma (Eq. 6).
    pub c_pitch_a: f64,
    /// C_n (Eq. 7).
    pub c_yaw: f64,
    /// C_Tc (Eq. 8).
    pub c_thrust_c: f64,
    /// C_Tn (Eq. 9).
    pub c_thrust_n: f64,
    /// C_Le (Eq. 10).
    pub c_lift_e: f64,
    /// C_De (Eq. 11).
    pub c_drag_e: f64,
    /// C_me (Eq. 12).
    pub c_pitch_e: f64,
    /// Fuel mass flow \[kg/s\] (Eq. 13 times δT).
    pub fuel_flow: f64,
    /// C_L = C_La + C_Le (Eq. 14).
    pub c_lift: f64,
    /// C_D = C_Da + C_De (Eq. 15).
    pub c_drag: f64,
    /// C_m = C_ma + C_me (Eq. 16).
    pub c_pitch: f64,
    /// C_T = C_Tc + C_Tn (Eq. 17).
    pub c_thrust: f64,
}

impl ModelOutputs {
    /// Names of [`Self::as_pairs`]: the twelve coefficients, then the four totals.
    pub const NAMES: [&'static str; 16] = [
        "c_lift_a",
        "c_drag_a",
        "c_side",
        "c_roll",
        "c_pitch_a",
        "c_yaw",
        "c_thrust_c",
        "c_thrust_n",
        "c_lift_e",
        "c_drag_e",
        "c_pitch_e",
        "fuel_flow",
        "c_lift",
        "c_drag",
        "c_pitch",
        "c_thrust",
    ];

    pub(crate) fn from_twelve(v: [f64; 12]) -> ModelOutputs {
        ModelOutputs {
            c_lift_a: v[0],
            c_drag_a: v[1],
            c_side: v[2],
            c_roll: v[3],
            c_pitch_a: v[4],
            c_yaw: v[5],
            c_thrust_c: v[6],
            c_thrust_n: v[7],
            c_lift_e: v[8],
            c_drag_e: v[9],
            c_pitch_e: v[10],
            fuel_flow: v[11],
            c_lift: v[0] + v[8],
            c_drag: v[1] + v[9],
            c_pitch: v[4] + v[10],
            c_thrust: v[6] + v[7],
        }
    }

    /// `(name, value)` for the twelve coefficients and the four totals.
    pub fn as_pairs(&self) -> [(&'static str, f64); 16] {
        let v = [
            self.c_lift_a,
            self.c_drag_a,
            self.c_side,
            self.c_roll,
            self.c_pitch_a,
            self.c_yaw,
            self.c_thrust_c,
            self.c_thrust_n,
            self.c_lift_e,
            self.c_drag_e,
            self.c_pitch_e,
            self.fuel_flow,
            self.c_lift,
            self.c_drag,
            self.c_pitch,
            self.c_thrust,
        ];
        let mut out = [("", 0.0); 16];
        for (k, o) in out.iter_mut().enumerate() {
            *o = (Self::NAMES[k], v[k]);
        }
        out
    }
}
