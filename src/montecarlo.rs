//! Seeded Monte Carlo over coefficient uncertainty: the built-in controller, designed on the
//! nominal model, flies `runs` dispersed copies of it from the nominal trim.
//!
//! Each run k draws four independent standard normal numbers ξ (Box–Muller on ChaCha8
//! uniforms seeded with `seed`, drawn in run order before any run starts, so the draws and the
//! results do not depend on the thread count) and flies the model with
//!
//! ```text
//! C_L' = C_L (1 + σ_L ξ_1),  C_D' = C_D (1 + σ_D ξ_2),  C_T' = C_T (1 + σ_T ξ_3),
//! C_m' = C_m + σ_m ξ_4
//! ```
//!
//! relative dispersions of the lift, drag and thrust coefficients and an absolute one of the
//! pitching moment (C_m is zero at trim, so a relative dispersion of it would not move the
//! trim). The controller and its reference are the nominal model's (`Control::Lqr` holds the
//! nominal trim; `Control::Track` tracks a commanded step): what a dispersion does to a
//! controller designed without it. The LQR has no integral action, so a dispersed run settles
//! with a steady altitude and speed error: the report's spread is that error (documented in
//! `docs/dynamics.md` §10).

use crate::pipeline::{Control, Error, FlightModel, Result, Step};
use ahv_dynamics::ForceModel;
use ahv_dynamics::environment::Environment;
use ahv_dynamics::lqr::{LqrController, LqrWeights};
use ahv_dynamics::model::{AirframeData, ForceCoefficients, ForceInputs, Validity};
use ahv_dynamics::simulate::{Controller, OpenLoop, SimOptions, SimStatus, simulate};
use ahv_dynamics::trim::TrimResult;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use rayon::prelude::*;

/// One-sigma dispersions: relative for C_L, C_D, C_T; absolute for C_m.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Dispersion {
    /// σ of C_L, relative.
    pub c_lift: f64,
    /// σ of C_D, relative.
    pub c_drag: f64,
    /// σ of C_T, relative.
    pub c_thrust: f64,
    /// σ of C_m, absolute.
    pub c_pitch: f64,
}

impl Dispersion {
    /// 5 % on C_L, C_D and C_T; 2e-4 on C_m (the order of the paper's fit error, Table 5):
    /// the front ends' defaults.
    pub const DEFAULT: Dispersion = Dispersion {
        c_lift: 0.05,
        c_drag: 0.05,
        c_thrust: 0.05,
        c_pitch: 2e-4,
    };
}

impl Default for Dispersion {
    /// [`Dispersion::DEFAULT`].
    fn default() -> Self {
        Dispersion::DEFAULT
    }
}

/// A model with its coefficients dispersed (see the module docs).
#[derive(Clone, Copy, Debug)]
pub struct Dispersed<'a, M: ForceModel + ?Sized> {
    /// The nominal model.
    pub model: &'a M,
    /// Factors of C_L, C_D, C_T.
    pub scale: [f64; 3],
    /// Offset of C_m.
    pub c_pitch_offset: f64,
}

impl<M: ForceModel + ?Sized> ForceModel for Dispersed<'_, M> {
    #[inline]
    fn coefficients(&self, x: &ForceInputs) -> ForceCoefficients {
        let c = self.model.coefficients(x);
        ForceCoefficients {
            c_lift: c.c_lift * self.scale[0],
            c_drag: c.c_drag * self.scale[1],
            c_thrust: c.c_thrust * self.scale[2],
            c_pitch: c.c_pitch + self.c_pitch_offset,
            ..c
        }
    }
    fn airframe(&self) -> AirframeData {
        self.model.airframe()
    }
    fn validity(&self) -> Validity {
        self.model.validity()
    }
    fn environment(&self) -> Environment {
        self.model.environment()
    }
}

/// One dispersed run.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct MonteCarloRun {
    /// Run index (0-based, the draw order).
    pub run: usize,
    /// The factor of C_L.
    pub c_lift_factor: f64,
    /// The factor of C_D.
    pub c_drag_factor: f64,
    /// The factor of C_T.
    pub c_thrust_factor: f64,
    /// The offset of C_m.
    pub c_pitch_offset: f64,
    /// How the run ended.
    pub status: SimStatus,
    /// Time of the last good state \[s\].
    pub t_end_s: f64,
    /// H − H_ref at the end \[m\]: H_ref the commanded altitude (a step) or the start's.
    pub altitude_error_m: f64,
    /// V − V_ref at the end [m/s].
    pub speed_error_m_s: f64,
    /// Largest |H − H0| \[m\].
    pub max_altitude_deviation_m: f64,
}

/// The summary of a Monte Carlo (what `ahv simulate --monte-carlo N --json` prints under
/// `monte_carlo`, and `ahv.simulate(monte_carlo=N)` returns).
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct MonteCarloReport {
    /// Number of runs.
    pub runs: usize,
    /// The seed of the draws.
    pub seed: u64,
    /// The one-sigma dispersions.
    pub sigma: Dispersion,
    /// Runs that reached the duration.
    pub completed: usize,
    /// Mean of the final altitude error over the completed runs \[m\] (`None` without any).
    pub altitude_error_mean_m: Option<f64>,
    /// Standard deviation (n − 1) of the final altitude error over the completed runs \[m\].
    pub altitude_error_std_m: Option<f64>,
    /// Largest |final altitude error| over the completed runs \[m\].
    pub altitude_error_max_abs_m: Option<f64>,
    /// Every run.
    pub cases: Vec<MonteCarloRun>,
}

/// Options of [`monte_carlo`].
#[derive(Clone, Debug, PartialEq)]
pub struct MonteCarloOptions {
    /// Number of runs (1 to 10 000).
    pub runs: usize,
    /// Seed of the draws.
    pub seed: u64,
    /// Dispersions.
    pub sigma: Dispersion,
    /// How the runs are controlled (designed on the nominal model).
    pub control: Control,
    /// Simulation options of every run.
    pub sim: SimOptions,
}

/// The (altitude, time) history of one run, for the dispersion plot: (t \[s\], H \[m\], V [m/s]).
pub type History = Vec<(f64, f64, f64)>;

/// Standard normal pairs by Box–Muller from uniforms in (0, 1].
fn normals(rng: &mut ChaCha8Rng, n: usize) -> Vec<f64> {
    let mut out = Vec::with_capacity(n + 1);
    while out.len() < n {
        let u1: f64 = 1.0 - rand::Rng::random::<f64>(rng);
        let u2: f64 = rand::Rng::random(rng);
        let r = (-2.0 * u1.ln()).sqrt();
        let a = 2.0 * std::f64::consts::PI * u2;
        out.push(r * a.cos());
        out.push(r * a.sin());
    }
    out.truncate(n);
    out
}

fn bad(field: &str, value: f64, allowed: &str) -> Error {
    Error {
        step: Step::Simulation,
        cause: ahv_dynamics::Error::Invalid {
            field: field.into(),
            value,
            allowed: allowed.into(),
        }
        .into(),
    }
}

impl MonteCarloOptions {
    /// Checks the options without running anything (front ends call it before they open a
    /// file): runs 1 to 10 000, each σ finite in \[0, 1\], the simulation options
    /// ([`ahv_dynamics::simulate::SimOptions::validate`]) and a commanded step's.
    ///
    /// # Errors
    /// Step `simulation`, naming the field.
    pub fn validate(&self) -> Result<()> {
        if !(1..=10_000).contains(&self.runs) {
            return Err(bad("monte_carlo runs", self.runs as f64, "1 to 10000"));
        }
        let s = self.sigma;
        for (f, v) in [
            ("sigma c_lift", s.c_lift),
            ("sigma c_drag", s.c_drag),
            ("sigma c_thrust", s.c_thrust),
            ("sigma c_pitch", s.c_pitch),
        ] {
            if !(v.is_finite() && (0.0..=1.0).contains(&v)) {
                return Err(bad(f, v, "a finite value in [0, 1]"));
            }
        }
        let wrap = Error::wrap(Step::Simulation);
        self.sim.validate().map_err(wrap)?;
        if let Control::Track(cmd) = self.control {
            cmd.validate().map_err(Error::wrap(Step::Simulation))?;
        }
        Ok(())
    }
}

/// The Monte Carlo of the module docs from the nominal trim `t` of `flight`, on the current
/// rayon pool (results in run order, the same for any thread count). With `keep`, each run's
/// logged (t, H, V) history is returned beside the report (for a dispersion plot).
///
/// # Errors
/// Step `simulation`: bad options (runs outside 1..=10 000, a negative or non-finite σ, a trim
/// without a state), the controller design's errors (e.g. a commanded point without a trim) and
/// the simulations' option errors.
pub fn monte_carlo(
    flight: &FlightModel,
    t: &TrimResult,
    opts: &MonteCarloOptions,
    keep: bool,
) -> Result<(MonteCarloReport, Vec<History>)> {
    opts.validate()?;
    let s = opts.sigma;
    let (Some(x0), Some(u0)) = (t.state, t.controls) else {
        return Err(bad(
            "trim",
            f64::NAN,
            &format!("a trimmed start (status {})", t.status.as_str()),
        ));
    };
    // The controller, designed once on the nominal model; every run flies a copy.
    enum Nominal {
        Lqr(LqrController),
        Track(Box<ahv_dynamics::scenario::TrackingController>),
        Open(OpenLoop),
    }
    let nominal = match opts.control {
        Control::Lqr => {
            let (_, lin) = flight.linearize(crate::pipeline::FlightPoint {
                speed_m_s: t.speed_m_s,
                altitude_km: t.altitude_m / 1e3,
            })?;
            Nominal::Lqr(
                LqrController::design(&lin, &x0, &u0, &LqrWeights::default())
                    .map_err(Error::wrap(Step::Simulation))?,
            )
        }
        Control::Track(cmd) => Nominal::Track(Box::new(flight.tracking(t, cmd)?)),
        Control::None => Nominal::Open(OpenLoop(u0)),
    };
    let mut rng = ChaCha8Rng::seed_from_u64(opts.seed);
    let xi = normals(&mut rng, 4 * opts.runs);
    let results: Vec<Result<(MonteCarloRun, History)>> = (0..opts.runs)
        .into_par_iter()
        .map(|k| {
            let z = &xi[4 * k..4 * k + 4];
            let model = Dispersed {
                model: &flight.model,
                scale: [
                    1.0 + s.c_lift * z[0],
                    1.0 + s.c_drag * z[1],
                    1.0 + s.c_thrust * z[2],
                ],
                c_pitch_offset: s.c_pitch * z[3],
            };
            let mut hist = History::new();
            let mut sink = |smp: &ahv_dynamics::simulate::Sample| {
                if keep {
                    hist.push((smp.t_s, smp.eval.altitude_m, smp.state.v_m_s));
                }
                Ok(())
            };
            let (res, reference) = match &nominal {
                Nominal::Lqr(c) => {
                    let mut c = c.clone();
                    let r = simulate(&flight.vehicle, &model, &x0, &mut c, &opts.sim, &mut sink);
                    (r, None)
                }
                Nominal::Track(c) => {
                    let mut c = (**c).clone();
                    let r = simulate(&flight.vehicle, &model, &x0, &mut c, &opts.sim, &mut sink);
                    (r, Some(c))
                }
                Nominal::Open(c) => {
                    let mut c = *c;
                    let r = simulate(
                        &flight.vehicle,
                        &model,
                        &x0,
                        &mut c as &mut dyn Controller,
                        &opts.sim,
                        &mut sink,
                    );
                    (r, None)
                }
            };
            let res = res.map_err(Error::wrap(Step::Simulation))?;
            let (h_ref, v_ref) = match &reference {
                Some(c) => {
                    let cmd = c.command(res.t_end_s);
                    (cmd.altitude_cmd_m, cmd.speed_cmd_m_s)
                }
                None => (t.altitude_m, t.speed_m_s),
            };
            Ok((
                MonteCarloRun {
                    run: k,
                    c_lift_factor: model.scale[0],
                    c_drag_factor: model.scale[1],
                    c_thrust_factor: model.scale[2],
                    c_pitch_offset: model.c_pitch_offset,
                    status: res.status,
                    t_end_s: res.t_end_s,
                    altitude_error_m: flight.vehicle.altitude_m(&res.final_state) - h_ref,
                    speed_error_m_s: res.final_state.v_m_s - v_ref,
                    max_altitude_deviation_m: res.max_altitude_deviation_m,
                },
                hist,
            ))
        })
        .collect();
    let mut cases = Vec::with_capacity(opts.runs);
    let mut histories = Vec::new();
    for r in results {
        let (c, h) = r?;
        cases.push(c);
        if keep {
            histories.push(h);
        }
    }
    let done: Vec<f64> = cases
        .iter()
        .filter(|c| c.status == SimStatus::Completed)
        .map(|c| c.altitude_error_m)
        .collect();
    let n = done.len();
    let mean = (n > 0).then(|| done.iter().sum::<f64>() / n as f64);
    let std = mean
        .filter(|_| n > 1)
        .map(|m| (done.iter().map(|e| (e - m) * (e - m)).sum::<f64>() / (n - 1) as f64).sqrt());
    let max_abs = done.iter().map(|e| e.abs()).reduce(f64::max);
    Ok((
        MonteCarloReport {
            runs: opts.runs,
            seed: opts.seed,
            sigma: s,
            completed: n,
            altitude_error_mean_m: mean,
            altitude_error_std_m: std,
            altitude_error_max_abs_m: max_abs,
            cases,
        },
        histories,
    ))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::pipeline::{FlightPoint, paper_flight};

    #[test]
    fn normals_have_unit_variance_and_are_seeded() {
        let mut a = ChaCha8Rng::seed_from_u64(7);
        let z = normals(&mut a, 20_000);
        let m = z.iter().sum::<f64>() / z.len() as f64;
        let v = z.iter().map(|x| (x - m) * (x - m)).sum::<f64>() / (z.len() - 1) as f64;
        // Standard errors: 1/sqrt(n) = 0.007 for the mean, sqrt(2/n) = 0.01 for the variance.
        assert!(m.abs() < 0.03, "{m}");
        assert!((v - 1.0).abs() < 0.04, "{v}");
        let mut b = ChaCha8Rng::seed_from_u64(7);
        assert_eq!(z[..10], normals(&mut b, 10)[..]);
    }

    #[test]
    fn zero_dispersion_is_the_nominal_run_and_threads_do_not_matter() {
        let f = paper_flight(&ahv_fit::Readings::default()).unwrap();
        let t = f.trim(FlightPoint::TABLE6[0]).unwrap();
        let sim = SimOptions {
            duration_s: 3.0,
            dt_s: 2e-3,
            log_rate_hz: 5.0,
            ..SimOptions::default()
        };
        let opts = MonteCarloOptions {
            runs: 3,
            seed: 1,
            sigma: Dispersion {
                c_lift: 0.0,
                c_drag: 0.0,
                c_thrust: 0.0,
                c_pitch: 0.0,
            },
            control: Control::Lqr,
            sim: sim.clone(),
        };
        let (r, _) = monte_carlo(&f, &t, &opts, false).unwrap();
        let mut nominal = None;
        let res = f
            .simulate_from(&t, Control::Lqr, &sim, &mut |_| Ok(()))
            .unwrap();
        for c in &r.cases {
            assert_eq!(c.status, res.status);
            assert_eq!(c.max_altitude_deviation_m, res.max_altitude_deviation_m);
            nominal.get_or_insert(c.altitude_error_m);
        }
        // Dispersed: the same report for one and two threads, bit for bit.
        let opts = MonteCarloOptions {
            sigma: Dispersion::default(),
            ..opts
        };
        let one = rayon::ThreadPoolBuilder::new()
            .num_threads(1)
            .build()
            .unwrap()
            .install(|| monte_carlo(&f, &t, &opts, true).unwrap());
        let two = rayon::ThreadPoolBuilder::new()
            .num_threads(2)
            .build()
            .unwrap()
            .install(|| monte_carlo(&f, &t, &opts, true).unwrap());
        assert_eq!(one, two);
        assert!(one.0.cases.iter().any(|c| c.c_lift_factor != 1.0));
        assert_eq!(one.1.len(), 3);
        let e = monte_carlo(&f, &t, &MonteCarloOptions { runs: 0, ..opts }, false).unwrap_err();
        assert!(e.to_string().contains("monte_carlo runs"), "{e}");
    }
}
