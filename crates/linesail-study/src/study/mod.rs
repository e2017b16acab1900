//! Studies made of several runs: refinement (does a figure move with node count and time
//! step?), parameter sweeps, two-input maps and Monte Carlo dispersions, each splittable
//! into shards. They only build the cases and read the summaries; who runs
//! them, and on how many threads, is the caller's business.

mod convergence;
mod fit;
mod grid;
mod item;
pub mod map;
pub mod montecarlo;
pub mod payout;
pub mod resolution;
pub mod rounding;
pub mod shard;
pub mod size;
pub mod spread;
pub mod stats;

pub use convergence::{
    analyse, refined, refined_step, refinement_levels, Analysis, Behaviour, Level, LevelStudy,
    Refine, MAX_LEVELS, REFINEMENT_RATIO,
};
pub use fit::{fit, parse_range, parse_target, FitResult, FitSpec, Target};
pub use grid::{decimals_for, Axis, MAX_AXIS};
pub use item::Item;

use crate::case::{with_overrides, Case};
use crate::error::CaseError;
use crate::sim::Summary;

/// A summary figure that studies compare.
#[derive(Debug, Clone, Copy)]
pub struct Figure {
    /// Key, as in the JSON summary.
    pub key: &'static str,
    /// The words of `linesail run`'s summary for it, which the studies' tables use too.
    pub label: &'static str,
    /// Unit for display.
    pub unit: &'static str,
    /// Reads the figure from a summary.
    pub get: fn(&Summary) -> Option<f64>,
}

impl Figure {
    /// The figure with this key.
    pub fn by_key(key: &str) -> Option<Figure> {
        FIGURES.iter().copied().find(|f| f.key == key)
    }

    /// Every key, for error messages.
    pub fn keys() -> Vec<&'static str> {
        FIGURES.iter().map(|f| f.key).collect()
    }
}

/// The figures a refinement study, a sweep and a fit report.
pub const FIGURES: [Figure; 18] = [
    Figure {
        key: "line_stretch_s",
        label: "line stretch",
        unit: "s",
        get: |s| s.line_stretch_s,
    },
    Figure {
        key: "lines_taut_s",
        label: "lines taut (canopy out)",
        unit: "s",
        get: |s| s.lines_taut_s,
    },
    Figure {
        key: "canopy_stretch_s",
        label: "canopy stretch",
        unit: "s",
        get: |s| s.canopy_stretch_s,
    },
    Figure {
        key: "canopy_phase_s",
        label: "canopy phase",
        unit: "s",
        get: |s| s.canopy_phase_s,
    },
    Figure {
        key: "peak_riser_tension_lb",
        label: "peak riser tension",
        unit: "lb",
        get: |s| Some(s.peak_riser_tension_lb),
    },
    Figure {
        key: "max_bow",
        label: "max bow (before l.s.)",
        unit: "s_L",
        get: |s| s.max_bow,
    },
    Figure {
        key: "max_overshoot_ft",
        label: "max overshoot",
        unit: "ft",
        get: |s| s.max_overshoot_ft,
    },
    Figure {
        key: "bag_speed_at_line_stretch_ft_s",
        label: "bag speed at line stretch",
        unit: "ft/s",
        get: |s| s.bag_speed_at_line_stretch_ft_s,
    },
    Figure {
        key: "bag_speed_at_canopy_stretch_ft_s",
        label: "bag speed at canopy stretch",
        unit: "ft/s",
        get: |s| s.bag_speed_at_canopy_stretch_ft_s,
    },
    Figure {
        key: "tortuosity_at_line_stretch",
        label: "tortuosity at line stretch",
        unit: "-",
        get: |s| s.shape_at_line_stretch.map(|x| x.tortuosity),
    },
    Figure {
        key: "zigzag_rms_deg_at_line_stretch",
        label: "zigzag rms at line stretch",
        unit: "deg",
        get: |s| s.shape_at_line_stretch.map(|x| x.zigzag_rms_deg),
    },
    Figure {
        key: "line_stretch_snatch_lb",
        label: "raw: snatch at l.s.",
        unit: "lb",
        get: |s| s.loads.raw.line_stretch_snatch.map(|p| p.lb),
    },
    Figure {
        key: "canopy_stretch_snatch_lb",
        label: "raw: snatch at c.s.",
        unit: "lb",
        get: |s| s.loads.raw.canopy_stretch_snatch.map(|p| p.lb),
    },
    Figure {
        key: "smallest_margin",
        label: "raw: smallest margin",
        unit: "-",
        get: |s| s.loads.raw.smallest_margin.map(|m| m.margin),
    },
    Figure {
        key: "filtered_peak_riser_tension_lb",
        label: "filtered: peak riser",
        unit: "lb",
        get: |s| s.loads.filtered.as_ref().map(|f| f.peak_riser.lb),
    },
    Figure {
        key: "filtered_line_stretch_snatch_lb",
        label: "filtered: snatch at l.s.",
        unit: "lb",
        get: |s| {
            s.loads
                .filtered
                .as_ref()
                .and_then(|f| f.line_stretch_snatch.map(|p| p.lb))
        },
    },
    Figure {
        key: "filtered_canopy_stretch_snatch_lb",
        label: "filtered: snatch at c.s.",
        unit: "lb",
        get: |s| {
            s.loads
                .filtered
                .as_ref()
                .and_then(|f| f.canopy_stretch_snatch.map(|p| p.lb))
        },
    },
    Figure {
        key: "filtered_smallest_margin",
        label: "filtered: smallest margin",
        unit: "-",
        get: |s| {
            s.loads
                .filtered
                .as_ref()
                .and_then(|f| f.smallest_margin.map(|m| m.margin))
        },
    },
];

/// A case of a study with its label.
#[derive(Debug, Clone)]
pub struct Variant {
    /// What was changed, for display.
    pub label: String,
    /// The case to run.
    pub case: Case,
}

/// Most runs one sweep makes.
pub const MAX_SWEEP: usize = 10_000;

/// The values of a sweep `START:STOP:COUNT` (COUNT >= 2 evenly spaced values, ends included)
/// or a comma list `A,B,C`.
pub fn sweep_values(spec: &str) -> Result<Vec<String>, String> {
    let parts: Vec<&str> = spec.split(':').collect();
    match parts.as_slice() {
        [single] => Ok(single.split(',').map(|s| s.trim().to_string()).collect()),
        [a, b, n] => {
            let a: f64 = a.trim().parse().map_err(|_| format!("bad start `{a}`"))?;
            let b: f64 = b.trim().parse().map_err(|_| format!("bad stop `{b}`"))?;
            let n: usize = n.trim().parse().map_err(|_| format!("bad count `{n}`"))?;
            if !(2..=MAX_SWEEP).contains(&n) || !a.is_finite() || !b.is_finite() {
                return Err(format!(
                    "START:STOP:COUNT needs finite ends and COUNT from 2 to {MAX_SWEEP}"
                ));
            }
            Ok((0..n)
                .map(|i| {
                    let v = a + (b - a) * i as f64 / (n - 1) as f64;
                    // Twelve significant digits hide the binary noise of the spacing.
                    let v: f64 = format!("{v:.11e}").parse().expect("a formatted float");
                    format!("{v}")
                })
                .collect())
        }
        _ => Err(format!(
            "`{spec}` is neither START:STOP:COUNT nor a comma-separated list"
        )),
    }
}

/// The sweep's cases: `case` with `path` set to each value.
pub fn sweep_variants(
    case: &Case,
    path: &str,
    values: &[String],
) -> Result<Vec<Variant>, CaseError> {
    values
        .iter()
        .map(|v| {
            Ok(Variant {
                label: format!("{path}={v}"),
                case: with_overrides(case, [(path, v.as_str())])?,
            })
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sweep_specs() {
        assert_eq!(sweep_values("1:2:3").unwrap(), vec!["1", "1.5", "2"]);
        assert_eq!(sweep_values("0,10, 20").unwrap(), vec!["0", "10", "20"]);
        assert!(sweep_values("1:2:1").is_err());
        assert!(sweep_values("1:2:1000000000").is_err());
        assert!(sweep_values("a:2:3").is_err());
        assert!(sweep_values("1:2").is_err());
    }
}
