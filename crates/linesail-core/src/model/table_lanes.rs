//! A table laid out for the packed step: what a lookup of a lane vector of x at once reads
//! (`sim::simulation::interior`), built once per model from the case layer's table and its
//! lookup index. The numbers are the table's own, so a lookup gives [`Table::eval_each`]'s
//! bits.

use crate::table::{Table, BUCKETS};

/// What a lookup of several x at once reads of a table with a lookup index and a linear
/// axis: the same numbers [`Table::eval_each`] reads, laid out for lanes. A lookup of x is:
/// slice `b` = ((x - first.0) * per) as u32, at most [`BUCKETS`] - 1; segment `lo` =
/// start\[b\], plus 1 for each of `steps` steps where x1\[lo\] <= x; at most `quads.len()` -
/// 1; then y0 + (x - x0) / dx * dy from its quad, or an end's value at or past that end.
#[derive(Debug, Clone)]
pub struct TableLanes {
    /// The segment holding each slice's lowest x.
    pub start: Box<[u16; BUCKETS]>,
    /// Slices per unit x.
    pub per: f64,
    /// Steps every lookup takes from its slice's start.
    pub steps: usize,
    /// Each segment's right end, then `steps` entries of +inf.
    pub x1: Vec<f64>,
    /// Each segment's [x_i, x_(i+1) - x_i, y_i, y_(i+1) - y_i], side by side for a lookup
    /// that reads four segments at once into one register each.
    pub quads: Vec<[f64; 4]>,
    /// The first point (x, y).
    pub first: (f64, f64),
    /// The last point (x, y).
    pub last: (f64, f64),
}

impl TableLanes {
    /// The lanes view of `table`, for a table on a linear axis with a lookup index (`None`
    /// otherwise: read it with [`Table::eval_each`]).
    pub fn of(table: &Table) -> Option<Self> {
        let (start, per, steps) = table.linear_index()?;
        let (first, last) = table.ends();
        Some(Self {
            start: Box::new(*start),
            per,
            steps,
            x1: table.right_ends_padded().to_vec(),
            quads: table.segment_quads().collect(),
            first,
            last,
        })
    }
}
