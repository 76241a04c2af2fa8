//! # ahv-dynamics: 6-DOF flight over a curved Earth
//!
//! Eqs. 18–50 of Li, Lin & Xu, *Chinese Journal of Aeronautics* 24 (2011) with the corrected
//! readings of `docs/dynamics.md`: equations of motion, integrators, trim, the flight
//! corridor, linearization, an LQR controller and simulation logged to MCAP.
//!
//! ## Equations
//! Spherical, non-rotating Earth, no wind, constant mass; g = G_M/R² ([`eom::G_M_M3_S2`],
//! R = [`eom::R_E_M`] + H); states x = (V, μ, χ, R, λ, φ_lat, p, q, r, φ, θ, ψ) ([`State`]),
//! inputs u = (δe1, δe2, δr, δT) ([`Controls`]):
//! ```text
//! (18) V̇ = (T cosα cosβ − D)/m − G_M sinμ/R²
//! (19) μ̇ = [T(cosα sinβ sinσ + sinα cosσ) + L cosσ − Y sinσ]/(mV) − (G_M − V²R) cosμ/(V R²)
//! (20) χ̇ = [T(sinα sinσ − cosα sinβ cosσ) + L sinσ + Y cosσ]/(mV cosμ) + V cosμ tanφ_lat sinχ/R
//! (21) Ṙ = V sinμ   (22) λ̇ = V cosμ sinχ/(R cosφ_lat)   (23) φ̇_lat = V cosμ cosχ/R
//! (24) ṗ = (c1 r + c2 p) q + c3 L̄ + c4 N   (25) q̇ = c5 p r − c6 (p² − r²) + c7 M
//! (26) ṙ = (c8 p − c2 r) q + c4 L̄ + c9 N
//! (27) φ̇ = p + (r cosφ + q sinφ) tanθ   (28) θ̇ = q cosφ − r sinφ   (29) ψ̇ = (r cosφ + q sinφ)/cosθ
//! ```
//! α, β, σ come from the attitude by the DCM and atan2 ([`eom::aero_angles`]); Eqs. 30–32 are a
//! test oracle only. Forces (Eqs. 35–43): q∞ = ½ρV², L = q∞S C_L, D = q∞S C_D, Y = q∞S C_Y,
//! T = q∞S C_T along body x, L̄ = q∞S b C_l, M = q∞S c C_m, N = q∞S b C_n, ρ and a from US76
//! ([`ahv_gas::atmosphere`]). c1…c9 from the inertia (Stevens & Lewis), with a non-physical tensor
//! (such as the printed I_xz = 430) rejected unless opted in ([`eom::Inertia`]).
//!
//! ## Modules
//! - [`model`]: the [`ForceModel`] trait (implemented for `ahv_fit::Model` in [`fit_model`]).
//! - [`eom`]: the equations above. [`integrate`]: RK4 and Dormand–Prince 5(4) with dense output
//!   and events. [`trim`]: all-axes Levenberg–Marquardt trim with statuses.
//! - [`linearize`]: A, B by central differences, eigenvalues (faer), mode names.
//!   [`lqr`]: Riccati by the matrix-sign function. [`simulate`]: runs from trim with input schedules
//!   and controllers. [`mcap_log`]: the MCAP writer. [`corridor`]: Eqs. 44–50 on a grid.
//! - [`cases`]: reference models and regression cases.
//!
//! ## Speed
//! One simulated second at 1 kHz (RK4, 4 000 right-hand sides) is the bench `simulate_1s_at_1khz`
//! (`cargo bench --bench dynamics`; figures in the README). What a right-hand side costs, and what
//! was done about it (each measured before and after with `perf`):
//! - the model: a model file with the paper's term structure runs compiled code
//!   (`ahv_fit::kernel`, ≈ 45 ns a call), any other structure the expression DAG (≈ 150 ns);
//! - trigonometry: the six `sin_cos` of φ, θ, ψ, μ, χ and the latitude are
//!   [`ahv_gas::fastmath::sin_cos`] (inlined, so they overlap: ≈ 52 ns for the six against ≈ 90 ns
//!   for libm's); α is libm's `asin` of sin α where |α| < 30° (shorter than `atan2` on the
//!   critical path: ≈ 10 % of the simulated second), `atan2` elsewhere; US76 keeps libm's `pow`
//!   (hand-written `atan2` and `exp`/`ln` were measured slower than libm's);
//! - the unit vectors of α and σ take one `sqrt` and one division each (not `hypot`), and the
//!   twelve quotients of Eqs. 18–29 six reciprocals;
//! - RK4's first stage is the step's own checked evaluation; the stages skip the heating law and σ,
//!   and steps off the log grid skip σ.
//!
//! ## Weak points
//! Eqs. 27–29 omit the NED transport rate (as the paper; an option subtracts it). The fits have no
//! rate damping, so the airframe is unstable (short period ≈ ±5.5 s⁻¹ at Table 6 point 1): open
//! loop runs diverge within seconds by design.
//!
//! ```
//! use ahv_dynamics::{cases::PaperEquations, eom::{Vehicle6Dof, VehicleOptions}, trim::*};
//! let model = PaperEquations::default();
//! let veh = Vehicle6Dof::from_model(&model, &VehicleOptions::default()).unwrap();
//! let r = trim(&veh, &model, 1788.2, 24_400.0, &TrimOptions::default()).unwrap();
//! assert_eq!(r.status, TrimStatus::Trimmed);
//! assert!((r.root.unwrap().alpha_rad.to_degrees() - 1.941).abs() < 1e-3);
//! ```

// Index loops over fixed-size state arrays read like the equations they implement.
#![allow(clippy::needless_range_loop)]

pub mod cases;
pub mod corridor;
pub mod environment;
pub mod eom;
pub mod error;
pub mod fit_model;
pub mod integrate;
pub mod jsbsim;
pub mod linearize;
pub mod lqr;
pub mod mcap_log;
pub mod model;
pub mod scenario;
pub mod simulate;
pub mod tracking;
pub mod trim;

pub use environment::{AtmosphereModel, Environment};
pub use eom::{Controls, State, Vehicle6Dof, derivatives};
pub use error::{Error, Result};
pub use model::ForceModel;

#[cfg(test)]
mod physics_tests {
    //! Force-free checks of the equations with the integrators: circular orbit, energy on a
    //! ballistic arc, RK4 order on the full 6-DOF right-hand side.
    use crate::cases::NoForces;
    use crate::eom::*;
    use crate::integrate::*;

    fn setup() -> (Vehicle6Dof, NoForces) {
        let m = NoForces;
        (
            Vehicle6Dof::from_model(&m, &VehicleOptions::default()).unwrap(),
            m,
        )
    }

    fn rhs<'a>(
        veh: &'a Vehicle6Dof,
        m: &'a NoForces,
    ) -> impl FnMut(f64, &[f64; 12]) -> crate::Result<[f64; 12]> + 'a {
        move |_t, y| {
            derivatives(veh, m, &State::from_array(y), &Controls::default()).map(|d| d.to_array())
        }
    }

    #[test]
    fn circular_orbit_keeps_altitude() {
        let (veh, m) = setup();
        // 50 km (inside US76, needed only for Mach), inclined 45° so the latitude terms work.
        let r0 = R_E_M + 50_000.0;
        let v = (G_M_M3_S2 / r0).sqrt();
        let x0 = State {
            v_m_s: v,
            chi_rad: std::f64::consts::FRAC_PI_4,
            radius_m: r0,
            ..State::default()
        };
        let period = 2.0 * std::f64::consts::PI * r0 / v;
        let outs: Vec<f64> = (0..=100).map(|k| period * k as f64 / 100.0).collect();
        let opts = Dopri5Options {
            rtol: 1e-12,
            atol: 1e-10,
            ..Default::default()
        };
        let res = dopri5(
            rhs(&veh, &m),
            0.0,
            x0.to_array(),
            period,
            &opts,
            &outs,
            |_, _| None::<()>,
        );
        assert!(matches!(res.stop, Dopri5Stop::Completed));
        assert_eq!(res.samples.len(), 101);
        let mut max_lat: f64 = 0.0;
        for (_, y) in &res.samples {
            assert!((y[3] / r0 - 1.0).abs() < 1e-6, "radius {}", y[3]);
            max_lat = max_lat.max(y[5].abs());
        }
        // The orbit reaches its inclination (45°) as latitude: the latitude terms were exercised.
        assert!(
            (max_lat.to_degrees() - 45.0).abs() < 0.5,
            "{}",
            max_lat.to_degrees()
        );
        // Back at the start after one period (longitude advanced by 2π).
        assert!(res.y[5].abs() < 1e-6 && (res.y[4] - 2.0 * std::f64::consts::PI).abs() < 1e-6);
    }

    #[test]
    fn energy_conserved_on_ballistic_arc() {
        let (veh, m) = setup();
        let x0 = State {
            v_m_s: 1500.0,
            mu_rad: 0.5,
            chi_rad: 0.3,
            radius_m: R_E_M + 30_000.0,
            latitude_rad: 0.2,
            ..State::default()
        };
        let energy = |y: &[f64; 12]| 0.5 * y[0] * y[0] - G_M_M3_S2 / y[3];
        let e0 = energy(&x0.to_array());
        let opts = Dopri5Options {
            rtol: 1e-12,
            atol: 1e-10,
            ..Default::default()
        };
        let outs: Vec<f64> = (0..=20).map(|k| k as f64 * 5.0).collect();
        let res = dopri5(
            rhs(&veh, &m),
            0.0,
            x0.to_array(),
            100.0,
            &opts,
            &outs,
            |_, _| None::<()>,
        );
        assert!(matches!(res.stop, Dopri5Stop::Completed));
        for (_, y) in &res.samples {
            // RK45 at rtol 1e-12: energy drift below 1e-10 relative.
            assert!((energy(y) / e0 - 1.0).abs() < 1e-10);
        }
    }

    #[test]
    fn ground_event_stops_at_zero_altitude() {
        let (veh, m) = setup();
        let x0 = State {
            v_m_s: 500.0,
            mu_rad: -0.5,
            radius_m: R_E_M + 5_000.0,
            ..State::default()
        };
        let res = dopri5(
            rhs(&veh, &m),
            0.0,
            x0.to_array(),
            100.0,
            &Dopri5Options::default(),
            &[],
            |_, y| (y[3] - R_E_M <= 0.0).then_some("ground"),
        );
        assert!(matches!(res.stop, Dopri5Stop::Event("ground")));
        assert!((res.y[3] - R_E_M).abs() < 1e-3, "{}", res.y[3] - R_E_M);
    }

    #[test]
    fn rk4_fourth_order_on_6dof() {
        let (veh, m) = setup();
        let x0 = State {
            v_m_s: 1500.0,
            mu_rad: 0.3,
            chi_rad: 0.3,
            radius_m: R_E_M + 30_000.0,
            p_rad_s: 0.2,
            q_rad_s: 0.1,
            r_rad_s: -0.1,
            phi_rad: 0.1,
            theta_rad: 0.2,
            psi_rad: 0.3,
            ..State::default()
        };
        let reference = rk4(rhs(&veh, &m), 0.0, x0.to_array(), 20.0, 6400).unwrap();
        let err = |n| {
            let y = rk4(rhs(&veh, &m), 0.0, x0.to_array(), 20.0, n).unwrap();
            // Angles and rates dominate (the torque-free rotation is the nonlinear part).
            (6..12)
                .map(|i| (y[i] - reference[i]).abs())
                .fold(0.0, f64::max)
        };
        let (e1, e2) = (err(50), err(100));
        let ratio = e1 / e2;
        assert!(
            ratio > 13.0 && ratio < 19.0,
            "ratio {ratio} ({e1:e}, {e2:e})"
        );
    }
}
