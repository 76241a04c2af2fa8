//! Issue 28: hostile input. Each fault of the fuzz campaign as a regression test at the library
//! loaders (one place for both front ends), then property tests over the parsers and the request
//! validators: whatever the input, an error or a finite answer, never a panic, a NaN or an
//! infinity. `AHV_FUZZ_CASES=N` runs N cases per property (default 48; `docs/reliability.md`).

use ahv::aero::RefGeometry;
use ahv::aero::sweep::PointInputs;
use ahv::aero::vehicle::{StlSource, VehicleSource};
use ahv::aero::viscous::ViscousInputs;
use ahv::config::Config;
use ahv::dynamics::scenario::StepCommand;
use ahv::dynamics::simulate::SimOptions;
use ahv::fit::AnyModel;
use ahv::fit::model::{Model, ModelInputs};
use ahv::fit::paper::Readings;
use ahv::geometry::Deflections;
use ahv::study::Study;
use proptest::prelude::*;

/// Cases per property: `AHV_FUZZ_CASES`, else `default`.
fn cases(default: u32) -> u32 {
    std::env::var("AHV_FUZZ_CASES")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(default)
}

/// Whether the Debug text of a value holds a NaN or an infinity (Debug prints f64 as `NaN`,
/// `inf`, `-inf`; serde's JSON would hide them as `null`).
fn has_non_finite(debug: &str) -> bool {
    debug
        .split(|c: char| !(c.is_ascii_alphanumeric() || c == '_'))
        .any(|t| t == "NaN" || t == "inf")
}

fn paper_json() -> String {
    Model::paper(&Readings::default()).to_json_string()
}

fn no_file(_: &str) -> std::io::Result<String> {
    Err(std::io::Error::new(std::io::ErrorKind::NotFound, "no file"))
}

// ---- Fault 1: a validity box with min > max -----------------------------------------------

#[test]
fn a_validity_box_with_min_above_max_is_refused_at_load() {
    let mut v: serde_json::Value = serde_json::from_str(&paper_json()).unwrap();
    v["validity"]["dr_deg"] = serde_json::json!({"min": 1, "max": 0});
    let e = AnyModel::from_json_str(&v.to_string())
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("validity.dr_deg") && e.contains("min <= max"),
        "{e}"
    );
    // Elevon ranges that do not overlap leave no common deflection range: refused too.
    let mut v: serde_json::Value = serde_json::from_str(&paper_json()).unwrap();
    v["validity"]["de1_deg"] = serde_json::json!({"min": -20, "max": -10});
    v["validity"]["de2_deg"] = serde_json::json!({"min": 10, "max": 20});
    let e = AnyModel::from_json_str(&v.to_string())
        .unwrap_err()
        .to_string();
    assert!(e.contains("validity.de2_deg"), "{e}");
}

// ---- Fault 2: expressions too long for a recursive walk ---------------------------------------

fn expr_model(c_lift: &str) -> String {
    serde_json::json!({
        "format": "ahv-model/2", "name": "t", "angles": "rad",
        "vehicle": {"mass_kg": 671.33, "s_m2": 0.2986, "c_m": 0.3732, "b_m": 0.8,
                    "ix_kg_m2": 34.13, "iy_kg_m2": 1040, "iz_kg_m2": 1034, "ixz_kg_m2": 0},
        "coefficients": {"c_lift": c_lift, "c_drag": "0.645*alpha^2 + 0.003772"}
    })
    .to_string()
}

#[test]
fn a_sum_of_100000_terms_is_refused_and_one_at_the_limit_evaluates() {
    let e = AnyModel::from_json_str(&expr_model(&vec!["0.0001*alpha"; 100_000].join(" + ")))
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("coefficients.c_lift") && e.contains("more than 50000 operations"),
        "{}",
        &e[..e.len().min(300)]
    );
    // 5000 terms: 9999 operations, within the limit; the value is the sum.
    let m = AnyModel::from_json_str(&expr_model(&vec!["0.0001*alpha"; 5000].join(" + "))).unwrap();
    let AnyModel::Expressions(m) = m else {
        panic!("an ahv-model/2 file")
    };
    let mut x = [0.0; 13];
    x[1] = 0.1;
    let c_lift = m.eval(&x)[0];
    assert!((c_lift - 5000.0 * 0.0001 * 0.1).abs() < 1e-12, "{c_lift}");
}

// ---- Fault 3: physical bounds at the door ------------------------------------------------------

fn problems_of(toml_text: &str) -> String {
    match Config::from_toml_str(toml_text).and_then(Config::validate) {
        Ok(_) => String::new(),
        Err(e) => e.to_string(),
    }
}

#[test]
fn tiny_areas_and_far_positions_are_refused_by_the_config_loader() {
    let paper = ahv::config::default_toml();
    let text = paper.replacen("s_m2 = 0.2986", "s_m2 = 5e-324", 1);
    assert_ne!(text, paper);
    let e = problems_of(&text);
    assert!(e.contains("vehicle.reference.s_m2"), "{e}");
    let wc = ahv::config::preset_toml("winged-cone").unwrap();
    for (from, to, field) in [
        (
            "nose_m = [0.0, 0.0, 0.0]",
            "nose_m = [1e308, 0.0, 0.0]",
            "nose_m",
        ),
        (
            "root_le_m = [33.32336163, 3.44482435, 0.0]",
            "root_le_m = [-1e308, 3.4, 0.0]",
            "root_le_m",
        ),
    ] {
        let text = wc.replacen(from, to, 1);
        assert_ne!(text, wc, "{from} not in the preset");
        let e = problems_of(&text);
        assert!(e.contains(field) && e.contains("10000"), "{e}");
    }
    let text = paper.replacen("nose_radius_m = 0.3048", "nose_radius_m = 5e-324", 1);
    if text != paper {
        assert!(problems_of(&text).contains("nose_radius_m"));
    }
}

/// A fuzz case (test_fuzz_cli.py, session 10): the winged-cone's tail with a pointed tip
/// (`tip_chord_m = -0`, or 0) put the rudder's hinge, given in metres, at ξ = −∞ at the tip and
/// the mesher panicked in `f64::clamp`. A pointed tip is a real shape: it meshes, finitely.
#[test]
fn a_pointed_tail_tip_under_a_rudder_meshes() {
    let wc = ahv::config::preset_toml("winged-cone").unwrap();
    for tip in ["-0", "0"] {
        let text = wc.replacen(
            "tip_chord_m = 2.00459825",
            &format!("tip_chord_m = {tip}"),
            1,
        );
        assert_ne!(text, wc, "the tail's tip chord is in the preset");
        let c = Config::from_toml_str(&text)
            .and_then(Config::validate)
            .unwrap();
        let m = c.vehicle.mesh(&Deflections::default());
        assert!(m.vertices.iter().all(|v| v.iter().all(|c| c.is_finite())));
        assert!(
            m.panels
                .iter()
                .all(|p| p.area_m2.is_finite() && p.area_m2 >= 0.0)
        );
    }
}

#[test]
fn viscous_options_outside_their_physical_range_are_refused() {
    let bad = [
        (Some(1e-300), None, None, 200.0, "wall_temperature_k"),
        (Some(6000.0), None, None, 200.0, "wall_temperature_k"),
        (None, Some(1e-300), None, 200.0, "emissivity"),
        (None, None, Some(5e-324), 200.0, "nose_radius_m"),
        (None, None, Some(1e308), 200.0, "nose_radius_m"),
        (None, None, None, 1e-300, "transition_re_theta_over_mach"),
    ];
    for (t, e, r, k, field) in bad {
        let i = ViscousInputs {
            wall_temperature_k: t,
            emissivity: e,
            nose_radius_m: r,
            transition_re_theta_over_mach: k,
            ..ViscousInputs::default()
        };
        let err = i.config(25.0, Some(0.3)).unwrap_err().to_string();
        assert!(err.contains(field), "{field}: {err}");
    }
    // The ends of the documented ranges give finite coefficients and heat fluxes.
    let v = ahv::geometry::Vehicle::default().with_target_panels(400);
    let source = VehicleSource::new(&v).unwrap();
    let laws = source.laws(&Default::default()).unwrap();
    let at = PointInputs {
        mach: 6.0,
        alpha_deg: 2.0,
        beta_deg: 0.0,
        de1_deg: 0.0,
        de2_deg: 0.0,
        dr_deg: 0.0,
    };
    for (t, e, r) in [
        (Some(50.0), None, Some(1e-4)),
        (Some(5000.0), None, Some(10.0)),
        (None, Some(0.01), None),
        (None, Some(1.0), None),
    ] {
        let i = ViscousInputs {
            wall_temperature_k: t,
            emissivity: e,
            nose_radius_m: r,
            ..ViscousInputs::default()
        };
        let cfg = i.config(25.0, Some(v.nose_radius_m())).unwrap();
        let rep =
            ahv::aero::viscous::point_report_viscous(&source, &laws, &cfg, 25.0, &at).unwrap();
        let d = format!("{:?}", rep.point);
        assert!(!has_non_finite(&d), "{t:?} {e:?} {r:?}: {d}");
    }
}

// ---- Fault 4: simulation options ---------------------------------------------------------------

#[test]
fn non_finite_simulation_limits_and_step_times_are_refused() {
    for (name, set) in [
        (
            "q_max_pa",
            (|o: &mut SimOptions| o.q_max_pa = f64::INFINITY) as fn(&mut SimOptions),
        ),
        ("q_max_pa", |o| o.q_max_pa = f64::NAN),
        ("heating_max_w_m2", |o| o.heating_max_w_m2 = f64::NAN),
        ("heating_max_w_m2", |o| o.heating_max_w_m2 = -1.0),
    ] {
        let mut o = SimOptions::default();
        set(&mut o);
        let e = o.validate().unwrap_err().to_string();
        assert!(e.contains(name), "{e}");
    }
    assert!(SimOptions::default().validate().is_ok());
    for (f, c) in [
        (
            "step_time_s",
            StepCommand {
                step_time_s: f64::NAN,
                ..StepCommand::default()
            },
        ),
        (
            "ramp_s",
            StepCommand {
                ramp_s: f64::INFINITY,
                ..StepCommand::default()
            },
        ),
    ] {
        assert!(c.validate().unwrap_err().to_string().contains(f));
    }
}

// ---- Fault 5: meshes -----------------------------------------------------------------------

#[test]
fn a_truncated_stl_is_an_error_and_an_open_one_a_warning() {
    let m = ahv::geometry::Vehicle::default()
        .with_target_panels(300)
        .mesh(&Deflections::default());
    let bin = ahv::geometry::stl::write_binary(&m);
    let reference = RefGeometry {
        s_m2: 1.0,
        c_m: 1.0,
        b_m: 1.0,
        moment_ref_m: Default::default(),
    };
    assert!(StlSource::read(&bin[..bin.len() - 7], reference).is_err());
    let closed = StlSource::read(&bin[..], reference).unwrap();
    assert!(closed.warnings().is_empty(), "{:?}", closed.warnings());
    // Drop the last triangle (keep the count consistent): an open surface, three edges.
    let n = m.triangles.len() as u32 - 1;
    let mut open = bin[..84 + 50 * n as usize].to_vec();
    open[80..84].copy_from_slice(&n.to_le_bytes());
    let s = StlSource::read(&open[..], reference).unwrap();
    let w = s.warnings().join("; ");
    assert!(
        w.contains("mesh mesh: open surface: 3 boundary edge"),
        "{w}"
    );
    // A reference area of 5e-324 m² is refused like the configuration's.
    let tiny = RefGeometry {
        s_m2: 5e-324,
        ..reference
    };
    assert!(StlSource::read(&bin[..], tiny).is_err());
}

// ---- Fault 6: study ranges -------------------------------------------------------------------

#[test]
fn a_study_range_whose_width_overflows_is_refused() {
    let text = "[study]\nbase = \"paper\"\nsampling = \"lhs\"\ndesigns = 2\n\
        [[parameter]]\npath = \"vehicle.wing.span_m\"\nrange = [-1e308, 1e308]\n";
    let e = Study::from_toml_str(text, &no_file)
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("parameter[0].range") && e.contains("finite width"),
        "{e}"
    );
}

#[test]
fn bad_monte_carlo_options_are_refused_before_any_run() {
    use ahv::montecarlo::{Dispersion, MonteCarloOptions};
    let ok = MonteCarloOptions {
        runs: 3,
        seed: 1,
        sigma: Dispersion {
            c_lift: 0.05,
            c_drag: 0.05,
            c_thrust: 0.05,
            c_pitch: 0.05,
        },
        control: ahv::pipeline::Control::Lqr,
        sim: SimOptions::default(),
    };
    assert!(ok.validate().is_ok());
    let runs0 = MonteCarloOptions {
        runs: 0,
        ..ok.clone()
    };
    assert!(runs0.validate().unwrap_err().to_string().contains("runs"));
    let mut nan = ok.clone();
    nan.sim.q_max_pa = f64::NAN;
    assert!(nan.validate().unwrap_err().to_string().contains("q_max_pa"));
}

// ---- Property tests: parsers and validators ------------------------------------------------------

/// Hostile numbers, as TOML / JSON text.
const HOSTILE: [&str; 14] = [
    "0", "-1", "5e-324", "1e-300", "1e308", "-1e308", "1e300", "nan", "inf", "-inf", "1e9", "-0.0",
    "3", "0.5",
];

/// The `key = number` lines of a TOML text (their indices).
fn number_lines(text: &str) -> Vec<usize> {
    text.lines()
        .enumerate()
        .filter(|(_, l)| {
            let l = l.trim_start();
            !l.starts_with('#')
                && l.split_once('=').is_some_and(|(_, v)| {
                    let v = v.split('#').next().unwrap_or("").trim();
                    v.parse::<f64>().is_ok() || v.starts_with('[')
                })
        })
        .map(|(i, _)| i)
        .collect()
}

/// `text` with line `i`'s value replaced by `value` (each number of an array line).
fn mutate_line(text: &str, i: usize, value: &str) -> String {
    text.lines()
        .enumerate()
        .map(|(k, l)| {
            if k != i {
                return l.to_string();
            }
            let (key, v) = l.split_once('=').unwrap_or((l, ""));
            let v = v.split('#').next().unwrap_or("").trim();
            if v.starts_with('[') {
                let n = v.matches(',').count() + 1;
                format!("{key}= [{}]", vec![value; n].join(", "))
            } else {
                format!("{key}= {value}")
            }
        })
        .collect::<Vec<_>>()
        .join("\n")
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(cases(48)))]

    /// A configuration with one number made hostile: an error, or a vehicle whose mesh is
    /// finite everywhere.
    #[test]
    fn config_loader_errs_or_gives_a_finite_mesh(
        preset in 0usize..2,
        pick in 0usize..1000,
        value in 0usize..HOSTILE.len(),
        second in 0usize..1000,
    ) {
        let base = if preset == 0 {
            ahv::config::default_toml()
        } else {
            ahv::config::preset_toml("winged-cone").unwrap()
        };
        let lines = number_lines(&base);
        let mut text = mutate_line(&base, lines[pick % lines.len()], HOSTILE[value]);
        if second % 3 == 0 {
            text = mutate_line(&text, lines[second % lines.len()], HOSTILE[(value + 5) % HOSTILE.len()]);
        }
        if let Ok(c) = Config::from_toml_str(&text).and_then(Config::validate) {
            let m = c.vehicle.with_target_panels(300).mesh(&Deflections::default());
            prop_assert!(m.vertices.iter().all(|v| v.iter().all(|c| c.is_finite())));
            prop_assert!(m.panels.iter().all(|p| p.area_m2.is_finite() && p.normal.iter().all(|c| c.is_finite())));
        }
    }

    /// A model file with one number made hostile: an error, or a model whose checked
    /// evaluation inside its validity is finite or an error naming the point.
    #[test]
    fn model_loader_errs_or_evaluates_finitely(
        pick in 0usize..10_000,
        value in 0usize..HOSTILE.len(),
        u in proptest::array::uniform8(0.0f64..1.0),
    ) {
        let text = paper_json();
        // Replace the pick-th JSON number.
        let mut spans = Vec::new();
        let b = text.as_bytes();
        let mut i = 0;
        while i < b.len() {
            if (b[i] == b'-' || b[i].is_ascii_digit()) && i > 0 && matches!(b[i - 1], b' ' | b'[' | b':') {
                let s = i;
                while i < b.len() && (b[i].is_ascii_digit() || b"+-.eE".contains(&b[i])) {
                    i += 1;
                }
                spans.push((s, i));
            } else {
                i += 1;
            }
        }
        let (s, e) = spans[pick % spans.len()];
        let v = match HOSTILE[value] { "nan" | "inf" => "1e999", "-inf" => "-1e999", x => x };
        let mutated = format!("{}{v}{}", &text[..s], &text[e..]);
        if let Ok(AnyModel::Terms(m)) = AnyModel::from_json_str(&mutated) {
            let r = m.validity.as_array();
            let at = |k: usize, d: f64| r[k].map_or(d, |iv| iv.min + u[k] * (iv.max - iv.min));
            let x = ModelInputs {
                mach: at(0, 6.0), alpha_deg: at(1, 2.0), beta_deg: at(2, 0.0), de1_deg: at(3, 0.0),
                de2_deg: at(4, 0.0), dr_deg: at(5, 0.0), altitude_km: at(6, 30.0), phi: at(7, 0.5),
            };
            if let Ok(o) = m.try_eval(&x) {
                let text = format!("{o:?}");
                prop_assert!(!has_non_finite(&text), "{}", text);
            }
        }
    }

    /// Arbitrary expression text (the grammar's alphabet, long chains included): a parse error
    /// or a model, never a panic or a stack overflow.
    #[test]
    fn expression_parser_never_panics(
        parts in proptest::collection::vec("[a-z_]{1,6}|[0-9.eE+-]{1,6}|[-+*/^(),]| ", 0..60),
        repeat in 1usize..3000,
    ) {
        let unit = parts.concat();
        let text = vec![unit.as_str(); repeat.min(20_000 / (unit.len() + 1))].join("+");
        let _ = AnyModel::from_json_str(&expr_model(&text));
    }

    /// STL bytes: random, or a valid file cut, with bytes flipped: an error, or a mesh whose
    /// vertices and panels are finite and whose caveats are reported.
    #[test]
    fn stl_reader_errs_or_gives_finite_panels(
        cut in 0usize..20_000,
        flips in proptest::collection::vec((0usize..20_000, any::<u8>()), 0..6),
        ascii in any::<bool>(),
    ) {
        let m = ahv::geometry::Vehicle::default().with_target_panels(100).mesh(&Deflections::default());
        let mut bytes = if ascii {
            let mut t = String::from("solid x\n");
            for tri in m.triangles.iter().take(40) {
                t.push_str("facet normal 0 0 0\nouter loop\n");
                for &v in tri {
                    let p = m.vertices[v];
                    t.push_str(&format!("vertex {} {} {}\n", p.x, p.y, p.z));
                }
                t.push_str("endloop\nendfacet\n");
            }
            t.push_str("endsolid x\n");
            t.into_bytes()
        } else {
            ahv::geometry::stl::write_binary(&m)
        };
        for (at, b) in flips {
            let n = bytes.len();
            bytes[at % n] = b;
        }
        let n = bytes.len();
        bytes.truncate(n - cut % (n / 4).max(1));
        if let Ok((mesh, report)) = ahv::geometry::stl::read_checked(&bytes) {
            prop_assert!(mesh.vertices.iter().all(|v| v.iter().all(|c| c.is_finite())));
            prop_assert!(mesh.panels.iter().all(|p| p.area_m2.is_finite() && p.area_m2 > 0.0));
            prop_assert_eq!(report.facets - report.zero_area_facets, mesh.triangles.len());
        }
    }

    /// A study file with hostile numbers: an error, or designs whose values are all finite.
    #[test]
    fn study_loader_errs_or_gives_finite_designs(
        lo in 0usize..HOSTILE.len(),
        hi in 0usize..HOSTILE.len(),
        designs in 0usize..HOSTILE.len(),
        sampling in 0usize..3,
    ) {
        let s = ["lhs", "sobol", "grid"][sampling];
        let d = if sampling == 2 { String::new() } else { format!("designs = {}\n", HOSTILE[designs]) };
        let text = format!(
            "[study]\nbase = \"paper\"\nsampling = \"{s}\"\n{d}\
             [[parameter]]\npath = \"vehicle.wing.span_m\"\nrange = [{}, {}]\n",
            HOSTILE[lo], HOSTILE[hi]
        );
        if let Ok(study) = Study::from_toml_str(&text, &no_file) {
            prop_assert!(study.designs.iter().flatten().all(|v| v.is_finite()));
        }
    }

    /// The viscous options: an error naming a field, or finite settings.
    #[test]
    fn viscous_validator_errs_or_is_finite(
        t in 0usize..HOSTILE.len() + 1,
        r in 0usize..HOSTILE.len() + 1,
        k in 0usize..HOSTILE.len(),
        h in 0usize..HOSTILE.len(),
    ) {
        let num = |i: usize| HOSTILE.get(i).map(|s| s.parse::<f64>().unwrap_or(f64::NAN));
        let i = ViscousInputs {
            wall_temperature_k: num(t),
            nose_radius_m: num(r),
            transition_re_theta_over_mach: num(k).unwrap_or(200.0),
            ..ViscousInputs::default()
        };
        if let Ok(c) = i.config(num(h).unwrap_or(25.0), Some(0.3)) {
            let text = format!("{c:?}");
            prop_assert!(!has_non_finite(&text), "{}", text);
        }
    }
}
