//! Criterion benches of the in-process pipeline (figures in the README's speed table):
//! - `pipeline/fits_table3_2_threads`: the twelve fits of Eqs. 2–13 (extended set, 5-fold
//!   cross-validation, as `ahv reproduce` fits) on the paper grids' databases in memory
//!   (616 005 aero rows, the `ok` rows of 81 081 engine rows), on a 2-thread pool; target ≤ 1 s;
//! - `pipeline/search_table3_2_threads`: the structure search of `ahv fit --search` (12
//!   coefficients, ≤ 14 terms, degree 3, 5 grouped folds, the drag relative-weighted, then the
//!   fits of the selected terms)
//!   on the same databases, 2 threads; target ≤ 5 s;
//! - `pipeline/design_quick` and `pipeline/design_paper`: one whole design through the pipeline
//!   with a configuration patch (validate, mesh, aero database, engine database, the twelve fits,
//!   trim at Table 6 point 1) on the quick and on the paper grids, on a 2-thread pool.
//!
//! Short set: `cargo bench --bench pipeline -- --warm-up-time 1 --measurement-time 3`.

use ahv::fit::{FitOptions, FitSet};
use ahv::pipeline::{AeroGrid, EngineGrid, FlightPoint, Pipeline, fit_databases};
use criterion::{Criterion, criterion_group, criterion_main};
use std::hint::black_box;

fn pool() -> rayon::ThreadPool {
    rayon::ThreadPoolBuilder::new()
        .num_threads(2)
        .build()
        .expect("a 2-thread pool")
}

/// One design: the default vehicle with a longer wing span, through every step to trim.
fn design(aero: &AeroGrid, engine: &EngineGrid) -> f64 {
    let fitted = Pipeline::patched(
        &Default::default(),
        &[("vehicle.wing.span_m", toml::Value::Float(0.36))],
    )
    .and_then(|p| p.aero_db(aero))
    .and_then(|p| p.engine_db(engine))
    .and_then(|p| p.fit())
    .expect("the design runs");
    let t = fitted.trim(FlightPoint::TABLE6[0]).expect("trim runs");
    t.mach
}

fn benches(c: &mut Criterion) {
    let pool = pool();
    let p = Pipeline::default_vehicle().expect("the default vehicle");
    let (aero, engine) = pool.install(|| {
        (
            p.aero_database(&AeroGrid::paper()).expect("aero database"),
            p.engine_database(&EngineGrid::paper())
                .expect("engine database"),
        )
    });
    let set = FitSet::from_toml_str(ahv::fit::fitset::EXTENDED_FITS_TOML).expect("the fit set");
    let opts = FitOptions {
        folds: 5,
        ..Default::default()
    };

    let mut g = c.benchmark_group("pipeline");
    g.sample_size(10);
    g.bench_function("search_table3_2_threads", |b| {
        b.iter(|| {
            pool.install(|| {
                ahv::fitcheck::search_databases(
                    black_box(&aero),
                    black_box(&engine),
                    ahv::fit::VehicleData::paper(43.0),
                    &Default::default(),
                    &opts,
                )
                .expect("the search")
            })
        })
    });
    g.bench_function("fits_table3_2_threads", |b| {
        b.iter(|| {
            pool.install(|| {
                fit_databases(
                    black_box(&aero),
                    black_box(&engine),
                    &set,
                    ahv::fit::VehicleData::paper(43.0),
                    &opts,
                )
                .expect("the fits")
            })
        })
    });
    g.bench_function("design_quick", |b| {
        b.iter(|| pool.install(|| design(&AeroGrid::quick(), &EngineGrid::quick())))
    });
    g.bench_function("design_paper", |b| {
        b.iter(|| pool.install(|| design(&AeroGrid::paper(), &EngineGrid::paper())))
    });
    g.finish();
}

criterion_group!(pipeline, benches);
criterion_main!(pipeline);
