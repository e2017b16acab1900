//! Time integration of the model and the recorded run.

pub mod flat;
pub mod inspect;
pub mod loads;
pub mod measures;
pub mod run;
pub mod simulation;
pub mod state;
pub mod terms;
pub mod timeline;

pub use loads::{LoadSet, Loads, Margin, Peak, UNLOADED_FRACTION};
pub use measures::{Measures, Shape};
pub use run::{run, End, Outcome, Run, Summary};
pub use simulation::{Deployment, Simulation};
pub use state::State;
pub use timeline::{Event, EventKind, Sample, Timeline};
