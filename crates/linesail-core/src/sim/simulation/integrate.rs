//! The step's integration: every body's velocity, then position, by the case's
//! explicit integrator (MODEL.md section 6), and the bag held on its axis in the stroke.

use super::*;

impl Simulation {
    /// With `interior`, nodes 1..k-1 are left to the interior pass.
    #[inline(always)]
    pub(super) fn integrate(&mut self, k: usize, bag_acc: DVec2, interior: bool) {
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
    pub(super) fn keep_bag_on_axis(&mut self) {
        let d = self.model.deploy_dir;
        let st = &mut self.state;
        let rp = st.bag_pos - st.pos[0];
        let rv = st.bag_vel - st.vel[0];
        st.bag_pos = st.pos[0] + rp.dot(d) * d;
        st.bag_vel = st.vel[0] + rv.dot(d) * d;
    }
}
