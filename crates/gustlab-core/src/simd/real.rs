//! The number types the per-vehicle and the lane kernels share: `f64` (one vehicle) and [`F4`]
//! (4 vehicles, one per lane), behind one trait [`Real`].
//!
//! Code written once over `R: Real` runs the *same IEEE operations in the same order* for every
//! lane as for one `f64`: every `F4` operation is the `f64` operation applied lane by lane, masks
//! select instead of branching, and functions without a vector form (`atan2`, `asin`, …) are the
//! same libm call made per lane. So a vehicle's result does not depend on whether it ran alone or
//! in a lane, on its lane or on its neighbours — the bit-identity the engine's determinism rests on
//! (`tests/lanes_differential.rs`).
//!
//! Rules for generic code: no `mul_add` (Rust never contracts `a*b + c` itself), the same
//! association of sums as the scalar formula, and branches on data only through [`Real::select`]
//! (a lane's untaken side may compute garbage such as inf/NaN: it is discarded, never trapped).
//! Rare, expensive paths (fallbacks) are computed only when [`Mask::any`] lane needs them.

use std::ops::{Add, BitAnd, BitOr, Div, Mul, Neg, Not, Sub};

/// Vehicles per lane group.
pub const LANES: usize = 4;

/// One f64 per lane (the layout of [`crate::simd::avx4`]'s AVX register type).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
#[repr(C, align(32))]
pub struct F4(pub [f64; LANES]);

/// One truth value per lane: all bits set (true) or none (false), as a vector compare yields, so
/// that selects and mask logic stay in vector registers.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
#[repr(C, align(32))]
pub struct M4(pub [u64; LANES]);

impl M4 {
    #[inline(always)]
    pub fn from_bools(b: [bool; LANES]) -> M4 {
        M4(b.map(|x| if x { !0 } else { 0 }))
    }
}

macro_rules! lanewise {
    ($tr:ident, $f:ident, $op:tt) => {
        impl $tr for F4 {
            type Output = F4;
            #[inline(always)]
            fn $f(self, o: F4) -> F4 {
                let (a, b) = (self.0, o.0);
                F4([a[0] $op b[0], a[1] $op b[1], a[2] $op b[2], a[3] $op b[3]])
            }
        }
    };
}
lanewise!(Add, add, +);
lanewise!(Sub, sub, -);
lanewise!(Mul, mul, *);
lanewise!(Div, div, /);

impl Neg for F4 {
    type Output = F4;
    #[inline(always)]
    fn neg(self) -> F4 {
        F4(self.0.map(|x| -x))
    }
}

macro_rules! maskwise {
    ($tr:ident, $f:ident, $op:tt) => {
        impl $tr for M4 {
            type Output = M4;
            #[inline(always)]
            fn $f(self, o: M4) -> M4 {
                let (a, b) = (self.0, o.0);
                M4([a[0] $op b[0], a[1] $op b[1], a[2] $op b[2], a[3] $op b[3]])
            }
        }
    };
}
maskwise!(BitAnd, bitand, &);
maskwise!(BitOr, bitor, |);

impl Not for M4 {
    type Output = M4;
    #[inline(always)]
    fn not(self) -> M4 {
        let a = self.0;
        M4([!a[0], !a[1], !a[2], !a[3]])
    }
}

/// A per-lane truth value.
pub trait Mask: Copy + std::fmt::Debug + BitAnd<Output = Self> + BitOr<Output = Self> + Not<Output = Self> {
    fn splat(b: bool) -> Self;
    /// Whether any lane is true.
    fn any(self) -> bool;
    /// Whether every lane is true.
    fn all(self) -> bool;
    fn lane(self, l: usize) -> bool;
}

impl Mask for bool {
    #[inline(always)]
    fn splat(b: bool) -> bool {
        b
    }
    #[inline(always)]
    fn any(self) -> bool {
        self
    }
    #[inline(always)]
    fn all(self) -> bool {
        self
    }
    #[inline(always)]
    fn lane(self, _l: usize) -> bool {
        self
    }
}

impl Mask for M4 {
    #[inline(always)]
    fn splat(b: bool) -> M4 {
        M4([if b { !0 } else { 0 }; LANES])
    }
    #[inline(always)]
    fn any(self) -> bool {
        let a = self.0;
        ((a[0] | a[1]) | (a[2] | a[3])) != 0
    }
    #[inline(always)]
    fn all(self) -> bool {
        let a = self.0;
        ((a[0] & a[1]) & (a[2] & a[3])) != 0
    }
    #[inline(always)]
    fn lane(self, l: usize) -> bool {
        self.0[l] != 0
    }
}

/// `f64` or [`F4`]: the arithmetic generic kernels are written in (see the module rules).
pub trait Real:
    Copy
    + std::fmt::Debug
    + Add<Output = Self>
    + Sub<Output = Self>
    + Mul<Output = Self>
    + Div<Output = Self>
    + Neg<Output = Self>
{
    type Mask: Mask;
    /// Number of lanes (1 for `f64`).
    const LANES: usize;

    fn splat(x: f64) -> Self;
    fn lane(self, l: usize) -> f64;
    fn set_lane(&mut self, l: usize, x: f64);
    /// `f` applied to every lane (for functions without a vector form: the same call per lane).
    fn map(self, f: impl Fn(f64) -> f64) -> Self;
    fn zip_map(self, o: Self, f: impl Fn(f64, f64) -> f64) -> Self;
    /// `if m { a } else { b }` per lane.
    fn select(m: Self::Mask, a: Self, b: Self) -> Self;
    fn lt(self, o: Self) -> Self::Mask;
    fn le(self, o: Self) -> Self::Mask;
    fn gt(self, o: Self) -> Self::Mask;
    fn ge(self, o: Self) -> Self::Mask;
    fn is_finite(self) -> Self::Mask;
    /// Whether the sign bit is set (also for −0 and NaN).
    fn sign_negative(self) -> Self::Mask;

    /// The larger of `self` and `o` per lane: `o` where `self < o` or `self` is NaN, else `self`
    /// (so NaN yields the other operand, as `f64::max`). Spelled out rather than `f64::max`, whose
    /// sign of a zero result (max(−0, +0)) LLVM may choose differently for a constant operand:
    /// every lane type must give the same bits ([`crate::simd::avx4`]).
    #[inline(always)]
    fn max(self, o: Self) -> Self {
        Self::select(self.lt(o) | !self.le(self), o, self)
    }
    /// The smaller per lane: `o` where `self > o` or `self` is NaN, else `self` (as [`Self::max`]).
    #[inline(always)]
    fn min(self, o: Self) -> Self {
        Self::select(self.gt(o) | !self.le(self), o, self)
    }
    #[inline(always)]
    fn abs(self) -> Self {
        self.map(f64::abs)
    }
    #[inline(always)]
    fn sqrt(self) -> Self {
        self.map(f64::sqrt)
    }
    /// `x.max(lo).min(hi)`: never panics (lo > hi yields hi; NaN x yields lo).
    #[inline(always)]
    fn clamp_to(self, lo: f64, hi: f64) -> Self {
        self.max(Self::splat(lo)).min(Self::splat(hi))
    }
    /// `f64::clamp(lo, hi)` per lane (for lo ≤ hi: below lo → lo, above hi → hi, NaN stays
    /// NaN), as compares and selects, so it vectorises.
    #[inline(always)]
    fn clamp_like_f64(self, lo: f64, hi: f64) -> Self {
        let (lo, hi) = (Self::splat(lo), Self::splat(hi));
        Self::select(self.lt(lo), lo, Self::select(self.gt(hi), hi, self))
    }
    /// `self` where finite, else `fallback`.
    #[inline(always)]
    fn finite_or(self, fallback: f64) -> Self {
        Self::select(self.is_finite(), self, Self::splat(fallback))
    }
}

impl Real for f64 {
    type Mask = bool;
    const LANES: usize = 1;
    #[inline(always)]
    fn splat(x: f64) -> f64 {
        x
    }
    #[inline(always)]
    fn lane(self, _l: usize) -> f64 {
        self
    }
    #[inline(always)]
    fn set_lane(&mut self, _l: usize, x: f64) {
        *self = x;
    }
    #[inline(always)]
    fn map(self, f: impl Fn(f64) -> f64) -> f64 {
        f(self)
    }
    #[inline(always)]
    fn zip_map(self, o: f64, f: impl Fn(f64, f64) -> f64) -> f64 {
        f(self, o)
    }
    #[inline(always)]
    fn select(m: bool, a: f64, b: f64) -> f64 {
        if m {
            a
        } else {
            b
        }
    }
    #[inline(always)]
    fn lt(self, o: f64) -> bool {
        self < o
    }
    #[inline(always)]
    fn le(self, o: f64) -> bool {
        self <= o
    }
    #[inline(always)]
    fn gt(self, o: f64) -> bool {
        self > o
    }
    #[inline(always)]
    fn ge(self, o: f64) -> bool {
        self >= o
    }
    #[inline(always)]
    fn is_finite(self) -> bool {
        f64::is_finite(self)
    }
    #[inline(always)]
    fn sign_negative(self) -> bool {
        f64::is_sign_negative(self)
    }
}

macro_rules! compare4 {
    ($f:ident, $op:tt) => {
        #[inline(always)]
        fn $f(self, o: F4) -> M4 {
            let (a, b) = (self.0, o.0);
            M4::from_bools([a[0] $op b[0], a[1] $op b[1], a[2] $op b[2], a[3] $op b[3]])
        }
    };
}

impl Real for F4 {
    type Mask = M4;
    const LANES: usize = LANES;
    #[inline(always)]
    fn splat(x: f64) -> F4 {
        F4([x; LANES])
    }
    #[inline(always)]
    fn lane(self, l: usize) -> f64 {
        self.0[l]
    }
    #[inline(always)]
    fn set_lane(&mut self, l: usize, x: f64) {
        self.0[l] = x;
    }
    #[inline(always)]
    fn map(self, f: impl Fn(f64) -> f64) -> F4 {
        let a = self.0;
        F4([f(a[0]), f(a[1]), f(a[2]), f(a[3])])
    }
    #[inline(always)]
    fn zip_map(self, o: F4, f: impl Fn(f64, f64) -> f64) -> F4 {
        let (a, b) = (self.0, o.0);
        F4([f(a[0], b[0]), f(a[1], b[1]), f(a[2], b[2]), f(a[3], b[3])])
    }
    #[inline(always)]
    fn select(m: M4, a: F4, b: F4) -> F4 {
        let (m, a, b) = (m.0, a.0, b.0);
        let pick = |m: u64, a: f64, b: f64| f64::from_bits((m & a.to_bits()) | (!m & b.to_bits()));
        F4([
            pick(m[0], a[0], b[0]),
            pick(m[1], a[1], b[1]),
            pick(m[2], a[2], b[2]),
            pick(m[3], a[3], b[3]),
        ])
    }
    compare4!(lt, <);
    compare4!(le, <=);
    compare4!(gt, >);
    compare4!(ge, >=);
    #[inline(always)]
    fn is_finite(self) -> M4 {
        M4::from_bools(self.0.map(f64::is_finite))
    }
    #[inline(always)]
    fn sign_negative(self) -> M4 {
        M4::from_bools(self.0.map(f64::is_sign_negative))
    }
}

/// Whether this CPU runs the AVX2 builds of the lane kernels.
pub fn avx2_available() -> bool {
    #[cfg(target_arch = "x86_64")]
    {
        is_x86_feature_detected!("avx2")
    }
    #[cfg(not(target_arch = "x86_64"))]
    {
        false
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn f4_is_f64_per_lane() {
        let a = F4([1.5, -0.0, f64::NAN, 3.0]);
        let b = F4([2.0, 0.0, 1.0, f64::INFINITY]);
        let m = a.max(b);
        for l in 0..LANES {
            assert_eq!(m.0[l].to_bits(), Real::max(a.0[l], b.0[l]).to_bits());
            assert_eq!(a.lt(b).lane(l), a.0[l] < b.0[l]);
            assert_eq!(a.is_finite().lane(l), a.0[l].is_finite());
        }
        // Real::max is f64::max up to the sign of a zero result, and fixes it: max(−0, +0) = −0.
        for (x, y) in [(1.0, f64::NAN), (f64::NAN, -2.0), (3.0, -4.0), (-0.0, 5.0)] {
            assert_eq!(Real::max(x, y).to_bits(), f64::max(x, y).to_bits());
            assert_eq!(Real::min(x, y).to_bits(), f64::min(x, y).to_bits());
        }
        assert_eq!(Real::max(-0.0, 0.0).to_bits(), (-0.0f64).to_bits());
        assert_eq!(Real::min(0.0, -0.0).to_bits(), 0.0f64.to_bits());
        let s = F4::select(M4::from_bools([true, false, true, false]), a, b);
        assert_eq!(s.0[1], 0.0);
        assert!(s.0[2].is_nan());
        assert!(M4::from_bools([false, true, false, false]).any() && !M4::from_bools([true, true, false, true]).all());
        assert!(M4::splat(true).all() && !(!M4::splat(true)).any());
    }
}
