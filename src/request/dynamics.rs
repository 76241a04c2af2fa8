//! The options of the dynamics commands (`ahv trim|corridor|linearize|simulate` and the
//! wheel's functions of the same names): the vehicle switches and the heating model of Eq. 50,
//! the corridor's limits, and the simulation's controller, inputs, gusts, commanded step and
//! Monte Carlo, with their defaults.

use super::invalid;
use crate::error::InputError;
use crate::montecarlo::{Dispersion, MonteCarloOptions};
use crate::pipeline::{Control, FlightPoint};
use ahv_dynamics::corridor::CorridorOptions;
use ahv_dynamics::eom::{HeatingModel, VehicleOptions};
use ahv_dynamics::scenario::StepCommand;
use ahv_dynamics::simulate::{Gust, InputChannel, InputEvent, InputShape, SimOptions};
use ahv_dynamics::trim::TrimAxes;

/// Nose radius of the Sutton–Graves and Fay–Riddell heating rates when none is given \[m\].
pub const DEFAULT_NOSE_RADIUS_M: f64 = 0.1;
/// Eq. 49's maximum dynamic pressure \[Pa\].
pub const DEFAULT_Q_MAX_PA: f64 = 9e4;
/// Eq. 50's maximum heating \[W/m²\].
pub const DEFAULT_HEATING_MAX_W_M2: f64 = 7.9e5;
/// Integration step \[s\].
pub const DEFAULT_DT_S: f64 = 1e-3;
/// Log rate \[Hz\].
pub const DEFAULT_RATE_HZ: f64 = 50.0;
/// Time of a commanded step \[s\].
pub const DEFAULT_STEP_TIME_S: f64 = 5.0;
/// Ramp of the commanded step's reference \[s\].
pub const DEFAULT_RAMP_S: f64 = 20.0;
/// Seed of the Monte Carlo draws.
pub const DEFAULT_SEED: u64 = 1;

/// The heating rate of Eq. 50's limit.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum HeatingKind {
    /// The paper's power law dQ = 9.4369e-5 ρ^0.5 V^3.15 (alias `eq50`).
    #[default]
    PowerLaw,
    /// Sutton–Graves at the nose radius.
    SuttonGraves,
    /// Fay–Riddell (cold wall 300 K) at the nose radius.
    FayRiddell,
    /// Fay–Riddell at the nose radius of a vehicle configuration.
    Vehicle,
}

impl HeatingKind {
    /// The words, as the front ends take them.
    pub const WORDS: [&'static str; 4] = ["power-law", "sutton-graves", "fay-riddell", "vehicle"];

    /// The word of the kind.
    pub fn as_str(&self) -> &'static str {
        match self {
            HeatingKind::PowerLaw => "power-law",
            HeatingKind::SuttonGraves => "sutton-graves",
            HeatingKind::FayRiddell => "fay-riddell",
            HeatingKind::Vehicle => "vehicle",
        }
    }
}

impl std::str::FromStr for HeatingKind {
    type Err = InputError;
    /// `power-law` (or `eq50`), `sutton-graves`, `fay-riddell`, `vehicle`; `_` for `-` too.
    fn from_str(s: &str) -> Result<Self, InputError> {
        match s.replace('_', "-").as_str() {
            "power-law" | "eq50" => Ok(HeatingKind::PowerLaw),
            "sutton-graves" => Ok(HeatingKind::SuttonGraves),
            "fay-riddell" => Ok(HeatingKind::FayRiddell),
            "vehicle" => Ok(HeatingKind::Vehicle),
            _ => Err(invalid(
                "heating",
                format!("{s:?}"),
                "power-law (eq50), sutton-graves, fay-riddell or vehicle",
            )),
        }
    }
}

impl std::fmt::Display for HeatingKind {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.as_str())
    }
}

/// The trim's axes from their word: `full` (all six equations) or `longitudinal`.
///
/// # Errors
/// Any other word.
pub fn trim_axes(word: &str) -> Result<TrimAxes, InputError> {
    TrimAxes::WORDS
        .iter()
        .position(|w| *w == word)
        .map(|k| [TrimAxes::Full, TrimAxes::Longitudinal][k])
        .ok_or_else(|| invalid("axes", format!("{word:?}"), "full or longitudinal"))
}

/// The vehicle switches every dynamics command takes.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct VehicleRequest {
    /// Replaces the model's I_xz \[kg·m²\].
    pub ixz_kg_m2: Option<f64>,
    /// Accept a non-physical inertia tensor.
    pub allow_nonphysical_inertia: bool,
    /// Flip the sign of the model's side force.
    pub flip_side_force: bool,
    /// The heating rate of Eq. 50.
    pub heating: HeatingKind,
    /// Nose radius of the heating rate \[m\] (default [`DEFAULT_NOSE_RADIUS_M`]; with
    /// [`HeatingKind::Vehicle`] it replaces the vehicle's).
    pub nose_radius_m: Option<f64>,
}

impl VehicleRequest {
    /// The vehicle options; `vehicle_nose_radius_m` is the heating vehicle's nose radius
    /// (needed with [`HeatingKind::Vehicle`] only, where the front end reads the vehicle).
    ///
    /// # Errors
    /// A nose radius outside `ahv_geometry::bounds::NOSE_RADIUS_M`; with the vehicle's heating,
    /// a vehicle whose nose radius is not > 0 (a sharp nose has no stagnation heating).
    pub fn options(
        &self,
        vehicle_nose_radius_m: Option<f64>,
    ) -> Result<VehicleOptions, InputError> {
        let [r0, r1] = ahv_geometry::bounds::NOSE_RADIUS_M;
        if let Some(r) = self.nose_radius_m {
            super::within("nose_radius_m", r, r0, r1, " m")?;
        }
        let rn = self.nose_radius_m.unwrap_or(DEFAULT_NOSE_RADIUS_M);
        let heating = match self.heating {
            HeatingKind::PowerLaw => HeatingModel::default(),
            HeatingKind::SuttonGraves => HeatingModel::sutton_graves(rn),
            HeatingKind::FayRiddell => HeatingModel::fay_riddell(rn),
            HeatingKind::Vehicle => {
                let r = self
                    .nose_radius_m
                    .or(vehicle_nose_radius_m)
                    .unwrap_or(f64::NAN);
                if !(r.is_finite() && r > 0.0) {
                    return Err(InputError(format!(
                        "heating_vehicle: nose_radius_m = {r}: allowed > 0 m for the stagnation \
                         heating (or give nose_radius_m)"
                    )));
                }
                HeatingModel::fay_riddell(r)
            }
        };
        Ok(VehicleOptions {
            ixz_override_kg_m2: self.ixz_kg_m2,
            allow_nonphysical_inertia: self.allow_nonphysical_inertia,
            side_force_sign: if self.flip_side_force { -1.0 } else { 1.0 },
            transport_rate: false,
            heating,
        })
    }
}

/// The corridor's limits (Eqs. 49–50).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CorridorLimits {
    /// Eq. 49's maximum dynamic pressure \[Pa\].
    pub q_max_pa: f64,
    /// Eq. 50's maximum heating \[W/m²\].
    pub heating_max_w_m2: f64,
}

impl Default for CorridorLimits {
    fn default() -> Self {
        CorridorLimits {
            q_max_pa: DEFAULT_Q_MAX_PA,
            heating_max_w_m2: DEFAULT_HEATING_MAX_W_M2,
        }
    }
}

impl CorridorLimits {
    /// The corridor's options (the paper's longitudinal trim and these limits).
    ///
    /// # Errors
    /// A limit that is not finite and > 0.
    pub fn options(&self) -> Result<CorridorOptions, InputError> {
        for (field, v) in [
            ("q_max_pa", self.q_max_pa),
            ("heating_max_w_m2", self.heating_max_w_m2),
        ] {
            if !(v.is_finite() && v > 0.0) {
                return Err(invalid(field, v, "finite and > 0"));
            }
        }
        Ok(CorridorOptions {
            q_max_pa: self.q_max_pa,
            heating_max_w_m2: self.heating_max_w_m2,
            ..CorridorOptions::default()
        })
    }
}

/// The paper's Table 6 points as corridor checks (speed \[m/s\], altitude \[km\]): what
/// `--check paper` means.
pub fn table6_checks() -> Vec<(f64, f64)> {
    FlightPoint::TABLE6
        .iter()
        .map(|p| (p.speed_m_s, p.altitude_km))
        .collect()
}

/// Who flies a simulation.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum ControllerKind {
    /// The built-in LQR on the linearization at trim (it also tracks a commanded step).
    #[default]
    Lqr,
    /// Nobody: the trim controls held (open loop).
    None,
    /// A controller of the caller's (the wheel's Python callable).
    External,
}

impl std::str::FromStr for ControllerKind {
    type Err = InputError;
    /// `lqr` or `none`.
    fn from_str(s: &str) -> Result<Self, InputError> {
        match s {
            "lqr" => Ok(ControllerKind::Lqr),
            "none" => Ok(ControllerKind::None),
            _ => Err(invalid(
                "controller",
                format!("{s:?}"),
                "lqr (the built-in LQR) or none (open loop at the trim controls)",
            )),
        }
    }
}

/// One input of the schedule: `channel` (`de`, `da`, `de1`, `de2`, `dr`, `phi`) moved by
/// `amplitude` (degrees; δT units for `phi`) from `start_s` for `duration_s`, as a step or a
/// doublet.
///
/// # Errors
/// An unknown channel or a number that is not finite (the ranges are checked with the
/// simulation's options).
pub fn input_event(
    channel: &str,
    shape: InputShape,
    start_s: f64,
    duration_s: f64,
    amplitude: f64,
) -> Result<InputEvent, InputError> {
    let what = match shape {
        InputShape::Step => "step",
        InputShape::Doublet => "doublet",
    };
    let channel = match channel {
        "de" => InputChannel::De,
        "da" => InputChannel::Da,
        "de1" => InputChannel::De1,
        "de2" => InputChannel::De2,
        "dr" => InputChannel::Dr,
        "phi" => InputChannel::Phi,
        other => {
            return Err(invalid(
                &format!("{what} channel"),
                format!("{other:?}"),
                "de, da, de1, de2, dr or phi",
            ));
        }
    };
    for (f, v) in [
        ("start_s", start_s),
        ("duration_s", duration_s),
        ("amplitude", amplitude),
    ] {
        if !v.is_finite() {
            return Err(invalid(&format!("{what} {f}"), v, "a finite number"));
        }
    }
    Ok(InputEvent {
        channel,
        shape,
        start_s,
        duration_s,
        amplitude: if channel == InputChannel::Phi {
            amplitude
        } else {
            amplitude.to_radians()
        },
    })
}

/// A vertical 1−cos gust from `start_s` for `duration_s` of peak `amplitude_m_s` (upward
/// positive).
///
/// # Errors
/// A start < 0 s, a duration that is not > 0 s, or a number that is not finite.
pub fn gust(start_s: f64, duration_s: f64, amplitude_m_s: f64) -> Result<Gust, InputError> {
    if !(start_s.is_finite() && start_s >= 0.0) {
        return Err(invalid("gust start_s", start_s, "finite and >= 0 s"));
    }
    if !(duration_s.is_finite() && duration_s > 0.0) {
        return Err(invalid("gust duration_s", duration_s, "finite and > 0 s"));
    }
    if !amplitude_m_s.is_finite() {
        return Err(invalid(
            "gust amplitude_m_s",
            amplitude_m_s,
            "a finite number",
        ));
    }
    Ok(Gust {
        start_s,
        duration_s,
        amplitude_m_s,
    })
}

/// A simulation from the level trim, as `ahv simulate` and `ahv.simulate` take it.
#[derive(Clone, Debug, PartialEq)]
pub struct SimulateRequest {
    /// Duration \[s\].
    pub duration_s: f64,
    /// Integration step \[s\].
    pub dt_s: f64,
    /// Log rate \[Hz\].
    pub rate_hz: f64,
    /// Who flies.
    pub controller: ControllerKind,
    /// The input schedule ([`input_event`]).
    pub inputs: Vec<InputEvent>,
    /// Gusts ([`gust`]).
    pub gusts: Vec<Gust>,
    /// A commanded altitude step \[m\] (tracked by the LQR).
    pub altitude_step_m: Option<f64>,
    /// A commanded speed step \[m/s\] (tracked by the LQR).
    pub speed_step_m_s: Option<f64>,
    /// Time of the commanded step \[s\].
    pub step_time_s: f64,
    /// Ramp of the commanded step's reference \[s\].
    pub ramp_s: f64,
    /// Stop above this dynamic pressure \[Pa\].
    pub q_max_pa: f64,
    /// Stop above this heating \[W/m²\].
    pub heating_max_w_m2: f64,
    /// Monte Carlo runs about the nominal one.
    pub monte_carlo: Option<usize>,
    /// Seed of the Monte Carlo draws.
    pub seed: u64,
    /// Dispersions of the Monte Carlo.
    pub sigma: Dispersion,
}

impl SimulateRequest {
    /// A run of `duration_s` with every other option at its default.
    pub fn new(duration_s: f64) -> Self {
        SimulateRequest {
            duration_s,
            dt_s: DEFAULT_DT_S,
            rate_hz: DEFAULT_RATE_HZ,
            controller: ControllerKind::default(),
            inputs: Vec::new(),
            gusts: Vec::new(),
            altitude_step_m: None,
            speed_step_m_s: None,
            step_time_s: DEFAULT_STEP_TIME_S,
            ramp_s: DEFAULT_RAMP_S,
            q_max_pa: DEFAULT_Q_MAX_PA,
            heating_max_w_m2: DEFAULT_HEATING_MAX_W_M2,
            monte_carlo: None,
            seed: DEFAULT_SEED,
            sigma: Dispersion::default(),
        }
    }

    /// The simulation's options.
    pub fn sim_options(&self) -> SimOptions {
        SimOptions {
            duration_s: self.duration_s,
            dt_s: self.dt_s,
            log_rate_hz: self.rate_hz,
            inputs: self.inputs.clone(),
            gusts: self.gusts.clone(),
            q_max_pa: self.q_max_pa,
            heating_max_w_m2: self.heating_max_w_m2,
        }
    }

    /// The commanded step (its times even when no step is commanded, for validation).
    fn step_command(&self) -> StepCommand {
        StepCommand {
            altitude_step_m: self.altitude_step_m.unwrap_or(0.0),
            speed_step_m_s: self.speed_step_m_s.unwrap_or(0.0),
            step_time_s: self.step_time_s,
            ramp_s: self.ramp_s,
        }
    }

    /// How the built-in controller flies: `None` for an external controller.
    ///
    /// # Errors
    /// A commanded step without the built-in LQR, or Monte Carlo runs with an external
    /// controller.
    pub fn control(&self) -> Result<Option<Control>, InputError> {
        let step = self.altitude_step_m.is_some() || self.speed_step_m_s.is_some();
        if step && self.controller != ControllerKind::Lqr {
            return Err(InputError(
                "altitude_step_m / speed_step_m_s: a commanded step is tracked by the built-in \
                 LQR (controller lqr)"
                    .to_string(),
            ));
        }
        Ok(match self.controller {
            ControllerKind::Lqr if step => Some(Control::Track(self.step_command())),
            ControllerKind::Lqr => Some(Control::Lqr),
            ControllerKind::None => Some(Control::None),
            ControllerKind::External if self.monte_carlo.is_some() => {
                return Err(InputError(
                    "monte_carlo: the runs fly the built-in controller (controller lqr or none)"
                        .to_string(),
                ));
            }
            ControllerKind::External => None,
        })
    }

    /// The Monte Carlo's options (`None` without runs).
    ///
    /// # Errors
    /// As [`Self::control`].
    pub fn monte_carlo_options(&self) -> Result<Option<MonteCarloOptions>, InputError> {
        let Some(runs) = self.monte_carlo else {
            return Ok(None);
        };
        let control = self.control()?.unwrap_or(Control::Lqr);
        Ok(Some(MonteCarloOptions {
            runs,
            seed: self.seed,
            sigma: self.sigma,
            control,
            sim: self.sim_options(),
        }))
    }

    /// Checks every option before anything runs or a file opens (the step's times whether or
    /// not a step is commanded: a NaN is never silently unused).
    ///
    /// # Errors
    /// The first bad option, naming it.
    pub fn validate(&self) -> Result<(), InputError> {
        let bad = |e: &dyn std::fmt::Display| InputError(e.to_string());
        self.sim_options().validate().map_err(|e| bad(&e))?;
        self.step_command().validate().map_err(|e| bad(&e))?;
        self.control()?;
        if let Some(m) = self.monte_carlo_options()? {
            m.validate().map_err(|e| bad(&e))?;
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn heating_words_round_trip() {
        for w in HeatingKind::WORDS {
            assert_eq!(w.parse::<HeatingKind>().unwrap().as_str(), w);
        }
        assert_eq!(
            "eq50".parse::<HeatingKind>().unwrap(),
            HeatingKind::PowerLaw
        );
        assert_eq!(
            "fay_riddell".parse::<HeatingKind>().unwrap(),
            HeatingKind::FayRiddell
        );
        assert!(
            "hot"
                .parse::<HeatingKind>()
                .unwrap_err()
                .0
                .starts_with("heating = \"hot\"")
        );
    }

    #[test]
    fn trim_axes_words_round_trip() {
        for w in TrimAxes::WORDS {
            assert_eq!(trim_axes(w).unwrap().as_str(), w);
        }
        assert!(
            trim_axes("lateral")
                .unwrap_err()
                .0
                .starts_with("axes = \"lateral\"")
        );
    }

    #[test]
    fn a_nose_radius_out_of_range_is_named() {
        let r = VehicleRequest {
            nose_radius_m: Some(5000.0),
            heating: HeatingKind::FayRiddell,
            ..VehicleRequest::default()
        };
        assert_eq!(
            r.options(None).unwrap_err().0,
            "nose_radius_m = 5000: allowed 0.0001 to 10 m"
        );
        let v = VehicleRequest {
            heating: HeatingKind::Vehicle,
            ..VehicleRequest::default()
        };
        assert!(
            v.options(Some(0.0))
                .unwrap_err()
                .0
                .contains("nose_radius_m = 0")
        );
        assert!(v.options(Some(0.3)).is_ok());
    }

    #[test]
    fn a_step_needs_the_lqr_and_monte_carlo_a_built_in_controller() {
        let mut r = SimulateRequest::new(5.0);
        assert_eq!(r.control().unwrap(), Some(Control::Lqr));
        r.altitude_step_m = Some(100.0);
        assert!(matches!(r.control().unwrap(), Some(Control::Track(_))));
        r.controller = ControllerKind::None;
        assert!(r.control().unwrap_err().0.contains("commanded step"));
        r.altitude_step_m = None;
        r.controller = ControllerKind::External;
        r.monte_carlo = Some(3);
        assert!(r.control().unwrap_err().0.starts_with("monte_carlo"));
        r.monte_carlo = None;
        assert_eq!(r.control().unwrap(), None);
        r.step_time_s = f64::NAN;
        assert!(r.validate().unwrap_err().0.contains("step_time_s"));
    }

    #[test]
    fn inputs_and_gusts_are_checked() {
        let e = input_event("dx", InputShape::Step, 1.0, 0.5, 0.2)
            .unwrap_err()
            .0;
        assert!(e.starts_with("step channel = \"dx\""), "{e}");
        let de = input_event("de", InputShape::Doublet, 1.0, 0.5, 1.0).unwrap();
        assert!((de.amplitude - 1f64.to_radians()).abs() < 1e-15);
        assert_eq!(
            input_event("phi", InputShape::Step, 1.0, 0.5, 0.1)
                .unwrap()
                .amplitude,
            0.1
        );
        assert!(
            gust(-1.0, 1.0, 1.0)
                .unwrap_err()
                .0
                .starts_with("gust start_s = -1")
        );
        assert!(gust(0.0, 0.0, 1.0).is_err());
    }
}
