//! `ahv aero point | sweep | plot` (issue 3): panel-method aerodynamics of the vehicle or of a
//! user STL mesh.

use crate::util::{
    atomic_write, input_error, parse_range, print_json, print_text, progress_bar, thread_pool,
};
use ahv::aero::sweep::{PointInputs, SweepAxes};
use ahv::aero::viscous::ViscousConfig;
use ahv::outputs::aero::{aero_figures, sidecar_json, sidecar_path};
use ahv::request::aero::{self as request, LoadedSource, MeshRequest, SourceRequest, load_source};
use anyhow::{Context, Result};
use clap::{Args, Subcommand};
use std::fmt::Write as _;
use std::path::PathBuf;

/// `ahv aero` subcommands.
#[derive(Subcommand)]
pub(crate) enum AeroCommand {
    /// One flight condition: the six coefficients (Eqs. 2-7) and a per-component breakdown.
    ///
    /// Coefficients are the aerodynamic system only (the paper's Fig. 2 partition: the engine's
    /// internal flow path and the exhaust-wetted afterbody belong to `ahv engine`), on the
    /// configuration's reference area, chord and span, about its moment reference point; body
    /// axes x forward, y starboard, z down; c_lift, c_drag, c_side in wind axes.
    ///
    /// Examples:
    ///   ahv aero point --mach 6 --alpha 2 --json
    ///   ahv aero point --mach 6 --alpha 2 --beta 1 --de1 5 --de2 -5 --dr 2
    ///   ahv aero point --mesh body.stl --sref 0.5 --moment-ref 1,0,0 --windward tangent-cone
    ///     --leeward prandtl-meyer --mach 8 --alpha 5 --json
    ///   ahv aero point --mach 6 --alpha 2 --rates --json     (adds c_pitch_q, c_roll_p, ...)
    ///
    /// With --rates the vehicle also rotates about the moment reference at body rates p, q, r:
    /// each panel sees the free stream plus omega x (r - r_ref) (local inclination from the
    /// local velocity, local dynamic pressure from its magnitude), and the damping derivatives
    /// are central differences in p_hat = p b/2V, q_hat = q c/2V, r_hat = r b/2V (step
    /// --rate-step): c_<coefficient>_<rate> for the six coefficients and the three rates, per
    /// unit non-dimensional rate (1/rad), e.g. c_pitch_q = C_m,q, c_roll_p = C_l,p,
    /// c_yaw_r = C_n,r. Quasi-steady (no alpha-dot term); pressures only with --viscous.
    #[command(verbatim_doc_comment)]
    Point(Box<PointArgs>),
    /// A tensor-grid sweep over Mach, alpha, beta, de1, de2, dr into CSV (+ JSON sidecar).
    ///
    /// Rows in the nested order of the axes as listed (Mach outermost, dr innermost); output is
    /// byte-identical for any --threads. Components are evaluated once per their own axes and
    /// superposed (exact for local-inclination methods). The sidecar OUT.json records the
    /// configuration, the methods per component, the axes and the version.
    ///
    /// Range syntax: START:STOP:STEP (STOP included when on the grid), a value, or a list 5,6,7.
    ///
    /// Examples:
    ///   ahv aero sweep --preset paper --out aero.csv        (616 005 rows, the paper's Table 3)
    ///   ahv aero sweep --mach 5:7:1 --alpha -2:10:2 --out small.csv --threads 2
    ///   ahv aero sweep --mach 5:7:1 --alpha -2:10:2 --rates --out rates.csv
    ///     (adds the 18 rate-derivative columns c_lift_p ... c_yaw_r of `ahv aero point --rates`
    ///     before fallback_panels; about 7 times the work of the plain sweep)
    #[command(verbatim_doc_comment)]
    Sweep(Box<SweepArgs>),
    /// SVG figures like the paper's Figs. 3 and 4.
    ///
    /// Writes DIR/aero_longitudinal.svg (c_lift, c_drag, L/D, c_pitch vs alpha at each Mach,
    /// beta = 0, controls 0) and DIR/aero_lateral.svg (c_side, c_roll, c_yaw vs beta at each Mach,
    /// alpha = --alpha-lateral). With --json prints the maximum L/D per Mach and the files.
    /// With --viscous --altitude-km H every coefficient includes skin friction at H and the
    /// longitudinal figure adds skin friction's share of the drag (c_drag_friction / c_drag).
    ///
    /// Examples:
    ///   ahv aero plot --out figs --mach 5,6,7 --json
    ///   ahv aero plot --out figs --viscous --altitude-km 26
    #[command(verbatim_doc_comment)]
    Plot(Box<PlotArgs>),
    /// One flight condition as a surface file for ParaView: per-panel Cp, pressure and, with
    /// --viscous, skin friction, wall shear, heat flux and wall temperature.
    ///
    /// Writes a VTK XML unstructured grid (.vtu, ASCII; opens in ParaView, VisIt and meshio)
    /// with one triangle per panel of the aerodynamic components and the cell data
    ///   component        the panel's component, an index into the JSON's component_names
    ///                    (threshold on it in ParaView to see one wing, the tail, the body)
    ///   cp               pressure coefficient (the configured inviscid methods)
    ///   p_pa             static pressure [Pa] (US76 at --altitude-km, default 30 km)
    /// and with --viscous
    ///   cf               skin friction on the free-stream dynamic pressure, tau_w / q_inf
    ///   tau_w_pa         wall shear stress [Pa]
    ///   heat_flux_w_m2   convective heat flux into the wall [W/m^2]
    ///   t_wall_k         wall temperature [K] (fixed, or radiative equilibrium)
    ///   running_length_m running length from the component's leading edge [m]
    ///   turbulent        1 where the boundary layer is turbulent, else 0
    /// With --json prints the point (as `ahv aero point --json`) and the file.
    ///
    /// Examples:
    ///   ahv aero surface --mach 6 --alpha 2 --out surface.vtu
    ///   ahv aero surface --mach 6 --alpha 2 --viscous --altitude-km 26 --out hot.vtu
    #[command(verbatim_doc_comment)]
    Surface(Box<SurfaceArgs>),
}

/// The rate-derivative flags (`ahv_aero::rates`).
#[derive(Args, Clone)]
pub(crate) struct RateArgs {
    /// Add the rate (damping) derivatives c_<coefficient>_<p|q|r> (per unit p_hat = p b/2V,
    /// q_hat = q c/2V, r_hat = r b/2V) by central differences of the rotating-vehicle panels.
    #[arg(long)]
    rates: bool,
    /// With --rates: the central-difference step in each non-dimensional rate (1e-7 to 0.05).
    #[arg(long, default_value_t = request::DEFAULT_RATE_STEP, requires = "rates")]
    rate_step: f64,
}

impl RateArgs {
    fn step(&self) -> Result<Option<f64>> {
        Ok(request::rate_step(self.rates, self.rate_step)?)
    }
}

/// The viscous model's flags (skin friction and heating per panel; see `ahv_aero::viscous`).
#[derive(Args, Clone)]
pub(crate) struct ViscousArgs {
    /// Add skin friction and heating: a boundary layer per panel at the edge state of its
    /// inviscid pressure (reference temperature laminar, Van Driest II turbulent), heat flux by
    /// the Reynolds analogy, stagnation heating by Fay-Riddell. Needs --altitude-km.
    #[arg(long)]
    viscous: bool,
    /// With --viscous: laminar, turbulent (from the leading edge) or transition (laminar until
    /// Re_theta/M_e reaches --transition-re-theta-over-mach, turbulent after).
    #[arg(long, default_value = request::DEFAULT_BOUNDARY_LAYER, requires = "viscous")]
    boundary_layer: String,
    /// With --viscous: a fixed wall temperature [K] (50 to 5000). Default: radiative
    /// equilibrium with --emissivity.
    #[arg(long, requires = "viscous", allow_hyphen_values = true)]
    wall_temperature_k: Option<f64>,
    /// With --viscous: emissivity of the radiative-equilibrium wall (0.01 to 1; default 0.8).
    #[arg(long, requires = "viscous", allow_hyphen_values = true)]
    emissivity: Option<f64>,
    /// With --viscous: stagnation (nose) radius [m] for the stagnation heating (0.0001 to 10
    /// m). A vehicle takes it from its configuration (nose_radius_m); with --mesh there is no
    /// stagnation heating without it.
    #[arg(long, requires = "viscous", allow_hyphen_values = true)]
    nose_radius_m: Option<f64>,
    /// With --viscous --boundary-layer transition: the transition criterion Re_theta/M_e
    /// (laminar momentum-thickness Reynolds number over the edge Mach number; 1 to 1e5).
    #[arg(
        long,
        default_value_t = request::DEFAULT_TRANSITION_RE_THETA_OVER_MACH,
        requires = "viscous",
        allow_hyphen_values = true
    )]
    transition_re_theta_over_mach: f64,
    /// With --viscous: the boundary layer on the panels of a body of revolution (a
    /// `kind = "revolution"` component): mangler (the flat-plate law at Mangler's equivalent
    /// length: a sharp cone's laminar friction sqrt(3) times the plate's) or flat-plate. Meshes
    /// and wings always carry the flat plate.
    #[arg(long, default_value = request::DEFAULT_AXISYMMETRIC, requires = "viscous")]
    axisymmetric: String,
}

/// Where the geometry comes from: the vehicle (optionally configured) or a user STL mesh.
#[derive(Args, Clone)]
pub(crate) struct SourceArgs {
    /// Vehicle configuration (TOML; `ahv config default` prints the default). Without it and
    /// without --mesh: the built-in default vehicle with the paper's method mix.
    #[arg(long, conflicts_with = "mesh")]
    config: Option<PathBuf>,
    /// A closed STL body (binary or ASCII, geometry frame: x aft, y starboard, z up, metres)
    /// instead of the vehicle: `--mesh FILE.stl` (one component named `mesh`), or
    /// `--mesh NAME=FILE.stl`, repeatable, one component per part (a CAD export keeps its
    /// parts: `--mesh body=body.stl --mesh fin=fin.stl`). A truncated or corrupt file or a
    /// non-finite vertex is an error; an open surface runs with a warning on stderr and in the
    /// report (`warnings`: its count of boundary edges), as do zero-area facets (dropped).
    #[arg(long, value_name = "[NAME=]FILE.stl")]
    mesh: Vec<String>,
    /// With --mesh: reference area [m^2] (0.0001 to 1e6).
    #[arg(long, default_value_t = 1.0, requires = "mesh")]
    sref: f64,
    /// With --mesh: reference chord [m] (pitching moment; 0.001 to 10000).
    #[arg(long, default_value_t = 1.0, requires = "mesh")]
    cref: f64,
    /// With --mesh: reference span [m] (rolling and yawing moments; 0.001 to 10000).
    #[arg(long, default_value_t = 1.0, requires = "mesh")]
    bref: f64,
    /// With --mesh: moment reference point X,Y,Z [m] in the mesh frame.
    #[arg(
        long,
        default_value = "0,0,0",
        requires = "mesh",
        allow_hyphen_values = true
    )]
    moment_ref: String,
    /// With --mesh: method on windward panels: newtonian (the default), dahlem-buck,
    /// tangent-wedge, tangent-cone, prandtl-meyer, vacuum, zero. `METHOD` sets every part;
    /// `NAME=METHOD` (repeatable) sets one part and wins over `METHOD`.
    #[arg(long, value_name = "[NAME=]METHOD", requires = "mesh")]
    windward: Vec<String>,
    /// With --mesh: method on leeward panels (same names and forms; default prandtl-meyer).
    #[arg(long, value_name = "[NAME=]METHOD", requires = "mesh")]
    leeward: Vec<String>,
}

/// The flight condition and deflections of one point (`ahv aero point`, `ahv aero surface`).
#[derive(Args)]
pub(crate) struct ConditionArgs {
    /// Free-stream Mach number (1.05 to 50).
    #[arg(long, allow_hyphen_values = true)]
    mach: f64,
    /// Angle of attack [deg] (-90 to 90).
    #[arg(long, allow_hyphen_values = true)]
    alpha: f64,
    /// Sideslip angle [deg] (-90 to 90).
    #[arg(long, default_value_t = 0.0, allow_hyphen_values = true)]
    beta: f64,
    /// Left (port) wing deflection [deg], + trailing edge down.
    #[arg(long, default_value_t = 0.0, allow_hyphen_values = true)]
    de1: f64,
    /// Right (starboard) wing deflection [deg], + trailing edge down.
    #[arg(long, default_value_t = 0.0, allow_hyphen_values = true)]
    de2: f64,
    /// Vertical tail deflection [deg], + trailing edge to port (nose-left yawing moment).
    #[arg(long, default_value_t = 0.0, allow_hyphen_values = true)]
    dr: f64,
}

impl ConditionArgs {
    /// The library's point inputs (degrees, converted to radians by the library).
    fn inputs(&self) -> PointInputs {
        PointInputs {
            mach: self.mach,
            alpha_deg: self.alpha,
            beta_deg: self.beta,
            de1_deg: self.de1,
            de2_deg: self.de2,
            dr_deg: self.dr,
        }
    }
}

/// Arguments of `ahv aero point`.
#[derive(Args)]
pub(crate) struct PointArgs {
    #[command(flatten)]
    source: SourceArgs,
    #[command(flatten)]
    at: ConditionArgs,
    #[command(flatten)]
    viscous: ViscousArgs,
    #[command(flatten)]
    rates: RateArgs,
    /// Altitude [km] (US76, 0 to 86): the free stream of the viscous model (required with
    /// --viscous).
    #[arg(long, allow_hyphen_values = true)]
    altitude_km: Option<f64>,
    /// Print one JSON object (keys c_lift, c_drag, c_side, c_roll, c_pitch, c_yaw, c_x, c_y,
    /// c_z, fallback_panels, components; with --viscous also c_drag_friction, friction,
    /// friction_components, stagnation_heat_flux_w_m2, max_heat_flux_w_m2, ...; with --rates
    /// also rate_step and c_lift_p ... c_yaw_r).
    #[arg(long)]
    json: bool,
}

/// Arguments of `ahv aero surface`.
#[derive(Args)]
pub(crate) struct SurfaceArgs {
    #[command(flatten)]
    source: SourceArgs,
    #[command(flatten)]
    at: ConditionArgs,
    #[command(flatten)]
    viscous: ViscousArgs,
    /// Altitude [km] (US76, 0 to 86) of the free stream (p_pa; the viscous model). Required
    /// with --viscous; 30 without it.
    #[arg(long, allow_hyphen_values = true)]
    altitude_km: Option<f64>,
    /// Output .vtu file (written atomically).
    #[arg(long)]
    out: PathBuf,
    /// Print the point as JSON (as `ahv aero point --json`) with the file name and cell count.
    #[arg(long)]
    json: bool,
}

/// Arguments of `ahv aero sweep`.
#[derive(Args)]
pub(crate) struct SweepArgs {
    #[command(flatten)]
    source: SourceArgs,
    /// `paper`: the ranges of the paper's Table 3 at steps Mach 0.25, alpha 1, beta 1, de1 and
    /// de2 5, dr 5 deg (9 x 13 x 13 x 9 x 9 x 5 = 616 005 rows). Explicit axes override it.
    #[arg(long, value_parser = ["paper"])]
    preset: Option<String>,
    /// Mach axis (required without --preset).
    #[arg(long, allow_hyphen_values = true)]
    mach: Option<String>,
    /// Angle-of-attack axis [deg] (required without --preset).
    #[arg(long, allow_hyphen_values = true)]
    alpha: Option<String>,
    /// Sideslip axis [deg] (default 0).
    #[arg(long, allow_hyphen_values = true)]
    beta: Option<String>,
    /// Left-wing deflection axis [deg] (default 0).
    #[arg(long, allow_hyphen_values = true)]
    de1: Option<String>,
    /// Right-wing deflection axis [deg] (default 0).
    #[arg(long, allow_hyphen_values = true)]
    de2: Option<String>,
    /// Tail deflection axis [deg] (default 0).
    #[arg(long, allow_hyphen_values = true)]
    dr: Option<String>,
    #[command(flatten)]
    viscous: ViscousArgs,
    #[command(flatten)]
    rates: RateArgs,
    /// Altitude axis [km] (US76, 0 to 86), required with --viscous: the outermost axis of the
    /// rows and the first CSV column (altitude_km); the CSV gains c_drag_friction.
    #[arg(long, allow_hyphen_values = true)]
    altitude_km: Option<String>,
    /// Output CSV (written atomically; the sidecar goes to OUT.json).
    #[arg(long)]
    out: PathBuf,
    /// Worker threads (default: all cores). The output does not depend on it.
    #[arg(long)]
    threads: Option<usize>,
}

/// Arguments of `ahv aero plot`.
#[derive(Args)]
pub(crate) struct PlotArgs {
    #[command(flatten)]
    source: SourceArgs,
    /// Output folder.
    #[arg(long)]
    out: PathBuf,
    /// Mach numbers, one curve each.
    #[arg(long, default_value = "5,6,7", allow_hyphen_values = true)]
    mach: String,
    /// Angle-of-attack axis of the longitudinal figure [deg].
    #[arg(long, default_value = "-2:10:0.5", allow_hyphen_values = true)]
    alpha: String,
    /// Sideslip axis of the lateral figure [deg].
    #[arg(long, default_value = "-6:6:0.5", allow_hyphen_values = true)]
    beta: String,
    /// Angle of attack of the lateral figure [deg].
    #[arg(long, default_value_t = 0.0, allow_hyphen_values = true)]
    alpha_lateral: f64,
    #[command(flatten)]
    viscous: ViscousArgs,
    /// With --viscous: the free stream's altitude [km] (US76, 0 to 86). The coefficients then
    /// include skin friction and the longitudinal figure adds its share of the drag.
    #[arg(long = "altitude-km", allow_hyphen_values = true)]
    altitude_km: Option<f64>,
    /// Worker threads (default: all cores).
    #[arg(long)]
    threads: Option<usize>,
    /// Print one JSON object: max_l_over_d (per Mach, with the alpha where it occurs) and files.
    #[arg(long)]
    json: bool,
}

pub(crate) fn run(cmd: AeroCommand) -> Result<()> {
    match cmd {
        AeroCommand::Point(a) => run_point(*a),
        AeroCommand::Sweep(a) => run_sweep(*a),
        AeroCommand::Plot(a) => run_plot(*a),
        AeroCommand::Surface(a) => run_surface(*a),
    }
}

/// The viscous settings of the flags at `altitude_km`; the nose radius is the flag's, else the
/// vehicle's (none for a mesh).
fn viscous_config(
    v: &ViscousArgs,
    altitude_km: f64,
    loaded: &LoadedSource,
) -> Result<ViscousConfig> {
    let req = request::ViscousRequest {
        boundary_layer: v.boundary_layer.clone(),
        wall_temperature_k: v.wall_temperature_k,
        emissivity: v.emissivity,
        nose_radius_m: v.nose_radius_m,
        transition_re_theta_over_mach: v.transition_re_theta_over_mach,
        axisymmetric: v.axisymmetric.clone(),
    };
    Ok(req.config(altitude_km, loaded.nose_radius_m)?)
}

fn require_altitude(v: &ViscousArgs, altitude_km: Option<f64>) -> Result<Option<f64>> {
    Ok(request::viscous_altitude(v.viscous, altitude_km)?)
}

/// The geometry source of the flags: the vehicle of --config, or the --mesh parts (whose
/// open-surface warnings go to stderr here, and into the report's `warnings`).
fn load(args: &SourceArgs) -> Result<LoadedSource> {
    let req = SourceRequest {
        config: args.config.clone(),
        mesh: (!args.mesh.is_empty()).then(|| MeshRequest {
            parts: args.mesh.clone(),
            sref: args.sref,
            cref: args.cref,
            bref: args.bref,
            moment_ref: args.moment_ref.clone(),
            windward: args.windward.clone(),
            leeward: args.leeward.clone(),
        }),
    };
    let loaded = load_source(&req)?;
    crate::util::warn(&loaded.warnings);
    Ok(loaded)
}

fn run_point(a: PointArgs) -> Result<()> {
    let loaded = load(&a.source)?;
    let inputs = a.at.inputs();
    let altitude_km = require_altitude(&a.viscous, a.altitude_km)?;
    let report = match altitude_km.filter(|_| a.viscous.viscous) {
        Some(h) => {
            let cfg = viscous_config(&a.viscous, h, &loaded)?;
            ahv::aero::viscous::point_report_viscous(
                loaded.source.as_ref(),
                &loaded.laws,
                &cfg,
                h,
                &inputs,
            )
        }
        None => ahv::aero::sweep::point_report(loaded.source.as_ref(), &loaded.laws, &inputs),
    }
    .map_err(|e| input_error(e.to_string()))?;
    let report = match a.rates.step()? {
        Some(h) => report
            .with_rate_derivatives(loaded.source.as_ref(), &loaded.laws, h)
            .map_err(|e| input_error(e.to_string()))?,
        None => report,
    };
    let p = &report.point;
    if a.json {
        let mut v = serde_json::to_value(&report)?;
        if let (Some(w), Some(m)) = (loaded.description.get("warnings"), v.as_object_mut()) {
            m.insert("warnings".into(), w.clone());
        }
        return print_json(&v);
    }
    let mut t = String::new();
    let _ = writeln!(
        t,
        "Mach {} alpha {} deg beta {} deg de1 {} deg de2 {} deg dr {} deg ({} fallback panels)",
        a.at.mach, a.at.alpha, a.at.beta, a.at.de1, a.at.de2, a.at.dr, p.fallback_panels
    );
    let _ = writeln!(
        t,
        "{:<18}{:>12}{:>12}{:>12}{:>12}{:>12}{:>12}",
        "component", "c_lift", "c_drag", "c_side", "c_roll", "c_pitch", "c_yaw"
    );
    let mut line = |name: &str, c: &ahv::aero::Coefficients| {
        let _ = write!(t, "{name:<18}");
        for v in c.six() {
            let _ = write!(t, "{v:>12.6}");
        }
        let _ = writeln!(t);
    };
    for (name, c) in &p.components {
        line(name, c);
    }
    line("total", &p.total);
    if let Some(v) = &p.viscous {
        line("friction part", &v.friction);
        let show = |x: Option<f64>| x.map_or("none".to_string(), |q| format!("{:.4e}", q));
        let _ = writeln!(
            t,
            "c_drag_friction {:.6} ({:.1} % of c_drag); q_inf {:.1} Pa; Re {:.4e} 1/m; {} turbulent panels",
            v.c_drag_friction,
            100.0 * v.c_drag_friction / p.total.c_drag,
            v.dynamic_pressure_pa,
            v.reynolds_per_m,
            v.turbulent_panels
        );
        let _ = writeln!(
            t,
            "heat flux [W/m^2]: stagnation (Fay-Riddell) {}, Sutton-Graves {}, max {}",
            show(v.stagnation_heat_flux_w_m2),
            show(v.stagnation_heat_flux_sutton_graves_w_m2),
            show(v.max_heat_flux_w_m2)
        );
    }
    if let Some(r) = &p.rates {
        let _ = writeln!(
            t,
            "rate derivatives [1/rad] (step {}): per p_hat = p b/2V, q_hat = q c/2V, r_hat = r b/2V",
            r.rate_step
        );
        let _ = writeln!(
            t,
            "{:<18}{:>12}{:>12}{:>12}{:>12}{:>12}{:>12}",
            "rate", "c_lift", "c_drag", "c_side", "c_roll", "c_pitch", "c_yaw"
        );
        let v = r.values();
        for (k, name) in ["p_hat", "q_hat", "r_hat"].iter().enumerate() {
            let _ = write!(t, "{name:<18}");
            for c in 0..6 {
                let _ = write!(t, "{:>12.6}", v[3 * c + k]);
            }
            let _ = writeln!(t);
        }
    }
    print_text(&t)
}

fn run_surface(a: SurfaceArgs) -> Result<()> {
    let loaded = load(&a.source)?;
    // The surface's free stream without --viscous: any altitude (the pressures do not depend
    // on it).
    let altitude_km = require_altitude(&a.viscous, a.altitude_km)?.unwrap_or(30.0);
    let inputs = a.at.inputs();
    let cfg = if a.viscous.viscous {
        Some(viscous_config(&a.viscous, altitude_km, &loaded)?)
    } else {
        None
    };
    let (sp, report) = ahv::aero::viscous::surface_report(
        loaded.source.as_ref(),
        &loaded.laws,
        cfg.as_ref(),
        altitude_km,
        &inputs,
    )
    .map_err(|e| input_error(e.to_string()))?;
    let Some(mesh) = &sp.mesh else {
        return Err(input_error(
            "this geometry source has no triangle mesh to write",
        ));
    };
    let fields = sp.cell_data();
    let refs: Vec<(&str, &[f64])> = fields.iter().map(|(n, v)| (*n, v.as_slice())).collect();
    let mut bytes = Vec::new();
    ahv::aero::surface::write_vtu(&mut bytes, mesh, &refs)
        .context("formatting the surface file")?;
    atomic_write(&a.out, &bytes).with_context(|| format!("writing {}", a.out.display()))?;
    if a.json {
        let mut v = serde_json::to_value(&report)?;
        if let Some(obj) = v.as_object_mut() {
            obj.insert("out".into(), a.out.display().to_string().into());
        }
        return print_json(&v);
    }
    Ok(())
}

/// The degree-valued axes as given, and their text (formatted once, reused on every row).
struct AxesDeg {
    values: [Vec<f64>; 6],
}

impl AxesDeg {
    fn to_rad(&self) -> SweepAxes {
        let v = &self.values;
        SweepAxes::from_deg(&v[0], &v[1], &v[2], &v[3], &v[4], &v[5])
    }
}

fn sweep_axes(a: &SweepArgs) -> Result<AxesDeg> {
    let paper = crate::util::paper_preset(a.preset.as_deref())?;
    let pick = |name: &str, given: &Option<String>, preset: &str, default: Option<&str>| {
        crate::util::sweep_axis(name, given, paper, preset, default)
    };
    Ok(AxesDeg {
        values: [
            pick("mach", &a.mach, "5:7:0.25", None)?,
            pick("alpha", &a.alpha, "-2:10:1", None)?,
            pick("beta", &a.beta, "-6:6:1", Some("0"))?,
            pick("de1", &a.de1, "-20:20:5", Some("0"))?,
            pick("de2", &a.de2, "-20:20:5", Some("0"))?,
            pick("dr", &a.dr, "-10:10:5", Some("0"))?,
        ],
    })
}

fn run_sweep(a: SweepArgs) -> Result<()> {
    let axes_deg = sweep_axes(&a)?;
    let axes = axes_deg.to_rad();
    axes.validate().map_err(|e| input_error(e.to_string()))?;
    let loaded = load(&a.source)?;
    let altitudes_km = match request::viscous_altitude(a.viscous.viscous, a.altitude_km.as_ref())? {
        Some(t) => Some(parse_range("altitude-km", t)?),
        None => None,
    };
    // Every altitude is checked with the flags (the error names the first bad one).
    let viscous = match &altitudes_km {
        Some(alts) => {
            let mut cfg = None;
            for &h in alts {
                cfg = Some(viscous_config(&a.viscous, h, &loaded)?);
            }
            cfg
        }
        None => None,
    };
    let rate_step = a.rates.step()?;
    let n_alt = altitudes_km.as_ref().map_or(1, Vec::len);
    let pool = thread_pool(a.threads)?;
    let pb = progress_bar((axes.rows() * n_alt) as u64, "aero sweep");
    let progress = |n: usize| pb.inc(n as u64);
    let [mach, alpha_deg, beta_deg, de1_deg, de2_deg, dr_deg] = axes_deg.values.clone();
    let grid = ahv::pipeline::AeroGrid {
        mach,
        alpha_deg,
        beta_deg,
        de1_deg,
        de2_deg,
        dr_deg,
    };
    let db = pool
        .install(|| match (&viscous, &altitudes_km) {
            (Some(cfg), Some(alts)) => ahv::pipeline::viscous_aero_database_with_rates(
                loaded.source.as_ref(),
                &loaded.laws,
                cfg,
                alts,
                &grid,
                rate_step,
                &progress,
            ),
            _ => ahv::pipeline::aero_database_with_rates(
                loaded.source.as_ref(),
                &loaded.laws,
                &grid,
                rate_step,
                &progress,
            ),
        })
        .map_err(crate::util::pipeline_error)?;
    pb.finish_and_clear();
    let bytes = pool.install(|| db.to_csv());
    atomic_write(&a.out, &bytes).with_context(|| format!("writing {}", a.out.display()))?;
    let sidecar = sidecar_json(&a.out, &db, a.preset.as_deref(), loaded.description);
    let side = sidecar_path(&a.out);
    let text = serde_json::to_string_pretty(&sidecar)? + "\n";
    atomic_write(&side, text.as_bytes()).with_context(|| format!("writing {}", side.display()))?;
    Ok(())
}

fn run_plot(a: PlotArgs) -> Result<()> {
    let machs = parse_range("mach", &a.mach)?;
    let alphas = parse_range("alpha", &a.alpha)?;
    let betas = parse_range("beta", &a.beta)?;
    let loaded = load(&a.source)?;
    let viscous = match require_altitude(&a.viscous, a.altitude_km)?.filter(|_| a.viscous.viscous) {
        Some(h) => Some(viscous_config(&a.viscous, h, &loaded)?),
        None => None,
    };
    let pool = thread_pool(a.threads)?;
    let figs = pool.install(|| {
        aero_figures(
            loaded.source.as_ref(),
            &loaded.laws,
            &machs,
            &alphas,
            &betas,
            a.alpha_lateral,
            viscous.as_ref(),
        )
    })?;
    let f_lon = a.out.join("aero_longitudinal.svg");
    let f_lat = a.out.join("aero_lateral.svg");
    atomic_write(&f_lon, figs.longitudinal_svg.as_bytes())?;
    atomic_write(&f_lat, figs.lateral_svg.as_bytes())?;
    if a.json {
        let max_ld: serde_json::Map<String, serde_json::Value> = figs
            .max_l_over_d
            .iter()
            .map(|(m, best)| {
                let (l, al) = best.map_or((None, None), |(l, al)| (Some(l), Some(al)));
                (
                    format!("{m}"),
                    serde_json::json!({"l_over_d": l, "alpha_deg": al}),
                )
            })
            .collect();
        print_json(&serde_json::json!({
            "max_l_over_d": max_ld,
            "files": [f_lon.display().to_string(), f_lat.display().to_string()],
        }))?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sidecar_name() {
        assert_eq!(
            sidecar_path(std::path::Path::new("x/aero.csv")),
            PathBuf::from("x/aero.csv.json")
        );
    }
}
