//! The files of `ahv corridor` and `ahv simulate`: the corridor CSV and its Fig. 7 picture, the
//! MCAP log of a simulation and its time histories (SVG), and the Monte Carlo's dispersion plot.

use crate::dynamics::corridor::{CorridorCell, CorridorOptions, boundaries};
use crate::dynamics::eom::Vehicle6Dof;
use crate::dynamics::mcap_log::McapLog;
use crate::dynamics::scenario::Command;
use crate::dynamics::simulate::{SimOptions, SimulationSummary};
use crate::dynamics::trim::TrimResult;
use crate::error::{dynamics_error as dyn_err, pipeline_error};
use crate::pipeline::{Control, FlightModel};
use crate::plot::{Panel, Series, panels_svg};
use crate::progress::Progress;
use anyhow::{Context, Result};
use serde_json::Value;

/// Formats a float for CSV text: Rust's shortest round-trip `Display` (lossless and
/// deterministic); `None` becomes an empty cell.
pub fn fmt_opt(v: Option<f64>) -> String {
    match v {
        Some(x) => format!("{x}"),
        None => String::new(),
    }
}

/// The JSON object of a serializable report (the library's struct, serialized by serde).
fn to_json<T: serde::Serialize>(report: &T) -> Result<Value> {
    serde_json::to_value(report).context("serializing the report")
}

fn holds_cell(h: Option<bool>) -> &'static str {
    match h {
        Some(true) => "true",
        Some(false) => "false",
        None => "",
    }
}

fn cell_csv(c: &CorridorCell) -> String {
    let r = c.trim.root;
    let mut f = vec![
        format!("{}", c.speed_m_s),
        format!("{}", c.altitude_m / 1000.0),
        format!("{}", c.trim.mach),
        c.trim.status.as_str().to_string(),
        fmt_opt(r.map(|x| x.alpha_rad.to_degrees())),
        fmt_opt(r.map(|x| x.de_rad.to_degrees())),
        fmt_opt(r.map(|x| x.phi)),
        format!("{}", c.trim.dynamic_pressure_pa),
        format!("{}", c.trim.heating_w_m2),
        fmt_opt(c.trim.residual),
    ];
    f.extend(c.holds.iter().map(|h| holds_cell(*h).to_string()));
    f.push(c.inside.to_string());
    f.push(c.violated().join(";"));
    f.push(holds_cell(c.engine_operable).to_string());
    f.join(",")
}

/// CSV header of `ahv corridor`.
pub const CORRIDOR_HEADER: &str = "speed_m_s,altitude_km,mach,status,alpha_deg,de_deg,phi,dynamic_pressure_pa,heating_w_m2,residual,\
equilibrium,eq44_45_elevator,eq46_throttle,eq47_alpha,eq48_speed,eq49_dynamic_pressure,eq50_heating,inside,violated,\
engine_operable";

/// The corridor as the CSV of `ahv corridor` (one row per grid cell, speed outermost).
pub fn corridor_csv(cells: &[CorridorCell]) -> String {
    let mut csv = String::from(CORRIDOR_HEADER);
    csv.push('\n');
    for c in cells {
        csv.push_str(&cell_csv(c));
        csv.push('\n');
    }
    csv
}

/// The Fig. 7 picture of a corridor grid: inside cells, one boundary line per constraint and
/// the check points.
///
/// # Errors
/// A drawing error.
pub fn corridor_svg<M: crate::dynamics::ForceModel + ?Sized>(
    veh: &Vehicle6Dof,
    model: &M,
    cells: &[CorridorCell],
    speeds: &[f64],
    alts: &[f64],
    check_cells: &[CorridorCell],
    opts: &CorridorOptions,
) -> Result<String> {
    let bl = boundaries(veh, model, cells, speeds, alts, opts);
    let mut series = vec![Series {
        label: "inside (grid)".into(),
        points: cells
            .iter()
            .filter(|c| c.inside)
            .map(|c| (c.speed_m_s, c.altitude_m / 1000.0))
            .collect(),
        markers: true,
    }];
    for b in &bl {
        if b.points.is_empty() {
            continue;
        }
        series.push(Series {
            label: format!("{} limit", b.name),
            points: b.points.iter().map(|&(v, h)| (v, h / 1000.0)).collect(),
            markers: false,
        });
    }
    if !check_cells.is_empty() {
        series.push(Series {
            label: "check points".into(),
            points: check_cells
                .iter()
                .map(|c| (c.speed_m_s, c.altitude_m / 1000.0))
                .collect(),
            markers: true,
        });
    }
    let panel = Panel {
        title: "Flight corridor (Eqs. 44-50)".into(),
        x_label: "V [m/s]".into(),
        y_label: "H [km]".into(),
        series,
    };
    panels_svg("ahv corridor", &[panel], 1, 900, 650)
}

/// One logged sample kept for the time-history figure.
#[derive(Clone, Debug, PartialEq)]
pub struct HistoryRow {
    /// Time \[s\].
    pub t_s: f64,
    /// Altitude \[m\].
    pub altitude_m: f64,
    /// Speed \[m/s\].
    pub v_m_s: f64,
    /// Angle of attack \[deg\].
    pub alpha_deg: f64,
    /// Pitch rate \[deg/s\].
    pub q_deg_s: f64,
    /// Mean elevon deflection \[deg\].
    pub de_deg: f64,
    /// Throttle δT.
    pub phi: f64,
    /// The commanded step's command at this time (with a step).
    pub command: Option<Command>,
}

fn history_svg(rows: &[HistoryRow], title: &str) -> Result<String> {
    let series = |label: &str, f: &dyn Fn(&HistoryRow) -> f64| Series {
        label: label.to_string(),
        points: rows.iter().map(|r| (r.t_s, f(r))).collect(),
        markers: false,
    };
    let panel = |title: &str, y: &str, s: Vec<Series>| Panel {
        title: title.to_string(),
        x_label: "t [s]".to_string(),
        y_label: y.to_string(),
        series: s,
    };
    // With a commanded step, the command and the ramped reference beside H and V.
    let commanded = rows.iter().any(|r| r.command.is_some());
    let with_command = |label: &str,
                        f: &dyn Fn(&HistoryRow) -> f64,
                        cmd: &dyn Fn(&Command) -> f64,
                        reference: &dyn Fn(&Command) -> f64| {
        let mut v = vec![series(label, f)];
        if commanded {
            let pick = |g: &dyn Fn(&Command) -> f64| -> Vec<(f64, f64)> {
                rows.iter()
                    .filter_map(|r| r.command.as_ref().map(|c| (r.t_s, g(c))))
                    .collect()
            };
            v.push(Series {
                label: format!("{label} command"),
                points: pick(cmd),
                markers: false,
            });
            v.push(Series {
                label: format!("{label} reference (ramp)"),
                points: pick(reference),
                markers: false,
            });
        }
        v
    };
    let panels = vec![
        panel(
            "altitude",
            "H [m]",
            with_command("H", &|r| r.altitude_m, &|c| c.altitude_cmd_m, &|c| {
                c.altitude_ref_m
            }),
        ),
        panel(
            "speed",
            "V [m/s]",
            with_command("V", &|r| r.v_m_s, &|c| c.speed_cmd_m_s, &|c| {
                c.speed_ref_m_s
            }),
        ),
        panel(
            "angle of attack",
            "alpha [deg]",
            vec![series("alpha", &|r| r.alpha_deg)],
        ),
        panel("pitch rate", "q [deg/s]", vec![series("q", &|r| r.q_deg_s)]),
        panel(
            "elevator (mean of de1, de2)",
            "de [deg]",
            vec![series("de", &|r| r.de_deg)],
        ),
        panel(
            "fuel equivalence ratio",
            "phi [-]",
            vec![series("phi", &|r| r.phi)],
        ),
    ];
    panels_svg(title, &panels, 2, 520, 300)
}

/// Who flies a logged simulation.
pub enum Pilot<'a> {
    /// The library's controllers (`ahv simulate --controller`, a commanded step).
    Builtin(Control),
    /// A controller of the caller's (the wheel's Python callable); logged as `external`.
    External(&'a mut dyn crate::dynamics::simulate::Controller),
}

/// A simulation with its MCAP log in memory.
pub struct LoggedRun {
    /// The run's summary (with the tracking report when a step was commanded).
    pub summary: SimulationSummary,
    /// How the run itself ended (the summary's status is the tracking verdict with a step).
    pub run_status: crate::dynamics::simulate::SimStatus,
    /// The MCAP log (`/ahv/state`, `/tf`, `/location`, and `/ahv/command` with a step).
    pub mcap: Vec<u8>,
    /// The plotted time histories (empty unless asked for).
    pub history: Vec<HistoryRow>,
    /// The command at each logged sample (empty without a commanded step).
    pub commands: Vec<Command>,
}

/// Simulates `flight` from the trim `t` flown by `pilot`, logging every sample to an MCAP log
/// in memory; `model_label` and the trim report's scalars go into the log's metadata, with the
/// controller's word. `on_sample` sees every logged sample; with `keep_history` the run keeps
/// the plotted histories. `progress` gets one bar of thousandths of the simulated duration.
/// The one driver under `ahv simulate`, `reproduce` and `ahv.simulate`.
///
/// # Errors
/// A commanded point without a trim (bad input), a failed simulation or log.
#[allow(clippy::too_many_arguments)]
pub fn simulate_logged(
    flight: &FlightModel,
    t: &TrimResult,
    pilot: Pilot<'_>,
    opts: &SimOptions,
    model_label: &str,
    keep_history: bool,
    progress: &dyn Progress,
    on_sample: &mut dyn FnMut(&crate::dynamics::simulate::Sample),
) -> Result<LoggedRun> {
    let x0 = t.state.unwrap_or_default();
    let mut meta = std::collections::BTreeMap::new();
    let tj = to_json(&t.report())?;
    if let Value::Object(m) = &tj {
        for (k, v) in m {
            if !v.is_array() {
                meta.insert(k.clone(), v.to_string());
            }
        }
    }
    meta.insert("model".into(), model_label.to_string());
    let word = match &pilot {
        Pilot::Builtin(c) => c.as_str(),
        Pilot::External(_) => "external",
    };
    meta.insert("controller".into(), word.into());
    // A commanded step: the tracking controller (the trim at the commanded point, an input
    // error when it has none) and its command, logged on /ahv/command beside every sample.
    let tracking = match pilot {
        Pilot::Builtin(Control::Track(cmd)) => {
            Some(flight.tracking(t, cmd).map_err(pipeline_error)?)
        }
        _ => None,
    };
    if let Some(c) = &tracking {
        meta.insert(
            "command".into(),
            serde_json::to_string(&c.command(f64::INFINITY))?,
        );
    }
    let mut log = McapLog::new(std::io::Cursor::new(Vec::new()), &x0, &meta).map_err(dyn_err)?;
    if tracking.is_some() {
        log.add_command_channel().map_err(dyn_err)?;
    }
    let commands_of = tracking.clone();
    let mut history: Vec<HistoryRow> = Vec::new();
    let mut commands: Vec<Command> = Vec::new();
    // Progress in thousandths of the simulated duration, at each logged sample.
    let pb = progress.bar(1000, "simulate");
    let mut sink = |s: &crate::dynamics::simulate::Sample| {
        if opts.duration_s > 0.0 {
            pb.set_position((1000.0 * (s.t_s / opts.duration_s).clamp(0.0, 1.0)) as u64);
        }
        on_sample(s);
        let cmd = commands_of.as_ref().map(|c| c.command(s.t_s));
        if let Some(c) = &cmd {
            log.write_command(c)?;
            commands.push(*c);
        }
        if keep_history {
            history.push(HistoryRow {
                t_s: s.t_s,
                altitude_m: s.eval.altitude_m,
                v_m_s: s.state.v_m_s,
                alpha_deg: s.eval.angles.alpha_rad.to_degrees(),
                q_deg_s: s.state.q_rad_s.to_degrees(),
                de_deg: 0.5 * (s.controls.de1_rad + s.controls.de2_rad).to_degrees(),
                phi: s.controls.phi,
                command: cmd,
            });
        }
        log.write(s)
    };
    let res = match (&tracking, pilot) {
        (Some(c), _) => flight.simulate_with(&x0, &mut c.clone(), opts, &mut sink),
        (None, Pilot::External(c)) => flight.simulate_with(&x0, c, opts, &mut sink),
        (None, Pilot::Builtin(control)) => flight.simulate_from(t, control, opts, &mut sink),
    }
    .map_err(pipeline_error)?;
    pb.finish();
    let summary = match tracking {
        Some(c) => res
            .summary(t)
            .with_tracking(c.report(&flight.vehicle, &res)),
        None => res.summary(t),
    };
    let mcap = log.finish().map_err(dyn_err)?.into_inner();
    Ok(LoggedRun {
        summary,
        run_status: res.status,
        mcap,
        history,
        commands,
    })
}

/// Simulates `flight` from the trim `t` with `control` ([`simulate_logged`]) and writes the
/// MCAP log to `out` (and the time histories to `plot`).
///
/// # Errors
/// As [`simulate_logged`], and a file that cannot be written.
#[allow(clippy::too_many_arguments)]
pub fn simulate_to_files(
    flight: &FlightModel,
    t: &TrimResult,
    control: Control,
    opts: &SimOptions,
    model_label: &str,
    out: &std::path::Path,
    plot: Option<&std::path::Path>,
    progress: &dyn Progress,
) -> Result<SimulationSummary> {
    let run = simulate_logged(
        flight,
        t,
        Pilot::Builtin(control),
        opts,
        model_label,
        plot.is_some(),
        progress,
        &mut |_| {},
    )?;
    if let Some(path) = plot {
        let title = format!(
            "ahv simulate: V0 {} m/s, H0 {} km, {} s ({})",
            t.speed_m_s,
            t.altitude_m / 1000.0,
            opts.duration_s,
            run.run_status.as_str()
        );
        super::write_file(path, history_svg(&run.history, &title)?.as_bytes())?;
    }
    super::write_file(out, &run.mcap)?;
    Ok(run.summary)
}

/// The dispersion plot of a Monte Carlo: altitude and speed of every run against time, and the
/// final altitude error against the C_L factor.
pub fn dispersion_svg(
    r: &crate::montecarlo::MonteCarloReport,
    histories: &[crate::montecarlo::History],
) -> anyhow::Result<String> {
    let runs = |f: &dyn Fn(&(f64, f64, f64)) -> f64| -> Vec<Series> {
        histories
            .iter()
            .map(|h| Series {
                label: String::new(),
                points: h.iter().map(|p| (p.0, f(p))).collect(),
                markers: false,
            })
            .collect()
    };
    let panels = vec![
        Panel {
            title: format!("altitude, {} dispersed runs", r.runs),
            x_label: "t [s]".into(),
            y_label: "H [m]".into(),
            series: runs(&|p| p.1),
        },
        Panel {
            title: "speed".into(),
            x_label: "t [s]".into(),
            y_label: "V [m/s]".into(),
            series: runs(&|p| p.2),
        },
        Panel {
            title: "final altitude error against the C_L factor".into(),
            x_label: "C_L factor [-]".into(),
            y_label: "H - H_ref at the end [m]".into(),
            series: vec![Series {
                label: "completed runs".into(),
                points: r
                    .cases
                    .iter()
                    .filter(|c| c.status.as_str() == "completed")
                    .map(|c| (c.c_lift_factor, c.altitude_error_m))
                    .collect(),
                markers: true,
            }],
        },
    ];
    panels_svg(
        &format!(
            "ahv simulate --monte-carlo {}: seed {}, sigma C_L {} C_D {} C_T {} C_m {}",
            r.runs, r.seed, r.sigma.c_lift, r.sigma.c_drag, r.sigma.c_thrust, r.sigma.c_pitch
        ),
        &panels,
        3,
        480,
        320,
    )
}
