//! The state check after each step: every body finite and inside the runaway bound
//! (MODEL.md section 6; docs/model/runaway.md), naming the first that is not.

use super::*;

impl Simulation {
    /// The state is finite and no body outruns the runaway bound relative to the forebody.
    /// `interior`: the verdict of the interior pass over nodes 1..k-1, which are then not
    /// checked again unless the state fails.
    #[inline(always)]
    pub(super) fn check_state(&mut self, interior: Option<Verdict>) -> Result<(), SimError> {
        let st = &self.state;
        let model = &self.model;
        let bad = |body| Err(self.non_finite(body));
        let bound2 = model.runaway_speed_ft_s * model.runaway_speed_ft_s;
        let runaway = |body, rel: DVec2| Err(self.runaway(body, rel));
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
        self.first_bad_body(fastest)
    }

    /// The bodies one by one, after the check of all at once failed: the first that is not
    /// finite or outruns the bound, or (should none be) the fastest speed kept.
    #[cold]
    fn first_bad_body(&mut self, mut fastest: f64) -> Result<(), SimError> {
        let st = &self.state;
        let bound2 = self.model.runaway_speed_ft_s * self.model.runaway_speed_ft_s;
        let v0 = st.vel[0];
        let bad = |body| Err(self.non_finite(body));
        let runaway = |body, rel: DVec2| Err(self.runaway(body, rel));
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

    /// The error of `body` turned non-finite at the end of this step.
    fn non_finite(&self, body: Body) -> SimError {
        SimError::NonFinite {
            time_s: self.state.t_s,
            body,
            dt_s: self.model.dt_s,
        }
    }

    /// The error of `body` moving at `rel` relative to the forebody, past the bound.
    fn runaway(&self, body: Body, rel: DVec2) -> SimError {
        SimError::Runaway {
            time_s: self.state.t_s,
            body,
            speed_ft_s: rel.length(),
            bound_ft_s: self.model.runaway_speed_ft_s,
            dt_s: self.model.dt_s,
        }
    }
}
