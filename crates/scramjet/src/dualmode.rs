//! The dual-mode combustor level (`combustor = "dual_mode"`): a constant-area isolator followed
//! by a diverging burner, thermally perfect hydrogen–air with combustion efficiency, supersonic
//! (scram) combustion while the burner passes the heat release, and a pre-combustion shock
//! train with a thermal throat at the burner exit (ram mode) when it does not. Published
//! relations: Heiser & Pratt, *Hypersonic Airbreathing Propulsion*, AIAA 1994, ch. 6 (the
//! isolator with a separated boundary layer, the dual-mode combustor, the thermal throat) and
//! the quasi-1-D conservation laws of Shapiro (1953) ch. 8; the reduced-order dual-mode models of
//! Torrez, Driscoll, Ihme & Fotia (JPP 27(2), 2011) and Torrez, Dalle & Driscoll (JPP 29(2),
//! 2013) follow the same split. The derivation in the repository's own words:
//! `docs/dual-mode.md`.
//!
//! ## Stations and the gas
//! Station 2 is the isolator entry (the inlet's perfect-gas state behind ramp 2 and the
//! diffuser: u₂, p₂, T₂, area A₂, captured air ṁ), 3 the isolator exit = burner entry, 4 the
//! burner exit with area A₄ = r_b A₂ (`burner_area_ratio`; Heiser & Pratt's dual-mode burners
//! have A₄/A₃ ≈ 2–4), the area linear in the burner fraction χ. Air is 21/79 O₂/N₂ with the
//! NASA-7 data of `ahv_gas::thermo` (h(T) carries c_p(T); R = 288.19 J/(kg·K)); station 2
//! keeps the inlet's ρ, u and p (so mass and stream thrust carry over exactly) and its
//! temperature is that gas's, T₂ = p₂/(ρ₂R), 0.4 % below the inlet's argon-air value.
//! Hydrogen at `fuel_temperature_k` is injected with zero axial momentum; the fuel added and
//! burnt by χ is the fraction g(χ) = θχ/(1 + (θ − 1)χ) of f = 0.42φ W_H2/W_air (θ =
//! `heat_release_shape`), and a fraction η_c of it burns completely (H₂ + ½O₂ → H₂O, no
//! dissociation): the products' enthalpy (with formation enthalpies) and c_p(T) are the
//! NASA-7 mixture's, so the heat release is the chemistry's, not a constant c_p's.
//!
//! ## Scram mode: the attached supersonic burner, marched in χ
//! Each of `dual_mode_steps` cells conserves mass ṁ' = ṁ_a(1 + f g(χ')), energy
//! h'(T') + u'²/2 = H_t(χ') = [h_air(T₂) + u₂²/2 + f g h_H2(T_f)]/(1 + f g) and momentum
//! ṁ'u' + p'A' = ṁu + pA + ½(p + p')(A' − A) (wall force by the trapezoid rule; observed order
//! of convergence 1.5–1.6, the default 40 steps within 1e-4 of the converged exit), with
//! p' = ρ'R'T'. Eliminating p', T'(u') = u'(K − ṁ'u')A'/(ṁ'R'b), b = (A + A')/2,
//! and the cell's total enthalpy along that line, G(u) = h(T(u)) + u²/2, is largest where
//! dG/du = c_p T'(u) + u = 0 (for b = A' exactly the frozen sonic point, M = 1). The cell's exit
//! is the supersonic root of G = H_t; when max G < H_t the supersonic burner is **thermally
//! choked** there (Shapiro's generalised throat reached with heat still to add).
//!
//! ## Ram mode: shock train and thermal throat (Heiser & Pratt §6.3–6.4)
//! The engine then runs with a pre-combustion shock train in the isolator and subsonic
//! combustion ending in a thermal throat at the burner exit, M₄ = 1 (frozen):
//! h₄(T₄) + γ₄R₄T₄/2 = H_t, u₄ = a₄, p₄ = ṁ₄R₄T₄/(u₄A₄), with the products of the whole
//! fuel. The burner walls carry the isolator-exit pressure (the constant-pressure separated
//! region of Heiser & Pratt's dual-mode combustor), so the momentum balance
//! F₄ = F₂ + p₃(A₄ − A₂) (F = ṁu + pA; the constant-area isolator keeps F₃ = F₂) gives the
//! back-pressure the isolator must hold: **p₃ = (F₄ − F₂)/(A₄ − A₂)**. The mode change is a
//! transition: the isolator pressure jumps from p₂ to p₃, and the thrust jumps unless the
//! supersonic burner chokes right at its exit (it usually chokes inside, where the heat
//! release outruns the area growth).
//! In the isolator (ṁ, F and the total enthalpy conserved, the separated boundary layer at p₃
//! carrying no momentum): u₃ = u₂ + (p₂ − p₃)A₂/ṁ, h_air(T₃) = h_air(T₂) + (u₂² − u₃²)/2, core
//! area A₃c = ṁRT₃/(p₃u₃) ≤ A₂. A₃c returns to A₂ at the normal-shock pressure (the mixed-out
//! end state of the train); a higher back-pressure pushes the shock train out of the isolator
//! into the inlet: status `unstarted`, reason `shock_train_exceeds_isolator`. A constant-area
//! burner (A₄ = A₂) has no ram solution (no p₃ enters the balance): `unstarted`, reason
//! `constant_area_burner_choked`. If the balance asks p₃ < p₂ (a choke with the exit force
//! below the entry's) the model has no dual-mode state: status `choked`.
//!
//! ## Checks and weaknesses
//! Tests (`crates/scramjet/tests/dual_mode.rs`): with A₄ = A₂ and a single cell the scram exit is
//! the constant-area Rayleigh line of the thermally perfect gas, and the sonic point is
//! M = 1, within 2.5 % (T) of the equilibrium burner `ahv_gas::equilibrium::rayleigh_h2_air`
//! at its Cantera vector (complete combustion runs 2.1 % hot there); engine off (φ = 0) the
//! march is isentropic (5e-3, the air's R mismatch); mass, momentum and energy close to
//! round-off; the march converges; the isolator limit is the normal shock (3e-3 with c_p(T)
//! of air); the burner-entry states against Cantera in `crates/python/tests/test_thermo.py`.
//! Weak: **no dissociation** in the burner (complete combustion overstates the exit
//! temperature above about 2200 K: 3096 K against 2682 K in equilibrium at φ = 1 from 1000 K,
//! `docs/thermo.md`); the ram wall-force closure (p₃ on the diverging walls) is exact only for
//! a constant-pressure burner; no friction or heat loss; no finite-rate chemistry; the thermal
//! throat sits at the burner exit (not located along x); the model is length-independent
//! (one-dimensional, mixed-out), so `isolator_length_m` only places the stations and a length
//! criterion such as Waltrup & Billig's (AIAA J. 11(10), 1973) is not applied; the nozzle
//! downstream expands with the exit's frozen γ held constant.

pub use crate::modes::{BurnerChemistry, EngineMode};
use ahv_gas::equilibrium::equilibrium_tp;
use ahv_gas::solve::newton_bracketed;
use ahv_gas::thermo::{Mixture, N_SPECIES, Species, T_MAX_K, T_MIN_K};
use serde::Serialize;

/// Why an engine does not start (serde words are the CLI's `unstart_reason`).
#[derive(
    Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, serde::Deserialize,
)]
#[serde(rename_all = "snake_case")]
pub enum UnstartReason {
    /// A forebody ramp shock is detached.
    RampShockDetached,
    /// The captured stream tube is empty (the lip hides behind the ramps).
    NoCapture,
    /// The flow reaches the combustor subsonic (the isolator/diffuser area ratio chokes it).
    SubsonicCombustorEntry,
    /// The back-pressure of the thermally choked burner exceeds what the isolator holds (the
    /// normal-shock pressure at the isolator entry): the shock train leaves the isolator.
    ShockTrainExceedsIsolator,
    /// The burner is thermally choked and has no area relief (A₄ = A₂): no shock train can
    /// carry the heat release.
    ConstantAreaBurnerChoked,
    /// The internal nozzle has no supersonic solution.
    Nozzle,
}

impl UnstartReason {
    /// The serde/CLI word.
    pub fn as_str(self) -> &'static str {
        match self {
            UnstartReason::RampShockDetached => "ramp_shock_detached",
            UnstartReason::NoCapture => "no_capture",
            UnstartReason::SubsonicCombustorEntry => "subsonic_combustor_entry",
            UnstartReason::ShockTrainExceedsIsolator => "shock_train_exceeds_isolator",
            UnstartReason::ConstantAreaBurnerChoked => "constant_area_burner_choked",
            UnstartReason::Nozzle => "nozzle",
        }
    }
}

/// The isolator-entry state and the burner (SI).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DualModeInput {
    /// Captured air \[kg/s\].
    pub air_mass_flow_kg_s: f64,
    /// Isolator-entry velocity \[m/s\].
    pub u2_m_s: f64,
    /// Isolator-entry pressure \[Pa\].
    pub p2_pa: f64,
    /// Isolator-entry temperature of the inlet's perfect gas \[K\] (R = 287.05; the duct keeps
    /// ṁ, u₂ and p₂ and takes T₂ = p₂u₂A₂/(ṁR_mix) with the 21/79 air's R_mix = 288.19).
    pub t2_k: f64,
    /// Isolator area A₂ = burner-entry area \[m²\].
    pub area2_m2: f64,
    /// Burner exit/entry area ratio A₄/A₂ (≥ 1).
    pub burner_area_ratio: f64,
    /// Equivalence ratio φ.
    pub phi: f64,
    /// Combustion efficiency η_c ∈ (0, 1].
    pub eta_c: f64,
    /// Fuel injection temperature \[K\].
    pub fuel_t_k: f64,
    /// Heat-release (and fuel-injection) shape θ_b ∈ [1, 10] of g(χ) = θχ/(1 + (θ − 1)χ).
    pub shape: f64,
    /// Marching steps of the supersonic burner.
    pub steps: usize,
    /// Burner chemistry: complete combustion, or an exit in chemical equilibrium.
    pub chemistry: BurnerChemistry,
}

/// A gas state of the dual-mode duct.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct DuctState {
    /// Velocity \[m/s\].
    pub u_m_s: f64,
    /// Static pressure \[Pa\].
    pub p_pa: f64,
    /// Static temperature \[K\].
    pub t_k: f64,
    /// Flow area \[m²\] (the core's at the isolator exit).
    pub area_m2: f64,
    /// Frozen ratio of specific heats.
    pub gamma: f64,
    /// Gas constant \[J/(kg·K)\].
    pub r_j_kg_k: f64,
}

impl DuctState {
    /// Mach number on the frozen sound speed.
    pub fn mach(&self) -> f64 {
        self.u_m_s / (self.gamma * self.r_j_kg_k * self.t_k).sqrt()
    }
}

/// Result of the dual-mode duct.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DualModeOutput {
    /// `Some(mode)` when the engine runs, `None` when it unstarts (`unstart_reason` says why).
    pub mode: Option<EngineMode>,
    /// Why it does not run.
    pub unstart_reason: Option<UnstartReason>,
    /// Fuel/air mass ratio f.
    pub fuel_air_ratio: f64,
    /// Isolator pressure ratio p₃/p₂ the burner needs (1 in scram mode; `None` when no
    /// shock train can help, a constant-area burner).
    pub isolator_pressure_ratio: Option<f64>,
    /// The isolator's limit p₃/p₂ ([`isolator_limit_pressure_ratio`] at this entry): the
    /// normal-shock back-pressure above which the engine unstarts.
    pub isolator_limit_pressure_ratio: Option<f64>,
    /// Isolator exit (core flow) = burner entry; `None` when unstarted.
    pub isolator_exit: Option<DuctState>,
    /// Burner exit; in ram mode the thermal throat (M₄ = 1).
    pub burner_exit: DuctState,
    /// Products' mass flow ṁ(1 + f) \[kg/s\].
    pub mass_flow_exit_kg_s: f64,
    /// Products' composition at the exit.
    pub products: Mixture,
    /// Axial pressure force of the diverging burner walls p₃(A₄ − A₂) \[N\].
    pub wall_force_n: f64,
    /// Where the supersonic march choked, as a fraction χ of the burner (`None`: it did not).
    pub scram_choke_fraction: Option<f64>,
}

/// Stoichiometric fuel/air mass ratio of H2 in 21/79 air from the thermo data:
/// 0.42 W_H2/W_air = 0.029348.
pub fn stoichiometric_fuel_air_ratio() -> f64 {
    0.42 * Species::H2.molar_mass_kg_mol() / Mixture::air().molar_mass_kg_mol()
}

/// Complete combustion of a fraction `eta_c` of the H2 of H2–air at `phi` (per mole of air).
pub fn complete_products(phi: f64, eta_c: f64) -> Mixture {
    let h2 = 0.42 * phi.max(0.0);
    let burnt = (eta_c * h2).min(0.42);
    let mut n = [0.0; N_SPECIES];
    n[Species::N2.index()] = 0.79;
    n[Species::O2.index()] = (0.21 - 0.5 * burnt).max(0.0);
    n[Species::H2O.index()] = burnt;
    n[Species::H2.index()] = h2 - burnt;
    // Mole numbers are ≥ 0 and sum > 0 by construction.
    Mixture::from_moles(n).unwrap_or_else(|_| Mixture::air())
}

/// One control volume of the duct: inflow momentum `k` = ṁu + pA + ∫p dA (trapezoid over the
/// step), outflow mass `mdot`, area `area`, mean wall area `b` = (A_in + A_out)/2 (so that
/// ṁu + p b = k), total enthalpy `ht`, composition `x`.
struct Cell<'a> {
    x: &'a Mixture,
    r: f64,
    mdot: f64,
    area: f64,
    b: f64,
    k: f64,
    ht: f64,
}

/// Outcome of one control volume.
#[derive(Clone, Copy, Debug)]
enum CellExit {
    /// The supersonic root (u, T, p).
    Supersonic(f64, f64, f64),
    /// The line's largest total enthalpy is below `ht`: thermal choking.
    Choked,
    /// No state between T_MIN_K and T_MAX_K.
    OutOfRange,
}

impl Cell<'_> {
    fn temp(&self, u: f64) -> f64 {
        u * (self.k - self.mdot * u) * self.area / (self.b * self.mdot * self.r)
    }

    /// dT/du.
    fn dtemp(&self, u: f64) -> f64 {
        (self.k - 2.0 * self.mdot * u) * self.area / (self.b * self.mdot * self.r)
    }

    /// Supersonic exit of the cell (`u_guess` starts Newton).
    fn supersonic(&self, u_guess: f64) -> CellExit {
        let (j, k) = (self.mdot, self.k);
        let c = self.area / (self.b * j * self.r);
        let disc = k * k - 4.0 * j * T_MIN_K / c;
        if disc <= 0.0 {
            return CellExit::OutOfRange;
        }
        let u_peak = 0.5 * k / j; // largest T on the line
        let u_hi = 0.5 * (k + disc.sqrt()) / j; // T(u_hi) = T_MIN_K
        if self.temp(u_peak) > T_MAX_K {
            return CellExit::OutOfRange;
        }
        let x = self.x;
        let dg = |u: f64| x.cp_j_kg_k(self.temp(u)) * self.dtemp(u) + u;
        let g = |u: f64| x.h_j_kg(self.temp(u)) + 0.5 * u * u;
        // Fast path: Newton from the previous cell's velocity. A root where dG/du < 0 lies
        // beyond the maximum of G, i.e. it is the supersonic root; anything else (a step to the
        // other side, no convergence) falls back to the bracketed search below.
        let mut u = u_guess;
        for _ in 0..12 {
            if !(u > u_peak && u < u_hi) {
                break;
            }
            let d = dg(u);
            if d.is_nan() || d >= 0.0 {
                break;
            }
            let next = u - (g(u) - self.ht) / d;
            if (next - u).abs() <= 1e-13 * u {
                if next > u_peak && next < u_hi && dg(next) < 0.0 {
                    let t = self.temp(next);
                    return CellExit::Supersonic(next, t, (self.k - j * next) / self.b);
                }
                break;
            }
            u = next;
        }
        // Largest G: dG/du = 0 on (u_peak, u_hi) (the frozen sonic point when b = A); the
        // derivative of dG/du with c_p held (the bracket keeps Newton safe).
        let u_max = newton_bracketed(
            |u| {
                let cp = x.cp_j_kg_k(self.temp(u));
                (dg(u), 1.0 - 2.0 * cp * c * j)
            },
            u_peak,
            u_hi,
            u_guess.clamp(u_peak, u_hi),
            1e-13,
        );
        if g(u_max) < self.ht {
            return CellExit::Choked;
        }
        if g(u_hi) > self.ht {
            return CellExit::OutOfRange;
        }
        let start = if u_guess > u_max && u_guess < u_hi {
            u_guess
        } else {
            0.5 * (u_max + u_hi)
        };
        let u = newton_bracketed(|u| (g(u) - self.ht, dg(u)), u_max, u_hi, start, 1e-14);
        let t = self.temp(u);
        CellExit::Supersonic(u, t, (self.k - j * u) / self.b)
    }

    /// Subsonic exit of the cell: the root of G = H_t below the largest G (for b = A the
    /// frozen sonic point), e.g. the end state of a normal shock. `None` when there is none
    /// between T_MIN_K and the sonic point, or the line's temperatures leave T_MAX_K.
    fn subsonic(&self, u_guess: f64) -> Option<(f64, f64, f64)> {
        let (j, k) = (self.mdot, self.k);
        let c = self.area / (self.b * j * self.r);
        let disc = k * k - 4.0 * j * T_MIN_K / c;
        if disc <= 0.0 {
            return None;
        }
        let u_lo = 0.5 * (k - disc.sqrt()) / j; // T(u_lo) = T_MIN_K, the slow end
        let u_peak = 0.5 * k / j;
        let u_hi = 0.5 * (k + disc.sqrt()) / j;
        if self.temp(u_peak) > T_MAX_K {
            return None;
        }
        let x = self.x;
        let dg = |u: f64| x.cp_j_kg_k(self.temp(u)) * self.dtemp(u) + u;
        let g = |u: f64| x.h_j_kg(self.temp(u)) + 0.5 * u * u;
        let u_max = newton_bracketed(
            |u| {
                let cp = x.cp_j_kg_k(self.temp(u));
                (dg(u), 1.0 - 2.0 * cp * c * j)
            },
            u_peak,
            u_hi,
            0.5 * (u_peak + u_hi),
            1e-13,
        );
        if g(u_max) < self.ht || g(u_lo) > self.ht {
            return None;
        }
        let u = newton_bracketed(
            |u| (g(u) - self.ht, dg(u)),
            u_lo,
            u_max,
            u_guess.clamp(u_lo, u_max),
            1e-14,
        );
        Some((u, self.temp(u), (k - j * u) / self.b))
    }

    /// Sonic exit: h + γRT/2 = H_t (monotone in T). `None` outside the NASA-7 range.
    fn sonic(&self) -> Option<(f64, f64, f64)> {
        let x = self.x;
        let r = self.r;
        let f = |t: f64| {
            let gam = x.gamma(t);
            (
                x.h_j_kg(t) + 0.5 * gam * r * t - self.ht,
                x.cp_j_kg_k(t) + 0.5 * gam * r,
            )
        };
        if f(T_MIN_K).0 > 0.0 || f(T_MAX_K).0 < 0.0 {
            return None;
        }
        let t = newton_bracketed(f, T_MIN_K, T_MAX_K, 2000.0, 1e-14);
        let u = (x.gamma(t) * r * t).sqrt();
        Some((u, t, self.mdot * r * t / (u * self.area)))
    }
}

/// Isolator exit (core flow) for a back-pressure `p3_pa` (Heiser & Pratt §6.3): air entering
/// at (`u2_m_s`, `p2_pa`, `t2_k`) through `area2_m2` with mass flow `mdot_kg_s`, a separated
/// boundary layer at p₃ carrying no momentum: u₃ = u₂ + (p₂ − p₃)A₂/ṁ,
/// h_air(T₃) = h_air(T₂) + (u₂² − u₃²)/2, core area A₃c = ṁRT₃/(p₃u₃) (21/79 air, thermally
/// perfect: `t2_k` is its temperature, R = 288.19). The
/// returned area may exceed A₂: then the isolator cannot hold p₃ (above the normal-shock
/// pressure). `None` when u₃ ≤ 0 or T₃ leaves the NASA-7 range.
pub fn isolator_exit(
    mdot_kg_s: f64,
    u2_m_s: f64,
    p2_pa: f64,
    t2_k: f64,
    area2_m2: f64,
    p3_pa: f64,
) -> Option<DuctState> {
    let air = Mixture::air();
    let u3 = u2_m_s + (p2_pa - p3_pa) * area2_m2 / mdot_kg_s;
    if !(u3 > 0.0 && p3_pa > 0.0) {
        return None;
    }
    let ht = air.h_j_kg(t2_k) + 0.5 * u2_m_s * u2_m_s;
    let t3 = air.temperature_from_h(ht - 0.5 * u3 * u3, t2_k).ok()?;
    Some(DuctState {
        u_m_s: u3,
        p_pa: p3_pa,
        t_k: t3,
        area_m2: mdot_kg_s * air.gas_constant_j_kg_k() * t3 / (p3_pa * u3),
        gamma: air.gamma(t3),
        r_j_kg_k: air.gas_constant_j_kg_k(),
    })
}

/// The isolator's limit: the largest back-pressure ratio p₃/p₂ the constant-area isolator
/// holds, where the mixed-out core of [`isolator_exit`] fills the duct again (A₃c = A₂): the
/// normal shock of the thermally perfect air entering at (`u2_m_s`, `p2_pa`, `t2_k`) through
/// `area2_m2` with `mdot_kg_s` (mass, stream thrust and total enthalpy conserved; Heiser &
/// Pratt §6.3, the mixed-out end state of the shock train). A back-pressure above it pushes the
/// shock train out of the isolator: [`UnstartReason::ShockTrainExceedsIsolator`]. Within 3e-3
/// of the perfect-gas normal shock 1 + 2γ(M₂² − 1)/(γ + 1) for a cold entry (tested).
///
/// Found as the subsonic root of the constant-area control volume (the cell of the burner's
/// march with no heat and no area change, T(u) = u(F₂ − ṁu)/(ṁR), h(T(u)) + u²/2 = H_t),
/// bracketed below the sonic point, by safeguarded Newton to 1e-14 in u. `None` when the
/// entry is not supersonic or the state leaves the NASA-7 range.
pub fn isolator_limit_pressure_ratio(
    mdot_kg_s: f64,
    u2_m_s: f64,
    p2_pa: f64,
    t2_k: f64,
    area2_m2: f64,
) -> Option<f64> {
    let air = Mixture::air();
    let r = air.gas_constant_j_kg_k();
    let g = air.gamma(t2_k);
    let m2 = u2_m_s / (g * r * t2_k).sqrt();
    if !(m2.is_finite() && m2 > 1.0 && mdot_kg_s > 0.0 && area2_m2 > 0.0 && p2_pa > 0.0) {
        return None;
    }
    let f2 = mdot_kg_s * u2_m_s + p2_pa * area2_m2;
    let cell = Cell {
        x: &air,
        r,
        mdot: mdot_kg_s,
        area: area2_m2,
        b: area2_m2,
        k: f2,
        ht: air.h_j_kg(t2_k) + 0.5 * u2_m_s * u2_m_s,
    };
    // Start at the perfect-gas normal shock's velocity.
    let guess = u2_m_s * ((g - 1.0) * m2 * m2 + 2.0) / ((g + 1.0) * m2 * m2);
    let (u3, _, p3) = cell.subsonic(guess)?;
    let ratio = p3 / p2_pa;
    (ratio.is_finite() && u3 < u2_m_s && ratio > 1.0).then_some(ratio)
}

/// The unstart margin of an operating point: the fraction of the isolator's pressure rise
/// still unused, (Π_max − Π)/(Π_max − 1) with Π = p₃/p₂ the shock train's pressure ratio and
/// Π_max = [`isolator_limit_pressure_ratio`]. 1 with no shock train (scram mode, Π = 1), 0 at
/// the limit, negative beyond it (the engine unstarted by its shock train). `None` without
/// both ratios, or when Π_max ≤ 1.
pub fn unstart_margin(pressure_ratio: Option<f64>, limit: Option<f64>) -> Option<f64> {
    match (pressure_ratio, limit) {
        (Some(pi), Some(max)) if max > 1.0 => {
            let m = (max - pi) / (max - 1.0);
            m.is_finite().then_some(m)
        }
        _ => None,
    }
}

/// An exit state (u \[m/s\], T \[K\], p \[Pa\]).
type ExitState = (f64, f64, f64);

/// Relative tolerance in temperature of the equilibrium exit.
const EQ_TOLERANCE: f64 = 1e-9;

/// An exit state whose composition is the equilibrium at its own temperature and pressure.
///
/// `solve(x, u_guess)` gives the exit (u, T, p) that the conservation laws of the control
/// volume give with the composition `x` held (`None`: thermally choked with it); `eq_at(T, p)`
/// the equilibrium composition. The exit is the root of g(T) = T_solve(x(T, p)) − T, p the
/// pressure of the last evaluation: dissociation cools the exit, so g < 0 at the
/// complete-combustion temperature `first.1` and g > 0 below; Illinois on that bracket.
/// `Ok(None)` when the burner chokes with an equilibrium composition.
fn equilibrium_exit(
    eq_at: &impl Fn(f64, f64) -> ahv_gas::Result<Mixture>,
    solve: impl Fn(&Mixture, f64) -> ahv_gas::Result<Option<ExitState>>,
    first: ExitState,
) -> ahv_gas::Result<Option<(Mixture, ExitState)>> {
    use std::cell::Cell as Slot;
    let last = Slot::new(first);
    let failure: Slot<Option<ahv_gas::Error>> = Slot::new(None);
    let choked = Slot::new(false);
    // g(T); 0 once an evaluation failed or choked (that ends the search, reported below). A
    // composition for which the conservation laws have no state above T_MIN_K (radicals of a
    // hot composition carry their formation enthalpy) means T_exit < T_MIN_K: g < 0.
    let g = |t: f64| -> f64 {
        if choked.get() {
            return 0.0;
        }
        let (u, _, p) = last.get();
        let x = match eq_at(t, p) {
            Ok(x) => x,
            Err(e) => {
                failure.set(Some(e));
                choked.set(true);
                return 0.0;
            }
        };
        match solve(&x, u) {
            Ok(Some(state)) => {
                last.set(state);
                state.1 - t
            }
            Ok(None) => {
                choked.set(true);
                0.0
            }
            Err(_) => T_MIN_K - t,
        }
    };
    let hi = first.1;
    let g_hi = g(hi);
    let mut root = hi;
    if g_hi < 0.0 && !choked.get() {
        // Step down until g > 0 (the equilibrium exit is colder than the complete one).
        let mut step = (2.0 * g_hi.abs()).max(1.0);
        let mut lo = hi - step;
        let mut bracket = None;
        for _ in 0..30 {
            lo = lo.max(T_MIN_K);
            let g_lo = g(lo);
            if choked.get() {
                break;
            }
            if g_lo >= 0.0 {
                bracket = Some(lo);
                break;
            }
            if lo <= T_MIN_K {
                break;
            }
            step *= 2.0;
            lo = hi - step;
        }
        match bracket {
            Some(lo) if !choked.get() => {
                root = ahv_gas::solve::illinois(g, lo, hi, EQ_TOLERANCE * hi);
            }
            _ if choked.get() => {}
            _ => {
                return Err(ahv_gas::out_of_range(
                    "t_k",
                    lo,
                    format!("an equilibrium exit above {T_MIN_K} K"),
                ));
            }
        }
    }
    if let Some(e) = failure.take() {
        return Err(e);
    }
    if choked.get() {
        return Ok(None);
    }
    // The state from the composition at the root (consistent to the tolerance).
    let x = eq_at(root, last.get().2)?;
    Ok(solve(&x, last.get().0)?.map(|state| (x, state)))
}

/// Shape g(χ) = θχ/(1 + (θ − 1)χ) of the heat release and fuel injection.
fn progress(chi: f64, theta: f64) -> f64 {
    theta * chi / (1.0 + (theta - 1.0) * chi)
}

/// The isolator and the burner (see the module docs). `Err` only for non-physical input
/// (non-positive flow, temperatures outside the NASA-7 range of `ahv_gas::thermo`).
pub fn dual_mode_duct(inp: &DualModeInput) -> ahv_gas::Result<DualModeOutput> {
    for (field, v) in [
        ("air_mass_flow_kg_s", inp.air_mass_flow_kg_s),
        ("u2_m_s", inp.u2_m_s),
        ("p2_pa", inp.p2_pa),
        ("area2_m2", inp.area2_m2),
    ] {
        if !(v.is_finite() && v > 0.0) {
            return Err(ahv_gas::out_of_range(field, v, "a finite value > 0"));
        }
    }
    if !(inp.burner_area_ratio.is_finite() && inp.burner_area_ratio >= 1.0) {
        return Err(ahv_gas::out_of_range(
            "burner_area_ratio",
            inp.burner_area_ratio,
            "≥ 1",
        ));
    }
    if !(inp.eta_c > 0.0 && inp.eta_c <= 1.0) {
        return Err(ahv_gas::out_of_range("eta_c", inp.eta_c, "0 < η_c ≤ 1"));
    }
    if !(inp.shape.is_finite() && (1.0..=10.0).contains(&inp.shape)) {
        return Err(ahv_gas::out_of_range("shape", inp.shape, "1 ≤ θ_b ≤ 10"));
    }
    ahv_gas::thermo::check_temperature("t2_k", inp.t2_k)?;
    ahv_gas::thermo::check_temperature("fuel_t_k", inp.fuel_t_k)?;
    Mixture::h2_air(inp.phi)?; // checks φ
    let air = Mixture::air();
    let r_air = air.gas_constant_j_kg_k();
    let f = inp.phi * stoichiometric_fuel_air_ratio();
    let (mdot_a, u2, p2, a2) = (inp.air_mass_flow_kg_s, inp.u2_m_s, inp.p2_pa, inp.area2_m2);
    // Same ρ, u, p as the inlet's station: the thermally perfect air's own temperature.
    let t2 = p2 * u2 * a2 / (mdot_a * r_air);
    ahv_gas::thermo::check_temperature("t2_k", t2)?;
    let a4 = a2 * inp.burner_area_ratio;
    let ht_air = air.h_j_kg(t2) + 0.5 * u2 * u2;
    let h_fuel = Species::H2.h_j_mol(inp.fuel_t_k) / Species::H2.molar_mass_kg_mol();
    let f2 = mdot_a * u2 + p2 * a2;
    let mdot4 = mdot_a * (1.0 + f);
    let entry = DuctState {
        u_m_s: u2,
        p_pa: p2,
        t_k: t2,
        area_m2: a2,
        gamma: air.gamma(t2),
        r_j_kg_k: r_air,
    };
    let limit = isolator_limit_pressure_ratio(mdot_a, u2, p2, t2, a2);
    let complete = complete_products(inp.phi, inp.eta_c);
    let reactants = Mixture::h2_air(inp.phi)?;
    let ht4 = (ht_air + f * h_fuel) / (1.0 + f);
    let state4 = |x: &Mixture, u: f64, t: f64, p: f64| DuctState {
        u_m_s: u,
        p_pa: p,
        t_k: t,
        area_m2: a4,
        gamma: x.gamma(t),
        r_j_kg_k: x.gas_constant_j_kg_k(),
    };
    let bad_range = || {
        ahv_gas::out_of_range(
            "t2_k",
            t2,
            "an isolator entry whose burner states stay within the NASA-7 range",
        )
    };
    // Scram: march the attached supersonic burner (fuel and heat release by g(χ)).
    let n = inp.steps.max(1);
    let (mut u, mut p, mut a, mut mdot) = (u2, p2, a2, mdot_a);
    let mut wall = 0.0;
    let mut choke_at = None;
    let mut last = (u2, t2);
    // The last cell's inflow (momentum K, mean wall area b, entry pressure and area).
    let mut last_cell = (0.0, a2, p2, a2);
    for i in 1..=n {
        let chi = i as f64 / n as f64;
        let g = progress(chi, inp.shape);
        let x = complete_products(inp.phi * g, inp.eta_c);
        let a_next = a2 * (1.0 + (inp.burner_area_ratio - 1.0) * chi);
        let mdot_next = mdot_a * (1.0 + f * g);
        let ht = (ht_air + f * g * h_fuel) / (1.0 + f * g);
        let b = 0.5 * (a + a_next);
        let cell = Cell {
            x: &x,
            r: x.gas_constant_j_kg_k(),
            mdot: mdot_next,
            area: a_next,
            b,
            k: mdot * u + p * a + p * (a_next - a) * 0.5,
            ht,
        };
        match cell.supersonic(u) {
            CellExit::Supersonic(un, tn, pn) => {
                if i == n {
                    last_cell = (cell.k, b, p, a);
                    if inp.chemistry == BurnerChemistry::EquilibriumExit {
                        // The wall force of the last cell is added with the exit's pressure.
                        p = pn;
                        last = (un, tn);
                        break;
                    }
                }
                wall += 0.5 * (p + pn) * (a_next - a);
                (u, p, a, mdot) = (un, pn, a_next, mdot_next);
                last = (un, tn);
            }
            CellExit::Choked => {
                choke_at = Some((i - 1) as f64 / n as f64);
                break;
            }
            CellExit::OutOfRange => return Err(bad_range()),
        }
    }
    let equilibrium = inp.chemistry == BurnerChemistry::EquilibriumExit;
    // Equilibrium composition at (T, p), the burnt fraction η_c of the fuel.
    let eq_at = |t: f64, p: f64| -> ahv_gas::Result<Mixture> {
        Ok(equilibrium_tp(&reactants, t.clamp(T_MIN_K, T_MAX_K), p, inp.eta_c)?.mixture)
    };
    if choke_at.is_none() && equilibrium {
        // The last cell again, its exit in equilibrium (see `equilibrium_exit`).
        let (k, b, p_in, a_in) = last_cell;
        let solve = |x: &Mixture, u_guess: f64| {
            let cell = Cell {
                x,
                r: x.gas_constant_j_kg_k(),
                mdot: mdot4,
                area: a4,
                b,
                k,
                ht: ht4,
            };
            match cell.supersonic(u_guess) {
                CellExit::Supersonic(u, t, p) => Ok(Some((u, t, p))),
                CellExit::Choked => Ok(None),
                CellExit::OutOfRange => Err(bad_range()),
            }
        };
        if let Some((x, (u4, t4, p4))) = equilibrium_exit(&eq_at, solve, (last.0, last.1, p))? {
            wall += 0.5 * (p_in + p4) * (a4 - a_in);
            return Ok(DualModeOutput {
                mode: Some(EngineMode::Scram),
                unstart_reason: None,
                fuel_air_ratio: f,
                isolator_pressure_ratio: Some(1.0),
                isolator_limit_pressure_ratio: limit,
                isolator_exit: Some(entry),
                burner_exit: state4(&x, u4, t4, p4),
                mass_flow_exit_kg_s: mdot4,
                products: x,
                wall_force_n: wall,
                scram_choke_fraction: None,
            });
        }
        // The equilibrium exit chokes the last cell: the engine runs in ram mode.
        choke_at = Some((n - 1) as f64 / n as f64);
    }
    let out =
        |mode, reason, ratio, iso, exit4: DuctState, products: Mixture, wall: f64| DualModeOutput {
            mode,
            unstart_reason: reason,
            fuel_air_ratio: f,
            isolator_pressure_ratio: ratio,
            isolator_limit_pressure_ratio: limit,
            isolator_exit: iso,
            burner_exit: exit4,
            mass_flow_exit_kg_s: mdot4,
            products,
            wall_force_n: wall,
            scram_choke_fraction: choke_at,
        };
    if choke_at.is_none() {
        return Ok(out(
            Some(EngineMode::Scram),
            None,
            Some(1.0),
            Some(entry),
            state4(&complete, last.0, last.1, p),
            complete,
            wall,
        ));
    }
    // Ram: thermal throat at the burner exit, back-pressure from the momentum balance with
    // the wall at the isolator-exit pressure p₃ (constant-pressure separated region).
    let sonic_of = |x: &Mixture| {
        Cell {
            x,
            r: x.gas_constant_j_kg_k(),
            mdot: mdot4,
            area: a4,
            b: a4,
            k: 0.0,
            ht: ht4,
        }
        .sonic()
        .ok_or_else(bad_range)
    };
    let (products, sonic) = if equilibrium {
        // The thermal throat in equilibrium (frozen sound speed), see `equilibrium_exit`.
        let first = sonic_of(&complete)?;
        let solve = |x: &Mixture, _u: f64| sonic_of(x).map(Some);
        match equilibrium_exit(&eq_at, solve, first)? {
            Some(found) => found,
            None => (complete, first),
        }
    } else {
        (complete, sonic_of(&complete)?)
    };
    let exit4 = state4(&products, sonic.0, sonic.1, sonic.2);
    if a4 <= a2 * (1.0 + 1e-12) {
        return Ok(out(
            None,
            Some(UnstartReason::ConstantAreaBurnerChoked),
            None,
            None,
            exit4,
            products,
            0.0,
        ));
    }
    let f4 = mdot4 * sonic.0 + sonic.2 * a4;
    let p3 = (f4 - f2) / (a4 - a2);
    let ratio = p3 / p2;
    if p3 < p2 {
        // The lumped ram solution would need a pressure drop in the isolator: no dual-mode
        // state in this model (reported as thermal choking of the supersonic burner).
        return Ok(out(
            None,
            None,
            Some(ratio),
            None,
            exit4,
            products,
            p3 * (a4 - a2),
        ));
    }
    let core = isolator_exit(mdot_a, u2, p2, t2, a2, p3);
    match core {
        Some(iso) if iso.area_m2 <= a2 * (1.0 + 1e-12) => {
            let iso = DuctState {
                area_m2: iso.area_m2.min(a2),
                ..iso
            };
            Ok(out(
                Some(EngineMode::Ram),
                None,
                Some(ratio),
                Some(iso),
                exit4,
                products,
                p3 * (a4 - a2),
            ))
        }
        _ => Ok(out(
            None,
            Some(UnstartReason::ShockTrainExceedsIsolator),
            Some(ratio),
            None,
            exit4,
            products,
            p3 * (a4 - a2),
        )),
    }
}
