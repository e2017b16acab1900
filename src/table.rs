//! Piecewise-linear tables, clamped past their ends: the Mach and Reynolds tables of the
//! model are all of this one kind.

use serde::{Deserialize, Serialize};

/// How a table's abscissa is interpolated.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Axis {
    /// Linear in x.
    Linear,
    /// Linear in log10(x) (x > 0): the Reynolds-number table.
    Log10,
}

/// A strictly increasing list of (x, y) points, interpolated linearly and held constant past
/// both ends. Built by [`Table::new`], which checks the order.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Table {
    xs: Vec<f64>,
    ys: Vec<f64>,
    #[serde(skip, default = "linear")]
    axis: Axis,
    /// Where to start looking for x's segment: for each of [`BUCKETS`] equal slices of the
    /// (mapped) x range, a segment at or before the one holding the slice's start. A lookup
    /// is then an index and a step or two, instead of a binary search (the chain's crossflow
    /// table is read once per node and step). Empty: search the whole table.
    #[serde(skip)]
    start: Vec<u16>,
    /// BUCKETS over the mapped x range, 1/ft or per decade.
    #[serde(skip)]
    buckets_per_x: f64,
}

/// Slices of a table's x range in its lookup index.
pub const BUCKETS: usize = 64;

fn linear() -> Axis {
    Axis::Linear
}

/// Why a list of points is not a table.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum TableError {
    /// No points.
    #[error("needs at least one point")]
    Empty,
    /// A NaN or infinite coordinate at point `index` (from 0).
    #[error("point {index} is not finite ({x}, {y})")]
    #[allow(missing_docs)]
    NotFinite { index: usize, x: f64, y: f64 },
    /// Point `index` does not lie right of the one before it (`prev`).
    #[error("x must increase strictly: point {index} has x = {x} after {prev}")]
    #[allow(missing_docs)]
    NotIncreasing { index: usize, x: f64, prev: f64 },
    /// Point `index` has x <= 0 on a log axis.
    #[error("x must be > 0 on a logarithmic axis: point {index} has x = {x}")]
    #[allow(missing_docs)]
    NotPositive { index: usize, x: f64 },
}

impl Table {
    /// A table from points, checked: non-empty, finite, x strictly increasing (and > 0 on a
    /// log axis).
    pub fn new(points: &[(f64, f64)], axis: Axis) -> Result<Self, TableError> {
        if points.is_empty() {
            return Err(TableError::Empty);
        }
        for (index, &(x, y)) in points.iter().enumerate() {
            if !x.is_finite() || !y.is_finite() {
                return Err(TableError::NotFinite { index, x, y });
            }
            if axis == Axis::Log10 && x <= 0.0 {
                return Err(TableError::NotPositive { index, x });
            }
            if index > 0 && x <= points[index - 1].0 {
                return Err(TableError::NotIncreasing {
                    index,
                    x,
                    prev: points[index - 1].0,
                });
            }
        }
        let map = |x: f64| match axis {
            Axis::Linear => x,
            Axis::Log10 => x.log10(),
        };
        let xs: Vec<f64> = points.iter().map(|p| map(p.0)).collect();
        let n = xs.len();
        let (start, buckets_per_x) = if n >= 2 && n <= usize::from(u16::MAX) {
            let per = BUCKETS as f64 / (xs[n - 1] - xs[0]);
            let start = (0..BUCKETS)
                .map(|b| {
                    let edge = xs[0] + b as f64 / per;
                    // The segment holding the slice's start, less one: a lookup that
                    // rounds into this slice from just below its start still begins at or
                    // before its own segment.
                    let seg = xs.partition_point(|&xi| xi <= edge).saturating_sub(1);
                    seg.saturating_sub(1) as u16
                })
                .collect();
            (start, per)
        } else {
            (Vec::new(), 0.0)
        };
        Ok(Self {
            xs,
            ys: points.iter().map(|p| p.1).collect(),
            axis,
            start,
            buckets_per_x,
        })
    }

    /// The segment [lo, lo + 1] holding x, for xs[0] < x < xs[n - 1]: the last point at
    /// or left of x (what a binary search for the first point right of x, less one, gives).
    #[inline]
    fn segment(&self, x: f64) -> usize {
        if self.start.is_empty() {
            return self.xs.partition_point(|&xi| xi <= x) - 1;
        }
        let b = (((x - self.xs[0]) * self.buckets_per_x) as usize).min(BUCKETS - 1);
        let mut lo = usize::from(self.start[b]);
        while self.xs[lo + 1] <= x {
            lo += 1;
        }
        lo
    }

    /// The value at `x`, linear between points, constant past the ends.
    #[inline]
    pub fn eval(&self, x: f64) -> f64 {
        let x = match self.axis {
            Axis::Linear => x,
            Axis::Log10 => x.max(f64::MIN_POSITIVE).log10(),
        };
        let n = self.xs.len();
        if x <= self.xs[0] {
            return self.ys[0];
        }
        if x >= self.xs[n - 1] {
            return self.ys[n - 1];
        }
        let lo = self.segment(x);
        let hi = lo + 1;
        let f = (x - self.xs[lo]) / (self.xs[hi] - self.xs[lo]);
        self.ys[lo] + f * (self.ys[hi] - self.ys[lo])
    }

    /// The value at the first point (the table's left end).
    pub fn first_y(&self) -> f64 {
        self.ys[0]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn interpolates_and_clamps() {
        let t = Table::new(&[(0.0, 1.0), (1.0, 3.0), (3.0, 2.0)], Axis::Linear).unwrap();
        assert_eq!(t.eval(-5.0), 1.0);
        assert_eq!(t.eval(0.0), 1.0);
        assert_eq!(t.eval(0.5), 2.0);
        assert_eq!(t.eval(1.0), 3.0);
        assert_eq!(t.eval(2.0), 2.5);
        assert_eq!(t.eval(9.0), 2.0);
    }

    #[test]
    fn the_bucket_index_finds_the_segment_a_binary_search_finds() {
        // Uneven spacing, points on and off the bucket edges, the ends, and x a hair either
        // side of every point: every lookup lands on the binary search's segment.
        let pts: Vec<(f64, f64)> = [0.0, 0.3, 0.31, 0.8, 0.95, 1.0, 1.2, 1.5, 2.0, 3.0, 4.0]
            .iter()
            .enumerate()
            .map(|(i, &x)| (x, (i * i) as f64))
            .collect();
        let t = Table::new(&pts, Axis::Linear).unwrap();
        let mut xs: Vec<f64> = (0..=40_000).map(|i| i as f64 * 1e-4).collect();
        for &(x, _) in &pts {
            xs.extend([x, x.next_down(), x.next_up()]);
        }
        for b in 0..=BUCKETS {
            let edge = b as f64 * 4.0 / BUCKETS as f64;
            xs.extend([edge, edge.next_down(), edge.next_up()]);
        }
        for x in xs {
            if x <= 0.0 || x >= 4.0 {
                continue;
            }
            let want = t.xs.partition_point(|&xi| xi <= x) - 1;
            assert_eq!(t.segment(x), want, "x = {x:e}");
        }
        // A table read back without its index still searches.
        let mut bare = t.clone();
        bare.start.clear();
        assert_eq!(bare.eval(1.7), t.eval(1.7));
    }

    #[test]
    fn log_axis_interpolates_in_decades() {
        let t = Table::new(&[(1e4, 1.0), (1e6, 3.0)], Axis::Log10).unwrap();
        assert!((t.eval(1e5) - 2.0).abs() < 1e-12);
        assert_eq!(t.eval(10.0), 1.0);
    }

    #[test]
    fn rejects_bad_points() {
        assert_eq!(Table::new(&[], Axis::Linear), Err(TableError::Empty));
        assert!(matches!(
            Table::new(&[(0.0, 1.0), (0.0, 2.0)], Axis::Linear),
            Err(TableError::NotIncreasing { index: 1, .. })
        ));
        assert!(matches!(
            Table::new(&[(0.0, 1.0)], Axis::Log10),
            Err(TableError::NotPositive { index: 0, .. })
        ));
        assert!(matches!(
            Table::new(&[(f64::NAN, 1.0)], Axis::Linear),
            Err(TableError::NotFinite { .. })
        ));
    }
}
