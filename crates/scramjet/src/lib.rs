//! # ahv-scramjet: the integrated scramjet of the paper's §4.3
//!
//! Li, Lin & Xu (CJA 24, 2011) model the engine on the vehicle's own lower surface: the two
//! forebody ramps are the inlet, a quasi-1-D combustor is driven by the equivalence ratio δT, and
//! the afterbody is the external nozzle expanded by Prandtl–Meyer theory. This crate computes,
//! for one flight state (M∞, α, β, altitude, δT), the station states, the uninstalled and the
//! afterbody thrust, the propulsive normal force and pitching moment, the fuel flow and Isp, and
//! the coefficient parts of Eqs. 8–13 (`c_thrust_c`, `c_thrust_n`, `c_lift_e`, `c_drag_e`,
//! `c_pitch_e`), plus tensor-grid sweeps (engine tables for the fits). Formulas, constants and
//! validation vectors: `docs/scramjet.md` (cited as §n below).
//!
//! ## The chain
//! 1. **Free stream**: US76 (`ahv_gas::atmosphere::us76`). The engine sees M = M∞ cos β and
//!    V = V∞ cos β (crossflow neglected, as the fits of Eqs. 8–13 use Ma·cos β); the coefficients
//!    are normalised by the full q∞ = ½ρ∞V∞², S and c_A.
//! 2. **Inlet** (§2, [`inlet`]): ramp 1 turns θ1 = δ1 + α (oblique shock, weak root; a
//!    Prandtl–Meyer expansion when θ1 ≤ 0), ramp 2 a further δ2 − δ1. Detachment → `unstarted`.
//!    Capture: the lip streamline is traced upstream (free-stream-aligned frame, lip rotated by
//!    α) to the first shock: h∞ < lip height when the shocks pass ahead of the lip (spillage),
//!    full capture otherwise; `shock_on_lip` (Bolender–Doman cowl door) always captures the lip
//!    height. ṁ_a = ρ∞V h∞ w. Station `ramp2` is the cowl-plane state 1.
//! 3. **Isolator** (§3): isentropic A2/A1 (default 1: `combustor_inlet` = `ramp2`); M2 ≤ 1 →
//!    `unstarted` (reason `subsonic_combustor_entry`). Adiabatic: Tt2 = Tt∞. The dual-mode
//!    level adds a constant-area isolator with a shock train after it (below).
//! 4. **Combustor** (§4, [`combustor`]): f = φ f_st, ΔTt = η_c f H/(c_p(1+f)), τ = 1 + ΔTt/Tt2.
//!    Level 0 (`rayleigh`, perfect gas; [`EngineConfig::perfect_gas`]): constant-area
//!    Rayleigh, F(M3) = F(M2)·τ [·(1+f)² with mass addition],
//!    F = M²ψ/(1+γM²)², supersonic branch, through `rayleigh::heat_addition`;
//!    p3/p2 = (1+γM2²)/(1+γM3²). Level 1: Shapiro's influence coefficients (Shapiro 1953,
//!    Table 8.1; y = 0, dW = dγ = 0) for M² along x with a linear area law, the heat-release
//!    distribution Tt(χ)/Tt2 = 1 + (τ−1)θ_bχ/(1+(θ_b−1)χ), friction 4C_f dx/D (D = 4A/P of the
//!    w-wide channel) and fuel mass addition with the same distribution; p from continuity and
//!    energy, p = (ṁ/A)/M·√(R Tt/(γψ)); fixed-step RK4 (deterministic). Its constant-area,
//!    frictionless limit is Rayleigh flow (tested to 1e-8). Reaching M = 1 before the exit is
//!    thermal choking → `choked` (no generalised-throat transition to subsonic); the numbers
//!    then stop at the choke point and performance is `None`. **Dual mode** (the default,
//!    `combustor = "dual_mode"`, [`dualmode`]): a constant-area isolator and a diverging burner
//!    (`burner_area_ratio`, default 2) with thermally perfect H2–air (NASA-7 c_p(T) and
//!    formation enthalpies, complete combustion with η_c), marched in x while supersonic
//!    (`mode` = `scram`); when that burner chokes, Heiser & Pratt's shock train in the isolator
//!    and a thermal throat at the burner exit (`ram`), with the back-pressure
//!    p3 = (F4 − F2)/(A4 − A2); `unstarted` with `unstart_reason` = `shock_train_exceeds_isolator`
//!    above the isolator's normal-shock limit. Derivation, checks and weaknesses:
//!    `docs/dual-mode.md`.
//! 5. **Internal nozzle** (§5, [`nozzle`]): isentropic A_e/A_3 to the cowl trailing edge; default
//!    from the geometry (channel height at the cowl end over the combustor height, 1.2375 for
//!    Table 1).
//! 6. **External nozzle** (§6): from the cowl end to the tail, either the paper's Prandtl–Meyer
//!    turn by the afterbody angle (11°) from the exit state, p_a uniform and bounded below by p∞
//!    (default), or the Chavez–Schmidt / Bolender–Doman plume law p(s) = p_e/(1+(s/L_a)(r−1)),
//!    both behind [`nozzle::AfterbodyPressure`]. The quasi-1-D exit flow is taken as axial, so
//!    the full turn is applied at the cowl end (a weakness: part of the 11° has already been
//!    turned inside the cowl between x_nozzle and the cowl end).
//!
//! ## Bookkeeping (§7) and the control volume
//! - Uninstalled thrust along body x, from the stream thrust F = ṁV + pA. Default
//!   (`thrust_bookkeeping = "internal"`): T_c = (F_e − p∞A_e) − (F_1 − p∞A_1), the net axial
//!   force on the internal walls from the cowl plane (station 1 = `ramp2`) to the nozzle exit at
//!   the cowl trailing edge (isolator, combustor, internal nozzle), relative to ambient. The same
//!   force integrated on the walls (∫p dA − friction: `internal_wall_force_integrated_n`) equals
//!   F_e − F_1 (`internal_wall_force_n`): the balance closes (tested to 1e-9).
//!   Option `bolender_doman`: T_c = ṁ_e V_e − ṁ_a V∞ + (p_e − p∞)A_e − (p_1 − p∞)A_1 (§7), which
//!   is the internal force minus the captured stream's momentum loss on the forebody,
//!   ṁ_a(V∞ − V_1) (`forebody_momentum_loss_n`); ṁ_e = ṁ_a(1+f) with mass addition.
//! - Afterbody (external, cowl end → tail): normal force N = w∫(p − p∞)dx (up), axial force
//!   T_n = N tan(afterbody angle), at its centre of pressure on the afterbody surface.
//! - C_Tc = T_c/(q∞S), C_Tn = T_n/(q∞S), C_T = C_Tc + C_Tn (Eq. 17); C_N,e = N/(q∞S),
//!   C_Le = C_N,e cos α, C_De = C_N,e sin α; C_me = (M_afterbody + M_c)/(q∞S c_A): the moment of
//!   the afterbody force at its centre of pressure plus that of T_c on the thrust line z_T
//!   (combustor mid-height), M = (z − z_ref)F_x − (x − x_ref)F_z in the geometry frame (F_x aft,
//!   F_z up), nose up positive. The internal walls' normal forces cancel in quasi-1-D (roof and
//!   cowl see the same p(x) over the same x-range).
//! - **Nothing is counted twice with the aero database**: the forebody ramps, the cowl's outer
//!   surface and everything outside the flow path are aerodynamic (paper Fig. 2, Eqs. 2–7, the
//!   panel methods); the forebody's post-shock states are only the engine's inlet condition and
//!   no inlet turning force (§2) is added here; with the default `internal` bookkeeping neither is
//!   the captured air's momentum loss on the forebody (the B&D form would count it a second time
//!   against panels that integrate the whole forebody). The internal flow path (cowl plane to
//!   nozzle exit) and the exhaust-wetted afterbody behind the cowl are propulsion. The aero panels must
//!   therefore leave the exhaust-wetted afterbody (cowl end → tail) to this crate.
//! - Fuel flow ṁ_f = φ f_st ṁ_a; Isp = T/(g0ṁ_f), Isp_c = T_c/(g0ṁ_f) (§8).
//!
//! ## Perfect gas: the c_p/γ choice and its error
//! Every flow relation uses one γ (1.4) and R = 287.05 J/(kg·K); the heat release uses
//! `cp_j_kg_k` (1004.5 default). Against adiabatic HP equilibrium (Cantera, §4.4) constant
//! c_p = 1004.5 overstates the temperature rise by 14 % at φ 0.25, 29 % at φ 0.5 and ~64 % at
//! φ 1 (300 K entry), ≈ 2× at φ 1 from 1000–1500 K; c_p ≈ 1510 is within 5–25 % for φ ≤ 0.5.
//! Consequently the perfect-gas burner chokes at about half the equilibrium φ (§9: φ_choke 0.23 vs
//! 0.43 at M2 2, 0.47 vs 0.88 at M2 3 for Mach 8 / 85 kft). Set `cp_j_kg_k = 1510` for a closer
//! heat release.
//!
//! ## Where it is weak
//! Quasi-1-D and inviscid unless C_f is set; no cowl shock or shock reflections in the inlet
//! (A_d is a parameter, not a consequence of the geometry); shock–shock interaction ahead of the
//! lip is flagged, not resolved; the perfect-gas levels have no dual-mode (subsonic)
//! combustion (`mode` is `scram` on their running points: in the constant-area Table 1 duct a
//! shock train cannot carry the burner past thermal choking at all, see `docs/thermo.md`); the
//! dual-mode level neglects dissociation and its uninstalled thrust, like the perfect gas's,
//! falls with Mach at fixed δT above about 0.4 (`docs/dual-mode.md`); the Prandtl–Meyer
//! afterbody pressure is uniform; the thrust line is fixed at the combustor mid-height.
//!
//! **The fixed-δT Mach trend** (the paper, §4.3 conclusion 3: T_c rises with Mach at a falling
//! rate). With Table 1's constant-area channel T_c rises over Mach 5–7 at δT ≤ 0.1 (tested at
//! 25–35 km, α 0 and 4°), is flat near 0.15 and falls at 0.25 (30 km: 300.6 / 279.5 / 271.8 N at
//! Mach 5 / 6 / 7). The Rayleigh pressure rise is convex in τ − 1 = ΔTt/Tt2, which at fixed δT
//! falls like 1/Tt∞, faster than ṁ_a grows. A diverging combustor (`combustor = "shapiro"`,
//! `combustor_area_ratio = 1.6`) rises with Mach at every δT, but expands inside the cowl, so the
//! afterbody's share falls to 0–25 % against the paper's 60–80 %: the two claims pull against
//! each other in a quasi-1-D model, and the default keeps the paper's geometry. `ahv reproduce`
//! tabulates both live.
//!
//! ## Example
//! ```
//! use ahv_scramjet::{Engine, EngineConfig, EngineGeometry, EngineStatus, FlightState};
//! let engine = Engine::new(EngineGeometry::default(), EngineConfig::default()).unwrap();
//! let p = engine
//!     .point(&FlightState { mach: 6.0, alpha_rad: 0.0, beta_rad: 0.0, altitude_m: 30e3, phi: 0.3 })
//!     .unwrap();
//! assert_eq!(p.status, EngineStatus::Ok);
//! // Behind the two ramps at Mach 6: M 4.7563 (scramjet.md §2).
//! assert!((p.station("ramp2").unwrap().mach - 4.7563).abs() < 1e-3);
//! assert!(p.thrust_n.unwrap() > 0.0);
//! ```

pub mod cases;
pub mod combustor;
pub mod config;
pub mod dualmode;
pub mod engine;
pub mod error;
pub mod geometry;
pub mod inlet;
pub mod modes;
pub mod nozzle;
mod quadrature;
pub mod sweep;

pub use config::{
    Capture, CombustorModel, EngineConfig, Fuel, NozzleLaw, ThrustBookkeeping, default_toml_section,
};
pub use dualmode::{BurnerChemistry, UnstartReason};
pub use engine::{
    Engine, EngineInputs, EngineMode, EnginePoint, EnginePointReport, EngineStatus, FlightState,
    Operability, Station, engine_point, is_operable,
};
pub use error::{Error, Problem, Result};
pub use geometry::EngineGeometry;
pub use sweep::{SweepAxes, SweepRow, sweep, sweep_serial};
