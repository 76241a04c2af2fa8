//! CLI tests for `ahv atmosphere`, `trim`, `corridor`, `linearize`, `simulate`: exit codes,
//! `--help`, one JSON object on stdout, CSV header, thread parity, MCAP output.

use crate::common::{ahv, ahv_json, tmp};

pub(crate) fn paper_model(dir: &std::path::Path) -> String {
    let p = dir.join("paper.json");
    let out = ahv(&["model", "paper", "--out", p.to_str().unwrap()]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    p.to_str().unwrap().to_string()
}

#[test]
fn help_teaches() {
    for sub in ["atmosphere", "trim", "corridor", "linearize", "simulate"] {
        let out = ahv(&[sub, "--help"]);
        assert!(out.status.success());
        let text = String::from_utf8_lossy(&out.stdout);
        assert!(text.contains("Example"), "{sub} --help has examples");
    }
}

#[test]
fn atmosphere_json_and_range_error() {
    let v = ahv_json(&["atmosphere", "--altitude-km", "25", "--json"]);
    // dynamics.md §3: 2549.22 Pa at 25 km.
    assert!((v["pressure_pa"].as_f64().unwrap() / 2549.22 - 1.0).abs() < 1e-5);
    for k in ["temperature_k", "density_kg_m3", "speed_of_sound_m_s"] {
        assert!(v[k].is_number(), "{k}");
    }
    let out = ahv(&["atmosphere", "--altitude-km", "90", "--json"]);
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("86"));
}

#[test]
fn trim_point_1_and_point_3_status() {
    let d = tmp();
    let m = paper_model(d.path());
    let v = ahv_json(&[
        "trim",
        "--model",
        &m,
        "--speed-m-s",
        "1788.2",
        "--altitude-km",
        "24.4",
        "--json",
    ]);
    assert_eq!(v["status"], "trimmed");
    assert!((v["alpha_deg"].as_f64().unwrap() - 1.941).abs() < 1e-3);
    assert!((v["de_deg"].as_f64().unwrap() + 1.995).abs() < 1e-3);
    assert!((v["phi"].as_f64().unwrap() - 0.3846).abs() < 1e-4);
    assert!(v["residual"].as_f64().unwrap() < 1e-8);
    assert_eq!(v["other_equilibria"], true);
    for k in ["mach", "dynamic_pressure_pa", "heating_w_m2"] {
        assert!(v[k].is_number());
    }
    let v = ahv_json(&[
        "trim",
        "--model",
        &m,
        "--speed-m-s",
        "1963.8",
        "--altitude-km",
        "30.5",
        "--json",
    ]);
    assert_eq!(v["status"], "no_equilibrium");
    assert!(v["alpha_deg"].is_null());
    // Inside the paper model's box (Table 3): no warning.
    assert_eq!(v["warnings"], serde_json::json!([]));
    // Point 1 (24.4 km) lies below Table 3's 25-35 km: the report and stderr say so, and the
    // status stays `trimmed` (a warning, not a failure).
    let out = ahv(&[
        "trim",
        "--model",
        &m,
        "--speed-m-s",
        "1788.2",
        "--altitude-km",
        "24.4",
        "--json",
    ]);
    assert!(out.status.success());
    let want = "altitude_km = 24.4 outside the model's validity 25 to 35";
    assert!(
        String::from_utf8_lossy(&out.stderr).contains(&format!("warning: {want}")),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert!(v["warnings"][0].as_str().unwrap().starts_with(want));
    assert_eq!(v["status"], "trimmed");
    let out = ahv(&[
        "trim",
        "--model",
        &m,
        "--speed-m-s",
        "-3",
        "--altitude-km",
        "24.4",
    ]);
    assert_eq!(out.status.code(), Some(2));
}

#[test]
fn corridor_csv_checks_and_thread_parity() {
    let d = tmp();
    let m = paper_model(d.path());
    let run = |threads: &str, name: &str| {
        let out = d.path().join(name);
        let svg = d.path().join(format!("{name}.svg"));
        let v = ahv_json(&[
            "corridor",
            "--model",
            &m,
            "--speed-m-s",
            "1700:1900:100",
            "--altitude-km",
            "23:26:1",
            "--out",
            out.to_str().unwrap(),
            "--plot",
            svg.to_str().unwrap(),
            "--check",
            "paper",
            "--check",
            "1800,25",
            "--threads",
            threads,
            "--json",
        ]);
        (
            v,
            std::fs::read(out).unwrap(),
            std::fs::read_to_string(svg).unwrap(),
        )
    };
    let (v, csv1, svg) = run("1", "c1.csv");
    let (_, csv2, _) = run("2", "c2.csv");
    assert_eq!(csv1, csv2, "byte-identical for any thread count");
    let text = String::from_utf8(csv1).unwrap();
    assert!(text.starts_with("speed_m_s,altitude_km,mach,status,alpha_deg,de_deg,phi,"));
    assert_eq!(text.lines().count(), 1 + 3 * 4);
    assert!(svg.starts_with("<svg") && svg.contains("dynamic_pressure limit"));
    let checks = v["checks"].as_array().unwrap();
    assert_eq!(checks.len(), 4);
    assert_eq!(checks[0]["inside"], true);
    assert_eq!(checks[1]["inside"], true);
    assert_eq!(checks[2]["inside"], false);
    assert!(
        checks[2]["violated"]
            .as_array()
            .unwrap()
            .iter()
            .any(|x| x == "equilibrium")
    );
    let bad = ahv(&[
        "corridor", "--model", &m, "--out", "x.csv", "--check", "oops",
    ]);
    assert_eq!(bad.status.code(), Some(2));
}

#[test]
fn corridor_with_the_scramjet_operability() {
    // `--engine default` on the paper's model: where its trim needs more δT than the default
    // scramjet takes before choking, Eq. 48 fails (`speed`); elsewhere the rows are unchanged.
    // `engine_operable` is empty exactly where there is no trim.
    let d = tmp();
    let m = paper_model(d.path());
    let run = |engine: bool, name: &str| {
        let out = d.path().join(name);
        let mut args = vec![
            "corridor",
            "--model",
            &m,
            "--speed-m-s",
            "1700:1900:100",
            "--altitude-km",
            "23:26:1",
            "--out",
            out.to_str().unwrap(),
            "--json",
        ];
        if engine {
            args.extend(["--engine", "default"]);
        }
        ahv_json(&args);
        std::fs::read_to_string(out).unwrap()
    };
    let (plain, with) = (run(false, "p.csv"), run(true, "e.csv"));
    let header: Vec<&str> = with.lines().next().unwrap().split(',').collect();
    assert_eq!(header.last(), Some(&"engine_operable"));
    let (mut runs, mut stops) = (0, 0);
    for (a, b) in plain.lines().zip(with.lines()).skip(1) {
        let (fa, fb): (Vec<&str>, Vec<&str>) = (a.split(',').collect(), b.split(',').collect());
        assert_eq!(fa[..10], fb[..10], "same trims");
        assert_eq!(fa.last(), Some(&""), "no engine, no column value");
        let trimmed = !fb[4].is_empty();
        match *fb.last().unwrap() {
            "true" => {
                runs += 1;
                assert_eq!(fa[..fa.len() - 1], fb[..fb.len() - 1], "{b}");
            }
            "false" => {
                stops += 1;
                assert!(trimmed);
                assert_eq!(
                    (fb[14], fb[17]),
                    ("false", "false"),
                    "eq48_speed, inside: {b}"
                );
                assert!(fb[18].split(';').any(|v| v == "speed"), "{b}");
            }
            other => assert!(other.is_empty() && !trimmed, "{b}"),
        }
    }
    assert!(runs + stops > 0);
    let bad = ahv(&[
        "corridor",
        "--model",
        &m,
        "--out",
        "x.csv",
        "--engine",
        "/no/such/file.toml",
    ]);
    assert_eq!(
        bad.status.code(),
        Some(2),
        "an unreadable vehicle file is bad input"
    );
    assert!(String::from_utf8_lossy(&bad.stderr).contains("/no/such/file.toml"));
}

#[test]
fn corridor_heating_edge_from_the_vehicle() {
    // `--heating vehicle`: Fay–Riddell at the default vehicle's nose radius (0.3048 m), the
    // same bytes as `--heating fay-riddell --nose-radius-m 0.3048`; the heating column is the
    // model's rate and eq50_heating holds exactly where it is within --heating-max-w-m2.
    let d = tmp();
    let m = paper_model(d.path());
    let run = |extra: &[&str], name: &str| {
        let out = d.path().join(name);
        let mut args = vec![
            "corridor",
            "--model",
            &m,
            "--speed-m-s",
            "1700:2100:200",
            "--altitude-km",
            "22:30:2",
            "--heating-max-w-m2",
            "4e5",
            "--out",
            out.to_str().unwrap(),
            "--json",
        ];
        args.extend(extra);
        ahv_json(&args);
        std::fs::read_to_string(out).unwrap()
    };
    let veh = run(&["--heating", "vehicle"], "v.csv");
    let fr = run(
        &["--heating", "fay-riddell", "--nose-radius-m", "0.3048"],
        "f.csv",
    );
    let eq50 = run(&["--heating", "eq50"], "p.csv");
    assert_eq!(veh, fr);
    assert_ne!(veh, eq50);
    let header: Vec<&str> = veh.lines().next().unwrap().split(',').collect();
    let (iq, ih) = (
        header.iter().position(|h| *h == "heating_w_m2").unwrap(),
        header.iter().position(|h| *h == "eq50_heating").unwrap(),
    );
    let (mut held, mut failed) = (0, 0);
    for line in veh.lines().skip(1) {
        let f: Vec<&str> = line.split(',').collect();
        let Ok(q) = f[iq].parse::<f64>() else {
            continue;
        };
        assert!(q.is_finite() && q > 0.0, "{line}");
        match f[ih] {
            "true" => {
                held += 1;
                assert!(q <= 4e5, "{line}")
            }
            "false" => {
                failed += 1;
                assert!(q > 4e5, "{line}")
            }
            other => panic!("{other}: {line}"),
        }
    }
    assert!(held > 0 && failed > 0, "{held} {failed}");
    let bad = ahv(&[
        "corridor",
        "--model",
        &m,
        "--out",
        "x.csv",
        "--heating",
        "vehicle",
        "--heating-vehicle",
        "/no/such/vehicle.toml",
    ]);
    assert_eq!(bad.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&bad.stderr).contains("/no/such/vehicle.toml"));
}

#[test]
fn linearize_json() {
    let d = tmp();
    let m = paper_model(d.path());
    let v = ahv_json(&[
        "linearize",
        "--model",
        &m,
        "--speed-m-s",
        "1788.2",
        "--altitude-km",
        "24.4",
        "--json",
    ]);
    assert_eq!(v["states"].as_array().unwrap().len(), 12);
    assert_eq!(v["inputs"].as_array().unwrap().len(), 4);
    assert_eq!(v["a"].as_array().unwrap().len(), 12);
    assert_eq!(v["b"][0].as_array().unwrap().len(), 4);
    let ev = v["eigenvalues"].as_array().unwrap();
    assert_eq!(ev.len(), 12);
    let max_re = ev
        .iter()
        .map(|e| e[0].as_f64().unwrap())
        .fold(f64::MIN, f64::max);
    // Short-period pole within 10 % of +5.5 1/s.
    assert!((max_re / 5.5 - 1.0).abs() < 0.1, "{max_re}");
}

#[test]
fn simulate_writes_mcap_and_diverging_run_stops() {
    let d = tmp();
    let m = paper_model(d.path());
    let out = d.path().join("f.mcap");
    let v = ahv_json(&[
        "simulate",
        "--model",
        &m,
        "--speed-m-s",
        "1788.2",
        "--altitude-km",
        "24.4",
        "--duration-s",
        "2",
        "--doublet",
        "de:0.5:0.5:0.2",
        "--out",
        out.to_str().unwrap(),
        "--json",
    ]);
    assert_eq!(v["status"], "completed");
    let bytes = std::fs::read(&out).unwrap();
    assert_eq!(&bytes[..8], b"\x89MCAP0\r\n");
    let out2 = d.path().join("open.mcap");
    let v = ahv_json(&[
        "simulate",
        "--model",
        &m,
        "--speed-m-s",
        "1788.2",
        "--altitude-km",
        "24.4",
        "--duration-s",
        "20",
        "--controller",
        "none",
        "--step",
        "de:0:0.1:0.1",
        "--out",
        out2.to_str().unwrap(),
        "--json",
    ]);
    assert_eq!(v["status"], "left_model_range");
    assert!(v["t_end_s"].as_f64().unwrap() < 20.0);
    let bytes = std::fs::read(&out2).unwrap();
    assert_eq!(
        &bytes[bytes.len() - 8..],
        b"\x89MCAP0\r\n",
        "the file is finished (footer magic)"
    );
}
