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
//! its first step.
//!
//! **The ramp is stretched to the vehicle's excess power.** The reference asks for the specific
//! energy change ΔE = ½(V_B² − V_A²) + g₀ΔH at the peak rate (π/2)ΔE/T_r. The vehicle can give
//! at most P₊ = V_A·V̇_max (and take at most P₋ = V_A·V̇_min) in level, pitch-balanced flight at
//! the start: V̇_max, V̇_min from [`level_acceleration_range`] (δT over its range, α and δe
//! solving μ̇ = q̇ = 0 inside their limits). The ramp used is
//! T_r = max(T_r,asked, (π/2)|ΔE| / (η|P±|)) with η = [`POWER_MARGIN`] = 0.5, so the reference
//! never asks for more than half the excess power the vehicle has. Why (issue 26): on the
//! paper's model the engine's pitching moment grows with δT, and the elevon that balances it
//! adds drag, so along the moment-balanced line the net axial force T − D rises from 0 at the
//! trim (δT 0.385, δe −2°) to a maximum of about 170 N (V̇ ≈ 0.25 m/s² for 671 kg) and falls back
//! to 0 at the second equilibrium (δT 0.777, δe −12.8°). A +20 m/s step on the 20 s ramp asks for
//! up to 1.57 m/s², six times that: the speed error grows, the LQR (designed where more δT means
//! more V̇) pushes δT past the maximum, where more throttle *decelerates* (elevon drag grows
//! faster than thrust), and the loop runs away to δT = 1, δe −18° and a climb, ending 57 m/s
//! below the command. Not integrator windup (there is no integrator) nor a wrong linearization
//! point (the gain is valid near the trim): a reference the vehicle cannot follow, with an
//! effectiveness that changes sign beyond the force maximum. With the stretched ramp the same
//! step is tracked (the test `speed_step_is_tracked`), over the longer time the physics needs. Because the end point is an equilibrium of the full nonlinear model, there
//! is no steady-state error from the feedforward (no integrator is needed when the model is the
//! one the controller was designed on); what remains is the transient. Weak points: the gain is
//! the initial trim's (no scheduling), so large steps (where the dynamics change) track worse, and
//! a model mismatch (a dispersed model, see the Monte Carlo item of issue 17: not done) would leave
//! a steady error without integral action.

use crate::eom::{Controls, G0_M_S2, State, Vehicle6Dof, derivatives};
use crate::error::{Error, Result};
use crate::linearize::linearize;
use crate::lqr::{LqrController, LqrWeights};
use crate::model::ForceModel;
use crate::simulate::Controller;
pub use crate::tracking::{
    ALTITUDE_TOLERANCE_FLOOR_M, Command, SPEED_TOLERANCE_FLOOR_M_S, TrackingReport,
};
use crate::trim::{TrimLimits, TrimOptions, TrimResult, TrimRoot, TrimStatus, trim, trim_state};

/// The share η of the vehicle's excess power that a commanded step's reference may ask for
/// (see the module docs).
pub const POWER_MARGIN: f64 = 0.5;

/// The range [V̇_min, V̇_max] of the level-flight acceleration \[m/s²\] at `speed_m_s`,
/// `altitude_m` with the pitch balanced: for δT on 41 points of its range, (α, δe) solving
/// μ̇ = 0, q̇ = 0 (β = δa = δr = 0; Newton with a central-difference Jacobian, by continuation
/// from the trim `start` up and down in δT), α and both elevons inside `limits`; V̇ of each
/// solution. `None` when no δT gives a solution. Weak point: a sampled range (41 points), the
/// continuation follows the branch of `start`.
pub fn level_acceleration_range<M: ForceModel + ?Sized>(
    veh: &Vehicle6Dof,
    model: &M,
    speed_m_s: f64,
    altitude_m: f64,
    start: &TrimRoot,
    limits: &TrimLimits,
) -> Option<(f64, f64)> {
    let r_planet = veh.environment.radius_m;
    let eval = |alpha: f64, de: f64, phi: f64| -> Option<State> {
        let root = TrimRoot {
            alpha_rad: alpha,
            beta_rad: 0.0,
            de_rad: de,
            da_rad: 0.0,
            dr_rad: 0.0,
            phi,
        };
        let (x, u) = trim_state(speed_m_s, altitude_m, r_planet, &root);
        derivatives(veh, model, &x, &u)
            .ok()
            .filter(|d| d.v_m_s.is_finite() && d.mu_rad.is_finite() && d.q_rad_s.is_finite())
    };
    let res = |d: &State| [d.mu_rad * speed_m_s / G0_M_S2, d.q_rad_s];
    // Newton on (α, δe) at fixed δT from `z`; the solution and its V̇.
    let solve = |phi: f64, mut z: [f64; 2]| -> Option<([f64; 2], f64)> {
        for _ in 0..30 {
            let d = eval(z[0], z[1], phi)?;
            let r = res(&d);
            if r[0].abs().max(r[1].abs()) < 1e-11 {
                let ok = limits.alpha_rad.contains(z[0]) && limits.de_rad.contains(z[1]);
                return ok.then_some((z, d.v_m_s));
            }
            let h = 1e-7;
            let mut j = [[0.0; 2]; 2];
            for k in 0..2 {
                let (mut zp, mut zm) = (z, z);
                zp[k] += h;
                zm[k] -= h;
                let rp = res(&eval(zp[0], zp[1], phi)?);
                let rm = res(&eval(zm[0], zm[1], phi)?);
                for i in 0..2 {
                    j[i][k] = (rp[i] - rm[i]) / (2.0 * h);
                }
            }
            let det = j[0][0] * j[1][1] - j[0][1] * j[1][0];
            if det.is_nan() || det.abs() <= 1e-300 {
                return None;
            }
            let dz0 = (r[0] * j[1][1] - r[1] * j[0][1]) / det;
            let dz1 = (j[0][0] * r[1] - j[1][0] * r[0]) / det;
            z = [z[0] - dz0, z[1] - dz1];
            if !(z[0].abs() < 1.0 && z[1].abs() < 1.5) {
                return None;
            }
        }
        None
    };
    let (lo, hi) = (limits.phi.min, limits.phi.max);
    let n = 40;
    let phis: Vec<f64> = (0..=n)
        .map(|k| lo + (hi - lo) * k as f64 / n as f64)
        .collect();
    let k0 = phis
        .iter()
        .position(|&p| p >= start.phi)
        .unwrap_or(n)
        .min(n);
    let mut acc: Vec<f64> = Vec::new();
    for dir in [1i64, -1] {
        let mut z = [start.alpha_rad, start.de_rad];
        let mut k = if dir > 0 { k0 as i64 } else { k0 as i64 - 1 };
        while (0..=n as i64).contains(&k) {
            match solve(phis[k as usize], z) {
                Some((zk, a)) => {
                    z = zk;
                    acc.push(a);
                }
                None => break,
            }
            k += dir;
        }
    }
    let max = acc.iter().copied().reduce(f64::max)?;
    let min = acc.iter().copied().reduce(f64::min)?;
    Some((min, max))
}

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
    /// The ramp asked for \[s\] (the one used, stretched to the excess power, is
    /// [`TrackingController::ramp_s`]).
    pub requested_ramp_s: f64,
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
        // The ramp stretched to the vehicle's excess power (module docs).
        let de = 0.5 * (v_b * v_b - start.speed_m_s * start.speed_m_s)
            + G0_M_S2 * command.altitude_step_m;
        let mut command = command;
        let requested_ramp_s = command.ramp_s;
        if de != 0.0
            && let Some(root) = start.root
            && let Some((a_min, a_max)) = level_acceleration_range(
                veh,
                model,
                start.speed_m_s,
                start.altitude_m,
                &root,
                &TrimLimits::default(),
            )
        {
            let p = start.speed_m_s * if de > 0.0 { a_max } else { a_min };
            if p * de > 0.0 {
                let need = 0.5 * std::f64::consts::PI * de.abs() / (POWER_MARGIN * p.abs());
                command.ramp_s = command.ramp_s.max(need);
            }
        }
        Ok(Self {
            lqr,
            command,
            requested_ramp_s,
            a: (xa, ua),
            b: (xb, ub),
            altitude_m: (start.altitude_m, h_b),
            target_trim: tb,
        })
    }

    /// The duration of the reference's ramp used \[s\]: the one asked for, stretched to the
    /// vehicle's excess power (module docs).
    pub fn ramp_s(&self) -> f64 {
        self.command.ramp_s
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
        let (h, v) = (veh.altitude_m(&res.final_state), res.final_state.v_m_s);
        let tol_h = (0.05 * self.command.altitude_step_m.abs()).max(ALTITUDE_TOLERANCE_FLOOR_M);
        let tol_v = (0.05 * self.command.speed_step_m_s.abs()).max(SPEED_TOLERANCE_FLOOR_M_S);
        let (dh, dv) = (h - command.altitude_cmd_m, v - command.speed_cmd_m_s);
        let mut off = Vec::new();
        if dh.is_nan() || dh.abs() > tol_h {
            off.push(format!(
                "H is {dh:+.1} m from the command {:.1} m (tolerance {tol_h} m)",
                command.altitude_cmd_m
            ));
        }
        if dv.is_nan() || dv.abs() > tol_v {
            off.push(format!(
                "V is {dv:+.2} m/s from the command {:.2} m/s (tolerance {tol_v} m/s)",
                command.speed_cmd_m_s
            ));
        }
        let ramp_end = self.command.step_time_s + self.command.ramp_s;
        if !off.is_empty() && res.t_end_s < ramp_end {
            off.push(format!(
                "the reference ramp ends at t = {ramp_end:.1} s (ramp {:.1} s, stretched to the \
                 vehicle's excess power from {:.1} s), after the run",
                self.command.ramp_s, self.requested_ramp_s
            ));
        }
        TrackingReport {
            command,
            ramp_s: self.command.ramp_s,
            altitude_error_m: h - command.altitude_cmd_m,
            speed_error_m_s: v - command.speed_cmd_m_s,
            tracked: off.is_empty(),
            altitude_tolerance_m: tol_h,
            speed_tolerance_m_s: tol_v,
            reason: (!off.is_empty())
                .then(|| format!("at t = {} s: {}", res.t_end_s, off.join("; "))),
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

    /// The paper model's excess power at Table 6 point 1 (module docs): the moment-balanced
    /// level acceleration peaks near 0.24 m/s² between the two equilibria (where it is 0).
    #[test]
    fn level_acceleration_range_of_the_paper_model() {
        let m = PaperEquations::default();
        let veh = Vehicle6Dof::from_model(&m, &VehicleOptions::default()).unwrap();
        let start = trim(&veh, &m, 1788.2, 24_400.0, &TrimOptions::default()).unwrap();
        let (lo, hi) = level_acceleration_range(
            &veh,
            &m,
            1788.2,
            24_400.0,
            &start.root.unwrap(),
            &TrimLimits::default(),
        )
        .unwrap();
        assert!(hi > 0.15 && hi < 0.35, "{hi}");
        assert!(lo < 0.0, "{lo}");
        // Below the force maximum: with the second equilibrium (δT 0.777) at the same speed,
        // V̇ at δT = 1 (moment balanced) is negative, so the maximum is interior.
        assert!(
            start.roots.iter().any(|r| (r.phi - 0.777).abs() < 0.01),
            "{:?}",
            start.roots
        );
    }

    /// Issue 26: the paper model at Table 6 point 1, +20 m/s commanded at 5 s, was lost on the
    /// 20 s ramp (δT 1, δe −18°, 57 m/s below the command after 60 s). With the ramp stretched
    /// to the excess power it ends on its command (within 1 m/s and 10 m), δT inside its range.
    #[test]
    fn speed_step_is_tracked() {
        let m = PaperEquations::default();
        let veh = Vehicle6Dof::from_model(&m, &VehicleOptions::default()).unwrap();
        let start = trim(&veh, &m, 1788.2, 24_400.0, &TrimOptions::default()).unwrap();
        let cmd = StepCommand {
            speed_step_m_s: 20.0,
            step_time_s: 5.0,
            ..StepCommand::default()
        };
        let mut c =
            TrackingController::design(&veh, &m, &start, cmd, &LqrWeights::default()).unwrap();
        assert!(c.ramp_s() > 150.0 && c.ramp_s() < 400.0, "{}", c.ramp_s());
        let opts = SimOptions {
            duration_s: 5.0 + c.ramp_s() + 30.0,
            dt_s: 4e-3,
            log_rate_hz: 1.0,
            ..SimOptions::default()
        };
        let x0 = start.state.unwrap();
        let mut max_phi = 0.0f64;
        let r = simulate(&veh, &m, &x0, &mut c, &opts, &mut |s| {
            max_phi = max_phi.max(s.controls.phi);
            Ok(())
        })
        .unwrap();
        assert_eq!(r.status.as_str(), "completed", "{:?}", r.detail);
        let rep = c.report(&veh, &r);
        assert!(rep.tracked, "{rep:?}");
        assert!(rep.speed_error_m_s.abs() < 1.0, "{rep:?}");
        assert!(rep.altitude_error_m.abs() < 10.0, "{rep:?}");
        assert!(max_phi < 1.0, "δT saturated: {max_phi}");
    }

    /// A run that stops short of its command is `not_tracked` in the summary, with the reason.
    #[test]
    fn a_run_off_its_command_is_not_tracked() {
        let m = PaperEquations::default();
        let veh = Vehicle6Dof::from_model(&m, &VehicleOptions::default()).unwrap();
        let start = trim(&veh, &m, 1788.2, 24_400.0, &TrimOptions::default()).unwrap();
        let cmd = StepCommand {
            altitude_step_m: 200.0,
            step_time_s: 0.5,
            ramp_s: 0.0,
            ..StepCommand::default()
        };
        let mut c =
            TrackingController::design(&veh, &m, &start, cmd, &LqrWeights::default()).unwrap();
        let opts = SimOptions {
            duration_s: 2.0,
            dt_s: 2e-3,
            log_rate_hz: 1.0,
            ..SimOptions::default()
        };
        let r = simulate(&veh, &m, &start.state.unwrap(), &mut c, &opts, &mut |_| {
            Ok(())
        })
        .unwrap();
        assert_eq!(r.status, crate::simulate::SimStatus::Completed);
        let s = r.summary(&start).with_tracking(c.report(&veh, &r));
        assert_eq!(s.status.as_str(), "not_tracked");
        let why = s.detail.unwrap();
        assert!(
            why.contains("H is") && why.contains("tolerance 10 m"),
            "{why}"
        );
        assert!(!s.tracking.unwrap().tracked);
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
