//! CLI tests for the viscous model (issue 16): `ahv aero point --viscous`, `ahv aero surface`,
//! `ahv aero sweep --viscous --altitude-km`: JSON keys, exit 2 naming the field, the VTU file
//! and its arrays, atomic writes, CSV header and thread parity.

use crate::common::{ahv, ahv_json, tmp};

/// A binary STL of a closed sharp cone along +x (apex at the origin, half-angle `deg`, length 1).
fn cone_stl(deg: f64, n_x: usize, n_p: usize) -> Vec<u8> {
    use std::f64::consts::TAU;
    let t = deg.to_radians().tan();
    let p = |i: usize, j: usize| {
        let x = i as f64 / n_x as f64;
        let f = TAU * j as f64 / n_p as f64;
        [x, x * t * f.cos(), x * t * f.sin()]
    };
    let mut tris = Vec::new();
    for i in 0..n_x {
        for j in 0..n_p {
            let (a, b, c, d) = (p(i, j), p(i + 1, j), p(i + 1, j + 1), p(i, j + 1));
            // Outward winding: normals away from the axis.
            tris.push([a, c, b]);
            if i > 0 {
                tris.push([a, d, c]);
            }
        }
    }
    // Base disc at x = 1, normal +x.
    for j in 0..n_p {
        tris.push([[1.0, 0.0, 0.0], p(n_x, j), p(n_x, j + 1)]);
    }
    let mut out = vec![0u8; 80];
    out.extend_from_slice(&(tris.len() as u32).to_le_bytes());
    for tri in &tris {
        out.extend_from_slice(&[0u8; 12]);
        for v in tri {
            for c in v {
                out.extend_from_slice(&(*c as f32).to_le_bytes());
            }
        }
        out.extend_from_slice(&[0u8; 2]);
    }
    out
}

const POINT: [&str; 6] = ["aero", "point", "--mach", "6", "--alpha", "2"];

#[test]
fn help_teaches_the_viscous_flags_and_surface() {
    let text = String::from_utf8_lossy(&ahv(&["aero", "surface", "--help"]).stdout).to_string();
    for needle in [
        "Example",
        "cp",
        "p_pa",
        "cf",
        "tau_w_pa",
        "heat_flux_w_m2",
        "t_wall_k",
        "ParaView",
        "--altitude-km",
    ] {
        assert!(text.contains(needle), "surface --help mentions {needle}");
    }
    let text = String::from_utf8_lossy(&ahv(&["aero", "point", "--help"]).stdout).to_string();
    for needle in [
        "--viscous",
        "--boundary-layer",
        "--wall-temperature-k",
        "--emissivity",
        "--nose-radius-m",
        "Van Driest",
    ] {
        assert!(text.contains(needle), "point --help mentions {needle}");
    }
}

#[test]
fn point_viscous_keys_and_split() {
    let mut args = POINT.to_vec();
    args.extend(["--json"]);
    let inviscid = ahv_json(&args);
    args.extend(["--viscous", "--altitude-km", "26"]);
    let v = ahv_json(&args);
    let f = |x: &serde_json::Value, k: &str| x[k].as_f64().unwrap_or(f64::NAN);
    let cdf = f(&v, "c_drag_friction");
    assert!(cdf > 0.0 && cdf < f(&v, "c_drag"), "{cdf}");
    // Friction is part of c_drag: viscous c_drag − friction = inviscid c_drag (round-off).
    let d = f(&v, "c_drag") - cdf - f(&inviscid, "c_drag");
    assert!(d.abs() < 1e-12, "{d}");
    for k in [
        "stagnation_heat_flux_w_m2",
        "stagnation_heat_flux_sutton_graves_w_m2",
        "max_heat_flux_w_m2",
        "altitude_km",
    ] {
        assert!(f(&v, k) > 0.0, "{k}");
    }
    assert!(f(&v, "max_heat_flux_w_m2") >= f(&v, "stagnation_heat_flux_w_m2"));
    let comps = v["friction_components"]
        .as_object()
        .expect("friction_components");
    let sum: f64 = comps.values().map(|c| f(c, "c_drag_friction")).sum();
    assert!((sum - cdf).abs() < 1e-12, "{sum} vs {cdf}");
    for name in ["forebody", "left_wing", "right_wing", "tail"] {
        assert!(comps.contains_key(name), "{name}");
    }
    // Symmetric: friction adds almost no side force, roll or yaw at beta = 0. Not exactly
    // zero: the two halves' quads are split into triangles along the same diagonal (not its
    // mirror), so their panel centroids and running lengths differ a little. Within 1e-4 of
    // c_drag_friction (measured 3.5e-5 for c_yaw, 1e-5 for c_roll, 2.5e-6 for c_side).
    for k in ["c_side", "c_roll", "c_yaw"] {
        assert!(f(&v["friction"], k).abs() < 1e-4 * cdf, "{k}");
    }
    // A fixed cold wall gets more heating than the radiative-equilibrium default.
    let mut cold = args.clone();
    cold.extend(["--wall-temperature-k", "300"]);
    let c = ahv_json(&cold);
    assert!(f(&c, "max_heat_flux_w_m2") > f(&v, "max_heat_flux_w_m2"));
}

#[test]
fn viscous_bad_input_exit_2_names_the_field() {
    let cases: [(&[&str], &str); 7] = [
        (&["--viscous"], "altitude_km"),
        (
            &["--viscous", "--altitude-km", "26", "--axisymmetric", "cone"],
            "axisymmetric",
        ),
        (&["--viscous", "--altitude-km", "120"], "altitude_km"),
        (
            &["--viscous", "--altitude-km", "26", "--emissivity", "1.5"],
            "emissivity",
        ),
        (
            &["--viscous", "--altitude-km", "26", "--boundary-layer", "x"],
            "boundary_layer",
        ),
        (
            &["--viscous", "--altitude-km", "26", "--nose-radius-m", "-1"],
            "nose_radius_m",
        ),
        (
            &[
                "--viscous",
                "--altitude-km",
                "26",
                "--wall-temperature-k",
                "300",
                "--emissivity",
                "0.8",
            ],
            "emissivity",
        ),
    ];
    for (extra, field) in cases {
        let mut args = POINT.to_vec();
        args.extend_from_slice(extra);
        let out = ahv(&args);
        assert_eq!(out.status.code(), Some(2), "{extra:?}");
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(err.contains(field), "{extra:?}: {err}");
    }
    // Viscous-only flags need --viscous.
    let mut args = POINT.to_vec();
    args.extend(["--emissivity", "0.5"]);
    assert_eq!(ahv(&args).status.code(), Some(2));
}

#[test]
fn surface_vtu_arrays_and_atomic_write() {
    let dir = tmp();
    let out = dir.path().join("surface.vtu");
    let v = ahv_json(&[
        "aero",
        "surface",
        "--mach",
        "6",
        "--alpha",
        "2",
        "--viscous",
        "--altitude-km",
        "26",
        "--out",
        out.to_str().unwrap(),
        "--json",
    ]);
    let text = std::fs::read_to_string(&out).unwrap();
    assert!(text.starts_with("<?xml"));
    let cells = v["cells"].as_u64().unwrap();
    assert!(text.contains(&format!("NumberOfCells=\"{cells}\"")));
    for name in [
        "component",
        "cp",
        "p_pa",
        "cf",
        "tau_w_pa",
        "heat_flux_w_m2",
        "t_wall_k",
    ] {
        assert!(text.contains(&format!("Name=\"{name}\"")), "{name}");
    }
    let names = v["component_names"].as_array().unwrap();
    assert!(names.len() >= 5, "body, engine, two wings, tail: {names:?}");
    assert!(v["c_drag_friction"].as_f64().unwrap() > 0.0);
    // Only the file: no temporary left behind.
    let names: Vec<_> = std::fs::read_dir(dir.path()).unwrap().collect();
    assert_eq!(names.len(), 1);
    // Without --viscous: cp and p_pa only.
    let inv = dir.path().join("inviscid.vtu");
    let o = ahv(&[
        "aero",
        "surface",
        "--mach",
        "6",
        "--alpha",
        "2",
        "--out",
        inv.to_str().unwrap(),
    ]);
    assert!(o.status.success());
    let text = std::fs::read_to_string(&inv).unwrap();
    assert!(text.contains("Name=\"p_pa\"") && !text.contains("Name=\"cf\""));
    // Bad input writes nothing.
    let bad = dir.path().join("bad.vtu");
    let o = ahv(&[
        "aero",
        "surface",
        "--mach",
        "0.5",
        "--alpha",
        "2",
        "--out",
        bad.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(2));
    assert!(!bad.exists());
}

#[test]
fn mesh_viscous_with_and_without_nose_radius() {
    let dir = tmp();
    let stl = dir.path().join("cone.stl");
    std::fs::write(&stl, cone_stl(10.0, 30, 36)).unwrap();
    let base = [
        "aero",
        "point",
        "--mesh",
        stl.to_str().unwrap(),
        "--windward",
        "tangent-cone",
        "--mach",
        "6",
        "--alpha",
        "0",
        "--viscous",
        "--altitude-km",
        "30",
        "--json",
    ];
    let v = ahv_json(&base);
    assert!(v["c_drag_friction"].as_f64().unwrap() > 0.0);
    assert!(v["stagnation_heat_flux_w_m2"].is_null());
    let mut with = base.to_vec();
    with.extend(["--nose-radius-m", "0.01"]);
    let w = ahv_json(&with);
    assert!(w["stagnation_heat_flux_w_m2"].as_f64().unwrap() > 0.0);
}

#[test]
fn viscous_sweep_header_rows_and_thread_parity() {
    let dir = tmp();
    let run = |threads: &str, name: &str| {
        let out = dir.path().join(name);
        let o = ahv(&[
            "aero",
            "sweep",
            "--mach",
            "5,7",
            "--alpha",
            "0,4",
            "--beta",
            "0,2",
            "--viscous",
            "--boundary-layer",
            "laminar",
            "--altitude-km",
            "20,30",
            "--out",
            out.to_str().unwrap(),
            "--threads",
            threads,
        ]);
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        std::fs::read(&out).unwrap()
    };
    let one = run("1", "a.csv");
    let two = run("2", "b.csv");
    assert_eq!(one, two, "bytes independent of --threads");
    let text = String::from_utf8(one).unwrap();
    let mut lines = text.lines();
    assert_eq!(
        lines.next().unwrap(),
        "altitude_km,mach,alpha_deg,beta_deg,de1_deg,de2_deg,dr_deg,c_lift,c_drag,c_side,c_roll,c_pitch,c_yaw,c_drag_friction,fallback_panels"
    );
    let rows: Vec<&str> = lines.collect();
    assert_eq!(rows.len(), 16);
    assert!(rows[0].starts_with("20,5,0,0,"));
    assert!(rows[8].starts_with("30,5,0,0,"));
    // Higher altitude: lower Reynolds number, larger laminar friction coefficient.
    let cdf = |r: &str| r.split(',').nth(13).unwrap().parse::<f64>().unwrap();
    assert!(cdf(rows[8]) > cdf(rows[0]), "{} {}", rows[0], rows[8]);
    // --altitude-km needs --viscous; --viscous needs --altitude-km.
    let out = dir.path().join("c.csv");
    let o = ahv(&[
        "aero",
        "sweep",
        "--mach",
        "6",
        "--alpha",
        "0",
        "--viscous",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&o.stderr).contains("altitude_km"));
}

#[test]
fn winged_cone_preset_viscous_point_and_surface() {
    // Both presets run viscous from --config (the winged-cone's nose radius from its config).
    let dir = tmp();
    let cfg = dir.path().join("wc.toml");
    let o = ahv(&["config", "default", "--preset", "winged-cone"]);
    assert!(o.status.success());
    std::fs::write(&cfg, &o.stdout).unwrap();
    let c = cfg.to_str().unwrap();
    let v = ahv_json(&[
        "aero",
        "point",
        "--config",
        c,
        "--mach",
        "6",
        "--alpha",
        "2",
        "--viscous",
        "--altitude-km",
        "26",
        "--json",
    ]);
    let cdf = v["c_drag_friction"].as_f64().unwrap();
    assert!(cdf > 0.0 && cdf < v["c_drag"].as_f64().unwrap(), "{cdf}");
    assert!(v["stagnation_heat_flux_w_m2"].as_f64().unwrap() > 0.0);
    assert_eq!(v["viscous_model"]["nose_radius_m"].as_f64(), Some(0.3048));
    // Mangler's equivalent length (the default) raises the fuselage's friction over the flat
    // plate's and leaves the wings' unchanged (issue 16).
    assert_eq!(v["viscous_model"]["axisymmetric"].as_str(), Some("mangler"));
    let flat = ahv_json(&[
        "aero",
        "point",
        "--config",
        c,
        "--mach",
        "6",
        "--alpha",
        "2",
        "--viscous",
        "--altitude-km",
        "26",
        "--axisymmetric",
        "flat-plate",
        "--json",
    ]);
    assert_eq!(
        flat["viscous_model"]["axisymmetric"].as_str(),
        Some("flat_plate")
    );
    let part = |j: &serde_json::Value, name: &str| {
        j["friction_components"][name]["c_drag_friction"]
            .as_f64()
            .unwrap()
    };
    assert!(part(&v, "fuselage") > 1.05 * part(&flat, "fuselage"));
    assert_eq!(part(&v, "right_wing"), part(&flat, "right_wing"));
    let out = dir.path().join("wc.vtu");
    let s = ahv_json(&[
        "aero",
        "surface",
        "--config",
        c,
        "--mach",
        "6",
        "--alpha",
        "2",
        "--viscous",
        "--altitude-km",
        "26",
        "--out",
        out.to_str().unwrap(),
        "--json",
    ]);
    let text = std::fs::read_to_string(&out).unwrap();
    let cells = s["cells"].as_u64().unwrap();
    assert!(text.contains(&format!("NumberOfCells=\"{cells}\"")));
    assert_eq!(s["out"].as_str(), out.to_str());
}

#[test]
fn plot_draws_the_friction_share() {
    // `ahv aero plot --viscous --altitude-km 26`: the drag includes friction, so the maximum
    // L/D falls below the inviscid one at every Mach, and the longitudinal figure gains the
    // friction-share panel. --viscous without --altitude-km is bad input.
    let dir = tmp();
    let run = |viscous: bool| {
        let mut args = vec![
            "aero",
            "plot",
            "--out",
            dir.path().to_str().unwrap(),
            "--alpha",
            "-2:10:2",
            "--beta",
            "-6:6:6",
            "--json",
        ];
        if viscous {
            args.extend(["--viscous", "--altitude-km", "26"]);
        }
        let v = ahv_json(&args);
        let svg = std::fs::read_to_string(dir.path().join("aero_longitudinal.svg")).unwrap();
        (v, svg)
    };
    let (plain, plain_svg) = run(false);
    let (visc, visc_svg) = run(true);
    assert!(!plain_svg.contains("share of the drag"));
    assert!(visc_svg.contains("Skin-friction share of the drag (26 km)"));
    assert!(visc_svg.trim_end().ends_with("</svg>"));
    for m in ["5", "6", "7"] {
        let (a, b) = (
            plain["max_l_over_d"][m]["l_over_d"].as_f64().unwrap(),
            visc["max_l_over_d"][m]["l_over_d"].as_f64().unwrap(),
        );
        assert!(
            b < 0.95 * a && b > 0.4 * a,
            "Mach {m}: L/D {b} vs inviscid {a}"
        );
    }
    let out = ahv(&["aero", "plot", "--out", "x", "--viscous"]);
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("viscous needs altitude_km"));
}
