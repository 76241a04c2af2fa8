//! Criterion benches for the fit area: model evaluation (all twelve coefficients and totals: one
//! point of the paper model and of a model with the extended fit set's terms, and 1000 points of
//! the paper model), design-matrix assembly from compiled terms, and a least-squares fit
//! of a tall design (the size of a coarse aero sweep). Short settings: these run on a shared box.

use ahv::fit::fitset::EXTENDED_FITS_TOML;
use ahv::fit::{
    COEFFICIENTS, CoefficientModel, Coefficients, Design, FitOptions, FitSet, Model, ModelInputs,
    Readings, TermList, least_squares,
};
use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use std::hint::black_box;
use std::time::Duration;

fn inputs(n: usize) -> Vec<ModelInputs> {
    (0..n)
        .map(|i| {
            let f = i as f64 / n as f64;
            ModelInputs {
                mach: 5.0 + 2.0 * f,
                alpha_deg: -2.0 + 12.0 * f,
                beta_deg: -6.0 + 12.0 * (1.0 - f),
                de1_deg: 10.0 * f,
                de2_deg: -10.0 * f,
                dr_deg: 5.0 * f,
                altitude_km: 25.0 + 10.0 * f,
                phi: f,
            }
        })
        .collect()
}

/// A model with the terms of the extended fit set (`fits_extended.toml`, what `ahv reproduce`
/// fits): the paper's value where the paper model has the same term, 1e-4 for the extra terms.
/// Evaluation cost depends on the terms only, not on the values.
fn fitted_extended(paper: &Model) -> Model {
    let set = FitSet::from_toml_str(EXTENDED_FITS_TOML).unwrap();
    let models = COEFFICIENTS.map(|name| {
        let terms = set.get(name).unwrap().terms.clone();
        let p = paper.coefficients().get(name).unwrap();
        let values = terms
            .iter()
            .map(|t| {
                p.terms
                    .iter()
                    .position(|q| q == t)
                    .map_or(1e-4, |k| p.values[k])
            })
            .collect();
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

fn model_eval(c: &mut Criterion) {
    let m = Model::paper(&Readings::default());
    let fitted = fitted_extended(&m);
    let x = ModelInputs {
        mach: 6.0,
        alpha_deg: 4.0,
        beta_deg: 1.0,
        de1_deg: 2.0,
        de2_deg: -1.0,
        dr_deg: 0.5,
        altitude_km: 30.0,
        phi: 0.5,
    };
    let xs = inputs(1000);
    let mut g = c.benchmark_group("fit/model_eval");
    // The paper structure runs compiled code (`ahv_fit::kernel`); `paper_dag` is the same
    // model through the generic expression DAG, the path of every other structure.
    g.bench_function("paper", |b| b.iter(|| m.eval(black_box(&x))));
    g.bench_function("paper_dag", |b| b.iter(|| m.eval_dag(black_box(&x))));
    g.bench_function("fitted_extended", |b| b.iter(|| fitted.eval(black_box(&x))));
    g.throughput(Throughput::Elements(xs.len() as u64));
    g.bench_function("paper_1000_points", |b| {
        b.iter(|| {
            let mut s = 0.0;
            for x in &xs {
                s += m.eval(black_box(x)).c_lift;
            }
            black_box(s)
        })
    });
    g.finish();
}

fn design_and_lstsq(c: &mut Criterion) {
    let n = 100_000;
    let xs = inputs(n);
    let cols: Vec<Vec<f64>> = (0..8)
        .map(|k| xs.iter().map(|x| x_at(x, k)).collect())
        .collect();
    let refs: Vec<&[f64]> = cols.iter().map(|c| c.as_slice()).collect();
    let terms = TermList::parse_with(
        "1, alpha_deg, (mach*cos(beta_deg)), (mach*cos(beta_deg))*alpha_deg, \
         sqrt(mach*cos(beta_deg)), phi, alpha_deg*phi, (mach*cos(beta_deg))*phi",
        &ahv::fit::VARIABLES,
    )
    .unwrap();
    let mut g = c.benchmark_group("fit/design");
    g.throughput(Throughput::Elements(n as u64));
    g.bench_function("c_lift_e_terms_100k_rows", |b| {
        b.iter(|| black_box(terms.design_row_major(black_box(&refs)).unwrap()))
    });
    g.finish();
    let (rows, data) = terms.design_row_major(&refs).unwrap();
    let design = Design::new(rows, terms.len(), data).unwrap();
    let y: Vec<f64> = (0..rows)
        .map(|i| design.row(i).iter().sum::<f64>())
        .collect();
    let mut g = c.benchmark_group("fit/lstsq");
    g.throughput(Throughput::Elements(n as u64));
    g.bench_function("qr_100k_by_8", |b| {
        b.iter(|| black_box(least_squares(&design, black_box(&y), &FitOptions::default()).unwrap()))
    });
    g.finish();
}

fn x_at(x: &ModelInputs, k: usize) -> f64 {
    x.as_array()[k]
}

criterion_group! {
    name = benches;
    config = Criterion::default()
        .sample_size(10)
        .warm_up_time(Duration::from_secs(1))
        .measurement_time(Duration::from_secs(2));
    targets = model_eval, design_and_lstsq
}
criterion_main!(benches);
