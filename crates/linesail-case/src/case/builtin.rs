//! The paper's cases, built into the binary so that `linesail run f111` works anywhere.

use super::{from_ron, Case};
use crate::error::CaseError;

/// A case file shipped with linesail.
#[derive(Debug, Clone, Copy)]
pub struct BuiltinCase {
    /// Short name used on the command line.
    pub name: &'static str,
    /// One line saying what it is.
    pub title: &'static str,
    /// The RON text of `cases/<name>.ron`.
    pub ron: &'static str,
}

/// Every built-in case; the first is the default.
pub const BUILTIN: [BuiltinCase; 6] = [
    BuiltinCase {
        name: "f111",
        title:
            "F-111 release, Mach 1.28, 20 deg, resolved model: severe line sail (paper Fig. 1, 11)",
        ron: include_str!("../../../../cases/f111.ron"),
    },
    BuiltinCase {
        name: "f111_paper",
        title:
            "F-111 release, the paper's model at its 30 + 20 nodes, pilot fitted (paper Fig. 1, 11)",
        ron: include_str!("../../../../cases/f111_paper.ron"),
    },
    BuiltinCase {
        name: "f111_pilot_x4",
        title: "F-111 release with the pilot drag area x4, resolved model (paper Fig. 12)",
        ron: include_str!("../../../../cases/f111_pilot_x4.ron"),
    },
    BuiltinCase {
        name: "f111_pilot_x4_paper",
        title: "F-111 release with the pilot drag area x4, the paper's model (paper Fig. 12)",
        ron: include_str!("../../../../cases/f111_pilot_x4_paper.ron"),
    },
    BuiltinCase {
        name: "mach124",
        title: "Horizontal deployment, Mach 1.24, flow along the deployment (paper Fig. 9, 10)",
        ron: include_str!("../../../../cases/mach124.ron"),
    },
    BuiltinCase {
        name: "ground",
        title: "Ground ejection test, fixed forebody, no aerodynamics (paper Fig. 7, 8)",
        ron: include_str!("../../../../cases/ground.ron"),
    },
];

/// Names of the built-in cases.
pub fn builtin_names() -> Vec<String> {
    BUILTIN.iter().map(|b| b.name.to_string()).collect()
}

/// A built-in case by name.
pub fn builtin(name: &str) -> Result<Case, CaseError> {
    let b = BUILTIN
        .iter()
        .find(|b| b.name == name)
        .ok_or_else(|| CaseError::UnknownCase {
            name: name.to_string(),
            known: builtin_names(),
        })?;
    from_ron(b.ron, &format!("cases/{}.ron", b.name))
}
