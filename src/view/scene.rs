//! What the deployment view shows, in the forebody frame (ft): one or several instants of a
//! recorded run, each with its chain, bag, pilot parachute and chord, and the forebody.

use super::frame::ViewBox;
use crate::case::Case;
use crate::measured::Measured;
use crate::sim::{EventKind, Outcome, Sample, Timeline};
use crate::units::rad;
use glam::DVec2;

/// How far behind a point bag the pilot parachute is drawn, ft (a point bag's pilot rides
/// on it; a body bag's is drawn where it is, on its bridle).
pub const PILOT_OFFSET_FT: f64 = 3.0;

/// A body bag (`bag.model: body`) as drawn: a capsule of its diameter from its mouth to
/// its back, ft from the forebody.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BagShape {
    /// The mouth, where the lines leave, ft.
    pub mouth: DVec2,
    /// The back, where the bridle pulls, ft.
    pub back: DVec2,
    /// Diameter, ft.
    pub diameter_ft: f64,
}

/// One instant of the run, ready to draw.
#[derive(Debug, Clone, PartialEq)]
pub struct Instant {
    /// Time, s.
    pub t_s: f64,
    /// Deployed line nodes (1..=min(k, n_L)), ft from the forebody.
    pub line_nodes: Vec<DVec2>,
    /// Deployed canopy nodes (n_L+1..=k), ft.
    pub canopy_nodes: Vec<DVec2>,
    /// Bag, ft.
    pub bag: DVec2,
    /// Pilot parachute, ft: on its bridle for a body bag, else drawn `PILOT_OFFSET_FT`
    /// downstream of the bag.
    pub pilot: DVec2,
    /// A body bag's shape (`None`: a point bag).
    pub bag_body: Option<BagShape>,
    /// Fraction of the chain's material still in the bag (0 at canopy stretch).
    pub packed_fraction: f64,
    /// Tensions of segments 0..=k, lb (segment i runs from chain point i to i+1 of
    /// [`Instant::chain`]).
    pub tensions_lb: Vec<f64>,
}

impl Instant {
    /// Strain of segment `i`, its length over its rest length less one (`None` for the
    /// segment paying out of the bag, and past the chain's end). `n_lines` and `s0_ft` are
    /// the scene's.
    pub fn strain(&self, i: usize, n_lines: usize, s0_ft: [f64; 2]) -> Option<f64> {
        let k = self.line_nodes.len() + self.canopy_nodes.len();
        if i >= k {
            return None;
        }
        let mut pts = self.chain().skip(i);
        let (a, b) = (pts.next()?, pts.next()?);
        let s0 = s0_ft[usize::from(i >= n_lines)];
        Some((b - a).length() / s0 - 1.0)
    }

    /// The chain from the forebody through every deployed node to the bag, ft.
    pub fn chain(&self) -> impl Iterator<Item = DVec2> + '_ {
        std::iter::once(DVec2::ZERO)
            .chain(self.line_nodes.iter().copied())
            .chain(self.canopy_nodes.iter().copied())
            .chain(std::iter::once(self.bag_body.map_or(self.bag, |b| b.mouth)))
    }
}

/// An event reached in the run, for the corner of the view.
#[derive(Debug, Clone, PartialEq)]
pub struct Milestone {
    /// "line stretch" or "canopy stretch".
    pub label: &'static str,
    /// When the run reached it, s (`None`: not reached).
    pub t_s: Option<f64>,
}

/// Everything the deployment view draws.
#[derive(Debug, Clone, PartialEq)]
pub struct Scene {
    /// The case's name.
    pub title: String,
    /// Angle of attack, deg: the forebody's axis.
    pub aoa_deg: f64,
    /// Forebody length and diameter, ft.
    pub forebody_length_ft: f64,
    /// Forebody diameter, ft.
    pub forebody_diameter_ft: f64,
    /// The stretched chain, lines and canopy, ft (it sizes the bag region).
    pub chain_length_ft: f64,
    /// Line segments n_L (segments 0..n_L-1 are line, the rest canopy).
    pub n_lines: usize,
    /// Rest length of a line and of a canopy segment, ft.
    pub segment_s0_ft: [f64; 2],
    /// The largest segment tension of the run up to the last instant shown, lb (the tension
    /// colouring's top: the chain's running envelope, as in the app's chain plot).
    pub peak_tension_lb: f64,
    /// The largest segment strain up to the last instant shown (the strain colouring's top).
    pub peak_strain: f64,
    /// The instants, in time order.
    pub instants: Vec<Instant>,
    /// Line stretch and canopy stretch.
    pub milestones: Vec<Milestone>,
    /// Time of the run's last sample, s.
    pub end_s: f64,
    /// Digitised film frames drawn over the model, the one nearest to each instant (see
    /// [`Scene::with_film`]).
    pub film: Vec<FilmShown>,
}

/// The film frame nearest to the instant shown, drawn with its own marker.
#[derive(Debug, Clone, PartialEq)]
pub struct FilmShown {
    /// The frame's time, s.
    pub t_s: f64,
    /// Its points in the forebody frame, ft.
    pub points: Vec<DVec2>,
}

/// A time that is not in the run.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("t = {t_s} s is outside the run, which covers 0 to {end_s:.4} s")]
pub struct OutsideRun {
    /// The time asked for, s.
    pub t_s: f64,
    /// The run's last sample, s.
    pub end_s: f64,
}

/// The largest strain of a sample's segments between deployed nodes (as
/// [`Instant::strain`]).
fn peak_strain(s: &Sample, n_lines: usize, s0_ft: [f64; 2]) -> f64 {
    let mut prev = s.forebody_pos;
    let mut peak: f64 = 0.0;
    for (i, &p) in s.nodes.iter().enumerate() {
        peak = peak.max((p - prev).length() / s0_ft[usize::from(i >= n_lines)] - 1.0);
        prev = p;
    }
    peak
}

fn instant(s: &Sample, n_lines: usize, chain_mass: f64, bag_mass: f64) -> Instant {
    let rel = |p: DVec2| p - s.forebody_pos;
    let nodes: Vec<DVec2> = s.nodes.iter().map(|&p| rel(p)).collect();
    let split = nodes.len().min(n_lines);
    let bag = rel(s.bag_pos);
    let air = s.bag_vel;
    let downstream = if air.length() > 1e-9 {
        -air.normalize()
    } else {
        DVec2::NEG_X
    };
    Instant {
        t_s: s.t_s,
        line_nodes: nodes[..split].to_vec(),
        canopy_nodes: nodes[split..].to_vec(),
        bag,
        pilot: s
            .bag_body
            .map_or(bag + PILOT_OFFSET_FT * downstream, |b| rel(b.pilot_pos)),
        bag_body: s.bag_body.map(|b| BagShape {
            mouth: rel(b.mouth(s.bag_pos)),
            back: rel(b.back(s.bag_pos)),
            diameter_ft: b.diameter_ft,
        }),
        packed_fraction: if chain_mass > 0.0 {
            ((s.bag_mass_slug - bag_mass) / chain_mass).clamp(0.0, 1.0)
        } else {
            0.0
        },
        tensions_lb: s.tensions_lb.clone(),
    }
}

impl Scene {
    /// The scene of `out` at `times` (s): each shows the sample nearest to it.
    pub fn at_times(out: &Outcome, times: &[f64]) -> Result<Self, OutsideRun> {
        Self::from_timeline(&out.case, &out.timeline, times)
    }

    /// The scene of a (possibly still growing) timeline of `case` at `times`.
    pub fn from_timeline(
        case: &Case,
        timeline: &Timeline,
        times: &[f64],
    ) -> Result<Self, OutsideRun> {
        let end_s = timeline.samples.last().map_or(0.0, |s| s.t_s);
        if timeline.samples.is_empty() {
            return Err(OutsideRun {
                t_s: times.first().copied().unwrap_or(0.0),
                end_s,
            });
        }
        let n_lines = case.lines.nodes as usize;
        // A body bag's pilot is a body of its own.
        let bag_mass = crate::units::slug_from_lb(match case.bag.model {
            crate::case::BagModel::Body => case.bag.weight_lb - case.pilot.weight_lb,
            crate::case::BagModel::Point => case.bag.weight_lb,
        });
        let first = &timeline.samples[0];
        let chain_mass = first.bag_mass_slug - bag_mass;
        let segment_s0_ft = [
            case.lines.length_ft / f64::from(case.lines.nodes.max(1)),
            case.canopy.length_ft / f64::from(case.canopy.nodes.max(1)),
        ];
        let mut instants = Vec::with_capacity(times.len());
        for &t in times {
            if !(t.is_finite() && (-1e-12..=end_s + 1e-12).contains(&t)) {
                return Err(OutsideRun { t_s: t, end_s });
            }
            let s = timeline.nearest(t).expect("a run has samples");
            instants.push(instant(s, n_lines, chain_mass, bag_mass));
        }
        // The samples up to the last instant shown: the colourings' running peak.
        let last = instants.iter().map(|i| i.t_s).fold(0.0, f64::max);
        let so_far = || {
            timeline
                .samples
                .iter()
                .take_while(move |s| s.t_s <= last + 1e-12)
        };
        let when = |kind: EventKind| {
            timeline
                .events
                .iter()
                .find(|e| e.kind == kind)
                .map(|e| e.t_s)
        };
        Ok(Self {
            title: case.name.clone(),
            aoa_deg: case.flight.aoa_deg,
            forebody_length_ft: case.forebody.length_ft,
            forebody_diameter_ft: case.forebody.diameter_ft,
            chain_length_ft: case.lines.length_ft + case.canopy.length_ft,
            n_lines,
            segment_s0_ft,
            peak_tension_lb: so_far()
                .flat_map(|s| s.tensions_lb.iter().copied())
                .fold(0.0, f64::max),
            peak_strain: so_far()
                .map(|s| peak_strain(s, n_lines, segment_s0_ft))
                .fold(0.0, f64::max),
            instants,
            milestones: vec![
                Milestone {
                    label: "line stretch",
                    t_s: when(EventKind::LineStretch),
                },
                Milestone {
                    label: "canopy stretch",
                    t_s: when(EventKind::CanopyStretch),
                },
            ],
            end_s,
            film: Vec::new(),
        })
    }

    /// The scene under another title (`case::title`: the case's name and what its
    /// overrides set).
    pub fn titled(mut self, title: impl Into<String>) -> Self {
        self.title = title.into();
        self
    }

    /// The scene with the points of `data`'s film frame nearest to each instant (each
    /// frame once; none when `data` has no film).
    pub fn with_film(mut self, data: Option<&Measured>) -> Self {
        self.film.clear();
        let Some(d) = data else { return self };
        for i in &self.instants {
            let Some(f) = d.nearest_frame(i.t_s) else {
                continue;
            };
            if self.film.iter().any(|s| s.t_s == f.t_s) {
                continue;
            }
            self.film.push(FilmShown {
                t_s: f.t_s,
                points: f
                    .points
                    .iter()
                    .map(|p| DVec2::new(p.x_ft, p.y_ft))
                    .collect(),
            });
        }
        self
    }

    /// Instants every `dt_s` from 0 to the end of the run (canopy stretch), the end included.
    pub fn every(out: &Outcome, dt_s: f64) -> Result<Self, OutsideRun> {
        Self::at_times(out, &every_times(out, dt_s))
    }

    /// The forebody's nose, ft (its tail is the attach point at the origin).
    pub fn forebody_nose(&self) -> DVec2 {
        let a = rad(self.aoa_deg);
        self.forebody_length_ft * DVec2::new(a.cos(), a.sin())
    }

    /// Every point drawn, for fitting the view.
    pub fn points(&self) -> impl Iterator<Item = DVec2> + '_ {
        let body = [DVec2::ZERO, self.forebody_nose()];
        let film = self.film.iter().flat_map(|f| f.points.iter().copied());
        body.into_iter().chain(film).chain(
            self.instants
                .iter()
                .flat_map(|i| i.chain().chain(std::iter::once(i.pilot))),
        )
    }

    /// The view box that fits everything drawn, with a margin.
    pub fn fit(&self) -> ViewBox {
        ViewBox::fit(self.points(), super::frame::FIT_MARGIN).expect("the forebody is always drawn")
    }
}

/// Times every `dt_s` from 0 up to the run's end, the end included.
pub fn every_times(out: &Outcome, dt_s: f64) -> Vec<f64> {
    timeline_every(&out.timeline, dt_s)
}

/// Times every `dt_s` from 0 up to a timeline's last sample, that sample included.
pub fn timeline_every(timeline: &Timeline, dt_s: f64) -> Vec<f64> {
    let end = timeline.samples.last().map_or(0.0, |s| s.t_s);
    let n = (end / dt_s + 1e-9).floor() as usize;
    let mut t: Vec<f64> = (0..=n).map(|i| i as f64 * dt_s).collect();
    if end - t[n] > 1e-9 {
        t.push(end);
    }
    t
}

/// The view box that fits a whole run (every sample), for a frame sequence.
pub fn fit_run(out: &Outcome) -> ViewBox {
    let all: Vec<f64> = out.timeline.samples.iter().map(|s| s.t_s).collect();
    Scene::at_times(out, &all)
        .expect("sample times are in the run")
        .fit()
}
