//! The bag as a body (`bag.model: body`, docs/model/bag.md): its forces and torque, the
//! pilot on its bridle, their step, and what happens to them at canopy stretch. The point
//! bag of MODEL.md never comes here.

use super::Simulation;
use crate::case::AfterCanopyStretch;
use crate::error::Body;
use crate::model::bag::cross;
use crate::model::{aero, SHORT_SEGMENT_FT};
use glam::DVec2;

impl Simulation {
    /// The bag's acceleration, ft/s^2, from `f_mouth` (lb: the paying-out segment's pull
    /// and the friction's reaction, both at the mouth), the bridle at its back and its own
    /// drag at its centre, with gravity. Keeps the bag's angular acceleration, the pilot's
    /// acceleration and the bridle's tension for the step.
    // Not inlined in the web build, whose module is held to a size (docs/guide/web.md).
    #[cfg_attr(target_arch = "wasm32", inline(never))]
    #[cfg_attr(not(target_arch = "wasm32"), inline)]
    pub(super) fn body_forces(&mut self, f_mouth: DVec2) -> DVec2 {
        let model = &self.model;
        let b = model.bag_body.as_ref().expect("a body bag");
        let st = &self.state;
        let rho = model.air.rho_slug_ft3;
        let g = model.gravity;
        let len = b.length_ft(st.bag_mass_slug);
        let half = 0.5 * len;
        let e = st.bag_axis;
        let back = st.bag_pos + half * e;
        let back_v = st.bag_vel + half * st.bag_rate_rad_s * e.perp();
        let d = st.pilot_pos - back;
        let s = d.length();
        let t = if s > SHORT_SEGMENT_FT { d / s } else { e };
        let tension = b.bridle.tension(s, (st.pilot_vel - back_v).dot(t));
        let f_bridle = tension * t;

        let mut f_bag = f_mouth + f_bridle;
        if model.bag_cds_ft2 > 0.0 {
            f_bag += aero::drag(rho, st.bag_vel, model.bag_cds_ft2);
        }
        let mut torque = cross(-half * e, f_mouth) + cross(half * e, f_bridle);
        if b.crossflow {
            let (f, m) = crate::model::bag::crossflow_load(
                &model.air,
                model.crossflow.mach_table(),
                b.diameter_ft,
                len,
                st.bag_vel,
                e,
                st.bag_rate_rad_s,
            );
            f_bag += f;
            torque += m;
        }
        self.bag_alpha = torque / b.inertia_slug_ft2(st.bag_mass_slug, len);

        let mut f_pilot = -f_bridle;
        if model.pilot_cds.is_some() {
            let mach = st.pilot_vel.length() / model.air.a_ft_s;
            f_pilot += aero::drag(rho, st.pilot_vel, model.pilot_cds_at(mach, st.t_s));
        }
        self.pilot_acc = f_pilot * b.pilot_inverse_mass + g;
        self.bridle_tension = tension;
        f_bag / st.bag_mass_slug + g
    }

    /// Steps the bag's attitude and the pilot with the integrator the chain takes (the
    /// bag's centre is stepped with the chain).
    pub(super) fn integrate_body(&mut self) {
        if self.model.bag_body.is_none() || self.state.bag_released {
            return;
        }
        let dt = self.model.dt_s;
        let st = &mut self.state;
        let turn = if self.model.integrator == crate::case::Integrator::Euler {
            let turn = dt * st.bag_rate_rad_s;
            st.bag_rate_rad_s += dt * self.bag_alpha;
            st.pilot_pos += dt * st.pilot_vel;
            st.pilot_vel += dt * self.pilot_acc;
            turn
        } else {
            st.bag_rate_rad_s += dt * self.bag_alpha;
            st.pilot_vel += dt * self.pilot_acc;
            st.pilot_pos += dt * st.pilot_vel;
            dt * st.bag_rate_rad_s
        };
        st.turn_bag(turn);
    }

    /// Whether this run-on step lets bag and pilot go (`pilot.after_canopy_stretch:
    /// released`, once).
    #[inline(never)]
    pub(super) fn releases_bag(&self) -> bool {
        !self.state.bag_released
            && self
                .model
                .bag_body
                .is_some_and(|b| b.after_canopy_stretch == AfterCanopyStretch::Released)
    }

    /// Bag and pilot leave the vent: the bag's place becomes the vent's, a free node of
    /// the vent's own mass and momentum, with no drag and no bridle (what leaves is not
    /// followed further).
    #[cold]
    #[inline(never)]
    pub(super) fn release_bag(&mut self) {
        let m = self.model.m;
        let st = &mut self.state;
        st.bag_pos = st.pos[m];
        st.bag_vel = st.vel[m];
        st.bag_mass_slug = st.node_mass_slug[m];
        st.node_mass_slug[m] = 0.0;
        st.bag_rate_rad_s = 0.0;
        st.bag_released = true;
        self.bridle_tension = 0.0;
    }

    /// The bridle's tension at the start of the last step, lb (`None` for a point bag or
    /// once bag and pilot are released).
    pub fn bridle_tension_lb(&self) -> Option<f64> {
        (self.model.bag_body.is_some() && !self.state.bag_released).then_some(self.bridle_tension)
    }

    /// The state check's part for a body bag: the pilot, and the bag's mouth and back (its
    /// turn: a point of the rim moves at the centre's velocity plus L/2 times the rate, so
    /// the bound holds the rate under about 2 bound / L), finite and under the runaway
    /// bound relative to the forebody `v0`. Returns the largest squared relative speed.
    #[cfg_attr(target_arch = "wasm32", inline(never))]
    #[cfg_attr(not(target_arch = "wasm32"), inline)]
    pub(super) fn check_body(&self, bound2: f64) -> Result<f64, (Body, Option<DVec2>)> {
        let st = &self.state;
        if self.model.bag_body.is_none() || st.bag_released {
            return Ok(0.0);
        }
        let v0 = st.vel[0];
        let (mouth, mouth_v) = st.mouth(&self.model);
        let (back, back_v) = st.bag_back(&self.model).expect("a body bag, not released");
        let mut fastest: f64 = 0.0;
        for (body, p, v) in [
            (Body::Pilot, st.pilot_pos, st.pilot_vel),
            (Body::BagRim, mouth, mouth_v),
            (Body::BagRim, back, back_v),
        ] {
            if !(p.is_finite() && v.is_finite() && st.bag_angle_rad.is_finite()) {
                return Err((body, None));
            }
            let rel2 = (v - v0).length_squared();
            if !rel2.is_finite() {
                return Err((body, None));
            }
            if rel2 > bound2 {
                return Err((body, Some(v - v0)));
            }
            fastest = fastest.max(rel2);
        }
        Ok(fastest)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::case::{builtin, with_overrides};
    use crate::sim::State;

    /// F-111 with a body bag and the given overrides.
    fn sim(sets: &[(&str, &str)]) -> Simulation {
        let c = with_overrides(&builtin("f111").unwrap(), [("bag.model", "body")]).unwrap();
        Simulation::new(&with_overrides(&c, sets.iter().copied()).unwrap()).unwrap()
    }

    const NO_AIR: [(&str, &str); 4] = [
        ("aero.chain", "false"),
        ("aero.pilot", "false"),
        ("aero.forebody", "false"),
        ("flight.gravity", "false"),
    ];

    /// The bag at rest along +x with the pilot at the bridle's rest length behind it, and
    /// node 1 straight below the mouth, its segment paid out whole, 1 % long and
    /// lengthening at `sdot` (ft/s); the forebody on node 1 (the riser slack). Returns the
    /// bag's half length.
    fn line_at_right_angles(s: &mut Simulation, sdot: f64) -> f64 {
        let b = s.model.bag_body.unwrap();
        let st = &mut s.state;
        st.set_bag_angle(0.0);
        st.bag_pos = DVec2::ZERO;
        st.bag_vel = DVec2::ZERO;
        let half = 0.5 * b.length_ft(st.bag_mass_slug);
        st.pilot_pos = DVec2::new(half + b.bridle.s0_ft, 0.0);
        st.pilot_vel = DVec2::ZERO;
        let s0 = s.model.line.elastic.s0_ft;
        let mouth = DVec2::new(-half, 0.0);
        st.deployed = 1;
        st.pos[1] = mouth - DVec2::new(0.0, 1.01 * s0);
        st.vel[1] = DVec2::new(0.0, -sdot);
        st.pos[0] = st.pos[1];
        st.vel[0] = st.vel[1];
        st.paid_ft = s0;
        half
    }

    #[test]
    fn a_line_leaving_the_mouth_at_right_angles_turns_the_bag_by_t_times_half_its_length() {
        let mut s = sim(&NO_AIR);
        let half = line_at_right_angles(&mut s, 0.0);
        s.segments(1, false);
        let tension = s.tension[1];
        let want = s.model.line.elastic.ean_lb * 0.01;
        assert!((tension - want).abs() < 1e-9 * want);
        s.accelerations(1, false, false);
        let b = s.model.bag_body.unwrap();
        let inertia = b.inertia_slug_ft2(s.state.bag_mass_slug, 2.0 * half);
        // Pulled down at its forward end: counterclockwise, T L / 2.
        let torque = s.bag_alpha * inertia;
        assert!(
            (torque - tension * half).abs() < 1e-9 * tension * half,
            "{torque}"
        );
        assert_eq!(s.bridle_tension, 0.0);
    }

    #[test]
    fn the_lip_multiplies_the_bag_friction_on_a_line_leaving_at_right_angles_by_exp_mu_pi_2() {
        // The same line paying out (lengthening), with 80 lb of line friction, with and
        // without lip friction: the friction's reaction at the mouth turns the bag by
        // its force times L / 2, and the lip multiplies that force by exp(mu pi / 2).
        let torque = |mu: &str| {
            let mut s = sim(&[
                NO_AIR.as_slice(),
                &[("lines.bag_friction_lb", "80"), ("bag.lip_friction", mu)],
            ]
            .concat());
            let half = line_at_right_angles(&mut s, 5.0);
            s.segments(1, false);
            assert!(s.sdot[1] > 0.0);
            s.accelerations(1, true, false);
            let b = s.model.bag_body.unwrap();
            (
                s.bag_alpha * b.inertia_slug_ft2(s.state.bag_mass_slug, 2.0 * half),
                half,
            )
        };
        let (plain, half) = torque("0");
        let (lipped, _) = torque("0.5");
        let want = half * 80.0 * ((0.5 * std::f64::consts::FRAC_PI_2).exp() - 1.0);
        assert!(
            ((lipped - plain) - want).abs() < 1e-6 * want,
            "{} against {want}",
            lipped - plain
        );
    }

    #[test]
    fn a_tie_inside_holds_a_line_leaving_at_right_angles_by_the_capstan_ratio() {
        // Node 1 at full length below the mouth, its segment stretched to hold 200 lb, node
        // 2 tied at 150 lb: released without lip friction, held with mu = 0.5 (150 x
        // exp(0.5 pi / 2) = 329 lb).
        let released = |mu: &str| {
            let mut s = sim(&[NO_AIR.as_slice(), &[("bag.lip_friction", mu)]].concat());
            let tie = s.model.tie_threshold_lb[2];
            assert_eq!(tie, 150.0, "node 2 is tied");
            line_at_right_angles(&mut s, 0.0);
            let el = s.model.line.elastic;
            let (mouth, _) = s.state.mouth(&s.model);
            let stretch = 1.0 + 200.0 / el.ean_lb;
            s.state.pos[1] = mouth - DVec2::new(0.0, stretch * el.s0_ft);
            s.state.paid_ft = el.s0_ft;
            s.pay_out().is_some()
        };
        assert!(released("0"));
        assert!(!released("0.5"));
    }

    #[test]
    fn the_bridle_snatches_the_pilot_at_dv_sqrt_k_m_undamped() {
        let mut s = sim(&[NO_AIR.as_slice(), &[("solver.damping_b0", "0")]].concat());
        let b = s.model.bag_body.unwrap();
        let dv = 40.0;
        let e = s.state.bag_axis;
        s.state.pilot_vel = s.state.bag_vel + dv * e;
        let bag = s.state.bag_mass_slug;
        let reduced = b.pilot_mass_slug * bag / (b.pilot_mass_slug + bag);
        let k = b.bridle.ean_lb / b.bridle.s0_ft;
        let want = dv * (k * reduced).sqrt();
        let mut peak: f64 = 0.0;
        for _ in 0..2000 {
            s.step().unwrap();
            let t = s.bridle_tension_lb().unwrap();
            if t < peak {
                break;
            }
            peak = t;
        }
        assert!((peak / want - 1.0).abs() < 0.005, "{peak} against {want}");
        // The riser never came taut: the bridle alone.
        assert_eq!(s.state.deployed, 0);
    }

    #[test]
    fn material_leaving_at_the_mouth_takes_its_velocity_and_the_bag_turns_on_as_a_rigid_body() {
        // A bag turning at 20 rad/s gives node 1 a slug of packed material: at the centre's
        // velocity by default, at the mouth's with `bag.exit_velocity: mouth`, whose bag then
        // moves its new centre at the rigid velocity there. Momentum is exact either way.
        for mouth in [false, true] {
            let mut s = sim(&[
                NO_AIR.as_slice(),
                &[("bag.exit_velocity", if mouth { "mouth" } else { "centre" })],
            ]
            .concat());
            line_at_right_angles(&mut s, 0.0);
            s.state.bag_rate_rad_s = 20.0;
            s.state.node_mass_slug[1] = 0.01;
            let before = s.state.clone();
            let (_, mouth_v) = before.mouth(&s.model);
            let dm = 0.002;
            s.merge_from_bag(1, dm);
            let st = &s.state;
            let exit_v = if mouth { mouth_v } else { before.bag_vel };
            let want = (0.01 * before.vel[1] + dm * exit_v) / (0.01 + dm);
            assert!(
                (st.vel[1] - want).length() < 1e-12,
                "{mouth}: {}",
                st.vel[1]
            );
            let b = s.model.bag_body.unwrap();
            let shift = dm * 0.5 * b.length_ft(before.bag_mass_slug) / (before.bag_mass_slug - dm);
            let rigid = before.bag_vel + shift * 20.0 * before.bag_axis.perp();
            let bag_want = if mouth { rigid } else { before.bag_vel };
            assert!(
                (st.bag_vel - bag_want).length() < 1e-12,
                "{mouth}: {}",
                st.bag_vel
            );
            assert_eq!(st.bag_rate_rad_s, 20.0);
            let p = |x: &State| x.bag_mass_slug * x.bag_vel + x.node_mass_slug[1] * x.vel[1];
            let scale = before.bag_mass_slug * mouth_v.length();
            assert!((p(st) - p(&before)).length() < 1e-12 * scale, "{mouth}");
            // Turning, the mouth's velocity is not the centre's: the options differ.
            assert!((mouth_v - before.bag_vel).length() > 1.0);
        }
    }

    #[test]
    fn momentum_is_kept_with_the_bag_turning_and_the_pilot_swinging() {
        for exit in ["centre", "mouth"] {
            momentum_is_kept_with(exit);
        }
    }

    fn momentum_is_kept_with(exit: &str) {
        let mut s = sim(&[
            NO_AIR.as_slice(),
            &[
                ("bag.lip_friction", "0.8"),
                ("lines.bag_friction_lb", "80"),
                ("solver.t_end_s", "0.3"),
                ("bag.exit_velocity", exit),
            ],
        ]
        .concat());
        s.state.bag_rate_rad_s = 20.0;
        s.state.pilot_vel += DVec2::new(0.0, 60.0);
        let pilot = s.model.bag_body.unwrap().pilot_mass_slug;
        let momentum = |s: &Simulation| {
            let st = &s.state;
            let mut p = (s.model.forebody_mass_slug + st.node_mass_slug[0]) * st.vel[0]
                + st.bag_mass_slug * st.bag_vel
                + pilot * st.pilot_vel;
            for j in 1..=st.deployed {
                p += st.node_mass_slug[j] * st.vel[j];
            }
            p
        };
        let p0 = momentum(&s);
        let mut turned: f64 = 0.0;
        while !s.is_finished() {
            s.step().unwrap();
            let p = momentum(&s);
            assert!((p - p0).length() <= 1e-9 * p0.length(), "{p} from {p0}");
            turned = turned.max((s.state.bag_angle_rad - s.model.deploy_dir.to_angle()).abs());
        }
        assert!(s.state.deployed > 3, "paid out {}", s.state.deployed);
        assert!(turned > 0.1, "turned {turned} rad");
    }
}
