//! Level, wings-level cruise trim, all axes at once (dynamics.md §5).
//!
//! Conditions: μ = 0, σ = 0, p = q = r = 0, χ = 0, φ_lat = 0, λ = 0. Unknowns: longitudinal
//! (α, δT, δe) for V̇ = μ̇ = q̇ = 0, or full (α, β, δT, δe, δa, δr) for V̇ = μ̇ = χ̇ = ṗ = q̇ = ṙ = 0
//! (δe1 = δe + δa, δe2 = δe − δa); the attitude follows from (α, β, σ = 0, μ = 0, χ = 0).
//! Rows scaled as V̇/g0, μ̇V/g0, χ̇V/g0 and angular accelerations per 1 rad/s².
//!
//! Solver: Levenberg–Marquardt (Marquardt's diagonal scaling) with a central-difference Jacobian
//! (h = 1e-6·max(1, |z|)), λ ×10 on rejection and ×0.1 on acceptance, projected onto a wide box
//! (α −30…40°, β ±30°, δe, δa, δr ±60°, δT −3…5), from several starts (and the caller's guess
//! first, for continuation). First every root in the wide box is found; then the limits decide the
//! status: `limit_alpha` (α ∉ [−2, 10]°), `limit_elevator` (δe1 or δe2 ∉ [−20, 20]°),
//! `limit_throttle` (δT ∉ [0, 1]), reported with the values. Among the roots inside the limits
//! the smallest δT (least fuel) is returned, with `other_equilibria` when there are more.
//! No root but a converged least-squares minimum → `no_equilibrium`; iteration cap without
//! either → `not_converged`; a model with no value anywhere the solver looked (every start in a
//! table model's hole) → `no_data`: the solver never steps through a point without a value (a
//! NaN residual counts as infinite). These are results, never errors.
//!
//! Weak points: multi-start finds the roots its starts reach (six starts cover the paper's model
//! over Table 3); the wide box is a heuristic.

use crate::eom::{Controls, G0_M_S2, State, Vehicle6Dof, attitude_from_aero, evaluate};
use crate::error::{Result, check_range};
use crate::model::{ForceModel, Interval};
use nalgebra::{DMatrix, DVector};

/// Outcome of a trim.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum TrimStatus {
    /// An equilibrium inside all limits.
    Trimmed,
    /// No equilibrium exists (the least-squares minimum has a nonzero residual).
    NoEquilibrium,
    /// The equilibrium needs α outside its limits.
    LimitAlpha,
    /// The equilibrium needs an elevon deflection outside its limits.
    LimitElevator,
    /// The equilibrium needs δT outside its limits.
    LimitThrottle,
    /// The solver hit its iteration cap.
    NotConverged,
    /// The model has no value where the solver looked (a table model's hole).
    NoData,
}

impl TrimStatus {
    /// The contract's word (`trimmed`, `no_equilibrium`, ...).
    pub fn as_str(&self) -> &'static str {
        match self {
            Self::Trimmed => "trimmed",
            Self::NoEquilibrium => "no_equilibrium",
            Self::LimitAlpha => "limit_alpha",
            Self::LimitElevator => "limit_elevator",
            Self::LimitThrottle => "limit_throttle",
            Self::NotConverged => "not_converged",
            Self::NoData => "no_data",
        }
    }
}

/// Which axes are solved.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum TrimAxes {
    /// (α, δT, δe) for V̇ = μ̇ = q̇ = 0 (β = δa = δr = 0).
    Longitudinal,
    /// All six: (α, β, δT, δe, δa, δr) for V̇ = μ̇ = χ̇ = ṗ = q̇ = ṙ = 0.
    Full,
}

impl TrimAxes {
    /// The words of the front ends.
    pub const WORDS: [&'static str; 2] = ["full", "longitudinal"];

    /// The word of the front ends: `full` or `longitudinal`.
    pub fn as_str(&self) -> &'static str {
        match self {
            TrimAxes::Longitudinal => "longitudinal",
            TrimAxes::Full => "full",
        }
    }
}

/// Limits of Eqs. 44–47 (SI/radians).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TrimLimits {
    /// α range \[rad\] (Eq. 47; default −2…10°).
    pub alpha_rad: Interval,
    /// Each elevon's range \[rad\] (Eqs. 44–45; default ±20°).
    pub de_rad: Interval,
    /// δT range (Eq. 46; default 0…1, an assumption).
    pub phi: Interval,
}

impl Default for TrimLimits {
    fn default() -> Self {
        Self {
            alpha_rad: Interval::new((-2.0f64).to_radians(), 10.0f64.to_radians()),
            de_rad: Interval::new((-20.0f64).to_radians(), 20.0f64.to_radians()),
            phi: Interval::new(0.0, 1.0),
        }
    }
}

/// Options of [`trim`].
#[derive(Clone, Debug, PartialEq)]
pub struct TrimOptions {
    /// Axes solved.
    pub axes: TrimAxes,
    /// Limits for the status.
    pub limits: TrimLimits,
    /// Iteration cap per start.
    pub max_iterations: usize,
    /// A first guess (α \[rad\], δe \[rad\], δT) tried before the standard starts (continuation).
    pub initial_guess: Option<(f64, f64, f64)>,
}

impl Default for TrimOptions {
    fn default() -> Self {
        Self {
            axes: TrimAxes::Full,
            limits: TrimLimits::default(),
            max_iterations: 100,
            initial_guess: None,
        }
    }
}

/// One equilibrium (radians, δT).
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct TrimRoot {
    /// α \[rad\].
    pub alpha_rad: f64,
    /// β \[rad\].
    pub beta_rad: f64,
    /// Symmetric elevon δe = (δe1 + δe2)/2 \[rad\].
    pub de_rad: f64,
    /// Differential elevon δa = (δe1 − δe2)/2 \[rad\].
    pub da_rad: f64,
    /// Rudder \[rad\].
    pub dr_rad: f64,
    /// δT.
    pub phi: f64,
}

/// The result of [`trim`].
#[derive(Clone, Debug, PartialEq)]
pub struct TrimResult {
    /// Outcome.
    pub status: TrimStatus,
    /// Speed [m/s].
    pub speed_m_s: f64,
    /// Geometric altitude \[m\].
    pub altitude_m: f64,
    /// Mach number.
    pub mach: f64,
    /// Dynamic pressure \[Pa\].
    pub dynamic_pressure_pa: f64,
    /// Heating rate [W/m²] (needs no trim).
    pub heating_w_m2: f64,
    /// The chosen equilibrium (`None` for `no_equilibrium` and `not_converged`).
    pub root: Option<TrimRoot>,
    /// Largest absolute state derivative at the solution (V̇ m/s², angular rates rad/s and
    /// accelerations rad/s²), or at the best point found without a root.
    pub residual: Option<f64>,
    /// Whether another equilibrium lies within the limits.
    pub other_equilibria: bool,
    /// Every distinct root found in the wide box, smallest δT first.
    pub roots: Vec<TrimRoot>,
    /// Trimmed state (with a root).
    pub state: Option<State>,
    /// Trimmed controls (with a root).
    pub controls: Option<Controls>,
    /// Right-hand-side evaluations spent.
    pub evaluations: usize,
    /// The quantities of the trim point outside the model's validity: the requested Mach and
    /// altitude, and the root's α, β, elevons, rudder and δT (with a root).
    pub outside_validity: Vec<crate::model::OutsideValidity>,
}

/// One equilibrium as the front ends print it (`equilibria` of [`TrimReport`]): degrees at the
/// interface.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub struct EquilibriumReport {
    /// α \[deg\].
    pub alpha_deg: f64,
    /// Symmetric elevon δe \[deg\].
    pub de_deg: f64,
    /// δT.
    pub phi: f64,
}

/// The report of a trim that `ahv trim --json` prints and `ahv.trim` returns: a [`TrimResult`]
/// with angles in degrees and altitude in km (the interface units), `None` (JSON `null`) for
/// what a status leaves undefined. Keys: `status`, `speed_m_s`, `altitude_km`, `alpha_deg`,
/// `beta_deg`, `de_deg`, `de1_deg`, `de2_deg`, `dr_deg`, `phi`, `mach`, `dynamic_pressure_pa`,
/// `heating_w_m2`, `residual`, `other_equilibria`, `equilibria`, `evaluations`, `warnings`.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct TrimReport {
    /// Outcome (the contract's word).
    pub status: TrimStatus,
    /// Speed [m/s].
    pub speed_m_s: f64,
    /// Geometric altitude \[km\].
    pub altitude_km: f64,
    /// α \[deg\].
    pub alpha_deg: Option<f64>,
    /// β \[deg\].
    pub beta_deg: Option<f64>,
    /// Symmetric elevon δe = (δe1 + δe2)/2 \[deg\].
    pub de_deg: Option<f64>,
    /// Left elevon δe1 = δe + δa \[deg\].
    pub de1_deg: Option<f64>,
    /// Right elevon δe2 = δe − δa \[deg\].
    pub de2_deg: Option<f64>,
    /// Rudder \[deg\].
    pub dr_deg: Option<f64>,
    /// δT.
    pub phi: Option<f64>,
    /// Mach number.
    pub mach: f64,
    /// Dynamic pressure \[Pa\].
    pub dynamic_pressure_pa: f64,
    /// Heating rate [W/m²].
    pub heating_w_m2: f64,
    /// As [`TrimResult::residual`].
    pub residual: Option<f64>,
    /// Whether another equilibrium lies within the limits.
    pub other_equilibria: bool,
    /// Every distinct root found in the wide box, smallest δT first.
    pub equilibria: Vec<EquilibriumReport>,
    /// Right-hand-side evaluations spent.
    pub evaluations: usize,
    /// Where the trim point leaves the model's validity (one sentence per quantity, naming
    /// its value and the range): the model extrapolates there. Empty inside.
    pub warnings: Vec<String>,
}

impl From<&TrimResult> for TrimReport {
    fn from(t: &TrimResult) -> Self {
        let r = t.root;
        let deg = |f: fn(&TrimRoot) -> f64| r.as_ref().map(|x| f(x).to_degrees());
        Self {
            status: t.status,
            speed_m_s: t.speed_m_s,
            altitude_km: t.altitude_m / 1000.0,
            alpha_deg: deg(|x| x.alpha_rad),
            beta_deg: deg(|x| x.beta_rad),
            de_deg: deg(|x| x.de_rad),
            de1_deg: deg(|x| x.de_rad + x.da_rad),
            de2_deg: deg(|x| x.de_rad - x.da_rad),
            dr_deg: deg(|x| x.dr_rad),
            phi: r.map(|x| x.phi),
            mach: t.mach,
            dynamic_pressure_pa: t.dynamic_pressure_pa,
            heating_w_m2: t.heating_w_m2,
            residual: t.residual,
            other_equilibria: t.other_equilibria,
            equilibria: t
                .roots
                .iter()
                .map(|q| EquilibriumReport {
                    alpha_deg: q.alpha_rad.to_degrees(),
                    de_deg: q.de_rad.to_degrees(),
                    phi: q.phi,
                })
                .collect(),
            evaluations: t.evaluations,
            warnings: t.outside_validity.iter().map(|w| w.to_string()).collect(),
        }
    }
}

impl TrimResult {
    /// The report the front ends print ([`TrimReport`]).
    pub fn report(&self) -> TrimReport {
        TrimReport::from(self)
    }
}

const D: f64 = std::f64::consts::PI / 180.0;

/// State and controls of the trim unknowns `z` (see the module doc) at `altitude_m` above a
/// planet of radius `planet_radius_m`.
pub fn trim_state(
    speed_m_s: f64,
    altitude_m: f64,
    planet_radius_m: f64,
    root: &TrimRoot,
) -> (State, Controls) {
    let (phi_e, theta, psi) = attitude_from_aero(root.alpha_rad, root.beta_rad, 0.0, 0.0, 0.0);
    let x = State {
        v_m_s: speed_m_s,
        radius_m: planet_radius_m + altitude_m,
        phi_rad: phi_e,
        theta_rad: theta,
        psi_rad: psi,
        ..State::default()
    };
    let u = Controls {
        de1_rad: root.de_rad + root.da_rad,
        de2_rad: root.de_rad - root.da_rad,
        dr_rad: root.dr_rad,
        phi: root.phi,
    };
    (x, u)
}

fn root_of(axes: TrimAxes, z: &[f64]) -> TrimRoot {
    match axes {
        TrimAxes::Longitudinal => TrimRoot {
            alpha_rad: z[0],
            beta_rad: 0.0,
            phi: z[1],
            de_rad: z[2],
            da_rad: 0.0,
            dr_rad: 0.0,
        },
        TrimAxes::Full => TrimRoot {
            alpha_rad: z[0],
            beta_rad: z[1],
            phi: z[2],
            de_rad: z[3],
            da_rad: z[4],
            dr_rad: z[5],
        },
    }
}

/// Largest absolute derivative of the dynamic states (V, μ, χ, p, q, r, φ, θ, ψ).
fn max_rate(xd: &State) -> f64 {
    [
        xd.v_m_s,
        xd.mu_rad,
        xd.chi_rad,
        xd.p_rad_s,
        xd.q_rad_s,
        xd.r_rad_s,
        xd.phi_rad,
        xd.theta_rad,
        xd.psi_rad,
    ]
    .iter()
    .fold(0.0f64, |m, v| m.max(v.abs()))
}

enum LmEnd {
    Root,
    Stalled,
    MaxIter,
}

struct LmOut {
    z: Vec<f64>,
    r_inf: f64,
    end: LmEnd,
}

const ROOT_TOL: f64 = 1e-10;

fn lm(
    f: &mut dyn FnMut(&[f64]) -> Result<Vec<f64>>,
    z0: &[f64],
    lo: &[f64],
    hi: &[f64],
    max_iter: usize,
) -> Result<LmOut> {
    let n = z0.len();
    let clamp = |z: &mut [f64]| {
        for i in 0..n {
            // max/min, not `clamp`: an empty or NaN box must not panic.
            if !z[i].is_nan() {
                z[i] = z[i].max(lo[i]).min(hi[i]);
            }
        }
    };
    let mut z = z0.to_vec();
    clamp(&mut z);
    let mut r = f(&z)?;
    // A NaN residual (no value there) counts as infinite: never a root, never accepted.
    let norm_inf = |r: &[f64]| {
        r.iter().fold(0.0f64, |m, v| {
            if v.is_nan() {
                f64::INFINITY
            } else {
                m.max(v.abs())
            }
        })
    };
    let cost = |r: &[f64]| r.iter().map(|v| v * v).sum::<f64>();
    let mut c = cost(&r);
    let mut lambda = 1e-3;
    let mut slow = 0;
    for _ in 0..max_iter {
        if norm_inf(&r) < 1e-14 {
            return Ok(LmOut {
                r_inf: norm_inf(&r),
                z,
                end: LmEnd::Root,
            });
        }
        let m = r.len();
        let mut jac = DMatrix::<f64>::zeros(m, n);
        for j in 0..n {
            let h = 1e-6 * z[j].abs().max(1.0);
            let mut zp = z.clone();
            zp[j] += h;
            let mut zm = z.clone();
            zm[j] -= h;
            let rp = f(&zp)?;
            let rm = f(&zm)?;
            for i in 0..m {
                jac[(i, j)] = (rp[i] - rm[i]) / (2.0 * h);
            }
        }
        let rv = DVector::from_column_slice(&r);
        let g = jac.transpose() * &rv;
        let a = jac.transpose() * &jac;
        let mut accepted = false;
        while lambda < 1e14 {
            let mut mm = a.clone();
            for i in 0..n {
                mm[(i, i)] += lambda * a[(i, i)].max(1e-12);
            }
            let Some(step) = mm.lu().solve(&(-&g)) else {
                lambda *= 10.0;
                continue;
            };
            let mut zn: Vec<f64> = (0..n).map(|i| z[i] + step[i]).collect();
            clamp(&mut zn);
            let rn = f(&zn)?;
            let cn = cost(&rn);
            if cn.is_finite() && cn < c {
                let moved = (0..n).fold(0.0f64, |mx, i| mx.max((zn[i] - z[i]).abs()));
                if cn > c * (1.0 - 1e-10) || moved < 1e-15 {
                    slow += 1;
                } else {
                    slow = 0;
                }
                z = zn;
                r = rn;
                c = cn;
                lambda = (lambda * 0.1).max(1e-12);
                accepted = true;
                break;
            }
            lambda *= 10.0;
        }
        let ri = norm_inf(&r);
        if !accepted || slow >= 4 {
            let end = if ri < ROOT_TOL {
                LmEnd::Root
            } else {
                LmEnd::Stalled
            };
            return Ok(LmOut { z, r_inf: ri, end });
        }
    }
    let ri = norm_inf(&r);
    let end = if ri < ROOT_TOL {
        LmEnd::Root
    } else {
        LmEnd::MaxIter
    };
    Ok(LmOut { z, r_inf: ri, end })
}

/// Standard starts (α°, δe°, δT).
const STARTS: [(f64, f64, f64); 6] = [
    (2.0, 0.0, 0.4),
    (2.0, -10.0, 0.8),
    (5.0, -5.0, 0.6),
    (0.0, 0.0, 0.2),
    (8.0, -10.0, 1.0),
    (1.0, 5.0, 0.3),
];

/// Trims the vehicle in level, wings-level flight at `speed_m_s` and `altitude_m`.
///
/// # Errors
/// Bad input only: speed not in (0, 20 000] m/s, altitude outside the range of the vehicle's
/// atmosphere (US76: 0–86 km).
pub fn trim<M: ForceModel + ?Sized>(
    veh: &Vehicle6Dof,
    model: &M,
    speed_m_s: f64,
    altitude_m: f64,
    opts: &TrimOptions,
) -> Result<TrimResult> {
    check_range("speed_m_s", speed_m_s, 1e-3, 20_000.0, " m/s")?;
    let atm = veh.environment.atmosphere_at(altitude_m)?;
    let radius = veh.environment.radius_m;
    let v = speed_m_s;
    let mut evals = 0usize;
    let axes = opts.axes;
    let mut resid = |z: &[f64]| -> Result<Vec<f64>> {
        evals += 1;
        let (x, u) = trim_state(v, altitude_m, radius, &root_of(axes, z));
        let xd = evaluate(veh, model, &x, &u)?.xdot;
        Ok(match axes {
            TrimAxes::Longitudinal => vec![xd.v_m_s / G0_M_S2, xd.mu_rad * v / G0_M_S2, xd.q_rad_s],
            TrimAxes::Full => vec![
                xd.v_m_s / G0_M_S2,
                xd.mu_rad * v / G0_M_S2,
                xd.chi_rad * v / G0_M_S2,
                xd.p_rad_s,
                xd.q_rad_s,
                xd.r_rad_s,
            ],
        })
    };
    let (lo, hi): (Vec<f64>, Vec<f64>) = match axes {
        TrimAxes::Longitudinal => (
            vec![-30.0 * D, -3.0, -60.0 * D],
            vec![40.0 * D, 5.0, 60.0 * D],
        ),
        TrimAxes::Full => (
            vec![-30.0 * D, -30.0 * D, -3.0, -60.0 * D, -60.0 * D, -60.0 * D],
            vec![40.0 * D, 30.0 * D, 5.0, 60.0 * D, 60.0 * D, 60.0 * D],
        ),
    };
    let mut starts: Vec<(f64, f64, f64)> = Vec::new();
    if let Some(g) = opts.initial_guess {
        starts.push(g);
    }
    starts.extend(STARTS.iter().map(|&(a, e, t)| (a * D, e * D, t)));
    let mut roots: Vec<TrimRoot> = Vec::new();
    let mut stalled = false;
    let mut best: Option<(f64, Vec<f64>)> = None;
    for (a, e, t) in starts {
        let z0 = match axes {
            TrimAxes::Longitudinal => vec![a, t, e],
            TrimAxes::Full => vec![a, 0.0, t, e, 0.0, 0.0],
        };
        let out = lm(&mut resid, &z0, &lo, &hi, opts.max_iterations)?;
        match out.end {
            LmEnd::Root => {
                let r = root_of(axes, &out.z);
                let dup = roots.iter().any(|q| {
                    (q.alpha_rad - r.alpha_rad).abs() < 1e-6
                        && (q.de_rad - r.de_rad).abs() < 1e-6
                        && (q.phi - r.phi).abs() < 1e-6
                        && (q.beta_rad - r.beta_rad).abs() < 1e-6
                        && (q.da_rad - r.da_rad).abs() < 1e-6
                        && (q.dr_rad - r.dr_rad).abs() < 1e-6
                });
                if !dup {
                    roots.push(r);
                }
            }
            LmEnd::Stalled => stalled = true,
            LmEnd::MaxIter => {}
        }
        if best.as_ref().is_none_or(|(b, _)| out.r_inf < *b) {
            best = Some((out.r_inf, out.z.clone()));
        }
    }
    roots.sort_by(|a, b| a.phi.total_cmp(&b.phi));
    let lim = &opts.limits;
    let violation = |r: &TrimRoot| -> (f64, Option<TrimStatus>) {
        let over =
            |iv: &Interval, x: f64, scale: f64| ((iv.min - x).max(x - iv.max).max(0.0)) / scale;
        let va = over(&lim.alpha_rad, r.alpha_rad, D);
        let ve = over(&lim.de_rad, r.de_rad + r.da_rad, D).max(over(
            &lim.de_rad,
            r.de_rad - r.da_rad,
            D,
        ));
        let vt = over(&lim.phi, r.phi, 0.01);
        let status = if va > 0.0 {
            Some(TrimStatus::LimitAlpha)
        } else if ve > 0.0 {
            Some(TrimStatus::LimitElevator)
        } else if vt > 0.0 {
            Some(TrimStatus::LimitThrottle)
        } else {
            None
        };
        (va + ve + vt, status)
    };
    let inside: Vec<&TrimRoot> = roots.iter().filter(|r| violation(r).1.is_none()).collect();
    let (status, root) = if let Some(r) = inside.first() {
        (TrimStatus::Trimmed, Some(**r))
    } else if !roots.is_empty() {
        let r = roots
            .iter()
            .min_by(|a, b| violation(a).0.total_cmp(&violation(b).0))
            .copied()
            .unwrap_or(roots[0]);
        (violation(&r).1.unwrap_or(TrimStatus::Trimmed), Some(r))
    } else if best.as_ref().is_some_and(|(b, _)| !b.is_finite()) {
        (TrimStatus::NoData, None)
    } else if stalled {
        (TrimStatus::NoEquilibrium, None)
    } else {
        (TrimStatus::NotConverged, None)
    };
    let other = inside.len() > 1;
    let (state, controls, residual) = match root {
        Some(r) => {
            let (x, u) = trim_state(v, altitude_m, radius, &r);
            let xd = evaluate(veh, model, &x, &u)?.xdot;
            (Some(x), Some(u), Some(max_rate(&xd)))
        }
        None => {
            let res = match &best {
                Some((_, z)) => {
                    let (x, u) = trim_state(v, altitude_m, radius, &root_of(axes, z));
                    Some(max_rate(&evaluate(veh, model, &x, &u)?.xdot))
                }
                None => None,
            };
            (None, None, res)
        }
    };
    let residual = residual.filter(|_| status != TrimStatus::NoData);
    let mach = v / atm.speed_of_sound_m_s;
    let outside_validity = model.validity().outside(&crate::model::ValidityPoint {
        mach: Some(mach),
        altitude_m: Some(altitude_m),
        alpha_rad: root.map(|r| r.alpha_rad),
        beta_rad: root.map(|r| r.beta_rad),
        de1_rad: root.map(|r| r.de_rad + r.da_rad),
        de2_rad: root.map(|r| r.de_rad - r.da_rad),
        dr_rad: root.map(|r| r.dr_rad),
        phi: root.map(|r| r.phi),
    });
    Ok(TrimResult {
        status,
        speed_m_s: v,
        altitude_m,
        mach,
        dynamic_pressure_pa: 0.5 * atm.density_kg_m3 * v * v,
        heating_w_m2: veh.heating.rate_w_m2(atm.density_kg_m3, v),
        root,
        residual,
        other_equilibria: other,
        roots,
        state,
        controls,
        evaluations: evals,
        outside_validity,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::cases::{
        PaperEquations, TRIM_CASES_A, TRIM_CASES_B, TRIM_CASES_B_NEG_KDE, TrimCase,
    };
    use crate::eom::VehicleOptions;

    #[test]
    fn a_trim_outside_the_validity_box_says_so() {
        // Table 6's points 1-2 fly at 24.4 km, below Table 3's 25-35 km: the paper model
        // trims there by extrapolating in altitude, and the report says which quantity left.
        let m = PaperEquations::default();
        let veh = Vehicle6Dof::from_model(&m, &VehicleOptions::default()).unwrap();
        let opts = TrimOptions::default();
        let p1 = trim(&veh, &m, 1788.2, 24_400.0, &opts).unwrap();
        assert_eq!(p1.status, TrimStatus::Trimmed);
        let names: Vec<&str> = p1.outside_validity.iter().map(|w| w.quantity).collect();
        assert_eq!(names, ["altitude_km"]);
        assert_eq!(
            p1.report().warnings,
            [
                "altitude_km = 24.4 outside the model's validity 25 to 35: the model extrapolates here"
            ]
        );
        // Inside the box: no warning. Far outside in Mach (170 m/s): the warning names the
        // Mach number whether or not a root is found.
        assert!(
            trim(&veh, &m, 1810.3, 30_000.0, &opts)
                .unwrap()
                .outside_validity
                .is_empty()
        );
        let slow = trim(&veh, &m, 170.0, 30_000.0, &opts).unwrap();
        assert_eq!(slow.outside_validity[0].quantity, "mach");
        assert!(slow.report().warnings[0].starts_with("mach = 0.5"));
    }

    fn check(
        model: &PaperEquations,
        cases: &[TrimCase],
        axes: TrimAxes,
        tol_deg: f64,
        tol_phi: f64,
    ) {
        let veh = Vehicle6Dof::from_model(model, &VehicleOptions::default()).unwrap();
        let opts = TrimOptions {
            axes,
            ..TrimOptions::default()
        };
        for c in cases {
            let r = trim(&veh, model, c.speed_m_s, c.altitude_km * 1000.0, &opts).unwrap();
            match c.expected {
                Some((a, e, t)) => {
                    assert_eq!(r.status, TrimStatus::Trimmed, "{} ({})", c.name, c.source);
                    let root = r.root.unwrap();
                    // Tolerance: the reference prints 3 decimals of degrees and 4 of δT
                    // (paper-model.md §6 test tolerance 1e-3° and 1e-4).
                    assert!(
                        (root.alpha_rad.to_degrees() - a).abs() < tol_deg,
                        "{} α {}",
                        c.name,
                        root.alpha_rad.to_degrees()
                    );
                    assert!(
                        (root.de_rad.to_degrees() - e).abs() < tol_deg,
                        "{} δe {}",
                        c.name,
                        root.de_rad.to_degrees()
                    );
                    assert!((root.phi - t).abs() < tol_phi, "{} δT {}", c.name, root.phi);
                    assert!(
                        r.residual.unwrap() < 1e-8,
                        "{} residual {:?}",
                        c.name,
                        r.residual
                    );
                    assert!(
                        root.beta_rad.abs() < 1e-9
                            && root.da_rad.abs() < 1e-9
                            && root.dr_rad.abs() < 1e-9
                    );
                }
                None => {
                    assert_eq!(
                        r.status,
                        TrimStatus::NoEquilibrium,
                        "{} ({})",
                        c.name,
                        c.source
                    );
                    assert!(r.root.is_none());
                }
            }
        }
    }

    #[test]
    fn reading_b_regression_full_axes() {
        check(
            &PaperEquations::default(),
            &TRIM_CASES_B,
            TrimAxes::Full,
            1e-3,
            1e-4,
        );
    }

    #[test]
    fn reading_b_regression_longitudinal() {
        check(
            &PaperEquations::default(),
            &TRIM_CASES_B,
            TrimAxes::Longitudinal,
            1e-3,
            1e-4,
        );
    }

    #[test]
    fn reading_b_negative_kde_regression() {
        check(
            &PaperEquations::reading_b_negative_kde(),
            &TRIM_CASES_B_NEG_KDE,
            TrimAxes::Longitudinal,
            3e-3,
            3e-4,
        );
        // 3e-3°: the reference's Ma 6 / 30 km value (−6.172°) is 2e-3° off this root (−6.1700°),
        // at the precision of its own solver; the other three agree to 1e-3°.
    }

    #[test]
    fn reading_a_regression() {
        check(
            &PaperEquations::reading_a(),
            &TRIM_CASES_A,
            TrimAxes::Longitudinal,
            1e-3,
            1e-4,
        );
    }

    #[test]
    fn second_root_reported_at_point_1() {
        // paper-model.md §6: P1 (B) has a second in-limits root 1.997°, −12.776°, 0.7768.
        let m = PaperEquations::default();
        let veh = Vehicle6Dof::from_model(&m, &VehicleOptions::default()).unwrap();
        let r = trim(&veh, &m, 1788.2, 24_400.0, &TrimOptions::default()).unwrap();
        assert!(r.other_equilibria);
        let hi = r
            .roots
            .iter()
            .find(|q| (q.phi - 0.7768).abs() < 1e-3)
            .expect("second root");
        assert!((hi.alpha_rad.to_degrees() - 1.997).abs() < 1e-3);
        assert!((hi.de_rad.to_degrees() + 12.776).abs() < 1e-3);
    }

    #[test]
    fn limits_give_statuses_with_values() {
        let m = PaperEquations::default();
        let veh = Vehicle6Dof::from_model(&m, &VehicleOptions::default()).unwrap();
        let mut opts = TrimOptions::default();
        opts.limits.alpha_rad = Interval::new(-2.0 * D, 1.0 * D);
        let r = trim(&veh, &m, 1788.2, 24_400.0, &opts).unwrap();
        assert_eq!(r.status, TrimStatus::LimitAlpha);
        assert!(r.root.is_some() && r.residual.unwrap() < 1e-8);
        let mut opts = TrimOptions::default();
        opts.limits.de_rad = Interval::new(-D, D);
        assert_eq!(
            trim(&veh, &m, 1788.2, 24_400.0, &opts).unwrap().status,
            TrimStatus::LimitElevator
        );
        let mut opts = TrimOptions::default();
        opts.limits.phi = Interval::new(0.0, 0.3);
        assert_eq!(
            trim(&veh, &m, 1788.2, 24_400.0, &opts).unwrap().status,
            TrimStatus::LimitThrottle
        );
        let opts = TrimOptions {
            max_iterations: 1,
            ..TrimOptions::default()
        };
        assert_eq!(
            trim(&veh, &m, 1788.2, 24_400.0, &opts).unwrap().status,
            TrimStatus::NotConverged
        );
    }

    #[test]
    fn bad_input_is_an_error() {
        let m = PaperEquations::default();
        let veh = Vehicle6Dof::from_model(&m, &VehicleOptions::default()).unwrap();
        assert!(trim(&veh, &m, -5.0, 24_400.0, &TrimOptions::default()).is_err());
        assert!(trim(&veh, &m, 1800.0, 90_000.0, &TrimOptions::default()).is_err());
        assert!(trim(&veh, &m, f64::NAN, 24_400.0, &TrimOptions::default()).is_err());
    }

    #[test]
    fn status_words() {
        assert_eq!(
            serde_json::to_string(&TrimStatus::NoEquilibrium).unwrap(),
            "\"no_equilibrium\""
        );
        for s in [
            TrimStatus::Trimmed,
            TrimStatus::LimitAlpha,
            TrimStatus::LimitElevator,
            TrimStatus::LimitThrottle,
            TrimStatus::NotConverged,
        ] {
            assert_eq!(
                serde_json::to_string(&s).unwrap(),
                format!("\"{}\"", s.as_str())
            );
        }
    }
}
