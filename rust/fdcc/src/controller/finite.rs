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

    /// The same bits, or both zeros (of either sign).
    fn same(a: f64, b: f64) -> bool {
        a.to_bits() == b.to_bits() || (a == 0.0 && b == 0.0)
    }

    #[test]
    fn they_agree_with_the_standard_library_on_numbers() {
        let values = [
            f64::NEG_INFINITY,
            -3.5,
            -1.0,
            -0.0,
            0.0,
            f64::MIN_POSITIVE,
            0.25,
            2.0,
            1e300,
            f64::INFINITY,
        ];
        for &a in &values {
            for &b in &values {
                assert!(same(larger(a, b), a.max(b)), "larger({a}, {b})");
                assert!(same(smaller(a, b), a.min(b)), "smaller({a}, {b})");
                if a <= b {
                    for &x in &values {
                        assert!(same(within(x, a, b), x.clamp(a, b)), "{x} in [{a}, {b}]");
                    }
                }
            }
        }
    }
}
