//! Sine and cosine of joint angles, both at once.
//!
//! Every internal step needs `sin q` and `cos q` of every revolute joint;
//! through libm that is about a sixth of the step. Joint angles are small
//! (a few turns at most), so a reduction by multiples of pi/2 in three parts
//! (Cody and Waite) and minimax polynomials on [-pi/4, pi/4] give both to
//! within an ulp or two at a fraction of the cost. Arguments beyond
//! [`REDUCED_RANGE`] (or not finite) go to libm.

/// Largest |x| reduced here; beyond it `f64::sin_cos` is used.
const REDUCED_RANGE: f64 = 1.0e5;

/// pi/2 in three parts: the first two have 33 significant bits, so
/// `k * part` is exact for every |k| below 2^20.
const PIO2_1: f64 = 1.570_796_326_734_125_6;
const PIO2_2: f64 = 6.077_100_506_303_966e-11;
const PIO2_3: f64 = 2.022_266_248_795_950_6e-21;
/// Adding and subtracting 1.5 * 2^52 rounds to the nearest integer without
/// a libm call (SSE2 has no rounding instruction).
const ROUND: f64 = 6_755_399_441_055_744.0;

/// Minimax polynomial coefficients on [-pi/4, pi/4] (the published ones of
/// fdlibm's `__kernel_sin` and `__kernel_cos`, error below 2^-58): the sine
/// from x^3, the cosine from x^4. Six terms each, where a Taylor series
/// needs eight for the same accuracy.
const SIN: [f64; 6] = [
    -0.16666666666666632,
    0.00833333333332249,
    -0.0001984126982985795,
    2.7557313707070068e-06,
    -2.5050760253406863e-08,
    1.58969099521155e-10,
];
const COS: [f64; 6] = [
    0.0416666666666666,
    -0.001388888888887411,
    2.480158728947673e-05,
    -2.7557314351390663e-07,
    2.087572321298175e-09,
    -1.1359647557788195e-11,
];

/// `(sin x, cos x)`.
#[inline]
pub(crate) fn sin_cos(x: f64) -> (f64, f64) {
    // One comparison, which NaN fails as well.
    let reduced = x.abs() <= REDUCED_RANGE;
    if !reduced {
        return x.sin_cos();
    }
    // t = 1.5 2^52 + k has the unit in its last place, so k's low bits are
    // the low bits of t's mantissa (2^51 is a multiple of 4): the quadrant
    // without a float-to-integer conversion.
    let t = x * std::f64::consts::FRAC_2_PI + ROUND;
    let quadrant = t.to_bits() & 3;
    let k = t - ROUND;
    let r = ((x - k * PIO2_1) - k * PIO2_2) - k * PIO2_3;
    let z = r * r;
    let horner = |c: &[f64; 6]| c.iter().rev().fold(0.0, |acc, ci| acc * z + ci);
    let s = r + r * z * horner(&SIN);
    let c = 1.0 - 0.5 * z + z * z * horner(&COS);
    // The quadrant: x = k pi/2 + r.
    match quadrant {
        0 => (s, c),
        1 => (c, -s),
        2 => (-s, -c),
        _ => (-c, s),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn check(x: f64) {
        let (s, c) = sin_cos(x);
        let (es, ec) = x.sin_cos();
        // Within a few ulp, relative: the reduction keeps small values accurate.
        let tol = |e: f64| 4.0 * f64::EPSILON * e.abs();
        assert!((s - es).abs() <= tol(es), "sin {x}: {s} vs {es}");
        assert!((c - ec).abs() <= tol(ec), "cos {x}: {c} vs {ec}");
    }

    #[test]
    fn agrees_with_libm_over_the_joint_range_and_beyond() {
        let mut x = -2.0e4;
        while x < 2.0e4 {
            check(x);
            x += 0.618_033_988_749_894_8;
        }
        for i in -20_000..20_000 {
            check(i as f64 * 1.0e-4);
        }
        // Around multiples of pi/2, where the reduced argument is tiny.
        for k in -200..200 {
            let m = k as f64 * std::f64::consts::FRAC_PI_2;
            for d in [-1e-9, -1e-13, 0.0, 1e-13, 1e-9] {
                check(m + d);
            }
        }
    }

    #[test]
    fn hands_large_and_non_finite_arguments_to_libm() {
        for x in [1.0e5 + 1.0, -3.0e7, 1.0e300] {
            assert_eq!(sin_cos(x), x.sin_cos());
        }
        let (s, c) = sin_cos(f64::NAN);
        assert!(s.is_nan() && c.is_nan());
        let (s, c) = sin_cos(f64::INFINITY);
        assert!(s.is_nan() && c.is_nan());
        assert_eq!(sin_cos(0.0), (0.0, 1.0));
    }
}
