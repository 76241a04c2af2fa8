//! CLI tests for `ahv engine`: help, the point JSON contract, statuses, exit codes, the sweep
//! CSV header, thread-count parity (bytes) and the Fig. 6 plot.

use crate::common::{ahv, ahv_json, tmp};

const CONTRACT_HEADER: &str = "mach,alpha_deg,beta_deg,altitude_km,phi,c_thrust_c,c_thrust_n,c_lift_e,c_drag_e,c_pitch_e,fuel_flow_kg_s,status";

#[test]
fn help_teaches_every_subcommand() {
    for sub in ["point", "sweep", "plot"] {
        let out = ahv(&["engine", sub, "--help"]);
        assert!(out.status.success(), "engine {sub} --help");
        let text = String::from_utf8_lossy(&out.stdout);
        assert!(
            text.contains("Example"),
            "engine {sub} --help has an example"
        );
    }
    let text = String::from_utf8_lossy(&ahv(&["engine", "point", "--help"]).stdout).to_string();
    assert!(text.contains("[deg]") && text.contains("[km]"));
}

#[test]
fn point_json_contract() {
    let v = ahv_json(&[
        "engine",
        "point",
        "--mach",
        "6",
        "--alpha",
        "0",
        "--beta",
        "0",
        "--altitude-km",
        "30",
        "--phi",
        "0.3",
        "--json",
    ]);
    assert_eq!(v["status"], "ok");
    for key in [
        "air_mass_flow_kg_s",
        "fuel_flow_kg_s",
        "thrust_uninstalled_n",
        "thrust_afterbody_n",
        "thrust_n",
        "isp_s",
        "c_thrust_c",
        "c_thrust_n",
        "c_lift_e",
        "c_drag_e",
        "c_pitch_e",
    ] {
        assert!(v[key].is_number(), "{key} is a number");
    }
    let names: Vec<&str> = v["stations"]
        .as_array()
        .unwrap()
        .iter()
        .map(|s| s["name"].as_str().unwrap())
        .collect();
    let order = [
        "freestream",
        "ramp1",
        "ramp2",
        "combustor_inlet",
        "combustor_exit",
        "nozzle_exit",
    ];
    let pos: Vec<usize> = order
        .iter()
        .map(|n| names.iter().position(|m| m == n).unwrap())
        .collect();
    assert!(pos.windows(2).all(|w| w[0] < w[1]), "flow order {names:?}");
    for s in v["stations"].as_array().unwrap() {
        for k in ["mach", "p_pa", "t_k"] {
            assert!(s[k].is_number());
        }
    }
    // Behind the ramps at Mach 6: M 4.7563 (scramjet.md §2).
    let ramp2 = &v["stations"][pos[2]];
    assert!((ramp2["mach"].as_f64().unwrap() - 4.7563).abs() < 1e-3);
}

#[test]
fn choked_point_has_nulls_not_nan() {
    // The perfect-gas level chokes at δT 1 (the dual-mode default runs on, in ram mode).
    let dir = tmp();
    let perfect = dir.path().join("perfect.toml");
    std::fs::write(&perfect, "[engine]\ncombustor = \"rayleigh\"\n").unwrap();
    let v = ahv_json(&[
        "engine",
        "point",
        "--config",
        perfect.to_str().unwrap(),
        "--mach",
        "6",
        "--altitude-km",
        "30",
        "--phi",
        "1",
        "--json",
    ]);
    assert_eq!(v["status"], "choked");
    assert!(v["thrust_n"].is_null() && v["c_thrust_c"].is_null());
    assert!(v["fuel_flow_kg_s"].is_number());
    let v = ahv_json(&[
        "engine",
        "point",
        "--mach",
        "2",
        "--altitude-km",
        "30",
        "--phi",
        "0.1",
        "--json",
    ]);
    assert_eq!(v["status"], "out_of_range");
}

#[test]
fn bad_input_exits_2() {
    for args in [
        vec![
            "engine",
            "point",
            "--mach",
            "6",
            "--altitude-km",
            "30",
            "--phi",
            "-1",
        ],
        vec![
            "engine",
            "point",
            "--mach",
            "6",
            "--altitude-km",
            "120",
            "--phi",
            "0.1",
        ],
        vec![
            "engine",
            "sweep",
            "--mach",
            "6",
            "--altitude-km",
            "30",
            "--phi",
            "0:1:0",
            "--out",
            "/tmp/never.csv",
        ],
        vec![
            "engine",
            "sweep",
            "--altitude-km",
            "30",
            "--phi",
            "0.1",
            "--out",
            "/tmp/never.csv",
        ],
    ] {
        let out = ahv(&args);
        assert_eq!(
            out.status.code(),
            Some(2),
            "{args:?}: {}",
            String::from_utf8_lossy(&out.stderr)
        );
        assert!(!out.stderr.is_empty());
    }
    let dir = tmp();
    let cfg = dir.path().join("v.toml");
    std::fs::write(&cfg, "[engine]\ngamma = 0.5\n").unwrap();
    let out = ahv(&[
        "engine",
        "point",
        "--mach",
        "6",
        "--altitude-km",
        "30",
        "--phi",
        "0.1",
        "--config",
        cfg.to_str().unwrap(),
    ]);
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("engine.gamma"));
}

#[test]
fn config_section_changes_the_model() {
    let dir = tmp();
    let cfg = dir.path().join("v.toml");
    std::fs::write(
        &cfg,
        "[engine]\nnozzle_law = \"plume\"\ncombustor = \"shapiro\"\n",
    )
    .unwrap();
    let base = ahv_json(&[
        "engine",
        "point",
        "--mach",
        "6",
        "--altitude-km",
        "30",
        "--phi",
        "0.3",
        "--json",
    ]);
    let v = ahv_json(&[
        "engine",
        "point",
        "--mach",
        "6",
        "--altitude-km",
        "30",
        "--phi",
        "0.3",
        "--json",
        "--config",
        cfg.to_str().unwrap(),
    ]);
    assert_eq!(v["status"], "ok");
    assert_ne!(v["thrust_afterbody_n"], base["thrust_afterbody_n"]);
}

#[test]
fn sweep_csv_header_rows_and_thread_parity() {
    let dir = tmp();
    let (a, b) = (dir.path().join("a.csv"), dir.path().join("b.csv"));
    let (c, d) = (dir.path().join("c.csv"), dir.path().join("d.csv"));
    // The perfect-gas level, whose grid holds choked rows; the dual-mode default below.
    let perfect = dir.path().join("perfect.toml");
    std::fs::write(&perfect, "[engine]\ncombustor = \"rayleigh\"\n").unwrap();
    let perfect = perfect.to_str().unwrap().to_string();
    let args = |out: &str, threads: &str| {
        vec![
            "engine".to_string(),
            "sweep".into(),
            "--config".into(),
            perfect.clone(),
            "--mach".into(),
            "4,6,8".into(),
            "--alpha".into(),
            "-2:4:2".into(),
            "--beta".into(),
            "0,3".into(),
            "--altitude-km".into(),
            "25,30".into(),
            "--phi".into(),
            "0:0.8:0.2".into(),
            "--out".into(),
            out.to_string(),
            "--threads".into(),
            threads.to_string(),
        ]
    };
    let run = |v: Vec<String>| {
        let refs: Vec<&str> = v.iter().map(String::as_str).collect();
        let out = ahv(&refs);
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
    };
    run(args(a.to_str().unwrap(), "1"));
    run(args(b.to_str().unwrap(), "4"));
    let (ta, tb) = (std::fs::read(&a).unwrap(), std::fs::read(&b).unwrap());
    assert_eq!(ta, tb, "byte-identical for 1 and 4 threads");
    // The dual-mode default: also byte-identical, and its rows run where the other level chokes.
    let default_args = |out: &str, threads: &str| {
        let mut v = args(out, threads);
        v.drain(2..4);
        v
    };
    run(default_args(c.to_str().unwrap(), "1"));
    run(default_args(d.to_str().unwrap(), "4"));
    let (tc, td) = (std::fs::read(&c).unwrap(), std::fs::read(&d).unwrap());
    assert_eq!(tc, td, "dual mode: byte-identical for 1 and 4 threads");
    assert_ne!(tc, ta, "the default level is not the perfect-gas one");
    let text = String::from_utf8(ta).unwrap();
    let mut lines = text.lines();
    assert!(lines.next().unwrap().starts_with(CONTRACT_HEADER));
    let rows: Vec<&str> = lines.collect();
    assert_eq!(rows.len(), 3 * 4 * 2 * 2 * 5);
    assert!(rows[0].starts_with("4,-2,0,25,0,"));
    assert!(!text.contains("NaN") && !text.contains("inf"));
    let statuses: std::collections::BTreeSet<&str> =
        rows.iter().map(|r| r.split(',').nth(11).unwrap()).collect();
    assert!(
        statuses
            .iter()
            .all(|s| ["ok", "choked", "unstarted", "no_ignition", "out_of_range"].contains(s))
    );
    assert!(statuses.contains("ok") && statuses.contains("choked"));
}

#[test]
fn plot_writes_svg() {
    let dir = tmp();
    let p = dir.path().join("fig6.svg");
    let out = ahv(&[
        "engine",
        "plot",
        "--out",
        p.to_str().unwrap(),
        "--phi",
        "0:1:0.1",
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let svg = std::fs::read_to_string(&p).unwrap();
    assert!(svg.starts_with("<svg") && svg.contains("Ma 6") && svg.contains("Isp"));
}

#[test]
fn dual_mode_point_and_sweep_report_the_mode() {
    let dir = tmp();
    let cfg = dir.path().join("dual.toml");
    std::fs::write(&cfg, "[engine]\ncombustor = \"dual_mode\"\n").unwrap();
    let point = |phi: &str| {
        ahv_json(&[
            "engine",
            "point",
            "--mach",
            "5",
            "--altitude-km",
            "30",
            "--phi",
            phi,
            "--json",
            "--config",
            cfg.to_str().unwrap(),
        ])
    };
    let ram = point("1");
    assert_eq!(ram["status"], "ok");
    assert_eq!(ram["mode"], "ram");
    assert!(ram["unstart_reason"].is_null());
    assert!(ram["isolator_pressure_ratio"].as_f64().unwrap() > 1.0);
    let scram = point("0.2");
    assert_eq!(scram["mode"], "scram");
    assert_eq!(scram["isolator_pressure_ratio"], 1.0);
    // The isolator's limit and the margin to it: 1 without a shock train, (limit − p3/p2) /
    // (limit − 1) in ram.
    assert_eq!(scram["unstart_margin"], 1.0);
    let limit = ram["isolator_limit_pressure_ratio"].as_f64().unwrap();
    let pi = ram["isolator_pressure_ratio"].as_f64().unwrap();
    assert!(limit > pi, "{limit} vs {pi}");
    let margin = ram["unstart_margin"].as_f64().unwrap();
    assert!(
        (margin - (limit - pi) / (limit - 1.0)).abs() <= 1e-12,
        "{margin}"
    );
    // The sweep CSV ends with the `mode` column; the perfect-gas level's choked rows leave it
    // empty.
    let out_csv = dir.path().join("d.csv");
    let base_csv = dir.path().join("b.csv");
    let perfect = dir.path().join("perfect.toml");
    std::fs::write(&perfect, "[engine]\ncombustor = \"rayleigh\"\n").unwrap();
    for (path, config) in [(&out_csv, Some(&cfg)), (&base_csv, Some(&perfect))] {
        let mut args = vec![
            "engine",
            "sweep",
            "--mach",
            "5,7",
            "--alpha",
            "0",
            "--altitude-km",
            "30",
            "--phi",
            "0,0.5,1",
            "--out",
        ];
        args.push(path.to_str().unwrap());
        if let Some(c) = config {
            args.extend(["--config", c.to_str().unwrap()]);
        }
        let out = ahv(&args);
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
    }
    let text = std::fs::read_to_string(&out_csv).unwrap();
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    assert_eq!(header.last(), Some(&"mode"));
    let modes: Vec<&str> = lines.map(|r| r.rsplit(',').next().unwrap()).collect();
    assert_eq!(modes, ["scram", "scram", "ram", "scram", "scram", "scram"]);
    let base = std::fs::read_to_string(&base_csv).unwrap();
    for row in base.lines().skip(1) {
        let cells: Vec<&str> = row.split(',').collect();
        let expect = if cells[11] == "ok" { "scram" } else { "" };
        assert_eq!(cells.last(), Some(&expect), "{row}");
    }
}
