//! Flight corridor (paper §5.2, Eqs. 44–50) on a V × H grid (dynamics.md §6).
//!
//! A point is inside iff the trim exists and: each elevon within its limits (Eqs. 44–45), δT
//! within its limits (Eq. 46), α within its limits (Eq. 47), V_min ≤ V ≤ V_max with
//! V = Ma·a(H) over the model's Mach range (Eq. 48), q ≤ q_max (Eq. 49), dQ ≤ dQ_max (Eq. 50).
//! With an engine model ([`EngineOperability`], e.g. the scramjet of the vehicle the model was
//! fitted from; `ahv corridor --engine`), Eq. 48's V_min / V_max are also the engine's: the
//! `speed` constraint then holds only where the engine runs at the trimmed state (started, not
//! choked, ignited, inside its model's range), and [`CorridorCell::engine_operable`] says so.
//! The q and heating limits need no trim: they are altitude floors
//! (ρ_q = 2 q_max/V², ρ_Q from the heating model, H by bisection on US76), drawn as lines.
//!
//! Grids run column by column (one speed per task, rayon when the feature is on) with
//! continuation along altitude (each trim starts from the cell below); the output order is the
//! grid order (speed outermost) and identical for any thread count.

use crate::eom::Vehicle6Dof;
use crate::error::Result;
use crate::model::ForceModel;
use crate::trim::{TrimAxes, TrimOptions, TrimResult, TrimStatus, trim};

/// Options of the corridor.
#[derive(Clone, Debug, PartialEq)]
pub struct CorridorOptions {
    /// Trim options (the limits are those of Eqs. 44–47).
    pub trim: TrimOptions,
    /// Eq. 49 maximum dynamic pressure \[Pa\] (default 9e4).
    pub q_max_pa: f64,
    /// Eq. 50 maximum heating [W/m²] (default 7.9e5).
    pub heating_max_w_m2: f64,
}

impl Default for CorridorOptions {
    fn default() -> Self {
        Self {
            trim: TrimOptions {
                axes: TrimAxes::Longitudinal,
                ..TrimOptions::default()
            },
            q_max_pa: 9e4,
            heating_max_w_m2: 7.9e5,
        }
    }
}

/// Whether the propulsion runs at a trimmed flight state: the engine-side V_min / V_max of
/// Eq. 48. Implemented by the CLI for the scramjet model (`ahv_scramjet::Engine::is_operable`);
/// the dynamics crate does not depend on the engine model.
pub trait EngineOperability: Sync {
    /// `true` when the engine runs at Mach `mach`, angle of attack `alpha_rad`, geometric
    /// altitude `altitude_m` and equivalence ratio `phi` (wings level, no sideslip).
    fn operable(&self, mach: f64, alpha_rad: f64, altitude_m: f64, phi: f64) -> bool;
}

/// Names of the constraints, in the order of [`CorridorCell::holds`].
pub const CONSTRAINTS: [&str; 7] = [
    "equilibrium",
    "elevator",
    "throttle",
    "alpha",
    "speed",
    "dynamic_pressure",
    "heating",
];

/// One grid point.
#[derive(Clone, Debug, PartialEq)]
pub struct CorridorCell {
    /// Speed [m/s].
    pub speed_m_s: f64,
    /// Altitude \[m\].
    pub altitude_m: f64,
    /// The trim.
    pub trim: TrimResult,
    /// Whether each constraint of [`CONSTRAINTS`] holds (`None` where it cannot be told: the
    /// control and α limits without an equilibrium).
    pub holds: [Option<bool>; 7],
    /// Inside the corridor.
    pub inside: bool,
    /// Whether the engine runs at the trim (`None` without an engine model or without a trim);
    /// part of the `speed` constraint.
    pub engine_operable: Option<bool>,
}

impl CorridorCell {
    /// Names of the violated constraints (and of those that cannot be told).
    pub fn violated(&self) -> Vec<&'static str> {
        CONSTRAINTS
            .iter()
            .zip(self.holds.iter())
            .filter(|(_, h)| **h != Some(true))
            .map(|(n, _)| *n)
            .collect()
    }
}

/// One grid point as the wheel returns it (`rows` of `ahv.corridor`; the CLI writes the same
/// cells to its CSV): the [`TrimReport`](crate::trim::TrimReport) keys plus `inside`,
/// `violated` and `engine_operable`.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct CorridorRow {
    /// The trim at the point.
    #[serde(flatten)]
    pub trim: crate::trim::TrimReport,
    /// Inside the corridor.
    pub inside: bool,
    /// As [`CorridorCell::violated`].
    pub violated: Vec<&'static str>,
    /// As [`CorridorCell::engine_operable`].
    pub engine_operable: Option<bool>,
}

/// One checked point (`checks` of [`CorridorSummary`]).
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct CorridorCheck {
    /// Speed [m/s].
    pub speed_m_s: f64,
    /// Geometric altitude \[km\].
    pub altitude_km: f64,
    /// Inside the corridor.
    pub inside: bool,
    /// As [`CorridorCell::violated`].
    pub violated: Vec<&'static str>,
    /// The trim status at the point (the contract's word).
    pub status: crate::trim::TrimStatus,
}

/// The summary of a corridor that `ahv corridor --json` prints and `ahv.corridor` returns:
/// `cells` (grid points), `inside` (how many lie inside), `constraints` (the names of
/// [`CONSTRAINTS`]) and `checks`. The grid itself goes to the CLI's CSV, and to the wheel's
/// `rows` ([`CorridorRow`]).
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct CorridorSummary {
    /// Number of grid points.
    pub cells: usize,
    /// Number of grid points inside the corridor.
    pub inside: usize,
    /// Names of the constraints, in the order of [`CorridorCell::holds`].
    pub constraints: [&'static str; 7],
    /// The checked points.
    pub checks: Vec<CorridorCheck>,
    /// Where points the corridor holds inside lie outside the model's validity (per
    /// quantity: how many, over which values; then each checked point's own), so that the
    /// corridor is not read as the model's where the model extrapolates. Mach outside its
    /// range is not listed: it is Eq. 48's constraint, and such points are outside.
    pub warnings: Vec<String>,
}

impl CorridorSummary {
    /// The summary of the grid `cells` and the checked points `checks`.
    pub fn new(cells: &[CorridorCell], checks: &[CorridorCell]) -> Self {
        Self {
            cells: cells.len(),
            inside: cells.iter().filter(|c| c.inside).count(),
            constraints: CONSTRAINTS,
            checks: checks.iter().map(CorridorCell::check).collect(),
            warnings: corridor_warnings(cells, checks),
        }
    }
}

/// The `warnings` of [`CorridorSummary`].
fn corridor_warnings(cells: &[CorridorCell], checks: &[CorridorCell]) -> Vec<String> {
    use crate::model::{OutsideValidity, short};
    let inside: Vec<&CorridorCell> = cells.iter().filter(|c| c.inside).collect();
    // Per quantity (first-seen order): count, value span and range.
    let mut per: Vec<(&'static str, usize, f64, f64, crate::model::Interval)> = Vec::new();
    for c in &inside {
        for w in c
            .trim
            .outside_validity
            .iter()
            .filter(|w| w.quantity != "mach")
        {
            match per.iter_mut().find(|p| p.0 == w.quantity) {
                Some(p) => {
                    p.1 += 1;
                    p.2 = p.2.min(w.value);
                    p.3 = p.3.max(w.value);
                }
                None => per.push((w.quantity, 1, w.value, w.value, w.range)),
            }
        }
    }
    let mut out: Vec<String> = per
        .into_iter()
        .map(|(q, n, lo, hi, r)| {
            format!(
                "{n} of the {} points inside the corridor have {q} outside the model's validity \
                 {} to {} ({} to {}): the model extrapolates there",
                inside.len(),
                short(r.min),
                short(r.max),
                short(lo),
                short(hi)
            )
        })
        .collect();
    for c in checks {
        let ws: Vec<&OutsideValidity> = c
            .trim
            .outside_validity
            .iter()
            .filter(|w| w.quantity != "mach")
            .collect();
        for w in ws {
            out.push(format!(
                "check point {} m/s, {} km: {w}",
                short(c.speed_m_s),
                short(c.altitude_m / 1000.0)
            ));
        }
    }
    out
}

impl CorridorCell {
    /// This point as a grid row ([`CorridorRow`]).
    pub fn row(&self) -> CorridorRow {
        CorridorRow {
            trim: self.trim.report(),
            inside: self.inside,
            violated: self.violated(),
            engine_operable: self.engine_operable,
        }
    }

    /// This point as a checked point ([`CorridorCheck`]).
    pub fn check(&self) -> CorridorCheck {
        CorridorCheck {
            speed_m_s: self.speed_m_s,
            altitude_km: self.altitude_m / 1000.0,
            inside: self.inside,
            violated: self.violated(),
            status: self.trim.status,
        }
    }
}

/// Evaluates one point (used by the grid and by `--check`).
///
/// # Errors
/// As [`trim`] (bad speed or altitude).
pub fn corridor_point<M: ForceModel + ?Sized>(
    veh: &Vehicle6Dof,
    model: &M,
    speed_m_s: f64,
    altitude_m: f64,
    opts: &CorridorOptions,
) -> Result<CorridorCell> {
    corridor_point_with(veh, model, speed_m_s, altitude_m, opts, None)
}

/// [`corridor_point`] with the engine's operability in Eq. 48 (see the module docs).
///
/// # Errors
/// As [`trim`] (bad speed or altitude).
pub fn corridor_point_with<M: ForceModel + ?Sized>(
    veh: &Vehicle6Dof,
    model: &M,
    speed_m_s: f64,
    altitude_m: f64,
    opts: &CorridorOptions,
    engine: Option<&dyn EngineOperability>,
) -> Result<CorridorCell> {
    let t = trim(veh, model, speed_m_s, altitude_m, &opts.trim)?;
    Ok(classify(model, t, opts, engine))
}

fn classify<M: ForceModel + ?Sized>(
    model: &M,
    t: TrimResult,
    opts: &CorridorOptions,
    engine: Option<&dyn EngineOperability>,
) -> CorridorCell {
    let lim = &opts.trim.limits;
    let mach_range = model.validity().mach;
    let has_root = t.root.is_some();
    let (elev, thr, alpha) = match t.root {
        Some(r) => (
            Some(
                lim.de_rad.contains(r.de_rad + r.da_rad)
                    && lim.de_rad.contains(r.de_rad - r.da_rad),
            ),
            Some(lim.phi.contains(r.phi)),
            Some(lim.alpha_rad.contains(r.alpha_rad)),
        ),
        None => (None, None, None),
    };
    let engine_operable = match (engine, t.root) {
        (Some(e), Some(r)) => Some(e.operable(t.mach, r.alpha_rad, t.altitude_m, r.phi)),
        _ => None,
    };
    let holds = [
        Some(has_root),
        elev,
        thr,
        alpha,
        Some(mach_range.contains(t.mach) && engine_operable != Some(false)),
        Some(t.dynamic_pressure_pa <= opts.q_max_pa),
        Some(t.heating_w_m2 <= opts.heating_max_w_m2),
    ];
    let inside = holds.iter().all(|h| *h == Some(true)) && t.status == TrimStatus::Trimmed;
    CorridorCell {
        speed_m_s: t.speed_m_s,
        altitude_m: t.altitude_m,
        trim: t,
        holds,
        inside,
        engine_operable,
    }
}

fn column<M: ForceModel + ?Sized>(
    veh: &Vehicle6Dof,
    model: &M,
    v: f64,
    altitudes_m: &[f64],
    opts: &CorridorOptions,
    engine: Option<&dyn EngineOperability>,
) -> Result<Vec<CorridorCell>> {
    let mut out = Vec::with_capacity(altitudes_m.len());
    let mut guess = None;
    for &h in altitudes_m {
        let o = CorridorOptions {
            trim: TrimOptions {
                initial_guess: guess,
                ..opts.trim.clone()
            },
            ..opts.clone()
        };
        let t = trim(veh, model, v, h, &o.trim)?;
        guess = t.root.map(|r| (r.alpha_rad, r.de_rad, r.phi)).or(guess);
        out.push(classify(model, t, opts, engine));
    }
    Ok(out)
}

/// The corridor on the grid `speeds_m_s × altitudes_m` (speed outermost).
///
/// # Errors
/// As [`trim`] (bad speed or altitude).
pub fn corridor<M: ForceModel + ?Sized>(
    veh: &Vehicle6Dof,
    model: &M,
    speeds_m_s: &[f64],
    altitudes_m: &[f64],
    opts: &CorridorOptions,
) -> Result<Vec<CorridorCell>> {
    corridor_with(veh, model, speeds_m_s, altitudes_m, opts, None)
}

/// [`corridor`] with the engine's operability in Eq. 48 (see the module docs).
///
/// # Errors
/// As [`trim`] (bad speed or altitude).
pub fn corridor_with<M: ForceModel + ?Sized>(
    veh: &Vehicle6Dof,
    model: &M,
    speeds_m_s: &[f64],
    altitudes_m: &[f64],
    opts: &CorridorOptions,
    engine: Option<&dyn EngineOperability>,
) -> Result<Vec<CorridorCell>> {
    corridor_with_progress(veh, model, speeds_m_s, altitudes_m, opts, engine, &|_| {})
}

/// [`corridor_with`], calling `progress(1)` as each speed's column of altitudes finishes (the
/// front ends' progress bars; the cells are the same).
///
/// # Errors
/// Those of [`corridor_with`].
pub fn corridor_with_progress<M: ForceModel + ?Sized>(
    veh: &Vehicle6Dof,
    model: &M,
    speeds_m_s: &[f64],
    altitudes_m: &[f64],
    opts: &CorridorOptions,
    engine: Option<&dyn EngineOperability>,
    progress: &(dyn Fn(usize) + Sync),
) -> Result<Vec<CorridorCell>> {
    let col = |v: f64| {
        let c = column(veh, model, v, altitudes_m, opts, engine);
        progress(1);
        c
    };
    #[cfg(feature = "rayon")]
    let cols: Vec<Result<Vec<CorridorCell>>> = {
        use rayon::prelude::*;
        speeds_m_s.par_iter().map(|&v| col(v)).collect()
    };
    #[cfg(not(feature = "rayon"))]
    let cols: Vec<Result<Vec<CorridorCell>>> = speeds_m_s.iter().map(|&v| col(v)).collect();
    let mut out = Vec::with_capacity(speeds_m_s.len() * altitudes_m.len());
    for c in cols {
        out.extend(c?);
    }
    Ok(out)
}

/// A boundary line of the corridor figure: one per constraint.
#[derive(Clone, Debug, PartialEq)]
pub struct Boundary {
    /// Constraint name ([`CONSTRAINTS`], or `speed_min` / `speed_max`).
    pub name: String,
    /// Points (speed m/s, altitude m).
    pub points: Vec<(f64, f64)>,
}

/// Boundary lines: analytic for speed (V = Ma·a(H)), q and heating (altitude floors), from the
/// grid for the trim constraints (per speed, the midpoint between the last altitude where the
/// constraint holds and the first where it fails, scanning upward).
pub fn boundaries<M: ForceModel + ?Sized>(
    veh: &Vehicle6Dof,
    model: &M,
    cells: &[CorridorCell],
    speeds_m_s: &[f64],
    altitudes_m: &[f64],
    opts: &CorridorOptions,
) -> Vec<Boundary> {
    let env = veh.environment;
    let mut out = Vec::new();
    let nh = altitudes_m.len();
    for (ci, name) in CONSTRAINTS.iter().enumerate().take(4) {
        let mut pts = Vec::new();
        for (iv, &v) in speeds_m_s.iter().enumerate() {
            let col = &cells[iv * nh..(iv + 1) * nh];
            for k in 1..nh {
                let (a, b) = (col[k - 1].holds[ci], col[k].holds[ci]);
                if a != b && (a == Some(true) || b == Some(true)) {
                    pts.push((v, 0.5 * (col[k - 1].altitude_m + col[k].altitude_m)));
                    break;
                }
            }
        }
        out.push(Boundary {
            name: name.to_string(),
            points: pts,
        });
    }
    // The engine's operability limits (where an engine model was given): a speed limit, so
    // scanned along speed at each altitude; every change of state is a point.
    if cells.iter().any(|c| c.engine_operable.is_some()) {
        let mut pts = Vec::new();
        for (k, &h) in altitudes_m.iter().enumerate() {
            for iv in 1..speeds_m_s.len() {
                let (a, b) = (
                    cells[(iv - 1) * nh + k].engine_operable,
                    cells[iv * nh + k].engine_operable,
                );
                if a.is_some() && b.is_some() && a != b {
                    pts.push((0.5 * (speeds_m_s[iv - 1] + speeds_m_s[iv]), h));
                }
            }
        }
        out.push(Boundary {
            name: "engine".into(),
            points: pts,
        });
    }
    let mach = model.validity().mach;
    let (h_lo, h_hi) = altitudes_m
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), &x| {
            (l.min(x), h.max(x))
        });
    let n = 50;
    for (name, ma) in [("speed_min", mach.min), ("speed_max", mach.max)] {
        let pts = (0..=n)
            .filter_map(|k| {
                let h = h_lo + (h_hi - h_lo) * k as f64 / n as f64;
                env.atmosphere_at(h)
                    .ok()
                    .map(|a| (ma * a.speed_of_sound_m_s, h))
            })
            .collect();
        out.push(Boundary {
            name: name.into(),
            points: pts,
        });
    }
    let (v_lo, v_hi) = speeds_m_s
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), &x| {
            (l.min(x), h.max(x))
        });
    let floor = |rho_of_v: &dyn Fn(f64) -> f64| -> Vec<(f64, f64)> {
        (0..=n)
            .filter_map(|k| {
                let v = v_lo + (v_hi - v_lo) * k as f64 / n as f64;
                env.altitude_from_density(rho_of_v(v)).map(|h| (v, h))
            })
            .collect()
    };
    out.push(Boundary {
        name: "dynamic_pressure".into(),
        points: floor(&|v| 2.0 * opts.q_max_pa / (v * v)),
    });
    let heat = veh.heating;
    out.push(Boundary {
        name: "heating".into(),
        points: floor(&|v| heat.density_for_rate(opts.heating_max_w_m2, v)),
    });
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::cases::PaperEquations;
    use crate::eom::VehicleOptions;

    fn veh(m: &PaperEquations) -> Vehicle6Dof {
        Vehicle6Dof::from_model(m, &VehicleOptions::default()).unwrap()
    }

    #[test]
    fn table6_points_by_reading() {
        // Reading B: P1, P2 inside; P3 outside (no equilibrium). K_De −0.0063557: all inside.
        let o = CorridorOptions::default();
        let m = PaperEquations::default();
        let v = veh(&m);
        assert!(corridor_point(&v, &m, 1788.2, 24_400.0, &o).unwrap().inside);
        assert!(corridor_point(&v, &m, 1812.7, 24_400.0, &o).unwrap().inside);
        let p3 = corridor_point(&v, &m, 1963.8, 30_500.0, &o).unwrap();
        assert!(!p3.inside);
        assert_eq!(
            p3.violated(),
            vec!["equilibrium", "elevator", "throttle", "alpha"]
        );
        let m2 = PaperEquations::reading_b_negative_kde();
        for (s, h) in [(1788.2, 24_400.0), (1812.7, 24_400.0), (1963.8, 30_500.0)] {
            assert!(
                corridor_point(&veh(&m2), &m2, s, h, &o).unwrap().inside,
                "{s} {h}"
            );
        }
    }

    #[test]
    fn ceiling_and_q_floor_match_reference_bands() {
        // paper-model.md §6 bands at 1800 m/s: q floor 22.94 km, ceiling (B) 25.75 km on a 0.25 km grid.
        let m = PaperEquations::default();
        let v = veh(&m);
        let alts: Vec<f64> = (0..=24).map(|k| 21_000.0 + 250.0 * k as f64).collect();
        let cells = corridor(&v, &m, &[1800.0], &alts, &CorridorOptions::default()).unwrap();
        let inside: Vec<f64> = cells
            .iter()
            .filter(|c| c.inside)
            .map(|c| c.altitude_m)
            .collect();
        assert_eq!(*inside.last().unwrap(), 25_750.0);
        // First inside cell is the first grid altitude above the 22.94 km q floor.
        assert_eq!(inside[0], 23_000.0);
        let b = boundaries(
            &v,
            &m,
            &cells,
            &[1800.0],
            &alts,
            &CorridorOptions::default(),
        );
        let q = b.iter().find(|b| b.name == "dynamic_pressure").unwrap();
        assert!((q.points[0].1 / 1000.0 - 22.94).abs() < 0.01);
        let eq = b.iter().find(|b| b.name == "equilibrium").unwrap();
        assert_eq!(eq.points.len(), 1);
        assert!(eq.points[0].1 > 25_750.0 && eq.points[0].1 < 26_000.0);
    }

    #[cfg(feature = "rayon")]
    #[test]
    fn engine_operability_enters_the_speed_constraint() {
        // An engine that runs only below Mach 6: the trimmed cells above fail `speed` (and only
        // where the engine says so); the boundary line lies between.
        struct Toy;
        impl EngineOperability for Toy {
            fn operable(&self, mach: f64, _alpha_rad: f64, _altitude_m: f64, _phi: f64) -> bool {
                mach < 6.0
            }
        }
        let m = PaperEquations::default();
        let v = veh(&m);
        let speeds = [1700.0, 1750.0, 1800.0, 1850.0, 1900.0];
        let alts = [24_000.0, 24_500.0];
        let o = CorridorOptions::default();
        let plain = corridor(&v, &m, &speeds, &alts, &o).unwrap();
        let with = corridor_with(&v, &m, &speeds, &alts, &o, Some(&Toy)).unwrap();
        let mut changed = 0;
        for (a, b) in plain.iter().zip(&with) {
            assert_eq!(a.trim, b.trim);
            assert_eq!(a.engine_operable, None);
            assert!(b.trim.root.is_some(), "every cell trims here");
            let runs = b.trim.mach < 6.0;
            assert_eq!(b.engine_operable, Some(runs));
            assert_eq!(b.holds[4], Some(a.holds[4] == Some(true) && runs));
            changed += usize::from(a.holds[4] != b.holds[4]);
        }
        assert!(changed > 0, "the toy engine should fail `speed` somewhere");
        let lines = boundaries(&v, &m, &with, &speeds, &alts, &o);
        let eng = lines.iter().find(|b| b.name == "engine").unwrap();
        assert!(!eng.points.is_empty());
        assert!(
            boundaries(&v, &m, &plain, &speeds, &alts, &o)
                .iter()
                .all(|b| b.name != "engine")
        );
    }

    #[test]
    fn grid_order_and_determinism() {
        let m = PaperEquations::default();
        let v = veh(&m);
        let speeds = [1600.0, 1800.0, 2000.0];
        let alts = [23_000.0, 24_000.0, 25_000.0];
        let a = corridor(&v, &m, &speeds, &alts, &CorridorOptions::default()).unwrap();
        assert_eq!(a.len(), 9);
        assert_eq!((a[1].speed_m_s, a[1].altitude_m), (1600.0, 24_000.0));
        assert_eq!((a[3].speed_m_s, a[3].altitude_m), (1800.0, 23_000.0));
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(1)
            .build()
            .unwrap();
        let b =
            pool.install(|| corridor(&v, &m, &speeds, &alts, &CorridorOptions::default()).unwrap());
        for (x, y) in a.iter().zip(b.iter()) {
            let bits = |c: &CorridorCell| {
                c.trim
                    .root
                    .map(|r| (r.alpha_rad.to_bits(), r.de_rad.to_bits(), r.phi.to_bits()))
            };
            assert_eq!(bits(x), bits(y));
            assert_eq!(x.holds, y.holds);
        }
        // The points inside at 23-24 km lie below Table 3's 25-35 km: the summary counts them
        // (Mach is not listed: Eq. 48 already bounds it) and names the check point's own.
        let low: Vec<f64> = a
            .iter()
            .filter(|c| c.inside && c.altitude_m < 25_000.0)
            .map(|c| c.altitude_m / 1000.0)
            .collect();
        let inside_low = low.len();
        assert!(inside_low > 0);
        let (lo, hi) = low
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), &x| {
                (l.min(x), h.max(x))
            });
        let check = corridor_point(&v, &m, 1800.0, 24_000.0, &CorridorOptions::default()).unwrap();
        let s = CorridorSummary::new(&a, std::slice::from_ref(&check));
        let inside = a.iter().filter(|c| c.inside).count();
        assert_eq!(
            s.warnings[0],
            format!(
                "{inside_low} of the {inside} points inside the corridor have altitude_km outside \
                 the model's validity 25 to 35 ({lo} to {hi}): the model extrapolates there"
            )
        );
        assert!(s.warnings.iter().all(|w| !w.contains("mach =")));
        assert!(
            s.warnings
                .last()
                .unwrap()
                .starts_with("check point 1800 m/s, 24 km: altitude_km = 24 outside")
        );
    }
}
