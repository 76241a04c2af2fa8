//! CLI tests for `ahv aero point | sweep | plot`: exit codes, `--help`, one JSON object on stdout,
//! CSV header and row order, thread parity (bytes), sidecar, user STL meshes, plots.

use crate::common::{ahv, ahv_json, tmp};

const SIX: [&str; 6] = ["c_lift", "c_drag", "c_side", "c_roll", "c_pitch", "c_yaw"];

#[test]
fn help_teaches() {
    for sub in [
        &["aero", "--help"][..],
        &["aero", "point", "--help"],
        &["aero", "sweep", "--help"],
        &["aero", "plot", "--help"],
    ] {
        let out = ahv(sub);
        assert!(out.status.success(), "{sub:?}");
        let text = String::from_utf8_lossy(&out.stdout);
        assert!(
            text.contains("Example") || sub.len() == 2,
            "{sub:?} has examples"
        );
    }
    let text = String::from_utf8_lossy(&ahv(&["aero", "sweep", "--help"]).stdout).to_string();
    for needle in [
        "--preset",
        "616 005",
        "START:STOP:STEP",
        "--threads",
        "[deg]",
    ] {
        assert!(text.contains(needle), "sweep --help mentions {needle}");
    }
}

#[test]
fn point_json_keys_and_symmetry() {
    let v = ahv_json(&["aero", "point", "--mach", "6", "--alpha", "2", "--json"]);
    for k in SIX.iter().chain(["c_x", "c_y", "c_z"].iter()) {
        assert!(v[k].as_f64().is_some_and(f64::is_finite), "{k} finite");
    }
    assert!(v["fallback_panels"].as_u64().is_some());
    let comps = v["components"].as_object().expect("components object");
    for name in ["forebody", "left_wing", "right_wing", "tail"] {
        assert!(comps.contains_key(name), "component {name}");
        for k in SIX {
            assert!(comps[name][k].as_f64().is_some(), "{name}.{k}");
        }
    }
    // The propulsion system is not in the aerodynamic database (Fig. 2 partition).
    assert!(!comps.contains_key("engine_internal"));
    // Symmetric vehicle, beta = 0, symmetric controls: side force, roll, yaw vanish.
    let lift = v["c_lift"].as_f64().unwrap();
    for k in ["c_side", "c_roll", "c_yaw"] {
        assert!(
            v[k].as_f64().unwrap().abs() < 1e-9 * (1.0 + lift.abs()),
            "{k} = {}",
            v[k]
        );
    }
    // Totals are the sum of the components.
    for k in SIX {
        let sum: f64 = comps.values().map(|c| c[k].as_f64().unwrap()).sum();
        let tot = v[k].as_f64().unwrap();
        assert!(
            (sum - tot).abs() < 1e-12 * (1.0 + tot.abs()),
            "{k}: {sum} vs {tot}"
        );
    }
}

#[test]
fn point_bad_input_exit_2() {
    for args in [
        &["aero", "point", "--mach", "0.5", "--alpha", "2"][..],
        &["aero", "point", "--mach", "6", "--alpha", "120"],
        &[
            "aero", "point", "--mach", "6", "--alpha", "2", "--de1", "-100",
        ],
        &[
            "aero",
            "point",
            "--mesh",
            "/no/such/file.stl",
            "--mach",
            "6",
            "--alpha",
            "2",
        ],
        &["aero", "point", "--mach", "6"],
    ] {
        let out = ahv(args);
        assert_eq!(
            out.status.code(),
            Some(2),
            "{args:?}: {}",
            String::from_utf8_lossy(&out.stderr)
        );
        assert!(!out.stderr.is_empty());
    }
    let out = ahv(&["aero", "point", "--mach", "0.5", "--alpha", "2"]);
    assert!(String::from_utf8_lossy(&out.stderr).contains("mach"));
}

#[test]
fn sweep_csv_thread_parity_and_sidecar() {
    let dir = tmp();
    let a = dir.path().join("a.csv");
    let b = dir.path().join("b.csv");
    let common = [
        "aero", "sweep", "--mach", "5,6.5", "--alpha", "-2:10:4", "--beta", "-3,0,3", "--de1",
        "-10,5", "--de2", "0,20", "--dr", "-5:5:5",
    ];
    for (path, threads) in [(&a, "1"), (&b, "2")] {
        let mut args: Vec<&str> = common.to_vec();
        let p = path.to_str().unwrap();
        args.extend(["--out", p, "--threads", threads]);
        let out = ahv(&args);
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
        assert!(out.stdout.is_empty());
    }
    let ba = std::fs::read(&a).unwrap();
    assert_eq!(
        ba,
        std::fs::read(&b).unwrap(),
        "--threads 1 and 2 give the same bytes"
    );
    let text = String::from_utf8(ba).unwrap();
    let mut lines = text.lines();
    assert!(lines.next().unwrap().starts_with(
        "mach,alpha_deg,beta_deg,de1_deg,de2_deg,dr_deg,c_lift,c_drag,c_side,c_roll,c_pitch,c_yaw"
    ));
    let rows: Vec<Vec<&str>> = lines.map(|l| l.split(',').collect()).collect();
    assert_eq!(rows.len(), 2 * 4 * 3 * 2 * 2 * 3);
    // Nested order, Mach outermost, dr innermost; inputs as given.
    assert_eq!(&rows[0][..6], ["5", "-2", "-3", "-10", "0", "-5"]);
    assert_eq!(&rows[1][..6], ["5", "-2", "-3", "-10", "0", "0"]);
    assert_eq!(&rows[3][..6], ["5", "-2", "-3", "-10", "20", "-5"]);
    assert_eq!(rows.last().unwrap()[0], "6.5");
    for r in &rows {
        for v in &r[6..12] {
            assert!(v.parse::<f64>().unwrap().is_finite());
        }
    }
    let side: serde_json::Value =
        serde_json::from_slice(&std::fs::read(dir.path().join("a.csv.json")).unwrap()).unwrap();
    assert_eq!(side["rows"].as_u64(), Some(rows.len() as u64));
    assert!(side["version"].is_string());
    assert_eq!(side["axes"]["dr_deg"], serde_json::json!([-5.0, 0.0, 5.0]));
    assert!(side["geometry"]["methods"]["forebody"]["windward"].is_string());
    // Only the CSV and its sidecar: no temporary files left behind.
    let names: Vec<String> = std::fs::read_dir(dir.path())
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    assert_eq!(names.len(), 4, "{names:?}");
}

#[test]
fn sweep_row_equals_point() {
    // A sweep row (superposed) equals the direct point evaluation to 1e-12.
    let dir = tmp();
    let out = dir.path().join("s.csv");
    let o = ahv(&[
        "aero",
        "sweep",
        "--mach",
        "6",
        "--alpha",
        "3",
        "--beta",
        "2",
        "--de1",
        "10",
        "--de2",
        "-5",
        "--dr",
        "4",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(o.status.success());
    let text = std::fs::read_to_string(&out).unwrap();
    let row: Vec<f64> = text
        .lines()
        .nth(1)
        .unwrap()
        .split(',')
        .map(|s| s.parse().unwrap())
        .collect();
    let p = ahv_json(&[
        "aero", "point", "--mach", "6", "--alpha", "3", "--beta", "2", "--de1", "10", "--de2",
        "-5", "--dr", "4", "--json",
    ]);
    for (i, k) in SIX.iter().enumerate() {
        let pv = p[k].as_f64().unwrap();
        assert!(
            (row[6 + i] - pv).abs() <= 1e-12 * pv.abs().max(1e-3),
            "{k}: {} vs {pv}",
            row[6 + i]
        );
    }
}

#[test]
fn sweep_bad_range_writes_nothing() {
    let dir = tmp();
    let out = dir.path().join("x.csv");
    let o = ahv(&[
        "aero",
        "sweep",
        "--mach",
        "7:5:1",
        "--alpha",
        "0",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(2));
    assert!(!out.exists());
    let o = ahv(&[
        "aero",
        "sweep",
        "--alpha",
        "0",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(2), "--mach required without --preset");
}

/// A binary STL of a lat-long sphere (radius 1, centre at the origin).
fn sphere_stl(n_t: usize, n_p: usize) -> Vec<u8> {
    use std::f64::consts::PI;
    let p = |i: usize, j: usize| {
        let (t, f) = (PI * i as f64 / n_t as f64, 2.0 * PI * j as f64 / n_p as f64);
        [t.sin() * f.cos(), t.sin() * f.sin(), t.cos()]
    };
    let mut tris = Vec::new();
    for i in 0..n_t {
        for j in 0..n_p {
            let (a, b, c, d) = (p(i, j), p(i + 1, j), p(i + 1, j + 1), p(i, j + 1));
            if i > 0 {
                tris.push([a, b, d]);
            }
            if i + 1 < n_t {
                tris.push([b, c, d]);
            }
        }
    }
    let mut out = vec![0u8; 80];
    out.extend_from_slice(&(tris.len() as u32).to_le_bytes());
    for t in &tris {
        out.extend_from_slice(&[0u8; 12]);
        for v in t {
            for c in v {
                out.extend_from_slice(&(*c as f32).to_le_bytes());
            }
        }
        out.extend_from_slice(&[0u8; 2]);
    }
    out
}

#[test]
fn user_mesh_newtonian_sphere() {
    // Modified Newtonian on a closed sphere: C_D = Cp_max/2 on pi r^2 (0.90903 at Mach 6),
    // within 0.5 % (faceting of a 60 x 120 mesh and f32 STL coordinates).
    let dir = tmp();
    let stl = dir.path().join("sphere.stl");
    std::fs::write(&stl, sphere_stl(60, 120)).unwrap();
    let sref = std::f64::consts::PI.to_string();
    let v = ahv_json(&[
        "aero",
        "point",
        "--mesh",
        stl.to_str().unwrap(),
        "--sref",
        &sref,
        "--cref",
        "2",
        "--bref",
        "2",
        "--windward",
        "newtonian",
        "--leeward",
        "zero",
        "--mach",
        "6",
        "--alpha",
        "0",
        "--json",
    ]);
    let cd = v["c_drag"].as_f64().unwrap();
    assert!((cd / 0.90903 - 1.0).abs() < 5e-3, "C_D {cd}");
    assert!(v["components"]["mesh"].is_object());
    let o = ahv(&[
        "aero",
        "point",
        "--mesh",
        stl.to_str().unwrap(),
        "--windward",
        "warp-drive",
        "--mach",
        "6",
        "--alpha",
        "0",
    ]);
    assert_eq!(o.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&o.stderr).contains("tangent-cone"));
}

#[test]
fn plot_writes_two_svgs() {
    let dir = tmp();
    let v = ahv_json(&[
        "aero",
        "plot",
        "--out",
        dir.path().to_str().unwrap(),
        "--alpha",
        "-2:10:2",
        "--beta",
        "-6:6:3",
        "--json",
    ]);
    for f in ["aero_longitudinal.svg", "aero_lateral.svg"] {
        let text = std::fs::read_to_string(dir.path().join(f)).unwrap();
        assert!(text.starts_with("<svg"), "{f}");
    }
    for m in ["5", "6", "7"] {
        let ld = v["max_l_over_d"][m]["l_over_d"].as_f64().unwrap();
        assert!(ld > 1.0 && ld < 20.0, "max L/D at Mach {m}: {ld}");
    }
}
