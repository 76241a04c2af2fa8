//! `ahv reproduce`: the whole paper from the default vehicle in one run (issues 7 and 14).
//!
//! The run is one process: every step is a call of `ahv::pipeline` (configuration → mesh →
//! aero database → engine database → the twelve fits → trim, corridor, linearization and
//! simulation of the fitted and of the published model), the same functions the single-purpose
//! subcommands call, so every number comes from the code path the CLI contract describes.
//! The databases stay in memory between the steps; they are written beside the report as CSV
//! (`aero.csv`, `engine.csv`) for the reader, never read back. The report is rendered from the
//! steps' typed results; a step that fails stops the run (exit code 1) with the step's name.

use crate::cmd_aero::{aero_figures, sidecar_json, sidecar_path, vehicle_description};
use crate::cmd_dynamics::{corridor_csv, corridor_svg, simulate_to_files};
use crate::util::{atomic_write, input_error, pipeline_error, progress_bar, thread_pool};
use ahv::dynamics::corridor::{CorridorCell, CorridorOptions};
use ahv::dynamics::scenario::StepCommand;
use ahv::dynamics::simulate::{
    InputChannel, InputEvent, InputShape, SimOptions, SimulationSummary,
};
use ahv::dynamics::trim::TrimResult;
use ahv::fit::{FitOptions, FitSet, Model, Readings};
use ahv::geometry::Deflections;
use ahv::geometry::summary::GeometrySummary;
use ahv::pipeline::{
    AeroGrid, Control, EngineDatabase, EngineGrid, FlightModel, FlightPoint, Pipeline, range,
};
use ahv::scramjet::{EnginePoint, FlightState};
use ahv::study::Fidelity;
use anyhow::{Context, Result, anyhow};
use clap::Args;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::time::Instant;

/// Arguments of `ahv reproduce`.
#[derive(Args)]
#[command(after_long_help = "\
Steps, in order (each timed; each is what the subcommand named beside it computes):
  geometry      as ahv geometry               → geometry/ (PLOT3D, STL, SVG = Fig. 1, geometry.json)
  aero          as ahv aero sweep --preset paper, ahv aero plot → aero.csv, Figs. 3-4
  engine        as ahv engine sweep (20-36 km: Table 6 lies below Table 3), ahv engine plot → engine.csv, Fig. 6
  fits          as ahv fit --aero --engine     → model_fitted.json, fit.md (Table 5 beside ours)
  paper model   as ahv model paper             → model_paper.json (default reading)
  per model     as ahv trim (Table 6 points), ahv corridor --check paper (Fig. 7),
                ahv linearize (eigenvalues at point 1), ahv simulate (MCAP + time histories)
  iterations    the design iteration of the default vehicle: each row a configuration patch
                through the same pipeline on the quick grids

Everything runs in this one process, the databases stay in memory (the CSVs are written for
the reader); a step that fails stops the run with exit code 1 and the step's name.

A vehicle without an engine (--preset winged-cone, or any [[vehicle.components]] config) runs
the steps that apply to it: geometry, the aero database and figures, the fits of the six aero
coefficients, and for the winged-cone the comparison with NASA TM-102610 (tm102610_comparison.svg).

Examples:
  ahv reproduce --out out            # the full run
  ahv reproduce --out out --quick    # coarse grids; same report structure
  ahv reproduce --preset winged-cone --out wc   # NASA's winged-cone against TM-102610")]
pub(crate) struct ReproduceArgs {
    /// Output folder for report.md and its figures (SVG) and tables (CSV, JSON, MCAP).
    #[arg(long, value_name = "DIR")]
    pub(crate) out: PathBuf,
    /// Coarse grids (same steps and report structure).
    #[arg(long)]
    pub(crate) quick: bool,
    /// Vehicle configuration (TOML); the built-in default vehicle without it.
    #[arg(long, value_name = "FILE.toml", conflicts_with = "preset")]
    pub(crate) config: Option<PathBuf>,
    /// A built-in vehicle instead of --config: `paper` (the default) or `winged-cone` (NASA
    /// TM-102610, aero only: geometry, aero database, aero fits and the comparison with the
    /// TM's published lift and pitching moment).
    #[arg(long, value_name = "NAME")]
    pub(crate) preset: Option<String>,
    /// Worker threads for the sweeps, fits and corridors (default: all cores).
    #[arg(long)]
    pub(crate) threads: Option<usize>,
}

/// δT of the report's engine operating points at Mach 5, 6, 7 (30 km): below the choking
/// equivalence ratio at Mach 5 (≈ 0.29), so that the three compare at the same δT.
const ENGINE_POINT_PHI: &str = "0.25";

/// Mach numbers of the report's engine operating points, as printed.
const ENGINE_POINT_MACHS: [&str; 3] = ["5", "6", "7"];

/// δT axis of the report's fixed-δT Mach-trend table (Mach 5, 6, 7 at α 0, 30 km); it includes
/// `ENGINE_POINT_PHI`, the δT the "Differences" section quotes as the high one.
const TREND_PHI: [f64; 4] = [0.05, 0.1, 0.15, 0.25];

/// A3/A2 of the diverging-combustor variant in the Mach-trend table.
const DIVERGING_AREA_RATIO: f64 = 1.6;

/// The configuration patch of the diverging-combustor variant.
fn diverging_patch() -> [(&'static str, toml::Value); 2] {
    [
        ("engine.combustor", toml::Value::String("shapiro".into())),
        (
            "engine.combustor_area_ratio",
            toml::Value::Float(DIVERGING_AREA_RATIO),
        ),
    ]
}

/// The afterbody's fraction of the total thrust (none without both, or at zero thrust).
fn afterbody_share(afterbody_n: Option<f64>, total_n: Option<f64>) -> Option<f64> {
    match (afterbody_n, total_n) {
        (Some(a), Some(t)) if t.abs() > 0.0 => Some(a / t),
        _ => None,
    }
}

/// The distinct δT of trend rows that pass `pick`, ascending.
fn trend_phis(rows: &[TrendRow], pick: impl Fn(f64) -> bool) -> Vec<f64> {
    let mut phis: Vec<f64> = rows.iter().map(|r| r.phi).filter(|&p| pick(p)).collect();
    phis.sort_by(f64::total_cmp);
    phis.dedup();
    phis
}

/// One row of a Mach-trend sweep.
struct TrendRow {
    phi: f64,
    status: &'static str,
    thrust_uninstalled_n: Option<f64>,
    afterbody_share: Option<f64>,
}

/// The rows of a Mach-trend engine database.
fn trend_rows(db: &EngineDatabase) -> Vec<TrendRow> {
    let col = |name: &str| db.column(name).map(<[Option<f64>]>::to_vec);
    let tc = col("thrust_uninstalled_n").unwrap_or_default();
    let ta = col("thrust_afterbody_n").unwrap_or_default();
    let tt = col("thrust_n").unwrap_or_default();
    (0..db.rows())
        .map(|i| TrendRow {
            phi: db.axis_value(4, i),
            status: db.status[i].as_str(),
            thrust_uninstalled_n: tc.get(i).copied().flatten(),
            afterbody_share: afterbody_share(
                ta.get(i).copied().flatten(),
                tt.get(i).copied().flatten(),
            ),
        })
        .collect()
}

/// One timed step of the run.
pub(crate) struct Step {
    pub(crate) name: String,
    pub(crate) secs: f64,
}

/// Times the steps and turns a failure into "step NAME failed" (exit code 1).
pub(crate) struct Clock {
    pub(crate) steps: Vec<Step>,
    pub(crate) pb: indicatif::ProgressBar,
}

impl Clock {
    /// Step `geometry`: the files of `ahv geometry` for the undeflected vehicle in `out/geometry`.
    pub(crate) fn geometry(&mut self, p: &Pipeline, out: &Path) -> Result<GeometrySummary> {
        self.step("geometry", || {
            crate::cmd_geometry::write_files(
                &p.config().vehicle,
                &Deflections::from_deg(0.0, 0.0, 0.0),
                &out.join("geometry"),
            )
        })
    }

    /// Step `aero figures`: the longitudinal and lateral sweeps at `machs` (α −2° to `alpha_max`
    /// by 0.5°, β ±6° by 0.5°) drawn into `out/fig3_longitudinal.svg` and `out/fig4_lateral.svg`.
    pub(crate) fn aero_figures(
        &mut self,
        p: &Pipeline,
        out: &Path,
        machs: &[f64],
        alpha_max_deg: f64,
    ) -> Result<crate::cmd_aero::AeroFigures> {
        self.step("aero figures", || {
            let figs = aero_figures(
                p.aero_source(),
                p.laws(),
                machs,
                &range(-2.0, alpha_max_deg, 0.5),
                &range(-6.0, 6.0, 0.5),
                0.0,
                p.config().viscous.as_ref(),
            )?;
            write(
                &out.join("fig3_longitudinal.svg"),
                figs.longitudinal_svg.as_bytes(),
            )?;
            write(&out.join("fig4_lateral.svg"), figs.lateral_svg.as_bytes())?;
            Ok(figs)
        })
    }

    pub(crate) fn step<T>(&mut self, name: &str, f: impl FnOnce() -> Result<T>) -> Result<T> {
        self.pb.set_message(name.to_string());
        let t = Instant::now();
        let out = f().map_err(|e| anyhow!("step {name} failed: {e:#}"))?;
        self.steps.push(Step {
            name: name.to_string(),
            secs: t.elapsed().as_secs_f64(),
        });
        self.pb.inc(1);
        Ok(out)
    }
}

/// The spacing of a uniform axis (0 for a single value).
fn step_of(axis: &[f64]) -> f64 {
    match axis {
        [first, .., last] => (last - first) / (axis.len() - 1) as f64,
        _ => 0.0,
    }
}

pub(crate) fn fmt(v: Option<f64>, digits: usize) -> String {
    match v {
        Some(x) => format!("{x:.digits$}"),
        None => "–".to_string(),
    }
}

/// Per-model results gathered for the report.
struct ModelRun {
    label: String,
    tag: &'static str,
    /// The model file beside the report (`None` for the table model, which is the databases
    /// themselves: `aero.csv` and `engine.csv`).
    file: Option<String>,
    trims: Vec<TrimResult>,
    checks: Vec<CorridorCell>,
    /// Grid cells inside the corridor, and the corridor's area (cells × ΔV × ΔH) [m/s · km].
    inside_cells: usize,
    corridor_area: f64,
    eigenvalues: Vec<(f64, f64)>,
    /// The short-period pole at point 1 (largest real part of the modes so named) [1/s].
    short_period: Option<f64>,
    /// The scenarios from trim at point 1: altitude step, speed step (closed loop), open loop.
    scenarios: Vec<Scenario>,
}

/// One simulated scenario of a model (`ahv simulate` with a commanded step, or open loop).
struct Scenario {
    /// What was commanded (report text).
    what: &'static str,
    /// The file stem of its MCAP log and SVG time histories.
    stem: String,
    /// The run's summary, or why it could not start (a commanded point without a trim).
    summary: std::result::Result<SimulationSummary, String>,
}

/// The step scenarios of the report: +200 m and +20 m/s commanded at 5 s (2 s for `--quick`),
/// tracked by the LQR with reference feedforward along a ramp stretched to the model's excess
/// power (each run lasts until 30 s after its ramp, at least 65 s), and the open-loop run from trim kicked by a
/// 0.1° elevator pulse of 0.1 s at 1 s (without it a trim with a zero residual would sit still).
fn scenarios(quick: bool) -> [(&'static str, &'static str, Control, Vec<InputEvent>); 3] {
    let t0 = if quick { 2.0 } else { 5.0 };
    let step = |dh: f64, dv: f64| {
        Control::Track(StepCommand {
            altitude_step_m: dh,
            speed_step_m_s: dv,
            step_time_s: t0,
            ..StepCommand::default()
        })
    };
    let kick = InputEvent {
        channel: InputChannel::De,
        shape: InputShape::Step,
        start_s: 1.0,
        duration_s: 0.1,
        amplitude: 0.1f64.to_radians(),
    };
    [
        (
            "altitude step +200 m (closed loop)",
            "altitude_step",
            step(200.0, 0.0),
            Vec::new(),
        ),
        (
            "speed step +20 m/s (closed loop)",
            "speed_step",
            step(0.0, 20.0),
            Vec::new(),
        ),
        (
            "open loop from trim, 0.1° elevator pulse at 1 s",
            "open_loop",
            Control::None,
            vec![kick],
        ),
    ]
}

/// One row of the design iteration: the patch's description and what the pipeline found.
struct IterationRow {
    moment_ref: String,
    tail: String,
    trim: String,
    derivatives: String,
    verdict: &'static str,
    bold: bool,
}

/// The whole configuration of `--config` (or the default), as given.
fn load_raw(path: Option<&Path>) -> Result<ahv::config::Config> {
    match path {
        None => Ok(ahv::config::Config::default()),
        Some(p) => {
            let text = std::fs::read_to_string(p)
                .map_err(|e| input_error(format!("--config {}: {e}", p.display())))?;
            ahv::config::Config::from_toml_str(&text)
                .map_err(|e| input_error(format!("--config {}: {e}", p.display())))
        }
    }
}

pub(crate) fn write(path: &Path, bytes: &[u8]) -> Result<()> {
    atomic_write(path, bytes).with_context(|| format!("writing {}", path.display()))
}

pub(crate) fn run(a: ReproduceArgs) -> Result<()> {
    let t_all = Instant::now();
    if a.out.exists() && !a.out.is_dir() {
        return Err(input_error(format!(
            "--out {}: exists and is not a folder",
            a.out.display()
        )));
    }
    // Bad input (a configuration that does not validate) is exit code 2, before any step.
    let raw = match a.preset.as_deref() {
        None => load_raw(a.config.as_deref())?,
        Some(name) => {
            let text = ahv::config::preset_toml(name).ok_or_else(|| {
                input_error(format!(
                    "--preset {name:?}: allowed one of {}",
                    ahv::geometry::presets::PRESETS.join(", ")
                ))
            })?;
            ahv::config::Config::from_toml_str(&text)
                .map_err(|e| input_error(format!("--preset {name}: {e}")))?
        }
    };
    let pipeline = Pipeline::new(raw).map_err(pipeline_error)?;
    std::fs::create_dir_all(&a.out)
        .with_context(|| format!("creating the output folder {}", a.out.display()))?;
    let pool = thread_pool(a.threads)?;
    if !pipeline.has_engine() {
        // A component vehicle (winged-cone): the steps that apply to aerodynamics only.
        return pool.install(|| crate::cmd_reproduce_aero::run_aero_only(&a, &pipeline, t_all));
    }
    pool.install(|| run_steps(&a, &pipeline, t_all))
}

fn run_steps(a: &ReproduceArgs, p: &Pipeline, t_all: Instant) -> Result<()> {
    let out = a.out.as_path();
    let mut clock = Clock {
        steps: Vec::new(),
        pb: progress_bar(24, "reproduce"),
    };

    // 1. Geometry (Fig. 1).
    let geometry = clock.geometry(p, out)?;

    // 2. Aerodynamic database (Table 3 ranges) and Figs. 3-4.
    // The grids of a quick / paper-fidelity design study (one definition of each).
    let fidelity = if a.quick {
        Fidelity::Quick
    } else {
        Fidelity::Paper
    };
    let aero_grid = fidelity.aero_grid();
    let aero_db = clock.step("aero database", || {
        p.aero_database(&aero_grid).map_err(anyhow::Error::new)
    })?;
    let figures = clock.aero_figures(p, out, &[5.0, 6.0, 7.0], 10.0)?;

    // 3. Engine database and Fig. 6.
    let engine_grid = fidelity.engine_grid();
    let engine_db = clock.step("engine database", || {
        p.engine_database(&engine_grid).map_err(anyhow::Error::new)
    })?;
    clock.step("engine figure", || {
        let svg = crate::cmd_engine::fig6_svg(
            p.engine()?,
            &[5.0, 6.0, 7.0],
            &range(0.0, 1.0, 0.02),
            0.0,
            30.0,
        )?;
        write(&out.join("fig6_engine.svg"), svg.as_bytes())
    })?;
    let phi_points: f64 = ENGINE_POINT_PHI.parse().unwrap_or(0.25);
    let engine_points: Vec<(&str, EnginePoint)> = clock.step("engine points", || {
        ENGINE_POINT_MACHS
            .iter()
            .map(|m| {
                let state = FlightState {
                    mach: m.parse().unwrap_or(6.0),
                    alpha_rad: 0.0,
                    beta_rad: 0.0,
                    altitude_m: 30.0 * 1e3,
                    phi: phi_points,
                };
                Ok((*m, p.engine_point(&state)?))
            })
            .collect::<Result<_>>()
    })?;
    // The paper's fixed-δT Mach trend of the uninstalled thrust, for this engine and for the
    // same engine with a diverging (Shapiro, A3/A2 = DIVERGING_AREA_RATIO) combustor.
    let trend_grid = EngineGrid {
        mach: vec![5.0, 6.0, 7.0],
        alpha_deg: vec![0.0],
        beta_deg: vec![0.0],
        altitude_km: vec![30.0],
        phi: TREND_PHI.to_vec(),
    };
    let engine_trend = clock.step("engine trend", || {
        let diverging = p.patch(&diverging_patch())?;
        let text = format!(
            "# `ahv reproduce`: the vehicle with a diverging combustor (Shapiro, A3/A2 = \
             {DIVERGING_AREA_RATIO}), for the fixed-δT Mach trend of the report.\n{}",
            toml::to_string(diverging.raw_config())
                .context("writing the diverging-combustor config")?
        );
        write(&out.join("engine_diverging.toml"), text.as_bytes())?;
        let mut trend = Vec::new();
        for (label, file, pipe) in [
            ("this engine", "engine_trend.csv", p),
            (
                "diverging combustor",
                "engine_trend_diverging.csv",
                &diverging,
            ),
        ] {
            let db = pipe.engine_database(&trend_grid)?;
            write(&out.join(file), &db.to_csv())?;
            trend.push((label, file, trend_rows(&db)));
        }
        Ok(trend)
    })?;

    // 4. The twelve fits (Table 5), on the databases in memory; meanwhile the databases are
    // written as CSV for the reader.
    let set = FitSet::from_toml_str(ahv::fit::fitset::EXTENDED_FITS_TOML)
        .map_err(|e| anyhow!("the built-in extended fit set: {e}"))?;
    let (fits, written) = clock.step("fits", || {
        let (fits, written) = rayon::join(
            || {
                ahv::pipeline::fit_databases(
                    &aero_db,
                    &engine_db,
                    &set,
                    &FitOptions {
                        folds: 5,
                        ..Default::default()
                    },
                )
            },
            || -> Result<()> {
                let aero_csv = out.join("aero.csv");
                write(&aero_csv, &aero_db.to_csv())?;
                let description =
                    vehicle_description(a.config.as_deref(), p.aero_source(), &p.config().aero);
                let sidecar = sidecar_json(
                    &aero_csv,
                    &aero_db,
                    (!a.quick).then_some("paper"),
                    description,
                );
                let text = serde_json::to_string_pretty(&sidecar)? + "\n";
                write(&sidecar_path(&aero_csv), text.as_bytes())?;
                write(&out.join("engine.csv"), &engine_db.to_csv())
            },
        );
        Ok((fits?, written))
    })?;
    written?;
    let mut fits = fits;
    fits.model.description = format!(
        "least-squares fits of Eqs. 2-13 on aero.csv ({} rows) and engine.csv ({} of {} rows \
         with status ok)",
        aero_db.rows(),
        engine_db.ok_rows(),
        engine_db.rows()
    );
    clock.step("fit files", || {
        write(
            &out.join("fits_extended.toml"),
            ahv::fit::fitset::EXTENDED_FITS_TOML.as_bytes(),
        )?;
        crate::cmd_fit::write_outputs(
            &fits,
            &out.join("model_fitted.json"),
            Some(&out.join("fit.md")),
        )
    })?;
    let re: Vec<Option<f64>> = fits
        .fits
        .iter()
        .map(|o| o.result.stats.re_percent)
        .collect();

    // 5. The paper's published model (default reading).
    let paper = clock.step("paper model", || {
        let m = Model::paper(&Readings::default());
        write(&out.join("model_paper.json"), m.to_json_string().as_bytes())?;
        Ok(m)
    })?;

    // 6. Per model: trim, corridor, linearization, simulation.
    let (v_grid, h_grid) = fidelity.corridor_axes();
    // The step scenarios: 60 s after the step at 5 s (the acceptance window).
    let duration_s: f64 = if a.quick { 10.0 } else { 65.0 };
    let fitted_flight = clock.step("model fitted", || {
        FlightModel::new(
            fits.model.clone(),
            &Default::default(),
            // The fitted model's V_min / V_max (Eq. 48) include its own scramjet's operability;
            // the paper's model has only its Mach range.
            Some(p.engine()?.clone()),
        )
        .map_err(anyhow::Error::new)
    })?;
    let paper_flight = clock.step("model paper", || {
        FlightModel::new(paper, &Default::default(), None).map_err(anyhow::Error::new)
    })?;
    // The databases themselves, interpolated (`ahv model table` of aero.csv and engine.csv),
    // with the fitted model's vehicle data and the same engine operability: the effect of the
    // fit error on control.
    let table_flight = clock.step("model table", || {
        let m = ahv::pipeline::table_model(
            &aero_db,
            Some(&engine_db),
            fits.model.vehicle.clone(),
            "table: aero.csv + engine.csv",
        )?;
        FlightModel::new(m, &Default::default(), Some(p.engine()?.clone()))
            .map_err(anyhow::Error::new)
    })?;
    let (dv_grid, dh_grid) = (step_of(&v_grid), step_of(&h_grid));
    let mut runs = Vec::new();
    for (label, tag, flight) in [
        (
            "the default vehicle's own fitted model",
            "fitted",
            &fitted_flight,
        ),
        (
            "the default vehicle's database itself (table model)",
            "table",
            &table_flight,
        ),
        (
            "the paper's published model (reading B)",
            "paper",
            &paper_flight,
        ),
    ] {
        let file = (tag != "table").then(|| format!("model_{tag}.json"));
        let trims = clock.step(&format!("trim {tag}"), || {
            FlightPoint::TABLE6
                .iter()
                .map(|&pt| flight.trim(pt).map_err(anyhow::Error::new))
                .collect::<Result<Vec<_>>>()
        })?;
        let (checks, inside_cells) = clock.step(&format!("corridor {tag}"), || {
            let opts = CorridorOptions::default();
            let cells = flight.corridor(&v_grid, &h_grid, &opts)?;
            write(
                &out.join(format!("corridor_{tag}.csv")),
                corridor_csv(&cells).as_bytes(),
            )?;
            let checks = FlightPoint::TABLE6
                .iter()
                .map(|&pt| flight.corridor_point(pt, &opts))
                .collect::<std::result::Result<Vec<_>, _>>()?;
            let alts_m: Vec<f64> = h_grid.iter().map(|h| h * 1000.0).collect();
            let svg = corridor_svg(
                &flight.vehicle,
                &flight.model,
                &cells,
                &v_grid,
                &alts_m,
                &checks,
                &opts,
            )?;
            write(
                &out.join(format!("fig7_corridor_{tag}.svg")),
                svg.as_bytes(),
            )?;
            Ok((checks, cells.iter().filter(|c| c.inside).count()))
        })?;
        let p1 = FlightPoint::TABLE6[0];
        let (eigenvalues, short_period) = clock.step(&format!("linearize {tag}"), || {
            // A model without an equilibrium at point 1 has no linearization: empty, not an
            // error (the trim table says why).
            if flight.trim(p1)?.state.is_none() {
                return Ok((Vec::new(), None));
            }
            let (_, lin) = flight.linearize(p1)?;
            let sp = lin
                .modes
                .iter()
                .filter(|m| m.name == "short_period")
                .map(|m| m.re)
                .reduce(f64::max);
            Ok((lin.eigenvalues, sp))
        })?;
        let mut runs_of_model = Vec::new();
        for (what, stem, control, inputs) in scenarios(a.quick) {
            let summary = clock.step(&format!("simulate {tag} {stem}"), || {
                let t = flight.trim(p1).map_err(anyhow::Error::new)?;
                if t.state.is_none() {
                    return Ok(None);
                }
                // A commanded step runs until 30 s after its reference ramp ends (the ramp is
                // stretched to the model's excess power: the +20 m/s step needs minutes, not
                // the 20 s asked for; `ahv_dynamics::scenario`), at least `duration_s`; the
                // quick run keeps its 10 s (and reports `not_tracked` where that is short).
                let duration_s = match control {
                    Control::Track(cmd) if !a.quick => match flight.tracking(&t, cmd) {
                        Ok(c) => duration_s.max(cmd.step_time_s + c.ramp_s() + 30.0),
                        Err(_) => duration_s,
                    },
                    _ => duration_s,
                };
                let opts = SimOptions {
                    duration_s,
                    inputs: inputs.clone(),
                    ..SimOptions::default()
                };
                let stem = format!("flight_{tag}_{stem}");
                let res = simulate_to_files(
                    flight,
                    &t,
                    control,
                    &opts,
                    file.as_deref().unwrap_or("aero.csv + engine.csv (table)"),
                    &out.join(format!("{stem}.mcap")),
                    Some(&out.join(format!("{stem}.svg"))),
                )
                .map_err(|e| format!("{e:#}"));
                Ok(Some((stem, res)))
            })?;
            if let Some((stem, summary)) = summary {
                runs_of_model.push(Scenario {
                    what,
                    stem,
                    summary,
                });
            }
        }
        runs.push(ModelRun {
            label: label.to_string(),
            tag,
            file,
            trims,
            checks,
            inside_cells,
            corridor_area: inside_cells as f64 * dv_grid * dh_grid,
            eigenvalues,
            short_period,
            scenarios: runs_of_model,
        });
    }

    // 7. The design iteration of the default vehicle, live on the quick grids.
    let iterations = clock.step("design iteration", || design_iteration(p))?;
    clock.pb.finish_and_clear();

    let methods = p
        .aero_source()
        .component_kinds()
        .into_iter()
        .map(|(name, kind)| {
            let m = p.config().aero.methods_for(&name, kind);
            (name, (m.windward.to_string(), m.leeward.to_string()))
        })
        .collect::<std::collections::BTreeMap<_, _>>();
    let report = render_report(&ReportInputs {
        quick: a.quick,
        geometry: &geometry,
        methods: &methods,
        max_l_over_d: &figures.max_l_over_d,
        engine_points: &engine_points,
        engine_trend: &engine_trend,
        re: &re,
        runs: &runs,
        iterations: &iterations,
        steps: &clock.steps,
        total_secs: t_all.elapsed().as_secs_f64(),
    });
    write(&out.join("report.md"), report.as_bytes())
}

/// The design iteration that fixed the default vehicle's open choices (moment reference, tail):
/// the steps before the final choice as configuration patches of this run's configuration, the
/// last row the configuration itself. Each row is one whole design through the pipeline on the
/// quick grids: aero and engine databases, the twelve fits, trim at the Table 6 points (and the
/// corridor there for the final row), and the model's directional and roll stability at Ma 6.
fn design_iteration(p: &Pipeline) -> Result<Vec<IterationRow>> {
    use rayon::prelude::*;
    let set = FitSet::from_toml_str(ahv::fit::fitset::EXTENDED_FITS_TOML)
        .map_err(|e| anyhow!("the built-in extended fit set: {e}"))?;
    let f = |x: f64| toml::Value::Float(x);
    let mref = |x: f64, z: f64| {
        (
            "vehicle.reference.moment_ref_m",
            toml::Value::Array(vec![f(x), f(0.0), f(z)]),
        )
    };
    let small_tail = [
        ("vehicle.tail.root_chord_m", f(0.7)),
        ("vehicle.tail.tip_chord_m", f(0.35)),
        ("vehicle.tail.height_m", f(0.35)),
        ("vehicle.tail.sweep_le_deg", f(45.0)),
    ];
    let mut patches: Vec<Vec<(&str, toml::Value)>> = Vec::new();
    for x in [1.9, 2.1, 2.4, 2.5, 2.6] {
        let mut patch = vec![mref(x, 0.0)];
        patch.extend(small_tail.iter().cloned());
        patches.push(patch);
    }
    patches.push(vec![mref(2.6, 0.0)]);
    patches.push(Vec::new());
    let last = patches.len() - 1;
    let rows: Vec<Result<IterationRow>> = patches
        .par_iter()
        .enumerate()
        .map(|(k, patch)| {
            let design = p.patch(patch)?;
            let v = &design.raw_config().vehicle;
            let moment_ref = format!(
                "{}, {}",
                v.reference.moment_ref_m[0],
                signed(v.reference.moment_ref_m[2])
            );
            let tail = format!(
                "{}/{} m, {} m, {}°",
                v.tail.root_chord_m, v.tail.tip_chord_m, v.tail.height_m, v.tail.sweep_le_deg
            );
            // No cross-validation: the table shows no CV figure, and the fits' coefficients
            // do not depend on it.
            let fitted = design
                .aero_db(&AeroGrid::quick())?
                .engine_db(&EngineGrid::quick())?
                .fit_with(&set, &FitOptions::default())?;
            let flight = fitted.flight();
            let trims = FlightPoint::TABLE6
                .iter()
                .map(|&pt| flight.trim(pt))
                .collect::<std::result::Result<Vec<_>, _>>()?;
            let ok: Vec<bool> = trims.iter().map(|t| t.state.is_some()).collect();
            let mut trim = trim_words(&trims);
            if k == last && ok.iter().all(|&b| b) {
                let opts = CorridorOptions::default();
                let inside = FlightPoint::TABLE6
                    .iter()
                    .map(|&pt| flight.corridor_point(pt, &opts).map(|c| c.inside))
                    .collect::<std::result::Result<Vec<_>, _>>()?;
                trim = if inside.iter().all(|&b| b) {
                    "all trimmed, all inside the corridor".to_string()
                } else {
                    "all trimmed, not all inside the corridor".to_string()
                };
            }
            let d = ahv::study::stability_derivatives(&fitted.fits.model);
            let (dcm, dcn, dcl) = (
                d.dcm_dalpha_per_deg,
                d.dcn_dbeta_per_deg,
                d.dcl_dbeta_per_deg,
            );
            let verdict = if dcm < 0.0 {
                "pitch-stable airframe (∂Cm/∂α < 0), unlike the paper"
            } else if !ok.iter().all(|&b| b) {
                "does not trim at every Table 6 point"
            } else if dcn <= 0.0 {
                "directionally unstable (paper: ∂Cn/∂β > 0)"
            } else if dcl <= 0.0 {
                "roll-neutral or roll-unstable (paper: ∂Cl/∂β > 0)"
            } else if k == last {
                "this configuration: the paper's signs"
            } else {
                "the paper's signs"
            };
            Ok(IterationRow {
                moment_ref,
                tail,
                trim,
                derivatives: format!("{}, {}", signed_fixed(dcn, 4), signed_fixed(dcl, 4)),
                verdict,
                bold: k == last,
            })
        })
        .collect();
    rows.into_iter().collect()
}

/// "+0.05", "0", "-0.1": a coordinate with its sign.
fn signed(x: f64) -> String {
    if x > 0.0 {
        format!("+{x}")
    } else {
        format!("{x}")
    }
}

/// A derivative with its sign and `digits` decimals.
fn signed_fixed(x: f64, digits: usize) -> String {
    if x >= 0.0 {
        format!("+{x:.digits$}")
    } else {
        format!("−{:.digits$}", -x)
    }
}

/// "all trimmed", "P1, P2 trimmed; P3 no_equilibrium", "no equilibrium at P1-P3".
fn trim_words(trims: &[TrimResult]) -> String {
    let ok: Vec<String> = trims
        .iter()
        .enumerate()
        .filter(|(_, t)| t.state.is_some())
        .map(|(k, _)| format!("P{}", k + 1))
        .collect();
    let bad: Vec<String> = trims
        .iter()
        .enumerate()
        .filter(|(_, t)| t.state.is_none())
        .map(|(k, t)| format!("P{} {}", k + 1, t.status.as_str()))
        .collect();
    match (ok.is_empty(), bad.is_empty()) {
        (_, true) => "all trimmed".to_string(),
        (true, _) => bad.join(", "),
        _ => format!("{} trimmed; {}", ok.join(", "), bad.join(", ")),
    }
}

struct ReportInputs<'a> {
    quick: bool,
    geometry: &'a GeometrySummary,
    methods: &'a std::collections::BTreeMap<String, (String, String)>,
    max_l_over_d: &'a [(f64, Option<(f64, f64)>)],
    engine_points: &'a [(&'a str, EnginePoint)],
    engine_trend: &'a [(&'a str, &'a str, Vec<TrendRow>)],
    re: &'a [Option<f64>],
    runs: &'a [ModelRun],
    iterations: &'a [IterationRow],
    steps: &'a [Step],
    total_secs: f64,
}

/// The fitted, table and published models side by side: the Table 6 trims, the short-period
/// pole at point 1 and the corridor area.
fn side_by_side(w: &mut String, runs: &[ModelRun]) {
    let _ = writeln!(
        w,
        "### Fit against table against the paper\n\n\
         The same Table 6 points for the fitted model, the database it was fitted to (the table \
         model: no fit error) and the paper's published model. The difference between the first two \
         rows of a point is what the fit error does to trim and control, which the paper does not \
         show. Corridor area: grid cells inside the corridor × ΔV × ΔH of the grid.\n\n\
         | model | point | status | α deg | δe deg | δT | short-period pole at P1 1/s | corridor cells inside | corridor area m/s·km |\n\
         |---|---|---|---|---|---|---|---|---|"
    );
    for k in 0..FlightPoint::TABLE6.len() {
        for run in runs {
            let Some(t) = run.trims.get(k) else { continue };
            let r = t.root;
            let (sp, cells, area) = if k == 0 {
                (
                    fmt(run.short_period, 4),
                    run.inside_cells.to_string(),
                    fmt(Some(run.corridor_area), 1),
                )
            } else {
                (String::new(), String::new(), String::new())
            };
            let _ = writeln!(
                w,
                "| {} | P{} | {} | {} | {} | {} | {sp} | {cells} | {area} |",
                run.tag,
                k + 1,
                t.status.as_str(),
                fmt(r.map(|x| x.alpha_rad.to_degrees()), 3),
                fmt(r.map(|x| x.de_rad.to_degrees()), 3),
                fmt(r.map(|x| x.phi), 4),
            );
        }
    }
    let _ = writeln!(w);
}

fn render_report(x: &ReportInputs<'_>) -> String {
    let mut md = String::new();
    let w = &mut md;
    let _ = writeln!(
        w,
        "# ahv reproduce: Li, Lin & Xu (2011) from the default vehicle\n\n\
         Generated by `ahv reproduce`{} (ahv {}). Every figure and table below is a file in this \
         folder, produced by the subcommand named beside it.\n",
        if x.quick {
            " --quick (coarse grids)"
        } else {
            ""
        },
        env!("CARGO_PKG_VERSION")
    );
    let _ = writeln!(w, "## Contents\n");
    for (anchor, title) in [
        ("geometry-fig-1", "Geometry (Fig. 1)"),
        ("aerodynamics-figs-3-4", "Aerodynamics (Figs. 3-4)"),
        ("scramjet-fig-6", "Scramjet (Fig. 6)"),
        ("fits-table-5", "Fits (Table 5)"),
        (
            "trim-corridor-and-dynamics-table-6-fig-7",
            "Trim, corridor and dynamics (Table 6, Fig. 7)",
        ),
        (
            "verification-checks-run-live",
            "Verification (checks run live)",
        ),
        (
            "readings-of-the-papers-garbled-equations",
            "Readings of the paper's garbled equations",
        ),
        ("differences-from-the-paper", "Differences from the paper"),
        ("timing", "Timing"),
    ] {
        let _ = writeln!(w, "- [{title}](#{anchor})");
    }

    // Geometry.
    let g = x.geometry;
    let _ = writeln!(
        w,
        "\n## Geometry (Fig. 1)\n\n![vehicle](geometry/vehicle.svg)\n\n\
         Files: [vehicle.xyz](geometry/vehicle.xyz) (PLOT3D), [vehicle.stl](geometry/vehicle.stl), \
         [vehicle.svg](geometry/vehicle.svg), [geometry.json](geometry/geometry.json).\n\n\
         | length m | span m | height m | volume m³ | wetted area m² | planform area m² | panels |\n\
         |---|---|---|---|---|---|---|\n| {:.3} | {:.3} | {:.3} | {:.4} | {:.3} | {:.3} | {} |",
        g.length_m,
        g.span_m,
        g.height_m,
        g.volume_m3,
        g.wetted_area_m2,
        g.planform_area_m2,
        g.panel_count,
    );

    // Aerodynamics.
    let _ = writeln!(
        w,
        "\n## Aerodynamics (Figs. 3-4)\n\nTable: [aero.csv](aero.csv) (sidecar \
         [aero.csv.json](aero.csv.json): configuration, methods, version).\n"
    );
    let _ = writeln!(w, "Methods per surface (windward / leeward):\n");
    let _ = writeln!(w, "| component | windward | leeward |\n|---|---|---|");
    for (k, (windward, leeward)) in x.methods {
        let _ = writeln!(w, "| {k} | {windward} | {leeward} |");
    }
    let _ = writeln!(w);
    let _ = writeln!(
        w,
        "![Fig. 3](fig3_longitudinal.svg)\n\n![Fig. 4](fig4_lateral.svg)\n"
    );
    let _ = writeln!(
        w,
        "Maximum lift-to-drag ratio (aerodynamic part only, `ahv aero plot`):\n\n| Mach | max L/D | at α deg |\n|---|---|---|"
    );
    for (mach, best) in x.max_l_over_d {
        let _ = writeln!(
            w,
            "| {mach} | {} | {} |",
            fmt(best.map(|b| b.0), 2),
            fmt(best.map(|b| b.1), 1)
        );
    }
    let _ = writeln!(w);

    // Engine.
    let _ = writeln!(
        w,
        "## Scramjet (Fig. 6)\n\nTable: [engine.csv](engine.csv).\n\n![Fig. 6](fig6_engine.svg)\n\n\
         Operating points at α = 0, β = 0, H = 30 km, δT = {ENGINE_POINT_PHI} (`ahv engine point`):\n\n\
         | Mach | status | thrust N | uninstalled N | afterbody N | afterbody share | fuel kg/s | Isp s |\n\
         |---|---|---|---|---|---|---|---|"
    );
    for (mach, p) in x.engine_points {
        let share = afterbody_share(p.thrust_afterbody_n, p.thrust_n).map(|x| 100.0 * x);
        let _ = writeln!(
            w,
            "| {mach} | {} | {} | {} | {} | {} % | {} | {} |",
            p.status.as_str(),
            fmt(p.thrust_n, 1),
            fmt(p.thrust_uninstalled_n, 1),
            fmt(p.thrust_afterbody_n, 1),
            fmt(share, 1),
            fmt(p.fuel_flow_kg_s, 4),
            fmt(p.isp_s, 0),
        );
    }

    engine_trend_table(w, x.engine_trend);

    // Fits.
    let _ = writeln!(
        w,
        "\n## Fits (Table 5)\n\nModel file: [model_fitted.json](model_fitted.json); full report \
         with predicted-vs-data plots: [fit.md](fit.md); term structures: \
         [fits_extended.toml](fits_extended.toml) (Eqs. 2-13 in reading B, plus an even β² term in \
         C_La, C_Da and C_ma: without it the sideslip drag of the vehicle's flat sides goes into \
         the β = 0 constant of Eq. 3).\n\n\
         | coefficient | paper symbol | RE % (ours, Eq. 1) | RE % (paper Table 5) |\n|---|---|---|---|"
    );
    for (((key, sym), paper), re) in ahv::fit::COEFFICIENTS
        .iter()
        .zip(ahv::fit::PAPER_SYMBOLS)
        .zip(ahv::fit::TABLE5_RE_PERCENT)
        .zip(x.re)
    {
        let _ = writeln!(w, "| {key} | {sym} | {} | {paper:.2} |", fmt(*re, 2));
    }

    // Per model.
    let _ = writeln!(w, "\n## Trim, corridor and dynamics (Table 6, Fig. 7)\n");
    side_by_side(w, x.runs);
    for run in x.runs {
        let model_line = match &run.file {
            Some(file) => format!("Model file: [{file}]({file})."),
            None => "Model: the databases [aero.csv](aero.csv) and [engine.csv](engine.csv) \
                     themselves, interpolated multilinearly, engine rows that are not `ok` left as \
                     holes (`ahv model table --aero aero.csv --engine engine.csv --out \
                     model_table.json` writes the same model as a file)."
                .to_string(),
        };
        let _ = writeln!(
            w,
            "### {}\n\n{model_line}\n\nLevel trim at the Table 6 points (`ahv trim`):\n\n\
             | point | V m/s | H km | status | Mach | α deg | δe deg | δT | q Pa | heating W/m² | residual |\n\
             |---|---|---|---|---|---|---|---|---|---|---|",
            run.label
        );
        for (k, t) in run.trims.iter().enumerate() {
            let pt = FlightPoint::TABLE6[k];
            let r = t.root;
            let _ = writeln!(
                w,
                "| P{} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} |",
                k + 1,
                pt.speed_m_s,
                pt.altitude_km,
                t.status.as_str(),
                fmt(Some(t.mach), 3),
                fmt(r.map(|x| x.alpha_rad.to_degrees()), 3),
                fmt(r.map(|x| x.de_rad.to_degrees()), 3),
                fmt(r.map(|x| x.phi), 4),
                fmt(Some(t.dynamic_pressure_pa), 0),
                fmt(Some(t.heating_w_m2), 0),
                fmt(t.residual, 12),
            );
        }
        let tag = run.tag;
        let _ = writeln!(
            w,
            "\nFlight corridor (`ahv corridor`, Eqs. 44-50): [corridor_{tag}.csv](corridor_{tag}.csv)\n\n\
             ![Fig. 7](fig7_corridor_{tag}.svg)\n\nTable 6 check:\n\n| V m/s | H km | inside | violated |\n|---|---|---|---|"
        );
        for c in &run.checks {
            let violated = c.violated().join(", ");
            let _ = writeln!(
                w,
                "| {} | {} | {} | {} |",
                fmt(Some(c.speed_m_s), 1),
                fmt(Some(c.altitude_m / 1000.0), 1),
                c.inside,
                if violated.is_empty() {
                    "none".into()
                } else {
                    violated
                },
            );
        }
        let _ = writeln!(
            w,
            "\nEigenvalues of the linearization at point 1 (`ahv linearize`, 1/s):\n\n| re | im |\n|---|---|"
        );
        let mut list = run.eigenvalues.clone();
        list.sort_by(|a, b| b.0.total_cmp(&a.0).then(b.1.total_cmp(&a.1)));
        for (re, im) in list {
            let _ = writeln!(w, "| {re:.5} | {im:.5} |");
        }
        let _ = writeln!(
            w,
            "\nScenarios from trim at point 1 (`ahv simulate --altitude-step-m 200`, \
             `--speed-step-m-s 20`, `--controller none`): the LQR tracks a commanded step by \
             reference feedforward along a 1-cosine ramp of 20 s, stretched so that it never asks for \
             more than half the model's excess power (the +20 m/s step needs minutes: docs/dynamics.md \
             §10); a run that ends off its command is `not_tracked`, with the reason below the table. \
             The open-loop run shows the unstable airframe leaving trim. Logs open in Foxglove (`/ahv/state`, \
             `/ahv/command`).\n\n\
             | scenario | status | t end s | H − H_cmd at end m | V − V_cmd at end m/s | max abs ΔH m | max abs ΔV m/s | log | time histories |\n\
             |---|---|---|---|---|---|---|---|---|"
        );
        for sc in &run.scenarios {
            let s = match &sc.summary {
                Ok(s) => s,
                Err(e) => {
                    let _ = writeln!(
                        w,
                        "| {} | not run: {} | | | | | | | |",
                        sc.what,
                        e.replace('|', "/")
                    );
                    continue;
                }
            };
            let _ = writeln!(
                w,
                "| {} | {} | {} | {} | {} | {} | {} | [{stem}.mcap]({stem}.mcap) | [{stem}.svg]({stem}.svg) |",
                sc.what,
                s.status.as_str(),
                fmt(Some(s.t_end_s), 2),
                fmt(s.tracking.as_ref().map(|r| r.altitude_error_m), 2),
                fmt(s.tracking.as_ref().map(|r| r.speed_error_m_s), 3),
                fmt(Some(s.max_altitude_deviation_m), 2),
                fmt(Some(s.max_speed_deviation_m_s), 3),
                stem = sc.stem,
            );
        }
        // Why a run did not end on its command (status `not_tracked`) or stopped early.
        let mut first = true;
        for sc in &run.scenarios {
            if let Ok(s) = &sc.summary
                && let Some(d) = &s.detail
            {
                if first {
                    let _ = writeln!(w);
                    first = false;
                }
                let _ = writeln!(w, "- {}: `{}`: {d}", sc.what, s.status.as_str());
            }
        }
        if let Some(sc) = run.scenarios.first().filter(|sc| sc.summary.is_ok()) {
            let _ = writeln!(w, "\n![altitude step]({}.svg)\n", sc.stem);
        }
    }

    let _ = writeln!(
        w,
        "## A vehicle that flies on its own model\n\n\
         The paper's claim is that its vehicle trims in cruise at all three Table 6 points. Table 1 \
         leaves the moment reference (centre of mass), the wing place and the tail open; the default \
         configuration fixes them by the iteration below. Each row is a configuration patch of this \
         run's vehicle (the last row is the vehicle itself), computed by this run through the same \
         pipeline on the quick grids: aero and engine databases, the twelve fits, then trim of the \
         fitted model at the Table 6 points (and, for the last row, the corridor check there); the \
         derivatives are the fitted model's at Ma 6, α 2°, central differences of ±1°. The final \
         choices and their reasons are also the comments of `ahv config default`.\n\n\
         | moment reference x, z [m] | tail (root/tip chord, height, LE sweep) | Table 6 trim, own model | dCn/dβ, dCl/dβ at Ma 6 [1/deg] | verdict |\n\
         |---|---|---|---|---|"
    );
    for r in x.iterations {
        let b = if r.bold { "**" } else { "" };
        let _ = writeln!(
            w,
            "| {b}{}{b} | {b}{}{b} | {b}{}{b} | {b}{}{b} | {b}{}{b} |",
            r.moment_ref, r.tail, r.trim, r.derivatives, r.verdict
        );
    }
    let _ = writeln!(
        w,
        "\nThe paper's reading B gives dCn/dβ = +0.0032 and dCl/dβ = +0.0060 per degree. The trim \
         values of this run's vehicle are the first table of the section above; the corridor check \
         there says, point by point, which of Eqs. 44-50 hold.\n"
    );
    verification_section(w);
    let _ = writeln!(
        w,
        "## Readings of the paper's garbled equations\n\n\
         The published model is written in reading B of `docs/paper-model.md` \
         (`ahv model paper --help` lists every switch): C_Le with the √(Ma cos β) and δT terms \
         (G9), (Ma cos β)² in Eqs. 8, 9 and 12 (G5, G6, G12), the C_De α·δT coefficient +0.0055557 \
         (G10), the Eq. 13 constant 2.4805 with H in km (G14), angles in degrees, Ixz = 43 kg·m² \
         (Table 2 prints 430, which makes the inertia matrix indefinite).\n"
    );
    let _ = writeln!(
        w,
        "## Differences from the paper\n\n\
         - The paper's own corridor claim for Table 6 point 3 holds only with the C_De α·δT \
         coefficient −0.0063557 (the garbled duplicate), not with the physically argued +0.0055557; \
         the published-model section above reports what reading B gives.\n\
         - Moment reference point, wing place and hinge, tail size and engine details are not in \
         Table 1: they are the documented choices of the default configuration (`ahv config default`).\n\
         - The scramjet is quasi-1-D. The default level is dual mode (`docs/dual-mode.md`): \
         thermally perfect H2–air with complete combustion, which overstates the burner-exit \
         temperature near φ = 1 against equilibrium chemistry (11–18 % at δT 1; \
         `burner_chemistry = \"equilibrium_exit\"` puts the exit in equilibrium). The perfect-gas \
         constant-area level of earlier releases (`combustor = \"rayleigh\"`) chokes above \
         δT ≈ 0.28 at Mach 5 and cannot reach the paper's trim δT.\n\
         - Uninstalled thrust at a fixed δT (the Mach-trend table in the scramjet section): \
         over Mach 5 / 6 / 7 this engine gives {}; {}; the paper says it rises at a falling \
         rate. Where it does not rise (the perfect-gas level above δT ≈ 0.15, \
         the dual-mode level above δT ≈ 0.4), the burner's pressure rise at fixed δT falls \
         like 1/Tt∞ with Mach, faster than the captured air grows (capture ratio {}). A \
         diverging combustor rises with Mach over more of the range, but the expansion then \
         happens inside the engine and the afterbody gives well under the paper's 60–80 % of \
         the thrust (the afterbody share columns): in this quasi-1-D model the paper's two \
         statements pull against each other.\n\
         - Several own fits have a larger RE than Table 5 (table above): the term structures are \
         the paper's Eqs. 2–13 (plus the β² and δr² terms named above), fitted to this toolchain's \
         database over the whole Table 3 grid; [fit.md](fit.md) plots predicted against data for \
         each coefficient and shows where the residuals lie. No terms were added to chase RE.\n",
        trend_words(x.engine_trend, |phi| phi <= 0.1),
        trend_words(x.engine_trend, |phi| phi.to_string() == ENGINE_POINT_PHI),
        x.engine_points
            .iter()
            .map(|(m, p)| format!("{} at Ma {m}", fmt(p.capture_ratio, 3)))
            .collect::<Vec<_>>()
            .join(", ")
    );
    let _ = writeln!(w, "## Timing\n\n| step | seconds |\n|---|---|");
    for st in x.steps {
        let _ = writeln!(w, "| {} | {:.2} |", st.name, st.secs);
    }
    let _ = writeln!(w, "| **total** | **{:.2}** |", x.total_secs);
    md
}

/// "δT 0.05: rises, δT 0.1: rises" for this engine's trend rows whose δT passes `pick`.
fn trend_words(trend: &[(&str, &str, Vec<TrendRow>)], pick: impl Fn(f64) -> bool) -> String {
    let Some((_, _, rows)) = trend.first() else {
        return "–".to_string();
    };
    trend_phis(rows, pick)
        .iter()
        .map(|&phi| {
            let tc: Vec<Option<f64>> = rows
                .iter()
                .filter(|r| r.phi == phi)
                .map(|r| r.thrust_uninstalled_n)
                .collect();
            let n: Vec<String> = tc.iter().map(|v| fmt(*v, 1)).collect();
            format!("δT {phi}: {} N, {}", n.join(" / "), trend_word(&tc))
        })
        .collect::<Vec<_>>()
        .join("; ")
}

/// The fixed-δT Mach trend of T_c, "rises" / "falls" / "mixed" over Mach 5, 6, 7.
fn trend_word(tc: &[Option<f64>]) -> &'static str {
    let v: Option<Vec<f64>> = tc.iter().copied().collect();
    match v {
        Some(v) if v.windows(2).all(|w| w[1] > w[0]) => "rises",
        Some(v) if v.windows(2).all(|w| w[1] < w[0]) => "falls",
        Some(_) => "mixed",
        None => "–",
    }
}

/// The table of uninstalled thrust at fixed δT against Mach, for this engine and the
/// diverging-combustor variant, with the afterbody shares.
fn engine_trend_table(w: &mut String, trend: &[(&str, &str, Vec<TrendRow>)]) {
    let _ = writeln!(
        w,
        "\nUninstalled thrust T_c at fixed δT against Mach (α 0, 30 km; the paper: it rises with \
         Mach at a falling rate), for this engine and for the same engine with a diverging \
         combustor (Shapiro, A3/A2 = {DIVERGING_AREA_RATIO}, [engine_diverging.toml](engine_diverging.toml)):\n"
    );
    let mut head = String::from("| δT |");
    let mut rule = String::from("|---|");
    for (label, file, _) in trend {
        let _ = write!(
            head,
            " [{label}]({file}) T_c N, Ma 5 / 6 / 7 | trend | afterbody share Ma 5 / 6 / 7 |"
        );
        rule.push_str("---|---|---|");
    }
    let _ = writeln!(w, "{head}\n{rule}");
    let Some((_, _, first)) = trend.first() else {
        return;
    };
    for phi in trend_phis(first, |_| true) {
        let mut line = format!("| {phi} |");
        for (_, _, rows) in trend {
            let at: Vec<&TrendRow> = rows.iter().filter(|r| r.phi == phi).collect();
            let tc: Vec<Option<f64>> = at.iter().map(|r| r.thrust_uninstalled_n).collect();
            let show = |v: &TrendRow, x: Option<f64>, d: usize, scale: f64| match x {
                Some(x) => format!("{:.d$}", x * scale),
                None => v.status.to_string(),
            };
            let tcs: Vec<String> = at
                .iter()
                .map(|r| show(r, r.thrust_uninstalled_n, 1, 1.0))
                .collect();
            let shares: Vec<String> = at
                .iter()
                .map(|r| show(r, r.afterbody_share, 0, 100.0))
                .collect();
            let _ = write!(
                line,
                " {} | {} | {} % |",
                tcs.join(" / "),
                trend_word(&tc),
                shares.join(" / ")
            );
        }
        let _ = writeln!(w, "{line}");
    }
}

/// Re-runs the gas-dynamics reference vectors (`ahv::gas::cases`) and tabulates, per relation,
/// how many expected values agree within their stated tolerance and the worst relative error.
fn verification_section(w: &mut String) {
    let _ = writeln!(
        w,
        "## Verification (checks run live)\n\n\
         The reference vectors of `ahv::gas::cases` (NACA Report 1135, \
         Taylor-Maccoll, Rayleigh), re-evaluated by this run. The full test suite \
         (`bash scripts/test.sh`) adds the panel-method, scramjet, fit and dynamics checks and the \
         Python comparisons with pygasflow, ambiance, numpy, trimesh, plot3d and mcap.\n\n\
         | relation | values | within tolerance | worst relative error | tolerance |\n|---|---|---|---|---|"
    );
    let mut rows: std::collections::BTreeMap<&str, (usize, usize, f64, f64)> =
        std::collections::BTreeMap::new();
    for case in ahv::gas::cases::all() {
        let entry = rows.entry(case.relation).or_insert((0, 0, 0.0, 0.0));
        entry.3 = entry.3.max(case.rel_tol);
        match ahv::gas::cases::evaluate(case) {
            Ok(values) => {
                for ((_, got), (_, want)) in values.iter().zip(case.expected.iter()) {
                    entry.0 += 1;
                    let rel = if *want == 0.0 {
                        got.abs()
                    } else {
                        ((got - want) / want).abs()
                    };
                    if rel.is_finite() && rel <= case.rel_tol {
                        entry.1 += 1;
                    }
                    if rel.is_finite() {
                        entry.2 = entry.2.max(rel);
                    } else {
                        entry.2 = f64::INFINITY;
                    }
                }
            }
            Err(_) => entry.0 += case.expected.len(),
        }
    }
    for (rel, (n, ok, worst, tol)) in rows {
        let _ = writeln!(w, "| {rel} | {n} | {ok} | {worst:.2e} | {tol:.0e} |");
    }
    let _ = writeln!(w);
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn trend_words_and_shares() {
        assert_eq!(trend_word(&[Some(1.0), Some(2.0), Some(3.0)]), "rises");
        assert_eq!(trend_word(&[Some(3.0), Some(2.0), Some(1.0)]), "falls");
        assert_eq!(trend_word(&[Some(1.0), Some(3.0), Some(2.0)]), "mixed");
        assert_eq!(trend_word(&[Some(1.0), None]), "–");
        assert_eq!(afterbody_share(Some(1.0), Some(4.0)), Some(0.25));
        assert_eq!(afterbody_share(Some(1.0), Some(0.0)), None);
        assert_eq!(afterbody_share(None, Some(4.0)), None);
    }

    #[test]
    fn signs_are_printed() {
        assert_eq!(signed(0.05), "+0.05");
        assert_eq!(signed(0.0), "0");
        assert_eq!(signed(-0.1), "-0.1");
        assert_eq!(signed_fixed(0.00321, 4), "+0.0032");
        assert_eq!(signed_fixed(-0.006, 4), "−0.0060");
    }
}
