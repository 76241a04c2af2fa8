//! The grids the databases are computed on ([`AeroGrid`], [`EngineGrid`], [`range`]) and the
//! level-flight points ([`FlightPoint`]).

use super::*;
use ahv_aero::sweep::SweepAxes as AeroAxes;

/// Values on an axis from `start` to `stop` (included when it lies on the grid, to 1e-9 of a
/// step) in steps of `step`, each computed from its index (no accumulated drift): the range
/// syntax `START:STOP:STEP` of the command line. Empty when `step <= 0`, `stop < start` or a
/// bound is not finite.
pub fn range(start: f64, stop: f64, step: f64) -> Vec<f64> {
    if !(start.is_finite() && stop.is_finite() && step.is_finite()) || step <= 0.0 || stop < start {
        return Vec::new();
    }
    let n = ((stop - start) / step + 1e-9).floor() as usize;
    (0..=n).map(|k| start + k as f64 * step).collect()
}

pub(super) fn check_axis(axis: &'static str, v: &[f64]) -> Result<()> {
    let bad = |why: &str| Error {
        step: Step::Configuration,
        cause: Cause::Grid {
            axis,
            why: why.to_string(),
        },
    };
    if v.is_empty() {
        return Err(bad("no values"));
    }
    if v.iter().any(|x| !x.is_finite()) {
        return Err(bad("values must be finite"));
    }
    Ok(())
}

/// The axes of an aerodynamic database, in the interface's units (degrees). Rows run in the
/// nested order mach, alpha, beta, de1, de2, dr (Mach outermost).
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct AeroGrid {
    /// Mach numbers.
    pub mach: Vec<f64>,
    /// Angles of attack \[deg\].
    pub alpha_deg: Vec<f64>,
    /// Sideslip angles \[deg\].
    pub beta_deg: Vec<f64>,
    /// Left-wing deflections \[deg\].
    pub de1_deg: Vec<f64>,
    /// Right-wing deflections \[deg\].
    pub de2_deg: Vec<f64>,
    /// Tail deflections \[deg\].
    pub dr_deg: Vec<f64>,
}

/// Names of the aero axes, as columns.
pub const AERO_AXES: [&str; 6] = [
    "mach",
    "alpha_deg",
    "beta_deg",
    "de1_deg",
    "de2_deg",
    "dr_deg",
];

/// Names of the aero coefficient columns.
pub const AERO_COEFFICIENTS: [&str; 6] =
    ["c_lift", "c_drag", "c_side", "c_roll", "c_pitch", "c_yaw"];

impl AeroGrid {
    /// The paper's Table 3 at Mach 0.25, α 1°, β 1°, δe 5°, δr 5° (616 005 rows; `ahv aero
    /// sweep --preset paper`).
    pub fn paper() -> AeroGrid {
        AeroGrid {
            mach: range(5.0, 7.0, 0.25),
            alpha_deg: range(-2.0, 10.0, 1.0),
            beta_deg: range(-6.0, 6.0, 1.0),
            de1_deg: range(-20.0, 20.0, 5.0),
            de2_deg: range(-20.0, 20.0, 5.0),
            dr_deg: range(-10.0, 10.0, 5.0),
        }
    }

    /// Table 3's ranges on coarse steps (Mach 1, α 2°, β 3°, δe 10°, δr 10°: 3 675 rows), the
    /// grid of `ahv reproduce --quick` and of quick design studies.
    pub fn quick() -> AeroGrid {
        AeroGrid {
            mach: range(5.0, 7.0, 1.0),
            alpha_deg: range(-2.0, 10.0, 2.0),
            beta_deg: range(-6.0, 6.0, 3.0),
            de1_deg: range(-20.0, 20.0, 10.0),
            de2_deg: range(-20.0, 20.0, 10.0),
            dr_deg: range(-10.0, 10.0, 10.0),
        }
    }

    /// Between the two (Mach 0.5, α 1°, β 2°, δe 10°, δr 5°: 5 × 13 × 7 × 5 × 5 × 5 = 56 875
    /// rows), the grid of standard-fidelity design studies.
    pub fn standard() -> AeroGrid {
        AeroGrid {
            mach: range(5.0, 7.0, 0.5),
            alpha_deg: range(-2.0, 10.0, 1.0),
            beta_deg: range(-6.0, 6.0, 2.0),
            de1_deg: range(-20.0, 20.0, 10.0),
            de2_deg: range(-20.0, 20.0, 10.0),
            dr_deg: range(-10.0, 10.0, 5.0),
        }
    }

    /// The axes in order ([`AERO_AXES`]).
    pub fn axes(&self) -> [&[f64]; 6] {
        [
            &self.mach,
            &self.alpha_deg,
            &self.beta_deg,
            &self.de1_deg,
            &self.de2_deg,
            &self.dr_deg,
        ]
    }

    /// Number of rows (the product of the axis lengths).
    pub fn rows(&self) -> usize {
        self.axes().iter().map(|a| a.len()).product()
    }

    /// The sweep axes of `ahv-aero` (radians).
    pub fn sweep_axes(&self) -> AeroAxes {
        let r = |v: &[f64]| v.iter().map(|x| x.to_radians()).collect::<Vec<_>>();
        AeroAxes {
            mach: self.mach.clone(),
            alpha_rad: r(&self.alpha_deg),
            beta_rad: r(&self.beta_deg),
            de1_rad: r(&self.de1_deg),
            de2_rad: r(&self.de2_deg),
            dr_rad: r(&self.dr_deg),
        }
    }

    pub(super) fn check(&self) -> Result<()> {
        for (name, a) in AERO_AXES.iter().zip(self.axes()) {
            check_axis(name, a)?;
        }
        Ok(())
    }
}

/// The axes of an engine database, in the interface's units. Rows run in the nested order mach,
/// alpha, beta, altitude, phi (Mach outermost).
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct EngineGrid {
    /// Mach numbers.
    pub mach: Vec<f64>,
    /// Angles of attack \[deg\].
    pub alpha_deg: Vec<f64>,
    /// Sideslip angles \[deg\].
    pub beta_deg: Vec<f64>,
    /// Geometric altitudes \[km\].
    pub altitude_km: Vec<f64>,
    /// Fuel equivalence ratios δT.
    pub phi: Vec<f64>,
}

/// Names of the engine axes, as columns.
pub const ENGINE_AXES: [&str; 5] = ["mach", "alpha_deg", "beta_deg", "altitude_km", "phi"];

/// Names of the engine's optional value columns, in CSV order after `status`.
pub const ENGINE_VALUES: [&str; 13] = [
    "c_thrust_c",
    "c_thrust_n",
    "c_lift_e",
    "c_drag_e",
    "c_pitch_e",
    "fuel_flow_kg_s",
    "thrust_uninstalled_n",
    "thrust_afterbody_n",
    "thrust_n",
    "isp_s",
    "air_mass_flow_kg_s",
    "dynamic_pressure_pa",
    "phi_choke",
];

impl EngineGrid {
    /// Table 3's Mach, α and β ranges (β on 2° steps) over 20–36 km (Table 6's points lie
    /// below Table 3's 25 km) and δT 0–1 by 0.1: the engine database of `ahv reproduce`
    /// (81 081 rows).
    pub fn paper() -> EngineGrid {
        EngineGrid {
            mach: range(5.0, 7.0, 0.25),
            alpha_deg: range(-2.0, 10.0, 1.0),
            beta_deg: range(-6.0, 6.0, 2.0),
            altitude_km: range(20.0, 36.0, 2.0),
            phi: range(0.0, 1.0, 0.1),
        }
    }

    /// The same ranges on coarse steps (Mach 0.5, α 2°, β 6°, 5 km, δT 0.25: 2 100 rows).
    pub fn quick() -> EngineGrid {
        EngineGrid {
            mach: range(5.0, 7.0, 0.5),
            alpha_deg: range(-2.0, 10.0, 2.0),
            beta_deg: range(-6.0, 6.0, 6.0),
            altitude_km: range(20.0, 35.0, 5.0),
            phi: range(0.0, 1.0, 0.25),
        }
    }

    /// Between the two (Mach 0.5, α 1°, β 6°, 4 km over 20–36 km, δT 0.1: 10 725 rows), the
    /// grid of standard-fidelity design studies.
    pub fn standard() -> EngineGrid {
        EngineGrid {
            mach: range(5.0, 7.0, 0.5),
            alpha_deg: range(-2.0, 10.0, 1.0),
            beta_deg: range(-6.0, 6.0, 6.0),
            altitude_km: range(20.0, 36.0, 4.0),
            phi: range(0.0, 1.0, 0.1),
        }
    }

    /// The axes in order ([`ENGINE_AXES`]).
    pub fn axes(&self) -> [&[f64]; 5] {
        [
            &self.mach,
            &self.alpha_deg,
            &self.beta_deg,
            &self.altitude_km,
            &self.phi,
        ]
    }

    /// Number of rows.
    pub fn rows(&self) -> usize {
        self.axes().iter().map(|a| a.len()).product()
    }

    /// The sweep axes of `ahv-scramjet` (radians, metres).
    pub fn sweep_axes(&self) -> ahv_scramjet::SweepAxes {
        ahv_scramjet::SweepAxes {
            mach: self.mach.clone(),
            alpha_rad: self.alpha_deg.iter().map(|d| d.to_radians()).collect(),
            beta_rad: self.beta_deg.iter().map(|d| d.to_radians()).collect(),
            altitude_m: self.altitude_km.iter().map(|h| h * 1e3).collect(),
            phi: self.phi.clone(),
        }
    }

    pub(super) fn check(&self) -> Result<()> {
        for (name, a) in ENGINE_AXES.iter().zip(self.axes()) {
            check_axis(name, a)?;
        }
        Ok(())
    }
}

/// A flight condition of level cruise.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct FlightPoint {
    /// Speed \[m/s\].
    pub speed_m_s: f64,
    /// Geometric altitude \[km\].
    pub altitude_km: f64,
}

impl FlightPoint {
    /// The paper's Table 6 flight points.
    pub const TABLE6: [FlightPoint; 3] = [
        FlightPoint {
            speed_m_s: 1788.2,
            altitude_km: 24.4,
        },
        FlightPoint {
            speed_m_s: 1812.7,
            altitude_km: 24.4,
        },
        FlightPoint {
            speed_m_s: 1963.8,
            altitude_km: 30.5,
        },
    ];
}
