//! The resolution check of one run, as the app shows it and `linesail run --check` prints
//! it: the same case at twice the nodes (the step following the segments, so both errors
//! shrink) and at half the step (the nodes as given, so only the time error does), and
//! each figure's change under each. The Courant rule ties the step to the segment length,
//! so the node check alone cannot tell time error from space error; the two side by side
//! can (docs/validation/convergence.md, "The app's resolution check").

use super::rounding::FLAG_CHANGE;
use super::{refined, refined_step, FIGURES};
use crate::case::Case;
use crate::error::CaseError;
use crate::sim::Summary;

/// Refinement factor of the checks: twice the nodes, half the step.
pub const FACTOR: u32 = 2;

/// The node check's case: twice the nodes, the step following the segments.
pub fn nodes_case(case: &Case) -> Result<Case, CaseError> {
    refined(case, FACTOR)
}

/// The step check's case: half the step, the nodes as given.
pub fn step_case(case: &Case) -> Result<Case, CaseError> {
    refined_step(case, FACTOR)
}

/// How a figure moved from a run to its check.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Change {
    /// Neither reached it.
    Absent,
    /// One reached it and the other did not: as bad as a check gets.
    NotReached,
    /// (refined - run) / |run|.
    Relative(f64),
    /// refined - run, where the run's value is 0.
    Absolute(f64),
}

impl Change {
    /// The change from `value` to `refined`.
    pub fn of(value: Option<f64>, refined: Option<f64>) -> Change {
        match (value, refined) {
            (Some(a), Some(b)) if a != 0.0 => Change::Relative((b - a) / a.abs()),
            (Some(a), Some(b)) => Change::Absolute(b - a),
            (None, None) => Change::Absent,
            _ => Change::NotReached,
        }
    }

    /// Whether it is flagged: a relative change past [`FLAG_CHANGE`], any change from 0, a
    /// figure reached at one resolution only.
    pub fn flagged(self) -> bool {
        match self {
            Change::Absent => false,
            Change::NotReached => true,
            Change::Relative(r) => r.abs() > FLAG_CHANGE,
            Change::Absolute(d) => d != 0.0,
        }
    }

    /// Its text for tables ("+1.2 %", "-991 %", "+0.300", "not reached", "-"), and whether
    /// it is flagged.
    pub fn text(self) -> (String, bool) {
        let text = match self {
            Change::Absent => "-".into(),
            Change::NotReached => "not reached".into(),
            // Three significant digits are what a change says: a tenth of a percent
            // below 100 %, whole percents above.
            Change::Relative(r) if (r * 100.0).abs() >= 99.95 => format!("{:+.0} %", r * 100.0),
            Change::Relative(r) => format!("{:+.1} %", r * 100.0),
            Change::Absolute(d) => format!("{d:+.3}"),
        };
        (text, self.flagged())
    }

    /// The relative change, where there is one (for JSON).
    pub fn relative(self) -> Option<f64> {
        match self {
            Change::Relative(r) => Some(r),
            _ => None,
        }
    }
}

/// One figure of a checked run.
#[derive(Debug, Clone, serde::Serialize)]
pub struct Row {
    /// The figure's key, as in the JSON summary.
    pub figure: &'static str,
    /// Its unit.
    pub unit: &'static str,
    /// The run's value.
    pub value: Option<f64>,
    /// The value at twice the nodes.
    pub nodes: Option<f64>,
    /// The value at half the step.
    pub step: Option<f64>,
    /// Relative change at twice the nodes (absent where the run's value is 0 or one of
    /// them lacks the figure).
    pub nodes_change: Option<f64>,
    /// Relative change at half the step.
    pub step_change: Option<f64>,
    /// Whether either change is flagged ([`Change::flagged`]).
    pub flagged: bool,
}

/// Every study figure of `run` beside its checks `nodes` (twice the nodes) and `step`
/// (half the step).
pub fn rows(run: &Summary, nodes: &Summary, step: &Summary) -> Vec<Row> {
    FIGURES
        .iter()
        .map(|f| {
            let (v, n, s) = ((f.get)(run), (f.get)(nodes), (f.get)(step));
            let (cn, cs) = (Change::of(v, n), Change::of(v, s));
            Row {
                figure: f.key,
                unit: f.unit,
                value: v,
                nodes: n,
                step: s,
                nodes_change: cn.relative(),
                step_change: cs.relative(),
                flagged: cn.flagged() || cs.flagged(),
            }
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_change_text_gives_the_change_and_flags_past_five_percent() {
        assert_eq!(
            Change::of(Some(0.175), Some(0.175 * 0.988)).text(),
            ("-1.2 %".into(), false)
        );
        assert_eq!(
            Change::of(Some(2.0), Some(2.2)).text(),
            ("+10.0 %".into(), true)
        );
        assert_eq!(
            Change::of(Some(0.1), None).text(),
            ("not reached".into(), true)
        );
        assert_eq!(Change::of(None, None).text(), ("-".into(), false));
        assert_eq!(
            Change::of(Some(0.0), Some(0.3)).text(),
            ("+0.300".into(), true)
        );
    }

    #[test]
    fn the_checks_refine_the_nodes_and_the_step_apart() {
        let case = crate::case::builtin("ground").unwrap();
        let (n, s) = (nodes_case(&case).unwrap(), step_case(&case).unwrap());
        assert_eq!((n.lines.nodes, n.canopy.nodes), (60, 40));
        assert_eq!((s.lines.nodes, s.canopy.nodes), (30, 20));
        let dt = |c: &Case| crate::model::Model::new(c).unwrap().dt_s;
        assert!((dt(&n) / dt(&case) - 0.5).abs() < 1e-12);
        assert!((dt(&s) / dt(&case) - 0.5).abs() < 1e-12);
    }
}
