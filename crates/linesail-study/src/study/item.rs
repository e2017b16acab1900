//! What one run of a study keeps: every summary figure, and whether the lines sailed. The
//! unit a sharded study writes and a merge reassembles.

use super::FIGURES;
use crate::sim::Summary;
use serde::{Deserialize, Serialize};

/// The result of one work item of a study (one cell of a map, one Monte Carlo sample, one
/// value of a sweep).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Item {
    /// The lines sailed (the overshoot passed the threshold, MODEL.md section 7).
    pub line_sail: bool,
    /// The overshoot that counts as line sail, ft.
    pub threshold_ft: f64,
    /// Every figure of [`FIGURES`], in that order (`None`: not reached, or not finite).
    pub figures: Vec<Option<f64>>,
    /// Why the run failed; its figures are then all `None`.
    pub error: Option<String>,
}

impl Item {
    /// The item of a finished run.
    pub fn from_summary(s: &Summary) -> Item {
        Item {
            line_sail: s.line_sail,
            threshold_ft: s.line_sail_threshold_ft,
            figures: FIGURES
                .iter()
                .map(|f| (f.get)(s).filter(|v| v.is_finite()))
                .collect(),
            error: None,
        }
    }

    /// The item of a run that failed, or of a case that could not be built.
    pub fn failed(message: impl Into<String>) -> Item {
        Item {
            line_sail: false,
            threshold_ft: 0.0,
            figures: vec![None; FIGURES.len()],
            error: Some(message.into()),
        }
    }

    /// The item of `case`, run to its end.
    pub fn run(case: &crate::Case) -> Item {
        match crate::run(case) {
            Ok(out) => Item::from_summary(&out.summary),
            Err(e) => Item::failed(e.to_string()),
        }
    }

    /// The figure with `key`.
    pub fn figure(&self, key: &str) -> Option<f64> {
        let i = FIGURES.iter().position(|f| f.key == key)?;
        self.figures[i]
    }

    /// Overshoot past the threshold, ft: > 0 where the lines sailed; the line-sail boundary
    /// is its zero contour. A run that never put two line nodes out counts as no overshoot.
    pub fn sail_excess_ft(&self) -> Option<f64> {
        if self.error.is_some() {
            return None;
        }
        Some(self.figure("max_overshoot_ft").unwrap_or(0.0) - self.threshold_ft)
    }
}
