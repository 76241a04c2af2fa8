// SCRATCH: diagnose which coefficient group moves the control effect. Not committed.
use ahv::dynamics::model::{AirframeData, ForceCoefficients, ForceInputs, ForceModel, Validity};
use ahv::dynamics::trim::{TrimOptions, trim};
use ahv::dynamics::Vehicle6Dof; use ahv::dynamics::eom::VehicleOptions;
use ahv::fit::{AnyModel, TableModel};
use ahv::pipeline::FlightPoint;
use std::path::Path;

struct Hybrid<'a> {
    table: &'a TableModel,
    aero_only: &'a TableModel,
    fit: &'a AnyModel,
    aero_from_fit: bool,
    engine_from_fit: bool,
    pitch_only: bool,
}

impl ForceModel for Hybrid<'_> {
    fn coefficients(&self, x: &ForceInputs) -> ForceCoefficients {
        let t = self.table.coefficients(x);
        let ta = self.aero_only.coefficients(x);
        let mi = ahv::dynamics::fit_model::model_inputs(x);
        let AnyModel::Terms(m) = self.fit else { panic!() };
        let f = m.eval(&mi);
        let mut c = t;
        if self.aero_from_fit {
            if !self.pitch_only {
                c.c_lift += f.c_lift_a - ta.c_lift;
                c.c_drag += f.c_drag_a - ta.c_drag;
            }
            c.c_pitch += f.c_pitch_a - ta.c_pitch;
        }
        if self.engine_from_fit {
            let (el, ed, em) = (t.c_lift - ta.c_lift, t.c_drag - ta.c_drag, t.c_pitch - ta.c_pitch);
            if !self.pitch_only {
                c.c_lift += f.c_lift_e - el;
                c.c_drag += f.c_drag_e - ed;
                c.c_thrust = f.c_thrust;
                c.fuel_flow_kg_s = f.fuel_flow;
            }
            c.c_pitch += f.c_pitch_e - em;
        }
        c
    }
    fn airframe(&self) -> AirframeData { self.table.airframe() }
    fn validity(&self) -> Validity { ForceModel::validity(self.table) }
}

fn main() {
    if std::env::var("PROBE").is_ok() {
        let ms: Vec<String> = std::env::args().skip(2).collect();
        let ms: Vec<&str> = ms.iter().map(|s| s.as_str()).collect();
        probe(&std::env::args().nth(1).unwrap(), &ms, &[(5.97, 1.178, 5.149), (6.5, 2.837, 7.881)]);
        return;
    }
    let dir = std::env::args().nth(1).unwrap_or("/tmp/rp".into());
    let model = std::env::args().nth(2).unwrap_or("model_searched.json".into());
    let d = Path::new(&dir);
    let fit = AnyModel::from_json_str(&std::fs::read_to_string(d.join(&model)).unwrap()).unwrap();
    let AnyModel::Terms(m) = &fit else { panic!() };
    let v = m.vehicle.clone();
    let table = ahv::request::fit::table_model_of(&d.join("aero.csv"), Some(&d.join("engine.csv")), v.clone()).unwrap();
    let aero_only = ahv::request::fit::table_model_of(&d.join("aero.csv"), None, v).unwrap();
    for (label, a, e, p) in [("table", false, false, false), ("fit aero", true, false, false), ("fit engine", false, true, false), ("fit both", true, true, false), ("fit aero Cm", true, false, true), ("fit engine Cm", false, true, true)] {
        let h = Hybrid { table: &table, aero_only: &aero_only, fit: &fit, aero_from_fit: a, engine_from_fit: e, pitch_only: p };
        let veh = Vehicle6Dof::from_model(&h, &VehicleOptions::default()).unwrap();
        let mut line = format!("{label:>14}:");
        for pt in FlightPoint::TABLE6 {
            let t = trim(&veh, &h, pt.speed_m_s, pt.altitude_km * 1e3, &TrimOptions::default()).unwrap();
            let r = t.root.unwrap();
            let pole = match (t.state, t.controls) {
                (Some(x0), Some(u0)) => ahv::dynamics::linearize::linearize(&veh, &h, &x0, &u0).ok().and_then(|l| l.modes.iter().filter(|m| m.name == "short_period").map(|m| m.re).reduce(f64::max)),
                _ => None,
            };
            line += &format!("  a {:.3} de {:.3} phi {:.4} sp {:.3} |", r.alpha_rad.to_degrees(), r.de_rad.to_degrees(), r.phi, pole.unwrap_or(f64::NAN));
        }
        println!("{line}");
    }
}

#[allow(dead_code)]
pub fn probe(dir: &str, models: &[&str], pts: &[(f64, f64, f64)]) {
    let d = Path::new(dir);
    let v = ahv::fit::model::VehicleData::paper(43.0);
    let aero_only = ahv::request::fit::table_model_of(&d.join("aero.csv"), None, v).unwrap();
    for &(m, a, de) in pts {
        let x = |a: f64| ahv::fit::ModelInputs { mach: m, alpha_deg: a, beta_deg: 0.0, de1_deg: de, de2_deg: de, dr_deg: 0.0, altitude_km: 30.0, phi: 0.3 };
        let t = |a: f64| aero_only.eval(&x(a)).unwrap();
        let (t0, tm, tp) = (t(a), t(a - 0.1), t(a + 0.1));
        let mut line = format!("Ma {m} a {a} de {de}: table CL {:.5} CD {:.5} Cm {:.5} dCm/da {:.4} dCL/da {:.4}", t0.c_lift, t0.c_drag, t0.c_pitch, (tp.c_pitch - tm.c_pitch) / 0.2, (tp.c_lift - tm.c_lift) / 0.2);
        for name in models {
            let fit = AnyModel::from_json_str(&std::fs::read_to_string(d.join(name)).unwrap()).unwrap();
            let AnyModel::Terms(mm) = &fit else { panic!() };
            let f = |a: f64| mm.eval(&x(a));
            let (f0, fm, fp) = (f(a), f(a - 0.1), f(a + 0.1));
            line += &format!("\n   {name}: CL {:.5} CD {:.5} Cm {:.5} dCm/da {:.4} dCL/da {:.4}", f0.c_lift_a, f0.c_drag_a, f0.c_pitch_a, (fp.c_pitch_a - fm.c_pitch_a) / 0.2, (fp.c_lift_a - fm.c_lift_a) / 0.2);
        }
        println!("{line}");
    }
}
