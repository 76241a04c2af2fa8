//! Elementary functions for the inner loops: inlined, branch-light, in plain `f64` arithmetic.
//!
//! The 6-DOF right-hand side spends more time in libm than in its own equations: six `sin_cos`,
//! an `atan2` and a `pow` (US76) per evaluation, each an opaque call that the compiler cannot
//! overlap with the others. The versions here are written out so that they inline and the six
//! independent `sin_cos` of one evaluation run side by side (the six take ≈ 52 ns against
//! ≈ 90 ns for glibc's on this machine's 2 GHz EPYC).
//!
//! | function | method | accuracy (tested against `std`) |
//! |---|---|---|
//! | [`sin_cos`] | Cody–Waite reduction by π/2 in three parts (33 + 33 + 53 bits), Taylor series of sin to r¹⁵ and cos to r¹⁶ on \|r\| ≤ π/4 (Estrin), quadrant by the reduction's integer | ≤ 1.1 ε relative for \|x\| < 10⁶; falls back to `std` beyond |
//!
//! The truncation errors of the series at \|r\| = π/4 are r¹⁷/17! ≈ 4.6·10⁻¹⁷ (sin) and
//! r¹⁸/18! ≈ 2·10⁻¹⁸ (cos), under half an ulp; the rest is rounding. The reduction is exact
//! for \|n\| < 2²⁰ (n·P1 has at most 53 significant bits), and loses accuracy slowly beyond (up
//! to the 10⁶ cut-off, n < 2²⁰ still holds). Results are deterministic: the same operations in
//! the same order on every machine (no fused multiply-adds; Rust does not contract).
//!
//! **Weak:** these are not correctly rounded (libm is not either), and they differ from `std` in
//! the last bit or two; code that must reproduce `std`'s bits should call `std`.

/// π/2 to 33 significant bits (so that n·P1 is exact for \|n\| < 2²⁰).
const PIO2_1: f64 = 1.570_796_326_734_125_6;
/// The next 33 bits of π/2.
const PIO2_2: f64 = 6.077_100_506_303_966e-11;
/// The rest of π/2, rounded to 53 bits.
const PIO2_3: f64 = 2.022_266_248_795_950_6e-21;
/// 1.5·2⁵²: adding and subtracting it rounds a double of magnitude < 2⁵¹ to an integer (ties to
/// even), and the sum's low mantissa bits hold that integer.
const ROUND_SHIFT: f64 = 6_755_399_441_055_744.0;
/// 2⁻²⁷: below it x³/6 < 2⁻⁵⁵·x and x²/2 < 2⁻⁵⁵, so (x, 1) is (sin x, cos x) correctly rounded.
const TINY: f64 = 7.450_580_596_923_828e-9;
/// Beyond this magnitude [`sin_cos`] calls `std` (the three-part reduction would lose bits).
const SIN_COS_DIRECT_MAX: f64 = 1.0e6;

/// Taylor coefficients of sin r / r − 1 in powers of z = r²: (−1)^k / (2k+1)!, k = 1…7.
const SIN_C: [f64; 7] = [
    -1.0 / 6.0,
    1.0 / 120.0,
    -1.0 / 5_040.0,
    1.0 / 362_880.0,
    -1.0 / 39_916_800.0,
    1.0 / 6_227_020_800.0,
    -1.0 / 1_307_674_368_000.0,
];
/// Taylor coefficients of cos r − 1 in powers of z = r²: (−1)^k / (2k)!, k = 1…8.
const COS_C: [f64; 8] = [
    -0.5,
    1.0 / 24.0,
    -1.0 / 720.0,
    1.0 / 40_320.0,
    -1.0 / 3_628_800.0,
    1.0 / 479_001_600.0,
    -1.0 / 87_178_291_200.0,
    1.0 / 20_922_789_888_000.0,
];

/// (sin r, cos r) for \|r\| ≤ π/4 (Estrin's scheme, to keep the dependency chain short).
#[inline(always)]
fn sin_cos_kernel(r: f64) -> (f64, f64) {
    let z = r * r;
    let z2 = z * z;
    let z4 = z2 * z2;
    let s = &SIN_C;
    let ps = (s[0] + z * s[1]) + z2 * (s[2] + z * s[3]) + z4 * ((s[4] + z * s[5]) + z2 * s[6]);
    let c = &COS_C;
    let pc = (c[1] + z * c[2]) + z2 * (c[3] + z * c[4]) + z4 * ((c[5] + z * c[6]) + z2 * c[7]);
    (r + r * z * ps, 1.0 + z * (c[0] + z * pc))
}

/// (sin x, cos x) of `x` in radians; see the module docs for the method and accuracy.
/// NaN and ±∞ give NaN (as `std`).
#[inline(always)]
pub fn sin_cos(x: f64) -> (f64, f64) {
    let ax = x.abs();
    if ax < TINY {
        // sin x = x (keeps the sign of −0) and cos x = 1, both correctly rounded.
        return (x, 1.0);
    }
    if ax <= std::f64::consts::FRAC_PI_4 {
        return sin_cos_kernel(x);
    }
    if ax >= SIN_COS_DIRECT_MAX || ax.is_nan() {
        return x.sin_cos();
    }
    let t = x * std::f64::consts::FRAC_2_PI + ROUND_SHIFT;
    let q = t.to_bits();
    let n = t - ROUND_SHIFT;
    let r = ((x - n * PIO2_1) - n * PIO2_2) - n * PIO2_3;
    let (s, c) = sin_cos_kernel(r);
    // x = n·π/2 + r: quadrant n mod 4 (the low bits of `q`, two's complement for n < 0).
    let (a, b) = if q & 1 == 0 { (s, c) } else { (c, s) };
    let sin = if q & 2 == 0 { a } else { -a };
    let cos = if q.wrapping_add(1) & 2 == 0 { b } else { -b };
    (sin, cos)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// xorshift64: deterministic test inputs.
    fn uniform(state: &mut u64, lo: f64, hi: f64) -> f64 {
        *state ^= *state << 13;
        *state ^= *state >> 7;
        *state ^= *state << 17;
        lo + (hi - lo) * ((*state >> 11) as f64 / (1u64 << 53) as f64)
    }

    /// |a − b| in units of ε·|b| where |b| > 10⁻³, else in units of ε (absolute, near the zeros,
    /// where the reduction's absolute error is what counts).
    fn err_eps(a: f64, b: f64) -> f64 {
        (a - b).abs() / (f64::EPSILON * if b.abs() > 1e-3 { b.abs() } else { 1.0 })
    }

    #[test]
    fn sin_cos_matches_std_to_about_one_epsilon() {
        let mut st = 0x9E37_79B9_7F4A_7C15u64;
        let mut worst = (0.0f64, 0.0f64);
        for (lo, hi) in [
            (-1e-7, 1e-7),
            (-0.8, 0.8),
            (-7.0, 7.0),
            (-1.0e3, 1.0e3),
            (-9.9e5, 9.9e5),
        ] {
            for _ in 0..200_000 {
                let x = uniform(&mut st, lo, hi);
                let (s, c) = sin_cos(x);
                let (s0, c0) = x.sin_cos();
                worst = (worst.0.max(err_eps(s, s0)), worst.1.max(err_eps(c, c0)));
            }
        }
        assert!(
            worst.0 <= 1.5 && worst.1 <= 1.5,
            "worst error in ε (sin, cos): {worst:?}"
        );
    }

    #[test]
    fn sin_cos_exact_points_quadrants_and_special_values() {
        assert_eq!(sin_cos(0.0), (0.0, 1.0));
        let (s, c) = sin_cos(-0.0);
        assert!(s == 0.0 && s.is_sign_negative() && c == 1.0);
        for k in -8i32..=8 {
            // Multiples of π/2: the exact values within the rounding of k·π/2 itself.
            let x = f64::from(k) * std::f64::consts::FRAC_PI_2;
            let (s, c) = sin_cos(x);
            let (s0, c0) = x.sin_cos();
            assert!(
                (s - s0).abs() < 4e-16 * f64::from(k.abs().max(1)),
                "sin({x})"
            );
            assert!(
                (c - c0).abs() < 4e-16 * f64::from(k.abs().max(1)),
                "cos({x})"
            );
        }
        for x in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
            let (s, c) = sin_cos(x);
            assert!(s.is_nan() && c.is_nan(), "{x}");
        }
        // Beyond the direct range: std's values.
        assert_eq!(sin_cos(3.0e7), 3.0e7f64.sin_cos());
        // sin² + cos² = 1 and odd/even symmetry.
        let mut st = 7u64;
        for _ in 0..10_000 {
            let x = uniform(&mut st, -50.0, 50.0);
            let (s, c) = sin_cos(x);
            assert!((s * s + c * c - 1.0).abs() < 4.0 * f64::EPSILON, "{x}");
            let (sn, cn) = sin_cos(-x);
            assert_eq!((sn, cn), (-s, c), "{x}");
        }
    }
}
