//! The files of `ahv fit`: the model file, the Markdown report and its predicted-vs-data
//! figure.

use crate::fit::{FitAll, report_markdown};
use crate::plot::{Panel, Series, panels_svg};
use anyhow::Result;
use std::path::{Path, PathBuf};

/// The seed of the off-grid validation set of `ahv fit --report` and `ahv reproduce`.
pub const VALIDATION_SEED: u64 = 2011;

/// The predicted-vs-data figure beside a fit report: `<stem>-predicted.svg` in its folder.
pub fn predicted_svg_path(report: &Path) -> PathBuf {
    let stem = report
        .file_stem()
        .map_or("fit".to_string(), |s| s.to_string_lossy().into_owned());
    let svg_name = format!("{stem}-predicted.svg");
    report
        .parent()
        .map_or(PathBuf::from(&svg_name), |p| p.join(&svg_name))
}

/// Writes the model file `out` and, with `report`, the Markdown report (with `extra` Markdown
/// after its RE table) and its `<stem>-predicted.svg` beside it.
///
/// # Errors
/// A file that cannot be written, a drawing error.
pub fn write_outputs_with(
    all: &FitAll,
    out: &Path,
    report: Option<&Path>,
    extra: &str,
) -> Result<()> {
    super::write_file(out, all.model.to_json_string().as_bytes())?;
    if let Some(report) = report {
        let svg_path = predicted_svg_path(report);
        let svg_name = svg_path
            .file_name()
            .map_or(String::new(), |s| s.to_string_lossy().into_owned());
        super::write_file(&svg_path, predicted_svg(all)?.as_bytes())?;
        let mut md = report_markdown(
            all,
            &all.model.description.clone(),
            &[("predicted vs data".to_string(), svg_name)],
        );
        if !extra.is_empty() {
            // After the first table (before `## Warnings` / `## Coefficients`).
            let at = md.find("\n## ").map_or(md.len(), |k| k + 1);
            md.insert_str(at, &format!("{}\n", extra.trim_start_matches('\n')));
        }
        super::write_file(report, md.as_bytes())?;
    }
    Ok(())
}

/// Twelve scatter panels of fitted vs data values (at most 2000 points each, every k-th row).
fn predicted_svg(all: &FitAll) -> Result<String> {
    let panels: Vec<Panel> = all
        .fits
        .iter()
        .map(|o| {
            let n = o.data.len();
            let stride = n.div_ceil(2000).max(1);
            let points: Vec<(f64, f64)> = (0..n)
                .step_by(stride)
                .map(|i| (o.data[i], o.result.predicted[i]))
                .collect();
            let lo = o.data.iter().cloned().fold(f64::INFINITY, f64::min);
            let hi = o.data.iter().cloned().fold(f64::NEG_INFINITY, f64::max);
            Panel {
                title: format!(
                    "{} ({}), RE {}",
                    o.spec.name,
                    o.spec.equation,
                    o.result
                        .stats
                        .re_percent
                        .map_or("-".to_string(), |r| format!("{r:.2} %"))
                ),
                x_label: format!("data ({})", o.spec.target),
                y_label: "fit".to_string(),
                series: vec![
                    Series {
                        label: "rows".to_string(),
                        points,
                        markers: true,
                    },
                    Series {
                        label: "y = x".to_string(),
                        points: vec![(lo, lo), (hi, hi)],
                        markers: false,
                    },
                ],
            }
        })
        .collect();
    panels_svg("Fits of Eqs. 2-13: fitted vs data", &panels, 4, 380, 320)
}
