//! The step's forces: each deployed segment's direction, length, rate and tension, the
//! chain's aerodynamic strips, bending, the hourglass and zigzag controls, and every
//! body's acceleration from them (MODEL.md section 3).

use super::*;

impl Simulation {
    /// Direction, length, rate and tension of segments 0..=k; segment k runs to the bag.
    /// The loops run over each class's range, so that no segment looks up its class;
    /// with `packed` (only the packed step says so), a lane vector of segments at a time.
    #[inline(always)]
    pub(super) fn segments(&mut self, k: usize, packed: bool) {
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
    pub(super) fn add_chain_aero(&mut self, k: usize) {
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
    pub(super) fn chain_strip_forces(&mut self, k: usize) {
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
    pub(super) fn last_strip_force(&self, k: usize) -> DVec2 {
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
    pub(super) fn add_bending(&mut self, k: usize) {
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
    pub(super) fn add_hourglass(&mut self, k: usize) {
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
    pub(super) fn add_zigzag_damping(&mut self, k: usize) {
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

    /// The chain's forces on nodes 1..=k into `self.acc`: each node's two tensions, the
    /// chain's aerodynamics, bending and the hourglass and zigzag controls. Where the force
    /// is the fused path's (the tensions and the node's own strip alone), nodes 1..k-1 get
    /// their accelerations here already (unless the interior pass steps them), and the
    /// answer is `true`.
    #[inline(always)]
    fn chain_forces(&mut self, k: usize, interior: bool) -> bool {
        // Where each node's force is its two tensions and its own strip, nodes 1..k-1 get
        // their acceleration in one pass (the same sums and division as the passes below).
        let model = &self.model;
        let g = model.gravity;
        let fused = k >= 1 && self.path != Path::Plain;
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
        fused
    }

    /// Accelerations of nodes 0..=k into `self.acc`; returns the bag's.
    /// With `interior`, nodes 1..k-1 are left to the interior pass.
    #[inline(always)]
    pub(super) fn accelerations(&mut self, k: usize, paying_out: bool, interior: bool) -> DVec2 {
        let model = &self.model;
        let g = model.gravity;
        let rho = model.air.rho_slug_ft3;

        // Forces first, in `self.acc`: the forebody's riser tension and drag, each node's
        // two tensions, the chain's aerodynamics, bending and hourglass damping.
        self.acc[0] = self.pull[0] + aero::drag(rho, self.state.vel[0], model.forebody_cds_ft2);
        let fused = self.chain_forces(k, interior);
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

    pub(super) fn in_stroke(&self) -> bool {
        let st = &self.state;
        self.model.extraction_stroke_ft > 0.0
            && (st.bag_pos - st.pos[0]).dot(self.model.deploy_dir) < self.model.extraction_stroke_ft
    }
}

/// Segment from body 0 (at `p0`, moving at `v0`) to body 1: unit direction (`prev` when
/// it is too short to have one), length (ft), lengthening rate (ft/s) and tension (lb).
#[inline(always)]
pub(super) fn segment(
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
