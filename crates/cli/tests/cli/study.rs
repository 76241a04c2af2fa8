//! `ahv study`: the table's structure, thread-count parity, resume after an interrupted run
//! (the last chunk deleted) to the same bytes, reuse of finished chunks, and bad input.

use crate::common::{ahv, tmp};
use std::path::Path;

/// Two designs (the default span and a longer one), one per chunk, one cruise point.
const STUDY: &str = r#"
[study]
base = "paper"
sampling = "grid"
fidelity = "quick"
chunk_designs = 1
[[parameter]]
path = "vehicle.wing.span_m"
values = [0.33, 0.36]
[metrics]
cruise = [[1788.2, 24.4]]
mach = [6]
"#;

fn run(study: &Path, out: &Path, threads: &str) -> String {
    let r = ahv(&[
        "study",
        "--study",
        study.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
        "--threads",
        threads,
    ]);
    assert!(
        r.status.success(),
        "ahv study failed: {}",
        String::from_utf8_lossy(&r.stderr)
    );
    String::from_utf8_lossy(&r.stdout).into_owned()
}

fn read(p: &Path) -> Vec<u8> {
    std::fs::read(p).unwrap_or_else(|e| panic!("{}: {e}", p.display()))
}

#[test]
fn study_runs_resumes_and_is_thread_independent() {
    let dir = tmp();
    let study = dir.path().join("span.toml");
    std::fs::write(&study, STUDY).unwrap();
    let (a, b) = (dir.path().join("a"), dir.path().join("b"));
    let said = run(&study, &a, "1");
    assert!(said.contains("2 designs (0 resumed"), "{said}");
    let csv = String::from_utf8(read(&a.join("designs.csv"))).unwrap();
    let lines: Vec<&str> = csv.lines().collect();
    assert_eq!(lines.len(), 3, "{csv}");
    let header: Vec<&str> = lines[0].split(',').collect();
    for col in [
        "design",
        "vehicle.wing.span_m",
        "max_l_over_d",
        "dcm_dalpha_per_deg",
        "dcn_dbeta_per_deg",
        "dcl_dbeta_per_deg",
        "trim_status_1",
        "alpha_deg_1",
        "de_deg_1",
        "phi_1",
        "short_period_pole_1",
        "inside_corridor_1",
        "isp_s_1",
        "fuel_flow_kg_s_1",
        "friction_share_1",
        "peak_heat_flux_w_m2_1",
        "peak_heat_flux_w_m2",
        "volume_m3",
        "wetted_area_m2",
        "corridor_area_m_s_km",
        "afterbody_share_1",
        "unstart_margin",
        "unstarted_points",
        "choked_points",
        "thrust_mach_slope_n_phi_0p1_mach_5_6",
        "thrust_mach_slope_n_phi_1_mach_6_7",
        "thrust_rises_at_falling_rate",
    ] {
        assert!(header.contains(&col), "column {col} in {header:?}");
    }
    assert_eq!(header[0], "design");
    assert_eq!(header[1], "vehicle.wing.span_m");
    assert_eq!(*header.last().unwrap(), "status");
    let col = |row: &str, name: &str| -> String {
        let k = header.iter().position(|h| *h == name).unwrap();
        row.split(',').nth(k).unwrap().to_string()
    };
    // The default vehicle (span 0.33 m) trims at Table 6 point 1, inside its corridor, with an
    // unstable short period (C_m,alpha > 0 as in the paper) and a directionally stable airframe.
    let base = lines[1];
    assert_eq!(col(base, "status"), "ok");
    assert_eq!(col(base, "trim_status_1"), "trimmed");
    assert_eq!(col(base, "inside_corridor_1"), "true");
    assert!(col(base, "short_period_pole_1").parse::<f64>().unwrap() > 0.0);
    assert!(col(base, "dcn_dbeta_per_deg").parse::<f64>().unwrap() > 0.0);
    assert!(col(base, "isp_s_1").parse::<f64>().unwrap() > 0.0);
    // The engine metrics of today's engine (issue 27): the afterbody gives a fifth of the
    // thrust at the trim, no row of the quick Table 3 grid unstarts, and T_c does not rise at a
    // falling rate at every δT (it falls with Mach at δT 1: a negative slope).
    let share = col(base, "afterbody_share_1").parse::<f64>().unwrap();
    assert!(share > 0.1 && share < 0.35, "afterbody share {share}");
    assert_eq!(col(base, "unstarted_points"), "0");
    let margin = col(base, "unstart_margin").parse::<f64>().unwrap();
    assert!(margin > 0.0 && margin <= 1.0, "{margin}");
    assert!(
        col(base, "thrust_mach_slope_n_phi_0p1_mach_5_6")
            .parse::<f64>()
            .unwrap()
            > 0.0
    );
    assert!(
        col(base, "thrust_mach_slope_n_phi_1_mach_6_7")
            .parse::<f64>()
            .unwrap()
            < 0.0
    );
    assert_eq!(col(base, "thrust_rises_at_falling_rate"), "false");
    // A longer span adds wetted area.
    let wet = |row: &str| col(row, "wetted_area_m2").parse::<f64>().unwrap();
    assert!(wet(lines[2]) > wet(base));
    // Skin friction is a part of the cruise drag (a slender vehicle at 24 km: a tenth to a
    // half), and the peak heating is the stagnation point's order of magnitude (Sutton–Graves
    // at the 1 ft nose, 1788 m/s, 24.4 km: 3.5e5 W/m²; Fay–Riddell on a hot, radiating wall
    // less), the same for both designs (the nose does not change with the span).
    let share = col(base, "friction_share_1").parse::<f64>().unwrap();
    assert!(share > 0.05 && share < 0.6, "friction share {share}");
    let peak = col(base, "peak_heat_flux_w_m2_1").parse::<f64>().unwrap();
    assert!(peak > 5e4 && peak < 1e6, "peak heat flux {peak}");
    assert_eq!(
        col(base, "peak_heat_flux_w_m2"),
        col(base, "peak_heat_flux_w_m2_1")
    );
    // The figures: well-formed SVG documents with one panel per parameter and metric.
    for (name, marker) in [
        (
            "scatter_matrix.svg",
            "friction_share_1 vs vehicle.wing.span_m",
        ),
        (
            "main_effects.svg",
            "main effect of vehicle.wing.span_m on max_l_over_d",
        ),
        (
            "pareto.svg",
            "Pareto front: max max_l_over_d / max volume_m3",
        ),
    ] {
        let svg = String::from_utf8(read(&a.join(name))).unwrap();
        assert!(
            svg.starts_with("<svg") && svg.trim_end().ends_with("</svg>"),
            "{name}"
        );
        assert!(svg.contains(marker), "{name}: {marker}");
        assert_eq!(svg.matches("<svg").count(), 1, "{name}");
    }
    assert!(said.contains("pareto.svg"), "{said}");
    let json: serde_json::Value = serde_json::from_slice(&read(&a.join("study.json"))).unwrap();
    assert_eq!(json["counts"]["ok"], 2);
    assert_eq!(json["designs"].as_array().unwrap().len(), 2);
    assert_eq!(json["columns"].as_array().unwrap().len(), header.len());

    // Two threads: the same bytes.
    run(&study, &b, "2");
    assert_eq!(read(&a.join("designs.csv")), read(&b.join("designs.csv")));
    assert_eq!(read(&a.join("study.json")), read(&b.join("study.json")));

    // An interrupted run: the last chunk and the table are missing. The rerun recomputes only
    // the missing design (chunk 0 is reused: a marker put into it shows in the table) ...
    let c0 = b.join("chunks").join("chunk_000000.json");
    let c1 = b.join("chunks").join("chunk_000001.json");
    let original = String::from_utf8(read(&c0)).unwrap();
    let volume = col(base, "volume_m3");
    let marked = original.replace(&format!("\"volume_m3\":{volume}"), "\"volume_m3\":1234.5");
    assert_ne!(marked, original, "the chunk holds the volume");
    std::fs::write(&c0, &marked).unwrap();
    std::fs::remove_file(&c1).unwrap();
    std::fs::remove_file(b.join("designs.csv")).unwrap();
    let said = run(&study, &b, "2");
    assert!(said.contains("2 designs (1 resumed"), "{said}");
    let resumed = String::from_utf8(read(&b.join("designs.csv"))).unwrap();
    assert!(resumed.lines().nth(1).unwrap().contains(",1234.5,"));
    assert_eq!(
        resumed.lines().nth(2),
        csv.lines().nth(2),
        "design 1 recomputed"
    );
    // ... and with the chunk as it was, the rerun computes nothing and gives the same bytes.
    std::fs::write(&c0, &original).unwrap();
    let said = run(&study, &b, "1");
    assert!(said.contains("2 designs (2 resumed"), "{said}");
    assert_eq!(read(&a.join("designs.csv")), read(&b.join("designs.csv")));
    assert_eq!(read(&a.join("study.json")), read(&b.join("study.json")));

    // Another study on the same folder is refused (exit 2), naming the plan.
    let other = dir.path().join("other.toml");
    std::fs::write(&other, STUDY.replace("0.36", "0.37")).unwrap();
    let r = ahv(&[
        "study",
        "--study",
        other.to_str().unwrap(),
        "--out",
        b.to_str().unwrap(),
    ]);
    assert_eq!(r.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&r.stderr).contains("another study"));
}

#[test]
fn bad_study_files_are_input_errors_naming_the_field() {
    let dir = tmp();
    let study = dir.path().join("bad.toml");
    std::fs::write(
        &study,
        "[study]\nsampling = \"lhs\"\n[[parameter]]\npath = \"vehicle.wing.nope\"\nrange = [1, 0]\n",
    )
    .unwrap();
    let out = dir.path().join("out");
    let r = ahv(&[
        "study",
        "--study",
        study.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_eq!(r.status.code(), Some(2));
    let err = String::from_utf8_lossy(&r.stderr);
    for f in ["study.designs", "parameter[0].path", "parameter[0].range"] {
        assert!(err.contains(f), "{f} in {err}");
    }
    assert!(!out.exists(), "nothing written for a bad study");
    let r = ahv(&["study", "--help"]);
    assert!(r.status.success());
    let help = String::from_utf8_lossy(&r.stdout);
    for word in ["sampling", "fidelity", "chunks/", "resume", "designs.csv"] {
        assert!(help.contains(word), "--help mentions {word}");
    }
}

#[test]
fn sensitivity_of_the_wetted_area_to_the_span_is_the_wings_perimeter_law() {
    // Two thin double-wedge wings: wetted area = 2 wings x 2 sides x b (c_root + c_tip)/2 x
    // sec(atan(t/c)) + faces that do not depend on the span b, so dA/db = 2 (c_root + c_tip)
    // sqrt(1 + (t/c)^2) = 2 x 1.4989 x 1.0002 = 2.99840 m^2/m (default wing: 0.94 / 0.5589 m,
    // t/c 0.02). Faceting of the ruled faces between the leading edge and the ridge adds
    // O((t (c_root - c_tip) / 2b)^2) ~ 1e-4: tolerance 2e-3 relative.
    let dir = tmp();
    let study = dir.path().join("span.toml");
    std::fs::write(
        &study,
        STUDY.replace("values = [0.33, 0.36]", "range = [0.30, 0.40]"),
    )
    .unwrap();
    let r = ahv(&[
        "study",
        "sensitivity",
        "--study",
        study.to_str().unwrap(),
        "--metric",
        "wetted_area_m2",
        "--steps",
        "0.1,0.05",
        "--json",
    ]);
    assert!(r.status.success(), "{}", String::from_utf8_lossy(&r.stderr));
    let v: serde_json::Value = serde_json::from_slice(&r.stdout).unwrap();
    assert_eq!(
        v["parameters"]["vehicle.wing.span_m"], 0.33,
        "the base span"
    );
    let s = &v["sensitivities"][0];
    assert_eq!(s["parameter"], "vehicle.wing.span_m");
    assert_eq!(s["metric"], "wetted_area_m2");
    assert_eq!(s["steps"].as_array().unwrap().len(), 2);
    let want = 2.0 * (0.94 + 0.5589) * (1.0f64 + 0.02 * 0.02).sqrt();
    let d = s["derivative"].as_f64().unwrap();
    assert!((d / want - 1.0).abs() < 2e-3, "dA/db {d} vs {want}");
    // The area is linear in the span: the two steps agree.
    assert!(s["relative_change"].as_f64().unwrap() < 1e-6, "{s}");
    // An unknown metric is an input error listing the columns.
    let r = ahv(&[
        "study",
        "sensitivity",
        "--study",
        study.to_str().unwrap(),
        "--metric",
        "lift",
    ]);
    assert_eq!(r.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&r.stderr).contains("wetted_area_m2"));
}

#[test]
fn optimize_improves_on_the_base_under_constraints() {
    // Maximum L/D grows with the wing span on this vehicle (a longer wing, more lift for its
    // drag): the search must move the span up from 0.33 m while the vehicle still trims at the
    // cruise point and stays directionally stable.
    let dir = tmp();
    let study = dir.path().join("opt.toml");
    std::fs::write(
        &study,
        STUDY.replace("values = [0.33, 0.36]", "range = [0.30, 0.40]")
            + "[optimize]\nobjective = \"max_l_over_d\"\nsense = \"maximize\"\n\
               constraints = [\"trim_status_1 == trimmed\", \"dcn_dbeta_per_deg > 0\"]\n\
               max_evaluations = 5\n",
    )
    .unwrap();
    let out = dir.path().join("opt");
    let r = ahv(&[
        "study",
        "optimize",
        "--study",
        study.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(r.status.success(), "{}", String::from_utf8_lossy(&r.stderr));
    let v: serde_json::Value = serde_json::from_slice(&read(&out.join("optimize.json"))).unwrap();
    assert_eq!(
        v["improved"],
        true,
        "{}",
        String::from_utf8_lossy(&r.stdout)
    );
    assert_eq!(v["base_feasible"], true);
    assert_eq!(v["history"].as_array().unwrap().len(), 5);
    let span = v["optimum"]["parameters"][0].as_f64().unwrap();
    assert!(span > 0.33 && span <= 0.40, "{span}");
    let report = String::from_utf8(read(&out.join("optimize.md"))).unwrap();
    assert!(
        report.contains("improves `max_l_over_d` over the base vehicle"),
        "{report}"
    );
    assert!(report.contains("## The optimum beside the base vehicle"));
    assert!(
        report.contains("| `trim_status_1 == trimmed` | holds | holds |"),
        "{report}"
    );
    let toml_text = String::from_utf8(read(&out.join("optimum.toml"))).unwrap();
    assert!(
        toml_text.contains(&format!("span_m = {span}")),
        "{toml_text}"
    );
    // Without an [optimize] section: an input error.
    std::fs::write(&study, STUDY).unwrap();
    let r = ahv(&[
        "study",
        "optimize",
        "--study",
        study.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_eq!(r.status.code(), Some(2));
}
