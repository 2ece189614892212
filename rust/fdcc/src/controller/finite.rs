//! `max`, `min` and `clamp` for values that are never NaN: the
//! stabilizer's estimates, made from checked (finite) inputs with every
//! division guarded. `f64::max` and its kin return the other operand for a
//! NaN, which on x86-64 costs a NaN test and a blend around each `maxsd`;
//! these are the bare comparison, one instruction, and give the same value
//! for any two numbers (at most the sign of a zero may differ, which no
//! comparison or sum below tells apart). The stabilizer's update makes
//! about a hundred of them.

/// The larger of `a` and `b` (neither NaN).
#[inline(always)]
pub(crate) fn larger(a: f64, b: f64) -> f64 {
    if a > b { a } else { b }
}

/// The smaller of `a` and `b` (neither NaN).
#[inline(always)]
pub(crate) fn smaller(a: f64, b: f64) -> f64 {
    if a < b { a } else { b }
}

/// `x` within `[lo, hi]`, `lo <= hi` (none NaN).
#[inline(always)]
pub(crate) fn within(x: f64, lo: f64, hi: f64) -> f64 {
    smaller(larger(x, lo), hi)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn they_agree_with_the_standard_library_on_numbers() {
        let values = [-3.5, -1.0, -0.0, 0.0, 1e-300, 0.25, 2.0, 1e300];
        for &a in &values {
            for &b in &values {
                assert_eq!(larger(a, b), a.max(b), "{a} {b}");
                assert_eq!(smaller(a, b), a.min(b), "{a} {b}");
                if a <= b {
                    for &x in &values {
                        assert_eq!(within(x, a, b), x.clamp(a, b), "{x} in [{a}, {b}]");
                    }
                }
            }
        }
    }
}
