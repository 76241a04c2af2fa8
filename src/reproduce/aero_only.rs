//! The steps of a reproduction for a vehicle without an engine (issue 15): a component vehicle
//! such as the `winged-cone` preset (NASA TM-102610) has aerodynamics only, so its report has
//! the steps that apply: geometry, the aerodynamic database and its figures, the least-squares
//! fits of the six aerodynamic coefficients (the term structures of Eqs. 2–7), and, for the
//! winged-cone preset, the comparison with TM-102610's published lift and pitching moment
//! (`ahv_aero::tm102610`) as a table and a figure (our curves over the published points).
//!
//! Every step is the pipeline's ([`crate::pipeline`]): the same aero database `ahv aero sweep`
//! prints and the same least squares as `ahv fit` (`ahv_fit::fitset::fit_aero`, the aero half
//! of the twelve fits).

use super::ReproduceRequest;
use super::clock::{Clock, Out};
use super::report::AeroOnlyReport;
use crate::aero::tm102610;
use crate::fit::FitOptions;
use crate::fit::fitset::FitSet;
use crate::outputs::aero::{sidecar_json, sidecar_path, vehicle_description};
use crate::pipeline::{AeroDatabase, AeroGrid, Pipeline, range};
use crate::plot::{Panel, Series, panels_svg};
use crate::progress::Progress;
use anyhow::{Result, anyhow};
use std::time::Instant;

/// The preset of NASA's winged-cone (TM-102610): the one vehicle compared with the TM.
pub const WINGED_CONE: &str = "winged-cone";

/// The aero grid of an aero-only vehicle: the hypersonic range of the local-inclination methods
/// (Mach 4 to 24, TM-102610's hypersonic range), α −2° to 12°, small β, and each control over
/// ±10°; `quick` is a coarse subset with the same axes.
pub fn aero_only_grid(quick: bool) -> AeroGrid {
    if quick {
        AeroGrid {
            mach: vec![6.0, 10.0, 20.0],
            alpha_deg: range(-2.0, 12.0, 2.0),
            beta_deg: vec![0.0, 2.0],
            de1_deg: vec![0.0, 10.0],
            de2_deg: vec![0.0, 10.0],
            dr_deg: vec![0.0, 10.0],
        }
    } else {
        AeroGrid {
            mach: vec![4.0, 6.0, 8.0, 10.0, 15.0, 20.0, 24.0],
            alpha_deg: range(-2.0, 12.0, 1.0),
            beta_deg: range(-4.0, 4.0, 2.0),
            de1_deg: vec![-10.0, 0.0, 10.0],
            de2_deg: vec![-10.0, 0.0, 10.0],
            dr_deg: vec![-10.0, 0.0, 10.0],
        }
    }
}

/// Mach numbers of the aero-only report's figures.
const FIGURE_MACHS: [f64; 3] = [6.0, 10.0, 20.0];

/// The steps of `ahv reproduce` for a vehicle without an engine: writes its files into `out`
/// and returns the report (not yet rendered).
pub(crate) fn run_aero_only(
    req: &ReproduceRequest,
    p: &Pipeline,
    out: &Out,
    progress: &dyn Progress,
    t_all: Instant,
) -> Result<AeroOnlyReport> {
    let a = req;
    let mut clock = Clock {
        steps: Vec::new(),
        pb: progress.bar(7, "reproduce"),
    };
    let geometry = clock.geometry(p, out)?;
    let grid = aero_only_grid(a.quick);
    let aero_db = clock.step("aero database", || {
        p.aero_database(&grid).map_err(anyhow::Error::new)
    })?;
    let figures = clock.aero_figures(p, out, &FIGURE_MACHS, 12.0)?;
    let fits = clock.step("aero fits", || {
        let aero_csv = out.join("aero.csv");
        out.write(&aero_csv, &aero_db.to_csv())?;
        let description =
            vehicle_description(a.config.as_deref(), p.aero_source(), &p.config().aero);
        let sidecar = sidecar_json(&aero_csv, &aero_db, None, description);
        let text = serde_json::to_string_pretty(&sidecar)? + "\n";
        out.write(&sidecar_path(&aero_csv), text.as_bytes())?;
        let set = FitSet::from_toml_str(crate::fit::fitset::EXTENDED_FITS_TOML)
            .map_err(|e| anyhow!("the built-in extended fit set: {e}"))?;
        let table = aero_db.table()?;
        let opts = FitOptions {
            folds: 5,
            ..Default::default()
        };
        Ok(crate::fit::fitset::fit_aero(&table, &set, &opts)?)
    })?;
    // The TM-102610 comparison applies to the winged-cone preset (the TM's vehicle).
    let tm = clock.step("TM-102610 comparison", || {
        if a.preset.as_deref() != Some(WINGED_CONE) {
            return Ok(None);
        }
        let comparisons = tm102610::compare(p.aero_source(), p.laws())?;
        let curves = p.aero_database(&AeroGrid {
            mach: tm_machs(),
            alpha_deg: range(0.0, 14.0, 1.0),
            beta_deg: vec![0.0],
            de1_deg: vec![0.0],
            de2_deg: vec![0.0],
            dr_deg: vec![0.0],
        })?;
        let svg = tm_figure(&comparisons, &curves)?;
        out.write(&out.join("tm102610_comparison.svg"), svg.as_bytes())?;
        let text = serde_json::to_string_pretty(&comparisons)? + "\n";
        out.write(&out.join("tm102610_comparison.json"), text.as_bytes())?;
        Ok(Some(comparisons))
    })?;
    clock.pb.finish();
    let methods = p
        .aero_source()
        .component_kinds()
        .into_iter()
        .map(|(name, kind)| {
            let merged =
                crate::aero::vehicle::vehicle_aero_config(&p.config().vehicle, &p.config().aero);
            let m = merged
                .map(|c| c.methods_for(&name, kind))
                .unwrap_or_else(|_| p.config().aero.methods_for(&name, kind));
            (name, (m.windward.to_string(), m.leeward.to_string()))
        })
        .collect::<Vec<_>>();
    Ok(AeroOnlyReport {
        quick: a.quick,
        geometry,
        grid,
        rows: aero_db.rows(),
        methods,
        max_l_over_d: figures.max_l_over_d,
        fits,
        tm,
        steps: clock.steps,
        total_secs: t_all.elapsed().as_secs_f64(),
    })
}

/// The Mach numbers of the TM's read points (each band's ends), ascending, distinct.
fn tm_machs() -> Vec<f64> {
    let mut m: Vec<f64> = tm102610::points()
        .iter()
        .flat_map(|p| [p.mach, p.mach_band_max])
        .collect();
    m.sort_by(f64::total_cmp);
    m.dedup();
    m
}

/// Two panels, C_L and C_m against α: our curve at each Mach of the read points (lines) and
/// the TM's readings (markers, one series per Mach band).
fn tm_figure(comparisons: &[tm102610::Comparison], curves: &AeroDatabase) -> Result<String> {
    let mach = curves.axis_column(0);
    let alpha = curves.axis_column(1);
    let col = |name: &str| {
        curves
            .column(name)
            .ok_or_else(|| anyhow!("aero database: no column {name}"))
    };
    let (cl, cm) = (col("c_lift")?, col("c_pitch")?);
    let mut panels = [("C_L", cl, "c_lift"), ("C_m", cm, "c_pitch")].map(|(title, _, _)| Panel {
        title: format!("{title} (ours: lines; TM-102610: markers)"),
        x_label: "α [deg]".into(),
        y_label: title.to_string(),
        series: vec![],
    });
    for m in tm_machs() {
        let pick = |c: &[f64]| -> Vec<(f64, f64)> {
            (0..curves.rows())
                .filter(|&i| mach[i] == m)
                .map(|i| (alpha[i], c[i]))
                .collect()
        };
        panels[0].series.push(Series {
            label: format!("ours Ma {m}"),
            points: pick(cl),
            markers: false,
        });
        panels[1].series.push(Series {
            label: format!("ours Ma {m}"),
            points: pick(cm),
            markers: false,
        });
    }
    let mut bands: Vec<(f64, f64)> = comparisons
        .iter()
        .map(|c| (c.tm.mach, c.tm.mach_band_max))
        .collect();
    bands.dedup();
    for (lo, hi) in bands {
        let label = if hi > lo {
            format!("TM Ma {lo}-{hi}")
        } else {
            format!("TM Ma {lo}")
        };
        let of = |f: fn(&tm102610::TmPoint) -> f64| -> Vec<(f64, f64)> {
            comparisons
                .iter()
                .filter(|c| c.tm.mach == lo)
                .map(|c| (c.tm.alpha_deg, f(&c.tm)))
                .collect()
        };
        panels[0].series.push(Series {
            label: label.clone(),
            points: of(|t| t.c_lift),
            markers: true,
        });
        panels[1].series.push(Series {
            label,
            points: of(|t| t.c_pitch),
            markers: true,
        });
    }
    panels_svg(
        "Winged-cone against NASA TM-102610 (Figures 7 and 21), controls 0, β 0",
        &panels,
        2,
        520,
        400,
    )
}
