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
    // Every parameter value (issue 26): they rebuild the very vehicle the table came from.
    let params: ahv::geometry::VehicleConfig =
        serde_json::from_value(side["geometry"]["parameters"].clone()).unwrap();
    let rebuilt = ahv::geometry::Vehicle::try_from(params).unwrap();
    assert_eq!(rebuilt, ahv::geometry::Vehicle::default());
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
/// Binary STL of `tris` (f32 coordinates, zero normals: the reader takes the winding).
fn binary_stl(tris: &[[[f64; 3]; 3]]) -> Vec<u8> {
    let mut out = vec![0u8; 80];
    out.extend_from_slice(&(tris.len() as u32).to_le_bytes());
    for t in tris {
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
    binary_stl(&tris)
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

/// `sphere_stl` moved by `dx` along x.
fn sphere_stl_at(n_t: usize, n_p: usize, dx: f32) -> Vec<u8> {
    let mut b = sphere_stl(n_t, n_p);
    let n = u32::from_le_bytes(b[80..84].try_into().unwrap()) as usize;
    for t in 0..n {
        for v in 0..3 {
            let at = 84 + t * 50 + 12 + v * 12;
            let x = f32::from_le_bytes(b[at..at + 4].try_into().unwrap()) + dx;
            b[at..at + 4].copy_from_slice(&x.to_le_bytes());
        }
    }
    b
}

#[test]
fn several_named_meshes_keep_a_method_each() {
    // Two unit spheres 3 m apart as parts `front` and `back` (issue 15): each part is a
    // component with its own methods, and each equals, bit for bit, the same sphere given alone.
    let dir = tmp();
    let (front, back) = (dir.path().join("front.stl"), dir.path().join("back.stl"));
    std::fs::write(&front, sphere_stl_at(20, 40, 0.0)).unwrap();
    std::fs::write(&back, sphere_stl_at(20, 40, 3.0)).unwrap();
    let (f, b) = (
        format!("front={}", front.display()),
        format!("back={}", back.display()),
    );
    let point = |extra: &[&str]| {
        let mut args = vec![
            "aero", "point", "--sref", "3.14159", "--mach", "6", "--alpha", "10", "--json",
        ];
        args.extend_from_slice(extra);
        ahv_json(&args)
    };
    let both = point(&[
        "--mesh",
        &f,
        "--mesh",
        &b,
        "--windward",
        "newtonian",
        "--windward",
        "back=tangent-cone",
        "--leeward",
        "zero",
    ]);
    let alone_front = point(&[
        "--mesh",
        front.to_str().unwrap(),
        "--windward",
        "newtonian",
        "--leeward",
        "zero",
    ]);
    let alone_back = point(&[
        "--mesh",
        back.to_str().unwrap(),
        "--windward",
        "tangent-cone",
        "--leeward",
        "zero",
    ]);
    for key in ["c_lift", "c_drag", "c_pitch"] {
        assert_eq!(
            both["components"]["front"][key],
            alone_front["components"]["mesh"][key]
        );
        assert_eq!(
            both["components"]["back"][key],
            alone_back["components"]["mesh"][key]
        );
    }
    // The methods differ, so the two identical spheres give different drag.
    assert_ne!(
        both["components"]["front"]["c_drag"],
        both["components"]["back"]["c_drag"]
    );
    // A method for a part that does not exist, an unnamed mesh among named ones: exit 2.
    for extra in [
        &["--mesh", &f, "--windward", "wing=newtonian"][..],
        &["--mesh", &f, "--mesh", back.to_str().unwrap()],
        &["--mesh", &f, "--mesh", &f],
    ] {
        let mut args = vec!["aero", "point", "--mach", "6", "--alpha", "0"];
        args.extend_from_slice(extra);
        let o = ahv(&args);
        assert_eq!(o.status.code(), Some(2), "{extra:?}");
        assert!(!o.stderr.is_empty());
    }
}

/// A closed surface of revolution about the x axis as binary STL: `profile` is (x, r) from a
/// point on the axis to a point on the axis, `n` sides; triangles wound outward.
fn revolution_stl(profile: &[(f64, f64)], n: usize) -> Vec<u8> {
    use std::f64::consts::PI;
    let p = |i: usize, j: usize| {
        let (x, r) = profile[i];
        let t = 2.0 * PI * (j % n) as f64 / n as f64;
        [x, r * t.cos(), r * t.sin()]
    };
    let mut tris = Vec::new();
    for i in 0..profile.len() - 1 {
        for j in 0..n {
            if profile[i].1 > 0.0 {
                tris.push([p(i, j), p(i, j + 1), p(i + 1, j)]);
            }
            if profile[i + 1].1 > 0.0 {
                tris.push([p(i, j + 1), p(i + 1, j + 1), p(i + 1, j)]);
            }
        }
    }
    binary_stl(&tris)
}

#[test]
fn apollo_capsule_as_tudat_tests_it() {
    // Tudat's unit test of its hypersonic local-inclination analysis (the Apollo capsule of
    // `testApolloCapsuleCoefficients.h`): nose radius 4.694 m, middle radius 1.956 m, side
    // (torus) radius 0.196 m, a 33° rear cone 2.662 m long; S = pi 1.956^2, l = 3.9116 m, moment
    // reference (-0.6624, 0, 0.1369) m; modified Newtonian windward at Mach 20, alpha 0. Tudat
    // expects C_A = 1.51 +- 0.1 and C_m = -0.052 +- 0.05 (its tolerances). Also, tighter, the
    // exact modified-Newtonian integral over the same profile: within 0.5 % (faceting).
    use std::f64::consts::PI;
    let (rn, rm, rs, rear_len, rear) = (
        4.694_f64,
        1.956_f64,
        0.196_f64,
        2.662_f64,
        33f64.to_radians(),
    );
    let phi = ((rm - rs) / (rn - rs)).asin();
    let mut prof = Vec::new();
    for k in 0..=60 {
        let psi = phi * k as f64 / 60.0;
        prof.push((rn * (1.0 - psi.cos()), rn * psi.sin()));
    }
    let c = (rn * (1.0 - phi.cos()) + rs * phi.cos(), rm - rs);
    for k in 1..=30 {
        let psi = phi + (PI / 2.0 + rear - phi) * k as f64 / 30.0;
        prof.push((c.0 - rs * psi.cos(), c.1 + rs * psi.sin()));
    }
    let (x0, r0) = *prof.last().unwrap();
    for k in 1..=8 {
        let s = rear_len * k as f64 / 8.0;
        prof.push((x0 + s, r0 - s * rear.tan()));
    }
    let (xe, re) = *prof.last().unwrap();
    for k in 1..=8 {
        prof.push((xe, re * (1.0 - k as f64 / 8.0)));
    }
    let dir = tmp();
    let stl = dir.path().join("apollo.stl");
    std::fs::write(&stl, revolution_stl(&prof, 144)).unwrap();
    let (sref, lref, zref) = (PI * rm * rm, 3.9116, 0.1369);
    let v = ahv_json(&[
        "aero",
        "point",
        "--mesh",
        stl.to_str().unwrap(),
        "--sref",
        &sref.to_string(),
        "--cref",
        &lref.to_string(),
        "--bref",
        &lref.to_string(),
        "--moment-ref",
        &format!("0.6624,0,{zref}"),
        "--windward",
        "newtonian",
        "--leeward",
        "zero",
        "--mach",
        "20",
        "--alpha",
        "0",
        "--json",
    ]);
    let cd = v["c_drag"].as_f64().unwrap();
    let cm = v["c_pitch"].as_f64().unwrap();
    // Exact: Cp_max [pi rn^2 (1 - cos^4 phi)/2 + 2 pi rs ((rm - rs) I3 + rs cos^4(phi)/4)] / S with
    // I3 = int_phi^{pi/2} cos^3 = 2/3 - (sin phi - sin^3 phi / 3); Cp_max from the Rayleigh pitot
    // formula at Mach 20, gamma 1.4.
    let (g, m) = (1.4_f64, 20.0_f64);
    let p02 = ((g + 1.0).powi(2) * m * m / (4.0 * g * m * m - 2.0 * (g - 1.0))).powf(g / (g - 1.0))
        * (1.0 - g + 2.0 * g * m * m)
        / (g + 1.0);
    let cp_max = (p02 - 1.0) / (0.5 * g * m * m);
    let i3 = 2.0 / 3.0 - (phi.sin() - phi.sin().powi(3) / 3.0);
    let exact = cp_max
        * (PI * rn * rn * (1.0 - phi.cos().powi(4)) / 2.0
            + 2.0 * PI * rs * ((rm - rs) * i3 + rs * phi.cos().powi(4) / 4.0))
        / sref;
    assert!((cd / exact - 1.0).abs() < 5e-3, "C_A {cd} vs exact {exact}");
    assert!((cd - 1.51).abs() <= 0.1, "C_A {cd} vs Tudat 1.51 +- 0.1");
    // At alpha 0 the axial force acts on the axis, zref below the reference: C_m = -C_A zref / l.
    assert!((cm + cd * zref / lref).abs() < 1e-3, "C_m {cm}");
    assert!(
        (cm + 0.052).abs() <= 0.05,
        "C_m {cm} vs Tudat -0.052 +- 0.05"
    );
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

#[test]
fn rates_in_point_and_sweep() {
    // `--rates`: the point gains rate_step and the 18 derivatives (damped: C_m,q, C_l,p,
    // C_n,r < 0); the sweep gains the same columns before fallback_panels, equal to the point's
    // values (the same per-component differences; 1e-9 of C_m,q: a superposed moving surface's
    // panels equal the point's to round-off), its other columns unchanged; a bad step is exit 2
    // naming the flag.
    let p = ahv_json(&[
        "aero", "point", "--mach", "6", "--alpha", "3", "--de1", "5", "--rates", "--json",
    ]);
    assert_eq!(p["rate_step"].as_f64(), Some(1e-4));
    for k in ["c_pitch_q", "c_roll_p", "c_yaw_r"] {
        assert!(p[k].as_f64().unwrap() < 0.0, "{k}: {}", p[k]);
    }
    let names = ahv::aero::rates::RateDerivatives::NAMES;
    let dir = tmp();
    let (a, b) = (dir.path().join("r.csv"), dir.path().join("plain.csv"));
    let common = [
        "aero", "sweep", "--mach", "6", "--alpha", "0,3", "--de1", "5",
    ];
    let mut args = common.to_vec();
    args.extend(["--rates", "--out", a.to_str().unwrap()]);
    assert!(ahv(&args).status.success());
    let mut args = common.to_vec();
    args.extend(["--out", b.to_str().unwrap()]);
    assert!(ahv(&args).status.success());
    let with = std::fs::read_to_string(&a).unwrap();
    let plain = std::fs::read_to_string(&b).unwrap();
    let header: Vec<&str> = with.lines().next().unwrap().split(',').collect();
    assert_eq!(&header[12..30], &names[..]);
    assert_eq!(header[30], "fallback_panels");
    for (lw, lp) in with.lines().skip(1).zip(plain.lines().skip(1)) {
        let w: Vec<&str> = lw.split(',').collect();
        let q: Vec<&str> = lp.split(',').collect();
        assert_eq!(&w[..12], &q[..12]);
        assert_eq!(w[30], q[12]);
    }
    let row: Vec<&str> = with.lines().nth(2).unwrap().split(',').collect();
    let scale = p["c_pitch_q"].as_f64().unwrap().abs();
    for (j, k) in names.iter().enumerate() {
        let (r, q) = (row[12 + j].parse::<f64>().unwrap(), p[k].as_f64().unwrap());
        assert!((r - q).abs() <= 1e-9 * scale, "{k}: {r} vs {q}");
    }
    let side: serde_json::Value =
        serde_json::from_slice(&std::fs::read(dir.path().join("r.csv.json")).unwrap()).unwrap();
    assert_eq!(side["rate_step"].as_f64(), Some(1e-4));
    let out = ahv(&[
        "aero",
        "point",
        "--mach",
        "6",
        "--alpha",
        "3",
        "--rates",
        "--rate-step",
        "0.5",
    ]);
    assert_eq!(out.status.code(), Some(2));
    // The library's message, the same from the wheel: the field as the interface names it.
    assert!(String::from_utf8_lossy(&out.stderr).contains("rate_step = 0.5"));
}
