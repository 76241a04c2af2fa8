//! Combustor models: level 0 (constant-area Rayleigh, closed form through `rayleigh`) and
//! level 1 (Shapiro's influence coefficients integrated in x).

use ahv_gas::isentropic::t0_over_t;
use ahv_gas::rayleigh::{RayleighStatus, heat_addition, tt_over_tt_star};

/// Inputs of the level-1 integration (SI).
#[derive(Clone, Copy, Debug)]
pub struct ShapiroInput {
    /// Entry Mach number (> 1).
    pub mach_in: f64,
    /// Entry total temperature \[K\].
    pub tt_in_k: f64,
    /// Entry mass flow \[kg/s\].
    pub mdot_in_kg_s: f64,
    /// Entry stream-tube area \[m²\].
    pub area_in_m2: f64,
    /// Exit/entry area ratio (linear area law in x).
    pub area_ratio: f64,
    /// Combustor length \[m\].
    pub length_m: f64,
    /// Exit/entry total-temperature ratio τ_b.
    pub tau: f64,
    /// Fuel/air mass ratio added along the combustor (0: no mass addition).
    pub mass_added: f64,
    /// Heat-release (and injection) shape θ_b ∈ [1, 10].
    pub shape: f64,
    /// Skin-friction coefficient C_f.
    pub cf: f64,
    /// Channel width \[m\] (the height is area / width) for the hydraulic diameter.
    pub width_m: f64,
    /// Ratio of specific heats.
    pub gamma: f64,
    /// Gas constant \[J/(kg·K)\].
    pub r_j_kg_k: f64,
    /// Fixed RK4 steps.
    pub steps: usize,
}

/// Result of the level-1 integration.
#[derive(Clone, Copy, Debug)]
pub struct ShapiroOutput {
    /// Thermal choking (M reached 1 before the exit): the other fields hold the last state.
    pub choked: bool,
    /// Position reached \[m\] (the length when not choked).
    pub x_m: f64,
    /// Mach number there.
    pub mach: f64,
    /// Total temperature there \[K\].
    pub tt_k: f64,
    /// Mass flow there \[kg/s\].
    pub mdot_kg_s: f64,
    /// Area there \[m²\].
    pub area_m2: f64,
    /// Static pressure there, from continuity and energy \[Pa\].
    pub p_pa: f64,
    /// Axial pressure force of the diverging walls ∫p dA \[N\].
    pub wall_pressure_force_n: f64,
    /// Skin-friction force ∫τ_w P dx \[N\] (opposes the flow).
    pub friction_force_n: f64,
}

/// Shape function g(χ) = θχ/(1 + (θ−1)χ) and its derivative (`scramjet.md` §4.2).
fn shape(chi: f64, theta: f64) -> (f64, f64) {
    let d = 1.0 + (theta - 1.0) * chi;
    (theta * chi / d, theta / (d * d))
}

impl ShapiroInput {
    fn area(&self, x: f64) -> (f64, f64) {
        let k = (self.area_ratio - 1.0) / self.length_m;
        (self.area_in_m2 * (1.0 + k * x), self.area_in_m2 * k)
    }

    /// Static pressure from continuity, energy and the state: p = (ṁ/A)/M·√(R Tt/(γψ)).
    fn pressure(&self, u: f64, x: f64) -> f64 {
        let (a, _) = self.area(x);
        let (tt, _, mdot, _) = self.sources(x);
        let m = u.sqrt();
        (mdot / a) / m * (self.r_j_kg_k * tt / (self.gamma * t0_over_t(m, self.gamma))).sqrt()
    }

    /// Tt(x), d ln Tt/dx, ṁ(x), d ln ṁ/dx.
    fn sources(&self, x: f64) -> (f64, f64, f64, f64) {
        let chi = (x / self.length_m).clamp(0.0, 1.0);
        let (g, dg) = shape(chi, self.shape);
        let tt = self.tt_in_k * (1.0 + (self.tau - 1.0) * g);
        let dln_tt = (self.tau - 1.0) * dg / self.length_m / (1.0 + (self.tau - 1.0) * g);
        let mdot = self.mdot_in_kg_s * (1.0 + self.mass_added * g);
        let dln_m = self.mass_added * dg / self.length_m / (1.0 + self.mass_added * g);
        (tt, dln_tt, mdot, dln_m)
    }

    /// d/dx of [M², ∫p dA, ∫τ_w P dx]; `None` at or below M = 1 (Shapiro Table 8.1, y = 0, dW = dγ = 0).
    fn rhs(&self, x: f64, y: [f64; 3]) -> Option<[f64; 3]> {
        let u = y[0];
        if !(u.is_finite() && u > 1.0 + 1e-9) {
            return None;
        }
        let g = self.gamma;
        let psi = 1.0 + 0.5 * (g - 1.0) * u;
        let (a, da) = self.area(x);
        let (_, dln_tt, _, dln_m) = self.sources(x);
        let perimeter = 2.0 * (self.width_m + a / self.width_m);
        let four_cf_over_d = self.cf * perimeter / a; // 4 C_f / D with D = 4A/P
        let num = -2.0 * psi * da / a
            + (1.0 + g * u) * psi * dln_tt
            + g * u * psi * four_cf_over_d
            + 2.0 * (1.0 + g * u) * psi * dln_m;
        let du = u * num / (1.0 - u);
        let p = self.pressure(u, x);
        Some([du, p * da, self.cf * 0.5 * g * p * u * perimeter])
    }

    /// Integrates from the entry to the exit with fixed-step RK4 (deterministic).
    pub fn integrate(&self) -> ShapiroOutput {
        let n = self.steps.max(1);
        let h = self.length_m / n as f64;
        let mut y = [self.mach_in * self.mach_in, 0.0, 0.0];
        let mut x_done = 0.0;
        let mut choked = false;
        'steps: for k in 0..n {
            let x = k as f64 * h;
            let add = |y: [f64; 3], d: [f64; 3], s: f64| {
                [y[0] + s * d[0], y[1] + s * d[1], y[2] + s * d[2]]
            };
            let Some(k1) = self.rhs(x, y) else {
                choked = true;
                break 'steps;
            };
            let Some(k2) = self.rhs(x + 0.5 * h, add(y, k1, 0.5 * h)) else {
                choked = true;
                break 'steps;
            };
            let Some(k3) = self.rhs(x + 0.5 * h, add(y, k2, 0.5 * h)) else {
                choked = true;
                break 'steps;
            };
            let Some(k4) = self.rhs(x + h, add(y, k3, h)) else {
                choked = true;
                break 'steps;
            };
            let next: [f64; 3] = std::array::from_fn(|i| {
                y[i] + h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i])
            });
            if !(next[0].is_finite() && next[0] > 1.0 + 1e-9) {
                choked = true;
                break 'steps;
            }
            y = next;
            x_done = (k + 1) as f64 * h;
        }
        let (tt, _, mdot, _) = self.sources(x_done);
        let (a, _) = self.area(x_done);
        ShapiroOutput {
            choked,
            x_m: x_done,
            mach: y[0].sqrt(),
            tt_k: tt,
            mdot_kg_s: mdot,
            area_m2: a,
            p_pa: self.pressure(y[0], x_done),
            wall_pressure_force_n: y[1],
            friction_force_n: y[2],
        }
    }
}

/// Level 0: constant-area heat addition (and optionally mass addition with zero axial momentum).
///
/// With mass addition the closed form is F(M3) = F(M2)·τ·(1+f)², F = M²ψ/(1+γM²)², since ṁ
/// enters the Rayleigh function squared (Shapiro Table 8.1: its coefficient is twice the heat
/// term's); the exit uses `rayleigh::heat_addition` with that effective ratio.
/// Returns (choked, M3, p3/p2); `Err` only for arguments `rayleigh` refuses (M2 ≤ 0, τ ≤ 0).
pub fn rayleigh_exit(
    m2: f64,
    tau: f64,
    mass_ratio: f64,
    g: f64,
) -> ahv_gas::Result<(bool, f64, f64)> {
    let r = heat_addition(m2, tau * mass_ratio * mass_ratio, g)?;
    Ok((r.status == RayleighStatus::Choked, r.m2, r.p2_p1))
}

/// Thermal-choking equivalence ratio of the constant-area (Rayleigh) burner at entry Mach `m2`
/// and total temperature `tt2_k` (`scramjet.md` §4.1): ΔTt,max = (Tt*/Tt2 − 1)Tt2,
/// f_ch = c_pΔTt,max/(η_c H − c_pΔTt,max); with mass addition the root of
/// (1 + η_c f H/(c_p(1+f)Tt2))(1+f)² = Tt*/Tt2 (bisection). `None` when no fuel flow chokes it.
pub fn phi_choke(
    m2: f64,
    tt2_k: f64,
    eta_h: f64,
    cp: f64,
    f_st: f64,
    mass_addition: bool,
    g: f64,
) -> Option<f64> {
    let limit = 1.0 / tt_over_tt_star(m2, g); // Tt*/Tt2
    if !(limit.is_finite() && limit >= 1.0) {
        return Some(0.0);
    }
    let tau = |f: f64| 1.0 + eta_h * f / (cp * (1.0 + f) * tt2_k);
    if !mass_addition {
        let d = cp * (limit - 1.0) * tt2_k;
        if eta_h <= d {
            return None;
        }
        return Some(d / (eta_h - d) / f_st);
    }
    let excess = |f: f64| tau(f) * (1.0 + f).powi(2) - limit;
    let mut hi = 1.0;
    while excess(hi) < 0.0 {
        hi *= 2.0;
        if hi > 1e6 {
            return None;
        }
    }
    let mut lo = 0.0;
    for _ in 0..80 {
        let mid = 0.5 * (lo + hi);
        if excess(mid) < 0.0 {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    Some(0.5 * (lo + hi) / f_st)
}
