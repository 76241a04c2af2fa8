//! Integrators: classical fixed-step RK4 and adaptive Dormand–Prince 5(4) with its continuous
//! extension (Hairer, Nørsett & Wanner, *Solving ODEs I*, §II.5–6, `dopri5` dense output) and
//! event location by bisection on the dense output.
//!
//! Both work on `[f64; N]` with a right-hand side `f(t, y) -> Result<[f64; N], E>`; an `Err` from
//! the right-hand side (e.g. leaving the atmosphere) is a stop, not a panic. Events are
//! predicates `stop(t, y) -> Option<S>` checked after every accepted step; the first time the
//! predicate holds is located to 1e-10 s on the dense output.

/// One classical RK4 step of size `h` from `(t, y)`.
///
/// # Errors
/// The right-hand side's error, at the first stage that fails.
pub fn rk4_step<const N: usize, E>(
    f: &mut impl FnMut(f64, &[f64; N]) -> Result<[f64; N], E>,
    t: f64,
    y: &[f64; N],
    h: f64,
) -> Result<[f64; N], E> {
    let k1 = f(t, y)?;
    rk4_step_from(f, t, y, h, &k1)
}

/// [`rk4_step`] with the first stage `k1 = f(t, y)` already known (a caller that evaluated the
/// right-hand side at `(t, y)` anyway, e.g. for its checks, saves one of the four evaluations).
/// The same operations in the same order as [`rk4_step`]: the same bits for the same `k1`.
///
/// # Errors
/// The right-hand side's error, at the first of stages 2–4 that fails.
pub fn rk4_step_from<const N: usize, E>(
    f: &mut impl FnMut(f64, &[f64; N]) -> Result<[f64; N], E>,
    t: f64,
    y: &[f64; N],
    h: f64,
    k1: &[f64; N],
) -> Result<[f64; N], E> {
    let k1 = *k1;
    let k2 = f(t + 0.5 * h, &axpy(y, 0.5 * h, &k1))?;
    let k3 = f(t + 0.5 * h, &axpy(y, 0.5 * h, &k2))?;
    let k4 = f(t + h, &axpy(y, h, &k3))?;
    let mut out = *y;
    for i in 0..N {
        out[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
    }
    Ok(out)
}

fn axpy<const N: usize>(y: &[f64; N], a: f64, k: &[f64; N]) -> [f64; N] {
    let mut out = *y;
    for i in 0..N {
        out[i] += a * k[i];
    }
    out
}

/// Integrates with `steps` RK4 steps of size `(t_end − t0)/steps`; times from the step index.
///
/// # Errors
/// The right-hand side's error.
pub fn rk4<const N: usize, E>(
    mut f: impl FnMut(f64, &[f64; N]) -> Result<[f64; N], E>,
    t0: f64,
    y0: [f64; N],
    t_end: f64,
    steps: usize,
) -> Result<[f64; N], E> {
    let h = (t_end - t0) / steps.max(1) as f64;
    let mut y = y0;
    for k in 0..steps.max(1) {
        y = rk4_step(&mut f, t0 + k as f64 * h, &y, h)?;
    }
    Ok(y)
}

/// Options of [`dopri5`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Dopri5Options {
    /// Relative tolerance.
    pub rtol: f64,
    /// Absolute tolerance.
    pub atol: f64,
    /// First step size (0: automatic, 1e-3 of the span).
    pub h0: f64,
    /// Largest step size.
    pub h_max: f64,
    /// Largest number of steps (accepted + rejected).
    pub max_steps: usize,
}

impl Default for Dopri5Options {
    fn default() -> Self {
        Self {
            rtol: 1e-9,
            atol: 1e-12,
            h0: 0.0,
            h_max: f64::INFINITY,
            max_steps: 1_000_000,
        }
    }
}

/// How a [`dopri5`] run ended.
#[derive(Clone, Debug, PartialEq)]
pub enum Dopri5Stop<E, S> {
    /// Reached `t_end`.
    Completed,
    /// An event predicate held at the returned time (located on the dense output).
    Event(S),
    /// The right-hand side failed and the step could not be shrunk around it.
    RhsFailed(E),
    /// The step size fell below round-off of `t`.
    StepTooSmall,
    /// `max_steps` was reached.
    MaxSteps,
}

/// The result of a [`dopri5`] run.
#[derive(Clone, Debug, PartialEq)]
pub struct Dopri5Result<const N: usize, E, S> {
    /// Why the run ended.
    pub stop: Dopri5Stop<E, S>,
    /// Final time (`t_end`, the event time, or the last good time).
    pub t: f64,
    /// State at `t`.
    pub y: [f64; N],
    /// Accepted steps.
    pub accepted: usize,
    /// Rejected steps.
    pub rejected: usize,
    /// Dense output at the requested output times up to `t` (time, state).
    pub samples: Vec<(f64, [f64; N])>,
}

/// The continuous extension of one accepted step (Hairer's `contd5`).
#[derive(Clone, Copy, Debug)]
pub struct DenseStep<const N: usize> {
    t0: f64,
    h: f64,
    r: [[f64; N]; 5],
}

impl<const N: usize> DenseStep<N> {
    /// The interpolated state at `t` in `[t0, t0 + h]` (4th-order accurate).
    pub fn at(&self, t: f64) -> [f64; N] {
        let th = (t - self.t0) / self.h;
        let th1 = 1.0 - th;
        let mut out = [0.0; N];
        for i in 0..N {
            let r = &self.r;
            out[i] = r[0][i] + th * (r[1][i] + th1 * (r[2][i] + th * (r[3][i] + th1 * r[4][i])));
        }
        out
    }
}

const C2: f64 = 1.0 / 5.0;
const C3: f64 = 3.0 / 10.0;
const C4: f64 = 4.0 / 5.0;
const C5: f64 = 8.0 / 9.0;
const A21: f64 = 1.0 / 5.0;
const A31: f64 = 3.0 / 40.0;
const A32: f64 = 9.0 / 40.0;
const A41: f64 = 44.0 / 45.0;
const A42: f64 = -56.0 / 15.0;
const A43: f64 = 32.0 / 9.0;
const A51: f64 = 19372.0 / 6561.0;
const A52: f64 = -25360.0 / 2187.0;
const A53: f64 = 64448.0 / 6561.0;
const A54: f64 = -212.0 / 729.0;
const A61: f64 = 9017.0 / 3168.0;
const A62: f64 = -355.0 / 33.0;
const A63: f64 = 46732.0 / 5247.0;
const A64: f64 = 49.0 / 176.0;
const A65: f64 = -5103.0 / 18656.0;
const A71: f64 = 35.0 / 384.0;
const A73: f64 = 500.0 / 1113.0;
const A74: f64 = 125.0 / 192.0;
const A75: f64 = -2187.0 / 6784.0;
const A76: f64 = 11.0 / 84.0;
const E1: f64 = 71.0 / 57600.0;
const E3: f64 = -71.0 / 16695.0;
const E4: f64 = 71.0 / 1920.0;
const E5: f64 = -17253.0 / 339200.0;
const E6: f64 = 22.0 / 525.0;
const E7: f64 = -1.0 / 40.0;
const D1: f64 = -12715105075.0 / 11282082432.0;
const D3: f64 = 87487479700.0 / 32700410799.0;
const D4: f64 = -10690763975.0 / 1880347072.0;
const D5: f64 = 701980252875.0 / 199316789632.0;
const D6: f64 = -1453857185.0 / 822651844.0;
const D7: f64 = 69997945.0 / 29380423.0;

/// Adaptive Dormand–Prince 5(4) from `(t0, y0)` to `t_end`, with dense output at `output_times`
/// (ascending; those beyond the stop are left out) and a stop predicate checked after each step.
pub fn dopri5<const N: usize, E, S>(
    mut f: impl FnMut(f64, &[f64; N]) -> Result<[f64; N], E>,
    t0: f64,
    y0: [f64; N],
    t_end: f64,
    opts: &Dopri5Options,
    output_times: &[f64],
    mut stop: impl FnMut(f64, &[f64; N]) -> Option<S>,
) -> Dopri5Result<N, E, S> {
    let span = t_end - t0;
    let mut res = Dopri5Result {
        stop: Dopri5Stop::Completed,
        t: t0,
        y: y0,
        accepted: 0,
        rejected: 0,
        samples: Vec::new(),
    };
    let mut next_out = 0usize;
    while next_out < output_times.len() && output_times[next_out] <= t0 {
        res.samples.push((output_times[next_out], y0));
        next_out += 1;
    }
    if let Some(s) = stop(t0, &y0) {
        res.stop = Dopri5Stop::Event(s);
        return res;
    }
    if span <= 0.0 {
        return res;
    }
    let mut k1 = match f(t0, &y0) {
        Ok(k) => k,
        Err(e) => {
            res.stop = Dopri5Stop::RhsFailed(e);
            return res;
        }
    };
    let mut h = if opts.h0 > 0.0 { opts.h0 } else { 1e-3 * span }
        .min(opts.h_max)
        .min(span);
    let (mut t, mut y) = (t0, y0);
    let mut fails = 0usize;
    loop {
        if res.accepted + res.rejected >= opts.max_steps {
            res.stop = Dopri5Stop::MaxSteps;
            break;
        }
        if h < 1e-14 * t.abs().max(1.0) {
            res.stop = Dopri5Stop::StepTooSmall;
            break;
        }
        let last = t + h >= t_end;
        if last {
            h = t_end - t;
        }
        // Stages; a failing right-hand side shrinks the step.
        let stages = (|| -> Result<_, E> {
            let mut yt = [0.0; N];
            for i in 0..N {
                yt[i] = y[i] + h * A21 * k1[i];
            }
            let k2 = f(t + C2 * h, &yt)?;
            for i in 0..N {
                yt[i] = y[i] + h * (A31 * k1[i] + A32 * k2[i]);
            }
            let k3 = f(t + C3 * h, &yt)?;
            for i in 0..N {
                yt[i] = y[i] + h * (A41 * k1[i] + A42 * k2[i] + A43 * k3[i]);
            }
            let k4 = f(t + C4 * h, &yt)?;
            for i in 0..N {
                yt[i] = y[i] + h * (A51 * k1[i] + A52 * k2[i] + A53 * k3[i] + A54 * k4[i]);
            }
            let k5 = f(t + C5 * h, &yt)?;
            for i in 0..N {
                yt[i] = y[i]
                    + h * (A61 * k1[i] + A62 * k2[i] + A63 * k3[i] + A64 * k4[i] + A65 * k5[i]);
            }
            let k6 = f(t + h, &yt)?;
            let mut y1 = [0.0; N];
            for i in 0..N {
                y1[i] = y[i]
                    + h * (A71 * k1[i] + A73 * k3[i] + A74 * k4[i] + A75 * k5[i] + A76 * k6[i]);
            }
            let k7 = f(t + h, &y1)?;
            Ok((k2, k3, k4, k5, k6, k7, y1))
        })();
        let (_k2, k3, k4, k5, k6, k7, y1) = match stages {
            Ok(s) => s,
            Err(e) => {
                fails += 1;
                if fails > 60 || h * 0.25 < 1e-13 * t.abs().max(1.0) {
                    res.stop = Dopri5Stop::RhsFailed(e);
                    break;
                }
                h *= 0.25;
                continue;
            }
        };
        let mut err = 0.0;
        for i in 0..N {
            let sc = opts.atol + opts.rtol * y[i].abs().max(y1[i].abs());
            let e =
                h * (E1 * k1[i] + E3 * k3[i] + E4 * k4[i] + E5 * k5[i] + E6 * k6[i] + E7 * k7[i]);
            err += (e / sc).powi(2);
        }
        let err = (err / N as f64).sqrt();
        if !err.is_finite() {
            res.rejected += 1;
            h *= 0.2;
            continue;
        }
        if err > 1.0 {
            res.rejected += 1;
            h *= (0.9 * err.powf(-0.2)).max(0.2);
            continue;
        }
        fails = 0;
        res.accepted += 1;
        let mut dense = DenseStep {
            t0: t,
            h,
            r: [[0.0; N]; 5],
        };
        for i in 0..N {
            let ydiff = y1[i] - y[i];
            let bspl = h * k1[i] - ydiff;
            dense.r[0][i] = y[i];
            dense.r[1][i] = ydiff;
            dense.r[2][i] = bspl;
            dense.r[3][i] = ydiff - h * k7[i] - bspl;
            dense.r[4][i] =
                h * (D1 * k1[i] + D3 * k3[i] + D4 * k4[i] + D5 * k5[i] + D6 * k6[i] + D7 * k7[i]);
        }
        let t1 = if last { t_end } else { t + h };
        if stop(t1, &y1).is_some() {
            // Bisection for the first time the predicate holds.
            let (mut lo, mut hi) = (t, t1);
            let mut s_hi = stop(t1, &y1);
            while hi - lo > 1e-10 * hi.abs().max(1.0) {
                let mid = 0.5 * (lo + hi);
                match stop(mid, &dense.at(mid)) {
                    Some(s) => {
                        hi = mid;
                        s_hi = Some(s);
                    }
                    None => lo = mid,
                }
            }
            while next_out < output_times.len() && output_times[next_out] <= hi {
                res.samples
                    .push((output_times[next_out], dense.at(output_times[next_out])));
                next_out += 1;
            }
            res.t = hi;
            res.y = dense.at(hi);
            if let Some(s) = s_hi {
                res.stop = Dopri5Stop::Event(s);
            }
            return res;
        }
        while next_out < output_times.len() && output_times[next_out] <= t1 {
            res.samples
                .push((output_times[next_out], dense.at(output_times[next_out])));
            next_out += 1;
        }
        t = t1;
        y = y1;
        k1 = k7;
        res.t = t;
        res.y = y;
        if last {
            break;
        }
        let fac = (0.9 * err.max(1e-10).powf(-0.2)).clamp(0.2, 10.0);
        h = (h * fac).min(opts.h_max);
    }
    res
}

#[cfg(test)]
mod tests {
    use super::*;

    fn osc(_t: f64, y: &[f64; 2]) -> Result<[f64; 2], ()> {
        Ok([y[1], -y[0]])
    }

    #[test]
    fn rk4_is_fourth_order() {
        let exact = [1.0f64.cos(), -1.0f64.sin()];
        let err = |n| {
            let y = rk4(osc, 0.0, [1.0, 0.0], 1.0, n).unwrap();
            ((y[0] - exact[0]).powi(2) + (y[1] - exact[1]).powi(2)).sqrt()
        };
        let (e1, e2, e3) = (err(10), err(20), err(40));
        // Ratio 2⁴ = 16 for a 4th-order method; ±10 % for the higher-order remainder.
        assert!((e1 / e2 - 16.0).abs() < 1.6, "{}", e1 / e2);
        assert!((e2 / e3 - 16.0).abs() < 1.6, "{}", e2 / e3);
    }

    #[test]
    fn dopri5_accuracy_and_dense_output() {
        let outs: Vec<f64> = (0..=20).map(|k| k as f64 * 0.5).collect();
        let r = dopri5(
            osc,
            0.0,
            [1.0, 0.0],
            10.0,
            &Dopri5Options {
                rtol: 1e-10,
                atol: 1e-12,
                ..Default::default()
            },
            &outs,
            |_, _| None::<()>,
        );
        assert_eq!(r.stop, Dopri5Stop::Completed);
        assert!((r.y[0] - 10f64.cos()).abs() < 1e-8);
        assert_eq!(r.samples.len(), outs.len());
        for (t, y) in &r.samples {
            // Dense output is 4th order: 1e-7 at this tolerance.
            assert!((y[0] - t.cos()).abs() < 1e-7, "{t}");
        }
    }

    #[test]
    fn dopri5_locates_events() {
        // Stop when y0 crosses below 0: first at t = π/2.
        let r = dopri5(
            osc,
            0.0,
            [1.0, 0.0],
            10.0,
            &Dopri5Options::default(),
            &[],
            |_, y| (y[0] < 0.0).then_some("crossed"),
        );
        assert_eq!(r.stop, Dopri5Stop::Event("crossed"));
        assert!((r.t - std::f64::consts::FRAC_PI_2).abs() < 1e-8, "{}", r.t);
    }

    #[test]
    fn rhs_failure_is_a_stop() {
        let f = |t: f64, y: &[f64; 1]| if t > 1.0 { Err("boom") } else { Ok([y[0]]) };
        let r = dopri5(
            f,
            0.0,
            [1.0],
            2.0,
            &Dopri5Options::default(),
            &[],
            |_, _| None::<()>,
        );
        assert!(matches!(r.stop, Dopri5Stop::RhsFailed("boom")));
        assert!(r.t <= 1.0 && r.t > 0.999, "{}", r.t);
    }
}
