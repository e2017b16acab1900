//! One explicit step of the model (Eq. 1): forces on every deployed node from the
//! start-of-step state, then the integrator, then at most one node out of the bag.

use super::state::State;
use crate::case::{Case, Integrator, NodeLoad, Payout};
use crate::error::{Body, CaseError, SimError};
use crate::model::tension::Elastic;
use crate::model::{aero, bending, lanes, Model, StripWork, SHORT_SEGMENT_FT};
use glam::DVec2;

mod bag_body;
mod implicit;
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
    /// Whether the case takes the interior pass (`interior.rs`) where the step is packed:
    /// the fused path's options, and a crossflow table with a lanes view.
    interior_pass: bool,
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
        let interior_pass = cfg!(packed)
            && fused_forces(&model)
            && matches!(model.integrator, Integrator::Euler | Integrator::Symplectic)
            && !model.crossflow.uses_reynolds()
            && model.crossflow.mach_lanes().is_some();
        Self {
            interior_pass,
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
        let interior = packed && self.interior_pass && k >= 2;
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

    /// Direction, length, rate and tension of segments 0..=k; segment k runs to the bag.
    /// The loops run over each class's range, so that no segment looks up its class;
    /// with `packed` (only the packed step says so), a lane vector of segments at a time.
    #[inline(always)]
    fn segments(&mut self, k: usize, packed: bool) {
        let st = &self.state;
        let model = &self.model;
        let (pos, vel) = (&st.pos[..=k], &st.vel[..=k]);
        let dir = &mut self.dir[..=k];
        let len = &mut self.len[..=k];
        let sdot = &mut self.sdot[..=k];
        let tension = &mut self.tension[..=k];
        let pull = &mut self.pull[..=k];
        let split = model.n_lines.min(k);
        let ranges = [
            (0..split, &model.line.elastic),
            (split..k, &model.canopy.elastic),
        ];
        // Segments 0..k first as if each had a direction: no segment waits on the one
        // before it, so the loop runs several segments at once.
        let mut short = false;
        #[cfg(packed)]
        if packed {
            let mut s = segment_pass::Segments {
                pos,
                vel,
                dir: &mut *dir,
                len: &mut *len,
                sdot: &mut *sdot,
                tension: &mut *tension,
                pull: &mut *pull,
            };
            let classes = [&model.line.elastic, &model.canopy.elastic];
            // SAFETY: `packed` is only set by the packed step.
            short = unsafe { segment_pass::pass::<Packed>(&mut s, classes, split, 0, k) };
        }
        if !packed {
            for (range, el) in ranges.clone() {
                for i in range {
                    let d = pos[i + 1] - pos[i];
                    let s = d.length();
                    short |= s <= SHORT_SEGMENT_FT || s.is_nan();
                    let t = d / s;
                    let rate = (vel[i + 1] - vel[i]).dot(t);
                    let tn = el.tension(s, rate);
                    dir[i] = t;
                    len[i] = s;
                    sdot[i] = rate;
                    tension[i] = tn;
                    pull[i] = tn * t;
                }
            }
        }
        // A segment too short to have a direction takes the one before it (the first, the
        // deployment direction). Rare inside the chain (the segment to the bag is the
        // short one after a release), so the pass above is redone in order when it happens.
        let mut prev = if !short && k > 0 {
            dir[k - 1]
        } else {
            model.deploy_dir
        };
        let mut put = |i: usize, (t, s, rate, tn): (DVec2, f64, f64, f64)| {
            dir[i] = t;
            len[i] = s;
            sdot[i] = rate;
            tension[i] = tn;
            pull[i] = tn * t;
            t
        };
        if short {
            for (range, el) in ranges {
                for i in range {
                    prev = put(i, segment(pos[i], vel[i], pos[i + 1], vel[i + 1], prev, el));
                }
            }
        }
        let el = &model.constants(k).elastic;
        let (mouth, mouth_v) = st.mouth(model);
        let (t, s, rate, tn) = segment(pos[k], vel[k], mouth, mouth_v, prev, el);
        // Under the continuous payout a segment still paying out has free line behind it
        // at the mouth: it carries no tension until its paid-out length is whole, however
        // far the mouth has moved since it was measured (docs/model/payout.md).
        // (In the run-on segment M-1 runs to the bag whole: the vent is out.)
        let paying_out = model.payout == Payout::Continuous
            && k == st.deployed
            && k < model.m
            && st.paid_ft < el.s0_ft;
        put(k, (t, s, rate, if paying_out { 0.0 } else { tn }));
    }

    /// Adds the chain's aerodynamic load on nodes 1..=k to the forces in `self.acc`, lumped
    /// by the case's scheme (MODEL.md section 3). Segment 0 carries none. Segment i's strip
    /// is whole for i < k; the paying-out segment (i = k) exposes only the part that is out
    /// of the bag.
    #[inline(always)]
    fn add_chain_aero(&mut self, k: usize) {
        if k == 0 {
            return;
        }
        self.chain_strip_forces(k);
        let f = &self.strip_f[..=k];
        let acc = &mut self.acc[..=k];
        match self.model.node_load {
            NodeLoad::Paper | NodeLoad::Centred => {
                for i in 1..=k {
                    acc[i] += f[i];
                }
            }
            NodeLoad::Segment => {
                // Half of strip j on node j, the other half on node j + 1, node j's own half
                // added after the half from strip j - 1 (the order of a loop over strips,
                // without its chain from one strip to the next). The paying-out segment's
                // whole load on node k (the bag has its own).
                let half = |j: usize| 0.5 * f[j];
                if k >= 2 {
                    acc[1] += half(1);
                    // Indexed: the iterator form runs 10 % slower (callgrind).
                    #[allow(clippy::needless_range_loop)]
                    for j in 2..k {
                        acc[j] = (acc[j] + half(j - 1)) + half(j);
                    }
                    acc[k] += half(k - 1);
                }
                acc[k] += f[k];
            }
        }
    }

    /// The force of each strip 1..=k (k >= 1) into `self.strip_f`, at the velocity and
    /// direction the node-load scheme takes it at.
    #[inline(always)]
    fn chain_strip_forces(&mut self, k: usize) {
        let model = &self.model;
        let vel = &self.state.vel[..=k];
        let dir = &self.dir[..=k];
        // Each strip's velocity and direction, indexed by node (1..=k): the node's own, or
        // worked out into `strip_v` and `strip_t`.
        let (sv, st) = (&mut self.strip_v[..=k], &mut self.strip_t[..=k]);
        let (sv, st): (&[DVec2], &[DVec2]) = match model.node_load {
            NodeLoad::Paper => (vel, dir),
            NodeLoad::Centred => {
                lanes::in_lanes!(k, |i, W| lanes::centred::<W>(&dir[i..], &mut st[i + 1..]));
                (vel, st)
            }
            NodeLoad::Segment => {
                // Segment j's strip at its mean velocity, the paying-out one (j = k) at
                // node k's.
                for j in 1..k {
                    sv[j] = 0.5 * (vel[j] + vel[j + 1]);
                }
                sv[k] = vel[k];
                (sv, dir)
            }
        };
        // Segment i's strip is whole for i < k; segment k pays out.
        let line = model.strip_constants(&model.line);
        let canopy = model.strip_constants(&model.canopy);
        let split = model.n_lines.clamp(1, k);
        let (last_class, last) = if k < model.n_lines {
            (&model.line, line)
        } else {
            (&model.canopy, canopy)
        };
        let last_part = last.part(self.len[k].min(last_class.elastic.s0_ft));
        let f = &mut self.strip_f[..=k];
        for (range, strip, part) in [
            (1..split, &line, line.whole),
            (split..k, &canopy, canopy.whole),
            (k..k + 1, &last, last_part),
        ] {
            model.strip_forces(
                strip,
                part,
                &sv[range.clone()],
                &st[range.clone()],
                &mut self.strip_work,
                &mut f[range],
            );
        }
    }

    /// The force of strip k (k >= 1) alone, the paying-out one, as
    /// [`Simulation::chain_strip_forces`] gives it (the paper's or the centred node load).
    #[inline(always)]
    fn last_strip_force(&self, k: usize) -> DVec2 {
        let model = &self.model;
        let t = if model.node_load == NodeLoad::Centred {
            let mut t = [DVec2::ZERO];
            lanes::centred::<1>(&self.dir[k - 1..=k], &mut t);
            t[0]
        } else {
            self.dir[k]
        };
        let class = model.constants(k);
        let strip = model.strip_constants(class);
        let part = strip.part(self.len[k].min(class.elastic.s0_ft));
        model.strip_force_of(&strip, part, self.state.vel[k], t)
    }

    /// Adds the line bundle's bending forces (MoorDyn's joint form, MODEL.md section 3) to
    /// the forces in `self.acc[0..=k]`: at every joint i between two line segments that are
    /// both out of the bag, a moment EI kappa that opens the angle, as three forces with no
    /// net force or torque.
    fn add_bending(&mut self, k: usize) {
        let ei = self.model.bending_ei_lb_ft2;
        // Joint i joins segments i-1 and i; segment i is out of the bag while i < k, and a
        // line segment while i < n_L.
        let last = k.min(self.model.n_lines).saturating_sub(1);
        for i in 1..=last {
            if self.len[i - 1] <= SHORT_SEGMENT_FT || self.len[i] <= SHORT_SEGMENT_FT {
                continue;
            }
            if let Some([before, joint, after]) = bending::joint_forces(
                self.dir[i - 1],
                self.len[i - 1],
                self.dir[i],
                self.len[i],
                ei,
            ) {
                self.acc[i - 1] += before;
                self.acc[i] += joint;
                self.acc[i + 1] += after;
            }
        }
    }

    /// Adds the hourglass damping of the lines' zigzag to the forces in `self.acc`: across
    /// each line segment j (1..k-1, both ends deployed chain nodes), c_j n (n . (v_(j+1) -
    /// v_j)) on node j and its opposite on node j+1, n the segment's normal, with c_j =
    /// zeta sqrt(T_j lambda): the critical damping of the zigzag at the segment's tension
    /// (its transverse stiffness is 4 T_j / s0 on a node of mass lambda s0). Slack segments
    /// carry none; segment 0 (to the forebody) and the paying-out segment carry none.
    fn add_hourglass(&mut self, k: usize) {
        let zeta = self.model.hourglass_damping;
        let lambda = self.model.line.lambda_slug_ft;
        // Segment j is a line segment while j < n_L and out of the bag while j < k.
        for j in 1..k.min(self.model.n_lines) {
            let tension = self.tension[j];
            if tension <= 0.0 {
                continue;
            }
            let c = zeta * (tension * lambda).sqrt();
            let n = self.dir[j].perp();
            let f = c * n.dot(self.state.vel[j + 1] - self.state.vel[j]) * n;
            self.acc[j] += f;
            self.acc[j + 1] -= f;
        }
    }

    /// Adds the zigzag control to the forces in `self.acc`: at each deployed line node i
    /// (2..=min(k, n_L) - 1: both neighbours are deployed line nodes), d = v_i - (v_(i-1) +
    /// v_(i+1)) / 2 normal to the centred tangent x_(i+1) - x_(i-1); -c d on node i and
    /// c d / 2 on each neighbour, with c = zeta sqrt(T lambda) at the mean tension T of the
    /// node's two segments, so the odd-even mode is damped at zeta of its critical rate and
    /// momentum is kept (docs/model/zigzag.md). Where both segments are slack it adds none.
    // An option's path, kept out of the step's inlined copies (the web module is held to a
    // size: docs/guide/web.md).
    #[inline(never)]
    fn add_zigzag_damping(&mut self, k: usize) {
        let zeta = self.model.zigzag_damping;
        let lambda = self.model.line.lambda_slug_ft;
        let last = k.min(self.model.n_lines);
        let pos = &self.state.pos;
        let vel = &self.state.vel;
        for i in 2..last {
            let tension = 0.5 * (self.tension[i - 1].max(0.0) + self.tension[i].max(0.0));
            if tension <= 0.0 {
                continue;
            }
            let tangent = pos[i + 1] - pos[i - 1];
            let len = tangent.length();
            if len <= 0.0 {
                continue;
            }
            let n = tangent.perp() / len;
            let d = n.dot(vel[i] - 0.5 * (vel[i - 1] + vel[i + 1]));
            let f = zeta * (tension * lambda).sqrt() * d * n;
            self.acc[i] -= f;
            self.acc[i - 1] += 0.5 * f;
            self.acc[i + 1] += 0.5 * f;
        }
    }

    /// Accelerations of nodes 0..=k into `self.acc`; returns the bag's.
    /// With `interior`, nodes 1..k-1 are left to the interior pass.
    #[inline(always)]
    fn accelerations(&mut self, k: usize, paying_out: bool, interior: bool) -> DVec2 {
        let model = &self.model;
        let g = model.gravity;
        let rho = model.air.rho_slug_ft3;

        // Forces first, in `self.acc`: the forebody's riser tension and drag, each node's
        // two tensions, the chain's aerodynamics, bending and hourglass damping.
        self.acc[0] = self.pull[0] + aero::drag(rho, self.state.vel[0], model.forebody_cds_ft2);
        // Where each node's force is its two tensions and its own strip, nodes 1..k-1 get
        // their acceleration in one pass (the same sums and division as the passes below).
        let fused = k >= 1 && fused_forces(model);
        if fused {
            if interior {
                self.strip_f[k] = self.last_strip_force(k);
            } else {
                self.chain_strip_forces(k);
            }
            let pull = &self.pull[..=k];
            let f = &self.strip_f[..=k];
            let masses = &self.state.node_mass_slug[..=k];
            let acc = &mut self.acc[..=k];
            if !interior {
                for i in 1..k {
                    acc[i] = ((pull[i] - pull[i - 1]) + f[i]) / masses[i] + g;
                }
            }
            acc[k] = (pull[k] - pull[k - 1]) + f[k];
        } else {
            let pull = &self.pull[..=k];
            let acc = &mut self.acc[..=k];
            for i in 1..=k {
                acc[i] = pull[i] - pull[i - 1];
            }
            if model.chain_aero {
                self.add_chain_aero(k);
            }
            if self.model.bending_ei_lb_ft2 > 0.0 {
                self.add_bending(k);
            }
            if self.model.hourglass_damping > 0.0 {
                self.add_hourglass(k);
            }
            if self.model.zigzag_damping > 0.0 {
                self.add_zigzag_damping(k);
            }
        }
        let model = &self.model;

        // Bag: tension of the paying-out segment, pilot drag, gravity. A body bag's pilot
        // pulls through its bridle (`bag_body.rs`); a released bag's place is the vent's.
        let st = &self.state;
        let body = model.bag_body.as_ref().filter(|_| !st.bag_released);
        let mut fb = -self.pull[k];
        if body.is_none() && !st.bag_released {
            if model.pilot_cds.is_some() {
                let mach = st.bag_vel.length() / model.air.a_ft_s;
                let cds = if model.pilot_fill_time_s > 0.0 {
                    model.pilot_cds_at(mach, st.t_s)
                } else {
                    model.pilot_cds_ft2(mach)
                };
                fb += aero::drag(rho, st.bag_vel, cds);
            }
            if model.bag_cds_ft2 > 0.0 {
                fb += aero::drag(rho, st.bag_vel, model.bag_cds_ft2);
            }
        }

        // Bag friction on the paying-out node, and its reaction on the bag; a body bag's
        // lip multiplies it by the capstan ratio of the leaving segment.
        if paying_out && self.sdot[k] > 0.0 {
            let mut f = model.constants(k).bag_friction_lb;
            if let Some(b) = body {
                f *= b.capstan(self.dir[k].dot(st.bag_axis));
            }
            let ff = f * self.dir[k];
            self.acc[k] += ff;
            fb -= ff;
        }

        let masses = &st.node_mass_slug[..=k];
        let acc = &mut self.acc[..=k];
        for i in if fused { k..=k } else { 1..=k } {
            acc[i] = acc[i] / masses[i] + g;
        }
        self.acc[0] = if model.forebody_fixed {
            DVec2::ZERO
        } else {
            self.acc[0] / (model.forebody_mass_slug + st.node_mass_slug[0]) + g
        };
        if body.is_some() {
            return self.body_forces(fb);
        }
        let mut bag_acc = fb / st.bag_mass_slug + g;

        // Extraction stroke: the bag slides on the forebody axis; the perpendicular force
        // that keeps it there acts back on the forebody.
        if self.in_stroke() {
            let d = model.deploy_dir;
            let rel = bag_acc - self.acc[0];
            let perp = rel - rel.dot(d) * d;
            bag_acc -= perp;
            if !model.forebody_fixed {
                self.acc[0] +=
                    perp * (st.bag_mass_slug / (model.forebody_mass_slug + st.node_mass_slug[0]));
            }
        }
        bag_acc
    }

    fn in_stroke(&self) -> bool {
        let st = &self.state;
        self.model.extraction_stroke_ft > 0.0
            && (st.bag_pos - st.pos[0]).dot(self.model.deploy_dir) < self.model.extraction_stroke_ft
    }

    /// With `interior`, nodes 1..k-1 are left to the interior pass.
    #[inline(always)]
    fn integrate(&mut self, k: usize, bag_acc: DVec2, interior: bool) {
        let dt = self.model.dt_s;
        let stroke = self.in_stroke();
        let st = &mut self.state;
        let first = usize::from(self.model.forebody_fixed);
        if interior {
            let symplectic = self.model.integrator != Integrator::Euler;
            for i in [0, k] {
                if i < first {
                    continue;
                }
                let (pos, vel, acc) = (&mut st.pos[i], &mut st.vel[i], self.acc[i]);
                if symplectic {
                    *vel += dt * acc;
                    *pos += dt * *vel;
                } else {
                    *pos += dt * *vel;
                    *vel += dt * acc;
                }
            }
            if symplectic {
                st.bag_vel += dt * bag_acc;
                st.bag_pos += dt * st.bag_vel;
            } else {
                st.bag_pos += dt * st.bag_vel;
                st.bag_vel += dt * bag_acc;
            }
            if stroke {
                self.keep_bag_on_axis();
            }
            self.integrate_body();
            return;
        }
        match self.model.integrator {
            Integrator::Euler => {
                let (pos, vel, acc) = (&mut st.pos[..=k], &mut st.vel[..=k], &self.acc[..=k]);
                for i in first..=k {
                    pos[i] += dt * vel[i];
                    vel[i] += dt * acc[i];
                }
                st.bag_pos += dt * st.bag_vel;
                st.bag_vel += dt * bag_acc;
            }
            Integrator::Symplectic | Integrator::ImplicitTension => {
                let (pos, vel, acc) = (&mut st.pos[..=k], &mut st.vel[..=k], &self.acc[..=k]);
                for i in first..=k {
                    vel[i] += dt * acc[i];
                    pos[i] += dt * vel[i];
                }
                st.bag_vel += dt * bag_acc;
                st.bag_pos += dt * st.bag_vel;
            }
        }
        if stroke {
            self.keep_bag_on_axis();
        }
        self.integrate_body();
    }

    /// Inside the extraction stroke: the bag's position and velocity relative to the
    /// forebody, projected onto the deployment axis.
    fn keep_bag_on_axis(&mut self) {
        let d = self.model.deploy_dir;
        let st = &mut self.state;
        let rp = st.bag_pos - st.pos[0];
        let rv = st.bag_vel - st.vel[0];
        st.bag_pos = st.pos[0] + rp.dot(d) * d;
        st.bag_vel = st.vel[0] + rv.dot(d) * d;
    }

    /// Releases node k+1 when the tension of segment k exceeds its tie (or zero): it
    /// appears at the bag with the bag's velocity, and its mass leaves the bag. The paper's
    /// release (`discrete`) reads the start-of-step tension, which the step has already
    /// applied to the bag: the release comes a step late, and the segment's jerk pulls the
    /// bag back for that step. `crossing` reads the tension the end-of-step state gives, so
    /// the node leaves in the step its segment came taut and the bag feels no untied
    /// segment (docs/model/payout.md).
    fn deploy(&mut self, k: usize) -> Option<Deployment> {
        let m = self.model.m;
        if k >= m {
            return None;
        }
        let next = k + 1;
        let threshold = self.model.tie_threshold_lb[next];
        let t = if self.model.payout == Payout::Crossing {
            let st = &self.state;
            let d_vec = st.bag_pos - st.pos[k];
            let d = d_vec.length();
            let sdot = if d > 0.0 {
                (st.bag_vel - st.vel[k]).dot(d_vec / d)
            } else {
                0.0
            };
            self.model.constants(k).elastic.tension(d, sdot)
        } else {
            self.tension[k]
        };
        if t <= threshold {
            return None;
        }
        let st = &mut self.state;
        st.pos[next] = st.bag_pos;
        st.vel[next] = st.bag_vel;
        st.bag_mass_slug -= self.model.node_mass_slug[next];
        st.deployed = next;
        Some(Deployment {
            node: next,
            tension_lb: t,
            tie_lb: (threshold > 0.0).then_some(threshold),
        })
    }

    /// Continuous payout, at the start of a step: the paying-out segment k's rest length
    /// follows the bag out to full length at zero strain, its new material merged into node
    /// k; at full length, node k+1 is released once the tension that would hold it beats
    /// its tie, at zero strain along the segment with node k's velocity and its share of the
    /// segment's mass. The release is judged on the state the step's forces then see: the
    /// mouth where the merge has moved a body bag's centre (docs/model/bag.md, "The step, in order").
    fn pay_out(&mut self) -> Option<Deployment> {
        let m = self.model.m;
        let k = self.state.deployed;
        if k >= m {
            return None;
        }
        let class = *self.model.constants(k);
        let (s0, lambda) = (class.elastic.s0_ft, class.lambda_slug_ft);
        let (mouth, _) = self.state.mouth(&self.model);
        let d = (mouth - self.state.pos[k]).length();
        let paid = self.state.paid_ft.max(d.min(s0));
        if paid > self.state.paid_ft {
            self.merge_from_bag(k, lambda * (paid - self.state.paid_ft));
            self.state.paid_ft = paid;
        }
        if paid < s0 {
            return None;
        }
        // A point bag's mouth is where it was; a body bag's moved back with the material.
        let (mouth, mouth_v) = self.state.mouth(&self.model);
        let d_vec = mouth - self.state.pos[k];
        let d = d_vec.length();
        if d <= s0 {
            return None;
        }
        let t = d_vec / d;
        let sdot = (mouth_v - self.state.vel[k]).dot(t);
        let hold = class.elastic.tension(d, sdot);
        let mut tie = self.model.tie_threshold_lb[k + 1];
        if let Some(b) = self.model.bag_body.filter(|_| tie > 0.0) {
            // A tie inside holds the line outside by the capstan ratio of the lip.
            tie *= b.capstan(t.dot(self.state.bag_axis));
        }
        if hold <= tie {
            return None;
        }
        let next = k + 1;
        let share = self.model.release_share_slug[k];
        let st = &mut self.state;
        st.pos[next] = st.pos[k] + s0 * t;
        st.vel[next] = st.vel[k];
        st.node_mass_slug[k] -= share;
        st.node_mass_slug[next] = share;
        st.deployed = next;
        st.paid_ft = 0.0;
        if next < m {
            // What lies beyond full length is already out of segment k+1.
            let c = *self.model.constants(next);
            let extra = (d - s0).min(c.elastic.s0_ft);
            self.merge_from_bag(next, c.lambda_slug_ft * extra);
            self.state.paid_ft = extra;
        }
        Some(Deployment {
            node: next,
            tension_lb: hold,
            tie_lb: (tie > 0.0).then_some(tie),
        })
    }

    /// Moves `dm` of packed material out of the bag into body `j` (0: the forebody), an
    /// inelastic merge at the velocity the material leaves with (the bag centre's, or with
    /// `bag.exit_velocity: mouth` the mouth's): mass and momentum kept exactly
    /// (docs/model/bag.md, "The step, in order").
    fn merge_from_bag(&mut self, j: usize, dm: f64) {
        let exit_v = match &self.model.bag_body {
            Some(b) if b.exit_at_mouth => self.state.mouth(&self.model).1,
            _ => self.state.bag_vel,
        };
        let st = &mut self.state;
        let own = if j == 0 {
            self.model.forebody_mass_slug
        } else {
            0.0
        };
        let mass = own + st.node_mass_slug[j];
        if !(j == 0 && self.model.forebody_fixed) {
            st.vel[j] = (mass * st.vel[j] + dm * exit_v) / (mass + dm);
        }
        st.node_mass_slug[j] += dm;
        if let Some(b) = &self.model.bag_body {
            // The material leaves at the mouth, so the centre of what stays moves back by
            // dm / (M - dm) times the half length.
            let half = 0.5 * b.length_ft(st.bag_mass_slug);
            let shift = dm * half / (st.bag_mass_slug - dm);
            st.bag_pos += shift * st.bag_axis;
            if b.exit_at_mouth {
                // What stays turns on as a rigid body: its new centre moves at the rigid
                // velocity there, which keeps the momentum the material took at the mouth.
                st.bag_vel += (shift * st.bag_rate_rad_s) * st.bag_axis.perp();
            }
        }
        st.bag_mass_slug -= dm;
    }

    /// Continuous payout, in the run-on: the vent, tied to the bag, joins it (mass and
    /// momentum kept).
    fn vent_joins_bag(&mut self) {
        let m = self.model.m;
        let st = &mut self.state;
        let dm = st.node_mass_slug[m];
        if dm > 0.0 {
            st.bag_vel = (st.bag_mass_slug * st.bag_vel + dm * st.vel[m]) / (st.bag_mass_slug + dm);
            if self.model.bag_body.is_some() {
                // The vent joins at the mouth.
                let (mouth, _) = st.mouth(&self.model);
                st.bag_pos = (st.bag_mass_slug * st.bag_pos + dm * mouth) / (st.bag_mass_slug + dm);
            }
            st.bag_mass_slug += dm;
            st.node_mass_slug[m] = 0.0;
            let (p, v) = st.mouth(&self.model);
            st.pos[m] = p;
            st.vel[m] = v;
        }
    }

    /// The state is finite and no body outruns the runaway bound relative to the forebody.
    /// `interior`: the verdict of the interior pass over nodes 1..k-1, which are then not
    /// checked again unless the state fails.
    #[inline(always)]
    fn check_state(&mut self, interior: Option<Verdict>) -> Result<(), SimError> {
        let st = &self.state;
        let model = &self.model;
        let bad = |body| {
            Err(SimError::NonFinite {
                time_s: st.t_s,
                body,
                dt_s: model.dt_s,
            })
        };
        let bound2 = model.runaway_speed_ft_s * model.runaway_speed_ft_s;
        let runaway = |body, rel: DVec2| {
            Err(SimError::Runaway {
                time_s: st.t_s,
                body,
                speed_ft_s: rel.length(),
                bound_ft_s: model.runaway_speed_ft_s,
                dt_s: model.dt_s,
            })
        };
        let v0 = st.vel[0];
        if !(st.bag_pos.is_finite() && st.bag_vel.is_finite()) {
            return bad(Body::Bag);
        }
        let mut fastest = (st.bag_vel - v0).length_squared();
        if !fastest.is_finite() {
            return bad(Body::Bag);
        }
        match self.check_body(bound2) {
            Ok(f) => fastest = fastest.max(f),
            Err((body, None)) => return bad(body),
            Err((body, Some(rel))) => return runaway(body, rel),
        }
        // Every body at once first, without a branch per body. Only a state that fails
        // goes through the bodies one by one, to name the first bad one.
        // Four bodies at a time (each lane keeps its own verdict and fastest speed; the
        // largest of them is the same in any order), then the rest.
        let (pos, vel) = (&st.pos[..=st.deployed], &st.vel[..=st.deployed]);
        let body = |p: DVec2, v: DVec2| {
            let rel2 = (v - v0).length_squared();
            let ok = p.x.is_finite()
                & p.y.is_finite()
                & v.x.is_finite()
                & v.y.is_finite()
                & (rel2 <= bound2);
            (ok, rel2)
        };
        let faster = |rel2: f64, fast: f64| if rel2 > fast { rel2 } else { fast };
        if let Some(v) = interior {
            // The forebody, node k and any node released this step.
            let mut all_ok = v.ok;
            let mut fast = faster(v.fastest, fastest);
            for j in std::iter::once(0).chain(self.last_k..=st.deployed) {
                let (ok, rel2) = body(pos[j], vel[j]);
                all_ok &= ok;
                fast = faster(rel2, fast);
            }
            if all_ok && fast <= bound2 {
                self.max_rel_speed2 = self.max_rel_speed2.max(fast);
                return Ok(());
            }
        } else {
            let mut lane_ok = [true; lanes::LANES];
            let mut lane_fast = [fastest; lanes::LANES];
            let (pos4, vel4) = (
                pos.chunks_exact(lanes::LANES),
                vel.chunks_exact(lanes::LANES),
            );
            let (pos_rest, vel_rest) = (pos4.remainder(), vel4.remainder());
            for (p, v) in pos4.zip(vel4) {
                for l in 0..lanes::LANES {
                    let (ok, rel2) = body(p[l], v[l]);
                    lane_ok[l] &= ok;
                    lane_fast[l] = faster(rel2, lane_fast[l]);
                }
            }
            let mut all_ok = lane_ok.iter().all(|&ok| ok);
            let mut fast = lane_fast.iter().fold(fastest, |f, &r| faster(r, f));
            for (p, v) in pos_rest.iter().zip(vel_rest) {
                let (ok, rel2) = body(*p, *v);
                all_ok &= ok;
                fast = faster(rel2, fast);
            }
            if all_ok && fast <= bound2 {
                self.max_rel_speed2 = self.max_rel_speed2.max(fast);
                return Ok(());
            }
        }
        for j in 0..=st.deployed {
            let body = if j == 0 {
                Body::Forebody
            } else {
                Body::Node(j)
            };
            if !(st.pos[j].is_finite() && st.vel[j].is_finite()) {
                return bad(body);
            }
            let rel2 = (st.vel[j] - v0).length_squared();
            if !rel2.is_finite() {
                return bad(body); // a speed too large to represent
            }
            if rel2 > bound2 {
                return runaway(body, st.vel[j] - v0);
            }
            fastest = fastest.max(rel2);
        }
        if fastest > bound2 {
            return runaway(Body::Bag, st.bag_vel - v0);
        }
        self.max_rel_speed2 = self.max_rel_speed2.max(fastest);
        Ok(())
    }
}

/// Whether each node's force is its two tensions and its own strip (the paper's or the
/// centred node load, chain aerodynamics, no bending, no hourglass damping): the fused
/// path of [`Simulation::accelerations`], and the interior pass's first condition.
fn fused_forces(model: &Model) -> bool {
    model.chain_aero
        && model.node_load != NodeLoad::Segment
        && model.bending_ei_lb_ft2 <= 0.0
        && model.hourglass_damping <= 0.0
        && model.zigzag_damping <= 0.0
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

/// Segment from body 0 (at `p0`, moving at `v0`) to body 1: unit direction (`prev` when
/// it is too short to have one), length (ft), lengthening rate (ft/s) and tension (lb).
#[inline(always)]
fn segment(
    p0: DVec2,
    v0: DVec2,
    p1: DVec2,
    v1: DVec2,
    prev: DVec2,
    el: &Elastic,
) -> (DVec2, f64, f64, f64) {
    let d = p1 - p0;
    let s = d.length();
    let t = if s > SHORT_SEGMENT_FT { d / s } else { prev };
    let sdot = (v1 - v0).dot(t);
    (t, s, sdot, el.tension(s, sdot))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The F-111 case with hourglass damping, nodes 1..=6 out on a straight line along -x,
    /// every segment stretched 1 %, with the given velocities, and the segment scratch
    /// (directions, lengths, tensions) filled in.
    fn straight_chain(velocity: impl Fn(usize) -> DVec2) -> Simulation {
        let mut c = crate::case::builtin("f111").unwrap();
        // MODEL.md's point bag, which sits where it is put (a body's mouth is half its
        // length ahead of its centre).
        c.bag.model = crate::case::BagModel::Point;
        c.lines.hourglass_damping = 0.5;
        chain_of(&c, 6, velocity)
    }

    /// Case `c` with nodes 1..=k out on a straight line along -x, every segment stretched
    /// 1 %, with the given velocities, and the segment scratch filled in.
    fn chain_of(c: &crate::case::Case, k: usize, velocity: impl Fn(usize) -> DVec2) -> Simulation {
        let mut sim = Simulation::new(c).unwrap();
        let s0 = sim.model.line_segment_ft();
        for j in 0..=k {
            sim.state.pos[j] = DVec2::new(-(j as f64) * 1.01 * s0, 0.0);
            sim.state.vel[j] = velocity(j);
        }
        sim.state.bag_pos = DVec2::new(-(k as f64 + 0.5) * s0, 0.0);
        sim.state.deployed = k;
        sim.segments(k, false);
        sim.acc.iter_mut().for_each(|a| *a = DVec2::ZERO);
        sim
    }

    #[test]
    fn a_segment_too_short_to_have_a_direction_takes_the_one_before_it() {
        // Node 3 on node 2 (segment 2 of zero length), and node 1 on the forebody
        // (segment 0): the pass that runs all segments at once is redone in order.
        let mut sim = straight_chain(|_| DVec2::ZERO);
        sim.state.pos[3] = sim.state.pos[2];
        sim.state.pos[1] = sim.state.pos[0];
        sim.segments(6, false);
        assert_eq!(sim.dir[0], sim.model.deploy_dir);
        assert_eq!(sim.dir[2], sim.dir[1]);
        assert_eq!(
            (sim.len[2], sim.tension[2], sim.pull[2]),
            (0.0, 0.0, DVec2::ZERO)
        );
        for i in [1, 3, 4, 5] {
            assert_eq!(sim.dir[i], DVec2::new(-1.0, 0.0), "segment {i}");
            assert!(sim.tension[i] > 0.0);
            assert_eq!(sim.pull[i], sim.tension[i] * sim.dir[i]);
        }
        // Segment 6 runs to the bag, half a segment beyond node 6: slack, along -x.
        assert_eq!(sim.dir[6], DVec2::new(-1.0, 0.0));
        assert_eq!(sim.tension[6], 0.0);
    }

    /// The F-111 case with `options`, stepped until 40 chain nodes are out, then bent
    /// into the cases the interior pass treats apart, in its lanes and in the nodes it
    /// takes one by one (with four lanes 37 to 39, or 29, the last line node, and 38 and
    /// 39 where the classes' switches differ; with two lanes 39): nodes 7 and 29 at rest, 20 and 38 in a crossflow past the Mach table's end (Mach 4.2), 25 across
    /// the flow slower than its first point; and with `fold`, node 12 doubled back onto
    /// node 10 (segments 10 and 11 cancel at node 11, whose centred strip takes segment
    /// 11's direction).
    #[cfg(packed)]
    fn bent_chain(options: &[(&str, &str)], fold: bool) -> Simulation {
        let case = crate::case::with_overrides(
            &crate::case::builtin("f111").unwrap(),
            options.iter().copied(),
        )
        .unwrap();
        let mut sim = Simulation::new(&case).unwrap();
        while sim.state.deployed < 40 {
            sim.step().unwrap();
        }
        let st = &mut sim.state;
        st.vel[7] = DVec2::ZERO;
        st.vel[29] = DVec2::ZERO;
        st.vel[20] = st.vel[0] + DVec2::new(0.0, 4500.0);
        st.vel[38] = st.vel[0] + DVec2::new(0.0, 4500.0);
        st.vel[25] = st.vel[0] + DVec2::new(0.0, 1.0);
        if fold {
            st.pos[12] = st.pos[10];
        }
        sim
    }

    /// One step of `sim` by the packed step (with the interior pass) and by the plain one:
    /// each one's result and state, written exactly.
    #[cfg(packed)]
    fn both_ways(sim: &Simulation) -> [String; 2] {
        let (mut a, mut b) = (sim.clone(), sim.clone());
        // SAFETY: on x86_64 only called where the CPU has AVX2.
        #[cfg(target_arch = "x86_64")]
        let fast = unsafe { a.advance_avx2(false) };
        #[cfg(target_arch = "wasm32")]
        let fast = a.advance_body(false, true);
        let plain = b.advance_body(false, false);
        [
            format!("{fast:?} {:?} {}", a.state, a.max_rel_speed2),
            format!("{plain:?} {:?} {}", b.state, b.max_rel_speed2),
        ]
    }

    #[test]
    #[cfg(packed)]
    fn the_interior_pass_steps_every_node_as_the_plain_step_does_bit_for_bit() {
        #[cfg(target_arch = "x86_64")]
        if !std::is_x86_feature_detected!("avx2") {
            eprintln!("no AVX2 on this CPU: the interior pass never runs here");
            return;
        }
        for options in [
            vec![],
            vec![("aero.node_load", "paper")],
            vec![("solver.integrator", "euler")],
            vec![("aero.crossflow_mach", "freestream")],
            vec![("bag.model", "point")],
            vec![("canopy.skin_friction", "false")],
            // A crossflow table whose index takes three steps from a slice's start.
            vec![(
                "aero.cylinder_cd_vs_mach",
                "[(0.0, 1.2), (0.3, 1.25), (0.31, 1.3), (0.311, 1.32), (1.0, 2.1), (4.0, 1.3)]",
            )],
        ] {
            let sim = bent_chain(&options, false);
            assert!(sim.interior_pass, "{options:?} takes the interior pass");
            let steps = sim.model.crossflow.mach_lanes().unwrap().steps;
            let uneven = options
                .iter()
                .any(|(field, _)| field.contains("cd_vs_mach"));
            assert_eq!(steps, if uneven { 3 } else { 1 }, "{options:?}");
            let [fast, plain] = both_ways(&sim);
            assert_eq!(fast, plain, "{options:?}");
            assert!(fast.starts_with("Ok("), "{options:?}: {fast}");
            // Folded, the stretched segment 12 sends node 12 past the runaway bound.
            let [fast, plain] = both_ways(&bent_chain(&options, true));
            assert_eq!(fast, plain, "{options:?}, folded");
            assert!(fast.contains("Node(12)"), "{fast}");
            // A state that fails: the same error, naming the same body, either way.
            // Node 15 on node 14: segment 14 has no direction, and the segment pass is
            // redone in order.
            let mut short = sim.clone();
            short.state.pos[15] = short.state.pos[14];
            let [fast, plain] = both_ways(&short);
            assert_eq!(fast, plain, "{options:?}, a segment of no length");
            for node in [9, 39] {
                let mut nan = sim.clone();
                nan.state.vel[node].x = f64::NAN;
                let [fast, plain] = both_ways(&nan);
                assert_eq!(fast, plain, "{options:?}");
                let named = format!("Node({node})");
                assert!(
                    fast.contains("NonFinite") && fast.contains(&named),
                    "{fast}"
                );
            }
            let mut runaway = sim.clone();
            runaway.state.vel[30] = DVec2::new(3.0 * sim.model.runaway_speed_ft_s, 0.0);
            let [fast, plain] = both_ways(&runaway);
            assert_eq!(fast, plain, "{options:?}");
            assert!(
                fast.contains("Runaway") && fast.contains("Node(30)"),
                "{fast}"
            );
        }
        // Options the pass leaves to the plain step.
        for options in [
            vec![("aero.node_load", "segment")],
            vec![("aero.reynolds_factor", "true")],
            vec![
                ("bag.model", "point"),
                ("solver.integrator", "implicit_tension"),
            ],
        ] {
            assert!(!bent_chain(&options, false).interior_pass, "{options:?}");
        }
    }

    #[test]
    fn the_state_check_names_the_first_bad_body_and_keeps_the_fastest_speed() {
        let bad_body = |sim: &mut Simulation| match sim.check_state(None) {
            Err(SimError::NonFinite { body, .. }) => ("non-finite", body),
            Err(SimError::Runaway { body, .. }) => ("runaway", body),
            Ok(()) => ("ok", Body::Bag),
        };
        let mut sim = straight_chain(|j| DVec2::new(0.0, j as f64));
        sim.state.bag_vel = DVec2::ZERO;
        assert_eq!(bad_body(&mut sim).0, "ok");
        // The fastest body relative to the forebody is node 6, at 6 ft/s.
        assert_eq!(sim.max_relative_speed_ft_s(), 6.0);
        let bound = sim.model.runaway_speed_ft_s;
        let mut nan = sim.clone();
        nan.state.vel[4].x = f64::NAN;
        nan.state.pos[5].y = f64::INFINITY;
        assert_eq!(bad_body(&mut nan), ("non-finite", Body::Node(4)));
        let mut fast = sim.clone();
        fast.state.vel[2] = DVec2::new(2.0 * bound, 0.0);
        fast.state.vel[5] = DVec2::new(3.0 * bound, 0.0);
        assert_eq!(bad_body(&mut fast), ("runaway", Body::Node(2)));
        let mut bag = sim.clone();
        bag.state.bag_vel = DVec2::new(0.0, 1.5 * bound);
        assert_eq!(bad_body(&mut bag), ("runaway", Body::Bag));
        assert_eq!(bag.max_relative_speed_ft_s(), 6.0);
    }

    #[test]
    fn hourglass_damping_opposes_the_zigzag_ignores_a_smooth_motion_and_keeps_momentum() {
        let a = 3.0;
        let mut zig = straight_chain(|j| DVec2::new(0.0, if j % 2 == 0 { a } else { -a }));
        zig.add_hourglass(6);
        // c = 0.5 sqrt(T lambda), T the same on every segment: 1 % of EAN = 48 x 4000 / 0.05.
        let lambda = 48.0 * 0.0064 / crate::units::G0_FT_S2;
        let tension = zig.tension[1];
        assert!((tension - 0.01 * 48.0 * 4000.0 / 0.05).abs() < 1e-6 * tension);
        assert!(zig.tension[1..6]
            .iter()
            .all(|t| (t - tension).abs() < 1e-9 * tension));
        let c = 0.5 * (tension * lambda).sqrt();
        // Pairs on segments 1..=5: nodes 2..=5 are interior, each pulled against its own
        // zigzag velocity by 4 c_h a; nodes 1 and 6 by 2 c_h a; the forebody and the bag by
        // nothing.
        for j in 2..=5 {
            let want = -4.0 * c * zig.state.vel[j];
            assert!(
                (zig.acc[j] - want).length() < 1e-9 * want.length(),
                "node {j}"
            );
        }
        for j in [1, 6] {
            let want = -2.0 * c * zig.state.vel[j];
            assert!(
                (zig.acc[j] - want).length() < 1e-9 * want.length(),
                "node {j}"
            );
        }
        assert_eq!(zig.acc[0], DVec2::ZERO);
        let net: DVec2 = zig.acc[..=6].iter().copied().sum();
        assert!(net.length() < 1e-9 * c * a, "net force {net}");
        // A motion linear along the chain (a shear, or the chain swinging) has no second
        // difference: no force on the interior nodes.
        let mut smooth = straight_chain(|j| DVec2::new(-2.0 * j as f64, 5.0 + 1.5 * j as f64));
        smooth.add_hourglass(6);
        for j in 2..=5 {
            assert!(
                smooth.acc[j].length() < 1e-9 * c,
                "node {j}: {}",
                smooth.acc[j]
            );
        }
        let net: DVec2 = smooth.acc[..=6].iter().copied().sum();
        assert!(net.length() < 1e-9 * c);
    }

    fn zigzag_chain(k: usize, velocity: impl Fn(usize) -> DVec2) -> Simulation {
        let mut c = crate::case::builtin("f111").unwrap();
        c.lines.zigzag_damping = 0.5;
        chain_of(&c, k, velocity)
    }

    /// c = zeta sqrt(T lambda) of the zigzag control on the 1 % stretched chain.
    fn zigzag_c(sim: &Simulation) -> f64 {
        let lambda = sim.model.line.lambda_slug_ft;
        0.5 * (sim.tension[2] * lambda).sqrt()
    }

    #[test]
    fn the_zigzag_control_on_one_moving_node_is_the_fourth_difference() {
        // Node 3 alone moving normal to the line at u: d = -u/2, u, -u/2 at nodes 2, 3, 4,
        // so the forces are -(c/4) (1, -4, 6, -4, 1) u on nodes 1..=5, and nothing beyond.
        let u = 7.0;
        let mut sim = zigzag_chain(6, |j| DVec2::new(0.0, if j == 3 { u } else { 0.0 }));
        sim.add_zigzag_damping(6);
        let c = zigzag_c(&sim);
        let want = [0.0, -0.25, 1.0, -1.5, 1.0, -0.25, 0.0];
        for (j, w) in want.iter().enumerate() {
            let f = sim.acc[j];
            assert!(f.x.abs() < 1e-12 * c * u, "node {j}: {f}");
            assert!(
                (f.y - w * c * u).abs() < 1e-12 * c * u,
                "node {j}: {f} against {}",
                w * c * u
            );
        }
    }

    #[test]
    fn the_zigzag_control_ignores_translation_rotation_and_stretching_and_keeps_momentum() {
        let omega = 3.0;
        let centre = DVec2::new(4.0, -2.0);
        type Motion = Box<dyn Fn(DVec2) -> DVec2>;
        let motions: [(&str, Motion); 3] = [
            ("translation", Box::new(|_| DVec2::new(-900.0, 35.0))),
            (
                "rigid rotation",
                Box::new(move |p: DVec2| omega * (p - centre).perp()),
            ),
            (
                "uniform stretching",
                Box::new(|p: DVec2| 2.5 * p + DVec2::new(-900.0, 0.0)),
            ),
        ];
        let scale = 1000.0;
        for (name, v) in motions {
            let probe = zigzag_chain(8, |_| DVec2::ZERO);
            let pos = probe.state.pos.clone();
            let mut sim = zigzag_chain(8, |j| v(pos[j]));
            sim.add_zigzag_damping(8);
            let c = zigzag_c(&sim);
            for j in 0..=8 {
                assert!(
                    sim.acc[j].length() < 1e-12 * c * scale,
                    "{name}, node {j}: {}",
                    sim.acc[j]
                );
            }
        }
        // A zigzag is opposed, and the forces sum to nothing.
        let mut zig = zigzag_chain(8, |j| DVec2::new(0.0, if j % 2 == 0 { 3.0 } else { -3.0 }));
        zig.add_zigzag_damping(8);
        let net: DVec2 = zig.acc[..=8].iter().copied().sum();
        let c = zigzag_c(&zig);
        assert!(net.length() < 1e-12 * c * 3.0, "net force {net}");
        for j in 3..=5 {
            assert!(zig.acc[j].dot(zig.state.vel[j]) < 0.0, "node {j}");
        }
    }

    #[test]
    fn the_zigzag_control_keeps_momentum_over_many_steps() {
        // Twelve free nodes (the forebody and the last node too), each with one segment's
        // mass, moving every which way on a crumpled chain: their tensions and the control
        // are internal, so the momentum stays where it starts to rounding.
        let k = 12;
        let mut sim = zigzag_chain(k, |j| {
            let a = j as f64;
            DVec2::new(30.0 * (1.7 * a).sin(), 40.0 * (2.3 * a).cos())
        });
        let s0 = sim.model.line_segment_ft();
        for j in 0..=k {
            sim.state.pos[j].y = 0.2 * s0 * (1.3 * j as f64).sin();
        }
        let m = sim.model.line.lambda_slug_ft * s0;
        let momentum =
            |sim: &Simulation| -> DVec2 { sim.state.vel[..=k].iter().map(|v| m * *v).sum() };
        let scale: f64 = sim.state.vel[..=k].iter().map(|v| m * v.length()).sum();
        let p0 = momentum(&sim);
        let dt = 0.2 * sim.model.dt_s;
        let (mut worst, mut acted): (f64, f64) = (0.0, 0.0);
        for _ in 0..2000 {
            sim.segments(k, false);
            sim.acc.iter_mut().for_each(|a| *a = DVec2::ZERO);
            sim.acc[0] = sim.pull[0];
            for i in 1..k {
                sim.acc[i] = sim.pull[i] - sim.pull[i - 1];
            }
            sim.acc[k] = -sim.pull[k - 1];
            let before: Vec<DVec2> = sim.acc[..=k].to_vec();
            sim.add_zigzag_damping(k);
            acted += (0..=k)
                .map(|i| (sim.acc[i] - before[i]).length())
                .sum::<f64>();
            for i in 0..=k {
                let a = sim.acc[i] / m;
                sim.state.vel[i] += a * dt;
            }
            for i in 0..=k {
                let v = sim.state.vel[i];
                sim.state.pos[i] += v * dt;
            }
            worst = worst.max((momentum(&sim) - p0).length() / scale);
        }
        // The control did act: the impulses it gave add up to a good part of the momenta.
        assert!(
            acted * dt > 0.1 * scale,
            "the control's impulses summed to {:e}",
            acted * dt
        );
        assert!(worst <= 1e-12, "momentum drifted by {worst:e}");
    }

    #[test]
    fn the_odd_even_mode_of_a_taut_chain_decays_at_the_predicted_rate() {
        // Nodes 1..=k-1 free, the forebody and node k held, every segment at 1 % strain: the
        // highest transverse mode phi_i = sin(kappa i), kappa = (k-1) pi / k, is the string's.
        // The control's force is -(c/4) D^4 v, so that mode's amplitude decays at
        // 2 c S^4 / m, S = sin(kappa / 2) (docs/model/zigzag.md); its own tension law
        // gives it the frequency 2 sqrt(T / (m s)) S.
        // All 30 line nodes out: the control acts on line nodes only.
        let k = 30;
        let mut sim = zigzag_chain(k, |_| DVec2::ZERO);
        let kappa = (k - 1) as f64 * std::f64::consts::PI / k as f64;
        let phi: Vec<f64> = (0..=k).map(|i| (kappa * i as f64).sin()).collect();
        let s0 = sim.model.line_segment_ft();
        let amplitude = 1e-5 * s0;
        for (p, f) in sim.state.pos[1..k].iter_mut().zip(&phi[1..k]) {
            p.y = amplitude * f;
        }
        // Each line node carries one segment's material.
        let m = sim.model.line.lambda_slug_ft * s0;
        sim.segments(k, false);
        let c = zigzag_c(&sim);
        let big_s = (kappa / 2.0).sin();
        let tension = sim.tension[2];
        let omega = 2.0 * (tension / (m * 1.01 * s0)).sqrt() * big_s;
        let rate = 2.0 * c * big_s.powi(4) / m;
        let dt = 0.002 / omega;
        let project = |sim: &Simulation| {
            let (mut q, mut qd) = (0.0, 0.0);
            let norm: f64 = phi[1..k].iter().map(|p| p * p).sum();
            for ((p, v), f) in sim.state.pos[1..k]
                .iter()
                .zip(&sim.state.vel[1..k])
                .zip(&phi[1..k])
            {
                q += p.y * f;
                qd += v.y * f;
            }
            (q / norm, qd / norm)
        };
        let omega_d = (omega * omega - rate * rate).sqrt();
        let envelope = |(q, qd): (f64, f64)| (q * q + ((qd + rate * q) / omega_d).powi(2)).sqrt();
        let start = envelope(project(&sim));
        // One period: the mode falls by about e^-3.6, while what the ends pass to the slower
        // modes stays far below it.
        let steps = (std::f64::consts::TAU / omega_d / dt) as usize;
        for _ in 0..steps {
            sim.segments(k, false);
            sim.acc.iter_mut().for_each(|a| *a = DVec2::ZERO);
            for i in 1..k {
                sim.acc[i] = sim.pull[i] - sim.pull[i - 1];
            }
            sim.add_zigzag_damping(k);
            for i in 1..k {
                let a = sim.acc[i] / m;
                sim.state.vel[i] += a * dt;
            }
            for i in 1..k {
                let v = sim.state.vel[i];
                sim.state.pos[i] += v * dt;
            }
        }
        let end = envelope(project(&sim));
        let measured = (start / end).ln() / (steps as f64 * dt);
        assert!(
            (measured / rate - 1.0).abs() < 0.05,
            "measured decay {measured:.3} /s against {rate:.3} /s"
        );
    }
}
