//! `ahv engine point | sweep | plot` (issue 4): the scramjet model of `ahv-scramjet`.

use crate::util::{
    atomic_write, input_error, parse_range, print_json, print_text, progress_bar, thread_pool,
};
use ahv::scramjet::{Engine, EngineInputs};
use anyhow::Result;
use clap::{Args, Subcommand};
use std::path::PathBuf;

/// `ahv engine` subcommands.
#[derive(Subcommand)]
pub(crate) enum EngineCommand {
    /// One operating point with its station list.
    ///
    /// The chain: forebody ramps (oblique shocks) as the inlet, cowl-lip capture, isolator,
    /// quasi-1-D combustor (Rayleigh by default), internal nozzle to the cowl end, afterbody as
    /// the external nozzle (Prandtl-Meyer by default). Prints the status (`ok`, `choked`,
    /// `unstarted`, `no_ignition`, `out_of_range`), the `mode` of a running engine (`scram`,
    /// `ram`), the `unstart_reason` of an unstarted one, the stations `freestream`, `ramp1`,
    /// `ramp2`, `combustor_inlet`, `combustor_exit`, `nozzle_exit`, `afterbody` (each with
    /// `mach`, `p_pa`, `t_k`, ...), mass flows, thrusts, Isp and the coefficient parts of
    /// Eqs. 8-13.
    ///
    /// Dual mode: with `combustor = "dual_mode"` in the `[engine]` section the isolator (station
    /// `isolator_inlet`, then `combustor_inlet` at its exit) is followed by a diverging burner
    /// (`burner_area_ratio`, default 2) with thermally perfect H2-air. When the supersonic burner
    /// would choke, a shock train in the isolator raises the pressure (`isolator_pressure_ratio`
    /// p3/p2) and the burner runs subsonic to a thermal throat at its exit: `mode` = `ram`. When
    /// that back-pressure exceeds the isolator's normal-shock limit the engine is `unstarted`
    /// (`unstart_reason` = `shock_train_exceeds_isolator`). `isolator_limit_pressure_ratio` is
    /// that limit and `unstart_margin` = (limit - p3/p2)/(limit - 1) the unused fraction of it:
    /// 1 in scram mode, 0 at the limit, negative when unstarted by the shock train.
    ///
    /// Example: ahv engine point --mach 6 --alpha 0 --altitude-km 30 --phi 0.3 --json
    Point(PointArgs),
    /// A tensor-grid sweep into CSV (the engine table for the fits of Eqs. 8-13).
    ///
    /// Rows are nested mach, alpha, beta, altitude, phi (mach outermost); the header starts with
    /// mach,alpha_deg,beta_deg,altitude_km,phi,c_thrust_c,c_thrust_n,c_lift_e,c_drag_e,c_pitch_e,
    /// fuel_flow_kg_s,status and continues with thrust_uninstalled_n, thrust_afterbody_n,
    /// thrust_n, isp_s, air_mass_flow_kg_s, dynamic_pressure_pa, phi_choke, mode (`scram`/`ram`
    /// on `ok` rows, empty otherwise). Values that a status
    /// leaves undefined are empty cells; fit only the rows with status `ok`. Output is identical
    /// for any --threads.
    ///
    /// Example: ahv engine sweep --mach 5:7:0.5 --alpha -2:10:2 --altitude-km 25:35:5 --phi 0:1:0.1 --out engine.csv
    Sweep(SweepArgs),
    /// SVG like the paper's Fig. 6: thrust, fuel flow and Isp against δT at Mach 5, 6, 7.
    ///
    /// Points that choke are left out of the curves.
    ///
    /// Example: ahv engine plot --out fig6.svg
    Plot(PlotArgs),
}

/// Options shared by every engine subcommand.
#[derive(Args)]
pub(crate) struct ConfigArg {
    /// Vehicle TOML; its `[engine]` section configures the model (see `ahv config default`).
    /// Without it: the paper's vehicle with hydrogen fuel, Rayleigh combustor, Prandtl-Meyer afterbody.
    #[arg(long, value_name = "FILE.toml")]
    config: Option<PathBuf>,
}

/// Arguments of `ahv engine point`.
#[derive(Args)]
pub(crate) struct PointArgs {
    /// Free-stream Mach number (the engine sees Mach·cos(beta)).
    #[arg(long)]
    mach: f64,
    /// Angle of attack [deg].
    #[arg(long, default_value_t = 0.0, allow_hyphen_values = true)]
    alpha: f64,
    /// Sideslip [deg].
    #[arg(long, default_value_t = 0.0, allow_hyphen_values = true)]
    beta: f64,
    /// Geometric altitude [km] (US76, 0 to 86).
    #[arg(long = "altitude-km", allow_hyphen_values = true)]
    altitude_km: f64,
    /// Fuel equivalence ratio δT (0 = engine off).
    #[arg(long, allow_hyphen_values = true)]
    phi: f64,
    /// Print one JSON object instead of text.
    #[arg(long)]
    json: bool,
    #[command(flatten)]
    config: ConfigArg,
}

/// Arguments of `ahv engine sweep`.
#[derive(Args)]
pub(crate) struct SweepArgs {
    /// Mach axis: START:STOP:STEP, a value, or a comma list (Table 3: 5:7:0.25).
    #[arg(long, allow_hyphen_values = true)]
    mach: Option<String>,
    /// Angle-of-attack axis [deg] (Table 3: -2:10:1).
    #[arg(long, allow_hyphen_values = true)]
    alpha: Option<String>,
    /// Sideslip axis [deg] (Table 3: -6:6:1, preset -6:6:2; default 0).
    #[arg(long, allow_hyphen_values = true)]
    beta: Option<String>,
    /// Altitude axis [km] (Table 3: 25-35; preset 20:36:2, which covers Table 6 and Fig. 7).
    #[arg(long = "altitude-km", allow_hyphen_values = true)]
    altitude_km: Option<String>,
    /// Equivalence-ratio axis (assumed 0:1:0.1; the paper prints no δT range).
    #[arg(long, allow_hyphen_values = true)]
    phi: Option<String>,
    /// `paper`: the engine grid of `ahv reproduce` (`EngineGrid::paper`, one definition): Table
    /// 3's Mach and α axes, β -6:6:2 (the engine is even in β), δT 0:1:0.1, and 20:36:2 km
    /// (Table 3 prints 25-35 km, but Table 6's points lie at 24.4 km and Fig. 7 spans
    /// 18-36 km): 9 x 13 x 7 x 9 x 11 = 81 081 rows; explicit axes override it.
    #[arg(long)]
    preset: Option<String>,
    /// Output CSV (written atomically).
    #[arg(long)]
    out: PathBuf,
    /// Worker threads (default: all cores); the output is identical for any value.
    #[arg(long)]
    threads: Option<usize>,
    #[command(flatten)]
    config: ConfigArg,
}

/// Arguments of `ahv engine plot`.
#[derive(Args)]
pub(crate) struct PlotArgs {
    /// Output SVG (written atomically).
    #[arg(long)]
    out: PathBuf,
    /// Mach numbers of the curves.
    #[arg(long, default_value = "5,6,7")]
    mach: String,
    /// Altitude [km].
    #[arg(long = "altitude-km", default_value_t = 30.0)]
    altitude_km: f64,
    /// Angle of attack [deg].
    #[arg(long, default_value_t = 0.0, allow_hyphen_values = true)]
    alpha: f64,
    /// δT axis.
    #[arg(long, default_value = "0:1:0.02")]
    phi: String,
    #[command(flatten)]
    config: ConfigArg,
}

/// The engine of the vehicle file (its `[vehicle]` geometry and `[engine]` section), or of the
/// default vehicle.
fn load_engine(cfg: &ConfigArg) -> Result<Engine> {
    load_engine_file(cfg.config.as_deref())
}

/// The engine of a vehicle file, or of the default vehicle for `None`.
pub(crate) fn load_engine_file(path: Option<&std::path::Path>) -> Result<Engine> {
    let valid = ahv::request::read_valid_config(path)?;
    valid.engine.ok_or_else(|| {
        input_error(format!(
            "{}: this vehicle has no engine (a vehicle from [[vehicle.components]], such as the \
             winged-cone preset, is aero only); use `ahv aero` for it",
            path.map_or_else(
                || "default configuration".to_string(),
                |p| p.display().to_string()
            )
        ))
    })
}

fn point(a: PointArgs) -> Result<()> {
    let engine = load_engine(&a.config)?;
    let inputs = EngineInputs {
        mach: a.mach,
        alpha_deg: a.alpha,
        beta_deg: a.beta,
        altitude_km: a.altitude_km,
        phi: a.phi,
    };
    let report = engine
        .point_report(&inputs)
        .map_err(|e| input_error(e.to_string()))?;
    if a.json {
        return print_json(&serde_json::to_value(&report)?);
    }
    let p = &report.point;
    let mut t = format!(
        "engine point: mach {} alpha {} deg beta {} deg altitude {} km phi {}\nstatus: {}\n\n{:<16} {:>9} {:>12} {:>9} {:>10}\n",
        a.mach,
        a.alpha,
        a.beta,
        a.altitude_km,
        a.phi,
        p.status.as_str(),
        "station",
        "mach",
        "p_pa",
        "t_k",
        "mdot_kg_s"
    );
    if let Some(m) = p.mode {
        t = t.replacen("\n\n", &format!("\nmode: {}\n\n", m.as_str()), 1);
    }
    if let Some(r) = p.unstart_reason {
        t = t.replacen("\n\n", &format!("\nunstart_reason: {}\n\n", r.as_str()), 1);
    }
    for s in &p.stations {
        t += &format!(
            "{:<16} {:>9.4} {:>12.1} {:>9.2} {:>10.4}\n",
            s.name, s.mach, s.p_pa, s.t_k, s.mass_flow_kg_s
        );
    }
    let row = |name: &str, v: Option<f64>| {
        format!(
            "{name:<24} {}\n",
            v.map_or("-".to_string(), |x| format!("{x:.6}"))
        )
    };
    t += "\n";
    t += &row("air_mass_flow_kg_s", p.air_mass_flow_kg_s);
    t += &row("fuel_flow_kg_s", p.fuel_flow_kg_s);
    t += &row("phi_choke", p.phi_choke);
    t += &row("isolator_pressure_ratio", p.isolator_pressure_ratio);
    t += &row(
        "isolator_limit_pressure_ratio",
        p.isolator_limit_pressure_ratio,
    );
    t += &row("unstart_margin", p.unstart_margin);
    t += &row("thrust_uninstalled_n", p.thrust_uninstalled_n);
    t += &row("thrust_afterbody_n", p.thrust_afterbody_n);
    t += &row("thrust_n", p.thrust_n);
    t += &row("isp_s", p.isp_s);
    t += &row("c_thrust_c", p.c_thrust_c);
    t += &row("c_thrust_n", p.c_thrust_n);
    t += &row("c_lift_e", p.c_lift_e);
    t += &row("c_drag_e", p.c_drag_e);
    t += &row("c_pitch_e", p.c_pitch_e);
    print_text(&t)
}

/// The `--preset paper` axes: [`ahv::pipeline::EngineGrid::paper`] (a unit test checks they
/// are the same grid).
const PAPER_AXES: [&str; 5] = ["5:7:0.25", "-2:10:1", "-6:6:2", "20:36:2", "0:1:0.1"];

fn sweep(a: SweepArgs) -> Result<()> {
    let paper = crate::util::paper_preset(a.preset.as_deref())?;
    let axis = |name: &str, given: &Option<String>, preset: &str, default: Option<&str>| {
        crate::util::sweep_axis(name, given, paper, preset, default)
    };
    let mach = axis("mach", &a.mach, PAPER_AXES[0], None)?;
    let alpha = axis("alpha", &a.alpha, PAPER_AXES[1], Some("0"))?;
    let beta = axis("beta", &a.beta, PAPER_AXES[2], Some("0"))?;
    let alt = axis("altitude-km", &a.altitude_km, PAPER_AXES[3], None)?;
    let phi = axis("phi", &a.phi, PAPER_AXES[4], None)?;
    let engine = load_engine(&a.config)?;
    let grid = ahv::pipeline::EngineGrid {
        mach,
        alpha_deg: alpha,
        beta_deg: beta,
        altitude_km: alt,
        phi,
    };
    let pool = thread_pool(a.threads)?;
    let pb = progress_bar(grid.rows() as u64, "engine");
    let db = pool
        .install(|| {
            ahv::pipeline::engine_database(&engine, &grid, &|done| pb.set_position(done as u64))
        })
        .map_err(crate::util::pipeline_error)?;
    pb.finish_and_clear();
    atomic_write(&a.out, &db.to_csv())
}

fn plot(a: PlotArgs) -> Result<()> {
    let engine = load_engine(&a.config)?;
    let machs = parse_range("mach", &a.mach)?;
    let phis = parse_range("phi", &a.phi)?;
    let svg = ahv::outputs::engine::fig6_svg(&engine, &machs, &phis, a.alpha, a.altitude_km)?;
    atomic_write(&a.out, svg.as_bytes())
}

pub(crate) fn run(cmd: EngineCommand) -> Result<()> {
    match cmd {
        EngineCommand::Point(a) => point(a),
        EngineCommand::Sweep(a) => sweep(a),
        EngineCommand::Plot(a) => plot(a),
    }
}

#[cfg(test)]
mod preset_tests {
    #[test]
    fn paper_preset_is_the_pipelines_paper_grid() {
        let g = ahv::pipeline::EngineGrid::paper();
        for ((name, text), want) in ahv::pipeline::ENGINE_AXES
            .iter()
            .zip(super::PAPER_AXES)
            .zip(g.axes())
        {
            let got = crate::util::parse_range(name, text).unwrap();
            assert_eq!(got.len(), want.len(), "{name}");
            for (a, b) in got.iter().zip(want) {
                assert!((a - b).abs() < 1e-12, "{name}: {a} vs {b}");
            }
        }
    }
}
