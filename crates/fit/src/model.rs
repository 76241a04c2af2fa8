//! The `ahv-model/1` model file (INTERFACE.md, "Model files"): vehicle data, the twelve
//! coefficient models of Eqs. 2–13 as term lists with values, and the validity ranges.
//!
//! Each coefficient is `Σ values[k] · term_k(vars)` over the variables [`VARIABLES`]
//! (angles in degrees, altitude in km, `phi` = δT); the totals follow Eqs. 14–17:
//! `C_L = C_La + C_Le`, `C_D = C_Da + C_De`, `C_m = C_ma + C_me`, `C_T = C_Tc + C_Tn`.
//! Terms are compiled once when the model is built or loaded; [`Model::eval`] does no string work.
//!
//! Evaluation: a model with the paper's term structure (the lists of the built-in fit set: the
//! published model and every fit with the built-in set) runs compiled code for that structure
//! ([`crate::kernel`], the same bits; ≈ 45 ns a call). For any structure, [`Model::new`]
//! compiles all twelve term lists into **one** expression DAG with common subexpressions merged
//! (hash-consing; the crate-private `program` module), so that `cos(beta_deg)`, `mach*cos(beta_deg)`, `alpha_deg^2`, `de1_deg+de2_deg` and the like are
//! computed once per call however many terms and coefficients use them: the extended fit set
//! (`data/fits_extended.toml`, 80 terms, some 250 interpreter steps) is 35 nodes, among them
//! one `cos` and one `sqrt`, and the paper model (79 terms) 34. [`Model::eval_dag`] runs the
//! DAG into the thread's scratch buffer, then forms the twelve sums `Σ values[k] · term_k`, each
//! in its own term order from 0. For a small program (up to 256 slots, byte-indexed; the paper
//! and fitted models are about 45) the coefficients go in pairs `(0, 1), (2, 3), …`, one SSE2
//! multiply and add per pair and term, the pairs ordered by their longer list so that row `j`
//! (the `j`-th terms) holds only the pairs that have one; a shorter list in a pair is padded
//! with `1 · (−0)`, which leaves every sum unchanged. A bigger program sums all twelve side by
//! side in rows, padded the same way. The results are bit-identical to evaluating each term on
//! its own with [`crate::terms::CompiledTerm::eval`] and summing (tested on random points,
//! special values included, for the paper model in each reading, for fitted term sets and for
//! uneven and big lists; a NaN result is a NaN either way). Measured (`cargo bench --bench fit
//! -- model_eval`, shared 2-core box, AMD EPYC Zen 1): one `eval` of the paper model or the
//! extended fitted model about 120 ns (150 ns with all twelve sums side by side, `u32` slots
//! and the calls scheduled last; 4.1–4.4 µs with a stack interpreter per term); the 6-DOF
//! right-hand side with the paper model (`cargo bench --bench dynamics -- rhs_fit_model`) about
//! 0.33 µs, was 4.3 µs (hand-coded equations: 0.24 µs).

use crate::error::{Error, Result};
use crate::kernel::PaperKernel;
use crate::program::{Program, SMALL_SLOTS, index_mask};
use crate::terms::TermList;
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;
use std::path::Path;

/// The format tag of a model file.
pub const FORMAT: &str = "ahv-model/1";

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

/// The report of one model evaluation ([`Model::eval_report`]).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct EvalReport {
    /// The coefficients and totals.
    #[serde(flatten)]
    pub outputs: ModelOutputs,
    /// Names of the inputs outside the model's validity ranges.
    pub outside_validity: Vec<&'static str>,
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

/// The serialized form (field order = file order).
#[derive(Clone, Serialize, Deserialize)]
struct ModelFile {
    format: String,
    source: String,
    #[serde(default, skip_serializing_if = "String::is_empty")]
    description: String,
    #[serde(default, skip_serializing_if = "BTreeMap::is_empty")]
    readings: BTreeMap<String, String>,
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    warnings: Vec<String>,
    vehicle: VehicleData,
    #[serde(default)]
    validity: Validity,
    coefficients: Coefficients,
}

/// A model file in memory: vehicle data, validity, the twelve coefficient models compiled.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(try_from = "ModelFile", into = "ModelFile")]
pub struct Model {
    /// Where the model comes from (`"paper"`, `"fit"`, ...).
    pub source: String,
    /// Free text: what the model is (reading, data files).
    pub description: String,
    /// The `--reading` switches the paper model was built with (name → value), if any.
    pub readings: BTreeMap<String, String>,
    /// Warnings attached to the model (e.g. a non-physical inertia reading).
    pub warnings: Vec<String>,
    /// Vehicle data (mass, inertia, reference lengths).
    pub vehicle: VehicleData,
    /// Variable ranges the model is valid for.
    pub validity: Validity,
    coefficients: Coefficients,
    compiled: Compiled,
    /// Compiled code for the paper's term structure, when the lists are that structure
    /// ([`crate::kernel`]); [`Model::eval`] then runs it instead of the DAG.
    kernel: Option<PaperKernel>,
}

/// The twelve coefficients compiled together (see the module docs).
#[derive(Clone, Debug, PartialEq)]
struct Compiled {
    /// Every term of the twelve lists, one list after the other, in one DAG.
    program: Program,
    /// How the twelve sums read the term values.
    sums: Sums,
}

/// The twelve sums `Σ values[k] · term_k`, each in its own term order.
#[derive(Clone, Debug, PartialEq)]
enum Sums {
    /// A small program ([`Program::is_small`]): pairs of coefficients side by side.
    Pairs(PairSums),
    /// A bigger program: row `j` holds the `j`-th term of every coefficient ([`COEFFICIENTS`]
    /// order); a list shorter than the longest is padded with `1 · (−0)`, which adds nothing to
    /// any sum.
    Rows(Vec<TermRow>),
}

/// The sums of a small program, two coefficients side by side (one SSE2 multiply and add per
/// pair): the pairs `(0, 1), (2, 3), …` of [`COEFFICIENTS`], ordered by their longer term list,
/// longest first. Row `j` holds the `j`-th terms of the pairs whose longer list has one (a
/// shorter list padded with `1 · (−0)`, which adds nothing to a sum); row widths do not grow
/// with `j`, so the rows of `p` pairs are consecutive, widest first, and each is a loop with
/// its `p` accumulators in registers.
#[derive(Clone, Debug, PartialEq)]
struct PairSums {
    /// The accumulator of each coefficient pair `(2i, 2i + 1)` ([`COEFFICIENTS`] order).
    position: [u8; 6],
    /// The pairs of every row, row after row.
    pairs: Vec<Pair>,
    /// `rows[p - 1]`: how many rows have `p` pairs.
    rows: [usize; 6],
}

/// The `j`-th terms of two columns: values and the (byte) slots of the terms' values.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Pair {
    values: [f64; 2],
    slots: [u8; 2],
}

impl PairSums {
    /// The sums of `lists` (term slots from `slots`, one list after the other; the values
    /// from `coefficients`; `pad` the slot of −0).
    fn new(lists: &[TermList], coefficients: &Coefficients, slots: &[u32], pad: u32) -> PairSums {
        let len: Vec<usize> = lists.iter().map(TermList::len).collect();
        let mut first = [0usize; 12];
        for i in 1..12 {
            first[i] = first[i - 1] + len[i - 1];
        }
        // Coefficient pairs `(2i, 2i + 1)`, by their longer list, longest first (stable).
        let long = |i: usize| len[2 * i].max(len[2 * i + 1]);
        let mut order: [usize; 6] = std::array::from_fn(|i| i);
        order.sort_by_key(|&i| std::cmp::Reverse(long(i)));
        let values = coefficients.as_array().map(|c| &c.values);
        // A small program's slots fit a byte (`Program::is_small`).
        let byte = |s: u32| s as u8;
        // The value and slot of term `j` of coefficient `c`, or the padding `1 · (−0)`.
        let term = |c: usize, j: usize| {
            if j < len[c] {
                (values[c][j], byte(slots[first[c] + j]))
            } else {
                (1.0, byte(pad))
            }
        };
        let mut pairs = Vec::new();
        let mut rows = [0usize; 6];
        for j in 0..len.iter().copied().max().unwrap_or(0) {
            let width = order.iter().take_while(|&&i| long(i) > j).count();
            for &i in &order[..width] {
                let ((va, sa), (vb, sb)) = (term(2 * i, j), term(2 * i + 1, j));
                pairs.push(Pair {
                    values: [va, vb],
                    slots: [sa, sb],
                });
            }
            rows[width - 1] += 1;
        }
        let mut position = [0u8; 6];
        for (k, &i) in order.iter().enumerate() {
            position[i] = k as u8;
        }
        PairSums {
            position,
            pairs,
            rows,
        }
    }

    /// The twelve sums ([`COEFFICIENTS`] order) over the values of a small program.
    #[inline(always)]
    fn eval(&self, val: &[f64; SMALL_SLOTS]) -> [f64; 12] {
        let mut acc = [[0.0f64; 2]; 6];
        let rest = &self.pairs[..];
        let rest = Self::rows::<6>(&mut acc, rest, self.rows[5], val);
        let rest = Self::rows::<5>(&mut acc, rest, self.rows[4], val);
        let rest = Self::rows::<4>(&mut acc, rest, self.rows[3], val);
        let rest = Self::rows::<3>(&mut acc, rest, self.rows[2], val);
        let rest = Self::rows::<2>(&mut acc, rest, self.rows[1], val);
        Self::rows::<1>(&mut acc, rest, self.rows[0], val);
        // A copy with constant indices (which keeps `acc` in registers in the loops), then the
        // pairs back in coefficient order, 16 bytes at a time (a 16-byte load of two 8-byte
        // stores would not be forwarded).
        let mut flat = [[0.0; 2]; 8];
        flat[..6].copy_from_slice(&acc);
        let g = |i: usize| flat[self.position[i] as usize & 7];
        let [a, b, c, d, e, f] = [g(0), g(1), g(2), g(3), g(4), g(5)];
        [
            a[0], a[1], b[0], b[1], c[0], c[1], d[0], d[1], e[0], e[1], f[0], f[1],
        ]
    }

    /// Adds the first `n` rows of `pairs`, `P` pairs each, to the first `P` pairs of sums;
    /// returns the rest.
    #[inline(always)]
    fn rows<'a, const P: usize>(
        acc: &mut [[f64; 2]; 6],
        pairs: &'a [Pair],
        n: usize,
        val: &[f64; SMALL_SLOTS],
    ) -> &'a [Pair] {
        let (now, rest) = pairs.split_at(n * P);
        let (rows, _) = now.as_chunks::<P>();
        for row in rows {
            for (s, p) in acc.iter_mut().zip(row) {
                // One 2-byte load, not two (loads are the bottleneck here).
                let k = u16::from_le_bytes(p.slots);
                s[0] += p.values[0] * val[usize::from(k as u8)];
                s[1] += p.values[1] * val[usize::from((k >> 8) as u8)];
            }
        }
        rest
    }
}

/// The `j`-th term of each of the twelve coefficients: value and the slot of the term's value.
#[derive(Clone, Debug, PartialEq)]
struct TermRow {
    values: [f64; 12],
    slots: [u32; 12],
}

impl TryFrom<ModelFile> for Model {
    type Error = Error;
    fn try_from(f: ModelFile) -> Result<Model> {
        if f.format != FORMAT {
            return Err(Error::invalid(
                "format",
                format!("{:?}", f.format),
                format!("{FORMAT:?}"),
            ));
        }
        let mut m = Model::new(f.source, f.vehicle, f.validity, f.coefficients)?;
        m.description = f.description;
        m.readings = f.readings;
        m.warnings = f.warnings;
        Ok(m)
    }
}

impl From<Model> for ModelFile {
    fn from(m: Model) -> ModelFile {
        ModelFile {
            format: FORMAT.to_string(),
            source: m.source,
            description: m.description,
            readings: m.readings,
            warnings: m.warnings,
            vehicle: m.vehicle,
            validity: m.validity,
            coefficients: m.coefficients,
        }
    }
}

impl Model {
    /// Builds a model, checking every coefficient (as many values as terms, finite values, terms
    /// that parse over [`VARIABLES`]) and the vehicle data, and compiling the terms.
    pub fn new(
        source: impl Into<String>,
        vehicle: VehicleData,
        validity: Validity,
        coefficients: Coefficients,
    ) -> Result<Model> {
        vehicle.check()?;
        validity.check()?;
        let mut lists = Vec::with_capacity(12);
        for (name, c) in COEFFICIENTS.iter().zip(coefficients.as_array()) {
            if c.terms.len() != c.values.len() {
                return Err(Error::invalid(
                    format!("coefficients.{name}.values"),
                    format!("{} values", c.values.len()),
                    format!("one value per term ({} terms)", c.terms.len()),
                ));
            }
            if let Some(k) = c.values.iter().position(|v| !v.is_finite()) {
                return Err(Error::invalid(
                    format!("coefficients.{name}.values[{k}]"),
                    c.values[k],
                    "a finite number",
                ));
            }
            let list = if c.terms.is_empty() {
                TermList::from_terms(Vec::new(), &VARIABLES)?
            } else {
                TermList::from_strings(&c.terms, &VARIABLES).map_err(|e| {
                    Error::invalid(format!("coefficients.{name}.terms"), e, "valid terms")
                })?
            };
            lists.push(list);
        }
        // The last expression is the padding constant −0: `s + 1·(−0)` is `s` for every `s`
        // (−0 + −0 = −0, +0 + −0 = +0, NaN stays the same NaN).
        let pad = crate::terms::Expr::Num(-0.0);
        let program = Program::compile(
            lists
                .iter()
                .flat_map(|l| l.terms())
                .map(|t| &t.expr)
                .chain([&pad]),
            &VARIABLES,
        )?;
        let slots = program.slots();
        let pad_slot = slots[slots.len() - 1];
        let sums = if program.is_small() {
            Sums::Pairs(PairSums::new(&lists, &coefficients, slots, pad_slot))
        } else {
            Sums::Rows(Self::rows(&lists, &coefficients, slots, pad_slot))
        };
        let compiled = Compiled { program, sums };
        let kernel = PaperKernel::new(&lists, coefficients.as_array().map(|c| &c.values[..]));
        Ok(Model {
            source: source.into(),
            description: String::new(),
            readings: BTreeMap::new(),
            warnings: Vec::new(),
            vehicle,
            validity,
            coefficients,
            compiled,
            kernel,
        })
    }

    /// The rows of [`Sums::Rows`].
    fn rows(
        lists: &[TermList],
        coefficients: &Coefficients,
        slots: &[u32],
        pad_slot: u32,
    ) -> Vec<TermRow> {
        let longest = lists.iter().map(TermList::len).max().unwrap_or(0);
        let mut rows = vec![
            TermRow {
                values: [1.0; 12],
                slots: [pad_slot; 12],
            };
            longest
        ];
        let mut first = 0;
        for (i, (l, c)) in lists.iter().zip(coefficients.as_array()).enumerate() {
            for (j, &v) in c.values.iter().enumerate() {
                rows[j].values[i] = v;
                rows[j].slots[i] = slots[first + j];
            }
            first += l.len();
        }
        rows
    }

    /// True when the model's program is small and [`Self::eval_dag`] sums coefficient pairs.
    #[cfg(test)]
    pub(crate) fn runs_small(&self) -> bool {
        matches!(self.compiled.sums, Sums::Pairs(_))
    }

    /// The twelve coefficient models.
    pub fn coefficients(&self) -> &Coefficients {
        &self.coefficients
    }

    /// Parses a model file from JSON text.
    pub fn from_json_str(text: &str) -> Result<Model> {
        Ok(serde_json::from_str(text)?)
    }

    /// Reads a model file from any reader.
    pub fn from_reader(r: impl std::io::Read) -> Result<Model> {
        Ok(serde_json::from_reader(r)?)
    }

    /// The model file as pretty JSON (floats in shortest round-trip form; trailing newline).
    pub fn to_json_string(&self) -> String {
        // Serialization of plain data to a String cannot fail.
        let mut s = serde_json::to_string_pretty(self).unwrap_or_default();
        s.push('\n');
        s
    }

    /// Writes the model file to any writer.
    pub fn to_writer(&self, mut w: impl std::io::Write) -> std::io::Result<()> {
        w.write_all(self.to_json_string().as_bytes())
    }

    /// Loads a model file.
    pub fn load(path: impl AsRef<Path>) -> Result<Model> {
        let path = path.as_ref();
        let text = std::fs::read_to_string(path).map_err(|source| Error::Io {
            path: path.display().to_string(),
            source,
        })?;
        Model::from_json_str(&text)
    }

    /// Evaluates every coefficient and the totals at one point (no checks: values are finite
    /// for finite inputs inside the terms' domain, e.g. Mach ≥ 0 under a square root).
    ///
    /// A model with the paper's term structure (the built-in fit set's lists: the published
    /// model and every fit with the built-in set) runs compiled code for that structure
    /// ([`Self::uses_paper_kernel`]); any other runs [`Self::eval_dag`]. Both give the same bits
    /// as evaluating every term on its own and summing in term order.
    #[inline]
    pub fn eval(&self, x: &ModelInputs) -> ModelOutputs {
        match &self.kernel {
            Some(k) => k.eval(x),
            None => self.eval_dag(x),
        }
    }

    /// Whether [`Self::eval`] runs the compiled code for the paper's term structure (see
    /// [`crate::kernel`]) rather than the expression DAG.
    pub fn uses_paper_kernel(&self) -> bool {
        self.kernel.is_some()
    }

    /// [`Self::eval`] by the model's expression DAG whatever its structure (the generic path;
    /// the same bits): runs the one DAG of all twelve lists (see the module docs) and sums each
    /// coefficient `Σ values[k] · term_k` in term order.
    #[inline]
    pub fn eval_dag(&self, x: &ModelInputs) -> ModelOutputs {
        let vars = x.as_array();
        let c = &self.compiled;
        match &c.sums {
            // `Sums::Pairs` only for a small program: never `None`.
            Sums::Pairs(p) => c
                .program
                .with_small_values(&vars, |val| ModelOutputs::from_twelve(p.eval(val)))
                .unwrap_or_default(),
            Sums::Rows(rows) => ModelOutputs::from_twelve(Self::eval_rows(&c.program, rows, &vars)),
        }
    }

    /// The twelve sums of a big program ([`Sums::Rows`]).
    #[inline(never)]
    fn eval_rows(program: &Program, rows: &[TermRow], vars: &[f64]) -> [f64; 12] {
        program.with_values(vars, |val| {
            // Twelve independent sums, each in its own term order.
            let mask = index_mask(val.len());
            let mut s = [0.0; 12];
            for row in rows {
                for ((s, &w), &k) in s.iter_mut().zip(&row.values).zip(&row.slots) {
                    *s += w * val[k as usize & mask];
                }
            }
            s
        })
    }

    /// [`Self::try_eval`] as the report that `ahv model eval --json` prints and
    /// `ahv.Model.eval` returns: the twelve coefficients and four totals ([`ModelOutputs`]
    /// keys) and `outside_validity` (the inputs outside the model's validity ranges).
    ///
    /// # Errors
    /// As [`Self::try_eval`].
    pub fn eval_report(&self, x: &ModelInputs) -> Result<EvalReport> {
        Ok(EvalReport {
            outputs: self.try_eval(x)?,
            outside_validity: self.validity.outside(x),
        })
    }

    /// [`Self::eval`] with checks: every input finite, every output finite (an error names the
    /// first coefficient that is not, e.g. a square root of a negative Mach number).
    pub fn try_eval(&self, x: &ModelInputs) -> Result<ModelOutputs> {
        for (n, v) in VARIABLES.iter().zip(x.as_array()) {
            if !v.is_finite() {
                return Err(Error::invalid(*n, v, "a finite number"));
            }
        }
        let out = self.eval(x);
        for (n, v) in out.as_pairs() {
            if !v.is_finite() {
                let at: Vec<String> = VARIABLES
                    .iter()
                    .zip(x.as_array())
                    .map(|(k, v)| format!("{k} = {v}"))
                    .collect();
                return Err(Error::invalid(
                    format!("{n} at {}", at.join(", ")),
                    v,
                    "a finite value: the point lies outside the domain of this coefficient's \
                     terms (e.g. a square root of a negative Mach number)",
                ));
            }
        }
        Ok(out)
    }
}
