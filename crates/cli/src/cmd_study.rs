//! `ahv study`: a design study over configuration parameters (issue 18).
//!
//! Parses the study file (`ahv::study::Study`), then runs its designs chunk by chunk on a local
//! thread pool; each finished chunk is written atomically to `DIR/chunks/`, so a rerun on the
//! same folder resumes without recomputing a finished design. The table and the summary are
//! rendered from the chunk documents as written, in design order: the same bytes for any
//! thread count and for a resumed run.

use crate::util::{
    atomic_write, input_error, parse_range, print_json, print_text, progress_bar, thread_pool,
};
use ahv::study::{Chunk, DesignStatus, Study};
use anyhow::{Context, Result};
use clap::{Args, Subcommand};
use std::path::{Path, PathBuf};

/// Arguments of `ahv study`.
#[derive(Args)]
#[command(after_long_help = "\
The study file (TOML):
  [study]
  base = \"paper\"                 # a preset, or a configuration file (relative to the study file)
  sampling = \"lhs\"               # \"grid\" (full factorial), \"lhs\" (Latin hypercube), \"sobol\"
  designs = 8                    # for lhs and sobol
  seed = 1                       # for lhs
  fidelity = \"quick\"             # grids per design: \"quick\", \"standard\", \"paper\"
  chunk_designs = 4              # designs per chunk file (the unit of resume)
  [[parameter]]
  path = \"vehicle.wing.span_m\"   # any numeric field of the configuration
  range = [0.30, 0.40]           # or values = [0.30, 0.35]; on a grid, levels = 3
  [metrics]
  cruise = [[1788.2, 24.4], [1963.8, 30.5]]   # speed m/s, altitude km (default: Table 6)
  mach = [5, 6, 7]               # Mach numbers of the maximum-L/D columns
  [plots]                        # optional; not part of the plan (chunks stay valid)
  metrics = [\"max_l_over_d\", \"volume_m3\", \"peak_heat_flux_w_m2\"]
  pareto = [[\"max_l_over_d\", \"maximize\", \"volume_m3\", \"maximize\"]]

Each design is the base configuration with the parameters set, through the whole pipeline:
its own aero and engine databases on the fidelity's grids, its own twelve fits, then trim,
short-period pole, corridor membership, the engine, skin friction's share of the drag and the
peak heat flux (stagnation point and panels) at every cruise point, the corridor area, the
static derivatives at Mach 6, the maximum L/D per Mach, volume and wetted area.

Output in DIR:
  designs.csv   one row per design: design, the parameters (by path), the metrics, status
                (ok, invalid_config, failed); an empty cell where the physics gives no value,
                with its status beside it (trim_status_k, engine_status_k)
  study.json    the study (with the resolved base configuration), the grids, the columns,
                counts per status and every design's result (errors included)
  scatter_matrix.svg  every parameter against every [plots] metric, one marker per design
  main_effects.svg    per metric and parameter, the mean metric over groups of the parameter
                (a grid's levels, or 5 equal-count groups of a sample)
  pareto.svg    per [plots] pareto pair, the designs and their non-dominated front
  chunks/       one JSON document per chunk and plan.json; a rerun reuses every chunk that
                belongs to the same study, so an interrupted run resumes where it stopped

Examples:
  ahv study --study span.toml --out span
  ahv study --study span.toml --out span --threads 2   # same bytes for any thread count
  ahv study sensitivity --study span.toml --metric max_l_over_d --json")]
#[command(args_conflicts_with_subcommands = true, subcommand_negates_reqs = true)]
pub(crate) struct StudyArgs {
    #[command(subcommand)]
    command: Option<StudyCommand>,
    /// The study file (TOML).
    #[arg(long, value_name = "S.toml", required = true)]
    study: Option<PathBuf>,
    /// Output folder (created; a rerun on the same folder resumes).
    #[arg(long, value_name = "DIR", required = true)]
    out: Option<PathBuf>,
    /// Worker threads (default: all cores). The output does not depend on it.
    #[arg(long)]
    threads: Option<usize>,
}

#[derive(Subcommand)]
enum StudyCommand {
    /// d(metric)/d(parameter) at one design by central differences, with a step study.
    Sensitivity(SensitivityArgs),
    /// The best design under constraints (the study's [optimize] section), beside the base.
    Optimize(OptimizeArgs),
}

/// Arguments of `ahv study optimize`.
#[derive(Args)]
#[command(after_long_help = "\
The problem is the study file's [optimize] section, over the study's parameters and bounds:
  [optimize]
  objective = \"max_l_over_d\"            # any metric column
  sense = \"maximize\"                    # or \"minimize\"
  constraints = [\"trim_status_1 == trimmed\", \"dcn_dbeta_per_deg > 0\", \"volume_m3 >= 0.78\"]
  max_evaluations = 60                  # designs, the base included
  initial_step = 0.25                   # first step, fraction of each parameter's range
  min_step = 0.01                       # stop when every step is below this fraction

Method: compass search with complete polling (Kolda, Lewis & Torczon, SIAM Review 45, 2003):
from the base configuration's values, the 2n points +/- one step along each parameter run in
parallel; the search moves to the best feasible improving one, else halves the steps. A design
that violates a constraint or cannot give a value it names (no trim) is never accepted. It needs
no derivatives and finds a local optimum.

Output in DIR: optimize.md (the problem, the verdict, every parameter and metric of the
optimum beside the base vehicle's, the constraints, the search history), optimize.json (the
same as data: base and optimum results, history) and optimum.toml (the optimum's whole
configuration, for every other command).

Example:
  ahv study optimize --study span.toml --out opt")]
struct OptimizeArgs {
    /// The study file (TOML) with an [optimize] section.
    #[arg(long, value_name = "S.toml")]
    study: PathBuf,
    /// Output folder.
    #[arg(long, value_name = "DIR")]
    out: PathBuf,
    /// Worker threads (default: all cores). The output does not depend on it.
    #[arg(long)]
    threads: Option<usize>,
}

fn run_optimize(a: OptimizeArgs) -> Result<()> {
    let study = load_study(&a.study)?;
    if study.optimize.is_none() {
        return Err(input_error(format!(
            "--study {}: no [optimize] section (objective, constraints; see --help)",
            a.study.display()
        )));
    }
    if a.out.exists() && !a.out.is_dir() {
        return Err(input_error(format!(
            "--out {}: exists and is not a folder",
            a.out.display()
        )));
    }
    let pool = thread_pool(a.threads)?;
    let max = study.optimize.as_ref().map_or(0, |o| o.max_evaluations);
    let pb = progress_bar(max as u64, "designs");
    let r = pool
        .install(|| study.optimize(&|n| pb.inc(n as u64)))
        .ok_or_else(|| input_error("no [optimize] section"))?;
    pb.finish_and_clear();
    std::fs::create_dir_all(&a.out).with_context(|| format!("creating {}", a.out.display()))?;
    atomic_write(
        &a.out.join("optimize.md"),
        study.optimize_report(&r).as_bytes(),
    )?;
    let json = serde_json::to_string_pretty(&r)? + "\n";
    atomic_write(&a.out.join("optimize.json"), json.as_bytes())?;
    if let Some(o) = &r.optimum {
        let p = ahv::pipeline::Pipeline::patched(&study.base_config, &study.patch(&o.parameters))
            .map_err(crate::util::pipeline_error)?;
        let text = format!(
            "# `ahv study optimize`: the optimum of {}\n{}",
            a.study.display(),
            toml::to_string(p.raw_config()).context("writing the optimum's configuration")?
        );
        atomic_write(&a.out.join("optimum.toml"), text.as_bytes())?;
    }
    print_text(&format!(
        "{} designs; {} -> {}",
        r.history.len(),
        if r.improved {
            "improved over the base vehicle, constraints met"
        } else if r.optimum.is_some() {
            "no feasible improvement over the base vehicle"
        } else {
            "no feasible design"
        },
        a.out.join("optimize.md").display()
    ))
}

/// The metrics of `ahv study sensitivity` without `--metric`.
const DEFAULT_SENSITIVITY_METRICS: [&str; 6] = [
    "max_l_over_d",
    "dcm_dalpha_per_deg",
    "dcn_dbeta_per_deg",
    "dcl_dbeta_per_deg",
    "volume_m3",
    "wetted_area_m2",
];

/// Arguments of `ahv study sensitivity`.
#[derive(Args)]
#[command(after_long_help = "\
For every parameter of the study and every metric asked for, the central difference
(m(x + h) - m(x - h)) / 2h at the design x, for each step h = fraction x (high - low) of the
parameter's range. The truncation error of a central difference falls as h^2 (a quarter per
halving) until the metric's own resolution (trim tolerance, grid-node counts such as the corridor
area) takes over: `relative_change` between the two finest steps says whether it converged.
A metric without a value at a perturbed design (no trim there) has no estimate at that step
(null), never NaN. Each perturbed design runs the whole pipeline at the study's fidelity.

Output: one JSON object (`design`, `parameters`, `fractions`, `sensitivities`: per parameter and
metric the `steps` with their `derivative`, the finest `derivative` and `relative_change`).

Examples:
  ahv study sensitivity --study span.toml --json
  ahv study sensitivity --study span.toml --design 3 --metric dcn_dbeta_per_deg --steps 0.2,0.1,0.05 --out s.json")]
struct SensitivityArgs {
    /// The study file (TOML): its parameters, fidelity and cruise points.
    #[arg(long, value_name = "S.toml")]
    study: PathBuf,
    /// The design of the study to differentiate at (default: the base configuration's own
    /// parameter values).
    #[arg(long)]
    design: Option<usize>,
    /// A metric column (repeat for more; default: max_l_over_d, the three derivatives, volume
    /// and wetted area).
    #[arg(long = "metric", value_name = "NAME")]
    metrics: Vec<String>,
    /// Step fractions of each parameter's range, largest first.
    #[arg(long, default_value = "0.1,0.05,0.025")]
    steps: String,
    /// Also write the JSON object to this file (atomically).
    #[arg(long, value_name = "FILE.json")]
    out: Option<PathBuf>,
    /// Print the JSON object on stdout (the default when --out is not given).
    #[arg(long)]
    json: bool,
    /// Worker threads (default: all cores). The output does not depend on it.
    #[arg(long)]
    threads: Option<usize>,
}

fn run_sensitivity(a: SensitivityArgs) -> Result<()> {
    let study = load_study(&a.study)?;
    let fractions = parse_range("steps", &a.steps)?;
    if fractions.iter().any(|f| !(*f > 0.0 && *f <= 0.5)) {
        return Err(input_error(format!(
            "--steps {:?}: each fraction must be in (0, 0.5]",
            a.steps
        )));
    }
    let at = match a.design {
        None => study.base_values(),
        Some(k) => study.designs.get(k).cloned().ok_or_else(|| {
            input_error(format!(
                "--design {k}: the study has designs 0 to {}",
                study.design_count().saturating_sub(1)
            ))
        })?,
    };
    let metrics: Vec<String> = if a.metrics.is_empty() {
        DEFAULT_SENSITIVITY_METRICS.map(String::from).to_vec()
    } else {
        a.metrics.clone()
    };
    let pool = thread_pool(a.threads)?;
    let s = pool
        .install(|| study.sensitivities(&at, &metrics, &fractions))
        .map_err(|e| input_error(e.to_string()))?;
    let parameters: serde_json::Map<String, serde_json::Value> = study
        .parameters
        .iter()
        .zip(&at)
        .map(|(p, v)| (p.path.clone(), serde_json::json!(v)))
        .collect();
    let doc = serde_json::json!({
        "design": a.design,
        "parameters": parameters,
        "fractions": fractions,
        "fidelity": study.fidelity,
        "sensitivities": s,
    });
    if let Some(out) = &a.out {
        let text = serde_json::to_string_pretty(&doc)? + "\n";
        atomic_write(out, text.as_bytes())?;
    }
    if a.json || a.out.is_none() {
        print_json(&doc)?;
    }
    Ok(())
}

struct RunPaths {
    out: PathBuf,
    threads: Option<usize>,
}

/// Reads and validates a study file; a base configuration file is read relative to the study
/// file's folder.
pub(crate) fn load_study(path: &Path) -> Result<Study> {
    let text = std::fs::read_to_string(path)
        .map_err(|e| input_error(format!("--study {}: {e}", path.display())))?;
    let dir = path.parent().map(Path::to_path_buf).unwrap_or_default();
    Study::from_toml_str(&text, &|base| std::fs::read_to_string(dir.join(base)))
        .map_err(|e| input_error(format!("--study {}: {e}", path.display())))
}

pub(crate) fn run(a: StudyArgs) -> Result<()> {
    match a.command {
        Some(StudyCommand::Sensitivity(s)) => run_sensitivity(s),
        Some(StudyCommand::Optimize(o)) => run_optimize(o),
        None => match (a.study, a.out) {
            (Some(study), Some(out)) => run_study(&study, &out, a.threads),
            _ => Err(input_error("--study and --out are required")),
        },
    }
}

fn run_study(study_path: &Path, out: &Path, threads: Option<usize>) -> Result<()> {
    let study = load_study(study_path)?;
    let a = RunPaths {
        out: out.to_path_buf(),
        threads,
    };
    if a.out.exists() && !a.out.is_dir() {
        return Err(input_error(format!(
            "--out {}: exists and is not a folder",
            a.out.display()
        )));
    }
    // No folder is made before the first chunk is computed: a study that fails before its
    // first design leaves nothing (atomic_write creates the folder with the first chunk).
    let chunks_dir = a.out.join("chunks");
    let plan = study.plan_json() + "\n";
    let plan_path = chunks_dir.join("plan.json");
    let mut plan_written = true;
    match std::fs::read_to_string(&plan_path) {
        Ok(old) if old != plan => {
            return Err(input_error(format!(
                "--out {}: holds the chunks of another study ({} differs); use another --out \
                 or delete {}",
                a.out.display(),
                plan_path.display(),
                chunks_dir.display()
            )));
        }
        Ok(_) => {}
        Err(_) => plan_written = false,
    }

    // Chunks already on disk that belong to this study are kept; the rest are (re)computed.
    let n = study.chunk_count();
    let mut chunks: Vec<Option<Chunk>> = (0..n)
        .map(|k| {
            let text = std::fs::read_to_string(chunks_dir.join(Study::chunk_file_name(k))).ok()?;
            study.read_chunk(k, &text).ok()
        })
        .collect();
    let resumed: usize = chunks.iter().flatten().map(|c| c.designs.len()).sum();
    let pool = thread_pool(a.threads)?;
    let pb = progress_bar(study.design_count() as u64, "designs");
    pb.set_position(resumed as u64);
    for (k, slot) in chunks.iter_mut().enumerate() {
        if slot.is_some() {
            continue;
        }
        let chunk = pool.install(|| study.run_chunk(k, &|d| pb.inc(d as u64)))?;
        let text = chunk.to_json();
        // The table is rendered from the document as written, as a resumed run renders it:
        // read back before anything is written, so a chunk that cannot be read never lands.
        let read = study.read_chunk(k, &text)?;
        if !plan_written {
            atomic_write(&plan_path, plan.as_bytes())?;
            plan_written = true;
        }
        atomic_write(&chunks_dir.join(Study::chunk_file_name(k)), text.as_bytes())?;
        *slot = Some(read);
    }
    pb.finish_and_clear();
    let chunks: Vec<Chunk> = chunks.into_iter().flatten().collect();
    let designs = study.collect(&chunks)?;
    atomic_write(
        &a.out.join("designs.csv"),
        study.designs_csv(&designs).as_bytes(),
    )?;
    atomic_write(
        &a.out.join("study.json"),
        study.study_json(&designs).as_bytes(),
    )?;
    let plots = ahv::outputs::study::write_plots(&study, &designs, &a.out)?;
    let count = |s: DesignStatus| designs.iter().filter(|d| d.status == s).count();
    print_text(&format!(
        "{} designs ({} resumed from {}): {} ok, {} invalid_config, {} failed -> {}; plots {}",
        designs.len(),
        resumed,
        chunks_dir.display(),
        count(DesignStatus::Ok),
        count(DesignStatus::InvalidConfig),
        count(DesignStatus::Failed),
        a.out.join("designs.csv").display(),
        plots.join(", ")
    ))
}
