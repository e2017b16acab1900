//! The model against measured data: distances to the digitised film points (the labelled
//! body where a point names one, else the nearest point of the deployed chain), the
//! difference from each measured history, and the event times beside the measured ones.

use super::{Channel, EventName, FilmFrame, Measured, NodeLabel};
use crate::case::Case;
use crate::sim::{EventKind, Sample, Timeline};
use glam::DVec2;
use serde::Serialize;

/// One film point against the model.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct PointFit {
    /// The digitised point, ft (forebody frame).
    pub measured: [f64; 2],
    /// The model's point it is measured against, ft (`None`: its label names a node the
    /// case does not have, so it is left out).
    pub model: Option<[f64; 2]>,
    /// The distance, ft.
    pub distance_ft: Option<f64>,
}

/// One film frame against the model's sample nearest to it.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FrameFit {
    /// The frame's time, s.
    pub t_s: f64,
    /// The time of the model's sample it is held against, s.
    pub model_t_s: f64,
    /// Its points.
    pub points: Vec<PointFit>,
    /// Root-mean-square distance over the points that have a model point, ft.
    pub rms_ft: Option<f64>,
}

/// One measured history against the model.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct HistoryFit {
    /// What is measured.
    pub channel: Channel,
    /// Points within the run.
    pub n: usize,
    /// Points outside the run (left out).
    pub outside: usize,
    /// Root-mean-square of model minus measured, the channel's unit (the model linear
    /// between its samples).
    pub rms: Option<f64>,
    /// Largest |model minus measured|.
    pub max_abs: Option<f64>,
    /// The largest measured value.
    pub measured_max: Option<f64>,
    /// The model's largest value over the same span of time.
    pub model_max: Option<f64>,
}

/// One measured event against the model's.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct EventFit {
    /// Which event.
    pub name: EventName,
    /// Measured time, s.
    pub measured_s: f64,
    /// Its uncertainty, s.
    pub band_s: f64,
    /// The model's time, s (`None`: not reached).
    pub model_s: Option<f64>,
}

impl EventFit {
    /// Model minus measured, s.
    pub fn error_s(&self) -> Option<f64> {
        self.model_s.map(|m| m - self.measured_s)
    }

    /// Whether the model's time is inside the measured band.
    pub fn within_band(&self) -> Option<bool> {
        self.error_s().map(|e| e.abs() <= self.band_s + 1e-12)
    }
}

/// The whole comparison.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Comparison {
    /// The data file's name.
    pub data: String,
    /// The film frames within the run.
    pub frames: Vec<FrameFit>,
    /// Film frames after the run's end (left out).
    pub frames_outside: usize,
    /// Points left out because their label names a node the case does not have.
    pub points_unmatched: usize,
    /// Root-mean-square distance over every point of every frame within the run, ft.
    pub rms_all_ft: Option<f64>,
    /// The measured histories.
    pub histories: Vec<HistoryFit>,
    /// The measured events.
    pub events: Vec<EventFit>,
}

impl Comparison {
    /// The fit of the frame with time `t_s` (as [`Measured::nearest_frame`] gives it).
    pub fn frame(&self, t_s: f64) -> Option<&FrameFit> {
        self.frames.iter().find(|f| f.t_s == t_s)
    }

    /// The comparison as (what, result) rows: the film over all frames, each measured
    /// history, each measured event. The command line prints them and the app's summary
    /// shows them, in the same words.
    pub fn rows(&self) -> Vec<(String, String)> {
        let mut rows = Vec::new();
        if !self.frames.is_empty() || self.frames_outside > 0 {
            let n: usize = self
                .frames
                .iter()
                .map(|f| f.points.iter().filter(|p| p.distance_ft.is_some()).count())
                .sum();
            let mut v = match self.rms_all_ft {
                Some(r) => format!(
                    "rms {r:.3} ft over {n} points in {} frames",
                    self.frames.len()
                ),
                None => "no point within the run".to_string(),
            };
            if self.frames_outside > 0 {
                v += &format!(
                    "; {} frames after the run's end left out",
                    self.frames_outside
                );
            }
            if self.points_unmatched > 0 {
                v += &format!(
                    "; {} points name nodes the case does not have",
                    self.points_unmatched
                );
            }
            rows.push(("film, all frames".to_string(), v));
        }
        for h in &self.histories {
            let v = match (h.rms, h.max_abs, h.measured_max, h.model_max) {
                (Some(r), Some(m), Some(a), Some(b)) => format!(
                    "rms {r:.4}, largest |model - measured| {m:.4} over {} points; largest: measured {a:.4}, model {b:.4}{}",
                    h.n,
                    if h.outside > 0 {
                        format!("; {} points outside the run", h.outside)
                    } else {
                        String::new()
                    }
                ),
                _ => format!("no point within the run ({} outside)", h.outside),
            };
            rows.push((h.channel.label().to_string(), v));
        }
        for e in &self.events {
            let name = e.name.key().replace('_', " ");
            let v = match (e.model_s, e.error_s(), e.within_band()) {
                (Some(m), Some(d), Some(inside)) => format!(
                    "measured {:.4} +- {:.4} s, model {m:.4} s ({:+.1} ms, {} the band)",
                    e.measured_s,
                    e.band_s,
                    d * 1000.0,
                    if inside { "inside" } else { "outside" }
                ),
                _ => format!(
                    "measured {:.4} +- {:.4} s, model: not reached",
                    e.measured_s, e.band_s
                ),
            };
            rows.push((name, v));
        }
        rows
    }
}

impl FrameFit {
    /// The frame's row: its rms distance and point count.
    pub fn row(&self) -> (String, String) {
        let n = self
            .points
            .iter()
            .filter(|p| p.distance_ft.is_some())
            .count();
        (
            format!("film frame {:.3} s", self.t_s),
            match self.rms_ft {
                Some(r) => format!(
                    "rms {r:.3} ft over {n} point{} (model at {:.4} s)",
                    if n == 1 { "" } else { "s" },
                    self.model_t_s
                ),
                None => "no point matches a node of the case".to_string(),
            },
        )
    }
}

fn rms(sq: impl Iterator<Item = f64>) -> Option<f64> {
    let (n, sum) = sq.fold((0usize, 0.0), |(n, s), x| (n + 1, s + x));
    (n > 0).then(|| (sum / n as f64).sqrt())
}

fn distance_to_segment(p: DVec2, a: DVec2, b: DVec2) -> (f64, DVec2) {
    let ab = b - a;
    let len2 = ab.length_squared();
    let u = if len2 > 0.0 {
        ((p - a).dot(ab) / len2).clamp(0.0, 1.0)
    } else {
        0.0
    };
    let q = a + u * ab;
    (p.distance(q), q)
}

/// The model's point for a film point in `s`, forebody frame: the labelled body (a node
/// still in the bag is at the bag's mouth), else the nearest point of the chain from the forebody
/// through the deployed nodes to the bag. `None`: the label names a node the case lacks.
pub fn model_point(
    p: DVec2,
    node: Option<NodeLabel>,
    s: &Sample,
    n_lines: usize,
    n_canopy: usize,
) -> Option<DVec2> {
    let rel = |q: DVec2| q - s.forebody_pos;
    // A body bag's point is its mouth, where the lines end, as its separation is measured
    // (docs/model/bag.md); a point bag's mouth is itself.
    let bag = s.bag_body.map_or(s.bag_pos, |b| b.mouth(s.bag_pos));
    let chain_node = |j: usize| {
        Some(if j <= s.nodes.len() {
            rel(s.nodes[j - 1])
        } else {
            rel(bag)
        })
    };
    match node {
        Some(NodeLabel::Bag) => Some(rel(bag)),
        Some(NodeLabel::Line(i)) if i <= n_lines => chain_node(i),
        Some(NodeLabel::Canopy(i)) if i <= n_canopy => chain_node(n_lines + i),
        Some(_) => None,
        None => {
            let chain: Vec<DVec2> = std::iter::once(DVec2::ZERO)
                .chain(s.nodes.iter().map(|&q| rel(q)))
                .chain(std::iter::once(rel(bag)))
                .collect();
            chain
                .windows(2)
                .map(|w| distance_to_segment(p, w[0], w[1]))
                .min_by(|a, b| a.0.total_cmp(&b.0))
                .map(|(_, q)| q)
        }
    }
}

/// A film frame against the model's sample nearest to it; `None` when the frame is after
/// the run's last sample.
pub fn frame_fit(frame: &FilmFrame, timeline: &Timeline, case: &Case) -> Option<FrameFit> {
    let end = timeline.samples.last()?.t_s;
    if frame.t_s > end + 1e-9 {
        return None;
    }
    let s = timeline.nearest(frame.t_s)?;
    let (n_l, n_c) = (case.lines.nodes as usize, case.canopy.nodes as usize);
    let points: Vec<PointFit> = frame
        .points
        .iter()
        .map(|fp| {
            let p = DVec2::new(fp.x_ft, fp.y_ft);
            let m = model_point(p, fp.node, s, n_l, n_c);
            PointFit {
                measured: [p.x, p.y],
                model: m.map(|m| [m.x, m.y]),
                distance_ft: m.map(|m| m.distance(p)),
            }
        })
        .collect();
    Some(FrameFit {
        t_s: frame.t_s,
        model_t_s: s.t_s,
        rms_ft: rms(points.iter().filter_map(|p| p.distance_ft).map(|d| d * d)),
        points,
    })
}

/// The model's value of `channel` at `t_s`, linear between samples; `None` outside the run.
pub fn model_at(timeline: &Timeline, channel: Channel, t_s: f64) -> Option<f64> {
    let first = timeline.samples.first()?;
    let last = timeline.samples.last()?;
    if t_s < first.t_s - 1e-12 || t_s > last.t_s + 1e-12 {
        return None;
    }
    let i = timeline.index_at(t_s)?;
    let a = &timeline.samples[i];
    let Some(b) = timeline.samples.get(i + 1) else {
        return Some(channel.model(a));
    };
    let w = ((t_s - a.t_s) / (b.t_s - a.t_s)).clamp(0.0, 1.0);
    Some(channel.model(a) + w * (channel.model(b) - channel.model(a)))
}

/// The model run (`timeline` of `case`) against `data`.
pub fn compare(data: &Measured, timeline: &Timeline, case: &Case) -> Comparison {
    let mut frames = Vec::new();
    let mut frames_outside = 0;
    for f in &data.frames {
        match frame_fit(f, timeline, case) {
            Some(fit) => frames.push(fit),
            None => frames_outside += 1,
        }
    }
    let all = frames.iter().flat_map(|f| &f.points);
    let points_unmatched = all.clone().filter(|p| p.model.is_none()).count();
    let rms_all_ft = rms(all.filter_map(|p| p.distance_ft).map(|d| d * d));

    let histories = data
        .histories
        .iter()
        .map(|h| {
            let pairs: Vec<(f64, f64, f64)> = h
                .points
                .iter()
                .filter_map(|&[t, v]| model_at(timeline, h.channel, t).map(|m| (t, v, m)))
                .collect();
            let span = pairs.first().zip(pairs.last()).map(|(a, b)| (a.0, b.0));
            let model_max = span.and_then(|(lo, hi)| {
                timeline
                    .samples
                    .iter()
                    .filter(|s| (lo..=hi).contains(&s.t_s))
                    .map(|s| h.channel.model(s))
                    .chain(pairs.iter().map(|p| p.2))
                    .reduce(f64::max)
            });
            HistoryFit {
                channel: h.channel,
                n: pairs.len(),
                outside: h.points.len() - pairs.len(),
                rms: rms(pairs.iter().map(|p| (p.2 - p.1).powi(2))),
                max_abs: pairs.iter().map(|p| (p.2 - p.1).abs()).reduce(f64::max),
                measured_max: pairs.iter().map(|p| p.1).reduce(f64::max),
                model_max,
            }
        })
        .collect();

    let model_event = |name: EventName| {
        let kind = match name {
            EventName::LineStretch => EventKind::LineStretch,
            EventName::CanopyStretch => EventKind::CanopyStretch,
        };
        timeline
            .events
            .iter()
            .find(|e| e.kind == kind)
            .map(|e| e.t_s)
    };
    let events = data
        .events
        .iter()
        .map(|e| EventFit {
            name: e.name,
            measured_s: e.t_s,
            band_s: e.band_s,
            model_s: model_event(e.name),
        })
        .collect();
    Comparison {
        data: data.name.clone(),
        frames,
        frames_outside,
        points_unmatched,
        rms_all_ft,
        histories,
        events,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sim::Sample;

    fn sample(t_s: f64, nodes: Vec<DVec2>, bag: DVec2, sep: f64) -> Sample {
        Sample {
            t_s,
            deployed: nodes.len(),
            forebody_pos: DVec2::new(100.0, 50.0),
            forebody_vel: DVec2::ZERO,
            bag_pos: DVec2::new(100.0, 50.0) + bag,
            bag_vel: DVec2::ZERO,
            bag_mass_slug: 1.0,
            nodes: nodes
                .into_iter()
                .map(|p| p + DVec2::new(100.0, 50.0))
                .collect(),
            tensions_lb: vec![10.0 * t_s],
            separation_ft: sep,
            separation_speed_ft_s: 0.0,
            bow: None,
            overshoot_ft: None,
            shape: None,
            riser_tension_filtered_lb: None,
            bag_body: None,
            node_vels: Vec::new(),
            pilot_vel: None,
        }
    }

    #[test]
    fn a_point_is_held_against_its_labelled_node_or_the_nearest_point_of_the_chain() {
        // Forebody at the origin, line nodes at (-1, 0) and (-2, 0), bag at (-2, -2).
        let s = sample(
            0.1,
            vec![DVec2::new(-1.0, 0.0), DVec2::new(-2.0, 0.0)],
            DVec2::new(-2.0, -2.0),
            2.8,
        );
        let at = |p: DVec2, n| model_point(p, n, &s, 2, 3);
        assert_eq!(
            at(DVec2::ZERO, Some(NodeLabel::Bag)),
            Some(DVec2::new(-2.0, -2.0))
        );
        assert_eq!(
            at(DVec2::ZERO, Some(NodeLabel::Line(2))),
            Some(DVec2::new(-2.0, 0.0))
        );
        // A canopy node still packed is at the bag; one the case lacks has no point.
        assert_eq!(
            at(DVec2::ZERO, Some(NodeLabel::Canopy(1))),
            Some(DVec2::new(-2.0, -2.0))
        );
        assert_eq!(at(DVec2::ZERO, Some(NodeLabel::Line(3))), None);
        assert_eq!(at(DVec2::ZERO, Some(NodeLabel::Canopy(4))), None);
        // Unlabelled: the foot of the perpendicular on the nearest segment.
        assert_eq!(at(DVec2::new(-1.5, 0.7), None), Some(DVec2::new(-1.5, 0.0)));
        assert_eq!(
            at(DVec2::new(-2.5, -1.0), None),
            Some(DVec2::new(-2.0, -1.0))
        );
        assert_eq!(at(DVec2::new(1.0, 1.0), None), Some(DVec2::ZERO));
    }

    #[test]
    fn the_rms_and_the_history_differences_come_out_by_hand() {
        let case = crate::case::builtin("ground").unwrap();
        let tl = Timeline {
            samples: vec![
                sample(0.0, vec![], DVec2::new(-1.0, 0.0), 1.0),
                sample(0.1, vec![], DVec2::new(-3.0, 0.0), 3.0),
            ],
            events: vec![],
        };
        let text = "t_s,x_ft,y_ft,node,separation_ft,riser_tension_lb,event,band_s\n\
            0.1,-3,4,bag,,,,\n\
            0.1,-3,-2,bag,,,,\n\
            0.0,-1,1,bag,,,,\n\
            0.5,-9,0,bag,,,,\n\
            0.05,,,,2.5,,,\n\
            0.10,,,,2.0,1.0,,\n\
            0.50,,,,9.0,,,\n\
            0.2,,,,,,line_stretch,0.01\n";
        let data = super::super::from_csv(text, "t.csv").unwrap();
        let c = compare(&data, &tl, &case);
        assert_eq!(c.frames.len(), 2);
        assert_eq!(c.frames_outside, 1);
        // Frame 0.1: distances 4 and 2, rms sqrt(10); frame 0: distance 1.
        assert!((c.frame(0.1).unwrap().rms_ft.unwrap() - 10f64.sqrt()).abs() < 1e-12);
        assert_eq!(c.frame(0.0).unwrap().rms_ft, Some(1.0));
        assert!((c.rms_all_ft.unwrap() - (21.0f64 / 3.0).sqrt()).abs() < 1e-12);
        // Separation: model 2.0 at 0.05 (linear), 3.0 at 0.1; measured 2.5 and 2.0.
        let sep = &c.histories[0];
        assert_eq!((sep.n, sep.outside), (2, 1));
        assert!((sep.rms.unwrap() - ((0.25 + 1.0) / 2.0f64).sqrt()).abs() < 1e-12);
        assert_eq!(sep.max_abs, Some(1.0));
        assert_eq!(sep.measured_max, Some(2.5));
        assert_eq!(sep.model_max, Some(3.0));
        let riser = &c.histories[1];
        assert_eq!(riser.channel, Channel::RiserTension);
        assert_eq!(riser.rms, Some(0.0), "raw riser 10 t lb at 0.1 s is 1 lb");
        assert_eq!(c.events[0].model_s, None);
        assert_eq!(c.events[0].within_band(), None);
    }
}
