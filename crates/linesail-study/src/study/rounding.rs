//! The rounding probe (`cases/rounding_probe.ron`): reruns of a case with its time step
//! moved by at most 1e-12 of itself, which changes nothing physical and only how the
//! arithmetic rounds. Where a run passes a branch point (a tie break one step earlier) a
//! figure spreads over these reruns, and that spread is a floor under it that no finer
//! arithmetic lowers (docs/validation/rounding.md). The app shows it beside the resolution
//! check; `linesail montecarlo --spread cases/rounding_probe.ron` is the same study at any
//! size.

use super::montecarlo::sample_case;
use super::spread::{self, Dist, Input};
use crate::case::Case;

/// The probe's spread file, as shipped in `cases/` for `linesail montecarlo --spread`: the
/// same spread as [`probe_spread`] (a test holds them equal).
pub const PROBE_RON: &str = include_str!("../../../../cases/rounding_probe.ron");

/// The probe's spread, made in code rather than read from [`PROBE_RON`]: the app runs the
/// probe after every run, and the web module has no room for a RON reader of spread files
/// (docs/performance/journal.md, "The web build").
pub fn probe_spread() -> spread::Spread {
    spread::Spread {
        inputs: vec![Input {
            path: "solver.courant".into(),
            // The file's numbers as written (1 - 1e-12 computed would round otherwise).
            dist: Dist::Uniform {
                lo: 0.999999999999,
                hi: 1.000000000001,
            },
            relative: true,
            truncate: None,
            note: "rounding probe; the time step moved by at most 1e-12 of itself".into(),
        }],
    }
}

/// Reruns the app makes of every run (samples 0..PROBES of the probe, seed [`PROBE_SEED`]).
pub const PROBES: usize = 12;

/// The probe's seed: the app's reruns are samples 0..[`PROBES`] of `linesail montecarlo
/// CASE --spread cases/rounding_probe.ron --seed 1`.
pub const PROBE_SEED: u64 = 1;

/// The cases of the probe's samples 0..`n` of `case`.
pub fn probe_cases(case: &Case, n: usize) -> Result<Vec<Case>, String> {
    let inputs = spread::resolve_all(&probe_spread(), case)?;
    (0..n)
        .map(|i| {
            sample_case(case, &inputs, PROBE_SEED, i)
                .map(|(_, c)| c)
                .map_err(|(_, e)| e)
        })
        .collect()
}

/// How far one figure spreads over a run and its reruns.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Spread {
    /// No run has the figure.
    Absent,
    /// Some runs have it and some do not: as wide as a spread gets.
    NotAlways,
    /// Largest less smallest over the median's magnitude (a fraction), where the median
    /// is not 0.
    Relative(f64),
    /// Largest less smallest, in the figure's unit, where the median is 0.
    Absolute(f64),
}

/// The spread of `values` (one per run: the run itself and its reruns).
pub fn spread_of(values: &[Option<f64>]) -> Spread {
    let present: Vec<f64> = values.iter().flatten().copied().collect();
    if present.is_empty() {
        return Spread::Absent;
    }
    if present.len() < values.len() {
        return Spread::NotAlways;
    }
    let mut sorted = present;
    sorted.sort_by(f64::total_cmp);
    let range = sorted[sorted.len() - 1] - sorted[0];
    let median = super::stats::quantile(&sorted, 0.5);
    if median == 0.0 {
        Spread::Absolute(range)
    } else {
        Spread::Relative(range / median.abs())
    }
}

/// A figure that moves more than this fraction at twice the nodes, or spreads more than
/// this fraction of its median over the rounding probe's reruns, is flagged.
pub const FLAG_CHANGE: f64 = 0.05;

/// The rounding floor's text for one figure: its range over the run and its reruns (the
/// rounding probe, `values`, one per run) as a fraction of the median, and whether that is
/// more than [`FLAG_CHANGE`]. A figure some runs reach and others do not is flagged.
pub fn probe_text(values: &[Option<f64>]) -> (String, bool) {
    match spread_of(values) {
        Spread::Absent => ("-".into(), false),
        Spread::NotAlways => ("not always".into(), true),
        // Every run gave the same value: the run passes no branch point that the probe
        // reaches (the app's PROBE_LOWER_BOUND, docs/validation/rounding.md).
        Spread::Relative(0.0) => ("0".into(), false),
        Spread::Relative(r) if r < 0.001 => (format!("{:.0e} %", r * 100.0), false),
        Spread::Relative(r) => (format!("{:.1} %", r * 100.0), r > FLAG_CHANGE),
        Spread::Absolute(0.0) => ("0".into(), false),
        Spread::Absolute(a) => (format!("{a:.3}"), true),
    }
}

/// The rounding floor's text for line sail: how many of the run and its reruns sail, and
/// whether they disagree.
pub fn probe_sail_text(sails: &[bool]) -> (String, bool) {
    let k = sails.iter().filter(|&&s| s).count();
    (
        format!("{k} of {}", sails.len()),
        k != 0 && k != sails.len(),
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_probe_in_code_is_the_shipped_spread_file() {
        assert_eq!(
            spread::read(PROBE_RON, "cases/rounding_probe.ron").unwrap(),
            probe_spread()
        );
        let case = crate::case::builtin("f111").unwrap();
        assert_eq!(
            spread::parse(PROBE_RON, "cases/rounding_probe.ron", &case).unwrap(),
            spread::resolve_all(&probe_spread(), &case).unwrap()
        );
    }

    #[test]
    fn the_probe_moves_the_step_by_at_most_1e_12_and_nothing_else() {
        let f111 = crate::case::builtin("f111").unwrap();
        let cases = probe_cases(&f111, PROBES).unwrap();
        assert_eq!(cases.len(), PROBES);
        let courant: Vec<f64> = cases.iter().map(|c| c.solver.courant).collect();
        for (c, &k) in cases.iter().zip(&courant) {
            assert!((k / 0.25 - 1.0).abs() <= 1.0000001e-12, "{k}");
            let mut same = c.clone();
            same.solver.courant = f111.solver.courant;
            assert_eq!(same, f111, "only the courant number moves");
        }
        let mut distinct = courant.clone();
        distinct.sort_by(f64::total_cmp);
        distinct.dedup();
        assert_eq!(distinct.len(), PROBES);
    }

    #[test]
    fn a_spread_is_the_range_over_the_median() {
        // 9, 10, 12: range 3 over median 10.
        assert_eq!(
            spread_of(&[Some(10.0), Some(12.0), Some(9.0)]),
            Spread::Relative(0.3)
        );
        assert_eq!(spread_of(&[Some(-2.0), Some(-2.0)]), Spread::Relative(0.0));
        assert_eq!(
            spread_of(&[Some(0.0), Some(0.5), Some(-0.25)]),
            Spread::Absolute(0.75)
        );
        assert_eq!(spread_of(&[Some(1.0), None]), Spread::NotAlways);
        assert_eq!(spread_of(&[None, None]), Spread::Absent);
    }

    #[test]
    fn the_probe_text_gives_the_range_over_the_median_and_flags_past_five_percent() {
        // 60 200 to 76 746 lb about a median of 66 000: 25.1 %.
        assert_eq!(
            probe_text(&[Some(66_000.0), Some(60_200.0), Some(76_746.0)]),
            ("25.1 %".into(), true)
        );
        // 0.1804 to 0.1814 s about 0.1810: 0.55 %.
        assert_eq!(
            probe_text(&[Some(0.1804), Some(0.1810), Some(0.1814)]),
            ("0.6 %".into(), false)
        );
        assert_eq!(
            probe_text(&[Some(2.0), Some(2.0 + 1e-6), Some(2.0)]),
            ("5e-5 %".into(), false)
        );
        assert_eq!(probe_text(&[Some(2.0), Some(2.0)]), ("0".into(), false));
        assert_eq!(probe_text(&[Some(0.0), Some(0.0)]), ("0".into(), false));
        assert_eq!(
            probe_text(&[Some(0.0), Some(0.2), Some(0.0)]),
            ("0.200".into(), true)
        );
        assert_eq!(probe_text(&[Some(1.0), None]), ("not always".into(), true));
        assert_eq!(probe_text(&[None, None]), ("-".into(), false));
    }
}
