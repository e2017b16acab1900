//! Inspecting the chain: what the pointer is over in the view (a node, a segment, the bag,
//! the pilot parachute), what the library reads of it at the time shown
//! ([`crate::sim::inspect`]), and its history for the plots once a click pins it
//! (docs/guide/app.md, "Inspecting the chain").

use crate::model::{Model, SegmentClass};
use crate::sim::{inspect, Sample, Timeline};
use crate::view::scene::Instant;
use crate::view::Mapping;
use eframe::egui::Pos2;

/// How near the pointer must be to a marker, points (a node's marker is 7 across).
pub const PICK_PT: f32 = 6.0;
/// How near the pointer must be to a segment, points.
pub const PICK_SEGMENT_PT: f32 = 4.0;

/// A body of the deployment the pointer can be over.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Pick {
    /// Chain node j (1..=k).
    Node(usize),
    /// Segment i (0..=k), from node i to node i+1.
    Segment(usize),
    /// The bag.
    Bag,
    /// The pilot parachute.
    Pilot,
}

/// What is under `pointer` in `inst` drawn by `map`: the nearest node within
/// [`PICK_PT`], else the pilot or the bag, else the nearest segment within
/// [`PICK_SEGMENT_PT`].
pub fn pick(inst: &Instant, map: &Mapping, pointer: Pos2) -> Option<Pick> {
    let near = |p: glam::DVec2| map.to_screen(p).distance(pointer);
    let nodes = inst.line_nodes.iter().chain(&inst.canopy_nodes);
    let best = nodes
        .enumerate()
        .map(|(i, &p)| (i + 1, near(p)))
        .min_by(|a, b| a.1.total_cmp(&b.1));
    if let Some((j, d)) = best {
        if d <= PICK_PT {
            return Some(Pick::Node(j));
        }
    }
    if near(inst.pilot) <= PICK_PT {
        return Some(Pick::Pilot);
    }
    let on_bag = match inst.bag_body {
        Some(b) => {
            let r = 0.5 * b.diameter_ft * map.scale;
            segment_distance(map.to_screen(b.mouth), map.to_screen(b.back), pointer)
                <= r as f32 + 2.0
        }
        None => near(inst.bag) <= PICK_PT,
    };
    if on_bag {
        return Some(Pick::Bag);
    }
    let chain: Vec<Pos2> = inst.chain().map(|p| map.to_screen(p)).collect();
    chain
        .windows(2)
        .enumerate()
        .map(|(i, w)| (i, segment_distance(w[0], w[1], pointer)))
        .filter(|&(_, d)| d <= PICK_SEGMENT_PT)
        .min_by(|a, b| a.1.total_cmp(&b.1))
        .map(|(i, _)| Pick::Segment(i))
}

/// Distance from `p` to the segment from `a` to `b`, points.
fn segment_distance(a: Pos2, b: Pos2, p: Pos2) -> f32 {
    let ab = b - a;
    let len2 = ab.length_sq();
    let t = if len2 > 0.0 {
        ((p - a).dot(ab) / len2).clamp(0.0, 1.0)
    } else {
        0.0
    };
    (a + t * ab).distance(p)
}

fn class_name(c: SegmentClass) -> &'static str {
    match c {
        SegmentClass::Line => "line",
        SegmentClass::Canopy => "canopy",
    }
}

/// The lines the tooltip shows for `pick` at sample `s` of `timeline`.
pub fn describe(model: &Model, timeline: &Timeline, s: &Sample, pick: Pick) -> Vec<String> {
    match pick {
        Pick::Node(j) => match inspect::node(model, timeline, s, j) {
            Some(r) => vec![
                format!("node {j} ({}) at {:.4} s", class_name(r.class), s.t_s),
                match r.deployed_s {
                    Some(t) => format!("out of the bag at {t:.4} s"),
                    None => "out of the bag: not recorded".into(),
                },
                format!("speed {:.1} ft/s relative to the forebody", r.speed_ft_s),
                format!("crossflow Mach {:.3}", r.crossflow_mach),
            ],
            None => vec![format!("node {j}: not out at {:.4} s", s.t_s)],
        },
        Pick::Segment(i) => match inspect::segment(model, s, i) {
            Some(r) => vec![
                format!("segment {i} ({}) at {:.4} s", class_name(r.class), s.t_s),
                format!("tension {:.0} lb", r.tension_lb),
                match r.strain {
                    Some(e) => format!("strain {:.3} %", 100.0 * e),
                    None => "strain: paying out of the bag".into(),
                },
            ],
            None => vec![format!("segment {i}: not out at {:.4} s", s.t_s)],
        },
        Pick::Bag => {
            let r = inspect::bag(model, s);
            vec![
                format!("bag at {:.4} s", s.t_s),
                format!(
                    "{:.2} lb still packed ({:.0} % of the chain)",
                    r.packed_lb,
                    100.0 * r.packed_fraction
                ),
            ]
        }
        Pick::Pilot => match inspect::pilot(model, s) {
            Some(r) => vec![
                format!("pilot parachute at {:.4} s", s.t_s),
                format!("drag {:.0} lb at Mach {:.3}", r.drag_lb, r.mach),
            ],
            None => vec!["pilot parachute: released".into()],
        },
    }
}

/// The history a pinned body adds to the plots: its name, unit and (t, value) points.
pub fn history(model: &Model, timeline: &Timeline, pick: Pick) -> (String, Vec<[f64; 2]>) {
    let points = |f: &dyn Fn(&Sample) -> Option<f64>| {
        timeline
            .samples
            .iter()
            .filter_map(|s| f(s).map(|v| [s.t_s, v]))
            .collect()
    };
    match pick {
        Pick::Node(j) => (
            format!("node {j} speed, ft/s"),
            points(&|s| inspect::node(model, timeline, s, j).map(|r| r.speed_ft_s)),
        ),
        Pick::Segment(i) => (
            format!("segment {i} tension, lb"),
            points(&|s| inspect::segment(model, s, i).map(|r| r.tension_lb)),
        ),
        Pick::Bag => (
            "bag packed weight, lb".into(),
            points(&|s| Some(inspect::bag(model, s).packed_lb)),
        ),
        Pick::Pilot => (
            "pilot drag, lb".into(),
            points(&|s| inspect::pilot(model, s).map(|r| r.drag_lb)),
        ),
    }
}
