//! The physical bounds every loader checks (configuration files, component lists, mesh
//! references, the CLI and wheel options that set the same quantities): one place, so that a
//! value the docs allow never reaches the physics as an impossible one.
//!
//! "Finite and > 0" is not enough: an area of 5e-324 m² or a position at 1e308 m is finite and
//! positive, and turns every coefficient into NaN or every vertex into infinity. The bounds are
//! wide (a millimetre to ten kilometres; a square centimetre to a square kilometre), far outside
//! any vehicle the toolchain models, and narrow enough that every product and quotient of them
//! the panel, friction and heating models form stays finite in f64.

/// Reference area S \[m²\]: 1 cm² to 1 km² (closed).
pub const REF_AREA_M2: [f64; 2] = [1e-4, 1e6];

/// Reference lengths c, b \[m\]: 1 mm to 10 km (closed).
pub const REF_LENGTH_M: [f64; 2] = [1e-3, 1e4];

/// Largest magnitude of a position coordinate \[m\] (component nose and root leading-edge
/// points, moment reference): 10 km.
pub const MAX_POSITION_M: f64 = 1e4;

/// Nose (stagnation) radius \[m\] for Fay–Riddell and Sutton–Graves heating: 0.1 mm to 10 m
/// (closed). The stagnation heat flux goes as 1/√R_n: at 5e-324 m it is infinite.
pub const NOSE_RADIUS_M: [f64; 2] = [1e-4, 10.0];

/// `v` as error messages quote it: Rust's shortest round-trip text, in exponent form when it
/// is very small or very large (`5e-324`, not 324 digits).
pub fn readable(v: f64) -> String {
    if v != 0.0 && v.is_finite() && (v.abs() < 1e-4 || v.abs() >= 1e16) {
        format!("{v:e}")
    } else {
        format!("{v}")
    }
}

/// Whether `v` is finite and within the closed range `[lo, hi]`.
pub fn within(v: f64, [lo, hi]: [f64; 2]) -> bool {
    v.is_finite() && v >= lo && v <= hi
}

/// The text of a closed range for an error message: `"a finite number in [0.0001, 1000000]"`.
pub fn describe([lo, hi]: [f64; 2]) -> String {
    format!("a finite number in [{lo}, {hi}]")
}
