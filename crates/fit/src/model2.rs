//! The `ahv-model/2` file: a model of any structure, each coefficient one expression of named
//! inputs, with its own environment (atmosphere and planet).
//!
//! ```text
//! {"format": "ahv-model/2", "name": TEXT, "angles": "rad" | "deg",
//!  "vehicle": {"mass_kg", "s_m2", "c_m", "b_m", "ix_kg_m2", "iy_kg_m2", "iz_kg_m2", "ixz_kg_m2"},
//!  "environment": {"atmosphere": {"kind": "us76"} | {"kind": "exponential", "rho0_kg_m3",
//!                  "scale_height_m", "speed_of_sound_m_s"[, "reference_altitude_m"]},
//!                  "mu_m3_s2", "radius_m", "rotation_rad_s"},
//!  "coefficients": {NAME: EXPRESSION, ...},
//!  "validity": {INPUT: [MIN, MAX], ...}}
//! ```
//! - NAMEs ([`OUTPUTS`]): `c_lift`, `c_drag`, `c_side`, `c_roll`, `c_pitch`, `c_yaw`,
//!   `c_thrust` (thrust along the body x axis, T = q S c_thrust) and `fuel_flow_kg_s`; a missing
//!   name is zero, an unknown one an error.
//! - EXPRESSIONs are strings over the inputs [`INPUTS`]: `mach`, `alpha`, `beta`, `de` (mean
//!   elevator (δe1 + δe2)/2), `da` (aileron (δe1 − δe2)/2), `dr`, `phi`, `altitude_km`,
//!   `speed_m_s`, `dynamic_pressure_pa`, and the non-dimensional rates `p_hat` = p b/2V,
//!   `q_hat` = q c/2V, `r_hat` = r b/2V; with numbers, `+ - * / ^`, parentheses and
//!   `sqrt exp ln sin cos tan abs min max` (the grammar of [`crate::terms`],
//!   [`crate::terms::Dialect::Expression`]). Angles (`alpha`, `beta`, `de`, `da`, `dr` and the
//!   arguments of `sin cos tan`) are in the unit `angles` names.
//! - A missing `environment` is US76 and the Earth of the paper model (μ = 3.986004418e14 m³/s²,
//!   R = 6 371 000 m, not rotating); a missing field of it takes the same default. The
//!   exponential atmosphere is ρ = ρ₀ exp(−(h − h_ref)/H) with its own constant speed of sound
//!   (`reference_altitude_m` h_ref, an addition to the contract, defaults to 0: ρ₀ is then the
//!   sea-level density).
//! - `validity` ranges are in the units of the inputs (angles in the file's unit).
//! - An expression has at most [`crate::terms::MAX_EXPRESSION_OPERATIONS`] (50 000) operations;
//!   a long one compiles on a thread with a deep stack (`docs/reliability.md`).
//!
//! The eight expressions compile into **one** expression DAG (the crate-private `program`
//! module, common subexpressions shared across coefficients); [`ExprModel::eval`] runs it into
//! the thread's scratch buffer and does no string work. This crate knows no physics: the
//! environment is data here, and `ahv-dynamics` turns it into an atmosphere and a planet.

use crate::error::{Error, Result};
use crate::model_data::VehicleData;
use crate::program::Program;
use crate::terms::{Expr, Term};
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;

/// The format tag of an expression model file.
pub const FORMAT2: &str = "ahv-model/2";

/// The inputs of `ahv-model/2` expressions, in the order of [`ExprModel::eval`]'s argument.
pub const INPUTS: [&str; 13] = [
    "mach",
    "alpha",
    "beta",
    "de",
    "da",
    "dr",
    "phi",
    "altitude_km",
    "speed_m_s",
    "dynamic_pressure_pa",
    "p_hat",
    "q_hat",
    "r_hat",
];

/// The coefficient names of `ahv-model/2`, in the order of [`ExprModel::eval`]'s result.
pub const OUTPUTS: [&str; 8] = [
    "c_lift",
    "c_drag",
    "c_side",
    "c_roll",
    "c_pitch",
    "c_yaw",
    "c_thrust",
    "fuel_flow_kg_s",
];

/// The unit of the angle inputs and of trigonometric arguments.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Angles {
    /// Radians.
    Rad,
    /// Degrees.
    Deg,
}

impl Angles {
    /// Factor from radians to this unit.
    pub fn per_rad(self) -> f64 {
        match self {
            Angles::Rad => 1.0,
            Angles::Deg => 180.0 / std::f64::consts::PI,
        }
    }
}

/// The atmosphere of a model file's environment.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case", deny_unknown_fields)]
pub enum AtmosphereSpec {
    /// US Standard Atmosphere 1976 (0–86 km geometric).
    Us76,
    /// ρ = ρ₀ exp(−(h − h_ref)/H) with a constant speed of sound.
    Exponential {
        /// ρ₀ \[kg/m³\], the density at `reference_altitude_m`.
        rho0_kg_m3: f64,
        /// Scale height H \[m\].
        scale_height_m: f64,
        /// Speed of sound \[m/s\] (constant).
        speed_of_sound_m_s: f64,
        /// h_ref \[m\] (default 0).
        #[serde(default)]
        reference_altitude_m: f64,
    },
}

fn default_mu() -> f64 {
    3.986_004_418e14
}
fn default_radius() -> f64 {
    6_371_000.0
}
fn default_atmosphere() -> AtmosphereSpec {
    AtmosphereSpec::Us76
}

/// The environment block of a model file: atmosphere and planet (data; `ahv-dynamics` uses it).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct EnvironmentSpec {
    /// The atmosphere (default US76).
    #[serde(default = "default_atmosphere")]
    pub atmosphere: AtmosphereSpec,
    /// Gravitational parameter μ \[m³/s²\] (default the Earth's, 3.986004418e14).
    #[serde(default = "default_mu")]
    pub mu_m3_s2: f64,
    /// Radius of the spherical planet \[m\] (default 6 371 000).
    #[serde(default = "default_radius")]
    pub radius_m: f64,
    /// Rotation rate \[rad/s\] (default 0: not rotating).
    #[serde(default)]
    pub rotation_rad_s: f64,
}

impl Default for EnvironmentSpec {
    fn default() -> Self {
        EnvironmentSpec {
            atmosphere: AtmosphereSpec::Us76,
            mu_m3_s2: default_mu(),
            radius_m: default_radius(),
            rotation_rad_s: 0.0,
        }
    }
}

impl EnvironmentSpec {
    /// Checks every number (finite; μ, R, ρ₀, H, a > 0).
    ///
    /// # Errors
    /// [`Error::Invalid`] naming the field (`environment.mu_m3_s2`, ...).
    pub fn check(&self) -> Result<()> {
        let mut pos = vec![
            ("environment.mu_m3_s2", self.mu_m3_s2),
            ("environment.radius_m", self.radius_m),
        ];
        if let AtmosphereSpec::Exponential {
            rho0_kg_m3,
            scale_height_m,
            speed_of_sound_m_s,
            reference_altitude_m,
        } = self.atmosphere
        {
            pos.extend([
                ("environment.atmosphere.rho0_kg_m3", rho0_kg_m3),
                ("environment.atmosphere.scale_height_m", scale_height_m),
                (
                    "environment.atmosphere.speed_of_sound_m_s",
                    speed_of_sound_m_s,
                ),
            ]);
            if !reference_altitude_m.is_finite() {
                return Err(Error::invalid(
                    "environment.atmosphere.reference_altitude_m",
                    reference_altitude_m,
                    "a finite number of metres",
                ));
            }
        }
        for (f, v) in pos {
            if !(v.is_finite() && v > 0.0) {
                return Err(Error::invalid(f, v, "a finite number > 0"));
            }
        }
        if !self.rotation_rad_s.is_finite() {
            return Err(Error::invalid(
                "environment.rotation_rad_s",
                self.rotation_rad_s,
                "a finite number",
            ));
        }
        Ok(())
    }
}

/// The serialized form (field order = file order).
#[derive(Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct ExprModelFile {
    format: String,
    #[serde(default)]
    name: String,
    #[serde(default, skip_serializing_if = "String::is_empty")]
    description: String,
    angles: Angles,
    vehicle: VehicleData,
    #[serde(default)]
    environment: EnvironmentSpec,
    coefficients: BTreeMap<String, String>,
    #[serde(default)]
    validity: BTreeMap<String, [f64; 2]>,
}

/// An `ahv-model/2` model in memory: the file's data and its expressions compiled.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(try_from = "ExprModelFile", into = "ExprModelFile")]
pub struct ExprModel {
    /// The model's name.
    pub name: String,
    /// Free text (where the model comes from, what differs from the source).
    pub description: String,
    /// Unit of the angle inputs.
    pub angles: Angles,
    /// Vehicle data.
    pub vehicle: VehicleData,
    /// Atmosphere and planet.
    pub environment: EnvironmentSpec,
    /// Input ranges the model is valid on (input name → [min, max], the inputs' units).
    pub validity: BTreeMap<String, [f64; 2]>,
    expressions: BTreeMap<String, String>,
    program: Program,
    /// The slot of each of [`OUTPUTS`] in the program's values.
    slots: [u32; 8],
}

impl TryFrom<ExprModelFile> for ExprModel {
    type Error = Error;
    fn try_from(f: ExprModelFile) -> Result<ExprModel> {
        if f.format != FORMAT2 {
            return Err(Error::invalid(
                "format",
                format!("{:?}", f.format),
                format!("{FORMAT2:?}"),
            ));
        }
        let mut m = ExprModel::new(
            f.name,
            f.angles,
            f.vehicle,
            f.environment,
            f.coefficients,
            f.validity,
        )?;
        m.description = f.description;
        Ok(m)
    }
}

impl From<ExprModel> for ExprModelFile {
    fn from(m: ExprModel) -> ExprModelFile {
        ExprModelFile {
            format: FORMAT2.to_string(),
            name: m.name,
            description: m.description,
            angles: m.angles,
            vehicle: m.vehicle,
            environment: m.environment,
            coefficients: m.expressions,
            validity: m.validity,
        }
    }
}

impl ExprModel {
    /// Builds a model: checks the vehicle, the environment, the coefficient names
    /// ([`OUTPUTS`]), every expression (parsed over [`INPUTS`]) and the validity ranges (known
    /// inputs, finite, min ≤ max), and compiles the expressions.
    ///
    /// # Errors
    /// [`Error::Invalid`] naming the field: `coefficients.NAME` with the parse error (its
    /// character position) or the unknown input, `validity.INPUT`, `vehicle.*`, `environment.*`.
    pub fn new(
        name: impl Into<String>,
        angles: Angles,
        vehicle: VehicleData,
        environment: EnvironmentSpec,
        coefficients: BTreeMap<String, String>,
        validity: BTreeMap<String, [f64; 2]>,
    ) -> Result<ExprModel> {
        vehicle.check()?;
        environment.check()?;
        for k in coefficients.keys() {
            if !OUTPUTS.contains(&k.as_str()) {
                return Err(Error::invalid(
                    "coefficients",
                    format!("{k:?}"),
                    format!("one of {}", OUTPUTS.join(", ")),
                ));
            }
        }
        for (k, [lo, hi]) in &validity {
            if !INPUTS.contains(&k.as_str()) {
                return Err(Error::invalid(
                    "validity",
                    format!("{k:?}"),
                    format!("an input name: {}", INPUTS.join(", ")),
                ));
            }
            if !(lo.is_finite() && hi.is_finite() && lo <= hi) {
                return Err(Error::invalid(
                    format!("validity.{k}"),
                    format!("[{lo}, {hi}]"),
                    "[min, max] with finite min ≤ max",
                ));
            }
        }
        // A long expression is a deep tree, walked recursively: parse, compile and drop it on
        // a thread with a deep stack (the model keeps only the flat program).
        let long = coefficients.values().map(String::len).sum::<usize>() > 4096;
        let program = if long {
            std::thread::scope(|s| {
                std::thread::Builder::new()
                    .stack_size(crate::terms::DEEP_STACK_BYTES)
                    .spawn_scoped(s, || Self::compile(&coefficients, angles))
                    .map_err(|e| {
                        Error::invalid(
                            "coefficients",
                            format!("a thread to compile on: {e}"),
                            "expressions that compile",
                        )
                    })?
                    .join()
                    .unwrap_or_else(|p| std::panic::resume_unwind(p))
            })?
        } else {
            Self::compile(&coefficients, angles)?
        };
        let s = program.slots();
        let slots = [s[0], s[1], s[2], s[3], s[4], s[5], s[6], s[7]];
        Ok(ExprModel {
            name: name.into(),
            description: String::new(),
            angles,
            vehicle,
            environment,
            validity,
            expressions: coefficients,
            program,
            slots,
        })
    }

    /// Parses and compiles the eight expressions ([`OUTPUTS`] order, a missing one zero).
    fn compile(coefficients: &BTreeMap<String, String>, angles: Angles) -> Result<Program> {
        let trig_degrees = angles == Angles::Deg;
        let mut exprs = Vec::with_capacity(OUTPUTS.len());
        for out in OUTPUTS {
            let expr = match coefficients.get(out) {
                None => Expr::Num(0.0),
                Some(text) => {
                    let field = format!("coefficients.{out}");
                    let t = Term::parse_expression(text, trig_degrees).map_err(|e| {
                        Error::invalid(&field, e, "an expression over the inputs (see INPUTS)")
                    })?;
                    // Unknown inputs: compile the one expression alone for a precise message.
                    Program::compile([&t.expr], &INPUTS).map_err(|e| {
                        Error::invalid(&field, e, format!("inputs: {}", INPUTS.join(", ")))
                    })?;
                    t.expr
                }
            };
            exprs.push(expr);
        }
        Program::compile(&exprs, &INPUTS)
    }

    /// The expression text of each coefficient given in the file (name → text).
    pub fn expressions(&self) -> &BTreeMap<String, String> {
        &self.expressions
    }

    /// The range of one input, if the file gives it.
    pub fn range(&self, input: &str) -> Option<[f64; 2]> {
        self.validity.get(input).copied()
    }

    /// Parses a model file from JSON text.
    ///
    /// # Errors
    /// [`Error::Json`] for bad JSON or a missing/unknown field, the errors of [`Self::new`].
    pub fn from_json_str(text: &str) -> Result<ExprModel> {
        Ok(serde_json::from_str(text)?)
    }

    /// The model file as pretty JSON (trailing newline).
    pub fn to_json_string(&self) -> String {
        let mut s = serde_json::to_string_pretty(self).unwrap_or_default();
        s.push('\n');
        s
    }

    /// The eight coefficients ([`OUTPUTS`] order) at inputs `x` ([`INPUTS`] order, angles in
    /// the file's unit). No checks: a value is finite where the expressions are defined.
    #[inline]
    pub fn eval(&self, x: &[f64; 13]) -> [f64; 8] {
        let s = &self.slots;
        self.program.with_values(x, |v| {
            let mask = crate::program::index_mask(v.len());
            s.map(|k| v[k as usize & mask])
        })
    }

    /// [`Self::eval`] with checks: every input finite, every output finite (the error names
    /// the first coefficient that is not and the point).
    ///
    /// # Errors
    /// [`Error::Invalid`] as described.
    pub fn try_eval(&self, x: &[f64; 13]) -> Result<[f64; 8]> {
        for (n, v) in INPUTS.iter().zip(x) {
            if !v.is_finite() {
                return Err(Error::invalid(*n, v, "a finite number"));
            }
        }
        let out = self.eval(x);
        for (n, v) in OUTPUTS.iter().zip(out) {
            if !v.is_finite() {
                let at: Vec<String> = INPUTS
                    .iter()
                    .zip(x)
                    .map(|(k, v)| format!("{k} = {v}"))
                    .collect();
                return Err(Error::invalid(
                    format!("{n} at {}", at.join(", ")),
                    v,
                    "a finite value: the point lies outside the domain of the expression",
                ));
            }
        }
        Ok(out)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn file(coefficients: &str, extra: &str) -> String {
        format!(
            r#"{{"format": "ahv-model/2", "name": "t", "angles": "rad",
             "vehicle": {{"mass_kg": 1000, "s_m2": 10, "c_m": 2, "b_m": 5, "ix_kg_m2": 100,
                          "iy_kg_m2": 1000, "iz_kg_m2": 1000, "ixz_kg_m2": 0}},
             "coefficients": {{{coefficients}}}{extra}}}"#
        )
    }

    #[test]
    fn evaluates_each_coefficient_and_zero_for_missing() {
        let m = ExprModel::from_json_str(&file(
            r#""c_lift": "0.6203*alpha", "c_drag": "0.645*alpha^2 + 0.0043378*alpha + 0.003772",
               "c_pitch": "q_hat*(-6.796*alpha^2 + 0.3015*alpha - 0.2289) + 0.0292*(de - alpha)",
               "c_thrust": "0.02576*min(phi, 1) + 0.00336*max(phi - 1, 0)",
               "c_yaw": "exp(ln(2))*abs(-beta) + tan(0)*sqrt(4) + mach^(phi)""#,
            "",
        ))
        .unwrap();
        let a = 0.03;
        let mut x = [0.0; 13];
        x[0] = 15.0; // mach
        x[1] = a;
        x[2] = -0.01; // beta
        x[3] = 0.02; // de
        x[6] = 0.5; // phi
        x[11] = 0.001; // q_hat
        let o = m.eval(&x);
        // The same arithmetic in Rust: products and sums in the parser's (left-to-right) order.
        assert_eq!(o[0], 0.6203 * a);
        assert_eq!(o[1], 0.645 * (a * a) + 0.0043378 * a + 0.003772);
        let cm = 0.001 * (-6.796 * (a * a) + 0.3015 * a - 0.2289) + 0.0292 * (0.02 - a);
        assert_eq!(o[4], cm);
        assert_eq!(o[6], 0.02576 * 0.5);
        x[6] = 1.5;
        assert_eq!(m.eval(&x)[6], 0.02576 + 0.00336 * 0.5);
        // exp(ln 2)·|β| + 0 + Ma^δT: transcendental, 1 ulp-level tolerance.
        let want = 2.0f64.ln().exp() * 0.01 + 15.0f64.powf(1.5);
        assert!((m.eval(&x)[5] - want).abs() < 1e-12 * want);
        assert_eq!(o[2], 0.0);
        assert_eq!(o[3], 0.0);
        assert_eq!(o[7], 0.0);
    }

    #[test]
    fn degrees_apply_to_trigonometric_arguments() {
        let text = file(r#""c_lift": "sin(alpha)""#, "").replace("\"rad\"", "\"deg\"");
        let m = ExprModel::from_json_str(&text).unwrap();
        let mut x = [0.0; 13];
        x[1] = 30.0;
        assert!((m.eval(&x)[0] - 0.5).abs() < 1e-15);
    }

    #[test]
    fn errors_name_the_field() {
        let e = |c: &str, extra: &str| {
            ExprModel::from_json_str(&file(c, extra))
                .unwrap_err()
                .to_string()
        };
        let s = e(r#""c_lift": "alpha + alpah""#, "");
        assert!(
            s.contains("coefficients.c_lift") && s.contains("alpah"),
            "{s}"
        );
        let s = e(r#""c_lift": "alpha * (1 + ""#, "");
        assert!(
            s.contains("coefficients.c_lift") && s.contains("position"),
            "{s}"
        );
        let s = e(r#""c_lif": "alpha""#, "");
        assert!(s.contains("c_lif") && s.contains("c_lift"), "{s}");
        let s = e(r#""c_lift": "alpha""#, r#", "validity": {"alfa": [0, 1]}"#);
        assert!(s.contains("alfa"), "{s}");
        let s = e(r#""c_lift": "alpha""#, r#", "validity": {"alpha": [1, 0]}"#);
        assert!(s.contains("validity.alpha"), "{s}");
        let s = e(
            r#""c_lift": "alpha""#,
            r#", "environment": {"atmosphere": {"kind": "exponential", "rho0_kg_m3": -1, "scale_height_m": 7000, "speed_of_sound_m_s": 300}}"#,
        );
        assert!(s.contains("rho0_kg_m3"), "{s}");
        let text = file(r#""c_lift": "alpha""#, "").replace("\"rad\"", "\"grad\"");
        let s = ExprModel::from_json_str(&text).unwrap_err().to_string();
        assert!(s.contains("grad"), "{s}");
    }

    #[test]
    fn a_long_expression_compiles_on_the_deep_stack() {
        // 49 999 operations, a chain 25 000 deep, loaded from a thread with a small stack:
        // the deep walks run on the compile thread; evaluation is flat.
        let c = vec!["0.5*alpha"; 25_000].join(" + ");
        let text = file(&format!(r#""c_lift": "{c}""#), "");
        let v = std::thread::Builder::new()
            .stack_size(512 * 1024)
            .spawn(move || {
                let m = ExprModel::from_json_str(&text).unwrap();
                let mut x = [0.0; 13];
                x[1] = 0.25;
                let back = ExprModel::from_json_str(&m.to_json_string()).unwrap();
                assert_eq!(back, m);
                m.eval(&x)[0]
            })
            .unwrap()
            .join()
            .unwrap();
        assert!((v - 25_000.0 * 0.5 * 0.25).abs() < 1e-9, "{v}");
    }

    #[test]
    fn round_trips_through_json() {
        let m = ExprModel::from_json_str(&file(
            r#""c_lift": "0.6203*alpha""#,
            r#", "environment": {"atmosphere": {"kind": "exponential", "rho0_kg_m3": 1.2, "scale_height_m": 7000, "speed_of_sound_m_s": 300}, "radius_m": 6.4e6}"#,
        ))
        .unwrap();
        let back = ExprModel::from_json_str(&m.to_json_string()).unwrap();
        assert_eq!(back, m);
        assert_eq!(m.environment.mu_m3_s2, 3.986_004_418e14);
        assert_eq!(m.environment.radius_m, 6.4e6);
    }
}
