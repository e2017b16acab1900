//! What the AVX2 passes share: a run of four `DVec2`s held x and y apart in two registers,
//! and a lane's class on either side of the line-canopy boundary.
//!
//! Unpacking two registers of `DVec2`s gives the lanes in the order 0, 2, 1, 3: every lane
//! vector of the passes keeps that order (a lane is one segment or node whatever its
//! place), [`store_xy`] undoes it, and [`store_in_order`] puts a lane vector of scalars
//! back in memory order.

use glam::DVec2;
use std::arch::x86_64::*;

/// x and y of the four vectors from `at`.
///
/// # Safety
/// The CPU must have AVX2, and `at..at + 4` must be readable.
#[inline]
#[target_feature(enable = "avx2")]
pub(super) unsafe fn load_xy(at: *const DVec2) -> (__m256d, __m256d) {
    let a = _mm256_loadu_pd(at as *const f64);
    let b = _mm256_loadu_pd((at as *const f64).add(4));
    (_mm256_unpacklo_pd(a, b), _mm256_unpackhi_pd(a, b))
}

/// Four vectors from their x and y, at `at`.
///
/// # Safety
/// The CPU must have AVX2, and `at..at + 4` must be writable.
#[inline]
#[target_feature(enable = "avx2")]
pub(super) unsafe fn store_xy(at: *mut DVec2, x: __m256d, y: __m256d) {
    _mm256_storeu_pd(at as *mut f64, _mm256_unpacklo_pd(x, y));
    _mm256_storeu_pd((at as *mut f64).add(4), _mm256_unpackhi_pd(x, y));
}

/// A lane vector of four scalars stored in memory order at `at`.
///
/// # Safety
/// The CPU must have AVX2, and `at..at + 4` must be writable.
#[inline]
#[target_feature(enable = "avx2")]
pub(super) unsafe fn store_in_order(at: *mut f64, x: __m256d) {
    _mm256_storeu_pd(at, _mm256_permute4x64_pd::<0b11_01_10_00>(x));
}

/// Four scalars from `at` in the lanes' order.
///
/// # Safety
/// The CPU must have AVX2, and `at..at + 4` must be readable.
#[inline]
#[target_feature(enable = "avx2")]
pub(super) unsafe fn load_in_lane_order(at: *const f64) -> __m256d {
    _mm256_permute4x64_pd::<0b11_01_10_00>(_mm256_loadu_pd(at))
}

/// Which lanes of the four from `i` lie below `split` (the first class's): all ones
/// there, zero elsewhere, in the lanes' order.
///
/// # Safety
/// The CPU must have AVX2.
#[inline]
#[target_feature(enable = "avx2")]
pub(super) unsafe fn below(i: usize, split: usize) -> __m256d {
    if i + 4 <= split {
        _mm256_castsi256_pd(_mm256_set1_epi64x(-1))
    } else if i >= split {
        _mm256_setzero_pd()
    } else {
        let offsets = _mm256_setr_pd(0.0, 2.0, 1.0, 3.0);
        let at = _mm256_add_pd(_mm256_set1_pd(i as f64), offsets);
        _mm256_cmp_pd::<_CMP_LT_OQ>(at, _mm256_set1_pd(split as f64))
    }
}

/// `a` where `mask` is set, else `b`, of two constants.
///
/// # Safety
/// The CPU must have AVX2.
#[inline]
#[target_feature(enable = "avx2")]
pub(super) unsafe fn pick(mask: __m256d, a: f64, b: f64) -> __m256d {
    _mm256_blendv_pd(_mm256_set1_pd(b), _mm256_set1_pd(a), mask)
}
