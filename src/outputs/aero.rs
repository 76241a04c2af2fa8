//! The files of `ahv aero sweep` and `ahv aero plot`: the sidecar JSON of an aero CSV (what
//! made the table) and Figs. 3-4 (longitudinal and lateral sweeps) with the maximum L/D.

use crate::aero::config::{AeroConfig, MethodLaws};
use crate::aero::sweep::{MeshSource, SweepAxes, SweepRow};
use crate::aero::vehicle::VehicleSource;
use crate::aero::viscous::ViscousConfig;
use crate::error::input_error;
use crate::plot::{Panel, Series, panels_svg};
use anyhow::Result;
use std::path::{Path, PathBuf};

/// The sidecar's description of a vehicle source: its configuration file, every parameter
/// value (`parameters`), reference values, `[aero]` section and the methods per component.
pub fn vehicle_description(
    config: Option<&Path>,
    source: &VehicleSource,
    aero: &AeroConfig,
) -> serde_json::Value {
    let methods: serde_json::Map<String, serde_json::Value> = source
        .component_kinds()
        .into_iter()
        .map(|(name, kind)| {
            let m = aero.methods_for(&name, kind);
            (
                name,
                serde_json::to_value(m).unwrap_or(serde_json::Value::Null),
            )
        })
        .collect();
    let r = source.reference();
    serde_json::json!({
        "source": "vehicle",
        "config": config.map(|p| p.display().to_string()),
        "reference": {
            "s_m2": r.s_m2, "c_m": r.c_m, "b_m": r.b_m,
            "moment_ref_m": [r.moment_ref_m.x, r.moment_ref_m.y, r.moment_ref_m.z],
        },
        "aero": aero,
        "methods": methods,
        // Every parameter value of the vehicle (the `[vehicle]` section as the loader
        // resolved it, defaults filled in), so that the table traces to its vehicle.
        "parameters": source.vehicle().config(),
    })
}

/// The sidecar of an aero CSV at `out`: format, version, columns, axes, preset and the
/// geometry `description` (configuration, methods per component).
pub fn sidecar_json(
    out: &Path,
    db: &crate::pipeline::AeroDatabase,
    preset: Option<&str>,
    description: serde_json::Value,
) -> serde_json::Value {
    let fallback_rows = db.fallback_panels.iter().filter(|&&n| n > 0).count();
    let mut axes_json: serde_json::Map<String, serde_json::Value> = crate::pipeline::AERO_AXES
        .iter()
        .zip(db.grid.axes())
        .map(|(n, v)| (n.to_string(), serde_json::json!(v)))
        .collect();
    if let Some(v) = &db.viscous {
        axes_json.insert("altitude_km".into(), serde_json::json!(v.altitude_km));
    }
    let mut v = serde_json::json!({
        "format": "ahv-aero-sweep/1",
        "version": env!("CARGO_PKG_VERSION"),
        "csv": out.file_name().map(|f| f.to_string_lossy().into_owned()),
        "rows": db.rows(),
        "rows_with_fallback": fallback_rows,
        "columns": db.csv_header().trim_end().split(',').collect::<Vec<_>>(),
        "viscous": db.viscous.as_ref().map(|v| serde_json::json!({
            "boundary_layer": v.config.boundary_layer,
            "wall": v.config.wall,
            "transition_re_theta_over_mach": v.config.transition_re_theta_over_mach,
            "axisymmetric": v.config.axisymmetric,
            "nose_radius_m": v.config.nose_radius_m,
        })),
        "axes": axes_json,
        "preset": preset,
        "frames": "body axes x forward, y starboard, z down; c_lift, c_drag, c_side wind axes",
        "geometry": description,
    });
    if let (Some(r), Some(obj)) = (&db.rates, v.as_object_mut()) {
        obj.insert("rate_step".into(), serde_json::json!(r.rate_step));
    }
    v
}

/// The sidecar path of an aero CSV: `out` with `.json` appended (`aero.csv.json`).
pub fn sidecar_path(out: &Path) -> PathBuf {
    let mut s = out.as_os_str().to_owned();
    s.push(".json");
    PathBuf::from(s)
}

/// The figures of `ahv aero plot` and the maximum L/D per Mach.
pub struct AeroFigures {
    /// c_lift, c_drag, L/D, c_pitch against α at each Mach (Fig. 3).
    pub longitudinal_svg: String,
    /// c_side, c_roll, c_yaw against β at each Mach (Fig. 4).
    pub lateral_svg: String,
    /// Per Mach: the largest L/D on the α axis and the α where it occurs (`None` where the drag
    /// vanishes on every α).
    pub max_l_over_d: Vec<(f64, Option<(f64, f64)>)>,
}

/// Computes the longitudinal (β = 0) and lateral (α = `alpha_lateral`) sweeps of `source` on the
/// current rayon pool and draws Figs. 3 and 4. With `viscous` the coefficients include skin
/// friction at its altitude and the longitudinal figure adds the friction share of the drag,
/// c_D,friction / c_D.
///
/// # Errors
/// Axes out of range or a sweep that fails (bad input), a drawing error.
pub fn aero_figures(
    source: &dyn MeshSource,
    laws: &MethodLaws,
    machs: &[f64],
    alphas: &[f64],
    betas: &[f64],
    alpha_lateral: f64,
    viscous: Option<&ViscousConfig>,
) -> Result<AeroFigures> {
    let lon_axes = SweepAxes::from_deg(machs, alphas, &[0.0], &[0.0], &[0.0], &[0.0]);
    let lat_axes = SweepAxes::from_deg(machs, &[alpha_lateral], betas, &[0.0], &[0.0], &[0.0]);
    lon_axes
        .validate()
        .map_err(|e| input_error(e.to_string()))?;
    lat_axes
        .validate()
        .map_err(|e| input_error(e.to_string()))?;
    let sweep = |axes: &SweepAxes| match viscous {
        Some(v) => crate::aero::viscous::sweep_viscous_with_progress(
            source,
            laws,
            v,
            &[v.altitude_m],
            axes,
            &|_| {},
        ),
        None => crate::aero::sweep::sweep_with(source, laws, axes),
    };
    let lon = sweep(&lon_axes).map_err(|e| input_error(e.to_string()))?;
    let lat = sweep(&lat_axes).map_err(|e| input_error(e.to_string()))?;
    let series = |rows: &[SweepRow], x: &[f64], f: &dyn Fn(&SweepRow) -> f64| -> Vec<Series> {
        machs
            .iter()
            .enumerate()
            .map(|(i, m)| Series {
                label: format!("Ma {m}"),
                points: rows[i * x.len()..(i + 1) * x.len()]
                    .iter()
                    .zip(x)
                    .map(|(r, &xv)| (xv, f(r)))
                    .collect(),
                markers: false,
            })
            .collect()
    };
    let panel = |title: &str, x_label: &str, y: &str, s: Vec<Series>| Panel {
        title: title.to_string(),
        x_label: x_label.to_string(),
        y_label: y.to_string(),
        series: s,
    };
    let ld = |r: &SweepRow| {
        let c = &r.coefficients;
        if c.c_drag.abs() > 1e-12 {
            c.c_lift / c.c_drag
        } else {
            f64::NAN
        }
    };
    let mut lon_panels = vec![
        panel(
            "Lift coefficient",
            "alpha [deg]",
            "c_lift",
            series(&lon, alphas, &|r| r.coefficients.c_lift),
        ),
        panel(
            "Drag coefficient",
            "alpha [deg]",
            "c_drag",
            series(&lon, alphas, &|r| r.coefficients.c_drag),
        ),
        panel(
            "Lift-to-drag ratio",
            "alpha [deg]",
            "L/D",
            series(&lon, alphas, &ld),
        ),
        panel(
            "Pitching-moment coefficient",
            "alpha [deg]",
            "c_pitch",
            series(&lon, alphas, &|r| r.coefficients.c_pitch),
        ),
    ];
    if let Some(v) = viscous {
        let share = |r: &SweepRow| {
            if r.coefficients.c_drag.abs() > 1e-12 {
                r.friction.c_drag / r.coefficients.c_drag
            } else {
                f64::NAN
            }
        };
        lon_panels.push(panel(
            &format!(
                "Skin-friction share of the drag ({} km)",
                v.altitude_m / 1000.0
            ),
            "alpha [deg]",
            "c_drag_friction / c_drag",
            series(&lon, alphas, &share),
        ));
    }
    let lat_panels = vec![
        panel(
            "Side-force coefficient",
            "beta [deg]",
            "c_side",
            series(&lat, betas, &|r| r.coefficients.c_side),
        ),
        panel(
            "Rolling-moment coefficient",
            "beta [deg]",
            "c_roll",
            series(&lat, betas, &|r| r.coefficients.c_roll),
        ),
        panel(
            "Yawing-moment coefficient",
            "beta [deg]",
            "c_yaw",
            series(&lat, betas, &|r| r.coefficients.c_yaw),
        ),
    ];
    let longitudinal_svg = panels_svg(
        "Longitudinal aerodynamic characteristics (beta = 0, controls 0; cf. paper Fig. 3)",
        &lon_panels,
        2,
        520,
        380,
    )?;
    let lateral_svg = panels_svg(
        &format!(
            "Lateral aerodynamic characteristics (alpha = {} deg, controls 0; cf. paper Fig. 4)",
            alpha_lateral
        ),
        &lat_panels,
        3,
        460,
        380,
    )?;
    let max_l_over_d = crate::pipeline::max_l_over_d(&lon, machs, alphas)
        .into_iter()
        .map(|m| (m.mach, m.max_l_over_d.zip(m.alpha_deg)))
        .collect();
    Ok(AeroFigures {
        longitudinal_svg,
        lateral_svg,
        max_l_over_d,
    })
}
