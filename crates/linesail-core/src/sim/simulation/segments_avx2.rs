//! The chain's segments 0..k-1 four at a time in AVX2 registers: each one's direction,
//! length, lengthening rate, tension and pull, as the plain step's segment pass forms
//! them (the same operations on the same operands in the same order, so the same bits;
//! `tests/bits.rs` holds both against the same record).

use super::avx2::{below, load_xy, pick, store_in_order, store_xy};
use crate::model::tension::Elastic;
use crate::model::SHORT_SEGMENT_FT;
use glam::DVec2;
use std::arch::x86_64::*;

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
/// The CPU must have AVX2.
#[target_feature(enable = "avx2")]
pub(super) unsafe fn pass_avx2(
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
    let (load, store, store_scalars) = (load_xy, store_xy, store_in_order);
    let splat = |x: f64| _mm256_set1_pd(x);
    let zero = _mm256_setzero_pd();
    let [line, canopy] = classes;
    let lanes = if to > from { (to - from) / 4 } else { 0 };
    let mut short = zero;
    for l in 0..lanes {
        let i = from + 4 * l;
        // Each segment's own class's constants, also in a lane across `split`.
        let lined = below(i, split);
        let pick = |l: f64, c: f64| pick(lined, l, c);
        let (s0, ean) = (
            pick(line.s0_ft, canopy.s0_ft),
            pick(line.ean_lb, canopy.ean_lb),
        );
        let b = pick(line.b_lb_s, canopy.b_lb_s);
        let (p0x, p0y) = load(s.pos.as_ptr().add(i));
        let (p1x, p1y) = load(s.pos.as_ptr().add(i + 1));
        let (v0x, v0y) = load(s.vel.as_ptr().add(i));
        let (v1x, v1y) = load(s.vel.as_ptr().add(i + 1));
        let (dx, dy) = (_mm256_sub_pd(p1x, p0x), _mm256_sub_pd(p1y, p0y));
        let len = _mm256_sqrt_pd(_mm256_add_pd(_mm256_mul_pd(dx, dx), _mm256_mul_pd(dy, dy)));
        let tiny = _mm256_cmp_pd::<_CMP_LE_OQ>(len, splat(SHORT_SEGMENT_FT));
        let nan = _mm256_cmp_pd::<_CMP_UNORD_Q>(len, len);
        short = _mm256_or_pd(short, _mm256_or_pd(tiny, nan));
        let (tx, ty) = (_mm256_div_pd(dx, len), _mm256_div_pd(dy, len));
        let (wx, wy) = (_mm256_sub_pd(v1x, v0x), _mm256_sub_pd(v1y, v0y));
        let rate = _mm256_add_pd(_mm256_mul_pd(wx, tx), _mm256_mul_pd(wy, ty));
        // The tension law: (EAN (s - s0) + B sdot) / s0, at least 0 (max takes its second
        // operand for a NaN, as f64::max gives 0), and 0 when slack.
        let pulled = _mm256_add_pd(
            _mm256_mul_pd(ean, _mm256_sub_pd(len, s0)),
            _mm256_mul_pd(b, rate),
        );
        let taut = _mm256_max_pd(_mm256_div_pd(pulled, s0), zero);
        let slack = _mm256_cmp_pd::<_CMP_LE_OQ>(len, s0);
        let tn = _mm256_blendv_pd(taut, zero, slack);
        store(s.dir.as_mut_ptr().add(i), tx, ty);
        store_scalars(s.len.as_mut_ptr().add(i), len);
        store_scalars(s.sdot.as_mut_ptr().add(i), rate);
        store_scalars(s.tension.as_mut_ptr().add(i), tn);
        store(
            s.pull.as_mut_ptr().add(i),
            _mm256_mul_pd(tn, tx),
            _mm256_mul_pd(tn, ty),
        );
    }
    let mut any_short = _mm256_movemask_pd(short) != 0;
    for i in from + 4 * lanes..to {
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
