//! Measured data to hold the model against: digitised film points, measured time histories
//! and event times, read from one CSV format ([`parse::from_csv`]) and compared with a
//! recorded run ([`compare::compare`]).
//!
//! # The file
//!
//! A CSV file whose first line that is not a comment (`#` starts a comment line) is the
//! header. The columns, in any order and any subset (`t_s` is required):
//!
//! | column | unit | what |
//! |---|---|---|
//! | `t_s` | s | time from the start of the deployment (every row) |
//! | `x_ft`, `y_ft` | ft | a digitised film point in the forebody frame (both or neither) |
//! | `node` | | which body the point is: `bag`, `L1`..`L<n_L>` (line node), `C1`..`C<n_C>` (canopy node); empty: any point of the chain |
//! | `separation_ft` | ft | measured separation distance, forebody to bag |
//! | `separation_speed_ft_s` | ft/s | measured separation speed |
//! | `riser_tension_lb` | lb | measured riser tension |
//! | `event` | | `line_stretch` or `canopy_stretch`: the row's `t_s` is the event's time |
//! | `band_s` | s | the event time's uncertainty, half-width (default 0) |
//!
//! A row holds a film point, measured values, or both; or one event (then only `t_s`,
//! `event` and `band_s`). Film points with the same `t_s` form one film frame. Empty cells
//! are absent values.

pub mod compare;
pub mod parse;

pub use compare::{compare, Comparison};
pub use parse::{from_csv, DataError};

use crate::sim::Sample;
use serde::Serialize;

/// The columns a data file may have, in the order linesail writes them.
pub const COLUMNS: [&str; 9] = [
    "t_s",
    "x_ft",
    "y_ft",
    "node",
    "separation_ft",
    "separation_speed_ft_s",
    "riser_tension_lb",
    "event",
    "band_s",
];

/// Which body a film point shows.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub enum NodeLabel {
    /// The deployment bag.
    Bag,
    /// Line node i (1..=n_L), counted from the forebody.
    Line(usize),
    /// Canopy node i (1..=n_C), counted from the skirt.
    Canopy(usize),
}

impl std::fmt::Display for NodeLabel {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            NodeLabel::Bag => write!(f, "bag"),
            NodeLabel::Line(i) => write!(f, "L{i}"),
            NodeLabel::Canopy(i) => write!(f, "C{i}"),
        }
    }
}

/// One digitised point.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct FilmPoint {
    /// Position in the forebody frame, ft (x along the flight direction, y up).
    pub x_ft: f64,
    /// ft.
    pub y_ft: f64,
    /// The body it shows (`None`: some point of the chain).
    pub node: Option<NodeLabel>,
    /// The file's line it came from, for messages.
    pub line: usize,
}

/// The points digitised from one film frame.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FilmFrame {
    /// The frame's time, s.
    pub t_s: f64,
    /// Its points, in file order.
    pub points: Vec<FilmPoint>,
}

/// A measured time history's quantity.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub enum Channel {
    /// Separation distance, forebody to bag, ft.
    Separation,
    /// Separation speed, ft/s.
    SeparationSpeed,
    /// Riser tension, lb.
    RiserTension,
}

impl Channel {
    /// Every channel, in column order.
    pub const ALL: [Channel; 3] = [
        Channel::Separation,
        Channel::SeparationSpeed,
        Channel::RiserTension,
    ];

    /// The data file's column.
    pub fn column(self) -> &'static str {
        match self {
            Channel::Separation => "separation_ft",
            Channel::SeparationSpeed => "separation_speed_ft_s",
            Channel::RiserTension => "riser_tension_lb",
        }
    }

    /// Its name and unit, for tables.
    pub fn label(self) -> &'static str {
        match self {
            Channel::Separation => "separation distance, ft",
            Channel::SeparationSpeed => "separation speed, ft/s",
            Channel::RiserTension => "riser tension, lb",
        }
    }

    /// The model's value in a sample. Riser tension is the telemetry-filtered one where the
    /// case has a filter (a load cell's reading), else the raw one.
    pub fn model(self, s: &Sample) -> f64 {
        match self {
            Channel::Separation => s.separation_ft,
            Channel::SeparationSpeed => s.separation_speed_ft_s,
            Channel::RiserTension => s
                .riser_tension_filtered_lb
                .unwrap_or_else(|| s.riser_tension_lb()),
        }
    }
}

/// One measured time history: (t, value) in time order.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct History {
    /// What it measures.
    pub channel: Channel,
    /// (s, the channel's unit), sorted by time.
    pub points: Vec<[f64; 2]>,
}

/// An event the data times.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub enum EventName {
    /// The skirt node leaves the bag.
    LineStretch,
    /// The vent node leaves the bag.
    CanopyStretch,
}

impl EventName {
    /// The data file's spelling.
    pub fn key(self) -> &'static str {
        match self {
            EventName::LineStretch => "line_stretch",
            EventName::CanopyStretch => "canopy_stretch",
        }
    }
}

/// A measured event time.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct MeasuredEvent {
    /// Which event.
    pub name: EventName,
    /// Its time, s.
    pub t_s: f64,
    /// Half-width of its uncertainty, s (0: none given).
    pub band_s: f64,
}

/// A whole data file.
#[derive(Debug, Clone, PartialEq, Default, Serialize)]
pub struct Measured {
    /// The file's name, for titles and messages.
    pub name: String,
    /// Film frames, in time order.
    pub frames: Vec<FilmFrame>,
    /// The measured histories present, in [`Channel::ALL`] order.
    pub histories: Vec<History>,
    /// The measured events, in file order.
    pub events: Vec<MeasuredEvent>,
}

impl Measured {
    /// The film frame nearest in time to `t_s` (the earlier on a tie).
    pub fn nearest_frame(&self, t_s: f64) -> Option<&FilmFrame> {
        let i = self.frames.partition_point(|f| f.t_s <= t_s);
        let before = i.checked_sub(1).map(|k| &self.frames[k]);
        let after = self.frames.get(i);
        match (before, after) {
            (Some(b), Some(a)) => Some(if a.t_s - t_s < t_s - b.t_s { a } else { b }),
            (b, a) => b.or(a),
        }
    }

    /// The measured history of `channel`, if the file has one.
    pub fn history(&self, channel: Channel) -> Option<&History> {
        self.histories.iter().find(|h| h.channel == channel)
    }

    /// The measured time of `name`, if the file has one.
    pub fn event(&self, name: EventName) -> Option<&MeasuredEvent> {
        self.events.iter().find(|e| e.name == name)
    }

    /// Every film point, for counts.
    pub fn point_count(&self) -> usize {
        self.frames.iter().map(|f| f.points.len()).sum()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn frames(ts: &[f64]) -> Measured {
        Measured {
            frames: ts
                .iter()
                .map(|&t_s| FilmFrame {
                    t_s,
                    points: vec![],
                })
                .collect(),
            ..Default::default()
        }
    }

    #[test]
    fn the_nearest_frame_is_nearest_in_time_and_the_earlier_on_a_tie() {
        let m = frames(&[0.1, 0.2, 0.4]);
        let at = |t: f64| m.nearest_frame(t).unwrap().t_s;
        assert_eq!(at(0.0), 0.1);
        assert_eq!(at(0.14), 0.1);
        assert_eq!(at(0.16), 0.2);
        assert_eq!(at(0.3), 0.2, "a tie goes to the earlier frame");
        assert_eq!(at(0.31), 0.4);
        assert_eq!(at(9.0), 0.4);
        assert!(frames(&[]).nearest_frame(0.1).is_none());
    }
}
