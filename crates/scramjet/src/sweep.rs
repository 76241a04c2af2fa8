//! Tensor-grid sweeps (engine tables for the fits of Eqs. 8–13): rayon over independent points,
//! order-preserving collect, so the rows are identical for any thread count.

use crate::engine::{Engine, EngineMode, EnginePoint, EngineStatus, FlightState};
use crate::error::Result;
#[cfg(feature = "rayon")]
use rayon::prelude::*;

/// Sweep axes (SI, radians). Rows are nested in this order, `mach` outermost, `phi` innermost.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct SweepAxes {
    /// Free-stream Mach numbers.
    pub mach: Vec<f64>,
    /// Angles of attack \[rad\].
    pub alpha_rad: Vec<f64>,
    /// Sideslip angles \[rad\].
    pub beta_rad: Vec<f64>,
    /// Geometric altitudes \[m\].
    pub altitude_m: Vec<f64>,
    /// Equivalence ratios δT.
    pub phi: Vec<f64>,
}

impl SweepAxes {
    /// The axes from interface units (Mach, α and β in degrees, altitude in km, δT): the one
    /// conversion the front ends share.
    pub fn from_interface(
        mach: &[f64],
        alpha_deg: &[f64],
        beta_deg: &[f64],
        altitude_km: &[f64],
        phi: &[f64],
    ) -> Self {
        Self {
            mach: mach.to_vec(),
            alpha_rad: alpha_deg.iter().map(|d| d.to_radians()).collect(),
            beta_rad: beta_deg.iter().map(|d| d.to_radians()).collect(),
            altitude_m: altitude_km.iter().map(|h| h * 1e3).collect(),
            phi: phi.to_vec(),
        }
    }

    /// Number of grid points.
    pub fn len(&self) -> usize {
        self.mach.len()
            * self.alpha_rad.len()
            * self.beta_rad.len()
            * self.altitude_m.len()
            * self.phi.len()
    }

    /// Whether the grid is empty.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// The flight state of row `k` (nested order, `phi` fastest).
    pub fn state(&self, k: usize) -> FlightState {
        let mut i = k;
        let ip = i % self.phi.len();
        i /= self.phi.len();
        let ih = i % self.altitude_m.len();
        i /= self.altitude_m.len();
        let ib = i % self.beta_rad.len();
        i /= self.beta_rad.len();
        let ia = i % self.alpha_rad.len();
        i /= self.alpha_rad.len();
        FlightState {
            mach: self.mach[i],
            alpha_rad: self.alpha_rad[ia],
            beta_rad: self.beta_rad[ib],
            altitude_m: self.altitude_m[ih],
            phi: self.phi[ip],
        }
    }
}

/// One row of an engine table: the state and the point without its station list.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct SweepRow {
    /// The flight state.
    #[serde(skip)]
    pub state: FlightState,
    /// Outcome.
    pub status: EngineStatus,
    /// C_Tc.
    pub c_thrust_c: Option<f64>,
    /// C_Tn.
    pub c_thrust_n: Option<f64>,
    /// C_Le.
    pub c_lift_e: Option<f64>,
    /// C_De.
    pub c_drag_e: Option<f64>,
    /// C_me.
    pub c_pitch_e: Option<f64>,
    /// Fuel flow \[kg/s\].
    pub fuel_flow_kg_s: Option<f64>,
    /// Captured air \[kg/s\].
    pub air_mass_flow_kg_s: Option<f64>,
    /// Uninstalled thrust \[N\].
    pub thrust_uninstalled_n: Option<f64>,
    /// Afterbody thrust \[N\].
    pub thrust_afterbody_n: Option<f64>,
    /// Total thrust \[N\].
    pub thrust_n: Option<f64>,
    /// Specific impulse \[s\].
    pub isp_s: Option<f64>,
    /// Dynamic pressure \[Pa\].
    pub dynamic_pressure_pa: f64,
    /// Rayleigh choking equivalence ratio.
    pub phi_choke: Option<f64>,
    /// Combustion mode (`None` unless the status is `ok`).
    pub mode: Option<EngineMode>,
    /// Unstart margin of the dual-mode isolator ([`EnginePoint::unstart_margin`]).
    pub unstart_margin: Option<f64>,
}

impl SweepRow {
    /// The row of a point.
    pub fn from_point(state: FlightState, p: &EnginePoint) -> Self {
        SweepRow {
            state,
            status: p.status,
            c_thrust_c: p.c_thrust_c,
            c_thrust_n: p.c_thrust_n,
            c_lift_e: p.c_lift_e,
            c_drag_e: p.c_drag_e,
            c_pitch_e: p.c_pitch_e,
            fuel_flow_kg_s: p.fuel_flow_kg_s,
            air_mass_flow_kg_s: p.air_mass_flow_kg_s,
            thrust_uninstalled_n: p.thrust_uninstalled_n,
            thrust_afterbody_n: p.thrust_afterbody_n,
            thrust_n: p.thrust_n,
            isp_s: p.isp_s,
            dynamic_pressure_pa: p.dynamic_pressure_pa,
            phi_choke: p.phi_choke,
            mode: p.mode,
            unstart_margin: p.unstart_margin,
        }
    }
}

fn row(engine: &Engine, axes: &SweepAxes, k: usize) -> Result<SweepRow> {
    let s = axes.state(k);
    engine
        .point_for_table(&s)
        .map(|p| SweepRow::from_point(s, &p))
}

/// Evaluates every grid point on the current rayon pool (the caller picks it with
/// `pool.install`); the first bad input in row order is the error.
pub fn sweep(engine: &Engine, axes: &SweepAxes) -> Result<Vec<SweepRow>> {
    #[cfg(feature = "rayon")]
    {
        (0..axes.len())
            .into_par_iter()
            .map(|k| row(engine, axes, k))
            .collect()
    }
    #[cfg(not(feature = "rayon"))]
    {
        sweep_serial(engine, axes)
    }
}

/// The same sweep on the calling thread.
pub fn sweep_serial(engine: &Engine, axes: &SweepAxes) -> Result<Vec<SweepRow>> {
    (0..axes.len()).map(|k| row(engine, axes, k)).collect()
}
