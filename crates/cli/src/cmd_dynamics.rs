//! `ahv trim | corridor | linearize | simulate` (issue 6): the 6-DOF model of a model file.

use crate::cmd_model::fit_error;
use crate::util::{atomic_write, fmt_opt, input_error, parse_range, print_json, print_text};
use ahv::dynamics::corridor::{CorridorSummary, EngineOperability, corridor_point_with};
use ahv::dynamics::eom::Vehicle6Dof;
use ahv::dynamics::linearize::linearize;
use ahv::dynamics::simulate::{Gust, InputEvent, InputShape};
use ahv::dynamics::trim::{TrimOptions, TrimResult, trim};
use ahv::error::dynamics_error as dyn_err;
use ahv::fit::AnyModel;
use ahv::montecarlo::Dispersion;
use ahv::outputs::dynamics::{corridor_csv, corridor_svg, simulate_to_files};
use ahv::pipeline::{Control, FlightModel, FlightPoint, Step};
use ahv::request::dynamics::{
    self as request, CorridorLimits, DEFAULT_DT_S, DEFAULT_HEATING_MAX_W_M2, DEFAULT_Q_MAX_PA,
    DEFAULT_RAMP_S, DEFAULT_RATE_HZ, DEFAULT_SEED, DEFAULT_STEP_TIME_S, HeatingKind,
    SimulateRequest, VehicleRequest, table6_checks,
};
use ahv::request::{read_valid_config, thread_pool};
use anyhow::{Context, Result};
use clap::Args;
use serde_json::{Value, json};
use std::path::PathBuf;

/// Options shared by every dynamics command: the model file and the vehicle switches.
#[derive(Args, Clone)]
pub(crate) struct VehicleArgs {
    /// Model file of any format: `ahv-model/1` (from `ahv model paper` or `ahv fit`),
    /// `ahv-model/2` (one expression per coefficient, with its own atmosphere and planet; see
    /// docs/external-models.md) or `ahv-table/1` (from `ahv model table`).
    #[arg(long)]
    model: PathBuf,
    /// Replace the model's I_xz [kg*m^2] (the paper prints 430, which is not physical).
    #[arg(long = "ixz-kg-m2", allow_hyphen_values = true)]
    ixz_kg_m2: Option<f64>,
    /// Accept a non-physical inertia tensor (e.g. I_xz = 430) instead of rejecting it.
    #[arg(long)]
    allow_nonphysical_inertia: bool,
    /// Flip the sign of the model's side force C_Y (if it is positive to port).
    #[arg(long)]
    flip_side_force: bool,
    /// Heating model of Eq. 50's limit: power-law (the paper's dQ = 9.4369e-5 rho^0.5
    /// V^3.15, alias eq50), sutton-graves or fay-riddell (at --nose-radius-m), or vehicle: the
    /// vehicle's own stagnation heating, Fay-Riddell (cold wall 300 K) at the nose radius of
    /// the --heating-vehicle file.
    #[arg(long, default_value_t = HeatingKind::default().to_string())]
    heating: String,
    /// Nose radius [m] for --heating sutton-graves|fay-riddell (0.0001 to 10; default 0.1 m,
    /// `ahv::request::dynamics::DEFAULT_NOSE_RADIUS_M`); with --heating vehicle it replaces
    /// the vehicle's.
    #[arg(long = "nose-radius-m", allow_hyphen_values = true)]
    nose_radius_m: Option<f64>,
    /// The vehicle file (`[vehicle]`, its `nose_radius_m`) of --heating vehicle, or `default`
    /// for the default vehicle (0.3048 m).
    #[arg(
        long = "heating-vehicle",
        value_name = "FILE.toml|default",
        default_value = "default"
    )]
    heating_vehicle: String,
}

fn load(v: &VehicleArgs) -> Result<(AnyModel, Vehicle6Dof)> {
    let model = AnyModel::load(&v.model)
        .map_err(|e| fit_error(e).context(v.model.display().to_string()))?;
    let req = VehicleRequest {
        ixz_kg_m2: v.ixz_kg_m2,
        allow_nonphysical_inertia: v.allow_nonphysical_inertia,
        flip_side_force: v.flip_side_force,
        heating: v.heating.parse()?,
        nose_radius_m: v.nose_radius_m,
    };
    // The heating vehicle is read only for `--heating vehicle` (and only then is a bad file
    // an error).
    let vehicle_nose_radius_m = match req.heating {
        HeatingKind::Vehicle => {
            let file = (v.heating_vehicle != "default")
                .then(|| std::path::Path::new(v.heating_vehicle.as_str()));
            Some(read_valid_config(file)?.vehicle.nose_radius_m())
        }
        _ => None,
    };
    let opts = req.options(vehicle_nose_radius_m)?;
    let veh = Vehicle6Dof::from_model(&model, &opts)
        .map_err(|e| input_error(format!("{}: {e}", v.model.display())))?;
    Ok((model, veh))
}

#[derive(Args)]
#[command(
    after_help = "Level, wings-level cruise trim of a model file, all axes at once (Levenberg-Marquardt \
with bounds and multi-start). Prints status (trimmed, no_equilibrium, limit_alpha, limit_elevator, \
limit_throttle, not_converged, no_data for a table model's hole), alpha_deg, de_deg (de1 = de2), phi (throttle), mach, dynamic_pressure_pa, \
heating_w_m2, residual and other_equilibria. Limits: alpha -2..10 deg, elevons -20..20 deg, phi 0..1. \
A status is a result (exit code 0), not an error.\n\nExamples:\n  ahv model paper --out paper.json\n  \
ahv trim --model paper.json --speed-m-s 1788.2 --altitude-km 24.4 --json"
)]
pub(crate) struct TrimArgs {
    #[command(flatten)]
    vehicle: VehicleArgs,
    /// Speed [m/s].
    #[arg(long = "speed-m-s", allow_hyphen_values = true)]
    speed_m_s: f64,
    /// Geometric altitude [km] (US76, 0 to 86).
    #[arg(long = "altitude-km", allow_hyphen_values = true)]
    altitude_km: f64,
    /// Axes solved: full (6 unknowns, lateral too) or longitudinal (alpha, de, phi).
    #[arg(long, default_value = "full")]
    axes: String,
    /// Print one JSON object.
    #[arg(long)]
    json: bool,
}

fn trim_opts(axes: &str) -> Result<TrimOptions> {
    Ok(TrimOptions {
        axes: request::trim_axes(axes)?,
        ..TrimOptions::default()
    })
}

/// The JSON object of a serializable report (the library's struct, serialized by serde).
fn to_json<T: serde::Serialize>(report: &T) -> Result<Value> {
    serde_json::to_value(report).context("serializing the report")
}

pub(crate) fn run_trim(a: TrimArgs) -> Result<()> {
    let (model, veh) = load(&a.vehicle)?;
    let t = trim(
        &veh,
        &model,
        a.speed_m_s,
        a.altitude_km * 1000.0,
        &trim_opts(&a.axes)?,
    )
    .map_err(dyn_err)?;
    crate::util::warn(&t.outside_validity);
    if a.json {
        print_json(&to_json(&t.report())?)
    } else {
        let r = t.root;
        print_text(&format!(
            "status {}\nalpha {} deg, de {} deg, phi {}\nMach {}, q {} Pa, heating {} W/m2, residual {}{}",
            t.status.as_str(),
            fmt_opt(r.map(|x| x.alpha_rad.to_degrees())),
            fmt_opt(r.map(|x| x.de_rad.to_degrees())),
            fmt_opt(r.map(|x| x.phi)),
            t.mach,
            t.dynamic_pressure_pa,
            t.heating_w_m2,
            fmt_opt(t.residual),
            if t.other_equilibria {
                "\nanother equilibrium lies within the limits (higher phi)"
            } else {
                ""
            }
        ))
    }
}

/// Arguments of `ahv corridor`.
#[derive(Args)]
#[command(
    after_help = "Flight corridor (paper section 5.2, Eqs. 44-50) over a speed x altitude grid: at each \
point the level trim, then the elevon (Eqs. 44-45), throttle (46) and alpha (47) limits, the Mach range of \
the model (48), q <= 9e4 Pa (49) and heating <= 7.9e5 W/m2 (50; --heating picks the rate: the paper's \
power law by default, or `vehicle`, the vehicle's own Fay-Riddell stagnation heating at the nose_radius_m \
of --heating-vehicle). One CSV row per grid point (speed \
outermost). --plot draws Fig. 7 with one boundary line per constraint. --check V,H (repeatable) or \
--check paper (Table 6 points) reports points inside or outside.\n\nExamples:\n  ahv corridor --model \
paper.json --speed-m-s 1400:2200:20 --altitude-km 20:32:0.25 --out corridor.csv --plot corridor.svg \
--check paper --json\n  ahv corridor --model paper.json --out corridor.csv --heating vehicle --heating-vehicle \
vehicle.toml --heating-max-w-m2 5e5"
)]
pub(crate) struct CorridorArgs {
    #[command(flatten)]
    vehicle: VehicleArgs,
    /// Speed axis [m/s]: START:STOP:STEP, a value, or a comma list.
    #[arg(long = "speed-m-s", default_value = "1400:2200:50")]
    speed_m_s: String,
    /// Altitude axis [km]: START:STOP:STEP, a value, or a comma list.
    #[arg(long = "altitude-km", default_value = "20:32:0.5")]
    altitude_km: String,
    /// Output CSV.
    #[arg(long)]
    out: PathBuf,
    /// Also write an SVG like the paper's Fig. 7.
    #[arg(long)]
    plot: Option<PathBuf>,
    /// Points to check: `paper` (Table 6) or `V,H` (m/s, km); repeatable.
    #[arg(long, allow_hyphen_values = true)]
    check: Vec<String>,
    /// Also require the scramjet to run at each trim (Eq. 48's V_min / V_max from the engine:
    /// started, not choked, ignited, inside its range), with the engine of this vehicle file
    /// (`[vehicle]` + `[engine]`), or `default` for the default vehicle. Use it for a model
    /// fitted from that vehicle; without it Eq. 48 is the model's Mach range only (as for the
    /// paper's published model). Adds the column `engine_operable`.
    #[arg(long = "engine", value_name = "FILE.toml|default")]
    engine: Option<String>,
    /// Maximum dynamic pressure [Pa] (Eq. 49).
    #[arg(long = "q-max-pa", default_value_t = DEFAULT_Q_MAX_PA, allow_hyphen_values = true)]
    q_max_pa: f64,
    /// Maximum heating [W/m^2] (Eq. 50).
    #[arg(long = "heating-max-w-m2", default_value_t = DEFAULT_HEATING_MAX_W_M2, allow_hyphen_values = true)]
    heating_max_w_m2: f64,
    /// Worker threads (default: all cores); output is identical for any value.
    #[arg(long)]
    threads: Option<usize>,
    /// Print one JSON object (`checks`: speed_m_s, altitude_km, inside, violated; grid counts).
    #[arg(long)]
    json: bool,
}

fn parse_checks(list: &[String]) -> Result<Vec<(f64, f64)>> {
    let mut out = Vec::new();
    for c in list {
        if c.trim() == "paper" {
            out.extend(table6_checks());
            continue;
        }
        let parts: Vec<&str> = c.split(',').collect();
        let num = |s: &str| s.trim().parse::<f64>().ok().filter(|v| v.is_finite());
        match (
            parts.len(),
            parts.first().and_then(|s| num(s)),
            parts.get(1).and_then(|s| num(s)),
        ) {
            (2, Some(v), Some(h)) => out.push((v, h)),
            _ => {
                return Err(input_error(format!(
                    "--check {c:?}: expected `paper` or `V,H` (m/s, km)"
                )));
            }
        }
    }
    Ok(out)
}

pub(crate) fn run_corridor(a: CorridorArgs) -> Result<()> {
    let (model, veh) = load(&a.vehicle)?;
    let speeds = parse_range("speed-m-s", &a.speed_m_s)?;
    let alts_km = parse_range("altitude-km", &a.altitude_km)?;
    let alts: Vec<f64> = alts_km.iter().map(|h| h * 1000.0).collect();
    let checks = parse_checks(&a.check)?;
    let opts = CorridorLimits {
        q_max_pa: a.q_max_pa,
        heating_max_w_m2: a.heating_max_w_m2,
    }
    .options()?;
    let engine = match a.engine.as_deref() {
        None => None,
        Some(e) => Some(ahv::operability::ScramjetOperability(
            crate::cmd_engine::load_engine_file((e != "default").then(|| std::path::Path::new(e)))?,
        )),
    };
    let engine_dyn = engine.as_ref().map(|e| e as &dyn EngineOperability);
    // The check points first: a bad one is an error before the grid runs or a file is written.
    let mut check_cells = Vec::new();
    for &(v, h) in &checks {
        check_cells.push(
            corridor_point_with(&veh, &model, v, h * 1000.0, &opts, engine_dyn).map_err(dyn_err)?,
        );
    }
    let pool = thread_pool(a.threads)?;
    let pb = crate::util::progress_bar(speeds.len() as u64, "corridor");
    let cells = pool
        .install(|| {
            ahv::dynamics::corridor::corridor_with_progress(
                &veh,
                &model,
                &speeds,
                &alts,
                &opts,
                engine_dyn,
                &|n| pb.inc(n as u64),
            )
        })
        .map_err(dyn_err)?;
    pb.finish_and_clear();
    atomic_write(&a.out, corridor_csv(&cells).as_bytes())?;
    if let Some(p) = &a.plot {
        let svg = corridor_svg(&veh, &model, &cells, &speeds, &alts, &check_cells, &opts)?;
        atomic_write(p, svg.as_bytes())?;
    }
    let summary = CorridorSummary::new(&cells, &check_cells);
    crate::util::warn(&summary.warnings);
    if a.json {
        let mut v = to_json(&summary)?;
        if let Value::Object(m) = &mut v {
            m.insert("out".into(), json!(a.out.display().to_string()));
        }
        print_json(&v)
    } else {
        let mut text = format!(
            "{} grid points, {} inside; wrote {}",
            summary.cells,
            summary.inside,
            a.out.display()
        );
        for c in &check_cells {
            text.push_str(&format!(
                "\n({} m/s, {} km): {}{}",
                c.speed_m_s,
                c.altitude_m / 1000.0,
                if c.inside { "inside" } else { "outside" },
                if c.inside {
                    String::new()
                } else {
                    format!(" (violated: {})", c.violated().join(", "))
                }
            ));
        }
        print_text(&text)
    }
}

/// Arguments of `ahv linearize`.
#[derive(Args)]
#[command(
    after_help = "Linearize the 6-DOF model about the level trim by central differences: A (12x12), \
B (12x4), eigenvalues (faer) and named modes (short_period, phugoid, height, dutch_roll, roll, spiral, \
neutral). States: v_m_s, mu_rad, chi_rad, radius_m, longitude_rad, latitude_rad, p_rad_s, q_rad_s, r_rad_s, \
phi_rad, theta_rad, psi_rad; inputs: de1_rad, de2_rad, dr_rad, phi.\n\nExample:\n  ahv linearize --model \
paper.json --speed-m-s 1788.2 --altitude-km 24.4 --json"
)]
pub(crate) struct LinearizeArgs {
    #[command(flatten)]
    vehicle: VehicleArgs,
    /// Speed [m/s].
    #[arg(long = "speed-m-s", allow_hyphen_values = true)]
    speed_m_s: f64,
    /// Geometric altitude [km].
    #[arg(long = "altitude-km", allow_hyphen_values = true)]
    altitude_km: f64,
    /// Print one JSON object (`states`, `inputs`, `a`, `b`, `eigenvalues`, `modes`, `trim`).
    #[arg(long)]
    json: bool,
}

/// The level trim a command starts from (the pipeline's check: no equilibrium is exit 1).
fn trimmed(flight: &FlightModel, v: f64, h_km: f64, step: Step) -> Result<TrimResult> {
    let point = FlightPoint {
        speed_m_s: v,
        altitude_km: h_km,
    };
    flight
        .start(point, step)
        .map_err(crate::util::pipeline_error)
}
pub(crate) fn run_linearize(a: LinearizeArgs) -> Result<()> {
    let (model, vehicle) = load(&a.vehicle)?;
    let flight = FlightModel {
        model,
        vehicle,
        engine: None,
    };
    let t = trimmed(&flight, a.speed_m_s, a.altitude_km, Step::Linearization)?;
    let (x0, u0) = (t.state.unwrap_or_default(), t.controls.unwrap_or_default());
    let lin = linearize(&flight.vehicle, &flight.model, &x0, &u0).map_err(dyn_err)?;
    crate::util::warn(&t.outside_validity);
    if a.json {
        print_json(&to_json(&lin.report(&t))?)
    } else {
        let mut s = format!(
            "trim {} at {} m/s, {} km\neigenvalues (mode: re, im):",
            t.status.as_str(),
            a.speed_m_s,
            a.altitude_km
        );
        for m in &lin.modes {
            s.push_str(&format!("\n  {:<14} {:+.6e} {:+.6e}", m.name, m.re, m.im));
        }
        print_text(&s)
    }
}

/// Arguments of `ahv simulate`.
#[derive(Args)]
#[command(
    after_help = "Simulate the 6-DOF model (Eqs. 18-32) from the level trim with fixed-step RK4 and \
write an MCAP log for Foxglove: /ahv/state (JSON, schema ahv.State), /tf (foxglove.FrameTransform), \
/location (foxglove.LocationFix). The airframe is statically unstable (short period ~ +5.5 1/s): with \
--controller none it diverges within seconds and the log ends where the run stopped (status \
left_model_range). --controller lqr (default) closes the loop with an LQR designed on the linearization. \
Input schedules: --step CH:START_S:DURATION_S:AMPLITUDE, --doublet CH:START_S:DURATION_S:AMPLITUDE with \
CH one of de, da, de1, de2, dr (amplitude in deg) or phi; a --step with a duration is a control pulse. \
--gust START_S:DURATION_S:AMPLITUDE_M_S adds a vertical 1-cosine gust (the model sees alpha + w/V).\n\nScenarios: --altitude-step-m DH and/or \
--speed-step-m-s DV at --step-time-s T command the level cruise at (V + DV, H + DH). The built-in LQR \
tracks it by reference feedforward: the commanded point is trimmed too, and the controller follows a \
1-cosine blend (--ramp-s, default 20 s) from the start trim to the commanded one, u = u_ref - K (x - x_ref), \
K designed at the start (no integrator: the end point is an equilibrium of the model, so there is no \
steady-state error on the model itself). The command (commanded and ramped reference altitude and speed) \
is logged on /ahv/command (schema ahv.Command). A commanded point that does not trim is an error (exit 2).\n\n\
Examples:\n  ahv simulate --model paper.json \
--speed-m-s 1788.2 --altitude-km 24.4 --duration-s 60 --out flight.mcap\n  ahv simulate --model paper.json \
--speed-m-s 1788.2 --altitude-km 24.4 --duration-s 20 --doublet de:1:1:0.5 --out doublet.mcap --json\n  \
ahv simulate --model paper.json --speed-m-s 1788.2 --altitude-km 24.4 --duration-s 80 --altitude-step-m 200 \
--step-time-s 5 --out climb.mcap --plot climb.svg"
)]
pub(crate) struct SimulateArgs {
    #[command(flatten)]
    vehicle: VehicleArgs,
    /// Speed [m/s].
    #[arg(long = "speed-m-s", allow_hyphen_values = true)]
    speed_m_s: f64,
    /// Geometric altitude [km].
    #[arg(long = "altitude-km", allow_hyphen_values = true)]
    altitude_km: f64,
    /// Duration [s].
    #[arg(
        long = "duration-s",
        default_value_t = 10.0,
        allow_hyphen_values = true
    )]
    duration_s: f64,
    /// Output MCAP file (written atomically).
    #[arg(long)]
    out: PathBuf,
    /// Controller: lqr (built in) or none (open loop at the trim controls).
    #[arg(long, default_value = "lqr")]
    controller: String,
    /// Log rate [Hz].
    #[arg(long = "rate-hz", default_value_t = DEFAULT_RATE_HZ, allow_hyphen_values = true)]
    rate_hz: f64,
    /// Integration step [s].
    #[arg(long = "dt-s", default_value_t = DEFAULT_DT_S, allow_hyphen_values = true)]
    dt_s: f64,
    /// A step input CH:START_S:DURATION_S:AMPLITUDE (repeatable; duration 0 = held).
    #[arg(long, allow_hyphen_values = true)]
    step: Vec<String>,
    /// A doublet CH:START_S:DURATION_S:AMPLITUDE (repeatable).
    #[arg(long, allow_hyphen_values = true)]
    doublet: Vec<String>,
    /// A vertical 1-cosine gust START_S:DURATION_S:AMPLITUDE_M_S (repeatable; upward
    /// positive): w(t) = (A/2)(1 - cos(2 pi (t - START)/DURATION)), seen by the model as
    /// alpha + w/V.
    #[arg(long, allow_hyphen_values = true)]
    gust: Vec<String>,
    /// Commanded altitude step [m] (scenario; needs --controller lqr).
    #[arg(long = "altitude-step-m", allow_hyphen_values = true)]
    altitude_step_m: Option<f64>,
    /// Commanded speed step [m/s] (scenario; needs --controller lqr).
    #[arg(long = "speed-step-m-s", allow_hyphen_values = true)]
    speed_step_m_s: Option<f64>,
    /// Time of the commanded step [s].
    #[arg(long = "step-time-s", default_value_t = DEFAULT_STEP_TIME_S, allow_hyphen_values = true)]
    step_time_s: f64,
    /// Duration of the 1-cosine ramp of the reference after the step [s] (0: a sharp step).
    #[arg(long = "ramp-s", default_value_t = DEFAULT_RAMP_S, allow_hyphen_values = true)]
    ramp_s: f64,
    /// Also write time histories (altitude, speed, α, pitch rate, elevator, δT) as SVG.
    #[arg(long, value_name = "FILE.svg")]
    plot: Option<PathBuf>,
    /// Stop when the dynamic pressure exceeds this [Pa] (status limit_exceeded; the paper's
    /// Eq. 49 by default: raise it for another vehicle, e.g. 2e5 for Wang & Stengel's Mach 15
    /// cruise at 1.3e5 Pa).
    #[arg(long = "q-max-pa", default_value_t = DEFAULT_Q_MAX_PA, allow_hyphen_values = true)]
    q_max_pa: f64,
    /// Stop when the heating rate exceeds this [W/m^2] (the paper's Eq. 50 by default).
    #[arg(long = "heating-max-w-m2", default_value_t = DEFAULT_HEATING_MAX_W_M2, allow_hyphen_values = true)]
    heating_max_w_m2: f64,
    /// Also fly N dispersed copies of the model (seeded Monte Carlo over C_L, C_D, C_T, C_m)
    /// with the controller designed on the nominal one; --json adds `monte_carlo`.
    #[arg(long = "monte-carlo", value_name = "N")]
    monte_carlo: Option<usize>,
    /// Seed of the Monte Carlo draws (same seed, same runs, any thread count).
    #[arg(long, default_value_t = DEFAULT_SEED)]
    seed: u64,
    /// One-sigma relative dispersion of C_L.
    #[arg(long = "sigma-lift", default_value_t = Dispersion::DEFAULT.c_lift, allow_hyphen_values = true)]
    sigma_lift: f64,
    /// One-sigma relative dispersion of C_D.
    #[arg(long = "sigma-drag", default_value_t = Dispersion::DEFAULT.c_drag, allow_hyphen_values = true)]
    sigma_drag: f64,
    /// One-sigma relative dispersion of C_T.
    #[arg(long = "sigma-thrust", default_value_t = Dispersion::DEFAULT.c_thrust, allow_hyphen_values = true)]
    sigma_thrust: f64,
    /// One-sigma absolute dispersion of C_m.
    #[arg(long = "sigma-pitch", default_value_t = Dispersion::DEFAULT.c_pitch, allow_hyphen_values = true)]
    sigma_pitch: f64,
    /// The Monte Carlo's dispersion plot (altitude and speed of every run, final altitude
    /// error against the C_L factor) as SVG.
    #[arg(long = "dispersion-plot", value_name = "FILE.svg")]
    dispersion_plot: Option<PathBuf>,
    /// Worker threads of the Monte Carlo (default: all cores); output is identical for any value.
    #[arg(long)]
    threads: Option<usize>,
    /// Print one JSON object (status, end time, deviations, samples).
    #[arg(long)]
    json: bool,
}

/// `START_S:DURATION_S:AMPLITUDE_M_S`.
fn parse_gust(text: &str) -> Result<Gust> {
    let n: Option<Vec<f64>> = text
        .split(':')
        .map(|s| s.trim().parse::<f64>().ok())
        .collect();
    match n.as_deref() {
        Some(&[start_s, duration_s, amplitude_m_s]) => {
            Ok(request::gust(start_s, duration_s, amplitude_m_s)?)
        }
        _ => Err(input_error(format!(
            "--gust {text:?}: expected START_S:DURATION_S:AMPLITUDE_M_S (start >= 0 s, duration > 0 s, amplitude in m/s, upward positive)"
        ))),
    }
}

/// `CH:START_S:DURATION_S:AMPLITUDE`.
fn parse_input(text: &str, shape: InputShape) -> Result<InputEvent> {
    let p: Vec<&str> = text.split(':').collect();
    let n: Option<Vec<f64>> = p
        .iter()
        .skip(1)
        .map(|s| s.trim().parse::<f64>().ok())
        .collect();
    match n.as_deref() {
        Some(&[start_s, duration_s, amplitude]) if p.len() == 4 => Ok(request::input_event(
            p[0].trim(),
            shape,
            start_s,
            duration_s,
            amplitude,
        )?),
        _ => Err(input_error(format!(
            "input {text:?}: expected CH:START_S:DURATION_S:AMPLITUDE with CH de, da, de1, de2, dr or phi"
        ))),
    }
}

pub(crate) fn run_simulate(a: SimulateArgs) -> Result<()> {
    let (model, veh) = load(&a.vehicle)?;
    let mut req = SimulateRequest {
        duration_s: a.duration_s,
        dt_s: a.dt_s,
        rate_hz: a.rate_hz,
        controller: a.controller.parse()?,
        inputs: Vec::new(),
        gusts: Vec::new(),
        altitude_step_m: a.altitude_step_m,
        speed_step_m_s: a.speed_step_m_s,
        step_time_s: a.step_time_s,
        ramp_s: a.ramp_s,
        q_max_pa: a.q_max_pa,
        heating_max_w_m2: a.heating_max_w_m2,
        monte_carlo: a.monte_carlo,
        seed: a.seed,
        sigma: Dispersion {
            c_lift: a.sigma_lift,
            c_drag: a.sigma_drag,
            c_thrust: a.sigma_thrust,
            c_pitch: a.sigma_pitch,
        },
    };
    for s in &a.step {
        req.inputs.push(parse_input(s, InputShape::Step)?);
    }
    for s in &a.doublet {
        req.inputs.push(parse_input(s, InputShape::Doublet)?);
    }
    for g in &a.gust {
        req.gusts.push(parse_gust(g)?);
    }
    // Every option is checked before a file is opened: a failed run leaves none.
    req.validate()?;
    let flight = FlightModel {
        model,
        vehicle: veh,
        engine: None,
    };
    let t = trimmed(&flight, a.speed_m_s, a.altitude_km, Step::Simulation)?;
    let opts = req.sim_options();
    let control = req.control()?.unwrap_or(Control::Lqr);
    // The Monte Carlo runs first: when it fails, no log of the nominal run is left either.
    let mc = match req.monte_carlo_options()? {
        None => None,
        Some(mc_opts) => {
            let pool = thread_pool(a.threads)?;
            let keep = a.dispersion_plot.is_some();
            Some(
                pool.install(|| ahv::montecarlo::monte_carlo(&flight, &t, &mc_opts, keep))
                    .map_err(crate::util::pipeline_error)?,
            )
        }
    };
    let res = simulate_to_files(
        &flight,
        &t,
        control,
        &opts,
        &a.vehicle.model.display().to_string(),
        &a.out,
        a.plot.as_deref(),
        &crate::util::CliProgress,
    )?;
    if let (Some((report, histories)), Some(p)) = (&mc, &a.dispersion_plot) {
        atomic_write(
            p,
            ahv::outputs::dynamics::dispersion_svg(report, histories)?.as_bytes(),
        )
        .with_context(|| format!("writing {}", p.display()))?;
    }
    let mc = mc.map(|(report, _)| report);
    crate::util::warn(&res.warnings);
    if a.json {
        let mut v = to_json(&res)?;
        if let Value::Object(m) = &mut v {
            m.insert("out".into(), json!(a.out.display().to_string()));
            if let Some(r) = &mc {
                m.insert("monte_carlo".into(), to_json(r)?);
            }
        }
        print_json(&v)
    } else {
        print_text(
            &(format!(
                "{} at t = {} s ({} samples); max |dH| {} m, max |dV| {} m/s; wrote {}{}",
                res.status.as_str(),
                res.t_end_s,
                res.samples,
                res.max_altitude_deviation_m,
                res.max_speed_deviation_m_s,
                a.out.display(),
                res.detail.map(|d| format!(" ({d})")).unwrap_or_default()
            ) + &res
                .tracking
                .map(|r| {
                    format!(
                        "\ncommand at the end: H {} m, V {} m/s; error H {} m, V {} m/s",
                        r.command.altitude_cmd_m,
                        r.command.speed_cmd_m_s,
                        r.altitude_error_m,
                        r.speed_error_m_s
                    )
                })
                .unwrap_or_default()),
        )
    }
}
