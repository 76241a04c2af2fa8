//! CLI tests for `ahv geometry`.

use crate::common::{ahv, ahv_json, tmp};

#[test]
fn writes_the_four_files_with_the_contract_keys() {
    let dir = tmp();
    let out = dir.path().join("g");
    let v = ahv_json(&["geometry", "--out", out.to_str().unwrap(), "--json"]);
    for key in [
        "length_m",
        "span_m",
        "height_m",
        "volume_m3",
        "wetted_area_m2",
        "planform_area_m2",
        "panel_count",
        "components",
    ] {
        assert!(v.get(key).is_some(), "geometry.json lacks {key}");
    }
    for name in [
        "forebody",
        "upper_surface",
        "sides",
        "cowl",
        "engine_sides",
        "engine_internal",
        "afterbody",
        "base",
        "left_wing",
        "right_wing",
        "tail",
    ] {
        assert!(v["components"][name].as_u64().unwrap() > 0, "{name}");
    }
    assert_eq!(v["length_m"].as_f64().unwrap(), 4.27);
    let file: serde_json::Value =
        serde_json::from_slice(&std::fs::read(out.join("geometry.json")).unwrap()).unwrap();
    assert_eq!(file, v);
    let stl = std::fs::read(out.join("vehicle.stl")).unwrap();
    let n = v["panel_count"].as_u64().unwrap() as usize;
    assert_eq!(stl.len(), 84 + 50 * n);
    let xyz = std::fs::read_to_string(out.join("vehicle.xyz")).unwrap();
    assert!(xyz.lines().next().unwrap().trim().parse::<usize>().unwrap() > 10);
    let svg = std::fs::read_to_string(out.join("vehicle.svg")).unwrap();
    assert!(svg.starts_with("<svg") && svg.trim_end().ends_with("</svg>"));
    // Deterministic: a second run writes the same bytes.
    let out2 = dir.path().join("g2");
    let _ = ahv_json(&["geometry", "--out", out2.to_str().unwrap(), "--json"]);
    for f in ["vehicle.stl", "vehicle.xyz", "vehicle.svg", "geometry.json"] {
        assert_eq!(
            std::fs::read(out.join(f)).unwrap(),
            std::fs::read(out2.join(f)).unwrap(),
            "{f}"
        );
    }
}

#[test]
fn negative_length_exits_2_and_names_the_field() {
    let dir = tmp();
    let p = dir.path().join("neg.toml");
    std::fs::write(&p, "[vehicle]\nl_body_m = -1.0\n").unwrap();
    let out = ahv(&[
        "geometry",
        "--config",
        p.to_str().unwrap(),
        "--out",
        dir.path().join("o").to_str().unwrap(),
    ]);
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("vehicle.l_body_m"), "{err}");
    assert!(!dir.path().join("o").join("vehicle.stl").exists());
}

#[test]
fn garbage_toml_exits_2() {
    let dir = tmp();
    let p = dir.path().join("garbage.toml");
    std::fs::write(&p, [0xffu8, 0xfe, b'=', b'[']).unwrap();
    let out = ahv(&[
        "geometry",
        "--config",
        p.to_str().unwrap(),
        "--out",
        dir.path().to_str().unwrap(),
    ]);
    assert_eq!(out.status.code(), Some(2));
    assert!(!String::from_utf8_lossy(&out.stderr).contains("panicked"));
}

#[test]
fn deflections_and_resolution_flags() {
    let dir = tmp();
    let v = ahv_json(&[
        "geometry",
        "--out",
        dir.path().to_str().unwrap(),
        "--de1",
        "20",
        "--de2",
        "-20",
        "--dr",
        "-10",
        "--target-panels",
        "1000",
        "--json",
    ]);
    let n = v["panel_count"].as_u64().unwrap();
    assert!((800..1200).contains(&n), "{n}");
    let out = ahv(&[
        "geometry",
        "--out",
        dir.path().to_str().unwrap(),
        "--de1",
        "nan",
    ]);
    assert_eq!(out.status.code(), Some(2));
    assert!(ahv(&["geometry", "--help"]).status.success());
}
