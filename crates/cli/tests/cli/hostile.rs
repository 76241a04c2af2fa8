//! Issue 28: the faults of the fuzz campaign, rerun through the binary: each ends in exit 2
//! naming the field (or a finite answer with a warning), and a failed run leaves no file.

use crate::common::{ahv, ahv_json, tmp};
use crate::dynamics::paper_model;

fn stderr(o: &std::process::Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

#[test]
fn a_validity_box_with_min_above_max_is_exit_2_for_every_command() {
    let d = tmp();
    let m = paper_model(d.path());
    let mut v: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&m).unwrap()).unwrap();
    v["validity"]["dr_deg"] = serde_json::json!({"min": 1, "max": 0});
    let bad = d.path().join("bad.json");
    std::fs::write(&bad, v.to_string()).unwrap();
    let b = bad.to_str().unwrap();
    let out = d.path().join("s.mcap");
    for args in [
        vec![
            "model",
            "eval",
            "--model",
            b,
            "--mach",
            "6",
            "--alpha",
            "2",
            "--altitude-km",
            "30",
        ],
        vec![
            "trim",
            "--model",
            b,
            "--speed-m-s",
            "1788.2",
            "--altitude-km",
            "24.4",
        ],
        vec![
            "simulate",
            "--model",
            b,
            "--speed-m-s",
            "1788.2",
            "--altitude-km",
            "24.4",
            "--duration-s",
            "1",
            "--out",
            out.to_str().unwrap(),
        ],
    ] {
        let o = ahv(&args);
        assert_eq!(o.status.code(), Some(2), "{args:?}: {}", stderr(&o));
        assert!(stderr(&o).contains("validity.dr_deg"), "{}", stderr(&o));
    }
    assert!(!out.exists());
}

#[test]
fn a_coefficient_of_100000_terms_is_exit_2_not_a_stack_overflow() {
    let d = tmp();
    let c = vec!["0.0001*alpha"; 100_000].join(" + ");
    let file = serde_json::json!({
        "format": "ahv-model/2", "name": "long", "angles": "rad",
        "vehicle": {"mass_kg": 671.33, "s_m2": 0.2986, "c_m": 0.3732, "b_m": 0.8,
                    "ix_kg_m2": 34.13, "iy_kg_m2": 1040, "iz_kg_m2": 1034, "ixz_kg_m2": 0},
        "coefficients": {"c_lift": c, "c_drag": "0.645*alpha^2 + 0.003772"}
    });
    let p = d.path().join("long.json");
    std::fs::write(&p, file.to_string()).unwrap();
    let o = ahv(&[
        "trim",
        "--model",
        p.to_str().unwrap(),
        "--speed-m-s",
        "1788.2",
        "--altitude-km",
        "24.4",
    ]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    let e = stderr(&o);
    assert!(
        e.contains("coefficients.c_lift") && e.contains("50000 operations"),
        "{e}"
    );
    assert!(
        e.len() < 1000,
        "the message quotes the whole text: {} bytes",
        e.len()
    );
}

#[test]
fn viscous_options_that_gave_nan_are_exit_2() {
    let base = [
        "aero",
        "point",
        "--mach",
        "6",
        "--alpha",
        "2",
        "--altitude-km",
        "25",
        "--viscous",
    ];
    for (flag, v) in [
        ("--wall-temperature-k", "1e-300"),
        ("--nose-radius-m", "5e-324"),
        ("--emissivity", "1e-300"),
    ] {
        let mut args = base.to_vec();
        args.extend([flag, v]);
        let o = ahv(&args);
        assert_eq!(o.status.code(), Some(2), "{flag} {v}: {}", stderr(&o));
        let field = flag.trim_start_matches("--").replace('-', "_");
        let e = stderr(&o);
        assert!(e.contains(&field) || e.contains(flag), "{e}");
    }
    // The lower ends of the documented ranges: finite coefficients.
    let mut args = base.to_vec();
    args.extend([
        "--wall-temperature-k",
        "50",
        "--nose-radius-m",
        "0.0001",
        "--json",
    ]);
    let v = ahv_json(&args);
    for k in ["c_lift", "c_drag", "c_pitch", "stagnation_heat_flux_w_m2"] {
        assert!(v[k].as_f64().is_some_and(f64::is_finite), "{k}: {}", v[k]);
    }
    let help = String::from_utf8_lossy(&ahv(&["aero", "point", "--help"]).stdout).into_owned();
    assert!(
        help.contains("50 to 5000") && help.contains("0.0001 to 10"),
        "{help}"
    );
}

#[test]
fn a_config_with_a_tiny_area_fails_config_check() {
    let d = tmp();
    let text = String::from_utf8(ahv(&["config", "default"]).stdout).unwrap();
    let bad = text.replacen("s_m2 = 0.2986", "s_m2 = 5e-324", 1);
    assert_ne!(bad, text);
    let p = d.path().join("v.toml");
    std::fs::write(&p, bad).unwrap();
    let o = ahv(&["config", "check", p.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(2));
    let all = format!("{}{}", String::from_utf8_lossy(&o.stdout), stderr(&o));
    assert!(all.contains("vehicle.reference.s_m2"), "{all}");
}

#[test]
fn non_finite_simulation_options_are_exit_2_and_leave_no_log() {
    let d = tmp();
    let m = paper_model(d.path());
    let out = d.path().join("s.mcap");
    let o = out.to_str().unwrap();
    for extra in [
        vec!["--step-time-s", "nan"],
        vec!["--ramp-s", "inf"],
        vec!["--q-max-pa", "1e309"],
        vec!["--heating-max-w-m2", "nan"],
        vec!["--monte-carlo", "0"],
        vec!["--monte-carlo", "3", "--sigma-lift=-1"],
    ] {
        let mut args = vec![
            "simulate",
            "--model",
            &m,
            "--speed-m-s",
            "1788.2",
            "--altitude-km",
            "24.4",
            "--duration-s",
            "0.5",
            "--out",
            o,
        ];
        args.extend(&extra);
        let r = ahv(&args);
        assert_eq!(r.status.code(), Some(2), "{extra:?}: {}", stderr(&r));
        let field = extra[0].trim_start_matches("--").replace('-', "_");
        let e = stderr(&r);
        assert!(
            e.contains(&field)
                || (field == "monte_carlo" && e.contains("runs"))
                || (field == "monte_carlo" && e.contains("sigma")),
            "{e}"
        );
        assert!(!out.exists(), "{extra:?} left the log");
    }
}

#[test]
fn a_bad_corridor_check_point_leaves_no_csv() {
    let d = tmp();
    let m = paper_model(d.path());
    let out = d.path().join("c.csv");
    let o = ahv(&[
        "corridor",
        "--model",
        &m,
        "--speed-m-s",
        "1700:1800:100",
        "--altitude-km",
        "24:25:1",
        "--check",
        "-1,24",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert!(stderr(&o).contains("speed_m_s"));
    assert!(!out.exists());
}

#[test]
fn a_study_with_an_overflowing_range_is_exit_2_and_leaves_no_folder() {
    let d = tmp();
    let study = d.path().join("s.toml");
    std::fs::write(
        &study,
        "[study]\nbase = \"paper\"\nsampling = \"lhs\"\ndesigns = 2\nfidelity = \"quick\"\n\
         [[parameter]]\npath = \"vehicle.wing.span_m\"\nrange = [-1e308, 1e308]\n",
    )
    .unwrap();
    let out = d.path().join("out");
    let o = ahv(&[
        "study",
        "--study",
        study.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert!(stderr(&o).contains("parameter[0].range"), "{}", stderr(&o));
    assert!(!out.exists(), "the failed study left {}", out.display());
}

#[test]
fn stl_truncated_is_exit_2_and_open_runs_with_a_warning() {
    let d = tmp();
    let tet = "solid t\n\
        facet normal 0 0 -1\n outer loop\n vertex 0 0 0\n vertex 0 1 0\n vertex 1 0 0\n endloop\n endfacet\n\
        facet normal 0 -1 0\n outer loop\n vertex 0 0 0\n vertex 1 0 0\n vertex 0 0 1\n endloop\n endfacet\n\
        facet normal -1 0 0\n outer loop\n vertex 0 0 0\n vertex 0 0 1\n vertex 0 1 0\n endloop\n endfacet\n\
        facet normal 1 1 1\n outer loop\n vertex 1 0 0\n vertex 0 1 0\n vertex 0 0 1\n endloop\n endfacet\n\
        endsolid t\n";
    let cut = d.path().join("cut.stl");
    std::fs::write(&cut, &tet[..tet.len() - 40]).unwrap();
    let point = |p: &std::path::Path| {
        ahv(&[
            "aero",
            "point",
            "--mesh",
            p.to_str().unwrap(),
            "--mach",
            "6",
            "--alpha",
            "2",
            "--json",
        ])
    };
    let o = point(&cut);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert!(stderr(&o).contains("truncated"), "{}", stderr(&o));
    // One triangle: open, three boundary edges; it runs, and says so twice.
    let one = d.path().join("one.stl");
    let end = tet.find("facet normal 0 -1 0").unwrap();
    std::fs::write(&one, format!("{}endsolid t\n", &tet[..end])).unwrap();
    let o = point(&one);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(
        stderr(&o).contains("warning: mesh mesh: open surface: 3 boundary edge"),
        "{}",
        stderr(&o)
    );
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert!(
        v["warnings"][0]
            .as_str()
            .unwrap()
            .contains("3 boundary edge"),
        "{v}"
    );
}

#[test]
fn progress_lines_are_off_with_quiet_and_for_short_work() {
    // Short work prints no progress line (the first comes after 5 s) and --quiet is accepted
    // by every subcommand. (Inside the model's altitudes, 25-35 km: a warning is a result, not
    // progress, and --quiet keeps it.)
    let o = ahv(&["--quiet", "atmosphere", "--altitude-km", "20"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let d = tmp();
    let m = paper_model(d.path());
    let out = d.path().join("c.csv");
    let o = ahv(&[
        "corridor",
        "--model",
        &m,
        "--speed-m-s",
        "1700:1800:100",
        "--altitude-km",
        "25:26:1",
        "--out",
        out.to_str().unwrap(),
        "-q",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(stderr(&o).is_empty(), "{}", stderr(&o));
}
