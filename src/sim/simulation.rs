//! One explicit step of the model (Eq. 1): forces on every deployed node from the
//! start-of-step state, then the integrator, then at most one node out of the bag.

use super::state::State;
use crate::case::{Case, Integrator};
use crate::error::{Body, CaseError, SimError};
use crate::model::{aero, Model, SHORT_SEGMENT_FT};
use glam::DVec2;

mod implicit;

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
    /// Accelerations of nodes 0..=k, ft/s^2.
    acc: Vec<DVec2>,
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
            state: State::initial(&model),
            model,
            last_k: 0,
            dir: vec![DVec2::ZERO; n],
            len: vec![0.0; n],
            sdot: vec![0.0; n],
            tension: vec![0.0; n],
            acc: vec![DVec2::ZERO; n],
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
        let k = self.state.deployed;
        self.last_k = k;
        self.segments(k);
        let bag_acc = self.accelerations(k);
        if self.model.integrator == Integrator::ImplicitTension {
            self.integrate_implicit(k, bag_acc);
        } else {
            self.integrate(k, bag_acc);
        }
        let out = self.deploy(k);
        let st = &mut self.state;
        st.step += 1;
        st.t_s = st.step as f64 * self.model.dt_s;
        self.check_finite()?;
        Ok(out)
    }

    /// Direction, length, rate and tension of segments 0..=k; segment k runs to the bag.
    fn segments(&mut self, k: usize) {
        let st = &self.state;
        for i in 0..=k {
            let (p_next, v_next) = if i < k {
                (st.pos[i + 1], st.vel[i + 1])
            } else {
                (st.bag_pos, st.bag_vel)
            };
            let d = p_next - st.pos[i];
            let s = d.length();
            let t = if s > SHORT_SEGMENT_FT {
                d / s
            } else if i == 0 {
                self.model.deploy_dir
            } else {
                self.dir[i - 1]
            };
            let sdot = (v_next - st.vel[i]).dot(t);
            self.dir[i] = t;
            self.len[i] = s;
            self.sdot[i] = sdot;
            self.tension[i] = self.model.constants(i).elastic.tension(s, sdot);
        }
    }

    /// Aerodynamic force on chain node i (1..=k) from its segment's orientation and its own
    /// velocity, lb.
    #[inline]
    fn chain_aero(&self, i: usize, k: usize) -> DVec2 {
        let model = &self.model;
        let class = model.constants(i);
        let v = self.state.vel[i];
        let speed2 = v.length_squared();
        if speed2 == 0.0 {
            return DVec2::ZERO;
        }
        let air = &model.air;
        let t = self.dir[i];
        let s0 = class.elastic.s0_ft;
        // Only the part of the paying-out segment that is out of the bag is exposed.
        let exposed = if i == k { self.len[k].min(s0) } else { s0 };
        let area = class.width_ft * exposed;
        let half_rho = 0.5 * air.rho_slug_ft3;
        let vt = v.dot(t);
        let mut f = DVec2::ZERO;
        if class.normal_force {
            let vn = v - vt * t;
            let vn_mag = vn.length();
            let re_n = if model.crossflow.uses_reynolds() {
                air.rho_slug_ft3 * vn_mag * model.bag_diameter_ft / air.mu_slug_ft_s
            } else {
                0.0
            };
            let cn =
                model
                    .crossflow
                    .coefficient(vn_mag / air.a_ft_s, speed2.sqrt() / air.a_ft_s, re_n);
            f -= class.normal_multiplier * half_rho * area * cn * vn_mag * vn;
        }
        if class.skin_friction {
            f -= half_rho * vt * vt.abs() * class.count * 2.0 * area * model.c_a * t;
        }
        f
    }

    /// Accelerations of nodes 0..=k into `self.acc`; returns the bag's.
    fn accelerations(&mut self, k: usize) -> DVec2 {
        let model = &self.model;
        let g = model.gravity;
        let rho = model.air.rho_slug_ft3;

        // Forebody: riser tension, drag, gravity.
        let mut f0 = self.tension[0] * self.dir[0]
            + aero::drag(rho, self.state.vel[0], model.forebody_cds_ft2);
        for i in 1..=k {
            let mut f = self.tension[i] * self.dir[i] - self.tension[i - 1] * self.dir[i - 1];
            if model.chain_aero {
                f += self.chain_aero(i, k);
            }
            self.acc[i] = f;
        }

        // Bag: tension of the paying-out segment, pilot drag, gravity.
        let st = &self.state;
        let mut fb = -self.tension[k] * self.dir[k];
        if model.pilot_cds.is_some() {
            let mach = st.bag_vel.length() / model.air.a_ft_s;
            fb += aero::drag(rho, st.bag_vel, model.pilot_cds_ft2(mach));
        }

        // Bag friction on the paying-out node, and its reaction on the bag.
        if self.sdot[k] > 0.0 {
            let ff = model.constants(k).bag_friction_lb * self.dir[k];
            if k == 0 {
                f0 += ff;
            } else {
                self.acc[k] += ff;
            }
            fb -= ff;
        }

        for i in 1..=k {
            self.acc[i] = self.acc[i] / model.node_mass_slug[i] + g;
        }
        self.acc[0] = if model.forebody_fixed {
            DVec2::ZERO
        } else {
            f0 / model.forebody_mass_slug + g
        };
        let mut bag_acc = fb / st.bag_mass_slug + g;

        // Extraction stroke: the bag slides on the forebody axis; the perpendicular force
        // that keeps it there acts back on the forebody.
        if self.in_stroke() {
            let d = model.deploy_dir;
            let rel = bag_acc - self.acc[0];
            let perp = rel - rel.dot(d) * d;
            bag_acc -= perp;
            if !model.forebody_fixed {
                self.acc[0] += perp * (st.bag_mass_slug / model.forebody_mass_slug);
            }
        }
        bag_acc
    }

    fn in_stroke(&self) -> bool {
        let st = &self.state;
        self.model.extraction_stroke_ft > 0.0
            && (st.bag_pos - st.pos[0]).dot(self.model.deploy_dir) < self.model.extraction_stroke_ft
    }

    fn integrate(&mut self, k: usize, bag_acc: DVec2) {
        let dt = self.model.dt_s;
        let stroke = self.in_stroke();
        let st = &mut self.state;
        let first = usize::from(self.model.forebody_fixed);
        match self.model.integrator {
            Integrator::Euler => {
                for i in first..=k {
                    st.pos[i] += dt * st.vel[i];
                    st.vel[i] += dt * self.acc[i];
                }
                st.bag_pos += dt * st.bag_vel;
                st.bag_vel += dt * bag_acc;
            }
            Integrator::Symplectic | Integrator::ImplicitTension => {
                for i in first..=k {
                    st.vel[i] += dt * self.acc[i];
                    st.pos[i] += dt * st.vel[i];
                }
                st.bag_vel += dt * bag_acc;
                st.bag_pos += dt * st.bag_vel;
            }
        }
        if stroke {
            self.keep_bag_on_axis();
        }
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

    /// Releases node k+1 when the start-of-step tension of segment k exceeds its tie (or
    /// zero): it appears at the bag with the bag's velocity, and its mass leaves the bag.
    fn deploy(&mut self, k: usize) -> Option<Deployment> {
        let m = self.model.m;
        if k >= m {
            return None;
        }
        let next = k + 1;
        let threshold = self.model.tie_threshold_lb[next];
        let t = self.tension[k];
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

    fn check_finite(&self) -> Result<(), SimError> {
        let st = &self.state;
        let bad = |body| {
            Err(SimError::NonFinite {
                time_s: st.t_s,
                body,
                dt_s: self.model.dt_s,
            })
        };
        if !(st.bag_pos.is_finite() && st.bag_vel.is_finite()) {
            return bad(Body::Bag);
        }
        for j in 0..=st.deployed {
            if !(st.pos[j].is_finite() && st.vel[j].is_finite()) {
                return bad(if j == 0 {
                    Body::Forebody
                } else {
                    Body::Node(j)
                });
            }
        }
        Ok(())
    }
}
