//! Criterion benches for the gas area: per-panel pressure-method throughput (the aero kernel's
//! inner call), per-Mach table construction, and single gas-relation calls.
//! Run briefly: `cargo bench --bench gas -- --warm-up-time 1 --measurement-time 2`.

use ahv::aero::methods::{MachConstants, Method, pressure_coefficient_sin};
use ahv::gas::{GAMMA_AIR, cone, oblique_shock, prandtl_meyer};
use criterion::{BenchmarkId, Criterion, Throughput, criterion_group, criterion_main};
use std::hint::black_box;

const PANELS: usize = 4096;

/// Impact sines spread over [−1, 1] as on a closed body (half windward, half leeward).
fn sines() -> Vec<f64> {
    (0..PANELS)
        .map(|i| {
            let x = (i as f64 + 0.5) / PANELS as f64;
            (std::f64::consts::PI * (x - 0.5)).sin()
        })
        .collect()
}

fn methods(c: &mut Criterion) {
    let k = MachConstants::new(6.0, GAMMA_AIR).expect("valid Mach");
    let _ = k.cone_table();
    let s = sines();
    let mut group = c.benchmark_group("panel_cp_m6");
    group.throughput(Throughput::Elements(PANELS as u64));
    for method in [
        Method::Zero,
        Method::Newtonian,
        Method::DahlemBuck,
        Method::PrandtlMeyer,
        Method::TangentCone,
        Method::TangentConeExact,
        Method::TangentWedge,
    ] {
        group.bench_with_input(BenchmarkId::from_parameter(method), &method, |b, &m| {
            b.iter(|| {
                let mut sum = 0.0;
                for &x in black_box(&s) {
                    sum += pressure_coefficient_sin(m, x, &k).cp;
                }
                black_box(sum)
            })
        });
    }
    // The paper's airframe mix: Dahlem–Buck windward, Prandtl–Meyer leeward.
    group.bench_function("paper-mix-db-pm", |b| {
        b.iter(|| {
            let mut sum = 0.0;
            for &x in black_box(&s) {
                let m = if x > 0.0 {
                    Method::DahlemBuck
                } else {
                    Method::PrandtlMeyer
                };
                sum += pressure_coefficient_sin(m, x, &k).cp;
            }
            black_box(sum)
        })
    });
    group.finish();
}

fn setup(c: &mut Criterion) {
    let mut group = c.benchmark_group("per_mach_setup");
    group.sample_size(10);
    group.bench_function("MachConstants::new", |b| {
        b.iter(|| MachConstants::new(black_box(6.0), GAMMA_AIR))
    });
    group.bench_function("ConeTable::new", |b| {
        b.iter(|| cone::ConeTable::new(black_box(6.0), GAMMA_AIR))
    });
    group.finish();
}

fn relations(c: &mut Criterion) {
    let mut group = c.benchmark_group("gas_relations");
    group.bench_function("oblique_shock", |b| {
        b.iter(|| oblique_shock::oblique_shock(black_box(6.0), black_box(0.17), GAMMA_AIR))
    });
    group.bench_function("mach_from_nu", |b| {
        b.iter(|| prandtl_meyer::mach_from_nu(black_box(1.5), GAMMA_AIR))
    });
    group.bench_function("taylor_maccoll", |b| {
        b.iter(|| cone::taylor_maccoll(black_box(6.0), black_box(0.17), GAMMA_AIR))
    });
    group.finish();
}

criterion_group!(benches, methods, setup, relations);
criterion_main!(benches);
