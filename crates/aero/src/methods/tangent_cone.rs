//! Tangent cone (gasdynamics-and-panels.md §2.4): `tangent-cone`, the HABP "improved tangent
//! cone" (slender body / blend / Hammitt–Murthy); `tangent-cone-exact`, the Taylor–Maccoll table
//! ([`ahv_gas::cone::ConeTable`]); `tangent-cone-empirical` (HABP Mark III) and
//! `tangent-cone-edwards` (NASA TP-1539).

use super::table::{SinTable, segments};
use super::{FreeStream, MachConstants, PanelCp, PanelLaw};
use ahv_gas::cone::{ConeTable, SlenderCone, slender_cone_cp};
use ahv_gas::oblique_shock::ShockStatus;
use std::f64::consts::FRAC_PI_2;
use std::sync::OnceLock;

/// The per-Mach constants and tables of the tangent-cone methods.
#[derive(Clone, Debug)]
pub(super) struct Tables {
    s_habp_detach: f64,
    habp_blend: HabpBlend,
    slender: SlenderCone,
    habp: SinTable,
    /// The Taylor–Maccoll table of `tangent-cone-exact`, built on first use.
    pub(super) cone: OnceLock<Option<ConeTable>>,
}

impl Tables {
    pub(super) fn new(f: &FreeStream) -> Self {
        let (mach, g) = (f.mach, f.gamma);
        let s_habp_detach = habp_detach_sin(mach, g);
        let habp_blend = HabpBlend::new(mach, g);
        let asin = f64::asin;
        // HABP cone: only the Hammitt–Murthy regime (S ≥ S_f) up to its detachment is tabulated;
        // the slender-body and blend regimes are algebra per panel.
        let sf_lo = (habp_blend.sf / mach).min(1.0);
        let habp_hi = s_habp_detach.min(1.0);
        let habp = if habp_hi > sf_lo {
            let split = sf_lo + 0.9 * (habp_hi - sf_lo);
            SinTable::build(&segments(sf_lo, habp_hi, &[split], Some(habp_hi)), |s| {
                hammitt_murthy(mach, asin(s), g).0
            })
        } else {
            SinTable { segs: Vec::new() }
        };
        Self {
            s_habp_detach,
            habp_blend,
            slender: SlenderCone::new(mach, g),
            habp,
            cone: OnceLock::new(),
        }
    }
}

/// `tangent-cone`: the HABP improved form.
#[derive(Clone, Copy, Debug)]
pub(super) struct Habp;

impl PanelLaw for Habp {
    #[inline(always)]
    fn cp_sin(&self, s: f64, k: &MachConstants) -> PanelCp {
        let (m, g) = (k.free.mach, k.free.gamma);
        let t = &k.tangent_cone;
        let b = &t.habp_blend;
        let big_s = m * s;
        if big_s <= b.s0 {
            PanelCp::ok(t.slender.cp(s / (1.0 - s * s).sqrt()))
        } else if big_s < b.sf {
            if b.detached_at_sf {
                PanelCp::fell_back(b.cp_f)
            } else {
                let x = big_s - b.s0;
                PanelCp::ok(b.cp0 + x * (b.g0 + b.ab * x))
            }
        } else if s <= t.s_habp_detach && !t.habp.segs.is_empty() {
            PanelCp::ok(t.habp.eval(s))
        } else {
            let (cp, det) = hammitt_murthy(m, s.asin(), g);
            PanelCp { cp, fallback: det }
        }
    }

    fn cp_direct(&self, d: f64, k: &MachConstants) -> Option<PanelCp> {
        (d > 0.0).then(|| {
            let (cp, detached) = habp_cone(k.free.mach, d, k.free.gamma);
            PanelCp {
                cp,
                fallback: detached,
            }
        })
    }
}

/// `tangent-cone-exact`: Taylor–Maccoll; detached → modified Newtonian.
#[derive(Clone, Copy, Debug)]
pub(super) struct Exact;

impl PanelLaw for Exact {
    #[inline(always)]
    fn cp_sin(&self, s: f64, k: &MachConstants) -> PanelCp {
        match k.cone_table().and_then(|t| t.cp_sin(s)) {
            Some(cp) => PanelCp::ok(cp),
            None => PanelCp::fell_back(k.free.newtonian(s)),
        }
    }

    fn cp_direct(&self, d: f64, k: &MachConstants) -> Option<PanelCp> {
        (d > 0.0).then(|| {
            match ahv_gas::cone::taylor_maccoll(k.free.mach, d.min(FRAC_PI_2 - 1e-12), k.free.gamma)
            {
                Ok(f) if f.status == ShockStatus::Attached => PanelCp::ok(f.cp),
                _ => PanelCp::fell_back(k.free.newtonian(d.sin())),
            }
        })
    }
}

/// `tangent-cone-empirical`: HABP Mark III, M_n = 1.090909 M sin δ + e^{−0.5454545 M sin δ}.
#[derive(Clone, Copy, Debug)]
pub(super) struct Empirical;

impl PanelLaw for Empirical {
    #[inline(always)]
    fn cp_sin(&self, s: f64, k: &MachConstants) -> PanelCp {
        let m = k.free.mach;
        let mn = 1.090909 * m * s + (-0.5454545 * m * s).exp();
        PanelCp::ok(48.0 * mn * mn * s * s / (23.0 * mn * mn - 5.0))
    }
}

/// `tangent-cone-edwards`: M_ns = (0.87M − 0.544) sin δ + 0.53 (NASA TP-1539).
#[derive(Clone, Copy, Debug)]
pub(super) struct Edwards;

impl PanelLaw for Edwards {
    #[inline(always)]
    fn cp_sin(&self, s: f64, k: &MachConstants) -> PanelCp {
        let m = k.free.mach;
        let mn = (0.87 * m - 0.544) * s + 0.53;
        PanelCp::ok(48.0 * mn * mn * s * s / (23.0 * mn * mn - 5.0))
    }
}

/// HABP regime limits (S_0, S_f) in S = M sin δ.
fn habp_limits(m: f64) -> (f64, f64) {
    let sf = if m >= 10.0 {
        1.40
    } else if m > 1.5 {
        1.40 - 1.075 * (-0.8 * (m - 1.5)).exp()
    } else {
        0.325
    };
    let s0 = if m > 3.0 { 0.3 } else { 0.2 };
    (s0, sf)
}

/// The Hammitt–Murthy h_x of the HABP cone at δ.
fn hm_hx(m: f64, d: f64, g: f64) -> f64 {
    let s2 = d.sin().powi(2);
    let h1 = 2.0 - (g + 5.0) * s2;
    let h2 = (g - 1.0) * s2 + 2.0 / (m * m);
    h1 * h2 / (2.0 * d).sin().powi(2)
}

/// sin δ where the Hammitt–Murthy solution detaches (h_x = −1), or 1 + something if never in
/// the Hammitt–Murthy regime's range. Found by bisection on δ ∈ [asin(S_f/M), π/2).
fn habp_detach_sin(m: f64, g: f64) -> f64 {
    let (_, sf) = habp_limits(m);
    let mut lo = (sf / m).min(1.0).asin();
    let mut hi = FRAC_PI_2 - 1e-9;
    if hm_hx(m, lo, g) <= -1.0 {
        return lo.sin();
    }
    if hm_hx(m, hi, g) > -1.0 {
        return 1.0;
    }
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if hm_hx(m, mid, g) > -1.0 {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    lo.sin()
}

/// Hammitt–Murthy cone Cp at δ (HABP CONE routine): `(cp, detached)`.
fn hammitt_murthy(m: f64, d: f64, g: f64) -> (f64, bool) {
    let (sd, _) = d.sin_cos();
    let s2 = sd * sd;
    let m2 = m * m;
    let h1 = 2.0 - (g + 5.0) * s2;
    let h2 = (g - 1.0) * s2 + 2.0 / m2;
    let sin2d = (2.0 * d).sin();
    let hx = h1 * h2 / (sin2d * sin2d);
    let (ds, detached) = if hx <= -1.0 {
        let kk = 2.0 * (g + 1.0) * m * sd / (g + 3.0);
        (((kk + (-kk).exp()) / m).min(1.0).asin(), true)
    } else if h1.abs() > 1e-3 {
        (d - sin2d * (1.0 - (1.0 + hx).sqrt()) / h1, false)
    } else {
        (
            d + 0.5 * h2 * (1.0 - 0.25 * hx * (1.0 - 0.5 * hx)) / sin2d,
            false,
        )
    };
    let mns2 = m2 * ds.sin().powi(2);
    let hs = 2.0 * (ds - d).powi(2);
    let mc2 = (m2 - mns2) * (1.0 + hs) / (1.0 + 0.5 * (g - 1.0) * (mns2 * (1.0 + hs) - hs * m2));
    let eps = (g - 1.0) / (g + 1.0);
    let pis = 2.0 * g / (g + 1.0) * mns2 - eps;
    let tinf_ts = (pis + eps) / ((1.0 + eps * pis) * pis);
    let tc_tinf = (2.0 + (g - 1.0) * m2) / (2.0 + (g - 1.0) * mc2);
    let pc = pis * (tc_tinf * tinf_ts).powf(g / (g - 1.0));
    (2.0 * (pc - 1.0) / (g * m2), detached)
}

/// Per-Mach constants of the HABP cone's blend between slender-body theory at S_0 and
/// Hammitt–Murthy at S_f (S = M sin δ).
#[derive(Clone, Copy, Debug)]
struct HabpBlend {
    s0: f64,
    sf: f64,
    cp0: f64,
    g0: f64,
    ab: f64,
    cp_f: f64,
    detached_at_sf: bool,
}

impl HabpBlend {
    fn new(m: f64, g: f64) -> Self {
        let (s0, sf) = habp_limits(m);
        let m2 = m * m;
        let b2 = m2 - 1.0;
        let bb = b2.sqrt();
        let d0 = (s0 / m).asin();
        let t0 = d0.tan();
        let phi0 = std::f64::consts::LN_2 - (bb * t0).ln();
        let am = 3.25 * m2 + 0.5 + (g + 1.0) * m2 * m2 / b2;
        let b5 = 5.0 * m2 - 1.0;
        let g0 = t0
            * (4.0 * (phi0 - 1.0)
                + t0 * t0
                    * (6.0 * phi0 * (2.0 * phi0 - 1.0) * b2 - b5 * (4.0 * phi0 - 1.0) + 4.0 * am))
            / (m * d0.cos().powi(3));
        let df = (sf / m).min(1.0).asin();
        let (cp_f, detached_at_sf) = hammitt_murthy(m, df, g);
        let cp0 = slender_cone_cp(m, t0, g);
        let dsf = sf - s0;
        let ab = (cp_f - cp0 - g0 * dsf) / (dsf * dsf);
        Self {
            s0,
            sf,
            cp0,
            g0,
            ab,
            cp_f,
            detached_at_sf,
        }
    }
}

/// HABP "improved tangent-cone" Cp at δ > 0 (nasa/cfdtools `hyper_aero.source.f`, CONE):
/// `(cp, detached)` where `detached` marks the Hammitt–Murthy detached-shock branch.
pub fn habp_cone(m: f64, d: f64, g: f64) -> (f64, bool) {
    let (s0, sf) = habp_limits(m);
    let big_s = m * d.sin();
    if big_s >= sf {
        return hammitt_murthy(m, d, g);
    }
    if big_s <= s0 {
        return (slender_cone_cp(m, d.tan(), g), false);
    }
    let b = HabpBlend::new(m, g);
    if b.detached_at_sf {
        return (b.cp_f, true);
    }
    let x = big_s - b.s0;
    (b.cp0 + x * (b.g0 + b.ab * x), false)
}
