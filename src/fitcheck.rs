//! Fits that can be checked: the structure search on two databases, an off-grid validation set
//! computed by the same aerodynamic and engine code, and the control effect of the fit error
//! (trim, short-period pole and corridor area at the Table 6 points against the table model of
//! the same databases). `ahv fit --search`, `ahv fit --report` and `ahv reproduce` call these.
//!
//! - [`mass_flow_scale`]: the expression ∝ ρ∞(H) V∞ that multiplies the fuel-flow library
//!   (`ahv_fit::search`): `mach*exp(c₀ + c₁ h + … + c₄ h⁴)`, h = H − H₀ in km, a least-squares
//!   fit of ln(ρ a) of US76 (ahv-gas) on 1/8 km steps over the altitude range; its error is
//!   printed in the crate test (below 2e-3 relative over 20–36 km; 1.7e-3 at worst, at US76's
//!   lapse-rate change at 32 km).
//! - [`validation_set`]: seeded (ChaCha8) uniform random points inside the grids' boxes, each
//!   computed as a one-point database (the same functions as the sweeps), so the validation RE
//!   measures the model between the grid nodes where a simulation flies.
//! - [`control_summary`]: per Table 6 point, trim (α, δe, δT), the short-period pole and the
//!   corridor area of a model next to the reference (the table model).

use crate::pipeline::{
    AeroDatabase, AeroGrid, EngineDatabase, EngineGrid, Error, FlightModel, FlightPoint, Pipeline,
    Result, Step,
};
use ahv_dynamics::corridor::CorridorOptions;
use ahv_fit::fitset::Table;
use ahv_fit::search::{SearchAll, SearchOptions, search_all};
use ahv_fit::validate::CoefficientValidation;
use ahv_fit::{Design, FitOptions, VehicleData, least_squares};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use std::collections::BTreeMap;

/// `mach*exp(poly(altitude_km))` ∝ ρ∞ V∞ of US76 over `[lo_km, hi_km]` (see the module docs).
///
/// # Errors
/// An altitude outside US76's 0–86 km.
pub fn mass_flow_scale(lo_km: f64, hi_km: f64) -> Result<String> {
    let w = Error::wrap(Step::Fit);
    let (lo, hi) = (
        lo_km.min(hi_km),
        lo_km.max(hi_km).max(lo_km.min(hi_km) + 1.0),
    );
    let h0 = (0.5 * (lo + hi)).round();
    let n = ((hi - lo) * 8.0).ceil() as usize + 1;
    let mut data = Vec::with_capacity(n * 5);
    let mut y = Vec::with_capacity(n);
    for i in 0..n {
        let h = lo + (hi - lo) * i as f64 / (n - 1) as f64;
        let a = ahv_gas::atmosphere::us76(h * 1e3).map_err(|e| {
            Error::wrap(Step::Fit)(ahv_fit::Error::invalid("altitude_km", h, e.to_string()))
        })?;
        let x = h - h0;
        data.extend([1.0, x, x * x, x * x * x, x * x * x * x]);
        y.push((a.density_kg_m3 * a.speed_of_sound_m_s).ln());
    }
    let d = Design::new(n, 5, data).map_err(w)?;
    let fit = least_squares(&d, &y, &FitOptions::default()).map_err(Error::wrap(Step::Fit))?;
    let c = &fit.coefficients;
    let hh = if h0 >= 0.0 {
        format!("(altitude_km-{h0})")
    } else {
        format!("(altitude_km+{})", -h0)
    };
    let mut s = format!("mach*exp({}", c[0]);
    for (k, ck) in c.iter().enumerate().skip(1) {
        let sign = if *ck < 0.0 { "-" } else { "+" };
        let pow = if k == 1 {
            hh.clone()
        } else {
            format!("{hh}^{k}")
        };
        s.push_str(&format!("{sign}{}*{pow}", ck.abs()));
    }
    s.push(')');
    Ok(s)
}

/// The search options of `ahv fit --search` with the mass-flow scale of `engine`'s altitude
/// range (`opts.mass_flow_scale` is replaced when `None`).
pub fn search_options_for(engine: &Table, opts: &SearchOptions) -> Result<SearchOptions> {
    let mut o = opts.clone();
    if o.mass_flow_scale.is_none() {
        let h = engine
            .column("altitude_km")
            .map_err(Error::wrap(Step::Fit))?;
        let lo = h.iter().cloned().fold(f64::INFINITY, f64::min);
        let hi = h.iter().cloned().fold(f64::NEG_INFINITY, f64::max);
        if lo <= hi {
            o.mass_flow_scale = Some(mass_flow_scale(lo, hi)?);
        }
    }
    Ok(o)
}

/// The structure search on two fit tables (step `fit`); the model carries `vehicle`.
pub fn search_tables(
    aero: &Table,
    engine: &Table,
    vehicle: VehicleData,
    opts: &SearchOptions,
    fit_opts: &FitOptions,
) -> Result<SearchAll> {
    let o = search_options_for(engine, opts)?;
    search_all(aero, engine, vehicle, &o, fit_opts).map_err(Error::wrap(Step::Fit))
}

/// The structure search on two databases (step `fit`).
pub fn search_databases(
    aero: &AeroDatabase,
    engine: &EngineDatabase,
    vehicle: VehicleData,
    opts: &SearchOptions,
    fit_opts: &FitOptions,
) -> Result<SearchAll> {
    let (a, e) = rayon::join(|| aero.table(), || engine.ok_table());
    search_tables(&a?, &e?, vehicle, opts, fit_opts)
}

/// A validation set: aero and engine tables (the fit tables' columns) at random points.
#[derive(Clone, Debug)]
pub struct ValidationSet {
    /// Aerodynamic rows.
    pub aero: Table,
    /// Engine rows with status `ok`.
    pub engine: Table,
    /// Engine points drawn (the `ok` ones are in `engine`).
    pub engine_drawn: usize,
    /// The seed.
    pub seed: u64,
}

fn span(axis: &[f64]) -> (f64, f64) {
    let lo = axis.iter().cloned().fold(f64::INFINITY, f64::min);
    let hi = axis.iter().cloned().fold(f64::NEG_INFINITY, f64::max);
    (lo, hi)
}

fn concat(parts: &[Table]) -> Result<Table> {
    let Some(first) = parts.first() else {
        return Table::new(BTreeMap::new()).map_err(Error::wrap(Step::Fit));
    };
    let names: Vec<String> = first
        .names()
        .into_iter()
        .filter(|n| parts.iter().all(|t| t.column(n).is_ok()))
        .map(str::to_string)
        .collect();
    let mut cols = BTreeMap::new();
    for n in names {
        let mut c = Vec::new();
        for t in parts {
            c.extend_from_slice(t.column(&n).unwrap_or(&[]));
        }
        cols.insert(n, c);
    }
    Table::new(cols).map_err(Error::wrap(Step::Fit))
}

/// Aero validation points per deflection triple (a 3 × 3 × 3 tensor of random Ma, α, β).
pub const AERO_BLOCK: usize = 27;

/// About `n_aero` aerodynamic points (rounded up to blocks of [`AERO_BLOCK`]: per random
/// deflection triple, a 3 × 3 × 3 tensor of random Mach, α and β values, so that one mesh
/// serves 27 points) and `n_engine` engine points, every coordinate drawn uniformly in the
/// boxes of `aero` and `engine` (ChaCha8 of `seed`; the draws are made first, in order, then
/// computed in parallel: the same set for any thread count).
pub fn validation_set(
    p: &Pipeline,
    aero: &AeroGrid,
    engine: &EngineGrid,
    n_aero: usize,
    n_engine: usize,
    seed: u64,
) -> Result<ValidationSet> {
    use rayon::prelude::*;
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let mut draw = |axis: &[f64]| {
        let (lo, hi) = span(axis);
        lo + (hi - lo) * rng.random::<f64>()
    };
    // Aero points in blocks: per random deflection triple (one mesh) a 3 × 3 × 3 tensor of
    // random Mach, α and β values (27 points, every coordinate off the grid).
    let blocks = n_aero.div_ceil(AERO_BLOCK);
    let aero_points: Vec<AeroGrid> = (0..blocks)
        .map(|_| {
            let ax = aero.axes();
            let mut three = |a: &[f64]| {
                let mut v: Vec<f64> = (0..3).map(|_| draw(a)).collect();
                v.sort_by(f64::total_cmp);
                v
            };
            let (mach, alpha_deg, beta_deg) = (three(ax[0]), three(ax[1]), three(ax[2]));
            AeroGrid {
                mach,
                alpha_deg,
                beta_deg,
                de1_deg: vec![draw(ax[3])],
                de2_deg: vec![draw(ax[4])],
                dr_deg: vec![draw(ax[5])],
            }
        })
        .collect();
    let engine_points: Vec<EngineGrid> = (0..n_engine)
        .map(|_| {
            let [mach, alpha_deg, beta_deg, altitude_km, phi] =
                engine.axes().map(|ax| vec![draw(ax)]);
            EngineGrid {
                mach,
                alpha_deg,
                beta_deg,
                altitude_km,
                phi,
            }
        })
        .collect();
    let a: Vec<Table> = aero_points
        .par_iter()
        .map(|g| p.aero_database(g).and_then(|d| d.table()))
        .collect::<Result<_>>()?;
    let e: Vec<Table> = engine_points
        .par_iter()
        .map(|g| p.engine_database(g).and_then(|d| d.ok_table()))
        .collect::<Result<_>>()?;
    let e: Vec<Table> = e.into_iter().filter(|t| t.rows() > 0).collect();
    Ok(ValidationSet {
        aero: concat(&a)?,
        engine: concat(&e)?,
        engine_drawn: n_engine,
        seed,
    })
}

/// Trim, short-period pole and corridor area of one model at the Table 6 points.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct ControlPoint {
    /// `P1`, `P2`, `P3`.
    pub point: String,
    /// Trim status.
    pub status: String,
    /// Trim α \[deg\].
    pub alpha_deg: Option<f64>,
    /// Trim δe \[deg\].
    pub de_deg: Option<f64>,
    /// Trim δT.
    pub phi: Option<f64>,
    /// The short-period pole (largest real part of the modes so named) \[1/s\].
    pub short_period: Option<f64>,
}

/// The control summary of one model.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct ControlSummary {
    /// Per Table 6 point.
    pub points: Vec<ControlPoint>,
    /// Corridor area: cells inside × ΔV × ΔH \[m/s · km\].
    pub corridor_area: f64,
}

/// Table 6 point `k` (0-based) of `flight` from its trim `t`: the trim root and, where it
/// trimmed, the short-period pole of the linearization there (the largest real part).
pub fn control_point(
    flight: &FlightModel,
    k: usize,
    t: &ahv_dynamics::trim::TrimResult,
) -> ControlPoint {
    let r = t.root;
    let short_period = if t.state.is_some() && t.controls.is_some() {
        flight
            .linearize(FlightPoint::TABLE6[k])
            .ok()
            .and_then(|(_, lin)| {
                lin.modes
                    .iter()
                    .filter(|m| m.name == "short_period")
                    .map(|m| m.re)
                    .reduce(f64::max)
            })
    } else {
        None
    };
    ControlPoint {
        point: format!("P{}", k + 1),
        status: t.status.as_str().to_string(),
        alpha_deg: r.map(|x| x.alpha_rad.to_degrees()),
        de_deg: r.map(|x| x.de_rad.to_degrees()),
        phi: r.map(|x| x.phi),
        short_period,
    }
}

/// Trim, pole and corridor area of `flight` at the Table 6 points; the corridor over the grid
/// `speeds_m_s` × `altitudes_km` (uniform steps).
pub fn control_summary(
    flight: &FlightModel,
    speeds_m_s: &[f64],
    altitudes_km: &[f64],
) -> Result<ControlSummary> {
    let mut points = Vec::new();
    for (k, &pt) in FlightPoint::TABLE6.iter().enumerate() {
        points.push(control_point(flight, k, &flight.trim(pt)?));
    }
    let cells = flight.corridor(speeds_m_s, altitudes_km, &CorridorOptions::default())?;
    let step = |a: &[f64]| {
        if a.len() > 1 {
            (a[a.len() - 1] - a[0]) / (a.len() - 1) as f64
        } else {
            0.0
        }
    };
    let inside = cells.iter().filter(|c| c.inside).count();
    Ok(ControlSummary {
        points,
        corridor_area: inside as f64 * step(speeds_m_s) * step(altitudes_km),
    })
}

fn d(a: Option<f64>, b: Option<f64>) -> Option<f64> {
    Some(a? - b?)
}

/// The Markdown table of the control effect: per point and model, trim and pole, and the
/// differences against the reference `(label, summary)` (the first of `models` is not special).
pub fn control_markdown(
    reference: (&str, &ControlSummary),
    models: &[(&str, &ControlSummary)],
) -> String {
    let f = |v: Option<f64>, k: usize| v.map_or("–".to_string(), |x| format!("{x:.k$}"));
    let pct = |a: Option<f64>, b: Option<f64>| match (a, b) {
        (Some(a), Some(b)) if b != 0.0 => format!("{:+.1} %", (a - b) / b.abs() * 100.0),
        _ => "–".to_string(),
    };
    let mut s = String::from(
        "| model | point | status | α deg | δe deg | δT | short-period pole 1/s | Δα deg | Δδe deg | ΔδT | Δ pole | corridor area m/s·km |\n|---|---|---|---|---|---|---|---|---|---|---|---|\n",
    );
    let (rl, rs) = reference;
    for k in 0..rs.points.len() {
        let r = &rs.points[k];
        let area = |m: &ControlSummary| {
            if k == 0 {
                format!("{:.1}", m.corridor_area)
            } else {
                String::new()
            }
        };
        s.push_str(&format!(
            "| {rl} | {} | {} | {} | {} | {} | {} | | | | | {} |\n",
            r.point,
            r.status,
            f(r.alpha_deg, 3),
            f(r.de_deg, 3),
            f(r.phi, 4),
            f(r.short_period, 3),
            area(rs)
        ));
        for (l, m) in models {
            let p = &m.points[k];
            s.push_str(&format!(
                "| {l} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} |\n",
                p.point,
                p.status,
                f(p.alpha_deg, 3),
                f(p.de_deg, 3),
                f(p.phi, 4),
                f(p.short_period, 3),
                f(d(p.alpha_deg, r.alpha_deg), 3),
                f(d(p.de_deg, r.de_deg), 3),
                f(d(p.phi, r.phi), 4),
                pct(p.short_period, r.short_period),
                area(m)
            ));
        }
    }
    s
}

/// One fitted model of [`comparison_markdown`]: label, fits and (optionally) its validation.
pub struct FitColumn<'a> {
    /// Column label (`paper structure`, `searched`).
    pub label: &'a str,
    /// The fits.
    pub fits: &'a ahv_fit::FitAll,
    /// Its off-grid validation ([`ahv_fit::validate::validate`]).
    pub validation: Option<&'a BTreeMap<String, CoefficientValidation>>,
}

/// The RE table of several fits side by side with Table 5: per coefficient the terms, the
/// training RE (Eq. 1 on the fitted rows) and the held-out RE on the validation set; then the
/// largest validation error of each and where it occurs.
pub fn comparison_markdown(cols: &[FitColumn<'_>], validation_note: &str) -> String {
    let f = |v: Option<f64>| v.map_or("–".to_string(), |x| format!("{x:.2}"));
    let mut s = String::new();
    s.push_str(&format!(
        "RE of Eq. 1 in percent. Training: on the fitted grid rows. Held-out: {validation_note}\n\n"
    ));
    s.push_str("| coefficient | paper Table 5 |");
    let mut rule = String::from("|---|---|");
    for c in cols {
        s.push_str(&format!(
            " {0} terms | {0} training | {0} held-out |",
            c.label
        ));
        rule.push_str("---|---|---|");
    }
    s.push('\n');
    s.push_str(&rule);
    s.push('\n');
    for (k, name) in ahv_fit::COEFFICIENTS.iter().enumerate() {
        s.push_str(&format!(
            "| {name} | {:.2} |",
            ahv_fit::TABLE5_RE_PERCENT[k]
        ));
        for c in cols {
            let o = &c.fits.fits[k];
            let v = c
                .validation
                .and_then(|v| v.get(*name))
                .and_then(|v| v.re_percent);
            s.push_str(&format!(
                " {} | {} | {} |",
                o.spec.terms.len(),
                f(o.result.stats.re_percent),
                f(v)
            ));
        }
        s.push('\n');
    }
    for c in cols {
        let Some(v) = c.validation else { continue };
        s.push_str(&format!(
            "\nLargest held-out error, {}:\n\n| coefficient | points | max abs error | at |\n|---|---|---|---|\n",
            c.label
        ));
        for name in ahv_fit::COEFFICIENTS {
            if let Some(x) = v.get(name) {
                s.push_str(&format!(
                    "| {name} | {} | {:.3e} | {} |\n",
                    x.points,
                    x.max_abs_error,
                    ahv_fit::validate::describe_point(&x.at)
                ));
            }
        }
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    /// On the standard-fidelity databases of the default vehicle, the searched structures are
    /// never worse than the extended paper structures on held-out RE (random off-grid points),
    /// coefficient by coefficient; and the odd coefficients are exactly odd.
    #[test]
    fn searched_is_never_worse_than_the_paper_structure_off_grid() {
        use crate::study::Fidelity;
        let p = Pipeline::default_vehicle().unwrap();
        let (ag, eg) = (
            Fidelity::Standard.aero_grid(),
            Fidelity::Standard.engine_grid(),
        );
        let (a, e) = (
            p.aero_database(&ag).unwrap(),
            p.engine_database(&eg).unwrap(),
        );
        let opts = FitOptions::default();
        let set = ahv_fit::FitSet::from_toml_str(ahv_fit::fitset::EXTENDED_FITS_TOML).unwrap();
        let paper =
            crate::pipeline::fit_databases(&a, &e, &set, VehicleData::paper(43.0), &opts).unwrap();
        let s = search_databases(
            &a,
            &e,
            VehicleData::paper(43.0),
            &SearchOptions::default(),
            &opts,
        )
        .unwrap();
        let vs = validation_set(&p, &ag, &eg, 108, 200, 7).unwrap();
        let vp = ahv_fit::validate::validate(&paper.model, &vs.aero, &vs.engine);
        let vq = ahv_fit::validate::validate(&s.fits.model, &vs.aero, &vs.engine);
        for name in ahv_fit::COEFFICIENTS {
            let (rp, rq) = (vp[name].re_percent.unwrap(), vq[name].re_percent.unwrap());
            assert!(rq <= rp, "{name}: searched {rq} % > paper structure {rp} %");
        }
        // The drag is fitted for its relative error: on the held-out points the RMS relative
        // error is smaller than that of the same terms fitted with uniform weights.
        let mut uniform = s.set.clone();
        for f in &mut uniform.fit {
            f.weight = ahv_fit::fitset::FitWeight::Uniform;
        }
        let u = crate::pipeline::fit_databases(&a, &e, &uniform, VehicleData::paper(43.0), &opts)
            .unwrap();
        let col = |n: &str| vs.aero.column(n).unwrap();
        let rms_relative = |m: &ahv_fit::Model| {
            let y = col("c_drag");
            let sum: f64 = (0..y.len())
                .map(|r| {
                    let x = ahv_fit::ModelInputs {
                        mach: col("mach")[r],
                        alpha_deg: col("alpha_deg")[r],
                        beta_deg: col("beta_deg")[r],
                        de1_deg: col("de1_deg")[r],
                        de2_deg: col("de2_deg")[r],
                        dr_deg: col("dr_deg")[r],
                        altitude_km: 30.0,
                        phi: 0.0,
                    };
                    ((m.eval(&x).c_drag_a - y[r]) / y[r]).powi(2)
                })
                .sum();
            (sum / y.len() as f64).sqrt()
        };
        let (rw, ru) = (rms_relative(&s.fits.model), rms_relative(&u.model));
        assert!(rw < ru, "relative {rw} >= uniform {ru}");
        let m = &s.fits.model;
        let x = ahv_fit::ModelInputs {
            mach: 6.3,
            alpha_deg: 2.7,
            beta_deg: 3.1,
            de1_deg: 7.0,
            de2_deg: -4.5,
            dr_deg: 6.0,
            altitude_km: 28.0,
            phi: 0.4,
        };
        let xf = ahv_fit::ModelInputs {
            beta_deg: -3.1,
            de1_deg: -4.5,
            de2_deg: 7.0,
            dr_deg: -6.0,
            ..x
        };
        let (o, of) = (m.eval(&x), m.eval(&xf));
        assert_eq!(of.c_side, -o.c_side);
        assert_eq!(of.c_roll, -o.c_roll);
        assert_eq!(of.c_yaw, -o.c_yaw);
        assert_eq!(of.c_lift_a, o.c_lift_a);
        assert_eq!(of.c_pitch_a, o.c_pitch_a);
        assert_eq!(of.c_thrust_c, o.c_thrust_c);
    }

    /// The scale follows ρ a of US76 to 2e-3 relative over 20–36 km (the fit's residual,
    /// measured 1.7e-3 at worst: US76's lapse rate changes from 1 to 2.8 K/km at 32 km, a kink
    /// that a quartic in H smooths; small beside the fuel-flow fit's few-percent RE; the
    /// reference is ahv-gas's US76, itself checked against `ambiance` in the Python tests).
    #[test]
    fn mass_flow_scale_follows_us76() {
        let s = mass_flow_scale(20.0, 36.0).unwrap();
        let list = ahv_fit::TermList::from_strings(&[s.as_str()], &ahv_fit::VARIABLES).unwrap();
        let mut worst: f64 = 0.0;
        for i in 0..=160 {
            let h = 20.0 + 0.1 * i as f64;
            let a = ahv_gas::atmosphere::us76(h * 1e3).unwrap();
            let mut x = [0.0; 8];
            x[0] = 1.0;
            x[6] = h;
            let mut out = [0.0];
            list.eval_into(&x, &mut out);
            let want = a.density_kg_m3 * a.speed_of_sound_m_s;
            worst = worst.max((out[0] / want - 1.0).abs());
        }
        assert!(worst < 2e-3, "{worst} for {s}");
    }
}
