//! One engine evaluation: inlet → isolator → combustor → internal nozzle → afterbody, and the
//! bookkeeping into the coefficient parts of Eqs. 8–13.

use crate::combustor::{ShapiroInput, phi_choke, rayleigh_exit};
use crate::config::{CombustorModel, EngineConfig, NozzleLaw, ThrustBookkeeping};
use crate::dualmode::{DualModeInput, UnstartReason, dual_mode_duct};
use crate::error::{Error, Problem, Result};
use crate::geometry::EngineGeometry;
use crate::inlet::inlet;
pub use crate::modes::EngineMode;
use crate::nozzle::{AfterbodyPressure, PlumeLaw, PrandtlMeyerLaw, internal_expansion};
use ahv_gas::isentropic::{Branch, area_ratio, mach_from_area_ratio, p0_over_p, t0_over_t};
use serde::Serialize;

/// Gas constant of air for the flow relations \[J/(kg·K)\].
pub const R_AIR_J_KG_K: f64 = ahv_gas::R_AIR_J_KG_K;
/// Standard gravity for the specific impulse \[m/s²\].
pub const G0_M_S2: f64 = 9.80665;

/// Outcome of an engine evaluation (serde words are the CLI's `status`).
#[derive(
    Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, serde::Deserialize,
)]
#[serde(rename_all = "snake_case")]
pub enum EngineStatus {
    /// Started, not choked, inside the model's range: every number is present.
    Ok,
    /// Thermal choking in the combustor: performance numbers are `None`; the stations end at
    /// the choke point (M = 1).
    Choked,
    /// A ramp shock detaches, or the flow reaches the combustor subsonic / the isolator chokes.
    Unstarted,
    /// The combustor entry is colder than the ignition threshold (only with `ignition_check`).
    NoIgnition,
    /// The engine Mach number M∞ cos β, |α| or |β| is outside the configured model range, or
    /// (dual mode) a burner state leaves the range of the thermodynamic data
    /// (`ahv_gas::thermo::T_MIN_K`–`T_MAX_K`: a strong supersonic expansion in the diverging
    /// burner at high Mach and low δT, e.g. Mach 9 at δT 0.1).
    OutOfRange,
}

impl EngineStatus {
    /// The serde/CLI word.
    pub fn as_str(self) -> &'static str {
        match self {
            EngineStatus::Ok => "ok",
            EngineStatus::Choked => "choked",
            EngineStatus::Unstarted => "unstarted",
            EngineStatus::NoIgnition => "no_ignition",
            EngineStatus::OutOfRange => "out_of_range",
        }
    }
}

/// A flight condition (SI, radians).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FlightState {
    /// Free-stream Mach number.
    pub mach: f64,
    /// Angle of attack \[rad\].
    pub alpha_rad: f64,
    /// Sideslip \[rad\].
    pub beta_rad: f64,
    /// Geometric altitude \[m\].
    pub altitude_m: f64,
    /// Fuel equivalence ratio δT (≥ 0).
    pub phi: f64,
}

/// One operating point in the interface units (degrees, km), as the front ends take it: the one
/// place where their degrees and kilometres become the library's radians and metres
/// ([`flight_state`](Self::flight_state)).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, serde::Deserialize)]
pub struct EngineInputs {
    /// Free-stream Mach number.
    pub mach: f64,
    /// Angle of attack \[deg\].
    pub alpha_deg: f64,
    /// Sideslip \[deg\].
    pub beta_deg: f64,
    /// Geometric altitude \[km\].
    pub altitude_km: f64,
    /// Fuel equivalence ratio δT.
    pub phi: f64,
}

impl EngineInputs {
    /// The flight state (SI, radians).
    pub fn flight_state(&self) -> FlightState {
        FlightState {
            mach: self.mach,
            alpha_rad: self.alpha_deg.to_radians(),
            beta_rad: self.beta_deg.to_radians(),
            altitude_m: self.altitude_km * 1e3,
            phi: self.phi,
        }
    }
}

/// The report of one operating point that `ahv engine point --json` prints and
/// `ahv.engine_point` returns: the inputs as given ([`EngineInputs`] keys) beside the
/// [`EnginePoint`] keys (`status`, `stations`, thrusts, coefficients, ...).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct EnginePointReport {
    /// The inputs, in interface units.
    #[serde(flatten)]
    pub inputs: EngineInputs,
    /// The result.
    #[serde(flatten)]
    pub point: EnginePoint,
}

/// The flow state at one station of the engine.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Station {
    /// Station name (`freestream`, `ramp1`, `ramp2`, `combustor_inlet`, `combustor_exit`,
    /// `nozzle_exit`, `afterbody`).
    pub name: &'static str,
    /// Axial position (geometry frame) \[m\]; `None` for the free stream.
    pub x_m: Option<f64>,
    /// Mach number.
    pub mach: f64,
    /// Static pressure \[Pa\].
    pub p_pa: f64,
    /// Static temperature \[K\].
    pub t_k: f64,
    /// Total pressure \[Pa\].
    pub pt_pa: f64,
    /// Total temperature \[K\].
    pub tt_k: f64,
    /// Velocity \[m/s\].
    pub velocity_m_s: f64,
    /// Density \[kg/m³\].
    pub density_kg_m3: f64,
    /// Stream-tube area normal to the flow \[m²\] (`None` on the afterbody).
    pub area_m2: Option<f64>,
    /// Mass flow through the station \[kg/s\].
    pub mass_flow_kg_s: f64,
    /// Stream thrust ṁV + pA \[N\] (`None` on the afterbody).
    pub stream_thrust_n: Option<f64>,
}

impl Station {
    #[allow(clippy::too_many_arguments)]
    fn new(
        name: &'static str,
        x_m: Option<f64>,
        mach: f64,
        p_pa: f64,
        t_k: f64,
        area_m2: Option<f64>,
        mdot: f64,
        g: f64,
    ) -> Self {
        Self::with_gas(name, x_m, mach, p_pa, t_k, area_m2, mdot, g, R_AIR_J_KG_K)
    }

    /// A station of a gas with ratio of specific heats `g` and gas constant `r` (the totals are
    /// the perfect-gas ones at that γ).
    #[allow(clippy::too_many_arguments)]
    fn with_gas(
        name: &'static str,
        x_m: Option<f64>,
        mach: f64,
        p_pa: f64,
        t_k: f64,
        area_m2: Option<f64>,
        mdot: f64,
        g: f64,
        r: f64,
    ) -> Self {
        let a = (g * r * t_k).sqrt();
        let v = mach * a;
        Station {
            name,
            x_m,
            mach,
            p_pa,
            t_k,
            pt_pa: p_pa * p0_over_p(mach, g),
            tt_k: t_k * t0_over_t(mach, g),
            velocity_m_s: v,
            density_kg_m3: p_pa / (r * t_k),
            area_m2,
            mass_flow_kg_s: mdot,
            stream_thrust_n: area_m2.map(|a| mdot * v + p_pa * a),
        }
    }
}

/// One engine evaluation. Performance fields are `None` where the status leaves no value.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct EnginePoint {
    /// Outcome.
    pub status: EngineStatus,
    /// Combustion mode when the engine runs (status `ok`); `None` otherwise.
    pub mode: Option<EngineMode>,
    /// Why the engine does not start (status `unstarted`); `None` otherwise.
    pub unstart_reason: Option<UnstartReason>,
    /// Pressure ratio p3/p2 across the isolator's shock train (dual mode: 1 in scram mode,
    /// the back-pressure the thermally choked burner needs in ram mode, also when that exceeds
    /// what the isolator holds); `None` for the other levels.
    pub isolator_pressure_ratio: Option<f64>,
    /// Dual mode: the isolator's limit p3/p2, the normal-shock back-pressure of the isolator
    /// entry above which the shock train leaves the isolator
    /// ([`crate::dualmode::isolator_limit_pressure_ratio`]); `None` for the other levels.
    pub isolator_limit_pressure_ratio: Option<f64>,
    /// Dual mode: the unused fraction of the isolator's pressure rise,
    /// (limit − p3/p2)/(limit − 1) ([`crate::dualmode::unstart_margin`]): 1 in scram mode, 0 at
    /// the limit, negative when the shock train has left the isolator (status `unstarted`,
    /// `shock_train_exceeds_isolator`); `None` at other statuses and for the other levels.
    pub unstart_margin: Option<f64>,
    /// Stations in flow order (as far as the flow gets).
    pub stations: Vec<Station>,
    /// Free-stream dynamic pressure ½ρ∞V∞² \[Pa\] (full Mach, the coefficients' normaliser).
    pub dynamic_pressure_pa: f64,
    /// Engine Mach number M∞ cos β.
    pub engine_mach: f64,
    /// Captured air \[kg/s\].
    pub air_mass_flow_kg_s: Option<f64>,
    /// Captured free-stream height over the lip height (1 = full capture; > 1 possible behind
    /// an expanding first ramp; `None` when the lip hides behind the apex line).
    pub capture_ratio: Option<f64>,
    /// The ramp shocks intersect ahead of the lip (approximate capture).
    pub shock_interaction: bool,
    /// Fuel flow φ f_st ṁ_a \[kg/s\].
    pub fuel_flow_kg_s: Option<f64>,
    /// Constant-area (Rayleigh) thermal-choking equivalence ratio at this combustor entry.
    pub phi_choke: Option<f64>,
    /// Uninstalled thrust T_c (stream-thrust balance, §7, control volume per
    /// `thrust_bookkeeping`) \[N\].
    pub thrust_uninstalled_n: Option<f64>,
    /// Momentum the captured air loses on the forebody, ṁ_a(V∞ − V_1) \[N\] (the difference of the
    /// two bookkeepings; with `internal` it is part of the aerodynamic forebody force).
    pub forebody_momentum_loss_n: Option<f64>,
    /// Afterbody axial force T_n \[N\].
    pub thrust_afterbody_n: Option<f64>,
    /// Total thrust T = T_c + T_n along body x \[N\].
    pub thrust_n: Option<f64>,
    /// Afterbody share T_n/T (`None` when T ≤ 0).
    pub afterbody_share: Option<f64>,
    /// Propulsive normal force (up positive) \[N\].
    pub normal_force_n: Option<f64>,
    /// Propulsive pitching moment about the moment reference (nose up positive) \[N·m\].
    pub pitch_moment_nm: Option<f64>,
    /// Specific impulse T/(g0 ṁ_f) \[s\] (`None` without fuel).
    pub isp_s: Option<f64>,
    /// Uninstalled specific impulse T_c/(g0 ṁ_f) \[s\].
    pub isp_uninstalled_s: Option<f64>,
    /// C_Tc = T_c/(q∞S).
    pub c_thrust_c: Option<f64>,
    /// C_Tn = T_n/(q∞S).
    pub c_thrust_n: Option<f64>,
    /// C_Le = C_N,e cos α.
    pub c_lift_e: Option<f64>,
    /// C_De = C_N,e sin α.
    pub c_drag_e: Option<f64>,
    /// C_me = M_e/(q∞S c_A).
    pub c_pitch_e: Option<f64>,
    /// Internal-wall axial force from the stream-thrust balance F_e − F_1 \[N\].
    pub internal_wall_force_n: Option<f64>,
    /// The same force integrated on the walls (∫p dA − friction; level 1 combustor and the
    /// internal nozzle): closes the balance.
    pub internal_wall_force_integrated_n: Option<f64>,
}

impl EnginePoint {
    fn empty(status: EngineStatus, stations: Vec<Station>, q: f64, engine_mach: f64) -> Self {
        EnginePoint {
            status,
            mode: None,
            unstart_reason: None,
            isolator_pressure_ratio: None,
            isolator_limit_pressure_ratio: None,
            unstart_margin: None,
            stations,
            dynamic_pressure_pa: q,
            engine_mach,
            air_mass_flow_kg_s: None,
            capture_ratio: None,
            shock_interaction: false,
            fuel_flow_kg_s: None,
            phi_choke: None,
            thrust_uninstalled_n: None,
            forebody_momentum_loss_n: None,
            thrust_afterbody_n: None,
            thrust_n: None,
            afterbody_share: None,
            normal_force_n: None,
            pitch_moment_nm: None,
            isp_s: None,
            isp_uninstalled_s: None,
            c_thrust_c: None,
            c_thrust_n: None,
            c_lift_e: None,
            c_drag_e: None,
            c_pitch_e: None,
            internal_wall_force_n: None,
            internal_wall_force_integrated_n: None,
        }
    }

    /// The station called `name`, if the flow got there.
    pub fn station(&self, name: &str) -> Option<&Station> {
        self.stations.iter().find(|s| s.name == name)
    }
}

/// Whether the engine runs at a state (for the corridor's V_min/V_max bounds).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
pub struct Operability {
    /// Started, not choked, ignited, inside the model's range.
    pub operable: bool,
    /// The status that decided it.
    pub status: EngineStatus,
}

/// A validated engine: geometry and configuration checked once, derived constants cached.
#[derive(Clone, Debug, PartialEq)]
pub struct Engine {
    geometry: EngineGeometry,
    config: EngineConfig,
    nozzle_area_ratio: f64,
    combustor_length_m: f64,
    isolator_length_m: f64,
    afterbody_length_m: f64,
}

impl Engine {
    /// Validates `geometry` and `config` (every problem listed) and builds the engine.
    pub fn new(geometry: EngineGeometry, config: EngineConfig) -> Result<Self> {
        let mut problems = Vec::new();
        if let Err(Error::Config(p)) = geometry.validate() {
            problems.extend(p);
        }
        if let Err(Error::Config(p)) = config.validate() {
            problems.extend(p);
        }
        let duct_m = config
            .combustor_length_m
            .unwrap_or(geometry.nozzle_x_m - geometry.ramp2_end_x_m);
        if let Some(l) = config.isolator_length_m
            && !(l > 0.0 && l < duct_m)
        {
            problems.push(Problem::new(
                "engine.isolator_length_m",
                l,
                &format!("0 < L_iso < {duct_m} m (the duct from the ramp-2 end to x_nozzle)"),
            ));
        }
        if !problems.is_empty() {
            return Err(Error::Config(problems));
        }
        let nozzle_area_ratio = config
            .nozzle_area_ratio
            .unwrap_or_else(|| geometry.internal_nozzle_area_ratio());
        let combustor_length_m = config
            .combustor_length_m
            .unwrap_or(geometry.nozzle_x_m - geometry.ramp2_end_x_m);
        let afterbody_length_m = geometry.length_m - geometry.cowl_end_x_m;
        let isolator_length_m = config.isolator_length_m.unwrap_or(combustor_length_m / 3.0);
        Ok(Engine {
            geometry,
            config,
            nozzle_area_ratio,
            combustor_length_m,
            isolator_length_m,
            afterbody_length_m,
        })
    }

    /// The geometry in use.
    pub fn geometry(&self) -> &EngineGeometry {
        &self.geometry
    }

    /// The configuration in use.
    pub fn config(&self) -> &EngineConfig {
        &self.config
    }

    /// Internal-nozzle area ratio A_e/A_3 in use.
    pub fn nozzle_area_ratio(&self) -> f64 {
        self.nozzle_area_ratio
    }

    /// Combustor (duct) length in use \[m\]: `combustor_length_m`, or the ramp-2 end to
    /// x_nozzle.
    pub fn combustor_length_m(&self) -> f64 {
        self.combustor_length_m
    }

    /// Dual-mode isolator length in use \[m\]: `isolator_length_m`, or a third of the duct.
    /// It places the stations only (the duct model is length-independent, `crate::dualmode`).
    pub fn isolator_length_m(&self) -> f64 {
        self.isolator_length_m
    }

    /// Whether the engine runs at `state` (status `ok`).
    pub fn is_operable(&self, state: &FlightState) -> Result<Operability> {
        let p = self.point_for_table(state)?;
        Ok(Operability {
            operable: p.status == EngineStatus::Ok,
            status: p.status,
        })
    }

    /// [`point`](Self::point) at `inputs` in interface units, as its report.
    ///
    /// # Errors
    /// As [`point`](Self::point).
    pub fn point_report(&self, inputs: &EngineInputs) -> Result<EnginePointReport> {
        Ok(EnginePointReport {
            inputs: *inputs,
            point: self.point(&inputs.flight_state())?,
        })
    }

    /// Evaluates one flight state. `Err` only for bad input (non-finite values, φ < 0, an
    /// altitude outside US76); physics outcomes are statuses.
    ///
    /// Includes the independent check of the stream-thrust balance,
    /// `internal_wall_force_integrated_n` (∫p dA by 32-point Gauss–Legendre quadrature of the
    /// isentropic wall pressure, one area–Mach solve per node): about two thirds of the cost of
    /// a point. Tables use [`point_for_table`](Self::point_for_table), which leaves it out.
    pub fn point(&self, st: &FlightState) -> Result<EnginePoint> {
        self.evaluate(st, true)
    }

    /// [`point`](Self::point) without the wall-pressure quadrature check
    /// (`internal_wall_force_integrated_n` is `None`); every other field is the same, bit for
    /// bit. What sweeps and the operability test use.
    pub fn point_for_table(&self, st: &FlightState) -> Result<EnginePoint> {
        self.evaluate(st, false)
    }

    fn evaluate(&self, st: &FlightState, check_balance: bool) -> Result<EnginePoint> {
        let bad =
            |field: &str, v: f64, allowed: &str| Err(Error::Input(Problem::new(field, v, allowed)));
        if !(st.mach.is_finite() && st.mach > 0.0 && st.mach <= 50.0) {
            return bad("mach", st.mach, "0 < mach ≤ 50");
        }
        if !(st.alpha_rad.is_finite() && st.alpha_rad.abs() < 0.5 * std::f64::consts::PI) {
            return bad("alpha_deg", st.alpha_rad.to_degrees(), "|α| < 90");
        }
        if !(st.beta_rad.is_finite() && st.beta_rad.abs() < 0.5 * std::f64::consts::PI) {
            return bad("beta_deg", st.beta_rad.to_degrees(), "|β| < 90");
        }
        if !(st.phi.is_finite() && (0.0..=100.0).contains(&st.phi)) {
            return bad("phi", st.phi, "0 ≤ φ ≤ 100");
        }
        let atm = ahv_gas::atmosphere::us76(st.altitude_m)?;
        let cfg = &self.config;
        let geo = &self.geometry;
        let g = cfg.gamma;
        let (t_inf, p_inf) = (atm.temperature_k, atm.pressure_pa);
        let a_inf = (g * R_AIR_J_KG_K * t_inf).sqrt();
        let rho_inf = p_inf / (R_AIR_J_KG_K * t_inf);
        let q = 0.5 * rho_inf * (st.mach * a_inf).powi(2);
        let m0 = st.mach * st.beta_rad.cos();
        let v0 = m0 * a_inf;
        let w = geo.engine_width_m;
        let free = |mdot: f64, area: Option<f64>| {
            Station::new("freestream", None, m0, p_inf, t_inf, area, mdot, g)
        };
        if m0 < cfg.mach_min
            || m0 > cfg.mach_max
            || st.alpha_rad.abs() > cfg.alpha_max_deg.to_radians()
            || st.beta_rad.abs() > cfg.beta_max_deg.to_radians()
        {
            return Ok(EnginePoint::empty(
                EngineStatus::OutOfRange,
                vec![free(0.0, None)],
                q,
                m0,
            ));
        }
        // Inlet.
        let Ok(inl) = inlet(geo, cfg.capture, m0, st.alpha_rad, g) else {
            let mut p = EnginePoint::empty(EngineStatus::Unstarted, vec![free(0.0, None)], q, m0);
            p.unstart_reason = Some(UnstartReason::RampShockDetached);
            return Ok(p);
        };
        if inl.capture_height_m.is_nan() || inl.capture_height_m <= 1e-9 {
            // Nothing enters the cowl.
            let mut p = EnginePoint::empty(EngineStatus::Unstarted, vec![free(0.0, None)], q, m0);
            p.unstart_reason = Some(UnstartReason::NoCapture);
            return Ok(p);
        }
        let mdot_a = rho_inf * v0 * inl.capture_height_m * w;
        let mut stations = Vec::with_capacity(7);
        stations.push(free(mdot_a, Some(inl.capture_height_m * w)));
        let (m1r, p1r, t1r) = (
            inl.ramp1.mach,
            p_inf * inl.ramp1.p_ratio,
            t_inf * inl.ramp1.t_ratio,
        );
        let area_of = |m: f64, p: f64, t: f64, mdot: f64| {
            mdot / (p / (R_AIR_J_KG_K * t) * m * (g * R_AIR_J_KG_K * t).sqrt())
        };
        stations.push(Station::new(
            "ramp1",
            Some(geo.ramp1_end_x_m),
            m1r,
            p1r,
            t1r,
            Some(area_of(m1r, p1r, t1r, mdot_a)),
            mdot_a,
            g,
        ));
        let (m1, p1, t1) = (
            inl.ramp2.mach,
            p1r * inl.ramp2.p_ratio,
            t1r * inl.ramp2.t_ratio,
        );
        let a1 = area_of(m1, p1, t1, mdot_a);
        stations.push(Station::new(
            "ramp2",
            Some(geo.cowl_lip_x_m),
            m1,
            p1,
            t1,
            Some(a1),
            mdot_a,
            g,
        ));
        let dual = cfg.combustor == CombustorModel::DualMode;
        let f_st = if dual {
            crate::dualmode::stoichiometric_fuel_air_ratio()
        } else {
            cfg.f_st()
        };
        let f = st.phi * f_st;
        let mdot_f = f * mdot_a;
        let mut out = EnginePoint::empty(EngineStatus::Ok, Vec::new(), q, m0);
        out.air_mass_flow_kg_s = Some(mdot_a);
        out.capture_ratio =
            (inl.lip_height_m > 1e-9).then(|| inl.capture_height_m / inl.lip_height_m);
        out.shock_interaction = inl.shock_interaction;
        out.fuel_flow_kg_s = Some(mdot_f);
        // Isolator (isentropic A2/A1).
        let a2 = a1 * cfg.diffuser_area_ratio;
        let (m2, p2, t2) = if cfg.diffuser_area_ratio == 1.0 {
            (m1, p1, t1)
        } else {
            match mach_from_area_ratio(
                area_ratio(m1, g) * cfg.diffuser_area_ratio,
                g,
                Branch::Supersonic,
            ) {
                Ok(m2) if m2 > 1.0 => {
                    let tr = t0_over_t(m1, g) / t0_over_t(m2, g);
                    (m2, p1 * tr.powf(g / (g - 1.0)), t1 * tr)
                }
                _ => {
                    out.status = EngineStatus::Unstarted;
                    out.unstart_reason = Some(UnstartReason::SubsonicCombustorEntry);
                    out.stations = stations;
                    return Ok(out);
                }
            }
        };
        stations.push(Station::new(
            "combustor_inlet",
            Some(geo.ramp2_end_x_m),
            m2,
            p2,
            t2,
            Some(a2),
            mdot_a,
            g,
        ));
        let tt2 = t2 * t0_over_t(m2, g);
        let eta_h = cfg.combustion_efficiency * cfg.heating_value_j_kg();
        out.phi_choke = phi_choke(m2, tt2, eta_h, cfg.cp_j_kg_k, f_st, cfg.mass_addition, g);
        if m2.is_nan() || m2 <= 1.0 {
            out.status = EngineStatus::Unstarted;
            out.unstart_reason = Some(UnstartReason::SubsonicCombustorEntry);
            out.stations = stations;
            return Ok(out);
        }
        if cfg.ignition_check && t2 < cfg.ignition_temperature_k {
            out.status = EngineStatus::NoIgnition;
            out.stations = stations;
            return Ok(out);
        }
        // Combustor.
        let x3 = geo.ramp2_end_x_m + self.combustor_length_m;
        let (m3, p3, t3, a3, mdot3, wall_combustor, g_n, r_n, mode) = if dual {
            if let Some(last) = stations.last_mut() {
                last.name = "isolator_inlet";
            }
            let d = dual_mode_duct(&DualModeInput {
                air_mass_flow_kg_s: mdot_a,
                u2_m_s: stations[3].velocity_m_s,
                p2_pa: p2,
                t2_k: t2,
                area2_m2: a2,
                burner_area_ratio: cfg.burner_area_ratio,
                phi: st.phi,
                eta_c: cfg.combustion_efficiency,
                fuel_t_k: cfg.fuel_temperature_k,
                shape: cfg.heat_release_shape,
                steps: cfg.dual_mode_steps,
                chemistry: cfg.burner_chemistry,
            });
            // The duct's input comes from the inlet, so its only error is a state outside the
            // thermodynamic data's range: a status, not an input error.
            let Ok(d) = d else {
                out.status = EngineStatus::OutOfRange;
                out.stations = stations;
                return Ok(out);
            };
            out.isolator_pressure_ratio = d.isolator_pressure_ratio;
            out.isolator_limit_pressure_ratio = d.isolator_limit_pressure_ratio;
            // A margin where the isolator decides: the engine runs, or its shock train left.
            if d.mode.is_some()
                || d.unstart_reason == Some(UnstartReason::ShockTrainExceedsIsolator)
            {
                out.unstart_margin = crate::dualmode::unstart_margin(
                    d.isolator_pressure_ratio,
                    d.isolator_limit_pressure_ratio,
                );
            }
            let e = d.burner_exit;
            let exit_station = Station::with_gas(
                "combustor_exit",
                Some(x3),
                e.mach(),
                e.p_pa,
                e.t_k,
                Some(e.area_m2),
                d.mass_flow_exit_kg_s,
                e.gamma,
                e.r_j_kg_k,
            );
            let Some(mode) = d.mode else {
                out.status = if d.unstart_reason.is_some() {
                    EngineStatus::Unstarted
                } else {
                    stations.push(exit_station);
                    EngineStatus::Choked
                };
                out.unstart_reason = d.unstart_reason;
                out.stations = stations;
                return Ok(out);
            };
            if let Some(iso) = d.isolator_exit {
                stations.push(Station::with_gas(
                    "combustor_inlet",
                    Some(geo.ramp2_end_x_m + self.isolator_length_m),
                    iso.mach(),
                    iso.p_pa,
                    iso.t_k,
                    Some(iso.area_m2),
                    mdot_a,
                    iso.gamma,
                    iso.r_j_kg_k,
                ));
            }
            stations.push(exit_station);
            (
                e.mach(),
                e.p_pa,
                e.t_k,
                e.area_m2,
                d.mass_flow_exit_kg_s,
                d.wall_force_n,
                e.gamma,
                e.r_j_kg_k,
                mode,
            )
        } else {
            let d_tt = eta_h * f / (cfg.cp_j_kg_k * (1.0 + f));
            let tau = 1.0 + d_tt / tt2;
            let added = if cfg.mass_addition { f } else { 0.0 };
            let mdot3 = mdot_a * (1.0 + added);
            let (choked, m3, p3, a3, tt3, mdot_exit, wall_combustor) = if cfg.combustor
                == CombustorModel::Shapiro
            {
                let s = ShapiroInput {
                    mach_in: m2,
                    tt_in_k: tt2,
                    mdot_in_kg_s: mdot_a,
                    area_in_m2: a2,
                    area_ratio: cfg.combustor_area_ratio,
                    length_m: self.combustor_length_m,
                    tau,
                    mass_added: added,
                    shape: cfg.heat_release_shape,
                    cf: cfg.friction_coefficient,
                    width_m: w,
                    gamma: g,
                    r_j_kg_k: R_AIR_J_KG_K,
                    steps: cfg.shapiro_steps,
                }
                .integrate();
                (
                    s.choked,
                    s.mach,
                    s.p_pa,
                    s.area_m2,
                    s.tt_k,
                    s.mdot_kg_s,
                    s.wall_pressure_force_n - s.friction_force_n,
                )
            } else {
                let (choked, m3, p_ratio) = rayleigh_exit(m2, tau, 1.0 + added, g)?;
                let tt3 = if choked {
                    tt2 * ahv_gas::rayleigh::tt_over_tt_star(m2, g).recip() / (1.0 + added).powi(2)
                } else {
                    tt2 * tau
                };
                (choked, m3, p2 * p_ratio, a2, tt3, mdot3, 0.0)
            };
            let t3 = tt3 / t0_over_t(m3, g);
            stations.push(Station::new(
                "combustor_exit",
                Some(x3),
                m3,
                p3,
                t3,
                Some(a3),
                mdot_exit,
                g,
            ));
            if choked {
                out.status = EngineStatus::Choked;
                out.stations = stations;
                return Ok(out);
            }
            // Every perfect-gas level runs supersonic end to end when it does not choke.
            (
                m3,
                p3,
                t3,
                a3,
                mdot3,
                wall_combustor,
                g,
                R_AIR_J_KG_K,
                EngineMode::Scram,
            )
        };
        // Internal nozzle.
        let Some((me, pe_ratio, te_ratio)) = internal_expansion(m3, self.nozzle_area_ratio, g_n)
        else {
            out.status = EngineStatus::Unstarted;
            out.unstart_reason = Some(UnstartReason::Nozzle);
            out.stations = stations;
            return Ok(out);
        };
        let (pe, te, ae) = (p3 * pe_ratio, t3 * te_ratio, a3 * self.nozzle_area_ratio);
        let exit = Station::with_gas(
            "nozzle_exit",
            Some(geo.cowl_end_x_m),
            me,
            pe,
            te,
            Some(ae),
            mdot3,
            g_n,
            r_n,
        );
        let ve = exit.velocity_m_s;
        // ∫p dA over the internal nozzle (below): the isentropic stream thrust change, by
        // quadrature of the wall pressure (32-point Gauss–Legendre in A, independent of the
        // balance).
        let f1 = stations[2].stream_thrust_n.unwrap_or(0.0);
        let fe = exit.stream_thrust_n.unwrap_or(0.0);
        out.internal_wall_force_n = Some(fe - f1);
        out.internal_wall_force_integrated_n = check_balance.then(|| {
            wall_combustor
                + nozzle_wall_force(m3, p3, a3, self.nozzle_area_ratio, g_n)
                + isolator_wall_force(m1, p1, a1, cfg.diffuser_area_ratio, g)
        });
        stations.push(exit);
        // Afterbody (external nozzle).
        let tan_ab = geo.afterbody_angle_rad.tan();
        let law: &dyn AfterbodyPressure = match cfg.nozzle_law {
            NozzleLaw::PrandtlMeyer => &PrandtlMeyerLaw,
            NozzleLaw::Plume => &PlumeLaw,
        };
        let load = law.load(
            me,
            pe,
            p_inf,
            self.afterbody_length_m,
            geo.afterbody_angle_rad,
            g_n,
        );
        if let Some(ma) = load.surface_mach {
            let ta = te * t0_over_t(me, g_n) / t0_over_t(ma, g_n);
            stations.push(Station::with_gas(
                "afterbody",
                Some(0.5 * (geo.cowl_end_x_m + geo.length_m)),
                ma,
                load.p_start_pa,
                ta,
                None,
                mdot3,
                g_n,
                r_n,
            ));
        }
        let fz_ab = load.net_force_per_width_n_m * w; // up
        let t_n = fz_ab * tan_ab; // forward
        let x_cp = geo.cowl_end_x_m + load.centre_fraction * self.afterbody_length_m;
        let z_cp = geo.afterbody_z_m(x_cp);
        // Uninstalled thrust (scramjet.md §7).
        let v1 = stations[2].velocity_m_s;
        let t_c = match cfg.thrust_bookkeeping {
            ThrustBookkeeping::Internal => (fe - p_inf * ae) - (f1 - p_inf * a1),
            ThrustBookkeeping::BolenderDoman => {
                mdot3 * ve - mdot_a * v0 + (pe - p_inf) * ae - (p1 - p_inf) * a1
            }
        };
        out.forebody_momentum_loss_n = Some(mdot_a * (v0 - v1));
        // Pitching moment about the reference (geometry frame x aft, z up; nose up positive):
        // M = (z − z_ref)F_x − (x − x_ref)F_z with F_x aft-positive.
        let (xr, zr) = (geo.moment_ref_x_m, geo.moment_ref_z_m);
        let m_ab = (z_cp - zr) * (-t_n) - (x_cp - xr) * fz_ab;
        let m_c = (geo.thrust_line_z_m() - zr) * (-t_c);
        let thrust = t_c + t_n;
        let qs = q * geo.s_m2;
        out.thrust_uninstalled_n = Some(t_c);
        out.thrust_afterbody_n = Some(t_n);
        out.thrust_n = Some(thrust);
        out.afterbody_share = (thrust > 0.0).then(|| t_n / thrust);
        out.normal_force_n = Some(fz_ab);
        out.pitch_moment_nm = Some(m_ab + m_c);
        if mdot_f > 0.0 {
            out.isp_s = Some(thrust / (G0_M_S2 * mdot_f));
            out.isp_uninstalled_s = Some(t_c / (G0_M_S2 * mdot_f));
        }
        let c_n = fz_ab / qs;
        out.c_thrust_c = Some(t_c / qs);
        out.c_thrust_n = Some(t_n / qs);
        out.c_lift_e = Some(c_n * st.alpha_rad.cos());
        out.c_drag_e = Some(c_n * st.alpha_rad.sin() + 0.0); // + 0.0: no "-0" in tables
        out.c_pitch_e = Some((m_ab + m_c) / (qs * geo.c_m));
        out.mode = Some(mode);
        out.stations = stations;
        Ok(out)
    }
}

/// ∫p dA over an isentropic area change A → rA from (M, p, A), by 32-point Gauss–Legendre
/// quadrature in A (the pressure follows from A/A* at each node).
fn isentropic_wall_force(m: f64, p: f64, a: f64, r: f64, g: f64) -> f64 {
    if (r - 1.0).abs() < 1e-15 {
        return 0.0;
    }
    let (ar0, p0) = (area_ratio(m, g), p * p0_over_p(m, g));
    let (lo, hi) = (a, a * r);
    let (c, h) = (0.5 * (lo + hi), 0.5 * (hi - lo));
    let mut sum = 0.0;
    for (x, wgt) in crate::quadrature::GAUSS_LEGENDRE_32 {
        let ai = c + h * x;
        let mi = mach_from_area_ratio(ar0 * ai / a, g, Branch::Supersonic).unwrap_or(1.0);
        sum += wgt * p0 / p0_over_p(mi, g);
    }
    sum * h
}

fn nozzle_wall_force(m3: f64, p3: f64, a3: f64, r: f64, g: f64) -> f64 {
    isentropic_wall_force(m3, p3, a3, r, g)
}

fn isolator_wall_force(m1: f64, p1: f64, a1: f64, r: f64, g: f64) -> f64 {
    isentropic_wall_force(m1, p1, a1, r, g)
}

/// [`Engine::point`] for a geometry and configuration (validated on every call; build an
/// [`Engine`] once for many points).
pub fn engine_point(
    geometry: &EngineGeometry,
    config: &EngineConfig,
    state: &FlightState,
) -> Result<EnginePoint> {
    Engine::new(geometry.clone(), config.clone())?.point(state)
}

/// Whether the engine runs at `state` (see [`Engine::is_operable`]).
pub fn is_operable(
    geometry: &EngineGeometry,
    config: &EngineConfig,
    state: &FlightState,
) -> Result<Operability> {
    Engine::new(geometry.clone(), config.clone())?.is_operable(state)
}
