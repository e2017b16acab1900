//! A run's records as one flat list of `f64`s, for passing them between a Web Worker and the
//! page: the list is a `Float64Array` whose buffer is transferred, not copied, and it reads
//! back to the same bits (docs/guide/web.md, "Workers").
//!
//! Why not a serde format: the page's module has no room for a binary format's decoders of
//! these types (each derive instantiates its own), and serde skips the samples' node
//! velocities, which the inspector needs. Every type here is written field by field through
//! [`flat!`], which destructures and rebuilds the whole struct, so a field added to one of
//! them fails to compile until it is carried.
//!
//! The encoding: an `f64` as itself; an integer as its value (exact below 2^53); a `bool`
//! as 0 or 1; an `Option` as 0, or 1 and its value; a `Vec` as its length and its items; an
//! enum as its variant's index and the variant's fields.

use super::loads::{LoadSet, Loads, Margin, Peak};
use super::measures::Shape;
use super::run::{End, Summary};
use super::timeline::{BagPose, Event, EventKind, Sample};
use glam::DVec2;

/// Where a flat list does not read as the type asked for.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct FlatError(pub String);

impl std::fmt::Display for FlatError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "a run's record does not read back: {}", self.0)
    }
}

impl std::error::Error for FlatError {}

/// Reads a flat list from its start.
pub struct Reader<'a> {
    data: &'a [f64],
    at: usize,
}

impl Reader<'_> {
    fn next(&mut self) -> Result<f64, FlatError> {
        let x = self.data.get(self.at).copied().ok_or_else(|| {
            FlatError(format!(
                "it ends at {} numbers, short of its last field",
                self.at
            ))
        })?;
        self.at += 1;
        Ok(x)
    }

    fn count(&mut self) -> Result<usize, FlatError> {
        let x = self.next()?;
        if x >= 0.0 && x.fract() == 0.0 && x < 9.0e15 {
            Ok(x as usize)
        } else {
            Err(FlatError(format!(
                "number {} is {x}, where a count or an index belongs",
                self.at - 1
            )))
        }
    }
}

/// A type written as a flat list of numbers.
pub trait Flat: Sized {
    /// Appends `self` to `out`.
    fn put(&self, out: &mut Vec<f64>);
    /// Reads one value from `r`.
    fn take(r: &mut Reader<'_>) -> Result<Self, FlatError>;
}

/// `value` as a flat list.
pub fn encode<T: Flat>(value: &T) -> Vec<f64> {
    let mut out = Vec::new();
    value.put(&mut out);
    out
}

/// The value `data` holds, all of it.
pub fn decode<T: Flat>(data: &[f64]) -> Result<T, FlatError> {
    let mut r = Reader { data, at: 0 };
    let value = T::take(&mut r)?;
    if r.at != data.len() {
        return Err(FlatError(format!(
            "{} numbers are left over after {}",
            data.len() - r.at,
            r.at
        )));
    }
    Ok(value)
}

impl Flat for f64 {
    fn put(&self, out: &mut Vec<f64>) {
        out.push(*self);
    }
    fn take(r: &mut Reader<'_>) -> Result<Self, FlatError> {
        r.next()
    }
}

impl Flat for usize {
    fn put(&self, out: &mut Vec<f64>) {
        out.push(*self as f64);
    }
    fn take(r: &mut Reader<'_>) -> Result<Self, FlatError> {
        r.count()
    }
}

impl Flat for u64 {
    fn put(&self, out: &mut Vec<f64>) {
        out.push(*self as f64);
    }
    fn take(r: &mut Reader<'_>) -> Result<Self, FlatError> {
        r.count().map(|n| n as u64)
    }
}

impl Flat for bool {
    fn put(&self, out: &mut Vec<f64>) {
        out.push(if *self { 1.0 } else { 0.0 });
    }
    fn take(r: &mut Reader<'_>) -> Result<Self, FlatError> {
        match r.count()? {
            0 => Ok(false),
            1 => Ok(true),
            n => Err(FlatError(format!("{n} where a yes or no (0 or 1) belongs"))),
        }
    }
}

impl Flat for DVec2 {
    fn put(&self, out: &mut Vec<f64>) {
        out.extend([self.x, self.y]);
    }
    fn take(r: &mut Reader<'_>) -> Result<Self, FlatError> {
        Ok(DVec2::new(r.next()?, r.next()?))
    }
}

impl<T: Flat> Flat for Option<T> {
    fn put(&self, out: &mut Vec<f64>) {
        match self {
            None => out.push(0.0),
            Some(x) => {
                out.push(1.0);
                x.put(out);
            }
        }
    }
    fn take(r: &mut Reader<'_>) -> Result<Self, FlatError> {
        Ok(if bool::take(r)? {
            Some(T::take(r)?)
        } else {
            None
        })
    }
}

impl<T: Flat> Flat for Vec<T> {
    fn put(&self, out: &mut Vec<f64>) {
        self.len().put(out);
        for x in self {
            x.put(out);
        }
    }
    fn take(r: &mut Reader<'_>) -> Result<Self, FlatError> {
        let n = r.count()?;
        // A count larger than what is left is a broken list, not a request to allocate.
        if n > r.data.len() - r.at {
            return Err(FlatError(format!(
                "a list of {n} at number {} is longer than the record",
                r.at - 1
            )));
        }
        (0..n).map(|_| T::take(r)).collect()
    }
}

/// Writes and reads a struct field by field, in the order given: the destructuring and the
/// struct literal both name every field, so none can be forgotten.
macro_rules! flat {
    ($t:ident { $($f:ident),* $(,)? }) => {
        impl Flat for $t {
            fn put(&self, out: &mut Vec<f64>) {
                let $t { $($f),* } = self;
                $($f.put(out);)*
            }
            fn take(r: &mut Reader<'_>) -> Result<Self, FlatError> {
                Ok($t { $($f: Flat::take(r)?),* })
            }
        }
    };
}

impl Flat for End {
    fn put(&self, out: &mut Vec<f64>) {
        out.push(match self {
            End::CanopyStretch => 0.0,
            End::TEnd => 1.0,
        });
    }
    fn take(r: &mut Reader<'_>) -> Result<Self, FlatError> {
        match r.count()? {
            0 => Ok(End::CanopyStretch),
            1 => Ok(End::TEnd),
            n => Err(FlatError(format!("{n} is no run's end (0 or 1)"))),
        }
    }
}

impl Flat for EventKind {
    fn put(&self, out: &mut Vec<f64>) {
        match self {
            EventKind::Deploy => out.push(0.0),
            EventKind::TieBreak { tie_lb } => out.extend([1.0, *tie_lb]),
            EventKind::LineStretch => out.push(2.0),
            EventKind::CanopyStretch => out.push(3.0),
        }
    }
    fn take(r: &mut Reader<'_>) -> Result<Self, FlatError> {
        match r.count()? {
            0 => Ok(EventKind::Deploy),
            1 => Ok(EventKind::TieBreak { tie_lb: r.next()? }),
            2 => Ok(EventKind::LineStretch),
            3 => Ok(EventKind::CanopyStretch),
            n => Err(FlatError(format!("{n} is no event's kind (0 to 3)"))),
        }
    }
}

flat!(Event {
    t_s,
    kind,
    node,
    tension_lb
});
flat!(BagPose {
    angle_rad,
    length_ft,
    diameter_ft,
    pilot_pos,
    bridle_tension_lb
});
flat!(Shape {
    tortuosity,
    zigzag_rms_deg,
    zigzag_max_deg,
    odd_even_rms_deg,
    slack_fraction
});
flat!(Sample {
    t_s,
    deployed,
    forebody_pos,
    forebody_vel,
    bag_pos,
    bag_vel,
    bag_mass_slug,
    nodes,
    tensions_lb,
    separation_ft,
    separation_speed_ft_s,
    bow,
    overshoot_ft,
    shape,
    riser_tension_filtered_lb,
    bag_body,
    node_vels,
    pilot_vel
});
flat!(Peak { lb, t_s });
flat!(Margin {
    margin,
    segment,
    load_per_member_lb,
    strength_per_member_lb,
    lone_peak
});
flat!(LoadSet {
    peak_riser,
    line_stretch_snatch,
    canopy_stretch_snatch,
    envelope_lb,
    margins,
    smallest_margin,
    lone_peaks
});
flat!(Loads {
    snatch_window_s,
    filter_hz,
    raw,
    filtered
});
flat!(Summary {
    line_stretch_s,
    lines_taut_s,
    canopy_stretch_s,
    canopy_phase_s,
    end,
    peak_riser_tension_lb,
    peak_riser_tension_t_s,
    peak_tension_lb,
    peak_bridle_tension,
    max_bow,
    max_bow_t_s,
    max_overshoot_ft,
    max_overshoot_t_s,
    line_sail,
    line_sail_threshold_ft,
    line_segment_ft,
    shape_at_line_stretch,
    bag_speed_at_line_stretch_ft_s,
    bag_speed_at_canopy_stretch_ft_s,
    separation_speed_at_line_stretch_ft_s,
    separation_speed_at_canopy_stretch_ft_s,
    max_relative_speed_ft_s,
    runaway_bound_ft_s,
    dt_s,
    courant,
    steps,
    line_nodes,
    canopy_nodes,
    tie_breaks,
    events,
    loads
});

#[cfg(test)]
mod tests {
    use super::*;

    /// Bits, not values: a NaN must come back as the same NaN, and -0 as -0.
    fn bits(x: &[f64]) -> Vec<u64> {
        x.iter().map(|v| v.to_bits()).collect()
    }

    #[test]
    fn a_sailing_body_bag_run_reads_back_to_the_same_bits() {
        let mut case = crate::case::builtin("f111").unwrap();
        case.loads.filter_hz = Some(200.0);
        let run = crate::run(&case).unwrap();
        assert!(run.timeline.samples.iter().any(|s| s.bag_body.is_some()));
        assert!(run.summary.loads.filtered.is_some());
        let samples = encode(&run.timeline.samples);
        let back: Vec<Sample> = decode(&samples).unwrap();
        assert_eq!(back, run.timeline.samples);
        for (a, b) in back.iter().zip(&run.timeline.samples) {
            assert_eq!(
                a.node_vels, b.node_vels,
                "serde skips them; the list does not"
            );
        }
        assert_eq!(bits(&encode(&back)), bits(&samples));
        let summary = encode(&run.summary);
        let back: Summary = decode(&summary).unwrap();
        // The summary as the record writes it, byte for byte.
        assert_eq!(
            serde_json::to_string(&back).unwrap(),
            serde_json::to_string(&run.summary).unwrap()
        );
        assert_eq!(bits(&encode(&back)), bits(&summary));
        let events = encode(&run.timeline.events);
        assert_eq!(decode::<Vec<Event>>(&events).unwrap(), run.timeline.events);
    }

    #[test]
    fn a_broken_list_is_refused_with_where() {
        let summary = encode(
            &crate::run(&crate::case::builtin("ground").unwrap())
                .unwrap()
                .summary,
        );
        let short = decode::<Summary>(&summary[..summary.len() - 1]).unwrap_err();
        assert!(short.0.contains("short of its last field"), "{short}");
        let mut long = summary.clone();
        long.push(0.0);
        let e = decode::<Summary>(&long).unwrap_err();
        assert!(e.0.contains("1 numbers are left over"), "{e}");
        let e = decode::<Vec<f64>>(&[1e12, 1.0]).unwrap_err();
        assert!(e.0.contains("longer than the record"), "{e}");
        let e = decode::<bool>(&[0.5]).unwrap_err();
        assert!(e.0.contains("where a count or an index belongs"), "{e}");
    }
}
