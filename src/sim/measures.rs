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
        for &p in &nodes[..upto] {
            let r = p - forebody.0;
            off = off.max(r.perp_dot(u).abs());
            beyond = beyond.max(r.dot(u) - separation);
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

#[cfg(test)]
mod tests {
    use super::*;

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
