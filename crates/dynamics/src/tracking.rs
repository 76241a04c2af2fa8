//! What a run with a commanded step reports: the command at one time ([`Command`], logged on
//! `/ahv/command`) and how well the run tracked it ([`TrackingReport`], the `tracking` of a
//! simulation's summary). A leaf module (it imports nothing of the crate), so that the
//! simulation's summary can hold the report that the scenario's controller writes without an
//! import circle; `scenario` re-exports them under their old paths.

/// The command at one time (logged on `/ahv/command`).
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Command {
    /// Time \[s\].
    pub t_s: f64,
    /// Commanded altitude (the step's end value once it has started) \[m\].
    pub altitude_cmd_m: f64,
    /// Commanded speed \[m/s\].
    pub speed_cmd_m_s: f64,
    /// Altitude of the ramped reference the controller tracks \[m\].
    pub altitude_ref_m: f64,
    /// Speed of the ramped reference \[m/s\].
    pub speed_ref_m_s: f64,
}

/// How well a run tracked its command (`tracking` of
/// [`crate::simulate::SimulationSummary`]): the command at the end of the run and the errors
/// of the last state from it.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct TrackingReport {
    /// The command at the end of the run.
    #[serde(flatten)]
    pub command: Command,
    /// The duration of the reference's ramp used \[s\] (stretched to the excess power).
    pub ramp_s: f64,
    /// H − H_cmd at the end \[m\].
    pub altitude_error_m: f64,
    /// V − V_cmd at the end [m/s].
    pub speed_error_m_s: f64,
    /// Whether the run ended on its command: both errors from the command at the end within
    /// the tolerances. A completed run that is not is
    /// reported with the status `not_tracked` ([`crate::simulate::SimStatus::NotTracked`]).
    pub tracked: bool,
    /// The altitude tolerance: 5 % of |ΔH|, at least [`ALTITUDE_TOLERANCE_FLOOR_M`] \[m\].
    pub altitude_tolerance_m: f64,
    /// The speed tolerance: 5 % of |ΔV|, at least [`SPEED_TOLERANCE_FLOOR_M_S`] [m/s].
    pub speed_tolerance_m_s: f64,
    /// Why the run is not tracked (`None` when it is).
    pub reason: Option<String>,
}

/// The smallest altitude tolerance of [`TrackingReport::tracked`] \[m\].
pub const ALTITUDE_TOLERANCE_FLOOR_M: f64 = 10.0;
/// The smallest speed tolerance of [`TrackingReport::tracked`] [m/s].
pub const SPEED_TOLERANCE_FLOOR_M_S: f64 = 1.0;
