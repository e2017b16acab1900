//! The implicit-tension step: symplectic Euler in which the segment tensions act at the end
//! of the step, linearised about its start. Each taut segment contributes its axial
//! stiffness EAN/s0 and damping B/s0 along itself and its geometric stiffness T/s across, so
//! the velocity update is one block-tridiagonal (2x2 blocks) solve along the chain, from the
//! forebody through every deployed node to the bag. The matrix is symmetric positive
//! definite; internal forces stay equal and opposite, so momentum is kept exactly.

use super::Simulation;
use glam::{DMat2, DVec2};

fn outer(t: DVec2) -> DMat2 {
    DMat2::from_cols(t * t.x, t * t.y)
}

impl Simulation {
    /// Updates velocities and positions of bodies 0..=k and the bag from the start-of-step
    /// accelerations in `self.acc` (and `bag_acc`), with the tensions taken implicitly.
    pub(super) fn integrate_implicit(&mut self, k: usize, bag_acc: DVec2) {
        let dt = self.model.dt_s;
        let n = k + 2; // bodies: forebody, nodes 1..=k, bag
        let st = &self.state;
        let mass = |b: usize| {
            if b == 0 {
                self.model.forebody_mass_slug + st.node_mass_slug[0]
            } else if b <= k {
                st.node_mass_slug[b]
            } else {
                st.bag_mass_slug
            }
        };
        let vel = |b: usize| if b <= k { st.vel[b] } else { st.bag_vel };
        let acc = |b: usize| if b <= k { self.acc[b] } else { bag_acc };

        let mut diag: Vec<DMat2> = (0..n)
            .map(|b| DMat2::from_diagonal(DVec2::splat(mass(b))))
            .collect();
        let mut off = vec![DMat2::ZERO; n - 1]; // between body i and i+1
        let mut rhs: Vec<DVec2> = (0..n).map(|b| dt * mass(b) * acc(b)).collect();
        for i in 0..=k {
            let tension = self.tension[i];
            if tension <= 0.0 {
                continue; // slack (or clamped): no stiffness to take implicitly
            }
            let el = &self.model.constants(i).elastic;
            let t = self.dir[i];
            let tt = outer(t);
            let stiff =
                el.ean_lb / el.s0_ft * tt + (tension / self.len[i]) * (DMat2::IDENTITY - tt);
            let damp = (el.b_lb_s / el.s0_ft) * tt;
            let g = dt * damp + dt * dt * stiff;
            diag[i] += g;
            diag[i + 1] += g;
            off[i] = -g;
            let pull = dt * dt * (stiff * (vel(i + 1) - vel(i)));
            rhs[i] += pull;
            rhs[i + 1] -= pull;
        }

        // Block Thomas: forward elimination, then back substitution. A fixed forebody is
        // left out (its velocity does not change).
        let first = usize::from(self.model.forebody_fixed);
        let mut dv = vec![DVec2::ZERO; n];
        let mut c = vec![DMat2::ZERO; n]; // D'_i^-1 U_i
        let mut d = vec![DVec2::ZERO; n]; // D'_i^-1 b'_i
        for i in first..n {
            let (dprime, bprime) = if i == first {
                (diag[i], rhs[i])
            } else {
                (
                    diag[i] - off[i - 1] * c[i - 1],
                    rhs[i] - off[i - 1] * d[i - 1],
                )
            };
            let inv = dprime.inverse();
            if i + 1 < n {
                c[i] = inv * off[i];
            }
            d[i] = inv * bprime;
        }
        for i in (first..n).rev() {
            dv[i] = if i + 1 < n {
                d[i] - c[i] * dv[i + 1]
            } else {
                d[i]
            };
        }

        let stroke = self.in_stroke();
        let st = &mut self.state;
        for (b, dvb) in dv.iter().enumerate().skip(first) {
            if b <= k {
                st.vel[b] += *dvb;
                st.pos[b] += dt * st.vel[b];
            } else {
                st.bag_vel += *dvb;
                st.bag_pos += dt * st.bag_vel;
            }
        }
        if stroke {
            self.keep_bag_on_axis();
        }
    }
}
