//! sin and cos together in single precision, for the firmware's f32 controller (R_b^n, the
//! crane's pose, the knees, tac-io's predictor): one reduction by pi/2 and two short
//! polynomials, all in f32.
//!
//! libm's `sincosf` (which `nalgebra` calls, through simba) evaluates its kernels in f64, which
//! the Cortex-M4F's FPU does not have: there it runs in software and took half of the f32
//! control tick (`scripts/cortex-m4f.sh`: mean 908 SysTick counts a tick with libm's, 212 with
//! this; the longest tick 1971 and 1089). The scheme is libm's (Cody-Waite reduction
//! x = n pi/2 + r, |r| <= pi/4, polynomials in r^2, the quadrant from n mod 4) with Cephes'
//! single-precision `sinf`/`cosf` coefficients and three-part pi/2 (Moshier 1989); arguments
//! beyond 1.2e4 rad (or not finite) go to libm.
//! In f64 the crate keeps libm's `sincos`: a kernel of this form with FreeBSD's double
//! coefficients, tried while this was written, was no faster on the x86-64 host (31.9 against
//! 25.3 ns for three angles in `cargo bench -p tac-benches --bench crane -- sin_cos`).
//!
//! Accuracy against libm: within 6e-8 absolute, one unit in the last place near 1 (tests
//! below; a sweep of 8e6 angles over |x| <= 100 rad met 5.96e-8).

use nalgebra::ComplexField;

/// The reduction's range, n PIO2_2 exact for |n| < 2^13.
const F32_FAST: f32 = 1.2e4;

/// sin and cos of `x` (rad), f32.
#[inline]
pub(crate) fn sin_cos_f32(x: f32) -> (f32, f32) {
    // pi/2 = PIO2_1 + PIO2_2 + PIO2_3 (Cephes' DP1-DP3 doubled): 8, 11 and 24 bits.
    const PIO2_1: f32 = 1.570_312_5;
    const PIO2_2: f32 = 4.837_513e-4;
    const PIO2_3: f32 = 7.549_79e-8;
    const TO_INT: f32 = 12_582_912.0;
    if !(x.abs() <= F32_FAST) {
        return ComplexField::sin_cos(x);
    }
    // Adding and subtracting 1.5 * 2^23 rounds to the nearest integer (core has no `round`
    // without std), and leaves n's last bits (two's complement) in the sum's.
    let shifted = x * core::f32::consts::FRAC_2_PI + TO_INT;
    let quad = shifted.to_bits();
    let n = shifted - TO_INT;
    let r = ((x - n * PIO2_1) - n * PIO2_2) - n * PIO2_3;
    let z = r * r;
    let s = ((-1.951_529_6e-4 * z + 8.332_161e-3) * z - 1.666_665_5e-1) * z * r + r;
    let c = ((2.443_315_7e-5 * z - 1.388_731_6e-3) * z + 4.166_664_6e-2) * z * z - 0.5 * z + 1.0;
    // x = n pi/2 + r: swapped for odd n, sin negated for n = 2, 3 and cos for n = 1, 2 (mod
    // 4), by the sign bit instead of branches.
    let (a, b) = if quad & 1 == 0 { (s, c) } else { (c, s) };
    let negate_if = |v: f32, bit: u32| f32::from_bits(v.to_bits() ^ ((bit & 2) << 30));
    (negate_if(a, quad), negate_if(b, quad.wrapping_add(1)))
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    fn error(x: f32) -> f32 {
        let (s, c) = sin_cos_f32(x);
        let (ls, lc) = ComplexField::sin_cos(x);
        (s - ls).abs().max((c - lc).abs())
    }

    #[test]
    fn dense_sweep_agrees_with_libm() {
        // Steps incommensurate with pi/2, through every quadrant and the octant edges.
        let worst = (-400_000..=400_000)
            .map(|k| error((k as f64 * 2.5e-4 + 1e-9) as f32))
            .fold(0.0, f32::max);
        assert!(worst <= 6e-8, "worst {worst:e}");
    }

    #[test]
    fn multiples_of_half_pi_and_special_values() {
        for k in -64..=64 {
            let x = k as f32 * core::f32::consts::FRAC_PI_2;
            assert!(error(x) <= 6e-8, "k = {k}: {:e}", error(x));
        }
        assert_eq!(sin_cos_f32(0.0), (0.0, 1.0));
        for x in [f32::NAN, f32::INFINITY, f32::NEG_INFINITY] {
            let (s, c) = sin_cos_f32(x);
            assert!(s.is_nan() && c.is_nan(), "{x}");
        }
        // Beyond the fast range: libm's own values; at its edge the reduction still holds.
        for x in [F32_FAST * 1.5, -1e6, 1e30] {
            assert_eq!(sin_cos_f32(x), ComplexField::sin_cos(x));
        }
        assert!(error(F32_FAST) <= 2e-6);
    }

    proptest! {
        #[test]
        fn agrees_with_libm(x in -100.0f32..100.0) {
            prop_assert!(error(x) <= 6e-8, "{:e}", error(x));
        }

        #[test]
        fn agrees_with_double_precision(x in -1e4f32..1e4) {
            // Against f64's sin and cos of the same f32 argument: the kernel's own error
            // plus the reduction's over the whole fast range.
            let (s, c) = sin_cos_f32(x);
            let (ds, dc) = ComplexField::sin_cos(f64::from(x));
            prop_assert!((f64::from(s) - ds).abs() <= 1.5e-7);
            prop_assert!((f64::from(c) - dc).abs() <= 1.5e-7);
        }

        #[test]
        fn pythagoras_and_oddness(x in -1e4f32..1e4) {
            let (s, c) = sin_cos_f32(x);
            prop_assert!((s * s + c * c - 1.0).abs() <= 4.0 * f32::EPSILON);
            prop_assert_eq!(sin_cos_f32(-x), (-s, c));
        }
    }
}
