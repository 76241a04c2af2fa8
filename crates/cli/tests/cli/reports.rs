//! The CLI prints the libraries' report types: for every command with `--json`, the key set
//! of stdout (recursively, through nested objects and the first element of lists) is the key set
//! of the library struct serialized with serde, computed here in-process from the same inputs,
//! plus `out` (the file the command wrote) where the command writes one. Values are compared
//! too where the computation is cheap (same code, same inputs: the same bits).

use crate::common::{ahv_json, tmp};
use serde_json::Value;

/// The structure of a JSON value: objects map each key to the structure of its value, a list
/// becomes the structure of its first element, every scalar (including null) becomes null.
fn shape(v: &Value) -> Value {
    match v {
        Value::Object(m) => Value::Object(m.iter().map(|(k, x)| (k.clone(), shape(x))).collect()),
        Value::Array(a) => Value::Array(a.first().map(shape).into_iter().collect()),
        _ => Value::Null,
    }
}

/// `report` serialized, with `extra` top-level keys (the CLI's `out`).
fn with_keys<T: serde::Serialize>(report: &T, extra: &[&str]) -> Value {
    let mut v = serde_json::to_value(report).unwrap();
    for k in extra {
        v.as_object_mut()
            .unwrap()
            .insert((*k).to_string(), Value::Null);
    }
    v
}

fn assert_same_shape(cli: &Value, lib: &Value, what: &str) {
    assert_eq!(
        shape(cli),
        shape(lib),
        "{what}: the CLI's JSON keys are the library report's"
    );
}

#[test]
fn aero_point_prints_the_aero_report() {
    use ahv::aero::sweep::{PointInputs, point_report};
    let cli = ahv_json(&[
        "aero", "point", "--mach", "6", "--alpha", "2", "--beta", "1", "--de1", "4", "--json",
    ]);
    let vehicle = ahv::geometry::Vehicle::default();
    let source = ahv::aero::vehicle::VehicleSource::new(&vehicle).unwrap();
    let laws =
        ahv::aero::MethodLaws::new(&ahv::aero::AeroConfig::default(), source.component_names())
            .unwrap();
    let inputs = PointInputs {
        mach: 6.0,
        alpha_deg: 2.0,
        beta_deg: 1.0,
        de1_deg: 4.0,
        de2_deg: 0.0,
        dr_deg: 0.0,
    };
    let lib = serde_json::to_value(point_report(&source, &laws, &inputs).unwrap()).unwrap();
    assert_same_shape(&cli, &lib, "aero point");
    assert_eq!(cli, lib);
}

#[test]
fn aero_point_rates_prints_the_report_with_its_rate_derivatives() {
    use ahv::aero::sweep::{PointInputs, point_report};
    let cli = ahv_json(&[
        "aero", "point", "--mach", "6", "--alpha", "2", "--rates", "--json",
    ]);
    let vehicle = ahv::geometry::Vehicle::default();
    let source = ahv::aero::vehicle::VehicleSource::new(&vehicle).unwrap();
    let laws =
        ahv::aero::MethodLaws::new(&ahv::aero::AeroConfig::default(), source.component_names())
            .unwrap();
    let inputs = PointInputs {
        mach: 6.0,
        alpha_deg: 2.0,
        beta_deg: 0.0,
        de1_deg: 0.0,
        de2_deg: 0.0,
        dr_deg: 0.0,
    };
    let lib = point_report(&source, &laws, &inputs)
        .unwrap()
        .with_rate_derivatives(&source, &laws, ahv::aero::rates::RATE_STEP)
        .unwrap();
    let lib = serde_json::to_value(lib).unwrap();
    assert_same_shape(&cli, &lib, "aero point --rates");
    assert_eq!(cli, lib);
}

#[test]
fn viscous_aero_point_and_surface_print_the_viscous_reports() {
    use ahv::aero::sweep::PointInputs;
    use ahv::aero::viscous::{ViscousInputs, point_report_viscous, surface_report};
    let vehicle = ahv::geometry::Vehicle::default();
    let source = ahv::aero::vehicle::VehicleSource::new(&vehicle).unwrap();
    let laws =
        ahv::aero::MethodLaws::new(&ahv::aero::AeroConfig::default(), source.component_names())
            .unwrap();
    let inputs = PointInputs {
        mach: 6.0,
        alpha_deg: 2.0,
        beta_deg: 0.0,
        de1_deg: 0.0,
        de2_deg: 0.0,
        dr_deg: 0.0,
    };
    let cfg = ViscousInputs::default()
        .config(26.0, Some(vehicle.nose_radius_m()))
        .unwrap();
    let cli = ahv_json(&[
        "aero",
        "point",
        "--mach",
        "6",
        "--alpha",
        "2",
        "--viscous",
        "--altitude-km",
        "26",
        "--json",
    ]);
    let lib =
        serde_json::to_value(point_report_viscous(&source, &laws, &cfg, 26.0, &inputs).unwrap())
            .unwrap();
    assert_same_shape(&cli, &lib, "aero point --viscous");
    assert_eq!(cli, lib);

    let dir = tmp();
    let out = dir.path().join("s.vtu");
    let cli = ahv_json(&[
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
    let (_, lib) = surface_report(&source, &laws, Some(&cfg), 26.0, &inputs).unwrap();
    assert_same_shape(&cli, &with_keys(&lib, &["out"]), "aero surface --viscous");
    let (_, lib) = surface_report(&source, &laws, None, 30.0, &inputs).unwrap();
    let out = dir.path().join("i.vtu");
    let cli = ahv_json(&[
        "aero",
        "surface",
        "--mach",
        "6",
        "--alpha",
        "2",
        "--out",
        out.to_str().unwrap(),
        "--json",
    ]);
    assert_same_shape(&cli, &with_keys(&lib, &["out"]), "aero surface");
}

#[test]
fn engine_point_prints_the_engine_report() {
    use ahv::scramjet::EngineInputs;
    let engine = ahv::config::Config::default()
        .validate()
        .unwrap()
        .engine
        .expect("the paper vehicle has an engine");
    for phi in ["0.3", "2"] {
        let cli = ahv_json(&[
            "engine",
            "point",
            "--mach",
            "6",
            "--alpha",
            "1",
            "--altitude-km",
            "30",
            "--phi",
            phi,
            "--json",
        ]);
        let inputs = EngineInputs {
            mach: 6.0,
            alpha_deg: 1.0,
            beta_deg: 0.0,
            altitude_km: 30.0,
            phi: phi.parse().unwrap(),
        };
        let lib = serde_json::to_value(engine.point_report(&inputs).unwrap()).unwrap();
        assert_same_shape(&cli, &lib, "engine point");
        assert_eq!(cli, lib, "phi {phi}");
    }
}

#[test]
fn atmosphere_prints_the_atmosphere_report() {
    let cli = ahv_json(&["atmosphere", "--altitude-km", "24.4", "--json"]);
    let lib = ahv::gas::atmosphere::AtmosphereReport {
        altitude_km: 24.4,
        atmosphere: ahv::gas::atmosphere::us76(24.4e3).unwrap(),
    };
    assert_eq!(cli, serde_json::to_value(lib).unwrap());
}

#[test]
fn model_eval_prints_the_eval_report() {
    let dir = tmp();
    let m = crate::dynamics::paper_model(dir.path());
    let cli = ahv_json(&[
        "model",
        "eval",
        "--model",
        &m,
        "--mach",
        "8",
        "--alpha",
        "2",
        "--altitude-km",
        "30",
        "--phi",
        "0.4",
        "--json",
    ]);
    let model = ahv::fit::Model::load(std::path::Path::new(&m)).unwrap();
    let x = ahv::fit::ModelInputs {
        mach: 8.0,
        alpha_deg: 2.0,
        altitude_km: 30.0,
        phi: 0.4,
        ..Default::default()
    };
    let lib = serde_json::to_value(model.eval_report(&x).unwrap()).unwrap();
    assert_eq!(cli, lib);
    assert_eq!(cli["outside_validity"], serde_json::json!(["mach"]));
}

#[test]
fn fits_print_the_fit_reports() {
    let dir = tmp();
    let (a, e) = crate::fit::paper_tables(dir.path());
    let out = dir.path().join("model.json");
    let cli = ahv_json(&[
        "fit",
        "--aero",
        &a,
        "--engine",
        &e,
        "--out",
        out.to_str().unwrap(),
        "--json",
    ]);
    let per: std::collections::BTreeMap<String, Option<f64>> = ahv::fit::COEFFICIENTS
        .iter()
        .map(|n| (n.to_string(), Some(0.0)))
        .collect();
    let lib = ahv::fit::FitReport {
        re_percent: per.clone(),
        cv_re_percent: per,
        rows: ahv::fit::FitRows { aero: 0, engine: 0 },
        warnings: vec![String::new()],
        rate_terms: Default::default(),
        validation: Default::default(),
        search: Default::default(),
    };
    let mut cli_shape = shape(&cli);
    // An empty warnings list has no first element to take the shape of.
    cli_shape["warnings"] = Value::Array(vec![Value::Null]);
    assert_eq!(cli_shape, shape(&with_keys(&lib, &["out"])), "ahv fit");

    let p = dir.path().join("t.csv");
    let mut s = String::from("mach,y\n");
    for i in 0..9 {
        let m = 5.0 + 0.25 * i as f64;
        s.push_str(&format!("{m},{}\n", 1.0 + 2.0 * m - 0.5 * m * m));
    }
    std::fs::write(&p, s).unwrap();
    let cli = ahv_json(&[
        "fit",
        "--data",
        p.to_str().unwrap(),
        "--target",
        "y",
        "--terms",
        "1, mach, mach^2",
        "--json",
    ]);
    let mut t = std::collections::BTreeMap::new();
    t.insert(
        "mach".to_string(),
        (0..9).map(|i| 5.0 + 0.25 * i as f64).collect::<Vec<_>>(),
    );
    t.insert(
        "y".to_string(),
        (0..9)
            .map(|i| {
                let m = 5.0 + 0.25 * i as f64;
                1.0 + 2.0 * m - 0.5 * m * m
            })
            .collect(),
    );
    let table = ahv::fit::Table::new(t).unwrap();
    let (list, fit) =
        ahv::fit::fit_table(&table, "y", "1, mach, mach^2", &Default::default()).unwrap();
    let lib = serde_json::to_value(fit.report(list.texts())).unwrap();
    assert_same_shape(&cli, &lib, "ahv fit --data");
    assert_eq!(cli["terms"], lib["terms"]);
}

#[test]
fn dynamics_commands_print_the_dynamics_reports() {
    use ahv::dynamics::eom::{Vehicle6Dof, VehicleOptions};
    use ahv::dynamics::trim::{TrimOptions, trim};
    let dir = tmp();
    let m = crate::dynamics::paper_model(dir.path());
    let model = ahv::fit::Model::load(std::path::Path::new(&m)).unwrap();
    let veh = Vehicle6Dof::from_model(&model, &VehicleOptions::default()).unwrap();
    let t = trim(&veh, &model, 1788.2, 24_400.0, &TrimOptions::default()).unwrap();
    let args = |cmd: &str, extra: &[&str]| -> Vec<String> {
        let mut v: Vec<String> = vec![cmd.into(), "--model".into(), m.clone()];
        for s in ["--speed-m-s", "1788.2", "--altitude-km", "24.4"]
            .iter()
            .chain(extra)
        {
            v.push((*s).to_string());
        }
        v.push("--json".into());
        v
    };
    let run = |a: Vec<String>| ahv_json(&a.iter().map(String::as_str).collect::<Vec<_>>());

    let cli = run(args("trim", &[]));
    assert_same_shape(&cli, &serde_json::to_value(t.report()).unwrap(), "trim");
    assert!(cli["equilibria"].as_array().is_some_and(|e| !e.is_empty()));

    let (x0, u0) = (t.state.unwrap(), t.controls.unwrap());
    let lin = ahv::dynamics::linearize::linearize(&veh, &model, &x0, &u0).unwrap();
    let cli = run(args("linearize", &[]));
    assert_same_shape(
        &cli,
        &serde_json::to_value(lin.report(&t)).unwrap(),
        "linearize",
    );

    let mcap = dir.path().join("f.mcap");
    let cli = run(args(
        "simulate",
        &["--duration-s", "0.1", "--out", mcap.to_str().unwrap()],
    ));
    let res = ahv::dynamics::simulate::SimResult {
        status: ahv::dynamics::simulate::SimStatus::Completed,
        t_end_s: 0.0,
        final_state: x0,
        steps: 0,
        samples: 0,
        max_altitude_deviation_m: 0.0,
        max_speed_deviation_m_s: 0.0,
        fuel_used_kg: 0.0,
        detail: None,
        warnings: Vec::new(),
    };
    assert_same_shape(&cli, &with_keys(&res.summary(&t), &["out"]), "simulate");

    let csv = dir.path().join("c.csv");
    let cli = ahv_json(&[
        "corridor",
        "--model",
        &m,
        "--speed-m-s",
        "1788.2",
        "--altitude-km",
        "24.4",
        "--check",
        "1788.2,24.4",
        "--out",
        csv.to_str().unwrap(),
        "--json",
    ]);
    let opts = ahv::dynamics::corridor::CorridorOptions::default();
    let cell =
        ahv::dynamics::corridor::corridor_point(&veh, &model, 1788.2, 24_400.0, &opts).unwrap();
    let summary = ahv::dynamics::corridor::CorridorSummary::new(
        std::slice::from_ref(&cell),
        std::slice::from_ref(&cell),
    );
    assert_same_shape(&cli, &with_keys(&summary, &["out"]), "corridor");
    assert_eq!(
        cli["checks"],
        serde_json::to_value(&summary.checks).unwrap()
    );
}
