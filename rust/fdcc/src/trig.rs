//! Sine and cosine of joint angles, both at once.
//!
//! Every internal step needs `sin q` and `cos q` of every revolute joint;
//! through libm that is about a sixth of the step. Joint angles are small
//! (a few turns at most), so a reduction by multiples of pi/2 in three parts
//! (Cody and Waite) and Taylor polynomials on [-pi/4, pi/4] give both to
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

/// Taylor coefficients: (-1)^k / (2k + 1)! for the sine from x^3 and
/// (-1)^k / (2k)! for the cosine from x^4. On |r| <= pi/4 the first omitted
/// terms are below 1e-19.
const SIN: [f64; 8] = [
    -0.166_666_666_666_666_66,
    0.008_333_333_333_333_333,
    -0.000_198_412_698_412_698_4,
    2.755_731_922_398_589_3e-6,
    -2.505_210_838_544_172e-8,
    1.605_904_383_682_161_3e-10,
    -7.647_163_731_819_816e-13,
    2.811_457_254_345_520_6e-15,
];
const COS: [f64; 8] = [
    0.041_666_666_666_666_664,
    -0.001_388_888_888_888_889,
    2.480_158_730_158_73e-5,
    -2.755_731_922_398_589e-7,
    2.087_675_698_786_81e-9,
    -1.147_074_559_772_972_5e-11,
    4.779_477_332_387_385e-14,
    -1.561_920_696_858_622_5e-16,
];

/// `(sin x, cos x)`.
#[inline]
pub(crate) fn sin_cos(x: f64) -> (f64, f64) {
    if x.is_nan() || x.abs() > REDUCED_RANGE {
        return x.sin_cos();
    }
    let k = (x * std::f64::consts::FRAC_2_PI + ROUND) - ROUND;
    let r = ((x - k * PIO2_1) - k * PIO2_2) - k * PIO2_3;
    let z = r * r;
    let horner = |c: &[f64; 8]| c.iter().rev().fold(0.0, |acc, ci| acc * z + ci);
    let s = r + r * z * horner(&SIN);
    let c = 1.0 - 0.5 * z + z * z * horner(&COS);
    // The quadrant: x = k pi/2 + r.
    match (k as i64) & 3 {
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
