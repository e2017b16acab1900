//! The chain's segments 0..k-1 a lane vector at a time ([`Lanes`]: four in AVX2, two in
//! SIMD128): each one's direction, length, lengthening rate, tension and pull, as the
//! plain step's segment pass forms them (the same operations on the same operands in the
//! same order, so the same bits; `tests/core/bits.rs` and `tests/web/wasm_bits.mjs` hold both
//! against the same record).

use super::simd::Lanes;
use crate::model::tension::Elastic;
use crate::model::SHORT_SEGMENT_FT;
use glam::DVec2;

/// The segment pass's arrays, indexed by segment (positions and velocities by node).
pub(super) struct Segments<'a> {
    pub pos: &'a [DVec2],
    pub vel: &'a [DVec2],
    pub dir: &'a mut [DVec2],
    pub len: &'a mut [f64],
    pub sdot: &'a mut [f64],
    pub tension: &'a mut [f64],
    pub pull: &'a mut [DVec2],
}

/// Segments `from..to` (`to` < the number of nodes), those below `split` of class
/// `classes[0]` and the rest of `classes[1]`, every one as if it had a direction; returns
/// whether any is too short to have one (or of NaN length), for the caller to redo the
/// pass in order. A lane across `split` takes each segment's own class's constants.
///
/// # Safety
/// The CPU must have `L`'s instruction set.
#[inline(always)]
pub(super) unsafe fn pass<L: Lanes>(
    s: &mut Segments,
    classes: [&Elastic; 2],
    split: usize,
    from: usize,
    to: usize,
) -> bool {
    // Bounds once: every index below is inside these.
    assert!(to < s.pos.len() && to < s.vel.len());
    assert!(to <= s.dir.len() && to <= s.len.len() && to <= s.sdot.len());
    assert!(to <= s.tension.len() && to <= s.pull.len());
    let n = L::N;
    let splat = |x: f64| L::splat(x);
    let zero = splat(0.0);
    let [line, canopy] = classes;
    let lanes = if to > from { (to - from) / n } else { 0 };
    let mut short = zero;
    for l in 0..lanes {
        let i = from + n * l;
        // Each segment's own class's constants, also in a lane across `split`.
        let lined = L::below(i, split);
        let pick = |l: f64, c: f64| L::select(lined, splat(l), splat(c));
        let (s0, ean) = (
            pick(line.s0_ft, canopy.s0_ft),
            pick(line.ean_lb, canopy.ean_lb),
        );
        let b = pick(line.b_lb_s, canopy.b_lb_s);
        let (p0x, p0y) = L::load_xy(s.pos.as_ptr().add(i));
        let (p1x, p1y) = L::load_xy(s.pos.as_ptr().add(i + 1));
        let (v0x, v0y) = L::load_xy(s.vel.as_ptr().add(i));
        let (v1x, v1y) = L::load_xy(s.vel.as_ptr().add(i + 1));
        let (dx, dy) = (p1x - p0x, p1y - p0y);
        let len = (dx * dx + dy * dy).sqrt();
        let tiny = len.le(splat(SHORT_SEGMENT_FT));
        short = short.or(tiny.or(len.unordered(len)));
        let (tx, ty) = (dx / len, dy / len);
        let (wx, wy) = (v1x - v0x, v1y - v0y);
        let rate = wx * tx + wy * ty;
        // The tension law: (EAN (s - s0) + B sdot) / s0, at least 0 (max takes its second
        // operand for a NaN, as f64::max gives 0), and 0 when slack.
        let pulled = ean * (len - s0) + b * rate;
        let taut = (pulled / s0).max(zero);
        let tn = L::select(len.le(s0), zero, taut);
        L::store_xy(s.dir.as_mut_ptr().add(i), tx, ty);
        len.store_in_order(s.len.as_mut_ptr().add(i));
        rate.store_in_order(s.sdot.as_mut_ptr().add(i));
        tn.store_in_order(s.tension.as_mut_ptr().add(i));
        L::store_xy(s.pull.as_mut_ptr().add(i), tn * tx, tn * ty);
    }
    let mut any_short = short.any();
    for i in from + n * lanes..to {
        let d = s.pos[i + 1] - s.pos[i];
        let len = d.length();
        any_short |= len <= SHORT_SEGMENT_FT || len.is_nan();
        let t = d / len;
        let rate = (s.vel[i + 1] - s.vel[i]).dot(t);
        let tn = classes[usize::from(i >= split)].tension(len, rate);
        s.dir[i] = t;
        s.len[i] = len;
        s.sdot[i] = rate;
        s.tension[i] = tn;
        s.pull[i] = tn * t;
    }
    any_short
}
