//! Simulation from trim: fixed-step RK4 (default 1 kHz) on the 12 states plus fuel used, a
//! controller sampled at every step (zero-order hold), input schedules (steps, doublets) added on
//! top, saturation to the model's control ranges, and stops as statuses: `ground`, `non_finite`,
//! `left_model_range` (Mach, α or β outside the model's validity), `limit_exceeded` (q or heating
//! above the given maxima), `left_atmosphere` (US76 range). Samples go to a sink at the log rate
//! (and at the stop), so a diverging run still logs up to where it diverged.

use crate::eom::{Controls, Evaluation, Extras, State, Vehicle6Dof, aero_angles, evaluate_with};
use crate::error::{Result, check_range};
use crate::integrate::rk4_step_from;
use crate::model::{ForceModel, Validity};

/// A controller: controls from time and state (called once per integration step).
pub trait Controller {
    /// The commanded controls at time `t_s` and state `x`.
    fn controls(&mut self, t_s: f64, x: &State) -> Controls;
}

/// Holds fixed controls (open loop).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct OpenLoop(pub Controls);

impl Controller for OpenLoop {
    fn controls(&mut self, _t_s: f64, _x: &State) -> Controls {
        self.0
    }
}

impl Controller for crate::lqr::LqrController {
    fn controls(&mut self, _t_s: f64, x: &State) -> Controls {
        self.law(x)
    }
}

impl<F: FnMut(f64, &State) -> Controls> Controller for F {
    fn controls(&mut self, t_s: f64, x: &State) -> Controls {
        self(t_s, x)
    }
}

/// Which input a schedule entry moves.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum InputChannel {
    /// Both elevons together (pitch).
    De,
    /// Elevons differentially (roll): δe1 += a, δe2 −= a.
    Da,
    /// Port elevon.
    De1,
    /// Starboard elevon.
    De2,
    /// Rudder.
    Dr,
    /// δT.
    Phi,
}

/// Shape of a schedule entry.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum InputShape {
    /// +amplitude for `duration_s` from `start_s` (duration ≤ 0: held to the end).
    Step,
    /// +amplitude for `duration_s/2`, then −amplitude for `duration_s/2`.
    Doublet,
}

/// One entry of an input schedule (added to the controller's output).
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct InputEvent {
    /// Input moved.
    pub channel: InputChannel,
    /// Shape.
    pub shape: InputShape,
    /// Start time \[s\].
    pub start_s: f64,
    /// Duration \[s\].
    pub duration_s: f64,
    /// Amplitude [rad for surfaces; δT units for `phi`].
    pub amplitude: f64,
}

impl InputEvent {
    /// The offset this entry adds at time `t`.
    pub fn value(&self, t: f64) -> f64 {
        let s = t - self.start_s;
        if s < 0.0 {
            return 0.0;
        }
        match self.shape {
            InputShape::Step => {
                if self.duration_s <= 0.0 || s < self.duration_s {
                    self.amplitude
                } else {
                    0.0
                }
            }
            InputShape::Doublet => {
                if s < 0.5 * self.duration_s {
                    self.amplitude
                } else if s < self.duration_s {
                    -self.amplitude
                } else {
                    0.0
                }
            }
        }
    }
}

/// A discrete 1-cosine vertical gust (the shape of the certification gusts, e.g. CS-25.341):
/// w(t) = (w_max/2)(1 − cos(2π (t − t₀)/T)) for t₀ ≤ t ≤ t₀ + T, zero otherwise; upward
/// positive. The force model sees the angle of attack α + w/V (small-angle: w ≪ V, as at any
/// hypersonic speed); the forces keep the still-air wind axes, which neglects a rotation of the
/// lift and drag by w/V (of order D w/V in the normal force). Weak point: a frozen gust in time,
/// not in space (the vehicle does not fly through a gust field).
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Gust {
    /// Start t₀ \[s\].
    pub start_s: f64,
    /// Duration T \[s\] (> 0).
    pub duration_s: f64,
    /// Peak vertical speed w_max [m/s] (upward positive).
    pub amplitude_m_s: f64,
}

impl Gust {
    /// The vertical gust speed w(t) [m/s].
    pub fn velocity(&self, t_s: f64) -> f64 {
        let s = t_s - self.start_s;
        if s < 0.0 || s > self.duration_s || self.duration_s <= 0.0 {
            return 0.0;
        }
        0.5 * self.amplitude_m_s * (1.0 - (2.0 * std::f64::consts::PI * s / self.duration_s).cos())
    }
}

/// A force model seen through a vertical gust: α shifted by `d_alpha_rad`.
struct Gusted<'a, M: ForceModel + ?Sized> {
    model: &'a M,
    d_alpha_rad: f64,
}

impl<M: ForceModel + ?Sized> ForceModel for Gusted<'_, M> {
    #[inline]
    fn coefficients(&self, x: &crate::model::ForceInputs) -> crate::model::ForceCoefficients {
        let mut y = *x;
        y.alpha_rad += self.d_alpha_rad;
        self.model.coefficients(&y)
    }
    fn airframe(&self) -> crate::model::AirframeData {
        self.model.airframe()
    }
    fn validity(&self) -> Validity {
        self.model.validity()
    }
    fn environment(&self) -> crate::environment::Environment {
        self.model.environment()
    }
}

/// Options of [`simulate`].
#[derive(Clone, Debug, PartialEq)]
pub struct SimOptions {
    /// Duration \[s\].
    pub duration_s: f64,
    /// Integration step \[s\] (default 1e-3).
    pub dt_s: f64,
    /// Log rate \[Hz\] (default 50).
    pub log_rate_hz: f64,
    /// Input schedule.
    pub inputs: Vec<InputEvent>,
    /// Vertical 1-cosine gusts (summed).
    pub gusts: Vec<Gust>,
    /// Stop when q exceeds this \[Pa\] (default 9e4, Eq. 49).
    pub q_max_pa: f64,
    /// Stop when heating exceeds this [W/m²] (default 7.9e5, Eq. 50).
    pub heating_max_w_m2: f64,
}

impl SimOptions {
    /// Checks every option: duration 0 to 1e6 s, step 1e-6 to 1 s, log rate 1e-3 to 1e6 Hz,
    /// the limits `q_max_pa` and `heating_max_w_m2` finite in 1e-3 to 1e12 (a stop that never
    /// fires is a large finite limit, never NaN or infinity), each input and gust finite.
    ///
    /// # Errors
    /// [`crate::Error::Invalid`] naming the first bad field, its value and its range.
    pub fn validate(&self) -> Result<()> {
        check_range("duration_s", self.duration_s, 0.0, 1e6, " s")?;
        check_range("dt_s", self.dt_s, 1e-6, 1.0, " s")?;
        check_range("log_rate_hz", self.log_rate_hz, 1e-3, 1e6, " Hz")?;
        check_range("q_max_pa", self.q_max_pa, 1e-3, 1e12, " Pa")?;
        check_range(
            "heating_max_w_m2",
            self.heating_max_w_m2,
            1e-3,
            1e12,
            " W/m²",
        )?;
        for i in &self.inputs {
            check_range("input start_s", i.start_s, 0.0, 1e6, " s")?;
            check_range("input duration_s", i.duration_s, -1e6, 1e6, " s")?;
            check_range("input amplitude", i.amplitude, -1e3, 1e3, "")?;
        }
        for g in &self.gusts {
            check_range("gust start_s", g.start_s, 0.0, 1e6, " s")?;
            check_range("gust duration_s", g.duration_s, 1e-3, 1e6, " s")?;
            check_range("gust amplitude_m_s", g.amplitude_m_s, -1e3, 1e3, " m/s")?;
        }
        Ok(())
    }
}

impl Default for SimOptions {
    fn default() -> Self {
        Self {
            duration_s: 10.0,
            dt_s: 1e-3,
            log_rate_hz: 50.0,
            inputs: Vec::new(),
            gusts: Vec::new(),
            q_max_pa: 9e4,
            heating_max_w_m2: 7.9e5,
        }
    }
}

/// How a simulation ended.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum SimStatus {
    /// Reached the duration.
    Completed,
    /// Altitude reached zero.
    Ground,
    /// A state became non-finite.
    NonFinite,
    /// Mach, α or β left the model's validity ranges.
    LeftModelRange,
    /// Dynamic pressure or heating exceeded its maximum.
    LimitExceeded,
    /// The altitude left the US76 range (above 86 km).
    LeftAtmosphere,
    /// The model has no value at the current point (a table model's hole).
    NoData,
    /// Reached the duration off its command: a commanded step whose final state is outside
    /// the tolerances of [`crate::tracking::TrackingReport::tracked`] (set on the summary by
    /// [`SimulationSummary::with_tracking`]; the reason in `detail`).
    NotTracked,
}

impl SimStatus {
    /// The serialized word.
    pub fn as_str(&self) -> &'static str {
        match self {
            Self::Completed => "completed",
            Self::Ground => "ground",
            Self::NonFinite => "non_finite",
            Self::LeftModelRange => "left_model_range",
            Self::LimitExceeded => "limit_exceeded",
            Self::LeftAtmosphere => "left_atmosphere",
            Self::NoData => "no_data",
            Self::NotTracked => "not_tracked",
        }
    }
}

/// One logged sample.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Sample {
    /// Time \[s\].
    pub t_s: f64,
    /// State.
    pub state: State,
    /// Applied (saturated) controls.
    pub controls: Controls,
    /// Everything the equations computed at this sample.
    pub eval: Evaluation,
    /// Fuel used since the start \[kg\].
    pub fuel_used_kg: f64,
}

/// Summary of a run.
#[derive(Clone, Debug, PartialEq)]
pub struct SimResult {
    /// Why it ended.
    pub status: SimStatus,
    /// Time of the last good state \[s\].
    pub t_end_s: f64,
    /// Final state.
    pub final_state: State,
    /// Integration steps taken.
    pub steps: usize,
    /// Samples passed to the sink.
    pub samples: usize,
    /// Largest |H − H0| over every step (not only the logged samples) \[m\].
    pub max_altitude_deviation_m: f64,
    /// Largest |V − V0| over every step [m/s].
    pub max_speed_deviation_m_s: f64,
    /// Fuel used \[kg\].
    pub fuel_used_kg: f64,
    /// Detail of the stop (which quantity left which range).
    pub detail: Option<String>,
    /// Where the run left the model's validity without stopping (the altitude; Mach, α and β
    /// stop it with `left_model_range`, and the controls are saturated to their ranges).
    pub warnings: Vec<String>,
}

/// The summary of a run that `ahv simulate --json` prints and `ahv.simulate` returns: `status`,
/// `t_end_s`, `steps`, `samples` (how many were logged), `max_altitude_deviation_m`,
/// `max_speed_deviation_m_s`, `fuel_used_kg`, `detail`, the `trim` the run started from and
/// `tracking` (a commanded step's command and errors at the end, `None` without one).
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct SimulationSummary {
    /// Why it ended (the contract's word).
    pub status: SimStatus,
    /// Time of the last good state \[s\].
    pub t_end_s: f64,
    /// Integration steps taken.
    pub steps: usize,
    /// Samples passed to the sink (logged).
    pub samples: usize,
    /// Largest |H − H0| over every step \[m\].
    pub max_altitude_deviation_m: f64,
    /// Largest |V − V0| over every step [m/s].
    pub max_speed_deviation_m_s: f64,
    /// Fuel used \[kg\].
    pub fuel_used_kg: f64,
    /// Detail of the stop (which quantity left which range), `None` for a full run.
    pub detail: Option<String>,
    /// The trim the run started from.
    pub trim: crate::trim::TrimReport,
    /// A commanded step's command and tracking errors at `t_end_s`
    /// ([`crate::scenario::TrackingController::report`]); `None` without a step.
    pub tracking: Option<crate::tracking::TrackingReport>,
    /// Where the run (and, prefixed `trim:`, the trim it started from) left the model's
    /// validity: the model extrapolates there. Empty inside.
    pub warnings: Vec<String>,
}

impl SimulationSummary {
    /// This summary with a commanded step's tracking report: a run that reached its duration
    /// but ended off its command becomes `not_tracked`, with the report's reason as `detail`.
    pub fn with_tracking(mut self, tracking: crate::tracking::TrackingReport) -> Self {
        if self.status == SimStatus::Completed && !tracking.tracked {
            self.status = SimStatus::NotTracked;
            self.detail = tracking.reason.clone();
        }
        self.tracking = Some(tracking);
        self
    }
}

impl SimResult {
    /// The summary of this run, started from `trim`.
    pub fn summary(&self, trim: &crate::trim::TrimResult) -> SimulationSummary {
        SimulationSummary {
            status: self.status,
            t_end_s: self.t_end_s,
            steps: self.steps,
            samples: self.samples,
            max_altitude_deviation_m: self.max_altitude_deviation_m,
            max_speed_deviation_m_s: self.max_speed_deviation_m_s,
            fuel_used_kg: self.fuel_used_kg,
            detail: self.detail.clone(),
            trim: trim.report(),
            tracking: None,
            warnings: trim
                .outside_validity
                .iter()
                .map(|w| format!("trim: {w}"))
                .chain(self.warnings.iter().cloned())
                .collect(),
        }
    }
}

/// `u` clamped to the control ranges of `v` (the model's validity); non-finite values pass.
fn saturate(v: &Validity, u: Controls) -> Controls {
    // max/min, not `clamp`: never a panic, whatever range a model brings (loaders check them).
    let cl = |x: f64, lo: f64, hi: f64| if x.is_finite() { x.max(lo).min(hi) } else { x };
    Controls {
        de1_rad: cl(u.de1_rad, v.de_rad.min, v.de_rad.max),
        de2_rad: cl(u.de2_rad, v.de_rad.min, v.de_rad.max),
        dr_rad: cl(u.dr_rad, v.dr_rad.min, v.dr_rad.max),
        phi: cl(u.phi, v.phi.min, v.phi.max),
    }
}

/// The 13 integrated rates of an evaluation: the 12 state derivatives and the fuel flow.
#[inline(always)]
fn stage(e: &Evaluation) -> [f64; 13] {
    let mut out = [0.0; 13];
    out[..12].copy_from_slice(&e.xdot.to_array());
    out[12] = e.fuel_flow_kg_s;
    out
}

/// Simulates from `x0` with `controller` plus the schedule; each sample goes to `sink`.
///
/// # Errors
/// Bad options ([`crate::Error::Invalid`]) and the sink's errors; physics stops are statuses.
pub fn simulate<M: ForceModel + ?Sized, C: Controller + ?Sized>(
    veh: &Vehicle6Dof,
    model: &M,
    x0: &State,
    controller: &mut C,
    opts: &SimOptions,
    sink: &mut dyn FnMut(&Sample) -> Result<()>,
) -> Result<SimResult> {
    opts.validate()?;
    let validity = model.validity();
    // The force evaluation at time t: through the gusts when there are any (without, the
    // model itself: the same bits as before gusts existed).
    let eval = |t: f64, x: &State, u: &Controls, extras: Extras| -> Result<Evaluation> {
        if opts.gusts.is_empty() {
            return evaluate_with(veh, model, x, u, extras);
        }
        let w: f64 = opts.gusts.iter().map(|g| g.velocity(t)).sum();
        let gusted = Gusted {
            model,
            d_alpha_rad: (w / x.v_m_s).atan(),
        };
        evaluate_with(veh, &gusted, x, u, extras)
    };
    let steps = (opts.duration_s / opts.dt_s).round() as usize;
    let log_every = ((1.0 / opts.log_rate_hz) / opts.dt_s).round().max(1.0) as usize;
    let h0 = veh.altitude_m(x0);
    let v0 = x0.v_m_s;
    let mut y = [0.0; 13];
    y[..12].copy_from_slice(&x0.to_array());
    let mut res = SimResult {
        status: SimStatus::Completed,
        t_end_s: 0.0,
        final_state: *x0,
        steps: 0,
        samples: 0,
        max_altitude_deviation_m: 0.0,
        max_speed_deviation_m_s: 0.0,
        fuel_used_kg: 0.0,
        detail: None,
        warnings: Vec::new(),
    };
    // The first time the altitude leaves the model's range, and its extreme outside.
    let mut altitude_out: Option<(f64, f64)> = None;
    // The checks after the state's own (finite, above ground: at the top of the loop).
    let check = |e: &Evaluation| -> Option<(SimStatus, String)> {
        if !(e.lift_n.is_finite() && e.drag_n.is_finite() && e.thrust_n.is_finite()) {
            return Some((
                SimStatus::NoData,
                format!(
                    "the model has no value at Mach {}, alpha_deg {} (a hole of a table model)",
                    e.mach,
                    e.angles.alpha_rad.to_degrees()
                ),
            ));
        }
        let a = &e.angles;
        for (name, val, iv, deg) in [
            ("mach", e.mach, validity.mach, false),
            ("alpha_deg", a.alpha_rad, validity.alpha_rad, true),
            ("beta_deg", a.beta_rad, validity.beta_rad, true),
        ] {
            if !iv.contains(val) {
                let f = |v: f64| if deg { v.to_degrees() } else { v };
                return Some((
                    SimStatus::LeftModelRange,
                    format!("{name} = {} outside {} to {}", f(val), f(iv.min), f(iv.max)),
                ));
            }
        }
        if e.dynamic_pressure_pa > opts.q_max_pa {
            return Some((
                SimStatus::LimitExceeded,
                format!(
                    "dynamic_pressure_pa = {} > {}",
                    e.dynamic_pressure_pa, opts.q_max_pa
                ),
            ));
        }
        if e.heating_w_m2 > opts.heating_max_w_m2 {
            return Some((
                SimStatus::LimitExceeded,
                format!(
                    "heating_w_m2 = {} > {}",
                    e.heating_w_m2, opts.heating_max_w_m2
                ),
            ));
        }
        None
    };
    for k in 0..=steps {
        let t = k as f64 * opts.dt_s;
        let x = State::from_array(&std::array::from_fn(|i| y[i]));
        if !x.is_finite() {
            res.status = SimStatus::NonFinite;
            res.detail = Some("a state is not finite".into());
            break;
        }
        let h = veh.altitude_m(&x);
        if h <= 0.0 {
            res.status = SimStatus::Ground;
            res.detail = Some(format!("altitude_m = {h}"));
            break;
        }
        if !validity.altitude_m.contains(h) {
            let mid = 0.5 * (validity.altitude_m.min + validity.altitude_m.max);
            altitude_out = Some(match altitude_out {
                None => (t, h),
                Some((t0, ext)) => (
                    t0,
                    if (h - mid).abs() > (ext - mid).abs() {
                        h
                    } else {
                        ext
                    },
                ),
            });
        }
        let mut u = controller.controls(t, &x).to_array();
        for ev in &opts.inputs {
            let d = ev.value(t);
            match ev.channel {
                InputChannel::De => {
                    u[0] += d;
                    u[1] += d;
                }
                InputChannel::Da => {
                    u[0] += d;
                    u[1] -= d;
                }
                InputChannel::De1 => u[0] += d,
                InputChannel::De2 => u[1] += d,
                InputChannel::Dr => u[2] += d,
                InputChannel::Phi => u[3] += d,
            }
        }
        let u = saturate(&validity, Controls::from_array(&u));
        // σ (an `atan2`) serves only the log: steps off the log grid skip it.
        let log_now = k % log_every == 0 || k == steps;
        let extras = if log_now {
            Extras::All
        } else {
            Extras::Heating
        };
        let mut e = match eval(t, &x, &u, extras) {
            Ok(e) => e,
            Err(err) => {
                res.status = SimStatus::LeftAtmosphere;
                res.detail = Some(err.to_string());
                break;
            }
        };
        let stop = check(&e);
        res.t_end_s = t;
        res.final_state = x;
        res.fuel_used_kg = y[12];
        res.max_altitude_deviation_m = res
            .max_altitude_deviation_m
            .max((veh.altitude_m(&x) - h0).abs());
        res.max_speed_deviation_m_s = res.max_speed_deviation_m_s.max((x.v_m_s - v0).abs());
        if log_now || stop.is_some() {
            if !log_now {
                // A stop off the log grid: its sample gets σ too.
                e.angles = aero_angles(&x);
            }
            sink(&Sample {
                t_s: t,
                state: x,
                controls: u,
                eval: e,
                fuel_used_kg: y[12],
            })?;
            res.samples += 1;
        }
        if let Some((s, d)) = stop {
            res.status = s;
            res.detail = Some(d);
            break;
        }
        if k == steps {
            break;
        }
        // Stages 2–4 of RK4: the derivatives only (heating enters none of them). The first
        // stage is `e`, already evaluated at (t, y) with these controls for the checks above:
        // the same function at the same point, so the same bits as evaluating it again.
        let mut f = |ts: f64, z: &[f64; 13]| -> Result<[f64; 13]> {
            let xs = State::from_array(&std::array::from_fn(|i| z[i]));
            Ok(stage(&eval(ts, &xs, &u, Extras::None)?))
        };
        match rk4_step_from(&mut f, t, &y, opts.dt_s, &stage(&e)) {
            Ok(yn) => y = yn,
            Err(err) => {
                res.status = if veh.environment.altitude_m(y[3]) < 1000.0 {
                    SimStatus::Ground
                } else {
                    SimStatus::LeftAtmosphere
                };
                res.detail = Some(err.to_string());
                break;
            }
        }
        res.steps += 1;
    }
    if let Some((t0, ext)) = altitude_out {
        let w = crate::model::OutsideValidity {
            quantity: "altitude_km",
            value: ext / 1000.0,
            range: crate::model::Interval::new(
                validity.altitude_m.min / 1000.0,
                validity.altitude_m.max / 1000.0,
            ),
        };
        res.warnings
            .push(format!("from t = {} s: {w}", crate::model::short(t0)));
    }
    Ok(res)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::cases::PaperEquations;
    use crate::eom::VehicleOptions;
    use crate::linearize::linearize;
    use crate::lqr::{LqrController, LqrWeights};
    use crate::trim::{TrimOptions, trim};

    fn p1() -> (Vehicle6Dof, PaperEquations, State, Controls) {
        let m = PaperEquations::default();
        let veh = Vehicle6Dof::from_model(&m, &VehicleOptions::default()).unwrap();
        let t = trim(&veh, &m, 1788.2, 24_400.0, &TrimOptions::default()).unwrap();
        (veh, m, t.state.unwrap(), t.controls.unwrap())
    }

    #[test]
    fn lqr_holds_cruise_for_60_s_with_doublet() {
        let (veh, m, x0, u0) = p1();
        let lin = linearize(&veh, &m, &x0, &u0).unwrap();
        let mut c = LqrController::design(&lin, &x0, &u0, &LqrWeights::default()).unwrap();
        assert!(c.closed_loop_eigenvalues.iter().all(|e| e.0 < 0.0));
        let opts = SimOptions {
            duration_s: 60.0,
            inputs: vec![InputEvent {
                channel: InputChannel::De,
                shape: InputShape::Doublet,
                start_s: 1.0,
                duration_s: 1.0,
                amplitude: 0.5f64.to_radians(),
            }],
            ..SimOptions::default()
        };
        let mut n = 0;
        let r = simulate(&veh, &m, &x0, &mut c, &opts, &mut |_| {
            n += 1;
            Ok(())
        })
        .unwrap();
        assert_eq!(r.status, SimStatus::Completed, "{:?}", r.detail);
        assert_eq!(n, 3001);
        assert!(
            r.max_altitude_deviation_m < 50.0,
            "{}",
            r.max_altitude_deviation_m
        );
        assert!(
            r.max_speed_deviation_m_s < 5.0,
            "{}",
            r.max_speed_deviation_m_s
        );
        // The doublet actually disturbed the flight.
        assert!(r.max_altitude_deviation_m > 1e-3);
        assert!(r.fuel_used_kg > 0.0);
        // Table 6's point 1 (24.4 km) lies below Table 3's altitudes (25-35 km): the run
        // says so from its first step, with the extreme altitude outside.
        assert_eq!(r.warnings.len(), 1, "{:?}", r.warnings);
        assert!(
            r.warnings[0].starts_with("from t = 0 s: altitude_km = 24.")
                && r.warnings[0].ends_with(
                    "outside the model's validity 25 to 35: the model extrapolates here"
                ),
            "{}",
            r.warnings[0]
        );
        // The same run on a model valid over every altitude has nothing to say.
        struct AllAltitudes(PaperEquations);
        impl ForceModel for AllAltitudes {
            fn coefficients(
                &self,
                x: &crate::model::ForceInputs,
            ) -> crate::model::ForceCoefficients {
                self.0.coefficients(x)
            }
            fn airframe(&self) -> crate::model::AirframeData {
                self.0.airframe()
            }
            fn validity(&self) -> Validity {
                Validity {
                    altitude_m: crate::model::Interval::new(0.0, 86_000.0),
                    ..self.0.validity()
                }
            }
        }
        let mut c = LqrController::design(&lin, &x0, &u0, &LqrWeights::default()).unwrap();
        let r = simulate(&veh, &AllAltitudes(m), &x0, &mut c, &opts, &mut |_| Ok(())).unwrap();
        assert_eq!(r.status, SimStatus::Completed);
        assert!(r.warnings.is_empty(), "{:?}", r.warnings);
    }

    #[test]
    fn one_cosine_gust_shape_and_response() {
        let g = Gust {
            start_s: 1.0,
            duration_s: 2.0,
            amplitude_m_s: 20.0,
        };
        // Closed form: zero at both ends and outside, the peak w_max at mid-gust, half at
        // the quarter points.
        assert_eq!(g.velocity(0.5), 0.0);
        assert_eq!(g.velocity(1.0), 0.0);
        assert!((g.velocity(2.0) - 20.0).abs() < 1e-12);
        assert!((g.velocity(1.5) - 10.0).abs() < 1e-12);
        assert!(g.velocity(3.0).abs() < 1e-12);
        assert_eq!(g.velocity(3.5), 0.0);
        // The model sees alpha + atan(w/V), exactly.
        let (veh, m, x0, u0) = p1();
        let gusted = Gusted {
            model: &m,
            d_alpha_rad: 0.01,
        };
        let x = crate::model::ForceInputs {
            mach: 6.0,
            alpha_rad: 0.03,
            ..Default::default()
        };
        let y = crate::model::ForceInputs {
            alpha_rad: 0.04,
            ..x
        };
        assert_eq!(gusted.coefficients(&x), m.coefficients(&y));
        // Closed loop: the LQR rides the gust out and the flight is disturbed (an upward gust
        // raises alpha: the vehicle climbs), within 50 m.
        let lin = linearize(&veh, &m, &x0, &u0).unwrap();
        let run = |gusts: Vec<Gust>| {
            let mut c = LqrController::design(&lin, &x0, &u0, &LqrWeights::default()).unwrap();
            let opts = SimOptions {
                duration_s: 20.0,
                gusts,
                ..SimOptions::default()
            };
            simulate(&veh, &m, &x0, &mut c, &opts, &mut |_| Ok(())).unwrap()
        };
        let calm = run(Vec::new());
        let r = run(vec![g]);
        assert_eq!(r.status, SimStatus::Completed, "{:?}", r.detail);
        assert!(r.max_altitude_deviation_m > 10.0 * calm.max_altitude_deviation_m.max(1e-3));
        assert!(
            r.max_altitude_deviation_m < 50.0,
            "{}",
            r.max_altitude_deviation_m
        );
        assert!(r.final_state.radius_m >= x0.radius_m - 50.0);
        // Bad gusts are input errors naming the field.
        let mut c = OpenLoop(u0);
        let opts = SimOptions {
            gusts: vec![Gust {
                duration_s: 0.0,
                ..g
            }],
            ..SimOptions::default()
        };
        let e = simulate(&veh, &m, &x0, &mut c, &opts, &mut |_| Ok(()))
            .unwrap_err()
            .to_string();
        assert!(e.contains("gust duration_s"), "{e}");
    }

    #[test]
    fn open_loop_diverges_and_stops_with_status() {
        let (veh, m, x0, u0) = p1();
        let opts = SimOptions {
            duration_s: 30.0,
            inputs: vec![InputEvent {
                channel: InputChannel::De,
                shape: InputShape::Step,
                start_s: 0.0,
                duration_s: 0.1,
                amplitude: 0.1f64.to_radians(),
            }],
            ..SimOptions::default()
        };
        let mut last = 0.0;
        let r = simulate(&veh, &m, &x0, &mut OpenLoop(u0), &opts, &mut |s| {
            last = s.t_s;
            Ok(())
        })
        .unwrap();
        assert_eq!(r.status, SimStatus::LeftModelRange, "{:?}", r.detail);
        assert!(r.t_end_s < 5.0 && r.t_end_s > 0.2, "{}", r.t_end_s);
        assert_eq!(last, r.t_end_s);
    }

    #[test]
    fn small_step_matches_linear_short_period_growth() {
        // Open loop, tiny elevator pulse: α grows like e^{5.5 t} (dynamics.md §7), so the ratio of
        // |Δα| between 1.0 s and 1.5 s is ≈ e^{0.5·5.516} = 15.8 (±10 %).
        let (veh, m, x0, u0) = p1();
        let opts = SimOptions {
            duration_s: 1.5,
            log_rate_hz: 1000.0,
            inputs: vec![InputEvent {
                channel: InputChannel::De,
                shape: InputShape::Step,
                start_s: 0.0,
                duration_s: 0.01,
                amplitude: 1e-6,
            }],
            ..SimOptions::default()
        };
        let a0 = crate::eom::aero_angles(&x0).alpha_rad;
        let mut da = Vec::new();
        simulate(&veh, &m, &x0, &mut OpenLoop(u0), &opts, &mut |s| {
            da.push((s.t_s, s.eval.angles.alpha_rad - a0));
            Ok(())
        })
        .unwrap();
        let at = |t: f64| da.iter().find(|p| (p.0 - t).abs() < 1e-9).unwrap().1;
        let ratio = at(1.5) / at(1.0);
        assert!(
            (ratio / (0.5f64 * 5.516).exp() - 1.0).abs() < 0.1,
            "{ratio}"
        );
    }

    #[test]
    fn schedule_shapes() {
        let d = InputEvent {
            channel: InputChannel::Dr,
            shape: InputShape::Doublet,
            start_s: 1.0,
            duration_s: 2.0,
            amplitude: 0.1,
        };
        assert_eq!(d.value(0.5), 0.0);
        assert_eq!(d.value(1.5), 0.1);
        assert_eq!(d.value(2.5), -0.1);
        assert_eq!(d.value(3.5), 0.0);
        let s = InputEvent {
            shape: InputShape::Step,
            duration_s: 0.0,
            ..d
        };
        assert_eq!(s.value(100.0), 0.1);
    }
}
