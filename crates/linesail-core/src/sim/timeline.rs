//! The recorded history of a run: sampled states and events. This is what the screen scrubs
//! through and what the CSV holds.

use glam::DVec2;
use serde::{Deserialize, Serialize};

/// What happened at an event.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case", tag = "kind")]
pub enum EventKind {
    /// A chain node left the bag.
    Deploy,
    /// A tied node left the bag, breaking its tie of this strength (lb).
    TieBreak {
        /// Tie strength, lb.
        tie_lb: f64,
    },
    /// The skirt node (n_L) left the bag.
    LineStretch,
    /// The vent node (M) left the bag; the run ends.
    CanopyStretch,
}

/// One event: the time at the end of the step in which it happened.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Event {
    /// s.
    pub t_s: f64,
    /// What happened.
    #[serde(flatten)]
    pub kind: EventKind,
    /// The chain node concerned.
    pub node: usize,
    /// Tension in the segment that released it, lb.
    pub tension_lb: f64,
}

/// One recorded instant.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Sample {
    /// Time, s.
    pub t_s: f64,
    /// Last deployed chain node k.
    pub deployed: usize,
    /// Forebody position, ft.
    pub forebody_pos: DVec2,
    /// Forebody velocity, ft/s.
    pub forebody_vel: DVec2,
    /// Bag position, ft.
    pub bag_pos: DVec2,
    /// Bag velocity, ft/s.
    pub bag_vel: DVec2,
    /// Bag mass with its packed material, slug.
    pub bag_mass_slug: f64,
    /// Positions of deployed chain nodes 1..=k, ft.
    pub nodes: Vec<DVec2>,
    /// Tensions of segments 0..=k at the start of the step that ended here, lb.
    pub tensions_lb: Vec<f64>,
    /// |p_b - p_0|, ft.
    pub separation_ft: f64,
    /// Separation speed along the chord, ft/s.
    pub separation_speed_ft_s: f64,
    /// Bow over s_L (`None` before two line nodes are out).
    pub bow: Option<f64>,
    /// Overshoot past the bag, ft (`None` before two line nodes are out).
    pub overshoot_ft: Option<f64>,
    /// Shape of the deployed lines (`None` before two line segments are out).
    pub shape: Option<super::measures::Shape>,
    /// Riser tension through the case's telemetry filter, lb (`None` when it has none, and
    /// until the run is over: the filter runs over the whole record).
    #[serde(default)]
    pub riser_tension_filtered_lb: Option<f64>,
    /// `bag.model: body` (until bag and pilot are released): the bag's body.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub bag_body: Option<BagPose>,
    /// Velocities of deployed chain nodes 1..=k, ft/s (still-air frame), for inspecting a
    /// node ([`super::inspect`]). Not written: the record as written is what the bits guard
    /// digests (docs/performance/speed.md), and it stays as it was before they were kept.
    #[serde(skip)]
    pub node_vels: Vec<DVec2>,
    /// The pilot parachute's velocity, ft/s (a point bag's is the bag's; `None` once bag
    /// and pilot are released). Not written, like `node_vels`.
    #[serde(skip)]
    pub pilot_vel: Option<DVec2>,
}

/// Where a body bag and its pilot are (`bag.model: body`).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct BagPose {
    /// Attitude: the angle from +x of the axis from the mouth to the back, rad.
    pub angle_rad: f64,
    /// Length, ft (it shortens as material leaves).
    pub length_ft: f64,
    /// Diameter, ft.
    pub diameter_ft: f64,
    /// The pilot parachute's position, ft.
    pub pilot_pos: DVec2,
    /// The bridle's tension at the start of the step that ended here, lb.
    pub bridle_tension_lb: f64,
}

impl BagPose {
    /// The mouth, ft, for a bag centred at `centre`.
    pub fn mouth(&self, centre: DVec2) -> DVec2 {
        centre - 0.5 * self.length_ft * DVec2::from_angle(self.angle_rad)
    }

    /// The back, where the bridle pulls, ft, for a bag centred at `centre`.
    pub fn back(&self, centre: DVec2) -> DVec2 {
        centre + 0.5 * self.length_ft * DVec2::from_angle(self.angle_rad)
    }
}

impl Sample {
    /// Riser (segment 0) tension, lb.
    pub fn riser_tension_lb(&self) -> f64 {
        self.tensions_lb.first().copied().unwrap_or(0.0)
    }
}

/// Samples in time order and the events of a run.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct Timeline {
    /// Samples, strictly increasing in time.
    pub samples: Vec<Sample>,
    /// Events in the order they happened.
    pub events: Vec<Event>,
}

impl Timeline {
    /// Index of the last sample at or before `t_s` (the first sample before the start).
    pub fn index_at(&self, t_s: f64) -> Option<usize> {
        if self.samples.is_empty() {
            return None;
        }
        Some(
            self.samples
                .partition_point(|s| s.t_s <= t_s)
                .saturating_sub(1),
        )
    }

    /// The sample nearest to `t_s` (the earlier one on a tie).
    pub fn nearest(&self, t_s: f64) -> Option<&Sample> {
        let i = self.index_at(t_s)?;
        let next = self.samples.get(i + 1);
        match next {
            Some(n) if (n.t_s - t_s) < (t_s - self.samples[i].t_s) => Some(n),
            _ => Some(&self.samples[i]),
        }
    }
}
