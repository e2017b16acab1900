//! The library's two error kinds: a case that cannot be run (the case layer's
//! [`CaseError`], re-exported), and a run that broke down ([`SimError`], the simulation's
//! own).

pub use linesail_case::error::*;
use std::fmt;

/// Which body of the model an error is about.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Body {
    /// Node 0.
    Forebody,
    /// Chain node j (1..=M).
    Node(usize),
    /// The bag with its pilot parachute.
    Bag,
    /// The pilot parachute on its bridle (`bag.model: body`).
    Pilot,
    /// A point of the bag's rim, its mouth or its back (`bag.model: body`): the bag
    /// turning.
    BagRim,
}

impl fmt::Display for Body {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Body::Forebody => write!(f, "the forebody (node 0)"),
            Body::Node(j) => write!(f, "node {j}"),
            Body::Bag => write!(f, "the bag"),
            Body::Pilot => write!(f, "the pilot parachute"),
            Body::BagRim => write!(f, "the bag's rim (the bag turning)"),
        }
    }
}

/// A run that broke down.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SimError {
    /// The state became NaN or infinite: the step is too large for this case, or the
    /// inputs drive the model out of its range.
    #[error("the state of {body} became non-finite at t = {time_s:.6} s (time step {dt_s:.3e} s); try a smaller solver.courant or solver.dt_s")]
    NonFinite {
        /// Time at the end of the failing step, s.
        time_s: f64,
        /// The first body found non-finite.
        body: Body,
        /// The time step, s.
        dt_s: f64,
    },
    /// A body outran every speed the model's forces can give it, without any value turning
    /// non-finite (the runaway guard of MODEL.md section 6).
    #[error("runaway: {body} moved at {speed_ft_s:.0} ft/s relative to the forebody at t = {time_s:.6} s (time step {dt_s:.3e} s), past the bound of {bound_ft_s:.0} ft/s that no force of the model can reach; the results would be nonsense. Lower lines.bending_stiffness_lb_ft2, solver.courant or solver.dt_s")]
    Runaway {
        /// Time at the end of the failing step, s.
        time_s: f64,
        /// The first body found too fast.
        body: Body,
        /// Its speed relative to the forebody, ft/s.
        speed_ft_s: f64,
        /// The bound it passed, ft/s.
        bound_ft_s: f64,
        /// The time step, s.
        dt_s: f64,
    },
}

/// Either kind, for callers that do both.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum Error {
    /// The case could not be run.
    #[error(transparent)]
    Case(#[from] CaseError),
    /// The run broke down.
    #[error(transparent)]
    Sim(#[from] SimError),
}
