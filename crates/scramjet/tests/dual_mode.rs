//! The dual-mode combustor level (`combustor = "dual_mode"`, `ahv_scramjet::dualmode`):
//! conservation, limits against independent relations (isentropic flow, the normal shock, the
//! equilibrium Rayleigh burner of `ahv_gas`), convergence of the march, and the statuses.
//! The paper's trends over the Table 3 grid are in `dual_mode_trends.rs`.

use ahv_gas::equilibrium::rayleigh_h2_air;
use ahv_gas::isentropic::{Branch, area_ratio, mach_from_area_ratio, p0_over_p, t0_over_t};
use ahv_gas::thermo::Mixture;
use ahv_scramjet::dualmode::{
    BurnerChemistry, DualModeInput, dual_mode_duct, isolator_exit, isolator_limit_pressure_ratio,
    stoichiometric_fuel_air_ratio, unstart_margin,
};
use ahv_scramjet::*;
use approx::assert_relative_eq;

const R: f64 = 287.05;

/// Isolator entry at Mach `m2`, `t2_k`, `p2_pa`, unit area (perfect-gas air as the inlet).
fn input(m2: f64, t2_k: f64, p2_pa: f64, phi: f64, ratio: f64, steps: usize) -> DualModeInput {
    let u2 = m2 * (1.4 * R * t2_k).sqrt();
    DualModeInput {
        air_mass_flow_kg_s: p2_pa / (R * t2_k) * u2,
        u2_m_s: u2,
        p2_pa,
        t2_k,
        area2_m2: 1.0,
        burner_area_ratio: ratio,
        phi,
        eta_c: 1.0,
        fuel_t_k: 300.0,
        shape: 1.0,
        steps,
        chemistry: BurnerChemistry::Complete,
    }
}

/// The Table 1 engine's isolator entry at Mach 6 / 30 km (scramjet.md §9 chain): M 4.7563,
/// T 336.21 K, p 4495.7 Pa.
fn engine_entry(phi: f64, steps: usize) -> DualModeInput {
    input(4.7563, 336.21, 4495.7, phi, 2.0, steps)
}

/// The duct's own entry temperature T₂ = p₂/(ρ₂R_mix) (same ρ, u, p as the inlet).
fn duct_t2(inp: &DualModeInput) -> f64 {
    inp.p2_pa * inp.u2_m_s * inp.area2_m2
        / (inp.air_mass_flow_kg_s * Mixture::air().gas_constant_j_kg_k())
}

fn stream_thrust(s: &ahv_scramjet::dualmode::DuctState, mdot: f64) -> f64 {
    mdot * s.u_m_s + s.p_pa * s.area_m2
}

#[test]
fn engine_off_diverging_burner_is_isentropic() {
    // φ = 0: no heat, no mass; the march must follow the isentropic area–Mach relation of
    // γ 1.4 (c_p/R of 21/79 air is 3.50–3.51 at 200–340 K). 2e-3.
    let inp = engine_entry(0.0, 200);
    let d = dual_mode_duct(&inp).unwrap();
    assert_eq!(d.mode, Some(EngineMode::Scram));
    let m2 = 4.7563;
    let m4 = mach_from_area_ratio(area_ratio(m2, 1.4) * 2.0, 1.4, Branch::Supersonic).unwrap();
    let e = d.burner_exit;
    assert_relative_eq!(e.mach(), m4, max_relative = 2e-3);
    let p4 = inp.p2_pa * p0_over_p(m2, 1.4) / p0_over_p(m4, 1.4);
    assert_relative_eq!(e.p_pa, p4, max_relative = 2e-3);
    assert_relative_eq!(
        e.t_k,
        duct_t2(&inp) * t0_over_t(m2, 1.4) / t0_over_t(m4, 1.4),
        max_relative = 2e-3
    );
}

#[test]
fn diverging_march_conserves_mass_momentum_energy() {
    for phi in [0.2, 0.5] {
        let inp = engine_entry(phi, 40);
        let d = dual_mode_duct(&inp).unwrap();
        let e = d.burner_exit;
        let f = phi * stoichiometric_fuel_air_ratio();
        assert_relative_eq!(d.fuel_air_ratio, f, max_relative = 1e-15);
        // Mass: ρuA = ṁ(1 + f).
        let rho = e.p_pa / (e.r_j_kg_k * e.t_k);
        let mdot4 = inp.air_mass_flow_kg_s * (1.0 + f);
        assert_relative_eq!(rho * e.u_m_s * e.area_m2, mdot4, max_relative = 1e-10);
        assert_relative_eq!(d.mass_flow_exit_kg_s, mdot4, max_relative = 1e-15);
        if d.mode == Some(EngineMode::Scram) {
            // Momentum: F4 = F2 + ∫p dA (the wall force the march reports).
            let f2 = inp.air_mass_flow_kg_s * inp.u2_m_s + inp.p2_pa * inp.area2_m2;
            assert_relative_eq!(
                stream_thrust(&e, mdot4),
                f2 + d.wall_force_n,
                max_relative = 1e-10
            );
        }
        // Energy: h4 + u4²/2 = (h_air(T2) + u2²/2 + f h_H2(300 K))/(1 + f).
        let air = Mixture::air();
        let h2 = ahv_gas::thermo::Species::H2;
        let ht = (air.h_j_kg(duct_t2(&inp))
            + 0.5 * inp.u2_m_s.powi(2)
            + f * h2.h_j_mol(300.0) / h2.molar_mass_kg_mol())
            / (1.0 + f);
        let h4 = d.products.h_j_kg(e.t_k) + 0.5 * e.u_m_s.powi(2);
        assert!(
            (h4 - ht).abs() < 1e-9 * ht.abs().max(1e6),
            "{phi}: {h4} vs {ht}"
        );
    }
}

#[test]
fn march_converges_at_second_order() {
    let t = |n: usize| {
        dual_mode_duct(&engine_entry(0.2, n))
            .unwrap()
            .burner_exit
            .p_pa
    };
    let exact = t(2560);
    let (e20, e40, e80) = (
        (t(20) - exact).abs(),
        (t(40) - exact).abs(),
        (t(80) - exact).abs(),
    );
    // Observed order ≈ 1.5–1.6 (trapezoidal wall force, exact node enthalpies).
    for (coarse, fine) in [(e20, e40), (e40, e80)] {
        let order = (coarse / fine).log2();
        assert!(order > 1.3 && order < 2.2, "order {order}");
    }
    // The default 40 steps are within 1e-4 of the converged exit pressure.
    assert!(e40 / exact < 1e-4, "{}", e40 / exact);
}

#[test]
fn constant_area_burner_matches_the_equilibrium_rayleigh_line() {
    // A4 = A2 and a single cell is the constant-area burner: compare with
    // `rayleigh_h2_air` (equilibrium products, an independent algorithm) at the entry of its
    // Cantera vectors (Mach 8 / 85 kft, M2 3, Tt2 3069.8 K, 1 bar, φ 0.3). Lean products at
    // ~2080 K still dissociate (NO, OH): complete combustion is 2.1 % hot in T, 3.0 % high in p
    // and 0.6 % slow in u (the model's stated weakness); bounds 2.5 / 3.5 / 1 %.
    let m2 = 3.0;
    let t2 = 3069.8 / (1.0 + 0.2 * m2 * m2);
    let u2 = m2 * Mixture::air().sound_speed_m_s(t2);
    let mut inp = input(m2, t2, 1e5, 0.3, 1.0, 1);
    inp.u2_m_s = u2;
    inp.air_mass_flow_kg_s = 1e5 / (R * t2) * u2;
    let d = dual_mode_duct(&inp).unwrap();
    assert_eq!(d.mode, Some(EngineMode::Scram));
    let eq = rayleigh_h2_air(t2, 1e5, u2, 0.3, 300.0, 1.0).unwrap();
    let e = d.burner_exit;
    assert_relative_eq!(e.t_k, eq.exit.t_k, max_relative = 0.025);
    assert!(e.t_k > eq.exit.t_k);
    assert_relative_eq!(e.p_pa, eq.exit.p_pa, max_relative = 0.035);
    assert_relative_eq!(e.u_m_s, eq.velocity_m_s, max_relative = 0.01);
    // More fuel chokes it; with no area relief there is no ram mode.
    let mut rich = inp;
    rich.phi = 1.0;
    let d = dual_mode_duct(&rich).unwrap();
    assert_eq!(d.mode, None);
    assert_eq!(
        d.unstart_reason,
        Some(UnstartReason::ConstantAreaBurnerChoked)
    );
}

#[test]
fn equilibrium_exit_of_the_constant_area_burner_is_the_equilibrium_rayleigh_line() {
    // The same constant-area single cell with `equilibrium_exit`: the exit state and
    // composition are iterated to the H2–air equilibrium at the exit's own T and p, which is
    // exactly what `rayleigh_h2_air` solves with another algorithm (golden section and
    // Illinois on the equilibrium Rayleigh line, checked against Cantera). Agreement to the
    // iterations' tolerances: 1e-7.
    let m2 = 3.0;
    let t2 = 3069.8 / (1.0 + 0.2 * m2 * m2);
    let u2 = m2 * Mixture::air().sound_speed_m_s(t2);
    for (phi, eta_c) in [(0.3, 1.0), (0.25, 0.9), (0.15, 1.0)] {
        let mut inp = input(m2, t2, 1e5, phi, 1.0, 1);
        inp.u2_m_s = u2;
        // The duct's air (21/79, R 288.19) at exactly t2, as `rayleigh_h2_air` takes it.
        inp.air_mass_flow_kg_s = 1e5 / (Mixture::air().gas_constant_j_kg_k() * t2) * u2;
        inp.eta_c = eta_c;
        inp.chemistry = BurnerChemistry::EquilibriumExit;
        let d = dual_mode_duct(&inp).unwrap();
        assert_eq!(d.mode, Some(EngineMode::Scram));
        let eq = rayleigh_h2_air(t2, 1e5, u2, phi, 300.0, eta_c).unwrap();
        let e = d.burner_exit;
        assert_relative_eq!(e.t_k, eq.exit.t_k, max_relative = 1e-7);
        assert_relative_eq!(e.p_pa, eq.exit.p_pa, max_relative = 1e-7);
        assert_relative_eq!(e.u_m_s, eq.velocity_m_s, max_relative = 1e-7);
        // Dissociation products are present and the complete-combustion exit is hotter.
        let complete = dual_mode_duct(&DualModeInput {
            chemistry: BurnerChemistry::Complete,
            ..inp
        })
        .unwrap();
        assert!(complete.burner_exit.t_k > e.t_k);
        assert!(d.products.x(ahv_gas::thermo::Species::OH) > 1e-4);
    }
}

#[test]
fn equilibrium_exit_conserves_mass_momentum_and_energy() {
    // The engine's isolator entry, scram (φ 0.3) and ram (φ 1): the exit with its equilibrium
    // composition closes the total enthalpy (formation enthalpies included) and the stream
    // thrust with the reported wall force, to round-off of the iterations.
    for phi in [0.3, 1.0] {
        let mut inp = engine_entry(phi, 40);
        inp.chemistry = BurnerChemistry::EquilibriumExit;
        let d = dual_mode_duct(&inp).unwrap();
        assert!(d.mode.is_some(), "φ {phi}: {d:?}");
        let e = d.burner_exit;
        let t2 = duct_t2(&inp);
        let f = d.fuel_air_ratio;
        let h_fuel = ahv_gas::thermo::Species::H2.h_j_mol(300.0)
            / ahv_gas::thermo::Species::H2.molar_mass_kg_mol();
        let ht = (Mixture::air().h_j_kg(t2) + 0.5 * inp.u2_m_s.powi(2) + f * h_fuel) / (1.0 + f);
        assert_relative_eq!(
            d.products.h_j_kg(e.t_k) + 0.5 * e.u_m_s * e.u_m_s,
            ht,
            max_relative = 1e-9
        );
        assert_relative_eq!(
            e.r_j_kg_k,
            d.products.gas_constant_j_kg_k(),
            max_relative = 1e-14
        );
        let f2 = inp.air_mass_flow_kg_s * inp.u2_m_s + inp.p2_pa * inp.area2_m2;
        assert_relative_eq!(
            stream_thrust(&e, d.mass_flow_exit_kg_s),
            f2 + d.wall_force_n,
            max_relative = 1e-9
        );
        // The composition is the equilibrium at the exit's own state.
        let again = ahv_gas::equilibrium::equilibrium_tp(
            &Mixture::h2_air(phi).unwrap(),
            e.t_k,
            e.p_pa,
            inp.eta_c,
        )
        .unwrap();
        for s in [ahv_gas::thermo::Species::H2O, ahv_gas::thermo::Species::OH] {
            assert_relative_eq!(d.products.x(s), again.mixture.x(s), max_relative = 1e-6);
        }
    }
}

#[test]
fn isolator_holds_up_to_the_normal_shock() {
    // Cold entry (M 2, 220 K: T3 ≈ 370 K, c_p/R of air 3.50–3.52 there): the core area
    // returns to A2 at the normal-shock pressure 4.5 p2 (perfect gas, γ 1.4), 3e-3.
    let (m2, t2, p2) = (2.0, 220.0, 1e4);
    let r_air = Mixture::air().gas_constant_j_kg_k();
    let u2 = m2 * (1.4 * r_air * t2).sqrt();
    let mdot = p2 / (r_air * t2) * u2;
    let ns = ahv_gas::normal_shock::normal_shock(m2, 1.4).unwrap();
    let at = |ratio: f64| isolator_exit(mdot, u2, p2, t2, 1.0, ratio * p2).unwrap();
    let limit = at(ns.p2_p1);
    assert_relative_eq!(limit.area_m2, 1.0, max_relative = 3e-3);
    assert_relative_eq!(limit.mach(), ns.m2, max_relative = 3e-3);
    // Weaker trains leave a supersonic or subsonic core narrower than the duct; a stronger
    // back-pressure does not fit.
    for r in [1.2, 2.0, 3.0, 4.0] {
        assert!(at(r).area_m2 < 1.0, "{r}");
    }
    assert!(at(1.02 * ns.p2_p1).area_m2 > 1.0);
    // p3 = p2 is no shock train: the entry state.
    let same = at(1.0);
    assert_relative_eq!(same.u_m_s, u2, max_relative = 1e-14);
    assert_relative_eq!(same.t_k, t2, max_relative = 1e-9);
}

#[test]
fn the_isolator_limit_is_the_normal_shock() {
    // The limit is where the core fills the duct again: 1e-9 on the area at the root, and
    // within 3e-3 of the perfect-gas normal shock of a cold entry (M 2, 220 K: 4.5 p2), as
    // `isolator_holds_up_to_the_normal_shock` finds by hand.
    let (m2, t2, p2) = (2.0, 220.0, 1e4);
    let r_air = Mixture::air().gas_constant_j_kg_k();
    let u2 = m2 * (1.4 * r_air * t2).sqrt();
    let mdot = p2 / (r_air * t2) * u2;
    let limit = isolator_limit_pressure_ratio(mdot, u2, p2, t2, 1.0).unwrap();
    assert_relative_eq!(limit, 4.5, max_relative = 3e-3);
    let at = isolator_exit(mdot, u2, p2, t2, 1.0, limit * p2).unwrap();
    assert_relative_eq!(at.area_m2, 1.0, max_relative = 1e-9);
    // The Table 1 entry at Mach 6 / 30 km (M 4.7563): the perfect-gas normal shock is 26.22;
    // c_p(T) of the hot post-shock air lowers it (the test allows 3 %).
    let inp = engine_entry(0.5, 40);
    let t = duct_t2(&inp);
    let hot = isolator_limit_pressure_ratio(inp.air_mass_flow_kg_s, inp.u2_m_s, inp.p2_pa, t, 1.0)
        .unwrap();
    let ns = ahv_gas::normal_shock::normal_shock(4.7563, 1.4)
        .unwrap()
        .p2_p1;
    assert_relative_eq!(hot, ns, max_relative = 3e-2);
    // No limit for a subsonic entry.
    let sub = 0.8 * (1.4 * r_air * t2).sqrt();
    assert_eq!(
        isolator_limit_pressure_ratio(p2 / (r_air * t2) * sub, sub, p2, t2, 1.0),
        None
    );
    // The margin: 1 without a shock train, 0 at the limit, negative beyond, none without both.
    assert_eq!(unstart_margin(Some(1.0), Some(limit)), Some(1.0));
    assert_relative_eq!(unstart_margin(Some(limit), Some(limit)).unwrap(), 0.0);
    assert!(unstart_margin(Some(1.1 * limit), Some(limit)).unwrap() < 0.0);
    assert_eq!(unstart_margin(None, Some(limit)), None);
    assert_eq!(unstart_margin(Some(2.0), None), None);
}

#[test]
fn the_margin_falls_with_the_shock_train_and_its_sign_is_the_unstart() {
    // Along δT at the Mach 6 / 30 km entry with a narrow burner (A4/A2 1.1, which unstarts
    // first): the duct's own limit in every output, margin 1 in scram, in [0, 1) in ram and
    // falling with δT, negative exactly when the shock train leaves the isolator.
    let mut last = f64::INFINITY;
    let (mut ram, mut unstarted) = (0, 0);
    for k in 1..=20 {
        let phi = 0.05 * k as f64;
        let d = dual_mode_duct(&DualModeInput {
            burner_area_ratio: 1.1,
            ..engine_entry(phi, 40)
        })
        .unwrap();
        let limit = d.isolator_limit_pressure_ratio.unwrap();
        let m = unstart_margin(d.isolator_pressure_ratio, Some(limit));
        match (d.mode, d.unstart_reason) {
            (Some(EngineMode::Scram), _) => assert_eq!(m, Some(1.0), "{phi}"),
            (Some(EngineMode::Ram), _) => {
                ram += 1;
                let m = m.unwrap();
                assert!((0.0..1.0).contains(&m), "{phi}: {m}");
                assert!(m < last, "{phi}: {m} after {last}");
                last = m;
            }
            (None, Some(UnstartReason::ShockTrainExceedsIsolator)) => {
                unstarted += 1;
                assert!(m.unwrap() < 0.0, "{phi}: {m:?}");
            }
            other => panic!("{phi}: {other:?}"),
        }
    }
    assert!(ram > 0 && unstarted > 0, "ram {ram}, unstarted {unstarted}");
}

#[test]
fn ram_mode_has_a_thermal_throat_and_an_isolator_shock_train() {
    // φ 1 chokes the supersonic burner at the Mach 6 / 30 km entry; the burner runs ram.
    let inp = engine_entry(1.0, 40);
    let d = dual_mode_duct(&inp).unwrap();
    assert!(d.scram_choke_fraction.is_some());
    assert_eq!(d.mode, Some(EngineMode::Ram), "{d:?}");
    let e = d.burner_exit;
    assert_relative_eq!(e.mach(), 1.0, max_relative = 1e-10);
    let ratio = d.isolator_pressure_ratio.unwrap();
    let ns = ahv_gas::normal_shock::normal_shock(4.7563, 1.4).unwrap();
    assert!(ratio > 1.0 && ratio < ns.p2_p1, "{ratio}");
    // Momentum: F4 = F2 + p3 (A4 − A2), with F3 = F2 across the isolator.
    let mdot4 = d.mass_flow_exit_kg_s;
    let f2 = inp.air_mass_flow_kg_s * inp.u2_m_s + inp.p2_pa;
    let iso = d.isolator_exit.unwrap();
    assert_relative_eq!(iso.p_pa, ratio * inp.p2_pa, max_relative = 1e-12);
    assert_relative_eq!(
        stream_thrust(&e, mdot4),
        f2 + iso.p_pa * (2.0 - 1.0),
        max_relative = 1e-10
    );
    assert_relative_eq!(
        inp.air_mass_flow_kg_s * iso.u_m_s + iso.p_pa * 1.0,
        f2,
        max_relative = 1e-12
    );
    // A narrower burner needs a stronger shock train; none at all cannot run.
    let narrow = dual_mode_duct(&DualModeInput {
        burner_area_ratio: 1.3,
        ..inp
    })
    .unwrap();
    if let Some(r) = narrow.isolator_pressure_ratio {
        assert!(r > ratio, "{r} vs {ratio}");
    }
}

#[test]
fn bad_input_is_an_error_not_a_nan() {
    let good = engine_entry(0.5, 40);
    for bad in [
        DualModeInput {
            p2_pa: -1.0,
            ..good
        },
        DualModeInput {
            burner_area_ratio: 0.5,
            ..good
        },
        DualModeInput { phi: -0.1, ..good },
        DualModeInput { eta_c: 0.0, ..good },
        DualModeInput {
            shape: 11.0,
            ..good
        },
        DualModeInput {
            t2_k: f64::NAN,
            ..good
        },
    ] {
        assert!(dual_mode_duct(&bad).is_err(), "{bad:?}");
    }
}

fn dual_engine(cfg: EngineConfig) -> Engine {
    Engine::new(
        EngineGeometry::default(),
        EngineConfig {
            combustor: CombustorModel::DualMode,
            ..cfg
        },
    )
    .unwrap()
}

fn state(mach: f64, alpha_deg: f64, altitude_km: f64, phi: f64) -> FlightState {
    FlightState {
        mach,
        alpha_rad: alpha_deg.to_radians(),
        beta_rad: 0.0,
        altitude_m: altitude_km * 1e3,
        phi,
    }
}

#[test]
fn engine_point_reports_mode_stations_and_closes_the_balance() {
    let e = dual_engine(EngineConfig::default());
    for (phi, mode) in [(0.2, EngineMode::Scram), (1.0, EngineMode::Ram)] {
        let p = e.point(&state(6.0, 2.0, 30.0, phi)).unwrap();
        assert_eq!(p.status, EngineStatus::Ok, "{phi}");
        assert_eq!(p.mode, Some(mode), "{phi}");
        let names: Vec<&str> = p.stations.iter().map(|s| s.name).collect();
        assert_eq!(
            names,
            [
                "freestream",
                "ramp1",
                "ramp2",
                "isolator_inlet",
                "combustor_inlet",
                "combustor_exit",
                "nozzle_exit",
                "afterbody"
            ]
        );
        // Stream-thrust balance against the wall integral (burner wall force + nozzle
        // quadrature): 1e-9 in scram; 1e-5 in ram, where the nozzle starts sonic and the wall
        // pressure has a square-root singularity in A that Gauss–Legendre resolves slowly.
        let tol = if mode == EngineMode::Scram {
            1e-9
        } else {
            1e-5
        };
        assert_relative_eq!(
            p.internal_wall_force_n.unwrap(),
            p.internal_wall_force_integrated_n.unwrap(),
            max_relative = tol
        );
        assert!(p.thrust_n.unwrap() > 0.0);
        assert!(p.afterbody_share.is_some());
        // The isolator's margin: 1 in scram mode, inside (0, 1) with the ram shock train.
        let m = p.unstart_margin.unwrap();
        if mode == EngineMode::Scram {
            assert_eq!(m, 1.0);
        } else {
            assert!(m > 0.0 && m < 1.0, "{m}");
        }
        assert!(p.isolator_limit_pressure_ratio.unwrap() > p.isolator_pressure_ratio.unwrap());
        // Serialized words.
        let json = serde_json::to_value(&p).unwrap();
        assert_eq!(json["mode"], mode.as_str());
        assert!(json["unstart_reason"].is_null());
    }
}

#[test]
fn dual_mode_config_is_validated() {
    let cfg = EngineConfig {
        combustor: CombustorModel::DualMode,
        fuel: Fuel::Hydrocarbon,
        burner_area_ratio: 0.8,
        isolator_length_m: Some(5.0),
        fuel_temperature_k: 20.0,
        ..Default::default()
    };
    match Engine::new(EngineGeometry::default(), cfg) {
        Err(Error::Config(p)) => {
            let fields: Vec<&str> = p.iter().map(|p| p.field.as_str()).collect();
            for f in [
                "engine.fuel",
                "engine.burner_area_ratio",
                "engine.fuel_temperature_k",
                "engine.isolator_length_m",
            ] {
                assert!(fields.contains(&f), "{f} missing in {fields:?}");
            }
        }
        other => panic!("expected a config error, got {other:?}"),
    }
    let cfg: EngineConfig =
        toml::from_str("combustor = \"dual_mode\"\nburner_area_ratio = 3.0").unwrap();
    assert_eq!(cfg.combustor, CombustorModel::DualMode);
    cfg.validate().unwrap();
}

#[test]
fn constant_area_dual_mode_unstarts_with_its_reason() {
    let e = dual_engine(EngineConfig {
        burner_area_ratio: 1.0,
        ..Default::default()
    });
    let p = e.point(&state(6.0, 0.0, 30.0, 1.0)).unwrap();
    assert_eq!(p.status, EngineStatus::Unstarted);
    assert_eq!(
        p.unstart_reason,
        Some(UnstartReason::ConstantAreaBurnerChoked)
    );
    assert_eq!(p.mode, None);
    assert!(p.thrust_n.is_none());
    // No shock train can carry a constant-area burner: no margin (the status says why).
    assert_eq!(p.unstart_margin, None);
    let json = serde_json::to_value(&p).unwrap();
    assert_eq!(json["unstart_reason"], "constant_area_burner_choked");
    assert!(json["unstart_margin"].is_null());
}

#[test]
fn states_beyond_the_thermo_data_are_a_status_not_an_error() {
    // Mach 9, α 4°, 30 km, δT 0.1: the diverging burner expands the nearly unheated stream
    // below the NASA-7 data's 150 K. The point is `out_of_range` with the inlet's stations.
    let e = dual_engine(EngineConfig::default());
    let p = e.point(&state(9.0, 4.0, 30.0, 0.1)).unwrap();
    assert_eq!(p.status, EngineStatus::OutOfRange);
    assert!(p.thrust_n.is_none() && p.mode.is_none());
    assert!(p.station("ramp2").is_some());
    // The equilibrium exit at Mach 7, 35 km, δT 1 (hot, dissociated products) runs.
    let eq = dual_engine(EngineConfig {
        burner_chemistry: BurnerChemistry::EquilibriumExit,
        combustion_efficiency: 1.0,
        ..EngineConfig::default()
    });
    let p = eq.point(&state(7.0, 0.0, 35.0, 1.0)).unwrap();
    assert_eq!(p.status, EngineStatus::Ok);
    assert!(p.mode.is_some());
}
