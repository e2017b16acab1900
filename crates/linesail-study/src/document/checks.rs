//! The checks a report shows: the resolution check's cases and rows, and the rounding
//! probe's reruns.

use crate::case::Case;
use crate::sim::Summary;
use crate::study::resolution::Row;
use crate::study::rounding;

/// The checks that say how far to trust a run's figures.
#[derive(Debug, Clone, Copy)]
pub struct Checks<'a> {
    /// The resolution check: each figure at twice the nodes and at half the step.
    pub resolution: &'a [Row],
    /// The rounding probe's reruns ([`rounding::probe_cases`], [`rounding::PROBES`] of
    /// them), the run itself not among them.
    pub probe: &'a [Summary],
}

/// The cases a report's checks run: the case at twice the nodes, at half the step, and
/// the rounding probe's reruns, made before anything runs so that a case they cannot
/// refine is refused at once.
#[derive(Debug, Clone)]
pub struct CheckCases {
    /// Twice the nodes (the step following the segments).
    pub nodes: Case,
    /// Half the step (the nodes as given).
    pub step: Case,
    /// The rounding probe's [`rounding::PROBES`] reruns.
    pub probe: Vec<Case>,
}

impl CheckCases {
    /// The check cases of `case`.
    pub fn of(case: &Case) -> Result<Self, crate::CaseError> {
        Ok(CheckCases {
            nodes: crate::study::resolution::nodes_case(case)?,
            step: crate::study::resolution::step_case(case)?,
            probe: rounding::probe_cases(case, rounding::PROBES).map_err(|e| {
                crate::CaseError::Invalid {
                    field: "solver.courant".into(),
                    message: format!("the rounding probe cannot move it: {e}"),
                }
            })?,
        })
    }

    /// Every case in one list: twice the nodes, half the step, then the probe's.
    pub fn all(&self) -> Vec<&Case> {
        [&self.nodes, &self.step]
            .into_iter()
            .chain(&self.probe)
            .collect()
    }
}

/// The resolution rows and the probe's summaries from the summaries of
/// [`CheckCases::all`]'s runs, in its order.
pub fn checks_from(run: &Summary, all: &[Summary]) -> (Vec<Row>, Vec<Summary>) {
    assert!(
        all.len() >= 2,
        "checks_from takes the summaries of CheckCases::all's runs, twice the nodes and half the step first"
    );
    let rows = crate::study::resolution::rows(run, &all[0], &all[1]);
    (rows, all[2..].to_vec())
}
