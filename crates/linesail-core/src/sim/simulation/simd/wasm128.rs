//! [`Lanes`] in WebAssembly SIMD128: two lanes in a `v128`, in memory's order (a shuffle
//! of two loads puts the x of two `DVec2`s in one register and their y in another).
//!
//! The web build enables SIMD128 for the whole module (`.cargo/config.toml`), so these are
//! compiled only where every instruction is there. `max` and `min` are WebAssembly's
//! pseudo-maximum and pseudo-minimum with their operands swapped, which give x86's
//! `maxpd` and `minpd` (the other operand where either is NaN), not `f64x2.max` and
//! `f64x2.min`, which give the NaN.

use super::Lanes;
use glam::DVec2;
use std::arch::wasm32::*;
use std::ops::{Add, Div, Mul, Sub};

/// Two f64 lanes in a SIMD128 register.
#[derive(Debug, Clone, Copy)]
pub(in crate::sim::simulation) struct Wasm128(v128);

macro_rules! operator {
    ($trait:ident, $method:ident, $intrinsic:ident) => {
        impl $trait for Wasm128 {
            type Output = Wasm128;
            #[inline(always)]
            fn $method(self, other: Wasm128) -> Wasm128 {
                Wasm128($intrinsic(self.0, other.0))
            }
        }
    };
}
operator!(Add, add, f64x2_add);
operator!(Sub, sub, f64x2_sub);
operator!(Mul, mul, f64x2_mul);
operator!(Div, div, f64x2_div);

impl Lanes for Wasm128 {
    const N: usize = 2;

    #[inline(always)]
    unsafe fn splat(x: f64) -> Self {
        Wasm128(f64x2_splat(x))
    }
    #[inline(always)]
    unsafe fn load(at: *const f64) -> Self {
        Wasm128(v128_load(at as *const v128))
    }
    #[inline(always)]
    unsafe fn store(self, at: *mut f64) {
        v128_store(at as *mut v128, self.0)
    }
    #[inline(always)]
    unsafe fn load_xy(at: *const DVec2) -> (Self, Self) {
        let a = v128_load(at as *const v128);
        let b = v128_load((at as *const f64).add(2) as *const v128);
        (
            Wasm128(i64x2_shuffle::<0, 2>(a, b)),
            Wasm128(i64x2_shuffle::<1, 3>(a, b)),
        )
    }
    #[inline(always)]
    unsafe fn store_xy(at: *mut DVec2, x: Self, y: Self) {
        v128_store(at as *mut v128, i64x2_shuffle::<0, 2>(x.0, y.0));
        let next = (at as *mut f64).add(2) as *mut v128;
        v128_store(next, i64x2_shuffle::<1, 3>(x.0, y.0));
    }
    #[inline(always)]
    unsafe fn load_in_lane_order(at: *const f64) -> Self {
        Self::load(at)
    }
    #[inline(always)]
    unsafe fn store_in_order(self, at: *mut f64) {
        self.store(at)
    }
    #[inline(always)]
    unsafe fn below(i: usize, split: usize) -> Self {
        let lane = |j: usize| if i + j < split { -1 } else { 0 };
        Wasm128(i64x2(lane(0), lane(1)))
    }
    #[inline(always)]
    unsafe fn columns(row: impl Fn(usize) -> *const f64) -> [Self; 4] {
        let (r0, r1) = (row(0), row(1));
        let (lo0, hi0) = (
            v128_load(r0 as *const v128),
            v128_load(r0.add(2) as *const v128),
        );
        let (lo1, hi1) = (
            v128_load(r1 as *const v128),
            v128_load(r1.add(2) as *const v128),
        );
        [
            Wasm128(i64x2_shuffle::<0, 2>(lo0, lo1)),
            Wasm128(i64x2_shuffle::<1, 3>(lo0, lo1)),
            Wasm128(i64x2_shuffle::<0, 2>(hi0, hi1)),
            Wasm128(i64x2_shuffle::<1, 3>(hi0, hi1)),
        ]
    }

    #[inline(always)]
    fn sqrt(self) -> Self {
        Wasm128(f64x2_sqrt(self.0))
    }
    #[inline(always)]
    fn abs(self) -> Self {
        Wasm128(f64x2_abs(self.0))
    }
    #[inline(always)]
    fn max(self, other: Self) -> Self {
        // pmax(a, b) = a < b ? b : a, so pmax(other, self) = other < self ? self : other.
        Wasm128(f64x2_pmax(other.0, self.0))
    }
    #[inline(always)]
    fn min(self, other: Self) -> Self {
        // pmin(a, b) = b < a ? b : a, so pmin(other, self) = self < other ? self : other.
        Wasm128(f64x2_pmin(other.0, self.0))
    }
    #[inline(always)]
    fn lt(self, other: Self) -> Self {
        Wasm128(f64x2_lt(self.0, other.0))
    }
    #[inline(always)]
    fn le(self, other: Self) -> Self {
        Wasm128(f64x2_le(self.0, other.0))
    }
    #[inline(always)]
    fn gt(self, other: Self) -> Self {
        Wasm128(f64x2_gt(self.0, other.0))
    }
    #[inline(always)]
    fn ge(self, other: Self) -> Self {
        Wasm128(f64x2_ge(self.0, other.0))
    }
    #[inline(always)]
    fn eq(self, other: Self) -> Self {
        Wasm128(f64x2_eq(self.0, other.0))
    }
    #[inline(always)]
    fn unordered(self, other: Self) -> Self {
        // Ordered where both equal themselves.
        Wasm128(v128_not(v128_and(
            f64x2_eq(self.0, self.0),
            f64x2_eq(other.0, other.0),
        )))
    }
    #[inline(always)]
    fn and(self, other: Self) -> Self {
        Wasm128(v128_and(self.0, other.0))
    }
    #[inline(always)]
    fn or(self, other: Self) -> Self {
        Wasm128(v128_or(self.0, other.0))
    }
    #[inline(always)]
    fn select(mask: Self, a: Self, b: Self) -> Self {
        Wasm128(v128_bitselect(a.0, b.0, mask.0))
    }
    #[inline(always)]
    fn any(self) -> bool {
        v128_any_true(self.0)
    }
    #[inline(always)]
    fn all(self) -> bool {
        i64x2_all_true(self.0)
    }
    #[inline(always)]
    fn truncate(self) -> [i32; 4] {
        let t = i32x4_trunc_sat_f64x2_zero(self.0);
        [i32x4_extract_lane::<0>(t), i32x4_extract_lane::<1>(t), 0, 0]
    }
}
