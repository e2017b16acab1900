//! Separation and the line-sail measures (MODEL.md section 7), from positions alone.

use glam::DVec2;

/// Separation and line-sail figures at one instant.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Measures {
    /// |p_b - p_0|, ft.
    pub separation_ft: f64,
    /// (v_b - v_0) . u with u the unit chord from forebody to bag, ft/s.
    pub separation_speed_ft_s: f64,
    /// Largest distance of a line node from the chord, over s_L; `None` before two line
    /// nodes are out.
    pub bow: Option<f64>,
    /// Largest distance by which a line node lies beyond the bag along the chord, ft (0 when
    /// none does); `None` before two line nodes are out.
    pub overshoot_ft: Option<f64>,
}

/// Measures the chain. `nodes` are the deployed chain nodes 1..=k, `n_lines` the line node
/// count n_L, `line_length_ft` s_L; `fallback_dir` is the chord direction while the bag
/// still sits on the forebody.
pub fn measure(
    forebody: (DVec2, DVec2),
    bag: (DVec2, DVec2),
    nodes: &[DVec2],
    n_lines: usize,
    line_length_ft: f64,
    fallback_dir: DVec2,
) -> Measures {
    let chord = bag.0 - forebody.0;
    let separation = chord.length();
    let u = if separation > 0.0 {
        chord / separation
    } else {
        fallback_dir
    };
    let k = nodes.len();
    // Line nodes 1..=min(k, n_L), less the last deployed node, which sits at the bag.
    let upto = if k <= n_lines {
        k.saturating_sub(1)
    } else {
        n_lines
    };
    let (bow, overshoot) = if upto == 0 {
        (None, None)
    } else {
        let mut off = 0.0_f64;
        let mut beyond = 0.0_f64;
        // Selects, not f64::max: the same largest values for finite positions (a NaN one
        // keeps the value before, as max would), and the loop runs packed.
        for &p in &nodes[..upto] {
            let r = p - forebody.0;
            let (a, b) = (r.perp_dot(u).abs(), r.dot(u) - separation);
            off = if a > off { a } else { off };
            beyond = if b > beyond { b } else { beyond };
        }
        (Some(off / line_length_ft), Some(beyond))
    };
    Measures {
        separation_ft: separation,
        separation_speed_ft_s: (bag.1 - forebody.1).dot(u),
        bow,
        overshoot_ft: overshoot,
    }
}

/// The shape of the deployed lines: how finely the chain resolves it. A figure that moves
/// with node count usually shows here first (MODEL.md section 3, "The shape of a resolved
/// chain").
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Shape {
    /// Path length of the deployed line segments over the straight distance from the
    /// forebody to the last of their nodes (1: straight).
    pub tortuosity: f64,
    /// Root mean square of the angles between consecutive line segments, deg (the zigzag).
    pub zigzag_rms_deg: f64,
    /// Largest angle between consecutive line segments, deg (180: folded back).
    pub zigzag_max_deg: f64,
    /// The odd-even part of the zigzag, deg: the root mean square of half the second
    /// difference of the segments' direction angle, (tau_(j+1) - tau_j) / 2 with tau_j the
    /// signed turn at joint j. A smooth bend, whose turns change slowly, has almost none; a
    /// node-to-node alternation of turns +-a gives a, as `zigzag_rms_deg` does. So the two
    /// side by side tell crumpling of the line from the chain's numerical mode
    /// (docs/model/zigzag.md).
    #[serde(default)]
    pub odd_even_rms_deg: f64,
    /// Fraction of the deployed line segments that are slack (no longer than s0_L).
    pub slack_fraction: f64,
}

/// The shape of the deployed line segments: segments 0..min(k, n_L)-1, each joining two
/// deployed nodes (node 0 is the forebody at `forebody`, node j is `nodes[j - 1]`). `None`
/// before two line segments are out, or while the lines end where they start.
pub fn shape(
    forebody: DVec2,
    nodes: &[DVec2],
    n_lines: usize,
    line_segment_ft: f64,
) -> Option<Shape> {
    let count = nodes.len().min(n_lines);
    if count < 2 {
        return None;
    }
    let at = |j: usize| if j == 0 { forebody } else { nodes[j - 1] };
    let mut path = 0.0;
    let mut slack = 0usize;
    let mut prev: Option<DVec2> = None;
    let (mut sum_sq, mut max_angle, mut joints) = (0.0_f64, 0.0_f64, 0usize);
    let (mut odd_sq, mut pairs, mut last_turn) = (0.0_f64, 0usize, None::<f64>);
    for j in 0..count {
        let d = at(j + 1) - at(j);
        let len = d.length();
        path += len;
        if len <= line_segment_ft {
            slack += 1;
        }
        if len > 0.0 {
            if let Some(p) = prev {
                let cross = p.perp_dot(d);
                let angle = cross.abs().atan2(p.dot(d)).to_degrees();
                let turn = angle.copysign(cross);
                sum_sq += angle * angle;
                max_angle = max_angle.max(angle);
                joints += 1;
                if let Some(before) = last_turn {
                    let half = 0.5 * (turn - before);
                    odd_sq += half * half;
                    pairs += 1;
                }
                last_turn = Some(turn);
            }
            prev = Some(d);
        }
    }
    let chord = (at(count) - forebody).length();
    (chord > 0.0).then(|| Shape {
        tortuosity: path / chord,
        zigzag_rms_deg: if joints == 0 {
            0.0
        } else {
            (sum_sq / joints as f64).sqrt()
        },
        zigzag_max_deg: max_angle,
        odd_even_rms_deg: if pairs == 0 {
            0.0
        } else {
            (odd_sq / pairs as f64).sqrt()
        },
        slack_fraction: slack as f64 / count as f64,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn shape_of_a_right_angle_and_a_slack_segment() {
        // Forebody at 0, nodes (1,0), (1,1), (1,1.5): segments of 1, 1 and 0.5 ft with s0 = 1.
        let nodes = [
            DVec2::new(1.0, 0.0),
            DVec2::new(1.0, 1.0),
            DVec2::new(1.0, 1.5),
        ];
        let s = shape(DVec2::ZERO, &nodes, 30, 1.0).unwrap();
        assert!((s.tortuosity - 2.5 / 1.5f64.hypot(1.0)).abs() < 1e-12);
        // Joints: 90 deg, then 0 deg.
        assert!((s.zigzag_max_deg - 90.0).abs() < 1e-12);
        assert!((s.zigzag_rms_deg - (90.0f64 * 90.0 / 2.0).sqrt()).abs() < 1e-9);
        // Every segment is at or under s0 = 1 ft.
        assert_eq!(s.slack_fraction, 1.0);
        // Only line segments count: with n_L = 2 the third segment is canopy.
        let two = shape(DVec2::ZERO, &nodes, 2, 0.9).unwrap();
        assert_eq!(two.zigzag_rms_deg, 90.0);
        assert_eq!(two.slack_fraction, 0.0);
        assert!(shape(DVec2::ZERO, &nodes[..1], 30, 1.0).is_none());
        // Turns +90 then 0: half their difference, 45 deg, over the one pair.
        assert!((s.odd_even_rms_deg - 45.0).abs() < 1e-12);
    }

    #[test]
    fn the_odd_even_part_tells_a_zigzag_from_a_smooth_bend() {
        // A zigzag turning +-20 deg at every joint: its odd-even part is its zigzag.
        let a = 20f64.to_radians();
        let mut zig = vec![];
        let mut p = DVec2::ZERO;
        for j in 0..12 {
            let dir = if j % 2 == 0 { a / 2.0 } else { -a / 2.0 };
            p += DVec2::from_angle(dir);
            zig.push(p);
        }
        let s = shape(DVec2::ZERO, &zig, 30, 0.5).unwrap();
        assert!(
            (s.zigzag_rms_deg - 20.0).abs() < 1e-9,
            "{}",
            s.zigzag_rms_deg
        );
        assert!(
            (s.odd_even_rms_deg - 20.0).abs() < 1e-9,
            "{}",
            s.odd_even_rms_deg
        );
        // An arc turning 20 deg at every joint: as much zigzag, no odd-even part.
        let mut arc = vec![];
        let mut p = DVec2::ZERO;
        for j in 0..12 {
            p += DVec2::from_angle(j as f64 * a);
            arc.push(p);
        }
        let s = shape(DVec2::ZERO, &arc, 30, 0.5).unwrap();
        assert!((s.zigzag_rms_deg - 20.0).abs() < 1e-9);
        assert!(s.odd_even_rms_deg < 1e-9, "{}", s.odd_even_rms_deg);
    }

    #[test]
    fn straight_lines_have_no_bow_or_overshoot() {
        let nodes: Vec<DVec2> = (1..=4).map(|j| DVec2::new(-(j as f64), 0.0)).collect();
        let m = measure(
            (DVec2::ZERO, DVec2::new(100.0, 0.0)),
            (DVec2::new(-4.0, 0.0), DVec2::new(90.0, 0.0)),
            &nodes,
            10,
            10.0,
            DVec2::NEG_X,
        );
        assert_eq!(m.separation_ft, 4.0);
        assert_eq!(m.separation_speed_ft_s, 10.0);
        assert_eq!(m.bow, Some(0.0));
        assert_eq!(m.overshoot_ft, Some(0.0));
    }

    #[test]
    fn a_loop_past_the_bag_is_overshoot() {
        // Chord along -x to the bag at x = -5; node 2 bowed 3 ft off it and 2 ft past the bag.
        let nodes = vec![
            DVec2::new(-2.0, 1.0),
            DVec2::new(-7.0, 3.0),
            DVec2::new(-5.0, 0.0),
        ];
        let m = measure(
            (DVec2::ZERO, DVec2::ZERO),
            (DVec2::new(-5.0, 0.0), DVec2::ZERO),
            &nodes,
            10,
            10.0,
            DVec2::NEG_X,
        );
        assert_eq!(m.bow, Some(0.3));
        assert_eq!(m.overshoot_ft, Some(2.0));
    }

    #[test]
    fn nothing_to_measure_before_two_line_nodes() {
        let m = measure(
            (DVec2::ZERO, DVec2::ZERO),
            (DVec2::new(-1.0, 0.0), DVec2::ZERO),
            &[DVec2::new(-1.0, 0.0)],
            10,
            10.0,
            DVec2::NEG_X,
        );
        assert_eq!(m.bow, None);
        assert_eq!(m.overshoot_ft, None);
    }
}
