//! Refinement by levels: the case at 1x, 2x, 4x, ... its node counts with the time step
//! following the segments (`both`), its step alone halved at each level (`time`), or its
//! nodes alone doubled at the finest level's step (`space`); and what the figures do as the
//! chain is refined (observed order of convergence, Richardson's estimate of the limit).
//! The Courant rule ties the step to the segment length, so `both` mixes the two errors;
//! `time` and `space` tell them apart (docs/validation/convergence.md).

use super::Variant;
use crate::case::{with_overrides, Case};
use crate::error::CaseError;
use crate::model::Model;

/// Each level has this many times the nodes of the one before.
pub const REFINEMENT_RATIO: f64 = 2.0;
/// Most levels one study may ask for (1x to 32x).
pub const MAX_LEVELS: u32 = 6;

/// What a refinement study refines.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Refine {
    /// The nodes doubled at each level, the time step following the segments (the
    /// default).
    #[default]
    Both,
    /// The time step halved at each level, the nodes as given.
    Time,
    /// The nodes doubled at each level, all at one step: the finest level's under `both`.
    Space,
}

impl Refine {
    /// Every refinement, in the order the help lists them.
    pub const ALL: [Refine; 3] = [Refine::Space, Refine::Time, Refine::Both];

    /// Its name on the command line and in JSON.
    pub fn name(self) -> &'static str {
        match self {
            Refine::Both => "both",
            Refine::Time => "time",
            Refine::Space => "space",
        }
    }

    /// What it refines, in a few words for titles.
    pub fn describe(self) -> &'static str {
        match self {
            Refine::Both => "nodes doubled at each level, the step following the segments",
            Refine::Time => "the step halved at each level, the nodes fixed",
            Refine::Space => "nodes doubled at each level at the finest level's step",
        }
    }

    /// The refinement named `s`; the error lists the allowed names.
    pub fn parse(s: &str) -> Result<Refine, String> {
        Refine::ALL
            .into_iter()
            .find(|r| r.name() == s)
            .ok_or_else(|| {
                let names: Vec<&str> = Refine::ALL.iter().map(|r| r.name()).collect();
                format!("`{s}` is not a refinement; use one of {}", names.join(", "))
            })
    }
}

/// One level of a refinement study.
#[derive(Debug, Clone)]
pub struct Level {
    /// Refinement factor over the case as given (1, 2, 4, ...): of the nodes, the step or
    /// both, as the study's [`Refine`] says.
    pub factor: u32,
    /// Line segment length s0_L at this level, ft.
    pub spacing_ft: f64,
    /// The time step at this level, s.
    pub dt_s: f64,
    /// The level's cost against the case as given: node factor times step factor.
    pub cost: u64,
    /// The case to run.
    pub variant: Variant,
}

/// The case with its time step divided by `factor`, the nodes as given.
pub fn refined_step(case: &Case, factor: u32) -> Result<Case, CaseError> {
    let dt = Model::new(case)?.dt_s / f64::from(factor);
    with_overrides(case, [("solver.dt_s", dt.to_string().as_str())])
}

/// The case with `factor` times its line and canopy nodes; a fixed `solver.dt_s` is divided
/// by the factor (the automatic step follows the segments by itself).
pub fn refined(case: &Case, factor: u32) -> Result<Case, CaseError> {
    let l = (u64::from(case.lines.nodes) * u64::from(factor)).to_string();
    let c = (u64::from(case.canopy.nodes) * u64::from(factor)).to_string();
    let mut sets = vec![("lines.nodes", l), ("canopy.nodes", c)];
    if let Some(dt) = case.solver.dt_s {
        sets.push(("solver.dt_s", (dt / f64::from(factor)).to_string()));
    }
    with_overrides(case, sets.iter().map(|(p, v)| (*p, v.as_str())))
}

/// The case at refinement factors 1, 2, ..., 2^(levels-1) under `refine`:
/// - `both`: the nodes times the factor; the automatic time step shrinks with the segments
///   by itself, and a fixed `solver.dt_s` is divided by the factor, so that every level
///   keeps the Courant number of the case as given;
/// - `time`: the nodes as given, the step (the automatic one or `solver.dt_s`) divided by
///   the factor;
/// - `space`: the nodes times the factor, every level at the finest `both` level's step,
///   so that only the node count changes.
pub fn refinement_levels(
    case: &Case,
    levels: u32,
    refine: Refine,
) -> Result<Vec<Level>, CaseError> {
    if !(1..=MAX_LEVELS).contains(&levels) {
        return Err(CaseError::invalid(
            "--levels",
            format!(
                "must be from 1 to {MAX_LEVELS} (1x to {}x nodes), got {levels}",
                1 << (MAX_LEVELS - 1)
            ),
        ));
    }
    let finest = 1u32 << (levels - 1);
    let finest_dt = Model::new(&refined(case, finest)?)?.dt_s;
    (0..levels)
        .map(|i| {
            let factor = 1u32 << i;
            let (refined, cost) = match refine {
                Refine::Both => (
                    refined(case, factor)?,
                    u64::from(factor) * u64::from(factor),
                ),
                Refine::Time => (refined_step(case, factor)?, u64::from(factor)),
                Refine::Space => {
                    let c = refined(case, factor)?;
                    let c = with_overrides(&c, [("solver.dt_s", finest_dt.to_string().as_str())])?;
                    (c, u64::from(factor) * u64::from(finest))
                }
            };
            let dt_s = Model::new(&refined)?.dt_s;
            Ok(Level {
                factor,
                spacing_ft: refined.lines.length_ft / f64::from(refined.lines.nodes),
                dt_s,
                cost,
                variant: Variant {
                    label: format!("{factor}x"),
                    case: refined,
                },
            })
        })
        .collect()
}

/// A refinement study that has been run: its levels and each level's summary.
#[derive(Debug, Clone)]
pub struct LevelStudy {
    /// What this variant is (`aero.node_load=paper`, or the case as given).
    pub label: String,
    /// What its levels refine.
    pub refine: Refine,
    /// The levels, coarse first.
    pub levels: Vec<Level>,
    /// Each level's summary.
    pub summaries: Vec<crate::sim::Summary>,
}

impl LevelStudy {
    /// The figure at each level, coarse first.
    pub fn values(&self, figure: &super::Figure) -> Vec<Option<f64>> {
        self.summaries.iter().map(|s| (figure.get)(s)).collect()
    }

    /// What the levels say about the figure.
    pub fn analyse(&self, figure: &super::Figure) -> Analysis {
        analyse(&self.values(figure))
    }
}

/// How a figure behaves over the three finest levels.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Behaviour {
    /// No level has a value: the figure is not reached, or not computed for this case
    /// (the filtered loads of a case that does not filter).
    NoValue,
    /// Fewer than three levels with a value: no order can be observed.
    TooFewLevels,
    /// The two finest levels agree exactly.
    Unchanged,
    /// The changes shrink by a steady factor: an observed order and a Richardson limit.
    Converging,
    /// The changes flip sign: no asymptotic order, no extrapolation.
    Oscillating,
    /// The changes do not shrink fast enough (order below 0.5): not in the asymptotic range
    /// (the figure may still wander within a small band).
    NotShrinking,
}

impl Behaviour {
    /// A few words for tables.
    pub fn describe(self) -> &'static str {
        match self {
            Behaviour::NoValue => "no value at any level",
            Behaviour::TooFewLevels => "fewer than 3 levels have a value",
            Behaviour::Unchanged => "unchanged",
            Behaviour::Converging => "converging",
            Behaviour::Oscillating => "oscillating: no order",
            Behaviour::NotShrinking => "changes not shrinking: no order",
        }
    }
}

/// What the levels say about one figure.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Analysis {
    /// Relative change between the two finest levels, (f_n - f_(n-1)) / |f_(n-1)|.
    pub finest_change: Option<f64>,
    /// Observed order p = log2((f_(n-1) - f_(n-2)) / (f_n - f_(n-1))).
    pub order: Option<f64>,
    /// Richardson's estimate of the limit, f_n + (f_n - f_(n-1)) / (2^p - 1), where the
    /// order makes sense (0.5 <= p <= 6).
    pub limit: Option<f64>,
    /// How the figure behaves.
    pub behaviour: Behaviour,
}

/// Orders outside this range are not taken as an asymptotic rate.
pub const ORDER_RANGE: (f64, f64) = (0.5, 6.0);

/// Analyses one figure's values at successive levels (coarse first; `None` where a level did
/// not reach it, which ends the usable run of levels).
pub fn analyse(values: &[Option<f64>]) -> Analysis {
    let known: Vec<f64> = values.iter().map_while(|v| *v).collect();
    let n = known.len();
    let finest_change =
        (n >= 2 && known[n - 2] != 0.0).then(|| (known[n - 1] - known[n - 2]) / known[n - 2].abs());
    let mut out = Analysis {
        finest_change,
        order: None,
        limit: None,
        behaviour: Behaviour::TooFewLevels,
    };
    if n == 0 {
        out.behaviour = Behaviour::NoValue;
        return out;
    }
    if n >= 2 && known[n - 1] == known[n - 2] {
        out.behaviour = Behaviour::Unchanged;
        out.limit = Some(known[n - 1]);
        return out;
    }
    if n < 3 {
        return out;
    }
    let (d1, d2) = (known[n - 2] - known[n - 3], known[n - 1] - known[n - 2]);
    if d1 * d2 <= 0.0 {
        out.behaviour = Behaviour::Oscillating;
        return out;
    }
    let p = (d1 / d2).ln() / REFINEMENT_RATIO.ln();
    out.order = Some(p);
    if p < ORDER_RANGE.0 {
        out.behaviour = Behaviour::NotShrinking;
        return out;
    }
    out.behaviour = Behaviour::Converging;
    if p <= ORDER_RANGE.1 {
        out.limit = Some(known[n - 1] + d2 / (REFINEMENT_RATIO.powf(p) - 1.0));
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn second_order_sequence_gives_order_two_and_its_limit() {
        // f(h) = 3 + 0.5 h^2 at h = 1, 1/2, 1/4, 1/8.
        let v: Vec<Option<f64>> = [1.0, 0.5, 0.25, 0.125]
            .iter()
            .map(|h: &f64| Some(3.0 + 0.5 * h * h))
            .collect();
        let a = analyse(&v);
        assert_eq!(a.behaviour, Behaviour::Converging);
        assert!((a.order.unwrap() - 2.0).abs() < 1e-9);
        assert!((a.limit.unwrap() - 3.0).abs() < 1e-12);
        let change = (3.0 + 0.5 / 64.0) / (3.0 + 0.5 / 16.0) - 1.0;
        assert!((a.finest_change.unwrap() - change).abs() < 1e-12);
    }

    #[test]
    fn first_order_sequence_and_the_other_behaviours() {
        let first: Vec<_> = [1.0, 0.5, 0.25].iter().map(|h| Some(2.0 - h)).collect();
        let a = analyse(&first);
        assert!((a.order.unwrap() - 1.0).abs() < 1e-9);
        assert!((a.limit.unwrap() - 2.0).abs() < 1e-12);
        let osc = analyse(&[Some(1.0), Some(2.0), Some(1.5)]);
        assert_eq!(osc.behaviour, Behaviour::Oscillating);
        assert_eq!(osc.limit, None);
        // Changes that grow: 0.1 then 0.2.
        let slow = analyse(&[Some(1.0), Some(1.1), Some(1.3)]);
        assert_eq!(slow.behaviour, Behaviour::NotShrinking);
        assert_eq!(slow.limit, None);
        assert_eq!(
            analyse(&[Some(1.0), Some(2.0)]).behaviour,
            Behaviour::TooFewLevels
        );
        assert_eq!(
            analyse(&[Some(1.0), Some(2.0), Some(2.0)]).behaviour,
            Behaviour::Unchanged
        );
        // A level that did not reach the figure ends the usable run.
        assert_eq!(
            analyse(&[Some(1.0), None, Some(2.0)]).behaviour,
            Behaviour::TooFewLevels
        );
    }

    #[test]
    fn levels_double_the_nodes_and_follow_a_fixed_step() {
        let mut case = crate::case::builtin("ground").unwrap();
        case.solver.dt_s = Some(1e-5);
        let levels = refinement_levels(&case, 3, Refine::Both).unwrap();
        let got: Vec<_> = levels
            .iter()
            .map(|l| {
                (
                    l.factor,
                    l.variant.case.lines.nodes,
                    l.variant.case.canopy.nodes,
                    l.variant.case.solver.dt_s,
                )
            })
            .collect();
        assert_eq!(
            got,
            vec![
                (1, 30, 20, Some(1e-5)),
                (2, 60, 40, Some(5e-6)),
                (4, 120, 80, Some(2.5e-6))
            ]
        );
        assert!((levels[2].spacing_ft - 20.0 / 120.0).abs() < 1e-12);
        for bad in [0, MAX_LEVELS + 1] {
            let e = refinement_levels(&case, bad, Refine::Both)
                .unwrap_err()
                .to_string();
            assert!(e.contains("--levels") && e.contains("1 to 6"), "{e}");
        }
    }

    /// (factor, line nodes, canopy nodes, step) of each level.
    fn shape(levels: &[Level]) -> Vec<(u32, u32, u32, f64)> {
        levels
            .iter()
            .map(|l| {
                let c = &l.variant.case;
                (l.factor, c.lines.nodes, c.canopy.nodes, l.dt_s)
            })
            .collect()
    }

    #[test]
    fn time_halves_the_step_at_fixed_nodes_and_space_fixes_the_finest_step() {
        let case = crate::case::builtin("f111").unwrap();
        let dt0 = Model::new(&case).unwrap().dt_s;
        let both = refinement_levels(&case, 3, Refine::Both).unwrap();
        let time = refinement_levels(&case, 3, Refine::Time).unwrap();
        let space = refinement_levels(&case, 3, Refine::Space).unwrap();
        let finest = both[2].dt_s;
        assert!((both[1].dt_s / dt0 - 0.5).abs() < 1e-12 && (finest / dt0 - 0.25).abs() < 1e-12);
        assert_eq!(
            shape(&time),
            vec![
                (1, 30, 20, dt0),
                (2, 30, 20, dt0 / 2.0),
                (4, 30, 20, dt0 / 4.0)
            ]
        );
        // The same node counts as `both`, all at its finest step.
        let nodes = |l: &[Level]| shape(l).iter().map(|s| (s.1, s.2)).collect::<Vec<_>>();
        assert_eq!(nodes(&space), nodes(&both));
        assert!(space.iter().all(|l| l.dt_s == finest));
        assert_eq!(
            [time[2].cost, space[0].cost, both[2].cost],
            [4, 4, 16],
            "node factor times step factor"
        );
    }

    #[test]
    fn an_unknown_refinement_lists_the_allowed_ones() {
        assert_eq!(Refine::parse("time"), Ok(Refine::Time));
        let e = Refine::parse("nodes").unwrap_err();
        assert!(
            e.contains("`nodes`") && e.contains("space, time, both"),
            "{e}"
        );
    }
}
