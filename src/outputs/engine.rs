//! The picture of `ahv engine plot` (the paper's Fig. 6).

use crate::error::input_error;
use crate::plot::{Panel, Series, panels_svg};
use crate::scramjet::{Engine, EngineInputs, EngineStatus, FlightState};
use anyhow::Result;

fn state(mach: f64, alpha_deg: f64, beta_deg: f64, altitude_km: f64, phi: f64) -> FlightState {
    EngineInputs {
        mach,
        alpha_deg,
        beta_deg,
        altitude_km,
        phi,
    }
    .flight_state()
}

/// The picture of `ahv engine plot` (Fig. 6): thrust, fuel flow and Isp against δT at each
/// Mach, α `alpha` deg, `altitude_km`; points that do not run `ok` are left out.
///
/// # Errors
/// An engine point that cannot be computed (bad input), a drawing error.
pub fn fig6_svg(
    engine: &Engine,
    machs: &[f64],
    phis: &[f64],
    alpha: f64,
    altitude_km: f64,
) -> Result<String> {
    let mut panels = vec![
        Panel {
            title: "Total thrust".into(),
            x_label: "δT".into(),
            y_label: "thrust [N]".into(),
            series: vec![],
        },
        Panel {
            title: "Fuel flow".into(),
            x_label: "δT".into(),
            y_label: "fuel flow [kg/s]".into(),
            series: vec![],
        },
        Panel {
            title: "Specific impulse".into(),
            x_label: "δT".into(),
            y_label: "Isp [s]".into(),
            series: vec![],
        },
    ];
    for &m in machs {
        let mut pts = [Vec::new(), Vec::new(), Vec::new()];
        for &phi in phis {
            let p = engine
                .point(&state(m, alpha, 0.0, altitude_km, phi))
                .map_err(|e| input_error(e.to_string()))?;
            if p.status != EngineStatus::Ok {
                continue;
            }
            if let Some(t) = p.thrust_n {
                pts[0].push((phi, t));
            }
            if let Some(f) = p.fuel_flow_kg_s {
                pts[1].push((phi, f));
            }
            if let Some(i) = p.isp_s {
                pts[2].push((phi, i));
            }
        }
        for (panel, points) in panels.iter_mut().zip(pts) {
            panel.series.push(Series {
                label: format!("Ma {m}"),
                points,
                markers: false,
            });
        }
    }
    let title = format!(
        "Scramjet at {} km, α {}° (cf. paper Fig. 6; choked points left out)",
        altitude_km, alpha
    );
    panels_svg(&title, &panels, 3, 420, 340)
}
