//! The state of a deployment at one instant.

use crate::model::Model;
use glam::DVec2;

/// Positions (ft) and velocities (ft/s) in the still-air frame, x forward along the initial
/// flight path, y up.
#[derive(Debug, Clone, PartialEq)]
pub struct State {
    /// Time, s.
    pub t_s: f64,
    /// Steps taken.
    pub step: u64,
    /// Index k of the last deployed chain node (0: none yet; M: the vent, canopy stretch).
    pub deployed: usize,
    /// Positions of node 0 (the forebody) and chain nodes 1..=M; only 0..=deployed are live.
    pub pos: Vec<DVec2>,
    /// Velocities, indexed like `pos`.
    pub vel: Vec<DVec2>,
    /// Bag (with pilot parachute) position, ft.
    pub bag_pos: DVec2,
    /// Bag velocity, ft/s.
    pub bag_vel: DVec2,
    /// Bag mass with the material still packed in it, slug.
    pub bag_mass_slug: f64,
    /// Mass of each chain node 1..=M, slug; entry 0 is mass the forebody carries on top of
    /// its own (continuous payout's paid-out riser). Discrete payout: the model's constant
    /// node masses, and 0.
    pub node_mass_slug: Vec<f64>,
    /// Continuous payout: the paid-out rest length of the paying-out segment, ft.
    pub paid_ft: f64,
}

impl State {
    /// The state at t = 0: forebody at the origin at V0, the bag on it with the ejection speed
    /// added along the deployment direction, all material in the bag.
    pub fn initial(model: &Model) -> Self {
        let mut pos = vec![DVec2::ZERO; model.m + 1];
        let mut vel = vec![DVec2::ZERO; model.m + 1];
        pos[0] = DVec2::ZERO;
        vel[0] = model.v0;
        Self {
            t_s: 0.0,
            step: 0,
            deployed: 0,
            pos,
            vel,
            bag_pos: DVec2::ZERO,
            bag_vel: model.v0 + model.ejection_speed_ft_s * model.deploy_dir,
            bag_mass_slug: model.bag_mass_slug + model.chain_mass_slug,
            node_mass_slug: match model.payout {
                crate::case::Payout::Discrete | crate::case::Payout::Crossing => {
                    let mut m = model.node_mass_slug.clone();
                    m[0] = 0.0;
                    m
                }
                crate::case::Payout::Continuous => vec![0.0; model.m + 1],
            },
            paid_ft: 0.0,
        }
    }

    /// Forebody position, ft.
    pub fn forebody_pos(&self) -> DVec2 {
        self.pos[0]
    }

    /// Forebody velocity, ft/s.
    pub fn forebody_vel(&self) -> DVec2 {
        self.vel[0]
    }

    /// Positions of the deployed chain nodes 1..=k.
    pub fn deployed_nodes(&self) -> &[DVec2] {
        &self.pos[1..=self.deployed]
    }
}
