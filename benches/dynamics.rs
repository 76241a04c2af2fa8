//! Criterion benches for the dynamics area (figures in the README): the 6-DOF right-hand side,
//! one simulated second at 1 kHz (RK4, target ≥ 1000× real time, i.e. < 1 ms), a trim, and a
//! 10⁴-point corridor on 2 threads (target ≤ 10 s; run here on a 20 × 25 slice and scaled).
//! Short set: `cargo bench --bench dynamics -- --warm-up-time 1 --measurement-time 2`.

use ahv::dynamics::cases::PaperEquations;
use ahv::dynamics::corridor::{CorridorOptions, corridor};
use ahv::dynamics::eom::{Vehicle6Dof, VehicleOptions, derivatives};
use ahv::dynamics::fit_model::{force_coefficients, model_inputs};
use ahv::dynamics::model::{AirframeData, ForceCoefficients, ForceInputs, ForceModel, Validity};
use ahv::dynamics::simulate::{OpenLoop, SimOptions, simulate};
use ahv::dynamics::trim::{TrimOptions, trim};
use ahv::fit::{Model, Readings};
use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use std::hint::black_box;

/// A model file evaluated by its expression DAG even where it has the paper structure: what a
/// model file with any other term structure costs.
struct DagOnly<'a>(&'a Model);

impl ForceModel for DagOnly<'_> {
    fn coefficients(&self, x: &ForceInputs) -> ForceCoefficients {
        force_coefficients(&self.0.eval_dag(&model_inputs(x)))
    }
    fn airframe(&self) -> AirframeData {
        self.0.airframe()
    }
    fn validity(&self) -> Validity {
        ForceModel::validity(self.0)
    }
}

fn benches(c: &mut Criterion) {
    let model = Model::paper(&Readings::default());
    let veh = Vehicle6Dof::from_model(&model, &VehicleOptions::default()).unwrap();
    let t = trim(&veh, &model, 1788.2, 24_400.0, &TrimOptions::default()).unwrap();
    let (x0, u0) = (t.state.unwrap(), t.controls.unwrap());

    let mut g = c.benchmark_group("dynamics");
    g.sample_size(10);
    g.throughput(Throughput::Elements(1));
    g.bench_function("rhs_fit_model", |b| {
        b.iter(|| derivatives(&veh, &model, black_box(&x0), black_box(&u0)).unwrap())
    });
    let pe = PaperEquations::default();
    g.bench_function("rhs_paper_equations", |b| {
        b.iter(|| derivatives(&veh, &pe, black_box(&x0), black_box(&u0)).unwrap())
    });
    // One simulated second at 1 kHz (1000 RK4 steps, open loop from trim; log at 1 Hz).
    let opts = SimOptions {
        duration_s: 1.0,
        dt_s: 1e-3,
        log_rate_hz: 1.0,
        ..SimOptions::default()
    };
    g.throughput(Throughput::Elements(1000));
    g.bench_function("simulate_1s_at_1khz", |b| {
        b.iter(|| {
            simulate(
                &veh,
                &model,
                black_box(&x0),
                &mut OpenLoop(u0),
                &opts,
                &mut |_| Ok(()),
            )
            .unwrap()
        })
    });
    // The same model file through its expression DAG (the path of any other term structure).
    let dag = DagOnly(&model);
    g.bench_function("simulate_1s_at_1khz_dag", |b| {
        b.iter(|| {
            simulate(
                &veh,
                &dag,
                black_box(&x0),
                &mut OpenLoop(u0),
                &opts,
                &mut |_| Ok(()),
            )
            .unwrap()
        })
    });
    // The same with the hand-coded Eqs. 2-13 and the paper's printed values (no model file).
    g.bench_function("simulate_1s_at_1khz_paper_equations", |b| {
        b.iter(|| {
            simulate(
                &veh,
                &pe,
                black_box(&x0),
                &mut OpenLoop(u0),
                &opts,
                &mut |_| Ok(()),
            )
            .unwrap()
        })
    });
    g.throughput(Throughput::Elements(1));
    g.bench_function("trim_full_p1", |b| {
        b.iter(|| {
            trim(
                &veh,
                &model,
                black_box(1788.2),
                24_400.0,
                &TrimOptions::default(),
            )
            .unwrap()
        })
    });
    // 500-point corridor slice on 2 threads (×20 for the 10⁴-point target).
    let speeds: Vec<f64> = (0..20).map(|k| 1400.0 + 40.0 * k as f64).collect();
    let alts: Vec<f64> = (0..25).map(|k| 20_000.0 + 500.0 * k as f64).collect();
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(2)
        .build()
        .unwrap();
    g.throughput(Throughput::Elements(500));
    g.bench_function("corridor_500_points_2_threads", |b| {
        b.iter(|| {
            pool.install(|| {
                corridor(&veh, &model, &speeds, &alts, &CorridorOptions::default()).unwrap()
            })
        })
    });
    g.finish();
}

criterion_group!(dyn_benches, benches);
criterion_main!(dyn_benches);
