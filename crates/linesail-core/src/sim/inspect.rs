//! Readings of one body at one recorded instant: a chain node, a segment, the bag or the
//! pilot parachute, as the app shows them when the pointer is over it (docs/guide/app.md,
//! "Inspecting the chain"). Everything is read off the sample and the model; nothing is
//! stepped again.

use super::timeline::{EventKind, Sample, Timeline};
use crate::model::{aero, Model, SegmentClass};
use glam::DVec2;

/// A chain node at one instant.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct NodeReading {
    /// Its index j, 1..=M (1 next to the forebody, M the vent).
    pub node: usize,
    /// Line (1..=n_L, the skirt last) or canopy (n_L+1..=M).
    pub class: SegmentClass,
    /// When it left the bag, s (the end of the step it left in).
    pub deployed_s: Option<f64>,
    /// Its speed relative to the forebody, ft/s.
    pub speed_ft_s: f64,
    /// The crossflow Mach number at it: its velocity through the still air normal to the
    /// chord through its two neighbours (the forebody, the bag's mouth at the ends), over
    /// the speed of sound.
    pub crossflow_mach: f64,
}

/// A segment at one instant.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SegmentReading {
    /// Its index i, 0..=k: from node i to node i+1 (segment 0 is the riser from the
    /// forebody; segment k ends at the bag).
    pub segment: usize,
    /// Line or canopy.
    pub class: SegmentClass,
    /// Its tension at the start of the step that ended at the sample, lb.
    pub tension_lb: f64,
    /// Its strain, length over rest length less one (`None` for segment k, paying out
    /// of the bag, whose rest length the sample does not keep).
    pub strain: Option<f64>,
}

/// The bag at one instant.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BagReading {
    /// Weight of the line and canopy still packed in it, lb.
    pub packed_lb: f64,
    /// That as a fraction of the whole chain's (1 at t = 0, 0 at canopy stretch).
    pub packed_fraction: f64,
}

/// The pilot parachute at one instant.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PilotReading {
    /// Its drag, lb: (rho/2) V^2 CDS at its speed through the air, with the drag area the
    /// step uses at that Mach number and time (`pilot.fill_time_s` ramp included).
    pub drag_lb: f64,
    /// Its Mach number.
    pub mach: f64,
}

/// The end of the chain at the bag: a body bag's mouth, else the bag.
fn chain_end(s: &Sample) -> DVec2 {
    s.bag_body.map_or(s.bag_pos, |b| b.mouth(s.bag_pos))
}

/// The position of chain node `j` (0: the forebody; k+1: the chain's end at the bag).
fn position(s: &Sample, j: usize) -> DVec2 {
    match j {
        0 => s.forebody_pos,
        j if j <= s.nodes.len() => s.nodes[j - 1],
        _ => chain_end(s),
    }
}

/// Node `j` (1..=k) of `sample`, a sample of `timeline` of `model`'s case; `None` when it is
/// not deployed at that instant or the sample has no velocities.
pub fn node(model: &Model, timeline: &Timeline, s: &Sample, j: usize) -> Option<NodeReading> {
    if j == 0 || j > s.nodes.len() {
        return None;
    }
    let v = *s.node_vels.get(j - 1)?;
    let chord = position(s, j + 1) - position(s, j - 1);
    let t = chord.try_normalize().unwrap_or(DVec2::X);
    let normal = v - v.dot(t) * t;
    let deployed_s = timeline
        .events
        .iter()
        .find(|e| {
            e.node == j
                && matches!(
                    e.kind,
                    EventKind::Deploy
                        | EventKind::TieBreak { .. }
                        | EventKind::LineStretch
                        | EventKind::CanopyStretch
                )
        })
        .map(|e| e.t_s);
    Some(NodeReading {
        node: j,
        class: if j <= model.n_lines {
            SegmentClass::Line
        } else {
            SegmentClass::Canopy
        },
        deployed_s,
        speed_ft_s: (v - s.forebody_vel).length(),
        crossflow_mach: normal.length() / model.air.a_ft_s,
    })
}

/// Segment `i` (0..=k) of `sample`; `None` when it is not out at that instant.
pub fn segment(model: &Model, s: &Sample, i: usize) -> Option<SegmentReading> {
    let tension_lb = *s.tensions_lb.get(i)?;
    let k = s.nodes.len();
    let strain = (i < k).then(|| {
        let length = (position(s, i + 1) - position(s, i)).length();
        length / model.constants(i).elastic.s0_ft - 1.0
    });
    Some(SegmentReading {
        segment: i,
        class: model.class_of(i.min(model.m.saturating_sub(1))),
        tension_lb,
        strain,
    })
}

/// The bag of `sample`.
pub fn bag(model: &Model, s: &Sample) -> BagReading {
    let packed = (s.bag_mass_slug - model.bag_mass_slug).max(0.0);
    BagReading {
        packed_lb: packed * crate::units::G0_FT_S2,
        packed_fraction: if model.chain_mass_slug > 0.0 {
            (packed / model.chain_mass_slug).clamp(0.0, 1.0)
        } else {
            0.0
        },
    }
}

/// The pilot parachute of `sample`; `None` once released, or when the sample has no
/// velocities.
pub fn pilot(model: &Model, s: &Sample) -> Option<PilotReading> {
    let v = s.pilot_vel?;
    let mach = v.length() / model.air.a_ft_s;
    let cds = model.pilot_cds_at(mach, s.t_s);
    Some(PilotReading {
        drag_lb: aero::drag(model.air.rho_slug_ft3, v, cds).length(),
        mach,
    })
}
