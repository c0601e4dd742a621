//! Four f64 lanes for the batch kinematics, on two instruction sets chosen at run time.
//!
//! [`Lanes`] is the part of a SIMD vector's interface the batch kernels use. `wide::f64x4`
//! implements it with the instructions `wide` was compiled for: SSE2's two doubles at a time
//! at the baseline x86-64 target. [`Avx`] implements it with AVX's four, through `pulp`'s
//! `V3` token, which exists only once the CPU was found to have AVX2 and FMA (pulp keeps the
//! `unsafe` of the target-feature call). Both do the same IEEE operations (no fused
//! multiply-add), so both give the same bits; test `batch_paths_agree_bit_for_bit`. [`Tri`]
//! holds three such vectors, one per arm of the TAC, and applies each operation to all three.

use core::ops::{Add, BitAnd, BitAndAssign, BitXor, Div, Mul, Neg, Not, Sub};
use wide::{CmpGe, CmpGt, CmpLe, CmpLt, f64x4};

/// Lanewise arithmetic, comparisons (masks: every bit of a lane set or clear) and selection.
pub(crate) trait Lanes:
    Copy
    + Add<Output = Self>
    + Sub<Output = Self>
    + Mul<Output = Self>
    + Div<Output = Self>
    + Neg<Output = Self>
    + BitAnd<Output = Self>
    + BitAndAssign
    + BitXor<Output = Self>
    + Not<Output = Self>
{
    /// What building a vector needs (pulp's token; nothing for `wide`).
    type Ctx: Copy;
    fn splat(ctx: Self::Ctx, x: f64) -> Self;
    fn abs(self) -> Self;
    fn max(self, o: Self) -> Self;
    fn min(self, o: Self) -> Self;
    fn sqrt(self) -> Self;
    fn is_finite(self) -> Self;
    fn cmp_gt(self, o: Self) -> Self;
    fn cmp_ge(self, o: Self) -> Self;
    fn cmp_lt(self, o: Self) -> Self;
    fn cmp_le(self, o: Self) -> Self;
    /// Per lane, `t` where this mask is set, else `f`.
    fn blend(self, t: Self, f: Self) -> Self;
}

/// One SIMD vector of four lanes: what loading and storing rows needs.
pub(crate) trait Lanes4: Lanes {
    fn from_array(ctx: Self::Ctx, v: [f64; 4]) -> Self;
    fn to_array(self) -> [f64; 4];
    /// Bit i set where lane i of the mask is.
    fn move_mask(self) -> u32;
}

/// Trait methods that call the `wide` function of the same shape: `name(args) => path`.
macro_rules! forward {
    ($($name:ident($($arg:ident: $ty:ty),*) -> $ret:ty => $path:path;)*) => {
        $(
            #[inline(always)]
            fn $name(self, $($arg: $ty),*) -> $ret {
                $path(self, $($arg),*)
            }
        )*
    };
}

impl Lanes4 for f64x4 {
    #[inline(always)]
    fn from_array(_: (), v: [f64; 4]) -> Self {
        f64x4::new(v)
    }
    #[inline(always)]
    fn move_mask(self) -> u32 {
        f64x4::move_mask(self) as u32
    }
    forward! {
        to_array() -> [f64; 4] => f64x4::to_array;
    }
}

impl Lanes for f64x4 {
    type Ctx = ();
    #[inline(always)]
    fn splat(_: (), x: f64) -> Self {
        f64x4::splat(x)
    }
    forward! {
        abs() -> Self => f64x4::abs;
        sqrt() -> Self => f64x4::sqrt;
        is_finite() -> Self => f64x4::is_finite;
        max(o: Self) -> Self => f64x4::max;
        min(o: Self) -> Self => f64x4::min;
        cmp_gt(o: Self) -> Self => CmpGt::cmp_gt;
        cmp_ge(o: Self) -> Self => CmpGe::cmp_ge;
        cmp_lt(o: Self) -> Self => CmpLt::cmp_lt;
        cmp_le(o: Self) -> Self => CmpLe::cmp_le;
        blend(t: Self, f: Self) -> Self => f64x4::blend;
    }
}

/// Four lanes in an AVX register, with the token that proves the CPU has AVX2 and FMA.
#[cfg(target_arch = "x86_64")]
#[derive(Clone, Copy)]
pub(crate) struct Avx(pulp::x86::V3, pulp::f64x4);

#[cfg(target_arch = "x86_64")]
mod avx {
    use super::*;
    use pulp::x86::V3;
    use pulp::{f64x4 as P, m64x4};

    impl Avx {
        #[inline(always)]
        fn of(&self, v: P) -> Self {
            Avx(self.0, v)
        }
        #[inline(always)]
        fn mask(&self, m: m64x4) -> Self {
            Avx(self.0, pulp::cast(m))
        }
    }

    macro_rules! binary {
        ($trait:ident, $fn:ident, $op:ident) => {
            impl $trait for Avx {
                type Output = Avx;
                #[inline(always)]
                fn $fn(self, o: Avx) -> Avx {
                    self.of(self.0.$op(self.1, o.1))
                }
            }
        };
    }
    binary!(Add, add, add_f64x4);
    binary!(Sub, sub, sub_f64x4);
    binary!(Mul, mul, mul_f64x4);
    binary!(Div, div, div_f64x4);
    binary!(BitAnd, bitand, and_f64x4);
    binary!(BitXor, bitxor, xor_f64x4);

    impl Neg for Avx {
        type Output = Avx;
        #[inline(always)]
        fn neg(self) -> Avx {
            self.of(self.0.xor_f64x4(self.1, self.0.splat_f64x4(-0.0)))
        }
    }

    impl Not for Avx {
        type Output = Avx;
        #[inline(always)]
        fn not(self) -> Avx {
            let ones: P = pulp::cast([u64::MAX; 4]);
            self.of(self.0.xor_f64x4(self.1, ones))
        }
    }

    impl BitAndAssign for Avx {
        #[inline(always)]
        fn bitand_assign(&mut self, o: Avx) {
            *self = *self & o;
        }
    }

    /// Trait methods on pulp's V3 method of the same shape: `of` wraps a vector result, `mask`
    /// a comparison's mask.
    macro_rules! avx {
        ($($wrap:ident $name:ident($($arg:ident),*) => $op:ident;)*) => {
            $(
                #[inline(always)]
                fn $name(self, $($arg: Self),*) -> Self {
                    self.$wrap(self.0.$op(self.1, $($arg.1),*))
                }
            )*
        };
    }

    impl Lanes4 for Avx {
        #[inline(always)]
        fn from_array(s: V3, [a, b, c, d]: [f64; 4]) -> Self {
            Avx(s, P(a, b, c, d))
        }
        #[inline(always)]
        fn to_array(self) -> [f64; 4] {
            let P(a, b, c, d) = self.1;
            [a, b, c, d]
        }
        #[inline(always)]
        fn move_mask(self) -> u32 {
            let bits: [u64; 4] = pulp::cast(self.1);
            bits.iter()
                .enumerate()
                .fold(0, |acc, (i, b)| acc | (((b >> 63) as u32) << i))
        }
    }

    impl Lanes for Avx {
        type Ctx = V3;
        #[inline(always)]
        fn splat(s: V3, x: f64) -> Self {
            Avx(s, s.splat_f64x4(x))
        }
        #[inline(always)]
        fn is_finite(self) -> Self {
            let inf = self.0.splat_f64x4(f64::INFINITY);
            self.mask(self.0.cmp_lt_f64x4(self.0.abs_f64x4(self.1), inf))
        }
        avx! {
            of abs() => abs_f64x4;
            of sqrt() => sqrt_f64x4;
            of max(o) => max_f64x4;
            of min(o) => min_f64x4;
            mask cmp_gt(o) => cmp_gt_f64x4;
            mask cmp_ge(o) => cmp_ge_f64x4;
            mask cmp_lt(o) => cmp_lt_f64x4;
            mask cmp_le(o) => cmp_le_f64x4;
        }
        #[inline(always)]
        fn blend(self, t: Self, f: Self) -> Self {
            self.of(self.0.select_f64x4(pulp::cast(self.1), t.1, f.1))
        }
    }
}

/// Three independent vectors, one per arm, each operation applied to all three in turn: the
/// three arms' long dependency chains (square root, divisions, the arctangent's polynomial)
/// then sit side by side in the instruction stream, within reach of the CPU's reorder window,
/// instead of one arm's hundred instructions after another's.
#[derive(Clone, Copy)]
pub(crate) struct Tri<L>(pub [L; 3]);

impl<L: Lanes> Tri<L> {
    /// Each of `v`'s values in all four lanes of its vector.
    #[inline(always)]
    pub(crate) fn splat3(ctx: L::Ctx, [a, b, c]: [f64; 3]) -> Self {
        Tri([L::splat(ctx, a), L::splat(ctx, b), L::splat(ctx, c)])
    }
    /// The same vector three times.
    #[inline(always)]
    pub(crate) fn all(v: L) -> Self {
        Tri([v, v, v])
    }
}

/// `Tri`'s methods, element by element, written out (a closure or a loop was left as a call
/// or rolled in the AVX region before).
macro_rules! tri_methods {
    (unary $($name:ident;)*) => {
        $(
            #[inline(always)]
            fn $name(self) -> Self {
                let [a, b, c] = self.0;
                Tri([a.$name(), b.$name(), c.$name()])
            }
        )*
    };
    (binary $($name:ident;)*) => {
        $(
            #[inline(always)]
            fn $name(self, o: Self) -> Self {
                let ([a, b, c], [x, y, z]) = (self.0, o.0);
                Tri([a.$name(x), b.$name(y), c.$name(z)])
            }
        )*
    };
}

/// `Tri`'s operators through the binary form above.
macro_rules! tri_ops {
    ($($trait:ident $fn:ident;)*) => {
        $(
            impl<L: Lanes> $trait for Tri<L> {
                type Output = Self;
                tri_methods! { binary $fn; }
            }
        )*
    };
}
tri_ops! {
    Add add;
    Sub sub;
    Mul mul;
    Div div;
    BitAnd bitand;
    BitXor bitxor;
}

impl<L: Lanes> Neg for Tri<L> {
    type Output = Self;
    tri_methods! { unary neg; }
}

impl<L: Lanes> Not for Tri<L> {
    type Output = Self;
    tri_methods! { unary not; }
}

impl<L: Lanes> BitAndAssign for Tri<L> {
    #[inline(always)]
    fn bitand_assign(&mut self, o: Self) {
        *self = *self & o;
    }
}

impl<L: Lanes> Lanes for Tri<L> {
    type Ctx = L::Ctx;
    #[inline(always)]
    fn splat(ctx: L::Ctx, x: f64) -> Self {
        Tri::all(L::splat(ctx, x))
    }
    tri_methods! { unary abs; sqrt; is_finite; }
    tri_methods! { binary max; min; cmp_gt; cmp_ge; cmp_lt; cmp_le; }
    #[inline(always)]
    fn blend(self, t: Self, f: Self) -> Self {
        let ([m0, m1, m2], [t0, t1, t2], [f0, f1, f2]) = (self.0, t.0, f.0);
        Tri([m0.blend(t0, f0), m1.blend(t1, f1), m2.blend(t2, f2)])
    }
}
