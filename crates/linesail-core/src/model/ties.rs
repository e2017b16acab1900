//! Where the line ties sit, and which node each one holds.

use super::ON_NODE_FT;
use crate::case::Ties;

/// Arc positions of the ties along the lines, ft: the explicit list when given, else every
/// `spacing_ft` from the attach point up to and including the skirt.
pub fn tie_positions(ties: &Ties, line_length_ft: f64) -> Vec<f64> {
    if let Some(p) = &ties.positions_ft {
        return p.clone();
    }
    (1..)
        .map(|j| f64::from(j) * ties.spacing_ft)
        .take_while(|&s| s <= line_length_ft + ON_NODE_FT)
        .collect()
}

/// The node a tie at arc position `s_ft` holds: the first node at or past it (a position
/// within 1e-9 ft of a node counts as on it). Nodes lie at j * s0.
pub fn held_node(s_ft: f64, s0_ft: f64) -> usize {
    let target = s_ft - ON_NODE_FT;
    let mut j = (target / s0_ft).ceil().max(1.0) as usize;
    while (j as f64) * s0_ft < target {
        j += 1;
    }
    while j > 1 && ((j - 1) as f64) * s0_ft >= target {
        j -= 1;
    }
    j
}

/// Tie strength holding each chain node, lb, indexed 0..=m (0 where untied); several ties on
/// one node take the largest strength.
pub fn tie_thresholds(ties: &Ties, line_length_ft: f64, n_lines: usize, m: usize) -> Vec<f64> {
    let mut out = vec![0.0; m + 1];
    if ties.strength_lb <= 0.0 {
        return out;
    }
    let s0 = line_length_ft / n_lines as f64;
    for s in tie_positions(ties, line_length_ft) {
        let j = held_node(s, s0).min(n_lines);
        out[j] = out[j].max(ties.strength_lb);
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn paper_layout_holds_every_other_node() {
        let ties = Ties {
            spacing_ft: 10.0 / 3.0,
            strength_lb: 150.0,
            positions_ft: None,
        };
        // 50 ft / 30 nodes: a node every 5/3 ft, a tie every 10/3 ft (on every even node).
        let th = tie_thresholds(&ties, 50.0, 30, 50);
        let tied: Vec<usize> = (0..=50).filter(|&j| th[j] > 0.0).collect();
        assert_eq!(tied, (1..=15).map(|j| 2 * j).collect::<Vec<_>>());
    }

    #[test]
    fn refining_keeps_the_same_ties() {
        let ties = Ties {
            spacing_ft: 10.0 / 3.0,
            strength_lb: 150.0,
            positions_ft: None,
        };
        let th = tie_thresholds(&ties, 50.0, 60, 100);
        let tied: Vec<usize> = (0..=100).filter(|&j| th[j] > 0.0).collect();
        assert_eq!(tied, (1..=15).map(|j| 4 * j).collect::<Vec<_>>());
    }

    #[test]
    fn a_tie_between_nodes_holds_the_next_one() {
        assert_eq!(held_node(3.333, 5.0 / 3.0), 2);
        assert_eq!(held_node(3.4, 5.0 / 3.0), 3);
        assert_eq!(held_node(0.1, 5.0 / 3.0), 1);
        assert_eq!(held_node(50.0, 5.0 / 3.0), 30);
    }

    #[test]
    fn zero_strength_means_no_ties() {
        let ties = Ties {
            spacing_ft: 1.0,
            strength_lb: 0.0,
            positions_ft: None,
        };
        assert!(tie_thresholds(&ties, 50.0, 30, 50)
            .iter()
            .all(|&t| t == 0.0));
    }
}
