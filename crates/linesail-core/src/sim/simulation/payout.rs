//! Line out of the bag: the paper's release of whole nodes after the forces, the
//! continuous payout before them (docs/model/payout.md), the bag's material merged into
//! a node, and the vent joining the bag in the run-on (docs/model/bag.md, "The step, in
//! order").

use super::*;

impl Simulation {
    /// Releases node k+1 when the tension of segment k exceeds its tie (or zero): it
    /// appears at the bag with the bag's velocity, and its mass leaves the bag. The paper's
    /// release (`discrete`) reads the start-of-step tension, which the step has already
    /// applied to the bag: the release comes a step late, and the segment's jerk pulls the
    /// bag back for that step. `crossing` reads the tension the end-of-step state gives, so
    /// the node leaves in the step its segment came taut and the bag feels no untied
    /// segment (docs/model/payout.md).
    pub(super) fn deploy(&mut self, k: usize) -> Option<Deployment> {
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
    pub(super) fn pay_out(&mut self) -> Option<Deployment> {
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
    pub(super) fn merge_from_bag(&mut self, j: usize, dm: f64) {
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
    pub(super) fn vent_joins_bag(&mut self) {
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
}
