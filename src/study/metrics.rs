//! The metrics of one design, each with its status.
//!
//! For a design (the base configuration with the study's patch), in this order:
//! 1. **Geometry**: enclosed volume and wetted area of the undeflected mesh
//!    ([`GeometrySummary`]: divergence-theorem volume, panel areas).
//! 2. **Maximum L/D per Mach** at β = 0 and zero deflections, over α = −2° … 10° by 0.5°, from
//!    panel points ([`Pipeline::max_l_over_d`], the numbers `ahv aero plot` reports);
//!    `max_l_over_d` is the largest over the study's Mach numbers.
//! 3. The design's **own model**: aero and engine databases on the fidelity's grids and the
//!    twelve fits of Eqs. 2–13 (extended term set, no cross-validation: the coefficients do not
//!    depend on it), as `ahv reproduce` does.
//! 4. **Static derivatives** of that model at Mach 6, α 2°, β 0, controls 0, by central
//!    differences of ±1° ([`stability_derivatives`]): ∂Cm/∂α (aero part of Eq. 6), ∂Cn/∂β,
//!    ∂Cl/∂β \[1/deg\].
//! 5. Per **cruise point**: level trim (all axes, the limits of Eqs. 44–47); at a trim root
//!    α, δe = (δe1 + δe2)/2 and δT; at a trimmed state the linearization's short-period pole
//!    (the largest real part among the modes named `short_period`, 1/s: the unstable root
//!    +√M_α of an airframe with C_mα > 0); whether the point lies inside the corridor (Eqs.
//!    44–50, with the engine's operability as Eq. 48); and the scramjet at the trim (Mach, α,
//!    β, altitude, δT): its status, specific impulse and fuel flow.
//!    At a trim root also the **viscous panel point** there (`ahv aero point --viscous` at the
//!    trim's α, β, deflections and the point's altitude; transition at Re_θ/M_e = 200,
//!    radiative-equilibrium wall ε 0.8, Fay–Riddell at the configuration's nose radius): the
//!    **friction share** c_D,friction/c_D and the **peak heat flux** (stagnation point and
//!    every panel). `peak_heat_flux_w_m2` of the design is the largest over the cruise points.
//! 6. **Corridor area** on the fidelity's speed × altitude grid: N_inside Δv Δh \[m/s · km\]
//!    (each node stands for one cell; the error is of the order of the boundary length times
//!    the grid step).
//! 7. **Engine** (the paper's §4.3 conclusions as numbers): at each cruise point's trim the
//!    afterbody's share of the thrust T_n/(T_c + T_n) (conclusion 1: 60–80 %); over the
//!    design's engine database (Table 3's ranges at the fidelity's steps) the number of
//!    `unstarted` and `choked` rows and the **unstart margin**, the smallest
//!    (Π_max − Π)/(Π_max − 1) of the dual-mode isolator (Π = p3/p2 of the shock train, Π_max
//!    its normal-shock limit, [`ahv_scramjet::dualmode::unstart_margin`]) with the row where it
//!    occurs; and the **fixed-δT Mach trend** of the uninstalled thrust T_c at the study's δT
//!    values and Mach numbers (α, β 0, altitude of the `[metrics]` section): one-sided slopes
//!    (T_c(M_{j+1}) − T_c(M_j))/(M_{j+1} − M_j) \[N per unit Mach\] between consecutive Mach
//!    numbers, and whether T_c rises at a falling rate (conclusion 3: every slope > 0 and each
//!    below the one before, at every δT; `false` when the engine does not run at a point).
//!    Specific impulse is `isp_s_k` at each trim (5.).
//!
//! A value the physics cannot give is `None` beside its status: no trim root gives no α, δe, δT,
//! no short period and no engine point; a choked engine gives no Isp. A design whose patch is
//! not a valid configuration is [`DesignStatus::InvalidConfig`]; a step that fails on a valid
//! one is [`DesignStatus::Failed`], with the message. Neither stops the other designs.

use super::Study;
pub use crate::pipeline::MachLiftToDrag;
use crate::pipeline::{EngineDatabase, EngineGrid, FlightPoint, Pipeline, Step};
use ahv_dynamics::corridor::CorridorOptions;
use ahv_dynamics::linearize::linearize;
use ahv_dynamics::trim::TrimStatus;
use ahv_fit::{FitOptions, FitSet, Model, ModelInputs};
use ahv_geometry::Deflections;
use ahv_geometry::summary::GeometrySummary;
use ahv_scramjet::{EngineInputs, EngineStatus, FlightState};
use serde::{Deserialize, Serialize};

/// The α axis of the maximum-L/D metrics \[deg\]: −2° to 10° by 0.5° (Table 3's α range).
pub fn l_over_d_alphas_deg() -> Vec<f64> {
    crate::pipeline::range(-2.0, 10.0, 0.5)
}

/// The outcome of one design.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum DesignStatus {
    /// Every step ran; metrics carry their own statuses.
    Ok,
    /// The patched configuration is not a valid vehicle (field, value, allowed in the error).
    InvalidConfig,
    /// A step failed on a valid configuration (the error names it).
    Failed,
}

impl DesignStatus {
    /// The status word of the CSV.
    pub fn as_str(self) -> &'static str {
        match self {
            DesignStatus::Ok => "ok",
            DesignStatus::InvalidConfig => "invalid_config",
            DesignStatus::Failed => "failed",
        }
    }
}

/// ∂Cm/∂α, ∂Cn/∂β and ∂Cl/∂β of a model \[1/deg\].
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct StabilityDerivatives {
    /// ∂Cm/∂α, aerodynamic part (Eq. 6) \[1/deg\]; the paper's airframe has > 0.
    pub dcm_dalpha_per_deg: f64,
    /// ∂Cn/∂β \[1/deg\]; > 0 is directionally stable.
    pub dcn_dbeta_per_deg: f64,
    /// ∂Cl/∂β \[1/deg\]; the paper reports > 0.
    pub dcl_dbeta_per_deg: f64,
}

/// ∂Cm/∂α (aero part, Eq. 6), ∂Cn/∂β and ∂Cl/∂β of `model` at Mach 6, α 2°, β 0, controls 0,
/// altitude 25 km, δT 0, by central differences of ±1° \[1/deg\] (exact for the fits' terms up
/// to second order in α and β; `ahv reproduce`'s design-iteration table prints these).
pub fn stability_derivatives(model: &Model) -> StabilityDerivatives {
    let at = |alpha_deg: f64, beta_deg: f64| {
        model.eval(&ModelInputs {
            mach: 6.0,
            alpha_deg,
            beta_deg,
            de1_deg: 0.0,
            de2_deg: 0.0,
            dr_deg: 0.0,
            altitude_km: 25.0,
            phi: 0.0,
        })
    };
    let (a_hi, a_lo) = (at(3.0, 0.0), at(1.0, 0.0));
    let (b_hi, b_lo) = (at(2.0, 1.0), at(2.0, -1.0));
    StabilityDerivatives {
        dcm_dalpha_per_deg: (a_hi.c_pitch_a - a_lo.c_pitch_a) / 2.0,
        dcn_dbeta_per_deg: (b_hi.c_yaw - b_lo.c_yaw) / 2.0,
        dcl_dbeta_per_deg: (b_hi.c_roll - b_lo.c_roll) / 2.0,
    }
}

/// The uninstalled thrust at one Mach number of a fixed-δT trend.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct TrendPoint {
    /// Free-stream Mach number.
    pub mach: f64,
    /// The engine's status there.
    pub status: EngineStatus,
    /// Uninstalled thrust T_c \[N\] (status `ok`).
    pub thrust_uninstalled_n: Option<f64>,
}

/// The fixed-δT Mach trend of the uninstalled thrust at one δT (the paper's §4.3 conclusion 3:
/// T_c rises with Mach at a falling rate).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ThrustTrend {
    /// The equivalence ratio δT.
    pub phi: f64,
    /// T_c at each of the study's trend Mach numbers, in order.
    pub points: Vec<TrendPoint>,
    /// One-sided slopes (T_c(M_{j+1}) − T_c(M_j))/(M_{j+1} − M_j) between consecutive points
    /// \[N per unit Mach\]; `None` where either point has no T_c.
    pub slopes_n: Vec<Option<f64>>,
}

impl ThrustTrend {
    /// The trend of `points` (ascending Mach) at `phi`, with its slopes.
    pub fn new(phi: f64, points: Vec<TrendPoint>) -> ThrustTrend {
        let slopes_n = points
            .windows(2)
            .map(
                |w| match (w[0].thrust_uninstalled_n, w[1].thrust_uninstalled_n) {
                    (Some(a), Some(b)) => Some((b - a) / (w[1].mach - w[0].mach)),
                    _ => None,
                },
            )
            .collect();
        ThrustTrend {
            phi,
            points,
            slopes_n,
        }
    }

    /// T_c rises with Mach at a falling rate: every slope is defined and > 0, and each is below
    /// the one before (with two Mach numbers: the one slope > 0).
    pub fn rises_at_falling_rate(&self) -> bool {
        let s: Option<Vec<f64>> = self.slopes_n.iter().copied().collect();
        match s {
            Some(s) if !s.is_empty() => {
                s.iter().all(|&x| x > 0.0) && s.windows(2).all(|w| w[1] < w[0])
            }
            _ => false,
        }
    }
}

/// The engine over a design's engine database: Table 3's ranges at the study's fidelity.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct EngineGridMetrics {
    /// Rows of the database.
    pub rows: usize,
    /// Rows with status `unstarted` (any reason).
    pub unstarted_points: usize,
    /// Rows with status `choked`.
    pub choked_points: usize,
    /// The smallest unstart margin over the rows that have one
    /// ([`EngineDatabase::unstart_margin`]); `None` when none has (perfect-gas levels).
    pub unstart_margin: Option<f64>,
    /// The first row (in database order) where that smallest margin occurs.
    pub unstart_margin_at: Option<EngineInputs>,
}

impl EngineGridMetrics {
    /// The counts and the smallest unstart margin of `db`.
    pub fn of(db: &EngineDatabase) -> EngineGridMetrics {
        let count = |s: EngineStatus| db.status.iter().filter(|&&x| x == s).count();
        let mut best: Option<(usize, f64)> = None;
        for (i, m) in db.unstart_margin.iter().enumerate() {
            if let Some(m) = m.filter(|m| m.is_finite())
                && best.is_none_or(|(_, b)| m < b)
            {
                best = Some((i, m));
            }
        }
        EngineGridMetrics {
            rows: db.rows(),
            unstarted_points: count(EngineStatus::Unstarted),
            choked_points: count(EngineStatus::Choked),
            unstart_margin: best.map(|(_, m)| m),
            unstart_margin_at: best.map(|(i, _)| EngineInputs {
                mach: db.axis_value(0, i),
                alpha_deg: db.axis_value(1, i),
                beta_deg: db.axis_value(2, i),
                altitude_km: db.axis_value(3, i),
                phi: db.axis_value(4, i),
            }),
        }
    }
}

/// The fixed-δT Mach trends of T_c in `db` (a grid of one α, β and altitude): one per δT.
pub fn thrust_trends(db: &EngineDatabase) -> Vec<ThrustTrend> {
    let tc = db.column("thrust_uninstalled_n").unwrap_or(&[]);
    let g = &db.grid;
    g.phi
        .iter()
        .enumerate()
        .map(|(ip, &phi)| {
            let points = g
                .mach
                .iter()
                .enumerate()
                .map(|(im, &mach)| {
                    // Rows nest mach, alpha, beta, altitude, phi: one of each but Mach and δT.
                    let i = im * g.phi.len() + ip;
                    TrendPoint {
                        mach,
                        status: db.status[i],
                        thrust_uninstalled_n: tc.get(i).copied().flatten(),
                    }
                })
                .collect();
            ThrustTrend::new(phi, points)
        })
        .collect()
}

/// What a design does at one cruise point.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct CruiseMetrics {
    /// The point.
    pub point: FlightPoint,
    /// The trim status (`trimmed`, `no_equilibrium`, `limit_alpha`, ...).
    pub trim_status: TrimStatus,
    /// Trim α \[deg\] (with a root).
    pub alpha_deg: Option<f64>,
    /// Trim symmetric elevon δe \[deg\] (with a root).
    pub de_deg: Option<f64>,
    /// Trim δT (with a root).
    pub phi: Option<f64>,
    /// The short-period pole \[1/s\] (with a trimmed state and a mode named `short_period`).
    pub short_period_pole_per_s: Option<f64>,
    /// Inside the corridor (Eqs. 44–50).
    pub inside_corridor: bool,
    /// The scramjet's status at the trim (with a root).
    pub engine_status: Option<EngineStatus>,
    /// Specific impulse at the trim \[s\] (engine `ok`).
    pub isp_s: Option<f64>,
    /// Fuel mass flow at the trim \[kg/s\] (engine `ok`).
    pub fuel_flow_kg_s: Option<f64>,
    /// Skin friction's share of the drag at the trim, c_D,friction / c_D (with a root; the
    /// viscous panel point at the trim's α, β and deflections, the default boundary layer).
    #[serde(default)]
    pub friction_share: Option<f64>,
    /// The peak heat flux at the trim: the stagnation point's (Fay–Riddell at the
    /// configuration's nose radius) and every panel's, radiative-equilibrium wall \[W/m²\].
    #[serde(default)]
    pub peak_heat_flux_w_m2: Option<f64>,
    /// The afterbody's share of the thrust at the trim, T_n/(T_c + T_n) (engine `ok` with a
    /// positive thrust; the paper's conclusion 1: 60–80 % at the cruise δT).
    #[serde(default)]
    pub afterbody_share: Option<f64>,
}

/// The metrics of a design that ran.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct DesignMetrics {
    /// Enclosed volume \[m³\].
    pub volume_m3: f64,
    /// Wetted (total panel) area \[m²\].
    pub wetted_area_m2: f64,
    /// The largest L/D over the study's Mach numbers.
    pub max_l_over_d: Option<f64>,
    /// The largest L/D per Mach number.
    pub l_over_d: Vec<MachLiftToDrag>,
    /// Static derivatives of the design's fitted model at Mach 6.
    pub derivatives: StabilityDerivatives,
    /// Per cruise point, in the study's order.
    pub cruise: Vec<CruiseMetrics>,
    /// Corridor area on the fidelity's grid \[m/s · km\].
    pub corridor_area_m_s_km: f64,
    /// Corridor grid nodes inside.
    pub corridor_nodes_inside: usize,
    /// The largest [`CruiseMetrics::peak_heat_flux_w_m2`] over the cruise points \[W/m²\].
    #[serde(default)]
    pub peak_heat_flux_w_m2: Option<f64>,
    /// Statuses and the unstart margin over the design's engine database.
    #[serde(default)]
    pub engine_grid: Option<EngineGridMetrics>,
    /// The fixed-δT Mach trends of T_c, one per study δT ([`Study::thrust_trend`]).
    #[serde(default)]
    pub thrust_trend: Vec<ThrustTrend>,
    /// Conclusion 3: T_c rises at a falling rate at every study δT
    /// ([`ThrustTrend::rises_at_falling_rate`]).
    #[serde(default)]
    pub thrust_rises_at_falling_rate: Option<bool>,
}

impl DesignMetrics {
    /// The smallest thrust-trend slope over every δT and Mach pair \[N per unit Mach\]: how far
    /// the design is from T_c rising with Mach everywhere (> 0: it rises at every δT). `None`
    /// when a slope is missing (the engine does not run at a trend point) or there is no trend.
    pub fn thrust_mach_slope_min_n(&self) -> Option<f64> {
        let all: Option<Vec<f64>> = self
            .thrust_trend
            .iter()
            .flat_map(|t| t.slopes_n.iter().copied())
            .collect();
        all?.into_iter().reduce(f64::min)
    }
}

/// One row of a study.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct DesignResult {
    /// The design's index (0-based).
    pub design: usize,
    /// Its parameter values, in the study's parameter order.
    pub parameters: Vec<f64>,
    /// The outcome.
    pub status: DesignStatus,
    /// The error of an `invalid_config` or `failed` design.
    pub error: Option<String>,
    /// The metrics of an `ok` design.
    pub metrics: Option<DesignMetrics>,
}

impl Study {
    /// Evaluates the design `design` at the parameter values `values` (the study's designs, or
    /// any point for sensitivities and optimization). Never fails: a design that cannot run is
    /// a status.
    pub fn evaluate(&self, design: usize, values: &[f64]) -> DesignResult {
        let (status, error, metrics) = match self.metrics_of(values) {
            Ok(m) => (DesignStatus::Ok, None, Some(m)),
            Err(e) => {
                let status = if matches!(e.step(), Step::Configuration | Step::Mesh) {
                    DesignStatus::InvalidConfig
                } else {
                    DesignStatus::Failed
                };
                (status, Some(e.to_string()), None)
            }
        };
        DesignResult {
            design,
            parameters: values.to_vec(),
            status,
            error,
            metrics,
        }
    }

    /// The configuration patch of parameter values.
    pub fn patch(&self, values: &[f64]) -> Vec<(&str, toml::Value)> {
        self.parameters
            .iter()
            .zip(values)
            .map(|(p, &v)| (p.path.as_str(), p.toml_value(v)))
            .collect()
    }

    fn metrics_of(&self, values: &[f64]) -> crate::pipeline::Result<DesignMetrics> {
        let p = Pipeline::patched(&self.base_config, &self.patch(values))?;
        let summary = GeometrySummary::new(
            &p.config().vehicle,
            &p.mesh(&Deflections::from_deg(0.0, 0.0, 0.0)),
        );
        let l_over_d = p.max_l_over_d(&self.mach, &l_over_d_alphas_deg())?;
        let max_l_over_d = l_over_d
            .iter()
            .filter_map(|m| m.max_l_over_d)
            .reduce(f64::max);
        let set = FitSet::from_toml_str(ahv_fit::fitset::EXTENDED_FITS_TOML).map_err(|e| {
            crate::pipeline::Error {
                step: Step::Fit,
                cause: e.into(),
            }
        })?;
        let t = &self.thrust_trend;
        let thrust_trend = thrust_trends(&p.engine_database(&EngineGrid {
            mach: t.mach.clone(),
            alpha_deg: vec![t.alpha_deg],
            beta_deg: vec![0.0],
            altitude_km: vec![t.altitude_km],
            phi: t.phi.clone(),
        })?);
        let thrust_rises_at_falling_rate = Some(
            !thrust_trend.is_empty() && thrust_trend.iter().all(ThrustTrend::rises_at_falling_rate),
        );
        let fitted = p
            .aero_db(&self.fidelity.aero_grid())?
            .engine_db(&self.fidelity.engine_grid())?
            .fit_with(&set, &FitOptions::default())?;
        let engine_grid = Some(EngineGridMetrics::of(&fitted.engine));
        let flight = fitted.flight();
        let derivatives = stability_derivatives(&fitted.fits.model);
        let opts = CorridorOptions::default();
        let mut cruise = Vec::with_capacity(self.cruise.len());
        for &pt in &self.cruise {
            cruise.push(cruise_metrics(&fitted, pt, &opts)?);
        }
        let (speeds, alts) = self.fidelity.corridor_axes();
        let cells = flight.corridor(&speeds, &alts, &opts)?;
        let inside = cells.iter().filter(|c| c.inside).count();
        let peak_heat_flux_w_m2 = cruise
            .iter()
            .filter_map(|c| c.peak_heat_flux_w_m2)
            .reduce(f64::max);
        let dv = speeds.get(1).map_or(0.0, |v| v - speeds[0]);
        let dh = alts.get(1).map_or(0.0, |h| h - alts[0]);
        Ok(DesignMetrics {
            volume_m3: summary.volume_m3,
            wetted_area_m2: summary.wetted_area_m2,
            max_l_over_d,
            l_over_d,
            derivatives,
            cruise,
            corridor_area_m_s_km: inside as f64 * dv * dh,
            corridor_nodes_inside: inside,
            peak_heat_flux_w_m2,
            engine_grid,
            thrust_trend,
            thrust_rises_at_falling_rate,
        })
    }
}

fn cruise_metrics(
    fitted: &crate::pipeline::Fitted,
    pt: FlightPoint,
    opts: &CorridorOptions,
) -> crate::pipeline::Result<CruiseMetrics> {
    let flight = fitted.flight();
    let t = flight.trim(pt)?;
    let root = t.root;
    let short_period_pole_per_s = match (t.state, t.controls) {
        (Some(x0), Some(u0)) => {
            let lin = linearize(&flight.vehicle, &flight.model, &x0, &u0).map_err(|e| {
                crate::pipeline::Error {
                    step: Step::Linearization,
                    cause: e.into(),
                }
            })?;
            lin.modes
                .iter()
                .filter(|m| m.name == "short_period")
                .map(|m| m.re)
                .reduce(f64::max)
        }
        _ => None,
    };
    let inside_corridor = flight.corridor_point(pt, opts)?.inside;
    // The scramjet runs at a trim inside every limit only: a trim at a limit (`limit_throttle`
    // with δT −0.1, `limit_alpha`, `limit_elevator`) is a root the vehicle cannot fly, and its
    // δT may lie outside the engine's inputs; its status carries through (engine cells empty,
    // the root's α, δe, δT and the other metrics kept).
    let engine = match root.filter(|_| t.status == TrimStatus::Trimmed) {
        Some(r) => Some(fitted.pipeline.engine_point(&FlightState {
            mach: t.mach,
            alpha_rad: r.alpha_rad,
            beta_rad: r.beta_rad,
            altitude_m: t.altitude_m,
            phi: r.phi,
        })?),
        None => None,
    };
    // Friction and heating at the trim (the viscous panel point; the database the model was
    // fitted from stays inviscid unless the configuration asks for friction).
    let viscous = match root {
        Some(r) => {
            let inputs = ahv_aero::sweep::PointInputs {
                mach: t.mach,
                alpha_deg: r.alpha_rad.to_degrees(),
                beta_deg: r.beta_rad.to_degrees(),
                de1_deg: (r.de_rad + r.da_rad).to_degrees(),
                de2_deg: (r.de_rad - r.da_rad).to_degrees(),
                dr_deg: r.dr_rad.to_degrees(),
            };
            let p = fitted.pipeline.viscous_point(
                &inputs,
                pt.altitude_km,
                &ahv_aero::viscous::ViscousInputs::default(),
            )?;
            let share = p.viscous.as_ref().and_then(|v| {
                (p.total.c_drag.abs() > 0.0).then(|| v.c_drag_friction / p.total.c_drag)
            });
            let peak = p.viscous.as_ref().and_then(|v| v.max_heat_flux_w_m2);
            (share, peak)
        }
        None => (None, None),
    };
    Ok(CruiseMetrics {
        point: pt,
        trim_status: t.status,
        alpha_deg: root.map(|r| r.alpha_rad.to_degrees()),
        de_deg: root.map(|r| r.de_rad.to_degrees()),
        phi: root.map(|r| r.phi),
        short_period_pole_per_s,
        inside_corridor,
        engine_status: engine.as_ref().map(|e| e.status),
        isp_s: engine.as_ref().and_then(|e| e.isp_s),
        fuel_flow_kg_s: engine.as_ref().and_then(|e| e.fuel_flow_kg_s),
        friction_share: viscous.0.filter(|x| x.is_finite()),
        peak_heat_flux_w_m2: viscous.1.filter(|x| x.is_finite()),
        afterbody_share: engine
            .as_ref()
            .and_then(|e| e.afterbody_share)
            .filter(|x| x.is_finite()),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A study from its TOML text (no `from` files).
    fn study(text: &str) -> Study {
        Study::from_toml_str(text, &|_| Err(std::io::ErrorKind::NotFound.into())).unwrap()
    }

    #[test]
    fn derivatives_of_the_published_model_have_the_papers_signs_and_converge() {
        // The paper (Li, Lin & Xu 2011, Sec. 3) reports C_m,alpha > 0, C_n,beta > 0 and
        // C_l,beta > 0 for its vehicle; its published Eqs. 2-13 (reading B) must show them.
        let m = Model::paper(&ahv_fit::Readings::default());
        let d = stability_derivatives(&m);
        assert!(d.dcm_dalpha_per_deg > 0.0, "{d:?}");
        assert!(d.dcn_dbeta_per_deg > 0.0, "{d:?}");
        assert!(d.dcl_dbeta_per_deg > 0.0, "{d:?}");
        // The ±1° central difference equals a ±0.01° one to 1e-3 (relative): the fits are
        // polynomials of low order in α and β, for which the central difference is exact up to
        // the cubic term.
        let at = |alpha_deg: f64, beta_deg: f64| {
            m.eval(&ModelInputs {
                mach: 6.0,
                alpha_deg,
                beta_deg,
                de1_deg: 0.0,
                de2_deg: 0.0,
                dr_deg: 0.0,
                altitude_km: 25.0,
                phi: 0.0,
            })
        };
        let h = 0.01;
        let fine_cm = (at(2.0 + h, 0.0).c_pitch_a - at(2.0 - h, 0.0).c_pitch_a) / (2.0 * h);
        let fine_cn = (at(2.0, h).c_yaw - at(2.0, -h).c_yaw) / (2.0 * h);
        let fine_cl = (at(2.0, h).c_roll - at(2.0, -h).c_roll) / (2.0 * h);
        for (coarse, fine) in [
            (d.dcm_dalpha_per_deg, fine_cm),
            (d.dcn_dbeta_per_deg, fine_cn),
            (d.dcl_dbeta_per_deg, fine_cl),
        ] {
            assert!(
                (coarse - fine).abs() <= 1e-3 * fine.abs(),
                "{coarse} vs {fine}"
            );
        }
    }

    /// Issue 26: with a 2 m wing the level trim at Table 6 point 1 needs δT < 0
    /// (`limit_throttle`). That root's δT must not reach the engine (whose inputs start at 0):
    /// the design is `ok`, the trim status and root are reported, the engine cells are empty and
    /// the other metrics keep their values.
    #[test]
    fn a_trim_at_a_limit_is_a_status_with_empty_engine_cells() {
        let text = r#"
[study]
base = "paper"
sampling = "grid"
fidelity = "quick"
[[parameter]]
path = "vehicle.wing.span_m"
values = [2.0]
[metrics]
cruise = [[1788.2, 24.4]]
"#;
        let s = study(text);
        let d = s.evaluate(0, &[2.0]);
        assert_eq!(d.status, DesignStatus::Ok, "{:?}", d.error);
        let m = d.metrics.unwrap();
        let c = &m.cruise[0];
        assert_eq!(c.trim_status, TrimStatus::LimitThrottle, "{c:?}");
        assert!(c.phi.unwrap() < 0.0, "{c:?}");
        assert!(c.alpha_deg.is_some() && c.de_deg.is_some());
        assert_eq!(c.engine_status, None);
        assert_eq!((c.isp_s, c.fuel_flow_kg_s), (None, None));
        assert!(m.max_l_over_d.is_some() && m.volume_m3 > 0.0);
        assert!(c.friction_share.is_some());
    }

    fn trend(phi: f64, points: &[(f64, Option<f64>)]) -> ThrustTrend {
        ThrustTrend::new(
            phi,
            points
                .iter()
                .map(|&(mach, t)| TrendPoint {
                    mach,
                    status: if t.is_some() {
                        EngineStatus::Ok
                    } else {
                        EngineStatus::Choked
                    },
                    thrust_uninstalled_n: t,
                })
                .collect(),
        )
    }

    #[test]
    fn trend_slopes_are_one_sided_differences_and_conclusion_3_needs_all_of_them() {
        // Non-uniform Mach steps: (300 − 200)/0.5 = 200, (350 − 300)/1.5 = 33.3.
        let t = trend(
            0.5,
            &[(5.0, Some(200.0)), (5.5, Some(300.0)), (7.0, Some(350.0))],
        );
        assert_eq!(t.slopes_n[0], Some(200.0));
        assert!((t.slopes_n[1].unwrap() - 50.0 / 1.5).abs() < 1e-12);
        assert!(t.rises_at_falling_rate());
        // Rising at a growing rate, falling, mixed, flat: not conclusion 3.
        for pts in [
            [(5.0, Some(1.0)), (6.0, Some(2.0)), (7.0, Some(4.0))],
            [(5.0, Some(3.0)), (6.0, Some(2.0)), (7.0, Some(1.0))],
            [(5.0, Some(1.0)), (6.0, Some(3.0)), (7.0, Some(2.0))],
            [(5.0, Some(1.0)), (6.0, Some(1.0)), (7.0, Some(1.0))],
        ] {
            assert!(!trend(0.5, &pts).rises_at_falling_rate(), "{pts:?}");
        }
        // A point where the engine does not run: no slope there, and not conclusion 3.
        let t = trend(1.0, &[(5.0, None), (6.0, Some(2.0)), (7.0, Some(3.0))]);
        assert_eq!(t.slopes_n, vec![None, Some(1.0)]);
        assert!(!t.rises_at_falling_rate());
        // Two Mach numbers: one positive slope is enough.
        assert!(trend(0.1, &[(5.0, Some(1.0)), (7.0, Some(2.0))]).rises_at_falling_rate());
    }

    #[test]
    fn the_grid_margin_is_the_smallest_over_the_rows_and_its_sign_is_the_unstart() {
        // A narrow burner (A4/A3 1.3) at Mach 5-7, α 0, 30 km over δT 0-1: ram mode and, at the
        // richest points, shock trains that leave the isolator.
        let p = Pipeline::default_vehicle()
            .unwrap()
            .patch(&[("engine.burner_area_ratio", toml::Value::Float(1.3))])
            .unwrap();
        let db = p
            .engine_database(&EngineGrid {
                mach: vec![5.0, 6.0, 7.0],
                alpha_deg: vec![0.0],
                beta_deg: vec![0.0],
                altitude_km: vec![30.0],
                phi: crate::pipeline::range(0.0, 1.0, 0.1),
            })
            .unwrap();
        let g = EngineGridMetrics::of(&db);
        assert_eq!(g.rows, 33);
        let unstarted = db
            .status
            .iter()
            .filter(|s| **s == EngineStatus::Unstarted)
            .count();
        assert_eq!(g.unstarted_points, unstarted);
        assert!(g.unstarted_points > 0, "{g:?}");
        let all: Vec<f64> = db.unstart_margin.iter().flatten().copied().collect();
        let min = all.iter().copied().fold(f64::INFINITY, f64::min);
        assert_eq!(g.unstart_margin, Some(min));
        assert!(min < 0.0, "{g:?}");
        // Every row's margin agrees with its status: ≥ 0 when the engine runs, < 0 when its
        // shock train left the isolator; every running dual-mode row has one.
        for (i, m) in db.unstart_margin.iter().enumerate() {
            match db.status[i] {
                EngineStatus::Ok => assert!(m.unwrap() >= 0.0 && m.unwrap() <= 1.0, "{i}"),
                EngineStatus::Unstarted => assert!(m.is_none_or(|m| m < 0.0), "{i}"),
                _ => assert!(m.is_none(), "{i}"),
            }
        }
        // The reported row is the minimum's, in the grid's units.
        let at = g.unstart_margin_at.unwrap();
        let point = p.engine_point(&at.flight_state()).unwrap();
        assert_eq!(point.unstart_margin, Some(min));
        assert_eq!(point.status, EngineStatus::Unstarted);
        // The trend of the same grid's row: T_c per δT in Mach order.
        let trends = thrust_trends(&db);
        assert_eq!(trends.len(), 11);
        let tc = db.column("thrust_uninstalled_n").unwrap();
        assert_eq!(trends[3].phi, db.grid.phi[3]);
        for (im, pt) in trends[3].points.iter().enumerate() {
            assert_eq!(pt.thrust_uninstalled_n, tc[im * 11 + 3]);
        }
    }

    /// The default vehicle through the engine metrics: the afterbody share at the trim is the
    /// engine point's T_n/T there, and the trend is the engine's own T_c at Mach 5, 6, 7.
    #[test]
    fn engine_metrics_of_the_default_vehicle() {
        let text = r#"
[study]
base = "paper"
sampling = "grid"
fidelity = "quick"
[[parameter]]
path = "engine.burner_area_ratio"
values = [2.0]
[metrics]
cruise = [[1788.2, 24.4]]
thrust_phi = [0.1, 0.5]
"#;
        let s = study(text);
        let d = s.evaluate(0, &[2.0]);
        assert_eq!(d.status, DesignStatus::Ok, "{:?}", d.error);
        let cells = s.metric_cells(&d);
        let m = d.metrics.unwrap();
        let c = &m.cruise[0];
        assert_eq!(c.trim_status, TrimStatus::Trimmed, "{c:?}");
        let p = Pipeline::default_vehicle().unwrap();
        let fs = FlightState {
            mach: 1788.2
                / ahv_gas::atmosphere::us76(24.4e3)
                    .unwrap()
                    .speed_of_sound_m_s,
            alpha_rad: c.alpha_deg.unwrap().to_radians(),
            beta_rad: 0.0,
            altitude_m: 24.4e3,
            phi: c.phi.unwrap(),
        };
        let e = p.engine_point(&fs).unwrap();
        let share = e.thrust_afterbody_n.unwrap() / e.thrust_n.unwrap();
        assert!(
            (c.afterbody_share.unwrap() - share).abs() <= 1e-6 * share,
            "{c:?}"
        );
        assert!(share > 0.0 && share < 1.0);
        // Trend: T_c(6) − T_c(5) at δT 0.5, from the engine directly.
        let tc = |mach: f64, phi: f64| {
            p.engine_point(&FlightState {
                mach,
                alpha_rad: 0.0,
                beta_rad: 0.0,
                altitude_m: 30e3,
                phi,
            })
            .unwrap()
            .thrust_uninstalled_n
            .unwrap()
        };
        let t = &m.thrust_trend[1];
        assert_eq!(t.phi, 0.5);
        assert_eq!(t.slopes_n[0], Some(tc(6.0, 0.5) - tc(5.0, 0.5)));
        assert_eq!(t.slopes_n[1], Some(tc(7.0, 0.5) - tc(6.0, 0.5)));
        // Today's engine: T_c rises at δT 0.1 and falls above δT ≈ 0.4 (the issue's finding),
        // so conclusion 3 does not hold; the quick grid runs without unstart (margin > 0).
        assert!(m.thrust_trend[0].slopes_n.iter().all(|x| x.unwrap() > 0.0));
        assert!(t.slopes_n.iter().any(|x| x.unwrap() < 0.0), "{t:?}");
        assert_eq!(m.thrust_rises_at_falling_rate, Some(false));
        let g = m.engine_grid.unwrap();
        assert_eq!((g.rows, g.unstarted_points), (2100, 0), "{g:?}");
        assert!(g.unstart_margin.unwrap() > 0.0 && g.unstart_margin.unwrap() < 1.0);
        // The cells: names by point, δT and Mach pair.
        let cols = s.metric_columns();
        let cell = |name: &str| {
            let k = cols
                .iter()
                .position(|c| c == name)
                .unwrap_or_else(|| panic!("{name}"));
            cells[k].clone()
        };
        assert_eq!(cell("afterbody_share_1").number(), c.afterbody_share);
        assert_eq!(
            cell("thrust_mach_slope_n_phi_0p5_mach_6_7").number(),
            t.slopes_n[1]
        );
        assert_eq!(cell("unstarted_points").number(), Some(0.0));
        assert_eq!(cell("thrust_rises_at_falling_rate").text(), "false");
        let smallest = m
            .thrust_trend
            .iter()
            .flat_map(|t| t.slopes_n.iter().map(|x| x.unwrap()))
            .fold(f64::INFINITY, f64::min);
        assert_eq!(cell("thrust_mach_slope_min_n").number(), Some(smallest));
        assert!(smallest < 0.0);
    }

    /// The committed engine design study (`docs/studies/engine_design.toml`, issue 27) parses
    /// to its 864 designs with today's engine among them, and its finding holds on the quick
    /// grids (`docs/engine-design.md`): the conclusion-1 design (A4/A3 1.7, A_e/A_3 1, A2/A1 0.6)
    /// gives the afterbody 60–80 % at every Table 6 trim without unstart but T_c falls with
    /// Mach; the conclusion-3 design (A4/A3 5, A_e/A_3 1.1, A2/A1 0.8) has T_c rising at a
    /// falling rate at every δT without unstart but the afterbody gives under 15 %; the isolator
    /// length changes nothing.
    #[test]
    fn the_engine_design_study_and_its_finding() {
        let text = include_str!("../../docs/studies/engine_design.toml");
        let s = study(text);
        assert_eq!(s.design_count(), 864);
        let names: Vec<&str> = s.parameters.iter().map(|p| p.path.as_str()).collect();
        assert_eq!(
            names,
            [
                "engine.burner_area_ratio",
                "engine.nozzle_area_ratio",
                "vehicle.delta_outernozzle_deg",
                "engine.diffuser_area_ratio",
                "engine.heat_release_shape",
                "engine.isolator_length_m"
            ]
        );
        // Today's engine is a design (the isolator length aside): the base's own values.
        let base = s.base_values();
        assert!(
            s.designs.iter().any(|d| d[..5] == base[..5]),
            "{base:?} not a design"
        );
        let quick = study(&text.replace("fidelity = \"standard\"", "fidelity = \"quick\""));
        let metrics = |v: [f64; 6]| {
            let d = quick.evaluate(0, &v);
            assert_eq!(d.status, DesignStatus::Ok, "{v:?}: {:?}", d.error);
            d.metrics.unwrap()
        };
        let shares = |m: &DesignMetrics| -> Vec<f64> {
            m.cruise
                .iter()
                .map(|c| c.afterbody_share.unwrap())
                .collect()
        };
        let c1 = metrics([1.7, 1.0, 11.0, 0.6, 1.0, 0.3]);
        assert!(
            shares(&c1).iter().all(|x| (0.6..=0.8).contains(x)),
            "{:?}",
            shares(&c1)
        );
        let g = c1.engine_grid.as_ref().unwrap();
        assert_eq!(g.unstarted_points, 0);
        assert!(g.unstart_margin.unwrap() > 0.1, "{g:?}");
        assert_eq!(c1.thrust_rises_at_falling_rate, Some(false));
        assert!(c1.thrust_mach_slope_min_n().unwrap() < -500.0);
        let c3 = metrics([5.0, 1.1, 11.0, 0.8, 1.0, 0.3]);
        assert_eq!(c3.thrust_rises_at_falling_rate, Some(true));
        assert_eq!(c3.engine_grid.as_ref().unwrap().unstarted_points, 0);
        assert!(shares(&c3).iter().all(|x| *x < 0.15), "{:?}", shares(&c3));
        // The isolator length places stations only: the same metrics, bit for bit.
        assert_eq!(metrics([1.7, 1.0, 11.0, 0.6, 1.0, 0.6]), c1);
    }

    /// A study over a component vehicle's own parameters (`docs/studies/hyper_x_inlet.toml`):
    /// component paths resolve to the preset's values, and a design runs the whole pipeline on
    /// the hyper-x vehicle, its engine included.
    #[test]
    fn a_study_over_components_runs() {
        let text = include_str!("../../docs/studies/hyper_x_inlet.toml");
        let s = study(text);
        assert_eq!(s.design_count(), 9);
        assert_eq!(s.base_values(), vec![0.55, 7.0]);
        let d = s.evaluate(0, &[0.52, 6.0]);
        assert_eq!(d.status, DesignStatus::Ok, "{:?}", d.error);
        let m = d.metrics.unwrap();
        assert_eq!(m.cruise.len(), 3);
        assert!(
            m.engine_grid.is_some(),
            "an engine grid for an engine vehicle"
        );
        assert!(
            m.cruise.iter().all(|c| c.afterbody_share.is_some()),
            "{:?}",
            m.cruise
        );
    }

    #[test]
    fn the_status_words_are_the_contracts() {
        assert_eq!(
            serde_json::to_string(&DesignStatus::InvalidConfig).unwrap(),
            "\"invalid_config\""
        );
        assert_eq!(DesignStatus::Failed.as_str(), "failed");
        assert_eq!(DesignStatus::Ok.as_str(), "ok");
    }
}
