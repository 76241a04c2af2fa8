//! CLI tests for `ahv fit` and `ahv model`: exit codes, `--help`, one JSON object on stdout,
//! atomic writes, the model file round trip.

use crate::common::{ahv, ahv_json, tmp};

#[test]
fn help_teaches() {
    for sub in [
        &["model", "paper", "--help"],
        &["model", "eval", "--help"],
    ] {
        let out = ahv(sub);
        assert!(out.status.success(), "{sub:?}");
        let text = String::from_utf8_lossy(&out.stdout);
        assert!(text.contains("Example"), "{sub:?} --help has examples");
    }
    let text = String::from_utf8_lossy(&ahv(&["model", "paper", "--help"]).stdout).to_string();
    for name in [
        "c_de_alpha_phi",
        "mdot_c0",
        "ixz",
        "c_le",
        "c_me",
        "ct_last",
        "angles",
        "c_side_sign",
    ] {
        assert!(text.contains(name), "paper --help documents {name}");
    }
}

#[test]
fn paper_then_eval() {
    let dir = tmp();
    let path = dir.path().join("paper.json");
    let p = path.to_str().unwrap();
    let out = ahv(&["model", "paper", "--out", p]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let model: serde_json::Value = serde_json::from_slice(&std::fs::read(&path).unwrap()).unwrap();
    assert_eq!(model["format"], "ahv-model/1");
    for k in [
        "s_m2",
        "c_m",
        "b_m",
        "mass_kg",
        "ix_kg_m2",
        "iy_kg_m2",
        "iz_kg_m2",
        "ixz_kg_m2",
    ] {
        assert!(model["vehicle"][k].is_number(), "vehicle.{k}");
    }
    assert_eq!(model["vehicle"]["ixz_kg_m2"], 43.0);
    let names = [
        "c_lift_a",
        "c_drag_a",
        "c_side",
        "c_roll",
        "c_pitch_a",
        "c_yaw",
        "c_thrust_c",
        "c_thrust_n",
        "c_lift_e",
        "c_drag_e",
        "c_pitch_e",
        "fuel_flow",
    ];
    for n in names {
        let c = &model["coefficients"][n];
        assert_eq!(
            c["terms"].as_array().unwrap().len(),
            c["values"].as_array().unwrap().len()
        );
        assert!(c["re_percent"].is_number());
    }
    let v = ahv_json(&[
        "model",
        "eval",
        "--model",
        p,
        "--mach",
        "6",
        "--alpha",
        "4",
        "--altitude-km",
        "30",
        "--phi",
        "0.5",
        "--json",
    ]);
    for n in names
        .iter()
        .chain(&["c_lift", "c_drag", "c_pitch", "c_thrust"])
    {
        assert!(v[*n].is_number(), "{n}");
    }
    // paper-model.md §6: C_L 0.4968 at Ma 6, α 4°, δT 0.5 (4 decimals).
    assert!((v["c_lift"].as_f64().unwrap() - 0.4968).abs() < 1e-4);
    // No temporary file is left beside the output.
    let left: Vec<_> = std::fs::read_dir(dir.path()).unwrap().collect();
    assert_eq!(left.len(), 1);
}

#[test]
fn bad_input_exits_2() {
    let dir = tmp();
    let p = dir.path().join("p.json");
    let p = p.to_str().unwrap();
    let out = ahv(&["model", "paper", "--reading", "c_le=nope", "--out", p]);
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("sqrt_dt"));
    assert_eq!(
        ahv(&["model", "paper", "--reading", "bogus=1", "--out", p])
            .status
            .code(),
        Some(2)
    );
    let out = ahv(&[
        "model",
        "eval",
        "--model",
        "/no/such/file.json",
        "--mach",
        "6",
        "--alpha",
        "0",
        "--altitude-km",
        "30",
    ]);
    assert_eq!(out.status.code(), Some(2));
    assert!(ahv(&["model", "paper", "--out", p]).status.success());
    let out = ahv(&[
        "model",
        "eval",
        "--model",
        p,
        "--mach",
        "-6",
        "--alpha",
        "0",
        "--altitude-km",
        "30",
    ]);
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("mach = -6"));
    std::fs::write(dir.path().join("bad.json"), "{\"format\": \"other\"}").unwrap();
    let bad = dir.path().join("bad.json");
    let out = ahv(&[
        "model",
        "eval",
        "--model",
        bad.to_str().unwrap(),
        "--mach",
        "6",
        "--alpha",
        "0",
        "--altitude-km",
        "30",
    ]);
    assert_eq!(out.status.code(), Some(2));
}

#[test]
fn ixz_430_warns() {
    let dir = tmp();
    let p = dir.path().join("p.json");
    let out = ahv(&[
        "model",
        "paper",
        "--reading",
        "ixz=430",
        "--out",
        p.to_str().unwrap(),
    ]);
    assert!(out.status.success());
    assert!(String::from_utf8_lossy(&out.stderr).contains("non-physical"));
}
