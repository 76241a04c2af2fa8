//! `ahv reproduce`: the whole paper from the default vehicle in one run (issue 7).
//!
//! The driver runs the same subcommands a user would (`ahv geometry`, `ahv aero sweep`, `ahv
//! engine sweep`, `ahv fit`, `ahv model paper`, `ahv trim`, `ahv corridor`, `ahv linearize`,
//! `ahv simulate`, and the plot commands) as child processes of this executable, so that every
//! number in the report comes from exactly the code path the CLI contract describes, and each
//! step is timed on its own. It then reads their JSON/CSV outputs back and writes
//! `DIR/report.md`, which links every figure (SVG) and table (CSV) beside it.

use crate::util::{atomic_write, input_error, progress_bar};
use anyhow::{Context, Result, bail};
use clap::Args;
use serde_json::Value;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::Instant;

/// Arguments of `ahv reproduce`.
#[derive(Args)]
#[command(after_long_help = "\
Steps, in order (each timed, each a subcommand you can run yourself):
  geometry      ahv geometry                → geometry/ (PLOT3D, STL, SVG = Fig. 1, geometry.json)
  aero          ahv aero sweep --preset paper, ahv aero plot → aero.csv, Figs. 3-4
  engine        ahv engine sweep (20-36 km: Table 6 lies below Table 3), ahv engine plot → engine.csv, Fig. 6
  fits          ahv fit --aero --engine      → model_fitted.json, fit.md (Table 5 beside ours)
  paper model   ahv model paper              → model_paper.json (default reading)
  per model     ahv trim (Table 6 points), ahv corridor --check paper (Fig. 7),
                ahv linearize (eigenvalues at point 1), ahv simulate (MCAP + time histories)

Examples:
  ahv reproduce --out out            # the full run (about a minute on 2 cores)
  ahv reproduce --out out --quick    # coarse grids, seconds; same report structure")]
pub(crate) struct ReproduceArgs {
    /// Output folder for report.md and its figures (SVG) and tables (CSV, JSON, MCAP).
    #[arg(long, value_name = "DIR")]
    out: PathBuf,
    /// Coarse grids that finish in seconds (same steps and report structure).
    #[arg(long)]
    quick: bool,
    /// Vehicle configuration (TOML); the built-in default vehicle without it.
    #[arg(long, value_name = "FILE.toml")]
    config: Option<PathBuf>,
    /// Worker threads for the sweeps and the corridor (default: all cores).
    #[arg(long)]
    threads: Option<usize>,
}

/// The Table 6 flight points of the paper: (V m/s, H km).
const TABLE6: [(f64, f64); 3] = [(1788.2, 24.4), (1812.7, 24.4), (1963.8, 30.5)];

/// δT of the report's engine operating points at Mach 5, 6, 7 (30 km): below the choking
/// equivalence ratio at Mach 5 (≈ 0.29), so that the three compare at the same δT.
const ENGINE_POINT_PHI: &str = "0.25";

/// δT axis of the report's fixed-δT Mach-trend table (Mach 5, 6, 7 at α 0, 30 km); it includes
/// `ENGINE_POINT_PHI`, the δT the "Differences" section quotes as the high one.
const TREND_PHI: &str = "0.05,0.1,0.15,0.25";

/// A3/A2 of the diverging-combustor variant in the Mach-trend table.
const DIVERGING_AREA_RATIO: f64 = 1.6;

/// The user's configuration (or the default one) with a diverging Shapiro combustor, as TOML.
fn diverging_config(user: Option<&Path>) -> Result<String> {
    let mut table = match user {
        Some(p) => {
            let text = std::fs::read_to_string(p)
                .with_context(|| format!("reading --config {}", p.display()))?;
            text.parse::<toml::Table>()
                .map_err(|e| input_error(format!("--config {}: {e}", p.display())))?
        }
        None => toml::Table::new(),
    };
    let engine = table
        .entry("engine")
        .or_insert_with(|| toml::Value::Table(toml::Table::new()));
    let Some(engine) = engine.as_table_mut() else {
        return Err(input_error("--config: [engine] is not a table".to_string()));
    };
    engine.insert("combustor".into(), toml::Value::String("shapiro".into()));
    engine.insert(
        "combustor_area_ratio".into(),
        toml::Value::Float(DIVERGING_AREA_RATIO),
    );
    Ok(format!(
        "# `ahv reproduce`: the vehicle with a diverging combustor (Shapiro, A3/A2 = \
         {DIVERGING_AREA_RATIO}), for the fixed-δT Mach trend of the report.\n{}",
        toml::to_string(&table).context("writing the diverging-combustor config")?
    ))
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
    let mut phis: Vec<f64> = rows.iter().map(|r| r.1).filter(|&p| pick(p)).collect();
    phis.sort_by(f64::total_cmp);
    phis.dedup();
    phis
}

/// One row of a Mach-trend sweep: (Mach, δT, status, T_c N, afterbody share).
type TrendRow = (f64, f64, String, Option<f64>, Option<f64>);

/// Reads the Mach-trend sweep written by `ahv engine sweep`.
fn read_engine_trend(path: &Path) -> Result<Vec<TrendRow>> {
    let mut rd =
        csv::Reader::from_path(path).with_context(|| format!("reading {}", path.display()))?;
    let head = rd.headers()?.clone();
    let col = |name: &str| {
        head.iter()
            .position(|h| h == name)
            .with_context(|| format!("{}: no column {name}", path.display()))
    };
    let (im, ip, is, itc, ita, it) = (
        col("mach")?,
        col("phi")?,
        col("status")?,
        col("thrust_uninstalled_n")?,
        col("thrust_afterbody_n")?,
        col("thrust_n")?,
    );
    let mut rows = Vec::new();
    for rec in rd.records() {
        let rec = rec?;
        let f = |i: usize| rec.get(i).and_then(|v| v.parse::<f64>().ok());
        let share = afterbody_share(f(ita), f(it));
        let (Some(mach), Some(phi)) = (f(im), f(ip)) else {
            bail!("{}: a row without mach or phi", path.display());
        };
        rows.push((
            mach,
            phi,
            rec.get(is).unwrap_or("").to_string(),
            f(itc),
            share,
        ));
    }
    Ok(rows)
}

struct Step {
    name: String,
    secs: f64,
}

struct Runner {
    exe: PathBuf,
    out: PathBuf,
    config: Vec<String>,
    threads: Vec<String>,
    steps: Vec<Step>,
    pb: indicatif::ProgressBar,
}

impl Runner {
    /// Runs `ahv args...` in the output folder's context; returns stdout. A failing child is an
    /// error that carries its stderr.
    fn run(&mut self, step: &str, args: &[String]) -> Result<String> {
        self.pb.set_message(step.to_string());
        let t = Instant::now();
        let out = Command::new(&self.exe)
            .args(args)
            .output()
            .with_context(|| format!("running step {step}"))?;
        let secs = t.elapsed().as_secs_f64();
        if !out.status.success() {
            bail!(
                "step {step} failed (ahv {}):\n{}",
                args.join(" "),
                String::from_utf8_lossy(&out.stderr)
            );
        }
        self.steps.push(Step {
            name: step.to_string(),
            secs,
        });
        self.pb.inc(1);
        Ok(String::from_utf8_lossy(&out.stdout).into_owned())
    }

    fn json(&mut self, step: &str, args: &[String]) -> Result<Value> {
        let text = self.run(step, args)?;
        serde_json::from_str(&text).with_context(|| format!("step {step}: stdout is not JSON"))
    }

    fn path(&self, name: &str) -> String {
        self.out.join(name).to_string_lossy().into_owned()
    }
}

fn s(v: &str) -> String {
    v.to_string()
}

fn num(v: &Value, key: &str) -> Option<f64> {
    v.get(key).and_then(Value::as_f64)
}

fn fmt(v: Option<f64>, digits: usize) -> String {
    match v {
        Some(x) => format!("{x:.digits$}"),
        None => "–".to_string(),
    }
}

fn text(v: &Value, key: &str) -> String {
    match v.get(key) {
        Some(Value::String(s)) => s.clone(),
        Some(Value::Bool(b)) => b.to_string(),
        Some(Value::Null) | None => "–".to_string(),
        Some(other) => other.to_string(),
    }
}

/// Per-model results gathered for the report.
struct ModelRun {
    label: String,
    file: String,
    trims: Vec<Value>,
    corridor: Value,
    linearization: Value,
    simulation: Value,
}

pub(crate) fn run(a: ReproduceArgs) -> Result<()> {
    let t_all = Instant::now();
    if a.out.exists() && !a.out.is_dir() {
        return Err(input_error(format!(
            "--out {}: exists and is not a folder",
            a.out.display()
        )));
    }
    std::fs::create_dir_all(&a.out)
        .with_context(|| format!("creating the output folder {}", a.out.display()))?;
    let exe = std::env::current_exe().context("locating the ahv executable")?;
    let config: Vec<String> = match &a.config {
        Some(p) => vec![s("--config"), p.to_string_lossy().into_owned()],
        None => vec![],
    };
    let threads: Vec<String> = match a.threads {
        Some(n) => vec![s("--threads"), n.to_string()],
        None => vec![],
    };
    let mut r = Runner {
        exe,
        out: a.out.clone(),
        config,
        threads,
        steps: Vec::new(),
        pb: progress_bar(26, "reproduce"),
    };
    let cfg = r.config.clone();
    let thr = r.threads.clone();
    let with = |base: &[&str], extra: &[String]| -> Vec<String> {
        base.iter()
            .map(|x| s(x))
            .chain(extra.iter().cloned())
            .collect()
    };

    // 1. Geometry (Fig. 1).
    let geo_dir = r.path("geometry");
    r.run("geometry", &with(&["geometry", "--out", &geo_dir], &cfg))?;
    let geometry: Value = read_json(&a.out.join("geometry").join("geometry.json"))?;

    // 2. Aerodynamic database (Table 3 ranges) and Figs. 3-4.
    let aero_csv = r.path("aero.csv");
    let aero_grid: Vec<String> = if a.quick {
        [
            "--mach",
            "5:7:1",
            "--alpha",
            "-2:10:2",
            "--beta",
            "-6:6:3",
            "--de1",
            "-20:20:10",
            "--de2",
            "-20:20:10",
            "--dr",
            "-10:10:10",
        ]
        .iter()
        .map(|x| s(x))
        .collect()
    } else {
        vec![s("--preset"), s("paper")]
    };
    let mut args = with(&["aero", "sweep", "--out", &aero_csv], &aero_grid);
    args.extend(cfg.iter().cloned());
    args.extend(thr.iter().cloned());
    r.run("aero sweep", &args)?;
    let aero_sidecar: Value = read_json(&a.out.join("aero.csv.json")).unwrap_or(Value::Null);
    let mut args = with(&["aero", "plot", "--out", &r.path("."), "--json"], &cfg);
    args.extend(thr.iter().cloned());
    let aero_plot = r.json("aero plot", &args)?;
    for (from, to) in [
        ("aero_longitudinal.svg", "fig3_longitudinal.svg"),
        ("aero_lateral.svg", "fig4_lateral.svg"),
    ] {
        std::fs::rename(a.out.join(from), a.out.join(to))
            .with_context(|| format!("renaming {from} to {to}"))?;
    }

    // 3. Engine database and Fig. 6.
    let engine_csv = r.path("engine.csv");
    let engine_grid: [&str; 10] = if a.quick {
        [
            "--mach",
            "5:7:0.5",
            "--alpha",
            "-2:10:2",
            "--beta",
            "-6:6:6",
            "--altitude-km",
            "20:35:5",
            "--phi",
            "0:1:0.25",
        ]
    } else {
        [
            "--mach",
            "5:7:0.25",
            "--alpha",
            "-2:10:1",
            "--beta",
            "-6:6:2",
            "--altitude-km",
            "20:36:2",
            "--phi",
            "0:1:0.1",
        ]
    };
    let mut args = with(&["engine", "sweep", "--out", &engine_csv], &cfg);
    args.extend(engine_grid.iter().map(|x| s(x)));
    args.extend(thr.iter().cloned());
    r.run("engine sweep", &args)?;
    let fig6 = r.path("fig6_engine.svg");
    r.run(
        "engine plot",
        &with(&["engine", "plot", "--out", &fig6], &cfg),
    )?;
    let mut engine_points = Vec::new();
    for mach in ["5", "6", "7"] {
        let args = with(
            &[
                "engine",
                "point",
                "--mach",
                mach,
                "--alpha",
                "0",
                "--beta",
                "0",
                "--altitude-km",
                "30",
                "--phi",
                ENGINE_POINT_PHI,
                "--json",
            ],
            &cfg,
        );
        engine_points.push((mach, r.json(&format!("engine point Ma {mach}"), &args)?));
    }
    // The paper's fixed-δT Mach trend of the uninstalled thrust, for this engine and for the
    // same engine with a diverging (Shapiro, A3/A2 = DIVERGING_AREA_RATIO) combustor.
    let diverging_cfg = a.out.join("engine_diverging.toml");
    atomic_write(
        &diverging_cfg,
        diverging_config(a.config.as_deref())?.as_bytes(),
    )?;
    let diverging = vec![s("--config"), diverging_cfg.to_string_lossy().into_owned()];
    let mut engine_trend = Vec::new();
    for (label, file, cfg) in [
        ("this engine", "engine_trend.csv", &cfg),
        (
            "diverging combustor",
            "engine_trend_diverging.csv",
            &diverging,
        ),
    ] {
        let path = r.path(file);
        let mut args = with(
            &[
                "engine",
                "sweep",
                "--mach",
                "5,6,7",
                "--alpha",
                "0",
                "--altitude-km",
                "30",
                "--phi",
                TREND_PHI,
                "--out",
                &path,
            ],
            cfg,
        );
        args.extend(thr.iter().cloned());
        r.run(&format!("engine trend, {label}"), &args)?;
        engine_trend.push((label, file, read_engine_trend(Path::new(&path))?));
    }

    // 4. The twelve fits (Table 5).
    let fitted = r.path("model_fitted.json");
    let fit_md = r.path("fit.md");
    let fits_file = r.path("fits_extended.toml");
    atomic_write(
        Path::new(&fits_file),
        ahv::fit::fitset::EXTENDED_FITS_TOML.as_bytes(),
    )?;
    let fit = r.json(
        "fits",
        &with(
            &[
                "fit",
                "--aero",
                &aero_csv,
                "--engine",
                &engine_csv,
                "--fits",
                &fits_file,
                "--out",
                &fitted,
                "--report",
                &fit_md,
                "--json",
            ],
            &[],
        ),
    )?;

    // 5. The paper's published model (default reading).
    let paper = r.path("model_paper.json");
    r.run(
        "paper model",
        &with(&["model", "paper", "--out", &paper], &[]),
    )?;

    // 6. Per model: trim, corridor, linearization, simulation.
    let (v_grid, h_grid) = if a.quick {
        ("1400:2200:100", "18:36:1")
    } else {
        ("1400:2200:20", "18:36:0.25")
    };
    let duration = if a.quick { "10" } else { "60" };
    let mut runs = Vec::new();
    for (label, tag, file) in [
        ("the default vehicle's own fitted model", "fitted", &fitted),
        ("the paper's published model (reading B)", "paper", &paper),
    ] {
        let mut trims = Vec::new();
        for (k, (v, h)) in TABLE6.iter().enumerate() {
            trims.push(r.json(
                &format!("trim {tag} P{}", k + 1),
                &with(
                    &[
                        "trim",
                        "--model",
                        file,
                        "--speed-m-s",
                        &v.to_string(),
                        "--altitude-km",
                        &h.to_string(),
                        "--json",
                    ],
                    &[],
                ),
            )?);
        }
        let corridor_csv = r.path(&format!("corridor_{tag}.csv"));
        let fig7 = r.path(&format!("fig7_corridor_{tag}.svg"));
        let mut args = with(
            &[
                "corridor",
                "--model",
                file,
                "--speed-m-s",
                v_grid,
                "--altitude-km",
                h_grid,
                "--out",
                &corridor_csv,
                "--plot",
                &fig7,
                "--check",
                "paper",
                "--json",
            ],
            &[],
        );
        args.extend(thr.iter().cloned());
        if tag == "fitted" {
            // The fitted model's V_min / V_max (Eq. 48) include its own scramjet's operability;
            // the paper's model has only its Mach range.
            args.push(s("--engine"));
            args.push(
                a.config
                    .as_ref()
                    .map_or_else(|| s("default"), |p| p.to_string_lossy().into_owned()),
            );
        }
        let corridor = r.json(&format!("corridor {tag}"), &args)?;
        let (v1, h1) = TABLE6[0];
        let linearization = r
            .json(
                &format!("linearize {tag}"),
                &with(
                    &[
                        "linearize",
                        "--model",
                        file,
                        "--speed-m-s",
                        &v1.to_string(),
                        "--altitude-km",
                        &h1.to_string(),
                        "--json",
                    ],
                    &[],
                ),
            )
            .unwrap_or_else(|e| serde_json::json!({ "status": "failed", "error": e.to_string() }));
        let mcap = r.path(&format!("flight_{tag}.mcap"));
        let hist = r.path(&format!("flight_{tag}.svg"));
        let simulation = r
            .json(
                &format!("simulate {tag}"),
                &with(
                    &[
                        "simulate",
                        "--model",
                        file,
                        "--speed-m-s",
                        &v1.to_string(),
                        "--altitude-km",
                        &h1.to_string(),
                        "--duration-s",
                        duration,
                        "--out",
                        &mcap,
                        "--plot",
                        &hist,
                        "--json",
                    ],
                    &[],
                ),
            )
            .unwrap_or_else(|e| serde_json::json!({ "status": "failed", "error": e.to_string() }));
        runs.push(ModelRun {
            label: label.to_string(),
            file: format!("model_{tag}.json"),
            trims,
            corridor,
            linearization,
            simulation,
        });
    }
    r.pb.finish_and_clear();

    let report = render_report(&ReportInputs {
        quick: a.quick,
        geometry: &geometry,
        aero_sidecar: &aero_sidecar,
        aero_plot: &aero_plot,
        engine_points: &engine_points,
        engine_trend: &engine_trend,
        fit: &fit,
        runs: &runs,
        steps: &r.steps,
        total_secs: t_all.elapsed().as_secs_f64(),
    });
    atomic_write(&a.out.join("report.md"), report.as_bytes())?;
    Ok(())
}

fn read_json(path: &Path) -> Result<Value> {
    let text =
        std::fs::read_to_string(path).with_context(|| format!("reading {}", path.display()))?;
    serde_json::from_str(&text).with_context(|| format!("parsing {}", path.display()))
}

struct ReportInputs<'a> {
    quick: bool,
    geometry: &'a Value,
    aero_sidecar: &'a Value,
    aero_plot: &'a Value,
    engine_points: &'a [(&'a str, Value)],
    engine_trend: &'a [(&'a str, &'a str, Vec<TrendRow>)],
    fit: &'a Value,
    runs: &'a [ModelRun],
    steps: &'a [Step],
    total_secs: f64,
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
         |---|---|---|---|---|---|---|\n| {} | {} | {} | {} | {} | {} | {} |",
        fmt(num(g, "length_m"), 3),
        fmt(num(g, "span_m"), 3),
        fmt(num(g, "height_m"), 3),
        fmt(num(g, "volume_m3"), 4),
        fmt(num(g, "wetted_area_m2"), 3),
        fmt(num(g, "planform_area_m2"), 3),
        text(g, "panel_count"),
    );

    // Aerodynamics.
    let _ = writeln!(
        w,
        "\n## Aerodynamics (Figs. 3-4)\n\nTable: [aero.csv](aero.csv) (sidecar \
         [aero.csv.json](aero.csv.json): configuration, methods, version).\n"
    );
    if let Some(methods) = x
        .aero_sidecar
        .get("geometry")
        .and_then(|g| g.get("methods"))
    {
        let _ = writeln!(w, "Methods per surface (windward / leeward):\n");
        let _ = writeln!(w, "| component | windward | leeward |\n|---|---|---|");
        if let Some(obj) = methods.as_object() {
            for (k, v) in obj {
                let _ = writeln!(
                    w,
                    "| {k} | {} | {} |",
                    text(v, "windward"),
                    text(v, "leeward")
                );
            }
        }
        let _ = writeln!(w);
    }
    let _ = writeln!(
        w,
        "![Fig. 3](fig3_longitudinal.svg)\n\n![Fig. 4](fig4_lateral.svg)\n"
    );
    if let Some(ld) = x.aero_plot.get("max_l_over_d").and_then(Value::as_object) {
        let _ = writeln!(
            w,
            "Maximum lift-to-drag ratio (aerodynamic part only, `ahv aero plot`):\n\n| Mach | max L/D | at α deg |\n|---|---|---|"
        );
        for (mach, v) in ld {
            let _ = writeln!(
                w,
                "| {mach} | {} | {} |",
                fmt(num(v, "l_over_d"), 2),
                fmt(num(v, "alpha_deg"), 1)
            );
        }
        let _ = writeln!(w);
    }

    // Engine.
    let _ = writeln!(
        w,
        "## Scramjet (Fig. 6)\n\nTable: [engine.csv](engine.csv).\n\n![Fig. 6](fig6_engine.svg)\n\n\
         Operating points at α = 0, β = 0, H = 30 km, δT = {ENGINE_POINT_PHI} (`ahv engine point`):\n\n\
         | Mach | status | thrust N | uninstalled N | afterbody N | afterbody share | fuel kg/s | Isp s |\n\
         |---|---|---|---|---|---|---|---|"
    );
    for (mach, p) in x.engine_points {
        let share =
            afterbody_share(num(p, "thrust_afterbody_n"), num(p, "thrust_n")).map(|x| 100.0 * x);
        let _ = writeln!(
            w,
            "| {mach} | {} | {} | {} | {} | {} % | {} | {} |",
            text(p, "status"),
            fmt(num(p, "thrust_n"), 1),
            fmt(num(p, "thrust_uninstalled_n"), 1),
            fmt(num(p, "thrust_afterbody_n"), 1),
            fmt(share, 1),
            fmt(num(p, "fuel_flow_kg_s"), 4),
            fmt(num(p, "isp_s"), 0),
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
    let re = x.fit.get("re_percent").cloned().unwrap_or(Value::Null);
    for ((key, sym), paper) in ahv::fit::COEFFICIENTS
        .iter()
        .zip(ahv::fit::PAPER_SYMBOLS)
        .zip(ahv::fit::TABLE5_RE_PERCENT)
    {
        let _ = writeln!(
            w,
            "| {key} | {sym} | {} | {paper:.2} |",
            fmt(num(&re, key), 2)
        );
    }

    // Per model.
    let _ = writeln!(w, "\n## Trim, corridor and dynamics (Table 6, Fig. 7)\n");
    for run in x.runs {
        let _ = writeln!(
            w,
            "### {}\n\nModel file: [{}]({}).\n\nLevel trim at the Table 6 points (`ahv trim`):\n\n\
             | point | V m/s | H km | status | Mach | α deg | δe deg | δT | q Pa | heating W/m² | residual |\n\
             |---|---|---|---|---|---|---|---|---|---|---|",
            run.label, run.file, run.file
        );
        for (k, t) in run.trims.iter().enumerate() {
            let (v, h) = TABLE6[k];
            let _ = writeln!(
                w,
                "| P{} | {v} | {h} | {} | {} | {} | {} | {} | {} | {} | {} |",
                k + 1,
                text(t, "status"),
                fmt(num(t, "mach"), 3),
                fmt(num(t, "alpha_deg"), 3),
                fmt(num(t, "de_deg"), 3),
                fmt(num(t, "phi"), 4),
                fmt(num(t, "dynamic_pressure_pa"), 0),
                fmt(num(t, "heating_w_m2"), 0),
                fmt(num(t, "residual"), 12),
            );
        }
        let tag = run
            .file
            .trim_start_matches("model_")
            .trim_end_matches(".json");
        let _ = writeln!(
            w,
            "\nFlight corridor (`ahv corridor`, Eqs. 44-50): [corridor_{tag}.csv](corridor_{tag}.csv)\n\n\
             ![Fig. 7](fig7_corridor_{tag}.svg)\n\nTable 6 check:\n\n| V m/s | H km | inside | violated |\n|---|---|---|---|"
        );
        if let Some(checks) = run.corridor.get("checks").and_then(Value::as_array) {
            for c in checks {
                let violated = c
                    .get("violated")
                    .and_then(Value::as_array)
                    .map(|v| {
                        v.iter()
                            .map(|x| x.as_str().unwrap_or("?").to_string())
                            .collect::<Vec<_>>()
                            .join(", ")
                    })
                    .unwrap_or_default();
                let _ = writeln!(
                    w,
                    "| {} | {} | {} | {} |",
                    fmt(num(c, "speed_m_s"), 1),
                    fmt(num(c, "altitude_km"), 1),
                    text(c, "inside"),
                    if violated.is_empty() {
                        "none".into()
                    } else {
                        violated
                    },
                );
            }
        }
        let _ = writeln!(
            w,
            "\nEigenvalues of the linearization at point 1 (`ahv linearize`, 1/s){}:\n\n| re | im |\n|---|---|",
            match run.linearization.get("error") {
                Some(e) => format!(
                    " — not available: {}",
                    e.as_str().unwrap_or("").trim().replace('\n', " ")
                ),
                None => String::new(),
            }
        );
        if let Some(eigs) = run
            .linearization
            .get("eigenvalues")
            .and_then(Value::as_array)
        {
            let mut list: Vec<(f64, f64)> = eigs
                .iter()
                .filter_map(|e| {
                    let a = e.as_array()?;
                    Some((a.first()?.as_f64()?, a.get(1)?.as_f64()?))
                })
                .collect();
            list.sort_by(|a, b| b.0.total_cmp(&a.0).then(b.1.total_cmp(&a.1)));
            for (re, im) in list {
                let _ = writeln!(w, "| {re:.5} | {im:.5} |");
            }
        }
        if run.simulation.get("error").is_none() {
            let _ = writeln!(
                w,
                "\nClosed-loop simulation from trim at point 1 (`ahv simulate`): log \
                 [flight_{tag}.mcap](flight_{tag}.mcap) (open in Foxglove), time histories:\n\n\
                 ![time histories](flight_{tag}.svg)\n\nstatus: {}; max |ΔH| = {} m; max |ΔV| = {} m/s.\n",
                text(&run.simulation, "status"),
                fmt(num(&run.simulation, "max_altitude_deviation_m"), 2),
                fmt(num(&run.simulation, "max_speed_deviation_m_s"), 3),
            );
        } else {
            let _ = writeln!(
                w,
                "\nClosed-loop simulation from trim at point 1 (`ahv simulate`): not available: {}\n",
                text(&run.simulation, "error").trim().replace('\n', " "),
            );
        }
    }

    let _ = writeln!(
        w,
        "## A vehicle that flies on its own model\n\n\
         The paper's claim is that its vehicle trims in cruise at all three Table 6 points. Table 1 \
         leaves the moment reference (centre of mass), the wing place and the tail open; the default \
         configuration fixes them by the iteration below (measured with this toolchain on the quick \
         grids: aero sweep, engine sweep, the twelve fits, then `ahv trim` on the fitted model; the \
         final choices and their reasons are also the comments of `ahv config default`).\n\n\
         | moment reference x, z [m] | tail (root/tip chord, height, LE sweep) | Table 6 trim, own model | dCn/dβ, dCl/dβ at Ma 6 [1/deg] | verdict |\n\
         |---|---|---|---|---|\n\
         | 1.9, 0 | 0.7/0.35 m, 0.35 m, 45° | – | – | pitch-stable airframe (∂Cm/∂α < 0), unlike the paper |\n\
         | 2.1, 0 | 0.7/0.35 m, 0.35 m, 45° | no equilibrium at P1-P3 | +0.04, +0.004 | the afterbody exhaust pressure pitches nose down beyond the elevators' reach |\n\
         | 2.4, 0 | 0.7/0.35 m, 0.35 m, 45° | P1, P2 trimmed; P3 no equilibrium | +0.014, +0.004 | ceiling below 30.5 km |\n\
         | 2.5, 0 | 0.7/0.35 m, 0.35 m, 45° | P1, P2 trimmed; P3 no equilibrium | +0.004, +0.004 | ceiling just below 30.5 km |\n\
         | 2.6, 0 | 0.7/0.35 m, 0.35 m, 45° | all trimmed | −0.006, +0.004 | directionally unstable (paper: ∂Cn/∂β > 0) |\n\
         | 2.6, 0 | 1.1/0.8 m, 0.45 m, 30° | all trimmed | +0.003, −0.0000 | roll-neutral (paper: ∂Cl/∂β > 0) |\n\
         | **2.6, +0.05** | **1.1/0.8 m, 0.45 m, 30°** | **all trimmed, all inside the corridor** | **+0.003, +0.006** | **the default**: the paper's signs, and the paper's magnitudes (reading B: +0.0032, +0.0060) |\n\n\
         The trim values of the final vehicle are the first table of the section above; the \
         corridor check there says, point by point, which of Eqs. 44-50 hold.\n"
    );
    verification_section(w);
    let _ = writeln!(
        w,
        "## Readings of the paper's garbled equations\n\n\
         The published model is written in reading B of `shared/reference/paper-model.md` \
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
         - The scramjet is a perfect-gas model (constant c_p, γ); it overstates the temperature rise \
         at φ = 1 against equilibrium chemistry (see the scramjet crate documentation).\n\
         - Uninstalled thrust at a fixed δT (the Mach-trend table in the scramjet section): \
         with Table 1's constant-area channel it rises with Mach at low δT ({}) but not at \
         δT {ENGINE_POINT_PHI} ({}), where the paper says it rises at a falling rate. The \
         Rayleigh burner's \
         pressure rise is convex in the relative heat release ΔTt/Tt2, and at fixed δT that \
         falls like 1/Tt∞ with Mach, faster than the captured air grows (capture ratio {}). A diverging \
         combustor rises with Mach at every δT of the table, but \
         then the expansion happens inside the engine and the afterbody gives well under the \
         paper's 60–80 % of the thrust: in this quasi-1-D model the paper's two statements pull \
         against each other, and the default keeps Table 1's geometry (and the afterbody share).\n\
         - Several own fits have a larger RE than Table 5 (table above): the term structures are \
         the paper's Eqs. 2–13 (plus the β² and δr² terms named above), fitted to this toolchain's \
         database over the whole Table 3 grid; [fit.md](fit.md) plots predicted against data for \
         each coefficient and shows where the residuals lie. No terms were added to chase RE.\n",
        trend_words(x.engine_trend, |phi| phi <= 0.1),
        trend_words(x.engine_trend, |phi| phi.to_string() == ENGINE_POINT_PHI),
        x.engine_points
            .iter()
            .map(|(m, p)| format!("{} at Ma {m}", fmt(num(p, "capture_ratio"), 3)))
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
            let tc: Vec<Option<f64>> = rows.iter().filter(|r| r.1 == phi).map(|r| r.3).collect();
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
            let at: Vec<&TrendRow> = rows.iter().filter(|r| r.1 == phi).collect();
            let tc: Vec<Option<f64>> = at.iter().map(|r| r.3).collect();
            let show = |v: &TrendRow, x: Option<f64>, d: usize, scale: f64| match x {
                Some(x) => format!("{:.d$}", x * scale),
                None => v.2.clone(),
            };
            let tcs: Vec<String> = at.iter().map(|r| show(r, r.3, 1, 1.0)).collect();
            let shares: Vec<String> = at.iter().map(|r| show(r, r.4, 0, 100.0)).collect();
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
         The reference vectors of `ahv::gas::cases` (shared/reference tables, NACA Report 1135, \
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
    fn diverging_config_keeps_the_users_file_and_sets_the_combustor() {
        let default: toml::Table = diverging_config(None).unwrap().parse().unwrap();
        let e = default["engine"].as_table().unwrap();
        assert_eq!(e["combustor"].as_str(), Some("shapiro"));
        assert_eq!(
            e["combustor_area_ratio"].as_float(),
            Some(DIVERGING_AREA_RATIO)
        );
        let dir = tempfile::tempdir().unwrap();
        let user = dir.path().join("v.toml");
        std::fs::write(
            &user,
            "[vehicle]\nl_body_m = 4.5\n[engine]\nfuel = \"hydrocarbon\"\n",
        )
        .unwrap();
        let t: toml::Table = diverging_config(Some(&user)).unwrap().parse().unwrap();
        assert_eq!(t["vehicle"]["l_body_m"].as_float(), Some(4.5));
        assert_eq!(t["engine"]["fuel"].as_str(), Some("hydrocarbon"));
        assert_eq!(t["engine"]["combustor"].as_str(), Some("shapiro"));
        std::fs::write(&user, "engine = 3\n").unwrap();
        assert!(diverging_config(Some(&user)).is_err());
    }
}
