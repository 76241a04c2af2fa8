//! The models' evaluation against the per-term interpreter, bit for bit: [`Model::eval`] (the
//! paper kernel where a model has the paper's structure) and [`Model::eval_dag`] (the one
//! expression DAG of the crate-private `program` module) give the bits of evaluating each term
//! with [`CompiledTerm::eval`](crate::terms::CompiledTerm::eval) and summing, for the paper
//! model in each reading, for fitted term sets and for uneven and big lists. Test code only, at
//! the top of the crate's modules (it builds paper models and reads the fits file).

use crate::fitsfile::{EXTENDED_FITS_TOML, FitSet};
use crate::model::{
    COEFFICIENTS, CoefficientModel, Coefficients, Model, ModelInputs, ModelOutputs, VARIABLES,
};
use crate::paper::Readings;
use crate::program::Program;
use crate::program::tests::{Rng, canon};
use crate::terms::TermList;

fn inputs(rng: &mut Rng) -> ModelInputs {
    ModelInputs {
        mach: rng.value(-1.0, 10.0),
        alpha_deg: rng.value(-30.0, 30.0),
        beta_deg: rng.value(-30.0, 30.0),
        de1_deg: rng.value(-30.0, 30.0),
        de2_deg: rng.value(-30.0, 30.0),
        dr_deg: rng.value(-30.0, 30.0),
        altitude_km: rng.value(0.0, 80.0),
        phi: rng.value(-0.5, 1.5),
    }
}

/// The model evaluated as before the DAG: `Σ values[k] · CompiledTerm::eval` per coefficient.
fn reference_eval(m: &Model, x: &ModelInputs) -> [u64; 16] {
    let vars = x.as_array();
    let mut v = [0.0; 12];
    for (o, c) in v.iter_mut().zip(m.coefficients().as_array()) {
        if c.terms.is_empty() {
            continue;
        }
        let list = TermList::from_strings(&c.terms, &VARIABLES).unwrap();
        let mut s = 0.0;
        for (w, t) in c.values.iter().zip(list.compiled()) {
            s += w * t.eval(&vars);
        }
        *o = s;
    }
    let o = ModelOutputs::from_twelve(v);
    bits(&o)
}

fn bits(o: &ModelOutputs) -> [u64; 16] {
    o.as_pairs().map(|(_, v)| canon(v))
}

/// Asserts that [`Model::eval`] (the paper-structure kernel where the model has that
/// structure) and [`Model::eval_dag`] give the bits of the per-term interpreter at `n`
/// random points (special values included).
pub(crate) fn assert_bit_identical(m: &Model, what: &str, n: usize, seed: u64) {
    let mut rng = Rng(seed);
    for i in 0..n {
        let x = inputs(&mut rng);
        let want = reference_eval(m, &x);
        assert_eq!(bits(&m.eval(&x)), want, "{what}, point {i}: {x:?}");
        assert_eq!(
            bits(&m.eval_dag(&x)),
            want,
            "{what} (DAG), point {i}: {x:?}"
        );
    }
}

/// A model with the terms of `set` and random values (a fit's values are arbitrary numbers).
fn model_of(set: &FitSet, seed: u64) -> Model {
    model_with(
        COEFFICIENTS.map(|name| set.get(name).unwrap().terms.clone()),
        seed,
    )
}

/// A model with the term lists `lists` ([`COEFFICIENTS`] order) and random values.
fn model_with(lists: [Vec<String>; 12], seed: u64) -> Model {
    let mut rng = Rng(seed);
    let paper = Model::paper(&Readings::default());
    let models = lists.map(|terms| {
        let values = terms.iter().map(|_| rng.uniform(-2.0, 2.0)).collect();
        CoefficientModel::new(terms, values, None)
    });
    Model::new(
        "fit",
        paper.vehicle.clone(),
        paper.validity.clone(),
        Coefficients::from_array(models),
    )
    .unwrap()
}

/// The pair sums with empty lists, one long list and odd lengths (pairs padded in either
/// lane), and the general path of a program of more than 256 slots.
#[test]
fn uneven_and_big_models_match_the_interpreter_bit_for_bit() {
    let t = |s: &str| s.split(", ").map(String::from).collect::<Vec<_>>();
    let mut lists: [Vec<String>; 12] = Default::default();
    lists[1] = t(
        "1, alpha_deg, mach*cos(beta_deg), sqrt(mach), phi*alpha_deg^3, \
         de1_deg-de2_deg, dr_deg^2, altitude_km, mach^2, 1/mach, alpha_deg",
    );
    lists[4] = t("beta_deg, alpha_deg");
    lists[7] = t("phi");
    lists[10] = t("mach*alpha_deg, 1, cos(alpha_deg), sin(beta_deg), dr_deg/alpha_deg");
    let m = model_with(lists.clone(), 5);
    assert!(m.runs_small());
    assert_bit_identical(&m, "uneven lists", 3000, 300);
    // Two slots per term (a constant and a sum) past the first: over 256 in all.
    lists[0] = (1..=150)
        .map(|k| format!("(mach+{k}.5)*alpha_deg"))
        .collect();
    let m = model_with(lists, 6);
    assert!(!m.runs_small());
    assert_bit_identical(&m, "model of more than 256 slots", 1000, 301);
}

#[test]
fn paper_models_match_the_interpreter_bit_for_bit() {
    let mut readings = vec![Readings::default()];
    for pair in [
        "angles=rad",
        "c_le=ocr",
        "c_le=sqrt",
        "c_me=truncated",
        "ct_last=linear",
        "c_side_sign=-1",
    ] {
        let mut r = Readings::default();
        r.set_pair(pair).unwrap();
        readings.push(r);
    }
    for (i, r) in readings.iter().enumerate() {
        let m = Model::paper(r);
        assert_bit_identical(&m, &format!("paper {:?}", r.to_map()), 3000, 17 + i as u64);
    }
}

#[test]
fn fitted_models_match_the_interpreter_bit_for_bit() {
    let ext = FitSet::from_toml_str(EXTENDED_FITS_TOML).unwrap();
    for seed in 0..4 {
        let extended = model_of(&ext, seed);
        assert!(!extended.uses_paper_kernel());
        assert_bit_identical(&extended, "extended fit set", 3000, 100 + seed);
        let base = model_of(&FitSet::builtin(), seed);
        // The built-in set is the paper structure: this runs the compiled kernel.
        assert!(base.uses_paper_kernel());
        assert_bit_identical(&base, "built-in fit set", 3000, 200 + seed);
    }
}

/// Shared subexpressions are computed once: the extended set's 80 terms (about 190
/// operations term by term) take a few dozen nodes.
#[test]
fn the_extended_set_shares_its_subexpressions() {
    let ext = FitSet::from_toml_str(EXTENDED_FITS_TOML).unwrap();
    let lists: Vec<TermList> = COEFFICIENTS
        .iter()
        .map(|n| TermList::from_strings(&ext.get(n).unwrap().terms, &VARIABLES).unwrap())
        .collect();
    let p = Program::compile(
        lists.iter().flat_map(|l| l.terms()).map(|t| &t.expr),
        &VARIABLES,
    )
    .unwrap();
    let n_terms: usize = lists.iter().map(TermList::len).sum();
    assert_eq!(p.slots().len(), n_terms);
    assert!(p.n_nodes() < 60, "{} nodes: {p:?}", p.n_nodes());
}

#[test]
fn the_paper_model_runs_the_kernel_and_other_structures_the_dag() {
    assert!(Model::paper(&Readings::default()).uses_paper_kernel());
    // Readings that change a term list fall back to the DAG.
    for pair in ["angles=rad", "c_le=ocr", "ct_last=linear", "c_me=truncated"] {
        let mut r = Readings::default();
        r.set_pair(pair).unwrap();
        assert!(!Model::paper(&r).uses_paper_kernel(), "{pair}");
    }
}

#[test]
fn kernel_and_dag_agree_bit_for_bit_at_edge_inputs() {
    let m = Model::paper(&Readings::default());
    for x in [
        ModelInputs::default(),
        ModelInputs {
            mach: 0.0,
            beta_deg: -0.0,
            de1_deg: -0.0,
            de2_deg: 0.0,
            phi: -0.0,
            ..Default::default()
        },
        ModelInputs {
            mach: 7.0,
            alpha_deg: 10.0,
            beta_deg: 6.0,
            de1_deg: 20.0,
            de2_deg: -20.0,
            dr_deg: -10.0,
            altitude_km: 35.0,
            phi: 1.0,
        },
    ] {
        let (k, d) = (m.eval(&x), m.eval_dag(&x));
        let bits = |o: &ModelOutputs| o.as_pairs().map(|(_, v)| v.to_bits());
        assert_eq!(bits(&k), bits(&d), "{x:?}");
    }
}
