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

#[cfg(test)]
mod tests {
    use super::super::Packed;
    use super::Lanes;
    use glam::DVec2;

    /// Values where the instruction sets' operations part ways, if anywhere: signed zeros,
    /// a subnormal, the infinities, NaN, and ordinary ones.
    const SPECIAL: [f64; 12] = [
        0.0,
        -0.0,
        1.0,
        -1.5,
        2.5,
        3.0,
        1e300,
        -1e-300,
        f64::MIN_POSITIVE / 4.0,
        f64::INFINITY,
        f64::NEG_INFINITY,
        f64::NAN,
    ];

    fn same(a: f64, b: f64) -> bool {
        a.to_bits() == b.to_bits() || (a.is_nan() && b.is_nan())
    }

    fn mask(on: bool) -> u64 {
        if on {
            u64::MAX
        } else {
            0
        }
    }

    /// `f` of the lanes of `a` and `b` (`Packed::N` of them, from memory), stored back.
    ///
    /// # Safety
    /// The CPU must have the lane vector's instruction set.
    #[inline(always)]
    unsafe fn lanes2(a: &[f64], b: &[f64], f: impl Fn(Packed, Packed) -> Packed) -> [f64; 4] {
        assert!(a.len() >= Packed::N && b.len() >= Packed::N);
        let mut out = [0.0; 4];
        f(Packed::load(a.as_ptr()), Packed::load(b.as_ptr())).store(out.as_mut_ptr());
        out
    }

    /// The whole contract of [`Lanes`], lane by lane against the scalar operations.
    ///
    /// # Safety
    /// The CPU must have the lane vector's instruction set.
    #[cfg_attr(target_arch = "x86_64", target_feature(enable = "avx2"))]
    unsafe fn check_the_contract() {
        let n = Packed::N;
        let pairs: Vec<(f64, f64)> = SPECIAL
            .iter()
            .flat_map(|&a| SPECIAL.iter().map(move |&b| (a, b)))
            .collect();
        for chunk in pairs.chunks_exact(n) {
            let a: Vec<f64> = chunk.iter().map(|p| p.0).collect();
            let b: Vec<f64> = chunk.iter().map(|p| p.1).collect();
            type Scalar = fn(f64, f64) -> f64;
            type Packed2 = fn(Packed, Packed) -> Packed;
            let arithmetic: [(&str, Packed2, Scalar); 7] = [
                ("add", |x, y| x + y, |x, y| x + y),
                ("sub", |x, y| x - y, |x, y| x - y),
                ("mul", |x, y| x * y, |x, y| x * y),
                ("div", |x, y| x / y, |x, y| x / y),
                ("max", |x, y| x.max(y), |x, y| if x > y { x } else { y }),
                ("min", |x, y| x.min(y), |x, y| if x < y { x } else { y }),
                ("sqrt, abs", |x, _| x.sqrt().abs(), |x, _| x.sqrt().abs()),
            ];
            for (name, packed, scalar) in arithmetic {
                let got = lanes2(&a, &b, packed);
                for j in 0..n {
                    let want = scalar(a[j], b[j]);
                    assert!(same(got[j], want), "{name}({}, {}): {}", a[j], b[j], got[j]);
                }
            }
            type Test = fn(f64, f64) -> bool;
            let comparisons: [(&str, Packed2, Test); 6] = [
                ("lt", |x, y| x.lt(y), |x, y| x < y),
                ("le", |x, y| x.le(y), |x, y| x <= y),
                ("gt", |x, y| x.gt(y), |x, y| x > y),
                ("ge", |x, y| x.ge(y), |x, y| x >= y),
                ("eq", |x, y| x.eq(y), |x, y| x == y),
                (
                    "unordered",
                    |x, y| x.unordered(y),
                    |x, y| x.is_nan() || y.is_nan(),
                ),
            ];
            for (name, packed, scalar) in comparisons {
                let got = lanes2(&a, &b, packed);
                for j in 0..n {
                    let want = mask(scalar(a[j], b[j]));
                    assert_eq!(got[j].to_bits(), want, "{name}({}, {})", a[j], b[j]);
                }
                // The mask selects, combines and reduces as booleans do.
                let picked = lanes2(&a, &b, |x, y| Packed::select(packed(x, y), x, y));
                let both = lanes2(&a, &b, |x, y| packed(x, y).and(x.lt(y)));
                let either = lanes2(&a, &b, |x, y| packed(x, y).or(x.lt(y)));
                for j in 0..n {
                    let on = scalar(a[j], b[j]);
                    assert!(same(picked[j], if on { a[j] } else { b[j] }), "{name}");
                    assert_eq!(both[j].to_bits(), mask(on && a[j] < b[j]), "{name}");
                    assert_eq!(either[j].to_bits(), mask(on || a[j] < b[j]), "{name}");
                }
                let m = packed(Packed::load(a.as_ptr()), Packed::load(b.as_ptr()));
                let ons = (0..n).filter(|&j| scalar(a[j], b[j])).count();
                assert_eq!(m.any(), ons > 0, "{name}: any");
                assert_eq!(m.all(), ons == n, "{name}: all");
            }
        }
        // Truncation of values inside the i32 range, as `as` truncates them.
        let xs = [0.0, -0.0, 0.999, 1.0, 2.5, -2.5, 255.99, 1e6 + 0.5];
        for x in xs.chunks_exact(n) {
            let t = Packed::load(x.as_ptr()).truncate();
            for j in 0..n {
                assert_eq!(t[j], x[j] as i32, "truncate({})", x[j]);
            }
        }
        // The loads and stores: x and y apart and back, the lanes' order, the class mask
        // and the columns of rows, each against memory's order.
        let v: Vec<DVec2> = (0..n)
            .map(|j| DVec2::new(j as f64 + 0.25, -(j as f64) - 0.5))
            .collect();
        let (x, y) = Packed::load_xy(v.as_ptr());
        let mut back = vec![DVec2::ZERO; n];
        Packed::store_xy(back.as_mut_ptr(), x, y);
        assert_eq!(back, v);
        let (mut xs, mut ys) = ([0.0; 4], [0.0; 4]);
        x.store_in_order(xs.as_mut_ptr());
        y.store_in_order(ys.as_mut_ptr());
        for j in 0..n {
            assert_eq!((xs[j], ys[j]), (v[j].x, v[j].y), "lane order of node {j}");
        }
        let scalars: Vec<f64> = v.iter().map(|p| p.x).collect();
        let mut again = [0.0; 4];
        let in_lanes = Packed::load_in_lane_order(scalars.as_ptr());
        // In the lanes' order, the scalars sit where load_xy put the x they equal.
        let (mut raw_x, mut raw_s) = ([0.0; 4], [0.0; 4]);
        x.store(raw_x.as_mut_ptr());
        in_lanes.store(raw_s.as_mut_ptr());
        assert_eq!(raw_x, raw_s);
        in_lanes.store_in_order(again.as_mut_ptr());
        assert_eq!(&again[..n], &scalars[..]);
        for i in 0..8 {
            for split in 0..12 {
                let mut m = [0.0; 4];
                Packed::below(i, split).store_in_order(m.as_mut_ptr());
                for (j, m) in m.iter().enumerate().take(n) {
                    assert_eq!(m.to_bits(), mask(i + j < split), "below({i}, {split}), {j}");
                }
            }
        }
        let rows: Vec<[f64; 4]> = (0..n)
            .map(|j| [j as f64, 10.0 + j as f64, 20.0 + j as f64, 30.0 + j as f64])
            .collect();
        let columns = Packed::columns(|j| rows[j].as_ptr());
        for (c, column) in columns.iter().enumerate() {
            let mut got = [0.0; 4];
            column.store(got.as_mut_ptr());
            for j in 0..n {
                assert_eq!(got[j], rows[j][c], "column {c}, row {j}");
            }
        }
    }

    #[test]
    fn every_lane_operation_is_the_scalar_one_and_every_load_keeps_its_order() {
        #[cfg(target_arch = "x86_64")]
        if !std::is_x86_feature_detected!("avx2") {
            eprintln!("no AVX2 on this CPU: the lane vector never runs here");
            return;
        }
        // SAFETY: the CPU has the instruction set (checked above; the web build has
        // SIMD128 throughout).
        unsafe { check_the_contract() }
    }
}
