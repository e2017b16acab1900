//! The chain's interior nodes 1..k-1 a lane vector at a time ([`Lanes`]: four in AVX2, two
//! in SIMD128): each node's strip direction, crossflow, C_N, strip force, acceleration, its
//! step and its state check, in three passes over the chain with a few columns of scratch
//! between them.
//!
//! Where the case takes the fused path of [`super::Simulation`] (the paper's or the
//! centred node load, chain aerodynamics, no bending, no hourglass damping, an explicit
//! integrator, no Reynolds factor), these passes replace for the interior nodes the six
//! passes of the plain step (centred directions, strip velocities, the table, strip
//! forces, accelerations, integration) and the state check. Three, not one: a node's whole
//! chain of dependent square roots, divisions and loads is too long for the CPU to overlap
//! one lane with the next, and one pass ran slower than the plain step
//! (docs/performance/speed.md, "What bounds the step now"). Every operation is the plain step's, on the same operands in the
//! same order (packed IEEE arithmetic rounds each lane as the scalar operation does, and
//! Rust contracts nothing into fused multiply-adds), so the same bits: `tests/core/bits.rs` and
//! `tests/web/wasm_bits.mjs` hold both against the same record.

use super::simd::Lanes;
use super::Verdict;
use crate::model::lanes::{self, ForceFactors};
use crate::model::TableLanes;
use crate::model::{Model, StripConstants};
use crate::table::BUCKETS;
use glam::DVec2;

/// What the passes over one class's interior nodes read besides the arrays.
#[derive(Debug, Clone, Copy)]
pub(super) struct Pass<'a> {
    /// The centred node load (else the paper's: the strip along segment i).
    pub centred: bool,
    /// The crossflow table read at the strip's whole speed's Mach number.
    pub freestream: bool,
    /// Speed of sound, ft/s.
    pub a_ft_s: f64,
    /// The crossflow Mach table.
    pub table: &'a TableLanes,
    /// The table's scale (flat_plate_cd over its first value).
    pub scale: f64,
    /// The class's strip factors, as the lanes read them.
    pub factors: ForceFactors,
    /// The model and the class's strip constants, for the nodes taken one by one (the
    /// plain step's own strip force).
    pub model: &'a Model,
    pub strip: StripConstants,
    /// Gravity, ft/s^2.
    pub g: DVec2,
    /// Time step, s.
    pub dt: f64,
    /// Symplectic Euler (else explicit Euler).
    pub symplectic: bool,
    /// The forebody's velocity after this step, ft/s.
    pub v0: DVec2,
    /// The runaway bound squared, ft^2/s^2.
    pub bound2: f64,
}

/// The chain's arrays the pass reads (segments' directions and pulls, the nodes' masses)
/// and steps (the nodes' positions and velocities), indexed by node.
pub(super) struct Nodes<'a> {
    pub dir: &'a [DVec2],
    pub pull: &'a [DVec2],
    pub mass: &'a [f64],
    pub pos: &'a mut [DVec2],
    pub vel: &'a mut [DVec2],
}

/// A select, not `f64::max`, as the plain state check takes it.
#[inline(always)]
fn faster(rel2: f64, fast: f64) -> f64 {
    if rel2 > fast {
        rel2
    } else {
        fast
    }
}

/// One interior node i as the plain step takes it: `d_prev`, `d` the directions of
/// segments i-1 and i, `pull_prev`, `pull` their pulls.
#[inline(always)]
#[allow(clippy::too_many_arguments)]
fn node(
    p: &Pass,
    d_prev: DVec2,
    d: DVec2,
    pull_prev: DVec2,
    pull: DVec2,
    m: f64,
    pos: &mut DVec2,
    vel: &mut DVec2,
    verdict: &mut Verdict,
) {
    let v = *vel;
    let t = if p.centred {
        let mut t = [DVec2::ZERO];
        lanes::centred::<1>(&[d_prev, d], &mut t);
        t[0]
    } else {
        d
    };
    // The plain strip passes give Model::strip_force_of's bits, strip by strip.
    let f = p.model.strip_force_of(&p.strip, p.strip.whole, v, t);
    let acc = ((pull - pull_prev) + f) / m + p.g;
    if p.symplectic {
        *vel += p.dt * acc;
        *pos += p.dt * *vel;
    } else {
        *pos += p.dt * v;
        *vel += p.dt * acc;
    }
    let rel2 = (*vel - p.v0).length_squared();
    verdict.ok &= pos.x.is_finite()
        & pos.y.is_finite()
        & vel.x.is_finite()
        & vel.y.is_finite()
        & (rel2 <= p.bound2);
    verdict.fastest = faster(rel2, verdict.fastest);
}

/// Scratch of [`pass`], an entry per node of every lane vector (in the lanes' order): each
/// strip's direction, along-strip speed (ft/s), crossflow velocity and speed (ft/s), and
/// C_N (the Mach number it is read at, until it is read).
#[derive(Debug, Clone, Default)]
pub(super) struct Work {
    tx: Vec<f64>,
    ty: Vec<f64>,
    along: Vec<f64>,
    nx: Vec<f64>,
    ny: Vec<f64>,
    mag: Vec<f64>,
    cn: Vec<f64>,
}

impl Work {
    fn resize(&mut self, n: usize) {
        if self.tx.len() < n {
            for v in [
                &mut self.tx,
                &mut self.ty,
                &mut self.along,
                &mut self.nx,
                &mut self.ny,
                &mut self.mag,
                &mut self.cn,
            ] {
                v.resize(n, 0.0);
            }
        }
    }
}

/// `Table::eval_each` of a lane vector of x at once, from the table's lanes view: the
/// slice (clamped first, max taking its second operand for a NaN, then truncated: the same
/// as the plain lookup's saturating `as u32`), the steps one lane at a time, the segments'
/// `[x0, dx, y0, dy]` read whole and turned into one vector each, then the interpolation
/// and the ends packed.
///
/// # Safety
/// The CPU must have `L`'s instruction set.
#[inline(always)]
unsafe fn table<L: Lanes>(t: &TableLanes, x: L) -> L {
    let splat = |v: f64| L::splat(v);
    let slice = (x - splat(t.first.0)) * splat(t.per);
    let b = slice
        .max(splat(0.0))
        .min(splat((BUCKETS - 1) as f64))
        .truncate();
    let mut m = [0.0; 4];
    x.store(m.as_mut_ptr());
    let last_quad = t.quads.len() - 1;
    let row = |j: usize| {
        let mut lo = usize::from(t.start[(b[j] as usize) & (BUCKETS - 1)]);
        for _ in 0..t.steps {
            lo += usize::from(t.x1[lo] <= m[j]);
        }
        t.quads[lo.min(last_quad)].as_ptr()
    };
    let [x0, wx, y0, wy] = L::columns(row);
    let frac = (x - x0) / wx;
    let along = y0 + frac * wy;
    let y = L::select(x.ge(splat(t.last.0)), splat(t.last.1), along);
    L::select(x.le(splat(t.first.0)), splat(t.first.1), y)
}

/// Nodes `from..to` (1 <= from, to <= k) of `n`, nodes below `split` of class `classes[0]`
/// and the rest of `classes[1]` (the two alike but for their strip factors' values: the
/// same switches): whole lane vectors in three passes (strip velocities; the table;
/// forces, step and check), each lane's chain of operations short enough for the CPU to
/// run several lanes at once, then the rest one by one. A lane across `split` takes each
/// node's own class's factors.
///
/// # Safety
/// The CPU must have `L`'s instruction set.
#[inline(always)]
#[allow(clippy::too_many_arguments)]
pub(super) unsafe fn pass<L: Lanes>(
    classes: [&Pass; 2],
    n: &mut Nodes,
    work: &mut Work,
    split: usize,
    from: usize,
    to: usize,
    verdict: &mut Verdict,
) {
    let p = classes[0];
    let (line, canopy) = (&classes[0].factors, &classes[1].factors);
    assert!(line.normal == canopy.normal && line.friction == canopy.friction);
    // Bounds once: every index below is inside these.
    assert!(from >= 1 && to <= n.dir.len() && to <= n.pull.len());
    assert!(to <= n.mass.len() && to <= n.pos.len() && to <= n.vel.len());
    let w = L::N;
    let lanes = if p.table.quads.is_empty() || to < from {
        0 // not reached: a table with a lookup index has a segment
    } else {
        (to - from) / w
    };
    work.resize(w * lanes);
    strips::<L>(p, n, work, from, lanes);
    if p.factors.normal {
        normal_coefficients::<L>(p, work, lanes);
    }
    step_lanes::<L>(classes, n, work, (split, from, lanes), verdict);
    for i in from + w * lanes..to {
        node(
            classes[usize::from(i >= split)],
            n.dir[i - 1],
            n.dir[i],
            n.pull[i - 1],
            n.pull[i],
            n.mass[i],
            &mut n.pos[i],
            &mut n.vel[i],
            verdict,
        );
    }
}

/// A lane vector of `v` at lane group `l`.
///
/// # Safety
/// `v` must hold `L::N` numbers from `L::N * l` on, and the CPU must have `L`'s
/// instruction set.
#[inline(always)]
unsafe fn get<L: Lanes>(v: &[f64], l: usize) -> L {
    L::load(v.as_ptr().add(L::N * l))
}

/// Stores a lane vector in `v` at lane group `l`.
///
/// # Safety
/// As [`get`].
#[inline(always)]
unsafe fn put<L: Lanes>(v: &mut [f64], l: usize, x: L) {
    x.store(v.as_mut_ptr().add(L::N * l))
}

/// The first pass: each strip's direction, velocities and the Mach number its table is
/// read at, for the `lanes` lane groups from node `from`.
///
/// # Safety
/// As [`pass`], whose bounds it relies on.
#[inline(always)]
unsafe fn strips<L: Lanes>(p: &Pass, n: &Nodes, work: &mut Work, from: usize, lanes: usize) {
    let w = L::N;
    let splat = |x: f64| L::splat(x);
    for l in 0..lanes {
        let i = from + w * l;
        let (vx, vy) = L::load_xy(n.vel.as_ptr().add(i));
        let (dx, dy) = L::load_xy(n.dir.as_ptr().add(i));
        let (tx, ty) = if p.centred {
            let (ex, ey) = L::load_xy(n.dir.as_ptr().add(i - 1));
            let (sx, sy) = (ex + dx, ey + dy);
            let len = (sx * sx + sy * sy).sqrt();
            let cancel = len.lt(splat(1e-9));
            (
                L::select(cancel, dx, sx / len),
                L::select(cancel, dy, sy / len),
            )
        } else {
            (dx, dy)
        };
        let along = vx * tx + vy * ty;
        let nx = vx - along * tx;
        let ny = vy - along * ty;
        let mag = (nx * nx + ny * ny).sqrt();
        let mach = if p.freestream {
            (vx * vx + vy * vy).sqrt() / splat(p.a_ft_s)
        } else {
            mag / splat(p.a_ft_s)
        };
        put::<L>(&mut work.tx, l, tx);
        put::<L>(&mut work.ty, l, ty);
        put::<L>(&mut work.along, l, along);
        put::<L>(&mut work.nx, l, nx);
        put::<L>(&mut work.ny, l, ny);
        put::<L>(&mut work.mag, l, mag);
        put::<L>(&mut work.cn, l, mach);
    }
}

/// The second pass: C_N at each strip's Mach number, scaled.
///
/// # Safety
/// As [`pass`].
#[inline(always)]
unsafe fn normal_coefficients<L: Lanes>(p: &Pass, work: &mut Work, lanes: usize) {
    for l in 0..lanes {
        let cn = table(p.table, get::<L>(&work.cn, l));
        put(&mut work.cn, l, cn * L::splat(p.scale));
    }
}

/// The third pass: forces, accelerations, the step and the state check of the lane groups
/// (`split`, `from` and `lanes` as in [`pass`]), into `verdict`.
///
/// # Safety
/// As [`pass`], whose bounds it relies on.
#[inline(always)]
unsafe fn step_lanes<L: Lanes>(
    classes: [&Pass; 2],
    n: &mut Nodes,
    work: &Work,
    (split, from, lanes): (usize, usize, usize),
    verdict: &mut Verdict,
) {
    let p = classes[0];
    let (line, canopy) = (&classes[0].factors, &classes[1].factors);
    let w = L::N;
    let splat = |x: f64| L::splat(x);
    let zero = splat(0.0);
    let k = p.factors;
    let inf = splat(f64::INFINITY);
    let finite = |x: L| x.abs().lt(inf);
    let mut lane_ok = zero.eq(zero);
    let mut lane_fast = zero;
    let dt = splat(p.dt);
    for l in 0..lanes {
        let i = from + w * l;
        // The lane's strip factors: each node's own class's, also across `split`.
        let lined = L::below(i, split);
        let pick = |l: f64, c: f64| L::select(lined, splat(l), splat(c));
        let normal_factor = pick(line.normal_factor, canopy.normal_factor);
        let (half_rho, count) = (
            pick(line.half_rho, canopy.half_rho),
            pick(line.count, canopy.count),
        );
        let (area, c_a) = (
            pick(line.area_ft2, canopy.area_ft2),
            pick(line.c_a, canopy.c_a),
        );
        let (vx, vy) = L::load_xy(n.vel.as_ptr().add(i));
        let (px, py) = L::load_xy(n.pos.as_ptr().add(i));
        let (nx, ny, mag) = (
            get::<L>(&work.nx, l),
            get::<L>(&work.ny, l),
            get::<L>(&work.mag, l),
        );
        let (mut fx, mut fy) = (zero, zero);
        if k.normal {
            let s = normal_factor * get::<L>(&work.cn, l) * mag;
            fx = fx - s * nx;
            fy = fy - s * ny;
        }
        if k.friction {
            let along = get::<L>(&work.along, l);
            let c = half_rho * along * along.abs() * count * splat(2.0) * area * c_a;
            fx = fx - c * get::<L>(&work.tx, l);
            fy = fy - c * get::<L>(&work.ty, l);
        }
        let rest = (vx * vx + vy * vy).eq(zero);
        let (fx, fy) = (L::select(rest, zero, fx), L::select(rest, zero, fy));
        let (qx, qy) = L::load_xy(n.pull.as_ptr().add(i));
        let (ox, oy) = L::load_xy(n.pull.as_ptr().add(i - 1));
        let m = L::load_in_lane_order(n.mass.as_ptr().add(i));
        let ax = ((qx - ox) + fx) / m + splat(p.g.x);
        let ay = ((qy - oy) + fy) / m + splat(p.g.y);
        let (px, py, vx, vy) = if p.symplectic {
            let (vx, vy) = (vx + dt * ax, vy + dt * ay);
            (px + dt * vx, py + dt * vy, vx, vy)
        } else {
            (px + dt * vx, py + dt * vy, vx + dt * ax, vy + dt * ay)
        };
        L::store_xy(n.pos.as_mut_ptr().add(i), px, py);
        L::store_xy(n.vel.as_mut_ptr().add(i), vx, vy);
        let (rx, ry) = (vx - splat(p.v0.x), vy - splat(p.v0.y));
        let rel2 = rx * rx + ry * ry;
        let ok = finite(px)
            .and(finite(py))
            .and(finite(vx).and(finite(vy)))
            .and(rel2.le(splat(p.bound2)));
        lane_ok = lane_ok.and(ok);
        lane_fast = L::select(rel2.gt(lane_fast), rel2, lane_fast);
    }
    let mut fast = [0.0f64; 4];
    lane_fast.store(fast.as_mut_ptr());
    verdict.ok &= lane_ok.all();
    for r in &fast[..w] {
        verdict.fastest = faster(*r, verdict.fastest);
    }
}

#[cfg(test)]
mod tests {
    use super::super::Packed;
    use super::*;
    use crate::table::{Axis, Table};

    /// [`table`] of the `Packed::N` x from `x`, compiled for the build's lane vector.
    ///
    /// # Safety
    /// The CPU must have the lane vector's instruction set.
    #[cfg_attr(target_arch = "x86_64", target_feature(enable = "avx2"))]
    unsafe fn lookups(t: &TableLanes, x: &[f64]) -> [f64; 4] {
        assert!(x.len() >= Packed::N);
        let mut y = [0.0; 4];
        table(t, Packed::load(x.as_ptr())).store(y.as_mut_ptr());
        y
    }

    #[test]
    fn lookups_at_once_from_the_lanes_view_are_the_tables_own_bit_for_bit() {
        #[cfg(target_arch = "x86_64")]
        if !std::is_x86_feature_detected!("avx2") {
            eprintln!("no AVX2 on this CPU: the lookup never runs here");
            return;
        }
        // The default crossflow table, and one of uneven steps whose index needs more
        // than one step from a slice's start.
        let default = crate::case::Case::default().aero.cylinder_cd_vs_mach;
        let uneven: Vec<(f64, f64)> = [0.0, 0.3, 0.31, 0.311, 0.8, 0.95, 1.0, 1.2, 4.0]
            .iter()
            .enumerate()
            .map(|(i, &x)| (x, 1.0 + (i * i) as f64 / 7.0))
            .collect();
        for points in [default, uneven] {
            let table = Table::new(&points, Axis::Linear).unwrap();
            let lanes = TableLanes::of(&table).expect("a linear table with an index");
            let most = if points.len() == 9 { 2 } else { 1 };
            assert!(lanes.steps >= most, "{} steps", lanes.steps);
            let mut xs: Vec<f64> = (0..=50_000).map(|i| i as f64 * 1e-4 - 0.2).collect();
            for &(x, _) in &points {
                xs.extend([x, x.next_down(), x.next_up()]);
            }
            xs.extend([
                f64::INFINITY,
                f64::NEG_INFINITY,
                f64::MAX,
                -f64::MAX,
                f64::NAN,
            ]);
            while !xs.len().is_multiple_of(4) {
                xs.push(0.5);
            }
            for x in xs.chunks_exact(Packed::N) {
                // SAFETY: the CPU has the instruction set (checked above; the web build
                // has SIMD128 throughout).
                let y = unsafe { lookups(&lanes, x) };
                for (x, y) in x.iter().zip(y) {
                    let want = table.eval(*x);
                    let same = y.to_bits() == want.to_bits() || (y.is_nan() && want.is_nan());
                    assert!(same, "x = {x:e}: {y} against {want}");
                }
            }
        }
        let log = Table::new(&[(1e4, 1.0), (1e5, 2.0)], Axis::Log10).unwrap();
        assert!(
            TableLanes::of(&log).is_none(),
            "a log axis is read one by one"
        );
    }
}
