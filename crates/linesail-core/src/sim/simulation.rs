//! One explicit step of the model (Eq. 1): forces on every deployed node from the
//! start-of-step state, then the integrator, then at most one node out of the bag.

use super::state::State;
use super::terms::{self, Path};
use crate::case::{Case, Integrator, NodeLoad, Payout};
use crate::error::{Body, CaseError, SimError};
use crate::model::tension::Elastic;
use crate::model::{aero, bending, lanes, Model, StripWork, SHORT_SEGMENT_FT};
use glam::DVec2;

mod bag_body;
mod check;
mod forces;
mod implicit;
mod integrate;
mod payout;
// The packed passes, where the build has a lane vector (`simd.rs`; `packed` is named in
// build.rs): AVX2 on x86_64 (where the CPU has it), SIMD128 on wasm32 (the web build
// enables it).
#[cfg(packed)]
mod interior;
#[cfg(packed)]
mod segment_pass;
#[cfg(packed)]
mod simd;

/// The lane vector of the packed passes.
#[cfg(target_arch = "x86_64")]
type Packed = simd::Avx2;
#[cfg(all(target_arch = "wasm32", target_feature = "simd128"))]
type Packed = simd::Wasm128;

/// A node leaving the bag during a step.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Deployment {
    /// The chain node that left (k + 1).
    pub node: usize,
    /// Tension in the segment to the bag that released it, lb.
    pub tension_lb: f64,
    /// Strength of the tie it broke, lb (`None` for an untied node).
    pub tie_lb: Option<f64>,
}

/// The state check's verdict over the bodies the interior pass stepped: all finite and
/// inside the runaway bound, and the largest squared speed relative to the forebody,
/// ft^2/s^2.
#[derive(Debug, Clone, Copy)]
struct Verdict {
    ok: bool,
    fastest: f64,
}

/// A deployment simulation: the model's constants and the evolving state. Advance it with
/// [`Simulation::step`].
#[derive(Debug, Clone)]
pub struct Simulation {
    model: Model,
    state: State,
    /// Last deployed node at the start of the last step.
    last_k: usize,
    /// Per-segment scratch of the last step, indexed 0..=k: unit direction, length,
    /// lengthening rate, tension.
    dir: Vec<DVec2>,
    len: Vec<f64>,
    sdot: Vec<f64>,
    tension: Vec<f64>,
    /// Tension times direction of segments 0..=k, lb: the pull of segment i on node i, and
    /// its opposite on node i + 1.
    pull: Vec<DVec2>,
    /// Accelerations of nodes 0..=k, ft/s^2 (but 1..k-1 where the interior pass steps
    /// them: it keeps none).
    acc: Vec<DVec2>,
    /// The chain's aerodynamic strips 1..=k of the last step: the velocity and direction
    /// each is taken at where the node-load scheme does not take the node's own (ft/s,
    /// unit: the segment scheme's mean velocity, the centred scheme's direction), each
    /// strip's force (lb), and the strip pass's scratch.
    strip_v: Vec<DVec2>,
    strip_t: Vec<DVec2>,
    strip_f: Vec<DVec2>,
    strip_work: StripWork,
    /// Largest squared speed of any body relative to the forebody so far, ft^2/s^2.
    max_rel_speed2: f64,
    /// `bag.model: body`, the last step's: the bag's angular acceleration (rad/s^2), the
    /// pilot's acceleration (ft/s^2) and the bridle's tension (lb).
    bag_alpha: f64,
    pilot_acc: DVec2,
    bridle_tension: f64,
    /// The path the step takes for this case, from its terms ([`terms::path_of`]):
    /// [`Path::Packed`] takes the interior pass (`interior.rs`) where the step is packed.
    path: Path,
    /// The interior pass's scratch.
    #[cfg(packed)]
    interior_work: interior::Work,
}

impl Simulation {
    /// A simulation of `case` at t = 0.
    pub fn new(case: &Case) -> Result<Self, CaseError> {
        Ok(Self::from_model(Model::new(case)?))
    }

    /// A simulation of an already derived model at t = 0.
    pub fn from_model(model: Model) -> Self {
        let n = model.m + 1;
        Self {
            path: terms::path_of(&model, cfg!(packed)),
            #[cfg(packed)]
            interior_work: interior::Work::default(),
            state: State::initial(&model),
            model,
            last_k: 0,
            dir: vec![DVec2::ZERO; n],
            len: vec![0.0; n],
            sdot: vec![0.0; n],
            tension: vec![0.0; n],
            pull: vec![DVec2::ZERO; n],
            acc: vec![DVec2::ZERO; n],
            strip_v: vec![DVec2::ZERO; n],
            strip_t: vec![DVec2::ZERO; n],
            strip_f: vec![DVec2::ZERO; n],
            strip_work: StripWork::default(),
            max_rel_speed2: 0.0,
            bag_alpha: 0.0,
            pilot_acc: DVec2::ZERO,
            bridle_tension: 0.0,
        }
    }

    /// The path the step takes for this case ([`terms::path_of`]).
    pub fn path(&self) -> Path {
        self.path
    }

    /// The model's constants.
    pub fn model(&self) -> &Model {
        &self.model
    }

    /// The current state.
    pub fn state(&self) -> &State {
        &self.state
    }

    /// Tensions of segments 0..=k at the start of the last step, lb (empty before the first
    /// step). Segment 0 is the riser at the forebody.
    pub fn tensions(&self) -> &[f64] {
        if self.state.step == 0 {
            &[]
        } else {
            &self.tension[..=self.last_k]
        }
    }

    /// The largest speed any body has had relative to the forebody so far, ft/s: how far
    /// the run stayed from the runaway bound.
    pub fn max_relative_speed_ft_s(&self) -> f64 {
        self.max_rel_speed2.sqrt()
    }

    /// Whether the run is over: canopy stretch reached, or t_end.
    pub fn is_finished(&self) -> bool {
        self.canopy_stretched() || self.state.step >= self.model.max_steps
    }

    /// Whether the vent node has left the bag.
    pub fn canopy_stretched(&self) -> bool {
        self.state.deployed == self.model.m
    }

    /// Advances one time step of `model.dt_s`. Returns the node that left the bag in it, if
    /// any. Stepping a finished simulation does nothing.
    pub fn step(&mut self) -> Result<Option<Deployment>, SimError> {
        if self.is_finished() {
            return Ok(None);
        }
        self.advance(false)
    }

    /// Advances one time step past canopy stretch, with the whole chain out: the run-on that
    /// fills the snatch-load window after canopy stretch (`loads.snatch_window_s`). Does
    /// nothing before canopy stretch.
    ///
    /// MODEL.md ends the run at canopy stretch and defines nothing after it, so the run-on
    /// is linesail's: the vent (node M) rides with the bag it is tied to, segment M-1 runs
    /// from node M-1 to the bag as it did while it paid out, and nothing rubs (the bag is
    /// empty).
    pub fn step_on(&mut self) -> Result<(), SimError> {
        if !self.canopy_stretched() {
            return Ok(());
        }
        self.advance(true).map(|_| ())
    }

    fn advance(&mut self, run_on: bool) -> Result<Option<Deployment>, SimError> {
        #[cfg(target_arch = "x86_64")]
        if avx2_step() {
            // SAFETY: the CPU has AVX2, checked just above.
            return unsafe { self.advance_avx2(run_on) };
        }
        // The web build has SIMD128 throughout (a browser without it does not load it).
        #[cfg(all(target_arch = "wasm32", target_feature = "simd128"))]
        return self.advance_body(run_on, true);
        #[allow(unreachable_code)]
        self.advance_body(run_on, false)
    }

    /// [`Simulation::advance`] compiled for AVX2: the same operations in the same order
    /// (no contraction into fused multiply-adds), so the same bits, in wider registers.
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2")]
    unsafe fn advance_avx2(&mut self, run_on: bool) -> Result<Option<Deployment>, SimError> {
        self.advance_body(run_on, true)
    }

    /// One step; `packed`: the build's lane vector ([`Packed`]) is there (on x86_64 only
    /// [`Simulation::advance_avx2`] says so), and the segments and, where the case allows
    /// it, the interior nodes take their packed passes (`segment_pass.rs`, `interior.rs`).
    #[inline(always)]
    fn advance_body(&mut self, run_on: bool, packed: bool) -> Result<Option<Deployment>, SimError> {
        let continuous = self.model.payout == Payout::Continuous;
        if run_on && self.releases_bag() {
            self.release_bag();
        }
        if run_on && continuous {
            self.vent_joins_bag();
        }
        // Continuous payout pays out and releases before the step's forces; the discrete
        // release comes after them, from the start-of-step tension.
        let released = if continuous && !run_on {
            self.pay_out()
        } else {
            None
        };
        let k = if run_on {
            self.model.m - 1
        } else {
            self.state.deployed
        };
        self.last_k = k;
        self.segments(k, packed);
        // Nodes 1..k-1 in the interior pass after the rest is stepped (they read nothing
        // the rest writes but the forebody's new velocity, for the state check).
        let interior = packed && self.path == Path::Packed && k >= 2;
        let bag_acc = self.accelerations(k, !run_on, interior);
        if self.model.integrator == Integrator::ImplicitTension {
            self.integrate_implicit(k, bag_acc);
        } else {
            self.integrate(k, bag_acc, interior);
        }
        let verdict = if interior {
            self.interior_nodes(k)
        } else {
            None
        };
        let out = if run_on {
            let m = self.model.m;
            let (p, v) = self.state.mouth(&self.model);
            let st = &mut self.state;
            st.pos[m] = p;
            st.vel[m] = v;
            None
        } else if continuous {
            released
        } else {
            self.deploy(k)
        };
        let st = &mut self.state;
        st.step += 1;
        st.t_s = st.step as f64 * self.model.dt_s;
        self.check_state(verdict)?;
        Ok(out)
    }

    /// Steps nodes 1..k-1 in the interior pass (`interior.rs`) and checks them; `None`
    /// where this build has no such pass.
    #[inline(always)]
    fn interior_nodes(&mut self, k: usize) -> Option<Verdict> {
        #[cfg(packed)]
        {
            let model = &self.model;
            let st = &mut self.state;
            let table = model.crossflow.mach_lanes()?;
            let pass = |class| {
                let strip = model.strip_constants(class);
                interior::Pass {
                    centred: model.node_load == NodeLoad::Centred,
                    freestream: model.crossflow.reads_freestream(),
                    a_ft_s: model.air.a_ft_s,
                    table,
                    scale: model.crossflow.scale(),
                    factors: lanes::ForceFactors {
                        normal: strip.normal_force,
                        friction: strip.skin_friction,
                        normal_factor: strip.whole.normal_factor,
                        half_rho: strip.half_rho,
                        count: strip.count,
                        area_ft2: strip.whole.area_ft2,
                        c_a: model.c_a,
                    },
                    model,
                    strip,
                    g: model.gravity,
                    dt: model.dt_s,
                    symplectic: model.integrator == Integrator::Symplectic,
                    v0: st.vel[0],
                    bound2: model.runaway_speed_ft_s * model.runaway_speed_ft_s,
                }
            };
            let (line, canopy) = (pass(&model.line), pass(&model.canopy));
            let mut nodes = interior::Nodes {
                dir: &self.dir[..=k],
                pull: &self.pull[..=k],
                mass: &st.node_mass_slug[..=k],
                pos: &mut st.pos[..=k],
                vel: &mut st.vel[..=k],
            };
            let split = model.n_lines.clamp(1, k);
            let mut verdict = Verdict {
                ok: true,
                fastest: 0.0,
            };
            // SAFETY: `interior` is only asked for by the packed step.
            unsafe {
                let work = &mut self.interior_work;
                let (l, c) = (&line.factors, &canopy.factors);
                if l.normal == c.normal && l.friction == c.friction {
                    let classes = [&line, &canopy];
                    interior::pass::<Packed>(classes, &mut nodes, work, split, 1, k, &mut verdict);
                } else {
                    let (lines, canopies) = ([&line, &line], [&canopy, &canopy]);
                    interior::pass::<Packed>(
                        lines,
                        &mut nodes,
                        work,
                        split,
                        1,
                        split,
                        &mut verdict,
                    );
                    interior::pass::<Packed>(
                        canopies,
                        &mut nodes,
                        work,
                        split,
                        split,
                        k,
                        &mut verdict,
                    );
                }
            }
            Some(verdict)
        }
        #[cfg(not(packed))]
        {
            let _ = k;
            None
        }
    }
}

/// Whether steps run the AVX2 copy of [`Simulation::advance`]: where the CPU has AVX2,
/// unless `LINESAIL_PLAIN_STEP` is set (for the test that shows both copies give the same
/// bits: `LINESAIL_PLAIN_STEP=1 cargo test --test core bits::`). Read once per process.
#[cfg(target_arch = "x86_64")]
fn avx2_step() -> bool {
    static AVX2: std::sync::OnceLock<bool> = std::sync::OnceLock::new();
    *AVX2.get_or_init(|| {
        std::is_x86_feature_detected!("avx2") && std::env::var_os("LINESAIL_PLAIN_STEP").is_none()
    })
}

#[cfg(test)]
mod tests;
