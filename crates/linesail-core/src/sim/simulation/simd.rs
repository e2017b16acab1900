//! A vector of f64 lanes, for the step's packed passes (`segment_pass.rs`, `interior.rs`):
//! written once over [`Lanes`] and compiled for each instruction set that has one, AVX2 on
//! x86_64 (four lanes, `simd/avx2.rs`) and SIMD128 on wasm32 (two, `simd/wasm128.rs`).
//!
//! Every operation is one IEEE operation per lane, rounding each lane as the scalar
//! operation does (Rust contracts nothing into fused multiply-adds), so a pass written
//! over lanes gives the plain step's bits wherever it does the plain step's operations in
//! its order. Where a lane vector holds a run of nodes, a lane's place in the register
//! need not be its node's place in the run ([`Lanes::load_xy`]): every lane vector of a
//! pass keeps the one order [`Lanes::load_xy`] gives, and only the loads and stores know it.
//!
//! A value of a `Lanes` type exists only where its instruction set does: every constructor
//! is `unsafe`, with that as its condition, and the operations on values are safe.

use glam::DVec2;
use std::ops::{Add, Div, Mul, Sub};

#[cfg(target_arch = "x86_64")]
mod avx2;
#[cfg(target_arch = "x86_64")]
pub(super) use avx2::Avx2;
#[cfg(all(target_arch = "wasm32", target_feature = "simd128"))]
mod wasm128;
#[cfg(all(target_arch = "wasm32", target_feature = "simd128"))]
pub(super) use wasm128::Wasm128;

/// `N` f64 lanes: arithmetic by operators, comparisons giving masks (all ones or zero in a
/// lane, held in the same type), and the loads and stores of the step's arrays.
pub(super) trait Lanes:
    Copy + Add<Output = Self> + Sub<Output = Self> + Mul<Output = Self> + Div<Output = Self>
{
    /// Lanes in a vector (at most four).
    const N: usize;

    /// `x` in every lane.
    ///
    /// # Safety
    /// The CPU must have the instruction set.
    unsafe fn splat(x: f64) -> Self;
    /// `N` f64s from `at`, each to the lane of its place in memory (scratch's order).
    ///
    /// # Safety
    /// As [`Lanes::splat`], and `at..at + N` must be readable.
    unsafe fn load(at: *const f64) -> Self;
    /// The lanes to `at..at + N` as [`Lanes::load`] reads them.
    ///
    /// # Safety
    /// `at..at + N` must be writable.
    unsafe fn store(self, at: *mut f64);
    /// x and y of the `N` vectors from `at`, in the lanes' order.
    ///
    /// # Safety
    /// As [`Lanes::splat`], and `at..at + N` must be readable.
    unsafe fn load_xy(at: *const DVec2) -> (Self, Self);
    /// `N` vectors from their x and y (in the lanes' order), at `at`.
    ///
    /// # Safety
    /// `at..at + N` must be writable.
    unsafe fn store_xy(at: *mut DVec2, x: Self, y: Self);
    /// `N` scalars from `at` in the lanes' order.
    ///
    /// # Safety
    /// As [`Lanes::splat`], and `at..at + N` must be readable.
    unsafe fn load_in_lane_order(at: *const f64) -> Self;
    /// The lanes (in the lanes' order) to `at..at + N` in memory order.
    ///
    /// # Safety
    /// `at..at + N` must be writable.
    unsafe fn store_in_order(self, at: *mut f64);
    /// The mask of the lanes of the run from `i` that lie below `split`.
    ///
    /// # Safety
    /// As [`Lanes::splat`].
    unsafe fn below(i: usize, split: usize) -> Self;
    /// The four columns `[x0, dx, y0, dy]` of the rows `row(j)` points at, lane j from row
    /// j in scratch's order (as [`Lanes::load`]).
    ///
    /// # Safety
    /// As [`Lanes::splat`], and each `row(j)..row(j) + 4` (j < `N`) must be readable.
    unsafe fn columns(row: impl Fn(usize) -> *const f64) -> [Self; 4];

    /// The square root.
    fn sqrt(self) -> Self;
    /// The magnitude (the sign bit cleared).
    fn abs(self) -> Self;
    /// `self > other ? self : other`: `other` where either is NaN, as `f64::max(x, 0.0)`
    /// gives 0 for a NaN x.
    fn max(self, other: Self) -> Self;
    /// `self < other ? self : other`: `other` where either is NaN.
    fn min(self, other: Self) -> Self;
    /// Ordered comparisons (false where either is NaN).
    fn lt(self, other: Self) -> Self;
    /// `self <= other`, false where either is NaN.
    fn le(self, other: Self) -> Self;
    /// `self > other`, false where either is NaN.
    fn gt(self, other: Self) -> Self;
    /// `self >= other`, false where either is NaN.
    fn ge(self, other: Self) -> Self;
    /// `self == other`, false where either is NaN.
    fn eq(self, other: Self) -> Self;
    /// Where either is NaN.
    fn unordered(self, other: Self) -> Self;
    /// Both masks.
    fn and(self, other: Self) -> Self;
    /// Either mask.
    fn or(self, other: Self) -> Self;
    /// `a` where `mask` is set, else `b`.
    fn select(mask: Self, a: Self, b: Self) -> Self;
    /// Whether any lane of the mask is set.
    fn any(self) -> bool;
    /// Whether every lane of the mask is set.
    fn all(self) -> bool;
    /// Each lane truncated to an integer, lane j (scratch's order) at j; for lanes
    /// already inside the i32 range.
    fn truncate(self) -> [i32; 4];
}
