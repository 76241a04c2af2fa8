//! The figures of `ahv study`: the scatter matrix, the main effects and the Pareto fronts of a
//! finished study (SVG).

use crate::study::Study;
use anyhow::Result;
use std::path::Path;

/// The study's figures in `out` (atomically): `scatter_matrix.svg` (every parameter against
/// every `[plots]` metric, one marker per design that ran), `pareto.svg` (per Pareto pair the
/// designs and their non-dominated front) and `main_effects.svg` (per metric and parameter the
/// mean metric over groups of the parameter's value). Returns the file names written.
///
/// # Errors
/// A file that cannot be written, a drawing error.
pub fn write_plots(
    study: &Study,
    designs: &[crate::study::DesignResult],
    out: &Path,
) -> Result<Vec<String>> {
    use crate::plot::{Panel, Series, panels_svg};
    use crate::study::plots::{MAIN_EFFECT_BINS, main_effects, pareto_front};
    let pairs = |x: &str, y: &str| -> Vec<(f64, f64)> {
        study
            .column_numbers(designs, x)
            .into_iter()
            .zip(study.column_numbers(designs, y))
            .filter_map(|(a, b)| Some((a?, b?)))
            .collect()
    };
    let params: Vec<&str> = study.parameters.iter().map(|p| p.path.as_str()).collect();
    let metrics = &study.plots.metrics;
    let cols = params.len().max(1);
    let (w, h) = (340, 260);
    let mut written = Vec::new();
    let mut scatter = Vec::new();
    let mut effects = Vec::new();
    for m in metrics {
        for p in &params {
            let pts = pairs(p, m);
            let levels = main_effects(&pts, MAIN_EFFECT_BINS);
            scatter.push(Panel {
                title: format!("{m} vs {p}"),
                x_label: (*p).to_string(),
                y_label: m.clone(),
                series: vec![Series {
                    label: String::new(),
                    points: pts,
                    markers: true,
                }],
            });
            effects.push(Panel {
                title: format!("main effect of {p} on {m}"),
                x_label: (*p).to_string(),
                y_label: format!("mean {m}"),
                series: vec![Series {
                    label: String::new(),
                    points: levels.iter().map(|l| (l.parameter, l.metric)).collect(),
                    markers: false,
                }],
            });
        }
    }
    if !scatter.is_empty() {
        let svg = panels_svg("ahv study: scatter matrix", &scatter, cols, w, h)?;
        super::write_file(&out.join("scatter_matrix.svg"), svg.as_bytes())?;
        written.push("scatter_matrix.svg".to_string());
        let svg = panels_svg("ahv study: main effects", &effects, cols, w, h)?;
        super::write_file(&out.join("main_effects.svg"), svg.as_bytes())?;
        written.push("main_effects.svg".to_string());
    }
    let word = |s: crate::study::optimize::Sense| match s {
        crate::study::optimize::Sense::Maximize => "max",
        crate::study::optimize::Sense::Minimize => "min",
    };
    let pareto: Vec<Panel> = study
        .plots
        .pareto
        .iter()
        .map(|pp| {
            let pts = pairs(&pp.x, &pp.y);
            let front = pareto_front(&pts, (pp.x_sense, pp.y_sense));
            Panel {
                title: format!(
                    "Pareto front: {} {} / {} {}",
                    word(pp.x_sense),
                    pp.x,
                    word(pp.y_sense),
                    pp.y
                ),
                x_label: pp.x.clone(),
                y_label: pp.y.clone(),
                series: vec![
                    Series {
                        label: "designs".into(),
                        points: pts.clone(),
                        markers: true,
                    },
                    Series {
                        label: format!("non-dominated ({})", front.len()),
                        points: front.iter().map(|&i| pts[i]).collect(),
                        markers: false,
                    },
                ],
            }
        })
        .collect();
    if !pareto.is_empty() {
        let svg = panels_svg("ahv study: Pareto fronts", &pareto, 2, 520, 400)?;
        super::write_file(&out.join("pareto.svg"), svg.as_bytes())?;
        written.push("pareto.svg".to_string());
    }
    Ok(written)
}
