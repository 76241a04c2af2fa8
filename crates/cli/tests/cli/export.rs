//! `ahv export jsbsim | c` (issue 24): files, JSON keys, exit codes. The flights in JSBSim and
//! the compiled C are checked in `crates/python/tests/test_export.py`.

use crate::common::{ahv, ahv_json, tmp};

#[test]
fn jsbsim_export_writes_the_root_folder_and_its_report() {
    let d = tmp();
    let model = d.path().join("paper.json");
    let m = model.to_str().unwrap();
    assert!(ahv(&["model", "paper", "--out", m]).status.success());
    let out = d.path().join("jsb");
    let o = out.to_str().unwrap();
    let r = ahv_json(&[
        "export",
        "jsbsim",
        "--model",
        m,
        "--out",
        o,
        "--speed-m-s",
        "1788.2",
        "--altitude-km",
        "24.4",
        "--json",
    ]);
    for k in ["root_dir", "aircraft", "init", "planet", "properties"] {
        assert!(r.get(k).is_some(), "{k}");
    }
    assert_eq!(r["aircraft"], "ahv_model");
    assert_eq!(r["init"], "trim");
    for f in r["files"].as_array().unwrap() {
        assert!(out.join(f.as_str().unwrap()).is_file(), "{f}");
    }
    let init = std::fs::read_to_string(out.join("aircraft/ahv_model/trim.xml")).unwrap();
    assert!(init.contains("<attitude_rate unit=\"RAD/SEC\" frame=\"LOCAL\">"));
    let de = r["properties"]["fcs/elevator-cmd-norm"].as_f64().unwrap();
    let trim = r["trim"]["de_deg"].as_f64().unwrap();
    assert!((de * 20.0 - trim).abs() < 1e-12);
    // Same input, same bytes.
    let again = d.path().join("jsb2");
    ahv_json(&[
        "export",
        "jsbsim",
        "--model",
        m,
        "--out",
        again.to_str().unwrap(),
        "--speed-m-s",
        "1788.2",
        "--altitude-km",
        "24.4",
        "--json",
    ]);
    for f in r["files"].as_array().unwrap() {
        let f = f.as_str().unwrap();
        assert_eq!(
            std::fs::read(out.join(f)).unwrap(),
            std::fs::read(again.join(f)).unwrap(),
            "{f}"
        );
    }
}

#[test]
fn bad_inputs_exit_2_with_a_reason() {
    let d = tmp();
    let model = d.path().join("paper.json");
    let m = model.to_str().unwrap();
    assert!(ahv(&["model", "paper", "--out", m]).status.success());
    let o = d.path().join("x");
    let o = o.to_str().unwrap();
    let e = ahv(&["export", "c", "--model", m, "--out", o, "--name", "a-b"]);
    assert_eq!(e.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&e.stderr).contains("identifier"));
    let e = ahv(&[
        "export",
        "jsbsim",
        "--model",
        m,
        "--out",
        o,
        "--speed-m-s",
        "1788",
    ]);
    assert_eq!(e.status.code(), Some(2));
    let e = ahv(&[
        "export",
        "jsbsim",
        "--model",
        m,
        "--out",
        o,
        "--speed-m-s",
        "-5",
        "--altitude-km",
        "24",
    ]);
    assert_eq!(e.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&e.stderr).contains("speed_m_s"));
    let r = ahv_json(&["export", "c", "--model", m, "--out", o, "--json"]);
    assert_eq!(r["name"], "ahv_model");
    let h = std::fs::read_to_string(d.path().join("x/ahv_model.h")).unwrap();
    assert!(
        h.contains("int ahv_model_eval(const ahv_model_inputs *in, ahv_model_coefficients *out);")
    );
}
