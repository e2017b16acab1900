//! Piecewise-linear tables, clamped past their ends: the Mach and Reynolds tables of the
//! model are all of this one kind.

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
#[derive(Debug, Clone, PartialEq)]
pub struct Table {
    /// The points' (mapped) abscissae.
    xs: Vec<f64>,
    /// Each segment between two points, with its width and rise taken once, so that a
    /// lookup reads one record and forms no difference again (the same differences, so the
    /// same bits).
    segments: Vec<Segment>,
    /// The first and last points.
    first: (f64, f64),
    last: (f64, f64),
    axis: Axis,
    /// Where to start looking for x's segment: for each of [`BUCKETS`] equal slices of the
    /// (mapped) x range, the segment holding the slice's lowest x (the lowest that the
    /// lookup's own arithmetic puts in it). A lookup is then an index and a step or none,
    /// instead of a binary search (the chain's crossflow table is read once per node and
    /// step). `None`: search the whole table.
    start: Option<Box<[u16; BUCKETS]>>,
    /// BUCKETS over the mapped x range, 1/ft or per decade.
    buckets_per_x: f64,
    /// The most steps from a slice's `start` to the segment of any x in the slice:
    /// [`Table::eval_each`] takes this many for every x instead of a loop per x.
    steps: usize,
    /// Each segment's right end x_(i+1), then `steps` entries of +inf, so that the steps
    /// of an x past the table's right end stay inside.
    x1_padded: Vec<f64>,
}

/// y0 + (x - x0) / dx * dy: the value along a segment, in the one order both lookups use.
#[inline(always)]
fn lerp(x: f64, x0: f64, dx: f64, y0: f64, dy: f64) -> f64 {
    let f = (x - x0) / dx;
    y0 + f * dy
}

/// The slice of the lookup index that `x` falls in, for a table whose (mapped) range starts
/// at `x_first` with `per` slices per unit x: 0 below the range and for NaN, the last above
/// it (a u32 conversion, which saturates, is cheaper than a usize one).
#[inline(always)]
fn slice_of(x: f64, x_first: f64, per: f64) -> u32 {
    (((x - x_first) * per) as u32).min(BUCKETS as u32 - 1)
}

/// A table's lookup index (see [`Table`]'s `start`, `buckets_per_x` and `steps`).
struct SliceIndex {
    start: Box<[u16; BUCKETS]>,
    per: f64,
    steps: usize,
}

/// The lookup index of a table with (mapped) abscissae `xs`, or `None` for one with fewer
/// than two points, more than a u16 counts, or a range too wide for f64.
fn slice_index(xs: &[f64]) -> Option<SliceIndex> {
    let n = xs.len();
    if n < 2 || n > usize::from(u16::MAX) {
        return None;
    }
    let (x_first, x_last) = (xs[0], xs[n - 1]);
    let per = BUCKETS as f64 / (x_last - x_first);
    if !(per.is_finite() && per > 0.0) {
        return None;
    }
    // The segment holding x (the last point at or left of it), clamped to the table.
    let holding = |x: f64| xs.partition_point(|&xi| xi <= x).clamp(1, n - 1) - 1;
    // Each slice's lowest x under the lookup's own slice arithmetic (monotonic in x), so
    // that rounding cannot put an x below it: mostly a few ulps from the slice's edge,
    // walked to; where the edge is near zero, the ulps there are too fine to walk (every
    // tiny x rounds to the same x - x_first), so bisect the whole range.
    let lowest = |b: usize| {
        let b = b as u32;
        let inside = |x: f64| slice_of(x, x_first, per) >= b;
        if b == 0 {
            return x_first;
        }
        let mut x = (x_first + f64::from(b) / per).clamp(x_first, x_last);
        for _ in 0..64 {
            if !inside(x) {
                x = x.next_up();
            } else if x > x_first && inside(x.next_down()) {
                x = x.next_down();
            } else {
                return x;
            }
        }
        // inside(x_first) is false (b > 0) and inside(x_last) true (the last slice).
        let (mut lo, mut hi) = (x_first, x_last);
        loop {
            let mid = lo + (hi - lo) * 0.5;
            if mid <= lo || mid >= hi {
                // lo and hi adjacent, or as good as: any x left between them is walked.
                for _ in 0..64 {
                    if !(hi.next_down() > lo && inside(hi.next_down())) {
                        break;
                    }
                    hi = hi.next_down();
                }
                break hi;
            }
            if inside(mid) {
                hi = mid;
            } else {
                lo = mid;
            }
        }
    };
    let lows: Vec<f64> = (0..BUCKETS).map(lowest).collect();
    let start = Box::new(std::array::from_fn(|b| holding(lows[b]) as u16));
    // A slice's highest x in the range: just below the next one's lowest.
    let steps = (0..BUCKETS)
        .map(|b| {
            let high = lows.get(b + 1).map_or(x_last, |x| x.next_down());
            holding(high.max(lows[b])) - usize::from(start[b])
        })
        .max()
        .unwrap_or(0);
    Some(SliceIndex { start, per, steps })
}

/// One segment of a table, from point i to point i + 1.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Segment {
    /// x_i and x_(i+1) (mapped).
    x0: f64,
    x1: f64,
    /// x_(i+1) - x_i.
    dx: f64,
    /// y_i.
    y0: f64,
    /// y_(i+1) - y_i.
    dy: f64,
}

/// Slices of a table's x range in its lookup index.
pub const BUCKETS: usize = 256;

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
        let (start, buckets_per_x, steps) = match slice_index(&xs) {
            Some(SliceIndex { start, per, steps }) => (Some(start), per, steps),
            None => (None, 0.0, 0),
        };
        let x1_padded = xs[1..]
            .iter()
            .copied()
            .chain(std::iter::repeat_n(f64::INFINITY, steps))
            .collect();
        let segments: Vec<Segment> = (1..n)
            .map(|i| Segment {
                x0: xs[i - 1],
                x1: xs[i],
                dx: xs[i] - xs[i - 1],
                y0: points[i - 1].1,
                dy: points[i].1 - points[i - 1].1,
            })
            .collect();
        Ok(Self {
            first: (xs[0], points[0].1),
            last: (xs[n - 1], points[n - 1].1),
            xs,
            axis,
            start,
            buckets_per_x,
            steps,
            x1_padded,
            segments,
        })
    }

    /// The lookup index of a table on a linear axis, for a lookup of several x at once
    /// (`linesail_core::model::TableLanes`): for each of the [`BUCKETS`] slices the segment
    /// holding its lowest x, the slices per unit x, and the steps every lookup takes from
    /// its slice's start; `None` for a log axis or a table without an index (read it with
    /// [`Table::eval_each`]).
    pub fn linear_index(&self) -> Option<(&[u16; BUCKETS], f64, usize)> {
        match (&self.start, self.axis) {
            (Some(start), Axis::Linear) => Some((start, self.buckets_per_x, self.steps)),
            _ => None,
        }
    }

    /// Each segment's right end x_(i+1), then as many entries of +inf as a lookup takes
    /// steps, so that the steps of an x past the right end stay inside.
    pub fn right_ends_padded(&self) -> &[f64] {
        &self.x1_padded
    }

    /// Each segment as [x_i, x_(i+1) - x_i, y_i, y_(i+1) - y_i], the differences as
    /// [`Table::eval`] takes them.
    pub fn segment_quads(&self) -> impl Iterator<Item = [f64; 4]> + '_ {
        self.segments.iter().map(|s| [s.x0, s.dx, s.y0, s.dy])
    }

    /// The first and the last point, (x, y).
    pub fn ends(&self) -> ((f64, f64), (f64, f64)) {
        (self.first, self.last)
    }

    /// The segment [lo, lo + 1] holding x, for xs[0] < x < xs[n - 1]: the last point at
    /// or left of x (what a binary search for the first point right of x, less one, gives).
    #[inline(always)]
    fn segment(&self, x: f64) -> usize {
        let Some(start) = &self.start else {
            return self.xs.partition_point(|&xi| xi <= x) - 1;
        };
        let b = slice_of(x, self.first.0, self.buckets_per_x);
        let mut lo = usize::from(start[b as usize]);
        while self.segments[lo].x1 <= x {
            lo += 1;
        }
        lo
    }

    /// The value at `x`, linear between points, constant past the ends.
    #[inline(always)]
    pub fn eval(&self, x: f64) -> f64 {
        let x = match self.axis {
            Axis::Linear => x,
            Axis::Log10 => x.max(f64::MIN_POSITIVE).log10(),
        };
        if x <= self.first.0 {
            return self.first.1;
        }
        if x >= self.last.0 {
            return self.last.1;
        }
        let seg = &self.segments[self.segment(x)];
        lerp(x, seg.x0, seg.dx, seg.y0, seg.dy)
    }

    /// [`Table::eval`] of every entry of `xs`, in place, with the same bits: one pass with
    /// no branch per entry (the same number of steps from the slice's start for every x,
    /// the ends chosen after), so the compiler runs several entries at once. The chain's
    /// strips read the crossflow table this way, once per node and step.
    #[inline(always)]
    pub fn eval_each(&self, xs: &mut [f64]) {
        let (Some(start), Axis::Linear) = (&self.start, self.axis) else {
            xs.iter_mut().for_each(|x| *x = self.eval(*x));
            return;
        };
        let (segments, x1) = (&self.segments[..], &self.x1_padded[..]);
        let last_segment = segments.len() - 1;
        let ((x_first, y_first), (x_last, y_last)) = (self.first, self.last);
        for x in xs.iter_mut() {
            let v = *x;
            // Below the range (and NaN) the slice is 0, above it the last: every x finds
            // some segment, and one past an end is replaced by the end's value below.
            let mut lo = usize::from(start[slice_of(v, x_first, self.buckets_per_x) as usize]);
            for _ in 0..self.steps {
                lo += usize::from(x1[lo] <= v);
            }
            let seg = &segments[lo.min(last_segment)];
            let along = lerp(v, seg.x0, seg.dx, seg.y0, seg.dy);
            *x = if v <= x_first {
                y_first
            } else if v >= x_last {
                y_last
            } else {
                along
            };
        }
    }

    /// The value at the first point (the table's left end).
    pub fn first_y(&self) -> f64 {
        self.first.1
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
        for &x in &xs {
            if x <= 0.0 || x >= 4.0 {
                continue;
            }
            let want = t.xs.partition_point(|&xi| xi <= x) - 1;
            assert_eq!(t.segment(x), want, "x = {x:e}");
        }
        // Read all at once: the same bits as one by one, past the ends and for NaN too.
        xs.extend([
            -1.0,
            4.5,
            f64::INFINITY,
            f64::NEG_INFINITY,
            f64::MAX,
            -f64::MAX,
        ]);
        let mut each = xs.clone();
        t.eval_each(&mut each);
        for (x, y) in xs.iter().zip(&each) {
            assert_eq!(y.to_bits(), t.eval(*x).to_bits(), "x = {x:e}");
        }
        let mut nan = [f64::NAN];
        t.eval_each(&mut nan);
        assert!(nan[0].is_nan());
        // A table read back without its index still searches.
        let mut bare = t.clone();
        bare.start = None;
        assert_eq!(bare.eval(1.7), t.eval(1.7));
        // One too wide for its slices to be sized in f64 gets no index, and reads the same.
        let wide = Table::new(
            &[(-f64::MAX, 0.0), (0.0, 1.0), (f64::MAX, 3.0)],
            Axis::Linear,
        );
        let wide = wide.unwrap();
        assert!(wide.start.is_none());
        let mut xs = [-1e300, 0.5e308, 1e308, f64::MAX, 0.0];
        let want = xs.map(|x| wide.eval(x));
        wide.eval_each(&mut xs);
        assert_eq!(xs, want);
        assert!((want[0] - (1.0 - 1e300 / f64::MAX)).abs() < 1e-15);
        assert_eq!((want[3], want[4]), (3.0, 1.0));
    }

    #[test]
    fn points_closer_than_a_slice_take_more_steps_and_the_same_segments() {
        // Three points inside one slice of 256, and a range off zero: a lookup steps past
        // them, and lands where the binary search does.
        let pts = [
            (-2.0, 0.0),
            (-1.0, 1.0),
            (-0.999, 5.0),
            (-0.9985, -2.0),
            (-0.998, 3.0),
        ];
        let pts: Vec<(f64, f64)> = pts.iter().copied().chain([(6.0, 2.0)]).collect();
        let t = Table::new(&pts, Axis::Linear).unwrap();
        assert!(t.steps >= 3, "steps {}", t.steps);
        let mut xs: Vec<f64> = (0..=80_000).map(|i| -2.0 + i as f64 * 1e-4).collect();
        for &(x, _) in &pts {
            xs.extend([x, x.next_down(), x.next_up()]);
        }
        for &x in &xs {
            if x > -2.0 && x < 6.0 {
                let want = t.xs.partition_point(|&xi| xi <= x) - 1;
                assert_eq!(t.segment(x), want, "x = {x:e}");
            }
        }
        let mut each = xs.clone();
        t.eval_each(&mut each);
        for (x, y) in xs.iter().zip(&each) {
            assert_eq!(y.to_bits(), t.eval(*x).to_bits(), "x = {x:e}");
        }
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
