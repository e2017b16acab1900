//! The loads a designer sizes lines and attachments to, from every step's tensions: the
//! snatch load in a window after line stretch and after canopy stretch, the tension envelope
//! along the chain with its margins against strength, each raw and, where the case asks,
//! through the telemetry filter (a load cell's bandwidth; `crate::signal`).

use crate::model::Model;
use crate::signal::ZeroPhaseLowPass;
use serde::Serialize;
use std::borrow::Cow;

/// A largest load and when it came.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Peak {
    /// The load, lb.
    pub lb: f64,
    /// Its time, s (the end of the step whose start-of-step tension it is).
    pub t_s: f64,
}

/// The smallest margin along the chain.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Margin {
    /// Margin of safety, strength over load minus 1 (0: the load reaches the strength;
    /// negative: it exceeds it).
    pub margin: f64,
    /// The segment (0: the riser at the forebody; line segments 0..n_L-1, canopy n_L..M-1).
    pub segment: usize,
    /// Load per member there, lb: per line on a line segment, the whole bundle on the canopy.
    pub load_per_member_lb: f64,
    /// Strength per member, lb: a line's rated strength, the canopy's total strength.
    pub strength_per_member_lb: f64,
    /// The load there is a lone peak ([`lone_peaks`]): one segment's, which its
    /// neighbours do not carry, so a snap of the lumped chain rather than a load of the
    /// line (docs/model/loads.md, "Lone peaks"); the filtered margin is the one to size to.
    pub lone_peak: bool,
}

impl Margin {
    /// The margin and where, in words: "+0.25 at segment 10 (per line: 3200 lb against
    /// 4000 lb)". `line_segments` is n_L: segments below it are line segments.
    /// A lone peak adds so: "..., a lone peak: one segment's, size to the filtered margin".
    pub fn describe(&self, line_segments: usize) -> String {
        format!(
            "{:+.2} at segment {} ({}: {:.0} lb against {:.0} lb){}",
            self.margin,
            self.segment,
            if self.segment < line_segments {
                "per line"
            } else {
                "canopy"
            },
            self.load_per_member_lb,
            self.strength_per_member_lb,
            if self.lone_peak {
                ", a lone peak: one segment's, size to the filtered margin"
            } else {
                ""
            }
        )
    }
}

/// One reading of the loads (raw, or through the filter).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct LoadSet {
    /// Largest riser (segment 0) tension before canopy stretch.
    pub peak_riser: Peak,
    /// Largest riser tension in the window after line stretch (`None` if not reached).
    pub line_stretch_snatch: Option<Peak>,
    /// Largest riser tension in the window after canopy stretch (`None` if not reached).
    pub canopy_stretch_snatch: Option<Peak>,
    /// Largest tension of each segment 0..M-1 before canopy stretch, lb.
    pub envelope_lb: Vec<f64>,
    /// Each segment's margin against its strength (`None`: never loaded, that is never
    /// above [`UNLOADED_FRACTION`] of its strength).
    pub margins: Vec<Option<f64>>,
    /// The smallest of them, and where (`None` if no segment was loaded).
    pub smallest_margin: Option<Margin>,
    /// The segments whose largest tension is a lone peak ([`lone_peaks`]), in order.
    pub lone_peaks: Vec<usize>,
}

/// The loads of a run.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Loads {
    /// The snatch window after each event, s.
    pub snatch_window_s: f64,
    /// The telemetry filter's cut-off, Hz (`None`: off).
    pub filter_hz: Option<f64>,
    /// The loads as the steps give them.
    pub raw: LoadSet,
    /// The same through the filter (`None` when it is off).
    pub filtered: Option<LoadSet>,
}

/// Every step's tensions, kept for the loads. Step `s` (1-based) stores the tensions at its
/// start, stamped with its end time `s dt`, as the run's peak riser tension is.
#[derive(Debug, Clone, Default)]
pub struct LoadRecorder {
    /// Riser tension of every step, lb.
    riser: Vec<f64>,
    /// Every segment's tension from its first step on, lb, kept only when the case filters
    /// (f32: the histories are step x segment long; the filter is far coarser than f32).
    segments: Option<Vec<(usize, Vec<f32>)>>,
    line_stretch_step: Option<usize>,
    canopy_stretch_step: Option<usize>,
    /// The filtered riser record and the length of the record it was filtered from (the
    /// summary and the timeline both want it once the run is over).
    filtered_riser: std::cell::OnceCell<(usize, Vec<f64>)>,
}

impl LoadRecorder {
    /// A recorder for `model`'s run.
    pub fn new(model: &Model) -> Self {
        Self {
            riser: Vec::new(),
            segments: model.load_filter.map(|_| Vec::with_capacity(model.m)),
            ..Self::default()
        }
    }

    /// Takes the start-of-step tensions of the step just taken.
    pub fn record(&mut self, tensions: &[f64]) {
        let step = self.riser.len(); // 0-based index of this step
        self.riser.push(tensions.first().copied().unwrap_or(0.0));
        if let Some(segs) = &mut self.segments {
            while segs.len() < tensions.len() {
                segs.push((step, Vec::new()));
            }
            for (seg, &t) in segs.iter_mut().zip(tensions) {
                seg.1.push(t as f32);
            }
        }
    }

    /// The step just recorded ended in line stretch.
    pub fn mark_line_stretch(&mut self) {
        self.line_stretch_step = self.riser.len().checked_sub(1);
    }

    /// The step just recorded ended in canopy stretch.
    pub fn mark_canopy_stretch(&mut self) {
        self.canopy_stretch_step = self.riser.len().checked_sub(1);
    }

    /// Steps recorded since canopy stretch (the run-on so far).
    pub fn steps_past_canopy_stretch(&self) -> Option<usize> {
        self.canopy_stretch_step.map(|s| self.riser.len() - 1 - s)
    }

    /// The loads, raw and filtered, given the raw envelope the run kept before canopy
    /// stretch.
    pub fn loads(&self, model: &Model, raw_envelope_lb: &[f64]) -> Loads {
        let dt = model.dt_s;
        let window = model.run_on_steps as usize;
        // Steps up to and including canopy stretch count for the peaks and the envelope.
        let deploying = self.canopy_stretch_step.map_or(self.riser.len(), |s| s + 1);
        let set = |riser: &[f64], envelope: Vec<f64>| {
            let margins = margins(model, &envelope);
            let lone = lone_peaks(&envelope);
            LoadSet {
                peak_riser: peak_in(riser, 0, deploying, dt).unwrap_or(Peak { lb: 0.0, t_s: 0.0 }),
                line_stretch_snatch: self
                    .line_stretch_step
                    .and_then(|s| peak_in(riser, s + 1, s + 1 + window, dt)),
                canopy_stretch_snatch: self
                    .canopy_stretch_step
                    .and_then(|s| peak_in(riser, s + 1, s + 1 + window, dt)),
                smallest_margin: smallest_margin(model, &envelope, &margins, &lone),
                margins,
                lone_peaks: lone,
                envelope_lb: envelope,
            }
        };
        let raw = set(&self.riser, raw_envelope_lb.to_vec());
        let filtered = model.load_filter.map(|f| {
            let riser = self.filtered_riser(&f);
            let mut envelope = vec![0.0; model.m];
            for (seg, (start, hist)) in self.segments.iter().flatten().enumerate() {
                if seg >= model.m {
                    break;
                }
                let x: Vec<f64> = hist.iter().map(|&v| f64::from(v)).collect();
                let y = f.apply(&x);
                let end = deploying.saturating_sub(*start).min(y.len());
                envelope[seg] = y[..end].iter().copied().fold(0.0, f64::max);
            }
            set(&riser, envelope)
        });
        Loads {
            snatch_window_s: model.snatch_window_s,
            filter_hz: model.filter_hz,
            raw,
            filtered,
        }
    }

    /// The filtered riser tension at each of these end-of-step times, lb (`None` when the
    /// case does not filter).
    pub fn filtered_riser_at(&self, model: &Model, times_s: &[f64]) -> Option<Vec<f64>> {
        let f = model.load_filter?;
        let riser = self.filtered_riser(&f);
        Some(
            times_s
                .iter()
                .map(|&t| {
                    let step = (t / model.dt_s).round() as usize;
                    // A sample at t = 0 has no step before it: the first step's tension.
                    riser.get(step.saturating_sub(1)).copied().unwrap_or(0.0)
                })
                .collect(),
        )
    }
}

impl LoadRecorder {
    /// The riser record through `f`. The first call keeps its result, and later calls on a
    /// record of the same length reuse it (the summary and the finished timeline both want
    /// it); a record that has grown since, as for a summary taken mid-run, is filtered anew.
    fn filtered_riser(&self, f: &ZeroPhaseLowPass) -> Cow<'_, [f64]> {
        let n = self.riser.len();
        let (len, y) = self
            .filtered_riser
            .get_or_init(|| (n, f.apply(&self.riser)));
        if *len == n {
            Cow::Borrowed(y)
        } else {
            Cow::Owned(f.apply(&self.riser))
        }
    }
}

/// The largest of `x[from..to]` (clipped to the record) as a peak stamped with its step's
/// end time; `None` for an empty range.
pub fn peak_in(x: &[f64], from: usize, to: usize, dt_s: f64) -> Option<Peak> {
    let to = to.min(x.len());
    (from < to).then(|| {
        let (i, lb) = x[from..to]
            .iter()
            .enumerate()
            .fold((0, f64::MIN), |a, (i, &v)| if v > a.1 { (i, v) } else { a });
        Peak {
            lb,
            t_s: (from + i + 1) as f64 * dt_s,
        }
    })
}

/// The largest load, as a fraction of a segment's strength, at which the segment counts as
/// never loaded: its margin is `None` rather than a figure of a million or more. A segment
/// that only ever sits at its rest length carries the rounding of its strain (1e-8 lb, a
/// "margin" of 1e12), which is no load a designer sizes to (docs/model/loads.md,
/// "Margins").
pub const UNLOADED_FRACTION: f64 = 1e-6;

/// Each segment's margin of safety against its strength, strength over load minus 1;
/// `None` where the segment never carried more than [`UNLOADED_FRACTION`] of its strength.
pub fn margins(model: &Model, envelope_lb: &[f64]) -> Vec<Option<f64>> {
    envelope_lb
        .iter()
        .zip(&model.strength_lb)
        .map(|(&load, &strength)| {
            (load > UNLOADED_FRACTION * strength).then(|| strength / load - 1.0)
        })
        .collect()
}

/// How many times the median of its neighbours' peaks a segment's peak must exceed to be a
/// lone peak.
pub const LONE_PEAK_RATIO: f64 = 1.5;

/// The segments whose largest tension stands more than [`LONE_PEAK_RATIO`] times above the
/// median of the largest tensions of the three segments on each side (fewer at the chain's
/// ends; the median of an even count is the mean of the middle two). A line carries a snap
/// as a wave that loads its neighbours within a few steps, so a load that stands alone is
/// the lumped chain's, not the line's (docs/model/loads.md, "Lone peaks").
pub fn lone_peaks(envelope_lb: &[f64]) -> Vec<usize> {
    (0..envelope_lb.len())
        .filter(|&j| {
            neighbours_median(envelope_lb, j).is_some_and(|m| envelope_lb[j] > LONE_PEAK_RATIO * m)
        })
        .collect()
}

/// The median of the largest tensions of the three segments on each side of segment `j`
/// (fewer at the chain's ends; the mean of the middle two of an even count), lb; `None`
/// for a chain of one segment.
pub fn neighbours_median(envelope_lb: &[f64], j: usize) -> Option<f64> {
    let mut near: Vec<f64> = (j.saturating_sub(3)..(j + 4).min(envelope_lb.len()))
        .filter(|&i| i != j)
        .map(|i| envelope_lb[i])
        .collect();
    near.sort_by(f64::total_cmp);
    let k = near.len();
    match k {
        0 => None,
        _ if k % 2 == 1 => Some(near[k / 2]),
        _ => Some(0.5 * (near[k / 2 - 1] + near[k / 2])),
    }
}

/// The smallest of `margins` (each segment's, from [`margins`]) and where, marked when
/// that segment is among `lone` ([`lone_peaks`]).
fn smallest_margin(
    model: &Model,
    envelope_lb: &[f64],
    margins: &[Option<f64>],
    lone: &[usize],
) -> Option<Margin> {
    margins
        .iter()
        .enumerate()
        .filter_map(|(j, m)| m.map(|m| (j, m)))
        .fold(None, |best: Option<(usize, f64)>, (j, m)| match best {
            Some((_, b)) if b <= m => best,
            _ => Some((j, m)),
        })
        .map(|(segment, margin)| {
            let n = model.members[segment];
            Margin {
                margin,
                segment,
                load_per_member_lb: envelope_lb[segment] / n,
                strength_per_member_lb: model.strength_lb[segment] / n,
                lone_peak: lone.contains(&segment),
            }
        })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_window_finds_its_peak_and_stamps_it_with_the_step_end() {
        let x = [1.0, 5.0, 2.0, 9.0, 3.0, 7.0, 4.0];
        // Steps 3..5 (0-based 2, 3, 4): the 9 at index 3 is step 4, ending at 4 dt.
        assert_eq!(peak_in(&x, 2, 5, 0.5), Some(Peak { lb: 9.0, t_s: 2.0 }));
        // Clipped at the record's end, empty past it.
        assert_eq!(peak_in(&x, 5, 50, 1.0), Some(Peak { lb: 7.0, t_s: 6.0 }));
        assert_eq!(peak_in(&x, 7, 9, 1.0), None);
    }

    #[test]
    fn a_lone_peak_stands_over_half_as_high_again_as_its_neighbours_median() {
        let mut e = vec![100.0; 20];
        // Segment 5 stands over 1.5 times above its neighbours' 100, segment 9 exactly 1.5
        // times (not lone).
        e[5] = 151.0;
        e[9] = 150.0;
        // Two tall neighbours side by side: each has the other among its six, whose median
        // is then still 100.
        e[14] = 400.0;
        e[15] = 380.0;
        // At the end, the neighbours it has: segments 1, 2 and 3, against 200.
        e[0] = 200.0;
        assert_eq!(lone_peaks(&e), vec![0, 5, 14, 15]);
        assert_eq!(neighbours_median(&e, 0), Some(100.0));
        // Six neighbours of segment 12 (9, 10, 11, 13, 14, 15): 150, 100, 100, 100, 400,
        // 380, whose middle two are 100 and 150.
        assert_eq!(neighbours_median(&e, 12), Some(125.0));
        assert_eq!(neighbours_median(&[5.0], 0), None);
        // Five in a row: the inner three's neighbours' median is 400, the ends' 250, so
        // the ends stand out and the middle does not.
        let mut e = vec![100.0; 20];
        e[8..13].copy_from_slice(&[400.0; 5]);
        assert_eq!(lone_peaks(&e), vec![8, 12]);
    }

    #[test]
    fn margins_are_strength_over_load_minus_one_per_member() {
        let model = Model::new(&crate::case::builtin("f111").unwrap()).unwrap();
        let mut envelope = vec![0.0; model.m];
        envelope[3] = 48.0 * 2000.0; // 2000 lb a line against 4000: margin 1
        envelope[35] = 144_000.0 / 4.0; // a quarter of the canopy's strength: margin 3
        envelope[10] = 48.0 * 3200.0; // 3200 lb a line: margin 0.25, the smallest

        // A segment at its rest length carries only its strain's rounding: no margin.
        envelope[49] = 144_000.0 * 0.5e-6;
        envelope[20] = 48.0 * 4000.0 * 2e-6; // twice the floor: a (huge) margin
        let m = margins(&model, &envelope);
        assert_eq!(m[0], None);
        assert_eq!(m[49], None);
        assert!((m[20].unwrap() - 499_999.0).abs() < 1e-6);
        assert!((m[3].unwrap() - 1.0).abs() < 1e-12);
        assert!((m[35].unwrap() - 3.0).abs() < 1e-12);
        let s = smallest_margin(&model, &envelope, &m, &lone_peaks(&envelope)).unwrap();
        assert_eq!(s.segment, 10);
        // Segment 10 stands alone among unloaded neighbours: a lone peak.
        assert!(s.lone_peak);
        assert!((s.margin - 0.25).abs() < 1e-12);
        assert!((s.load_per_member_lb - 3200.0).abs() < 1e-9);
        assert_eq!(s.strength_per_member_lb, 4000.0);
        assert_eq!(
            s.describe(30),
            "+0.25 at segment 10 (per line: 3200 lb against 4000 lb), a lone peak: one \
             segment's, size to the filtered margin"
        );
        let chain = Margin {
            lone_peak: false,
            ..s
        };
        assert_eq!(
            chain.describe(30),
            "+0.25 at segment 10 (per line: 3200 lb against 4000 lb)"
        );
    }
}
