//! [`Lanes`] in AVX2: four lanes in a `__m256d`.
//!
//! Unpacking two registers of `DVec2`s gives the lanes in the order 0, 2, 1, 3, and that
//! is the lanes' order here: [`Lanes::store_xy`] undoes it, [`Lanes::store_in_order`] and
//! [`Lanes::load_in_lane_order`] move scalars between it and memory's, and
//! [`Lanes::below`] counts a lane's place by it.
//!
//! The operations are `#[inline(always)]` and carry no `target_feature` of their own: they
//! are only ever inlined into a function compiled for AVX2 (`Simulation::advance_avx2`,
//! the tests' own), where the intrinsics inline too.

use super::Lanes;
use glam::DVec2;
use std::arch::x86_64::*;
use std::ops::{Add, Div, Mul, Sub};

/// Four f64 lanes in an AVX2 register.
#[derive(Debug, Clone, Copy)]
pub(in crate::sim::simulation) struct Avx2(__m256d);

macro_rules! operator {
    ($trait:ident, $method:ident, $intrinsic:ident) => {
        impl $trait for Avx2 {
            type Output = Avx2;
            #[inline(always)]
            fn $method(self, other: Avx2) -> Avx2 {
                // SAFETY: an Avx2 exists only where the CPU has AVX2.
                Avx2(unsafe { $intrinsic(self.0, other.0) })
            }
        }
    };
}
operator!(Add, add, _mm256_add_pd);
operator!(Sub, sub, _mm256_sub_pd);
operator!(Mul, mul, _mm256_mul_pd);
operator!(Div, div, _mm256_div_pd);

/// A comparison of two `Avx2`s by the predicate `$p`.
macro_rules! compare {
    ($a:expr, $b:expr, $p:ident) => {
        // SAFETY: an Avx2 exists only where the CPU has AVX2.
        Avx2(unsafe { _mm256_cmp_pd::<$p>($a.0, $b.0) })
    };
}

impl Lanes for Avx2 {
    const N: usize = 4;

    #[inline(always)]
    unsafe fn splat(x: f64) -> Self {
        Avx2(_mm256_set1_pd(x))
    }
    #[inline(always)]
    unsafe fn load(at: *const f64) -> Self {
        Avx2(_mm256_loadu_pd(at))
    }
    #[inline(always)]
    unsafe fn store(self, at: *mut f64) {
        _mm256_storeu_pd(at, self.0)
    }
    #[inline(always)]
    unsafe fn load_xy(at: *const DVec2) -> (Self, Self) {
        let a = _mm256_loadu_pd(at as *const f64);
        let b = _mm256_loadu_pd((at as *const f64).add(4));
        (
            Avx2(_mm256_unpacklo_pd(a, b)),
            Avx2(_mm256_unpackhi_pd(a, b)),
        )
    }
    #[inline(always)]
    unsafe fn store_xy(at: *mut DVec2, x: Self, y: Self) {
        _mm256_storeu_pd(at as *mut f64, _mm256_unpacklo_pd(x.0, y.0));
        _mm256_storeu_pd((at as *mut f64).add(4), _mm256_unpackhi_pd(x.0, y.0));
    }
    #[inline(always)]
    unsafe fn load_in_lane_order(at: *const f64) -> Self {
        Avx2(_mm256_permute4x64_pd::<0b11_01_10_00>(_mm256_loadu_pd(at)))
    }
    #[inline(always)]
    unsafe fn store_in_order(self, at: *mut f64) {
        _mm256_storeu_pd(at, _mm256_permute4x64_pd::<0b11_01_10_00>(self.0));
    }
    #[inline(always)]
    unsafe fn below(i: usize, split: usize) -> Self {
        if i + 4 <= split {
            Avx2(_mm256_castsi256_pd(_mm256_set1_epi64x(-1)))
        } else if i >= split {
            Avx2(_mm256_setzero_pd())
        } else {
            let offsets = _mm256_setr_pd(0.0, 2.0, 1.0, 3.0);
            let at = _mm256_add_pd(_mm256_set1_pd(i as f64), offsets);
            Avx2(_mm256_cmp_pd::<_CMP_LT_OQ>(
                at,
                _mm256_set1_pd(split as f64),
            ))
        }
    }
    #[inline(always)]
    unsafe fn columns(row: impl Fn(usize) -> *const f64) -> [Self; 4] {
        let (q0, q1) = (_mm256_loadu_pd(row(0)), _mm256_loadu_pd(row(1)));
        let (q2, q3) = (_mm256_loadu_pd(row(2)), _mm256_loadu_pd(row(3)));
        let (a0, a1) = (_mm256_unpacklo_pd(q0, q1), _mm256_unpackhi_pd(q0, q1));
        let (a2, a3) = (_mm256_unpacklo_pd(q2, q3), _mm256_unpackhi_pd(q2, q3));
        [
            Avx2(_mm256_permute2f128_pd::<0x20>(a0, a2)),
            Avx2(_mm256_permute2f128_pd::<0x20>(a1, a3)),
            Avx2(_mm256_permute2f128_pd::<0x31>(a0, a2)),
            Avx2(_mm256_permute2f128_pd::<0x31>(a1, a3)),
        ]
    }

    #[inline(always)]
    fn sqrt(self) -> Self {
        // SAFETY (this and the rest): an Avx2 exists only where the CPU has AVX2.
        Avx2(unsafe { _mm256_sqrt_pd(self.0) })
    }
    #[inline(always)]
    fn abs(self) -> Self {
        Avx2(unsafe { _mm256_andnot_pd(_mm256_set1_pd(-0.0), self.0) })
    }
    #[inline(always)]
    fn max(self, other: Self) -> Self {
        Avx2(unsafe { _mm256_max_pd(self.0, other.0) })
    }
    #[inline(always)]
    fn min(self, other: Self) -> Self {
        Avx2(unsafe { _mm256_min_pd(self.0, other.0) })
    }
    #[inline(always)]
    fn lt(self, other: Self) -> Self {
        compare!(self, other, _CMP_LT_OQ)
    }
    #[inline(always)]
    fn le(self, other: Self) -> Self {
        compare!(self, other, _CMP_LE_OQ)
    }
    #[inline(always)]
    fn gt(self, other: Self) -> Self {
        compare!(self, other, _CMP_GT_OQ)
    }
    #[inline(always)]
    fn ge(self, other: Self) -> Self {
        compare!(self, other, _CMP_GE_OQ)
    }
    #[inline(always)]
    fn eq(self, other: Self) -> Self {
        compare!(self, other, _CMP_EQ_OQ)
    }
    #[inline(always)]
    fn unordered(self, other: Self) -> Self {
        compare!(self, other, _CMP_UNORD_Q)
    }
    #[inline(always)]
    fn and(self, other: Self) -> Self {
        Avx2(unsafe { _mm256_and_pd(self.0, other.0) })
    }
    #[inline(always)]
    fn or(self, other: Self) -> Self {
        Avx2(unsafe { _mm256_or_pd(self.0, other.0) })
    }
    #[inline(always)]
    fn select(mask: Self, a: Self, b: Self) -> Self {
        Avx2(unsafe { _mm256_blendv_pd(b.0, a.0, mask.0) })
    }
    #[inline(always)]
    fn any(self) -> bool {
        unsafe { _mm256_movemask_pd(self.0) != 0 }
    }
    #[inline(always)]
    fn all(self) -> bool {
        unsafe { _mm256_movemask_pd(self.0) == 0b1111 }
    }
    #[inline(always)]
    fn truncate(self) -> [i32; 4] {
        let mut out = [0i32; 4];
        unsafe {
            _mm_storeu_si128(
                out.as_mut_ptr() as *mut __m128i,
                _mm256_cvttpd_epi32(self.0),
            )
        };
        out
    }
}
