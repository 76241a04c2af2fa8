//! `ahv reproduce --quick`: the report's structure (sections, links, tables), not its floats.

use crate::common::{ahv, tmp};

#[test]
fn quick_reproduce_report_structure() {
    let dir = tmp();
    let out = dir.path().join("out");
    let run = ahv(&["reproduce", "--quick", "--out", out.to_str().unwrap()]);
    assert!(
        run.status.success(),
        "reproduce failed: {}",
        String::from_utf8_lossy(&run.stderr)
    );
    let report = std::fs::read_to_string(out.join("report.md")).expect("report.md written");
    for section in [
        "## Geometry (Fig. 1)",
        "## Aerodynamics (Figs. 3-4)",
        "## Scramjet (Fig. 6)",
        "## Fits (Table 5)",
        "## Trim, corridor and dynamics (Table 6, Fig. 7)",
        "## Verification (checks run live)",
        "## Readings of the paper's garbled equations",
        "## Differences from the paper",
        "## Timing",
    ] {
        assert!(
            report.contains(section),
            "report has the section {section:?}"
        );
    }
    // Every relative link resolves to a file beside the report.
    let mut links = 0;
    for piece in report.split("](").skip(1) {
        let target = piece.split(')').next().unwrap();
        if target.starts_with('#') || target.starts_with("http") {
            continue;
        }
        links += 1;
        assert!(out.join(target).is_file(), "link target {target} exists");
    }
    assert!(
        links >= 15,
        "the report links its figures and tables ({links} links)"
    );
    // The five figures of the paper plus time histories, as SVG.
    let svgs = report.matches(".svg)").count();
    assert!(svgs >= 6, "at least six SVG figures linked ({svgs})");
    // Tables: the RE table has all twelve coefficients; Table 6 rows for both models.
    for key in crate::common::MODEL_KEYS {
        assert!(report.contains(&format!("| {key} |")), "RE table row {key}");
    }
    assert_eq!(
        report.matches("| P1 |").count(),
        2,
        "trim tables for both models"
    );
    assert_eq!(report.matches("| P3 |").count(), 2);
    // The fixed-δT Mach trend of T_c: one row per δT, for both engines (two trend words).
    for phi in ["0.05", "0.1", "0.15", "0.25"] {
        let row = report
            .lines()
            .find(|l| l.starts_with(&format!("| {phi} | ")))
            .unwrap_or_else(|| panic!("trend row δT {phi}"));
        let words = ["rises", "falls", "mixed"]
            .iter()
            .map(|w| row.matches(&format!("| {w} |")).count())
            .sum::<usize>();
        assert_eq!(words, 2, "{row}");
    }
}
