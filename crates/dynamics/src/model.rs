//! What the equations of motion need from a force model: coefficients at a flight condition,
//! the vehicle's reference and mass data, and the ranges the model is valid on.
//!
//! The model files of `ahv-fit` (`ahv-model/1`) implement [`ForceModel`]; so do the reference
//! models of [`crate::cases`] used by the tests. Fitted models take degrees: the conversion
//! happens in exactly one place per implementation.

/// Inputs of a force model (SI and radians; `phi` is the fuel equivalence ratio δT).
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct ForceInputs {
    /// Free-stream Mach number.
    pub mach: f64,
    /// Angle of attack \[rad\].
    pub alpha_rad: f64,
    /// Sideslip \[rad\].
    pub beta_rad: f64,
    /// Port elevon deflection, trailing edge down positive \[rad\].
    pub de1_rad: f64,
    /// Starboard elevon deflection \[rad\].
    pub de2_rad: f64,
    /// Rudder, trailing edge to port positive \[rad\].
    pub dr_rad: f64,
    /// Geometric altitude \[m\].
    pub altitude_m: f64,
    /// Fuel equivalence ratio δT.
    pub phi: f64,
    /// Speed V \[m/s\].
    pub speed_m_s: f64,
    /// Dynamic pressure q∞ = ½ρV² \[Pa\].
    pub dynamic_pressure_pa: f64,
    /// Body roll rate p \[rad/s\] (models form p̂ = p b/2V themselves).
    pub p_rad_s: f64,
    /// Body pitch rate q \[rad/s\] (q̂ = q c/2V).
    pub q_rad_s: f64,
    /// Body yaw rate r \[rad/s\] (r̂ = r b/2V).
    pub r_rad_s: f64,
}

/// Total coefficients (Eqs. 14–17 and Eqs. 3–7, 13) on the model's reference area, chord, span.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct ForceCoefficients {
    /// Lift C_L (aerodynamic + engine), wind axes, up positive.
    pub c_lift: f64,
    /// Drag C_D (aerodynamic + engine).
    pub c_drag: f64,
    /// Side force C_Y as the model defines it (see [`crate::Vehicle6Dof::side_force_sign`]).
    pub c_side: f64,
    /// Rolling moment C_l, right wing down positive.
    pub c_roll: f64,
    /// Pitching moment C_m (aerodynamic + engine), nose up positive.
    pub c_pitch: f64,
    /// Yawing moment C_n, nose right positive.
    pub c_yaw: f64,
    /// Thrust C_T along body x.
    pub c_thrust: f64,
    /// Fuel mass flow [kg/s].
    pub fuel_flow_kg_s: f64,
}

/// Reference geometry and mass data (Table 2 of the paper for the paper's model).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AirframeData {
    /// Reference area S \[m²\].
    pub s_m2: f64,
    /// Mean aerodynamic chord c_A \[m\].
    pub c_m: f64,
    /// Reference span b_A \[m\].
    pub b_m: f64,
    /// Mass \[kg\].
    pub mass_kg: f64,
    /// I_x [kg·m²].
    pub ix_kg_m2: f64,
    /// I_y [kg·m²].
    pub iy_kg_m2: f64,
    /// I_z [kg·m²].
    pub iz_kg_m2: f64,
    /// I_xz [kg·m²] (J = [[Ix, 0, −Ixz], [0, Iy, 0], [−Ixz, 0, Iz]]).
    pub ixz_kg_m2: f64,
}

/// A closed interval `[min, max]`.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Interval {
    /// Lower bound.
    pub min: f64,
    /// Upper bound.
    pub max: f64,
}

impl Interval {
    /// `[min, max]`.
    pub const fn new(min: f64, max: f64) -> Self {
        Self { min, max }
    }
    /// Whether `x` lies inside (bounds included, with a relative slack of 1e-12).
    pub fn contains(&self, x: f64) -> bool {
        let slack = 1e-12 * (1.0 + self.min.abs().max(self.max.abs()));
        x >= self.min - slack && x <= self.max + slack
    }
}

/// Ranges a model is valid on (SI and radians). Simulations stop with a status outside them.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Validity {
    /// Mach range.
    pub mach: Interval,
    /// Angle-of-attack range \[rad\].
    pub alpha_rad: Interval,
    /// Sideslip range \[rad\].
    pub beta_rad: Interval,
    /// Elevon range (each of δe1, δe2) \[rad\].
    pub de_rad: Interval,
    /// Rudder range \[rad\].
    pub dr_rad: Interval,
    /// Altitude range \[m\].
    pub altitude_m: Interval,
    /// Fuel equivalence ratio range.
    pub phi: Interval,
}

impl Validity {
    /// The paper's Table 3 (H 25–35 km, Ma 5–7, α −2…10°, β −6…6°, δe ±20°, δr ±10°) with
    /// δT ∈ [0, 1] (an assumption: Table 3 gives no range).
    pub fn paper_table3() -> Self {
        let d = f64::to_radians;
        Self {
            mach: Interval::new(5.0, 7.0),
            alpha_rad: Interval::new(d(-2.0), d(10.0)),
            beta_rad: Interval::new(d(-6.0), d(6.0)),
            de_rad: Interval::new(d(-20.0), d(20.0)),
            dr_rad: Interval::new(d(-10.0), d(10.0)),
            altitude_m: Interval::new(25_000.0, 35_000.0),
            phi: Interval::new(0.0, 1.0),
        }
    }
}

/// One quantity of a flight point outside a model's [`Validity`]: the fit extrapolates there.
/// The front ends print it (`warnings` of the trim, corridor and simulation reports; a
/// `UserWarning` in Python) as "`quantity` = value outside the model's validity min to max",
/// in interface units (degrees, km).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct OutsideValidity {
    /// The quantity's interface name (`mach`, `altitude_km`, `alpha_deg`, `beta_deg`,
    /// `de1_deg`, `de2_deg`, `dr_deg`, `phi`).
    pub quantity: &'static str,
    /// Its value, in interface units.
    pub value: f64,
    /// The model's range, in interface units.
    pub range: Interval,
}

/// `x` rounded to 6 significant digits for a message (`0.571429`, not `0.5714285714285714`).
pub(crate) fn short(x: f64) -> f64 {
    // Through the decimal text: exact to the digit and safe for any finite x (subnormals too).
    format!("{x:.5e}").parse().unwrap_or(x)
}

impl std::fmt::Display for OutsideValidity {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "{} = {} outside the model's validity {} to {}: the model extrapolates here",
            self.quantity,
            short(self.value),
            short(self.range.min),
            short(self.range.max)
        )
    }
}

/// A flight point to check against a [`Validity`] (SI and radians; `None`: not checked).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct ValidityPoint {
    /// Mach number.
    pub mach: Option<f64>,
    /// Altitude \[m\].
    pub altitude_m: Option<f64>,
    /// Angle of attack \[rad\].
    pub alpha_rad: Option<f64>,
    /// Sideslip \[rad\].
    pub beta_rad: Option<f64>,
    /// Port elevon \[rad\].
    pub de1_rad: Option<f64>,
    /// Starboard elevon \[rad\].
    pub de2_rad: Option<f64>,
    /// Rudder \[rad\].
    pub dr_rad: Option<f64>,
    /// δT.
    pub phi: Option<f64>,
}

impl Validity {
    /// The quantities of `p` outside this box, in the order of [`ValidityPoint`]'s fields
    /// (bounds included, as [`Interval::contains`]; a non-finite value counts as outside).
    pub fn outside(&self, p: &ValidityPoint) -> Vec<OutsideValidity> {
        // (name, value, range, factor to interface units)
        let deg = 180.0 / std::f64::consts::PI;
        let checks = [
            ("mach", p.mach, self.mach, 1.0),
            ("altitude_km", p.altitude_m, self.altitude_m, 1e-3),
            ("alpha_deg", p.alpha_rad, self.alpha_rad, deg),
            ("beta_deg", p.beta_rad, self.beta_rad, deg),
            ("de1_deg", p.de1_rad, self.de_rad, deg),
            ("de2_deg", p.de2_rad, self.de_rad, deg),
            ("dr_deg", p.dr_rad, self.dr_rad, deg),
            ("phi", p.phi, self.phi, 1.0),
        ];
        checks
            .into_iter()
            .filter_map(|(quantity, v, iv, k)| {
                let v = v?;
                (!iv.contains(v)).then(|| OutsideValidity {
                    quantity,
                    value: v * k,
                    range: Interval::new(iv.min * k, iv.max * k),
                })
            })
            .collect()
    }
}

/// A force model: the twelve coefficient fits of Eqs. 2–13 and their totals, or anything else
/// giving the same quantities. Implementations are pure and cheap (called ~10⁶ times per run).
///
/// A model that has no value at a point (a table model's hole: a cell the engine could not
/// produce) returns NaN coefficients there; trim reports `no_data` rather than solving through
/// them, and a simulation stops with the status `no_data`.
pub trait ForceModel: Send + Sync {
    /// Coefficients at one flight condition and control setting.
    fn coefficients(&self, inputs: &ForceInputs) -> ForceCoefficients;
    /// Reference and mass data.
    fn airframe(&self) -> AirframeData;
    /// Ranges the model is valid on.
    fn validity(&self) -> Validity;
    /// The atmosphere and planet the model flies in (default: US76 and the paper's Earth).
    fn environment(&self) -> crate::environment::Environment {
        crate::environment::Environment::earth()
    }
}

impl<M: ForceModel + ?Sized> ForceModel for &M {
    fn coefficients(&self, inputs: &ForceInputs) -> ForceCoefficients {
        (**self).coefficients(inputs)
    }
    fn airframe(&self) -> AirframeData {
        (**self).airframe()
    }
    fn validity(&self) -> Validity {
        (**self).validity()
    }
    fn environment(&self) -> crate::environment::Environment {
        (**self).environment()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn outside_names_each_quantity_in_interface_units() {
        let v = Validity::paper_table3();
        let d = f64::to_radians;
        let inside = ValidityPoint {
            mach: Some(6.0),
            altitude_m: Some(30_000.0),
            alpha_rad: Some(d(2.0)),
            beta_rad: Some(0.0),
            de1_rad: Some(d(20.0)),
            de2_rad: Some(d(-20.0)),
            dr_rad: Some(0.0),
            phi: Some(1.0),
        };
        assert!(v.outside(&inside).is_empty(), "bounds are inside");
        let out = v.outside(&ValidityPoint {
            mach: Some(1788.2 / 300.0),
            altitude_m: Some(24_400.0),
            alpha_rad: Some(d(12.5)),
            phi: Some(f64::NAN),
            ..inside
        });
        let names: Vec<&str> = out.iter().map(|w| w.quantity).collect();
        assert_eq!(names, ["altitude_km", "alpha_deg", "phi"]);
        assert_eq!(
            out[0].to_string(),
            "altitude_km = 24.4 outside the model's validity 25 to 35: the model extrapolates here"
        );
        // Degrees at the interface, 6 significant digits in the message.
        assert!((out[1].value - 12.5).abs() < 1e-12);
        assert!(out[1].to_string().starts_with("alpha_deg = 12.5 outside"));
        assert!(out[1].to_string().contains(" -2 to 10:"));
        // Unchecked quantities are not reported.
        assert!(v.outside(&ValidityPoint::default()).is_empty());
        assert_eq!(short(0.5714285714285714), 0.571429);
        assert_eq!(short(-1234567.0), -1234570.0);
        // Subnormal and huge values stay finite (a fuzz case: a check point at 5e-324 km).
        assert_eq!(short(5e-324), 5e-324);
        assert_eq!(short(f64::MAX), 1.79769e308);
        assert!(short(f64::NAN).is_nan());
    }
}
