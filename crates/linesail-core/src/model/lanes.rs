//! The chain's strip passes written once over `W` strips at a time: they run in lanes of
//! [`LANES`] (one AVX2 register of f64, which the compiler fills from the arrays below) and
//! the rest one by one (`W` = 1), the same operations in the same order either way, so the
//! same bits as strip by strip.

use glam::DVec2;

/// Strips one lane-wise pass takes at once.
pub const LANES: usize = 4;

/// Runs `body(i, W)` over 0..n: lanes of [`LANES`] while a whole lane fits, then one by one.
macro_rules! in_lanes {
    ($n:expr, |$i:ident, $w:ident| $body:expr) => {{
        let n = $n;
        let mut $i = 0;
        while $i + $crate::model::lanes::LANES <= n {
            {
                const $w: usize = $crate::model::lanes::LANES;
                $body;
            }
            $i += $crate::model::lanes::LANES;
        }
        while $i < n {
            {
                const $w: usize = 1;
                $body;
            }
            $i += 1;
        }
    }};
}
pub(crate) use in_lanes;

/// Each strip's speed along itself `vt`, crossflow velocity `vn` and its magnitude
/// `vn_mag` (ft/s), and the Mach number the crossflow table is read at, into `mach`: the
/// crossflow's (`vn_mag / a`) or, with `freestream`, the strip's whole speed's.
#[inline(always)]
#[allow(clippy::too_many_arguments)]
pub fn velocities<const W: usize>(
    v: &[DVec2],
    t: &[DVec2],
    a_ft_s: f64,
    freestream: bool,
    vt: &mut [f64],
    vn: &mut [DVec2],
    vn_mag: &mut [f64],
    mach: &mut [f64],
) {
    let (v, t) = (&v[..W], &t[..W]);
    let along: [f64; W] = std::array::from_fn(|l| (v[l].x * t[l].x) + (v[l].y * t[l].y));
    let nx: [f64; W] = std::array::from_fn(|l| v[l].x - along[l] * t[l].x);
    let ny: [f64; W] = std::array::from_fn(|l| v[l].y - along[l] * t[l].y);
    let mag: [f64; W] = std::array::from_fn(|l| ((nx[l] * nx[l]) + (ny[l] * ny[l])).sqrt());
    let m: [f64; W] = std::array::from_fn(|l| {
        if freestream {
            ((v[l].x * v[l].x) + (v[l].y * v[l].y)).sqrt() / a_ft_s
        } else {
            mag[l] / a_ft_s
        }
    });
    vt[..W].copy_from_slice(&along);
    vn_mag[..W].copy_from_slice(&mag);
    mach[..W].copy_from_slice(&m);
    for l in 0..W {
        vn[l] = DVec2::new(nx[l], ny[l]);
    }
}

/// The factors of one run of strips' forces (see [`forces`]).
#[derive(Debug, Clone, Copy)]
pub struct ForceFactors {
    /// Crossflow normal force on.
    pub normal: bool,
    /// Skin friction on.
    pub friction: bool,
    /// N K_T K_LG (rho/2) w l (the strip part's `normal_factor`), slug/ft.
    pub normal_factor: f64,
    /// rho / 2, slug/ft^3.
    pub half_rho: f64,
    /// Strips N.
    pub count: f64,
    /// Exposed area w l, ft^2.
    pub area_ft2: f64,
    /// Skin friction coefficient C_A.
    pub c_a: f64,
}

/// Each strip's force (lb): -normal_factor C_N |v_n| v_n, less the skin friction
/// (rho/2) v_t |v_t| N 2 A C_A along the strip, and none on a strip at rest.
#[inline(always)]
#[allow(clippy::too_many_arguments)]
pub fn forces<const W: usize>(
    k: &ForceFactors,
    v: &[DVec2],
    t: &[DVec2],
    vt: &[f64],
    vn: &[DVec2],
    vn_mag: &[f64],
    cn: &[f64],
    out: &mut [DVec2],
) {
    let (v, t, vt, vn, vn_mag, cn) = (&v[..W], &t[..W], &vt[..W], &vn[..W], &vn_mag[..W], &cn[..W]);
    let mut fx = [0.0; W];
    let mut fy = [0.0; W];
    if k.normal {
        let s: [f64; W] = std::array::from_fn(|l| k.normal_factor * cn[l] * vn_mag[l]);
        for l in 0..W {
            fx[l] -= s[l] * vn[l].x;
            fy[l] -= s[l] * vn[l].y;
        }
    }
    if k.friction {
        let c: [f64; W] = std::array::from_fn(|l| {
            k.half_rho * vt[l] * vt[l].abs() * k.count * 2.0 * k.area_ft2 * k.c_a
        });
        for l in 0..W {
            fx[l] -= c[l] * t[l].x;
            fy[l] -= c[l] * t[l].y;
        }
    }
    let rest: [bool; W] = std::array::from_fn(|l| ((v[l].x * v[l].x) + (v[l].y * v[l].y)) == 0.0);
    for l in 0..W {
        out[l] = if rest[l] {
            DVec2::ZERO
        } else {
            DVec2::new(fx[l], fy[l])
        };
    }
}

/// The centred scheme's strip directions: `out[l]` (node i + 1's) is the unit sum of
/// `dir[l]` and `dir[l + 1]` (segments i and i + 1), or `dir[l + 1]` where they cancel.
#[inline(always)]
pub fn centred<const W: usize>(dir: &[DVec2], out: &mut [DVec2]) {
    let d = &dir[..W + 1];
    let sx: [f64; W] = std::array::from_fn(|l| d[l].x + d[l + 1].x);
    let sy: [f64; W] = std::array::from_fn(|l| d[l].y + d[l + 1].y);
    let len: [f64; W] = std::array::from_fn(|l| ((sx[l] * sx[l]) + (sy[l] * sy[l])).sqrt());
    for l in 0..W {
        let unit = DVec2::new(sx[l] / len[l], sy[l] / len[l]);
        out[l] = if len[l] < 1e-9 { d[l + 1] } else { unit };
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::case;
    use crate::model::{Model, StripWork};

    /// `n` strips moving every way, unit directions at every angle: at rest, along the
    /// strip, across it, from slow to a crossflow past the Mach table's end.
    fn strips(n: usize) -> (Vec<DVec2>, Vec<DVec2>) {
        let v = (0..n)
            .map(|i| match i % 7 {
                0 => DVec2::ZERO,
                _ => DVec2::from_angle(0.37 * i as f64) * (40.0 + 350.0 * i as f64),
            })
            .collect();
        let t = (0..n)
            .map(|i| match i % 5 {
                // Along the strip's own velocity: no crossflow.
                3 => DVec2::from_angle(0.37 * i as f64),
                _ => DVec2::from_angle(1.1 + 0.61 * i as f64),
            })
            .collect();
        (v, t)
    }

    #[test]
    fn a_run_of_strips_in_lanes_gives_each_strip_force_bit_for_bit() {
        let f111 = case::builtin("f111").unwrap();
        let (v, t) = strips(15); // three lanes and three one by one
        let mut work = StripWork::default();
        for options in [
            vec![],
            vec![("aero.reynolds_factor", "true")],
            vec![("aero.crossflow_mach", "freestream")],
        ] {
            let model = Model::new(&case::with_overrides(&f111, options.clone()).unwrap()).unwrap();
            for class in [&model.line, &model.canopy] {
                for exposed in [class.elastic.s0_ft, 0.3 * class.elastic.s0_ft] {
                    let strip = model.strip_constants(class);
                    let mut out = vec![DVec2::NAN; v.len()];
                    model.strip_forces(&strip, strip.part(exposed), &v, &t, &mut work, &mut out);
                    for i in 0..v.len() {
                        let one = model.strip_force(class, v[i], t[i], exposed);
                        assert_eq!(
                            (out[i].x.to_bits(), out[i].y.to_bits()),
                            (one.x.to_bits(), one.y.to_bits()),
                            "strip {i}, {options:?}, exposed {exposed} ft"
                        );
                    }
                    assert_eq!(out[0], DVec2::ZERO, "a strip at rest");
                    assert!(out[1].length() > 0.0);
                }
            }
        }
    }

    #[test]
    fn centred_directions_in_lanes_are_the_unit_sums_one_by_one() {
        // Segments turning by every angle, and one pair that cancels (segment 6 doubles
        // back on segment 5): node 6 takes segment 6's direction.
        let mut dir: Vec<DVec2> = (0..11).map(|i| DVec2::from_angle(0.9 * i as f64)).collect();
        dir[6] = -dir[5];
        let k = dir.len() - 1;
        let mut out = vec![DVec2::NAN; k + 1];
        in_lanes!(k, |i, W| centred::<W>(&dir[i..], &mut out[i + 1..]));
        for i in 1..=k {
            let sum = dir[i - 1] + dir[i];
            let want = if sum.length() < 1e-9 {
                dir[i]
            } else {
                sum / sum.length()
            };
            assert_eq!(out[i], want, "node {i}");
        }
        assert_eq!(out[6], dir[6]);
        assert!(out[0].is_nan(), "node 0 has no strip");
    }
}
