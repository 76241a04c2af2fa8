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
pub use crate::model_data::{
    COEFFICIENTS, CoefficientModel, Coefficients, Interval, ModelInputs, ModelOutputs, VARIABLES,
    Validity, VehicleData,
};
use crate::program::{Program, SMALL_SLOTS, index_mask};
use crate::terms::TermList;
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;
use std::path::Path;

/// The format tag of a model file.
pub const FORMAT: &str = "ahv-model/1";

/// The report of one model evaluation ([`Model::eval_report`]).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct EvalReport {
    /// The coefficients and totals.
    #[serde(flatten)]
    pub outputs: ModelOutputs,
    /// Names of the inputs outside the model's validity ranges.
    pub outside_validity: Vec<&'static str>,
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
