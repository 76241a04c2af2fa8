//! Scenarios: commanded altitude and speed steps, tracked by the built-in LQR controller with
//! **reference feedforward**.
//!
//! A step of ΔH in altitude and ΔV in speed at time t₀ commands the level cruise at
//! (V₀ + ΔV, H₀ + ΔH). The controller trims the vehicle there too (the same trim as `ahv trim`),
//! giving the commanded equilibrium (x_B, u_B) beside the initial one (x_A, u_A), and tracks the
//! reference
//!
//! ```text
//! x_ref(t) = x_A + s(t) (x_B − x_A),   u_ref(t) = u_A + s(t) (u_B − u_A),
//! s(t) = 0 for t < t₀,  ½(1 − cos(π (t − t₀)/T_r)) for t₀ ≤ t < t₀ + T_r,  1 after,
//! u = u_ref − K T (x − x_ref)
//! ```
//!
//! with the LQR gain K designed at the initial trim ([`crate::lqr`]) and the 1-cosine ramp of
//! T_r seconds (default 20 s), so that the commanded change does not saturate the controls on
//! its first step. Because the end point is an equilibrium of the full nonlinear model, there
//! is no steady-state error from the feedforward (no integrator is needed when the model is the
//! one the controller was designed on); what remains is the transient. Weak points: the gain is
//! the initial trim's (no scheduling), so large steps (where the dynamics change) track worse, and
//! a model mismatch (a dispersed model, see the Monte Carlo item of issue 17: not done) would leave
//! a steady error without integral action.

use crate::eom::{Controls, State, Vehicle6Dof};
use crate::error::{Error, Result};
use crate::linearize::linearize;
use crate::lqr::{LqrController, LqrWeights};
use crate::model::ForceModel;
use crate::simulate::Controller;
use crate::trim::{TrimOptions, TrimResult, TrimStatus, trim};

/// A commanded step.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct StepCommand {
    /// Altitude change ΔH \[m\].
    pub altitude_step_m: f64,
    /// Speed change ΔV \[m/s\].
    pub speed_step_m_s: f64,
    /// Time of the step t₀ \[s\].
    pub step_time_s: f64,
    /// Duration of the 1-cosine ramp of the reference T_r \[s\] (0: a sharp step).
    pub ramp_s: f64,
}

impl Default for StepCommand {
    fn default() -> Self {
        Self {
            altitude_step_m: 0.0,
            speed_step_m_s: 0.0,
            step_time_s: 5.0,
            ramp_s: 20.0,
        }
    }
}

impl StepCommand {
    /// Checks the command: finite steps, times (`step_time_s`, `ramp_s`) finite and ≥ 0 s.
    ///
    /// # Errors
    /// [`Error::Invalid`] naming the field.
    pub fn validate(&self) -> Result<()> {
        for (f, v) in [
            ("altitude_step_m", self.altitude_step_m),
            ("speed_step_m_s", self.speed_step_m_s),
            ("step_time_s", self.step_time_s),
            ("ramp_s", self.ramp_s),
        ] {
            if !v.is_finite() || ((f == "ramp_s" || f == "step_time_s") && v < 0.0) {
                return Err(Error::Invalid {
                    field: f.into(),
                    value: v,
                    allowed: "a finite value (times ≥ 0 s)".into(),
                });
            }
        }
        Ok(())
    }

    /// The blend s(t) ∈ [0, 1] (see the module docs).
    pub fn blend(&self, t_s: f64) -> f64 {
        let s = t_s - self.step_time_s;
        if s < 0.0 {
            0.0
        } else if self.ramp_s <= 0.0 || s >= self.ramp_s {
            1.0
        } else {
            0.5 * (1.0 - (std::f64::consts::PI * s / self.ramp_s).cos())
        }
    }
}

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
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub struct TrackingReport {
    /// The command at the end of the run.
    #[serde(flatten)]
    pub command: Command,
    /// H − H_cmd at the end \[m\].
    pub altitude_error_m: f64,
    /// V − V_cmd at the end [m/s].
    pub speed_error_m_s: f64,
}

/// The tracking controller of the module docs.
#[derive(Clone, Debug, PartialEq)]
pub struct TrackingController {
    lqr: LqrController,
    command: StepCommand,
    a: (State, Controls),
    b: (State, Controls),
    /// Altitude of the start and of the commanded point \[m\].
    altitude_m: (f64, f64),
    /// The trim at the commanded point.
    pub target_trim: TrimResult,
}

fn lerp(a: f64, b: f64, s: f64) -> f64 {
    a + s * (b - a)
}

impl TrackingController {
    /// Designs the controller: the LQR at the start trim (`start`, which must be trimmed) and
    /// the trim at the commanded point.
    ///
    /// # Errors
    /// [`Error::Invalid`] for a non-finite command, a start that is not trimmed, or a commanded
    /// point that does not trim (its status named); the errors of the LQR design.
    pub fn design<M: ForceModel + ?Sized>(
        veh: &Vehicle6Dof,
        model: &M,
        start: &TrimResult,
        command: StepCommand,
        weights: &LqrWeights,
    ) -> Result<Self> {
        command.validate()?;
        let (Some(xa), Some(ua)) = (start.state, start.controls) else {
            return Err(Error::Invalid {
                field: "start trim".into(),
                value: f64::NAN,
                allowed: format!("a trimmed start (status {})", start.status.as_str()),
            });
        };
        let h_b = start.altitude_m + command.altitude_step_m;
        let v_b = start.speed_m_s + command.speed_step_m_s;
        let opts = TrimOptions {
            initial_guess: start.root.map(|r| (r.alpha_rad, r.de_rad, r.phi)),
            ..TrimOptions::default()
        };
        let tb = trim(veh, model, v_b, h_b, &opts)?;
        let (Some(xb), Some(ub), TrimStatus::Trimmed) = (tb.state, tb.controls, tb.status) else {
            return Err(Error::Invalid {
                field: "altitude_step_m / speed_step_m_s".into(),
                value: command.altitude_step_m,
                allowed: format!(
                    "a commanded point that trims: at {v_b} m/s, {} km the trim status is {}",
                    h_b / 1000.0,
                    tb.status.as_str()
                ),
            });
        };
        let lin = linearize(veh, model, &xa, &ua)?;
        let lqr = LqrController::design(&lin, &xa, &ua, weights)?;
        Ok(Self {
            lqr,
            command,
            a: (xa, ua),
            b: (xb, ub),
            altitude_m: (start.altitude_m, h_b),
            target_trim: tb,
        })
    }

    /// The reference (state, controls) at `t_s`.
    pub fn reference(&self, t_s: f64) -> (State, Controls) {
        let s = self.command.blend(t_s);
        let (xa, xb) = (self.a.0.to_array(), self.b.0.to_array());
        let (ua, ub) = (self.a.1.to_array(), self.b.1.to_array());
        (
            State::from_array(&std::array::from_fn(|i| lerp(xa[i], xb[i], s))),
            Controls::from_array(&std::array::from_fn(|i| lerp(ua[i], ub[i], s))),
        )
    }

    /// The command at `t_s`.
    pub fn command(&self, t_s: f64) -> Command {
        let on = t_s >= self.command.step_time_s;
        let s = self.command.blend(t_s);
        let (ha, hb) = self.altitude_m;
        let (va, vb) = (self.a.0.v_m_s, self.b.0.v_m_s);
        Command {
            t_s,
            altitude_cmd_m: if on { hb } else { ha },
            speed_cmd_m_s: if on { vb } else { va },
            altitude_ref_m: lerp(ha, hb, s),
            speed_ref_m_s: lerp(va, vb, s),
        }
    }
}

impl TrackingController {
    /// The tracking report of a run `res` of this controller on `veh`.
    pub fn report(&self, veh: &Vehicle6Dof, res: &crate::simulate::SimResult) -> TrackingReport {
        let command = self.command(res.t_end_s);
        TrackingReport {
            command,
            altitude_error_m: veh.altitude_m(&res.final_state) - command.altitude_cmd_m,
            speed_error_m_s: res.final_state.v_m_s - command.speed_cmd_m_s,
        }
    }
}

impl Controller for TrackingController {
    fn controls(&mut self, t_s: f64, x: &State) -> Controls {
        let (xr, ur) = self.reference(t_s);
        self.lqr.x_trim = xr;
        self.lqr.u_trim = ur;
        self.lqr.law(x)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::cases::PaperEquations;
    use crate::eom::VehicleOptions;
    use crate::simulate::{SimOptions, simulate};

    #[test]
    fn blend_is_a_one_cosine_ramp() {
        let c = StepCommand {
            step_time_s: 2.0,
            ramp_s: 10.0,
            ..StepCommand::default()
        };
        assert_eq!(c.blend(1.9), 0.0);
        assert_eq!(c.blend(2.0), 0.0);
        assert!((c.blend(7.0) - 0.5).abs() < 1e-15);
        assert_eq!(c.blend(12.0), 1.0);
        assert_eq!(c.blend(100.0), 1.0);
    }

    /// The paper model at Table 6 point 1: a 200 m climb commanded at 2 s is tracked, the
    /// altitude within 5 % of the step 60 s after it (the issue's acceptance figure).
    #[test]
    fn altitude_step_is_tracked_within_5_percent_after_60_s() {
        let m = PaperEquations::default();
        let veh = Vehicle6Dof::from_model(&m, &VehicleOptions::default()).unwrap();
        let start = trim(&veh, &m, 1788.2, 24_400.0, &TrimOptions::default()).unwrap();
        let cmd = StepCommand {
            altitude_step_m: 200.0,
            step_time_s: 2.0,
            ..StepCommand::default()
        };
        let mut c =
            TrackingController::design(&veh, &m, &start, cmd, &LqrWeights::default()).unwrap();
        let opts = SimOptions {
            duration_s: 62.0,
            dt_s: 2e-3,
            log_rate_hz: 1.0,
            ..SimOptions::default()
        };
        let x0 = start.state.unwrap();
        let mut last = None;
        let r = simulate(&veh, &m, &x0, &mut c, &opts, &mut |s| {
            last = Some(*s);
            Ok(())
        })
        .unwrap();
        assert_eq!(r.status.as_str(), "completed", "{:?}", r.detail);
        let s = last.unwrap();
        let dh = s.eval.altitude_m - 24_400.0;
        assert!((dh - 200.0).abs() < 10.0, "ΔH {dh} m at t = {}", s.t_s);
        let cm = c.command(s.t_s);
        assert_eq!(cm.altitude_cmd_m, 24_600.0);
        assert_eq!(cm.altitude_ref_m, 24_600.0);
    }

    #[test]
    fn untrimmable_command_is_an_error_naming_the_status() {
        let m = PaperEquations::default();
        let veh = Vehicle6Dof::from_model(&m, &VehicleOptions::default()).unwrap();
        let start = trim(&veh, &m, 1788.2, 24_400.0, &TrimOptions::default()).unwrap();
        let cmd = StepCommand {
            altitude_step_m: 6000.0,
            ..StepCommand::default()
        };
        let e = TrackingController::design(&veh, &m, &start, cmd, &LqrWeights::default())
            .unwrap_err()
            .to_string();
        assert!(e.contains("no_equilibrium") || e.contains("limit_"), "{e}");
    }
}
