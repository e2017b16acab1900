//! The terms of the chain's force, declared once: what each is, when it applies to a model,
//! and which of the step's paths can compute it. The step takes the most specialised path
//! that every term applying to its case can take ([`path_of`]); nothing else decides it, so
//! a term added here with only [`Path::Plain`] sends every case it applies to down the
//! plain path, and the tests hold every term to its example (CONTRIBUTING.md, "Adding a
//! force term").

use crate::case::{Integrator, NodeLoad};
use crate::model::Model;

/// A way the step computes the chain's forces and steps its nodes. Each path computes
/// what the one before it does, in fewer passes; all give the same bits where they apply
/// (`sim/simulation/tests.rs`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Path {
    /// Every term on its own, node by node: `Simulation::accelerations` with each term's
    /// own function (`sim/simulation/forces.rs`), then the integrator (`integrate.rs`,
    /// `implicit.rs`). Every term has it.
    Plain,
    /// Each node's two tensions and its own strip summed and divided in one loop
    /// (`Simulation::chain_forces`), then the integrator.
    Fused,
    /// The fused forces and the explicit node update of nodes 1..k-1 in lanes of the
    /// build's vector (`sim/simulation/interior.rs`); where the build has none, the step
    /// takes [`Path::Fused`].
    Packed,
}

/// Every path, plainest first.
pub const PATHS: [Path; 3] = [Path::Plain, Path::Fused, Path::Packed];

/// One term of the chain's force (or of the step's treatment of it).
#[derive(Debug, Clone, Copy)]
pub struct Term {
    /// What it is, as the docs name it.
    pub name: &'static str,
    /// Where it is defined.
    pub source: &'static str,
    /// When it applies, in words (the case fields that turn it on).
    pub when: &'static str,
    /// Whether it applies to a model.
    pub applies: fn(&Model) -> bool,
    /// The paths that can compute it: always [`Path::Plain`], and where a path is listed,
    /// every plainer one too.
    pub paths: &'static [Path],
    /// Overrides of `f111` under which it applies, for the test that holds each term.
    pub example: &'static [(&'static str, &'static str)],
}

const ALL: &[Path] = &[Path::Plain, Path::Fused, Path::Packed];
const FUSED: &[Path] = &[Path::Plain, Path::Fused];
const PLAIN: &[Path] = &[Path::Plain];

/// The chain's force terms and the treatments that bear on the paths, in the order of
/// MODEL.md section 3 and the model pages.
pub const TERMS: &[Term] = &[
    Term {
        name: "tension and damping",
        source: "MODEL.md section 3 (Eq. 2-6)",
        when: "always",
        applies: |_| true,
        paths: ALL,
        example: &[],
    },
    Term {
        name: "node strips (crossflow and skin friction, the paper's or the centred node load)",
        source: "MODEL.md section 3 (Eq. 8-14)",
        when: "aero.chain and aero.node_load: paper or centred",
        applies: |m| m.chain_aero && m.node_load != NodeLoad::Segment,
        paths: ALL,
        example: &[("aero.node_load", "paper")],
    },
    Term {
        name: "segment strips (the segment node load)",
        source: "docs/model/options.md (aero.node_load)",
        when: "aero.chain and aero.node_load: segment",
        applies: |m| m.chain_aero && m.node_load == NodeLoad::Segment,
        paths: PLAIN,
        example: &[("aero.node_load", "segment")],
    },
    Term {
        name: "a chain without air",
        source: "docs/model/options.md (aero.chain)",
        when: "aero.chain: false (the fused path always adds each node's strip)",
        applies: |m| !m.chain_aero,
        paths: PLAIN,
        example: &[("aero.chain", "false")],
    },
    Term {
        name: "the crossflow's Reynolds factor",
        source: "MODEL.md section 3 (the drag crisis)",
        when: "aero.reynolds_factor",
        applies: |m| m.crossflow.uses_reynolds(),
        paths: FUSED,
        example: &[("aero.reynolds_factor", "true")],
    },
    Term {
        name: "a crossflow table read one segment at a time",
        source: "crates/linesail-case/src/table.rs (the lookup index)",
        when: "aero.cylinder_cd_vs_mach without a lookup index on a linear axis",
        applies: |m| m.crossflow.mach_lanes().is_none(),
        paths: FUSED,
        example: &[("aero.cylinder_cd_vs_mach", "[(0.0, 1.2)]")],
    },
    Term {
        name: "bending",
        source: "docs/validation/convergence.md (lines.bending_stiffness_lb_ft2)",
        when: "lines.bending_stiffness_lb_ft2 > 0",
        applies: |m| m.bending_ei_lb_ft2 > 0.0,
        paths: PLAIN,
        example: &[("lines.bending_stiffness_lb_ft2", "0.01")],
    },
    Term {
        name: "the hourglass control",
        source: "docs/validation/convergence.md (lines.hourglass_damping)",
        when: "lines.hourglass_damping > 0",
        applies: |m| m.hourglass_damping > 0.0,
        paths: PLAIN,
        example: &[("lines.hourglass_damping", "0.5")],
    },
    Term {
        name: "the zigzag control",
        source: "docs/model/zigzag.md",
        when: "lines.zigzag_damping > 0",
        applies: |m| m.zigzag_damping > 0.0,
        paths: PLAIN,
        example: &[("lines.zigzag_damping", "0.3")],
    },
    Term {
        name: "the implicit tension",
        source: "docs/validation/convergence.md (solver.integrator: implicit_tension)",
        when: "solver.integrator: implicit_tension (the packed update is explicit)",
        applies: |m| m.integrator == Integrator::ImplicitTension,
        paths: FUSED,
        example: &[
            ("solver.integrator", "implicit_tension"),
            ("bag.model", "point"),
        ],
    },
    Term {
        name: "ties",
        source: "MODEL.md section 4",
        when: "ties.strength_lb > 0 (at the paying-out segment only)",
        applies: |m| m.tie_threshold_lb.iter().any(|&t| t > 0.0),
        paths: ALL,
        example: &[],
    },
    Term {
        name: "bag friction",
        source: "MODEL.md section 4",
        when: "lines.bag_friction_lb or canopy.bag_friction_lb > 0 (on the paying-out node)",
        applies: |m| m.line.bag_friction_lb > 0.0 || m.canopy.bag_friction_lb > 0.0,
        paths: ALL,
        example: &[],
    },
    Term {
        name: "the body bag's terms (its mouth, lip, bridle and crossflow load)",
        source: "docs/model/bag.md",
        when: "bag.model: body (at the mouth and the bag only)",
        applies: |m| m.bag_body.is_some(),
        paths: ALL,
        example: &[],
    },
];

/// The path the step takes for `model`: the most specialised that every term applying to
/// it can take, [`Path::Packed`] only in a build with a lane vector (`packed_build`).
pub fn path_of(model: &Model, packed_build: bool) -> Path {
    let takes = |path: Path| {
        TERMS
            .iter()
            .all(|t| !(t.applies)(model) || t.paths.contains(&path))
    };
    if packed_build && takes(Path::Packed) {
        Path::Packed
    } else if takes(Path::Fused) {
        Path::Fused
    } else {
        Path::Plain
    }
}
