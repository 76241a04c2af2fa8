//! `ahv model paper | eval | table` (issues 5, 17): the paper's published Eqs. 2-13 as a model
//! file, the evaluation of a model file at one point, and table models of the databases.

use crate::util::{atomic_write, print_json, print_text};
use ahv::fit::table::{AERO_AXES, AERO_COLUMNS, ENGINE_AXES, ENGINE_COLUMNS};
use ahv::fit::{AnyModel, Model, ModelInputs, READINGS, Readings, TableModel};
use anyhow::{Context, Result};
use clap::{Args, Subcommand};
use std::path::PathBuf;

/// `ahv model` subcommands.
#[derive(Subcommand)]
pub(crate) enum ModelCommand {
    /// Write the paper's published Eqs. 2-13 as a model file (ahv-model/1).
    #[command(long_about = PAPER_LONG, after_help = PAPER_AFTER)]
    Paper(PaperArgs),
    /// Evaluate a model file at one point: the twelve coefficients and the totals of Eqs. 14-17.
    #[command(after_help = EVAL_AFTER)]
    Eval(EvalArgs),
    /// Write a table model (ahv-table/1): the aero and engine databases interpolated.
    #[command(long_about = TABLE_LONG, after_help = TABLE_AFTER)]
    Table(TableArgs),
}

const TABLE_LONG: &str = "Write a table model (ahv-table/1) that flies the databases themselves \
instead of a fit: the aero CSV of `ahv aero sweep` (axes mach, alpha_deg, beta_deg, de1_deg, \
de2_deg, dr_deg; columns c_lift, c_drag, c_side, c_roll, c_pitch, c_yaw) and optionally the \
engine CSV of `ahv engine sweep` (axes mach, alpha_deg, beta_deg, altitude_km, phi; columns \
c_thrust_c, c_thrust_n, c_lift_e, c_drag_e, c_pitch_e, fuel_flow_kg_s). Each must be a full grid \
(every combination of its axis values once, in any order).\n\nThe model interpolates \
multilinearly over the axes (exact at the nodes, linear along each axis between them) and sums \
the totals of Eqs. 14-17. Engine rows whose status is not `ok` (choked, unstarted, ...) are \
holes: the model never interpolates through them; trim then reports `no_data` and a simulation \
stops with `no_data`. Off the ends of an axis the model extrapolates linearly from the end cell; \
its validity (where simulations stop) is the axes' range. An axis with one value (e.g. beta_deg \
= 0 only) makes the model independent of that input. Without --engine, thrust and fuel flow are \
zero. Every dynamics command (trim, corridor, linearize, simulate) and the Python wheel read the \
file.";

const TABLE_AFTER: &str = "Examples:
  ahv aero sweep --mach 5:7:0.5 --alpha -2:10:1 --beta -2:2:1 --de1 -20:20:10 --de2 -20:20:10 --dr 0 --out aero.csv
  ahv engine sweep --mach 5:7:0.5 --alpha -2:10:1 --beta -2:2:1 --altitude-km 24:30:2 --phi 0:1:0.25 --out engine.csv
  ahv model table --aero aero.csv --engine engine.csv --out table.json
  ahv trim --model table.json --speed-m-s 1788.2 --altitude-km 24.4 --axes longitudinal --json";

/// Arguments of `ahv model table`.
#[derive(Args)]
pub(crate) struct TableArgs {
    /// Aero database (CSV of `ahv aero sweep`).
    #[arg(long, value_name = "FILE")]
    aero: PathBuf,
    /// Engine database (CSV of `ahv engine sweep`); without it the model has no thrust.
    #[arg(long, value_name = "FILE")]
    engine: Option<PathBuf>,
    /// Take the vehicle data (mass, inertia, reference lengths) from this model file of any
    /// format; default: the paper's Table 2 with Ixz 43 kg m^2 (as `ahv model paper`).
    #[arg(long = "vehicle-from", value_name = "MODEL")]
    vehicle_from: Option<PathBuf>,
    /// Output model file (JSON, written atomically).
    #[arg(long, value_name = "FILE")]
    out: PathBuf,
    /// Print a JSON summary (`out`, `aero_points`, `engine_points`, `engine_holes`).
    #[arg(long)]
    json: bool,
}

const PAPER_LONG: &str = "Write the paper's published Eqs. 2-13 (Li, Lin & Xu 2011) as a model file \
in the ahv-model/1 format that `ahv fit` writes, with the Table 2 vehicle data and the Table 3 \
ranges as validity.\n\nThe default reading (\"B\" of paper-model.md): angles in degrees, \
M = Ma cos(beta) in Eqs. 8-13, C_Le with the sqrt(M) and dT terms, M^2 as the last terms of \
Eqs. 8, 9 and 12, C_De alpha*dT coefficient +0.0055557, Eq. 13 constant 2.4805 with H in km, \
Ixz 43 kg m^2. Every doubtful item is a --reading switch (listed below).";

const PAPER_AFTER: &str = "Readings (--reading NAME=VALUE, repeatable; default first):
  c_de_alpha_phi  0.0055557 | -0.0063557 (reproduces the paper's Table 6 claims) | 0.0063557 | any number
  mdot_c0         2.4805 | 0.24805 (as printed; fuel flow < 0 everywhere) | any number
  ixz             43 | 430 (as printed; non-physical, a warning is written) | any number >= 0 [kg m^2]
  c_le            sqrt_dt | ocr (OCR-literal: ... -0.5782 M dT) | sqrt (no dT terms)
  c_me            full | truncated (no -0.02121 M^2, no +0.01201 M alpha)
  ct_last         square | linear (M instead of M^2 in Eqs. 8, 9)
  angles          deg | rad (polynomials in radians)
  c_ma_ma         0.01168 | 0.011618
  c_tn_adt        0.0007467 | 0.00077467 (entered as -VALUE*alpha*dT)
  c_side_sign     1 | -1 (C_Y flipped to starboard-positive)

Examples:
  ahv model paper --out paper.json
  ahv model paper --reading c_de_alpha_phi=-0.0063557 --out paper-corridor.json
  ahv model paper --reading ixz=430 --reading c_le=ocr --out paper-ocr.json";

const EVAL_AFTER: &str = "Prints c_lift_a, c_drag_a, c_side, c_roll, c_pitch_a, c_yaw, c_thrust_c, \
c_thrust_n, c_lift_e, c_drag_e, c_pitch_e, fuel_flow (kg/s) and the totals c_lift, c_drag, \
c_pitch, c_thrust (Eqs. 14-17); `outside_validity` lists the inputs outside the model's ranges.

Examples:
  ahv model eval --model paper.json --mach 6 --alpha 2 --altitude-km 25 --phi 0.4 --json
  ahv model eval --model model.json --mach 6.5 --alpha 4 --beta 1 --de1 -3 --de2 -3 --dr 2 --altitude-km 30 --phi 0.6";

/// Arguments of `ahv model paper`.
#[derive(Args)]
pub(crate) struct PaperArgs {
    /// A reading switch NAME=VALUE (repeatable; see below).
    #[arg(long = "reading", value_name = "NAME=VALUE")]
    readings: Vec<String>,
    /// Output model file (JSON, written atomically).
    #[arg(long, value_name = "FILE")]
    out: PathBuf,
    /// Also print a JSON summary (`out`, `readings`, `warnings`) on stdout.
    #[arg(long)]
    json: bool,
}

/// Arguments of `ahv model eval`.
#[derive(Args)]
pub(crate) struct EvalArgs {
    /// Model file (ahv-model/1 JSON from `ahv fit` or `ahv model paper`).
    #[arg(long, value_name = "FILE")]
    model: PathBuf,
    /// Free-stream Mach number.
    #[arg(long, allow_hyphen_values = true)]
    mach: f64,
    /// Angle of attack [deg].
    #[arg(long, allow_hyphen_values = true)]
    alpha: f64,
    /// Sideslip [deg].
    #[arg(long, default_value_t = 0.0, allow_hyphen_values = true)]
    beta: f64,
    /// Left (port) elevon, trailing edge down positive [deg].
    #[arg(long, default_value_t = 0.0, allow_hyphen_values = true)]
    de1: f64,
    /// Right (starboard) elevon [deg].
    #[arg(long, default_value_t = 0.0, allow_hyphen_values = true)]
    de2: f64,
    /// Rudder, trailing edge to port positive [deg].
    #[arg(long, default_value_t = 0.0, allow_hyphen_values = true)]
    dr: f64,
    /// Geometric altitude [km] (Eq. 13).
    #[arg(long = "altitude-km", allow_hyphen_values = true)]
    altitude_km: f64,
    /// Fuel equivalence ratio dT.
    #[arg(long, default_value_t = 0.0, allow_hyphen_values = true)]
    phi: f64,
    /// Print one JSON object instead of text.
    #[arg(long)]
    json: bool,
}

pub(crate) use ahv::error::fit_error;

pub(crate) fn run(cmd: ModelCommand) -> Result<()> {
    match cmd {
        ModelCommand::Paper(a) => run_paper(a),
        ModelCommand::Eval(a) => run_eval(a),
        ModelCommand::Table(a) => run_table(a),
    }
}

use ahv::request::fit::read_grid;

fn run_table(a: TableArgs) -> Result<()> {
    let aero = read_grid(&a.aero, &AERO_AXES, &AERO_COLUMNS, false)?;
    let engine = match &a.engine {
        Some(p) => Some(read_grid(p, &ENGINE_AXES, &ENGINE_COLUMNS, true)?),
        None => None,
    };
    let vehicle = match &a.vehicle_from {
        Some(p) => AnyModel::load(p).map_err(fit_error)?.vehicle().clone(),
        None => Model::paper(&Readings::default()).vehicle,
    };
    let source = match &a.engine {
        Some(e) => format!("table: {} + {}", a.aero.display(), e.display()),
        None => format!("table: {}", a.aero.display()),
    };
    let m = TableModel::new(source, vehicle, aero, engine).map_err(fit_error)?;
    atomic_write(&a.out, m.to_json_string().as_bytes())
        .with_context(|| format!("writing {}", a.out.display()))?;
    let summary = m.summary();
    if a.json {
        let mut v = serde_json::to_value(summary)?;
        if let serde_json::Value::Object(o) = &mut v {
            o.insert("out".into(), a.out.display().to_string().into());
        }
        print_json(&v)
    } else {
        print_text(&format!(
            "wrote {} ({} aero points{})",
            a.out.display(),
            summary.aero_points,
            match (summary.engine_points, summary.engine_holes) {
                (Some(p), Some(h)) => format!(", {p} engine points of which {h} holes"),
                _ => ", no engine".to_string(),
            }
        ))
    }
}

fn run_paper(a: PaperArgs) -> Result<()> {
    let mut r = Readings::default();
    for pair in &a.readings {
        r.set_pair(pair).map_err(fit_error)?;
    }
    let m = Model::paper(&r);
    atomic_write(&a.out, m.to_json_string().as_bytes())
        .with_context(|| format!("writing {}", a.out.display()))?;
    crate::util::warn(&m.warnings);
    if a.json {
        let readings: serde_json::Map<String, serde_json::Value> = READINGS
            .iter()
            .map(|i| (i.name.to_string(), m.readings[i.name].clone().into()))
            .collect();
        print_json(&serde_json::json!({
            "out": a.out.display().to_string(),
            "readings": readings,
            "warnings": m.warnings,
        }))?;
    }
    Ok(())
}

fn run_eval(a: EvalArgs) -> Result<()> {
    let m = Model::load(&a.model).map_err(fit_error)?;
    let x = ModelInputs {
        mach: a.mach,
        alpha_deg: a.alpha,
        beta_deg: a.beta,
        de1_deg: a.de1,
        de2_deg: a.de2,
        dr_deg: a.dr,
        altitude_km: a.altitude_km,
        phi: a.phi,
    };
    let report = m.eval_report(&x).map_err(fit_error)?;
    let (o, outside) = (&report.outputs, &report.outside_validity);
    if a.json {
        print_json(&serde_json::to_value(&report)?)?;
    } else {
        let mut s = String::new();
        for (n, v) in o.as_pairs() {
            s.push_str(&format!("{n:<12} {v}\n"));
        }
        if !outside.is_empty() {
            s.push_str(&format!("outside validity: {}\n", outside.join(", ")));
        }
        print_text(&s)?;
    }
    Ok(())
}
